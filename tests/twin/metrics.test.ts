/**
 * Agreement metrics against hand computations, the alignment of a known shift, the decay analysis
 * of a record against the energy-balance coefficients, and the bounded Levenberg-Marquardt on
 * problems with known answers.
 */
import { describe, expect, it } from 'vitest';
import { alignByCorrelation, sampleUniform } from '../../src/physics/twin/align.ts';
import { analyseRecordDecay, equivalentZeta, halfCycleExtremes } from '../../src/physics/twin/decay.ts';
import { levenbergMarquardt, type LmResult } from '../../src/physics/twin/lm.ts';
import { channelMetrics, decayOf, sampleWeights } from '../../src/physics/twin/metrics.ts';
import { Random } from '../../src/physics/math/random.ts';

const rel = (a: number, b: number) => Math.abs(a / b - 1);

describe('metrics', () => {
  it('relative L2, Sprague-Geers M, P, C and R^2 equal the hand computation on 4 samples', () => {
    const t = [0, 1, 2, 3], m = [1, 2, 3, 4], c = [1.1, 1.9, 3.2, 3.8];
    const r = channelMetrics(t, m, c);
    // sum (c - m)^2 = 0.01 + 0.01 + 0.04 + 0.04 = 0.1; sum m^2 = 30; sum c^2 = 29.5; sum m c = 29.7; sum (m - 2.5)^2 = 5
    expect(rel(r.rel_l2, Math.sqrt(0.1 / 30))).toBeLessThan(1e-14);
    expect(rel(r.sprague_geers_m, Math.sqrt(29.5 / 30) - 1)).toBeLessThan(1e-12);
    expect(rel(r.sprague_geers_p, Math.acos(29.7 / Math.sqrt(30 * 29.5)) / Math.PI)).toBeLessThan(1e-10);
    expect(rel(r.sprague_geers_c, Math.hypot(r.sprague_geers_m, r.sprague_geers_p))).toBeLessThan(1e-14);
    expect(rel(r.r2, 1 - 0.1 / 5)).toBeLessThan(1e-14);
    expect(r.samples).toBe(4);
  });

  it('identical: 0 errors, R^2 1; twice as large: M = 1, P = 0; the other sign: P = 1', () => {
    const t = [0, 1, 2, 3, 4], m = [0.5, -1, 2, 0.3, -0.7];
    const same = channelMetrics(t, m, m);
    expect([same.rel_l2, same.sprague_geers_m, same.sprague_geers_p, same.sprague_geers_c, same.r2]).toEqual([0, 0, 0, 0, 1]);
    const twice = channelMetrics(t, m, m.map((v) => 2 * v));
    expect(rel(twice.sprague_geers_m, 1)).toBeLessThan(1e-14);
    expect(twice.sprague_geers_p).toBeLessThan(1e-7);
    expect(rel(twice.rel_l2, 1)).toBeLessThan(1e-14);
    const flipped = channelMetrics(t, m, m.map((v) => -v));
    expect(flipped.sprague_geers_p).toBe(1);
    expect(flipped.sprague_geers_m).toBe(0);
  });

  it('uneven samples weigh by the time they stand for (even spacing: every weight 1); NaN pairs are left out', () => {
    expect(Array.from(sampleWeights([0, 1, 2, 3]))).toEqual([1, 1, 1, 1]);
    // Spans 1, 1.5, 2 over the mean step 1.5.
    expect(Array.from(sampleWeights([0, 1, 3])).map((w) => w * 3)).toEqual([2, 3, 4]);
    const r = channelMetrics([0, 1, 3], [1, 2, 2], [1, 2, 3]);
    // weights 2/3, 1, 4/3: sum w (c - m)^2 = 4/3, sum w m^2 = 2/3 + 4 + 16/3 = 10
    expect(rel(r.rel_l2, Math.sqrt(4 / 30))).toBeLessThan(1e-14);
    const holes = channelMetrics([0, 1, 2, 3], [1, NaN, 3, 4], [1, 5, 3, NaN]);
    expect(holes.samples).toBe(2);
    expect(holes.rel_l2).toBe(0);
  });
});

describe('alignment', () => {
  it('finds a known shift to within one sample (and in fact a small fraction of it), both signs', () => {
    const dt = 0.1, n = 3000;
    const signal = (t: number) => Math.sin(0.8 * t) + 0.6 * Math.sin(1.37 * t + 1) + 0.3 * Math.cos(0.41 * t);
    const sim = Float64Array.from({ length: n }, (_, k) => signal(k * dt));
    for (const shift of [3.37, -1.234, 0]) {
      // Measured at uneven times t_i; the record lags the simulation by `shift`.
      const rng = new Random(5);
      const ts: number[] = [], ys: number[] = [];
      for (let t = 40; t < 260; t += 0.25 + 0.05 * rng.nextFloat()) { ts.push(t); ys.push(signal(t - shift)); }
      const a = alignByCorrelation(ts, ys, sim, 0, dt, 10, 0.25);
      expect(a).not.toBeNull();
      expect(Math.abs(a!.offset - shift)).toBeLessThan(0.25);
      expect(Math.abs(a!.offset - shift)).toBeLessThan(0.02);
      expect(a!.correlation).toBeGreaterThan(0.99);
    }
  });

  it('samples a uniform grid by the four-point cubic: exact for cubics, NaN outside', () => {
    const y = Float64Array.from({ length: 10 }, (_, k) => { const t = 0.5 * k; return 1 - 2 * t + 0.3 * t * t - 0.05 * t * t * t; });
    for (const t of [0, 0.1, 1.77, 3.3, 4.5]) expect(sampleUniform(y, 0, 0.5, t)).toBeCloseTo(1 - 2 * t + 0.3 * t * t - 0.05 * t * t * t, 12);
    expect(sampleUniform(y, 0, 0.5, -0.1)).toBeNaN();
    expect(sampleUniform(y, 0, 0.5, 4.6)).toBeNaN();
  });
});

/** phi'' + 2 alpha phi' + beta |phi'| phi' + w^2 phi = 0 by RK4 at a fine step, sampled every 0.05 s. */
function nonlinearDecay(alpha: number, beta: number, w: number, phi0: number, duration: number) {
  const h = 0.001, every = 50;
  const t: number[] = [], y: number[] = [];
  let p = phi0, v = 0;
  const f = (pp: number, vv: number) => -2 * alpha * vv - beta * Math.abs(vv) * vv - w * w * pp;
  for (let k = 0; k * h <= duration; k++) {
    if (k % every === 0) { t.push(k * h); y.push(p); }
    const k1p = v, k1v = f(p, v);
    const k2p = v + 0.5 * h * k1v, k2v = f(p + 0.5 * h * k1p, v + 0.5 * h * k1v);
    const k3p = v + 0.5 * h * k2v, k3v = f(p + 0.5 * h * k2p, v + 0.5 * h * k2v);
    const k4p = v + h * k3v, k4v = f(p + h * k3p, v + h * k3v);
    p += (h / 6) * (k1p + 2 * k2p + 2 * k3p + k4p);
    v += (h / 6) * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return { t, y };
}

describe('decay analysis of a record', () => {
  it('extinction curve: a = pi alpha / omega and b = 4 beta / 3 of a linear + quadratic decay; alpha, beta back', () => {
    const w = 0.75, alpha = 0.01, beta = 0.4; // beta per rad
    const d = nonlinearDecay(alpha, beta, w, 0.25, 120);
    const r = analyseRecordDecay(d.t, d.y);
    expect(r.extremes.length).toBeGreaterThan(10);
    expect(rel(r.period_s!, 2 * Math.PI / Math.sqrt(w * w - alpha * alpha))).toBeLessThan(0.01);
    expect(rel(r.a!, Math.PI * alpha / w)).toBeLessThan(0.05);
    expect(rel(r.b!, 4 * beta / 3)).toBeLessThan(0.03);
    expect(rel(r.alpha_per_s!, alpha)).toBeLessThan(0.05);
    expect(rel(r.beta_per_unit!, beta)).toBeLessThan(0.03);
    // The equivalent linear damping grows with the amplitude, and each half cycle's point lies near the fitted line.
    expect(equivalentZeta(r, 0.2)!).toBeGreaterThan(equivalentZeta(r, 0.05)!);
    for (const p of r.points) expect(Math.abs(p.zeta - equivalentZeta(r, p.amplitude)!)).toBeLessThan(0.01);
  });

  it('a linear decay: b near 0, zeta from the decrement equals the log decrement\'s', () => {
    const w = 1, zeta = 0.04;
    const d = nonlinearDecay(zeta * w, 0, w, 5, 100);
    const r = analyseRecordDecay(d.t, d.y);
    expect(Math.abs(r.b! * 5)).toBeLessThan(0.01 * r.a!);
    expect(rel(r.zeta_linear!, zeta)).toBeLessThan(0.03);
    expect(rel(decayOf(d.t, d.y).dampingRatio!, zeta)).toBeLessThan(0.01);
  });

  it('noise in the tail makes no half cycles (the 5 % hysteresis)', () => {
    const d = nonlinearDecay(0.05, 0, 1, 1, 200);
    const rng = new Random(3);
    const noisy = d.y.map((v) => v + 0.01 * (rng.nextFloat() - 0.5));
    const clean = halfCycleExtremes(d.t, d.y).length, withNoise = halfCycleExtremes(d.t, noisy).length;
    expect(Math.abs(clean - withNoise)).toBeLessThanOrEqual(1);
    expect(rel(decayOf(d.t, noisy).period!, 2 * Math.PI / Math.sqrt(1 - 0.0025))).toBeLessThan(0.01);
  });
});

/** Drives the LM generator with a residual function in this thread. */
function drive(opts: Parameters<typeof levenbergMarquardt>[0], residual: (x: Float64Array) => Float64Array | null): { result: LmResult; batches: number[] } {
  const g = levenbergMarquardt(opts);
  const batches: number[] = [];
  let reply: (Float64Array | null)[] = [];
  for (;;) {
    const s = g.next(reply);
    if (s.done) return { result: s.value, batches };
    batches.push(s.value.points.length);
    reply = s.value.points.map(residual);
  }
}

describe('bounded Levenberg-Marquardt', () => {
  const ts = Array.from({ length: 60 }, (_, i) => 0.2 * i);
  const model = (x: ArrayLike<number>, t: number) => x[0] * Math.exp(-x[1] * t) * Math.cos(x[2] * t);
  const truth = [2, 0.15, 1.3];
  const data = ts.map((t) => model(truth, t));

  it('fits a damped cosine from a poor start; the first Jacobian is one batch of p points, each step one of p + 1 (its trial point and the columns at it); std ~ 0 on exact data', () => {
    const { result, batches } = drive({ x0: [1, 0.5, 1.2], lo: [0, 0, 0.5], hi: [10, 5, 3], typical: [1, 0.1, 1] }, (x) => Float64Array.from(ts, (t, i) => model(x, t) - data[i]));
    expect(result.converged).toBe(true);
    result.x.forEach((v, j) => expect(rel(v, truth[j])).toBeLessThan(1e-6));
    expect(batches[0]).toBe(1);
    expect(batches[1]).toBe(3);
    // No column fails here: after the first Jacobian every batch is a step's.
    expect(batches.slice(2).every((b) => b === 4)).toBe(true);
    expect(batches.length).toBeGreaterThan(4);
    expect(result.cost).toBeLessThan(1e-12);
    expect(result.atBound).toEqual([null, null, null]);
  });

  it('the speculative Jacobian changes the schedule, not the fit: the same bits as asking for the Jacobian after each accepted step; p runs more per rejected step', () => {
    const rng = new Random(5);
    const noisy = data.map((d) => d + 0.05 * (rng.nextFloat() - 0.5));
    const residual = (x: Float64Array) => Float64Array.from(ts, (t, i) => model(x, t) - noisy[i]);
    // Bounds that clip steps and a start far off: rejected steps and a column taken inwards at a bound.
    let rejected = 0;
    for (const box of [{ x0: [1, 0.5, 1.2], lo: [0, 0, 0.5], hi: [10, 5, 3], typical: [1, 0.1, 1] }, { x0: [9.99, 4, 2.9], lo: [0, 0, 0.5], hi: [10, 5, 3], typical: [1, 0.1, 1] }]) {
      const plain = drive({ ...box, speculative: false }, residual), ahead = drive(box, residual);
      expect(Array.from(ahead.result.x)).toEqual(Array.from(plain.result.x));
      expect(Array.from(ahead.result.std)).toEqual(Array.from(plain.result.std));
      expect(ahead.result.cost).toBe(plain.result.cost);
      expect(ahead.result.history).toEqual(plain.result.history);
      expect(ahead.result.iterations).toBe(plain.result.iterations);
      expect(ahead.result.message).toBe(plain.result.message);
      const steps = ahead.batches.filter((b) => b === 4).length, accepted = ahead.result.history.length - 1;
      // Each accepted step's columns stand for the Jacobian the plain fit asks for next; a rejected one's are wasted.
      expect(steps).toBe(plain.batches.filter((b) => b === 1).length - 1);
      expect(ahead.result.evaluations).toBe(plain.result.evaluations + 3 * (steps - accepted));
      rejected += steps - accepted;
      // Fewer batches: an accepted step brings its Jacobian.
      expect(ahead.batches.length).toBeLessThan(plain.batches.length);
    }
    expect(rejected).toBeGreaterThan(0);
  });

  it('a minimum outside the box ends at the bound, flagged; the others still fit', () => {
    const { result } = drive({ x0: [1, 0.5, 1.2], lo: [0, 0.3, 0.5], hi: [10, 5, 3], typical: [1, 0.1, 1] }, (x) => Float64Array.from(ts, (t, i) => model(x, t) - data[i]));
    expect(result.x[1]).toBe(0.3);
    expect(result.atBound[1]).toBe('lower');
  });

  it('standard deviations and correlations: two parameters that only enter as a sum are correlated (|r| = 1)', () => {
    const rng = new Random(9);
    const noise = ts.map(() => 0.01 * (rng.nextFloat() - 0.5));
    const lin = drive({ x0: [0, 0], lo: [-10, -10], hi: [10, 10], typical: [1, 1] }, (x) => Float64Array.from(ts, (t, i) => x[0] + x[1] * t - (1 + 0.5 * t + noise[i])));
    // Ordinary least squares of a line: the std of the slope is s / sqrt(sum (t - mean)^2).
    const mean = ts.reduce((a, b) => a + b, 0) / ts.length;
    const sxx = ts.reduce((a, t) => a + (t - mean) * (t - mean), 0);
    const s2 = (2 * lin.result.cost) / (ts.length - 2);
    expect(rel(lin.result.std[1], Math.sqrt(s2 / sxx))).toBeLessThan(1e-4);
    const sum = drive({ x0: [0, 0], lo: [-10, -10], hi: [10, 10], typical: [1, 1] }, (x) => Float64Array.from(ts, (t, i) => (x[0] + x[1]) * t - (0.5 * t + noise[i])));
    const r01 = sum.result.correlation[1];
    expect(Number.isNaN(r01) || Math.abs(r01) > 0.95).toBe(true);
  });

  it('a point that cannot be run is a failed step (lambda grows); a start that cannot be run stops at once, said so', () => {
    const { result } = drive({ x0: [1, 0.5, 1.2], lo: [0, 0, 0.5], hi: [10, 5, 3], typical: [1, 0.1, 1] }, (x) => (x[1] > 0.6 ? null : Float64Array.from(ts, (t, i) => model(x, t) - data[i])));
    expect(result.converged).toBe(true);
    expect(rel(result.x[0], 2)).toBeLessThan(1e-5);
    const none = drive({ x0: [1, 1, 1], lo: [0, 0, 0], hi: [2, 2, 2], typical: [1, 1, 1] }, () => null);
    expect(none.result.converged).toBe(false);
    expect(none.result.message).toMatch(/start point could not be run/);
  });

  it('the relative offset (Bates and Watts) ends a noisy fit early, within 1e-3 of a standard deviation of the tight fit', () => {
    const rng = new Random(21);
    const noisy = data.map((d) => d + 0.05 * (rng.nextFloat() - 0.5));
    const residual = (x: Float64Array) => Float64Array.from(ts, (t, i) => model(x, t) - noisy[i]);
    const box = { x0: [1, 0.5, 1.2], lo: [0, 0, 0.5], hi: [10, 5, 3], typical: [1, 0.1, 1] };
    const early = drive(box, residual).result;
    const tight = drive({ ...box, offsetTol: 0 }, residual).result;
    expect(early.converged).toBe(true);
    expect(early.message).toMatch(/relative offset .* is below 0\.001/);
    expect(tight.message).not.toMatch(/relative offset/);
    expect(early.evaluations).toBeLessThan(tight.evaluations);
    for (let j = 0; j < 3; j++) {
      expect(Math.abs(early.x[j] - tight.x[j])).toBeLessThan(1e-3 * tight.std[j]);
      expect(rel(early.std[j], tight.std[j])).toBeLessThan(1e-2);
    }
    // Exact data: the residuals' scatter is ~0, the offset never small: the other tolerances end it.
    const exact = drive(box, (x) => Float64Array.from(ts, (t, i) => model(x, t) - data[i])).result;
    expect(exact.message).not.toMatch(/relative offset/);
  });

  it('stops after maxIterations without converging, with its best point', () => {
    const { result } = drive({ x0: [1, 0.5, 1.2], lo: [0, 0, 0.5], hi: [10, 5, 3], typical: [1, 0.1, 1], maxIterations: 1 }, (x) => Float64Array.from(ts, (t, i) => model(x, t) - data[i]));
    expect(result.converged).toBe(false);
    expect(result.message).toMatch(/not converged in 1 iterations/);
    expect(result.cost).toBeLessThan(result.initialCost);
  });
});
