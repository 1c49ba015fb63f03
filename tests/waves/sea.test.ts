import { describe, expect, it } from 'vitest';
import { irregularSea, regularSea } from '../../src/physics/waves/sea';
import { jonswapSpectrum, spectralMoment } from '../../src/physics/waves/spectra';
import { waveNumber } from '../../src/physics/waves/dispersion';
import { expectRel } from './helpers';

const g = 9.81;

describe('regular sea', () => {
  it('derives wavelength from period (and period from wavelength), finite depth', () => {
    const s1 = regularSea({ amplitude_m: 1, period_s: 8, direction_deg: 0, depth_m: Infinity, ramp_s: 0 });
    expectRel(s1.characteristics.wavelength_m, (g * 64) / (2 * Math.PI), 1e-13);
    expectRel(s1.derived.wavelength_m, s1.characteristics.wavelength_m, 0);
    const s2 = regularSea({ amplitude_m: 1, wavelength_m: 60, direction_deg: 0, depth_m: 10, ramp_s: 0 });
    const T = s2.derived.period_s;
    expectRel(waveNumber((2 * Math.PI) / T, 10, g), (2 * Math.PI) / 60, 1e-12);
    expect(() => regularSea({ amplitude_m: 1, period_s: 8, wavelength_m: 100, direction_deg: 0, depth_m: Infinity })).toThrow(RangeError);
    expect(() => regularSea({ amplitude_m: 1, direction_deg: 0, depth_m: Infinity })).toThrow(RangeError);
  });

  it('elevation: a cos(wt + phi) at the origin; travels TOWARDS direction_deg (90 = east, +y)', () => {
    const s = regularSea({ amplitude_m: 0.7, period_s: 6, direction_deg: 90, phase_deg: 30, depth_m: Infinity, ramp_s: 0 });
    const w = (2 * Math.PI) / 6;
    const c = w / s.k[0];
    for (const t of [0.3, 2.1, 17]) {
      expectRel(s.elevation(0, 0, t), 0.7 * Math.cos(w * t + Math.PI / 6), 1e-12, 1e-14);
      // the pattern at y = 10 m east is the origin's pattern delayed by 10/c; x (north) does not matter
      expectRel(s.elevation(5, 10, t + 10 / c), s.elevation(0, 0, t), 1e-9, 1e-12);
    }
  });

  it('ramp starts at 0, is smooth and monotone, reaches 1 at ramp_s; 0 s ramp is 1 from t = 0', () => {
    const s = regularSea({ amplitude_m: 1, period_s: 6, direction_deg: 0, depth_m: Infinity, ramp_s: 12 });
    expect(s.ramp(0)).toBe(0);
    expect(s.ramp(-1)).toBe(0);
    expect(s.elevation(0, 0, 0)).toBe(0);
    expectRel(s.ramp(6), 0.5, 1e-15);
    expect(s.ramp(12)).toBe(1);
    expect(s.ramp(100)).toBe(1);
    let prev = 0;
    for (let t = 0; t <= 12; t += 0.1) {
      const r = s.ramp(t);
      expect(r).toBeGreaterThanOrEqual(prev);
      prev = r;
    }
    expect(s.ramp(1e-3)).toBeLessThan(1e-7); // zero slope at start
    const s0 = regularSea({ amplitude_m: 1, period_s: 6, direction_deg: 0, depth_m: Infinity, ramp_s: 0 });
    expect(s0.ramp(0)).toBe(1);
  });

  it('surfaceGrid heights equal elevation(); normals are unit, upward (NED -z) and match finite differences', () => {
    const s = irregularSea({ spectrum: 'jonswap', hs_m: 2, tp_s: 7, direction_deg: 40, components: 20, seed: 3, depth_m: 30, ramp_s: 5 });
    const nx = 5;
    const ny = 4;
    const hgt = new Float32Array(nx * ny);
    const nrm = new Float64Array(3 * nx * ny);
    const t = 9.3;
    s.surfaceGrid(t, -10, 5, 3, 2.5, nx, ny, hgt, nrm);
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        const v = j * nx + i;
        const x = -10 + 3 * i;
        const y = 5 + 2.5 * j;
        expectRel(hgt[v], s.elevation(x, y, t), 1e-6, 1e-6);
        const e = 1e-4;
        const zx = (s.elevation(x + e, y, t) - s.elevation(x - e, y, t)) / (2 * e);
        const zy = (s.elevation(x, y + e, t) - s.elevation(x, y - e, t)) / (2 * e);
        const n = Math.hypot(zx, zy, 1);
        expect(Math.abs(nrm[3 * v] + zx / n)).toBeLessThan(1e-6);
        expect(Math.abs(nrm[3 * v + 1] + zy / n)).toBeLessThan(1e-6);
        expect(nrm[3 * v + 2]).toBeLessThan(0);
        expectRel(Math.hypot(nrm[3 * v], nrm[3 * v + 1], nrm[3 * v + 2]), 1, 1e-12);
      }
    }
    const pk = new Float32Array(6 * 8);
    expect(s.packForShader(pk, 8)).toBe(8);
  });
});

describe('irregular sea synthesis', () => {
  it('an Hs whose square underflows (1e-200 m, valid) keeps Hs = 1 m\'s frequencies and a calm, finite run', async () => {
    const base = { spectrum: 'jonswap' as const, tp_s: 8, gamma: 3.3, components: 50, seed: 3, direction_deg: 180, depth_m: Infinity };
    const tiny = irregularSea({ ...base, hs_m: 1e-200 }), unit = irregularSea({ ...base, hs_m: 1 });
    // (Before: the equal-energy edges came out 0/0 = NaN and the run stopped at t = 0.)
    for (let i = 0; i < 50; i++) {
      expect(Number.isFinite(tiny.omega[i]), `omega ${i}`).toBe(true);
      expect(Math.abs(tiny.omega[i] - unit.omega[i])).toBeLessThanOrEqual(1e-12 * unit.omega[i]);
      expect(tiny.amplitude[i]).toBe(1e-200 / Math.sqrt(8 * 50));
    }
    const { prepareScenario } = await import('../../src/physics/system/run.ts');
    const p = prepareScenario({ sea: { type: 'jonswap', irregular: { hs_m: 1e-200, tp_s: 8 } }, initial: { roll_deg: 2 } });
    if (!p.ok) throw new Error(JSON.stringify(p.issues));
    const sim = p.value.built.simulation;
    let finite = true;
    expect(sim.advance(20, (row) => { for (const v of row) if (!Number.isFinite(v)) finite = false; })).toBe(true);
    expect(sim.failure).toBeNull();
    expect(finite).toBe(true);
  });


  const base = { spectrum: 'jonswap' as const, hs_m: 2.5, tp_s: 8, gamma: 3.3, direction_deg: 180, depth_m: Infinity, ramp_s: 0 };

  it('zeroth moment sum a_i^2/2 = Hs^2/16; synthesized distribution follows the spectrum', () => {
    const s = irregularSea({ ...base, components: 200, seed: 11 });
    let m0 = 0;
    let m1 = 0;
    for (let i = 0; i < s.n; i++) {
      m0 += (s.amplitude[i] * s.amplitude[i]) / 2;
      m1 += (s.amplitude[i] * s.amplitude[i] * s.omega[i]) / 2;
    }
    expectRel(m0, (base.hs_m * base.hs_m) / 16, 1e-12);
    // first moment / mean frequency vs the target spectrum (normalised) over the synthesis range
    const S = (w: number) => jonswapSpectrum(w, base.hs_m, base.tp_s, 3.3);
    const lo = s.derived.omega_lo_rad_s;
    const hi = s.derived.omega_hi_rad_s;
    const mean = spectralMoment(S, 1, lo, hi) / spectralMoment(S, 0, lo, hi);
    expectRel(m1 / m0, mean, 3e-3);
    // frequencies distinct, sorted by bin, and not equally spaced (no repetition period)
    const d = [];
    for (let i = 1; i < s.n; i++) {
      expect(s.omega[i]).toBeGreaterThan(s.omega[i - 1] - 1e-12);
      d.push(s.omega[i] - s.omega[i - 1]);
    }
    expect(Math.max(...d) / Math.min(...d)).toBeGreaterThan(10);
  });

  it('a long record has 4 sigma = Hs within its statistical tolerance', () => {
    const s = irregularSea({ ...base, components: 200, seed: 5 });
    const D = 3 * 3600;
    const dt = 0.5;
    let sum = 0;
    let sum2 = 0;
    const n = D / dt;
    for (let j = 0; j < n; j++) {
      const z = s.elevation(0, 0, j * dt);
      sum += z;
      sum2 += z * z;
    }
    const varz = sum2 / n - (sum / n) ** 2;
    // Gaussian-process standard error of the variance estimate: Var(s^2)/m0^2 = 2 pi int S^2 dw / (D m0^2)
    const S = (w: number) => jonswapSpectrum(w, base.hs_m, base.tp_s, 3.3);
    const m0 = (base.hs_m * base.hs_m) / 16;
    const relSeVar = Math.sqrt((2 * Math.PI * spectralMoment((w) => S(w) * S(w), 0, 0.3, 4)) / (D * m0 * m0));
    const relSeSigma = relSeVar / 2; // ~1.3 % here
    expectRel(4 * Math.sqrt(varz), base.hs_m, 4 * relSeSigma);
  });

  it('same seed: bit-identical components and record; different seed: different', () => {
    const a = irregularSea({ ...base, seed: 123, components: 50 });
    const b = irregularSea({ ...base, seed: 123, components: 50 });
    const c = irregularSea({ ...base, seed: 124, components: 50 });
    expect(Array.from(a.omega)).toEqual(Array.from(b.omega));
    expect(Array.from(a.phase)).toEqual(Array.from(b.phase));
    for (const t of [0, 1.7, 400.25]) {
      expect(Object.is(a.elevation(3, -4, t), b.elevation(3, -4, t))).toBe(true);
    }
    expect(Array.from(a.phase)).not.toEqual(Array.from(c.phase));
    expect(a.elevation(0, 0, 50)).not.toBe(c.elevation(0, 0, 50));
  });

  it('PM equals JONSWAP with gamma = 1 (same seed)', () => {
    const p = irregularSea({ ...base, spectrum: 'pm', seed: 9, components: 40 });
    const j = irregularSea({ ...base, gamma: 1, seed: 9, components: 40 });
    expect(Array.from(p.omega)).toEqual(Array.from(j.omega));
    expect(p.elevation(1, 2, 33)).toBe(j.elevation(1, 2, 33));
  });

  it('cos^n spreading keeps the frequencies/phases and spreads directions around the mean', () => {
    const lc = irregularSea({ ...base, seed: 2, components: 400 });
    const sp = irregularSea({ ...base, seed: 2, components: 400, spreading_n: 4 });
    expect(Array.from(sp.phase)).toEqual(Array.from(lc.phase));
    const mean = Math.PI;
    let s1 = 0;
    let s2 = 0;
    for (let i = 0; i < sp.n; i++) {
      const d = sp.direction[i] - mean;
      expect(Math.abs(d)).toBeLessThanOrEqual(Math.PI / 2 + 1e-12);
      s1 += d;
      s2 += d * d;
    }
    // cos^4 on [-pi/2, pi/2]: mean 0, std 0.4444 rad (numerical quadrature); sample std error ~3.5 % for N = 400
    const std = Math.sqrt(s2 / sp.n - (s1 / sp.n) ** 2);
    expect(Math.abs(s1 / sp.n)).toBeLessThan(0.06);
    expectRel(std, 0.4444, 0.1);
  });
});

describe('the elevation of output rows (Sea.originElevationInto)', () => {
  const make = () => irregularSea({ spectrum: 'jonswap', hs_m: 2, tp_s: 8, gamma: 3.3, direction_deg: 180, components: 200, seed: 1, depth_m: 40, ramp_s: 30 });
  type S = ReturnType<typeof make>;
  const direct = (s: S, t: number) => { const o = new Float64Array(2); s.rampAndElevationInto(o, 0, 0, 0, Float64Array.of(t)); return o[1]; };
  const row = (s: S, t: number) => { const o = new Float64Array(2); s.originElevationInto(o, 0, Float64Array.of(t)); return o[1]; };
  const gridTime = (k: number, t0: number, dt: number) => Math.round((t0 + k * dt) * 1e9) / 1e9;

  it('on the default 0.05 s grid over 600 s: within 1e-12 of the amplitude sum of the direct sum, bit-identical at whole seconds', () => {
    const s = make();
    s.setOutputGrid(0, 0.05);
    const scale = s.amplitude.reduce((a, b) => a + b, 0);
    let worst = 0;
    for (let k = 0; k <= 12000; k++) {
      const t = gridTime(k, 0, 0.05), a = row(s, t), b = direct(s, t);
      if (k % 20 === 0) expect(a).toBe(b);
      worst = Math.max(worst, Math.abs(a - b) / scale);
    }
    expect(worst).toBeLessThan(1e-12);
    expect(worst).toBeGreaterThan(0); // the rotation is in use
  });

  it('is a function of the time alone: any output interval, any order, other times in between, with or without the table', () => {
    const fine = make(), coarse = make(), none = make(), shuffledSea = make();
    fine.setOutputGrid(0, 0.01); coarse.setOutputGrid(0, 0.5); shuffledSea.setOutputGrid(0, 0.05);
    const ks = Array.from({ length: 241 }, (_, i) => i); // 0 .. 120 s every 0.5 s
    const atCoarse = ks.map((k) => row(coarse, gridTime(k, 0, 0.5)));
    expect(ks.map((k) => row(fine, gridTime(50 * k, 0, 0.01)))).toEqual(atCoarse);
    expect(ks.map((k) => row(none, gridTime(k, 0, 0.5)))).toEqual(atCoarse);
    const order = [...ks].sort((p, q) => ((p * 7919) % 241) - ((q * 7919) % 241));
    const got = new Map<number, number>();
    for (const k of order) { row(shuffledSea, 3.14159 + k * 1e-3); got.set(k, row(shuffledSea, gridTime(k, 0, 0.5))); }
    expect(ks.map((k) => got.get(k))).toEqual(atCoarse);
  });

  it('at any time, on or off a grid, it agrees with the direct sum to 1e-12 of the amplitude sum', () => {
    const s = make();
    s.setOutputGrid(0, 1 / 60);
    const scale = s.amplitude.reduce((a, b) => a + b, 0);
    for (let k = 0; k < 3000; k++) {
      const t = k === 0 ? 0 : 600 * ((k * 0.6180339887498949) % 1);
      expect(Math.abs(row(s, t) - direct(s, t)) / scale).toBeLessThan(1e-12);
    }
    expect(row(s, -1)).toBe(0);
  });
});
