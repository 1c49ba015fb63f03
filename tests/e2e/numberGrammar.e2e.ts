/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * Issue 26, item 7: the page's number fields take the whole text with the CLI's number grammar
 * (parseDecimal). lil-gui read a prefix ('0x1' as 0, '1,5' as 1, '0.7abc' as 0.7) and the page
 * applied it live; now such a text changes nothing and the field says why, and a plain decimal
 * still applies.
 */
import { describe, expect, it } from 'vitest';
import { isolatedPage, scenarioHash, typeIntoField } from './harness.ts';
import { servedPageAndBrowser } from './fixture.ts';

const fixture = servedPageAndBrowser();

describe('number fields', () => {
  it('refuse a prefix (hex, comma, trailing junk) with a message, and take a plain decimal', async () => {
    const page = await isolatedPage(fixture.browser.browser);
    await page.goto(`${fixture.server.url}?autoplay=0&fps=2${scenarioHash({ sea: { type: 'regular', regular: { amplitude_m: 0.5 } } })}`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 60000 });
    const path = 'sea.regular.amplitude_m';
    const value = () => page.evaluate(() => (window as any).__seakeep.scenario().sea.regular.amplitude_m);
    const error = () => page.evaluate((p) => (document.querySelector(`[data-path="${p}"]`)!.nextElementSibling as HTMLElement).textContent, path);
    for (const text of ['0x1', '1,5', '0.7abc']) {
      await typeIntoField(page, path, text);
      expect(await value(), text).toBe(0.5);
      expect(await error(), text).toBe(`${path}: '${text}' is not a number: type a plain decimal such as 0.7 or 8.56e8 (no hex, no commas, nothing after it)`);
    }
    await typeIntoField(page, path, '0.7');
    expect(await value()).toBe(0.7);
    expect(await error()).toBe('');
    await page.close();
  }, 120_000);
});
