/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * The layout checks of one page at one size (ux.e2e.ts at desktop and phone size, page.e2e.ts at
 * phone landscape): the key elements inside the viewport, not overlapping, at a readable size,
 * each plot with readable ticks, the drawer and the About box. A small layout (narrow, or
 * landscape: short and wide) has its charts behind tabs and its panel in a drawer, closed at start.
 */
import type { Page } from 'playwright-core';
import { expect } from 'vitest';
import { decodePng, pixelStats } from './harness.ts';

/** Readable sizes (CSS px): a plot narrower or lower than this cannot be read; the status box must not collapse. */
export const MIN_PLOT_WIDTH = 240;
export const MIN_PLOT_HEIGHT = 150;
export const MIN_STATUS_WIDTH = 150;
export const MAX_STATUS_HEIGHT = 80;
export const MOTION_PLOTS = ['translations', 'rotations', 'wave'];

/** The page's layout at this size is a small one (layout.ts): narrow, or landscape (short and wide). */
export const smallLayout = (vp: { width: number; height: number }) => vp.width < 700 || (vp.height < 500 && vp.width > vp.height);

export interface Box { x: number; y: number; width: number; height: number }
export const inside = (b: Box, w: number, h: number) => b.x >= -0.5 && b.y >= -0.5 && b.x + b.width <= w + 0.5 && b.y + b.height <= h + 0.5;
export const overlap = (a: Box, b: Box) => a.x < b.x + b.width - 0.5 && b.x < a.x + a.width - 0.5 && a.y < b.y + b.height - 0.5 && b.y < a.y + a.height - 0.5;
export const box = (page: Page, sel: string) => page.evaluate((s) => {
  const e = document.querySelector(s);
  if (!e || (e as HTMLElement).offsetParent === null && getComputedStyle(e).position !== 'fixed') return null;
  const r = e.getBoundingClientRect();
  return r.width > 0 && r.height > 0 ? { x: r.x, y: r.y, width: r.width, height: r.height } : null;
}, sel) as Promise<Box | null>;
/** Clicks without Playwright's animation-frame stability waits (SwiftShader frames are slow). */
export const click = (page: Page, sel: string) => page.evaluate((s) => (document.querySelector(s) as HTMLElement).click(), sel);
/** Picks a lil-gui select option by its text. */
export const choose = (page: Page, path: string, text: string) => page.evaluate(([p, t]) => {
  const sel = document.querySelector(`[data-path="${p}"] select`) as HTMLSelectElement;
  sel.selectedIndex = [...sel.options].findIndex((o) => o.textContent === t);
  sel.dispatchEvent(new Event('change', { bubbles: true }));
}, [path, text]);
export const state = (page: Page) => page.evaluate(() => (window as any).__seakeep.state());

/** The layout and plot checks of one page at one size. */
export async function checkPage(page: Page, vp: { width: number; height: number }, errors: string[]): Promise<void> {
  const W = vp.width, H = vp.height;
  // 5x: the 2.5 simulated seconds of waves the plots need in half a second of drawing.
  await choose(page, 'ui.speed', '5');
  await page.waitForFunction(() => (window as any).__seakeep.state().t > 2.5, null, { timeout: 45000, polling: 100 });

  const canvas = pixelStats(decodePng(await page.locator('#viewport canvas').screenshot()));
  expect(canvas.variance).toBeGreaterThan(50);
  expect(canvas.colours).toBeGreaterThan(20);

  const status = await box(page, '#status'), toggle = await box(page, '#panel-toggle');
  expect(status && toggle).toBeTruthy();
  expect(inside(status!, W, H) && inside(toggle!, W, H)).toBe(true);
  expect(overlap(status!, toggle!)).toBe(false);
  expect(status!.width).toBeGreaterThanOrEqual(MIN_STATUS_WIDTH);
  expect(status!.height).toBeLessThanOrEqual(MAX_STATUS_HEIGHT);
  const hud = await box(page, '#hud');
  expect(hud!.width).toBeGreaterThanOrEqual(MIN_STATUS_WIDTH); // wraps normally, not one word per line

  const charts = await page.evaluate(() => [...document.querySelectorAll('.sk-chart')].map((e) => (e as HTMLElement).dataset.chart!));
  expect(charts).toEqual(expect.arrayContaining(MOTION_PLOTS));
  const tabbed = await page.evaluate(() => document.getElementById('plots')!.classList.contains('sk-tabbed'));
  expect(tabbed).toBe(smallLayout(vp));
  const seen: Box[] = [];
  for (const id of charts) {
    if (tabbed) {
      await page.evaluate((i) => (document.querySelector(`.sk-tab[data-tab="${i}"]`) as HTMLElement).click(), id);
      const tab = await box(page, `.sk-tab[data-tab="${id}"]`);
      expect(tab && inside(tab, W, H)).toBe(true);
    }
    // Two drawn frames with the chart shown, then its ticks are the ones on screen.
    const frames = (await state(page)).frames;
    await page.waitForFunction((f) => (window as any).__seakeep.state().frames >= f + 3, frames, { timeout: 30000, polling: 100 });
    const b = await box(page, `.sk-chart[data-chart="${id}"] canvas`);
    expect(b, id).not.toBeNull();
    expect(inside(b!, W, H), `${id} inside`).toBe(true);
    expect(b!.width, `${id} width`).toBeGreaterThanOrEqual(MIN_PLOT_WIDTH);
    expect(b!.height, `${id} height`).toBeGreaterThanOrEqual(tabbed ? MIN_PLOT_HEIGHT : 100);
    expect(overlap(b!, status!) || overlap(b!, toggle!), `${id} clear of the HUD`).toBe(false);
    if (tabbed) {
      // One chart at a time: the others are hidden.
      for (const other of charts) if (other !== id) expect(await box(page, `.sk-chart[data-chart="${other}"] canvas`), `${other} hidden`).toBeNull();
    } else {
      for (const o of seen) expect(overlap(b!, o), `${id} overlaps another plot`).toBe(false);
      // Side by side, a chart whose legend wraps to one more line keeps most of its height (the
      // legend was once measured before the width applied: 35 px for the tension chart's canvas).
      for (const o of seen) expect(b!.height, `${id} height beside ${o.height} px`).toBeGreaterThanOrEqual(0.8 * o.height);
      seen.push(b!);
    }
    const legend = await box(page, `.sk-chart[data-chart="${id}"] .u-legend`);
    expect(legend && inside(legend, W, H), `${id} legend fits`).toBe(true);
    if (MOTION_PLOTS.includes(id)) {
      const ticks = (await page.evaluate(() => (window as any).__seakeep.ticks()))[id] as string[];
      const numeric = ticks.filter((v) => v !== '' && Number.isFinite(Number(v)));
      expect(numeric.length, `${id} ticks ${ticks.join(' ')}`).toBeGreaterThanOrEqual(3);
      expect(new Set(numeric).size, `${id} distinct ticks`).toBe(numeric.length);
    }
  }
  expect(errors).toEqual([]);
}

/** Phone: the panel starts closed and opens as a drawer over the view; desktop: open, and it closes. */
export async function checkDrawer(page: Page, vp: { width: number; height: number }): Promise<void> {
  const phone = smallLayout(vp);
  expect(await box(page, '#panel') === null).toBe(phone);
  await click(page, '#panel-toggle');
  const panel = await box(page, '#panel');
  if (phone) {
    expect(panel && inside(panel, vp.width, vp.height)).toBe(true);
    expect(panel!.width).toBeGreaterThanOrEqual(300);
    expect(await page.locator('#panel-toggle').getAttribute('aria-expanded')).toBe('true');
  } else {
    expect(panel).toBeNull();
  }
  await click(page, '#panel-toggle');
  expect(await box(page, '#panel') === null).toBe(phone);
  // The About entry links the docs and the validation report.
  await click(page, '#about-toggle');
  const about = await box(page, '#about');
  expect(about && inside(about, vp.width, vp.height)).toBe(true);
  const links = await page.evaluate(() => [...document.querySelectorAll('#about a')].map((a) => a.getAttribute('href')));
  expect(links).toEqual(expect.arrayContaining(['docs/validation.html', 'docs/app.html']));
  const plots = await box(page, '#plots');
  expect(overlap(about!, plots!), 'About clear of the plots').toBe(false);
  await click(page, '#about-close');
  expect(await box(page, '#about')).toBeNull();
  // Overlays end above the plot strip, however tall their content (the analysis overlay scrolls).
  await page.evaluate(() => {
    const a = document.getElementById('analysis')!;
    a.hidden = false;
    const tall = document.createElement('div');
    tall.id = 'tall-probe';
    tall.style.height = '3000px';
    a.appendChild(tall);
  });
  const analysis = await box(page, '#analysis');
  expect(analysis && inside(analysis, vp.width, vp.height)).toBe(true);
  expect(overlap(analysis!, plots!), 'analysis overlay clear of the plots').toBe(false);
  await page.evaluate(() => { document.getElementById('tall-probe')!.remove(); document.getElementById('analysis')!.hidden = true; });
}

