import { describe, expect, it } from 'vitest';
import { STATE_SIZE } from '../../src/physics/body/forceModel';
import { BoxBargeClosedForm } from '../../src/physics/waves/boxBargeClosedForm';
import { calmSea, irregularSea, regularSea, Sea } from '../../src/physics/waves/sea';
import { WAVE_CHANNELS, WaveLoadModel, radiationCoefficientsFor, radiationFrequency, waveValidityWarnings } from '../../src/physics/waves/waveLoads';
import { SHIP, expectRel } from './helpers';

const D2R = Math.PI / 180;

function state(x: number, y: number, psiDeg: number): Float64Array {
  const s = new Float64Array(STATE_SIZE);
  s[6] = x;
  s[7] = y;
  s[11] = psiDeg * D2R;
  return s;
}

function loads(m: WaveLoadModel, t: number, x: Float64Array): Float64Array {
  const o = new Float64Array(6);
  m.computeLoads(o, t, x);
  return o;
}

describe('WaveLoadModel', () => {
  it('single component: tau_j = a Re{X_j(beta) e^{i theta}} with beta = psi_w - psi and theta at the vessel position', () => {
    const sea = regularSea({ amplitude_m: 0.8, period_s: 6.5, direction_deg: 200, phase_deg: 40, depth_m: 25, ramp_s: 0 });
    const m = new WaveLoadModel(sea, SHIP, { c3d: 0.5 });
    const cf = new BoxBargeClosedForm({ ...SHIP, depth: 25 }, { c3d: 0.5 });
    const re = new Float64Array(6);
    const im = new Float64Array(6);
    for (const [x, y, psi, t] of [[0, 0, 0, 3], [30, -12, 35, 7.7], [-100, 50, -120, 41]]) {
      const beta = (200 - psi) * D2R;
      cf.excitation(sea.omega[0], sea.k[0], beta, 0, re, im);
      const th = sea.omega[0] * t - sea.k[0] * (x * Math.cos(200 * D2R) + y * Math.sin(200 * D2R)) + 40 * D2R;
      const got = loads(m, t, state(x, y, psi));
      for (let j = 0; j < 6; j++) {
        const want = 0.8 * (re[j] * Math.cos(th) - im[j] * Math.sin(th));
        const scale = 0.8 * Math.hypot(re[j], im[j]) + 1e-6 * 0.8 * Math.hypot(...re, ...im);
        expect(Math.abs(got[j] - want)).toBeLessThanOrEqual(1e-9 * scale + 1e-6);
      }
    }
  });

  it('is rotation invariant: same relative heading and same local wave phase give the same body loads', () => {
    const a = new WaveLoadModel(regularSea({ amplitude_m: 1, period_s: 7, direction_deg: 180, depth_m: Infinity, ramp_s: 0 }), SHIP);
    const b = new WaveLoadModel(regularSea({ amplitude_m: 1, period_s: 7, direction_deg: 90, depth_m: Infinity, ramp_s: 0 }), SHIP);
    const la = loads(a, 5, state(0, 0, 0)); // heading north, waves towards south: head seas
    const lb = loads(b, 5, state(0, 0, -90)); // heading west, waves towards east: head seas
    for (let j = 0; j < 6; j++) expect(Math.abs(la[j] - lb[j])).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(la[j])));
    expect(Math.abs(la[2])).toBeGreaterThan(1e5);
  });

  it('uses the current position: moving by one wavelength along the wave direction changes nothing', () => {
    const sea = regularSea({ amplitude_m: 1, period_s: 7, direction_deg: 60, depth_m: Infinity, ramp_s: 0 });
    const m = new WaveLoadModel(sea, SHIP);
    const lam = sea.characteristics.wavelength_m;
    const l0 = loads(m, 3, state(0, 0, 10));
    const l1 = loads(m, 3, state(lam * Math.cos(60 * D2R), lam * Math.sin(60 * D2R), 10));
    const lq = loads(m, 3, state((lam / 4) * Math.cos(60 * D2R), (lam / 4) * Math.sin(60 * D2R), 10));
    for (let j = 0; j < 6; j++) expect(Math.abs(l1[j] - l0[j])).toBeLessThanOrEqual(1e-7 * (1 + Math.abs(l0[j])));
    expect(Math.abs(lq[2] - l0[2])).toBeGreaterThan(1e4);
  });

  it('superposition: loads of a two-component sea are the sum of the single-component loads', () => {
    const s1 = regularSea({ amplitude_m: 0.5, period_s: 5, direction_deg: 30, phase_deg: 10, depth_m: 40, ramp_s: 0 });
    const s2 = regularSea({ amplitude_m: 0.3, period_s: 9, direction_deg: 110, phase_deg: -70, depth_m: 40, ramp_s: 0 });
    const both = new Sea({
      kind: 'irregular',
      amplitude: Float64Array.of(0.5, 0.3),
      omega: Float64Array.of(s1.omega[0], s2.omega[0]),
      direction: Float64Array.of(s1.direction[0], s2.direction[0]),
      phase: Float64Array.of(s1.phase[0], s2.phase[0]),
      depth: 40,
      rampDuration: 0,
      characteristics: s1.characteristics,
    });
    const x = state(12, -7, 25);
    const l1 = loads(new WaveLoadModel(s1, SHIP), 4.2, x);
    const l2 = loads(new WaveLoadModel(s2, SHIP), 4.2, x);
    const lb = loads(new WaveLoadModel(both, SHIP), 4.2, x);
    for (let j = 0; j < 6; j++) expect(Math.abs(lb[j] - l1[j] - l2[j])).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(lb[j])));
  });

  it('ramp multiplies the loads (0 at t = 0); addLoads adds; channels carry elevation at the earth origin and the loads', () => {
    const sea = regularSea({ amplitude_m: 1, period_s: 6, direction_deg: 180, depth_m: Infinity, ramp_s: 10 });
    const m = new WaveLoadModel(sea, SHIP);
    const x = state(50, 3, 5);
    expect(Array.from(loads(m, 0, x))).toEqual([0, 0, 0, 0, 0, 0]);
    const free = new WaveLoadModel(regularSea({ amplitude_m: 1, period_s: 6, direction_deg: 180, depth_m: Infinity, ramp_s: 0 }), SHIP);
    const t = 4;
    const lr = loads(m, t, x);
    const lf = loads(free, t, x);
    for (let j = 0; j < 6; j++) expectRel(lr[j], sea.ramp(t) * lf[j], 1e-12, 1e-9);
    const tau = Float64Array.of(1, 2, 3, 4, 5, 6);
    m.addLoads(tau, Float64Array.of(t), x);
    for (let j = 0; j < 6; j++) expectRel(tau[j], j + 1 + lr[j], 1e-12, 1e-9);
    expect(m.channels).toEqual([...WAVE_CHANNELS]);
    const out = new Float64Array(10);
    m.sampleChannels(out, 2, t, x);
    expect(out[2]).toBe(sea.elevation(0, 0, t));
    // The row's loads come from the row form (RowPhases): the same to rounding (tests/waves/rowPhases.test.ts).
    const scale = Math.max(...Array.from(lr, Math.abs));
    for (let j = 0; j < 6; j++) expect(Math.abs(out[3 + j] - lr[j])).toBeLessThanOrEqual(1e-13 * scale);
    expect(m.id).toBe('wave');
  });

  it('FK horizontal loads can be switched off; calm sea gives zero', () => {
    const sea = regularSea({ amplitude_m: 1, period_s: 6, direction_deg: 135, depth_m: Infinity, ramp_s: 0 });
    const off = loads(new WaveLoadModel(sea, SHIP, { includeFkHorizontal: false }), 2, state(0, 0, 0));
    const on = loads(new WaveLoadModel(sea, SHIP), 2, state(0, 0, 0));
    expect([off[0], off[1], off[5]]).toEqual([0, 0, 0]);
    expect(Math.abs(on[0]) + Math.abs(on[1]) + Math.abs(on[5])).toBeGreaterThan(1e4);
    expect(off[2]).toBe(on[2]);
    const c = loads(new WaveLoadModel(calmSea(), SHIP), 2, state(0, 0, 0));
    expect(Array.from(c)).toEqual([0, 0, 0, 0, 0, 0]);
  });

  it('forward speed: U = 0 path equals the general path; U > 0 changes the coefficients', () => {
    const sea = irregularSea({ spectrum: 'jonswap', hs_m: 2, tp_s: 7, direction_deg: 170, components: 30, seed: 4, depth_m: Infinity, ramp_s: 0 });
    const x = state(3, 4, 20);
    const l0 = loads(new WaveLoadModel(sea, SHIP), 11, x);
    const lu = loads(new WaveLoadModel(sea, SHIP, { speed_mps: 1e-12 }), 11, x);
    for (let j = 0; j < 6; j++) expectRel(lu[j], l0[j], 1e-9, 1e-6);
    const l2 = loads(new WaveLoadModel(sea, SHIP, { speed_mps: 2 }), 11, x);
    expect(Math.abs(l2[2] - l0[2])).toBeGreaterThan(1);
  });
});

describe('validity warnings', () => {
  const codes = (sea: Sea, v = SHIP, o = {}) => waveValidityWarnings(sea, v, o).map((w) => w.code);
  it('a benign sea has none', () => {
    expect(codes(regularSea({ amplitude_m: 0.5, period_s: 8, direction_deg: 0, depth_m: Infinity }))).toEqual([]);
    expect(codes(irregularSea({ spectrum: 'jonswap', hs_m: 2, tp_s: 8, direction_deg: 0, depth_m: Infinity, components: 20 }))).toEqual([]);
  });
  it('fire outside validity', () => {
    const deep = (a: number, T: number) => regularSea({ amplitude_m: a, period_s: T, direction_deg: 0, depth_m: Infinity });
    expect(codes(deep(0.5, 8), { L: 42, B: 8, T: 1 })).toContain('wave.roll_fit_range');
    expect(codes(deep(0.5, 8), { L: 42, B: 8, T: 9 })).toContain('wave.roll_fit_range');
    expect(codes(deep(0.2, 3))).toContain('wave.small_body'); // lambda 14 m < 4 B
    const steep = codes(deep(1.8, 6)); // H/lambda = 3.6/56 = 0.064: not steep
    expect(steep).not.toContain('wave.steepness');
    expect(codes(deep(3, 6))).toContain('wave.steepness'); // 6/56 = 0.107
    expect(codes(deep(4.5, 6))).toContain('wave.breaking'); // 9/56 = 0.16
    expect(codes(regularSea({ amplitude_m: 0.3, period_s: 20, direction_deg: 0, depth_m: 6 }))).toContain('wave.shallow');
    expect(codes(regularSea({ amplitude_m: 0.3, period_s: 8, direction_deg: 0, depth_m: 20 }))).toContain('wave.finite_depth');
    expect(codes(regularSea({ amplitude_m: 0.3, period_s: 8, direction_deg: 0, depth_m: 5 }))).toContain('wave.keel_clearance');
    expect(codes(regularSea({ amplitude_m: 0.3, period_s: 8, direction_deg: 0, depth_m: 2 }))).toContain('wave.grounded');
    expect(codes(deep(0.5, 12))).toContain('wave.roll_low_frequency');
    expect(codes(irregularSea({ spectrum: 'jonswap', hs_m: 6, tp_s: 6, direction_deg: 0, depth_m: Infinity, components: 10 }))).toContain('wave.steepness');
    expect(codes(deep(0.5, 8), SHIP, { speed_mps: 2 })).toContain('wave.forward_speed');
    const m = new WaveLoadModel(deep(0.2, 3), SHIP);
    expect(m.warnings.map((w) => w.code)).toContain('wave.small_body');
    expect(m.warnings.every((w) => w.message.length > 20)).toBe(true);
  });
});

describe('radiation coefficient frequency', () => {
  it('regular: wave frequency; irregular: peak; calm or natural: sqrt(g/2T)', () => {
    const reg = regularSea({ amplitude_m: 0.5, period_s: 6, direction_deg: 0, depth_m: Infinity });
    expectRel(radiationFrequency(reg, SHIP), (2 * Math.PI) / 6, 1e-14);
    const irr = irregularSea({ spectrum: 'pm', hs_m: 2, tp_s: 9, direction_deg: 0, depth_m: Infinity, components: 10 });
    expectRel(radiationFrequency(irr, SHIP), (2 * Math.PI) / 9, 1e-14);
    expectRel(radiationFrequency(calmSea(), SHIP), Math.sqrt(9.81 / 6), 1e-14);
    expectRel(radiationFrequency(reg, SHIP, 'natural'), Math.sqrt(9.81 / 6), 1e-14);
    const rc = radiationCoefficientsFor(reg, SHIP);
    const ref = new BoxBargeClosedForm(SHIP, { c3d: 0.5 }).radiation((2 * Math.PI) / 6);
    expect(rc).toEqual(ref);
    expectRel(rc.A33, 1025 * 8 * 3 * 42, 1e-14);
  });
});
