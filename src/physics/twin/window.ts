/**
 * The twin's choices that the page also makes on its main thread (the overlay of a measured record
 * on the plots) without building a simulation: which channel a decay record is about, the default
 * window, where the run starts on the record's clock.
 */
import { safeText } from '../scenario/limits.ts';
import { MOTION_CHANNELS, outputUnitOf, type MappedRecord } from './channels.ts';
import { halfCycleExtremes } from './decay.ts';
import type { MeasuredSection } from './scenario.ts';
import type { RecordResult } from './record.ts';

/** The channel a decay record is about: the mapped motion with the largest amplitude (m x 10 against deg). */
export function decayChannelOf(record: MappedRecord): string | null {
  let best: string | null = null, size = 0;
  for (const ch of MOTION_CHANNELS) {
    const y = record.channels.get(ch);
    if (!y) continue;
    let a = 0;
    for (const v of y) if (Number.isFinite(v)) a = Math.max(a, Math.abs(v));
    const s = outputUnitOf(ch) === 'm' ? 10 * a : a;
    if (s > size) { size = s; best = ch; }
  }
  return best;
}

/** Round output intervals a twin run may take (s). */
const ROUND_INTERVALS = [0.5, 0.25, 0.2, 0.1, 0.05, 0.025, 0.02, 0.01, 0.005, 0.002, 0.001];

/**
 * The twin's run output interval: the largest round interval at most half the record's median step
 * (0.25 s for a 2 Hz record, 0.05 s for 10 Hz), where the four-point cubic that reads the run at the
 * measured times errs by less than 1e-4 of a 4 s motion, and rows (whose cost grows with the sea's
 * components) are not spent on a finer grid than the record can see.
 */
export function twinOutputInterval(dtMedian: number): number {
  return ROUND_INTERVALS.find((h) => h <= 0.5 * dtMedian) ?? 0.001;
}

/** Default time after the record's start at which a wave record's window opens (s): the ramp and a minute for the start-up transient. */
const WAVE_TRANSIENT_S = 60;
/** Default margin of a wave record's window before the record's end (s): the upwave field there is the bridge's (waves/measured.ts). */
const WAVE_END_MARGIN_S = 30;

/**
 * The window of record time compared: the section's, else for a decay from the extreme of the
 * first complete half cycle of its channel to the record's end, for a wave record from the ramp
 * and WAVE_TRANSIENT_S after its start (at most half way) to WAVE_END_MARGIN_S (at most 5 %)
 * before its end.
 */
export function windowOf(section: MeasuredSection, record: MappedRecord, kind: 'decay' | 'waves', decayChannel: string | null, ramp_s: number): RecordResult<readonly [number, number]> {
  const t = record.t;
  const tFirst = t[0], tLast = t[t.length - 1];
  if (section.window_s) return { ok: true, value: [section.window_s[0], section.window_s[1]] };
  if (kind === 'decay' && decayChannel) {
    const e = halfCycleExtremes(t, record.channels.get(decayChannel)!);
    if (e.length === 0) return { ok: false, message: `${safeText(section.file)}: ${decayChannel} has no complete half cycle to start a decay from: give the window (record time T0:T1)` };
    return { ok: true, value: [e[0].t, tLast] };
  }
  const open = Math.min(tFirst + ramp_s + WAVE_TRANSIENT_S, tFirst + 0.5 * (tLast - tFirst));
  // Upwave of the reference point the sea at t is the record's at a later time: near the record's
  // end it is the decomposition's bridge, not a measurement. The window closes before.
  const close = tLast - Math.min(WAVE_END_MARGIN_S, 0.05 * (tLast - tFirst));
  return { ok: true, value: [open, close] };
}

/** Record time of the run's t = 0: a wave record's first time, a decay's window start. */
export function runStartOf(record: MappedRecord, window: readonly [number, number]): number {
  return record.channels.has('eta') ? record.t[0] : window[0];
}
