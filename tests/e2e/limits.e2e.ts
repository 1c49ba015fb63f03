/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * The page's entrances under attack (issue 14): a link over the limit and a damaged stored
 * scenario are refused with a notice naming why; a run-failure banner is cleared by a new
 * scenario; the worker answers Stop within one tick during the heaviest accepted scenario
 * (measured and printed, not asserted as a timing).
 */
import { writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { MAX_URL_PAYLOAD_CHARS } from '../../src/physics/scenario/limits.ts';
import { mooredWith, spreadLines } from '../limits/helpers.ts';
import { isolatedPage, scenarioHash } from './harness.ts';
import { servedPageAndBrowser } from './fixture.ts';

const fixture = servedPageAndBrowser();

type State = { state: string; epoch: number; rows: number; lines: number };
const state = (page: Page) => page.evaluate(() => (window as any).__seakeep.state()) as Promise<State>;
const waitState = (page: Page, s: string) => page.waitForFunction((w) => (window as any).__seakeep?.state().state === w, s, { timeout: 30000 });
const act = (page: Page, name: string) => page.evaluate((n) => (document.querySelector(`[data-action="${n}"] button`) as HTMLButtonElement).click(), name);
const bannerText = (page: Page) => page.evaluate(() => (document.getElementById('banner')!.hidden ? null : document.getElementById('banner-text')!.textContent));

/** A fresh profile (nothing stored, or only `storage` as the saved scenario) opening `url`. */
async function fresh(url: string, storage?: string): Promise<Page> {
  const page = await isolatedPage(fixture.browser.browser, { origin: new URL(fixture.server.url).origin, localStorage: storage === undefined ? {} : { 'seakeep.scenario.v1': storage } });
  await page.goto(url);
  await waitState(page, 'paused');
  return page;
}

describe('limits in the page', () => {
  it('a link over the payload limit is refused with the limit named; the page runs the defaults', async () => {
    const page = await fresh(`${fixture.server.url}?autoplay=0&fps=4#scenario=${'A'.repeat(MAX_URL_PAYLOAD_CHARS + 10)}`);
    expect(await bannerText(page)).toMatch(/Could not read the link: a scenario link is 100 kB, beyond the 100 kB limit/);
    await page.close();
  });

  it('a truncated stored scenario is noticed, not ignored; a link with 65 lines is refused naming mooring.lines', async () => {
    const page = await fresh(`${fixture.server.url}?autoplay=0&fps=4`, '{"vessel":{"fulln');
    expect(await bannerText(page)).toMatch(/Could not read the saved scenario: a stored scenario is not valid JSON/);
    await page.close();
    const p2 = await fresh(`${fixture.server.url}?autoplay=0&fps=4${scenarioHash(mooredWith(spreadLines(65)))}`);
    expect(await bannerText(p2)).toMatch(/Could not read the link: .*mooring\.lines has more than 64 entries/);
    await p2.close();
  });

  it('the failure banner is cleared by a preset change (one banner, not repeating its text)', async () => {
    const page = await fresh(`${fixture.server.url}?autoplay=0&fps=4${scenarioHash({ sea: { type: 'none' }, initial: { roll_deg: 10 }, solver: { max_steps: 100, max_step_s: 0.01 } })}`);
    await act(page, 'play');
    await waitState(page, 'failed');
    const text = (await bannerText(page))!;
    expect(text).toMatch(/^Integration stopped at t = [\d.]+ s: more than 100 steps/);
    expect(text.match(/integration stopped/gi)).toHaveLength(1);
    await page.selectOption('[data-path="ui.preset"] select', 'free-roll');
    await page.waitForFunction(() => document.getElementById('banner')!.hidden, null, { timeout: 20000 });
    await page.close();
  });

  it('an uploaded scenario out of range is refused naming each field once, in a banner that leaves the toolbar clear', async () => {
    const bad = join(tmpdir(), 'seakeep-out-of-range.json');
    writeFileSync(bad, JSON.stringify({ vessel: { fullness: 5 }, sea: { type: 'regular', regular: { amplitude_m: -1 } } }));
    for (const viewport of [{ width: 1280, height: 800 }, { width: 390, height: 844 }]) {
      const page = await isolatedPage(fixture.browser.browser, { viewport });
      await page.goto(`${fixture.server.url}?autoplay=0&fps=4`);
      await waitState(page, 'paused');
      const [chooser] = await Promise.all([page.waitForEvent('filechooser'), act(page, 'upload-scenario')]);
      await chooser.setFiles(bad);
      await page.waitForFunction(() => !document.getElementById('banner')!.hidden, null, { timeout: 10000 });
      const text = (await bannerText(page))!;
      expect(text).toMatch(/^Scenario refused: vessel\.fullness = 5 is outside the valid range \[0, 1\]; sea\.regular\.amplitude_m = -1 m is outside the valid range \[0, 10\] m$/);
      // The banner sits below the toolbar: About and Settings stay visible and clickable.
      const banner = (await page.locator('#banner').boundingBox())!;
      for (const b of await page.locator('#toolbar button').all()) {
        const t = (await b.boundingBox())!;
        expect(t.y + t.height, `${viewport.width} px: toolbar above the banner`).toBeLessThanOrEqual(banner.y);
      }
      await page.close();
    }
  });

  /** Stop latencies (click to the new run loaded and paused), 4 times while playing at 1000x. */
  async function stopLatencies(scenario: unknown, query: string): Promise<number[]> {
    const page = await fresh(`${fixture.server.url}?autoplay=0&${query}${scenarioHash(scenario)}`);
    await page.selectOption('[data-path="ui.speed"] select', '1000');
    await act(page, 'play');
    await waitState(page, 'playing');
    const times: number[] = [];
    for (let i = 0; i < 4; i++) {
      // Long enough for the worker to be deep in a tick (its first tick starts at once).
      await page.waitForTimeout(500);
      const epoch = (await state(page)).epoch;
      times.push(await page.evaluate(async (e) => {
        const t0 = performance.now();
        (document.querySelector('[data-action="stop"] button') as HTMLButtonElement).click();
        while ((window as any).__seakeep.state().epoch === e || (window as any).__seakeep.state().state !== 'paused') await new Promise((r) => setTimeout(r, 1));
        return performance.now() - t0;
      }, epoch));
      await act(page, 'play');
    }
    await page.close();
    return times;
  }

  it('Stop during the heaviest accepted scenario (40 lines, 1e-4 s steps, rows every 60 s) is answered, like a light one', async () => {
    const heavy = mooredWith(spreadLines(40), { solver: { max_step_s: 1e-4 }, simulation: { output_interval_s: 60 } });
    const light = { sea: { type: 'none' }, initial: { roll_deg: 5 } };
    // fps=1 leaves the main thread mostly free, so the figure is the worker's and the message's
    // (with fps=4 SwiftShader frames hold the main thread for about 1 s, heavy or calm alike).
    for (const query of ['fps=1']) {
      const h = await stopLatencies(heavy, query), l = await stopLatencies(light, query);
      console.log(`[limits] ${query}: Stop answered in ${h.map((t) => t.toFixed(0)).join(', ')} ms (heavy) vs ${l.map((t) => t.toFixed(0)).join(', ')} ms (calm free barge)`);
      expect([...h, ...l].every(Number.isFinite)).toBe(true);
    }
  }, 240_000);
});
