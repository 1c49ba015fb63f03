/**
 * Entry of the bundled CLI (scripts/cli.mjs builds it into build/cli/seakeep.mjs and runs it):
 * runs main() on the process's arguments (runAsProcess: exit codes, output errors, signals).
 * Imported in a worker thread (the RAO pool loads the bundle), it leaves the work to that
 * worker's own entry.
 */
import { isMainThread } from 'node:worker_threads';
// First: a sweep's workers start before the rest of the CLI loads (sweep/pool.ts).
import './sweep/earlyStart.ts';
import { runAsProcess } from './main.ts';

if (isMainThread) runAsProcess();
