import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';
import SLOW from './tests/slow-tests.json' with { type: 'json' };

/** Run alone, first, by npm run test:slow (scripts/test.mjs). */
const [ALLOCATION] = Object.keys(SLOW.alone);
/** The inherently slow files (tests/slow-tests.json): project slow, run by `npm run test:slow`, not by npm test. */
const SLOW_UNIT = Object.keys(SLOW.unit);
/** SEAKEEP_TEST_CPU=1: each file's CPU seconds to build/test-reports/cpu.jsonl (tests/helpers/fileCpu.ts). */
const CPU_REPORT = process.env.SEAKEEP_TEST_CPU === '1' ? ['tests/helpers/fileCpu.ts'] : [];

export default defineConfig({
  test: {
    testTimeout: 60000,
    hookTimeout: 120000,
    pool: 'forks',
    setupFiles: CPU_REPORT,
    // Vitest's default (one worker fewer than the cores) leaves a 2-core machine running the files
    // one at a time; the slow files are CPU-bound or wait on child processes, so use every core.
    maxWorkers: Math.max(2, availableParallelism()),
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          include: ['tests/**/*.test.ts', 'src/**/*.test.ts'],
          exclude: [ALLOCATION, ...SLOW_UNIT],
          // One module graph per worker, not per file: the files import the same core, and
          // loading it was half of the suite's time. The tests keep no global state between files.
          isolate: false,
        },
      },
      {
        extends: true,
        test: {
          name: 'slow',
          include: SLOW_UNIT,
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
