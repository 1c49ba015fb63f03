/**
 * Calibration: bounded nonlinear least squares (twin/lm.ts) over chosen scenario fields, each
 * residual a deterministic run of the twin (twin/twin.ts). Written as a generator of evaluation
 * batches, so that the CLI can evaluate a Jacobian's columns in worker threads and the page's
 * worker one run per timer callback (progress, Cancel), with the same arithmetic and order.
 *
 * Parameters: any live numeric field (--fit PATH[=LO:HI]), bounded by its valid range or LO:HI
 * inside it; a field left to be derived (null: KG, a radius of gyration, the roll added inertia
 * fraction) starts from its derived value. The time offset is chosen once, at the start (given,
 * 0 for a decay, else cross-correlation), and held through the fit. Output: the fitted values with
 * their standard deviations, a flag on a parameter at a bound or correlated with another
 * (|r| > 0.95: not identifiable from this record), metrics before and after, the calibrated scenario.
 */
import type { HydroDatabase } from '../hydro/database.ts';
import type { ValidationIssue } from '../scenario/paramSpec.ts';
import { findParam } from '../scenario/sections.ts';
import { getPath } from '../scenario/validate.ts';
import { safeText } from '../scenario/limits.ts';
import { exp } from '../math/detmath.ts';
import { levenbergMarquardt, type LmRequest, type LmResult } from './lm.ts';
import { compareRun, evaluatedChannels, evaluationResidual, fitDuration, prepareTwin, runTwin, slowChannels, withValues, type Comparison, type TwinResult, type TwinRun, type TwinSetup } from './twin.ts';
import { slowStateRun, slowStateSteps, type SlowState } from './slowState.ts';
import { solveSmall } from './lm.ts';

/** |r| above which two parameters are flagged as not separately identifiable. */
export const CORRELATION_FLAG = 0.95;
export const DEFAULT_MAX_ITERATIONS = 30;

export interface FitSpec {
  readonly path: string;
  readonly lo?: number;
  readonly hi?: number;
}

/** `PATH[=LO:HI]` of --fit (and the page's fit list). */
export function parseFitSpec(text: string): { ok: true; value: FitSpec } | { ok: false; message: string } {
  const t = text.trim();
  const eq = t.indexOf('=');
  if (eq < 0) return { ok: true, value: { path: t } };
  const path = t.slice(0, eq).trim();
  const m = /^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*:\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*$/.exec(t.slice(eq + 1));
  if (!m) return { ok: false, message: `--fit ${safeText(t)}: the bounds must be LO:HI, two plain numbers (e.g. ${safeText(path)}=0:1e8)` };
  const lo = Number(m[1]), hi = Number(m[2]);
  if (!(hi > lo)) return { ok: false, message: `--fit ${safeText(t)}: HI must be above LO` };
  return { ok: true, value: { path, lo, hi } };
}

/** Derived values a null field starts from (the build's derived quantities). */
function derivedStart(path: string, run: TwinRun): number | null {
  const d = run.derived;
  switch (path) {
    case 'vessel.kg_m': return d.KG_m ?? null;
    case 'vessel.r44_m': return d.r44_m ?? null;
    case 'vessel.r55_m': return d.r55_m ?? null;
    case 'vessel.r66_m': return d.r66_m ?? null;
    case 'vessel.roll_added_inertia_fraction': return d.A44_kg_m2 !== undefined && run.rollInertiaCO > 0 ? d.A44_kg_m2 / run.rollInertiaCO : null;
    default: return null;
  }
}

export interface ResolvedFit {
  readonly paths: readonly string[];
  readonly x0: readonly number[];
  readonly lo: readonly number[];
  readonly hi: readonly number[];
  readonly typical: readonly number[];
}

/** Checks the fitted fields and finds their starts and bounds; every problem names the field. */
export function resolveFits(setup: TwinSetup, run: TwinRun, fits: readonly FitSpec[]): TwinResult<ResolvedFit> {
  const issues: ValidationIssue[] = [];
  const paths: string[] = [], x0: number[] = [], lo: number[] = [], hi: number[] = [], typical: number[] = [];
  if (fits.length === 0) return { ok: false, issues: [{ path: '--fit', message: 'give at least one field to fit (--fit PATH[=LO:HI], e.g. --fit damping.b44_N_m_s)' }] };
  for (const f of fits) {
    const p = findParam(f.path);
    const at = `--fit ${safeText(f.path)}`;
    if (!p) { issues.push({ path: f.path, message: `${at}: unknown field (docs/scenario.md lists them)` }); continue; }
    if (p.kind !== 'number' || p.integer) { issues.push({ path: f.path, message: `${at}: only a continuous number field can be fitted (this one is ${p.kind === 'number' ? 'a whole number' : p.kind})` }); continue; }
    if (p.applies !== 'live') { issues.push({ path: f.path, message: `${at}: a reset-only field cannot be fitted (only live numeric fields: docs/scenario.md)` }); continue; }
    if (Object.hasOwn(setup.initialFromRecord, f.path)) { issues.push({ path: f.path, message: `${at}: ${setup.kind === 'decay' ? 'taken from the record at the window start (the decay\'s measured initial state)' : 'taken from the record (the slow state its horizontal motions give over the window: docs/twin.md)'}, not fitted` }); continue; }
    if (paths.includes(f.path)) { issues.push({ path: f.path, message: `${at}: given twice` }); continue; }
    const low = f.lo ?? p.min, high = f.hi ?? p.max;
    if (low < p.min || high > p.max || (p.minExclusive && low <= p.min && f.lo !== undefined) || !(high > low)) {
      issues.push({ path: f.path, message: `${at}=${low}:${high}: the bounds must lie inside the field's valid range [${p.min}, ${p.max}]${p.unit !== '-' ? ` ${p.unit}` : ''}` });
      continue;
    }
    const span = high - low;
    const l = p.minExclusive && low <= p.min ? low + Math.max(1e-9 * span, 1e-12) : low;
    const h = p.maxExclusive && high >= p.max ? high - 1e-9 * span : high;
    let start = getPath(setup.runScenario, f.path);
    if (start === null || start === undefined) start = derivedStart(f.path, run);
    if (typeof start !== 'number' || !Number.isFinite(start)) {
      issues.push({ path: f.path, message: `${at}: the field is left to be derived and has no derived value to start from: give a start with --set ${safeText(f.path)}=VALUE` });
      continue;
    }
    if (start < l || start > h) { issues.push({ path: f.path, message: `${at}: the start ${start} lies outside the bounds [${l}, ${h}]` }); continue; }
    paths.push(f.path); x0.push(start); lo.push(l); hi.push(h);
    typical.push(Math.abs(start) > 0 ? Math.abs(start) : Math.max(1e-3 * (Number.isFinite(span) ? span : 1), 1e-12));
  }
  return issues.length > 0 ? { ok: false, issues } : { ok: true, value: { paths, x0, lo, hi, typical } };
}

/** What an evaluator needs to set itself up (once) and evaluate points of one calibration. */
export interface EvaluationContext {
  /** The scenario given (with its measured record): prepareTwin of it is the same everywhere. */
  readonly scenario: Record<string, unknown>;
  readonly paths: readonly string[];
  readonly offset: number;
  /** Run length of every evaluation (s): the fitted channels' last sample after the offset (fitDuration); null: the scenario's. */
  readonly duration: number | null;
  /**
   * What an evaluation answers: absent, the point's residual (a fit's point); 'run', the run's
   * evaluated channels, packed (twin.ts packRun: a wave record's slow-state runs, whose residuals
   * the calibration makes itself once the time offset is known; slowState.ts).
   */
  readonly answer?: 'run';
  /** How many workers are worth having for this calibration (the fitted fields' count; the paths' count if absent). */
  readonly width?: number;
}

/**
 * One batch to evaluate: residual vectors at these points (null for a point that does not run);
 * first, for a wave record with horizontal motions, 'slow-state': the runs its slow state is
 * found from (the context's scenario as given, the points its initial fields, answered 'run').
 */
export interface EvaluationBatch extends Omit<LmRequest, 'purpose'> {
  readonly purpose: LmRequest['purpose'] | 'slow-state';
  readonly context: EvaluationContext;
}

/** The worker threads or pool workers worth having for a calibration's batches: its width, at most `cores`. */
export function evaluationWorkers(ctx: EvaluationContext, cores: number): number {
  return Math.min(cores, ctx.width ?? ctx.paths.length);
}

/**
 * A run of at least this time (the first one evaluated after the start run, which also compiles
 * the code: CPU time in the CLI, wall time in the page's worker) is worth evaluating in worker
 * threads (the CLI) or the page's pool of twin workers: below it their start-up and messages cost
 * more than the runs (the decay example's 10 ms runs; the wave example's 600 s runs take 0.3 s).
 */
export const POOL_MIN_RUN_MS = 150;

/** The progress bar's fraction after `runs` runs of a p-parameter fit (the count is not known in advance). */
export function calibrationProgress(runs: number, p: number): number {
  return Math.min(0.97, 1 - exp(-runs / (6 * (p + 1))));
}

/** The values of a point, as the scenario fields they set. */
export function valuesOf(paths: readonly string[], x: ArrayLike<number>): Record<string, number> {
  const out: Record<string, number> = {};
  paths.forEach((p, j) => { out[p] = x[j]; });
  return out;
}

/**
 * One evaluation: a run at the point and its residual (null if it does not run): the fitted
 * channels', then a wave record's slow channels' (twin.ts evaluationResidual), from which the
 * calibration finds the slow state at this point (slowProjector).
 */
export function evaluatePoint(setup: TwinSetup, ctx: EvaluationContext, x: ArrayLike<number>): Float64Array | null {
  if (ctx.answer === 'run') return slowStateRun(setup, ctx.paths, x);
  const run = runTwin(setup, valuesOf(ctx.paths, x), ctx.duration, evaluatedChannels(setup));
  return run.ok ? evaluationResidual(setup, run.value, ctx.offset) : null;
}

/**
 * The slow state found again at every point of a calibration, to first order and without runs
 * of its own (docs/twin.md, "The slow state in a calibration"). The slow state (twin/slowState.ts)
 * is found once, at the start values; but it depends on them (the wave example: sway 1.03 m at
 * the start values, 1.21 m at the hidden ones, the lines' heel of that difference ringing at
 * the sway period through the window), so a fit that held it would fit the start values' slow
 * transient as roll damping. The runs that found it give the change of every evaluated channel
 * per unit of each slow field, H = [H_f; H_s] (fitted channels, slow channels); at a point with
 * residual [r_f; r_s], the slow state's change is da = argmin ||r_s + H_s da|| and the fitted
 * residual the one of that state, r_f + H_f da (variable projection, linearised). All in the
 * calibration's own thread: evaluators only return [r_f; r_s].
 */
interface SlowProjector {
  readonly fields: readonly string[];
  readonly start: readonly number[];
  /** Length of the fitted part. */
  readonly mf: number;
  readonly H: readonly Float64Array[];
  /** H_s^T H_s (n x n). */
  readonly A: Float64Array;
}

function slowProjector(setup: TwinSetup, slow: SlowState, offset: number): SlowProjector | null {
  const resp = slow.response;
  if (!resp) return null;
  let ms = 0;
  for (const c of slowChannels(setup)) ms += c.t.length;
  if (ms === 0) return null;
  const base = evaluationResidual(setup, resp.runs[0], offset);
  if (!base) return null;
  const n = resp.fields.length, m = base.length, mf = m - ms;
  const H: Float64Array[] = [];
  for (let k = 0; k < n; k++) {
    const r = evaluationResidual(setup, resp.runs[1 + k], offset);
    if (!r || r.length !== m) return null;
    const h = new Float64Array(m);
    for (let i = 0; i < m; i++) h[i] = (r[i] - base[i]) / resp.steps[k];
    H.push(h);
  }
  const A = new Float64Array(n * n);
  for (let j = 0; j < n; j++) {
    for (let k = 0; k < n; k++) {
      let v = 0;
      for (let i = mf; i < m; i++) v += H[j][i] * H[k][i];
      A[j * n + k] = v;
    }
  }
  return { fields: resp.fields, start: resp.fields.map((f) => slow.initial[f]), mf, H, A };
}

/** The fitted residual at the slow state of this point, and that state's change (null without a projector: the residual as it is). */
function projected(P: SlowProjector | null, e: Float64Array | null): { r: Float64Array | null; da: Float64Array | null } {
  if (!P || !e) return { r: e, da: null };
  const n = P.fields.length, m = e.length, mf = P.mf;
  if (m !== P.H[0].length) return { r: null, da: null };
  const b = new Float64Array(n);
  for (let k = 0; k < n; k++) {
    let v = 0;
    for (let i = mf; i < m; i++) v -= P.H[k][i] * e[i];
    b[k] = v;
  }
  const da = solveSmall(P.A, b, n);
  if (!da) return { r: e.subarray(0, mf), da: null };
  const r = new Float64Array(mf);
  for (let i = 0; i < mf; i++) {
    let v = e[i];
    for (let k = 0; k < n; k++) v += P.H[k][i] * da[k];
    r[i] = v;
  }
  return { r, da };
}

export interface FittedParameter {
  readonly initial: number;
  readonly value: number;
  readonly std: number | null;
  readonly lo: number;
  readonly hi: number;
  readonly at_bound: 'lower' | 'upper' | null;
  /** Other parameters with |r| > 0.95: this record cannot tell them apart. */
  readonly correlated_with: readonly { readonly path: string; readonly r: number }[];
  readonly identifiable: boolean;
}

/** Per-channel metrics as FIT.json and CMP.json write them. */
export type MetricsTable = Readonly<Record<string, Readonly<Record<string, number | null>>>>;

export interface CalibrationResult {
  readonly parameters: Readonly<Record<string, FittedParameter>>;
  readonly metrics: { readonly before: MetricsTable; readonly after: MetricsTable };
  readonly time_offset_s: number;
  readonly converged: boolean;
  readonly message: string;
  readonly iterations: number;
  /** Runs of the core: the fit's evaluations (the first, at the start, also the before comparison's) and the after run. */
  readonly runs: number;
  readonly cost_before: number;
  readonly cost_after: number;
  readonly window_s: readonly [number, number];
  readonly kind: 'decay' | 'waves';
  readonly offset_source: string;
  readonly correlation: readonly (readonly (number | null)[])[];
  readonly warnings: readonly string[];
  /** The calibrated scenario: the run scenario with the fitted values, its window and offset resolved. */
  readonly scenario: Record<string, unknown>;
  readonly before: Comparison;
  readonly after: Comparison;
}

/** A comparison's metrics as plain JSON numbers (NaN/Infinity as null). */
export function metricsTable(c: Comparison): MetricsTable {
  const out: Record<string, Record<string, number | null>> = {};
  for (const [ch, m] of Object.entries(c.metrics)) {
    const row: Record<string, number | null> = {};
    for (const [k, v] of Object.entries(m)) row[k] = typeof v === 'number' && Number.isFinite(v) ? v : null;
    out[ch] = row;
  }
  return out;
}

export interface CalibrationOptions {
  readonly hydro?: HydroDatabase | null;
  readonly maxIterations?: number;
}

/** The scenario a calibration ends with: the run scenario, the fitted values, window and offset written in. */
export function calibratedScenario(setup: TwinSetup, paths: readonly string[], x: ArrayLike<number>, offset: number): Record<string, unknown> {
  const s = withValues(setup.runScenario, valuesOf(paths, x));
  const measured = { ...(s.measured as Record<string, unknown>), window_s: [setup.window[0], setup.window[1]], time_offset_s: offset };
  return { ...s, measured };
}

/**
 * The calibration as a generator: it yields evaluation batches (answer each with the residuals of
 * its points, in order) and returns the result or the issues that stopped it before it began.
 */
export function* calibrationSteps(scenario: unknown, fits: readonly FitSpec[], opts: CalibrationOptions = {}): Generator<EvaluationBatch, TwinResult<CalibrationResult>, readonly (Float64Array | null)[]> {
  // A wave record's slow initial state first (twin/slowState.ts): its runs in one batch (side by
  // side where the driver has threads); every run after, here and in the evaluators (the
  // context's scenario), starts from it.
  const given = prepareTwin(scenario, { hydro: opts.hydro ?? null });
  if (!given.ok) return given;
  const slowSteps = slowStateSteps(scenario, given.value);
  let slowReply: readonly (Float64Array | null)[] = [];
  let slow: TwinResult<SlowState>;
  for (;;) {
    const s = slowSteps.next(slowReply);
    if (s.done) { slow = s.value; break; }
    const context: EvaluationContext = { scenario: scenario as Record<string, unknown>, paths: s.value.fields, offset: 0, duration: null, answer: 'run', width: Math.max(1, fits.length) };
    slowReply = yield { purpose: 'slow-state', iteration: 0, points: s.value.points, cost: NaN, context };
  }
  if (!slow.ok) return slow;
  const runScenario = slow.value.scenario;
  const prepared = prepareTwin(runScenario, { hydro: opts.hydro ?? null });
  if (!prepared.ok) return prepared;
  const setup: TwinSetup = { ...prepared.value, initialFromRecord: { ...prepared.value.initialFromRecord, ...slow.value.initial } };
  const first = runTwin(setup);
  if (!first.ok) return first;
  if (first.value.failure) return { ok: false, issues: [{ path: '(run)', message: `the run at the start values failed: ${first.value.failure}` }] };
  const before = compareRun(setup, first.value);
  const resolved = resolveFits(setup, first.value, fits);
  if (!resolved.ok) return resolved;
  const rf = resolved.value;
  const context: EvaluationContext = {
    scenario: runScenario as Record<string, unknown>, paths: rf.paths, offset: before.time_offset_s, width: rf.paths.length,
    duration: Math.min(fitDuration(setup, before.time_offset_s, first.value.dt), setup.runScenario.simulation ? ((setup.runScenario.simulation as Record<string, number>).duration_s) : Infinity),
  };
  const lm = levenbergMarquardt({ x0: rf.x0, lo: rf.lo, hi: rf.hi, typical: rf.typical, maxIterations: opts.maxIterations ?? DEFAULT_MAX_ITERATIONS });
  // The slow state at each point (slowProjector): its change kept per point, for the result's run.
  const projector = slowProjector(setup, slow.value, before.time_offset_s);
  const slowAt = new Map<string, Float64Array | null>();
  const keyOf = (x: ArrayLike<number>) => Array.from(x).join(',');
  const fitted = (x: ArrayLike<number>, e: Float64Array | null): Float64Array | null => {
    const p = projected(projector, e);
    if (projector) slowAt.set(keyOf(x), p.da);
    return p.r;
  };
  let reply: readonly (Float64Array | null)[] = [];
  let result: LmResult;
  for (;;) {
    const step = lm.next(reply);
    if (step.done) { result = step.value; break; }
    // The start point is the first run's (a run's steps do not depend on its end, and a derived
    // field set to its derived value builds the same model: the same residual bits).
    if (step.value.purpose === 'start') { reply = [fitted(rf.x0, evaluationResidual(setup, first.value, before.time_offset_s))]; continue; }
    const points = step.value.points;
    const raw = yield { ...step.value, context };
    reply = raw.map((e, i) => fitted(points[i], e));
  }
  // The result's run from its own slow state.
  let final = setup;
  const da = slowAt.get(keyOf(result.x));
  if (projector && da) {
    const moved: Record<string, number> = {};
    projector.fields.forEach((f, k) => { moved[f] = projector.start[k] + da[k]; });
    final = { ...setup, runScenario: withValues(setup.runScenario, moved), initialFromRecord: { ...setup.initialFromRecord, ...moved } };
  }
  const finalRun = runTwin(final, valuesOf(rf.paths, result.x));
  if (!finalRun.ok) return finalRun;
  const after = compareRun(final, finalRun.value, before.time_offset_s);
  const p = rf.paths.length;
  const parameters: Record<string, FittedParameter> = {};
  const correlation: (number | null)[][] = [];
  for (let j = 0; j < p; j++) {
    const row: (number | null)[] = [];
    const strong: { path: string; r: number }[] = [];
    for (let k = 0; k < p; k++) {
      const r = result.correlation[j * p + k];
      row.push(Number.isFinite(r) ? r : null);
      if (k !== j && Number.isFinite(r) && Math.abs(r) > CORRELATION_FLAG) strong.push({ path: rf.paths[k], r });
    }
    correlation.push(row);
    const std = result.std[j];
    parameters[rf.paths[j]] = {
      initial: rf.x0[j], value: result.x[j], std: Number.isFinite(std) ? std : null, lo: rf.lo[j], hi: rf.hi[j],
      at_bound: result.atBound[j], correlated_with: strong, identifiable: result.atBound[j] === null && strong.length === 0 && Number.isFinite(std),
    };
  }
  const warnings = [...before.warnings];
  if (!result.converged) warnings.push(`twin.not_converged: ${result.message}`);
  for (const [path, f] of Object.entries(parameters)) {
    if (f.at_bound) warnings.push(`twin.at_bound: ${path} = ${f.value} ended at its ${f.at_bound} bound (${f.at_bound === 'lower' ? f.lo : f.hi}): widen the bound or fix the field`);
    if (f.correlated_with.length > 0) warnings.push(`twin.correlated: ${path} is correlated with ${f.correlated_with.map((c) => `${c.path} (r = ${c.r.toFixed(3)})`).join(', ')}: this record cannot identify them separately`);
  }
  return {
    ok: true,
    value: {
      parameters, metrics: { before: metricsTable(before), after: metricsTable(after) }, time_offset_s: before.time_offset_s,
      converged: result.converged, message: result.message, iterations: result.iterations, runs: result.evaluations + 1 + slow.value.runs,
      cost_before: before.cost, cost_after: after.cost, window_s: setup.window, kind: setup.kind, offset_source: before.offset_source,
      correlation, warnings, scenario: calibratedScenario(final, rf.paths, result.x, before.time_offset_s), before, after,
    },
  };
}

/** A calibration evaluated in this thread, one point after another (tests, scripts, the page's worker logic). */
export function calibrate(scenario: unknown, fits: readonly FitSpec[], opts: CalibrationOptions & { onBatch?: (b: EvaluationBatch) => void } = {}): TwinResult<CalibrationResult> {
  const steps = calibrationSteps(scenario, fits, opts);
  let setup: TwinSetup | null = null, setupFor: EvaluationContext | null = null;
  let reply: readonly (Float64Array | null)[] = [];
  for (;;) {
    const s = steps.next(reply);
    if (s.done) return s.value;
    const batch = s.value;
    opts.onBatch?.(batch);
    if (!setup || setupFor !== batch.context) {
      // A twin per context (the slow state's runs have theirs, the fit's points theirs).
      const p = prepareTwin(batch.context.scenario, { hydro: opts.hydro ?? null });
      if (!p.ok) return p;
      setup = p.value;
      setupFor = batch.context;
    }
    const su = setup;
    reply = batch.points.map((x) => evaluatePoint(su, batch.context, x));
  }
}
