import { defineConfig } from 'vite';

// base './' so the built site works from any static host and from a sub-path.
export default defineConfig({
  base: './',
  worker: { format: 'es' },
  build: { target: 'es2022', sourcemap: false, chunkSizeWarningLimit: 800 },
});
