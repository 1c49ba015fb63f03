/**
 * Agreement between a measured channel m and the simulated one c at the same times (after
 * alignment), over the window. Sums run over the samples, each weighted by the time it stands
 * for ((t[i+1] - t[i-1]) / 2, the end samples their one step), normalised so that evenly spaced
 * samples all weigh 1: then every integral below is the plain sum over the samples.
 *
 *   rel_l2 = ||c - m|| / ||m||                                    (MSS-Capytaine's relative L2)
 *   Sprague-Geers (Schwer 2007): I_xy = sum w x y,
 *     M = sqrt(I_cc / I_mm) - 1,  P = acos(I_mc / sqrt(I_mm I_cc)) / pi,  C = sqrt(M^2 + P^2)
 *   R^2 = 1 - sum w (c - m)^2 / sum w (m - mean_w(m))^2
 * Samples where either side is not finite are left out (and counted).
 */
import { atan2, log } from '../math/detmath.ts';
import { halfCycleExtremes } from './decay.ts';

export interface ChannelMetrics {
  readonly rel_l2: number;
  readonly sprague_geers_m: number;
  readonly sprague_geers_p: number;
  readonly sprague_geers_c: number;
  readonly r2: number;
  /** Samples compared (finite on both sides). */
  readonly samples: number;
}

export interface DecayMetrics {
  /** Damped period (s), natural period T_d sqrt(1 - zeta^2) (s), damping ratio from the decrement of the extremes (decayOf). */
  readonly period_measured_s: number | null;
  readonly period_simulated_s: number | null;
  readonly natural_period_measured_s: number | null;
  readonly natural_period_simulated_s: number | null;
  readonly damping_ratio_measured: number | null;
  readonly damping_ratio_simulated: number | null;
}

/** The sample weights: local time step, normalised to mean 1 for even spacing. */
export function sampleWeights(t: ArrayLike<number>): Float64Array {
  const n = t.length;
  const w = new Float64Array(n);
  if (n === 1) { w[0] = 1; return w; }
  const dt = (t[n - 1] - t[0]) / (n - 1);
  for (let i = 0; i < n; i++) {
    const span = i === 0 ? t[1] - t[0] : i === n - 1 ? t[n - 1] - t[n - 2] : 0.5 * (t[i + 1] - t[i - 1]);
    w[i] = dt > 0 ? span / dt : 1;
  }
  return w;
}

/** The metrics of simulated c against measured m at times t (NaN pairs left out). */
export function channelMetrics(t: ArrayLike<number>, measured: ArrayLike<number>, simulated: ArrayLike<number>): ChannelMetrics {
  const w = sampleWeights(t);
  let imm = 0, icc = 0, imc = 0, iee = 0, sw = 0, sm = 0, n = 0;
  for (let i = 0; i < t.length; i++) {
    const m = measured[i], c = simulated[i];
    if (!Number.isFinite(m) || !Number.isFinite(c)) continue;
    const wi = w[i];
    imm += wi * m * m; icc += wi * c * c; imc += wi * m * c; iee += wi * (c - m) * (c - m);
    sw += wi; sm += wi * m; n++;
  }
  const mean = sw > 0 ? sm / sw : 0;
  let itot = 0;
  for (let i = 0; i < t.length; i++) {
    const m = measured[i], c = simulated[i];
    if (!Number.isFinite(m) || !Number.isFinite(c)) continue;
    itot += w[i] * (m - mean) * (m - mean);
  }
  const M = Math.sqrt(icc / imm) - 1;
  const cosP = Math.max(-1, Math.min(1, imc / Math.sqrt(imm * icc)));
  // acos(x) = atan2(sqrt(1 - x^2), x), with detmath's atan2 (bit-identical in every engine).
  const P = atan2(Math.sqrt(1 - cosP * cosP), cosP) / Math.PI;
  return {
    rel_l2: Math.sqrt(iee / imm), sprague_geers_m: M, sprague_geers_p: P, sprague_geers_c: Math.sqrt(M * M + P * P),
    r2: 1 - iee / itot, samples: n,
  };
}

/** Half cycles the damping ratio is averaged over (the first ones: the largest, clearest above the noise). */
const DECAY_HALF_CYCLES = 10;

/**
 * Period and damping of a decay (about 0) from the half-cycle extremes (twin/decay.ts: a
 * hysteresis of 5 % of the largest |y|, so noise in the tail makes no crossings): the damped
 * period is twice their mean spacing; the damping ratio from the mean decrement of |extremes|
 * over the first DECAY_HALF_CYCLES half cycles, x = ln(|phi_0| / |phi_k|) / k, zeta = x / sqrt(pi^2 + x^2).
 */
export function decayOf(t: ArrayLike<number>, y: ArrayLike<number>): { period: number | null; dampingRatio: number | null } {
  const e = halfCycleExtremes(t, y);
  const period = e.length >= 2 ? (2 * (e[e.length - 1].t - e[0].t)) / (e.length - 1) : null;
  if (e.length < 2) return { period, dampingRatio: null };
  const k = Math.min(DECAY_HALF_CYCLES, e.length - 1);
  const x = log(Math.abs(e[0].value) / Math.abs(e[k].value)) / k;
  return { period, dampingRatio: x / Math.sqrt(Math.PI * Math.PI + x * x) };
}

/** Period and damping of a decay on both sides (decayOf). */
export function decayMetrics(t: ArrayLike<number>, measured: ArrayLike<number>, simulated: ArrayLike<number>): DecayMetrics {
  const a = decayOf(t, measured), b = decayOf(t, simulated);
  const natural = (T: number | null, z: number | null) => (T !== null && z !== null && z < 1 ? T * Math.sqrt(1 - z * z) : null);
  return {
    period_measured_s: a.period, period_simulated_s: b.period,
    natural_period_measured_s: natural(a.period, a.dampingRatio), natural_period_simulated_s: natural(b.period, b.dampingRatio),
    damping_ratio_measured: a.dampingRatio, damping_ratio_simulated: b.dampingRatio,
  };
}
