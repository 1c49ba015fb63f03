/**
 * Free decay of the presets against the linear theory of the same model: damped periods and
 * damping ratios from the eigenvalues of the 12x12 state matrix (dampedModes).
 */
import { describe, expect, it } from 'vitest';
import { runDecayAnalysis } from '../../src/physics/analysis/decay.ts';
import { dampedModes, linearSystem, modeOf, naturalPeriods } from '../../src/physics/analysis/linearModes.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { expectRel } from '../helpers/tolerance.ts';

describe('free decay against linear theory', () => {
  for (const [preset, dof] of [['free-heave', 'heave'], ['free-roll', 'roll'], ['free-pitch', 'pitch']] as const) {
    it(`${preset}: period within 0.5 % and damping ratio within 5 % of the damped linear mode`, () => {
      const r = runDecayAnalysis({ ...presetScenario(preset), hydrodynamics: { model: 'closed-form' } });
      expect(r.ok).toBe(true);
      if (!r.ok) return;
      const d = r.value;
      expect(d.dof).toBe(dof);
      expect(d.failure).toBeNull();
      expect(d.measured.upCrossings).toBeGreaterThanOrEqual(5);
      expectRel(d.measured.period!, d.theory!.dampedPeriod, 0.005, 0, `${dof} period`);
      expectRel(d.measured.dampingRatio!, d.theory!.zeta, 0.05, 0, `${dof} zeta`);
      expect(d.theory!.zeta).toBeGreaterThan(0.005);
    });
  }

  it('model bem: the theory takes A and B of the radiation memory at the mode\'s own frequency, and says so', () => {
    for (const preset of ['free-heave', 'free-roll', 'free-pitch'] as const) {
      const r = runDecayAnalysis({ ...presetScenario(preset), hydrodynamics: { model: 'bem' } });
      expect(r.ok).toBe(true);
      if (!r.ok) return;
      const d = r.value;
      expect(d.theoryBasis).toBe('A and B of the radiation memory at omega_n (iterated)');
      const infinite = modeOf(d.modes, d.dof)!; // A_inf and no memory: what the theory was before
      const sim = d.measured.period!;
      // Strongly damped heave and pitch: A and B at a real frequency are an approximation of the
      // memory's complex root, but much closer than A_inf alone (which misses B entirely).
      expect(Math.abs(sim - d.theory!.dampedPeriod)).toBeLessThan(Math.abs(sim - infinite.dampedPeriod) + 1e-3 * sim);
      expect(Math.abs(d.measured.dampingRatio! - d.theory!.zeta)).toBeLessThan(Math.abs(d.measured.dampingRatio! - infinite.zeta) + 1e-3);
      if (d.dof === 'roll') expectRel(sim, d.theory!.dampedPeriod, 0.005, 0, 'bem roll period');
    }
    const cf = runDecayAnalysis({ ...presetScenario('free-heave'), hydrodynamics: { model: 'closed-form' } });
    expect(cf.ok && cf.value.theoryBasis).toBe('constant A and B');
  });

  it('reports progress and honours an explicit DOF and duration', () => {
    const fractions: number[] = [];
    const r = runDecayAnalysis(presetScenario('free-roll'), { dof: 'roll', duration: 20, onProgress: (x) => fractions.push(x) });
    expect(r.ok).toBe(true);
    if (r.ok) expect(r.value.t.at(-1)).toBe(20);
    expect(fractions.at(-1)).toBe(1);
    expect(fractions.every((x, i) => i === 0 || x > fractions[i - 1])).toBe(true);
  });

  it('an invalid scenario comes back as issues, not an exception', () => {
    const r = runDecayAnalysis({ initial: { roll_deg: 99 } });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.issues[0].path).toBe('initial.roll_deg');
  });
});

describe('dampedModes', () => {
  const built = (s: Record<string, unknown>) => {
    const r = prepareScenario(s);
    if (!r.ok) throw new Error(r.issues[0].message);
    return r.value.built;
  };
  it('undamped: natural periods equal the generalized eigenproblem (naturalPeriods)', () => {
    const model = built({ damping: { cd_linear_m_s: 0, b44_N_m_s: 0, b55_N_m_s: 0, b66_N_m_s: 0 } }).simulation.model;
    const modes = dampedModes(linearSystem(model));
    const T = naturalPeriods(model);
    expectRel(modeOf(modes, 'heave')!.undampedPeriod, T.heave!, 1e-9);
    expectRel(modeOf(modes, 'roll')!.undampedPeriod, T.roll!, 1e-9);
    expectRel(modeOf(modes, 'pitch')!.undampedPeriod, T.pitch!, 1e-9);
    for (const m of modes) expect(Math.abs(m.zeta)).toBeLessThan(1e-9);
  });
  it('heave (decoupled) has exactly zeta = D33 / (2 sqrt(C33 M33))', () => {
    const model = built({ damping: { cd_linear_m_s: 1 } }).simulation.model;
    const h = modeOf(dampedModes(linearSystem(model)), 'heave')!;
    expectRel(h.zeta, h.zetaDecoupled, 1e-9);
    expectRel(h.omegaD, h.omegaN * Math.sqrt(1 - h.zeta ** 2), 1e-9);
  });
  it('a moored barge has surge, sway and yaw modes from the mooring stiffness', () => {
    const b = built({ mooring: { enabled: true }, simulation: { start_from_equilibrium: true } });
    const modes = dampedModes(linearSystem(b.simulation.model, b.equilibrium!));
    const surge = modeOf(modes, 'surge');
    expect(surge).not.toBeNull();
    expect(surge!.undampedPeriod).toBeGreaterThan(20);
    expect(modeOf(modes, 'sway')).not.toBeNull();
    expect(modeOf(modes, 'yaw')).not.toBeNull();
  });
});

describe('a decay runs in calm water', () => {
  it('the scenario\'s sea is switched off, said so: the same record as the scenario without waves, period and damping of the free mode', () => {
    const wavy: Record<string, unknown> = { ...presetScenario('beam-sea'), initial: { roll_deg: 5 } };
    const r = runDecayAnalysis(wavy, { dof: 'roll', duration: 40 });
    const calm = runDecayAnalysis({ ...wavy, sea: { ...(wavy.sea as object), type: 'none' } }, { dof: 'roll', duration: 40 });
    expect(r.ok && calm.ok).toBe(true);
    if (!r.ok || !calm.ok) return;
    expect(Array.from(r.value.y)).toEqual(Array.from(calm.value.y));
    expect(r.value.warnings.find((w) => w.startsWith('decay.calm_water'))).toMatch(/sea\.type = "regular" is switched off/);
    expect(calm.value.warnings.some((w) => w.startsWith('decay.calm_water'))).toBe(false);
    // The free roll mode, not the 6 s wave: period and damping ratio close to the linear theory.
    expectRel(r.value.measured.period!, r.value.theory!.dampedPeriod, 0.005);
    expectRel(r.value.measured.dampingRatio!, r.value.theory!.zeta, 0.05);
  });
});
