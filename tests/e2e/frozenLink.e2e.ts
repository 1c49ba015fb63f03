/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * Issue 26, item 6, end to end: the link that froze the page (7 kB: a JONSWAP sea of 2,000
 * components, sea.transition_s 600 and 115 Hs changes within 6 s). Every change started a
 * cross-fade over the unfinished ones: 116 layers of 2,000 components in the physics and the drawn
 * sea, the main thread gone for over 10 minutes, Pause not taken in 60 s, 1.3 GB. Now at most
 * MAX_SEA_LAYERS seas live (a change folds into the newest unfinished blend), the drawn sea sums
 * at most MAX_DRAWN_SEA_COMPONENTS, and Pause, Stop and Reset are answered; the latencies are
 * printed and bounded (see TAKEN_MS).
 */
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { MAX_SEA_LAYERS } from '../../src/physics/waves/blend.ts';
import { MAX_DRAWN_SEA_COMPONENTS, MAX_DRAWN_SEA_WORK } from '../../src/view/scene.ts';
import { isolatedPage, scenarioHash } from './harness.ts';
import { servedPageAndBrowser } from './fixture.ts';
import { FROZEN_SCENARIO } from './frozenScenario.ts';
import { checkWatchScript, checkWindow, LONGEST_TASK_MS } from './checkWatch.ts';

const fixture = servedPageAndBrowser();


const waitState = (page: Page, s: string, timeout = 60000) => page.waitForFunction((w) => (window as any).__seakeep?.state().state === w, s, { timeout });

/** What a click cost (ms from the click): the page's state shown, the first frame started after it, the new run loaded and its first frame seen. */
interface Answer { shown: number; frame: number; run: number; runFrame: number; frameMs: number }

/**
 * Clicks a control (a data-action button, or a preset chosen in the panel's select) and measures,
 * in the page from the click: the run state shown in the status bar (#status data-state), the
 * first frame drawn after the click, the new run loaded (a new epoch, for all but Pause) and its
 * first frame; with the longest frame interval among the last frames drawn before the click.
 */
async function answered(page: Page, action: string): Promise<Answer> {
  return page.evaluate(async (a) => {
    const sk = (window as any).__seakeep;
    const at = sk.drawn().map((d: { at: number }) => d.at).slice(-8);
    const gaps = at.slice(1).map((x: number, i: number) => x - at[i]).sort((x: number, y: number) => x - y);
    const frameMs = gaps.length ? gaps[gaps.length - 1] : NaN;
    const status = document.getElementById('status') as HTMLElement;
    const was = sk.state(), wasShown = status.dataset.state;
    let shown = NaN;
    const t0 = performance.now();
    const seen = new MutationObserver(() => { if (Number.isNaN(shown) && status.dataset.state !== wasShown) shown = performance.now() - t0; });
    seen.observe(status, { attributes: true, attributeFilter: ['data-state'] });
    if (a.startsWith('preset:')) {
      const select = document.querySelector('[data-path="ui.preset"] select') as HTMLSelectElement;
      select.value = a.slice(7);
      select.dispatchEvent(new Event('change', { bubbles: true }));
    } else {
      (document.querySelector(`[data-action="${a}"] button`) as HTMLButtonElement).click();
    }
    let frame = NaN, run = NaN, runFrame = NaN, runFrames = 0;
    while (performance.now() - t0 < 60000) {
      const s = sk.state();
      if (Number.isNaN(frame) && s.frames > was.frames) frame = performance.now() - t0;
      if (Number.isNaN(run) && (a === 'pause' ? s.state === 'paused' : s.epoch !== was.epoch && (s.state === 'paused' || s.state === 'playing'))) { run = performance.now() - t0; runFrames = s.frames; }
      if (!Number.isNaN(run) && s.frames > runFrames) { runFrame = performance.now() - t0; if (!Number.isNaN(frame)) break; }
      await new Promise((r) => setTimeout(r, 1));
    }
    seen.disconnect();
    // The first frame's start (its animation-frame time), not when this loop saw it: a frame's
    // SwiftShader work blocks the main thread for most of an interval after its draw call (0.3-0.5
    // s per frame here), so the loop above sees a frame only when that work ends.
    const first = sk.drawn().find((d: { at: number }) => d.at >= t0);
    if (first) frame = first.at - t0;
    return { shown, frame, run, runFrame, frameMs };
  }, action);
}

/**
 * Issue 26, item 6: Pause, Stop, Reset and a new scenario taken within 100 ms. The click's state
 * is shown at once (in the click's own task), and the first frame after it starts within 100 ms
 * plus the frame in flight when the click came (its GPU work cannot be cancelled), at most the
 * longest of the last seven frame intervals before the click. The start is the frame's own
 * animation-frame time: until 2026-12-24 it was when a polling loop saw the frame, which is after
 * that frame's SwiftShader work (most of an interval), and the bound was two intervals, a
 * measure of the renderer that missed once at 506 against 480 ms on a quiet machine. Under
 * SwiftShader on a loaded 2-core machine a frame of any sea takes 0.3-0.6 s (the default JONSWAP
 * preset's as much as this link's, since the drawn sea sums at most MAX_DRAWN_SEA_COMPONENTS per
 * vertex); on a GPU two intervals are 33 ms. The new run (the worker's rebuild of the model, off
 * the main thread) is printed and bounded loosely.
 */
const TAKEN_MS = 100;

describe('the frozen link (issue 26)', () => {
  it('plays with at most 3 seas alive and a bounded drawn sea; Pause, Stop and Reset are answered', async () => {
    const t0 = Date.now();
    const lap = (what: string) => console.log(`[frozen-link] ${what} after ${((Date.now() - t0) / 1000).toFixed(1)} s`);
    const hash = scenarioHash(FROZEN_SCENARIO);
    expect(hash.length).toBeGreaterThan(5000);
    const page = await isolatedPage(fixture.browser.browser);
    await page.addInitScript(checkWatchScript(true));
    await page.goto(`${fixture.server.url}?autoplay=0${hash}`);
    await waitState(page, 'paused');
    lap('loaded');
    // The link's scenario was checked in the worker (1.4-9 s on the page's main thread before):
    // the page said so, heard its progress, and no task of its own held the main thread meanwhile.
    const checked = await checkWindow(page);
    console.log(`[frozen-link] checked in the worker for ${checked.window.toFixed(0)} ms; longest main-thread task meanwhile ${checked.longest.toFixed(0)} ms; progress seen ${checked.done.length} times`);
    expect(Math.max(...checked.done)).toBe(115);
    expect(checked.longest).toBeLessThan(LONGEST_TASK_MS);
    await page.evaluate(() => (document.querySelector('[data-action="play"] button') as HTMLButtonElement).click());
    await waitState(page, 'playing');
    lap('playing');
    // Past the 115 changes (t = 6 s), playing at 1x.
    await page.waitForFunction(() => (window as any).__seakeep.state().t > 6.5, null, { timeout: 120000, polling: 200 });
    lap('t > 6.5 s');
    const drawn = await page.evaluate(() => (window as any).__seakeep.seaDrawn());
    expect(drawn.layers).toBeLessThanOrEqual(MAX_SEA_LAYERS);
    expect(drawn.components).toBeLessThanOrEqual(MAX_DRAWN_SEA_COMPONENTS);
    expect(drawn.components * drawn.vertices).toBeLessThanOrEqual(MAX_DRAWN_SEA_WORK);
    const results: [string, Answer][] = [];
    for (const action of ['pause', 'stop', 'reset', 'preset:free-roll']) {
      if (action !== 'reset') {
        await page.evaluate(() => (document.querySelector('[data-action="play"] button') as HTMLButtonElement).click());
        await waitState(page, 'playing');
        await page.waitForTimeout(1500);
      }
      results.push([action, await answered(page, action)]);
      // The new scenario came from the panel: back to the link's run for the next round.
      if (action.startsWith('preset:')) break;
    }
    for (const [action, r] of results) {
      console.log(`[frozen-link] ${action}: shown ${r.shown.toFixed(1)} ms, first frame started after ${r.frame.toFixed(0)} ms (longest frame interval before ${r.frameMs.toFixed(0)} ms), new run ${r.run.toFixed(0)} ms, its first frame ${r.runFrame.toFixed(0)} ms`);
    }
    console.log(`[frozen-link] drawn ${drawn.components} components in ${drawn.layers} layers (stride ${drawn.stride})`);
    for (const [, r] of results) {
      expect(r.shown).toBeLessThan(TAKEN_MS);
      expect(r.frame).toBeLessThan(TAKEN_MS + r.frameMs);
      // On 27da52b Pause was not taken within 60 s.
      expect(r.run).toBeLessThan(5000);
      expect(r.runFrame).toBeLessThan(5000 + 2 * r.frameMs);
    }
    await page.close();
  }, 240_000);
});
