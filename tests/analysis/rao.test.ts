/**
 * RAOs: the time-domain simulator (regular wave, ramp, settle, least-squares fit) against the
 * frequency-domain solution of the same linear model, at a few frequencies in head and beam seas.
 * Tolerance: 2 % in amplitude and 2 deg in phase for every DOF that responds (> 1e-3 m/m or
 * 0.01 deg/m). The full sweep is `npm run validate` (docs/validation.md).
 */
import { describe, expect, it } from 'vitest';
import { amplitudePhase, raoAgreement, raoCsvHeader, raoCsvRow, raoScenario, raoSweep, runRaoCase } from '../../src/physics/analysis/rao.ts';
import { bemExcitationNed, bemRaos, type BemData } from '../../src/physics/analysis/bem.ts';
import { linearSystem } from '../../src/physics/analysis/linearModes.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { readReference } from '../helpers/reference.ts';

const BASE = { damping: { roll_damping_ratio: 0.05 } };
const floorOf = (j: number) => (j >= 3 ? 0.01 * Math.PI / 180 : 1e-3);

describe('RAO: time domain against the frequency domain of the same model', () => {
  for (const model of ['bem', 'closed-form'] as const) for (const [heading, omega, dofs] of [[180, 0.5, [0, 2, 4]], [180, 1.1, [0, 2, 4]], [90, 0.8, [1, 2, 3]], [90, 1.3, [1, 2, 3]]] as const) {
    it(`${model}: heading ${heading} deg, omega ${omega} rad/s: within 2 % and 2 deg`, () => {
      const r = runRaoCase({ ...BASE, hydrodynamics: { model } }, heading, omega);
      expect(r.ok).toBe(true);
      if (!r.ok) return;
      const v = r.value;
      expect(v.failure).toBeNull();
      expect(Math.abs(v.elevationAmplitude - v.amplitude)).toBeLessThan(1e-9 * v.amplitude);
      expect(Math.abs(v.elevationPhase)).toBeLessThan(1e-9);
      expect(v.windowStart).toBeGreaterThan(v.rampEnd);
      expect(v.convergence).toBeLessThan(0.01);
      for (const j of dofs) {
        const g = raoAgreement(v, j, floorOf(j));
        expect(g, `DOF ${j} responds`).not.toBeNull();
        expect(Math.abs(g!.amplitudeError), `DOF ${j} amplitude`).toBeLessThan(0.02);
        expect(Math.abs(g!.phaseErrorDeg), `DOF ${j} phase`).toBeLessThan(2);
      }
      // Symmetry: no sway/roll/yaw in head seas, no surge/pitch in beam seas.
      for (const j of heading === 180 ? [1, 3, 5] : [0, 4]) expect(amplitudePhase(v.frequencyDomain, j).amplitude).toBeLessThan(1e-9);
    });
  }

  // bem in deep water, the built-in database's depth: in the default 40 m this wave feels the
  // bottom (kh = 0.65), which the deep-water excitation does not know (warning hydro.depth_mismatch).
  for (const [model, environment] of [['closed-form', {}], ['bem', { water_depth_m: 10000 }]] as const) it(`long waves (${model}): heave follows the surface (RAO -> -1, z down) and pitch the wave slope`, () => {
    const r = runRaoCase({ ...BASE, hydrodynamics: { model }, environment }, 180, 0.3);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const h = amplitudePhase(r.value.timeDomain, 2);
    expect(h.amplitude).toBeGreaterThan(0.95);
    expect(Math.abs(Math.abs(h.phaseDeg) - 180)).toBeLessThan(5);
    const k = 2 * Math.PI / r.value.wavelength;
    const p = amplitudePhase(r.value.timeDomain, 4);
    expect(Math.abs(p.amplitude / (k * 180 / Math.PI) - 1)).toBeLessThan(0.1);
    expect(Math.abs(p.phaseDeg - 90)).toBeLessThan(5); // bow-up angle = d zeta/dx for zeta = a cos(wt + kx)
  });

  it('each case is its own scenario: regular wave at the case frequency, radiation at the wave frequency, linearising settings', () => {
    const s = raoScenario({ initial: { roll_deg: 5 }, damping: { quadratic_cd: 1 } }, 90, 1.0) as Record<string, Record<string, unknown>>;
    expect(s.initial).toBeUndefined();
    expect(s.sea.type).toBe('regular');
    expect(s.sea.direction_deg).toBe(90);
    expect((s.sea.regular as Record<string, number>).period_s).toBeCloseTo(2 * Math.PI, 12);
    expect((s.sea.loads as Record<string, string>).radiation_frequency).toBe('wave');
    expect(s.damping.quadratic_cd).toBe(0);
    expect(s.restoring.model).toBe('linear-consistent');
    expect(prepareScenario(s).ok).toBe(true);
  });

  it('a sweep reports progress and gives CSV rows with the documented columns', () => {
    const seen: number[] = [];
    const r = raoSweep(BASE, 180, [1.2, 1.6], { windowCycles: 4 }, (p) => seen.push(p.done / p.total));
    expect(r.ok).toBe(true);
    expect(seen).toEqual([0.5, 1]);
    if (!r.ok) return;
    const header = raoCsvHeader();
    expect(header.slice(0, 4)).toEqual(['omega_rad_s', 'period_s', 'wavelength_m', 'heading_deg']);
    expect(header).toContain('heave_td_amp_m_per_m');
    expect(header).toContain('roll_fd_phase_deg');
    expect(raoCsvRow(r.value[0])).toHaveLength(header.length);
  });
});

describe('RAO from the BEM data (frame conversion in code)', () => {
  const bem = readReference<BemData & { ship: { KG_m_assumed: number; radii_of_gyration_m_about_G: number[] } }>('barge_bem.json');
  const r = bem.ship.radii_of_gyration_m_about_G;
  const p = prepareScenario({ vessel: { kg_m: bem.ship.KG_m_assumed, r44_m: r[0], r55_m: r[1], r66_m: r[2], free_surface: false } });
  if (!p.ok) throw new Error('scenario');
  const model = p.value.built.simulation.model;
  const body = { M_RB: model.M_RB, C: linearSystem(model).C, D: model.D_L };

  it('long head waves: BEM heave RAO -> -1 (z down) and pitch -> +i k, in NED', () => {
    const b = bemRaos(bem, 180, body);
    const h = amplitudePhase(b.rao[0], 2);
    expect(h.amplitude).toBeGreaterThan(0.95);
    expect(Math.abs(Math.abs(h.phaseDeg) - 180)).toBeLessThan(5);
    const p5 = amplitudePhase(b.rao[0], 4);
    expect(Math.abs(p5.phaseDeg - 90)).toBeLessThan(5);
  });
  it('our beam heading 90 (towards starboard) mirrors the file\'s 90 (towards port): same heave, opposite-signed sway force', () => {
    const ours = bemExcitationNed(bem, 90, 3)!;
    const file = bem.bem.excitation['90'];
    const ph = (d: string) => file[d].phase_deg[3] * Math.PI / 180;
    expect(ours.re[2]).toBeCloseTo(-file.Heave.amp[3] * Math.cos(ph('Heave')), 6);
    // Sway: frame sign -1 times mirror sign -1: the file's value unchanged.
    expect(ours.im[1]).toBeCloseTo(file.Sway.amp[3] * Math.sin(ph('Sway')), 6);
    expect(bemExcitationNed(bem, 45, 3)).toBeNull();
  });
});
