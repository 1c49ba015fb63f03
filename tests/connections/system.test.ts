/**
 * The system of bodies and connections: the lone vessel as a one-body system gives the lone
 * vessel's rows bit for bit; fenders push only, conserve energy without damping and do not
 * stick; hawsers pull only; two like barges in head seas move alike; prescribed motion follows
 * its path; bad input is refused naming the connection, the field and the value.
 */
import { describe, expect, it } from 'vitest';
import { PRESETS, presetScenario } from '../../src/physics/scenario/presets.ts';
import { addChange, prepareScenario, runCsv } from '../../src/physics/system/run.ts';
import type { Simulation } from '../../src/physics/system/simulation.ts';
import { Fender } from '../../src/physics/connections/fender.ts';
import { Hawser } from '../../src/physics/connections/hawser.ts';
import { BodyKinematics } from '../../src/physics/connections/connection.ts';
import { expectRel } from '../helpers/tolerance.ts';

function simulationOf(scenario: unknown): Simulation {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  return p.value.built.simulation;
}

function issuesOf(scenario: unknown): { path: string; message: string }[] {
  const p = prepareScenario(scenario);
  return p.ok ? [] : p.issues;
}

/** Rows of a run as arrays, every `every`-th output row. */
function rows(sim: Simulation, end: number): Float64Array[] {
  const out: Float64Array[] = [];
  sim.advance(end, (r) => { out.push(Float64Array.from(r)); });
  return out;
}

const col = (sim: Simulation, name: string): number => {
  const i = sim.channels.indexOf(name);
  if (i < 0) throw new Error(`no column ${name} in ${sim.channels.join(', ')}`);
  return i;
};

/** A calm, undamped closed-form barge (energy is conserved but for what the test adds). */
const UNDAMPED = {
  hydrodynamics: { model: 'closed-form' },
  damping: { cd_linear_m_s: 0, b44_N_m_s: 0, b55_N_m_s: 0, b66_N_m_s: 0 },
  restoring: { model: 'linear-consistent' },
  solver: { rtol: 1e-10, atol_m: 1e-10, atol_rad: 1e-12 },
};

describe('the lone vessel as a system of one body', () => {
  it('every preset, both models: rows identical to the lone-vessel run (the same arithmetic through the assembly)', () => {
    for (const p of PRESETS) {
      for (const model of ['bem', 'closed-form']) {
        const base = { ...presetScenario(p.name), hydrodynamics: { model } } as Record<string, unknown>;
        base.simulation = { ...(base.simulation as object), duration_s: 20 };
        if (base.bodies !== undefined || base.connections !== undefined || p.name.endsWith('dynamic')) continue;
        const text = (s: unknown) => { let t = ''; const prep = prepareScenario(s); if (!prep.ok) throw new Error(JSON.stringify(prep.issues)); runCsv(prep.value, 'x', (c) => { t += c; }); return { t, system: prep.value.built.simulation.system !== null }; };
        const lone = text(base), asSystem = text({ ...base, connections: [] });
        expect(lone.system).toBe(false);
        expect(asSystem.system, `${p.name} ${model}`).toBe(true);
        const data = (t: string) => t.split('\n').filter((l) => !l.startsWith('#'));
        expect(data(asSystem.t), `${p.name} ${model}`).toEqual(data(lone.t));
      }
    }
  });
});

describe('fenders', () => {
  /** The barge drifting onto a fixed wall at 0.5 m/s, one fender on its port side. */
  const onWall = (fender: Record<string, unknown>) => ({
    ...UNDAMPED,
    bodies: [{ name: 'barge', initial: { v_m_s: -0.5 } }, { name: 'wall', kind: 'fixed', size_m: [60, 10, 40], position_ned_m: [0, -10, 18] }],
    connections: [{ type: 'fender', name: 'fender', body: 'barge', point_m: [0, -4.5, 0], against: 'wall', reach_m: 0.5, ...fender }],
    simulation: { duration_s: 20, output_interval_s: 0.02 },
  });

  it('push only: compression-only, the force never pulls the bodies together, and the barge bounces off', () => {
    const sim = simulationOf(onWall({ curve_m_kN: [[0.1, 50], [0.3, 250], [0.6, 1200]], damping_N_s_m: 2e5 }));
    const r = rows(sim, 20);
    const F = col(sim, 'fender_force_kN'), d = col(sim, 'fender_compression_m'), v = col(sim, 'v_m_s');
    let touched = false;
    for (const row of r) {
      expect(row[F]).toBeGreaterThanOrEqual(0);
      if (row[d] <= 0) expect(row[F]).toBe(0);
      if (row[F] > 0) touched = true;
    }
    expect(touched).toBe(true);
    // It comes away (moving to starboard) and, no longer in contact, the fender lets go.
    const last = r[r.length - 1];
    expect(last[v]).toBeGreaterThan(0);
    expect(last[F]).toBe(0);
  });

  it('no sticking: with a heavy damper the force still never pulls (it drops to 0 while the fender opens)', () => {
    const sim = simulationOf(onWall({ stiffness_N_m: 2e6, damping_N_s_m: 5e7 }));
    const r = rows(sim, 20);
    const F = col(sim, 'fender_force_kN'), d = col(sim, 'fender_compression_m');
    // Opening while still compressed: the damping alone would pull; the force is 0 there instead.
    const opening = r.filter((row, i) => i > 0 && row[d] > 0 && row[d] < r[i - 1][d]);
    expect(opening.length).toBeGreaterThan(0);
    expect(opening.some((row) => row[F] === 0)).toBe(true);
    for (const row of r) expect(row[F]).toBeGreaterThanOrEqual(0);
  });

  it('energy: without damping or friction the barge keeps its kinetic plus potential energy plus the fender\'s (a nonlinear curve)', () => {
    const sim = simulationOf(onWall({ curve_m_kN: [[0.1, 50], [0.3, 250], [0.6, 1200]] }));
    const system = sim.system!;
    const fender = system.connections[0] as Fender;
    const model = system.bodies[0].model!;
    const energies: number[] = [];
    let maxCompression = 0;
    const x = new Float64Array(system.stateSize);
    for (let t = 0.5; t <= 20; t += 0.5) {
      sim.advance(t, () => {});
      sim.stateAt(x, sim.time);
      system.fillKinematics(x);
      fender.evaluate(system.kinematics, x, null);
      maxCompression = Math.max(maxCompression, fender.compression);
      energies.push(model.energy(system.blockOf(0, x)) + fender.energy(fender.compression));
    }
    expect(maxCompression).toBeGreaterThan(0.1);
    const e0 = energies[0];
    for (const e of energies) expectRel(e, e0, 2e-6, 0, 'energy');
  });

  it('friction opposes sliding: a barge sliding along the wall while pressed on it slows down', () => {
    const base = onWall({ stiffness_N_m: 2e6, friction_coefficient: 0.5 });
    const sim = simulationOf({ ...base, bodies: [{ name: 'barge', initial: { v_m_s: -0.3, u_m_s: 1 } }, (base.bodies as unknown[])[1]] });
    const free = simulationOf({ ...base, connections: [{ ...(base.connections as Record<string, unknown>[])[0], friction_coefficient: 0 }], bodies: [{ name: 'barge', initial: { v_m_s: -0.3, u_m_s: 1 } }, (base.bodies as unknown[])[1]] });
    const u = col(sim, 'u_m_s');
    const a = rows(sim, 10), b = rows(free, 10);
    expect(a[a.length - 1][u]).toBeLessThan(b[b.length - 1][u] - 1e-3);
    expect(col(sim, 'fender_friction_kN')).toBeGreaterThan(0);
  });
});

describe('hawsers', () => {
  it('tension only: slack (ends closer than its length) it pulls nothing, taut it pulls with EA stretch/L0 along the chord', () => {
    const kin = new BodyKinematics(1);
    kin.R.set([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    const h = new Hawser({ name: 'h', stem: 'h', ends: [{ body: 0, point: [0, 0, 0] }, { body: -1, point: [10, 0, 0] }], ea: 1e6, length: 12, damping: 0, breakingLoad: Infinity });
    h.evaluate(kin, new Float64Array(0), null);
    expect(h.tension).toBe(0);
    expect(Array.from(kin.load)).toEqual([0, 0, 0, 0, 0, 0]);
    // Damping alone (ends approaching fast, still slack) does not push either.
    kin.nu[0] = 5;
    h.evaluate(kin, new Float64Array(0), null);
    expect(h.tension).toBe(0);
    kin.nu[0] = 0;
    kin.eta[0] = -4; // 14 m apart
    h.evaluate(kin, new Float64Array(0), null);
    expectRel(h.tension, (1e6 * 2) / 12, 1e-12);
    expect(kin.load[0]).toBeGreaterThan(0); // pulls body 0 towards the point (+x)
  });

  it('the quay preset starts at its pretension and the lines never push', () => {
    const sim = simulationOf(presetScenario('quay-barge'));
    const names = ['bow_breast', 'stern_breast', 'forward_spring', 'aft_spring'].map((s) => col(sim, `${s}_tension_kN`));
    const r = rows(sim, 60);
    for (const i of names) expectRel(r[0][i], 30, 1e-9, 0, 'pretension');
    for (const row of r) for (const i of names) expect(row[i]).toBeGreaterThanOrEqual(0);
    expect(r.some((row) => row[names[0]] === 0)).toBe(true); // slack at times in the sea from starboard
  });
});

describe('symmetry', () => {
  it('two identical barges side by side in head seas move alike', () => {
    const sim = simulationOf({
      bodies: [{ name: 'a', initial: { y_m: -20 } }, { name: 'b', initial: { y_m: 20 } }],
      sea: { type: 'regular', direction_deg: 180, ramp_s: 10, regular: { amplitude_m: 0.5, period_s: 7 } },
      damping: { roll_damping_ratio: 0.05 },
    });
    const r = rows(sim, 60);
    const names = ['x_m', 'z_m', 'pitch_deg', 'u_m_s', 'w_m_s', 'q_deg_s'];
    for (const n of names) {
      const ia = col(sim, `a_${n}`), ib = col(sim, `b_${n}`);
      let scale = 0;
      for (const row of r) scale = Math.max(scale, Math.abs(row[ia]));
      expect(scale, n).toBeGreaterThan(0);
      for (const row of r) expect(Math.abs(row[ia] - row[ib]), `${n} at t = ${row[0]}`).toBeLessThanOrEqual(1e-9 * scale);
    }
    for (const row of r) expectRel(row[col(sim, 'b_y_m')] - row[col(sim, 'a_y_m')], 40, 1e-9);
  });
});

describe('prescribed motion', () => {
  it('the prescribed DOFs follow a sin(2 pi t / T + p) from the start pose, the others are held', () => {
    const sim = simulationOf({
      ...presetScenario('wave-mooring-dynamic'),
      motion: { prescribed: { heave: { amplitude: 0.4, period_s: 6 }, pitch: { amplitude: 1.5, period_s: 9, phase_deg: 30 } }, hold_others: true },
      simulation: { duration_s: 30, start_from_equilibrium: false },
    });
    const r = rows(sim, 30);
    const z = col(sim, 'z_m'), th = col(sim, 'pitch_deg'), x = col(sim, 'x_m'), phi = col(sim, 'roll_deg');
    for (const row of r) {
      const t = row[0];
      expect(Math.abs(row[z] - 0.4 * Math.sin((2 * Math.PI * t) / 6))).toBeLessThan(1e-5);
      expect(Math.abs(row[th] - 1.5 * Math.sin((2 * Math.PI * t) / 9 + Math.PI / 6))).toBeLessThan(1e-4);
      expect(Math.abs(row[x])).toBeLessThan(1e-6);
      expect(Math.abs(row[phi])).toBeLessThan(1e-6);
    }
    expect(col(sim, 'bow_starboard_tension_kN')).toBeGreaterThan(0);
  });

  it('with hold_others false the other DOFs answer the loads (surge moves under the lines and waves)', () => {
    const sim = simulationOf({
      ...presetScenario('wave-mooring'),
      motion: { prescribed: { heave: { amplitude: 0.3, period_s: 5 } } },
      simulation: { duration_s: 30, start_from_equilibrium: false },
    });
    const r = rows(sim, 30);
    const z = col(sim, 'z_m'), x = col(sim, 'x_m');
    for (const row of r) expect(Math.abs(row[z] - 0.3 * Math.sin((2 * Math.PI * row[0]) / 5))).toBeLessThan(1e-5);
    expect(Math.max(...r.map((row) => Math.abs(row[x])))).toBeGreaterThan(1e-3);
  });
});

describe('live changes of a system', () => {
  it('only initial.* apply while a system runs: other live edits and events are refused up front, naming the field', () => {
    const p = prepareScenario(presetScenario('side-by-side'));
    if (!p.ok) throw new Error();
    expect(addChange(p.value, 1, { 'sea.regular.amplitude_m': 1 }).some((i) => i.path === 'sea.regular.amplitude_m' && /next reset/.test(i.message))).toBe(true);
    expect(addChange(p.value, 1, { 'initial.roll_deg': 3 })).toEqual([]);
    const issues = issuesOf({ ...presetScenario('quay-barge'), events: [{ t_s: 5, set: { 'environment.steady_force_y_N': 0 } }] });
    expect(issues.some((i) => i.path === 'events[0].set' && /steady_force_y_N/.test(i.message))).toBe(true);
  });
});

describe('bad input is refused, naming the connection, the field and the value', () => {
  const quay = presetScenario('quay-barge') as Record<string, unknown>;
  const withConnection = (i: number, patch: Record<string, unknown>) => ({ ...quay, connections: (quay.connections as Record<string, unknown>[]).map((c, k) => (k === i ? { ...c, ...patch } : c)) });

  it('a connection to an unknown body', () => {
    const issues = issuesOf(withConnection(0, { to: { body: 'pier', point_m: [0, 0, 0] } }));
    expect(issues.some((i) => i.path === 'connections[0].to.body' && /bow breast/.test(i.message) && /'pier' is unknown/.test(i.message))).toBe(true);
  });

  it('a fender with negative stiffness', () => {
    const issues = issuesOf(withConnection(4, { curve_m_kN: undefined, stiffness_N_m: -5e5 }));
    expect(issues.some((i) => i.path === 'connections[4].stiffness_N_m' && /fore fender/.test(i.message) && /-500000/.test(i.message))).toBe(true);
    const falling = issuesOf(withConnection(4, { curve_m_kN: [[0.1, 100], [0.2, 50]] }));
    expect(falling.some((i) => i.path === 'connections[4].curve_m_kN' && /negative stiffness/.test(i.message))).toBe(true);
  });

  it('overlapping hulls at the start', () => {
    const issues = issuesOf({ bodies: [{ name: 'a' }, { name: 'b', initial: { y_m: 5 } }] });
    expect(issues.some((i) => i.path === 'bodies[1].initial.y_m' && /'a' and 'b' overlap/.test(i.message) && /3\.000 m/.test(i.message))).toBe(true);
  });

  it('a line too short to reach (a hawser, a dynamic line)', () => {
    const issues = issuesOf(withConnection(0, { pretension_kN: undefined, length_m: 5 }));
    expect(issues.some((i) => i.path === 'connections[0].length_m' && /too short to reach/.test(i.message) && /length_m = 5/.test(i.message))).toBe(true);
    const line = issuesOf({ ...quay, connections: [{ type: 'line', name: 'riser', from: { point_ned_m: [0, -40, 40] }, to: { body: 'barge', point_m: [0, -4, -1] }, length_m: 20, mass_kg_m: 50 }] });
    expect(line.some((i) => i.path === 'connections[0].length_m' && /riser/.test(i.message) && /too short to reach/.test(i.message))).toBe(true);
  });

  it('a dynamic line whose stable step would be too small', () => {
    // A stiff 45 m riser cut into 200 segments of 0.225 m: its highest axial mode needs steps of 5e-5 s.
    const riser = { type: 'line', name: 'riser', from: { point_ned_m: [0, -4, 40] }, to: { body: 'vessel', point_m: [0, -4, -1] }, length_m: 45, mass_kg_m: 200, ea_N: 8.56e9, segments: 200 };
    const issues = issuesOf({ connections: [riser] });
    expect(issues.some((i) => i.path === 'connections[0].segments' && /riser/.test(i.message) && /largest stable step/.test(i.message) && /segments = 200/.test(i.message))).toBe(true);
    expect(issuesOf({ connections: [{ ...riser, segments: 20 }] })).toEqual([]);
  });

  it('the work estimate counts dynamic lines and their segments: 64 lines of 200 segments are refused at validation, naming mooring.segments', () => {
    const lines = Array.from({ length: 64 }, (_, i) => {
      const a = (2 * Math.PI * i) / 64;
      return { anchor_ned_m: [200 * Math.cos(a), 200 * Math.sin(a), 40], fairlead_body_m: [0, 0, -1], length_m: 222, mass_kg_m: 200, breaking_load_kN: 5000, model: 'dynamic', segments: 200 };
    });
    const issues = issuesOf({ mooring: { enabled: true, lines } });
    expect(issues.some((i) => i.path === 'mooring.segments' && /64 dynamic lines/.test(i.message) && /use fewer segments/.test(i.message))).toBe(true);
  });

  it('a fender that starts inside what it presses against', () => {
    const issues = issuesOf(withConnection(4, { point_m: [12, -6, 0] }));
    expect(issues.some((i) => i.path === 'connections[4].point_m' && /inside/.test(i.message))).toBe(true);
  });
});
