/**
 * Statistics of a run's channels, as a sweep keeps them (docs/sweeps.md gives the definitions):
 * over the rows at or after `from_s` (the sea's start-up ramp by default), per channel
 *   mean, std (population, 1/n, two-pass), min, max,
 *   sig  = 4 std (significant height or double amplitude: elevations and motions only),
 *   tz   = mean zero-upcrossing period: the time between the first and the last upcrossing of the
 *          mean level (crossing times interpolated linearly between rows) over the crossings - 1,
 *   mpm  = the most probable maximum over `mpmDuration_s` (Rayleigh): mean + std sqrt(2 ln N),
 *          N = mpmDuration_s / tz response cycles (a narrow-banded Gaussian process),
 * and per mooring line (`<line>_tension_kN`) the largest tension over its MBL. Pure: no allocation rules apply (set-up
 * work, once per case), but every result is a deterministic function of the rows.
 */
import { MOTION_CHANNELS } from '../system/simulation.ts';
import { log } from '../math/detmath.ts';

/** The statistics of every channel, in column order (`<channel>_<stat>`). */
export const CHANNEL_STATS = ['mean', 'std', 'min', 'max', 'sig', 'tz', 'mpm'] as const;
export type ChannelStat = typeof CHANNEL_STATS[number];

/** Default duration of the most probable maximum: a 3-hour storm (s). */
export const DEFAULT_MPM_DURATION_S = 10800;

/** The suffix of a line's largest tension over its MBL: `bow_port_tension_kN_max_over_mbl`. */
export const MAX_OVER_MBL = 'max_over_mbl';

/** Channels whose significant value (4 std) is kept: the wave elevation and the vessel's motions. */
export function isSignificantChannel(name: string): boolean {
  return name === 'wave_elev_m' || (name !== 't_s' && MOTION_CHANNELS.includes(name));
}

/** A line status channel (0 slack ... 3 parted): only its max is kept. */
export function isStatusChannel(name: string): boolean {
  return name.endsWith('_status');
}

/** A mooring line as the statistics see it: the stem of its columns (`bow_port`) and its MBL. */
export interface LineBreakingLoad {
  readonly stem: string;
  readonly mbl_N: number;
}

export interface ChannelStatistics {
  readonly mean: number;
  readonly std: number;
  readonly min: number;
  readonly max: number;
  /** Number of mean-level upcrossings. */
  readonly upcrossings: number;
  /** Mean zero-upcrossing period; null with fewer than two upcrossings or a constant channel. */
  readonly tz: number | null;
  /** Most probable maximum over the stated duration; null without tz or with N <= 1 cycles. */
  readonly mpm: number | null;
}

/**
 * The statistics of x[from .. to) sampled at times t (same indices). A channel whose std is at
 * most 1e-12 of its largest magnitude (a constant, or rounding noise around one) has no period.
 */
export function channelStatistics(t: ArrayLike<number>, x: ArrayLike<number>, from: number, to: number, mpmDuration_s: number): ChannelStatistics {
  const n = to - from;
  if (n <= 0) return { mean: NaN, std: NaN, min: NaN, max: NaN, upcrossings: 0, tz: null, mpm: null };
  let sum = 0, min = Infinity, max = -Infinity;
  for (let i = from; i < to; i++) {
    const v = x[i];
    sum += v;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  const mean = sum / n;
  let ss = 0;
  for (let i = from; i < to; i++) { const d = x[i] - mean; ss += d * d; }
  const std = Math.sqrt(ss / n);
  let crossings = 0, first = NaN, last = NaN;
  const scale = Math.max(Math.abs(min), Math.abs(max));
  if (std > 1e-12 * scale) {
    for (let i = from + 1; i < to; i++) {
      const a = x[i - 1] - mean, b = x[i] - mean;
      if (a < 0 && b >= 0) {
        const tc = t[i - 1] + (t[i] - t[i - 1]) * (-a / (b - a));
        if (crossings === 0) first = tc;
        last = tc;
        crossings++;
      }
    }
  }
  const tz = crossings >= 2 ? (last - first) / (crossings - 1) : null;
  const cycles = tz !== null && tz > 0 ? mpmDuration_s / tz : 0;
  const mpm = cycles > 1 ? mean + std * Math.sqrt(2 * log(cycles)) : null;
  return { mean, std, min, max, upcrossings: crossings, tz, mpm };
}

/** The first index whose time is at or after `from_s` (rows are in time order). */
export function firstIndexAtOrAfter(t: ArrayLike<number>, count: number, from_s: number): number {
  const eps = 1e-9 * Math.max(1, Math.abs(from_s));
  let i = 0;
  while (i < count && t[i] < from_s - eps) i++;
  return i;
}

export interface CaseStatisticsInput {
  readonly channels: readonly string[];
  /** One column per channel (column 0: time), at least `count` rows each. */
  readonly columns: readonly ArrayLike<number>[];
  readonly count: number;
  /** Start of the window (s): the sea's start-up ramp. */
  readonly from_s: number;
  readonly mpmDuration_s: number;
  /** Each mooring line's column stem and MBL: `<stem>_tension_kN` gets `_max_over_mbl`. */
  readonly lines: readonly LineBreakingLoad[];
  /** Channels to keep (default: every channel but time). */
  readonly keep?: readonly string[];
}

/** The statistics columns of one case: `<channel>_<stat>` -> value (null where undefined), in a stable order. */
export function caseStatistics(input: CaseStatisticsInput): { rows: number; values: Record<string, number | null> } {
  const { channels, columns, count } = input;
  const t = columns[0];
  const from = firstIndexAtOrAfter(t, count, input.from_s);
  const keep = input.keep ? new Set(input.keep) : null;
  const mblOf = new Map(input.lines.map((l) => [`${l.stem}_tension_kN`, l.mbl_N]));
  const values: Record<string, number | null> = {};
  for (let c = 1; c < channels.length; c++) {
    const name = channels[c];
    if (keep !== null && !keep.has(name)) continue;
    const s = channelStatistics(t, columns[c], from, count, input.mpmDuration_s);
    if (isStatusChannel(name)) { values[`${name}_max`] = s.max; continue; }
    values[`${name}_mean`] = s.mean;
    values[`${name}_std`] = s.std;
    values[`${name}_min`] = s.min;
    values[`${name}_max`] = s.max;
    if (isSignificantChannel(name)) values[`${name}_sig`] = 4 * s.std;
    values[`${name}_tz`] = s.tz;
    values[`${name}_mpm`] = s.mpm;
    const mbl = mblOf.get(name);
    if (mbl !== undefined) values[`${name}_${MAX_OVER_MBL}`] = (s.max * 1000) / mbl;
  }
  return { rows: count - from, values };
}

/**
 * The rows of a run, one growable column per channel (set-up work, not the hot loop: a column
 * doubles when full, so a run of n rows makes about log2(n) copies).
 */
export class SeriesRecorder {
  columns: Float64Array[];
  count = 0;

  constructor(readonly width: number, capacity = 1024) {
    this.columns = Array.from({ length: width }, () => new Float64Array(Math.max(1, capacity)));
  }

  push(row: ArrayLike<number>): void {
    if (this.count === this.columns[0].length) {
      this.columns = this.columns.map((c) => { const g = new Float64Array(c.length * 2); g.set(c); return g; });
    }
    const k = this.count++;
    for (let c = 0; c < this.width; c++) this.columns[c][k] = row[c];
  }

  /** Each column cut to the rows recorded (views, no copy). */
  views(): Float64Array[] {
    return this.columns.map((c) => c.subarray(0, this.count));
  }
}
