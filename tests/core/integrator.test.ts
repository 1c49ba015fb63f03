/**
 * The hand-written Dormand-Prince 5(4): convergence order, an analytic solution, the Arenstorf
 * orbit, dense output, and failure as data.
 */
import { describe, expect, it } from 'vitest';
import { DormandPrince54, dopri5StableStep } from '../../src/physics/integrator/dopri5.ts';

/** Integrates to tEnd with fixed step h (maxStep = h, loose tolerances so nothing is rejected). */
function fixedStepError(h: number): number {
  // y' = y cos t, y(0) = 1: y = exp(sin t).
  const integ = new DormandPrince54(1, (time, y, dy) => { dy[0] = y[0] * Math.cos(time[0]); }, { rtol: 1, atol: 1, maxStep: h, initialStep: h });
  integ.reset(0, [1]);
  while (integ.t < 2 - 1e-12) {
    const r = integ.step(2);
    expect(r.ok).toBe(true);
  }
  return Math.abs(integ.y[0] - Math.exp(Math.sin(2)));
}

/** |y| after 400 fixed steps h of y' = lambda y (lambda = re + i im as a real 2x2 system), |y0| = 1. */
function linearGrowth(re: number, im: number, h: number): number {
  const integ = new DormandPrince54(2, (_t, y, dy) => { dy[0] = re * y[0] - im * y[1]; dy[1] = im * y[0] + re * y[1]; }, { rtol: 0, atol: 1e100, maxStep: h, initialStep: h });
  integ.reset(0, [1, 0]);
  for (let k = 0; k < 400; k++) expect(integ.step(Infinity).ok).toBe(true);
  return Math.hypot(integ.y[0], integ.y[1]);
}

describe('Dormand-Prince 5(4)', () => {
  it('knows its stability limit: below it y\' = lambda y decays step by step, above it grows', () => {
    // The real-axis interval of DOPRI5 is about [-3.31, 0] (Hairer & Wanner I, Fig. IV.2.1).
    expect(dopri5StableStep(-1, 0)).toBeGreaterThan(3.30);
    expect(dopri5StableStep(-1, 0)).toBeLessThan(3.31);
    // A pole with no damping to speak of, as a fitted radiation kernel has: far less than |z| = 3.3.
    for (const [re, im] of [[-1, 0], [-0.3, 1], [-0.01, 3.9], [-2, 0.5]]) {
      const h = dopri5StableStep(re, im);
      expect(linearGrowth(re, im, 0.98 * h)).toBeLessThan(1);
      expect(linearGrowth(re, im, 1.02 * h)).toBeGreaterThan(1);
    }
    expect(dopri5StableStep(-0.01, 3.9) * 3.9).toBeLessThan(2);
    expect(dopri5StableStep(0.1, 1)).toBe(Infinity);
  });

  it('converges with order close to 5', () => {
    const e1 = fixedStepError(0.2), e2 = fixedStepError(0.1), e3 = fixedStepError(0.05);
    const order1 = Math.log2(e1 / e2), order2 = Math.log2(e2 / e3);
    expect(order1).toBeGreaterThan(4.6);
    expect(order2).toBeGreaterThan(4.6);
    expect(order2).toBeLessThan(5.6);
  });

  it('follows the analytic damped oscillator at the requested tolerance, with dense output on a grid', () => {
    const w0 = 2, zeta = 0.05, wd = w0 * Math.sqrt(1 - zeta * zeta);
    const exact = (t: number) => Math.exp(-zeta * w0 * t) * (Math.cos(wd * t) + (zeta * w0 / wd) * Math.sin(wd * t));
    const integ = new DormandPrince54(2, (_t, y, dy) => { dy[0] = y[1]; dy[1] = -2 * zeta * w0 * y[1] - w0 * w0 * y[0]; }, { rtol: 1e-9, atol: 1e-12 });
    integ.reset(0, [1, 0]);
    const out = new Float64Array(2);
    let maxErr = 0, k = 1;
    while (integ.t < 30) {
      expect(integ.step(30).ok).toBe(true);
      for (; k * 0.01 <= integ.t + 1e-12 && k <= 3000; k++) {
        integ.interpolate(out, k * 0.01);
        maxErr = Math.max(maxErr, Math.abs(out[0] - exact(k * 0.01)));
      }
    }
    expect(k).toBe(3001);
    expect(maxErr).toBeLessThan(1e-7);
    expect(Math.abs(integ.y[0] - exact(30))).toBeLessThan(1e-8);
  });

  it('closes the Arenstorf orbit after its period (Hairer, Norsett & Wanner, I, Sec. II.0)', () => {
    const mu = 0.012277471, mup = 1 - mu;
    const period = 17.06521656015796;
    const f = (_time: Float64Array, y: Float64Array, dy: Float64Array) => {
      const d1 = ((y[0] + mu) ** 2 + y[1] ** 2) ** 1.5;
      const d2 = ((y[0] - mup) ** 2 + y[1] ** 2) ** 1.5;
      dy[0] = y[2]; dy[1] = y[3];
      dy[2] = y[0] + 2 * y[3] - mup * (y[0] + mu) / d1 - mu * (y[0] - mup) / d2;
      dy[3] = y[1] - 2 * y[2] - mup * y[1] / d1 - mu * y[1] / d2;
    };
    const y0 = [0.994, 0, 0, -2.001585106379082];
    const integ = new DormandPrince54(4, f, { rtol: 1e-10, atol: 1e-10 });
    integ.reset(0, y0);
    while (integ.t < period) expect(integ.step(period).ok).toBe(true);
    expect(integ.t).toBe(period);
    expect(Math.hypot(integ.y[0] - y0[0], integ.y[1] - y0[1])).toBeLessThan(1e-5);
    // A dozen hundred steps at most: the controller adapts through the close approaches.
    expect(integ.stats.accepted).toBeLessThan(1500);
    expect(integ.stats.accepted).toBeGreaterThan(100);
  });

  it('stops with a typed non-finite-derivative failure and keeps the last good state', () => {
    // y' = y^2 blows up at t = 1 for y(0) = 1.
    const integ = new DormandPrince54(1, (_t, y, dy) => { dy[0] = y[0] * y[0]; }, { rtol: 1e-8, atol: 1e-8 });
    integ.reset(0, [1]);
    let outcome = integ.step(2);
    while (outcome.ok && integ.t < 2) outcome = integ.step(2);
    expect(outcome.ok).toBe(false);
    if (!outcome.ok) {
      expect(['step-size-underflow', 'non-finite-derivative']).toContain(outcome.failure.reason);
      expect(outcome.failure.t).toBeLessThan(1.01);
      expect(outcome.failure.t).toBeGreaterThan(0.99);
      expect(outcome.failure.message).toMatch(/^integration stopped at t = (0\.99|1\.00)/);
    }
    expect(Number.isFinite(integ.y[0])).toBe(true);
  });

  it('makes dense output per state on first use: any order of ranges gives the same bits as the whole vector', () => {
    // Two uncoupled oscillators (4 states), stepped identically by two integrators.
    const f = (_t: Float64Array, y: Float64Array, dy: Float64Array) => { dy[0] = y[1]; dy[1] = -4 * y[0] - 0.1 * y[1]; dy[2] = y[3]; dy[3] = -0.25 * y[2]; };
    const a = new DormandPrince54(4, f, { rtol: 1e-7, atol: 1e-9 }), b = new DormandPrince54(4, f, { rtol: 1e-7, atol: 1e-9 });
    a.reset(0, [1, 0, 0, 1]); b.reset(0, [1, 0, 0, 1]);
    const whole = new Float64Array(4), parts = new Float64Array(4), scratch = new Float64Array(4), time = new Float64Array(1);
    let compared = 0;
    while (a.t < 20) {
      expect(a.step(Infinity).ok).toBe(true);
      expect(b.step(Infinity).ok).toBe(true);
      time[0] = a.tPrev + 0.37 * (a.t - a.tPrev);
      a.interpolateAt(whole, time);
      // Fresh coefficients every step (stale ones would fail this): y2 = 2 sin(t/2), y3 = cos(t/2).
      expect(Math.abs(whole[2] - 2 * Math.sin(0.5 * time[0]))).toBeLessThan(1e-5);
      expect(Math.abs(whole[3] - Math.cos(0.5 * time[0]))).toBeLessThan(1e-5);
      // b: states 2-3 first at another time, then 0-1, then the whole vector again.
      const other = new Float64Array([a.tPrev + 0.9 * (a.t - a.tPrev)]);
      b.interpolateRangeAt(scratch, other, 2, 4);
      b.interpolateRangeAt(parts, time, 0, 2);
      b.interpolateRangeAt(parts, time, 2, 4);
      expect(Array.from(parts)).toEqual(Array.from(whole));
      b.interpolateAt(scratch, time);
      expect(Array.from(scratch)).toEqual(Array.from(whole));
      compared++;
    }
    expect(compared).toBeGreaterThan(10);
  });

  it('refuses to read dense output that a failed step overwrote, instead of returning garbage', () => {
    // Finite up to t = 1, NaN after: the step across t = 1 shrinks until it underflows.
    const integ = new DormandPrince54(2, (time, y, dy) => { dy[0] = time[0] > 1 ? NaN : y[1]; dy[1] = -y[0]; }, { rtol: 1e-8, atol: 1e-10 });
    integ.reset(0, [1, 0]);
    const out = new Float64Array(2), time = new Float64Array(1);
    let outcome = integ.step(Infinity);
    while (outcome.ok) {
      time[0] = 0.5 * (integ.tPrev + integ.t);
      integ.interpolateRangeAt(out, time, 0, 1); // state 0 read on every accepted step, state 1 never
      outcome = integ.step(Infinity);
    }
    expect(outcome.ok).toBe(false);
    expect(integ.t).toBeLessThanOrEqual(1);
    // State 0's coefficients were made before the failure: still readable. State 1's were not.
    expect(() => integ.interpolateRangeAt(out, time, 0, 1)).not.toThrow();
    expect(Math.abs(out[0] - Math.cos(time[0]))).toBeLessThan(1e-6);
    expect(() => integ.interpolateAt(out, time)).toThrow(/overwrote its stages/);
  });

  it('reports too many steps', () => {
    const integ = new DormandPrince54(1, (time, _y, dy) => { dy[0] = Math.cos(100 * time[0]); }, { rtol: 1e-10, atol: 1e-12, maxSteps: 50 });
    integ.reset(0, [0]);
    let outcome = integ.step(100);
    while (outcome.ok && integ.t < 100) outcome = integ.step(100);
    expect(outcome.ok).toBe(false);
    if (!outcome.ok) expect(outcome.failure.reason).toBe('too-many-steps');
  });

  it('refuses a non-finite initial derivative', () => {
    const integ = new DormandPrince54(1, (_t, _y, dy) => { dy[0] = NaN; }, { rtol: 1e-6, atol: 1e-6 });
    const r = integ.reset(0, [1]);
    expect(r.ok).toBe(false);
  });

  it('rejects invalid tolerances naming the option', () => {
    expect(() => new DormandPrince54(2, () => undefined, { rtol: -1, atol: 1e-6 })).toThrow(/rtol/);
  });
});
