import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';

// End-to-end suite (tests/e2e): needs `npm run build` first (npm run test:e2e does it) and
// Chromium at /usr/bin/chromium (or CHROMIUM_PATH).
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.e2e.ts'],
    setupFiles: ['tests/e2e/setup.ts'],
    testTimeout: 90000,
    hookTimeout: 60000,
    pool: 'forks',
    // The files run side by side, each in its own process with its own Chromium and server: most
    // of their time is playback in wall-clock time (waiting), not CPU.
    fileParallelism: true,
    maxWorkers: Math.max(5, availableParallelism()),
  },
});
