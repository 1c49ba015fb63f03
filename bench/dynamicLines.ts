/**
 * Issue 23's bench (one call from bench/run.ts; also `npx tsx bench/dynamicLines.ts [--quick]`):
 *   1. the cost of a dynamic line per simulated second: the wave-mooring-dynamic preset (four
 *      lines of 20 segments, the barge free in its wave) against the same spread as catenaries
 *      (wave-mooring), interleaved rounds, CPU of this process;
 *   2. the spread against MoorDyn 2.7.2 on the same four lines, segments and prescribed barge
 *      motion (surge 1.5 m, heave 0.4 m, pitch 1 deg at 11 s, no ramp; motion.prescribed with
 *      hold_others here, MoorDyn's coupled points driven through its API at every one of its
 *      steps: scripts/moordyn/references.py spread); ours also at a largest step equal to
 *      MoorDyn's 2 ms (solver.max_step_s). Each code's fairlead tensions (max, min, std over
 *      110-600 s, every line) against its own reference run (ours at a largest step of 2 ms,
 *      MoorDyn RK4 at dtM 0.5 ms), the CPU of the time loop (MoorDyn's own process_time around its loop;
 *      its initial-condition relaxation apart), runs alternated (ours, MoorDyn, ours, ...);
 *   3. the page's frame rate with dynamic lines at 1x (wave-mooring-dynamic beside wave-mooring,
 *      the built page in headless Chromium under SwiftShader, 1280x800), when dist/ is built.
 * The machine is shared: the load average is printed with every figure. Returns Markdown lines.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { cpus, loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { prepareScenario } from '../src/physics/system/run.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';
import { fmt } from './harness.ts';

/* eslint-disable @typescript-eslint/no-explicit-any -- the presets' and MoorDyn's JSON */
const root = fileURLToPath(new URL('..', import.meta.url));
const cpuS = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1e6; };
const median = (xs: number[]) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const range = (xs: number[]) => `${fmt(Math.min(...xs), 3)}-${fmt(Math.max(...xs), 3)}`;
const load = () => loadavg().map((x) => x.toFixed(1)).join(' ');

const WINDOW: [number, number] = [110, 600];
const MOTION = { surge: { amplitude: 1.5, period_s: 11 }, heave: { amplitude: 0.4, period_s: 11 }, pitch: { amplitude: 1, period_s: 11, phase_deg: 90 } };

/** The wave-mooring-dynamic spread on the prescribed barge motion, still water. */
function spreadScenario(duration: number, solver: Record<string, number> = {}): Record<string, unknown> {
  const base = presetScenario('wave-mooring-dynamic') as Record<string, any>;
  return {
    ...base,
    sea: { ...base.sea, regular: { ...base.sea.regular, amplitude_m: 0 } },
    motion: { prescribed: MOTION, hold_others: true },
    simulation: { ...base.simulation, duration_s: duration, output_interval_s: 0.05, start_from_equilibrium: false },
    solver: { ...(base.solver ?? {}), ...solver },
  };
}

interface Series { t: number[]; tension: number[][]; cpu: number; steps: number }

function runOurs(scenario: Record<string, unknown>, duration: number): Series {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error(p.issues.map((i) => `${i.path}: ${i.message}`).join('; '));
  const sim = p.value.built.simulation;
  // MoorDyn's line order (references.py spread_geometry): the corners (+,+), (+,-), (-,-), (-,+).
  const cols = ['bow_starboard', 'bow_port', 'stern_port', 'stern_starboard'].map((k) => sim.channels.indexOf(`${k}_tension_kN`));
  if (cols.some((c) => c < 0)) throw new Error(`no line tension columns in ${sim.channels.join(' ')}`);
  const t: number[] = [], tension: number[][] = cols.map(() => []);
  const c0 = cpuS();
  sim.advance(duration, (row) => { t.push(row[0]); cols.forEach((c, k) => tension[k].push(row[c] * 1000)); });
  const cpu = cpuS() - c0;
  return { t, tension, cpu, steps: (sim as any).stats?.accepted ?? 0 };
}

function runMoorDyn(duration: number, dt: number, scheme: string, segments = 20): Series & { init: number } {
  const dir = mkdtempSync(join(tmpdir(), 'seakeep-md-'));
  try {
    const out = join(dir, 'spread.json');
    const r = spawnSync('python3', ['scripts/moordyn/references.py', 'spread', out, String(duration), String(dt), scheme, String(dt), String(segments)], { cwd: root, encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`MoorDyn spread (${scheme}, ${dt} s): exit ${r.status}: ${r.stderr.slice(-400)}`);
    const j = JSON.parse(readFileSync(out, 'utf8'));
    return { t: j.t_s, tension: j.fairlead_tension_N, cpu: j.cpu_s, init: j.init_cpu_s, steps: Math.round(duration / dt) };
  } finally { rmSync(dir, { recursive: true, force: true }); }
}

function statsOf(s: Series): { max: number; min: number; std: number }[] {
  return s.tension.map((y) => {
    const sel = y.filter((_, i) => s.t[i] >= WINDOW[0] - 1e-9 && s.t[i] <= WINDOW[1] + 1e-9);
    const mean = sel.reduce((a, b) => a + b, 0) / sel.length;
    return { max: Math.max(...sel), min: Math.min(...sel), std: Math.sqrt(sel.reduce((a, b) => a + (b - mean) ** 2, 0) / sel.length) };
  });
}

/** Largest relative difference of max, min and std over the four lines (%). */
function worst(a: Series, ref: Series): number {
  const sa = statsOf(a), sr = statsOf(ref);
  let w = 0;
  sa.forEach((s, k) => { for (const key of ['max', 'min', 'std'] as const) w = Math.max(w, Math.abs(s[key] / sr[k][key] - 1)); });
  return 100 * w;
}

function moordynAvailable(): boolean {
  return spawnSync('python3', ['-c', 'import moordyn'], { encoding: 'utf8' }).status === 0;
}

async function pageFrameRates(quick: boolean): Promise<string[]> {
  if (!existsSync(join(root, 'dist', 'index.html'))) return ['(page: dist/ is not built; `npm run build` first)'];
  const { launch, closeBrowser, serveDist, scenarioHash } = await import('../tests/e2e/harness.ts');
  const site = await serveDist();
  const b = await launch({ width: 1280, height: 800 });
  const out: string[] = [];
  try {
    const fps: Record<string, number[]> = { 'wave-mooring': [], 'wave-mooring-dynamic': [] };
    for (let round = 0; round < (quick ? 1 : 2); round++) {
      for (const preset of Object.keys(fps)) {
        const page = await b.context.newPage();
        await page.goto(`${site.url}?${scenarioHash(presetScenario(preset))}`);
        await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'playing', null, { timeout: 60000, polling: 100 });
        await page.waitForTimeout(6000);
        const s0 = await page.evaluate(() => (window as any).__seakeep.state());
        const t0 = Date.now();
        await page.waitForTimeout(5000);
        const s1 = await page.evaluate(() => (window as any).__seakeep.state());
        fps[preset].push(((s1.frames - s0.frames) * 1000) / (Date.now() - t0));
        out.push(`  ${preset} round ${round + 1}: ${fps[preset].at(-1)!.toFixed(1)} fps, simulated ${(s1.t - s0.t).toFixed(2)} s in ${((Date.now() - t0) / 1000).toFixed(2)} s (speed ${String(s1.speed ?? '1')}x), load ${load()}`);
        await page.close();
      }
    }
    return [
      `Page frame rate at 1x, 1280x800, headless Chromium with SwiftShader (software GL, so the figures are the CPU's): ` +
      `wave-mooring-dynamic ${fmt(median(fps['wave-mooring-dynamic']))} fps against wave-mooring ${fmt(median(fps['wave-mooring']))} fps (medians of alternated runs).`, '', ...out,
    ];
  } finally {
    await b.close();
    await closeBrowser();
    await site.close();
  }
}

export async function dynamicLinesBench(quick = false): Promise<string[]> {
  const md: string[] = [];
  const say = (s = '') => { md.push(s); console.log(s); };
  const rounds = quick ? 1 : 3;
  say('## Dynamic lines (issue 23)');
  say();
  say(`Load average at the start: ${load()} on ${cpus().length} cores (the machine is shared; CPU times, alternated runs).`);
  say();

  // 1. Cost per dynamic line per simulated second.
  const D = quick ? 120 : 600;
  const free = (preset: string) => ({ ...presetScenario(preset), simulation: { ...(presetScenario(preset) as any).simulation, duration_s: D, output_interval_s: 0.05 } });
  const dyn: number[] = [], cat: number[] = [];
  for (let r = 0; r <= rounds; r++) {
    const a = runOurs(free('wave-mooring-dynamic'), D).cpu, b = runOurs(free('wave-mooring'), D).cpu;
    if (r > 0) { dyn.push(a); cat.push(b); } // round 0 warms up
  }
  const perLine = (median(dyn) - median(cat)) / 4 / D;
  say(`Cost of a dynamic line (20 segments, chain), wave-mooring-dynamic vs wave-mooring, ${D} s, ${rounds} rounds: ` +
    `${fmt(median(dyn), 3)} s (${range(dyn)}) vs ${fmt(median(cat), 3)} s (${range(cat)}) CPU: ` +
    `${fmt(perLine * 1000, 3)} ms CPU per line per simulated second (${fmt(1 / perLine, 3)} simulated s per CPU s per line). Load ${load()}.`);
  say();

  // 2. Against MoorDyn on the same spread and motion.
  if (!moordynAvailable()) { say('MoorDyn 2.7.2 is not installed (pip install moordyn==2.7.2): the side-by-side is left out.'); return md; }
  const S = 600;
  // Our reference: the largest step 2 ms (a quarter of the lines' step cap). A tighter rtol is
  // not one: the steps are the stability cap's, not the error control's (the same 73,600 at 1e-10).
  const tight = runOurs(spreadScenario(S, { rtol: 1e-10, atol_m: 1e-10, atol_rad: 1e-10 }), S);
  const refMd = runMoorDyn(S, 0.0005, 'RK4');
  const oursRuns: Series[] = [], oursFixed: Series[] = [], mdRuns: (Series & { init: number })[] = [];
  const mdSettings: [number, string][] = [[0.002, 'RK2'], [0.001, 'RK2'], [0.0005, 'RK2'], [0.002, 'RK4'], [0.001, 'RK4']];
  const mdBy = new Map<string, (Series & { init: number })[]>();
  for (let r = 0; r < rounds; r++) {
    oursRuns.push(runOurs(spreadScenario(S), S));
    oursFixed.push(runOurs(spreadScenario(S, { max_step_s: 0.002 }), S));
    for (const [dt, scheme] of mdSettings) {
      const key = `${scheme} ${dt}`;
      const run = runMoorDyn(S, dt, scheme);
      mdBy.set(key, [...(mdBy.get(key) ?? []), run]);
      mdRuns.push(run);
    }
  }
  const refOurs = oursFixed[0];
  const oursCpu = oursRuns.map((s) => s.cpu);
  const oursErr = worst(oursRuns[0], refOurs);
  say(`The wave-mooring spread, four dynamic lines of 20 segments, on the prescribed barge motion, ${S} s (tension statistics over ${WINDOW[0]}-${WINDOW[1]} s; error: the largest of max, min and std over the four lines against each code's own reference run). Load ${load()}.`);
  say();
  say('| run | steps | CPU s (median, range) | sim s per CPU s | error vs its own reference | vs MoorDyn RK4 0.5 ms |');
  say('|---|---|---|---|---|---|');
  say(`| Seakeep (defaults: Dormand-Prince, rtol 1e-6, line step cap) | ${oursRuns[0].steps} | ${fmt(median(oursCpu), 3)} (${range(oursCpu)}) | ${fmt(S / median(oursCpu), 3)} | ${oursErr.toFixed(3)} % | ${worst(oursRuns[0], refMd).toFixed(2)} % |`);
  const fixedCpu = oursFixed.map((s) => s.cpu);
  say(`| Seakeep, largest step 2 ms (MoorDyn's; our reference) | ${oursFixed[0].steps} | ${fmt(median(fixedCpu), 3)} (${range(fixedCpu)}) | ${fmt(S / median(fixedCpu), 3)} | | ${worst(oursFixed[0], refMd).toFixed(2)} % |`);
  for (const [dt, scheme] of mdSettings) {
    const runs = mdBy.get(`${scheme} ${dt}`)!;
    const cpu = runs.map((s) => s.cpu);
    say(`| MoorDyn ${scheme}, dtM ${dt * 1000} ms | ${runs[0].steps} | ${fmt(median(cpu), 3)} (${range(cpu)}) | ${fmt(S / median(cpu), 3)} | ${worst(runs[0], refMd).toFixed(3)} % | ${worst(runs[0], refMd).toFixed(3)} % |`);
  }
  say(`| (Seakeep, rtol 1e-10) | ${tight.steps} | ${fmt(tight.cpu, 3)} | | ${worst(tight, refOurs).toFixed(3)} % | ${worst(tight, refMd).toFixed(2)} % |`);
  say(`| (MoorDyn RK4, dtM 0.5 ms) | ${refMd.steps} | ${fmt(refMd.cpu, 3)} | | | |`);
  say();
  const wrapper = runMoorDyn(S, 0.002, 'RK2', 1).cpu;
  say(`MoorDyn is driven from Python every step (a coarser coupling step makes the fairlead velocity jump: references.py spread); the same loop on one-segment lines, the wrapper's call and MoorDyn's least work, takes ${fmt(wrapper, 3)} s CPU at 2 ms (${fmt(wrapper / (S / 0.002) * 1e6, 3)} us per call): MoorDyn RK2 at 2 ms less that is ${fmt(median(mdBy.get('RK2 0.002')!.map((r) => r.cpu)) - wrapper, 3)} s.`);
  say();
  say(`MoorDyn's initial-condition relaxation (not in its CPU above): ${fmt(median(mdRuns.map((r) => r.init)), 3)} s CPU; Seakeep's start (static shape and stationary relaxation) is part of the set-up, not timed either. Load at the end ${load()}.`);
  say();
  for (const line of await pageFrameRates(quick)) say(line);
  say();
  return md;
}

if (import.meta.url === `file://${process.argv[1]}`) await dynamicLinesBench(process.argv.includes('--quick'));
