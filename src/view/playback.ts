/**
 * The worker link and the playback clock. `SimLink` owns the physics worker (start, restart,
 * post, crash reporting); `PlaybackClock` turns wall time into displayed simulated time
 * (anchor + elapsed x speed), held back to the newest row received.
 */
import type { FromWorker, ToWorker } from '../worker/protocol.ts';
import { spawnSimWorker } from './spawnWorker.ts';

export class SimLink {
  private worker: Worker | null = null;

  constructor(
    private readonly onMessage: (msg: FromWorker) => void,
    private readonly onCrash: (message: string) => void,
    private readonly perf: boolean,
  ) {}

  /** Starts a fresh worker (terminating any previous one). */
  start(): void {
    this.worker?.terminate();
    const w = spawnSimWorker();
    w.onmessage = (e: MessageEvent<FromWorker>) => {
      if (!this.perf) { this.onMessage(e.data); return; }
      const t0 = performance.now();
      this.onMessage(e.data);
      performance.measure('sk-message', { start: t0, end: performance.now() });
    };
    w.onerror = (e) => {
      e.preventDefault();
      this.onCrash(`The physics worker stopped: ${e.message || 'unknown error'}`);
    };
    w.onmessageerror = () => this.onCrash('A message from the physics worker could not be read.');
    this.worker = w;
  }

  get alive(): boolean { return this.worker !== null; }

  terminate(): void {
    this.worker?.terminate();
    this.worker = null;
  }

  post(msg: ToWorker, transfer: Transferable[] = []): void {
    this.worker?.postMessage(msg, transfer);
  }

  /** Hands a 'rows' batch back to the worker once read (transferred), for its next post. */
  recycle(data: Float64Array): void {
    if (data.byteLength > 0) this.post({ type: 'recycle', data }, [data.buffer]);
  }
}

export class PlaybackClock {
  speed = 1;
  private anchorSim = 0;
  private anchorWall = 0;

  /** Restarts the clock at simulated time t, wall time now. */
  anchor(t: number, now: number): void {
    this.anchorSim = t;
    this.anchorWall = now;
  }

  /** Simulated time at wall time `now`, never past `lastRow` (then the clock re-anchors there). */
  time(now: number, lastRow: number): number {
    let t = this.anchorSim + ((now - this.anchorWall) / 1000) * this.speed;
    if (t > lastRow) {
      t = lastRow;
      this.anchor(t, now);
    }
    return t;
  }
}
