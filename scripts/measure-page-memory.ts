/**
 * Peak memory of the page (every Chromium process of a fresh profile: browser, renderer, GPU,
 * workers) while it plays the largest accepted mooring (64 explicit lines) at 1000x, sampled every
 * 5 s: resident (RSS, shared pages counted in every process) and proportional (PSS, shared pages
 * split) sizes. `calm` plays the free barge instead, as a baseline. Needs a build and Chromium.
 *   npx tsx scripts/measure-page-memory.ts [SECONDS] [calm]   (default 180)
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { scenarioHash, serveDist } from '../tests/e2e/harness.ts';
import { mooredWith, spreadLines } from '../tests/limits/helpers.ts';

const seconds = Number(process.argv[2] ?? 180);
const calm = process.argv[3] === 'calm';
const profile = mkdtempSync(join(tmpdir(), 'seakeep-memory-'));
const server = await serveDist();
const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium', headless: true, viewport: { width: 1280, height: 800 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-first-run'],
});
/** Resident memory of the processes of this profile (the browser's children inherit its user-data-dir or run under it). */
function memoryMb(): { rss: number; pss: number } {
  const ps = execFileSync('ps', ['-eo', 'pid,ppid,rss,args'], { encoding: 'utf8' }).split('\n').slice(1);
  const rows = ps.map((l) => l.trim().split(/\s+/)).filter((p) => p.length >= 4).map(([pid, ppid, rss, ...args]) => ({ pid, ppid, rss: Number(rss), args: args.join(' ') }));
  const mine = new Set(rows.filter((r) => r.args.includes(profile)).map((r) => r.pid));
  for (let grew = true; grew;) { grew = false; for (const r of rows) if (!mine.has(r.pid) && mine.has(r.ppid)) { mine.add(r.pid); grew = true; } }
  let rss = 0, pss = 0;
  for (const r of rows) {
    if (!mine.has(r.pid)) continue;
    rss += r.rss;
    try { pss += Number(/^Pss:\s+(\d+)/m.exec(readFileSync(`/proc/${r.pid}/smaps_rollup`, 'utf8'))?.[1] ?? 0); } catch { /* gone */ }
  }
  return { rss: rss / 1024, pss: pss / 1024 };
}
try {
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send('Performance.enable');
  await page.goto(`${server.url}?autoplay=0&fps=8${scenarioHash(calm ? { sea: { type: 'none' }, initial: { roll_deg: 5 } } : mooredWith(spreadLines(64), { simulation: { duration_s: 604800 } }))}`);
  await page.waitForFunction(() => (window as unknown as { __seakeep?: { state(): { state: string } } }).__seakeep?.state().state === 'paused', null, { timeout: 60000 });
  await page.selectOption('[data-path="ui.speed"] select', '1000');
  await page.evaluate(() => (document.querySelector('[data-action="play"] button') as HTMLButtonElement).click());
  let peakRss = 0, peakPss = 0, peakHeap = 0;
  const start = Date.now();
  while (Date.now() - start < seconds * 1000) {
    await new Promise((r) => setTimeout(r, 5000));
    const { rss, pss } = memoryMb();
    const metrics = (await cdp.send('Performance.getMetrics')).metrics;
    const heap = (metrics.find((m) => m.name === 'JSHeapTotalSize')?.value ?? 0) / 1e6;
    const s = await page.evaluate(() => (window as unknown as { __seakeep: { state(): { t: number; rows: number } } }).__seakeep.state());
    peakRss = Math.max(peakRss, rss); peakPss = Math.max(peakPss, pss); peakHeap = Math.max(peakHeap, heap);
    console.log(`${((Date.now() - start) / 1000).toFixed(0)} s: t = ${s.t.toFixed(0)} s, ${s.rows} rows, Chromium RSS ${rss.toFixed(0)} MB, PSS ${pss.toFixed(0)} MB, page JS heap ${heap.toFixed(0)} MB`);
  }
  console.log(`peak (${calm ? 'calm free barge' : '64 lines'}, 1000x, ${seconds} s): Chromium RSS ${peakRss.toFixed(0)} MB, PSS ${peakPss.toFixed(0)} MB (all processes of the profile), page JS heap ${peakHeap.toFixed(0)} MB`);
} finally {
  await context.close();
  await server.close();
  rmSync(profile, { recursive: true, force: true });
}
