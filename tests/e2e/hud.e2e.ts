/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * End-to-end: the HUD's particulars line follows live changes (draft after a loading change, the
 * sea after a wave change) and names the hydrodynamic model that runs (the built-in BEM database
 * by default, closed-form when chosen or when the loading leaves the database's draft range).
 */
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { typeIntoField, scenarioHash } from './harness.ts';
import { servedPageAndBrowser } from './fixture.ts';

const fixture = servedPageAndBrowser();

const SEA = { sea: { type: 'regular', regular: { amplitude_m: 0.5, period_s: 8 }, direction_deg: 90, ramp_s: 0 }, mooring: { enabled: false } };
const hud = (page: Page) => page.evaluate(() => document.getElementById('particulars')?.textContent ?? '');

async function open(scenario: unknown): Promise<Page> {
  const page = await fixture.browser.context.newPage();
  await page.goto(`${fixture.server.url}?fps=4${scenarioHash(scenario)}`);
  await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'playing', null, { timeout: 30000 });
  return page;
}

const type = typeIntoField;

const liveCount = (page: Page, n: number) => page.waitForFunction((k) => (window as any).__seakeep.state().liveEvents.length >= k, n, { timeout: 20000, polling: 50 });

describe('HUD particulars', () => {
  it('follow live loading and sea changes and name the built-in BEM model', async () => {
    const page = await open(SEA);
    const before = await hud(page);
    expect(before).toMatch(/draft 3\.000 m/);
    expect(before).toMatch(/sea: regular, period 8\.00 s, height 1\.00 m/);
    expect(before).toMatch(/hydro: built-in BEM/);
    await type(page, 'vessel.fullness', '0.3');
    await liveCount(page, 1);
    await page.waitForFunction(() => !/draft 3\.000 m/.test(document.getElementById('particulars')?.textContent ?? ''), null, { timeout: 20000, polling: 100 });
    const draft = Number(/draft ([\d.]+) m/.exec(await hud(page))?.[1]);
    expect(draft).toBeLessThan(3);
    expect(draft).toBeGreaterThan(1.5);
    await type(page, 'sea.regular.period_s', '6');
    await liveCount(page, 2);
    await page.waitForFunction(() => /period 6\.00 s/.test(document.getElementById('particulars')?.textContent ?? ''), null, { timeout: 20000, polling: 100 });
    expect(await hud(page)).toMatch(/hydro: built-in BEM/);
    await page.close();
  });

  it('say closed-form when chosen, and when the loading falls outside the built-in draft range', async () => {
    const chosen = await open({ ...SEA, hydrodynamics: { model: 'closed-form' } });
    expect(await hud(chosen)).toMatch(/hydro: closed-form$/);
    await chosen.close();
    const deep = await open({ ...SEA, vessel: { fullness: 0.75 } });
    expect(await hud(deep)).toMatch(/hydro: closed-form \(draft outside built-in BEM range\)/);
    await deep.close();
  });

  it('a live draft change outside the built-in range is refused under the field (field, value, range); Reset runs it on closed-form and clears the refusal', async () => {
    const page = await open(SEA);
    await type(page, 'vessel.fullness', '0.75');
    const error = page.locator('[data-path="vessel.fullness"] + .sk-error');
    await page.waitForFunction(() => (document.querySelector('[data-path="vessel.fullness"] + .sk-error')?.textContent ?? '') !== '', null, { timeout: 20000, polling: 100 });
    expect(await error.textContent()).toMatch(/^vessel\.fullness = 0\.75: .*draft of 3\.\d+ m, outside the built-in barge BEM database's 1\.5-3\.5 m.*reset instead/);
    expect(await hud(page)).toMatch(/draft 3\.000 m.*hydro: built-in BEM/);
    // The refused value is not carried into the next live edit: a wave change applies, and the
    // fullness waits for Reset.
    await type(page, 'sea.regular.amplitude_m', '0.8');
    await page.waitForFunction(() => /height 1\.60 m/.test(document.getElementById('particulars')?.textContent ?? ''), null, { timeout: 20000, polling: 100 });
    expect(await hud(page)).toMatch(/draft 3\.000 m/);
    expect(await page.evaluate(() => document.querySelector('[data-path="vessel.fullness"] + .sk-error + .sk-pending-here')?.textContent ?? '')).toMatch(/^Pending: press Reset/);
    await page.evaluate(() => (document.querySelector('[data-action="reset"] button') as HTMLButtonElement).click());
    await page.waitForFunction(() => /hydro: closed-form \(draft outside/.test(document.getElementById('particulars')?.textContent ?? ''), null, { timeout: 20000, polling: 100 });
    expect(await error.textContent()).toBe('');
    await page.close();
  });
});
