/**
 * The twin on the command line (docs/twin.md):
 *
 *   npm run simulate -- compare [SCENARIO.json | --preset P] [--set ...] --measured FILE --map ... \
 *       [--window T0:T1] [--out CMP.json]
 *   npm run simulate -- calibrate [SCENARIO.json | --preset P] [--set ...] --measured FILE \
 *       --map CHANNEL=COLUMN[:UNIT][:flip] ... --fit PATH[=LO:HI] ... [--window T0:T1] [--out FIT.json]
 *
 * The record (a delimited table or an OpenFAST .out, at most MAX_RECORD_FILE_BYTES) and its map
 * become the scenario's `measured` section; a scenario that already holds one (downloaded from the
 * page, or a FIT.json's scenario) needs neither --measured nor --map. Without --map the map is
 * guessed from the header (printed on stderr). JSON on stdout or --out. Exit codes as every
 * subcommand: 0, 2 invalid input (the file, row or column named), 3 the run failed, 4 output
 * error, 130/143 interrupted (nothing written, said so).
 */
import { availableParallelism } from 'node:os';
import { readFileSync, statSync } from 'node:fs';
import { basename } from 'node:path';
import type { CliIo } from './io.ts';
import { openSink } from './io.ts';
import { COMMANDS, OptionError, parseCommand } from './options.ts';
import { scenarioOf } from './scenario.ts';
import type { Interrupt, SteppedCommand } from './analysisCommands.ts';
import { loadHydroOption } from './hydroCommands.ts';
import { HydroReadError } from '../physics/hydro/readers/errors.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';
import { MAX_RECORD_FILE_BYTES, safeText } from '../physics/scenario/limits.ts';
import { parseRecordText } from '../physics/twin/record.ts';
import { applyMap, guessMap, parseMapArgument, type MapEntry } from '../physics/twin/channels.ts';
import { measuredSectionFrom } from '../physics/twin/scenario.ts';
import { compareScenario, type Comparison, type TwinResult, type TwinSetup } from '../physics/twin/twin.ts';
import { calibrationSteps, evaluatePoint, evaluationWorkers, metricsTable, parseFitSpec, POOL_MIN_RUN_MS, type CalibrationResult, type EvaluationContext, type FitSpec } from '../physics/twin/calibrate.ts';
import { prepareTwin } from '../physics/twin/twin.ts';
import { TwinPool } from './twinPool.ts';

const EXIT_OK = 0;
const EXIT_INVALID = 2;
const EXIT_INTEGRATION = 3;

function invalid(io: CliIo, name: string, issues: readonly { path: string; message: string }[]): number {
  io.stderr(`${name}: invalid input:\n${issues.map((i) => `  ${i.path}: ${i.message}`).join('\n')}\n`);
  return EXIT_INVALID;
}

/** JSON with NaN and Infinity as null and typed arrays as lists. */
export function twinJson(value: unknown): string {
  return JSON.stringify(value, (_k, v: unknown) => {
    if (typeof v === 'number' && !Number.isFinite(v)) return null;
    if (v instanceof Float64Array) return Array.from(v);
    return v;
  }, 2) + '\n';
}

/** A record file's text: its size checked before reading, UTF-8 (or Latin-1 when it is not). */
export function readRecordFile(path: string): string {
  let size: number;
  try { size = statSync(path).size; } catch (e) { throw new OptionError(`--measured ${safeText(path)}: cannot be read (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`); }
  if (statSync(path).isDirectory()) throw new OptionError(`--measured ${safeText(path)}: it is a folder`);
  if (size > MAX_RECORD_FILE_BYTES) throw new OptionError(`--measured ${safeText(path)}: ${size} bytes, beyond the limit of a record file, ${MAX_RECORD_FILE_BYTES} bytes (${MAX_RECORD_FILE_BYTES / 1048576} MiB): shorten or decimate it`);
  const bytes = readFileSync(path);
  try { return new TextDecoder('utf-8', { fatal: true }).decode(bytes); } catch { return new TextDecoder('latin1').decode(bytes); }
}

function parseWindow(text: string): [number, number] {
  const m = /^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*:\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*$/.exec(text);
  if (!m || !(Number(m[2]) > Number(m[1]))) throw new OptionError(`--window must be T0:T1 in seconds of record time with T1 > T0 (e.g. --window 5:120), got '${safeText(text)}'`);
  return [Number(m[1]), Number(m[2])];
}

/** The scenario with the record of --measured and --map (or the scenario's own), --window, --time-offset and --align applied. */
function twinScenario(name: string, args: readonly string[], io: CliIo): { scenario: Record<string, unknown>; options: ReadonlyMap<string, unknown>; hydro: HydroDatabase | null } {
  const parsed = parseCommand(COMMANDS[name], args);
  const options = parsed.values;
  const scenario = scenarioOf(parsed, io);
  const file = options.get('measured') as string | undefined;
  const maps = (options.get('map') as string[] | undefined) ?? [];
  const windowText = options.get('window') as string | undefined;
  const offset = options.get('time-offset') as number | undefined;
  const align = options.get('align') as string | undefined;
  if (file !== undefined) {
    const text = readRecordFile(file);
    const rec = parseRecordText(text, basename(file));
    if (!rec.ok) throw new OptionError(`--measured: ${rec.message}`);
    const r = rec.value;
    let map: MapEntry[];
    if (maps.length > 0) {
      map = maps.map((m) => {
        const e = parseMapArgument(m, r.columns);
        if (!e.ok) throw new OptionError(e.message);
        return e.value;
      });
    } else {
      const g = guessMap(r.columns, r.format);
      map = g.map;
      io.stderr(`${name}: no --map given; guessed from the header: ${map.map((e) => `--map ${e.channel}=${e.column}:${e.unit}${e.flip ? ':flip' : ''}`).join(' ') || '(nothing recognised)'}\n`);
      for (const n of g.notes) io.stderr(`  ${n}\n`);
    }
    // The map applied to the file itself first, so that a refusal names the file's line.
    const applied = applyMap(r.file, r.columns.map((c) => c.name), r.data, map, r.lines);
    if (!applied.ok) throw new OptionError(`--measured: ${applied.message}`);
    if (r.badCells > 0) io.stderr(`${name}: ${safeText(r.file)}: ${r.badCells} cell${r.badCells === 1 ? '' : 's'} not a number (left out where compared)\n`);
    scenario.measured = measuredSectionFrom(r.file, r.format, r.columns.map((c) => c.name), r.data, map);
  } else if (maps.length > 0) {
    throw new OptionError('--map needs --measured FILE (the columns it names are that file\'s)');
  } else if (scenario.measured === undefined) {
    throw new OptionError(`${name} needs a measured record: --measured FILE (with --map CHANNEL=COLUMN[:UNIT][:flip] ...), or a scenario that holds one`);
  }
  const m = scenario.measured as Record<string, unknown>;
  if (m && typeof m === 'object') {
    const next = { ...m };
    if (windowText !== undefined) next.window_s = parseWindow(windowText);
    if (offset !== undefined) next.time_offset_s = offset;
    if (align !== undefined) next.align_channel = align;
    scenario.measured = next;
  }
  let hydro: HydroDatabase | null = null;
  const spec = options.get('hydro') as string | undefined;
  if (spec !== undefined) {
    try { hydro = loadHydroOption(spec); } catch (e) {
      if (e instanceof HydroReadError) throw new OptionError(`--hydro: ${e.message}`);
      throw e;
    }
  }
  return { scenario, options, hydro };
}

/** What both outputs say about the record and the alignment. */
function recordJson(setup: TwinSetup, c: Comparison) {
  const r = setup.record;
  return {
    file: setup.section.file, rows: r.t.length, start_s: r.t[0], end_s: r.t[r.t.length - 1], dt_median_s: r.dtMedian, evenly_spaced: r.evenlySpaced,
    gaps: r.gaps, bad_cells: r.badCells, kind: setup.kind, run_start_s: setup.runStart, decay_channel: setup.decayChannel,
    map: r.map, offset_source: c.offset_source, align_channel: c.align_channel, correlation: c.correlation,
  };
}

function decayJson(c: Comparison) {
  const d = c.decay;
  if (!d) return null;
  const side = (x: typeof d.measured) => ({
    period_s: x.period_s, a: x.a, b_per_unit: x.b, alpha_per_s: x.alpha_per_s, beta_per_unit: x.beta_per_unit, zeta_linear: x.zeta_linear,
    extremes: x.extremes, extinction: x.points,
  });
  return { channel: d.channel, unit: d.unit, inertia: d.inertia, b_linear_measured: d.b_linear_measured, b_quadratic_measured: d.b_quadratic_measured, measured: side(d.measured), simulated: side(d.simulated) };
}

function warn(io: CliIo, name: string, warnings: readonly string[]): void {
  for (const w of warnings) io.stderr(`${name}: warning ${w}\n`);
}

// ------------------------------------------------------------------------------------------------
// compare

function* compareSteps(args: readonly string[], io: CliIo): Generator<void, number> {
  const { scenario, options, hydro } = twinScenario('compare', args, io);
  // Opened before the work, so that an output that cannot be written costs nothing.
  const sink = openSink(options.get('out') as string | undefined, io);
  const r = compareScenario(scenario, { hydro });
  if (!r.ok) { sink.close(); return invalid(io, 'compare', r.issues); }
  const { setup, comparison: c } = r.value;
  sink.write(twinJson({
    metrics: { before: metricsTable(c) }, time_offset_s: c.time_offset_s, window_s: c.window_s, record: recordJson(setup, c),
    initial_from_record: c.initial_from_record, decay: decayJson(c), cost: c.cost, failure: c.failure, warnings: c.warnings,
  }));
  sink.close();
  warn(io, 'compare', c.warnings);
  const rows = Object.entries(c.metrics).map(([ch, m]) => `${ch} rel_l2 ${m.rel_l2.toPrecision(3)}`).join(', ');
  io.stderr(`compare: ${setup.kind} record, window ${c.window_s[0]}-${c.window_s[1]} s, time offset ${c.time_offset_s.toPrecision(4)} s (${c.offset_source}): ${rows}\n`);
  if (c.failure) { io.stderr(`compare: the run failed: ${c.failure}\n`); return EXIT_INTEGRATION; }
  yield;
  return EXIT_OK;
}

// ------------------------------------------------------------------------------------------------
// calibrate


function* calibrateSteps(args: readonly string[], io: CliIo, interrupt: Interrupt): Generator<void, number> {
  const { scenario, options, hydro } = twinScenario('calibrate', args, io);
  const fits: FitSpec[] = ((options.get('fit') as string[] | undefined) ?? []).map((t) => {
    const f = parseFitSpec(t);
    if (!f.ok) throw new OptionError(f.message);
    return f.value;
  });
  const jobsOpt = options.get('jobs') as number | undefined;
  const maxIterations = options.get('max-iterations') as number | undefined;
  const progress = io.isTTY === true && options.get('quiet') !== true;
  const sink = openSink(options.get('out') as string | undefined, io);
  const steps = calibrationSteps(scenario, fits, { hydro, maxIterations });
  let setup: TwinSetup | null = null, setupFor: EvaluationContext | null = null;
  let pool: TwinPool | null = null;
  let final: TwinResult<CalibrationResult> | null = null;
  let reply: readonly (Float64Array | null)[] = [];
  let runs = 0;
  let threads = 0, decided = false;
  const began = performance.now();
  try {
    for (;;) {
      const step = steps.next(reply);
      if (step.done) { final = step.value; break; }
      const batch = step.value;
      if (!setup || setupFor !== batch.context) {
        // A twin per context (a wave record's slow-state runs have theirs, the fit's points theirs).
        const p = prepareTwin(batch.context.scenario, { hydro });
        if (!p.ok) { sink.close(); return invalid(io, 'calibrate', p.issues); }
        setup = p.value;
        setupFor = batch.context;
      }
      const su = setup;
      const here = (x: Float64Array) => evaluatePoint(su, batch.context, x);
      const stop = () => interrupt.code !== null;
      const wanted = jobsOpt ?? evaluationWorkers(batch.context, availableParallelism());
      if (!decided && batch.purpose === 'slow-state' && wanted > 1 && batch.points.length > 1) {
        // A wave record's slow-state runs (each the record's length in its sea): the workers start
        // at once and run the batch beside this thread, which times its own share in wall time (its
        // CPU time would count the workers starting beside it); they stay for the fit when that run
        // pays for them (or as --jobs says). The same bits whoever runs what.
        decided = true;
        pool = new TwinPool(batch.context, wanted, (options.get('hydro') as string | undefined) ?? null);
        let ms = Infinity;
        const timed = (x: Float64Array) => { const t0 = performance.now(); const r = here(x); ms = Math.min(ms, performance.now() - t0); return r; };
        reply = pool.evaluate(batch.points, stop, timed, batch.context);
        if (jobsOpt === undefined && !(ms >= POOL_MIN_RUN_MS)) { pool.close(); pool = null; } else threads = wanted;
      } else if (!decided) {
        // The first point here, timed in CPU (a loaded machine stretches the wall, the first call
        // compiles the code): worker threads for the rest when a run pays for their start-up (or as --jobs says).
        decided = true;
        const c0 = process.cpuUsage();
        const first = here(batch.points[0]);
        const c1 = process.cpuUsage(c0), ms = (c1.user + c1.system) / 1000;
        const jobs = ms >= POOL_MIN_RUN_MS || jobsOpt !== undefined ? wanted : 1;
        if (jobs > 1) { pool = new TwinPool(batch.context, jobs, (options.get('hydro') as string | undefined) ?? null); threads = jobs; }
        const rest = batch.points.slice(1);
        reply = [first, ...(pool && rest.length > 1 ? pool.evaluate(rest, stop, here, batch.context) : rest.map(here))];
      } else {
        reply = pool && batch.points.length > 1 ? pool.evaluate(batch.points, stop, here, batch.context) : batch.points.map(here);
      }
      runs += batch.points.length;
      if (progress) io.stderr(`\rcalibrate: iteration ${batch.iteration}, cost ${Number.isFinite(batch.cost) ? batch.cost.toExponential(3) : '-'}, ${runs} runs, ${((performance.now() - began) / 1000).toFixed(1)} s`);
      yield;
      if (interrupt.code !== null) {
        if (progress) io.stderr('\r\x1b[K');
        sink.close();
        io.stderr(`calibrate: interrupted at iteration ${batch.iteration} after ${runs} runs: no result written; the fit is not complete\n`);
        return interrupt.code;
      }
    }
  } finally {
    pool?.close();
  }
  if (progress) io.stderr('\r\x1b[K');
  const r = final!;
  if (!r.ok) { sink.close(); return invalid(io, 'calibrate', r.issues); }
  const v: CalibrationResult = r.value;
  if (!setup) {
    // No batch was asked for (the start could not be evaluated): the record's summary still needs the setup.
    const p = prepareTwin(scenario, { hydro });
    if (!p.ok) { sink.close(); return invalid(io, 'calibrate', p.issues); }
    setup = p.value;
  }
  const wall = (performance.now() - began) / 1000;
  sink.write(twinJson({
    parameters: v.parameters, metrics: v.metrics, time_offset_s: v.time_offset_s,
    converged: v.converged, message: v.message, iterations: v.iterations, runs: v.runs, cost_before: v.cost_before, cost_after: v.cost_after,
    window_s: v.window_s, kind: v.kind, offset_source: v.offset_source, correlation: v.correlation,
    record: recordJson(setup!, v.before), decay: decayJson(v.after), warnings: v.warnings, scenario: v.scenario,
  }));
  sink.close();
  warn(io, 'calibrate', v.warnings);
  const list = Object.entries(v.parameters).map(([p, f]) => `${p} ${f.initial.toPrecision(6)} -> ${f.value.toPrecision(6)} (std ${f.std === null ? 'n/a' : f.std.toPrecision(2)})`).join('; ');
  io.stderr(`calibrate: ${v.converged ? 'converged' : 'did NOT converge'} (${v.message}) in ${v.iterations} iterations, ${v.runs} runs${threads > 1 ? ` (on ${threads} worker threads and this one)` : ''}, ${wall.toFixed(2)} s: ${list}; cost ${v.cost_before.toPrecision(3)} -> ${v.cost_after.toPrecision(3)}\n`);
  if (v.after.failure) { io.stderr(`calibrate: the run at the fitted values failed: ${v.after.failure}\n`); return EXIT_INTEGRATION; }
  return EXIT_OK;
}

function drained(body: SteppedCommand): (args: readonly string[], io: CliIo) => number {
  return (args, io) => {
    const steps = body(args, io, { code: null });
    for (;;) {
      const r = steps.next();
      if (r.done) return r.value;
    }
  };
}

export const TWIN_STEPPED: Readonly<Record<string, SteppedCommand>> = {
  compare: (args, io) => compareSteps(args, io),
  calibrate: calibrateSteps,
};

export const TWIN_SUBCOMMANDS = {
  compare: drained(TWIN_STEPPED.compare),
  calibrate: drained(TWIN_STEPPED.calibrate),
} as const;
