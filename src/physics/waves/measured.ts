/**
 * The measured sea (sea.type = "measured"): a long-crested sea whose elevation at the reference
 * point (the earth origin) reproduces a recorded elevation eta(t), as OpenFAST's WaveMod = 5 and
 * WEC-Sim's elevationImport do.
 *
 * Decomposition (decomposeElevation):
 *  1. the finite samples are put on a uniform grid at the median spacing dt (linear interpolation
 *     where the record is not evenly spaced or has bad cells; an evenly spaced record is used as it
 *     is), N samples, so the decomposition is periodic over T = N dt;
 *  2. the mean (still-water offset of the probe) is removed;
 *  3. the DFT (math/fft.ts, any N) gives for bin k = 1 .. N/2, f_k = k / T:
 *       a_k = 2 |X_k| / N  (|X_k| / N at the Nyquist bin),  phi_k = arg X_k,
 *     so that eta(t0 + j dt) - mean = sum_k a_k cos(2 pi f_k j dt + phi_k) exactly (Parseval:
 *     the variance is sum a_k^2 / 2);
 *  4. the band: bins with f in [band_min_hz, band_max_hz]; an edge left out (null) is placed where
 *     the tails outside the band hold at most half of MEASURED_TAIL_FRACTION of the variance (a
 *     quarter each when both are automatic), and the weakest bins inside it are left out while
 *     all that is left out stays within MEASURED_TAIL_FRACTION, so the kept components reproduce
 *     the record on its grid to sqrt(MEASURED_TAIL_FRACTION) = 0.71 % rms of the record (about
 *     its mean);
 *  5. at most max_components bins are kept, the most energetic ones (a warning says how much
 *     variance that leaves out).
 * The components become a Sea (finite-depth k from the dispersion relation) travelling towards
 * sea.direction_deg; its time 0 is the record's first time (the run's t = 0), and it repeats with
 * the period T beyond the record.
 */
import { atan2 } from '../math/detmath.ts';

const sqrt = Math.sqrt;
import { dft } from '../math/fft.ts';
import { G_DEFAULT, waveNumber } from './dispersion.ts';
import { Sea } from './sea.ts';

/** Variance left outside an automatic band (fraction of the record's): 0.71 % rms. */
export const MEASURED_TAIL_FRACTION = 5e-5;
/** Default and largest number of components of a measured sea. */
export const MEASURED_DEFAULT_COMPONENTS = 1000;
export const MEASURED_MAX_COMPONENTS = 4000;
/** The bridge from the record's end back to its start: this fraction of the record, at most BRIDGE_MAX_S. */
const BRIDGE_FRACTION = 0.1;
const BRIDGE_MAX_S = 60;
/** Half-width of the band the peak estimate smooths over (Hz; peakFrequency). */
const PEAK_SMOOTHING_HZ = 0.015;

export interface ElevationDecomposition {
  /** Frequencies (rad/s), amplitudes (m) and phases (rad) of the kept components, by frequency. */
  readonly omega: Float64Array;
  readonly amplitude: Float64Array;
  /** Phase at time 0 = the first grid sample (the record's first finite sample, shifted by `start`). */
  readonly phase: Float64Array;
  /** The band used (Hz) and the grid: samples, spacing (s), the period of the decomposition (s). */
  readonly bandMinHz: number;
  readonly bandMaxHz: number;
  readonly samples: number;
  readonly dt: number;
  readonly period: number;
  /** Mean removed (m), the record's variance about it (m^2) and the part kept (m^2). */
  readonly mean: number;
  readonly variance: number;
  readonly keptVariance: number;
  /** rms error of the components against the record on its grid, as a fraction of the record's rms. */
  readonly reproductionRmsFraction: number;
  /** Bins in the band before the component cap. */
  readonly binsInBand: number;
  /** Samples that were not finite (bad cells), bridged by the interpolation. */
  readonly badSamples: number;
  /** Evenly spaced as given (no interpolation onto the grid). */
  readonly evenlySpaced: boolean;
}

export interface DecomposeOptions {
  readonly bandMinHz: number | null;
  readonly bandMaxHz: number | null;
  readonly maxComponents: number;
  /** Record time taken as time 0 (default: the first sample's). */
  readonly start?: number;
}

export type DecomposeResult = { ok: true; value: ElevationDecomposition } | { ok: false; message: string };

/** FNV-1a over the bits of the arrays: the cache key of a decomposition (the page clones scenarios). */
export function fingerprint(...arrays: ArrayLike<number>[]): string {
  const f = new Float64Array(1);
  const b = new Uint32Array(f.buffer);
  let h1 = 0x811c9dc5, h2 = 0x01000193;
  for (const a of arrays) {
    for (let i = 0; i < a.length; i++) {
      f[0] = a[i];
      h1 = Math.imul(h1 ^ b[0], 16777619) >>> 0;
      h1 = Math.imul(h1 ^ b[1], 16777619) >>> 0;
      h2 = Math.imul(h2 ^ b[1], 2246822519) >>> 0;
      h2 = Math.imul(h2 ^ b[0], 3266489917) >>> 0;
    }
    h1 = Math.imul(h1 ^ a.length, 16777619) >>> 0;
  }
  return `${h1.toString(16)}-${h2.toString(16)}`;
}

const cache = new Map<string, DecomposeResult>();
const CACHE_SIZE = 8;

/** decomposeElevation, remembered for the last few records (every residual run of a fit builds the same sea). */
export function decomposeElevationCached(t: ArrayLike<number>, eta: ArrayLike<number>, opts: DecomposeOptions): DecomposeResult {
  const key = `${fingerprint(t, eta)}|${opts.bandMinHz}|${opts.bandMaxHz}|${opts.maxComponents}|${opts.start}`;
  const hit = cache.get(key);
  if (hit) return hit;
  const r = decomposeElevation(t, eta, opts);
  if (cache.size >= CACHE_SIZE) cache.delete(cache.keys().next().value as string);
  cache.set(key, r);
  return r;
}

function median(v: number[]): number {
  const s = [...v].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
}

/** The decomposition of an elevation record (times in s, increasing; eta in m, NaN for a bad cell). */
export function decomposeElevation(t: ArrayLike<number>, eta: ArrayLike<number>, opts: DecomposeOptions): DecomposeResult {
  const ts: number[] = [], ys: number[] = [];
  let bad = 0;
  for (let i = 0; i < t.length; i++) {
    if (Number.isFinite(eta[i]) && Number.isFinite(t[i])) { ts.push(t[i]); ys.push(eta[i]); } else bad++;
  }
  if (ts.length < 8) return { ok: false, message: `the elevation record has ${ts.length} usable samples; a measured sea needs at least 8` };
  const steps: number[] = [];
  for (let i = 1; i < ts.length; i++) steps.push(ts[i] - ts[i - 1]);
  const dt = median(steps);
  if (!(dt > 0)) return { ok: false, message: 'the elevation record\'s times do not increase' };
  const even = bad === 0 && steps.every((s) => Math.abs(s - dt) <= 1e-6 * dt);
  const n = even ? ts.length : Math.round((ts[ts.length - 1] - ts[0]) / dt) + 1;
  const x = new Float64Array(n);
  if (even) {
    for (let j = 0; j < n; j++) x[j] = ys[j];
  } else {
    let i = 0;
    for (let j = 0; j < n; j++) {
      const tj = ts[0] + j * dt;
      while (i < ts.length - 2 && ts[i + 1] < tj) i++;
      const f = (tj - ts[i]) / (ts[i + 1] - ts[i]);
      x[j] = f <= 0 ? ys[i] : f >= 1 ? ys[i + 1] : ys[i] + f * (ys[i + 1] - ys[i]);
    }
  }
  let mean = 0;
  for (let j = 0; j < n; j++) mean += x[j];
  mean /= n;
  for (let j = 0; j < n; j++) x[j] -= mean;
  // The bridge: the record's end joined smoothly back to its start (C1 cubic), so that the periodic
  // extension has no jump whose short-wave content, slow to travel, would reach into the record
  // away from the reference point.
  const nb = Math.max(10, Math.round(Math.min(BRIDGE_MAX_S, BRIDGE_FRACTION * (n - 1) * dt) / dt));
  const N = n + nb;
  const xb = new Float64Array(N);
  xb.set(x);
  // Slopes at the end (backward) and the start (forward), second-order differences.
  const s1 = (3 * x[n - 1] - 4 * x[n - 2] + x[n - 3]) / (2 * dt);
  const s0 = (-3 * x[0] + 4 * x[1] - x[2]) / (2 * dt);
  const span = (nb + 1) * dt;
  for (let j = 1; j <= nb; j++) {
    const u = j / (nb + 1), u2 = u * u, u3 = u2 * u;
    xb[n - 1 + j] = (2 * u3 - 3 * u2 + 1) * x[n - 1] + (u3 - 2 * u2 + u) * span * s1 + (-2 * u3 + 3 * u2) * x[0] + (u3 - u2) * span * s0;
  }
  // A bump u^2 (1 - u)^2 (zero value and slope at both ends) takes the bridge's mean out, so the
  // whole grid has zero mean and no component is needed at zero frequency.
  let sum = 0, bump = 0;
  for (let j = 0; j < N; j++) sum += xb[j];
  for (let j = 1; j <= nb; j++) { const u = j / (nb + 1); bump += u * u * (1 - u) * (1 - u); }
  for (let j = 1; j <= nb; j++) { const u = j / (nb + 1); xb[n - 1 + j] -= (sum / bump) * u * u * (1 - u) * (1 - u); }
  // Variances are those of the record itself (the bridge is not a measurement).
  let recVar = 0;
  for (let j = 0; j < n; j++) recVar += x[j] * x[j];
  recVar /= n;
  const X = dft(xb);
  const half = Math.floor(N / 2);
  const T = N * dt;
  const amp = new Float64Array(half + 1), ph = new Float64Array(half + 1), energy = new Float64Array(half + 1);
  let variance = 0;
  for (let k = 1; k <= half; k++) {
    const nyquist = N % 2 === 0 && k === half;
    const mag = sqrt(X.re[k] * X.re[k] + X.im[k] * X.im[k]);
    amp[k] = (nyquist ? 1 : 2) * mag / N;
    ph[k] = atan2(X.im[k], X.re[k]);
    // The Nyquist bin's cosine is +-1 at every sample: its variance is a^2, not a^2/2.
    energy[k] = nyquist ? amp[k] * amp[k] : 0.5 * amp[k] * amp[k];
    variance += energy[k];
  }
  if (!(variance > 0) || !(recVar > 0)) return { ok: false, message: 'the elevation record is constant: there are no waves to decompose' };
  // Band edges as bin indices.
  let k1 = 1, k2 = half;
  const loGiven = opts.bandMinHz !== null, hiGiven = opts.bandMaxHz !== null;
  if (loGiven) k1 = Math.max(1, Math.ceil((opts.bandMinHz as number) * T - 1e-9));
  if (hiGiven) k2 = Math.min(half, Math.floor((opts.bandMaxHz as number) * T + 1e-9));
  // Parseval on the bridged grid: a bin left out costs its energy N times over the N samples, at
  // most all of it on the record's n: the budget keeps the record's error within the fraction.
  const budget = (MEASURED_TAIL_FRACTION * recVar * n) / N;
  // Half the budget for the tails outside an automatic band, half for the weakest bins inside it.
  if (!loGiven) {
    const share = hiGiven ? budget / 2 : budget / 4;
    let cum = 0;
    while (k1 < k2 && cum + energy[k1] <= share) cum += energy[k1++];
  }
  if (!hiGiven) {
    let below = 0;
    for (let k = 1; k < k1; k++) below += energy[k];
    const share = loGiven ? budget / 2 : Math.max(0, budget / 2 - below);
    let cum = 0;
    while (k2 > k1 && cum + energy[k2] <= share) cum += energy[k2--];
  }
  if (k2 < k1) {
    return { ok: false, message: `the band ${opts.bandMinHz ?? 'auto'}-${opts.bandMaxHz ?? 'auto'} Hz holds no frequency of the record (resolution ${(1 / T).toPrecision(3)} Hz, Nyquist ${(0.5 / dt).toPrecision(3)} Hz)` };
  }
  let bins: number[] = [];
  for (let k = k1; k <= k2; k++) if (amp[k] > 0) bins.push(k);
  const binsInBand = bins.length;
  // The weakest bins of the band, while what is left out stays within the budget: a component
  // costs every right-hand side, and these add nothing a load could feel.
  let outside = 0;
  for (let k = 1; k <= half; k++) if (k < k1 || k > k2) outside += energy[k];
  let spare = budget - outside;
  if (spare > 0) {
    const weak = [...bins].sort((p, q) => energy[p] - energy[q] || p - q);
    const drop = new Set<number>();
    for (const k of weak) { if (energy[k] > spare) break; spare -= energy[k]; drop.add(k); }
    bins = bins.filter((k) => !drop.has(k));
  }
  if (bins.length > opts.maxComponents) {
    bins = [...bins].sort((p, q) => energy[q] - energy[p] || p - q).slice(0, opts.maxComponents).sort((p, q) => p - q);
  }
  let kept = 0;
  for (const k of bins) kept += energy[k];
  const m = bins.length;
  const omega = new Float64Array(m), amplitude = new Float64Array(m), phase = new Float64Array(m);
  const shift = opts.start !== undefined ? ts[0] - opts.start : 0;
  for (let i = 0; i < m; i++) {
    const k = bins[i];
    omega[i] = (2 * Math.PI * k) / T;
    amplitude[i] = amp[k];
    // Time 0 at `start`: the grid's first sample is at run time `shift`.
    phase[i] = ph[k] - omega[i] * shift;
  }
  return {
    ok: true,
    value: {
      omega, amplitude, phase, bandMinHz: k1 / T, bandMaxHz: k2 / T, samples: n, dt, period: T, mean, variance: recVar, keptVariance: kept,
      reproductionRmsFraction: sqrt((Math.max(0, variance - kept) * N) / (recVar * n)), binsInBand, badSamples: bad, evenlySpaced: even,
    },
  };
}

/**
 * The peak frequency of a decomposition (rad/s), robust to the scatter of single FFT bins (each a
 * chi-squared draw): the frequency of the largest energy within a band of +-PEAK_SMOOTHING_HZ
 * (the spectrum smoothed by a boxcar), its components' energy-weighted mean frequency. The
 * closed-form model takes its constant radiation coefficients there (sea.loads.radiation_frequency
 * = "natural" makes it independent of the record).
 */
export function peakFrequency(d: ElevationDecomposition): number {
  const n = d.omega.length;
  const e = Float64Array.from(d.amplitude, (a) => 0.5 * a * a);
  const cum = new Float64Array(n + 1), cumW = new Float64Array(n + 1);
  for (let i = 0; i < n; i++) { cum[i + 1] = cum[i] + e[i]; cumW[i + 1] = cumW[i] + e[i] * d.omega[i]; }
  const half = 2 * Math.PI * PEAK_SMOOTHING_HZ;
  let best = -1, bestLo = 0, bestHi = 0, lo = 0, hi = 0;
  for (let i = 0; i < n; i++) {
    const w = d.omega[i];
    while (lo < n && d.omega[lo] < w - half) lo++;
    while (hi < n && d.omega[hi] <= w + half) hi++;
    const E = cum[hi] - cum[lo];
    if (E > best) { best = E; bestLo = lo; bestHi = hi; }
  }
  const E = cum[bestHi] - cum[bestLo];
  return E > 0 ? (cumW[bestHi] - cumW[bestLo]) / E : d.omega[0];
}

export interface MeasuredSeaInput {
  readonly decomposition: ElevationDecomposition;
  /** Direction the waves travel TOWARDS (deg). */
  readonly direction_deg: number;
  readonly ramp_s: number;
  readonly depth_m: number;
  readonly g?: number;
}

/** The Sea of a decomposition (kind 'irregular': drawn and loaded as any irregular sea). */
export function measuredSea(inp: MeasuredSeaInput): Sea {
  const d = inp.decomposition;
  const g = inp.g ?? G_DEFAULT;
  const dir = (inp.direction_deg * Math.PI) / 180;
  const wp = peakFrequency(d);
  const kp = waveNumber(wp, inp.depth_m, g);
  const hs = 4 * sqrt(d.keptVariance);
  const tp = (2 * Math.PI) / wp;
  return new Sea({
    kind: 'irregular',
    amplitude: d.amplitude,
    omega: d.omega,
    direction: new Float64Array(d.amplitude.length).fill(dir),
    phase: d.phase,
    depth: inp.depth_m,
    g,
    rampDuration: inp.ramp_s,
    characteristics: {
      omega: wp, period_s: tp, wavelength_m: (2 * Math.PI) / kp, k: kp, height_m: hs,
      steepness: (2 * Math.PI * hs) / (g * tp * tp), direction_rad: dir,
    },
    derived: {
      components: d.amplitude.length, band_min_hz: d.bandMinHz, band_max_hz: d.bandMaxHz, hs_m: hs, tp_s: tp,
      record_rms_m: sqrt(d.variance), reproduction_rms_fraction: d.reproductionRmsFraction, repeat_period_s: d.period,
      omega_lo_rad_s: d.omega[0], omega_hi_rad_s: d.omega[d.omega.length - 1],
    },
  });
}
