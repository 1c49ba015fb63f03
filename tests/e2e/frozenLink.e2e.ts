/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * Issue 26, item 6, end to end: the link that froze the page (7 kB: a JONSWAP sea of 2,000
 * components, sea.transition_s 600 and 115 Hs changes within 6 s). Every change started a
 * cross-fade over the unfinished ones: 116 layers of 2,000 components in the physics and the drawn
 * sea, the main thread gone for over 10 minutes, Pause not taken in 60 s, 1.3 GB. Now at most
 * MAX_SEA_LAYERS seas live (a change folds into the newest unfinished blend), the drawn sea sums
 * at most MAX_DRAWN_SEA_COMPONENTS, and Pause, Stop and Reset are answered; the latencies are
 * printed (SwiftShader frames on a shared machine: asserted loosely, measured in the report).
 */
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { MAX_SEA_LAYERS } from '../../src/physics/waves/blend.ts';
import { MAX_DRAWN_SEA_COMPONENTS, MAX_DRAWN_SEA_WORK } from '../../src/view/scene.ts';
import { isolatedPage, scenarioHash } from './harness.ts';
import { servedPageAndBrowser } from './fixture.ts';
import { FROZEN_SCENARIO } from './frozenScenario.ts';

const fixture = servedPageAndBrowser();


const waitState = (page: Page, s: string, timeout = 60000) => page.waitForFunction((w) => (window as any).__seakeep?.state().state === w, s, { timeout });

/** Click to the page saying so, measured in the page. */
async function answered(page: Page, action: string, until: string): Promise<number> {
  return page.evaluate(async ([a, u]) => {
    const before = (window as any).__seakeep.state().epoch;
    const t0 = performance.now();
    (document.querySelector(`[data-action="${a}"] button`) as HTMLButtonElement).click();
    for (;;) {
      const s = (window as any).__seakeep.state();
      if (s.state === u && (a !== 'stop' && a !== 'reset' ? true : s.epoch !== before)) return performance.now() - t0;
      await new Promise((r) => setTimeout(r, 1));
    }
  }, [action, until]);
}

describe('the frozen link (issue 26)', () => {
  it('plays with at most 3 seas alive and a bounded drawn sea; Pause, Stop and Reset are answered', async () => {
    const t0 = Date.now();
    const lap = (what: string) => console.log(`[frozen-link] ${what} after ${((Date.now() - t0) / 1000).toFixed(1)} s`);
    const hash = scenarioHash(FROZEN_SCENARIO);
    expect(hash.length).toBeGreaterThan(5000);
    const page = await isolatedPage(fixture.browser.browser);
    await page.goto(`${fixture.server.url}?autoplay=0${hash}`);
    await waitState(page, 'paused');
    lap('loaded');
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
    const pause = await answered(page, 'pause', 'paused');
    await page.evaluate(() => (document.querySelector('[data-action="play"] button') as HTMLButtonElement).click());
    await waitState(page, 'playing');
    await page.waitForTimeout(500);
    const stop = await answered(page, 'stop', 'paused');
    const reset = await answered(page, 'reset', 'paused');
    console.log(`[frozen-link] drawn ${drawn.components} components in ${drawn.layers} layers (stride ${drawn.stride}); Pause answered in ${pause.toFixed(0)} ms, Stop ${stop.toFixed(0)} ms, Reset ${reset.toFixed(0)} ms`);
    // On 27da52b Pause was not taken within 60 s.
    for (const t of [pause, stop, reset]) expect(t).toBeLessThan(5000);
    await page.close();
  }, 240_000);
});
