/**
 * A shard's worker threads (run.ts runs the cases in them). They can be started as the very first
 * thing of a `sweep run` process (bin.ts imports earlyStart.ts before the rest of the CLI), so that
 * each worker's own start (its thread, Node's environment, its entry bundle) runs while this thread
 * is still loading the CLI and reading the plan; the shard then hands them the cases by message.
 * Only Node's own modules here: this is evaluated before the CLI's other modules.
 */
import { availableParallelism } from 'node:os';
import { setFlagsFromString } from 'node:v8';
import { MessageChannel, Worker, type MessagePort } from 'node:worker_threads';
import { workerEntry } from '../workerEntry.ts';

/** Most threads a shard runs its cases on. */
export const MAX_SWEEP_JOBS = 64;

/** The shared counter's slots: [CLAIM] the next case to claim (Atomics.add); [REPLIES] replies posted (Atomics.notify wakes the shard). */
export const CLAIM = 0, REPLIES = 1;

/** What a worker is started with; the cases come later, by one message on `port`. */
export interface WorkerStart {
  readonly seakeepSweepWorker: true;
  readonly counter: SharedArrayBuffer;
  readonly port: MessagePort;
}

/**
 * Case threads on every core: the shard's thread then runs none (it hands out nothing, it only
 * gathers the records), and the workers' isolates compile their hot code on their own threads
 * rather than on V8's background compiler, which has no core of its own then and only takes time
 * from the cases (docs/sweeps.md, Figures).
 */
export function fillsCores(jobs: number): boolean {
  return jobs >= availableParallelism();
}

/** Worker threads for `jobs` case threads: all of them where they fill the cores, else jobs - 1 beside this thread. */
export function workersFor(jobs: number): number {
  return jobs <= 1 ? 0 : fillsCores(jobs) ? jobs : jobs - 1;
}

/**
 * The worker's boot: from the CLI bundle, the sweep worker's own entry bundle beside it
 * (sweep-worker.mjs, scripts/build-cli.mjs: run.ts, the physics and Parquet, 2.0 MB of which
 * 1.3 MB is the built-in database's JSON, instead of the whole CLI); under tsx (tests) run.ts, the
 * loader registered first. A failure to load is posted as the worker's fatal reply.
 */
function workerBoot(selfUrl: string): string {
  const fail = `const fail = (e) => { workerData.port.postMessage({ fatal: String(e && e.stack || e) }); const c = new Int32Array(workerData.counter); Atomics.add(c, ${REPLIES}, 1); Atomics.notify(c, ${REPLIES}); };`;
  if (!/\.ts$/.test(selfUrl)) return `const { workerData } = require('node:worker_threads');\n${fail}\nimport(${JSON.stringify(workerEntry(selfUrl, 'sweep-worker.mjs'))}).catch(fail);`;
  const api = import.meta.resolve('tsx/esm/api');
  return `const { workerData } = require('node:worker_threads');\n${fail}\nimport(${JSON.stringify(api)}).then((m) => { m.register(); return import(${JSON.stringify(selfUrl)}); }).catch(fail);`;
}

/** A shard's workers and their shared counter. */
export class SweepPool {
  readonly counter = new Int32Array(new SharedArrayBuffer(8));
  readonly members: { readonly worker: Worker; readonly port: MessagePort }[] = [];
  private syncCompile = false;

  /**
   * Starts `n` more workers. `selfUrl`: the CLI bundle's URL, or under tsx run.ts's. Where the case threads fill the cores, their isolates compile on
   * their own threads (V8 reads the flag when it makes an isolate; restored by close()).
   */
  grow(n: number, selfUrl: string, syncCompile: boolean): this {
    if (n <= 0) return this;
    if (syncCompile && !this.syncCompile) { setFlagsFromString('--no-concurrent-recompilation'); this.syncCompile = true; }
    for (let j = 0; j < n; j++) {
      const { port1, port2 } = new MessageChannel();
      const start: WorkerStart = { seakeepSweepWorker: true, counter: this.counter.buffer as SharedArrayBuffer, port: port2 };
      this.members.push({ worker: new Worker(workerBoot(selfUrl), { eval: true, workerData: start, transferList: [port2] }), port: port1 });
    }
    return this;
  }

  /** Stops the workers beyond the first `n`. */
  trim(n: number): this {
    while (this.members.length > n) { const m = this.members.pop()!; m.port.close(); void m.worker.terminate(); }
    return this;
  }

  /** Neither the workers nor their ports keep the process alive (a started pool the shard never takes). */
  unref(): this {
    for (const m of this.members) { m.worker.unref(); m.port.unref(); }
    return this;
  }

  ref(): this {
    for (const m of this.members) { m.worker.ref(); m.port.ref(); }
    return this;
  }

  /** Stops the workers (a worker between cases or in one: the cases done are written) and restores the flag. */
  close(): void {
    for (const m of this.members) { m.port.close(); void m.worker.terminate(); }
    this.members.length = 0;
    if (this.syncCompile) { setFlagsFromString('--concurrent-recompilation'); this.syncCompile = false; }
  }
}

let early: SweepPool | null = null;

/**
 * `sweep run ... [--jobs J]` (the process's arguments after node and the script): starts the
 * workers that J case threads will need (J: the cores where not given), before the CLI loads.
 * Anything else, or an argument the CLI will refuse, starts none; the shard starts or stops
 * workers to match what it finds (a plan with fewer cases to run, a resumed shard with none).
 */
export function startEarly(args: readonly string[], selfUrl: string): void {
  if (args[0] !== 'sweep' || args[1] !== 'run' || args.includes('--help') || args.includes('-h')) return;
  const at = args.indexOf('--jobs');
  const given = at >= 0 ? args[at + 1] : undefined;
  if (given !== undefined && !/^\d{1,3}$/.test(given)) return;
  const jobs = Math.min(given !== undefined ? Number(given) : availableParallelism(), MAX_SWEEP_JOBS);
  const n = workersFor(jobs);
  if (n > 0) early = new SweepPool().grow(n, selfUrl, fillsCores(jobs)).unref();
}

/** The workers started by startEarly, once (null when none). */
export function takeEarly(): SweepPool | null {
  const p = early;
  early = null;
  return p;
}
