/**
 * The twin: a scenario with a measured record (its `measured` section, twin/scenario.ts) run beside
 * the record, compared channel by channel, and the residual a calibration minimises.
 *
 * Two kinds of record (docs/twin.md):
 * - a decay record (no eta): the run starts at the window start T0 (its t = 0 is record time T0)
 *   from the measured state there: every mapped motion's value and rate from a local cubic
 *   least-squares fit over +-1/12 of its period (at least 7 samples) become initial.*; the
 *   scenario's sea runs as given (calm for a free decay). Its time offset is 0 unless given.
 * - a wave record (eta mapped): the run starts at the record's first time from the scenario's
 *   initial state (its mapped surge, sway and yaw from the slow state the record's window gives,
 *   twin/slowState.ts), in the measured sea (sea.type = "measured": the record's eta, waves/measured.ts);
 *   the motions are aligned by cross-correlation of one channel (heave if mapped) unless the
 *   offset is given.
 * A measured sample at record time t is compared with the simulation at t - t_run0 - time_offset_s
 * (eta at t - t_run0: it defines the run's clock). Every evaluation is one deterministic run of the
 * core (system/run.ts), the same in the page's worker and the CLI.
 */
import type { HydroDatabase } from '../hydro/database.ts';
import { prepareScenario } from '../system/run.ts';
import { MOTION_CHANNELS as SIM_MOTION_CHANNELS } from '../system/simulation.ts';
import type { ValidationIssue } from '../scenario/paramSpec.ts';
import { findParam, validate } from '../scenario/sections.ts';
import { isPlainObject, scenarioToJson } from '../scenario/validate.ts';
import { safeText } from '../scenario/limits.ts';
import { MooringSystem } from '../mooring/system.ts';
import { cos, sin } from '../math/detmath.ts';
import { alignByCorrelation, sampleUniform } from './align.ts';
import { MOTION_CHANNELS, outputUnitOf, simColumnOf, type MappedRecord } from './channels.ts';
import { analyseRecordDecay, halfCycleExtremes, type RecordDecay } from './decay.ts';
import { channelMetrics, decayMetrics, sampleWeights, type ChannelMetrics, type DecayMetrics } from './metrics.ts';
import { mappedRecordOf, measuredOf, type MeasuredSection } from './scenario.ts';
import { solveSmall } from './lm.ts';
import { decayChannelOf, twinOutputInterval, windowOf } from './window.ts';
import { SLOW_STATE_CHANNELS, withSlowState } from './slowState.ts';

export { twinOutputInterval };

export type RecordKind = 'decay' | 'waves';

/** initial.* of a motion channel: the pose field and the rate field (and their factors from the record's units). */
const INITIAL_FIELDS: Readonly<Record<string, readonly [string, string]>> = {
  surge: ['initial.x_m', 'initial.u_m_s'], sway: ['initial.y_m', 'initial.v_m_s'], heave: ['initial.z_m', 'initial.w_m_s'],
  roll: ['initial.roll_deg', 'initial.p_deg_s'], pitch: ['initial.pitch_deg', 'initial.q_deg_s'], yaw: ['initial.yaw_deg', 'initial.r_deg_s'],
};

/** A channel compared: its measured samples in the window and where the run's value is read. */
export interface ComparedChannel {
  readonly channel: string;
  /** Seakeep CSV column of the run. */
  readonly column: string;
  readonly unit: string;
  /** Record times (s) and measured values in the window (bad cells left out). */
  readonly t: Float64Array;
  readonly y: Float64Array;
  /** Sample weights (metrics.ts) and sqrt(weight) / ||measured||, the residual's scale. */
  readonly weight: Float64Array;
  readonly scale: Float64Array;
  /** Motions and tensions follow the time offset; eta does not (it is the run's clock). */
  readonly shifted: boolean;
}

export interface TwinSetup {
  readonly section: MeasuredSection;
  readonly record: MappedRecord;
  readonly kind: RecordKind;
  readonly window: readonly [number, number];
  /** Record time of the run's t = 0. */
  readonly runStart: number;
  /** The decaying channel (decay records), chosen by its amplitude (heave in m x 10 against degrees). */
  readonly decayChannel: string | null;
  /** The scenario the runs use (defaults filled): the measured initial state or sea, the duration. */
  readonly runScenario: Record<string, unknown>;
  /** initial.* taken from the record: a decay's state at the window start, a wave record's slow state (twin/slowState.ts, set by compareScenario and the calibration). */
  readonly initialFromRecord: Readonly<Record<string, number>>;
  readonly compared: readonly ComparedChannel[];
  /** Largest |time offset| the alignment tries (s). */
  readonly maxLag: number;
  /** Output interval of the twin's runs (s): half the record's step on a round grid (twinOutputInterval). */
  readonly outputInterval: number;
  readonly warnings: readonly string[];
  readonly hydro: HydroDatabase | null;
}

export type TwinResult<T> = { ok: true; value: T } | { ok: false; issues: ValidationIssue[] };

function fail<T>(path: string, message: string): TwinResult<T> {
  return { ok: false, issues: [{ path, message }] };
}

/** A copy of the scenario with dotted paths set, sharing every object it does not change (the record). */
export function withValues(scenario: Record<string, unknown>, values: Readonly<Record<string, unknown>>): Record<string, unknown> {
  const out: Record<string, unknown> = { ...scenario };
  for (const [path, value] of Object.entries(values)) {
    const parts = path.split('.');
    let node = out;
    for (let i = 0; i < parts.length - 1; i++) {
      const next = node[parts[i]];
      node[parts[i]] = isPlainObject(next) ? { ...next } : {};
      node = node[parts[i]] as Record<string, unknown>;
    }
    node[parts[parts.length - 1]] = value;
  }
  return out;
}

/** Degree of the local polynomial the decay's initial state is read from (quartic: its error at +-1/12 of a period is 3e-5 of the amplitude). */
const STATE_FIT_DEGREE = 4;

/** Value and slope at t0 of a least-squares polynomial (STATE_FIT_DEGREE) through the samples within +-half of t0 (at least 9). */
function localState(t: Float64Array, y: Float64Array, t0: number, half: number): { value: number; rate: number } | null {
  const need = 2 * STATE_FIT_DEGREE + 1;
  const idx: number[] = [];
  for (let i = 0; i < t.length; i++) if (Number.isFinite(y[i]) && Math.abs(t[i] - t0) <= half) idx.push(i);
  if (idx.length < need) {
    // The nearest finite samples.
    const all: number[] = [];
    for (let i = 0; i < t.length; i++) if (Number.isFinite(y[i])) all.push(i);
    all.sort((a, b) => Math.abs(t[a] - t0) - Math.abs(t[b] - t0) || a - b);
    idx.length = 0;
    idx.push(...all.slice(0, need));
  }
  const nc = STATE_FIT_DEGREE + 1;
  if (idx.length < nc + 1) return null;
  let span = 0;
  for (const i of idx) span = Math.max(span, Math.abs(t[i] - t0));
  const s = span > 0 ? span : 1;
  // Normal equations of y = sum c_k u^k, u = (t - t0) / s.
  const A = new Float64Array(nc * nc), b = new Float64Array(nc);
  const pw = new Float64Array(nc);
  for (const i of idx) {
    const u = (t[i] - t0) / s;
    pw[0] = 1;
    for (let k = 1; k < nc; k++) pw[k] = pw[k - 1] * u;
    for (let r = 0; r < nc; r++) {
      b[r] += pw[r] * y[i];
      for (let c = 0; c < nc; c++) A[r * nc + c] += pw[r] * pw[c];
    }
  }
  const x = solveSmall(A, b, nc);
  return x ? { value: x[0], rate: x[1] / s } : null;
}

/** The mean period of y from its half-cycle extremes over [t0, t1] (s), or null. */
function periodIn(t: Float64Array, y: Float64Array, t0: number, t1: number): number | null {
  const tt: number[] = [], yy: number[] = [];
  for (let i = 0; i < t.length; i++) if (t[i] >= t0 && t[i] <= t1) { tt.push(t[i]); yy.push(y[i]); }
  const e = halfCycleExtremes(tt, yy);
  return e.length >= 2 ? (2 * (e[e.length - 1].t - e[0].t)) / (e.length - 1) : null;
}

/**
 * Everything a comparison or a calibration needs from a scenario with a measured record: the
 * record mapped, its kind, the window, the run scenario and the channels compared. Refuses (with
 * the path and the reason) a scenario without a record, a window holding fewer than two periods
 * of the motion, a tension channel without a line of that name.
 */
export function prepareTwin(scenario: unknown, opts: { hydro?: HydroDatabase | null } = {}): TwinResult<TwinSetup> {
  const valid = validate(scenario);
  if (!valid.ok) return { ok: false, issues: valid.issues };
  const section = measuredOf(valid.scenario.freeform);
  if (!section) return fail('measured', 'the scenario has no measured record: give one (--measured FILE --map ..., or the page\'s Twin folder; docs/twin.md)');
  const mapped = mappedRecordOf(section);
  if (!mapped.ok) return fail('measured', mapped.message);
  const record = mapped.value;
  const warnings: string[] = [];
  const t = record.t;
  const tFirst = t[0];
  const kind: RecordKind = record.channels.has('eta') ? 'waves' : 'decay';
  const base = scenarioToJson(valid.scenario);
  const decayChannel = kind === 'decay' ? decayChannelOf(record) : null;
  if (kind === 'decay' && !decayChannel && ![...record.channels.keys()].some((c) => c.startsWith('tension:'))) {
    return fail('measured.map', `${safeText(section.file)}: a record without eta needs a motion channel (surge ... yaw) to start the run from`);
  }
  // The window.
  const ramp = ((base.sea as Record<string, unknown>)?.ramp_s as number) ?? 20;
  const w = windowOf(section, record, kind, decayChannel, ramp);
  if (!w.ok) return fail('measured.window_s', w.message);
  const window: [number, number] = [w.value[0], w.value[1]];
  const length = window[1] - window[0];
  // Two periods of the motion compared (the decaying channel, else the most energetic motion).
  const motion = decayChannel ?? decayChannelOf(record);
  if (motion) {
    const period = periodIn(t, record.channels.get(motion)!, window[0], window[1]);
    if (period === null || length < 2 * period) {
      return fail('measured.window_s', `${safeText(section.file)}: the window ${window[0]}-${window[1]} s (record time) holds ${period === null ? 'less than one period' : `${(length / period).toFixed(2)} periods`} of ${motion}${period === null ? '' : ` (period ${period.toPrecision(3)} s)`}; comparing or fitting needs at least two`);
    }
  }
  const runStart = kind === 'decay' ? window[0] : tFirst;
  const maxLag = kind === 'waves' ? Math.min(30, 0.25 * length) : 0;
  // The run scenario.
  const set: Record<string, unknown> = {};
  const initialFromRecord: Record<string, number> = {};
  const dtOut = twinOutputInterval(record.dtMedian);
  if (kind === 'decay') {
    for (const ch of MOTION_CHANNELS) {
      const y = record.channels.get(ch);
      if (!y) continue;
      const period = periodIn(t, y, window[0], window[1]) ?? 12 * Math.max(7 * record.dtMedian, 1);
      const st = localState(t, y, window[0], period / 12);
      if (!st) return fail('measured', `${safeText(section.file)}: ${ch} has too few samples near the window start ${window[0]} s to take the initial state from`);
      const [pose, rate] = INITIAL_FIELDS[ch];
      initialFromRecord[pose] = st.value;
      initialFromRecord[rate] = st.rate;
    }
    // Body velocities from the earth-frame rates (small angles; surge and sway turned by the yaw).
    const yaw = ((initialFromRecord['initial.yaw_deg'] ?? ((base.initial as Record<string, number>).yaw_deg)) * Math.PI) / 180;
    if ('initial.u_m_s' in initialFromRecord || 'initial.v_m_s' in initialFromRecord) {
      const xd = initialFromRecord['initial.u_m_s'] ?? 0, yd = initialFromRecord['initial.v_m_s'] ?? 0;
      initialFromRecord['initial.u_m_s'] = cos(yaw) * xd + sin(yaw) * yd;
      initialFromRecord['initial.v_m_s'] = -sin(yaw) * xd + cos(yaw) * yd;
    }
    for (const [path, v] of Object.entries(initialFromRecord)) {
      const p = findParam(path);
      if (p && p.kind === 'number' && (v < p.min || v > p.max)) {
        return fail(path, `${safeText(section.file)}: the measured state at the window start ${window[0]} s gives ${path} = ${v.toPrecision(4)}, outside its range [${p.min}, ${p.max}]: start the window elsewhere`);
      }
      set[path] = v;
    }
    const seaType = (base.sea as Record<string, unknown>).type;
    if (seaType !== 'none') warnings.push(`twin.sea: the record has no eta: the scenario's sea (sea.type = ${JSON.stringify(seaType)}) runs as given, its time 0 at the window start ${window[0]} s`);
  } else if ((base.sea as Record<string, unknown>).type !== 'measured') {
    warnings.push(`twin.measured_sea: the record has eta: the run is in the measured sea (sea.type = "measured" instead of ${JSON.stringify((base.sea as Record<string, unknown>).type)})`);
    set['sea.type'] = 'measured';
  }
  if (kind === 'waves' && (base.mooring as Record<string, unknown> | undefined)?.enabled === true && !SLOW_STATE_CHANNELS.some((c) => record.channels.has(c))) {
    warnings.push(`twin.slow_state: ${safeText(section.file)}: the map has no surge, sway or yaw: the moored vessel's slow drift (the lines' periods of a minute or more) is found from the other motions (the lines' heel and trim of it), less well than from the horizontal motions: map those the record has (docs/twin.md, "The initial state of a wave record")`);
  }
  const duration = window[1] - runStart + maxLag + 2 * dtOut;
  set['simulation.duration_s'] = Math.max(duration, dtOut);
  const runScenario = withValues(base, set);
  // Line names for tension channels: from a build of the run scenario.
  let lineNames: string[] = [];
  if ([...record.channels.keys()].some((c) => c.startsWith('tension:'))) {
    const p = prepareScenario(runScenario, { hydro: opts.hydro ?? null, equilibrium: false });
    if (!p.ok) return { ok: false, issues: p.issues };
    const m = p.value.built.simulation.model.forceModels.find((f): f is MooringSystem => f instanceof MooringSystem);
    lineNames = m ? Array.from({ length: m.lineCount }, (_, k) => m.lineName(k)) : [];
  }
  const compared: ComparedChannel[] = [];
  for (const [channel, y] of record.channels) {
    const column = simColumnOf(channel, lineNames);
    if (!column) return fail('measured.map', `${safeText(section.file)}: ${safeText(channel)}: the scenario has no mooring line named '${safeText(channel.slice(8))}' (lines: ${lineNames.map((n) => `'${safeText(n)}'`).join(', ') || 'none, mooring.enabled is false'})`);
    const tt: number[] = [], yy: number[] = [];
    for (let i = 0; i < t.length; i++) if (t[i] >= window[0] - 1e-9 && t[i] <= window[1] + 1e-9 && Number.isFinite(y[i])) { tt.push(t[i]); yy.push(y[i]); }
    if (tt.length < 4) return fail('measured.window_s', `${safeText(section.file)}: ${channel} has ${tt.length} finite samples in the window ${window[0]}-${window[1]} s`);
    const tw = Float64Array.from(tt), yw = Float64Array.from(yy);
    const w = sampleWeights(tw);
    let norm = 0;
    for (let i = 0; i < yw.length; i++) norm += w[i] * yw[i] * yw[i];
    norm = Math.sqrt(norm);
    const scale = new Float64Array(yw.length);
    for (let i = 0; i < yw.length; i++) scale[i] = norm > 0 ? Math.sqrt(w[i]) / norm : 0;
    if (!(norm > 0)) warnings.push(`twin.zero_channel: ${channel} is zero throughout the window: its relative errors are not defined`);
    compared.push({ channel, column, unit: outputUnitOf(channel), t: tw, y: yw, weight: w, scale, shifted: channel !== 'eta' });
  }
  return {
    ok: true,
    value: { section, record, kind, window, runStart, decayChannel, runScenario, initialFromRecord, compared, maxLag, outputInterval: dtOut, warnings, hydro: opts.hydro ?? null },
  };
}

/** One run of the twin: the columns it compares, on the run's output grid (t = k dt from 0). */
export interface TwinRun {
  readonly dt: number;
  readonly columns: ReadonlyMap<string, Float64Array>;
  /** Rows reached (a failed run stops early: the columns hold NaN beyond). */
  readonly rows: number;
  readonly failure: string | null;
  readonly warnings: readonly string[];
  readonly scenario: Record<string, unknown>;
  /** Total inertia of the decaying DOF about CO (M_RB + M_A, kg m^2 or kg), for the extinction coefficients. */
  readonly inertia: number | null;
  /** The build's derived quantities (KG_m, r44_m, ...) and the rigid-body roll inertia about CO (kg m^2). */
  readonly derived: Readonly<Record<string, number>>;
  readonly rollInertiaCO: number;
}

/** What a residual needs of a run: its columns on the output grid and whether it failed (a TwinRun, or one unpacked: unpackRun). */
export type RunColumns = Pick<TwinRun, 'dt' | 'columns' | 'failure'>;

/** The distinct columns of these channels, in order (runTwin's and packRun's). */
export function columnsOf(channels: readonly ComparedChannel[]): string[] {
  return [...new Set(channels.map((c) => c.column))];
}

/**
 * A run's columns as one Float64Array, for an evaluator to send back (a worker thread, a pool
 * worker): [dt, rows per column, then each column of `columns` in turn]; unpackRun reads it back.
 */
export function packRun(run: RunColumns, columns: readonly string[]): Float64Array {
  const n = columns.length > 0 ? run.columns.get(columns[0])!.length : 0;
  const out = new Float64Array(2 + n * columns.length);
  out[0] = run.dt;
  out[1] = n;
  columns.forEach((c, j) => out.set(run.columns.get(c)!, 2 + j * n));
  return out;
}

/** packRun's array back as the run's columns (a run that failed is sent as null, not packed); null if its shape is not that of these columns. */
export function unpackRun(packed: Float64Array, columns: readonly string[]): RunColumns | null {
  const n = packed[1];
  if (!(packed.length >= 2 && Number.isInteger(n) && n >= 0 && packed.length === 2 + n * columns.length)) return null;
  return { dt: packed[0], failure: null, columns: new Map(columns.map((c, j) => [c, packed.subarray(2 + j * n, 2 + (j + 1) * n)])) };
}

/** The motion columns every row starts with (system/simulation.ts MOTION_CHANNELS). */
const MOTION_COLUMNS = SIM_MOTION_CHANNELS.length;

const DOF_INDEX: Readonly<Record<string, number>> = { surge: 0, sway: 1, heave: 2, roll: 3, pitch: 4, yaw: 5 };

/** Runs the twin's scenario with some fields set (a calibration's trial point); null values leave a field to be derived. */
export function runTwin(setup: TwinSetup, values: Readonly<Record<string, unknown>> = {}, duration_s: number | null = null, channels: readonly ComparedChannel[] = setup.compared): TwinResult<TwinRun> {
  const scenario = withValues(setup.runScenario, { ...values, 'simulation.output_interval_s': setup.outputInterval, ...(duration_s === null ? {} : { 'simulation.duration_s': duration_s }) });
  const prepared = prepareScenario(scenario, { hydro: setup.hydro });
  if (!prepared.ok) return { ok: false, issues: prepared.issues };
  const sim = prepared.value.built.simulation;
  const duration = prepared.value.built.duration;
  const dt = sim.outputInterval;
  const n = Math.floor(duration / dt + 1e-9) + 1;
  // The columns asked for (an evaluation's: its residual's, evaluatedChannels; else every compared channel's).
  const wanted = columnsOf(channels);
  const index = wanted.map((c) => sim.channels.indexOf(c));
  const missing = wanted.find((_, i) => index[i] < 0);
  if (missing) return fail('measured.map', `the run has no column ${missing}`);
  // Motions only (no tension compared): rows without the force models' channels (the sea's loads
  // and elevation, the lines' tensions cost as much as a step each), the same motion bits.
  if (index.every((i) => i < MOTION_COLUMNS)) sim.rowForceChannels = false;
  const cols = wanted.map(() => new Float64Array(n).fill(NaN));
  let k = 0;
  sim.advance(duration, (row) => {
    if (k >= n) return;
    for (let j = 0; j < index.length; j++) cols[j][k] = row[index[j]];
    k++;
  });
  const dof = setup.decayChannel ? DOF_INDEX[setup.decayChannel] : -1;
  return {
    ok: true,
    value: {
      dt, columns: new Map(wanted.map((c, j) => [c, cols[j]])), rows: k,
      failure: sim.failure ? sim.failure.message : null,
      // The alignment's margin makes the run up to maxLag longer than the record: not a repeat worth a warning.
      warnings: sim.warnings.filter((w) => !(w.code === 'sea.measured_repeat' && duration <= setup.record.t[setup.record.t.length - 1] - setup.record.t[0] + setup.maxLag + 3 * dt))
        .map((w) => `${w.code}: ${w.message}`), scenario,
      inertia: dof >= 0 ? sim.model.M[dof * 7] : null,
      derived: prepared.value.built.derived,
      rollInertiaCO: prepared.value.built.particulars.Ig[0] + prepared.value.built.particulars.mass * prepared.value.built.particulars.rg[2] * prepared.value.built.particulars.rg[2],
    },
  };
}

/** The run length the fitted channels need once the time offset is known (s): their last sample and three rows. */
export function fitDuration(setup: TwinSetup, offset: number, dt: number): number {
  let end = 0;
  for (const c of fittedChannels(setup)) end = Math.max(end, c.t[c.t.length - 1] - setup.runStart - (c.shifted ? offset : 0));
  return end + 3 * dt;
}

/** The simulated values of a compared channel at its measured times (offset applied to motions). */
export function simulatedAt(setup: TwinSetup, run: RunColumns, c: ComparedChannel, offset: number): Float64Array {
  const col = run.columns.get(c.column)!;
  const out = new Float64Array(c.t.length);
  const shift = setup.runStart + (c.shifted ? offset : 0);
  for (let i = 0; i < c.t.length; i++) out[i] = sampleUniform(col, 0, run.dt, c.t[i] - shift);
  return out;
}

/**
 * The channels a calibration fits: a decay record's decaying channel (the others start from
 * their measured state but are only compared: a coupled drift of a few centimetres would weigh as
 * much as the decay itself), a wave record's every motion and tension channel but surge, sway and
 * yaw: those give the run its slow state over the window (twin/slowState.ts) and are compared; in
 * the fit their slow drift (metres, from the drift model's approximations) would outweigh the
 * wave-frequency motions it is about (the wave example at bed9e6d, before the slow state was
 * followed through the fit: with sway fitted, roll damping ratio +6.9 % and b44 quadratic -20 %;
 * without, +3.2 % and -11 %). A mooring is fitted from tension channels
 * (or from the horizontal motions when they are all the record maps besides eta).
 */
export function fittedChannels(setup: TwinSetup): ComparedChannel[] {
  if (setup.kind === 'decay' && setup.decayChannel) return setup.compared.filter((c) => c.channel === setup.decayChannel);
  const motions = setup.compared.filter((c) => c.channel !== 'eta');
  const wave = motions.filter((c) => !(SLOW_STATE_CHANNELS as readonly string[]).includes(c.channel));
  return wave.length > 0 ? wave : motions;
}

/**
 * The residual vector of a run: for each fitted channel (fittedChannels), (sim - measured) sqrt(w_i) /
 * ||measured|| at every measured sample, so that its squared norm is the sum over channels of
 * rel_l2^2. Null when the run failed or left a sample unreached.
 */
export function twinResidual(setup: TwinSetup, run: TwinRun, offset: number): Float64Array | null {
  return residualOver(setup, run, offset, fittedChannels(setup));
}

/**
 * The horizontal channels a wave record's slow state comes from (twin/slowState.ts) when they are
 * compared but not fitted (fittedChannels): a calibration finds their slow state again at every
 * point from their residual (calibrate.ts, slowProjector). None for a decay.
 */
export function slowChannels(setup: TwinSetup): ComparedChannel[] {
  if (setup.kind !== 'waves') return [];
  const fitted = fittedChannels(setup);
  if (slowFromFitted(setup)) return fitted;
  return setup.compared.filter((c) => (SLOW_STATE_CHANNELS as readonly string[]).includes(c.channel) && c.scale.some((w) => w > 0) && !fitted.includes(c));
}

/**
 * Whether a wave record's slow state comes from its fitted motions themselves: a moored scenario
 * whose map has no surge, sway or yaw (twin.slow_state warns). The slow drift still shows in them
 * (the lines heel and trim the vessel as it drifts), so it is found there, and the fit sees the
 * part of their residual that no slow state explains (twin/slowState.ts).
 */
export function slowFromFitted(setup: TwinSetup): boolean {
  return setup.kind === 'waves' && (setup.runScenario.mooring as Record<string, unknown> | undefined)?.enabled === true
    && !setup.compared.some((c) => (SLOW_STATE_CHANNELS as readonly string[]).includes(c.channel));
}

/**
 * The channels an evaluation's residual is made of: the fitted channels, then the slow channels.
 * A run for them alone (runTwin's channels) writes motion rows only unless a tension is fitted:
 * a wave record's eta is compared but not fitted, and its column (the sea's elevation) would have
 * every row carry the force models' channels (the 401-component sea's loads and drift, the lines'
 * catenaries): 11 % of a wave-example run's wave-load evaluations, besides the lines'.
 */
export function evaluatedChannels(setup: TwinSetup): ComparedChannel[] {
  return [...fittedChannels(setup), ...slowChannels(setup)];
}

/** An evaluation's residual: the fitted channels' (twinResidual), then the slow channels' (slowChannels), as twinResidual scales them. */
export function evaluationResidual(setup: TwinSetup, run: RunColumns, offset: number): Float64Array | null {
  return residualOver(setup, run, offset, evaluatedChannels(setup));
}

function residualOver(setup: TwinSetup, run: RunColumns, offset: number, parts: readonly ComparedChannel[]): Float64Array | null {
  if (run.failure) return null;
  let m = 0;
  for (const c of parts) m += c.t.length;
  const r = new Float64Array(m);
  let o = 0;
  for (const c of parts) {
    const s = simulatedAt(setup, run, c, offset);
    for (let i = 0; i < s.length; i++) {
      const v = (s[i] - c.y[i]) * c.scale[i];
      if (!Number.isFinite(v)) return null;
      r[o++] = v;
    }
  }
  return r;
}

/** How the time offset was chosen. */
export type OffsetSource = 'given' | 'decay start' | 'cross-correlation' | 'none';

/** The time offset: given, 0 for a decay (the run starts at the measured state), else cross-correlation of the align channel. */
export function timeOffset(setup: TwinSetup, run: TwinRun): { offset: number; source: OffsetSource; channel: string | null; correlation: number | null } {
  const given = setup.section.time_offset_s;
  if (given !== null) return { offset: given, source: 'given', channel: null, correlation: null };
  if (setup.kind === 'decay') return { offset: 0, source: 'decay start', channel: null, correlation: null };
  const candidates = setup.compared.filter((c) => c.shifted);
  const named = setup.section.align_channel;
  const c = named ? candidates.find((x) => x.channel === named) : (candidates.find((x) => x.channel === 'heave') ?? candidates[0]);
  if (!c) return { offset: 0, source: 'none', channel: null, correlation: null };
  const tRun = new Float64Array(c.t.length);
  for (let i = 0; i < c.t.length; i++) tRun[i] = c.t[i] - setup.runStart;
  const a = alignByCorrelation(tRun, c.y, run.columns.get(c.column)!, 0, run.dt, setup.maxLag, setup.record.dtMedian);
  return a ? { offset: a.offset, source: 'cross-correlation', channel: c.channel, correlation: a.correlation } : { offset: 0, source: 'none', channel: c.channel, correlation: null };
}

export type ChannelReport = ChannelMetrics & Partial<DecayMetrics>;

/** The decay analysis of the decaying channel, measured and simulated, with the dimensional coefficients. */
export interface DecayReport {
  readonly channel: string;
  readonly unit: string;
  readonly measured: RecordDecay;
  readonly simulated: RecordDecay;
  /** M_RB + M_A of the DOF about CO (kg m^2 or kg); B_linear = 2 alpha I, B_quadratic = beta I (in rad for angles). */
  readonly inertia: number | null;
  readonly b_linear_measured: number | null;
  readonly b_quadratic_measured: number | null;
}

export interface Comparison {
  readonly kind: RecordKind;
  readonly window_s: readonly [number, number];
  readonly run_start_s: number;
  readonly time_offset_s: number;
  readonly offset_source: OffsetSource;
  readonly align_channel: string | null;
  readonly correlation: number | null;
  readonly metrics: Readonly<Record<string, ChannelReport>>;
  /** Sum over the fitted channels (fittedChannels) of rel_l2^2: twice the calibration's cost. */
  readonly cost: number;
  readonly decay: DecayReport | null;
  /** Every compared channel's samples: record time, measured, simulated (the page's overlay). */
  readonly series: readonly { channel: string; unit: string; t: Float64Array; measured: Float64Array; simulated: Float64Array }[];
  readonly failure: string | null;
  readonly warnings: readonly string[];
  readonly initial_from_record: Readonly<Record<string, number>>;
}

/** Compares a run with the record (offset null: chosen by timeOffset). */
export function compareRun(setup: TwinSetup, run: TwinRun, offsetIn: number | null = null): Comparison {
  const chosen = offsetIn === null ? timeOffset(setup, run) : { offset: offsetIn, source: 'given' as OffsetSource, channel: null, correlation: null };
  const metrics: Record<string, ChannelReport> = {};
  const series: Comparison['series'][number][] = [];
  let cost = 0;
  const fitted = new Set(fittedChannels(setup).map((c) => c.channel));
  for (const c of setup.compared) {
    const s = simulatedAt(setup, run, c, chosen.offset);
    const m = channelMetrics(c.t, c.y, s);
    const d = setup.kind === 'decay' && c.channel !== 'eta' && !c.channel.startsWith('tension:') ? decayMetrics(c.t, c.y, s) : {};
    metrics[c.channel] = { ...m, ...d };
    if (fitted.has(c.channel)) cost += m.rel_l2 * m.rel_l2;
    series.push({ channel: c.channel, unit: c.unit, t: c.t, measured: c.y, simulated: s });
  }
  let decay: DecayReport | null = null;
  if (setup.decayChannel) {
    const c = setup.compared.find((x) => x.channel === setup.decayChannel)!;
    const meas = analyseRecordDecay(c.t, c.y);
    const sim = analyseRecordDecay(c.t, simulatedAt(setup, run, c, chosen.offset));
    const toRad = c.unit === 'deg' ? 180 / Math.PI : 1;
    const I = run.inertia;
    decay = {
      channel: c.channel, unit: c.unit, measured: meas, simulated: sim, inertia: I,
      b_linear_measured: I !== null && meas.alpha_per_s !== null ? 2 * meas.alpha_per_s * I : null,
      b_quadratic_measured: I !== null && meas.beta_per_unit !== null ? meas.beta_per_unit * toRad * I : null,
    };
  }
  return {
    kind: setup.kind, window_s: setup.window, run_start_s: setup.runStart, time_offset_s: chosen.offset, offset_source: chosen.source,
    align_channel: chosen.channel, correlation: chosen.correlation, metrics, cost, decay, series, failure: run.failure,
    warnings: [...setup.warnings, ...run.warnings], initial_from_record: setup.initialFromRecord,
  };
}

/** prepareTwin, one run and compareRun: the CLI's `compare` and the page's overlay. */
export function compareScenario(scenario: unknown, opts: { hydro?: HydroDatabase | null } = {}): TwinResult<{ setup: TwinSetup; run: TwinRun; comparison: Comparison }> {
  // A wave record's slow initial state first, as a calibration does (twin/slowState.ts).
  const slow = withSlowState(scenario, opts);
  if (!slow.ok) return slow;
  const prepared = prepareTwin(slow.value.scenario, opts);
  if (!prepared.ok) return prepared;
  const setup: TwinSetup = { ...prepared.value, initialFromRecord: { ...prepared.value.initialFromRecord, ...slow.value.initial } };
  const run = runTwin(setup);
  if (!run.ok) return run;
  return { ok: true, value: { setup, run: run.value, comparison: compareRun(setup, run.value) } };
}
