import { renameSync, rmSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';

const SINGLE_TMP = 'dist/.single';

/**
 * The single-file page (`vite build --mode single`): worker, script and styles inlined by
 * vite-plugin-singlefile, written as dist/seakeep.html, which opens from file://. Its meta policy
 * allows the inline script and the blob: worker that a page without a server needs.
 */
function singlePage(): Plugin {
  return {
    name: 'seakeep-single-page',
    transformIndexHtml: (html) => html
      .replace("script-src 'self'", "script-src 'self' 'unsafe-inline'")
      .replace("worker-src 'self'", "worker-src 'self' blob: data:"),
    closeBundle() {
      renameSync(resolve(SINGLE_TMP, 'index.html'), resolve('dist/seakeep.html'));
      rmSync(SINGLE_TMP, { recursive: true, force: true });
    },
  };
}

// base './' so the built site works from any static host and from a sub-path.
export default defineConfig(({ mode }) => mode === 'single' ? {
  base: './',
  // A classic worker: Chromium refuses module workers from blob: URLs on a file:// (opaque) origin.
  worker: { format: 'iife' },
  resolve: { alias: [{ find: /^\.\/spawnWorker\.ts$/, replacement: resolve('src/view/spawnWorker.inline.ts') }] },
  plugins: [viteSingleFile({ removeViteModuleLoader: true }), singlePage()],
  build: { target: 'es2022', sourcemap: false, outDir: SINGLE_TMP, emptyOutDir: true, chunkSizeWarningLimit: 2000 },
} : {
  base: './',
  worker: { format: 'es' },
  build: { target: 'es2022', sourcemap: false, chunkSizeWarningLimit: 800 },
});
