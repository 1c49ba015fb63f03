/**
 * The headless twin: the same physics core as the browser, from the command line.
 *   npm run simulate -- [SUBCOMMAND] [FILE.json | - | --preset NAME] [--set path=value ...] [options]
 * Every option, its unit, default and example: src/cli/options.ts (`npm run simulate -- help CMD`).
 * Exit codes (EXIT_CODES there): 0 success, 2 invalid input, 3 integration failure, 4 output
 * error, 5 stopped by a limit, 130/143 interrupted; rows computed before any of these are kept.
 */
import { isatty } from 'node:tty';
import { csvPreamble, SEAKEEP_VERSION } from '../physics/output/csv.ts';
import { escapeControl } from '../physics/output/text.ts';
import type { Interrupt } from './stop.ts';
import { CLI_LOOKS_PER_YIELD, csvRunSteps, prepareScenarioSteps, type CsvRunOptions, type CsvRunResult } from '../physics/system/run.ts';
import {
  CLI_MAX_BYTES, CLI_MAX_ROWS, CLI_WORK_BUDGET_S, estimateOutput, estimateWork, safeText, sizeText,
} from '../physics/scenario/limits.ts';
import { validate, workShapeOf } from '../physics/scenario/sections.ts';
import { openSink, runWithTurns, type CliIo } from './io.ts';
import { outputIo, rawStderr, writeAll, writeAllBytes } from './output.ts';
import { COMMANDS, OptionError, commandHelp, generalHelp, parseCommand, wantsHelp } from './options.ts';
import { beginCommand, commandOf, exitForError, invalidText, setPhase, takeDebugFlag, type FailureContext } from './failure.ts';
import { scenarioOf } from './scenario.ts';
import { addAtEvents, parseAt } from './at.ts';
import { isSteppedSubcommand, runSubcommand, runSubcommandAsync, SUBCOMMANDS } from './subcommands.ts';
import { loadHydroSetOption } from './hydroCommands.ts';
import { isMultiBody, type MultiBodyDatabase } from '../physics/hydro/multiBody.ts';
import { HydroReadError } from '../physics/hydro/readers/errors.ts';
import { sweepMain } from './sweep/command.ts';
import { parquetRunSteps } from './parquetRun.ts';
import { CsvThread, csvThreadFits } from './csvThread.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';

export type { CliIo } from './io.ts';

export const EXIT_OK = 0;
export const EXIT_INVALID = 2;
export const EXIT_INTEGRATION = 3;
export const EXIT_OUTPUT = 4;
export const EXIT_LIMIT = 5;
export const EXIT_SIGINT = 130;
export const EXIT_SIGTERM = 143;

export { UsageError } from './failure.ts';
export { EXIT_INTERNAL } from './failure.ts';

/** A run under way: its steps (a generator) and what to do at its end. */
interface Job {
  readonly steps: Generator<number, CsvRunResult>;
  /** Ask the run to stop at its next look at the clock ('interrupted'). */
  stop(reason: string, exitCode: number): void;
  finish(result: CsvRunResult): number;
  abort(): void;
}

/**
 * Parses argv and either finishes (an exit code) or returns the run to drive. `io` is the guarded
 * io of output.ts: every write, help texts included, goes through it. Throws; the caller's
 * handler (failure.ts) turns every error into its line and exit code.
 */
function* start(argv: readonly string[], io: CliIo, preparing: Interrupt): Generator<void, number | Job> {
  if (argv[0] === 'help') return help(argv[1], io);
  if (argv[0] === 'sweep') {
    if (wantsHelp(argv.slice(1))) { io.stdout(commandHelp('sweep')); return EXIT_OK; }
    io.stderr('sweep runs asynchronously: through the process (npm run simulate -- sweep ...) or mainAsync\n');
    return EXIT_INVALID;
  }
  if (argv.length > 0 && Object.hasOwn(SUBCOMMANDS, argv[0])) {
    if (wantsHelp(argv.slice(1))) { io.stdout(commandHelp(argv[0])); return EXIT_OK; }
    return runSubcommand(argv[0], argv.slice(1), io);
  }
  if (wantsHelp(argv)) { io.stdout(generalHelp() + '\n' + commandHelp('simulate')); return EXIT_OK; }
  return yield* startRun(argv, io, preparing);
}

/** A signal or --max-wall while the scenario was prepared: nothing ran; the output file (if any) says so, stderr too. */
function interruptedWhilePreparing(argv: readonly string[], out: string | undefined, io: CliIo, reason: string, where: string, code: number): number {
  const sink = openSink(out, io);
  sink.write(`# seakeep ${SEAKEEP_VERSION}\n# command: ${escapeControl(['simulate', ...argv].join(' '))}\n# ${reason} while preparing the scenario (${where}): nothing was run; no rows\n`);
  sink.close();
  io.stderr(`${reason} while preparing the scenario (${where}): nothing was run; no rows written to ${sink.target}\n`);
  return code;
}

/** `help` (the general help), `help SUBCOMMAND`; an unknown name is an error naming the subcommands. */
function help(name: string | undefined, io: CliIo): number {
  if (name === undefined) { io.stdout(generalHelp()); return EXIT_OK; }
  if (Object.hasOwn(COMMANDS, name)) { io.stdout(commandHelp(name)); return EXIT_OK; }
  io.stderr(`help: unknown subcommand '${safeText(name)}'; subcommands: ${Object.keys(COMMANDS).join(', ')} (npm run simulate -- help lists them with what each does)\n`);
  return EXIT_INVALID;
}

function* startRun(argv: readonly string[], io: CliIo, preparing: Interrupt): Generator<void, number | Job> {
  // --max-wall counts from here: the preparation (events checked one by one) is part of the wall time.
  const now = io.now ?? (() => performance.now());
  const began = now();
  setPhase('reading the command line');
  const parsed = parseCommand(COMMANDS.simulate, argv);
  const opt = (name: string) => parsed.values.get(name);
  const maxWall = opt('max-wall') as number | undefined;
  setPhase('reading the scenario');
  const scenario = scenarioOf(parsed, io);
  addAtEvents(scenario, ((parsed.values.get('at') as string[] | undefined) ?? []).map((text) => {
    const r = parseAt(text);
    if (!r.ok) throw new OptionError(r.message);
    return r.event;
  }));
  const hydroSpec = parsed.values.get('hydro') as string | undefined;
  let hydro: HydroDatabase | null = null, hydroSet: MultiBodyDatabase | null = null;
  if (hydroSpec !== undefined) {
    setPhase(`reading the hydrodynamic database ${hydroSpec}`);
    try {
      const read = loadHydroSetOption(hydroSpec);
      if (isMultiBody(read)) hydroSet = read; else hydro = read;
    } catch (e) {
      if (e instanceof HydroReadError) { io.stderr(`--hydro: ${e.message}\n`); return EXIT_INVALID; }
      throw e;
    }
    // A multi-body database's warnings come with the run's, each naming its body.
    if (hydro) for (const w of hydro.warnings) io.stderr(`warning ${w.code}: ${w.message}\n`);
  }
  setPhase('preparing the scenario');
  // In steps (each event's changed state is built to check it: 1,000 events took 19 s), so that
  // a signal meanwhile ends the command with its line and its output file saying so.
  const preparation = prepareScenarioSteps(scenario, { hydro, hydroSet });
  let step = preparation.next();
  const events = Array.isArray(scenario.events) ? scenario.events.length : 0;
  while (!step.done) {
    yield;
    const where = `checking event ${step.value + 1} of ${events}`;
    if (preparing.code !== null) return interruptedWhilePreparing(argv, opt('out') as string | undefined, io, 'interrupted', where, preparing.code);
    if (maxWall !== undefined && now() - began >= maxWall * 1000) return interruptedWhilePreparing(argv, opt('out') as string | undefined, io, `stopped: wall-clock limit --max-wall ${maxWall} s reached`, where, EXIT_LIMIT);
    step = preparation.next();
  }
  const prepared = step.value;
  if (!prepared.ok) { io.stderr(invalidText(prepared.issues)); return EXIT_INVALID; }
  if (maxWall !== undefined && now() - began >= maxWall * 1000) return interruptedWhilePreparing(argv, opt('out') as string | undefined, io, `stopped: wall-clock limit --max-wall ${maxWall} s reached`, 'building the model', EXIT_LIMIT);
  const built = prepared.value.built;
  const sim = built.simulation;
  const duration = built.duration; // --duration sets simulation.duration_s (scenarioOf)

  // Output and work, before anything runs or any file is opened.
  const preamble = csvPreamble({ command: ['simulate', ...argv].join(' '), scenario: prepared.value.scenarioJson, derived: built.derived }, sim.channels);
  const size = estimateOutput(duration, sim.outputInterval, sim.channels.length, preamble.length);
  const maxRows = (opt('max-rows') as number | undefined) ?? CLI_MAX_ROWS;
  const maxBytes = (opt('max-bytes') as number | undefined) ?? CLI_MAX_BYTES;
  if (size.rows > maxRows) {
    io.stderr(`this run would write ${size.rows} rows (duration ${duration} s / simulation.output_interval_s ${sim.outputInterval} s), beyond the limit of ${maxRows}: raise simulation.output_interval_s, shorten --duration, or raise --max-rows\n`);
    return EXIT_INVALID;
  }
  if (size.bytes > maxBytes) {
    io.stderr(`this run would write about ${sizeText(size.bytes)} (${size.rows} rows of ${sim.channels.length} columns), beyond the limit of ${sizeText(maxBytes)}: raise simulation.output_interval_s, shorten --duration, or raise --max-bytes\n`);
    return EXIT_INVALID;
  }

  const valid = validate(scenario);
  if (valid.ok) {
    const work = estimateWork(workShapeOf(valid.scenario.values, valid.scenario.freeform));
    const wall = work.wallPerSimSecond * duration + work.eventsWall_s;
    if (wall > CLI_WORK_BUDGET_S && !opt('allow-long')) {
      io.stderr(`this run is estimated to take about ${wall.toFixed(0)} s of wall time (${work.wallPerSimSecond.toPrecision(2)} s per simulated second for ${duration} s), beyond the ${CLI_WORK_BUDGET_S} s budget: add --allow-long to run it anyway, or shorten --duration\n`);
      return EXIT_INVALID;
    }
  }
  setPhase('opening the output');
  const sink = openSink(opt('out') as string | undefined, io);
  setPhase('running the simulation');
  // The database's own warnings were printed when it was read; the run repeats them in its list.
  const printed = new Set((hydro?.warnings ?? []).map((w) => `${w.code}\n${w.message}`));
  for (const w of sim.warnings) if (!printed.has(`${w.code}\n${w.message}`)) io.stderr(`warning ${w.code}: ${w.message}\n`);
  let stopReason: string | null = null, stopCode = EXIT_LIMIT;
  const progress = io.isTTY === true && opt('quiet') !== true;
  let lastProgress = began, shown = false, lastText = '';
  const runOptions: CsvRunOptions = {
    duration,
    writeRows: (bytes) => sink.writeBytes(bytes),
    looksPerYield: CLI_LOOKS_PER_YIELD,
    maxBytes,
    shouldStop: () => {
      if (stopReason === null && maxWall !== undefined && now() - began >= maxWall * 1000) stopReason = `stopped: wall-clock limit --max-wall ${maxWall} s reached`;
      return stopReason;
    },
    onProgress: progress ? (t, end) => {
      const at = now();
      if (at - lastProgress < 500) return;
      // A line only when the shown time moves (the run returns after bounded work, often within a row).
      const shownT = t.toFixed(1);
      if (shownT === lastText) return;
      lastProgress = at; lastText = shownT;
      shown = true;
      rawStderr(io)(`\rsimulate: t = ${shownT} of ${end} s (${((100 * t) / end).toFixed(0)} %), ${((at - began) / 1000).toFixed(0)} s`);
    } : undefined,
  };
  const command = ['simulate', ...argv].join(' ');
  // A long run to a file: the rows' text on a thread of its own (cli/csvThread.ts).
  const csvThread = opt('format') !== 'parquet' && csvThreadFits(size.rows, sim.channels.length, preamble.length, maxBytes, sink.fd)
    ? new CsvThread(sink.fd!, sink.target, sim.channels.length) : null;
  const steps = opt('format') === 'parquet'
    ? parquetRunSteps(prepared.value, command, sink, runOptions)
    : csvRunSteps(prepared.value, command, (c) => sink.write(c), csvThread ? { ...runOptions, rowSink: csvThread } : runOptions);
  return {
    steps,
    stop(reason, code) { stopReason ??= reason; stopCode = code; },
    abort() { csvThread?.close(); try { sink.close(); } catch { /* already failing */ } },
    finish(result) {
      if (shown) rawStderr(io)('\r\x1b[K'); // the progress line is ours: raw control characters
      sink.close();
      for (const e of sim.events) io.stderr(`event t=${e.t.toFixed(3)} s ${e.code}: ${e.message}\n`);
      if (result.failure) { io.stderr(`${result.failure}\n`); return EXIT_INTEGRATION; }
      if (result.stopped) {
        io.stderr(`${result.stopped} at t = ${Number.isFinite(result.lastRowTime) ? result.lastRowTime : 0} s: ${result.rows} rows written to ${sink.target}; the run is not complete\n`);
        if (result.stopped.startsWith('output cap')) return EXIT_LIMIT;
        return stopReason === null ? EXIT_LIMIT : stopCode;
      }
      return EXIT_OK;
    },
  };
}

/** The command line's context for the top-level handler, and the guarded io. */
function begin(argv: readonly string[], rawIo: CliIo): { args: string[]; io: CliIo; ctx: FailureContext } {
  beginCommand();
  const { args, debug } = takeDebugFlag(argv);
  return { args, io: outputIo(rawIo), ctx: { command: commandOf(args, SUBCOMMANDS), argv: args, debug } };
}

/**
 * Runs a command to its end, synchronously (tests call this in-process with injected streams).
 * Never throws: every error is one line and an exit code (failure.ts).
 */
export function main(argv: readonly string[], rawIo: CliIo): number {
  const { args, io, ctx } = begin(argv, rawIo);
  let job: number | Job | null = null;
  try {
    const starting = start(args, io, { code: null });
    let s = starting.next();
    while (!s.done) s = starting.next();
    job = s.value;
    if (typeof job === 'number') return job;
    for (;;) {
      const r = job.steps.next();
      if (r.done) return job.finish(r.value);
    }
  } catch (e) {
    if (job !== null && typeof job !== 'number') job.abort();
    return exitForError(e, ctx, io);
  }
}

/**
 * The same, giving the event loop a turn every 20 ms so that SIGINT and SIGTERM stop the run at
 * its next look at the clock, with a `# interrupted at t = ...` trailer; `decay`, `rao` and
 * `mooring-curve` are driven the same way (runSubcommandAsync) and stop at their next step.
 */
export async function mainAsync(argv: readonly string[], rawIo: CliIo, signals: NodeJS.EventEmitter): Promise<number> {
  const { args, io, ctx } = begin(argv, rawIo);
  if (args[0] === 'sweep' && !wantsHelp(args.slice(1))) return sweepMain(args.slice(1), io, signals, EXIT_SIGINT, EXIT_SIGTERM, { ...ctx, command: 'sweep' });
  if (isSteppedSubcommand(args[0]) && !wantsHelp(args.slice(1))) return runSubcommandAsync(args[0], args.slice(1), io, signals, EXIT_SIGINT, EXIT_SIGTERM, ctx);
  let job: number | Job;
  // Signals are ours from the start: during the preparation they end it (with its line and file).
  const preparing: Interrupt = { code: null };
  const onIntPrep = () => { preparing.code ??= EXIT_SIGINT; };
  const onTermPrep = () => { preparing.code ??= EXIT_SIGTERM; };
  signals.on('SIGINT', onIntPrep);
  signals.on('SIGTERM', onTermPrep);
  try {
    job = await runWithTurns(start(args, io, preparing));
  } catch (e) {
    return exitForError(e, ctx, io);
  } finally {
    signals.off('SIGINT', onIntPrep);
    signals.off('SIGTERM', onTermPrep);
  }
  if (typeof job === 'number') return job;
  const running = job;
  const onInt = () => running.stop('interrupted', EXIT_SIGINT);
  const onTerm = () => running.stop('interrupted', EXIT_SIGTERM);
  signals.on('SIGINT', onInt);
  signals.on('SIGTERM', onTerm);
  try {
    return running.finish(await runWithTurns(running.steps));
  } catch (e) {
    running.abort();
    return exitForError(e, ctx, io);
  } finally {
    signals.off('SIGINT', onInt);
    signals.off('SIGTERM', onTerm);
  }
}

/**
 * Runs the CLI on this process: synchronous writes to the descriptors (an error such as EPIPE or
 * ENOSPC is thrown where it happens and becomes exit code 4), SIGINT/SIGTERM end the run with a
 * trailer. Used by the bundle's entry (bin.ts) and by `node --import tsx src/cli/main.ts`.
 */
export function runAsProcess(): void {
  const argv = process.argv.slice(2);
  const io: CliIo = {
    stdout: (s) => writeAll(1, s),
    stdoutBytes: (bytes) => writeAllBytes(1, bytes),
    stderr: (s) => { try { writeAll(2, s); } catch { /* stderr gone: nothing to tell */ } },
    isTTY: isatty(2),
  };
  // The last net: an error outside the commands' own handler (a callback, a worker event) is one
  // line and exit 1 too, never Node's trace.
  const last = (e: unknown) => {
    const { args, debug } = takeDebugFlag(argv);
    process.exitCode = exitForError(e, { command: commandOf(args, SUBCOMMANDS), argv: args, debug }, outputIo(io));
    process.exit();
  };
  process.on('uncaughtException', last);
  process.on('unhandledRejection', last);
  void mainAsync(argv, io, process).then((code) => { process.exitCode = code; }, last);
}

// Run when executed directly (not when imported by tests or by the bundle's entry).
const invokedDirectly = typeof process !== 'undefined' && process.argv[1] && /cli[\\/]main\.ts$/.test(process.argv[1]);
if (invokedDirectly) runAsProcess();
