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
import { DIST, decodePng, launch, ROOT, scenarioHash, serveDist, type Launched, type StaticServer } from './harness.ts';
import { box, checkDrawer, checkPage, choose, click, inside, state } from './layoutChecks.ts';

const SIZES = [{ width: 1280, height: 800 }, { width: 390, height: 844 }] as const;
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
