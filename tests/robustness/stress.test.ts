/**
 * Physical stress: extreme but valid inputs run to completion with finite rows, or stop with a
 * clear integration error at a recorded time with every row before it kept and exported.
 * Short simulated times; the 6-hour soak is `npm run soak`.
 */
import { describe, expect, it } from 'vitest';
import { main, EXIT_INTEGRATION } from '../../src/cli/main.ts';
import { ETA } from '../../src/physics/body/forceModel.ts';
import { parseCsv } from '../../src/physics/output/csv.ts';
import { prepareScenario, runToCsv, type Prepared } from '../../src/physics/system/run.ts';

function prepare(s: unknown): Prepared {
  const p = prepareScenario(s);
  if (!p.ok) throw new Error(p.issues.map((i) => `${i.path}: ${i.message}`).join('\n'));
  return p.value;
}

function runCsv(s: unknown, duration?: number) {
  const prepared = prepare(s);
  let out = '';
  const failure = runToCsv(prepared, 'stress', (c) => { out += c; }, duration);
  const csv = parseCsv(out);
  for (const row of csv.rows) for (const v of row) expect(Number.isFinite(v)).toBe(true);
  for (const row of csv.rows) expect(row.length).toBe(csv.header.length);
  return { prepared, failure, csv, out, sim: prepared.built.simulation };
}

/** The largest value of a field that still validates (bisection between a valid lo and an invalid hi). */
function limitOf(make: (v: number) => unknown, lo: number, hi: number): number {
  expect(prepareScenario(make(lo)).ok).toBe(true);
  expect(prepareScenario(make(hi)).ok).toBe(false);
  for (let i = 0; i < 24; i++) {
    const m = (lo + hi) / 2;
    if (prepareScenario(make(m)).ok) lo = m; else hi = m;
  }
  return lo;
}

const col = (csv: { header: string[] }, name: string) => csv.header.indexOf(name);

describe('stress: extreme but valid inputs', () => {
  it('the steepest non-breaking regular sea (just under the Miche limit), head and beam, runs with finite rows', () => {
    const sea = (a: number, dir: number) => ({ sea: { type: 'regular', direction_deg: dir, ramp_s: 5, regular: { amplitude_m: a, period_s: 6 } }, simulation: { duration_s: 30 } });
    const aMax = limitOf((a) => sea(a, 180), 1, 5);
    expect(aMax).toBeGreaterThan(3.9);
    for (const dir of [180, 90]) {
      const r = runCsv(sea(aMax, dir));
      expect(r.failure).toBeNull();
      expect(r.csv.rows.at(-1)![0]).toBe(30);
      expect(r.sim.warnings.some((w) => w.code === 'wave.steepness')).toBe(true);
    }
  });

  it('near-taut lines (the shortest valid length) in a wave, lines not allowed to part, run with finite tensions', () => {
    const moored = (len: number) => ({ mooring: { enabled: true, line_length_m: len, allow_parting: false } });
    const minLength = 222 - limitOf((d) => moored(222 - d), 0, 22);
    const r = runCsv({ ...moored(minLength + 1e-6), sea: { type: 'regular', direction_deg: 0, ramp_s: 5, regular: { amplitude_m: 1, period_s: 8 } }, simulation: { duration_s: 40 } });
    expect(r.failure).toBeNull();
    expect(r.csv.rows.at(-1)![0]).toBe(40);
    const tension = r.csv.header.findIndex((h) => /tension/i.test(h));
    expect(tension).toBeGreaterThan(0);
  });

  it('a line parting mid-run: the event is recorded with its time and the run goes on, rows before and after kept', () => {
    const r = runCsv({ mooring: { enabled: true }, environment: { steady_force_x_N: 4e5 }, simulation: { duration_s: 60 } });
    expect(r.failure).toBeNull();
    const parted = r.sim.events.filter((e) => e.code === 'mooring.line_parted');
    expect(parted.length).toBeGreaterThan(0);
    expect(parted[0].t).toBeGreaterThan(1);
    expect(parted[0].t).toBeLessThan(60);
    expect(r.csv.rows.length).toBe(1201);
    expect(r.out).toMatch(/^# event t=\d+(\.\d+)? mooring\.line_parted: /m);
    // After the lines part the barge drifts under the load: x keeps growing, finitely.
    expect(r.csv.rows[1200][col(r.csv, 'x_m')]).toBeGreaterThan(r.csv.rows[0][col(r.csv, 'x_m')]);
  });

  it('large roll near the stability limit (GM_T about 2 cm, 45 deg and 90 deg/s, no roll damping) runs and warns', () => {
    const r = runCsv({ vessel: { kg_m: 3.18 }, damping: { b44_N_m_s: 0 }, initial: { roll_deg: 45, p_deg_s: 90 }, simulation: { duration_s: 40 } });
    expect(r.prepared.built.derived.GM_T_m).toBeGreaterThan(0);
    expect(r.prepared.built.derived.GM_T_m).toBeLessThan(0.05);
    expect(r.failure).toBeNull();
    const roll = r.csv.rows.map((row) => Math.abs(row[col(r.csv, 'roll_deg')]));
    expect(Math.max(...roll)).toBeGreaterThan(60);
    expect(r.sim.warnings.some((w) => w.code === 'restoring.large_angle')).toBe(true);
    // One degree less GM is refused, naming the field.
    const unstable = prepareScenario({ vessel: { kg_m: 3.3 } });
    expect(unstable.ok).toBe(false);
    if (!unstable.ok) expect(unstable.issues[0].path).toBe('vessel.kg_m');
  });

  it('no damping at all: the energy-consistent restoring conserves energy over 60 s', () => {
    for (const model of ['linear-consistent', 'wall-sided']) {
      const prepared = prepare({
        // Closed form: the BEM model's radiation memory always dissipates.
        hydrodynamics: { model: 'closed-form' },
        damping: { cd_linear_m_s: 0, b44_N_m_s: 0, b55_N_m_s: 0, b66_N_m_s: 0 }, restoring: { model },
        initial: { roll_deg: 10, pitch_deg: 2, z_m: 0.3, u_m_s: 0.5, r_deg_s: 2 }, solver: { rtol: 1e-10, atol_m: 1e-12, atol_rad: 1e-12 },
      });
      const sim = prepared.built.simulation, m = sim.model;
      const e0 = m.energy(sim.integrator.y);
      let worst = 0;
      for (let t = 5; t <= 60; t += 5) {
        sim.advance(t, () => {});
        worst = Math.max(worst, Math.abs(m.energy(sim.integrator.y) - e0) / e0);
      }
      expect(sim.failure).toBeNull();
      expect(worst).toBeLessThan(1e-6);
    }
  });

  it('every damping at its maximum (a stiff problem): finishes, energy never rises', () => {
    const prepared = prepare({
      damping: { cd_linear_m_s: 10, b44_N_m_s: 1e10, b55_N_m_s: 1e11, b66_N_m_s: 1e11, roll_damping_ratio: 2, quadratic_cd: 5 },
      initial: { roll_deg: 10, pitch_deg: 2, z_m: 0.3, u_m_s: 20, v_m_s: -5 },
    });
    const sim = prepared.built.simulation, m = sim.model;
    let e = m.energy(sim.integrator.y);
    const start = performance.now();
    for (let t = 1; t <= 20; t++) {
      sim.advance(t, () => {});
      const next = m.energy(sim.integrator.y);
      expect(next).toBeLessThanOrEqual(e * (1 + 1e-9) + 1e-6);
      e = next;
    }
    expect(sim.failure).toBeNull();
    expect(performance.now() - start).toBeLessThan(10_000);
  });
});

describe('stress: integration failures keep the data', () => {
  it('a step limit hit mid-run: CLI exits 3, the CSV keeps every row up to the recorded failure time', () => {
    let out = '', err = '';
    const code = main(['--preset', 'free-roll', '--set', 'solver.max_steps=100', '--duration', '600'], { stdout: (s) => { out += s; }, stderr: (s) => { err += s; } });
    expect(code).toBe(EXIT_INTEGRATION);
    const m = /integration stopped at t = (\d+\.\d+) s: more than 100 steps/.exec(err);
    expect(m).not.toBeNull();
    const tFail = Number(m![1]);
    expect(tFail).toBeGreaterThan(1);
    const csv = parseCsv(out);
    expect(csv.comments.at(-1)).toMatch(/^# failure: integration stopped at t = /);
    // Every grid row up to the failure time is there, finite.
    expect(csv.rows.length).toBe(Math.floor(tFail / 0.05 + 1e-9) + 1);
    for (const row of csv.rows) for (const v of row) expect(Number.isFinite(v)).toBe(true);
    expect(csv.rows.at(-1)![0]).toBeLessThanOrEqual(tFail);
  });

  it('a right-hand side that turns non-finite mid-run stops with the time, the rows before it kept, never a NaN row', () => {
    const prepared = prepare({ environment: { steady_force_x_N: 1000 }, initial: { roll_deg: 5 }, simulation: { duration_s: 30 } });
    const sim = prepared.built.simulation;
    const load = sim.model.forceModels.find((f) => f.id !== undefined)!;
    const add = load.addLoads.bind(load);
    // Inject a fault: the load becomes NaN once the barge is past t = 7 s.
    (load as { addLoads: typeof load.addLoads }).addLoads = (tau, time, x) => { add(tau, time, x); if (time[0] > 7) tau[0] = Number.NaN; };
    let out = '';
    const failure = runToCsv(prepared, 'fault', (c) => { out += c; });
    expect(failure).toMatch(/integration stopped at t = 7\.\d+ s: the right-hand side became non-finite near t = /);
    expect(sim.failure!.reason).toBe('non-finite-derivative');
    const csv = parseCsv(out);
    expect(csv.rows.length).toBeGreaterThanOrEqual(140);
    for (const row of csv.rows) for (const v of row) expect(Number.isFinite(v)).toBe(true);
    expect(csv.comments.at(-1)).toMatch(/^# failure: /);
    // The state is the last accepted one, finite, and advancing again does not resume or throw.
    for (let i = 0; i < 12; i++) expect(Number.isFinite(sim.integrator.y[i])).toBe(true);
    expect(sim.advance(60, () => { throw new Error('no rows after a failure'); })).toBe(false);
    expect(Math.abs(sim.integrator.y[ETA + 3])).toBeLessThan(0.2);
  });
});
