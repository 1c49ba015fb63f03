/**
 * Bounded Levenberg-Marquardt least squares with a forward-difference Jacobian, written as a
 * generator: it yields the points it needs evaluated (all the columns of a Jacobian at once, and
 * a step's trial point together with the columns at it, so a driver may evaluate them in parallel)
 * and takes back their residual vectors (null: the point could not be evaluated, e.g. an
 * integration failure). The arithmetic and its order depend only
 * on the residuals, never on how or where they were evaluated: the page (a worker, serially) and
 * the CLI (worker threads) give the same bits.
 *
 * Minimises F(x) = 1/2 ||r(x)||^2 over lo <= x <= hi:
 *  - Jacobian column j: (r(x + h_j e_j) - r(x)) / h_j, h_j = 1e-3 max(|x_j|, typ_j), taken
 *    inwards at an upper bound (a residual is a whole simulation: its noise is near the
 *    integrator's tolerance, so a step of 1e-3 of the parameter keeps the difference well above it);
 *  - the trial point of each step is asked for with the Jacobian's columns at it (p + 1 points): an
 *    accepted step has its next Jacobian without a batch of its own (on two cores a 3-parameter
 *    iteration is 2 rounds of runs, not 3); a rejected one wastes its p columns. The points and the
 *    arithmetic are those of asking for the Jacobian after the step, so the result is the same;
 *  - step: (J^T J + lambda diag(J^T J)) d = -J^T r over the free parameters (a parameter at a bound
 *    whose gradient points outwards is held), x + d clipped to the box; lambda from Nielsen's gain
 *    ratio rule (lambda *= max(1/3, 1 - (2 rho - 1)^3) on success, *= nu, nu *= 2 on failure);
 *  - stops when Bates and Watts' relative offset (the Gauss-Newton step to the linear model's
 *    minimum, in the residuals' own standard deviations) is below offsetTol, checked with each new
 *    Jacobian before a step is tried, the cost falls by less than ftol of itself, the step is
 *    below xtol of the parameters, the projected gradient vanishes, or no step lowers the cost
 *    (lambda > 1e12): converged; or after maxIterations: not converged (the best point is
 *    returned, said so). The relative offset is what ends a fit to a measured record: the cost
 *    there stops falling at the runs' integration noise, where the tolerance tests would spend
 *    iterations of p + 1 runs on a minimum already known far inside its uncertainty.
 * Uncertainty: cov = s^2 (J^T J)^-1, s^2 = ||r||^2 / (m - p), from the Jacobian at the result;
 * std_j = sqrt(cov_jj), correlation r_jk = cov_jk / (std_j std_k).
 */

/** Gaussian elimination with partial pivoting of a small dense system (n x n, row-major); null if singular. */
export function solveSmall(Ain: ArrayLike<number>, bin: ArrayLike<number>, n: number): Float64Array | null {
  const A = Float64Array.from(Ain), b = Float64Array.from(bin);
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(A[r * n + c]) > Math.abs(A[p * n + c])) p = r;
    if (!(Math.abs(A[p * n + c]) > 0)) return null;
    if (p !== c) {
      for (let k = 0; k < n; k++) { const tmp = A[c * n + k]; A[c * n + k] = A[p * n + k]; A[p * n + k] = tmp; }
      const tb = b[c]; b[c] = b[p]; b[p] = tb;
    }
    for (let r = c + 1; r < n; r++) {
      const f = A[r * n + c] / A[c * n + c];
      if (f === 0) continue;
      for (let k = c; k < n; k++) A[r * n + k] -= f * A[c * n + k];
      b[r] -= f * b[c];
    }
  }
  const x = new Float64Array(n);
  for (let r = n - 1; r >= 0; r--) {
    let s = b[r];
    for (let k = r + 1; k < n; k++) s -= A[r * n + k] * x[k];
    x[r] = s / A[r * n + r];
  }
  return x;
}

/**
 * Bates and Watts' relative offset (Technometrics 23, 1981) at a point: sqrt(d^T A d / p) / s with
 * d the Gauss-Newton step over the free parameters (A d = -g), A = J^T J, s^2 = 2 cost / (m - p);
 * Infinity when that system is singular.
 */
export function relativeOffset(A: Float64Array, g: Float64Array, free: readonly number[], p: number, cost: number, m: number): number {
  const nf = free.length;
  const M = new Float64Array(nf * nf), b = new Float64Array(nf);
  for (let a = 0; a < nf; a++) {
    b[a] = -g[free[a]];
    for (let c = 0; c < nf; c++) M[a * nf + c] = A[free[a] * p + free[c]];
  }
  const d = solveSmall(M, b, nf);
  if (!d) return Infinity;
  let q = 0;
  for (let a = 0; a < nf; a++) q += b[a] * d[a];
  const s2 = (2 * cost) / (m - p);
  return s2 > 0 ? Math.sqrt(Math.max(q, 0) / p / s2) : (q > 0 ? Infinity : 0);
}

export interface LmOptions {
  readonly x0: readonly number[];
  readonly lo: readonly number[];
  readonly hi: readonly number[];
  /** A typical size of each parameter (for the difference step where x is 0); > 0. */
  readonly typical: readonly number[];
  readonly maxIterations?: number;
  readonly ftol?: number;
  readonly xtol?: number;
  readonly gtol?: number;
  /** Bates and Watts' relative offset below which the fit has converged (1e-3, their own suggestion). */
  readonly offsetTol?: number;
  /**
   * Ask for each step's trial point with the Jacobian's columns at it (true, the default: fewer
   * rounds of runs where points are evaluated side by side), or alone (false: fewer runs where
   * they are evaluated one after another). The same result either way.
   */
  readonly speculative?: boolean;
}

/** What the generator asks for: residual vectors at these points (same order back). */
export interface LmRequest {
  /** 'step': the trial point first, then the Jacobian's columns at it (speculative, p points). */
  readonly purpose: 'start' | 'jacobian' | 'step';
  readonly iteration: number;
  readonly points: readonly Float64Array[];
  /** The cost at the current point (NaN before the start is evaluated), for progress reports. */
  readonly cost: number;
}

export interface LmResult {
  readonly x: Float64Array;
  readonly cost: number;
  readonly initialCost: number;
  readonly iterations: number;
  readonly evaluations: number;
  readonly converged: boolean;
  readonly message: string;
  /** Standard deviations (Infinity where J^T J is singular) and the correlation matrix (p x p, row-major). */
  readonly std: Float64Array;
  readonly correlation: Float64Array;
  /** Per parameter: at (within 1e-9 of the range of) its lower or upper bound. */
  readonly atBound: readonly ('lower' | 'upper' | null)[];
  /** Residual count m. */
  readonly residuals: number;
  /** Cost after each accepted step (the first is the start's). */
  readonly history: readonly number[];
}

function halfNorm2(r: Float64Array): number {
  let s = 0;
  for (let i = 0; i < r.length; i++) s += r[i] * r[i];
  return 0.5 * s;
}

export function* levenbergMarquardt(opts: LmOptions): Generator<LmRequest, LmResult, readonly (Float64Array | null)[]> {
  const p = opts.x0.length;
  const lo = Float64Array.from(opts.lo), hi = Float64Array.from(opts.hi), typ = Float64Array.from(opts.typical);
  const maxIt = opts.maxIterations ?? 30;
  const ftol = opts.ftol ?? 1e-10, xtol = opts.xtol ?? 1e-8, gtol = opts.gtol ?? 1e-12;
  const offsetTol = opts.offsetTol ?? 1e-3;
  const speculative = opts.speculative ?? true;
  const clip = (v: number, j: number) => Math.min(hi[j], Math.max(lo[j], v));
  let x = Float64Array.from(opts.x0, clip);
  let evaluations = 0;
  let cost = NaN;
  const ask = function* (purpose: LmRequest['purpose'], iteration: number, points: Float64Array[]): Generator<LmRequest, readonly (Float64Array | null)[], readonly (Float64Array | null)[]> {
    evaluations += points.length;
    return yield { purpose, iteration, points, cost };
  };
  const [r0] = yield* ask('start', 0, [Float64Array.from(x)]);
  if (!r0) {
    return finish(x, Infinity, Infinity, 0, false, 'the start point could not be run', null, 0, []);
  }
  let r = r0;
  cost = halfNorm2(r);
  const initialCost = cost;
  const history = [cost];
  const m = r.length;
  let lambda = -1, nu = 2;
  let message = `not converged in ${maxIt} iterations: the best point so far is returned`;
  let converged = false;
  let J: Float64Array | null = null;
  let jAt: Float64Array | null = null;
  let it = 0;

  /** Forward-difference Jacobian at x (m x p, column-major: J[j * m + i]); null if a column cannot be had. */
  const columnPoints = (xc: Float64Array): { h: Float64Array; pts: Float64Array[] } => {
    const h = new Float64Array(p);
    const pts: Float64Array[] = [];
    for (let j = 0; j < p; j++) {
      let step = 1e-3 * Math.max(Math.abs(xc[j]), typ[j]);
      if (xc[j] + step > hi[j]) step = -step;
      h[j] = step;
      const q = Float64Array.from(xc);
      q[j] = xc[j] + step;
      pts.push(q);
    }
    return { h, pts };
  };
  /** The columns' residuals evaluated speculatively with the accepted step's trial point (at `at`), if any. */
  let ahead: { at: Float64Array; res: readonly (Float64Array | null)[] } | null = null;
  const jacobian = function* (xc: Float64Array, rc: Float64Array, iteration: number): Generator<LmRequest, Float64Array | null, readonly (Float64Array | null)[]> {
    const { h, pts } = columnPoints(xc);
    const known = ahead && ahead.at.every((v, j) => v === xc[j]) ? ahead.res : null;
    ahead = null;
    let res = known ?? (yield* ask('jacobian', iteration, pts));
    const retry: number[] = [];
    for (let j = 0; j < p; j++) if (!res[j]) retry.push(j);
    if (retry.length > 0) {
      // The other side of each column that failed (within the bounds).
      const again = retry.map((j) => { const q = Float64Array.from(xc); h[j] = -h[j]; q[j] = clip(xc[j] + h[j], j); h[j] = q[j] - xc[j]; return q; });
      const res2 = yield* ask('jacobian', iteration, again);
      const merged = [...res];
      retry.forEach((j, k) => { merged[j] = h[j] !== 0 ? res2[k] : null; });
      res = merged;
    }
    const Jm = new Float64Array(m * p);
    for (let j = 0; j < p; j++) {
      const rj = res[j];
      if (!rj || rj.length !== m) return null;
      for (let i = 0; i < m; i++) Jm[j * m + i] = (rj[i] - rc[i]) / h[j];
    }
    return Jm;
  };

  for (it = 1; it <= maxIt; it++) {
    J = yield* jacobian(x, r, it);
    jAt = Float64Array.from(x);
    if (!J) { message = `a Jacobian column could not be run at iteration ${it} (the runs on both sides of a parameter failed): the best point so far is returned`; break; }
    const A = new Float64Array(p * p), g = new Float64Array(p);
    for (let a = 0; a < p; a++) {
      let s = 0;
      for (let i = 0; i < m; i++) s += J[a * m + i] * r[i];
      g[a] = s;
      for (let b = 0; b <= a; b++) {
        let t = 0;
        for (let i = 0; i < m; i++) t += J[a * m + i] * J[b * m + i];
        A[a * p + b] = t; A[b * p + a] = t;
      }
    }
    // Free parameters: not held at a bound by a gradient pointing outwards.
    const free: number[] = [];
    for (let j = 0; j < p; j++) {
      const atLo = x[j] <= lo[j] && g[j] > 0, atHi = x[j] >= hi[j] && g[j] < 0;
      if (!atLo && !atHi) free.push(j);
    }
    let gmax = 0;
    for (const j of free) gmax = Math.max(gmax, Math.abs(g[j]) * Math.max(Math.abs(x[j]), typ[j]));
    if (free.length === 0 || gmax <= gtol * Math.max(cost, 1e-300)) { converged = true; message = free.length === 0 ? 'every parameter is held at a bound' : 'the projected gradient vanishes'; break; }
    // Bates and Watts' relative offset: the Gauss-Newton step to the linear model's minimum over
    // the free parameters, sqrt(d^T A d / p), against the residuals' scatter s: converged when the
    // minimum lies within offsetTol of a standard deviation (here, with this Jacobian), before a
    // step is tried (the Jacobian at the result is then this one).
    if (m > p) {
      const offset = relativeOffset(A, g, free, p, cost, m);
      if (offset <= offsetTol) { converged = true; message = `the relative offset ${offset.toExponential(2)} is below ${offsetTol} (Bates and Watts): the minimum lies well within a standard deviation`; break; }
    }
    if (lambda < 0) {
      let dmax = 0;
      for (let j = 0; j < p; j++) dmax = Math.max(dmax, A[j * p + j]);
      lambda = 1e-3 * dmax;
    }
    const nf = free.length;
    let accepted = false;
    for (let tries = 0; tries < 40 && !accepted; tries++) {
      const M = new Float64Array(nf * nf), b = new Float64Array(nf);
      for (let a = 0; a < nf; a++) {
        b[a] = -g[free[a]];
        for (let c = 0; c < nf; c++) M[a * nf + c] = A[free[a] * p + free[c]];
        M[a * nf + a] += lambda * Math.max(A[free[a] * p + free[a]], 1e-300);
      }
      const d = solveSmall(M, b, nf);
      const xn = Float64Array.from(x);
      if (d) for (let a = 0; a < nf; a++) xn[free[a]] = clip(x[free[a]] + d[a], free[a]);
      const step = new Float64Array(p);
      let moved = false;
      for (let j = 0; j < p; j++) { step[j] = xn[j] - x[j]; if (step[j] !== 0) moved = true; }
      if (!d || !moved) { lambda *= nu; nu *= 2; if (lambda > 1e12) break; continue; }
      // Predicted reduction of the linear model for the clipped step.
      let pred = 0;
      for (let a = 0; a < p; a++) {
        let As = 0;
        for (let c = 0; c < p; c++) As += A[a * p + c] * step[c];
        pred -= g[a] * step[a] + 0.5 * step[a] * As;
      }
      // The trial point and the Jacobian's columns at it, in one batch (speculatively: if the step
      // is accepted, the next Jacobian is already there; if not, the columns are discarded). The
      // columns are the very points jacobian() would ask for at xn, so the fit's arithmetic and
      // its result are those of asking after the step: only the runs' schedule changes (p + 1
      // side by side, not 1 and then p), never with how they are evaluated.
      const [rn, ...colRes] = yield* ask('step', it, speculative ? [xn, ...columnPoints(xn).pts] : [xn]);
      const cn = rn && rn.length === m ? halfNorm2(rn) : Infinity;
      if (cn < cost) {
        if (speculative) ahead = { at: xn, res: colRes };
        const rho = pred > 0 ? (cost - cn) / pred : 0;
        const fall = cost - cn;
        let small = true;
        for (let j = 0; j < p; j++) if (Math.abs(step[j]) > xtol * Math.max(Math.abs(x[j]), typ[j])) small = false;
        x = xn; r = rn!; cost = cn; history.push(cost);
        const q = 2 * rho - 1;
        lambda *= Math.max(1 / 3, 1 - q * q * q);
        nu = 2;
        accepted = true;
        if (fall <= ftol * cost) { converged = true; message = 'the cost changes by less than its tolerance'; }
        else if (small) { converged = true; message = 'the step is below its tolerance'; }
      } else {
        lambda *= nu;
        nu *= 2;
        if (lambda > 1e12) break;
      }
    }
    if (!accepted) { converged = true; message = 'no step lowers the cost: a minimum to within the runs\' precision'; break; }
    if (converged) break;
  }
  const iterations = Math.min(it, maxIt);
  // The Jacobian at the result, for the uncertainties.
  if (!jAt || jAt.some((v, j) => v !== x[j])) {
    const Jf = yield* jacobian(x, r, iterations);
    if (Jf) J = Jf;
  }
  return finish(x, cost, initialCost, iterations, converged, message, J, m, history);

  function finish(xf: Float64Array, c: number, c0: number, its: number, conv: boolean, msg: string, Jf: Float64Array | null, mm: number, hist: number[]): LmResult {
    const std = new Float64Array(p).fill(Infinity);
    const corr = new Float64Array(p * p).fill(NaN);
    if (Jf && mm > p) {
      const A = new Float64Array(p * p);
      for (let a = 0; a < p; a++) for (let b = 0; b < p; b++) {
        let t = 0;
        for (let i = 0; i < mm; i++) t += Jf[a * mm + i] * Jf[b * mm + i];
        A[a * p + b] = t;
      }
      const s2 = (2 * c) / (mm - p);
      const cov = new Float64Array(p * p);
      let ok = true;
      for (let j = 0; j < p && ok; j++) {
        const e = new Float64Array(p);
        e[j] = 1;
        const col = solveSmall(A, e, p);
        if (!col) ok = false;
        else for (let i = 0; i < p; i++) cov[i * p + j] = s2 * col[i];
      }
      if (ok) {
        for (let j = 0; j < p; j++) std[j] = cov[j * p + j] >= 0 ? Math.sqrt(cov[j * p + j]) : Infinity;
        for (let a = 0; a < p; a++) for (let b = 0; b < p; b++) corr[a * p + b] = cov[a * p + b] / (std[a] * std[b]);
      }
    }
    const atBound = Array.from(xf, (v, j) => {
      const tol = 1e-9 * Math.max(hi[j] - lo[j], Math.abs(v), 1e-300);
      return v <= lo[j] + tol ? 'lower' as const : v >= hi[j] - tol ? 'upper' as const : null;
    });
    return { x: xf, cost: c, initialCost: c0, iterations: its, evaluations, converged: conv, message: msg, std, correlation: corr, atBound, residuals: mm, history: hist };
  }
}
