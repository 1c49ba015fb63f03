import { describe, expect, it } from 'vitest';
import { R2_TARGET, MAX_ORDER, cosineTransformKernel, cosineTransformKernels, fitRadiation, fitSummary, fittedAB, pairImpulseResponse } from '../../src/physics/hydro/radiationFit.ts';
import { analyticKernel, syntheticDatabase, SYNTHETIC_KERNELS } from './synthetic.ts';
import { builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';
import { cos, sin } from '../../src/physics/math/detmath.ts';

const db = syntheticDatabase();
const fit = fitRadiation(db);

function column(i: number, j: number, which: 'A' | 'B'): Float64Array {
  return Float64Array.from(db.omega, (_, k) => (which === 'A' ? db.addedMass[k] : db.radiationDamping[k])[i * 6 + j]);
}

describe('state-space fit of the radiation kernel', () => {
  it('fits exactly the pairs that carry memory and skips the negligible ones', () => {
    const fitted = new Set(fit.pairs.map((p) => `${Math.min(p.i, p.j)},${Math.max(p.i, p.j)}`));
    expect([...fitted].sort()).toEqual(Object.keys(SYNTHETIC_KERNELS).sort());
    expect(fit.pairs.length + fit.skipped.length).toBe(36);
    expect(fit.warnings).toEqual([]);
  });

  it('reproduces A(omega) and B(omega): R^2 >= 0.99 and every point within 3 % of the curve\'s range', () => {
    for (const p of fit.pairs) {
      expect(p.order).toBeLessThanOrEqual(MAX_ORDER);
      expect(p.r2A).toBeGreaterThanOrEqual(R2_TARGET);
      expect(p.r2B).toBeGreaterThanOrEqual(R2_TARGET);
      const A = column(p.i, p.j, 'A'), B = column(p.i, p.j, 'B');
      const Ainf = db.addedMassInfinite[p.i * 6 + p.j];
      const rangeA = Math.max(...A) - Math.min(...A), rangeB = Math.max(...B) - Math.min(...B);
      db.omega.forEach((w, k) => {
        const f = fittedAB(p, Ainf, w);
        expect(Math.abs(f.A - A[k]), `A${p.i + 1}${p.j + 1} at ${w}`).toBeLessThanOrEqual(0.03 * rangeA);
        expect(Math.abs(f.B - B[k]), `B${p.i + 1}${p.j + 1} at ${w}`).toBeLessThanOrEqual(0.03 * rangeB);
      });
    }
  });

  it('has only stable poles', () => {
    for (const p of fit.pairs) {
      for (const r of p.realPoles) expect(r).toBeLessThan(0);
      for (const c of p.complexPoles) expect(c.re).toBeLessThan(0);
    }
  });

  it('the cosine transform of B reproduces the analytic kernel (t >= 1 s, truncation at 8 rad/s)', () => {
    for (const key of Object.keys(SYNTHETIC_KERNELS)) {
      const [i, j] = key.split(',').map(Number);
      const B = column(i, j, 'B');
      const peak = Math.max(...Array.from({ length: 300 }, (_, n) => Math.abs(analyticKernel(i, j, n * 0.1))));
      for (let t = 1; t <= 30; t += 0.5) {
        expect(Math.abs(cosineTransformKernel(db.omega, B, t) - analyticKernel(i, j, t)), `K${i + 1}${j + 1}(${t})`).toBeLessThanOrEqual(0.02 * peak);
      }
    }
  });

  it('the kernels of several pairs at once (shared trigonometry) are each segment-by-segment integral, bit for bit', () => {
    // The integral written out segment by segment, each with its own sines and cosines.
    const bySegment = (om: ArrayLike<number>, B: ArrayLike<number>, t: number) => {
      let total = 0;
      for (let k = 0; k < om.length; k++) {
        const lo = k > 0 ? om[k - 1] : 0, hi = om[k], bl = k > 0 ? B[k - 1] : 0, bh = B[k], h = hi - lo;
        if (!(h > 0)) continue;
        if (Math.abs(t * h) < 1e-4) { total += 0.5 * (bl + bh) * h * cos(0.5 * (lo + hi) * t); continue; }
        const slope = (bh - bl) / h;
        total += bl * (sin(hi * t) - sin(lo * t)) / t + slope * ((cos(hi * t) - cos(lo * t)) / (t * t) + ((hi - lo) * sin(hi * t)) / t);
      }
      return (2 / Math.PI) * total;
    };
    const pairs = [[0, 0], [2, 2], [3, 3], [0, 4], [4, 4]].map(([i, j]) => column(i, j, 'B'));
    const out = new Float64Array(pairs.length);
    for (const t of [0, 1e-6, 0.01, 0.37, 1, 7.5, 29.99, 40]) {
      cosineTransformKernels(db.omega, pairs, t, out);
      pairs.forEach((B, q) => {
        expect(Object.is(out[q], bySegment(db.omega, B, t)), `pair ${q} at t = ${t}`).toBe(true);
        expect(Object.is(cosineTransformKernel(db.omega, B, t), out[q])).toBe(true);
      });
    }
  });

  it('its impulse response matches the cosine-transform kernel within 5 % of the kernel peak over 0.5-30 s', () => {
    for (const p of fit.pairs) {
      const B = column(p.i, p.j, 'B');
      const ref = (t: number) => cosineTransformKernel(db.omega, B, t);
      let peak = 0;
      for (let t = 0; t <= 30; t += 0.05) peak = Math.max(peak, Math.abs(ref(t)));
      for (let t = 0.5; t <= 30; t += 0.25) {
        expect(Math.abs(pairImpulseResponse(p, t) - ref(t)), `K${p.i + 1}${p.j + 1}(${t})`).toBeLessThanOrEqual(0.05 * peak);
      }
    }
  });

  it('reports per pair its order and R^2 for hydro-info', () => {
    const s = fitSummary(fit);
    expect(s.pairs.length).toBe(fit.pairs.length);
    expect(s.stateCount).toBe(fit.stateCount);
    for (const p of s.pairs) expect(Object.keys(p).sort()).toEqual(['i', 'j', 'order', 'r2A', 'r2B']);
  });

  it('warns when B has not decayed at the last frequency', () => {
    const short = syntheticDatabase({ omega: Float64Array.from({ length: 20 }, (_, k) => 0.1 + 0.05 * k) });
    expect(fitRadiation(short).warnings.some((w) => w.code === 'hydro.damping_not_decaying')).toBe(true);
  });
});

describe('state-space fit of the built-in barge database (T = 3 m)', () => {
  const bdb = builtinBargeDatabase(3.0);
  const bfit = fitRadiation(bdb);
  const col = (i: number, j: number, which: 'A' | 'B') => Float64Array.from(bdb.omega, (_, k) => (which === 'A' ? bdb.addedMass[k] : bdb.radiationDamping[k])[i * 6 + j]);

  it('every significant pair reaches R^2 >= 0.99 for A and B with stable poles, order <= 10', () => {
    expect(bfit.pairs.length).toBeGreaterThanOrEqual(8);
    for (const p of bfit.pairs) {
      expect(p.order).toBeLessThanOrEqual(MAX_ORDER);
      expect(p.r2A, `A${p.i + 1}${p.j + 1}`).toBeGreaterThanOrEqual(R2_TARGET);
      expect(p.r2B, `B${p.i + 1}${p.j + 1}`).toBeGreaterThanOrEqual(R2_TARGET);
      for (const r of p.realPoles) expect(r).toBeLessThan(0);
      for (const c of p.complexPoles) expect(c.re).toBeLessThan(0);
    }
    expect(bfit.warnings.some((w) => w.code === 'hydro.fit_r2' || w.code === 'hydro.fit_failed')).toBe(false);
  });

  // The fit's own tolerance, over the band of the RAO tests (tests/hydro/rao.test.ts compare the time
  // domain with the frequency domain of these fitted A and B): each point's distance from the
  // database, relative to the pair's range over the whole grid (max |A - A_inf|, max |B|).
  it('over 0.3-2.0 rad/s the fitted A and B lie within 2 % of the range of the database, every pair', () => {
    for (const p of bfit.pairs) {
      const A = col(p.i, p.j, 'A'), B = col(p.i, p.j, 'B'), Ainf = bdb.addedMassInfinite[p.i * 6 + p.j];
      const rangeA = Math.max(...A.map((a) => Math.abs(a - Ainf))), rangeB = Math.max(...B.map(Math.abs));
      const tol = 0.02;
      bdb.omega.forEach((w, k) => {
        if (w < 0.3 - 1e-9 || w > 2.0 + 1e-9) return;
        const f = fittedAB(p, Ainf, w);
        expect(Math.abs(f.A - A[k]), `A${p.i + 1}${p.j + 1} at ${w}`).toBeLessThanOrEqual(tol * rangeA);
        expect(Math.abs(f.B - B[k]), `B${p.i + 1}${p.j + 1} at ${w}`).toBeLessThanOrEqual(tol * rangeB);
      });
    }
  });

  // The data stop at 4 rad/s where B44 is still 13 % of its peak: a transform cut there rings
  // (period 2 pi/4 s, amplitude ~ (2/pi) B(4)/t), so the reference continues above 4 rad/s with
  // the fitted B^ up to 40 rad/s; below 4 rad/s it is the data.
  it('the heave, roll and pitch impulse responses match the cosine-transform kernel within 5 % of its peak over 0.5-30 s', () => {
    for (const p of bfit.pairs.filter((q) => q.i === q.j && [2, 3, 4].includes(q.i))) {
      const Bd = col(p.i, p.j, 'B');
      const Ainf = bdb.addedMassInfinite[p.i * 7];
      const wTail = Array.from({ length: 720 }, (_, k) => 4.05 + 0.05 * k);
      const om = Float64Array.from([...bdb.omega, ...wTail]);
      const B = Float64Array.from([...Bd, ...wTail.map((w) => fittedAB(p, Ainf, w).B)]);
      const ref = (t: number) => cosineTransformKernel(om, B, t);
      let peak = 0;
      for (let t = 0; t <= 30; t += 0.05) peak = Math.max(peak, Math.abs(ref(t)));
      for (let t = 0.5; t <= 30; t += 0.25) {
        expect(Math.abs(pairImpulseResponse(p, t) - ref(t)), `K${p.i + 1}${p.j + 1}(${t})`).toBeLessThanOrEqual(0.05 * peak);
      }
    }
  });
});
