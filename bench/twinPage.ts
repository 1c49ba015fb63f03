/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * The page's calibration, its pool of twin workers against one worker (issue 21): the shipped
 * examples loaded in one click, applied and calibrated in headless Chromium (the built site), in
 * interleaved rounds, each mode in a fresh page: `pool` (navigator.hardwareConcurrency as it is,
 * the pool of twinPoolSize workers) and `one worker` (hardwareConcurrency set to 1 before the
 * page loads: the calibrating worker runs every point). Wall time from the Calibrate click to the
 * result, the runs, the pool's runs per worker, and whether the fitted values are the same bits in
 * both modes. Printed (measurements, not tests). On a loaded machine the kernel shares the CPU
 * between sessions, not threads: a pool cannot gain there, and the wall time says little.
 * `npm run build && npx tsx bench/twinPage.ts [--rounds N] [--decay-only]`.
 */
import { readFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import type { Page } from 'playwright-core';
import { closeBrowser, launch, serveDist } from '../tests/e2e/harness.ts';

const act = (page: Page, name: string) => page.evaluate((n) => (document.querySelector(`[data-action="${n}"] button`) as HTMLButtonElement).click(), name);
const twin = (page: Page) => page.evaluate(() => (window as any).__seakeep.twin());

const EXAMPLES = [
  { name: 'decay (roll-decay.csv: b44, b44 quadratic, r44)', action: 'twin-exampleDecay', fits: 'damping.b44_N_m_s, damping.b44_quadratic_N_m_s2, vessel.r44_m' },
  { name: 'waves (wave-response.csv, 600 s: KG, roll damping ratio, b44 quadratic)', action: 'twin-exampleWaves', fits: 'vessel.kg_m, damping.roll_damping_ratio, damping.b44_quadratic_N_m_s2' },
];

interface Round { wall: number; runs: number; pool: number; used: boolean; byWorker: number[]; values: Record<string, number> }

async function calibrateOnce(url: string, context: Awaited<ReturnType<typeof launch>>['context'], ex: typeof EXAMPLES[number], serial: boolean): Promise<Round> {
  const page = await context.newPage();
  // As text: a function here would be transformed by tsx (helper names the page does not have).
  if (serial) await page.addInitScript({ content: 'Object.defineProperty(Navigator.prototype, "hardwareConcurrency", { get: () => 1, configurable: true });' });
  await page.goto(`${url}?autoplay=0`);
  await page.waitForFunction(() => ['playing', 'paused'].includes((window as any).__seakeep?.state().state), null, { timeout: 60000 });
  await page.evaluate(() => (document.querySelector('[data-folder="twin"] > .lil-title') as HTMLElement).click());
  await act(page, ex.action);
  await page.waitForFunction(() => (window as any).__seakeep.twin().record !== null, null, { timeout: 60000 });
  await act(page, 'twin-apply');
  await page.waitForFunction(() => { const t = (window as any).__seakeep.twin(); return t.comparison !== null && t.running === null; }, null, { timeout: 300000 });
  await page.evaluate((f) => {
    const input = document.querySelector('[data-path="twin.fits"] input') as HTMLInputElement;
    input.value = f; input.dispatchEvent(new Event('input', { bubbles: true })); input.dispatchEvent(new Event('change', { bubbles: true }));
  }, ex.fits);
  const t0 = performance.now();
  await act(page, 'twin-calibrate');
  await page.waitForFunction(() => (window as any).__seakeep.twin().calibration !== null, null, { timeout: 600000, polling: 50 });
  const wall = (performance.now() - t0) / 1000;
  const d = await twin(page);
  await page.close();
  if (d.error) throw new Error(d.error);
  return {
    wall, runs: d.calibration.runs, pool: d.pool.size, used: d.pool.used, byWorker: d.pool.runsByWorker,
    values: Object.fromEntries(Object.entries(d.calibration.parameters as Record<string, { value: number }>).map(([p, v]) => [p, v.value])),
  };
}

const median = (v: number[]) => { const s = [...v].sort((a, b) => a - b); const m = s.length >> 1; return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]); };
const arg = (name: string) => { const i = process.argv.indexOf(name); return i >= 0 ? process.argv[i + 1] : undefined; };

const rounds = Number(arg('--rounds') ?? 3);
const examples = process.argv.includes('--decay-only') ? EXAMPLES.slice(0, 1) : EXAMPLES;
const site = await serveDist();
const browser = await launch();
const up = readFileSync('/proc/uptime', 'utf8').split(' ')[0];
console.log(`${cpus().length} cores, load average ${loadavg().map((l) => l.toFixed(1)).join(' ')} at the start, up ${(Number(up) / 3600).toFixed(2)} h`);
console.log('| calibration | mode | wall s, median (rounds) | runs | pool used (runs per worker) | same bits |');
console.log('|---|---|---|---|---|---|');
try {
  for (const ex of examples) {
    const pool: Round[] = [], one: Round[] = [];
    for (let k = 0; k < rounds; k++) {
      pool.push(await calibrateOnce(site.url, browser.context, ex, false));
      one.push(await calibrateOnce(site.url, browser.context, ex, true));
    }
    const same = [...pool, ...one].every((r) => Object.entries(r.values).every(([p, v]) => Object.is(v, pool[0].values[p])));
    for (const [mode, r] of [['pool', pool], ['one worker', one]] as const) {
      console.log(`| ${ex.name} | ${mode} | ${median(r.map((x) => x.wall)).toFixed(2)} (${r.map((x) => x.wall.toFixed(2)).join(', ')}) | ${r[0].runs} | ${r.map((x) => (x.used ? `${x.pool} (${x.byWorker.join(' + ')})` : 'no')).join(', ')} | ${same ? 'yes' : 'NO'} |`);
    }
  }
} finally {
  console.log(`load average ${loadavg().map((l) => l.toFixed(1)).join(' ')} at the end`);
  await browser.close();
  await site.close();
  await closeBrowser();
}
