/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * End-to-end (issue 22): choose a bundled ship in the Hull folder, compute its hydrodynamics in the
 * page's worker with the progress bar, watch it pitch in head seas on its own database; reload:
 * the cached database is used (no second solve). In the built site under the strict CSP.
 * Screenshots: $SEAKEEP_SHOTS (default: the system temp dir)/seakeep-hull-gunnerus.png (the page
 * while playing) and seakeep-hull-folder.png (the Hull folder with the hydrostatics table).
 */
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { writeFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { cspViolations, scenarioHash, watchedPage } from './harness.ts';
import { boxMesh } from '../../src/physics/hull/box.ts';
import { binaryStl } from '../helpers/stl.ts';
import { servedPageAndBrowser } from './fixture.ts';

const fixture = servedPageAndBrowser();

const state = (page: Page) => page.evaluate(() => (window as any).__seakeep.state());
const hull = (page: Page) => page.evaluate(() => (window as any).__seakeep.hull_panel()) as Promise<{ cacheHits: number; solves: number; inUse: string | null; solving: boolean; progress: number | null; status: string; state: string }>;
const act = (page: Page, name: string) => page.evaluate((n) => (document.querySelector(`[data-action="${n}"] button`) as HTMLButtonElement).click(), name);

async function set(page: Page, path: string, value: string): Promise<void> {
  await page.evaluate(([p, v]) => {
    const root = document.querySelector(`[data-path="${p}"]`)!;
    const select = root.querySelector('select');
    if (select) { select.value = v; select.dispatchEvent(new Event('change', { bubbles: true })); return; }
    const input = root.querySelector('input') as HTMLInputElement;
    if (input.type === 'checkbox') { if (String(input.checked) !== v) input.click(); return; }
    input.value = v;
    input.dispatchEvent(new Event('input', { bubbles: true }));
    input.dispatchEvent(new Event('change', { bubbles: true }));
    input.dispatchEvent(new Event('blur'));
  }, [path, value]);
}

describe('any hull in the page', () => {
  it('Gunnerus: computed in the worker with a progress bar, pitches in head seas on its own database; after a reload the cached database is used', async () => {
    const T0 = Date.now();
    const mark = (what: string) => console.log(`${what}: ${((Date.now() - T0) / 1000).toFixed(1)} s`);
    const { page, errors } = await watchedPage(fixture.browser.context);
    await page.goto(`${fixture.server.url}?autoplay=0&fps=4${scenarioHash(presetScenario('head-sea'))}`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 20000 });
    await page.evaluate(() => (document.querySelector('[data-folder="hull"] > .lil-title') as HTMLElement).click());
    mark('loaded');

    // Choose the bundled Gunnerus: the loading that floats it at its design draft comes with it.
    await set(page, 'vessel.hull', 'gunnerus');
    await page.waitForFunction(() => (window as any).__seakeep.running().vessel.hull === 'gunnerus' && (window as any).__seakeep.state().state === 'paused', null, { timeout: 20000 });
    const table = await page.locator('#hull-hydrostatics').textContent();
    expect(table).toMatch(/displacement/);
    expect(await page.locator('#hull-info').textContent()).toMatch(/Gunnerus/);
    // Without its own database the run says it uses the equivalent box's closed form.
    expect((await page.evaluate(() => (window as any).__seakeep.log())).join(' ')).toMatch(/compute its hydrodynamics/i);
    mark('gunnerus chosen');

    // Cancel: a fine solve started and stopped at once; nothing stored, the run as it was.
    await set(page, 'ui.bemResolution', 'fine');
    await act(page, 'compute-hydro');
    await page.waitForFunction(() => /Solving: \d+ of \d+/.test((window as any).__seakeep.hull_panel().status), null, { timeout: 60000, polling: 50 });
    await act(page, 'cancel-hydro');
    const cancelled = await hull(page);
    expect(cancelled.state).toBe('cancelled');
    expect(cancelled.solving).toBe(false);
    expect(cancelled.progress).toBeNull();
    expect(cancelled.inUse).toBeNull();
    mark('cancelled');

    // Compute, coarse: the progress bar shows and moves, then the run restarts on the database.
    await set(page, 'ui.bemResolution', 'coarse');
    await act(page, 'compute-hydro');
    await page.waitForFunction(() => { const p = document.getElementById('bem-progress') as HTMLProgressElement; return !p.hidden && p.value > 0; }, null, { timeout: 60000, polling: 50 });
    const seen = await hull(page);
    expect(seen.solving).toBe(true);
    expect(seen.status).toMatch(/Solving: \d+ of \d+ frequencies/);
    await page.waitForFunction(() => (window as any).__seakeep.hull_panel().state === 'done', null, { timeout: 240000, polling: 200 });
    mark('solved');
    expect(await page.evaluate(() => (document.getElementById('bem-progress') as HTMLProgressElement).hidden)).toBe(true);
    await page.waitForFunction(() => /seakeep-bem\.nc/.test(document.getElementById('hydro-summary')?.textContent ?? ''), null, { timeout: 30000 });
    await page.waitForFunction(() => (window as any).__seakeep.state().state === 'paused', null, { timeout: 20000 });
    const h = await hull(page);
    expect(h.solves).toBe(1);
    expect(h.inUse).toMatch(/^gunnerus-coarse-seakeep-bem\.nc$/);

    // Head seas: play at 5x to 60 s; the ship pitches with the wave period.
    await page.evaluate(() => (document.querySelector('[data-path="ui.speed"] select') as HTMLSelectElement).value);
    await set(page, 'ui.speed', '5');
    await act(page, 'play');
    await page.waitForFunction(() => (window as any).__seakeep.state().t > 45, null, { timeout: 120000, polling: 250 });
    await act(page, 'pause');
    mark('played');
    const pitch = await page.evaluate(() => (window as any).__seakeep.plotted('pitch_deg')) as { t: number[]; y: number[] } | null;
    expect(pitch).not.toBeNull();
    const late = pitch!.y.filter((_, i) => pitch!.t[i] > 25);
    const range = Math.max(...late) - Math.min(...late);
    console.log(`pitch range after 25 s: ${range.toFixed(3)} deg over ${late.length} points`);
    expect(range).toBeGreaterThan(0.5);
    const dir = process.env.SEAKEEP_SHOTS ?? tmpdir();
    writeFileSync(join(dir, 'seakeep-hull-gunnerus.png'), await page.screenshot());
    await page.evaluate(() => document.querySelector('[data-folder="hull"]')!.scrollIntoView());
    writeFileSync(join(dir, 'seakeep-hull-folder.png'), await page.locator('[data-folder="hull"]').screenshot());

    // The analysis view plots the solved hull's A, B and excitation.
    await page.evaluate(() => (document.querySelector('[data-folder="analysis"] > .lil-title') as HTMLElement).click());
    await page.evaluate(() => (document.querySelector('[data-action="plot-hydro"] button') as HTMLButtonElement).click());
    await page.waitForSelector('#analysis-chart canvas', { timeout: 10000 });
    await page.waitForFunction(() => /gunnerus-coarse-seakeep-bem\.nc/.test(document.getElementById('analysis')?.textContent ?? ''), null, { timeout: 10000 });
    await set(page, 'analysis.hydroPair', 'X pitch, 180 deg');
    await page.waitForFunction(() => /pitch excitation at heading 180/.test(document.getElementById('analysis')?.textContent ?? ''), null, { timeout: 10000 });
    writeFileSync(join(dir, 'seakeep-hull-excitation.png'), await page.locator('#analysis').screenshot());
    await set(page, 'analysis.hydroPair', 'heave-heave');
    await page.waitForFunction(() => /heave-heave: A and B/.test(document.getElementById('analysis')?.textContent ?? ''), null, { timeout: 10000 });
    writeFileSync(join(dir, 'seakeep-hull-AB.png'), await page.locator('#analysis').screenshot());

    // Reload: the same scenario, the database from the cache (no solve).
    await page.reload();
    await page.waitForFunction(() => (window as any).__seakeep?.hull_panel().inUse !== null, null, { timeout: 30000, polling: 100 });
    await page.waitForFunction(() => /seakeep-bem\.nc/.test(document.getElementById('hydro-summary')?.textContent ?? ''), null, { timeout: 30000 });
    const after = await hull(page);
    expect(after.solves).toBe(0);
    expect(after.cacheHits).toBe(1);
    expect(after.status).toMatch(/cached/);
    expect((await state(page)).failure).toBeNull();
    mark('reloaded');
    expect(await cspViolations(page)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('an uploaded STL becomes the hull (a bad one is refused, naming the problem), and comes back after a reload', async () => {
    const { page, errors } = await watchedPage(fixture.browser.context);
    await page.goto(`${fixture.server.url}?autoplay=0&fps=4${scenarioHash(presetScenario('free-heave'))}`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 20000 });
    await page.evaluate(() => (document.querySelector('[data-folder="hull"] > .lil-title') as HTMLElement).click());
    const dir = process.env.SEAKEEP_SHOTS ?? tmpdir();
    const upload = async (path: string) => {
      const chooser = page.waitForEvent('filechooser');
      await act(page, 'upload-hull');
      await (await chooser).setFiles(path);
    };
    // Not watertight: the last triangle left out.
    const good = binaryStl(boxMesh({ length: 36, breadth: 10, depth: 5 }, 2), 0);
    const bad = good.slice(0, good.length - 50);
    new DataView(bad.buffer).setUint32(80, (bad.length - 84) / 50, true);
    writeFileSync(join(dir, 'seakeep-open.stl'), bad);
    await upload(join(dir, 'seakeep-open.stl'));
    await page.waitForFunction(() => /Hull refused: seakeep-open\.stl: .*not watertight/.test(document.body.textContent ?? ''), null, { timeout: 20000 });
    expect((await page.evaluate(() => (window as any).__seakeep.running())).vessel.hull).toBe('box');

    writeFileSync(join(dir, 'seakeep-pontoon.stl'), good);
    await upload(join(dir, 'seakeep-pontoon.stl'));
    await page.waitForFunction(() => (window as any).__seakeep.running().vessel.hull === 'uploaded' && (window as any).__seakeep.state().state === 'paused', null, { timeout: 20000 });
    expect(await page.locator('#hull-info').textContent()).toMatch(/seakeep-pontoon\.stl/);
    const st = await state(page);
    expect(st.failure).toBeNull();

    await page.reload();
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 20000 });
    expect((await page.evaluate(() => (window as any).__seakeep.running())).vessel.hull).toBe('uploaded');
    expect(await page.locator('#hull-info').textContent()).toMatch(/seakeep-pontoon\.stl/);
    expect(await cspViolations(page)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });
});
