/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * Screenshots and performance figures (not part of `npm test`; run after `npm run build`):
 *   npx tsx tests/e2e/shots.ts [outDir]
 * Writes VIEW-1280x800.png, VIEW-390x844.png and VIEW-844x390.png (phone landscape) for every view (first: what a new visitor sees; rest, roll, sea, moored, tension,
 * panel, about, decay, hydro; ONLY=rest,roll picks some), moored and panel at tablet size (800x1280), and
 * prints main-thread scripting time per frame (median of the performance timeline's sk-frame +
 * sk-message measures), time to the first drawn frame and the gzipped bundle sizes.
 */
import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { findParam } from '../../src/physics/scenario/sections.ts';
import type { BrowserContext, Page } from 'playwright-core';
import { closeBrowser, DIST, launch, serveDist, scenarioHash } from './harness.ts';

const out = process.argv[2] ?? '/tmp/sk';
mkdirSync(out, { recursive: true });
const server = await serveDist();
const SIZES = [{ width: 1280, height: 800 }, { width: 390, height: 844 }, { width: 844, height: 390 }, { width: 800, height: 1280 }];
/** The tablet size gets a few views only. */
const TABLET_VIEWS = ['moored', 'panel'];
const calm = { ...(findParam('sea.type') ? { sea: { type: 'none' } } : {}), ...(findParam('mooring.enabled') ? { mooring: { enabled: false } } : {}) };
const click = (page: Page, sel: string) => page.evaluate((s) => (document.querySelector(s) as HTMLElement).click(), sel);
const act = (page: Page, name: string) => click(page, `[data-action="${name}"] button`);

type Extra = (page: Page) => Promise<void>;

async function shot(context: BrowserContext, size: string, name: string, scenario: unknown | null, playSeconds: number, speed = 1, extra?: Extra) {
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  // null: what a new visitor sees (no link, nothing saved): the first view, playing.
  await page.goto(scenario === null ? server.url : `${server.url}?autoplay=0${scenarioHash(scenario)}`);
  await page.waitForFunction((first) => (window as any).__seakeep?.state().state === (first ? 'playing' : 'paused'), scenario === null);
  if (speed !== 1) await page.evaluate((v) => { const e = document.querySelector('[data-path="ui.speed"] select') as HTMLSelectElement; e.value = v; e.dispatchEvent(new Event('change', { bubbles: true })); }, String(speed));
  if (playSeconds > 0) {
    await act(page, 'play');
    await page.waitForFunction((t) => (window as any).__seakeep.state().t >= t, playSeconds * speed, { timeout: 60000, polling: 100 });
    await act(page, 'pause');
  }
  if (extra) await extra(page);
  await page.waitForTimeout(400);
  await page.screenshot({ path: join(out, `${name}-${size}.png`) });
  const st = await page.evaluate(() => (window as any).__seakeep.state());
  console.log(`${name}-${size}`, JSON.stringify({ t: st.t, state: st.state, sea: st.sea, lines: st.lines, ticks: await page.evaluate(() => (window as any).__seakeep.ticks()) }), errors.length ? errors : '');
  await page.close();
}

const openDrawer = (page: Page) => page.evaluate(() => { if (document.body.classList.contains('sk-panel-closed')) document.getElementById('panel-toggle')!.click(); });
const decay: Extra = async (page) => {
  await openDrawer(page);
  await click(page, '[data-folder="analysis"] > .lil-title');
  await page.evaluate(() => { const i = document.querySelector('[data-path="analysis.duration"] input') as HTMLInputElement; i.value = '30'; i.dispatchEvent(new Event('input', { bubbles: true })); i.dispatchEvent(new Event('change', { bubbles: true })); });
  await act(page, 'analyse-decay');
  await page.waitForFunction(() => { const s = (window as any).__seakeep.analysis(); return !s.running && s.kind !== null; }, null, { timeout: 60000, polling: 200 });
  // On a phone the drawer would hide the result: close it.
  await page.evaluate(() => { if (window.innerWidth < 700) document.getElementById('panel-toggle')!.click(); });
};

/** The Analysis folder's database plot (the built-in barge database beside its fit). */
const hydroFit: Extra = async (page) => {
  await openDrawer(page);
  await click(page, '[data-folder="analysis"] > .lil-title');
  await act(page, 'plot-hydro');
  await page.waitForFunction(() => (window as any).__seakeep.analysis().hydroFit !== null, null, { timeout: 60000, polling: 200 });
  await page.evaluate(() => { if (window.innerWidth < 700 || window.innerHeight < 500) document.getElementById('panel-toggle')!.click(); });
};

const only = process.env.ONLY;
for (const vp of SIZES) {
  const size = `${vp.width}x${vp.height}`;
  const { context, close } = await launch(vp);
  const want = (n: string) => (!only || only.split(',').includes(n)) && (vp.width !== 800 || TABLET_VIEWS.includes(n));
  if (want('first')) await shot(context, size, 'first', null, 0, 1, (p) => p.waitForFunction(() => (window as any).__seakeep.state().t > 6, null, { timeout: 60000, polling: 200 }).then(() => undefined));
  if (want('rest')) await shot(context, size, 'rest', calm, 0);
  if (want('roll')) await shot(context, size, 'roll', { ...calm, initial: { roll_deg: 15 } }, 1.2);
  if (want('sea') && findParam('sea.type')) await shot(context, size, 'sea', { sea: { type: 'regular', regular: { amplitude_m: 2, period_s: 7 }, direction_deg: 135, ramp_s: 0 }, ...(findParam('mooring.enabled') ? { mooring: { enabled: false } } : {}) }, 3);
  if (want('moored') && findParam('mooring.enabled')) await shot(context, size, 'moored', { mooring: { enabled: true, line_length_m: 210 }, ...(findParam('sea.type') ? { sea: { type: 'regular', regular: { amplitude_m: 1, period_s: 8 } } } : {}) }, 6, 5);
  if (want('tension') && findParam('mooring.enabled')) await shot(context, size, 'tension', { mooring: { enabled: true }, sea: { type: 'regular', regular: { amplitude_m: 1, period_s: 8 } } }, 4, 5, (p) => p.evaluate(() => (window as any).__seakeep.showPlot('tension')));
  if (want('panel')) await shot(context, size, 'panel', calm, 0, 1, openDrawer);
  if (want('about')) await shot(context, size, 'about', calm, 0, 1, (p) => click(p, '#about-toggle'));
  if (want('decay')) await shot(context, size, 'decay', { ...calm, initial: { roll_deg: 10 } }, 0, 1, decay);
  if (want('hydro')) await shot(context, size, 'hydro', calm, 0, 1, hydroFit);
  await close();
}
const { context, close } = await launch({ width: 1280, height: 800 });

// Performance: play 6 s with the perf measures on.
{
  const page = await context.newPage();
  await page.goto(`${server.url}?perf=1&autoplay=0${scenarioHash({ initial: { roll_deg: 10 } })}`);
  await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused');
  const first = await page.evaluate(() => (window as any).__seakeep.state().firstFrameMs);
  await page.evaluate(() => performance.clearMeasures());
  await page.click('[data-action="play"] button');
  await page.waitForTimeout(6000);
  // A string, so that the bundler's helpers (tsx's __name) do not leak into the page.
  const m = await page.evaluate(`(() => {
    const f = performance.getEntriesByName('sk-frame').map((e) => [e.startTime, e.duration]);
    const msg = performance.getEntriesByName('sk-message').map((e) => [e.startTime, e.duration]);
    const med = (name) => { const v = performance.getEntriesByName(name).map((e) => e.duration).sort((a, b) => a - b); return v.length ? v[Math.floor(v.length / 2)] : NaN; };
    return { f, msg, split: { render: med('sk-render'), draw: med('sk-draw'), plots: med('sk-plots'), message: med('sk-message') } };
  })()`) as { f: number[][]; msg: number[][]; split: Record<string, number> };
  // Attribute message handling to the frame interval it fell in.
  const frames = m.f.map(([s, d]) => ({ s, d }));
  for (const [s, d] of m.msg) { let fr: { s: number; d: number } | undefined; for (const x of frames) if (x.s <= s) fr = x; if (fr) fr.d += d; }
  const ds = frames.map((x) => x.d).sort((a, b) => a - b);
  const q = (p: number) => ds[Math.min(ds.length - 1, Math.floor(p * ds.length))];
  console.log('median ms by part', JSON.stringify(m.split));
  console.log(`frames ${ds.length} in 6 s; main-thread ms/frame median ${q(0.5).toFixed(3)} p90 ${q(0.9).toFixed(3)} max ${ds[ds.length - 1].toFixed(3)}; first frame ${first?.toFixed(0)} ms after navigation start`);
  await page.close();
}
for (const f of readdirSync(join(DIST, 'assets'))) {
  const b = readFileSync(join(DIST, 'assets', f));
  console.log(`${f}: ${b.length} B, gzip ${gzipSync(b, { level: 9 }).length} B`);
}
writeFileSync(join(out, 'done'), '');
await close();
await server.close();
await closeBrowser();
