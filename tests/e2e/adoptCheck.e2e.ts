/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * Issue 26: a heavy new scenario is checked in the worker, not on the page's main thread
 * (src/view/scenarioCheck.ts, src/worker/scenarioCheck.ts). The frozen link's scenario (115 timed
 * changes of a 2,000-component sea), uploaded with its last change out of range: the page says
 * "checking" in the click's own task, shows the progress, stays live (its longest main-thread task
 * while the worker checks is bounded: it was the whole validation, 1.4-9 s, before), and the
 * refusal names field, value and range in the banner with the previous scenario untouched. Cancel
 * keeps it too; a refused saved scenario says what runs instead. And the Hull folder's upload
 * refusals: a bad hull file is refused in the page's banner before any worker hears of it.
 * Screenshots: $SEAKEEP_SHOTS (default: the system temp dir)/seakeep-checking.png,
 * seakeep-scenario-refused.png, seakeep-hull-refused.png.
 */
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { STORAGE_KEY } from '../../src/view/share.ts';
import { boxMesh } from '../../src/physics/hull/box.ts';
import { binaryStl } from '../helpers/stl.ts';
import { isolatedPage, scenarioHash } from './harness.ts';
import { servedPageAndBrowser } from './fixture.ts';
import { FROZEN_SCENARIO } from './frozenScenario.ts';
import { checkWatchScript, checkWindow, LONGEST_TASK_MS } from './checkWatch.ts';

const fixture = servedPageAndBrowser();
const SHOTS = process.env.SEAKEEP_SHOTS ?? tmpdir();

const state = (page: Page) => page.evaluate(() => (window as any).__seakeep.state());
const waitState = (page: Page, s: string, timeout = 60000) => page.waitForFunction((w) => (window as any).__seakeep?.state().state === w, s, { timeout });
const act = (page: Page, name: string) => page.evaluate((n) => (document.querySelector(`[data-action="${n}"] button`) as HTMLButtonElement).click(), name);
const bannerText = (page: Page) => page.evaluate(() => (document.getElementById('banner')!.hidden ? null : document.getElementById('banner-text')!.textContent));
const scenarios = (page: Page) => page.evaluate(() => ({ panel: (window as any).__seakeep.scenario(), running: (window as any).__seakeep.running() }));

async function uploadScenario(page: Page, name: string, scenario: unknown): Promise<void> {
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), act(page, 'upload-scenario')]);
  // The status click handler says "checking" in its own task: watched from here.
  await page.evaluate(() => { (window as any).__watch.armed = true; (window as any).__statusSeen = null; const s = document.getElementById('status')!; const t0 = performance.now(); new MutationObserver((_, o) => { if (s.dataset.state === 'checking') { (window as any).__statusSeen = performance.now() - t0; o.disconnect(); } }).observe(s, { attributes: true }); });
  await chooser.setFiles({ name, mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scenario)) });
}

describe('a new scenario is checked in the worker (issue 26)', () => {
  it('the frozen link\'s scenario uploaded with its last change out of range: checking shown with progress, the main thread live, refused naming field, value and range; the previous run untouched; Cancel keeps it too', async () => {
    const page = await isolatedPage(fixture.browser.browser);
    await page.addInitScript(checkWatchScript());
    await page.goto(`${fixture.server.url}?autoplay=0&fps=4${scenarioHash(presetScenario('free-roll'))}`);
    await waitState(page, 'paused');
    const before = await scenarios(page), epoch = (await state(page)).epoch;

    const bad = { ...FROZEN_SCENARIO, events: FROZEN_SCENARIO.events.map((e, k) => (k === 114 ? { ...e, set: { 'sea.irregular.hs_m': 99 } } : e)) };
    await uploadScenario(page, 'frozen-bad.json', bad);
    await page.waitForFunction(() => (window as any).__watch.to > 0, null, { timeout: 180000, polling: 100 });
    const text = (await bannerText(page))!;
    expect(text).toMatch(/^Scenario refused: events\[114\][.a-z_]*: events\[114\] at t_s = [\d.]+: sea\.irregular\.hs_m = 99 m is outside the valid range \(0, 20\] m/);
    await page.screenshot({ path: join(SHOTS, 'seakeep-scenario-refused.png') });
    const seen = { ...await checkWindow(page), status: await page.evaluate(() => (window as any).__statusSeen as number | null) };
    console.log(`[adopt-check] refused after ${seen.window.toFixed(0)} ms of checking in the worker; longest main-thread task meanwhile ${seen.longest.toFixed(0)} ms (${seen.tasks} over 50 ms); progress seen ${seen.done.length} times; 'checking' shown ${seen.status?.toFixed(0)} ms after the file's choice reached the page`);
    // The page heard the worker's progress while it checked (the timed changes, one by one) ...
    expect(seen.done.length).toBeGreaterThan(3);
    expect(Math.max(...seen.done)).toBeGreaterThan(100);
    // ... and no task of its own held the main thread long meanwhile.
    expect(seen.longest).toBeLessThan(LONGEST_TASK_MS);
    // Nothing the user had is lost: the same run, paused where it was, and the same panel.
    const st = await state(page);
    expect(st.epoch).toBe(epoch);
    expect(st.state).toBe('paused');
    expect(await scenarios(page)).toEqual(before);

    // Cancel during the check of the valid scenario: the progress box, then nothing changed.
    await uploadScenario(page, 'frozen.json', FROZEN_SCENARIO);
    await page.waitForFunction(() => { const c = (window as any).__seakeep.check(); return c.boxShown && c.done >= 2; }, null, { timeout: 120000, polling: 50 });
    expect(await page.evaluate(() => document.getElementById('status')!.dataset.state)).toBe('checking');
    expect(await page.textContent('#check-text')).toMatch(/^Checking the uploaded scenario: timed change \d+ of 115 checked/);
    await page.screenshot({ path: join(SHOTS, 'seakeep-checking.png') });
    await page.click('#check-cancel');
    expect(await page.evaluate(() => (window as any).__seakeep.check())).toMatchObject({ checking: false, boxShown: false });
    expect(await page.evaluate(() => document.getElementById('status')!.dataset.state)).toBe('paused');
    await page.waitForTimeout(300);
    expect((await state(page)).epoch).toBe(epoch);
    expect(await scenarios(page)).toEqual(before);
    await page.close();
  }, 240_000);

  it('a refused saved scenario is said in the banner, and the first view runs instead', async () => {
    const page = await isolatedPage(fixture.browser.browser, { origin: new URL(fixture.server.url).origin, localStorage: { [STORAGE_KEY]: JSON.stringify({ vessel: { fullness: 5 } }) } });
    await page.goto(`${fixture.server.url}?autoplay=0&fps=4`);
    await waitState(page, 'paused');
    expect(await bannerText(page)).toBe('The scenario in the saved scenario is invalid and was not loaded: vessel.fullness = 5 is outside the valid range [0, 1]. Running the wave-mooring demo instead (Calm free barge below for the defaults).');
    expect((await scenarios(page)).running.mooring.enabled).toBe(true);
    await page.close();
  });
});

describe('the Hull folder\'s upload refusals', () => {
  it('an empty file, a GDF declaring 2e9 panels and an STL that is not watertight: each refused in the banner naming the file, before any worker; the run untouched', async () => {
    const page = await isolatedPage(fixture.browser.browser);
    // Every message posted to a worker, by type (the hull goes to every worker once accepted).
    await page.addInitScript(`window.__posted = []; const post = Worker.prototype.postMessage; Worker.prototype.postMessage = function (m, t) { window.__posted.push(m && m.type); return post.call(this, m, t); };`);
    await page.goto(`${fixture.server.url}?autoplay=0&fps=4${scenarioHash(presetScenario('free-heave'))}`);
    await waitState(page, 'paused');
    await page.evaluate(() => (document.querySelector('[data-folder="hull"] > .lil-title') as HTMLElement).click());
    const before = await scenarios(page), epoch = (await state(page)).epoch;
    await page.evaluate(() => { (window as any).__posted = []; });
    const good = binaryStl(boxMesh({ length: 36, breadth: 10, depth: 5 }, 2), 0);
    const open = good.slice(0, good.length - 50);
    new DataView(open.buffer).setUint32(80, (open.length - 84) / 50, true);
    const files: [string, Uint8Array, RegExp][] = [
      ['empty.stl', new Uint8Array(0), /^Hull refused: empty\.stl: is empty$/],
      ['bomb.gdf', new TextEncoder().encode('header\n1 9.81\n0 0\n2000000000\n0 0 0\n'), /^Hull refused: bomb\.gdf: .*2000000000/],
      ['open.stl', open, /^Hull refused: open\.stl: .*not watertight/],
    ];
    for (const [name, bytes, message] of files) {
      await page.evaluate(() => { document.getElementById('banner')!.hidden = true; });
      const [chooser] = await Promise.all([page.waitForEvent('filechooser'), act(page, 'upload-hull')]);
      await chooser.setFiles({ name, mimeType: 'application/octet-stream', buffer: Buffer.from(bytes) });
      await page.waitForFunction(() => !document.getElementById('banner')!.hidden, null, { timeout: 20000 });
      expect(await bannerText(page), name).toMatch(message);
    }
    await page.screenshot({ path: join(SHOTS, 'seakeep-hull-refused.png') });
    expect(await page.evaluate(() => (window as any).__posted.filter((t: string) => t === 'hull' || t === 'check').length)).toBe(0);
    expect((await state(page)).epoch).toBe(epoch);
    expect(await scenarios(page)).toEqual(before);
    await page.close();
  });
});
