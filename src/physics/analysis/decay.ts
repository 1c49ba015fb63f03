/**
 * Free-decay analysis of a sampled record: the natural period from zero up-crossings (linear
 * interpolation between samples) and the damping ratio from the logarithmic decrement of
 * successive peaks, zeta = delta / sqrt(4 pi^2 + delta^2).
 */

export interface DecayResult {
  /** Mean up-crossing interval (s); null with fewer than two up-crossings. */
  readonly period: number | null;
  readonly upCrossings: number;
  /** Mean damping ratio over the cycles used; null with fewer than two positive peaks. */
  readonly dampingRatio: number | null;
  /** Positive peak amplitudes, in order (for checking monotonic decay). */
  readonly peaks: readonly number[];
}

/** Analyses y(t) about `mean` (default: the record's last value is not assumed; pass the equilibrium). */
export function analyseDecay(t: ArrayLike<number>, y: ArrayLike<number>, mean = 0): DecayResult {
  const crossings: number[] = [];
  const peaks: number[] = [];
  let peak = -Infinity;
  let seenCrossing = false;
  for (let i = 1; i < y.length; i++) {
    const a = y[i - 1] - mean, b = y[i] - mean;
    if (a < 0 && b >= 0) {
      crossings.push(t[i - 1] + (t[i] - t[i - 1]) * (-a / (b - a)));
      seenCrossing = true;
    }
    if (b > 0) {
      peak = Math.max(peak, b);
    } else if (peak > 0 && b <= 0) {
      if (seenCrossing || peaks.length === 0) peaks.push(peak);
      peak = -Infinity;
    }
  }
  const period = crossings.length >= 2 ? (crossings[crossings.length - 1] - crossings[0]) / (crossings.length - 1) : null;
  let dampingRatio: number | null = null;
  const usable = peaks.filter((p) => p > 0);
  if (usable.length >= 2) {
    const n = Math.min(usable.length - 1, 5);
    const delta = Math.log(usable[0] / usable[n]) / n;
    dampingRatio = delta / Math.sqrt(4 * Math.PI * Math.PI + delta * delta);
  }
  return { period, upCrossings: crossings.length, dampingRatio, peaks };
}
