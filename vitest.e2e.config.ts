import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';
import SLOW from './tests/slow-tests.json' with { type: 'json' };

/** The longest browser flows (tests/slow-tests.json): project e2e-slow, run by `npm run test:slow`, not by npm test. */
const SLOW_E2E = Object.keys(SLOW.e2e);

// End-to-end suite (tests/e2e): needs `npm run build` first (npm run test:e2e does it) and
// Chromium at /usr/bin/chromium (or CHROMIUM_PATH). Two projects: e2e (npm test) and e2e-slow
// (npm run test:slow); `vitest run -c vitest.e2e.config.ts` runs both.
export default defineConfig({
  test: {
    // fileCpu.ts first: its afterAll then runs last, after setup.ts has closed (and reaped) Chromium.
    setupFiles: [...(process.env.SEAKEEP_TEST_CPU === '1' ? ['tests/helpers/fileCpu.ts'] : []), 'tests/e2e/setup.ts'],
    testTimeout: 90000,
    hookTimeout: 60000,
    pool: 'forks',
    // One process per worker for the files it runs, not one per file: each file still gets its own
    // Chromium (tests/e2e/setup.ts closes it after the file) and its own server, but the harness
    // and the core it imports load once per worker.
    isolate: false,
    // The files run side by side, each in its own process with its own Chromium and server. A
    // playing page keeps about a third of a core busy (SwiftShader), so two files at a time on a
    // small machine, all five on a large one.
    fileParallelism: true,
    maxWorkers: availableParallelism() >= 8 ? 5 : 2,
    // Within a file, the suites marked describe.concurrent (each test its own page or context)
    // run a few tests at a time on a large machine, one at a time on a small one.
    // SEAKEEP_E2E_CONCURRENCY overrides it.
    maxConcurrency: Number(process.env.SEAKEEP_E2E_CONCURRENCY) || (availableParallelism() >= 8 ? 3 : 1),
    projects: [
      { extends: true, test: { name: 'e2e', include: ['tests/e2e/**/*.e2e.ts'], exclude: SLOW_E2E } },
      { extends: true, test: { name: 'e2e-slow', include: SLOW_E2E } },
    ],
  },
});
