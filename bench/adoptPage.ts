/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * `npx tsx bench/adoptPage.ts [DIST] [ROUNDS]` (after `npm run build`): what adopting the heavy
 * frozen link's scenario (tests/e2e/frozenScenario.ts: 2,000 components, 115 events, a 7 kB link)
 * costs the page's main thread, in headless Chromium under SwiftShader, by each entrance: the link
 * (a navigation), the saved scenario (a navigation with it in localStorage) and Upload scenario
 * JSON (a click, the file chosen). Printed per round, from the navigation's start (or the file's
 * choice): the longest main-thread task and the sum of tasks over 50 ms (PerformanceObserver
 * 'longtask', buffered), 'checking' shown in the status bar, the first frame drawn (before the run:
 * the sky and a calm sea), the run loaded (state paused) and its first frame. Measurements, not a
 * test: tests/e2e/adoptCheck.e2e.ts asserts the bound.
 */
import type { Page } from 'playwright-core';
import { closeBrowser, DIST, isolatedPage, launch, scenarioHash, serveDist } from '../tests/e2e/harness.ts';
import { FROZEN_SCENARIO } from '../tests/e2e/frozenScenario.ts';
import { STORAGE_KEY } from '../src/view/share.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';

const dist = process.argv[2] ?? DIST;
const rounds = Number(process.argv[3] ?? 2);

interface Round { entrance: string; longestTask: number; blocked: number; tasks: number; firstView: number; firstFrame: number; run: number; checking: number }

// Scripts as text: tsx wraps named functions in a __name() helper the page does not have.
const OBSERVE = `window.__long = [];
new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__long.push({ start: e.startTime, duration: e.duration }); }).observe({ type: 'longtask', buffered: true });`;

async function measure(page: Page, from: () => Promise<number>, entrance: string): Promise<Round> {
  const t0 = await from();
  await page.waitForFunction(() => (window as any).__adoptRun !== undefined, null, { timeout: 120000, polling: 20 });
  // A task in flight is reported once it ends: let the page settle a little.
  await page.waitForTimeout(300);
  return page.evaluate(([start, name]) => {
    const w = window as any;
    const s = w.__seakeep.state();
    const long = (w.__long as { start: number; duration: number }[]).filter((e) => e.start + e.duration >= start);
    const run = w.__adoptRun ?? NaN;
    return {
      entrance: name, tasks: long.length,
      longestTask: Math.max(0, ...long.map((e) => e.duration)),
      blocked: long.reduce((a, e) => a + e.duration - 50, 0),
      firstView: (s.firstViewMs ?? s.firstFrameMs ?? NaN) - start, firstFrame: (s.firstFrameMs ?? NaN) - start, run: run - start,
      checking: (w.__checkingAt ?? NaN) - start,
    };
  }, [t0, entrance] as const);
}

/** Records when the run was loaded and when the page first said it was checking (status data-state). */
const WATCH = `setInterval(() => {
  const w = window, s = w.__seakeep?.state();
  if (!w.__armed) return;
  if (w.__adoptRun === undefined && s && s.epoch !== w.__epoch0 && (s.state === 'paused' || s.state === 'playing')) w.__adoptRun = performance.now();
  if (w.__checkingAt === undefined && document.getElementById('status')?.dataset.state === 'checking') w.__checkingAt = performance.now();
}, 5);
document.addEventListener('DOMContentLoaded', () => { window.__armed = true; });`;

const server = await serveDist(dist);
const launched = await launch();
const hash = scenarioHash(FROZEN_SCENARIO);
const text = JSON.stringify(FROZEN_SCENARIO);
const out: Round[] = [];
try {
  for (let r = 0; r < rounds; r++) {
    {
      const page = await isolatedPage(launched.browser);
      await page.addInitScript(OBSERVE);
      await page.addInitScript(WATCH);
      out.push(await measure(page, async () => { await page.goto(`${server.url}?autoplay=0${hash}`, { waitUntil: 'commit' }); return 0; }, 'link'));
      await page.close();
    }
    {
      // The page's own start-up, for reference: a light link (the free-roll preset).
      const page = await isolatedPage(launched.browser);
      await page.addInitScript(OBSERVE);
      await page.addInitScript(WATCH);
      out.push(await measure(page, async () => { await page.goto(`${server.url}?autoplay=0${scenarioHash(presetScenario('free-roll'))}`, { waitUntil: 'commit' }); return 0; }, 'light'));
      await page.close();
    }
    {
      const origin = new URL(server.url).origin;
      const page = await isolatedPage(launched.browser, { origin, localStorage: { [STORAGE_KEY]: text } });
      await page.addInitScript(OBSERVE);
      await page.addInitScript(WATCH);
      out.push(await measure(page, async () => { await page.goto(`${server.url}?autoplay=0`, { waitUntil: 'commit' }); return 0; }, 'storage'));
      await page.close();
    }
    {
      const page = await isolatedPage(launched.browser);
      await page.addInitScript(OBSERVE);
      await page.addInitScript(WATCH);
      await page.goto(`${server.url}?autoplay=0`);
      await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 60000 });
      await page.waitForTimeout(500);
      const [chooser] = await Promise.all([
        page.waitForEvent('filechooser'),
        page.evaluate(() => (document.querySelector('[data-action="upload-scenario"] button') as HTMLButtonElement).click()),
      ]);
      await page.evaluate(`window.__epoch0 = window.__seakeep.state().epoch; window.__adoptRun = undefined; window.__checkingAt = undefined; window.__t0 = performance.now(); window.__armed = true;`);
      await chooser.setFiles({ name: 'frozen.json', mimeType: 'application/json', buffer: Buffer.from(text) });
      const t0 = await page.evaluate(() => (window as any).__t0 as number);
      out.push({ ...await measure(page, async () => t0, 'upload'), firstFrame: NaN, firstView: NaN });
      await page.close();
    }
  }
} finally {
  await launched.close();
  await closeBrowser();
  await server.close();
}
const f = (x: number) => (Number.isFinite(x) ? x.toFixed(0).padStart(6) : '     -');
console.log(`entrance  longest-task-ms  blocked-ms(>50)  tasks  checking-shown-ms  first-frame-ms  run-loaded-ms  run-first-frame-ms   (${dist})`);
for (const r of out) console.log(`${r.entrance.padEnd(9)} ${f(r.longestTask)}           ${f(r.blocked)}           ${String(r.tasks).padStart(4)}   ${f(r.checking)}             ${f(r.firstView)}          ${f(r.run)}         ${f(r.firstFrame)}`);
