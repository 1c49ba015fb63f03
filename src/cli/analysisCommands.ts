/**
 * Analysis subcommands of the CLI: `decay`, `rao` and `mooring-curve`, and the Node worker-thread
 * pool that runs independent RAO cases in parallel (also used by scripts/validate.ts).
 *
 *   npm run simulate -- decay [FILE.json | --preset NAME] [--set path=value ...] [--dof DOF] [--duration S] [--out FILE.csv]
 *   npm run simulate -- rao [FILE.json | --preset NAME] [--set ...] --heading DEG --omega LIST [--amplitude M] [--jobs N] [--out FILE.csv]
 *   npm run simulate -- mooring-curve [FILE.json | --preset NAME] [--set ...] [--dof surge|sway] [--offsets A:B:STEP] [--out FILE.csv]
 *
 * Exit codes as the main command: 0 success, 2 invalid input (the option and value named on
 * stderr), 3 integration failure, 4 output error, 130/143 interrupted (run as a process, each
 * command is a generator of steps that mainAsync drives, so signals stop it with a trailer). This module imports only types from main.ts: it is also the
 * entry of the worker threads, which must not run the CLI.
 */
import { availableParallelism } from 'node:os';
import { isMainThread, receiveMessageOnPort, MessageChannel, Worker, workerData, type MessagePort } from 'node:worker_threads';
import type { CliIo } from './io.ts';
import { openSink } from './io.ts';
import { setPhase } from './failure.ts';
import { StopControl, workBudgetRefusal, type Interrupt } from './stop.ts';
import { NumericalError } from '../physics/math/numericalError.ts';
import { COMMANDS, parseCommand, OptionError as ArgError, type ParsedCommand } from './options.ts';
import { scenarioOf } from './scenario.ts';
import { escapeControl } from '../physics/scenario/limits.ts';
import { loadHydroOption } from './hydroCommands.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';

/** --hydro FILE[,FILE...]: the database, or null; a refused file is a HydroReadError (exit 2, one line). */
function hydroOption(o: ReadonlyMap<string, unknown>): HydroDatabase | null {
  const spec = o.get('hydro') as string | undefined;
  return spec === undefined ? null : loadHydroOption(spec);
}
import { decayAnalysisSteps, type DecayAnalysisResult } from '../physics/analysis/decay.ts';
import type { DofName } from '../physics/analysis/linearModes.ts';
import { mooringCurveForScenarioSteps } from '../physics/analysis/mooringCurve.ts';
import { lineChannelStems } from '../physics/mooring/system.ts';
import {
  parseOmegaList, raoCaseSteps, raoCsvHeader, raoCsvRow, runRaoCase, type RaoCaseOutcome, type RaoOptions,
} from '../physics/analysis/rao.ts';

const EXIT_OK = 0;
const EXIT_INVALID = 2;
const EXIT_INTEGRATION = 3;

interface ParsedArgs {
  readonly scenario: Record<string, unknown>;
  readonly options: ParsedCommand['values'];
}

/** Scenario (file, stdin or preset, then --set) and the command's own options, from its table in options.ts. */
function parseArgs(name: string, args: readonly string[], io: CliIo): ParsedArgs {
  setPhase('reading the command line');
  const parsed = parseCommand(COMMANDS[name], args);
  setPhase('reading the scenario');
  return { scenario: scenarioOf(parsed, io), options: parsed.values };
}

function invalidScenario(io: CliIo, issues: readonly { path: string; message: string }[]): number {
  io.stderr(`invalid scenario:\n${issues.map((i) => `  ${i.path}: ${i.message}`).join('\n')}\n`);
  return EXIT_INVALID;
}

/** The command line as a CSV comment: control characters escaped, so a name cannot add a row. */
function commandComment(name: string, args: readonly string[]): string {
  return `# seakeep ${name}: ${escapeControl([name, ...args].join(' '))}\n`;
}

export type { Interrupt } from './stop.ts';

/** A command as steps: it yields between cases so that an async driver can give signals a turn. */
export type SteppedCommand = (args: readonly string[], io: CliIo, interrupt: Interrupt) => Generator<void, number>;

const NEVER: Interrupt = { code: null };

/** The synchronous command (tests, main()): the steps run to their end, never interrupted. */
function drained(body: SteppedCommand): (args: readonly string[], io: CliIo) => number {
  return (args, io) => {
    const steps = body(args, io, NEVER);
    for (;;) {
      const r = steps.next();
      if (r.done) return r.value;
    }
  };
}

const fmt = (v: number | null | undefined) => (v == null || !Number.isFinite(v) ? '' : String(v));

// ------------------------------------------------------------------------------------------------
// decay

function* decaySteps(args: readonly string[], io: CliIo, interrupt: Interrupt): Generator<void, number> {
  const { scenario, options } = parseArgs('decay', args, io);
  const stop = new StopControl(interrupt, io, options.get('max-wall') as number | undefined);
  const duration = ((scenario.simulation as { duration_s?: unknown } | undefined)?.duration_s as number | undefined) ?? 60;
  const budget = workBudgetRefusal(scenario, typeof duration === 'number' ? duration : 60, 'this decay run', options.get('allow-long') === true);
  if (budget) { io.stderr(`decay: ${budget}\n`); return EXIT_INVALID; }
  const dofText = options.get('dof') as DofName | undefined;
  // --duration is the scenario's simulation.duration_s (scenarioOf), which the analysis runs for.
  const sink = openSink(options.get('out') as string | undefined, io);
  setPhase('reading the hydrodynamic database');
  const hydro = hydroOption(options);
  setPhase('running the decay and its linear theory');
  const steps = decayAnalysisSteps(scenario, { dof: dofText, hydro });
  let r: DecayAnalysisResult;
  for (;;) {
    const step = steps.next();
    if (step.done) { r = step.value; break; }
    yield;
    if (stop.check()) {
      // The result needs the whole record: the file says there is none rather than ending silently.
      sink.write(`${commandComment('decay', args)}# ${stop.reason} at t = ${step.value} s of the decay run: no result; the analysis is not complete\n`);
      sink.close();
      io.stderr(`decay: ${stop.reason} at t = ${step.value} s of the run: no result written to ${sink.target}; the analysis is not complete\n`);
      return stop.code!;
    }
  }
  if (!r.ok) { sink.close(); return invalidScenario(io, r.issues); }
  const d = r.value, m = d.measured, th = d.theory;
  const header = ['dof', 'column', 'equilibrium', 'period_sim_s', 'period_theory_damped_s', 'period_theory_undamped_s', 'period_error',
    'zeta_sim', 'zeta_theory', 'zeta_decoupled', 'zeta_error', 'up_crossings', 'peaks', 'theory'];
  const row = [d.dof, d.column, fmt(d.mean), fmt(m.period), fmt(th?.dampedPeriod), fmt(th?.undampedPeriod), fmt(d.periodError),
    fmt(m.dampingRatio), fmt(th?.zeta), fmt(th?.zetaDecoupled), fmt(d.dampingError), String(m.upCrossings), String(m.peaks.length), d.theoryBasis];
  sink.write(`${commandComment('decay', args)}${header.join(',')}\n${row.join(',')}\n`);
  sink.close();
  const pct = (v: number | null) => (v == null ? 'n/a' : `${(v * 100).toFixed(2)} %`);
  io.stderr(`${d.dof}: period ${m.period?.toFixed(4) ?? 'n/a'} s simulated vs ${th?.dampedPeriod.toFixed(4) ?? 'n/a'} s linear, ${d.theoryBasis} (${pct(d.periodError)}); `
    + `damping ratio ${m.dampingRatio?.toFixed(4) ?? 'n/a'} vs ${th?.zeta.toFixed(4) ?? 'n/a'} (${pct(d.dampingError)})\n`);
  for (const w of d.warnings) io.stderr(`warning ${w}\n`);
  if (d.failure) { io.stderr(`${d.failure}\n`); return EXIT_INTEGRATION; }
  return EXIT_OK;
}

export const decayCommand = drained(decaySteps);

// ------------------------------------------------------------------------------------------------
// rao, with the worker-thread pool

interface WorkerSetup {
  readonly seakeepRaoWorker: true;
  readonly base: Record<string, unknown>;
  readonly headingDeg: number;
  readonly opts: RaoOptions;
  readonly port: MessagePort;
  readonly counter: SharedArrayBuffer;
}

/** A case's outcome, or why it has none: a NumericalError (kept as one), or anything else (an internal error). */
type WorkerReply =
  | { index: number; outcome: RaoCaseOutcome }
  | { numerical: { routine: NumericalError['routine']; subject: string; reason: string } }
  | { fatal: string; stack?: string };

/**
 * The tsx loader has to be registered inside each worker before it can import this .ts file; the
 * precompiled CLI (scripts/build-cli.mjs) is plain JavaScript and is imported as it is.
 */
function workerBoot(): string {
  const self = import.meta.url;
  if (!/\.ts$/.test(self)) {
    return `const { workerData } = require('node:worker_threads');
import(${JSON.stringify(self)}).catch((e) => { workerData.port.postMessage({ fatal: String(e && e.message || e), stack: String(e && e.stack || e) }); const c = new Int32Array(workerData.counter); Atomics.add(c, 0, 1); Atomics.notify(c, 0); });`;
  }
  const api = import.meta.resolve('tsx/esm/api');
  return `const { workerData } = require('node:worker_threads');
const fail = (e) => { workerData.port.postMessage({ fatal: String(e && e.message || e), stack: String(e && e.stack || e) }); const c = new Int32Array(workerData.counter); Atomics.add(c, 0, 1); Atomics.notify(c, 0); };
import(${JSON.stringify(api)}).then((m) => { m.register(); return import(${JSON.stringify(self)}); }).catch(fail);`;
}

if (!isMainThread && (workerData as WorkerSetup | null)?.seakeepRaoWorker) {
  const setup = workerData as WorkerSetup;
  const counter = new Int32Array(setup.counter);
  setup.port.on('message', (job: { index: number; omega: number } | null) => {
    if (job === null) { setup.port.close(); return; }
    let reply: WorkerReply;
    try {
      reply = { index: job.index, outcome: runRaoCase(setup.base, setup.headingDeg, job.omega, setup.opts) };
    } catch (e) {
      reply = e instanceof NumericalError
        ? { numerical: { routine: e.routine, subject: e.subject, reason: e.reason } }
        : { fatal: String((e as Error)?.message ?? e), stack: String((e as Error)?.stack ?? e) };
    }
    setup.port.postMessage(reply);
    Atomics.add(counter, 0, 1);
    Atomics.notify(counter, 0);
  });
}

/** Default number of worker threads: the machine's parallelism, at most one per 4 cases (a worker costs a start-up). */
export function defaultJobs(cases: number): number {
  return Math.max(1, Math.min(availableParallelism(), Math.ceil(cases / 4)));
}

/**
 * Worker threads for a request of `jobs`: at most the machine's cores (more only share them, and
 * each costs a V8 isolate: 256 of them took 6 GB), with a note when the request is cut.
 */
export function cappedJobs(jobs: number, cores = availableParallelism()): { jobs: number; note: string | null } {
  if (jobs <= cores) return { jobs, note: null };
  return { jobs: cores, note: `--jobs ${jobs} is more than this machine's ${cores} core${cores === 1 ? '' : 's'}: ${cores} worker thread${cores === 1 ? '' : 's'} used` };
}

/**
 * Runs the RAO cases of one heading, in `jobs` worker threads (jobs <= 1: in this thread), and
 * returns the outcomes in the order of omegas. Synchronous: the calling thread blocks on
 * Atomics.wait and collects the replies with receiveMessageOnPort. onCase after each case.
 */
export function runRaoCasesParallel(
  base: Record<string, unknown>, headingDeg: number, omegas: readonly number[], opts: RaoOptions, jobs: number,
  onCase?: (done: number, total: number, index: number, outcome: RaoCaseOutcome) => void,
): RaoCaseOutcome[] {
  const steps = raoCasesSteps(base, headingDeg, omegas, opts, jobs, onCase, () => false);
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
  }
}

/**
 * runRaoCasesParallel as steps: yields after each case (one thread) or each look at the workers
 * (at most 20 ms apart), and stops early, terminating the workers, once `stop()` says so (the
 * outcomes not reached are then missing).
 */
export function* raoCasesSteps(
  base: Record<string, unknown>, headingDeg: number, omegas: readonly number[], opts: RaoOptions, jobs: number,
  onCase: ((done: number, total: number, index: number, outcome: RaoCaseOutcome) => void) | undefined,
  stop: () => boolean,
): Generator<void, RaoCaseOutcome[]> {
  const n = omegas.length;
  const results: RaoCaseOutcome[] = new Array(n);
  if (jobs <= 1 || n <= 1) {
    for (let i = 0; i < n && !stop(); i++) {
      // Each case in steps: a stop (signal, --max-wall) inside a long case drops that case.
      const steps = raoCaseSteps(base, headingDeg, omegas[i], opts);
      let r = steps.next();
      while (!r.done) {
        yield;
        if (stop()) return results;
        r = steps.next();
      }
      results[i] = r.value;
      onCase?.(i + 1, n, i, results[i]);
      if (i + 1 < n) yield;
    }
    return results;
  }
  const counter = new Int32Array(new SharedArrayBuffer(4));
  const pool: { worker: Worker; port: MessagePort }[] = [];
  let next = 0, done = 0;
  const dispatch = (port: MessagePort) => {
    if (next < n) { port.postMessage({ index: next, omega: omegas[next] }); next++; } else port.postMessage(null);
  };
  // A worker that dies (out of memory, cannot start) is an error here, not an uncaught event.
  let died: Error | null = null;
  try {
    for (let j = 0; j < Math.min(jobs, n); j++) {
      const { port1, port2 } = new MessageChannel();
      const setup: WorkerSetup = { seakeepRaoWorker: true, base, headingDeg, opts, port: port2, counter: counter.buffer as SharedArrayBuffer };
      const worker = new Worker(workerBoot(), { eval: true, workerData: setup, transferList: [port2] });
      worker.on('error', (e) => { died ??= e; Atomics.add(counter, 0, 1); Atomics.notify(counter, 0); });
      pool.push({ worker, port: port1 });
      dispatch(port1);
    }
    let seen = 0;
    while (done < n && !stop()) {
      Atomics.wait(counter, 0, seen, 20);
      seen = Atomics.load(counter, 0);
      if (died) throw workerFailure((died as Error).message, (died as Error).stack);
      for (const p of pool) {
        for (let m = receiveMessageOnPort(p.port); m; m = receiveMessageOnPort(p.port)) {
          const reply = m.message as WorkerReply;
          if ('numerical' in reply) throw new NumericalError(reply.numerical.routine, reply.numerical.subject, reply.numerical.reason);
          if ('fatal' in reply) throw workerFailure(reply.fatal, reply.stack);
          results[reply.index] = reply.outcome;
          done++;
          onCase?.(done, n, reply.index, reply.outcome);
          dispatch(p.port);
        }
      }
      if (done < n) yield;
    }
  } finally {
    for (const p of pool) { p.port.close(); void p.worker.terminate(); }
  }
  return results;
}

/** A worker thread's failure, with the worker's own trace (printed with --debug). */
function workerFailure(message: string, stack: string | undefined): Error {
  const e = new Error(`an RAO worker thread failed: ${message.split('\n')[0]}`);
  if (stack) e.stack = `${e.message}\n(in the worker) ${stack}`;
  return e;
}

function* raoSteps(args: readonly string[], io: CliIo, interrupt: Interrupt): Generator<void, number> {
  const { scenario, options } = parseArgs('rao', args, io);
  const heading = options.get('heading') as number;
  const omegaText = options.get('omega') as string;
  const omegas = parseOmegaList(omegaText);
  if (!omegas || omegas.some((w) => w < 2 * Math.PI / 30 - 1e-12 || w > 4 * Math.PI + 1e-12)) {
    throw new ArgError(`--omega must be positive frequencies in [${(2 * Math.PI / 30).toFixed(4)}, ${(4 * Math.PI).toFixed(4)}] rad/s (wave periods 0.5-30 s) as A:B:STEP or a comma list, got '${escapeControl(omegaText.slice(0, 80))}'`);
  }
  const amplitude = (options.get('amplitude') as number | undefined) ?? 0.01;
  const requested = options.get('jobs') as number | undefined;
  const capped = cappedJobs(requested ?? defaultJobs(omegas.length));
  if (capped.note && requested !== undefined) io.stderr(`rao: ${capped.note}\n`);
  const jobs = capped.jobs;
  const stop = new StopControl(interrupt, io, options.get('max-wall') as number | undefined);
  // The work: each case runs its ramp, a settling wait of at most 1500 s and its window.
  const ramp = Math.max(30, 3 * 2 * Math.PI / Math.min(...omegas));
  const simulated = omegas.reduce((sum, w) => sum + ramp + 1500 + 10 * 2 * Math.PI / w, 0);
  const budget = workBudgetRefusal(scenario, simulated, `this sweep of ${omegas.length} frequencies`, options.get('allow-long') === true, jobs);
  if (budget) { io.stderr(`rao: ${budget}\n`); return EXIT_INVALID; }
  // Validate the first case before starting workers, so a bad scenario exits 2 at once.
  setPhase('reading the hydrodynamic database');
  const hydro = hydroOption(options);
  setPhase('checking the first RAO case');
  const first = runRaoCase(scenario, heading, omegas[0], { amplitude, maxSettle: 0, windowCycles: 2, hydro });
  if (!first.ok) return invalidScenario(io, first.issues);
  const sink = openSink(options.get('out') as string | undefined, io);
  setPhase('running the RAO cases');
  const progress = io.isTTY === true && options.get('quiet') !== true && omegas.length > 1;
  sink.write(`${commandComment('rao', args)}# phase: e^{+i omega t}, relative to the wave elevation at the earth origin; NED signs (heave + down, roll + starboard down, pitch + bow up); td = time domain (least-squares fit), fd = frequency domain of the same linear model\n${raoCsvHeader().join(',')}\n`);
  // Rows and progress in the order of the frequencies, each as soon as it and those before it are done.
  const ready: (RaoCaseOutcome | undefined)[] = new Array(omegas.length);
  let next = 0, failed = false, invalid: RaoCaseOutcome | null = null;
  // Every warning of every case (the database's, the model's, the sea's and rao's own), once each
  // (a heading inside a database's heading gap gives zero sway and roll: never silent).
  const printed = new Set<string>();
  const warn = (w: string) => { if (!printed.has(w)) { printed.add(w); io.stderr(`warning ${w}\n`); } };
  for (const w of first.value.warnings) if (!w.startsWith('rao.')) warn(w);
  yield* raoCasesSteps(scenario, heading, omegas, { amplitude, hydro }, jobs, (_done, total, index, outcome) => {
    ready[index] = outcome;
    for (; next < total && ready[next]; next++) {
      const o = ready[next]!;
      if (!o.ok) { invalid ??= o; continue; }
      if (o.value.failure) { failed = true; io.stderr(`omega ${o.value.omega}: ${o.value.failure}\n`); }
      for (const w of o.value.warnings) warn(w);
      sink.write(`${raoCsvRow(o.value).map(String).join(',')}\n`);
      if (progress) io.stderr(`rao: ${next + 1}/${total} (omega ${omegas[next]} rad/s)\n`);
    }
  }, () => stop.check());
  if (stop.code !== null && next < omegas.length) {
    sink.write(`# ${stop.reason} at omega = ${omegas[next]} rad/s: ${next} of ${omegas.length} frequencies written; the sweep is not complete\n`);
    sink.close();
    io.stderr(`rao: ${stop.reason} at omega = ${omegas[next]} rad/s: ${next} of ${omegas.length} frequencies written to ${sink.target}; the sweep is not complete\n`);
    return stop.code;
  }
  sink.close();
  if (invalid !== null) return invalidScenario(io, (invalid as { ok: false; issues: { path: string; message: string }[] }).issues);
  return failed ? EXIT_INTEGRATION : EXIT_OK;
}

export const raoCommand = drained(raoSteps);

// ------------------------------------------------------------------------------------------------
// mooring-curve

function parseRange(text: string): number[] | null {
  const num = (s: string) => (/^\s*[-+]?\d*\.?\d+([eE][-+]?\d+)?\s*$/.test(s) ? Number(s) : NaN);
  const parts = text.split(':').map(num);
  if (parts.length === 3) {
    const [a, b, step] = parts;
    if (!parts.every(Number.isFinite) || !(step > 0) || b < a || (b - a) / step > 10000) return null;
    const n = Math.floor((b - a) / step + 1e-9);
    return Array.from({ length: n + 1 }, (_, i) => Math.round((a + i * step) * 1e9) / 1e9);
  }
  const list = text.split(',').map(num);
  return list.every(Number.isFinite) ? list : null;
}

function* mooringCurveSteps(args: readonly string[], io: CliIo, interrupt: Interrupt): Generator<void, number> {
  const { scenario, options } = parseArgs('mooring-curve', args, io);
  const dof = (options.get('dof') as 'surge' | 'sway' | undefined) ?? 'surge';
  const offsetsText = (options.get('offsets') as string | undefined) ?? '-20:20:1';
  const offsets = parseRange(offsetsText);
  if (!offsets || offsets.some((d) => Math.abs(d) > 150)) throw new ArgError(`--offsets must be A:B:STEP or a comma list of offsets within +-150 m, got '${escapeControl(offsetsText.slice(0, 80))}'`);
  const sink = openSink(options.get('out') as string | undefined, io);
  const stop = new StopControl(interrupt, io, options.get('max-wall') as number | undefined);
  setPhase('computing the mooring curve');
  // The header needs the stiffness, taken after the curve (as ever, so the rows keep their bits):
  // the rows are written at the end, or with a trailer when a signal stops the curve early.
  const r = yield* (function* () {
    const steps = mooringCurveForScenarioSteps(scenario, dof, offsets, () => stop.check());
    for (;;) {
      const step = steps.next();
      if (step.done) return step.value;
      yield;
    }
  })();
  if (!r.ok) { sink.close(); return invalidScenario(io, r.issues); }
  const c = r.value;
  for (const w of c.warnings) io.stderr(`warning ${w.code}: ${w.message}\n`);
  const header = ['offset_m', 'restoring_force_kN', ...lineChannelStems(c.lineNames).map((stem) => `${stem}_tension_kN`)];
  const text = commandComment('mooring-curve', args)
    + `# ${dof} offset from the mean pose [${Array.from(c.meanPose).map((v) => String(v)).join(', ')}] (m, rad), other DOFs held; restoring force = -tau_${dof === 'surge' ? 'X' : 'Y'}\n`
    + `# tangent stiffness at the mean pose (restoringStiffness): ${c.stiffnessAtMean} N/m\n`
    + `# lines: ${c.lineNames.map((n, k) => `${k + 1} ${escapeControl(n)}`).join('; ')}\n${header.join(',')}\n`;
  sink.write(text);
  c.offsets.forEach((d, i) => {
    sink.write(`${[d, c.force[i] / 1000, ...c.tensions.map((t) => t[i] / 1000)].map(String).join(',')}\n`);
  });
  if (stop.code !== null && c.offsets.length < offsets.length) {
    const at = offsets[c.offsets.length];
    sink.write(`# ${stop.reason} at offset ${at} m: ${c.offsets.length} of ${offsets.length} offsets written; the curve is not complete\n`);
    sink.close();
    io.stderr(`mooring-curve: ${stop.reason} at offset ${at} m: ${c.offsets.length} of ${offsets.length} offsets written to ${sink.target}; the curve is not complete\n`);
    return stop.code;
  }
  sink.close();
  return EXIT_OK;
}

export const mooringCurveCommand = drained(mooringCurveSteps);

/** The entries to add to SUBCOMMANDS (src/cli/subcommands.ts). */
export const ANALYSIS_SUBCOMMANDS = {
  decay: decayCommand,
  rao: raoCommand,
  'mooring-curve': mooringCurveCommand,
} as const;

/** The same commands as steps, for the async driver that lets SIGINT/SIGTERM stop them with a trailer. */
export const STEPPED_SUBCOMMANDS: Readonly<Record<string, SteppedCommand>> = {
  decay: decaySteps,
  rao: raoSteps,
  'mooring-curve': mooringCurveSteps,
};
