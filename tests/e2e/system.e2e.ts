/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * End-to-end: systems of bodies in the page (issue 23; docs/app.md "Several bodies"): the
 * side-by-side preset draws both barges, charts each body's motions and the connections' forces,
 * and a click on the second barge or on a hawser of the quay-barge preset opens the probe on it;
 * the dynamic lines of wave-mooring-dynamic are drawn from their nodes (more than two points each),
 * counted in the particulars, charted, and one of them inspected by a click. No page error in any of them.
 */
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { scenarioHash } from './harness.ts';
import { servedPageAndBrowser } from './fixture.ts';

const fixture = servedPageAndBrowser();

async function open(preset: string, seconds: number): Promise<{ page: Page; errors: string[] }> {
  const page = await fixture.browser.context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(`${fixture.server.url}?fps=8${scenarioHash(presetScenario(preset))}`);
  await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'playing', null, { timeout: 45000, polling: 100 });
  await page.waitForFunction((t) => (window as any).__seakeep.state().t >= t, seconds, { timeout: 90000, polling: 100 });
  await page.evaluate(() => (document.querySelector('[data-action="pause"] button') as HTMLButtonElement).click());
  await page.waitForFunction(() => (window as any).__seakeep.state().state === 'paused', null, { timeout: 20000, polling: 50 });
  await page.waitForTimeout(300);
  return { page, errors };
}

async function clickAt(page: Page, kind: 'body' | 'connection', index: number, fraction = 0.5): Promise<string> {
  const at = await page.evaluate(([k, i, f]) => (window as any).__seakeep.systemPoint(k, i, f), [kind, index, fraction] as const);
  expect(at, `${kind} ${index} is on screen`).not.toBeNull();
  await page.mouse.click(at.x, at.y);
  await page.waitForFunction(() => !(document.getElementById('probe') as HTMLElement).hidden, null, { timeout: 10000, polling: 50 });
  return page.evaluate(() => document.getElementById('probe')!.textContent ?? '');
}

describe('systems of bodies in the page', () => {
  it('side-by-side: both barges, charts per body and per connection, a click on barge b inspects it', async () => {
    const { page, errors } = await open('side-by-side', 3);
    const system = await page.evaluate(() => (window as any).__seakeep.system());
    expect(system.bodies.map((b: any) => b.name)).toEqual(['barge a', 'barge b']);
    expect(system.connections.map((c: any) => c.kind)).toEqual(['hawser', 'hawser', 'hawser', 'hawser', 'fender', 'fender']);
    const titles = await page.evaluate(() => [...document.querySelectorAll('.sk-chart')].map((c) => (c as HTMLElement).dataset.chart));
    expect(titles).toEqual(expect.arrayContaining(['translations', 'rotations', 'connections']));
    for (const channel of ['barge_a_y_m', 'barge_b_y_m', 'forward_cross_tension_kN', 'fore_fender_force_kN']) {
      const plotted = await page.evaluate((c) => (window as any).__seakeep.plotted(c), channel);
      expect(plotted?.y.filter((y: number | null) => y !== null).length, channel).toBeGreaterThan(10);
    }
    const text = await clickAt(page, 'body', 1);
    expect(text).toMatch(/Body barge b \(floating\)/);
    expect(text).toMatch(/position NED \(m\)\s+-?[\d.]+ 5\.\d+/);
    expect(errors).toEqual([]);
    await page.close();
  }, 150_000);

  it('quay-barge: a click on a hawser shows its tension and breaking load', async () => {
    const { page, errors } = await open('quay-barge', 3);
    const system = await page.evaluate(() => (window as any).__seakeep.system());
    expect(system.bodies.map((b: any) => b.kind)).toEqual(['floating', 'fixed']);
    // Near the barge: the breast line runs up to a bollard on the quay's top through the quay's
    // edge (a straight line), so its middle is inside the quay's box.
    const text = await clickAt(page, 'connection', 0, 0.04);
    expect(text).toMatch(/Hawser bow breast: barge - quay/);
    expect(text).toMatch(/tension_kN\s+\d/);
    expect(text).toMatch(/breaking load 800 kN/);
    expect(errors).toEqual([]);
    await page.close();
  }, 150_000);

  it('wave-mooring-dynamic: four dynamic lines drawn from their nodes and charted', async () => {
    const { page, errors } = await open('wave-mooring-dynamic', 2);
    const system = await page.evaluate(() => (window as any).__seakeep.system());
    const lines = system.connections.filter((c: any) => c.kind === 'dynamic-line');
    expect(lines).toHaveLength(4);
    for (const l of lines) expect(l.shapePoints).toBe(21);
    // The particulars line counts the dynamic lines with the catenaries (there are none here).
    expect(await page.evaluate(() => document.getElementById('particulars')!.textContent)).toMatch(/lines: 4 /);
    // A click on a dynamic line inspects it: the first of its nodes tried (along each line) that
    // is drawn on the open canvas (not under the panel) and not behind the hull.
    const indices = system.connections.map((c: any, i: number) => (c.kind === 'dynamic-line' ? i : -1)).filter((i: number) => i >= 0);
    let inspected = '';
    search: for (const i of indices) {
      for (const fraction of [0.5, 0.75, 0.9]) {
        const at = await page.evaluate(([k, f]) => {
          const p = (window as any).__seakeep.systemPoint('connection', k, f);
          return p && document.elementFromPoint(p.x, p.y)?.tagName === 'CANVAS' ? p : null;
        }, [i, fraction] as const);
        if (!at) continue;
        await page.mouse.click(at.x, at.y);
        await page.waitForTimeout(200);
        inspected = await page.evaluate(() => document.getElementById('probe')!.textContent ?? '');
        if (/Dynamic line/.test(inspected)) break search;
      }
    }
    expect(inspected).toMatch(/Dynamic line [a-z ]+: the world - vessel/);
    expect(inspected).toMatch(/tension_kN\s+\d/);
    const plotted = await page.evaluate(() => (window as any).__seakeep.plotted('bow_starboard_tension_kN'));
    expect(plotted?.y.filter((y: number | null) => y !== null && y > 50).length).toBeGreaterThan(10);
    expect(errors).toEqual([]);
    await page.close();
  }, 150_000);
});
