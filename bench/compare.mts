/**
 * Another checkout against this one, in one process, interleaved (a measurement, not a test):
 * 600 s runs of the presets, both models, with CSV text (the bench's "x CSV" column, what
 * `npm run simulate` does), CPU time, medians of ROUNDS rounds, and the paired speed ratio.
 * Comparing in one run is what makes a before/after fair on a machine whose speed drifts with
 * its load (20-50 % between bench runs on the shared 2-core machine).
 *   git worktree add /tmp/base REV && ln -s "$PWD/node_modules" /tmp/base/
 *   npx tsx bench/compare.mts /tmp/base [ROUNDS]
 */
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const other = process.argv[2];
if (!other) throw new Error('usage: npx tsx bench/compare.mts OTHER_CHECKOUT [ROUNDS]');
const trees = { before: resolve(other), now: resolve(fileURLToPath(new URL('..', import.meta.url))) } as const;
// eslint-disable-next-line @typescript-eslint/no-explicit-any -- two versions of the same modules
const mods: Record<string, any> = {};
for (const [k, d] of Object.entries(trees)) mods[k] = { run: await import(existsSync(`${d}/src/physics/system/run.ts`) ? `${d}/src/physics/system/run.ts` : `${d}/src/physics/run.ts`), presets: await import(`${d}/src/physics/scenario/presets.ts`) };
const cpu = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };
const cases: [string, string][] = [];
for (const m of ['bem', 'closed-form']) for (const p of ['free-roll', 'wave-mooring', 'jonswap']) cases.push([p, m]);
function job(k: string, preset: string, model: string): number {
  const M = mods[k];
  const r = M.run.prepareScenario({ ...M.presets.presetScenario(preset), hydrodynamics: { model } });
  if (!r.ok) throw new Error('prep');
  const t0 = cpu();
  M.run.runCsv(r.value, 'bench', (chunk: string) => { bytes += chunk.length; }, { duration: 600, writeRows: (b: Uint8Array) => { bytes += b.length; } });
  return cpu() - t0;
}
let bytes = 0;
const times: Record<string, number[]> = {};
for (const [p, m] of cases) for (const k of Object.keys(trees)) job(k, p, m);
const ROUNDS = Number(process.argv[3] ?? 7);
for (let r = 0; r < ROUNDS; r++) for (const [p, m] of cases) for (const k of Object.keys(trees)) (times[`${p}|${m}|${k}`] ??= []).push(job(k, p, m));
const med = (x: number[]) => [...x].sort((a, b) => a - b)[x.length >> 1];
console.log('| preset, model | before: sim s per CPU s (ms) | now (ms) | now / before speed |');
console.log('|---|---|---|---|');
for (const [p, m] of cases) {
  const b = times[`${p}|${m}|before`], n = times[`${p}|${m}|now`];
  const ratio = med(b.map((x, i) => x / n[i]));
  console.log(`| ${p}, ${m} | ${(600 / med(b) * 1000).toFixed(0)} (${med(b).toFixed(1)}) | ${(600 / med(n) * 1000).toFixed(0)} (${med(n).toFixed(1)}) | ${ratio.toFixed(2)}x |`);
}
console.log(`(${(bytes / 1e6).toFixed(0)} MB of CSV written in all)`);
