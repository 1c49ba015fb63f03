import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts', 'src/**/*.test.ts'],
    testTimeout: 60000,
    hookTimeout: 120000,
    pool: 'forks',
    // One module graph per worker, not per file: the files import the same core, and loading it
    // was half of the suite's time. The tests keep no global state between files.
    isolate: false,
  },
});
