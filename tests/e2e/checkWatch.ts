/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * What the page's main thread did while the worker checked a new scenario (src/view/scenarioCheck.ts):
 * an init script records the long tasks (PerformanceObserver 'longtask') and the window in which
 * the page said it was checking, with the progress it showed; `checkWindow` reads them back.
 * Text, not a function: no bundler helper reaches the page.
 */
import type { Page } from 'playwright-core';

/**
 * The longest main-thread task allowed while the worker checks (ms). What runs then is the page's
 * own: progress messages and, woken by a click, a few frames (SwiftShader: 0.1-0.6 s each on a
 * loaded 2-core machine). Before, the validation itself was one task of 1.4-3 s on a quiet
 * machine (9 s at a load of 15), in the page's start-up task or the upload's.
 */
export const LONGEST_TASK_MS = 1000;

/** addInitScript it; set window.__watch.armed = true to start watching (armed at once with `armed`). */
export function checkWatchScript(armed = false): string {
  return `window.__long = [];
new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__long.push({ start: e.startTime, duration: e.duration }); }).observe({ type: 'longtask', buffered: true });
window.__watch = { from: NaN, to: NaN, done: [], armed: ${armed} };
setInterval(() => {
  const c = window.__seakeep?.check(), w = window.__watch;
  if (!c || !w.armed) return;
  if (c.checking && Number.isNaN(w.from)) w.from = performance.now();
  if (c.checking && !w.done.includes(c.done)) w.done.push(c.done);
  if (!c.checking && !Number.isNaN(w.from) && Number.isNaN(w.to)) w.to = performance.now();
}, 10);`;
}

/** The checking window (ms), the progress values seen in it, and the longest task that started in it. */
export function checkWindow(page: Page): Promise<{ window: number; done: number[]; longest: number; tasks: number }> {
  return page.evaluate(() => {
    const w = (window as any).__watch;
    const during = ((window as any).__long as { start: number; duration: number }[]).filter((e) => e.start >= w.from && e.start < w.to);
    return { window: w.to - w.from, done: w.done as number[], longest: Math.max(0, ...during.map((e) => e.duration)), tasks: during.length };
  });
}
