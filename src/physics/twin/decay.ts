/**
 * Decay analysis of a record (measured or simulated): the extremes of each half cycle, the
 * extinction (Froude) curve and the equivalent linear damping against amplitude.
 *
 * Half cycles: the signal y (about 0) is in state +1 above +delta and -1 below -delta, delta = 5 %
 * of its largest |y| (so noise near zero makes no crossings); a half cycle is a run of one state
 * between two changes (the first, which holds the release, and the last, which may be cut, are
 * left out). Its extreme is the largest |y| refined by the parabola through it and its neighbours.
 *
 * Extinction curve: for successive extremes phi_n, phi_n+1 (opposite signs), the decrement
 * dphi = |phi_n| - |phi_n+1| against the mean amplitude phi_m = (|phi_n| + |phi_n+1|) / 2, fitted
 * by least squares (no intercept) as dphi = a phi_m + b phi_m^2. For
 *   phi'' + 2 alpha phi' + beta |phi'| phi' + omega^2 phi = 0
 * an energy balance over a half cycle gives a = pi alpha / omega, b = 4 beta / 3, so alpha =
 * a omega / pi, beta = 3 b / 4 (per unit of phi), and the equivalent linear damping ratio at the
 * amplitude phi_a is zeta_eq = alpha / omega + 4 omega beta phi_a / (3 pi omega) = (a + b phi_a) / pi.
 * Each half cycle's own zeta (the points) is from its decrement exactly: x = 2 atanh(dphi / (2 phi_m)),
 * zeta = x / sqrt(pi^2 + x^2). With the vessel's inertia I (I44 + A44, kg m^2 for roll, phi in rad)
 * the dimensional coefficients are B_linear = 2 alpha I and B_quadratic = beta I.
 */
import { atanh } from '../math/detmath.ts';

export interface Extreme { readonly t: number; readonly value: number }

export interface ExtinctionPoint {
  /** Mean amplitude of the half cycle (channel unit). */
  readonly amplitude: number;
  /** Decrement |phi_n| - |phi_n+1| (channel unit). */
  readonly decrement: number;
  /** The half cycle's equivalent linear damping ratio. */
  readonly zeta: number;
}

export interface RecordDecay {
  readonly extremes: readonly Extreme[];
  /** Twice the mean spacing of the extremes (s); null with fewer than 2 extremes. */
  readonly period_s: number | null;
  readonly points: readonly ExtinctionPoint[];
  /** dphi = a phi_m + b phi_m^2: a (-), b (per channel unit); null with fewer than 2 points. */
  readonly a: number | null;
  readonly b: number | null;
  /** alpha = a omega / pi (1/s), beta = 3 b / 4 (per channel unit); null without a period. */
  readonly alpha_per_s: number | null;
  readonly beta_per_unit: number | null;
  /** Linear damping ratio a / pi (the fit's zero-amplitude limit). */
  readonly zeta_linear: number | null;
}

/** The equivalent linear damping ratio of the fitted extinction curve at amplitude phi_a. */
export function equivalentZeta(d: RecordDecay, amplitude: number): number | null {
  return d.a === null || d.b === null ? null : (d.a + d.b * amplitude) / Math.PI;
}

/** Half-cycle extremes of y(t) about 0 (see the file comment). */
export function halfCycleExtremes(t: ArrayLike<number>, y: ArrayLike<number>): Extreme[] {
  let peak = 0;
  for (let i = 0; i < y.length; i++) if (Number.isFinite(y[i])) peak = Math.max(peak, Math.abs(y[i]));
  if (!(peak > 0)) return [];
  const delta = 0.05 * peak;
  const runs: { state: number; start: number; end: number }[] = [];
  let state = 0;
  for (let i = 0; i < y.length; i++) {
    const v = y[i];
    if (!Number.isFinite(v)) continue;
    const s = v > delta ? 1 : v < -delta ? -1 : state;
    if (s !== state && s !== 0) {
      if (runs.length > 0) runs[runs.length - 1].end = i;
      runs.push({ state: s, start: i, end: y.length });
      state = s;
    }
  }
  const out: Extreme[] = [];
  for (let r = 1; r < runs.length - 1; r++) {
    const { state: s, start, end } = runs[r];
    let k = -1;
    for (let i = start; i < end; i++) if (Number.isFinite(y[i]) && (k < 0 || s * y[i] > s * y[k])) k = i;
    if (k <= 0 || k >= y.length - 1 || !Number.isFinite(y[k - 1]) || !Number.isFinite(y[k + 1])) {
      if (k >= 0) out.push({ t: t[k], value: y[k] });
      continue;
    }
    // Parabola through (t[k-1], y[k-1]), (t[k], y[k]), (t[k+1], y[k+1]).
    const t0 = t[k - 1] - t[k], t2 = t[k + 1] - t[k];
    const y0 = y[k - 1] - y[k], y2 = y[k + 1] - y[k];
    const den = t0 * t2 * (t0 - t2);
    const A = den !== 0 ? (t2 * y0 - t0 * y2) / den : 0;
    const B = den !== 0 ? (t0 * t0 * y2 - t2 * t2 * y0) / den : 0;
    if (A !== 0 && s * A < 0) {
      const dt = Math.max(t0, Math.min(t2, -B / (2 * A)));
      out.push({ t: t[k] + dt, value: y[k] + A * dt * dt + B * dt });
    } else out.push({ t: t[k], value: y[k] });
  }
  return out;
}

/** The decay analysis of a record (see the file comment). */
export function analyseRecordDecay(t: ArrayLike<number>, y: ArrayLike<number>): RecordDecay {
  const extremes = halfCycleExtremes(t, y);
  const period = extremes.length >= 2 ? (2 * (extremes[extremes.length - 1].t - extremes[0].t)) / (extremes.length - 1) : null;
  const points: ExtinctionPoint[] = [];
  for (let i = 0; i + 1 < extremes.length; i++) {
    const p = Math.abs(extremes[i].value), q = Math.abs(extremes[i + 1].value);
    const m = 0.5 * (p + q), d = p - q;
    const r = d / (2 * m);
    const x = Math.abs(r) < 1 ? 2 * atanh(r) : NaN;
    points.push({ amplitude: m, decrement: d, zeta: x / Math.sqrt(Math.PI * Math.PI + x * x) });
  }
  let a: number | null = null, b: number | null = null;
  if (points.length >= 2) {
    // Normal equations of dphi = a m + b m^2.
    let s2 = 0, s3 = 0, s4 = 0, r1 = 0, r2 = 0;
    for (const p of points) {
      const m = p.amplitude, m2 = m * m;
      s2 += m2; s3 += m2 * m; s4 += m2 * m2; r1 += m * p.decrement; r2 += m2 * p.decrement;
    }
    const det = s2 * s4 - s3 * s3;
    if (det > 1e-12 * s2 * s4) { a = (r1 * s4 - r2 * s3) / det; b = (s2 * r2 - s3 * r1) / det; }
  }
  const omega = period !== null ? (2 * Math.PI) / period : null;
  return {
    extremes, period_s: period, points, a, b,
    alpha_per_s: a !== null && omega !== null ? (a * omega) / Math.PI : null,
    beta_per_unit: b !== null ? (3 * b) / 4 : null,
    zeta_linear: a !== null ? a / Math.PI : null,
  };
}
