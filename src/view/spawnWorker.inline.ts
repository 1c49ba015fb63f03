/** The single-file build's worker: bundled into the page and started from a blob URL (works from file://). */
import { tracked } from './workerPreamble.ts';
import SimWorker from '../worker/worker.ts?worker&inline';

export function spawnSimWorker(): Worker {
  return tracked(new SimWorker());
}
