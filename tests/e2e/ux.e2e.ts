/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * End-to-end: the page at desktop (1280x800) and phone (390x844) size, on the Vite dev server, the
 * built site (sub-path, strict CSP header) and the single-file page opened from file://. Each:
 * no console errors, a non-blank canvas, the key elements (status box, Settings toggle, each plot)
 * inside the viewport, not overlapping, at a readable size, and every motion plot with at least
 * three numeric y tick labels while a regular wave plays. Plus the drawer, the About box and the
 * record-cap notice (the frame rate under SwiftShader is measured by `npm run bench:page`).
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { createServer, type ViteDevServer } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { DIST, decodePng, launch, pixelStats, ROOT, scenarioHash, serveDist, type Launched, type StaticServer } from './harness.ts';

/** Readable sizes (CSS px): a plot narrower or lower than this cannot be read; the status box must not collapse. */
const MIN_PLOT_WIDTH = 240;
const MIN_PLOT_HEIGHT = 150;
const MIN_STATUS_WIDTH = 150;
const MAX_STATUS_HEIGHT = 80;
const SIZES = [{ width: 1280, height: 800 }, { width: 390, height: 844 }] as const;
const MOTION_PLOTS = ['translations', 'rotations', 'wave'];
const WAVE = { sea: { type: 'regular', regular: { amplitude_m: 1, period_s: 6 }, direction_deg: 135, ramp_s: 0 }, mooring: { enabled: false }, initial: { roll_deg: 3 } };
/** WAVE on lines: a fourth chart (tension) whose six-entry legend wraps to two lines. */
const WAVE_MOORED = { ...WAVE, mooring: { enabled: true, line_length_m: 210 } };

let site: StaticServer;
let dev: ViteDevServer;
let devUrl: string;

beforeAll(async () => {
  site = await serveDist();
  dev = await createServer({ root: ROOT, configFile: join(ROOT, 'vite.config.ts'), logLevel: 'error', server: { host: '127.0.0.1', port: 0, strictPort: false, hmr: false } });
  await dev.listen();
  devUrl = dev.resolvedUrls?.local[0] ?? '';
}, 60000);

afterAll(async () => {
  await dev?.close();
  await site?.close();
});

interface Box { x: number; y: number; width: number; height: number }
const inside = (b: Box, w: number, h: number) => b.x >= -0.5 && b.y >= -0.5 && b.x + b.width <= w + 0.5 && b.y + b.height <= h + 0.5;
const overlap = (a: Box, b: Box) => a.x < b.x + b.width - 0.5 && b.x < a.x + a.width - 0.5 && a.y < b.y + b.height - 0.5 && b.y < a.y + a.height - 0.5;
const box = (page: Page, sel: string) => page.evaluate((s) => {
  const e = document.querySelector(s);
  if (!e || (e as HTMLElement).offsetParent === null && getComputedStyle(e).position !== 'fixed') return null;
  const r = e.getBoundingClientRect();
  return r.width > 0 && r.height > 0 ? { x: r.x, y: r.y, width: r.width, height: r.height } : null;
}, sel) as Promise<Box | null>;
/** Clicks without Playwright's animation-frame stability waits (SwiftShader frames are slow). */
const click = (page: Page, sel: string) => page.evaluate((s) => (document.querySelector(s) as HTMLElement).click(), sel);
/** Picks a lil-gui select option by its text. */
const choose = (page: Page, path: string, text: string) => page.evaluate(([p, t]) => {
  const sel = document.querySelector(`[data-path="${p}"] select`) as HTMLSelectElement;
  sel.selectedIndex = [...sel.options].findIndex((o) => o.textContent === t);
  sel.dispatchEvent(new Event('change', { bubbles: true }));
}, [path, text]);
const state = (page: Page) => page.evaluate(() => (window as any).__seakeep.state());

async function open(b: Launched, url: string, scenario: unknown, query = 'fps=4'): Promise<{ page: Page; errors: string[] }> {
  const page = await b.context.newPage();
  const errors: string[] = [];
  await page.addInitScript(() => {
    (window as any).__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => (window as any).__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${url}?${query}${scenarioHash(scenario)}`);
  await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'playing', null, { timeout: 45000, polling: 100 });
  return { page, errors };
}

/** The layout and plot checks of one page at one size. */
async function checkPage(page: Page, vp: { width: number; height: number }, errors: string[]): Promise<void> {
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
  expect(tabbed).toBe(W < 700);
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
async function checkDrawer(page: Page, vp: { width: number; height: number }): Promise<void> {
  const phone = vp.width < 700;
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

describe('what the built page loads', () => {
  it('the page\'s own script carries neither mathjs nor the built-in BEM database; the worker carries both', () => {
    const html = readFileSync(join(DIST, 'index.html'), 'utf8');
    const entry = /<script[^>]+src="\.\/(assets\/index-[^"]+\.js)"/.exec(html)?.[1];
    expect(entry).toBeTruthy();
    const page = readFileSync(join(DIST, entry!), 'utf8');
    // (The page names its worker relative to its own folder.)
    const workerFile = /worker-[\w-]+\.js/.exec(page)?.[0];
    expect(workerFile, 'the page refers to its worker bundle').toBeTruthy();
    const worker = readFileSync(join(DIST, 'assets', workerFile!), 'utf8');
    // The database's provenance string and mathjs's typed-function, seen in the worker.
    for (const marker of ['Capytaine 3.0.0, default BEMSolver', 'typed-function']) {
      expect(worker.includes(marker), `worker: ${marker}`).toBe(true);
      expect(page.includes(marker), `page: ${marker}`).toBe(false);
    }
    console.log(`page script ${(page.length / 1024).toFixed(0)} kB, worker ${(worker.length / 1024).toFixed(0)} kB`);
  });
});

describe.concurrent('layout, plots and quality at desktop and phone size', () => {
  for (const vp of SIZES) {
    const size = `${vp.width}x${vp.height}`;

    it(`dev server at ${size}`, async () => {
      const b = await launch(vp);
      try {
        const { page, errors } = await open(b, devUrl, WAVE);
        await checkPage(page, vp, errors);
        // The About links work on the dev server too (rendered on request).
        expect(await page.evaluate(async () => (await fetch('docs/validation.html')).status)).toBe(200);
        await page.close();
      } finally { await b.close(); }
    }, 150000);

    it(`built site at ${size}: layout, plots, drawer, About`, async () => {
      const b = await launch(vp);
      try {
        const { page, errors } = await open(b, site.url, WAVE_MOORED);
        await checkPage(page, vp, errors);
        await checkDrawer(page, vp);
        expect(await page.evaluate(() => (window as any).__csp)).toEqual([]);
        const res = await page.evaluate(async () => (await fetch('docs/validation.html')).status);
        expect(res).toBe(200);
        expect(errors).toEqual([]);
        await page.close();
      } finally { await b.close(); }
    }, 150000);

    it(`single-file page from file:// at ${size}`, async () => {
      const b = await launch(vp);
      try {
        const { page, errors } = await open(b, `file://${join(DIST, 'seakeep.html')}`, WAVE);
        await checkPage(page, vp, errors);
        expect(await page.evaluate(() => document.querySelectorAll('script[src], link[rel="stylesheet"]').length)).toBe(0);
        await page.close();
      } finally { await b.close(); }
    }, 150000);
  }

  it('a paused page stops drawing; a camera drag, a resize and play draw again', async () => {
    const b = await launch({ width: 1100, height: 720 });
    try {
      const { page, errors } = await open(b, site.url, WAVE);
      const frames = async () => (await state(page)).frames as number;
      const shot = async () => decodePng(await page.locator('#viewport canvas').screenshot());
      await page.waitForFunction(() => (window as any).__seakeep.state().t > 1, null, { timeout: 30000, polling: 100 });
      const idleNow = () => page.waitForFunction(() => document.getElementById('sim-fps')?.textContent === 'idle', null, { timeout: 20000, polling: 100 });
      const moreFrames = (than: number) => page.waitForFunction((n) => (window as any).__seakeep.state().frames > n, than, { timeout: 20000, polling: 50 });
      await click(page, '[data-action="pause"] button');
      // It draws for a second after the last change (the pause, the worker's last messages), then idles.
      await idleNow();
      const idle = await frames();
      await page.waitForTimeout(700);
      expect(await frames(), 'no frames while paused and untouched').toBe(idle);
      // Orbit the camera: the view turns, drawn although paused.
      const before = await shot();
      await page.mouse.move(550, 300);
      await page.mouse.down();
      await page.mouse.move(700, 330, { steps: 6 });
      await page.mouse.up();
      await moreFrames(idle);
      await page.waitForTimeout(300);
      const after = await shot();
      let changed = 0;
      for (let i = 0; i < before.data.length; i += 4 * 16) if (Math.abs(before.data[i] - after.data[i]) + Math.abs(before.data[i + 2] - after.data[i + 2]) > 24) changed++;
      expect(changed, 'pixels changed by the drag (1 in 16 sampled)').toBeGreaterThan(200);
      await idleNow();
      await page.setViewportSize({ width: 900, height: 640 });
      await moreFrames(await frames());
      await click(page, '[data-action="play"] button');
      await page.waitForFunction(() => /fps$/.test(document.getElementById('sim-fps')?.textContent ?? ''), null, { timeout: 20000, polling: 100 });
      const playing = await frames();
      await page.waitForTimeout(1500);
      expect(await frames()).toBeGreaterThan(playing + 2);
      expect(errors).toEqual([]);
      await page.close();
    } finally { await b.close(); }
  }, 60000);

  it('a record cap shows a visible notice once old rows are dropped', async () => {
    const b = await launch({ width: 1280, height: 800 });
    try {
      const { page, errors } = await open(b, site.url, { ...WAVE, simulation: { output_interval_s: 0.001 } }, 'fps=4');
      expect(await box(page, '#rows-notice')).toBeNull();
      await choose(page, 'ui.recordCap', '10,000 rows');
      await choose(page, 'ui.speed', '5');
      await page.waitForFunction(() => (window as any).__seakeep.state().dropped > 0, null, { timeout: 60000, polling: 200 });
      await page.waitForTimeout(400);
      const s = await state(page);
      expect(s.capacity).toBe(10000);
      expect(s.rows).toBeLessThanOrEqual(10000);
      const notice = await box(page, '#rows-notice');
      expect(notice && inside(notice, 1280, 800)).toBe(true);
      expect(await page.locator('#rows-notice').textContent()).toMatch(/10,000 rows.*dropped/);
      expect(errors).toEqual([]);
      await page.close();
    } finally { await b.close(); }
  }, 120000);
});
