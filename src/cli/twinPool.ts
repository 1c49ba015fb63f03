/**
 * Worker threads that evaluate a calibration's points in parallel (the columns of a Jacobian):
 * each worker prepares the twin from the same scenario once (twin/twin.ts prepareTwin), then runs
 * the points it is given and answers with their residual vectors. Every point is one deterministic
 * run, so the results do not depend on which thread ran it: the fit is the same bits with any
 * number of workers, and the same as the page's (one run after another in its worker).
 * Synchronous for the caller: it blocks on Atomics.wait and collects replies with
 * receiveMessageOnPort, as the RAO pool does (analysisCommands.ts).
 */
import { isMainThread, MessageChannel, receiveMessageOnPort, Worker, workerData, type MessagePort } from 'node:worker_threads';
import { evaluatePoint, type EvaluationContext } from '../physics/twin/calibrate.ts';
import { prepareTwin, type TwinSetup } from '../physics/twin/twin.ts';
import { loadHydroOption } from './hydroCommands.ts';

interface TwinWorkerSetup {
  readonly seakeepTwinWorker: true;
  readonly context: EvaluationContext;
  readonly hydro: string | null;
  readonly port: MessagePort;
  readonly counter: SharedArrayBuffer;
}

type Reply = { index: number; residual: Float64Array | null } | { fatal: string };

/** The worker's boot script: the tsx loader first when this file runs as TypeScript (tests), else the bundle itself. */
function workerBoot(): string {
  const self = import.meta.url;
  const fail = `const fail = (e) => { workerData.port.postMessage({ fatal: String(e && e.stack || e) }); const c = new Int32Array(workerData.counter); Atomics.add(c, 0, 1); Atomics.notify(c, 0); };`;
  if (!/\.ts$/.test(self)) {
    return `const { workerData } = require('node:worker_threads');\n${fail}\nimport(${JSON.stringify(self)}).catch(fail);`;
  }
  const api = import.meta.resolve('tsx/esm/api');
  return `const { workerData } = require('node:worker_threads');\n${fail}\nimport(${JSON.stringify(api)}).then((m) => { m.register(); return import(${JSON.stringify(self)}); }).catch(fail);`;
}

if (!isMainThread && (workerData as TwinWorkerSetup | null)?.seakeepTwinWorker) {
  const setup = workerData as TwinWorkerSetup;
  const counter = new Int32Array(setup.counter);
  const post = (m: Reply, transfer: ArrayBuffer[] = []) => { setup.port.postMessage(m, transfer); Atomics.add(counter, 0, 1); Atomics.notify(counter, 0); };
  let twin: TwinSetup | null = null;
  try {
    const prepared = prepareTwin(setup.context.scenario, { hydro: setup.hydro ? loadHydroOption(setup.hydro) : null });
    if (!prepared.ok) throw new Error(prepared.issues.map((i) => i.message).join('; '));
    twin = prepared.value;
  } catch (e) {
    post({ fatal: String((e as Error).stack ?? e) });
  }
  let context = setup.context;
  setup.port.on('message', (job: { index: number; x: Float64Array; context?: EvaluationContext } | null) => {
    if (job === null || !twin) { setup.port.close(); return; }
    try {
      if (job.context) {
        // Another context of the calibration (after the slow state's runs, the fit's points): its twin.
        const prepared = prepareTwin(job.context.scenario, { hydro: setup.hydro ? loadHydroOption(setup.hydro) : null });
        if (!prepared.ok) throw new Error(prepared.issues.map((i) => i.message).join('; '));
        twin = prepared.value;
        context = job.context;
      }
      const residual = evaluatePoint(twin, context, job.x);
      post({ index: job.index, residual }, residual ? [residual.buffer as ArrayBuffer] : []);
    } catch (e) {
      post({ fatal: String((e as Error).stack ?? e) });
    }
  });
}

/** A pool of `jobs` worker threads for one calibration (its contexts: a wave record's slow-state runs, then the fit's points). */
export class TwinPool {
  private readonly counter = new Int32Array(new SharedArrayBuffer(4));
  private readonly workers: { worker: Worker; port: MessagePort; context: EvaluationContext }[] = [];
  private seen = 0;

  constructor(context: EvaluationContext, jobs: number, hydro: string | null) {
    for (let j = 0; j < jobs; j++) {
      const { port1, port2 } = new MessageChannel();
      const setup: TwinWorkerSetup = { seakeepTwinWorker: true, context, hydro, port: port2, counter: this.counter.buffer as SharedArrayBuffer };
      const worker = new Worker(workerBoot(), { eval: true, workerData: setup, transferList: [port2] });
      this.workers.push({ worker, port: port1, context });
    }
  }

  get size(): number { return this.workers.length; }

  /**
   * Residuals at the points, in order (blocking; `stop` is looked at every 20 ms and, when true,
   * ends the wait early with null for the points not done). With `here`, the calling thread runs
   * a point itself while every worker is busy, but only the batch's odd ones out: k mod W of k
   * points on W workers (on W cores, the pool's size). A 3-point Jacobian on 2 workers is then 3
   * runs at once (1.5 run times, not 2 and then 1 while a core idles); a 4-point step (its trial
   * point and the 3 columns at it) 2 rounds on the workers alone (2 run times: with the calling
   * thread as well, 3 runs would share the 2 cores for 1.5 and the fourth then run alone for 1).
   * A point is a deterministic run, so who runs it changes no bit. `context`: the batch's, when it
   * is not the one the pool was made with (sent to each worker once, with its first point of it).
   */
  evaluate(points: readonly Float64Array[], stop: () => boolean = () => false, here?: (x: Float64Array) => Float64Array | null, context?: EvaluationContext): (Float64Array | null)[] {
    const out: (Float64Array | null)[] = new Array(points.length).fill(null);
    let next = 0, done = 0;
    let mine = here ? points.length % Math.max(1, this.workers.length) : 0;
    const idle = [...this.workers];
    const dispatch = () => {
      while (idle.length > 0 && next < points.length) {
        const w = idle.shift()!;
        const change = context !== undefined && context !== w.context;
        if (change) w.context = context;
        w.port.postMessage(change ? { index: next, x: points[next], context } : { index: next, x: points[next] });
        next++;
      }
    };
    dispatch();
    while (done < points.length && !stop()) {
      if (here && mine > 0 && next < points.length) {
        mine--;
        const k = next++;
        out[k] = here(points[k]);
        done++;
      }
      Atomics.wait(this.counter, 0, this.seen, 20);
      this.seen = Atomics.load(this.counter, 0);
      for (const w of this.workers) {
        for (let m = receiveMessageOnPort(w.port); m; m = receiveMessageOnPort(w.port)) {
          const reply = m.message as Reply;
          if ('fatal' in reply) throw new Error(`calibration worker failed: ${reply.fatal}`);
          out[reply.index] = reply.residual;
          done++;
          idle.push(w);
        }
      }
      dispatch();
    }
    return out;
  }

  close(): void {
    for (const w of this.workers) { w.port.postMessage(null); w.port.close(); void w.worker.terminate(); }
    this.workers.length = 0;
  }
}
