/**
 * Sampling a simulated channel (rows on a uniform output grid) at the measured times, and the
 * time alignment of a measured channel with a simulated one by cross-correlation.
 */

/**
 * y(t) from samples y[k] at t0 + k dt by the cubic through the four nearest grid points (Lagrange;
 * error O(dt^4), below 1e-5 of the amplitude for a 6 s motion sampled at 0.05 s); NaN outside the
 * grid. Near the ends the four points are shifted inwards.
 */
export function sampleUniform(y: ArrayLike<number>, t0: number, dt: number, t: number): number {
  const n = y.length;
  const u = (t - t0) / dt;
  if (!(u >= -1e-9 && u <= n - 1 + 1e-9)) return NaN;
  if (n < 4) {
    const k = Math.min(n - 2, Math.max(0, Math.floor(u)));
    const f = u - k;
    return n === 1 ? y[0] : y[k] + f * (y[k + 1] - y[k]);
  }
  let k = Math.floor(u) - 1;
  if (k < 0) k = 0;
  if (k > n - 4) k = n - 4;
  const x = u - k; // in [0, 3]
  const a = y[k], b = y[k + 1], c = y[k + 2], d = y[k + 3];
  const x1 = x - 1, x2 = x - 2, x3 = x - 3;
  return -a * x1 * x2 * x3 / 6 + b * x * x2 * x3 / 2 - c * x * x1 * x3 / 2 + d * x * x1 * x2 / 6;
}

export interface Alignment {
  /** dt (s): the measured sample at record time t is compared with the simulation at t - t_run0 - dt. */
  readonly offset: number;
  /** Normalised correlation at the offset (1 = identical shape). */
  readonly correlation: number;
  readonly lagsTried: number;
}

/**
 * The lag dt in [-maxLag, maxLag] that maximises the normalised cross-correlation
 *   rho(dt) = sum m_i c(s_i - dt) / sqrt(sum m_i^2 sum c(s_i - dt)^2),   s_i = t_i - t_run0,
 * over the measured samples (finite, and inside the simulated grid at that lag), tried on steps
 * of `step` s and refined by a parabola through the best three (so a shift is found to a fraction
 * of a sample). Null when no lag has samples on both sides.
 */
export function alignByCorrelation(
  tRun: ArrayLike<number>, measured: ArrayLike<number>,
  sim: ArrayLike<number>, simT0: number, simDt: number,
  maxLag: number, step: number,
): Alignment | null {
  const nLag = Math.max(1, Math.round(maxLag / step));
  const rho = new Float64Array(2 * nLag + 1).fill(NaN);
  const at = (j: number) => {
    const lag = (j - nLag) * step;
    let smc = 0, smm = 0, scc = 0, n = 0;
    for (let i = 0; i < tRun.length; i++) {
      const m = measured[i];
      if (!Number.isFinite(m)) continue;
      const c = sampleUniform(sim, simT0, simDt, tRun[i] - lag);
      if (!Number.isFinite(c)) continue;
      smc += m * c; smm += m * m; scc += c * c; n++;
    }
    // At least half the samples must overlap, so that a lag is not chosen for a sliver of record.
    return n * 2 >= tRun.length && smm > 0 && scc > 0 ? smc / Math.sqrt(smm * scc) : NaN;
  };
  let best = -1;
  for (let j = 0; j < rho.length; j++) {
    rho[j] = at(j);
    if (Number.isFinite(rho[j]) && (best < 0 || rho[j] > rho[best])) best = j;
  }
  if (best < 0) return null;
  let offset = (best - nLag) * step;
  if (best > 0 && best < rho.length - 1 && Number.isFinite(rho[best - 1]) && Number.isFinite(rho[best + 1])) {
    const a = rho[best - 1], b = rho[best], c = rho[best + 1];
    const den = a - 2 * b + c;
    if (den < 0) offset += step * Math.max(-0.5, Math.min(0.5, 0.5 * (a - c) / den));
  }
  return { offset, correlation: rho[best], lagsTried: rho.length };
}
