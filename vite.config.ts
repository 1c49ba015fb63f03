import { copyFileSync, mkdirSync, readdirSync, readFileSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import { basename, resolve } from 'node:path';
import { marked } from 'marked';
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

const DOC_STYLE = 'body{font:15px/1.5 system-ui,sans-serif;max-width:900px;margin:2em auto;padding:0 1em;color:#0b1d2b}' +
  'table{border-collapse:collapse}th,td{border:1px solid #cdd;padding:2px 6px}code,pre{background:#f2f5f8}pre{padding:6px;overflow-x:auto}img{max-width:100%}';

/** One doc (docs/NAME.md, or README.md as index) as an HTML page; links to .md become .html. */
function docPage(file: string): string {
  const name = basename(file, '.md');
  const md = readFileSync(file, 'utf8').replace(/\]\((?!https?:)([^)#]*?)\.md(#[^)]*)?\)/g, (_m, p: string, h?: string) => `](${basename(p) === 'README' ? 'index' : p.replace(/^docs\//, '')}.html${h ?? ''})`);
  const title = /^#\s+(.+)$/m.exec(md)?.[1] ?? name;
  const nav = '<p><a href="index.html">Seakeep documentation</a> · <a href="../index.html">the app</a></p>';
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1"><title>${title}</title><link rel="stylesheet" href="docs.css"></head><body>${nav}${marked.parse(md, { async: false })}</body></html>\n`;
}

/** docs/NAME.md for a page name ('index' is the README), or null. */
function docSource(page: string): string | null {
  if (page === 'index') return resolve('README.md');
  return /^[a-z0-9-]+$/i.test(page) && readdirSync('docs').includes(`${page}.md`) ? resolve('docs', `${page}.md`) : null;
}

/**
 * The docs as pages next to the site (dist/docs/*.html, with the validation plots), so the page's
 * About box can link them from a server or from disk. Markdown rendered by marked at build time;
 * the dev server renders them on request.
 */
function docsPages(): Plugin {
  return {
    name: 'seakeep-docs-pages',
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        const m = /^\/docs\/([^/?#]+)\.(html|css)(?:[?#].*)?$/.exec(req.url ?? '');
        if (!m) { next(); return; }
        if (m[2] === 'css') { res.setHeader('content-type', 'text/css'); res.end(`${DOC_STYLE}\n`); return; }
        const src = docSource(m[1]);
        if (!src) { next(); return; }
        res.setHeader('content-type', 'text/html; charset=utf-8');
        res.end(docPage(src));
      });
    },
    closeBundle() {
      const out = resolve('dist/docs');
      mkdirSync(resolve(out, 'validation'), { recursive: true });
      for (const f of readdirSync('docs').filter((x) => x.endsWith('.md'))) writeFileSync(resolve(out, `${basename(f, '.md')}.html`), docPage(resolve('docs', f)));
      writeFileSync(resolve(out, 'index.html'), docPage(resolve('README.md')));
      writeFileSync(resolve(out, 'docs.css'), `${DOC_STYLE}\n`);
      for (const f of readdirSync('docs/validation')) copyFileSync(resolve('docs/validation', f), resolve(out, 'validation', f));
    },
  };
}

/**
 * JSON modules (the built-in database, 0.6 MB) as JSON.parse of a string, faster to read than an
 * object literal; only default imports of JSON exist, so no named exports.
 */
const JSON_MODULES = { stringify: true, namedExports: false } as const;

// base './' so the built site works from any static host and from a sub-path.
export default defineConfig(({ mode }) => mode === 'single' ? {
  base: './',
  json: JSON_MODULES,
  // A classic worker: Chromium refuses module workers from blob: URLs on a file:// (opaque) origin.
  worker: { format: 'iife' },
  resolve: { alias: [{ find: /^\.\/spawnWorker\.ts$/, replacement: resolve('src/view/spawnWorker.inline.ts') }] },
  plugins: [viteSingleFile({ removeViteModuleLoader: true }), singlePage()],
  build: { target: 'es2022', sourcemap: false, outDir: SINGLE_TMP, emptyOutDir: true, chunkSizeWarningLimit: 2000 },
} : {
  base: './',
  json: JSON_MODULES,
  worker: { format: 'es' },
  plugins: [docsPages()],
  build: { target: 'es2022', sourcemap: false, chunkSizeWarningLimit: 800 },
});
