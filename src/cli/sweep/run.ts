/**
 * `sweep run CASES.jsonl [--index I --count N] [--jobs J] --out DIR`: one shard of a plan, the
 * cases whose index i has i mod N = I, on J worker threads. Each case's result is written
 * atomically to DIR/cases/CASE_ID.json as soon as it is done, so a shard killed at any point
 * and run again redoes only the cases without one; a case that fails (an invalid scenario, an
 * integration failure, an internal error) is recorded with its reason and the shard goes on.
 * The shard ends with DIR/shard-I-of-N.parquet (its rows) and DIR/shard-I-of-N.json (the
 * manifest, written last). This module is also the entry of the worker threads.
 */
import { availableParallelism, hostname } from 'node:os';
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { isMainThread, receiveMessageOnPort, workerData } from 'node:worker_threads';
import { runCase, type CaseOutcome, type CaseSettings } from '../../physics/sweep/runCase.ts';
import { SEAKEEP_VERSION } from '../../physics/output/csv.ts';
import { InputError, OutputError, fsErrorText, type CliIo } from '../io.ts';
import { OptionError } from '../options.ts';
import { writeFileAtomic, writeParquetFile, type TableColumn } from '../parquet.ts';
import { CLAIM, MAX_SWEEP_JOBS, REPLIES, SweepPool, fillsCores, takeEarly, workersFor, type WorkerStart } from './pool.ts';
import type { Plan, PlanCase } from './plan.ts';
import { encodeNumber, statisticsMetadata, tableColumns, type CaseRecord } from './table.ts';

export { MAX_SWEEP_JOBS };

export interface Shard {
  readonly index: number;
  readonly count: number;
  /** Where the index came from ('--index', 'SLURM_ARRAY_TASK_ID', ...). */
  readonly source: string;
}

type Env = Readonly<Record<string, string | undefined>>;

function envInteger(env: Env, name: string): number | null {
  const v = env[name];
  if (v === undefined || v === '') return null;
  if (!/^\d+$/.test(v.trim())) throw new OptionError(`${name} must be a whole number, got '${v.slice(0, 40)}'`);
  return Number(v.trim());
}

/**
 * The shard: --index/--count, else Slurm's array (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of
 * SLURM_ARRAY_TASK_COUNT), a Kubernetes Indexed Job (JOB_COMPLETION_INDEX, with --count or
 * SEAKEEP_SHARD_COUNT), an AWS Batch array (AWS_BATCH_JOB_ARRAY_INDEX of AWS_BATCH_JOB_ARRAY_SIZE),
 * else the whole plan (0 of 1).
 */
export function resolveShard(index: number | undefined, count: number | undefined, env: Env): Shard {
  let found: { index: number; count: number | null; source: string } | null = null;
  const slurm = envInteger(env, 'SLURM_ARRAY_TASK_ID');
  const k8s = envInteger(env, 'JOB_COMPLETION_INDEX');
  const aws = envInteger(env, 'AWS_BATCH_JOB_ARRAY_INDEX');
  if (index !== undefined) found = { index, count: count ?? null, source: '--index' };
  else if (slurm !== null) {
    const step = envInteger(env, 'SLURM_ARRAY_TASK_STEP');
    if (step !== null && step !== 1) throw new OptionError(`the Slurm array has a step of ${step} (SLURM_ARRAY_TASK_STEP): submit a contiguous array (--array=0-N-1) or give --index and --count`);
    found = { index: slurm - (envInteger(env, 'SLURM_ARRAY_TASK_MIN') ?? 0), count: envInteger(env, 'SLURM_ARRAY_TASK_COUNT'), source: 'SLURM_ARRAY_TASK_ID' };
  } else if (k8s !== null) found = { index: k8s, count: envInteger(env, 'SEAKEEP_SHARD_COUNT'), source: 'JOB_COMPLETION_INDEX' };
  else if (aws !== null) found = { index: aws, count: envInteger(env, 'AWS_BATCH_JOB_ARRAY_SIZE'), source: 'AWS_BATCH_JOB_ARRAY_INDEX' };
  if (found === null) {
    if (count !== undefined && count !== 1) throw new OptionError(`--count ${count} needs --index (or an array task's index: SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX, AWS_BATCH_JOB_ARRAY_INDEX)`);
    return { index: 0, count: 1, source: 'the whole plan' };
  }
  const n = count ?? found.count;
  if (n === null) {
    throw new OptionError(found.source === 'JOB_COMPLETION_INDEX'
      ? 'a Kubernetes Indexed Job gives the index (JOB_COMPLETION_INDEX) but not the count: give --count N or set SEAKEEP_SHARD_COUNT (sweep emit k8s does)'
      : `${found.source} gives the index ${found.index}: give --count N too`);
  }
  if (found.index < 0 || found.index >= n) throw new OptionError(`the shard index ${found.index} (${found.source}) must be in [0, ${n - 1}] for ${n} shards`);
  return { index: found.index, count: n, source: found.source };
}

export function shardName(shard: Shard): string {
  return `shard-${shard.index}-of-${shard.count}`;
}

/** A case outcome as the record file holds it. */
export function caseRecord(plan: string, c: Pick<PlanCase, 'id' | 'index' | 'inputs'>, o: CaseOutcome): CaseRecord {
  const stats: Record<string, ReturnType<typeof encodeNumber>> = {};
  for (const [k, v] of Object.entries(o.stats)) stats[k] = encodeNumber(v);
  return { plan, id: c.id, index: c.index, inputs: c.inputs, status: o.status, error: o.error, warnings: o.warnings, from_s: encodeNumber(o.from_s), rows: o.rows, stats };
}

/** The time series of a case as a Parquet file's columns (every channel a DOUBLE). */
export function seriesColumns(series: NonNullable<CaseOutcome['series']>, rows: number): TableColumn[] {
  return series.channels.map((name, i) => ({ name, type: 'DOUBLE', nullable: false, data: series.columns[i].subarray(0, rows) }));
}

interface CaseJob { readonly index: number; readonly id: string; readonly scenario: Record<string, unknown>; readonly inputs: PlanCase['inputs'] }

/** Where a case's files go and what it is part of: the same in every thread of a shard. */
interface CaseContext {
  readonly settings: CaseSettings;
  readonly casesDir: string;
  readonly seriesDir: string | null;
  readonly plan: string;
}

/**
 * Runs one case and writes its record (and its series when asked), in the thread that ran it:
 * DIR/cases/CASE_ID.json, atomically but not flushed to disk (a record is small and a case's
 * result; a flush per case was 13 % of a 200-case shard's time, on the thread that hands out
 * the cases). A process killed at any point leaves each record whole or absent; a record left
 * empty or torn by a machine's power loss does not parse and its case is run again. An output
 * error throws (OutputError); a failing case does not.
 */
function runAndRecord(job: CaseJob, ctx: CaseContext, span: CaseSpan): CaseRecord {
  const began = clockMs();
  const o = runOne(job, ctx.settings, ctx.seriesDir, ctx.plan);
  const record = caseRecord(ctx.plan, job, o);
  writeFileAtomic(join(ctx.casesDir, `${job.id}.json`), JSON.stringify(record) + '\n', false);
  noteSpan(span, began, clockMs());
  return record;
}

/** Milliseconds on a clock every thread of the process shares (the manifest's case span). */
const clockMs = () => performance.timeOrigin + performance.now();

/** The first case's start and the last case's end (ms, clockMs) of the cases a thread ran. */
interface CaseSpan { first: number; last: number }
const emptySpan = (): CaseSpan => ({ first: Infinity, last: -Infinity });
function noteSpan(span: CaseSpan, began: number, ended: number): void {
  span.first = Math.min(span.first, began);
  span.last = Math.max(span.last, ended);
}

/** Runs one case (never throws: an internal error is a failed case) and writes its series when asked. */
function runOne(job: CaseJob, settings: CaseSettings, seriesDir: string | null, plan: string): CaseOutcome {
  let o: CaseOutcome;
  try {
    o = runCase(job.scenario, settings, { series: seriesDir !== null });
  } catch (e) {
    return { status: 'failed', error: `internal error: ${String((e as Error)?.message ?? e).slice(0, 500)}`, warnings: [], from_s: NaN, rows: 0, stats: {} };
  }
  if (seriesDir !== null && o.series) {
    const rows = o.series.columns[0].length;
    writeParquetFile(join(seriesDir, `${job.id}.parquet`), seriesColumns(o.series, rows), {
      'seakeep.case': JSON.stringify({ plan, id: job.id, index: job.index, inputs: job.inputs }),
      'seakeep.scenario': JSON.stringify(job.scenario),
      'seakeep.version': SEAKEEP_VERSION,
    });
  }
  const { series: _series, ...rest } = o;
  void _series;
  return rest;
}

// ------------------------------------------------------------------------------------------------
// worker threads

/** The cases a worker runs, sent to it once it is started (pool.ts). */
interface WorkerCases {
  readonly ctx: CaseContext;
  /** The shard's cases still to run, in order; each thread claims the next by the counter's CLAIM. */
  readonly jobs: readonly CaseJob[];
}

type WorkerReply = { id: string; record: CaseRecord; span: CaseSpan } | { id: string; outputError: string } | { fatal: string };

if (!isMainThread && (workerData as WorkerStart | null)?.seakeepSweepWorker) {
  // Claims cases until none is left: no case waits for the shard's thread to hand it out.
  const start = workerData as WorkerStart;
  const counter = new Int32Array(start.counter);
  const post = (reply: WorkerReply) => {
    start.port.postMessage(reply);
    Atomics.add(counter, REPLIES, 1);
    Atomics.notify(counter, REPLIES);
  };
  start.port.once('message', (setup: WorkerCases) => {
    for (let i = Atomics.add(counter, CLAIM, 1); i < setup.jobs.length; i = Atomics.add(counter, CLAIM, 1)) {
      const job = setup.jobs[i];
      try {
        const span = emptySpan();
        const record = runAndRecord(job, setup.ctx, span);
        post({ id: job.id, record, span });
      } catch (e) {
        post(e instanceof OutputError ? { id: job.id, outputError: e.message } : { fatal: String((e as Error).stack ?? e) });
        break;
      }
    }
    start.port.close();
  });
}

// ------------------------------------------------------------------------------------------------
// the shard

export interface ShardOptions {
  readonly out: string;
  readonly jobs?: number;
  readonly series: boolean;
  readonly retryFailed: boolean;
  readonly progress: boolean;
}

export interface ShardResult {
  readonly interrupted: boolean;
  readonly total: number;
  readonly skipped: number;
  readonly ran: number;
  readonly failed: number;
  readonly jobs: number;
  /** Seconds from the first case's start to the last case's end (0 when none ran): the cases' own throughput. */
  readonly casesWall_s: number;
}

function mkdir(path: string): void {
  try { mkdirSync(path, { recursive: true }); } catch (e) { throw new OutputError(fsErrorText('create the folder', path, e)); }
}

/** The record of a case already done in this folder, or null; a record of another plan is refused. */
function existingRecord(path: string, c: PlanCase, plan: string): CaseRecord | null {
  if (!existsSync(path)) return null;
  let r: CaseRecord;
  try { r = JSON.parse(readFileSync(path, 'utf8')) as CaseRecord; } catch { return null; }
  if (r.plan !== plan) throw new InputError([{ path, message: `${path} is a result of plan ${String(r.plan).slice(0, 20)}, not of this plan ${plan}: give another --out folder for another plan` }]);
  return r.id === c.id && r.index === c.index ? r : null;
}

/**
 * A results folder belongs to one plan: DIR/plan.json names it (written by the first shard to
 * start; concurrent shards write the same bytes). Results of another plan there are refused.
 */
function claimFolder(out: string, plan: Plan): void {
  const path = join(out, 'plan.json');
  const text = JSON.stringify({ kind: 'seakeep-sweep-results', plan: plan.header.plan, cases: plan.header.cases, seakeep: SEAKEEP_VERSION }) + '\n';
  if (existsSync(path)) {
    let owner: { plan?: unknown } = {};
    try { owner = JSON.parse(readFileSync(path, 'utf8')) as { plan?: unknown }; } catch { /* rewritten below */ }
    if (owner.plan !== undefined && owner.plan !== plan.header.plan) {
      throw new InputError([{ path, message: `${out} holds the results of plan ${String(owner.plan).slice(0, 20)} (${path}), not of this plan ${plan.header.plan}: give another --out folder for another plan` }]);
    }
    if (owner.plan === plan.header.plan) return;
  }
  writeFileAtomic(path, text);
}

/**
 * Runs the shard as steps (yields between cases, or at most 20 ms apart waiting on workers); stops,
 * terminating the workers, when `stop()` says so: the cases done are kept, no table is written.
 */
export function* runShardSteps(plan: Plan, shard: Shard, options: ShardOptions, io: CliIo, stop: () => boolean): Generator<void, ShardResult> {
  const began = Date.now();
  const { header } = plan;
  const out = options.out;
  const casesDir = join(out, 'cases');
  const seriesDir = options.series ? join(out, 'series') : null;
  mkdir(out);
  claimFolder(out, plan);
  mkdir(casesDir);
  if (seriesDir) mkdir(seriesDir);
  const mine = plan.cases.filter((c) => c.index % shard.count === shard.index);
  const records = new Map<string, CaseRecord>();
  const todo: PlanCase[] = [];
  for (const c of mine) {
    const r = existingRecord(join(casesDir, `${c.id}.json`), c, header.plan);
    const redo = r === null || (options.retryFailed && r.status === 'failed') || (seriesDir !== null && r.status === 'ok' && !existsSync(join(seriesDir, `${c.id}.parquet`)));
    if (redo) todo.push(c); else records.set(c.id, r!);
  }
  const skipped = records.size;
  const jobs = Math.max(1, Math.min(options.jobs ?? availableParallelism(), MAX_SWEEP_JOBS, todo.length));
  // Workers started before the CLI loaded (pool.ts) that this shard does not need.
  if (jobs <= 1) takeEarly()?.close();
  let ran = 0, failed = 0;
  const note = (record: CaseRecord) => {
    records.set(record.id, record);
    ran++;
    if (record.status === 'failed') { failed++; io.stderr(`sweep run: case ${record.index} (${record.id}) failed: ${record.error}\n`); }
    if (options.progress) io.stderr(`sweep run: ${shardName(shard)}: ${skipped + ran}/${mine.length} cases (${ran} run, ${skipped} already done)\n`);
  };
  const span = emptySpan();
  const interrupted = yield* runCases(todo, jobs, { settings: header.statistics, casesDir, seriesDir, plan: header.plan }, note, stop, span);
  const casesWall_s = ran > 0 ? (span.last - span.first) / 1000 : 0;
  if (!interrupted) {
    const done = mine.map((c) => records.get(c.id)!);
    const name = shardName(shard);
    const meta = {
      plan: header.plan, seakeep: SEAKEEP_VERSION, plan_cases: header.cases, shard: { index: shard.index, count: shard.count },
      varied: header.varied, channels: header.channels, statistics: header.statistics, statistics_info: statisticsMetadata(header.statistics),
    };
    writeParquetFile(join(out, `${name}.parquet`), tableColumns(done, header.varied, header.channels), { 'seakeep.sweep': JSON.stringify(meta) });
    const manifest = {
      kind: 'seakeep-sweep-shard', ...meta, table: `${name}.parquet`, series: seriesDir !== null ? 'series/' : null,
      cases: mine.map((c) => c.id), ok: done.filter((r) => r.status === 'ok').length, failed: done.filter((r) => r.status === 'failed').length,
      ran, skipped, jobs, index_from: shard.source, host: hostname(), node: process.version,
      started: new Date(began).toISOString(), finished: new Date().toISOString(), wall_s: (Date.now() - began) / 1000,
      cases_wall_s: casesWall_s, cases_per_s: casesWall_s > 0 ? ran / casesWall_s : null,
    };
    writeFileAtomic(join(out, `${name}.json`), JSON.stringify(manifest, null, 1) + '\n');
  }
  return { interrupted, total: mine.length, skipped, ran, failed, jobs, casesWall_s };
}

/**
 * Runs the cases in this thread (jobs 1) or on worker threads; true when stopped before the end.
 * Every thread claims the next case from one shared counter, so none waits to be handed one.
 * Where the case threads fill the cores (pool.ts) they are all workers and this thread only takes
 * their records; else this thread runs cases too beside jobs - 1 workers and takes the workers'
 * records between its cases. The workers are those started before the CLI loaded where there are
 * (pool.ts, startEarly), as many more as needed.
 */
function* runCases(
  todo: readonly PlanCase[], jobs: number, ctx: CaseContext, note: (record: CaseRecord) => void, stop: () => boolean, span: CaseSpan,
): Generator<void, boolean> {
  const list: CaseJob[] = todo.map((c) => ({ index: c.index, id: c.id, scenario: c.scenario, inputs: c.inputs }));
  if (jobs <= 1) {
    for (const job of list) {
      if (stop()) return true;
      note(runAndRecord(job, ctx, span));
      yield;
    }
    return false;
  }
  const gatherOnly = fillsCores(jobs);
  const want = workersFor(jobs);
  const pool = takeEarly() ?? new SweepPool();
  let done = 0;
  try {
    pool.trim(want).grow(want - pool.members.length, import.meta.url, gatherOnly).ref();
    const cases: WorkerCases = { ctx, jobs: list };
    for (const m of pool.members) m.port.postMessage(cases);
    const counter = pool.counter;
    let seen = 0;
    const collect = () => {
      for (const p of pool.members) {
        for (let m = receiveMessageOnPort(p.port); m; m = receiveMessageOnPort(p.port)) {
          const reply = m.message as WorkerReply;
          if ('fatal' in reply) throw new Error(`sweep worker failed: ${reply.fatal}`);
          if ('outputError' in reply) throw new OutputError(reply.outputError);
          done++;
          noteSpan(span, reply.span.first, reply.span.last);
          note(reply.record);
        }
      }
    };
    while (done < list.length) {
      if (stop()) return true;
      const i = gatherOnly ? list.length : Atomics.add(counter, CLAIM, 1);
      if (i < list.length) {
        note(runAndRecord(list[i], ctx, span));
        done++;
      } else {
        Atomics.wait(counter, REPLIES, seen, 20);
        seen = Atomics.load(counter, REPLIES);
      }
      collect();
      if (done < list.length) yield;
    }
  } finally {
    pool.close();
  }
  return false;
}
