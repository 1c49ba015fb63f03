/**
 * Adaptive Dormand-Prince 5(4) with FSAL, per-component tolerances, a PI step-size controller
 * and 4th-order dense output. Hand-written; every work array is allocated in the constructor,
 * so a step allocates nothing.
 *
 * Failure is data: step() returns a typed outcome, and the state before the failure is kept.
 *
 * An accepted step swaps buffers instead of copying them (y and y_new, k1 and k7), and its
 * dense-output coefficients are made per state on first use: rows read 12-14 of the 110 states
 * of a BEM model, so the radiation memory's coefficients are never made (same arithmetic, so
 * the same bits). They are valid until the next call to step(), whose stages overwrite what they
 * are made from.
 */
import * as tableau from './tableau.ts';
import { pow, powInto } from '../math/detmath.ts';

// Local copies: some module loaders (tsx in Node) turn namespace members into getters, which
// would cost a call per coefficient inside the stage loops.
const K = { ...tableau } as const;
const { A21, A31, A32, A41, A42, A43, A51, A52, A53, A54, A61, A62, A63, A64, A65, A71, A73, A74, A75, A76, C2, C3, C4, C5, D1, D3, D4, D5, D6, D7, E1, E3, E4, E5, E6, E7 } = K;

/**
 * dydt = f(t, y) with t = time[0]. The time travels in a one-element Float64Array rather than as
 * a number argument because V8 boxes a double argument of a call it does not inline (16 bytes per
 * call): with the array, a step allocates nothing at all.
 */
export type Derivative = (time: Float64Array, y: Float64Array, dydt: Float64Array) => void;

export interface IntegratorOptions {
  /** Relative tolerance, one per component or one for all. */
  readonly rtol: number | ArrayLike<number>;
  /** Absolute tolerance, one per component or one for all. */
  readonly atol: number | ArrayLike<number>;
  /** Largest step (s). */
  readonly maxStep?: number;
  /** First step (s); estimated (Hairer's hinit) when left out. */
  readonly initialStep?: number;
  /** A step below this fraction of |t| (plus a tiny absolute floor) is an underflow. */
  readonly minStepFraction?: number;
  /** Accepted plus rejected steps before giving up. */
  readonly maxSteps?: number;
}

export type IntegrationFailureReason = 'step-size-underflow' | 'non-finite-derivative' | 'too-many-steps' | 'change-failed' | 'runaway';

export interface IntegrationFailure {
  readonly reason: IntegrationFailureReason;
  /** Time of the last accepted state, where the run stopped. */
  readonly t: number;
  readonly message: string;
}

export type StepOutcome = { readonly ok: true } | { readonly ok: false; readonly failure: IntegrationFailure };

export interface IntegratorStats {
  accepted: number;
  rejected: number;
  rhsEvaluations: number;
}

// PI controller constants (Hairer's dopri5.f defaults: beta = 0.04, safety 0.9, factor limits 0.2..10).
const BETA = 0.04;
const EXPO1 = 0.2 - BETA * 0.75;
const SAFETY = 0.9;
const FAC_MIN = 0.2;
const FAC_MAX = 10;
const OK: StepOutcome = { ok: true };

export class DormandPrince54 {
  readonly n: number;
  /** Time and state at the end of the last accepted step (read y afresh: a step swaps buffers). */
  t = 0;
  y: Float64Array;
  /** Start of the last accepted step (dense output is valid on [tPrev, t]). */
  tPrev = 0;
  /** Step size proposed for the next step. */
  h = 0;
  readonly stats: IntegratorStats = { accepted: 0, rejected: 0, rhsEvaluations: 0 };

  private readonly f: Derivative;
  private readonly rtol: Float64Array;
  private readonly atol: Float64Array;
  /** Largest step (s): the option's, or less where a model's stability needs it (setMaxStep). */
  private maxStep: number;
  private readonly initialStep: number | undefined;
  private readonly minStepFraction: number;
  private readonly maxSteps: number;
  // k1 and k7 swap on acceptance: after a step, k1 is f at its end (FSAL) and k7 f at its start.
  private k1: Float64Array; private readonly k2: Float64Array; private readonly k3: Float64Array;
  private readonly k4: Float64Array; private readonly k5: Float64Array; private readonly k6: Float64Array;
  private k7: Float64Array;
  private readonly yStage: Float64Array;
  private readonly stageTime = new Float64Array(1);
  private readonly queryTime = new Float64Array(1);
  /** Scratch of the step-size controller: err^EXPO1, errOld^BETA. */
  private readonly controller = new Float64Array(2);
  private yNew: Float64Array;
  /** State at the start of the last accepted step (Hairer's rcont1). */
  private yOld: Float64Array;
  // Dense-output coefficients of the last accepted step (Hairer's rcont2..5), state i made when
  // made[i] === denseStep (see makeDense).
  private readonly r2: Float64Array; private readonly r3: Float64Array;
  private readonly r4: Float64Array; private readonly r5: Float64Array;
  private readonly made: Float64Array;
  /** Counts accepted steps (and restarts): which dense coefficients are current. */
  private denseStep = 0;
  /** Size of the last accepted step. */
  private hLast = 0;
  /** False once a step() has overwritten the stages the last step's missing coefficients need. */
  private stagesIntact = true;
  private errOld = 1e-4;
  private lastRejected = false;

  constructor(n: number, f: Derivative, options: IntegratorOptions) {
    this.n = n;
    this.f = f;
    this.rtol = perComponent(options.rtol, n, 'rtol');
    this.atol = perComponent(options.atol, n, 'atol');
    this.maxStep = options.maxStep ?? Infinity;
    this.initialStep = options.initialStep;
    this.minStepFraction = options.minStepFraction ?? 1e-14;
    this.maxSteps = options.maxSteps ?? 10_000_000;
    const mk = () => new Float64Array(n);
    this.y = mk();
    this.k1 = mk(); this.k2 = mk(); this.k3 = mk(); this.k4 = mk(); this.k5 = mk(); this.k6 = mk(); this.k7 = mk();
    this.yStage = mk(); this.yNew = mk(); this.yOld = mk();
    this.r2 = mk(); this.r3 = mk(); this.r4 = mk(); this.r5 = mk();
    this.made = new Float64Array(n).fill(-1);
  }

  /** Changes the largest step (a changed model may need a smaller one for stability). */
  setMaxStep(h: number): void {
    if (!(h > 0)) throw new RangeError(`integrator max step must be > 0 (got ${h})`);
    this.maxStep = h;
  }

  /** The largest step now in force (s). */
  get largestStep(): number { return this.maxStep; }

  /** Starts (or restarts after a discontinuity) at (t0, y0): evaluates f once for FSAL and picks h. */
  reset(t0: number, y0: ArrayLike<number>): StepOutcome {
    this.t = t0;
    this.tPrev = t0;
    for (let i = 0; i < this.n; i++) this.y[i] = y0[i];
    this.stageTime[0] = t0;
    this.f(this.stageTime, this.y, this.k1);
    this.stats.rhsEvaluations++;
    if (!allFinite(this.k1)) return this.fail('non-finite-derivative', 'the right-hand side is not finite at the initial state');
    this.errOld = 1e-4;
    this.lastRejected = false;
    this.h = this.initialStep ?? this.estimateInitialStep();
    // Dense output over a zero-length step is the state itself (interpolate's span === 0).
    this.denseStep++;
    this.stagesIntact = true;
    return OK;
  }

  /** Restarts at the current state after a model changed discontinuously at t (e.g. a line parted). */
  restart(): StepOutcome {
    const h = this.h;
    const outcome = this.reset(this.t, this.y);
    this.h = Math.min(h, this.h);
    return outcome;
  }

  /**
   * Restarts at (t, y) after a scheduled change (a live edit): like restart(), but from a time and
   * state inside the last step (its dense output), so the part of the step after t is dropped.
   */
  restartAt(t: number, y: ArrayLike<number>): StepOutcome {
    const h = this.h;
    const outcome = this.reset(t, y);
    this.h = Math.min(h, this.h);
    return outcome;
  }

  /**
   * Takes one accepted step that ends at or before tLimit (rejected trials are retried inside).
   * On failure the state stays at the last accepted step.
   */
  step(tLimit: number): StepOutcome {
    const n = this.n, y = this.y, ys = this.yStage, yn = this.yNew;
    const k1 = this.k1, k2 = this.k2, k3 = this.k3, k4 = this.k4, k5 = this.k5, k6 = this.k6, k7 = this.k7;
    const f = this.f;
    const ts = this.stageTime;
    for (;;) {
      if (this.stats.accepted + this.stats.rejected >= this.maxSteps) {
        return this.fail('too-many-steps', `more than ${this.maxSteps} steps`);
      }
      let h = Math.min(this.h, this.maxStep);
      const remaining = tLimit - this.t;
      if (remaining <= 0) return OK;
      // Land exactly on tLimit, and avoid leaving a sliver smaller than a hundredth of a step.
      if (h >= remaining || remaining - h < 0.01 * h) h = remaining;
      const hMin = this.minStepFraction * Math.max(Math.abs(this.t), 1) + 1e-300;
      if (h < hMin) {
        return this.fail('step-size-underflow', `step size ${h.toExponential(3)} s fell below ${hMin.toExponential(3)} s`);
      }
      const t = this.t;
      this.stagesIntact = false;
      for (let i = 0; i < n; i++) ys[i] = y[i] + h * A21 * k1[i];
      ts[0] = t + C2 * h;
      f(ts, ys, k2);
      for (let i = 0; i < n; i++) ys[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
      ts[0] = t + C3 * h;
      f(ts, ys, k3);
      for (let i = 0; i < n; i++) ys[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
      ts[0] = t + C4 * h;
      f(ts, ys, k4);
      for (let i = 0; i < n; i++) ys[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
      ts[0] = t + C5 * h;
      f(ts, ys, k5);
      for (let i = 0; i < n; i++) ys[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
      const tNew = t + h;
      ts[0] = tNew;
      f(ts, ys, k6);
      for (let i = 0; i < n; i++) yn[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
      f(ts, yn, k7);
      this.stats.rhsEvaluations += 6;

      // Error norm: RMS of the error over sc_i = atol_i + rtol_i max(|y_i|, |y_new_i|) (Hairer II.4).
      let sum = 0;
      for (let i = 0; i < n; i++) {
        const e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        const sc = this.atol[i] + this.rtol[i] * Math.max(Math.abs(y[i]), Math.abs(yn[i]));
        const q = e / sc;
        sum += q * q;
      }
      const err = Math.sqrt(sum / n);

      if (!Number.isFinite(err)) {
        // A trial stage ran into a non-finite region: shrink hard and retry; underflow ends it.
        this.stats.rejected++;
        this.h = h * 0.1;
        this.lastRejected = true;
        if (this.h < hMin) {
          return this.fail('non-finite-derivative', `the right-hand side became non-finite near t = ${t.toFixed(6)} s`);
        }
        continue;
      }

      // powInto, not pow: a double returned from a call is boxed (one allocation per step).
      const ctl = this.controller;
      powInto(ctl, 0, err, EXPO1);
      const fac11 = ctl[0];
      if (err <= 1) {
        // Accepted: PI controller (Gustafsson), with no growth right after a rejection.
        powInto(ctl, 1, this.errOld, BETA);
        let fac = fac11 / ctl[1];
        fac = Math.max(1 / FAC_MAX, Math.min(1 / FAC_MIN, fac / SAFETY));
        let hNew = h / fac;
        if (this.lastRejected) hNew = Math.min(hNew, h);
        this.errOld = Math.max(err, 1e-4);
        this.lastRejected = false;
        // The new state and FSAL derivative by swapping buffers; the old ones stay for makeDense.
        this.yNew = this.yOld;
        this.yOld = y;
        this.y = yn;
        this.k1 = k7;
        this.k7 = k1;
        this.hLast = h;
        this.denseStep++;
        this.stagesIntact = true;
        this.tPrev = t;
        this.t = tNew;
        this.h = hNew;
        this.stats.accepted++;
        return OK;
      }
      this.stats.rejected++;
      this.lastRejected = true;
      this.h = h / Math.min(1 / FAC_MIN, fac11 / SAFETY);
    }
  }

  /** out = y(tq) from the dense output of the last accepted step, tq in [tPrev, t]. */
  interpolate(out: Float64Array, tq: number): Float64Array {
    this.queryTime[0] = tq;
    return this.interpolateAt(out, this.queryTime);
  }

  /** interpolate() with the time in time[0], allocation-free (see Derivative). */
  interpolateAt(out: Float64Array, time: Float64Array): Float64Array {
    return this.interpolateRangeAt(out, time, 0, this.n);
  }

  /** interpolateAt for the states from..to-1 only (the others in out are left as they are). */
  interpolateRangeAt(out: Float64Array, time: Float64Array, from: number, to: number): Float64Array {
    const tq = time[0];
    const span = this.t - this.tPrev;
    const y = this.y;
    if (span === 0) {
      for (let i = from; i < to; i++) out[i] = y[i];
      return out;
    }
    const s = (tq - this.tPrev) / span;
    const s1 = 1 - s;
    const made = this.made, step = this.denseStep;
    const r1 = this.yOld, r2 = this.r2, r3 = this.r3, r4 = this.r4, r5 = this.r5;
    for (let i = from; i < to; i++) {
      if (made[i] !== step) this.makeDense(i);
      out[i] = r1[i] + s * (r2[i] + s1 * (r3[i] + s * (r4[i] + s1 * r5[i])));
    }
    return out;
  }

  /**
   * State i's dense-output coefficients of the last accepted step (Hairer's dopri5.f), from its
   * start and end states and stages: k7 holds f at the start, k1 f at the end (swapped).
   */
  private makeDense(i: number): void {
    if (!this.stagesIntact) throw new Error('dense output of the last step read after a later step() overwrote its stages');
    const h = this.hLast, kStart = this.k7, kEnd = this.k1;
    const dy = this.y[i] - this.yOld[i];
    const bspl = h * kStart[i] - dy;
    this.r2[i] = dy;
    this.r3[i] = bspl;
    this.r4[i] = dy - h * kEnd[i] - bspl;
    this.r5[i] = h * (D1 * kStart[i] + D3 * this.k3[i] + D4 * this.k4[i] + D5 * this.k5[i] + D6 * this.k6[i] + D7 * kEnd[i]);
    this.made[i] = this.denseStep;
  }

  private fail(reason: IntegrationFailureReason, detail: string): StepOutcome {
    return { ok: false, failure: { reason, t: this.t, message: `integration stopped at t = ${this.t.toFixed(6)} s: ${detail}` } };
  }

  /** Hairer's hinit: a first step from the sizes of y, f(y) and a second-derivative estimate. */
  private estimateInitialStep(): number {
    const n = this.n, y = this.y, f0 = this.k1, y1 = this.yStage, f1 = this.k2;
    let dnf = 0, dny = 0;
    for (let i = 0; i < n; i++) {
      const sk = this.atol[i] + this.rtol[i] * Math.abs(y[i]);
      dnf += (f0[i] / sk) * (f0[i] / sk);
      dny += (y[i] / sk) * (y[i] / sk);
    }
    dnf = Math.sqrt(dnf / n);
    dny = Math.sqrt(dny / n);
    let h = dnf <= 1e-5 || dny <= 1e-5 ? 1e-6 : 0.01 * dny / dnf;
    h = Math.min(h, this.maxStep);
    for (let i = 0; i < n; i++) y1[i] = y[i] + h * f0[i];
    this.stageTime[0] = this.t + h;
    this.f(this.stageTime, y1, f1);
    this.stats.rhsEvaluations++;
    let der2 = 0;
    for (let i = 0; i < n; i++) {
      const sk = this.atol[i] + this.rtol[i] * Math.abs(y[i]);
      der2 += ((f1[i] - f0[i]) / sk) * ((f1[i] - f0[i]) / sk);
    }
    der2 = Math.sqrt(der2 / n) / h;
    const der12 = Math.max(Math.abs(der2), dnf);
    const h1 = der12 <= 1e-15 ? Math.max(1e-6, Math.abs(h) * 1e-3) : pow(0.01 / der12, 1 / 5);
    const result = Math.min(100 * h, h1, this.maxStep);
    return Number.isFinite(result) && result > 0 ? result : 1e-6;
  }
}

/** Fraction of a stability limit (dopri5StableStep) taken as the largest step. */
export const STABILITY_SAFETY = 0.9;

/** DOPRI5's stability polynomial R(z), highest power first (z^6/600 ... 1). */
const STABILITY_POLYNOMIAL = [1 / 600, 1 / 120, 1 / 24, 1 / 6, 1 / 2, 1, 1];

/**
 * The largest h for which h lambda lies in DOPRI5's region of absolute stability, scanning out
 * from 0 along lambda's direction: |R(z)| <= 1 with R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 +
 * z^5/120 + z^6/600 (Hairer & Wanner, Solving ODEs I, section IV.2). Infinity for lambda with
 * Re >= 0 (no stability limit to respect) or lambda = 0. Set-up work, not per step.
 */
export function dopri5StableStep(re: number, im: number): number {
  const m = Math.sqrt(re * re + im * im); // sqrt is correctly rounded everywhere, hypot is not
  if (!(re < 0) || m === 0) return Infinity;
  const cr = re / m, ci = im / m;
  const stable = (r: number): boolean => {
    const zr = cr * r, zi = ci * r;
    // Horner in complex arithmetic: ((((z/600 + 1/120) z + 1/24) z + 1/6) z + 1/2) z + 1) z + 1.
    let pr = STABILITY_POLYNOMIAL[0], pi = 0;
    for (let k = 1; k < STABILITY_POLYNOMIAL.length; k++) {
      const nr = pr * zr - pi * zi + STABILITY_POLYNOMIAL[k], ni = pr * zi + pi * zr;
      pr = nr; pi = ni;
    }
    return pr * pr + pi * pi <= 1;
  };
  // Scan in steps of 0.01 (the boundary lies within |z| <= 3.4; near 0, |R(z)| < 1 for Re z <= 0
  // since R(iy) = e^(iy) - y^6/3600 + O(y^7)), then bisect the first crossing.
  let r = 0;
  while (r < 5 && stable(r + 0.01)) r += 0.01;
  let lo = r, hi = r + 0.01;
  for (let k = 0; k < 30; k++) { const mid = 0.5 * (lo + hi); if (stable(mid)) lo = mid; else hi = mid; }
  return lo / m;
}

function perComponent(v: number | ArrayLike<number>, n: number, name: string): Float64Array {
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const x = typeof v === 'number' ? v : v[i];
    if (!(x >= 0) || !Number.isFinite(x)) throw new RangeError(`integrator option '${name}' must be finite and >= 0 (component ${i}: ${x})`);
    out[i] = x;
  }
  return out;
}

function allFinite(a: Float64Array): boolean {
  for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i])) return false;
  return true;
}
