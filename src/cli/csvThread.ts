/**
 * The CSV rows' decimal text on a thread of its own: a long run's rows go, as doubles, through a
 * ring in shared memory to a worker that writes their text (the same CsvRowBytes, so the same
 * bytes) to the output file, while this thread integrates. The text is about a third of a long
 * moored run's CPU (docs/sweeps.md); on a second core it no longer adds to the wall time. Used by
 * `simulate` for long runs to a file whose largest possible text is far below --max-bytes (so the
 * cap, which counts text, cannot be reached and needs no look at each row).
 */
import { availableParallelism } from 'node:os';
import { isMainThread, receiveMessageOnPort, MessageChannel, Worker, workerData, type MessagePort } from 'node:worker_threads';
import { CsvRowBytes } from '../physics/output/csv.ts';
import type { RowSink } from '../physics/system/run.ts';
import { OutputError, fsErrorText, writeAllBytes } from './output.ts';
import { workerEntry } from './workerEntry.ts';

/**
 * Rows in the ring (36 channels: 9.4 MB, its pages touched as used): enough for the run's first
 * 1,600 simulated seconds of a moored run, while the worker starts and its JIT warms (with 4,096
 * rows the run's thread waited 0.1-0.14 s for it, filled, in a 3-hour run).
 */
const RING_ROWS = 32768;
/** Rows published to the worker at a time. */
const PUBLISH_EVERY = 128;
/** Bytes of text the worker gathers per write. */
const WRITE_CHUNK = 1 << 16;
/** Runs shorter than this keep the text on the run's own thread (a worker's start costs more). */
export const CSV_THREAD_MIN_ROWS = 20_000;
/** The longest text of a cell (sign, 17 digits, point, "e-", 3 digits) and its comma. */
const MAX_CELL_TEXT = 25;

// Control words: rows published, rows written, done (no more rows), finished (all written), failed.
const HEAD = 0, TAIL = 1, DONE = 2, FINISHED = 3, FAILED = 4;

interface Setup {
  readonly seakeepCsvThread: true;
  readonly fd: number;
  readonly target: string;
  readonly width: number;
  readonly ring: SharedArrayBuffer;
  readonly control: SharedArrayBuffer;
  /** [0]: bytes written. */
  readonly written: SharedArrayBuffer;
  readonly port: MessagePort;
}

/**
 * Whether a run of `rows` rows of `width` channels takes the thread: long enough, to a file, on a
 * machine with a second core, and its largest possible text (with the preamble) within half the
 * byte cap. The thread costs CPU (its own bundle load and JIT: 0.2-0.3 s for a 3-hour run) to take
 * the text off the run's thread: a gain only where a core is free.
 */
export function csvThreadFits(rows: number, width: number, preambleBytes: number, maxBytes: number, fd: number | undefined): boolean {
  const env = process.env.SEAKEEP_CSV_THREAD;
  if (fd === undefined || env === '0') return false;
  if (2 * (preambleBytes + rows * width * MAX_CELL_TEXT) > maxBytes) return false;
  return env === '1' || (rows >= CSV_THREAD_MIN_ROWS && availableParallelism() >= 2);
}

/** The run's side: push rows (no allocation), then drain; an output error of the worker is thrown here. */
export class CsvThread implements RowSink {
  private readonly worker: Worker;
  private readonly port: MessagePort;
  private readonly ring: Float64Array;
  private readonly control: Int32Array;
  private readonly written: Float64Array;
  private readonly width: number;
  /** [0]: rows pushed (in an array: a double in a field the closure shares is boxed). */
  private readonly head = new Float64Array(1);

  constructor(fd: number, target: string, width: number) {
    this.width = width;
    const ring = new SharedArrayBuffer(RING_ROWS * width * 8);
    const control = new SharedArrayBuffer(8 * 4);
    const written = new SharedArrayBuffer(8);
    this.ring = new Float64Array(ring);
    this.control = new Int32Array(control);
    this.written = new Float64Array(written);
    const { port1, port2 } = new MessageChannel();
    this.port = port1;
    const setup: Setup = { seakeepCsvThread: true, fd, target, width, ring, control, written, port: port2 };
    this.worker = new Worker(workerBoot(), { eval: true, workerData: setup, transferList: [port2] });
    this.worker.unref();
  }

  push(row: Float64Array): void {
    const c = this.control;
    const h = this.head[0];
    // Wait while the ring is full (the worker is behind), publishing what is there.
    while (h - Atomics.load(c, TAIL) >= RING_ROWS) {
      this.failIfFailed();
      Atomics.store(c, HEAD, h);
      Atomics.notify(c, HEAD);
      Atomics.wait(c, TAIL, Atomics.load(c, TAIL), 50);
    }
    this.ring.set(row, (h % RING_ROWS) * this.width);
    this.head[0] = h + 1;
    if ((h + 1) % PUBLISH_EVERY === 0) {
      Atomics.store(c, HEAD, h + 1);
      Atomics.notify(c, HEAD);
      if (Atomics.load(c, FAILED) !== 0) this.failIfFailed();
    }
  }

  /** Waits until every row pushed is written; returns the bytes written. */
  drain(): number {
    const c = this.control;
    Atomics.store(c, HEAD, this.head[0]);
    Atomics.store(c, DONE, 1);
    Atomics.notify(c, HEAD);
    while (Atomics.load(c, FINISHED) === 0) {
      this.failIfFailed();
      Atomics.wait(c, FINISHED, 0, 50);
    }
    this.failIfFailed();
    const n = this.written[0];
    this.close();
    return n;
  }

  close(): void {
    this.port.close();
    void this.worker.terminate();
  }

  private failIfFailed(): void {
    if (Atomics.load(this.control, FAILED) === 0) return;
    for (let i = 0; i < 100; i++) {
      const m = receiveMessageOnPort(this.port);
      if (m) { this.close(); throw (m.message as { output?: string }).output !== undefined ? new OutputError((m.message as { output: string }).output) : new Error(`the CSV thread failed: ${(m.message as { fatal: string }).fatal}`); }
      Atomics.wait(this.control, FINISHED, 0, 10);
    }
    this.close();
    throw new Error('the CSV thread failed without a message');
  }
}

function fail(setup: Setup, message: { output: string } | { fatal: string }): void {
  setup.port.postMessage(message);
  const c = new Int32Array(setup.control);
  Atomics.store(c, FAILED, 1);
  Atomics.store(c, FINISHED, 1);
  Atomics.notify(c, FINISHED);
  Atomics.notify(c, TAIL);
}

/** The worker: format and write rows as they are published, until done. */
function formatRows(setup: Setup): void {
  const c = new Int32Array(setup.control);
  const ring = new Float64Array(setup.ring);
  const written = new Float64Array(setup.written);
  const w = setup.width;
  const text = new CsvRowBytes();
  let tail = 0;
  const write = () => {
    if (text.length === 0) return;
    try { writeAllBytes(setup.fd, text.view()); } catch (e) { throw new OutputError(fsErrorText('write', setup.target, e)); }
    written[0] += text.length;
    text.clear();
  };
  for (;;) {
    const head = Atomics.load(c, HEAD);
    if (head === tail) {
      if (Atomics.load(c, DONE) !== 0 && Atomics.load(c, HEAD) === tail) break;
      Atomics.wait(c, HEAD, head, 50);
      continue;
    }
    for (; tail < head; tail++) {
      text.appendAt(ring, (tail % RING_ROWS) * w, w);
      if (text.length >= WRITE_CHUNK) write();
    }
    write();
    Atomics.store(c, TAIL, tail);
    Atomics.notify(c, TAIL);
  }
  write();
  Atomics.store(c, FINISHED, 1);
  Atomics.notify(c, FINISHED);
}

if (!isMainThread && (workerData as Setup | null)?.seakeepCsvThread) {
  const setup = workerData as Setup;
  try {
    formatRows(setup);
  } catch (e) {
    fail(setup, e instanceof OutputError ? { output: e.message } : { fatal: String((e as Error)?.stack ?? e) });
  }
  setup.port.close();
}

/**
 * The worker's boot: from the CLI bundle, its own small entry bundle beside it (csv-thread.mjs,
 * scripts/build-cli.mjs: 18 kB instead of the CLI's 2.8 MB, so the thread is writing within some
 * 30 ms); from the sources (tests, under tsx) this module, the loader registered first.
 */
function workerBoot(): string {
  const self = import.meta.url;
  const failed = `const fail = (e) => { workerData.port.postMessage({ fatal: String(e && e.stack || e) }); const c = new Int32Array(workerData.control); Atomics.store(c, ${FAILED}, 1); Atomics.store(c, ${FINISHED}, 1); Atomics.notify(c, ${FINISHED}); Atomics.notify(c, ${TAIL}); };`;
  if (!/\.ts$/.test(self)) return `const { workerData } = require('node:worker_threads');\n${failed}\nimport(${JSON.stringify(workerEntry(self, 'csv-thread.mjs'))}).catch(fail);`;
  const api = import.meta.resolve('tsx/esm/api');
  return `const { workerData } = require('node:worker_threads');\n${failed}\nimport(${JSON.stringify(api)}).then((m) => { m.register(); return import(${JSON.stringify(self)}); }).catch(fail);`;
}
