/**
 * Imported first by the CLI's entry (bin.ts), so that it runs before the CLI's other modules: a
 * `sweep run` starts its worker threads now, and their start overlaps this thread's (pool.ts).
 */
import { isMainThread } from 'node:worker_threads';
import { startEarly } from './pool.ts';

if (isMainThread) startEarly(process.argv.slice(2), import.meta.url);
