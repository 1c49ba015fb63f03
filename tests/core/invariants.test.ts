/**
 * Physical invariants of the barge model through the public scenario path: rest stays at rest,
 * energy is conserved without damping (energy-consistent restoring), free-decay periods match
 * linear theory of the same coefficients, and damping makes amplitudes decay monotonically.
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { naturalPeriods } from '../../src/physics/analysis/linearModes.ts';
import { analyseDecay } from '../../src/physics/analysis/decay.ts';
import { expectRel } from '../helpers/tolerance.ts';

// The closed-form model: no radiation memory, so no damping means none at all and the periods are
// those of constant coefficients (the BEM model's decay: tests/hydro/decay.test.ts).
const UNDAMPED = { hydrodynamics: { model: 'closed-form' }, damping: { cd_linear_m_s: 0, b44_N_m_s: 0, b55_N_m_s: 0, b66_N_m_s: 0 } };

function build(s: Record<string, unknown>) {
  const r = prepareScenario(s);
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('; '));
  return r.value.built;
}

function record(s: Record<string, unknown>, duration: number, column: string) {
  const built = build(s);
  const sim = built.simulation;
  const col = sim.channels.indexOf(column);
  const t: number[] = [], y: number[] = [];
  expect(sim.advance(duration, (row) => { t.push(row[0]); y.push(row[col]); })).toBe(true);
  return { t, y, built };
}

describe('invariants of the free barge', () => {
  it('a barge at rest in calm water stays exactly at rest', () => {
    const built = build({});
    const rows: number[][] = [];
    expect(built.simulation.advance(300, (row) => rows.push(Array.from(row)))).toBe(true);
    expect(rows.length).toBe(6001);
    for (const row of rows) for (let j = 1; j < row.length; j++) expect(row[j]).toBe(0);
  });

  for (const restoring of ['linear-consistent', 'wall-sided']) {
    it(`conserves energy over 600 s without damping (${restoring} restoring)`, () => {
      const built = build({
        ...UNDAMPED, restoring: { model: restoring },
        initial: { z_m: 0.2, roll_deg: 8, pitch_deg: 1, p_deg_s: 1 },
        solver: { rtol: 1e-10, atol_m: 1e-12, atol_rad: 1e-12 },
      });
      const sim = built.simulation;
      const model = sim.model;
      const x = new Float64Array(12);
      sim.integrator.interpolate(x, 0);
      const e0 = model.energy(x);
      let maxDrift = 0;
      sim.advance(600, () => {
        maxDrift = Math.max(maxDrift, Math.abs(model.energy(sim.integrator.y) - e0) / e0);
      });
      expect(e0).toBeGreaterThan(1e4);
      expect(maxDrift).toBeLessThan(1e-6);
    });
  }

  const modes = [
    { name: 'heave', init: { z_m: 0.05 }, column: 'z_m', key: 'heave' as const },
    { name: 'roll', init: { roll_deg: 1 }, column: 'roll_deg', key: 'roll' as const },
    { name: 'pitch', init: { pitch_deg: 0.2 }, column: 'pitch_deg', key: 'pitch' as const },
  ];
  for (const m of modes) {
    it(`the free-decay ${m.name} period matches linear theory within 1 %`, () => {
      const { t, y, built } = record({ ...UNDAMPED, initial: m.init, simulation: { output_interval_s: 0.01 } }, 200, m.column);
      const decay = analyseDecay(t, y);
      const theory = naturalPeriods(built.simulation.model)[m.key];
      expect(theory).not.toBeNull();
      expect(decay.upCrossings).toBeGreaterThan(10);
      expectRel(decay.period!, theory!, 0.01, 0, `${m.name} period`);
    });
  }

  it('damping makes the roll amplitude decay monotonically', () => {
    const { t, y } = record({ initial: { roll_deg: 5 } }, 120, 'roll_deg');
    const decay = analyseDecay(t, y);
    expect(decay.peaks.length).toBeGreaterThan(4);
    for (let i = 1; i < decay.peaks.length; i++) expect(decay.peaks[i]).toBeLessThan(decay.peaks[i - 1]);
    expect(decay.dampingRatio!).toBeGreaterThan(0.01);
  });

  it('damping makes the heave amplitude decay monotonically', () => {
    const { t, y } = record({ hydrodynamics: { model: 'closed-form' }, initial: { z_m: 0.2 }, damping: { cd_linear_m_s: 2 } }, 60, 'z_m');
    const decay = analyseDecay(t, y);
    expect(decay.peaks.length).toBeGreaterThan(4);
    for (let i = 1; i < decay.peaks.length; i++) expect(decay.peaks[i]).toBeLessThan(decay.peaks[i - 1]);
  });
});

describe('particulars from loading', () => {
  it('the default loading floats the 42 x 8 x 4 m barge at the report\'s 3.0 m draft', () => {
    const built = build({});
    expectRel(built.particulars.draft, 3.0, 1e-12);
    expect(built.particulars.GM_T).toBeGreaterThan(0.3);
  });
  it('more cargo means a deeper draft, and overloading is refused naming the field', () => {
    const deeper = build({ vessel: { fullness: 0.7 } });
    expect(deeper.particulars.draft).toBeGreaterThan(3.0);
    const r = prepareScenario({ vessel: { fullness: 1, cargo_density_kg_m3: 3000 } });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.issues[0].path).toBe('vessel.fullness');
  });
  it('an unstable loading (GM_T <= 0) is an error, not a simulation', () => {
    const r = prepareScenario({ vessel: { kg_m: 4 } });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.issues[0].message).toMatch(/unstable in roll: GM_T/);
  });
});
