/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * End-to-end: Upload hydrodynamic database in the built site under the strict CSP: the summary
 * appears, the run restarts with the database, a bad file is refused without touching the run,
 * and the analysis view plots A and B beside the fitted model. Screenshot:
 * $SEAKEEP_SHOTS (default: the system temp dir)/seakeep-hydro-fit.png.
 */
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { writeFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { cspViolations, decodePng, pixelStats, scenarioHash, watchedPage } from './harness.ts';
import { servedPageAndBrowser } from './fixture.ts';

const fixture = servedPageAndBrowser();

const ref = (name: string) => fileURLToPath(new URL(`../reference/bem/${name}`, import.meta.url));

async function upload(page: Page, files: string[]): Promise<void> {
  const chooser = page.waitForEvent('filechooser');
  await page.evaluate(() => (document.querySelector('[data-action="upload-hydro"] button') as HTMLButtonElement).click());
  await (await chooser).setFiles(files);
}

describe('hydrodynamic database upload', () => {
  it('uploads a Capytaine file: summary shown, run restarted with it, bad file refused, A and B plotted against the fit', async () => {
    // Page errors and CSP violations (this test has never checked the console).
    const { page, errors } = await watchedPage(fixture.browser.context, { console: false });
    await page.goto(`${fixture.server.url}?autoplay=0&fps=4${scenarioHash(presetScenario('free-heave'))}`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 20000 });

    await upload(page, [ref('barge_T3.nc')]);
    await page.waitForFunction(() => document.getElementById('hydro-summary')?.textContent?.includes('barge_T3.nc'), null, { timeout: 30000 });
    const summary = await page.locator('#hydro-summary').textContent();
    expect(summary).toMatch(/omega 0\.1-4 rad\/s \(40\)/);
    expect(summary).toMatch(/A_inf from the file/);
    expect(summary).toMatch(/heave-heave \d+ \(R2 A 0\.99\d*, B 0\.99\d*\)/);
    await page.waitForFunction(() => (window as any).__seakeep.state().state === 'paused', null, { timeout: 20000 });

    // A truncated file is refused with its name; the summary of the accepted one stays.
    const bytes = await import('node:fs').then((fs) => fs.readFileSync(ref('barge_T3.nc')));
    const bad = join(tmpdir(), 'seakeep-truncated.nc');
    writeFileSync(bad, bytes.subarray(0, 4000));
    await upload(page, [bad]);
    await page.waitForFunction(() => /Hydrodynamic database refused: seakeep-truncated\.nc/.test(document.body.textContent ?? ''), null, { timeout: 20000 });
    expect(await page.locator('#hydro-summary').textContent()).toBe(summary);

    // The analysis view: A and B of heave beside the fit.
    await page.evaluate(() => (document.querySelector('[data-folder="analysis"] > .lil-title') as HTMLElement).click());
    await page.evaluate(() => (document.querySelector('[data-action="plot-hydro"] button') as HTMLButtonElement).click());
    await page.waitForSelector('#analysis-chart canvas', { timeout: 10000 });
    const png = await page.locator('#analysis').screenshot();
    writeFileSync(join(process.env.SEAKEEP_SHOTS ?? tmpdir(), 'seakeep-hydro-fit.png'), png);
    expect(pixelStats(decodePng(await page.locator('#analysis-chart canvas').screenshot())).variance).toBeGreaterThan(5);
    expect(await cspViolations(page)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });
});
