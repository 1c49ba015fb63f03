/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * End-to-end: the page's rough edges of issue 25 (item 5), each as a new user met it, on the
 * built site: phone landscape (844 x 390), one banner at a time, the log (collapsible, in time
 * order, never over the hull), the panel title, every chart's axes inside its box with labels
 * clear of their ticks and fits drawn as lines over data points, PNG and SVG of a chart, the first
 * view (something moving, the calm free barge one click away), the auto quality floor and a sea
 * whose waves can be seen. `SEAKEEP_E2E_DIST=DIR` runs them against another build (to see them
 * fail on an older one).
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { DIST, decodePng, isolatedPage, launch, scenarioHash, serveDist, type Launched, type StaticServer } from './harness.ts';
import { box, checkDrawer, checkPage, click, inside, overlap, state, type Box } from './layoutChecks.ts';

const LANDSCAPE = { width: 844, height: 390 };
const DESKTOP = { width: 1280, height: 800 };
const PORTRAIT = { width: 390, height: 844 };
const WAVE_MOORED = { sea: { type: 'regular', regular: { amplitude_m: 1, period_s: 6 }, direction_deg: 135, ramp_s: 0 }, mooring: { enabled: true, line_length_m: 210 }, initial: { roll_deg: 3 } };

let site: StaticServer;
let browser: Launched;
beforeAll(async () => {
  site = await serveDist(process.env.SEAKEEP_E2E_DIST ?? DIST);
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

/** A page of its own (empty storage) at `viewport`, loaded with `scenario` (null: none, the first view). */
async function open(viewport: { width: number; height: number }, scenario: unknown, query = 'autoplay=0&fps=4'): Promise<{ page: Page; errors: string[] }> {
  const page = await isolatedPage(browser.browser as Browser, { viewport });
  const errors: string[] = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${site.url}?${query}${scenario === null ? '' : scenarioHash(scenario)}`);
  await page.waitForFunction(() => ['paused', 'playing'].includes((window as any).__seakeep?.state().state), null, { timeout: 45000, polling: 100 });
  return { page, errors };
}
const act = (page: Page, name: string) => click(page, `[data-action="${name}"] button`);
const waitT = (page: Page, t: number) => page.waitForFunction((tt) => (window as any).__seakeep.state().t >= tt, t, { timeout: 60000, polling: 100 });
const rect = (r: { left: number; top: number; right: number; bottom: number }): Box => ({ x: r.left, y: r.top, width: r.right - r.left, height: r.bottom - r.top });
/** Opens the settings drawer if it is closed. */
const openPanel = (page: Page) => page.evaluate(() => { if (document.body.classList.contains('sk-panel-closed')) document.getElementById('panel-toggle')!.click(); });

/** The panel's title: its height and whether its text fits (it was squeezed to 13 px). */
async function panelTitle(page: Page): Promise<{ height: number; fits: boolean; text: string }> {
  return page.evaluate(() => {
    const t = document.querySelector('#panel > .lil-title') as HTMLElement;
    const r = t.getBoundingClientRect();
    return { height: r.height, fits: t.scrollHeight <= t.clientHeight + 1, text: t.textContent ?? '' };
  });
}

describe('the page at phone-landscape size (844 x 390)', () => {
  it('the view first, at least half the height; charts behind tabs; the panel a drawer whose every folder can be reached', async () => {
    const { page, errors } = await open(LANDSCAPE, WAVE_MOORED, 'fps=4');
    await page.waitForFunction(() => (window as any).__seakeep.state().state === 'playing', null, { timeout: 45000 });
    const view = (await box(page, '#viewport canvas'))!;
    // Before: the desktop layout, a 140 px view under a 250 px plot strip.
    expect(view.y).toBeLessThan(1);
    expect(view.height).toBeGreaterThanOrEqual(0.5 * LANDSCAPE.height);
    expect(view.width).toBeGreaterThanOrEqual(0.5 * LANDSCAPE.width);
    expect(await page.evaluate(() => document.getElementById('plots')!.classList.contains('sk-tabbed'))).toBe(true);
    // The layout, plot, drawer and About checks of the other sizes (layoutChecks.ts).
    await checkPage(page, LANDSCAPE, errors);
    await checkDrawer(page, LANDSCAPE);
    // The drawer: inside the window, its title readable, and its last control reachable by scrolling.
    await click(page, '#panel-toggle');
    const panel = (await box(page, '#panel'))!;
    expect(inside(panel, LANDSCAPE.width, LANDSCAPE.height)).toBe(true);
    expect(panel.height).toBeGreaterThanOrEqual(0.8 * (LANDSCAPE.height - 40));
    const title = await panelTitle(page);
    expect(title.height, 'panel title height').toBeGreaterThanOrEqual(20);
    expect(title.fits).toBe(true);
    // Every folder opened (lil-gui animates it), then scrolled to the end.
    await page.evaluate(() => { for (const f of document.querySelectorAll('#panel .lil-gui.lil-closed > .lil-title')) (f as HTMLElement).click(); });
    await page.waitForFunction(() => !document.querySelector('#panel .lil-transition, #panel .lil-gui.lil-closed'), null, { timeout: 10000, polling: 100 });
    const last = await page.evaluate(() => {
      const scroller = document.querySelector('#panel > .lil-children') as HTMLElement;
      scroller.scrollTop = scroller.scrollHeight;
      return new Promise<{ ok: boolean; scrolls: boolean }>((resolve) => setTimeout(() => {
        const controls = [...scroller.querySelectorAll('.lil-controller')];
        const c = controls[controls.length - 1] as HTMLElement;
        const r = c.getBoundingClientRect();
        const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
        resolve({ ok: r.bottom <= window.innerHeight + 0.5 && r.top >= 0 && !!hit && c.contains(hit), scrolls: scroller.scrollHeight > scroller.clientHeight });
      }, 400));
    });
    expect(last.scrolls).toBe(true);
    expect(last.ok, 'the last control is in view and takes the pointer').toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  }, 150000);
});

describe('banners, the log and the panel title', () => {
  it('one banner at a time: a refused upload\'s banner goes with the next successful upload', async () => {
    const dir = tmpdir();
    const bad = join(dir, 'seakeep-refused.json'), good = join(dir, 'seakeep-good.json');
    writeFileSync(bad, JSON.stringify({ vessel: { fullness: 5 } }));
    writeFileSync(good, JSON.stringify({ initial: { roll_deg: 4 } }));
    const { page, errors } = await open(DESKTOP, { sea: { type: 'none' }, mooring: { enabled: false } });
    const upload = async (file: string) => {
      const [chooser] = await Promise.all([page.waitForEvent('filechooser'), act(page, 'upload-scenario')]);
      await chooser.setFiles(file);
    };
    await upload(bad);
    await page.waitForFunction(() => !document.getElementById('banner')!.hidden, null, { timeout: 10000 });
    expect(await page.textContent('#banner-text')).toMatch(/^Scenario refused: vessel\.fullness = 5/);
    await upload(good);
    // Before: the refusal stayed on top of the page over the run of the accepted file.
    await page.waitForFunction(() => (window as any).__seakeep.running().initial.roll_deg === 4, null, { timeout: 10000 });
    await page.waitForFunction(() => document.getElementById('banner')!.hidden, null, { timeout: 10000 });
    // A refusal again, then a success toast: banner and toast never lie on each other.
    await upload(bad);
    await page.waitForFunction(() => !document.getElementById('banner')!.hidden, null, { timeout: 10000 });
    await page.evaluate(() => { const t = document.getElementById('toast')!; t.textContent = 'a long note '.repeat(12); t.hidden = false; });
    const b = (await box(page, '#banner'))!, t = (await box(page, '#toast'))!;
    expect(overlap(b, t)).toBe(false);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the log: in time order, collapsible, never over the hull; the panel title keeps its height; at desktop, phone and landscape size', async () => {
    // Two lines part at t = 1 s (MBL 120 kN under the steady load); a roll set at 2 s passes the
    // deck-edge angle: a warning after the events. Before, the log listed every warning first.
    const s = presetScenario('mooring-offset') as any;
    s.mooring.breaking_load_kN = 120;
    s.events = [{ t_s: 2, set: { 'initial.roll_deg': 20 } }];
    const { page, errors } = await open(DESKTOP, s);
    await page.selectOption('[data-path="ui.speed"] select', '2');
    await act(page, 'play');
    await waitT(page, 3.5);
    await act(page, 'pause');
    await page.waitForFunction(() => (window as any).__seakeep.log().some((l: string) => /large_angle/.test(l)), null, { timeout: 20000 });
    const log = await page.evaluate(() => (window as any).__seakeep.log()) as string[];
    const times = log.map((l) => Number(/^t = ([\d.]+) s/.exec(l)?.[1] ?? -1));
    expect(log.findIndex((l) => /line_parted/.test(l))).toBeLessThan(log.findIndex((l) => /large_angle/.test(l)));
    expect([...times].sort((a, b) => a - b), log.join('\n')).toEqual(times);
    for (const vp of [DESKTOP, PORTRAIT, LANDSCAPE]) {
      await page.setViewportSize(vp);
      const size = `${vp.width}x${vp.height}`;
      // Collapsible: its summary opens and closes the list.
      await page.evaluate(() => { (document.getElementById('log-box') as HTMLDetailsElement).open = true; });
      await page.waitForTimeout(300); // a frame or two: the log is fitted at the HUD's rate
      await page.mouse.move(vp.width / 2, vp.height / 3); // wakes the paused page for a few frames
      await page.waitForFunction(() => (window as any).__seakeep.state().frames > 0, null, { timeout: 10000 });
      await page.waitForTimeout(600);
      const hull = await page.evaluate(() => (window as any).__seakeep.hull());
      expect(hull, size).not.toBeNull();
      const logBox = (await box(page, '#log-box'))!;
      const list = await box(page, '#log');
      expect(overlap(logBox, rect(hull)), `${size}: log ${JSON.stringify(logBox)} over the hull ${JSON.stringify(hull)}`).toBe(false);
      if (list) expect(overlap(list, rect(hull)), size).toBe(false);
      const open = (await box(page, '#log-box'))!.height;
      const squeezed = await page.evaluate(() => document.getElementById('log-box')!.classList.contains('sk-squeezed'));
      await click(page, '#log-summary');
      expect(await page.evaluate(() => (document.getElementById('log-box') as HTMLDetailsElement).open), `${size}: closed`).toBe(false);
      const closed = (await box(page, '#log-box'))!.height;
      expect(closed, `${size}: closed to its summary line`).toBeLessThan(24);
      // Squeezed (too little room above the hull), the open log shows its summary line only.
      if (!squeezed) expect(open, size).toBeGreaterThan(closed);
      await click(page, '#log-summary');
      // The panel's title (it was squeezed to 13 px).
      await openPanel(page);
      const title = await panelTitle(page);
      expect(title.height, `${size}: panel title`).toBeGreaterThanOrEqual(20);
      expect(title.fits, size).toBe(true);
      if (vp !== DESKTOP) await click(page, '#panel-toggle');
    }
    expect(errors).toEqual([]);
    await page.close();
  });
});

/** A uPlot chart's box, canvas and legend, and each y axis's width against its widest tick label (page side). */
function chartGeometry(page: Page, which: { id?: string; analysis?: boolean }) {
  return page.evaluate((w) => {
    const u = w.analysis ? (window as any).__seakeep.analysisChart() : (window as any).__seakeep.chart(w.id);
    if (!u) return null;
    const r = (e: Element | null) => { const b = e!.getBoundingClientRect(); return { x: b.x, y: b.y, width: b.width, height: b.height }; };
    const ctx = document.createElement('canvas').getContext('2d')!;
    const axes = u.axes.map((a: any, i: number) => {
      if (i === 0) return null;
      ctx.font = a.font?.[0]?.[0] ?? a.font ?? '12px system-ui';
      const widest = Math.max(0, ...(a._values ?? []).filter((v: unknown) => v !== null).map((v: unknown) => ctx.measureText(String(v)).width));
      return { size: a._size, widest, ticks: (a.ticks?.size ?? 0), gap: a.gap ?? 0, label: a.label };
    }).filter(Boolean);
    // A series drawn as points has no line width (pointSeries in axes.ts); a line shows no points.
    const series = u.series.slice(1).map((s: any) => ({ label: s.label, line: s.width > 0, points: s.width === 0 }));
    const legendDots = [...u.root.querySelectorAll('.u-legend .sk-point-series .u-label')].map((e: Element) => e.textContent);
    // Each series on a scale that an axis shows, its data within that scale's range (the axis
    // labels say the values drawn).
    const shown = new Set(u.axes.slice(1).map((a: any) => a.scale ?? 'y'));
    const ranges = u.series.slice(1).map((s: any, j: number) => {
      const v = Array.from(u.data[j + 1] as ArrayLike<number | null>).filter((x): x is number => x !== null && Number.isFinite(x));
      const sc = u.scales[s.scale];
      return { label: s.label, scale: s.scale, onAxis: shown.has(s.scale), inRange: !!sc && v.every((x) => x >= sc.min - 1e-9 * Math.abs(sc.min) && x <= sc.max + 1e-9 * Math.abs(sc.max)) };
    });
    return { root: r(u.root), canvas: r(u.ctx.canvas), legend: r(u.root.querySelector('.u-legend')), axes, series, legendDots, ranges };
  }, which);
}

describe('charts', () => {
  it('every chart\'s axes inside its box, labels clear of ticks, fits as lines and data as points; PNG and SVG of a chart', async () => {
    const { page, errors } = await open(DESKTOP, { sea: { type: 'none' }, mooring: { enabled: false }, initial: { roll_deg: 10 } });
    await page.selectOption('[data-path="ui.speed"] select', '5');
    await act(page, 'play');
    // 8 s of a 10 deg roll decay: enough drawn curve that the PNG's red-pixel count below has a
    // margin (4 s gave 99 against the 100 asked once, at a load of 28).
    await waitT(page, 8);
    await act(page, 'pause');
    for (const id of ['translations', 'rotations', 'wave']) {
      const g = (await chartGeometry(page, { id }))!;
      const holder = (await box(page, `.sk-chart[data-chart="${id}"]`))!;
      for (const part of [g.canvas, g.legend]) expect(inside({ ...part, x: part.x - holder.x, y: part.y - holder.y }, holder.width, holder.height), `${id} inside its box`).toBe(true);
      for (const a of g.axes) expect(a.size, `${id}: y axis ${a.label} wide enough`).toBeGreaterThanOrEqual(a.widest + a.ticks + a.gap);
      for (const r of g.ranges) expect(r, `${id}: ${r.label}`).toMatchObject({ onAxis: true, inRange: true });
    }
    // PNG and SVG of the roll chart.
    const [png] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), click(page, '.sk-chart[data-chart="rotations"] [data-save="png"]')]);
    expect(png.suggestedFilename()).toBe('seakeep-rotations.png');
    const img = decodePng(readFileSync((await png.path())!));
    const root = (await chartGeometry(page, { id: 'rotations' }))!.root;
    expect(img.width).toBeGreaterThanOrEqual(Math.round(root.width) - 1);
    expect(img.height).toBeGreaterThanOrEqual(Math.round(root.height) - 1);
    let red = 0, white = 0;
    for (let i = 0; i < img.data.length; i += img.channels) {
      const [r, gg, b] = [img.data[i], img.data[i + 1], img.data[i + 2]];
      if (r > 200 && gg < 80 && b < 110) red++; // the roll series (#e6194b)
      if (r > 250 && gg > 250 && b > 250) white++;
    }
    expect(red, 'roll drawn in the PNG').toBeGreaterThan(100);
    expect(white / (img.width * img.height), 'white background').toBeGreaterThan(0.5);
    const [svg] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), click(page, '.sk-chart[data-chart="rotations"] [data-save="svg"]')]);
    expect(svg.suggestedFilename()).toBe('seakeep-rotations.svg');
    const text = readFileSync((await svg.path())!, 'utf8');
    expect(text.startsWith('<svg xmlns="http://www.w3.org/2000/svg"')).toBe(true);
    expect(text).toContain('Roll, pitch, yaw');
    expect((text.match(/<polyline /g) ?? []).length).toBeGreaterThanOrEqual(3);
    expect(text).toContain('angle (deg)');

    // The analysis charts: the decay's x axis and the database plot's axes inside the overlay.
    await openPanel(page);
    await click(page, '[data-folder="analysis"] > .lil-title');
    await page.evaluate(() => { const i = document.querySelector('[data-path="analysis.duration"] input') as HTMLInputElement; i.value = '30'; i.dispatchEvent(new Event('input', { bubbles: true })); i.dispatchEvent(new Event('change', { bubbles: true })); });
    const overlayHolds = async (what: string) => {
      await page.evaluate(() => { document.getElementById('analysis')!.scrollTop = 0; });
      const overlay = (await box(page, '#analysis'))!;
      const g = (await chartGeometry(page, { analysis: true }))!;
      for (const [name, part] of [['plot and axes', g.canvas], ['legend', g.legend]] as const) {
        expect(inside({ ...part, x: part.x - overlay.x, y: part.y - overlay.y }, overlay.width, overlay.height), `${what}: ${name} ${JSON.stringify(part)} inside the overlay ${JSON.stringify(overlay)}`).toBe(true);
      }
      for (const a of g.axes) expect(a.size, `${what}: axis ${a.label}`).toBeGreaterThanOrEqual(a.widest + a.ticks + a.gap);
      for (const r of g.ranges) expect(r, `${what}: ${r.label} on a shown axis, within its range`).toMatchObject({ onAxis: true, inRange: true });
      return g;
    };
    const done = () => page.waitForFunction(() => { const s = (window as any).__seakeep.analysis(); return !s.running && s.kind !== null; }, null, { timeout: 60000, polling: 200 });
    await act(page, 'analyse-decay');
    await done();
    await overlayHolds('decay');
    await act(page, 'plot-hydro');
    await done();
    await page.waitForFunction(() => (window as any).__seakeep.analysis().hydroFit !== null, null, { timeout: 30000 });
    const hydro = await overlayHolds('database plot');
    expect(hydro.series).toEqual([
      { label: 'A database', line: false, points: true }, { label: 'A fit', line: true, points: false },
      { label: 'B database', line: false, points: true }, { label: 'B fit', line: true, points: false },
    ]);
    expect(hydro.legendDots).toEqual(['A database', 'B database']);
    const [apng] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), click(page, '#analysis [data-save="png"]')]);
    expect(apng.suggestedFilename()).toBe('seakeep-hydro-heave-heave.png');
    expect(decodePng(readFileSync((await apng.path())!)).width).toBeGreaterThan(200);
    // Landscape: the same plot still fits its overlay.
    await page.setViewportSize(LANDSCAPE);
    await act(page, 'plot-hydro');
    await done();
    await overlayHolds('database plot at 844x390');
    expect(errors).toEqual([]);
    await page.close();
  }, 150000);
});

describe('first view, render quality and the sea', () => {
  it('a new visitor sees the wave-mooring demo playing, with the calm free barge one click away', async () => {
    const { page, errors } = await open(DESKTOP, null, 'fps=4');
    await page.waitForFunction(() => (window as any).__seakeep.state().state === 'playing', null, { timeout: 45000 });
    const s = await state(page);
    expect(s.sea).toBe('regular');
    expect(s.lines).toBe(4);
    expect(await page.inputValue('[data-path="ui.preset"] select')).toBe('wave-mooring');
    expect(await box(page, '#intro')).not.toBeNull();
    await page.selectOption('[data-path="ui.speed"] select', '5');
    await waitT(page, 12);
    // Moving: the barge heaves and the wave passes (before: a barge at rest on a flat sea).
    const z = await page.evaluate(() => (window as any).__seakeep.plotted('z_m')) as { y: number[] };
    const eta = await page.evaluate(() => (window as any).__seakeep.plotted('wave_elev_m')) as { y: number[] };
    const span = (v: number[]) => Math.max(...v) - Math.min(...v);
    expect(span(z.y)).toBeGreaterThan(0.05);
    expect(span(eta.y)).toBeGreaterThan(0.2);
    await click(page, '#intro-calm');
    await page.waitForFunction(() => { const r = (window as any).__seakeep.running(); return r.sea.type === 'none' && r.mooring.enabled === false; }, null, { timeout: 20000 });
    expect(await box(page, '#intro')).toBeNull();
    expect(errors).toEqual([]);
    await page.close();
  });

  it('auto quality keeps at least half the CSS resolution (before: 1280 x 550 drawn at 512 x 220); the waves of a default 0.5 m sea show on screen', async () => {
    // Uncapped frames under SwiftShader: the controller steps down from 'low' as far as it may.
    const sea = { sea: { type: 'regular', regular: { amplitude_m: 0.5, period_s: 6 }, direction_deg: 180, ramp_s: 0 }, mooring: { enabled: false } };
    const { page, errors } = await open(DESKTOP, sea, 'autoplay=0');
    await act(page, 'play');
    const floor: number[] = [];
    for (let i = 0; i < 6; i++) {
      await page.waitForTimeout(700);
      const q = (await state(page)).quality;
      floor.push(q.width / (await page.evaluate(() => document.querySelector('#viewport canvas')!.clientWidth)));
    }
    expect(Math.min(...floor), `device pixels per CSS pixel: ${floor.map((f) => f.toFixed(2)).join(' ')}`).toBeGreaterThanOrEqual(0.5);
    await act(page, 'stop');
    await page.waitForFunction(() => (window as any).__seakeep.state().t === 0, null, { timeout: 20000 });
    // One fixed render quality, a still camera (it follows the barge's surge otherwise), the panel
    // closed: only the sea (and the barge, masked out) moves between the two pictures.
    await page.selectOption('[data-path="ui.quality"] select', 'low');
    await page.evaluate(() => {
      const c = [...document.querySelectorAll('#panel .lil-controller')].find((e) => e.textContent?.includes('camera follows barge'));
      (c!.querySelector('input') as HTMLInputElement).click();
    });
    await click(page, '#panel-toggle');
    await act(page, 'play');
    // The sea a quarter period apart, with the hull masked out: the waves change the picture.
    const shots: Uint8Array[] = [];
    let hull: { left: number; top: number; right: number; bottom: number } | null = null;
    let w = 0, h = 0, ch = 4;
    for (const t of [3, 4.5]) {
      await waitT(page, t);
      await act(page, 'pause');
      await page.waitForTimeout(500);
      const img = decodePng(await page.locator('#viewport canvas').screenshot());
      shots.push(img.data); w = img.width; h = img.height; ch = img.channels;
      hull = await page.evaluate(() => (window as any).__seakeep.hull?.() ?? null);
      await act(page, 'play');
    }
    let changed = 0, n = 0;
    // The near field, round the barge (the lower part of the view): before, the swell showed only
    // towards the horizon, and the water near the barge looked still.
    for (let y = Math.floor(h * 0.55); y < h; y += 3) {
      for (let x = 0; x < w; x += 3) {
        if (hull && x > hull.left - 40 && x < hull.right + 40 && y > hull.top - 40 && y < hull.bottom + 40) continue;
        const i = (y * w + x) * ch;
        const d = Math.abs(shots[0][i] - shots[1][i]) + Math.abs(shots[0][i + 1] - shots[1][i + 1]) + Math.abs(shots[0][i + 2] - shots[1][i + 2]);
        n++;
        if (d > 24) changed++;
      }
    }
    console.log(`e2e sea: ${(100 * changed / n).toFixed(1)} % of the near sea's pixels changed by more than 24 (RGB sum) in a quarter period`);
    expect(changed / n).toBeGreaterThan(0.1);
    expect(errors).toEqual([]);
    await page.close();
  }, 120000);
});
