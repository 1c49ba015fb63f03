/**
 * Analysis subcommands of the CLI: `decay`, `rao` and `mooring-curve`, and the Node worker-thread
 * pool that runs independent RAO cases in parallel (also used by scripts/validate.ts).
 *
 *   npm run simulate -- decay [FILE.json | --preset NAME] [--set path=value ...] [--dof DOF] [--duration S] [--out FILE.csv]
 *   npm run simulate -- rao [FILE.json | --preset NAME] [--set ...] --heading DEG --omega LIST [--amplitude M] [--jobs N] [--out FILE.csv]
 *   npm run simulate -- mooring-curve [FILE.json | --preset NAME] [--set ...] [--dof surge|sway] [--offsets A:B:STEP] [--out FILE.csv]
 *
 * Exit codes as the main command: 0 success, 2 invalid input (the option and value named on
 * stderr), 3 integration failure. This module imports only types from main.ts: it is also the
 * entry of the worker threads, which must not run the CLI.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { isMainThread, receiveMessageOnPort, MessageChannel, Worker, workerData, type MessagePort } from 'node:worker_threads';
import type { CliIo } from './main.ts';
import { loadHydroOption } from './hydroCommands.ts';
import { HydroReadError } from '../physics/hydro/readers/errors.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';
import { runDecayAnalysis } from '../physics/analysis/decay.ts';
import { DOF_NAMES, type DofName } from '../physics/analysis/linearModes.ts';
import { mooringCurveForScenario } from '../physics/analysis/mooringCurve.ts';
import {
  parseOmegaList, raoCsvHeader, raoCsvRow, runRaoCase, type RaoCaseOutcome, type RaoOptions,
} from '../physics/analysis/rao.ts';
import { PRESETS, presetScenario } from '../physics/scenario/presets.ts';
import { findParam } from '../physics/scenario/sections.ts';
import { isPlainObject, parseTextValue, setPath } from '../physics/scenario/validate.ts';

const EXIT_OK = 0;
const EXIT_INVALID = 2;
const EXIT_INTEGRATION = 3;

class ArgError extends Error {}

const COMMON = '[FILE.json | --preset NAME] [--set path=value ...]';
export const ANALYSIS_USAGE: Readonly<Record<string, string>> = {
  decay: `usage: npm run simulate -- decay ${COMMON} [--dof heave|roll|pitch|surge|sway|yaw] [--duration S] [--out FILE.csv] [--hydro FILE[,FILE...]]`,
  rao: `usage: npm run simulate -- rao ${COMMON} --heading DEG --omega A:B:STEP|W1,W2,... [--amplitude M] [--jobs N] [--out FILE.csv] [--hydro FILE[,FILE...]]`,
  'mooring-curve': `usage: npm run simulate -- mooring-curve ${COMMON} [--dof surge|sway] [--offsets A:B:STEP] [--out FILE.csv]`,
};

interface ParsedArgs {
  readonly scenario: Record<string, unknown>;
  readonly options: Map<string, string>;
}

/** Scenario (file or preset, then --set) and the command's own --options (each with one value). */
function parseArgs(args: readonly string[], allowed: readonly string[]): ParsedArgs {
  let file: string | null = null, preset: string | null = null;
  const sets: string[] = [];
  const options = new Map<string, string>();
  for (let i = 0; i < args.length; i++) {
    const a = args[i];
    const value = () => {
      if (i + 1 >= args.length) throw new ArgError(`${a} needs a value`);
      return args[++i];
    };
    if (a === '--preset') preset = value();
    else if (a === '--set') sets.push(value());
    else if (a.startsWith('--')) {
      const name = a.slice(2);
      if (!allowed.includes(name)) throw new ArgError(`unknown option ${a}`);
      options.set(name, value());
    } else if (file === null) file = a;
    else throw new ArgError(`unexpected argument '${a}'`);
  }
  if (file && preset) throw new ArgError('give either a scenario file or --preset, not both');
  let scenario: Record<string, unknown> = {};
  if (preset) {
    const s = presetScenario(preset);
    if (!s) throw new ArgError(`--preset: unknown preset '${preset}'; presets: ${PRESETS.map((p) => p.name).join(', ')}`);
    scenario = s;
  } else if (file) {
    let parsed: unknown;
    try { parsed = JSON.parse(readFileSync(file, 'utf8')); } catch (e) { throw new ArgError(`cannot read ${file} as JSON: ${(e as Error).message}`); }
    if (!isPlainObject(parsed)) throw new ArgError(`${file} must hold a JSON object`);
    scenario = parsed;
  }
  for (const s of sets) {
    const eq = s.indexOf('=');
    if (eq <= 0) throw new ArgError(`--set needs path=value, got '${s}'`);
    const path = s.slice(0, eq);
    const p = findParam(path);
    if (!p) throw new ArgError(`--set ${path}: unknown field '${path}'`);
    setPath(scenario, path, parseTextValue(p, s.slice(eq + 1)));
  }
  return { scenario, options };
}

function numberOption(o: Map<string, string>, name: string, lo: number, hi: number, dflt: number | null): number | null {
  const text = o.get(name);
  if (text === undefined) return dflt;
  const v = Number(text);
  if (!/^[-+]?\d*\.?\d+([eE][-+]?\d+)?$/.test(text.trim()) || !(v >= lo && v <= hi)) throw new ArgError(`--${name} must be a number in [${lo}, ${hi}], got '${text}'`);
  return v;
}

/** --hydro FILE[,FILE...]: the database, or null; a bad file is an ArgError naming it. */
function hydroOption(o: Map<string, string>): HydroDatabase | null {
  const spec = o.get('hydro');
  if (spec === undefined) return null;
  try {
    return loadHydroOption(spec);
  } catch (e) {
    if (e instanceof HydroReadError) throw new ArgError(`--hydro: ${e.message}`);
    throw e;
  }
}

function output(io: CliIo, out: string | undefined, text: string): void {
  if (out) writeFileSync(out, text);
  else io.stdout(text);
}

function invalidScenario(io: CliIo, issues: readonly { path: string; message: string }[]): number {
  io.stderr(`invalid scenario:\n${issues.map((i) => `  ${i.path}: ${i.message}`).join('\n')}\n`);
  return EXIT_INVALID;
}

function guarded(name: string, body: (args: readonly string[], io: CliIo) => number): (args: readonly string[], io: CliIo) => number {
  return (args, io) => {
    if (args.includes('--help') || args.includes('-h')) { io.stdout(`${ANALYSIS_USAGE[name]}\n`); return EXIT_OK; }
    try {
      return body(args, io);
    } catch (e) {
      if (e instanceof ArgError) { io.stderr(`${name}: ${e.message}\n${ANALYSIS_USAGE[name]}\n`); return EXIT_INVALID; }
      throw e;
    }
  };
}

const fmt = (v: number | null | undefined) => (v == null || !Number.isFinite(v) ? '' : String(v));

// ------------------------------------------------------------------------------------------------
// decay

export const decayCommand = guarded('decay', (args, io) => {
  const { scenario, options } = parseArgs(args, ['dof', 'duration', 'out', 'hydro']);
  const hydro = hydroOption(options);
  const dofText = options.get('dof');
  if (dofText !== undefined && !(DOF_NAMES as readonly string[]).includes(dofText)) throw new ArgError(`--dof must be one of ${DOF_NAMES.join(', ')}, got '${dofText}'`);
  const duration = numberOption(options, 'duration', 1e-3, 604800, null) ?? undefined;
  const r = runDecayAnalysis(scenario, { dof: dofText as DofName | undefined, duration, hydro });
  if (!r.ok) return invalidScenario(io, r.issues);
  const d = r.value, m = d.measured, th = d.theory;
  const header = ['dof', 'column', 'equilibrium', 'period_sim_s', 'period_theory_damped_s', 'period_theory_undamped_s', 'period_error',
    'zeta_sim', 'zeta_theory', 'zeta_decoupled', 'zeta_error', 'up_crossings', 'peaks'];
  const row = [d.dof, d.column, fmt(d.mean), fmt(m.period), fmt(th?.dampedPeriod), fmt(th?.undampedPeriod), fmt(d.periodError),
    fmt(m.dampingRatio), fmt(th?.zeta), fmt(th?.zetaDecoupled), fmt(d.dampingError), String(m.upCrossings), String(m.peaks.length)];
  output(io, options.get('out'), `# seakeep decay: ${['decay', ...args].join(' ')}\n${header.join(',')}\n${row.join(',')}\n`);
  const pct = (v: number | null) => (v == null ? 'n/a' : `${(v * 100).toFixed(2)} %`);
  io.stderr(`${d.dof}: period ${m.period?.toFixed(4) ?? 'n/a'} s simulated vs ${th?.dampedPeriod.toFixed(4) ?? 'n/a'} s linear (${pct(d.periodError)}); `
    + `damping ratio ${m.dampingRatio?.toFixed(4) ?? 'n/a'} vs ${th?.zeta.toFixed(4) ?? 'n/a'} (${pct(d.dampingError)})\n`);
  for (const w of d.warnings) io.stderr(`warning ${w}\n`);
  if (d.failure) { io.stderr(`${d.failure}\n`); return EXIT_INTEGRATION; }
  return EXIT_OK;
});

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

type WorkerReply = { index: number; outcome: RaoCaseOutcome } | { fatal: string };

/**
 * The tsx loader has to be registered inside each worker before it can import this .ts file; the
 * precompiled CLI (scripts/build-cli.mjs) is plain JavaScript and is imported as it is.
 */
function workerBoot(): string {
  const self = import.meta.url;
  if (!/\.ts$/.test(self)) {
    return `const { workerData } = require('node:worker_threads');
import(${JSON.stringify(self)}).catch((e) => { workerData.port.postMessage({ fatal: String(e && e.stack || e) }); const c = new Int32Array(workerData.counter); Atomics.add(c, 0, 1); Atomics.notify(c, 0); });`;
  }
  const api = import.meta.resolve('tsx/esm/api');
  return `const { workerData } = require('node:worker_threads');
const fail = (e) => { workerData.port.postMessage({ fatal: String(e && e.stack || e) }); const c = new Int32Array(workerData.counter); Atomics.add(c, 0, 1); Atomics.notify(c, 0); };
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
      reply = { fatal: String((e as Error).stack ?? e) };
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
 * Runs the RAO cases of one heading, in `jobs` worker threads (jobs <= 1: in this thread), and
 * returns the outcomes in the order of omegas. Synchronous: the calling thread blocks on
 * Atomics.wait and collects the replies with receiveMessageOnPort. onCase after each case.
 */
export function runRaoCasesParallel(
  base: Record<string, unknown>, headingDeg: number, omegas: readonly number[], opts: RaoOptions, jobs: number,
  onCase?: (done: number, total: number, index: number, outcome: RaoCaseOutcome) => void,
): RaoCaseOutcome[] {
  const n = omegas.length;
  const results: RaoCaseOutcome[] = new Array(n);
  if (jobs <= 1 || n <= 1) {
    omegas.forEach((w, i) => { results[i] = runRaoCase(base, headingDeg, w, opts); onCase?.(i + 1, n, i, results[i]); });
    return results;
  }
  const counter = new Int32Array(new SharedArrayBuffer(4));
  const pool: { worker: Worker; port: MessagePort }[] = [];
  let next = 0, done = 0;
  const dispatch = (port: MessagePort) => {
    if (next < n) { port.postMessage({ index: next, omega: omegas[next] }); next++; } else port.postMessage(null);
  };
  try {
    for (let j = 0; j < Math.min(jobs, n); j++) {
      const { port1, port2 } = new MessageChannel();
      const setup: WorkerSetup = { seakeepRaoWorker: true, base, headingDeg, opts, port: port2, counter: counter.buffer as SharedArrayBuffer };
      const worker = new Worker(workerBoot(), { eval: true, workerData: setup, transferList: [port2] });
      pool.push({ worker, port: port1 });
      dispatch(port1);
    }
    let seen = 0;
    while (done < n) {
      Atomics.wait(counter, 0, seen, 1000);
      seen = Atomics.load(counter, 0);
      for (const p of pool) {
        for (let m = receiveMessageOnPort(p.port); m; m = receiveMessageOnPort(p.port)) {
          const reply = m.message as WorkerReply;
          if ('fatal' in reply) throw new Error(`RAO worker failed: ${reply.fatal}`);
          results[reply.index] = reply.outcome;
          done++;
          onCase?.(done, n, reply.index, reply.outcome);
          dispatch(p.port);
        }
      }
    }
  } finally {
    for (const p of pool) { p.port.close(); void p.worker.terminate(); }
  }
  return results;
}

export const raoCommand = guarded('rao', (args, io) => {
  const { scenario, options } = parseArgs(args, ['heading', 'omega', 'amplitude', 'jobs', 'out', 'hydro']);
  const hydro = hydroOption(options);
  const heading = numberOption(options, 'heading', -360, 360, null);
  if (heading === null) throw new ArgError('--heading is required (deg: 180 head seas, 90 beam seas from port)');
  const omegaText = options.get('omega');
  if (omegaText === undefined) throw new ArgError('--omega is required (rad/s: A:B:STEP or W1,W2,...)');
  const omegas = parseOmegaList(omegaText);
  if (!omegas || omegas.some((w) => w < 2 * Math.PI / 30 - 1e-12 || w > 4 * Math.PI + 1e-12)) {
    throw new ArgError(`--omega must be positive frequencies in [${(2 * Math.PI / 30).toFixed(4)}, ${(4 * Math.PI).toFixed(4)}] rad/s (wave periods 0.5-30 s) as A:B:STEP or a comma list, got '${omegaText}'`);
  }
  const amplitude = numberOption(options, 'amplitude', 1e-4, 1, 0.01)!;
  const jobs = Math.round(numberOption(options, 'jobs', 1, 256, defaultJobs(omegas.length))!);
  // Validate the first case before starting workers, so a bad scenario exits 2 at once.
  const first = runRaoCase(scenario, heading, omegas[0], { amplitude, maxSettle: 0, windowCycles: 2, hydro });
  if (!first.ok) return invalidScenario(io, first.issues);
  const progress = omegas.length > 1;
  const outcomes = runRaoCasesParallel(scenario, heading, omegas, { amplitude, hydro }, jobs, (done, total, index) => {
    if (progress) io.stderr(`rao: ${done}/${total} (omega ${omegas[index]} rad/s)\n`);
  });
  let text = `# seakeep rao: ${['rao', ...args].join(' ')}\n# phase: e^{+i omega t}, relative to the wave elevation at the earth origin; NED signs (heave + down, roll + starboard down, pitch + bow up); td = time domain (least-squares fit), fd = frequency domain of the same linear model\n${raoCsvHeader().join(',')}\n`;
  let failed = false;
  for (const o of outcomes) {
    if (!o.ok) return invalidScenario(io, o.issues);
    if (o.value.failure) { failed = true; io.stderr(`omega ${o.value.omega}: ${o.value.failure}\n`); }
    for (const w of o.value.warnings) if (w.startsWith('rao.')) io.stderr(`warning ${w}\n`);
    text += `${raoCsvRow(o.value).map(String).join(',')}\n`;
  }
  output(io, options.get('out'), text);
  return failed ? EXIT_INTEGRATION : EXIT_OK;
});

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

export const mooringCurveCommand = guarded('mooring-curve', (args, io) => {
  const { scenario, options } = parseArgs(args, ['dof', 'offsets', 'out']);
  const dof = options.get('dof') ?? 'surge';
  if (dof !== 'surge' && dof !== 'sway') throw new ArgError(`--dof must be surge or sway, got '${dof}'`);
  const offsetsText = options.get('offsets') ?? '-20:20:1';
  const offsets = parseRange(offsetsText);
  if (!offsets || offsets.some((d) => Math.abs(d) > 150)) throw new ArgError(`--offsets must be A:B:STEP or a comma list of offsets within +-150 m, got '${offsetsText}'`);
  const r = mooringCurveForScenario(scenario, dof, offsets);
  if (!r.ok) return invalidScenario(io, r.issues);
  const c = r.value;
  const header = ['offset_m', 'restoring_force_kN', ...c.lineNames.map((_, k) => `line${k + 1}_tension_kN`)];
  let text = `# seakeep mooring-curve: ${['mooring-curve', ...args].join(' ')}\n`
    + `# ${dof} offset from the mean pose [${Array.from(c.meanPose).map((v) => String(v)).join(', ')}] (m, rad), other DOFs held; restoring force = -tau_${dof === 'surge' ? 'X' : 'Y'}\n`
    + `# tangent stiffness at the mean pose (restoringStiffness): ${c.stiffnessAtMean} N/m\n`
    + `# lines: ${c.lineNames.map((n, k) => `${k + 1} ${n}`).join('; ')}\n${header.join(',')}\n`;
  c.offsets.forEach((d, i) => {
    text += `${[d, c.force[i] / 1000, ...c.tensions.map((t) => t[i] / 1000)].map(String).join(',')}\n`;
  });
  output(io, options.get('out'), text);
  return EXIT_OK;
});

/** The entries to add to SUBCOMMANDS (src/cli/subcommands.ts). */
export const ANALYSIS_SUBCOMMANDS = {
  decay: decayCommand,
  rao: raoCommand,
  'mooring-curve': mooringCurveCommand,
} as const;
