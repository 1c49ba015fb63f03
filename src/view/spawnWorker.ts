/**
 * Starts a physics worker (playback, export and analysis each use their own instance). The site
 * build loads it as a separate module file; the single-file build (`vite build --mode single`)
 * swaps this module for spawnWorker.inline.ts, which carries the worker inside the page. Each
 * gets the preamble messages first (workerPreamble.ts: the uploaded hull).
 */
import { tracked } from './workerPreamble.ts';

export function spawnSimWorker(): Worker {
  return tracked(new Worker(new URL('../worker/worker.ts', import.meta.url), { type: 'module' }));
}
