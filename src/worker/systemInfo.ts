/**
 * What the page needs of a system of bodies and connections (docs/bodies.md): the bodies' boxes
 * and names, the connections' ends and column stems, and, with each batch of rows, the node
 * positions of every dynamic line at those rows (drawn from them: they are not CSV columns).
 */
import type { Simulation } from '../physics/system/simulation.ts';
import { LineConnection } from '../physics/connections/lineConnection.ts';
import { Hawser } from '../physics/connections/hawser.ts';
import { Fender } from '../physics/connections/fender.ts';
import type { ConnectionInfo, SystemInfo } from './protocol.ts';

/** The system's description for the page, or null for a lone vessel. */
export function systemInfoOf(sim: Simulation): SystemInfo | null {
  const system = sim.system;
  if (!system) return null;
  let shapeStride = 0;
  // The radiation coupling between the bodies of a multi-body database (no ends to draw, no columns) is left out.
  const connections: ConnectionInfo[] = system.connections.filter((c) => c.channels.length > 0).map((c) => {
    const base = {
      name: c.name, stem: c.channels[0].replace(/_(tension_kN|force_kN)$/, ''), kind: c.kind,
      ends: [{ body: c.ends[0].body, point: [...c.ends[0].point] as [number, number, number] }, { body: c.ends[1].body, point: [...c.ends[1].point] as [number, number, number] }] as ConnectionInfo['ends'],
      breakingLoad: null as number | null, shapeOffset: -1, shapePoints: 0, reach: 0,
    };
    if (c instanceof LineConnection) {
      const info = { ...base, breakingLoad: Number.isFinite(c.def.breakingLoad) ? c.def.breakingLoad : null, shapeOffset: shapeStride, shapePoints: c.shapePoints };
      shapeStride += 3 * c.shapePoints;
      return info;
    }
    if (c instanceof Hawser) return { ...base, breakingLoad: Number.isFinite(c.def.breakingLoad) ? c.def.breakingLoad : null };
    if (c instanceof Fender) return { ...base, reach: c.def.reach };
    return base;
  });
  const bodies = system.bodies.map((b) => {
    const p = b.model?.particulars;
    if (p) return { name: b.name, prefix: b.prefix, kind: 'floating' as const, size: [p.length, p.breadth, p.depth] as [number, number, number], centre: [0, 0, p.draft - p.depth / 2] as [number, number, number], draft: p.draft, fixedPose: null };
    // A fixed body: its box from the build (kept on the system's body).
    const box = b.box!;
    return { name: b.name, prefix: b.prefix, kind: 'fixed' as const, size: [2 * box.half[0], 2 * box.half[1], 2 * box.half[2]] as [number, number, number], centre: [...box.centre] as [number, number, number], draft: null, fixedPose: b.fixedPose ? Array.from(b.fixedPose) : null };
  });
  return { bodies, connections, shapeStride };
}

/** Copies every dynamic line's nodes (as the row just written left them) into out[offset ..]. */
export function recordShapes(sim: Simulation, out: Float64Array, offset: number): void {
  const system = sim.system;
  if (!system) return;
  let o = offset;
  for (const c of system.connections) {
    if (!(c instanceof LineConnection)) continue;
    const r = c.line.r, n = r.length;
    for (let i = 0; i < n; i++) out[o + i] = r[i];
    o += n;
  }
}
