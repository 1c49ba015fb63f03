/**
 * Entry of the bundled CLI (scripts/cli.mjs builds it into build/cli/seakeep.mjs and runs it):
 * runs main() on the process's arguments. Imported in a worker thread (the RAO pool loads the
 * bundle), it leaves the work to that worker's own entry.
 */
import { isMainThread } from 'node:worker_threads';
import { main } from './main.ts';

if (isMainThread) {
  // A closed pipe (e.g. '| head') is not an error of the simulation.
  process.stdout.on('error', (e: NodeJS.ErrnoException) => { if (e.code === 'EPIPE') process.exit(0); throw e; });
  process.exitCode = main(process.argv.slice(2), {
    stdout: (s) => { process.stdout.write(s); },
    stderr: (s) => { process.stderr.write(s); },
  });
}
