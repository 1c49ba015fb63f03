/**
 * Runaways in a system of bodies (issue 26, item 5): a dynamic line whose node runs away, and a
 * body of several, stop the run with the integration failure 'runaway' naming the connection
 * (and its node) or the body, the rows before it kept. The state is kicked mid-run (a node or a
 * body given a speed no mooring line or barge reaches) and the integrator restarted from it, as a
 * line instability or an unstable body would leave it; the lone vessel's runaway from a database
 * of negative stiffness is tests/cli/runaway.test.ts.
 */
import { describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import type { Simulation } from '../../src/physics/system/simulation.ts';
import { connectionRunaway, RUNAWAY_LINE_NODE_SPEED_M_S } from '../../src/physics/system/runaway.ts';
import { NU } from '../../src/physics/body/forceModel.ts';

function simulationOf(name: string, duration = 60): Simulation {
  const p = prepareScenario({ ...presetScenario(name), simulation: { duration_s: duration } });
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  return p.value.built.simulation;
}

/** Runs to `kickAt`, sets x[index] = value and restarts there, runs on to `end`: the rows and the failure. */
function kicked(sim: Simulation, kickAt: number, index: number, value: number, end: number): { before: number; rows: Float64Array[] } {
  const rows: Float64Array[] = [];
  expect(sim.advance(kickAt, (r) => { rows.push(Float64Array.from(r)); })).toBe(true);
  const before = rows.length;
  sim.integrator.y[index] = value;
  expect(sim.integrator.restart().ok).toBe(true);
  sim.advance(end, (r) => { rows.push(Float64Array.from(r)); });
  return { before, rows };
}

describe('runaways in a system of bodies stop, named, rows kept', () => {
  it('a dynamic line whose node runs away (wave-mooring-dynamic)', () => {
    const sim = simulationOf('wave-mooring-dynamic');
    const system = sim.system!;
    const line = system.connections.find((c) => c.kind === 'dynamic-line')!;
    expect(line).toBeDefined();
    // Internal node 3's vertical velocity (6 states a node: position, velocity).
    const { before, rows } = kicked(sim, 2, line.stateOffset + 6 * 2 + 5, 5 * RUNAWAY_LINE_NODE_SPEED_M_S, 10);
    expect(sim.failure?.reason).toBe('runaway');
    expect(sim.failure!.message).toMatch(new RegExp(`^integration stopped at t = [\\d.]+ s: runaway: connection '${line.name}' \\(dynamic line\\): internal node 3 of 1 to \\d+ moves at [\\d.e+]+ m/s, beyond 100 m/s: the line's motion grows without bound`));
    // Every row up to the kick is kept, and nothing after the failure's time.
    expect(before).toBe(Math.round(2 / sim.outputInterval) + 1);
    expect(rows.length).toBeGreaterThanOrEqual(before);
    expect(rows[rows.length - 1][0]).toBeLessThanOrEqual(sim.failure!.t + 1e-9);
    for (const r of rows) for (const v of r) expect(Number.isFinite(v)).toBe(true);
  });

  it('a body of two that runs away names the body (side-by-side)', () => {
    const sim = simulationOf('side-by-side');
    const system = sim.system!;
    const k = system.bodies.findIndex((b) => b.name === 'barge b');
    const { before, rows } = kicked(sim, 1, system.offsets[k] + NU + 2, 500, 5);
    expect(sim.failure?.reason).toBe('runaway');
    expect(sim.failure!.message).toMatch(/^integration stopped at t = [\d.]+ s: runaway: body 'barge b': heave velocity w = [\d.e+-]+ m\/s is beyond \+-100 m\/s: the motion grows without bound/);
    expect(before).toBe(Math.round(1 / sim.outputInterval) + 1);
    expect(rows[rows.length - 1][0]).toBeLessThanOrEqual(sim.failure!.t + 1e-9);
  });

  it('the check itself: within the bound nothing; beyond it, or a non-finite node, the line named', () => {
    const sim = simulationOf('wave-mooring-dynamic');
    const cs = sim.system!.connections;
    const x = Float64Array.from(sim.integrator.y);
    expect(connectionRunaway(cs, x)).toBeNull();
    const line = cs.find((c) => c.kind === 'dynamic-line')!;
    x[line.stateOffset + 3] = RUNAWAY_LINE_NODE_SPEED_M_S * 0.99;
    expect(connectionRunaway(cs, x)).toBeNull();
    x[line.stateOffset + 4] = RUNAWAY_LINE_NODE_SPEED_M_S * 0.5;
    expect(connectionRunaway(cs, x)).toMatch(new RegExp(`^connection '${line.name}' \\(dynamic line\\): internal node 1 of`));
    x[line.stateOffset + 3] = 0; x[line.stateOffset + 4] = 0;
    x[line.stateOffset + 6 * 4 + 1] = NaN;
    expect(connectionRunaway(cs, x)).toMatch(/internal node 5 of 1 to \d+ has no finite position/);
  });
});
