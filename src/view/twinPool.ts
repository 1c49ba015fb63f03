/**
 * The page's pool of twin workers for a calibration: when the calibrating worker asks for it
 * ('twin-pool': its first run was long enough to pay for more workers), the page starts that many
 * twin workers, joins each to the calibrating worker by a MessageChannel ('twin-serve' with one
 * end to the pool worker, 'twin-ports' with the other ends to the calibrating worker), and from
 * then on the batches' points and residuals travel between workers only (src/worker/twinPorts.ts),
 * never through this thread. The pool is stopped when the calibration ends or is cancelled (a
 * running 600 s run is not waited for). The size: navigator.hardwareConcurrency, at most
 * MAX_TWIN_POOL and the fitted fields. DOM-free: the workers and channels come from factories.
 */
import type { ToWorker, TwinPort } from '../worker/protocol.ts';

/** Pool workers at most (a few: each holds the model and its measured sea). */
export const MAX_TWIN_POOL = 4;

/** The pool a p-parameter fit is offered on a machine of `cores` logical processors (< 2: none). */
export function twinPoolSize(cores: number | undefined, p: number): number {
  const c = typeof cores === 'number' && Number.isFinite(cores) ? Math.floor(cores) : 1;
  return Math.max(1, Math.min(MAX_TWIN_POOL, c, p));
}

/** The part of a Worker the pool uses. */
export interface PoolWorker {
  postMessage(msg: ToWorker, transfer?: Transferable[]): void;
  onerror: ((ev: { message?: string; preventDefault?: () => void }) => void) | null;
  terminate(): void;
}

export class TwinWorkerPool {
  private workers: PoolWorker[] = [];

  constructor(private readonly spawn: () => PoolWorker, private readonly channel: () => { port1: TwinPort; port2: TwinPort }) {}

  get size(): number { return this.workers.length; }

  /**
   * Starts `size` pool workers (stopping any before) and returns the calibrating worker's ends of
   * their channels, to be transferred to it in 'twin-ports'. onError: a pool worker stopped.
   */
  open(size: number, onError: (message: string) => void): TwinPort[] {
    this.close();
    const ends: TwinPort[] = [];
    for (let k = 0; k < size; k++) {
      const w = this.spawn();
      const { port1, port2 } = this.channel();
      w.onerror = (ev) => { ev.preventDefault?.(); onError(`a twin pool worker stopped: ${ev.message || 'unknown error'}`); };
      w.postMessage({ type: 'twin-serve', port: port2 }, [port2 as unknown as Transferable]);
      this.workers.push(w);
      ends.push(port1);
    }
    return ends;
  }

  /** Stops every pool worker (a calibration ended or was cancelled). */
  close(): void {
    for (const w of this.workers) { w.onerror = null; w.terminate(); }
    this.workers = [];
  }
}
