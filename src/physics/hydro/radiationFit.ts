/**
 * Radiation memory of the Cummins equation from a HydroDatabase (docs/hydrodynamics.md §3).
 *
 * The retardation function of DOF pair (i, j) has the frequency response
 *   K_ij(i omega) = B_ij(omega) + i omega (A_ij(omega) - A_inf,ij)            (Ogilvie 1964)
 * and the impulse response K_ij(t) = (2/pi) int_0^inf B_ij(omega) cos(omega t) d omega.
 * Each significant pair is fitted by a stable, strictly proper rational function with a zero at
 * s = 0 (K(0) = int K dt = B(0) = 0), in the spirit of Perez & Fossen's frequency-domain
 * identification (MSS FDI):
 *  0. the data that are not physical are left out (screenRadiationData: non-passive damping, and
 *     the frequencies above a stated mesh limit), with a warning; all below is over the rest;
 *  1. denominator Q(s) of order n by linearised least squares on P(s) - K Q(s) = 0 with
 *     Sanathanan-Koerner re-weighting 1/|Q_prev(i omega)| (frequency scaled by omega_0);
 *  2. roots of Q (Durand-Kerner), unstable ones reflected into the left half plane, complex ones
 *     given a damping ratio of at least MIN_POLE_DAMPING_RATIO (MIN_POLE_DAMPING_RATIO_BEYOND_DATA
 *     above the data);
 *  3. residues for those fixed poles by linear least squares, rows weighted so that the residual
 *     is (B - B^)/std(B) and (A - A^)/std(A), with K(0) = 0 as a heavily weighted row;
 *     a plan's band (RadiationFitPlan.band) further weights the rows of steps 1 and 3 by frequency
 *     (the built-in database: 1 inside 0.25-2.5 rad/s, 0.3 outside; R^2 stays over all the data used);
 *  4. the order is raised from 2 until both R^2(A) and R^2(B) >= R2_GOAL (0.9999), at most
 *     MAX_ORDER; the best order is kept (accuracy is not monotonic in the order). The acceptance
 *     criterion is R2_TARGET = 0.99 (issue 11, Perez & Fossen): a pair below it gets a warning.
 *     The stricter goal costs a few states and keeps the pointwise error of A and B small, which
 *     the decay comparison against direct convolution (1 %) needs.
 * The result is realised in modal form: one state per real pole, two per complex pair, so every
 * block is stable by construction. Set-up work: allocates freely; RadiationMemory.evaluate (the hot
 * loop) allocates nothing.
 */
import { noiseLevelDofs } from './noise.ts';
import type { ModelWarning } from '../body/forceModel.ts';
import type { HydroDatabase, RadiationFitBand, RadiationFitPlan } from './database.ts';
import { cos, exp, log, sin } from '../math/detmath.ts';
import { symmetricEigenvalues } from '../math/linalg.ts';

export const R2_TARGET = 0.99;
export const R2_GOAL = 0.9999;
/** Sanathanan-Koerner re-weighting passes of the denominator fit. */
const SK_ITERATIONS = 6;
export const MIN_ORDER = 2;
export const MAX_ORDER = 10;
/**
 * A pair is negligible (not fitted, no states) when max_k |K_ij(i omega_k)| is below this fraction
 * of sqrt(max_k |K_ii| max_k |K_jj|): its memory force is < 0.1 % of the diagonal ones.
 */
export const NEGLIGIBLE_PAIR = 1e-3;
/**
 * Least damping ratio -Re p / |p| of a fitted complex pole (docs/hydrodynamics.md §4.3). A
 * radiation kernel decays within a few periods; a fit that wants a sharper resonance follows a
 * spike of the data, and its pole is moved out to this ratio at the same |p| (the residues are
 * then fitted for the poles as moved). Above the highest frequency the fit used, the data cannot
 * show a resonance at all: there a pole has at least 1/sqrt(2), where a second-order block's
 * response has no peak. Both also keep DOPRI5's stability limit for the memory (the largest step,
 * simulation.ts stableStepLimit) away from the nearly undamped poles that bound it.
 */
export const MIN_POLE_DAMPING_RATIO = 0.1;
export const MIN_POLE_DAMPING_RATIO_BEYOND_DATA = Math.SQRT1_2;

/** One fitted pair: poles and residues (complex pairs listed once, Im > 0), in rad/s. */
export interface PairFit {
  readonly i: number;
  readonly j: number;
  readonly order: number;
  readonly r2A: number;
  readonly r2B: number;
  /** Real poles (all < 0) and their real residues. */
  readonly realPoles: readonly number[];
  readonly realResidues: readonly number[];
  /** Complex poles (Re < 0, Im > 0) and their complex residues; each stands for a conjugate pair. */
  readonly complexPoles: readonly { re: number; im: number }[];
  readonly complexResidues: readonly { re: number; im: number }[];
}

export interface RadiationFit {
  /** Fitted (significant) pairs, row-major order. */
  readonly pairs: readonly PairFit[];
  /** Pairs left out as negligible. */
  readonly skipped: readonly { i: number; j: number }[];
  readonly warnings: readonly ModelWarning[];
  /** What the fit left out of a database whose artefacts are documented (db.artefactsDocumented): hydro-info's notes, not a run's warnings. */
  readonly notes: readonly ModelWarning[];
  readonly stateCount: number;
  /** Per frequency of the database: 1 where the fit used it (screenRadiationData); R^2 is over those. */
  readonly frequencyUsed: Uint8Array;
}

/** The summary hydro-info prints: per fitted pair its order and R^2, and the warnings. */
export function fitSummary(fit: RadiationFit): { pairs: { i: number; j: number; order: number; r2A: number; r2B: number }[]; skipped: { i: number; j: number }[]; stateCount: number; warnings: ModelWarning[]; notes: ModelWarning[] } {
  return {
    pairs: fit.pairs.map((p) => ({ i: p.i, j: p.j, order: p.order, r2A: p.r2A, r2B: p.r2B })),
    skipped: fit.skipped.map((s) => ({ ...s })),
    stateCount: fit.stateCount,
    warnings: [...fit.warnings],
    notes: [...fit.notes],
  };
}

// ------------------------------------------------------------------------------------------------
// Small numerical helpers (set-up only).

/**
 * Least squares min |W x - y| by Householder QR (m >= n). W is m x n row-major in a flat array;
 * W and y are overwritten (callers pass fresh scratch). Returns null when rank deficient.
 * (Flat storage and one reflector buffer: the same arithmetic, in the same order, as the former
 * array-of-rows version, so the fits are bit-identical; it was 1/4 of the fit time in GC.)
 */
function leastSquares(A: Float64Array, b: Float64Array, n: number): Float64Array | null {
  const m = b.length;
  const v = new Float64Array(m);
  for (let k = 0; k < n; k++) {
    let norm = 0;
    for (let r = k; r < m; r++) norm += A[r * n + k] * A[r * n + k];
    norm = Math.sqrt(norm);
    if (norm === 0) return null;
    const alpha = A[k * n + k] > 0 ? -norm : norm;
    for (let r = k; r < m; r++) v[r] = A[r * n + k];
    v[k] -= alpha;
    let vv = 0;
    for (let r = k; r < m; r++) vv += v[r] * v[r];
    if (vv === 0) continue;
    for (let c = k; c < n; c++) {
      let s = 0;
      for (let r = k; r < m; r++) s += v[r] * A[r * n + c];
      const f = (2 * s) / vv;
      for (let r = k; r < m; r++) A[r * n + c] -= f * v[r];
    }
    let s = 0;
    for (let r = k; r < m; r++) s += v[r] * b[r];
    const f = (2 * s) / vv;
    for (let r = k; r < m; r++) b[r] -= f * v[r];
  }
  const x = new Float64Array(n);
  let dmax = 0;
  for (let k = 0; k < n; k++) dmax = Math.max(dmax, Math.abs(A[k * n + k]));
  for (let k = n - 1; k >= 0; k--) {
    if (!(Math.abs(A[k * n + k]) > 1e-13 * dmax)) return null;
    let s = b[k];
    for (let c = k + 1; c < n; c++) s -= A[k * n + c] * x[c];
    x[k] = s / A[k * n + k];
  }
  return x.every(Number.isFinite) ? x : null;
}

/** Roots of the monic polynomial z^n + c[n-1] z^{n-1} + ... + c[0] (Durand-Kerner). */
function polynomialRoots(c: Float64Array): { re: number; im: number }[] {
  const n = c.length;
  const re = new Float64Array(n), im = new Float64Array(n);
  let radius = 1;
  for (let k = 0; k < n; k++) radius = Math.max(radius, 1 + Math.abs(c[k]));
  radius = Math.min(radius, 10);
  for (let k = 0; k < n; k++) {
    const a = (2 * Math.PI * k) / n + 0.4;
    re[k] = 0.5 * radius * cos(a);
    im[k] = 0.5 * radius * sin(a);
  }
  for (let it = 0; it < 400; it++) {
    let change = 0;
    for (let k = 0; k < n; k++) {
      // Horner for Q(z_k).
      let pr = 1, pi = 0;
      for (let m = n - 1; m >= 0; m--) {
        const r = pr * re[k] - pi * im[k] + c[m];
        pi = pr * im[k] + pi * re[k];
        pr = r;
      }
      let dr = 1, di = 0;
      for (let m = 0; m < n; m++) {
        if (m === k) continue;
        const xr = re[k] - re[m], xi = im[k] - im[m];
        const r = dr * xr - di * xi;
        di = dr * xi + di * xr;
        dr = r;
      }
      const den = dr * dr + di * di;
      if (den === 0) { re[k] += 1e-6; continue; }
      const qr = (pr * dr + pi * di) / den, qi = (pi * dr - pr * di) / den;
      re[k] -= qr; im[k] -= qi;
      change = Math.max(change, Math.abs(qr) + Math.abs(qi));
    }
    if (change < 1e-12 * radius) break;
  }
  const out: { re: number; im: number }[] = [];
  for (let k = 0; k < n; k++) out.push({ re: re[k], im: im[k] });
  return out;
}

function variance(y: Float64Array): number {
  let m = 0;
  for (let k = 0; k < y.length; k++) m += y[k];
  m /= y.length;
  let s = 0;
  for (let k = 0; k < y.length; k++) s += (y[k] - m) * (y[k] - m);
  return s / y.length;
}

function rSquared(y: Float64Array, yhat: Float64Array): number {
  const v = variance(y) * y.length;
  let ss = 0;
  for (let k = 0; k < y.length; k++) ss += (y[k] - yhat[k]) * (y[k] - yhat[k]);
  if (v === 0) return ss === 0 ? 1 : 0;
  return 1 - ss / v;
}

// ------------------------------------------------------------------------------------------------
// Evaluation of a fitted pair.

/** K^(i omega) of a fit: writes [Re, Im] into out. */
export function evaluatePair(p: PairFit, omega: number, out: Float64Array): Float64Array {
  let kr = 0, ki = 0;
  for (let m = 0; m < p.realPoles.length; m++) {
    // r / (i w - p) = r (-p - i w) / (p^2 + w^2)
    const pole = p.realPoles[m], r = p.realResidues[m];
    const d = pole * pole + omega * omega;
    kr += (-r * pole) / d;
    ki += (-r * omega) / d;
  }
  for (let m = 0; m < p.complexPoles.length; m++) {
    const pole = p.complexPoles[m], r = p.complexResidues[m];
    for (const sgn of [1, -1]) {
      const pr = pole.re, pim = sgn * pole.im, rr = r.re, ri = sgn * r.im;
      // r / (i w - p)
      const xr = -pr, xi = omega - pim;
      const d = xr * xr + xi * xi;
      kr += (rr * xr + ri * xi) / d;
      ki += (ri * xr - rr * xi) / d;
    }
  }
  out[0] = kr; out[1] = ki;
  return out;
}

/** Impulse response K^(t) of a fit (the state-space kernel). */
export function pairImpulseResponse(p: PairFit, t: number): number {
  let k = 0;
  for (let m = 0; m < p.realPoles.length; m++) k += p.realResidues[m] * exp(p.realPoles[m] * t);
  for (let m = 0; m < p.complexPoles.length; m++) {
    const pole = p.complexPoles[m], r = p.complexResidues[m];
    const e = exp(pole.re * t);
    k += 2 * e * (r.re * cos(pole.im * t) - r.im * sin(pole.im * t));
  }
  return k;
}

/** Fitted A_ij(omega) and B_ij(omega) (added mass and damping the fit implies). */
export function fittedAB(p: PairFit, Ainf: number, omega: number): { A: number; B: number } {
  const o = evaluatePair(p, omega, new Float64Array(2));
  return { A: Ainf + o[1] / omega, B: o[0] };
}

/**
 * The retardation function by the cosine transform of the database's B_ij, K(t) = (2/pi) int
 * B cos(omega t) d omega, with B piecewise linear in omega, B(0) = 0, zero beyond the last
 * frequency; each segment is integrated exactly (no aliasing at large t).
 */
export function cosineTransformKernel(omega: ArrayLike<number>, B: ArrayLike<number>, t: number): number {
  const out = new Float64Array(1);
  cosineTransformKernels(omega, [B], t, out);
  return out[0];
}

/**
 * cosineTransformKernel of several B_ij at one t, into out[p]: the sines and cosines of omega t
 * are the same for every pair, and each is computed once (a segment's upper end is the next
 * one's lower end: the same argument, so the same bits). The table of a convolution model
 * (ConvolutionRadiation: 4,001 times, every significant pair) is made this way.
 */
export function cosineTransformKernels(omega: ArrayLike<number>, Bs: readonly ArrayLike<number>[], t: number, out: Float64Array): void {
  const np = Bs.length;
  for (let q = 0; q < np; q++) out[q] = 0;
  let w0 = 0, s0 = sin(w0 * t), c0 = cos(w0 * t);
  for (let k = 0; k <= omega.length - 1; k++) {
    const w1 = omega[k];
    const h = w1 - w0;
    const s1 = sin(w1 * t), c1 = cos(w1 * t);
    if (h > 0) {
      if (Math.abs(t * h) < 1e-4) {
        const cm = cos(0.5 * (w0 + w1) * t);
        for (let q = 0; q < np; q++) {
          const B = Bs[q], b0 = k > 0 ? B[k - 1] : 0, b1 = B[k];
          out[q] += 0.5 * (b0 + b1) * h * cm;
        }
      } else {
        // int (b0 + slope (w - w0)) cos(w t) dw over [w0, w1]
        for (let q = 0; q < np; q++) {
          const B = Bs[q], b0 = k > 0 ? B[k - 1] : 0, b1 = B[k];
          const slope = (b1 - b0) / h;
          out[q] += b0 * (s1 - s0) / t + slope * ((c1 - c0) / (t * t) + ((w1 - w0) * s1) / t);
        }
      }
    }
    w0 = w1; s0 = s1; c0 = c1;
  }
  for (let q = 0; q < np; q++) out[q] = (2 / Math.PI) * out[q];
}

// ------------------------------------------------------------------------------------------------
// The fit.

/**
 * hydro.damping_not_decaying: the data end before B_ii has clearly decayed, so the kernel is
 * truncated there. Per diagonal DOF, from the medians of |B| over the top 30 % of the grid (two
 * windows, [0.7, 0.85) and [0.85, 1] of the last frequency; medians so that an isolated spike
 * does not decide), the local decay exponent p of B ~ omega^-p; it warns when B at the end is
 * still over DAMPING_TAIL_NEGLIGIBLE of its peak and either p < 1 (not decaying like an
 * integrable tail) or the last frequency is below DAMPING_TAIL_PEAK_RATIO times the peak's while
 * the decay is not yet established (p < DAMPING_TAIL_ESTABLISHED). A noise-level DOF (noise.ts) is
 * not judged.
 * A wall-sided hull's sway, surge and yaw damping decay only algebraically (B22 -> 4 rho g^2
 * L / omega^3, the piston-wavemaker limit), so B(omega_max) being 20-50 % of the peak is
 * physics, not truncation; the fit carries such a tail on with its own decay.
 */
export const DAMPING_TAIL_NEGLIGIBLE = 0.05;
export const DAMPING_TAIL_PEAK_RATIO = 1.5;
/**
 * A decay exponent measured at least this large over the top of the grid shows the tail already
 * decaying, wherever the peak is: the peak-ratio rule then does not apply. (The built-in B44 at
 * drafts 2.14-2.22 m peaks at 2.80-2.85 rad/s, so 4 rad/s is only 1.40-1.43 times the peak's, but
 * it falls as omega^-2.8 to omega^-3.0 there; the rule alone fired on every run at those drafts.)
 */
export const DAMPING_TAIL_ESTABLISHED = 2;

function median(v: number[]): number {
  const s = v.slice().sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
}

export function dampingTailWarnings(db: HydroDatabase): ModelWarning[] {
  const last = db.omega.length - 1, wN = db.omega[last];
  const notDecaying: string[] = [];
  const noise = noiseLevelDofs(db, db.addedMassInfinite);
  for (let i = 0; i < 6; i++) {
    if (noise[i]) continue;
    let bmax = 0, wPeak = 0;
    const lo: number[] = [], hi: number[] = [], wl: number[] = [], wh: number[] = [];
    for (let k = 0; k <= last; k++) {
      const b = Math.abs(db.radiationDamping[k][i * 7]), w = db.omega[k];
      if (b > bmax) { bmax = b; wPeak = w; }
      if (w >= 0.85 * wN) { hi.push(b); wh.push(w); } else if (w >= 0.7 * wN) { lo.push(b); wl.push(w); }
    }
    if (!(bmax > 0) || hi.length === 0) continue;
    const bEnd = median(hi);
    if (bEnd <= DAMPING_TAIL_NEGLIGIBLE * bmax) continue;
    const w2 = median(wh), w1 = lo.length ? median(wl) : w2;
    const p = lo.length && w2 > w1 ? log(median(lo) / bEnd) / log(w2 / w1) : 0;
    if (!(p >= 1) || (wN < DAMPING_TAIL_PEAK_RATIO * wPeak && !(p >= DAMPING_TAIL_ESTABLISHED))) {
      notDecaying.push(`B${i + 1}${i + 1} ${(100 * bEnd / bmax).toFixed(0)} % of its peak at ${wPeak.toFixed(2)} rad/s, decay exponent ${Number.isFinite(p) ? p.toFixed(1) : 'n/a'}`);
    }
  }
  if (!notDecaying.length) return [];
  return [{ code: 'hydro.damping_not_decaying', message: `${db.name}: the damping has not decayed by the last frequency ${wN.toFixed(2)} rad/s (${notDecaying.join('; ')}; wanted: the last frequency at least ${DAMPING_TAIL_PEAK_RATIO} times the peak's and B falling at least as 1/omega there): the radiation kernel is truncated.` }];
}

/**
 * What the fit leaves out (docs/hydrodynamics.md §4.3). Radiation damping is passive (a body
 * radiates energy, it never absorbs it from the sea at rest): the symmetric part of B(omega) is
 * positive semi-definite. A frequency is non-passive when that part, each DOF scaled by its peak
 * diagonal damping (B_ij / sqrt(peak_i peak_j): dimensionless), has an eigenvalue below
 * -PASSIVITY_TOLERANCE, beyond the BEM's own accuracy (a small damping passing through zero, the
 * couplings' reciprocity error: ~1 % on the built-in barge). Such points are panel artefacts
 * (waves short against the panels, irregular frequencies), and a fit through them gets nearly
 * undamped poles: a kernel ringing for minutes, and an explicit step bounded by those poles.
 * Left out:
 *  - every frequency above the database's mesh limit (meshOmegaMax_rad_s), where it states one;
 *  - when the first non-passive frequency lies above every diagonal damping peak (the short-wave
 *    end, where a mesh stops resolving the waves), it and every frequency above it;
 *  - any other non-passive frequency, alone.
 * Unless fewer than MIN_FIT_FREQUENCIES would stay (then nothing is left out and the warning says so).
 */
export const PASSIVITY_TOLERANCE = 0.02;
export const MIN_FIT_FREQUENCIES = 8;

export interface RadiationDataScreen {
  /** Per frequency of db.omega: 1 where the fit uses it. */
  readonly used: Uint8Array;
  readonly warnings: readonly ModelWarning[];
}

/** Frequencies as compact ranges of grid points ("3.25, 3.40-3.50"). */
function frequencyList(omega: Float64Array, ks: number[]): string {
  const parts: string[] = [];
  for (let m = 0; m < ks.length; m++) {
    let e = m;
    while (e + 1 < ks.length && ks[e + 1] === ks[e] + 1) e++;
    parts.push(e > m ? `${omega[ks[m]].toFixed(2)}-${omega[ks[e]].toFixed(2)}` : omega[ks[m]].toFixed(2));
    m = e;
  }
  return parts.join(', ');
}

export function screenRadiationData(db: HydroDatabase): RadiationDataScreen {
  const N = db.omega.length;
  const peak = new Float64Array(6), wPeak = new Float64Array(6);
  for (let k = 0; k < N; k++) for (let i = 0; i < 6; i++) {
    const b = db.radiationDamping[k][i * 7];
    if (b > peak[i]) { peak[i] = b; wPeak[i] = db.omega[k]; }
  }
  // A noise-level DOF (noise.ts) is not judged: scaled by its own tiny peak, round-off looks non-passive.
  const noise = noiseLevelDofs(db, db.addedMassInfinite);
  const scale = Float64Array.from(peak, (p, i) => (p > 0 && !noise[i] ? 1 / Math.sqrt(p) : 0));
  // Per frequency: the lowest eigenvalue of the scaled symmetric part, and what shows it.
  const lowest = new Float64Array(N);
  const detail: string[] = [];
  const S = new Float64Array(36);
  for (let k = 0; k < N; k++) {
    const B = db.radiationDamping[k];
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) S[i * 6 + j] = 0.5 * (B[i * 6 + j] + B[j * 6 + i]) * scale[i] * scale[j];
    let worstDiag = 0, worstDof = -1;
    for (let i = 0; i < 6; i++) if (S[i * 7] < worstDiag) { worstDiag = S[i * 7]; worstDof = i; }
    const ev = symmetricEigenvalues(S, 6);
    lowest[k] = Math.min(...ev);
    detail.push(worstDiag < -PASSIVITY_TOLERANCE
      ? `B${worstDof + 1}${worstDof + 1} = ${(100 * worstDiag).toFixed(1)} % of its peak`
      : `an eigenvalue of the damping matrix ${(100 * lowest[k]).toFixed(1)} % of the peak damping`);
  }
  const used = new Uint8Array(N).fill(1);
  const parts: string[] = [];
  const mesh = db.meshOmegaMax_rad_s;
  if (mesh != null && Number.isFinite(mesh)) {
    const above: number[] = [];
    for (let k = 0; k < N; k++) if (db.omega[k] > mesh) { used[k] = 0; above.push(k); }
    if (above.length) parts.push(`above ${mesh.toFixed(2)} rad/s (${above.length} frequencies), the highest frequency its panel mesh resolves`);
  }
  const nonPassive: number[] = [];
  for (let k = 0; k < N; k++) if (used[k] && lowest[k] < -PASSIVITY_TOLERANCE) nonPassive.push(k);
  if (nonPassive.length) {
    const first = nonPassive[0];
    if (db.omega[first] > Math.max(...wPeak)) {
      const tail: number[] = [];
      for (let k = first; k < N; k++) if (used[k]) { used[k] = 0; tail.push(k); }
      parts.push(`from ${db.omega[first].toFixed(2)} rad/s up (${tail.length} frequencies), where the damping is first non-passive (${detail[first]}) above every diagonal damping peak: the short-wave end, where the mesh stops resolving the waves`);
    } else {
      for (const k of nonPassive) used[k] = 0;
      parts.push(`${frequencyList(db.omega, nonPassive)} rad/s, where the damping is non-passive (${nonPassive.map((k) => `${db.omega[k].toFixed(2)}: ${detail[k]}`).join('; ')})`);
    }
  }
  const kept = used.reduce((s, u) => s + u, 0);
  if (!parts.length) return { used, warnings: [] };
  if (kept < MIN_FIT_FREQUENCIES) {
    return { used: new Uint8Array(N).fill(1), warnings: [{ code: 'hydro.radiation_data_left_out', message: `${db.name}: the radiation damping is not physical ${parts.join('; ')}, but leaving it out would keep only ${kept} of ${N} frequencies (at least ${MIN_FIT_FREQUENCIES} are needed): the fit uses every frequency.` }] };
  }
  const definition = nonPassive.length ? ` (non-passive: the damping matrix, scaled by the peak diagonal damping, has an eigenvalue below -${100 * PASSIVITY_TOLERANCE} %)` : '';
  return { used, warnings: [{ code: 'hydro.radiation_data_left_out', message: `${db.name}: the radiation fit leaves out ${N - kept} of ${N} frequencies, keeping ${kept}: ${parts.join('; ')}${definition}.` }] };
}

interface PairData {
  readonly omega: Float64Array;
  readonly A: Float64Array;
  readonly B: Float64Array;
  readonly Ainf: number;
  /** Least-squares weight per frequency (the plan's band), null: uniform. */
  readonly rowWeight: Float64Array | null;
}

function bandWeights(omega: Float64Array, band: RadiationFitBand | null | undefined): Float64Array | null {
  if (!band) return null;
  return Float64Array.from(omega, (w) => (w >= band.lo_rad_s && w <= band.hi_rad_s ? 1 : band.outside));
}

/** The pair's data at the frequencies the screen keeps (all, when `used` is null). */
function pairData(db: HydroDatabase, i: number, j: number, band: RadiationFitBand | null, used: Uint8Array | null): PairData {
  const ks: number[] = [];
  for (let k = 0; k < db.omega.length; k++) if (!used || used[k]) ks.push(k);
  const omega = Float64Array.from(ks, (k) => db.omega[k]);
  const A = Float64Array.from(ks, (k) => db.addedMass[k][i * 6 + j]);
  const B = Float64Array.from(ks, (k) => db.radiationDamping[k][i * 6 + j]);
  return { omega, A, B, Ainf: db.addedMassInfinite[i * 6 + j], rowWeight: bandWeights(omega, band) };
}

function kMagnitude(d: PairData): number {
  let m = 0;
  for (let k = 0; k < d.omega.length; k++) {
    const kr = d.B[k], ki = d.omega[k] * (d.A[k] - d.Ainf);
    m = Math.max(m, Math.sqrt(kr * kr + ki * ki));
  }
  return m;
}

interface Candidate {
  fit: PairFit;
  score: number;
}

/** Denominator of order n by SK-weighted linearised LS, in s' = s/w0; returns monic coefficients or null. */
function fitDenominator(d: PairData, n: number, w0: number, scale: number, wB: number, wA: number): Float64Array | null {
  const N = d.omega.length;
  const unknowns = (n - 1) + n; // p_1..p_{n-1}, q_0..q_{n-1}
  let q: Float64Array | null = null;
  const powR = new Float64Array(n + 1), powI = new Float64Array(n + 1);
  for (let iter = 0; iter < SK_ITERATIONS; iter++) {
    const W = new Float64Array(2 * N * unknowns), rhs = new Float64Array(2 * N);
    for (let k = 0; k < N; k++) {
      const w = d.omega[k] / w0;
      const Kr = d.B[k] / scale, Ki = (d.omega[k] * (d.A[k] - d.Ainf)) / scale;
      // SK weight 1/|Q_prev(i w)|
      let weight = 1;
      if (q) {
        let qr = 0, qi = 0, pr = 1, pi = 0; // (i w)^m accumulated
        for (let m = 0; m <= n; m++) {
          const c = m === n ? 1 : q[m];
          qr += c * pr; qi += c * pi;
          const t = -pi * w; pi = pr * w; pr = t;
        }
        weight = 1 / Math.max(Math.sqrt(qr * qr + qi * qi), 1e-300);
      }
      const oR = 2 * k * unknowns, oI = oR + unknowns;
      // powers of i w
      let pr = 1, pi = 0;
      for (let m = 0; m <= n; m++) { powR[m] = pr; powI[m] = pi; const t = -pi * w; pi = pr * w; pr = t; }
      if (d.rowWeight) weight *= d.rowWeight[k];
      const fR = weight * wB, fI = (weight * wA) / Math.max(w, 1e-6);
      for (let m = 1; m <= n - 1; m++) { W[oR + m - 1] = powR[m] * fR; W[oI + m - 1] = powI[m] * fI; }
      for (let m = 0; m < n; m++) {
        // - K (i w)^m
        W[oR + n - 1 + m] = -(Kr * powR[m] - Ki * powI[m]) * fR;
        W[oI + n - 1 + m] = -(Kr * powI[m] + Ki * powR[m]) * fI;
      }
      const yR = Kr * powR[n] - Ki * powI[n], yI = Kr * powI[n] + Ki * powR[n];
      rhs[2 * k] = yR * fR; rhs[2 * k + 1] = yI * fI;
    }
    const x = leastSquares(W, rhs, unknowns);
    if (!x) return q;
    q = x.slice(n - 1);
  }
  return q;
}

/** Residues for fixed physical poles by weighted LS; null when singular. */
function fitResidues(d: PairData, real: number[], cplx: { re: number; im: number }[], scale: number, wB: number, wA: number): PairFit | null {
  const N = d.omega.length;
  const nr = real.length, nc = cplx.length;
  const unknowns = nr + 2 * nc;
  const basis = (w: number, outR: Float64Array, outI: Float64Array) => {
    for (let m = 0; m < nr; m++) {
      const p = real[m], den = p * p + w * w;
      outR[m] = -p / den; outI[m] = -w / den; // 1/(i w - p)
    }
    for (let m = 0; m < nc; m++) {
      const a1 = -2 * cplx[m].re, a0 = cplx[m].re * cplx[m].re + cplx[m].im * cplx[m].im;
      // 1/(a0 - w^2 + i a1 w) and (i w)/(...)
      const dr = a0 - w * w, di = a1 * w, den = dr * dr + di * di;
      const br = dr / den, bi = -di / den;
      outR[nr + 2 * m] = br; outI[nr + 2 * m] = bi;
      outR[nr + 2 * m + 1] = -w * bi; outI[nr + 2 * m + 1] = w * br;
    }
  };
  const bR = new Float64Array(unknowns), bI = new Float64Array(unknowns);
  const W = new Float64Array((2 * N + 1) * unknowns), rhs = new Float64Array(2 * N + 1);
  for (let k = 0; k < N; k++) {
    const w = d.omega[k];
    basis(w, bR, bI);
    const rw = d.rowWeight ? d.rowWeight[k] : 1;
    const fR = wB * rw, fI = (wA * rw) / w;
    const oR = 2 * k * unknowns, oI = oR + unknowns;
    for (let c = 0; c < unknowns; c++) { W[oR + c] = bR[c] * fR; W[oI + c] = bI[c] * fI; }
    rhs[2 * k] = (d.B[k] / scale) * fR; rhs[2 * k + 1] = ((w * (d.A[k] - d.Ainf)) / scale) * fI;
  }
  // K(0) = 0, weighted like many frequencies.
  basis(0, bR, bI);
  const big = 100 * Math.sqrt(N) * Math.max(wB, wA / d.omega[0]);
  for (let c = 0; c < unknowns; c++) W[2 * N * unknowns + c] = bR[c] * big;
  const x = leastSquares(W, rhs, unknowns);
  if (!x) return null;
  const realResidues: number[] = [];
  for (let m = 0; m < nr; m++) realResidues.push(x[m] * scale);
  const complexResidues: { re: number; im: number }[] = [];
  for (let m = 0; m < nc; m++) {
    // (c1 s + c0)/(s^2 + a1 s + a0): residue at p = (c1 p + c0)/(2 i Im p)
    const c0 = x[nr + 2 * m] * scale, c1 = x[nr + 2 * m + 1] * scale;
    const p = cplx[m];
    const nr_ = c1 * p.re + c0, ni = c1 * p.im;
    complexResidues.push({ re: ni / (2 * p.im), im: -nr_ / (2 * p.im) });
  }
  const fit: PairFit = { i: 0, j: 0, order: nr + 2 * nc, r2A: 0, r2B: 0, realPoles: real, realResidues, complexPoles: cplx, complexResidues };
  const Ahat = new Float64Array(N), Bhat = new Float64Array(N), o = new Float64Array(2);
  for (let k = 0; k < N; k++) {
    evaluatePair(fit, d.omega[k], o);
    Bhat[k] = o[0]; Ahat[k] = d.Ainf + o[1] / d.omega[k];
  }
  return { ...fit, r2A: rSquared(d.A, Ahat), r2B: rSquared(d.B, Bhat) };
}

function fitOrder(d: PairData, n: number): PairFit | null {
  const scale = kMagnitude(d);
  if (!(scale > 0)) return null;
  const sB = Math.sqrt(variance(d.B)) / scale, sA = Math.sqrt(variance(d.A)) / scale;
  const wB = 1 / Math.max(sB, 1e-12), wA = 1 / Math.max(sA, 1e-12);
  // Frequency scale: where |K| peaks (conditioning of the polynomial LS).
  let w0 = d.omega[0], best = -1;
  for (let k = 0; k < d.omega.length; k++) {
    const kr = d.B[k], ki = d.omega[k] * (d.A[k] - d.Ainf), m = kr * kr + ki * ki;
    if (m > best) { best = m; w0 = d.omega[k]; }
  }
  // Dimensionless weights on A: the A residual is divided by omega in physical units.
  const q = fitDenominator(d, n, w0, scale, wB, wA * w0);
  if (!q) return null;
  const roots = polynomialRoots(q);
  const real: number[] = [];
  const cplx: { re: number; im: number }[] = [];
  for (const r of roots) {
    let re = r.re * w0;
    const im = r.im * w0, mag = Math.sqrt(re * re + im * im);
    if (!Number.isFinite(mag) || mag === 0) continue;
    // Stability enforced: unstable poles reflected; a complex pole has at least the damping ratio
    // MIN_POLE_DAMPING_RATIO (beyond the data used, MIN_POLE_DAMPING_RATIO_BEYOND_DATA) at the same |p|.
    if (re > 0) re = -re;
    if (Math.abs(im) <= 1e-7 * mag) { real.push(re < 0 ? re : -1e-3 * mag); continue; }
    if (!(im > 0)) continue;
    const zmin = mag > d.omega[d.omega.length - 1] ? MIN_POLE_DAMPING_RATIO_BEYOND_DATA : MIN_POLE_DAMPING_RATIO;
    if (re > -zmin * mag) cplx.push({ re: -zmin * mag, im: mag * Math.sqrt(1 - zmin * zmin) });
    else cplx.push({ re, im });
  }
  if (real.length + cplx.length === 0) return null;
  return fitResidues(d, real, cplx, scale, wB, wA);
}

function fitPair(d: PairData): Candidate | null {
  let best: Candidate | null = null;
  for (let n = MIN_ORDER; n <= MAX_ORDER; n++) {
    const f = fitOrder(d, n);
    if (!f || !Number.isFinite(f.r2A) || !Number.isFinite(f.r2B)) continue;
    const score = Math.min(f.r2A, f.r2B);
    if (!best || score > best.score + 1e-9) best = { fit: f, score };
    if (score >= R2_GOAL) break;
  }
  return best;
}

/**
 * One kernel's fit from its own data (a coupling kernel between two bodies of a multi-body
 * database: hydro/coupling.ts), by the order search a body's own pairs get; i and j are 0 (the
 * caller sets them). Null: no stable fit at any order.
 */
export function fitKernel(omega: Float64Array, A: Float64Array, B: Float64Array, Ainf: number): { fit: PairFit; score: number } | null {
  return fitPair({ omega, A, B, Ainf, rowWeight: null });
}

/** max over the frequencies of |K(i omega)| = |B + i omega (A - A_inf)|: what a kernel is judged negligible by. */
export function kernelMagnitude(omega: Float64Array, A: Float64Array, B: Float64Array, Ainf: number): number {
  return kMagnitude({ omega, A, B, Ainf, rowWeight: null });
}

/**
 * A fixed fit structure (issue 11, live draft changes): which pairs are fitted and at which order.
 * fitRadiation with a plan fits exactly these pairs at exactly these orders (no order search, no
 * negligible-pair test), so databases of one family (the built-in barge at every draft) give the
 * same state layout. planRadiationOrders derives one from a set of databases.
 */
export type { RadiationFitPlan } from './database.ts';

/** The significant pairs of a database (row-major) and the negligible ones. */
function significantPairs(db: HydroDatabase, band: RadiationFitBand | null, used: Uint8Array | null): { data: PairData[]; fitted: { i: number; j: number }[]; skipped: { i: number; j: number }[] } {
  const data: PairData[] = [];
  const mag = new Float64Array(36);
  for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) {
    const d = pairData(db, i, j, band, used);
    data.push(d);
    mag[i * 6 + j] = kMagnitude(d);
  }
  const fitted: { i: number; j: number }[] = [], skipped: { i: number; j: number }[] = [];
  const noise = noiseLevelDofs(db, db.addedMassInfinite);
  for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) {
    const ref = Math.sqrt(mag[i * 7] * mag[j * 7]);
    if (noise[i] || noise[j] || !(ref > 0) || !(mag[i * 6 + j] > NEGLIGIBLE_PAIR * ref)) skipped.push({ i, j });
    else fitted.push({ i, j });
  }
  return { data, fitted, skipped };
}

/**
 * The last fit of each database object (and the plan it was made with): the same database is
 * fitted again at every load of a run, every RAO case and every reset (10-40 ms each, most of a
 * run's set-up); a fit is a function of the database and the plan alone and is never changed
 * after it is made, so the cached one is the one a new fit would give.
 */
const FITS = new WeakMap<HydroDatabase, { readonly plan: RadiationFitPlan | null; readonly fit: RadiationFit }>();

/** Fits every significant DOF pair of the database (or the plan's pairs at the plan's orders). */
export function fitRadiation(db: HydroDatabase, plan: RadiationFitPlan | null = db.radiationFitPlan ?? null): RadiationFit {
  const last = FITS.get(db);
  if (last && last.plan === plan) return last.fit;
  const fit = fitRadiationAnew(db, plan);
  FITS.set(db, { plan, fit });
  return fit;
}

/**
 * Puts a fit made elsewhere (the built-in database's stored fit at its default draft) in
 * fitRadiation's cache: the caller vouches that fitRadiationAnew(db, plan) gives the same.
 */
export function rememberFit(db: HydroDatabase, plan: RadiationFitPlan | null, fit: RadiationFit): void {
  FITS.set(db, { plan, fit });
}

/** A fit as plain JSON (shortest round-trip numbers: the same doubles when read back). */
export function fitToJson(fit: RadiationFit): unknown {
  return { ...fit, frequencyUsed: Array.from(fit.frequencyUsed) };
}

/** fitToJson's output back as a fit. */
export function fitFromJson(json: unknown): RadiationFit {
  const f = json as Omit<RadiationFit, 'frequencyUsed'> & { frequencyUsed: number[] };
  return { ...f, frequencyUsed: Uint8Array.from(f.frequencyUsed) };
}

/**
 * A fingerprint of what a fit reads from a database (omega, A, B, A_inf, the flag): two 32-bit
 * FNV-1a hashes of their bytes, as hex, so a stored fit is used only with the very data it was
 * made from.
 */
export function fitInputFingerprint(db: HydroDatabase): string {
  let h1 = 0x811c9dc5 | 0, h2 = 0x01000193 ^ 0x5bd1e995;
  const add = (a: Float64Array) => {
    const w = new Uint32Array(a.buffer, a.byteOffset, a.length * 2);
    for (let i = 0; i < w.length; i++) {
      h1 = Math.imul(h1 ^ w[i], 0x01000193);
      h2 = Math.imul(h2 ^ w[i] ^ (i & 0xff), 0x01000193);
    }
  };
  add(db.omega);
  for (let k = 0; k < db.omega.length; k++) { add(db.addedMass[k]); add(db.radiationDamping[k]); }
  add(db.addedMassInfinite);
  const hex = (x: number) => (x >>> 0).toString(16).padStart(8, '0');
  return `${hex(h1)}${hex(h2)}${db.artefactsDocumented ? 'd' : ''}`;
}

/** fitRadiation without its cache (the stored fit's generator and check use it). */
export function fitRadiationAnew(db: HydroDatabase, plan: RadiationFitPlan | null): RadiationFit {
  const screen = screenRadiationData(db);
  const warnings: ModelWarning[] = [...dampingTailWarnings(db), ...(db.artefactsDocumented ? [] : screen.warnings)];
  const notes: ModelWarning[] = db.artefactsDocumented ? [...screen.warnings] : [];
  const sig = significantPairs(db, plan?.band ?? null, screen.used);
  const data = sig.data;
  let fitted = sig.fitted, skipped = sig.skipped;
  const orderOf = new Int32Array(36);
  if (plan) {
    fitted = plan.pairs.map((p) => ({ i: p.i, j: p.j }));
    for (const p of plan.pairs) orderOf[p.i * 6 + p.j] = p.order;
    skipped = [];
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) if (orderOf[i * 6 + j] === 0) skipped.push({ i, j });
  }
  const pairs: PairFit[] = [];
  const cache = new Map<string, PairFit>();
  for (const { i, j } of fitted) {
    const d = data[i * 6 + j];
    // A symmetric partner already fitted to the same data (and, with a plan, at the same order) is reused.
    const partner = cache.get(`${j},${i}`);
    if (partner && sameData(d, data[j * 6 + i]) && (!plan || orderOf[j * 6 + i] === orderOf[i * 6 + j])) { pairs.push({ ...partner, i, j }); continue; }
    const c = plan ? fitAtOrder(d, orderOf[i * 6 + j]) : fitPair(d);
    if (!c) {
      warnings.push({ code: 'hydro.fit_failed', message: `${db.name}: no stable fit of the radiation kernel of pair (${i + 1}, ${j + 1}); its memory is left out.` });
      skipped.push({ i, j });
      continue;
    }
    const f: PairFit = { ...c.fit, i, j };
    if (c.score < R2_TARGET) {
      warnings.push({ code: 'hydro.fit_r2', message: `${db.name}: radiation fit of pair (${i + 1}, ${j + 1}) reaches only R^2(A) = ${f.r2A.toFixed(4)}, R^2(B) = ${f.r2B.toFixed(4)} at order ${f.order} (target ${R2_TARGET}${plan ? ', order fixed by the database' : ` by order ${MAX_ORDER}`}).` });
    }
    cache.set(`${i},${j}`, f);
    pairs.push(f);
  }
  const stateCount = pairs.reduce((s, p) => s + p.realPoles.length + 2 * p.complexPoles.length, 0);
  return { pairs, skipped, warnings, notes, stateCount, frequencyUsed: screen.used };
}

function fitAtOrder(d: PairData, n: number): Candidate | null {
  const f = fitOrder(d, n);
  if (!f || !Number.isFinite(f.r2A) || !Number.isFinite(f.r2B) || f.realPoles.length + 2 * f.complexPoles.length !== n) return null;
  return { fit: f, score: Math.min(f.r2A, f.r2B) };
}

/**
 * One fit structure for a family of databases (the built-in barge at its planning drafts): the
 * pairs and orders that the free search (fitRadiation without a plan) picks for the reference
 * database `reference`, and each pair's worst score min(R^2(A), R^2(B)) over all the databases at
 * that order. scripts/bem/fit-plan.ts starts from it and then chooses the orders and band by the
 * fitted-vs-database RAO criterion (src/physics/analysis/fitRao.ts). (Picking per pair
 * the order best in the worst case instead was measured to move the time-domain beam-sea roll RAO
 * at 2 rad/s, T = 3 m, 3.5 % off the frequency domain: those pointwise errors matter more than R^2.)
 * Offline work.
 */
export function planRadiationOrders(dbs: readonly HydroDatabase[], reference: HydroDatabase): RadiationFitPlan & { readonly worstScore: readonly number[] } {
  const ref = fitRadiation(reference, null);
  const pairs = ref.pairs.map((p) => ({ i: p.i, j: p.j, order: p.order }));
  const sigs = dbs.map((db) => significantPairs(db, null, screenRadiationData(db).used));
  const worstScore = pairs.map((p) => {
    let worst = Infinity;
    for (const s of sigs) {
      const c = fitAtOrder(s.data[p.i * 6 + p.j], p.order);
      worst = Math.min(worst, c ? c.score : -Infinity);
    }
    return worst;
  });
  return { pairs, worstScore };
}

function sameData(a: PairData, b: PairData): boolean {
  let m = 0, d = 0;
  for (let k = 0; k < a.omega.length; k++) {
    m = Math.max(m, Math.abs(a.A[k] - a.Ainf), Math.abs(a.B[k]));
    d = Math.max(d, Math.abs(a.A[k] - a.Ainf - (b.A[k] - b.Ainf)), Math.abs(a.B[k] - b.B[k]));
  }
  return d <= 1e-9 * m;
}

// ------------------------------------------------------------------------------------------------
// The hot-loop form: mu = sum over pairs of the block outputs, states integrated with the vessel's.

/**
 * The radiation states in modal form. A real pole p: x' = p x + nu_j, mu_i += r x. A complex pair
 * (s^2 + a1 s + a0, numerator c1 s + c0), scaled with w_n = sqrt(a0) so both states are of the
 * size nu_j / w_n:  z1' = w_n z2,  z2' = -w_n z1 - a1 z2 + nu_j,  mu_i += (c0/w_n) z1 + c1 z2.
 */
export class RadiationMemory {
  readonly stateCount: number;
  readonly fit: RadiationFit;
  /**
   * Per state: the input DOF j, the output DOF i, the state's gain into mu_i (|r| or |c0/w_n|,
   * |c1|) and the block's time scale 1/|p| (s): what its absolute tolerance is made of.
   */
  readonly stateInput: Int32Array;
  readonly stateOutput: Int32Array;
  readonly stateGain: Float64Array;
  readonly stateTimeScale: Float64Array;
  private readonly nBlocks: number;
  private readonly kind: Uint8Array;
  private readonly out: Int32Array;
  private readonly off: Int32Array;
  private readonly a0: Float64Array;
  private readonly a1: Float64Array;
  private readonly c0: Float64Array;
  private readonly c1: Float64Array;
  // The hot loop's layout (evaluate): per pair [output DOF, input DOF, first state, real blocks,
  // complex blocks] (a pair's states are contiguous, real poles first), and the coefficients packed
  // per block, [pole, gain] and [w_n, a1, c0/w_n, c1]: no branch on the kind, and a pair's outputs
  // summed in a register (the same additions in the same order as block by block).
  private readonly pairLayout: Int32Array;
  private readonly realCoef: Float64Array;
  private readonly complexCoef: Float64Array;

  constructor(fit: RadiationFit) {
    this.fit = fit;
    const blocks: { kind: 1 | 2; i: number; j: number; a0: number; a1: number; c0: number; c1: number }[] = [];
    for (const p of fit.pairs) {
      p.realPoles.forEach((pole, m) => blocks.push({ kind: 1, i: p.i, j: p.j, a0: pole, a1: 0, c0: p.realResidues[m], c1: 0 }));
      p.complexPoles.forEach((pole, m) => {
        const r = p.complexResidues[m];
        const wn = Math.sqrt(pole.re * pole.re + pole.im * pole.im);
        const c1 = 2 * r.re, c0 = -2 * (r.re * pole.re + r.im * pole.im);
        blocks.push({ kind: 2, i: p.i, j: p.j, a0: wn, a1: -2 * pole.re, c0: c0 / wn, c1 });
      });
    }
    this.nBlocks = blocks.length;
    this.kind = Uint8Array.from(blocks.map((b) => b.kind));
    this.out = Int32Array.from(blocks.map((b) => b.i));
    this.a0 = Float64Array.from(blocks.map((b) => b.a0));
    this.a1 = Float64Array.from(blocks.map((b) => b.a1));
    this.c0 = Float64Array.from(blocks.map((b) => b.c0));
    this.c1 = Float64Array.from(blocks.map((b) => b.c1));
    const off: number[] = [];
    const si: number[] = [], so: number[] = [], sg: number[] = [], ts: number[] = [];
    let o = 0;
    for (const b of blocks) {
      off.push(o);
      const scaleT = b.kind === 1 ? 1 / Math.abs(b.a0) : 1 / b.a0;
      for (let k = 0; k < b.kind; k++) { si.push(b.j); so.push(b.i); ts.push(scaleT); }
      if (b.kind === 1) sg.push(Math.abs(b.c0)); else sg.push(Math.abs(b.c0), Math.abs(b.c1));
      o += b.kind;
    }
    this.off = Int32Array.from(off);
    this.stateCount = o;
    this.stateInput = Int32Array.from(si);
    this.stateOutput = Int32Array.from(so);
    this.stateGain = Float64Array.from(sg);
    this.stateTimeScale = Float64Array.from(ts);
    // Blocks are listed pair by pair, each pair's real poles before its complex ones (above).
    this.pairLayout = new Int32Array(5 * fit.pairs.length);
    const rc: number[] = [], cc: number[] = [];
    let b = 0;
    fit.pairs.forEach((p, k) => {
      const nr = p.realPoles.length, nc = p.complexPoles.length;
      this.pairLayout.set([p.i, p.j, nr + nc > 0 ? this.off[b] : 0, nr, nc], 5 * k);
      for (let m = 0; m < nr; m++, b++) rc.push(this.a0[b], this.c0[b]);
      for (let m = 0; m < nc; m++, b++) cc.push(this.a0[b], this.a1[b], this.c0[b], this.c1[b]);
    });
    this.realCoef = Float64Array.from(rc);
    this.complexCoef = Float64Array.from(cc);
  }

  /**
   * mu (6, written) from the states x[xo ..], and their derivatives into dx[xo ..], driven by the
   * velocities nu[nuo .. nuo+5] (the seakeeping-frame velocities in the vessel model). Allocation-free.
   */
  evaluate(nu: Float64Array, nuo: number, x: Float64Array, xo: number, mu: Float64Array, dx: Float64Array): void {
    mu[0] = 0; mu[1] = 0; mu[2] = 0; mu[3] = 0; mu[4] = 0; mu[5] = 0;
    const layout = this.pairLayout, rc = this.realCoef, cc = this.complexCoef;
    let r = 0, c = 0;
    for (let q = 0; q < layout.length; q += 5) {
      const out = layout[q], u = nu[nuo + layout[q + 1]];
      let o = xo + layout[q + 2];
      let m = mu[out];
      for (const end = r + 2 * layout[q + 3]; r < end; r += 2, o++) {
        const s = x[o];
        dx[o] = rc[r] * s + u;
        m += rc[r + 1] * s;
      }
      for (const end = c + 4 * layout[q + 4]; c < end; c += 4, o += 2) {
        const z1 = x[o], z2 = x[o + 1], wn = cc[c];
        dx[o] = wn * z2;
        dx[o + 1] = -wn * z1 - cc[c + 1] * z2 + u;
        m += cc[c + 2] * z1 + cc[c + 3] * z2;
      }
      mu[out] = m;
    }
  }

  /** The poles of the modal blocks (a complex pair once, with im > 0): what bounds an explicit step. */
  poles(): { re: number; im: number }[] {
    const out: { re: number; im: number }[] = [];
    for (const p of this.fit.pairs) {
      for (const q of p.realPoles) out.push({ re: q, im: 0 });
      for (const q of p.complexPoles) out.push({ re: q.re, im: Math.abs(q.im) });
    }
    return out;
  }

  /**
   * Per fitted pair (fit.pairs order) its states' offset within the radiation states and its
   * modal blocks as small matrices (x' = A x + e_last u, mu_i += c x): for carryRadiationStates.
   */
  pairBlocks(): { i: number; j: number; offset: number; size: number; blocks: Block[] }[] {
    const out: { i: number; j: number; offset: number; size: number; blocks: Block[] }[] = [];
    let b = 0;
    for (const p of this.fit.pairs) {
      const count = p.realPoles.length + p.complexPoles.length;
      const blocks: Block[] = [];
      const offset = count > 0 ? this.off[b] : 0;
      let size = 0;
      for (let m = 0; m < count; m++, b++) {
        if (this.kind[b] === 1) blocks.push({ size: 1, A: Float64Array.of(this.a0[b]), c: Float64Array.of(this.c0[b]) });
        else blocks.push({ size: 2, A: Float64Array.of(0, this.a0[b], -this.a0[b], -this.a1[b]), c: Float64Array.of(this.c0[b], this.c1[b]) });
        size += this.kind[b];
      }
      out.push({ i: p.i, j: p.j, offset, size, blocks });
    }
    return out;
  }

  /** mu only (no derivatives), e.g. for output channels. */
  memoryForce(x: Float64Array, xo: number, mu: Float64Array): void {
    mu[0] = 0; mu[1] = 0; mu[2] = 0; mu[3] = 0; mu[4] = 0; mu[5] = 0;
    for (let b = 0; b < this.nBlocks; b++) {
      const o = xo + this.off[b];
      mu[this.out[b]] += this.kind[b] === 1 ? this.c0[b] * x[o] : this.c0[b] * x[o] + this.c1[b] * x[o + 1];
    }
  }
}

// ------------------------------------------------------------------------------------------------
// Carrying the memory over a change of the fit (a live draft change with the built-in database).

/** Gaussian elimination with partial pivoting, M (n x n, row-major) x = b in place of b; false when singular. */
function solveDense(M: Float64Array, b: Float64Array, n: number): boolean {
  for (let k = 0; k < n; k++) {
    let piv = k, best = Math.abs(M[k * n + k]);
    for (let r = k + 1; r < n; r++) if (Math.abs(M[r * n + k]) > best) { best = Math.abs(M[r * n + k]); piv = r; }
    if (!(best > 0)) return false;
    if (piv !== k) {
      for (let c = 0; c < n; c++) { const t = M[k * n + c]; M[k * n + c] = M[piv * n + c]; M[piv * n + c] = t; }
      const t = b[k]; b[k] = b[piv]; b[piv] = t;
    }
    for (let r = k + 1; r < n; r++) {
      const f = M[r * n + k] / M[k * n + k];
      if (f === 0) continue;
      for (let c = k; c < n; c++) M[r * n + c] -= f * M[k * n + c];
      b[r] -= f * b[k];
    }
  }
  for (let k = n - 1; k >= 0; k--) {
    let s = b[k];
    for (let c = k + 1; c < n; c++) s -= M[k * n + c] * b[c];
    b[k] = s / M[k * n + k];
  }
  return b.every(Number.isFinite);
}

interface Block { readonly size: number; readonly A: Float64Array; readonly c: Float64Array }

/**
 * Solves A1^T X + X A2 = -c1^T c2 for X (p x q, row-major): the cross Gramian int_0^inf
 * e^{A1^T t} c1^T c2 e^{A2 t} dt of two stable blocks.
 */
function crossGramian(b1: Block, b2: Block): Float64Array {
  const p = b1.size, q = b2.size, n = p * q;
  const M = new Float64Array(n * n), rhs = new Float64Array(n);
  for (let r = 0; r < p; r++) for (let c = 0; c < q; c++) {
    const row = r * q + c;
    rhs[row] = -b1.c[r] * b2.c[c];
    for (let m = 0; m < p; m++) M[row * n + m * q + c] += b1.A[m * p + r];
    for (let m = 0; m < q; m++) M[row * n + r * q + m] += b2.A[m * q + c];
  }
  if (!solveDense(M, rhs, n)) rhs.fill(0);
  return rhs;
}

/**
 * New radiation states for a changed fit (same pairs, same order per pair), from the old states:
 * per pair the states x' that reproduce the old memory force now (c' x' = c x) and, among those,
 * minimise int_0^inf (free response of the new block - free response of the old)^2 dt (the
 * observability and cross Gramians, Lyapunov and Sylvester equations of the modal blocks). So
 * the memory force is continuous at the change and what the past motion left in it fades as it
 * would have, under the new kernel. A pair whose fit did not change keeps its states exactly.
 * Returns an error message when the structures differ. Set-up work (allocates).
 */
export function carryRadiationStates(from: RadiationMemory, x: ArrayLike<number>, xo: number, to: RadiationMemory, out: Float64Array, oo: number): string | null {
  const a = from.pairBlocks(), b = to.pairBlocks();
  if (a.length !== b.length || from.stateCount !== to.stateCount) return `the radiation fit changed from ${from.stateCount} to ${to.stateCount} states`;
  for (let k = 0; k < a.length; k++) {
    const pa = a[k], pb = b[k];
    if (pa.i !== pb.i || pa.j !== pb.j || pa.size !== pb.size) return `the radiation fit changed structure at pair (${pa.i + 1}, ${pa.j + 1})`;
  }
  for (let k = 0; k < a.length; k++) {
    const pa = a[k], pb = b[k], n = pb.size;
    const xOld = new Float64Array(n);
    for (let s = 0; s < n; s++) xOld[s] = x[xo + pa.offset + s];
    if (sameBlocks(pa.blocks, pb.blocks)) { for (let s = 0; s < n; s++) out[oo + pb.offset + s] = xOld[s]; continue; }
    // KKT system [W c'^T; c' 0] [x'; lambda] = [X x; c x], W and X assembled block by block.
    const N = n + 1, M = new Float64Array(N * N), rhs = new Float64Array(N);
    let ro = 0;
    for (const bi of pb.blocks) {
      let co = 0;
      for (const bj of pb.blocks) {
        const W = crossGramian(bi, bj);
        for (let r = 0; r < bi.size; r++) for (let c = 0; c < bj.size; c++) M[(ro + r) * N + co + c] = W[r * bj.size + c];
        co += bj.size;
      }
      co = 0;
      for (const bj of pa.blocks) {
        const X = crossGramian(bi, bj);
        for (let r = 0; r < bi.size; r++) for (let c = 0; c < bj.size; c++) rhs[ro + r] += X[r * bj.size + c] * xOld[co + c];
        co += bj.size;
      }
      ro += bi.size;
    }
    // A small ridge on W: directions the new output hardly sees get no large states.
    let trace = 0;
    for (let s = 0; s < n; s++) trace += M[s * N + s];
    for (let s = 0; s < n; s++) M[s * N + s] += 1e-10 * (trace / n);
    let muOld = 0, cs = 0;
    for (const bj of pa.blocks) { for (let c = 0; c < bj.size; c++) muOld += bj.c[c] * xOld[cs + c]; cs += bj.size; }
    cs = 0;
    for (const bi of pb.blocks) { for (let c = 0; c < bi.size; c++) { M[(cs + c) * N + n] = bi.c[c]; M[n * N + cs + c] = bi.c[c]; } cs += bi.size; }
    rhs[n] = muOld;
    if (!solveDense(M, rhs, N)) return `the radiation states of pair (${pb.i + 1}, ${pb.j + 1}) could not be carried over`;
    for (let s = 0; s < n; s++) out[oo + pb.offset + s] = rhs[s];
  }
  return null;
}

function sameBlocks(a: readonly Block[], b: readonly Block[]): boolean {
  if (a.length !== b.length) return false;
  for (let k = 0; k < a.length; k++) {
    if (a[k].size !== b[k].size) return false;
    for (let m = 0; m < a[k].A.length; m++) if (a[k].A[m] !== b[k].A[m]) return false;
    for (let m = 0; m < a[k].c.length; m++) if (a[k].c[m] !== b[k].c[m]) return false;
  }
  return true;
}
