import { defineConfig } from 'vitest/config';

// End-to-end suite (tests/e2e): needs `npm run build` first (npm run test:e2e does it) and
// Chromium at /usr/bin/chromium (or CHROMIUM_PATH).
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.e2e.ts'],
    testTimeout: 90000,
    hookTimeout: 60000,
    pool: 'forks',
    fileParallelism: false,
  },
});
