/**
 * Messages every physics worker must have before any other: the uploaded hull (vessel.hull =
 * "uploaded"), which each worker (playback, analyses, exports, the BEM solve) registers for
 * itself. A worker started later gets the latest of each kind first; the running ones get a new
 * one at once (spawnWorker.ts tracks them).
 */
import type { ToWorker } from '../worker/protocol.ts';

const preamble = new Map<string, ToWorker>();
const live = new Set<Worker>();

/** Sends the preamble to a new worker and keeps it for later broadcasts (until it is terminated). */
export function tracked(w: Worker): Worker {
  for (const m of preamble.values()) w.postMessage(m);
  live.add(w);
  const terminate = w.terminate.bind(w);
  w.terminate = () => { live.delete(w); terminate(); };
  return w;
}

/** Sends msg to every running worker and to every later one (replacing the last of its type). */
export function broadcast(msg: ToWorker): void {
  preamble.set(msg.type, msg);
  for (const w of live) w.postMessage(msg);
}
