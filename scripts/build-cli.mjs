/**
 * Builds the precompiled CLI: src/cli/bin.ts bundled by esbuild into build/cli/seakeep.mjs, with
 * mathjs in its own bundle (build/cli/mathjs.cjs) that is required only when an analysis calls
 * it (eigenmodes, complex solves), so a plain run never loads it. Two worker threads have entry
 * bundles of their own beside it, so a worker does not load and compile the whole 2.8 MB CLI:
 * build/cli/csv-thread.mjs (the CSV rows' text thread, src/cli/csvThread.ts: 18 kB) and
 * build/cli/sweep-worker.mjs (a sweep's worker, src/cli/sweep/run.ts: the physics and Parquet). A stamp file holds a hash of
 * every input (src/, this script, package-lock.json); ensureCliBuilt() rebuilds whenever it
 * differs, so the bundle is never stale. Run directly (npm's prepare) it builds if needed.
 */
import { existsSync, mkdirSync, readdirSync, readFileSync, renameSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const outDir = join(root, 'build', 'cli');
export const CLI_BUNDLE = join(outDir, 'seakeep.mjs');
const STAMP = join(outDir, 'stamp');
/** Worker entries bundled beside the CLI: [source under src/, bundle name]. */
const WORKER_BUNDLES = [[['cli', 'csvThread.ts'], 'csv-thread.mjs'], [['cli', 'sweep', 'run.ts'], 'sweep-worker.mjs']];
/** The inputs' sizes and modification times when the stamp's hash was last confirmed. */
const STAT_STAMP = join(outDir, 'stamp.stat');

function sourceFiles(dir) {
  const out = [];
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    if (e.isDirectory()) out.push(...sourceFiles(p));
    else if (/\.(ts|mts|js|mjs|json)$/.test(e.name)) out.push(p);
  }
  return out;
}

function inputFiles() {
  return [...sourceFiles(join(root, 'src')), fileURLToPath(import.meta.url), join(root, 'package-lock.json')].sort();
}

/** Every input's path, size and modification time (ns): a change of any shows here, at the cost of a stat per file. */
function inputsStat() {
  return inputFiles().map((f) => {
    const s = existsSync(f) ? statSync(f, { bigint: true }) : null;
    return `${relative(root, f)}\0${s ? `${s.size}\0${s.mtimeNs}` : '-'}`;
  }).join('\n');
}

/** Hash of every input of the bundles: paths and contents. */
async function inputsHash() {
  const { createHash } = await import('node:crypto');
  const h = createHash('sha256');
  const files = inputFiles();
  for (const f of files) {
    h.update(relative(root, f)); h.update('\0');
    h.update(existsSync(f) ? readFileSync(f) : ''); h.update('\0');
  }
  return h.digest('hex');
}

// Inside the CLI bundle, `mathjs` is this shim: the real library loads on first use.
const MATHJS_SHIM = `import { createRequire } from 'node:module';
const load = createRequire(import.meta.url);
let m = null;
const math = () => (m ??= load('./mathjs.cjs'));
export const complex = (...a) => math().complex(...a);
export const eigs = (...a) => math().eigs(...a);
export const inv = (...a) => math().inv(...a);
export const lusolve = (...a) => math().lusolve(...a);
`;

async function build(hash) {
  const { build: esbuild } = await import('esbuild');
  // Build into a private folder, then move the files into place: concurrent first uses never
  // see a half-written bundle.
  const tmp = join(root, 'build', `cli-tmp-${process.pid}-${Date.now()}`);
  mkdirSync(tmp, { recursive: true });
  try {
    const common = { bundle: true, platform: 'node', target: 'node20', logLevel: 'warning', legalComments: 'none' };
    const plugins = [{
      name: 'lazy-mathjs',
      setup(b) {
        b.onResolve({ filter: /^mathjs$/ }, () => ({ path: 'mathjs', namespace: 'lazy-mathjs' }));
        b.onLoad({ filter: /.*/, namespace: 'lazy-mathjs' }, () => ({ contents: MATHJS_SHIM, loader: 'js', resolveDir: tmp }));
      },
    }, {
      // The project's JSON (the built-in database: 0.6 MB) as JSON.parse of a string rather than
      // an object literal: V8 reads it faster (33 -> 23 ms for barge.json, measured in Node).
      name: 'json-as-string',
      setup(b) {
        b.onLoad({ filter: /\.json$/ }, (args) => (relative(join(root, 'src'), args.path).startsWith('..') ? undefined : {
          contents: `export default JSON.parse(${JSON.stringify(JSON.stringify(JSON.parse(readFileSync(args.path, 'utf8'))))});`, loader: 'js',
        }));
      },
    }];
    // The CLI, and the workers' own entries (the same plugins: the lazy mathjs shim, the JSON as strings).
    for (const [entry, out] of [[['cli', 'bin.ts'], 'seakeep.mjs'], ...WORKER_BUNDLES]) {
      await esbuild({ ...common, entryPoints: [join(root, 'src', ...entry)], format: 'esm', outfile: join(tmp, out), plugins, external: ['./mathjs.cjs'] });
    }
    await esbuild({ ...common, stdin: { contents: "module.exports = require('mathjs');", resolveDir: root, loader: 'js' }, format: 'cjs', minify: true, outfile: join(tmp, 'mathjs.cjs') });
    writeFileSync(join(tmp, 'stamp'), hash);
    mkdirSync(outDir, { recursive: true });
    // The stamp goes last: a reader that sees the new stamp sees the new bundles.
    for (const f of ['mathjs.cjs', ...WORKER_BUNDLES.map(([, out]) => out), 'seakeep.mjs', 'stamp']) renameSync(join(tmp, f), join(outDir, f));
  } finally {
    rmSync(tmp, { recursive: true, force: true });
  }
}

/**
 * Builds the CLI bundle unless it is current; returns its path. Current: the stamp holds the hash
 * of the inputs. When no input's size or modification time changed since the hash was last
 * confirmed (stamp.stat), the files are not read again: a stat each instead of reading and hashing
 * 2 MB at every `npm run simulate` (some 10-40 ms of a cold process).
 */
export async function ensureCliBuilt() {
  const stat = inputsStat();
  const stamp = existsSync(STAMP) && existsSync(CLI_BUNDLE) && WORKER_BUNDLES.every(([, out]) => existsSync(join(outDir, out))) ? readFileSync(STAMP, 'utf8') : null;
  if (stamp !== null && existsSync(STAT_STAMP) && readFileSync(STAT_STAMP, 'utf8') === `${stamp}\n${stat}`) return CLI_BUNDLE;
  const hash = await inputsHash();
  if (stamp !== hash) await build(hash);
  try { writeFileSync(STAT_STAMP, `${hash}\n${stat}`); } catch { /* a read-only checkout: hash every time */ }
  return CLI_BUNDLE;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  await ensureCliBuilt();
}
