/**
 * Runaway of a system's connection states (issue 26, item 5): a dynamic line whose nodes move
 * faster than anything a mooring line does (an exploding line: an instability of its own, or a
 * body dragging it off) stops the run with an integration failure ('runaway') naming the
 * connection and the node, keeping its rows, instead of integrating the growth with ever shorter
 * steps until the numbers overflow. The bodies' own bounds are Simulation's (RUNAWAY_*).
 */
import type { Connection } from '../connections/connection.ts';

/**
 * A dynamic line's node faster than this (m/s) has run away: the body bound (RUNAWAY_SPEED_M_S),
 * ten times the fastest fairlead of a storm; a line's axial waves move its nodes at cm/s to m/s.
 */
export const RUNAWAY_LINE_NODE_SPEED_M_S = 100;

/**
 * The first dynamic line (connections of kind 'dynamic-line': 6 states per internal node,
 * position then velocity, NED) whose node in x is beyond RUNAWAY_LINE_NODE_SPEED_M_S or not
 * finite, as the failure's text; null when none. Allocation-free unless it finds one.
 */
export function connectionRunaway(connections: readonly Connection[], x: Float64Array): string | null {
  for (let c = 0; c < connections.length; c++) {
    const con = connections[c];
    if (con.kind !== 'dynamic-line' || con.stateCount === 0) continue;
    const o = con.stateOffset, nodes = con.stateCount / 6;
    for (let i = 0; i < nodes; i++) {
      const s = o + 6 * i;
      const speed = Math.sqrt(x[s + 3] * x[s + 3] + x[s + 4] * x[s + 4] + x[s + 5] * x[s + 5]);
      const placed = Number.isFinite(x[s]) && Number.isFinite(x[s + 1]) && Number.isFinite(x[s + 2]);
      if (placed && speed <= RUNAWAY_LINE_NODE_SPEED_M_S) continue;
      const what = placed
        ? `internal node ${i + 1} of 1 to ${nodes} moves at ${speed.toPrecision(4)} m/s, beyond ${RUNAWAY_LINE_NODE_SPEED_M_S} m/s`
        : `internal node ${i + 1} of 1 to ${nodes} has no finite position`;
      return `connection '${con.name}' (dynamic line): ${what}: the line's motion grows without bound; check its ea_N, segments and internal damping, and the bodies it joins`;
    }
  }
  return null;
}
