/**
 * Issue 22's bench (one call from bench/run.ts; also `npx tsx bench/bem.ts [--quick]` alone):
 *   1. Seakeep's BEM solver against Capytaine 3.0.0 on the same panels, frequencies and headings
 *      (the reference cases of scripts/bem/referenceCases.ts: the box barge and the Gunnerus with
 *      their lids, 18 frequencies 0.3-2.0 rad/s and infinity, 5 headings, deep and finite depth),
 *      each solve in a process of its own, Seakeep and Capytaine interleaved round by round:
 *      solve wall and CPU time, and the process's peak memory (and what it held before the
 *      solve); Capytaine on one thread (OMP_NUM_THREADS=1, n_jobs=1) as Seakeep, and on two;
 *   2. the page's solve time for a bundled ship (Hull > Compute hydrodynamics, the Gunnerus at
 *      coarse and medium, in headless Chromium on the built site; needs `npm run build`), beside
 *      the same solve in Node.
 * The machine is shared: the load average is printed before and after. Returns its Markdown lines.
 */
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import { fmt } from './harness.ts';

const root = fileURLToPath(new URL('..', import.meta.url));
const load = () => loadavg().map((x) => x.toFixed(1)).join(' ');
const median = (xs: number[]) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const span = (xs: number[]) => `${fmt(Math.min(...xs), 3)}-${fmt(Math.max(...xs), 3)}`;

interface Solve { wall: number; cpu: number; rssBefore: number; peak: number }

const PY = `
import json, os, resource, sys, time
sys.path.insert(0, os.path.join(${JSON.stringify(root)}, 'scripts', 'bem'))
import capytaine_reference as cr
spec = json.load(open(os.path.join(cr.DIR, 'meshes.json')))
case = next(c for c in spec['cases'] if c['name'] == sys.argv[1])
rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
r0 = resource.getrusage(resource.RUSAGE_SELF); c0 = r0.ru_utime + r0.ru_stime
ds, wall = cr.solve(case, spec)
r1 = resource.getrusage(resource.RUSAGE_SELF)
print(json.dumps({'wall': wall, 'cpu': r1.ru_utime + r1.ru_stime - c0, 'rssBefore': rss0, 'peak': r1.ru_maxrss / 1024}))
`;

function seakeep(name: string): Solve {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'bench/bemChild.ts', name], { cwd: root, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`bemChild ${name}: ${r.stderr}`);
  return JSON.parse(r.stdout.trim().split('\n').pop()!) as Solve;
}

function capytaine(name: string, threads: number): Solve | null {
  const r = spawnSync('python3', ['-c', PY, name], { cwd: root, encoding: 'utf8', env: { ...process.env, OMP_NUM_THREADS: String(threads), MKL_NUM_THREADS: String(threads), OPENBLAS_NUM_THREADS: String(threads) } });
  if (r.status !== 0) return null;
  return JSON.parse(r.stdout.trim().split('\n').pop()!) as Solve;
}

/** The page's Compute hydrodynamics on the Gunnerus, coarse and medium: seconds from the click to the result, and the solver's own. */
async function pageSolves(resolutions: readonly string[]): Promise<{ resolution: string; click: number; solver: number; panels: string }[] | string> {
  if (!existsSync(new URL('../dist/index.html', import.meta.url))) return 'dist/ missing: run `npm run build` first';
  const { launch, serveDist, scenarioHash, closeBrowser } = await import('../tests/e2e/harness.ts');
  const { presetScenario } = await import('../src/physics/scenario/presets.ts');
  const { setPath } = await import('../src/physics/scenario/validate.ts');
  const { bundledHull, suggestedLoading } = await import('../src/physics/hull/library.ts');
  const s = presetScenario('head-sea') as Record<string, unknown>;
  setPath(s, 'vessel.hull', 'gunnerus');
  for (const [k, v] of Object.entries(suggestedLoading(bundledHull('gunnerus'), 1025, 9.81))) if (k !== 'draft_m') setPath(s, k, v);
  const server = await serveDist();
  const browser = await launch();
  const out: { resolution: string; click: number; solver: number; panels: string }[] = [];
  try {
    for (const resolution of resolutions) {
      const page = await browser.context.newPage();
      await page.goto(`${server.url}?autoplay=0${scenarioHash(s)}`);
      await page.evaluate(() => indexedDB.deleteDatabase('seakeep-bem'));
      await page.reload();
      // eslint-disable-next-line @typescript-eslint/no-explicit-any
      await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 60000 });
      await page.evaluate((r) => { const e = document.querySelector('[data-path="ui.bemResolution"] select') as HTMLSelectElement; e.value = r; e.dispatchEvent(new Event('change', { bubbles: true })); }, resolution);
      const t0 = Date.now();
      await page.evaluate(() => (document.querySelector('[data-action="compute-hydro"] button') as HTMLButtonElement).click());
      // eslint-disable-next-line @typescript-eslint/no-explicit-any
      await page.waitForFunction(() => ['done', 'failed'].includes((window as any).__seakeep.hull_panel().state), null, { timeout: 900000, polling: 200 });
      const click = (Date.now() - t0) / 1000;
      // eslint-disable-next-line @typescript-eslint/no-explicit-any
      const st = await page.evaluate(() => (window as any).__seakeep.hull_panel()) as { lastSeconds: number; status: string };
      out.push({ resolution, click, solver: st.lastSeconds, panels: /\(([^)]*panels[^)]*)\)/.exec(st.status)?.[1] ?? '' });
      await page.close();
    }
  } finally {
    await browser.close();
    await closeBrowser();
    await server.close();
  }
  return out;
}

/** The same solve in Node (worker/bem.ts's plan), seconds. */
async function nodeSolve(resolution: 'coarse' | 'medium'): Promise<number> {
  const { presetScenario } = await import('../src/physics/scenario/presets.ts');
  const { setPath } = await import('../src/physics/scenario/validate.ts');
  const { bundledHull, suggestedLoading } = await import('../src/physics/hull/library.ts');
  const { validate } = await import('../src/physics/scenario/sections.ts');
  const { environmentOf, particularsOf } = await import('../src/physics/scenario/build.ts');
  const { hullSolvePlan } = await import('../src/physics/bem/hullSolve.ts');
  const { solveHydrodynamics } = await import('../src/physics/bem/dataset.ts');
  const s = presetScenario('head-sea') as Record<string, unknown>;
  setPath(s, 'vessel.hull', 'gunnerus');
  for (const [k, v] of Object.entries(suggestedLoading(bundledHull('gunnerus'), 1025, 9.81))) if (k !== 'draft_m') setPath(s, k, v);
  const v = validate(s);
  if (!v.ok) throw new Error('invalid');
  const env = environmentOf(v.scenario.values);
  const p = particularsOf(v.scenario.values, env);
  if (!p.ok) throw new Error('particulars');
  const t0 = performance.now();
  const steps = solveHydrodynamics(hullSolvePlan(p.value.hull!, env, { resolution, lid: true }).request);
  while (!steps.next().done) { /* solve */ }
  return (performance.now() - t0) / 1000;
}

export async function bemBench(quick = false): Promise<string[]> {
  const md: string[] = [];
  const say = (x = '') => { md.push(x); console.log(x); };
  const rounds = quick ? 1 : 3;
  const cases = quick ? ['box_deep', 'gunnerus_deep'] : ['box_deep', 'gunnerus_deep', 'gunnerus_h20'];
  say('## BEM solver against Capytaine (issue 22)');
  say();
  const loadBefore = load();
  const hasCapytaine = capytaine('box_deep', 1) !== null;
  const results = new Map<string, { s: Solve[]; c1: Solve[]; c2: Solve[] }>();
  for (const c of cases) results.set(c, { s: [], c1: [], c2: [] });
  for (let r = 0; r < rounds; r++) {
    for (const c of cases) {
      const e = results.get(c)!;
      e.s.push(seakeep(c));
      if (hasCapytaine) {
        e.c1.push(capytaine(c, 1)!);
        e.c2.push(capytaine(c, 2)!);
      }
    }
  }
  const loadAfter = load();
  say(`Same panels, frequencies (18, 0.3-2.0 rad/s, and infinity) and headings (0, 45, 90, 135, 180 deg); each solve in its own process, the three interleaved in ${rounds} round(s); medians (min-max). Load average (1, 5, 15 min) ${loadBefore} before, ${loadAfter} after, on ${(await import('node:os')).cpus().length} cores shared with other work.`);
  say();
  if (!hasCapytaine) say('Capytaine 3.0.0 is not installed here (pip install capytaine==3.0.0): Seakeep alone.');
  say('| case | panels | Seakeep wall s (CPU s) | Capytaine 1 thread wall s (CPU s) | Capytaine 2 threads wall s (CPU s) | Seakeep / Capytaine 1 thread (wall) | peak memory MiB: Seakeep / Capytaine (before the solve) |');
  say('|---|---|---|---|---|---|---|');
  const panels: Record<string, string> = { box_deep: '192 + 80 lid', gunnerus_deep: '666 + 132 lid', gunnerus_h20: '666 + 132 lid, 20 m' };
  for (const [c, e] of results) {
    const w = (xs: Solve[]) => xs.length ? `${fmt(median(xs.map((x) => x.wall)), 3)} (${fmt(median(xs.map((x) => x.cpu)), 3)}); ${span(xs.map((x) => x.wall))}` : 'n/a';
    const ratio = e.c1.length ? fmt(median(e.s.map((x) => x.wall)) / median(e.c1.map((x) => x.wall)), 2) : 'n/a';
    const mem = (xs: Solve[]) => xs.length ? `${Math.round(median(xs.map((x) => x.peak)))} (${Math.round(median(xs.map((x) => x.rssBefore)))})` : 'n/a';
    say(`| ${c} | ${panels[c] ?? ''} | ${w(e.s)} | ${w(e.c1)} | ${w(e.c2)} | ${ratio} | ${mem(e.s)} / ${mem(e.c1)} |`);
  }
  say();
  say('Capytaine: cpt.BEMSolver() (Delhommeau, LU), fill_dataset(n_jobs=1), OMP_NUM_THREADS = MKL_NUM_THREADS = OPENBLAS_NUM_THREADS = 1 or 2; Seakeep: one thread (JavaScript), xz and yz symmetry classes, the same lid panels.');
  say();
  const page = await pageSolves(quick ? ['coarse'] : ['coarse', 'medium']);
  say('### The page: Hull > Compute hydrodynamics, R/V Gunnerus (head-sea preset, the suggested loading, 40 m)');
  say();
  if (typeof page === 'string') say(page);
  else {
    say('| resolution | panels | click to result s (Chromium) | solver s (worker) | the same solve in Node s |');
    say('|---|---|---|---|---|');
    for (const p of page) say(`| ${p.resolution} | ${p.panels} | ${fmt(p.click, 3)} | ${fmt(p.solver, 3)} | ${fmt(await nodeSolve(p.resolution as 'coarse' | 'medium'), 3)} |`);
  }
  say();
  say(`Load average after: ${load()}.`);
  say();
  return md;
}

if (import.meta.url === `file://${process.argv[1]}`) void bemBench(process.argv.includes('--quick'));
