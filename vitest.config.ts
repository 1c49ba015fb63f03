import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';

const ALLOCATION = 'tests/core/allocation.test.ts';

export default defineConfig({
  test: {
    testTimeout: 60000,
    hookTimeout: 120000,
    pool: 'forks',
    // Vitest's default (one worker fewer than the cores) leaves a 2-core machine running the files
    // one at a time; the slow files are CPU-bound or wait on child processes, so use every core.
    maxWorkers: Math.max(2, availableParallelism()),
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          include: ['tests/**/*.test.ts', 'src/**/*.test.ts'],
          exclude: [ALLOCATION],
          // One module graph per worker, not per file: the files import the same core, and
          // loading it was half of the suite's time. The tests keep no global state between files.
          isolate: false,
        },
      },
      {
        extends: true,
        test: {
          name: 'allocation',
          include: [ALLOCATION],
          // A module graph of its own: type feedback left by other files (shared graph) can
          // deoptimise the hot loop and make it allocate, which says nothing about the step.
          isolate: true,
          // TurboFan compiles on the main thread when a function gets hot, not in a background
          // thread that a loaded (or CPU-stolen) machine may not run for seconds: until the
          // optimised code is installed, the unoptimised code boxes doubles, and a CI run once
          // measured 3 kB/step in 7 cases that measure 0 (the window retries were not enough).
          execArgv: ['--no-concurrent-recompilation'],
        },
      },
    ],
  },
});
