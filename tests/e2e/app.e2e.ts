/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * End-to-end: the built site (dist/, served from a sub-path with a strict CSP header on top of the
 * page's own meta CSP) in headless Chromium (SwiftShader WebGL). Run by `npm run test:e2e`
 * (which builds first) and as the last step of `npm test`.
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main.ts';
import { prepareScenario } from '../../src/physics/run.ts';
import { findParam } from '../../src/physics/scenario/sections.ts';
import { decodePng, launch, pixelStats, scenarioHash, serveDist, type Launched, type StaticServer } from './harness.ts';

let server: StaticServer;
let browser: Launched;

/** Calm water, no lines (when those sections exist): the free barge. */
function calm(extra: Record<string, unknown> = {}): Record<string, unknown> {
  return {
    ...(findParam('sea.type') ? { sea: { type: 'none' } } : {}),
    ...(findParam('mooring.enabled') ? { mooring: { enabled: false } } : {}),
    ...extra,
  };
}

interface Opened { page: Page; errors: string[] }

async function open(scenario: unknown, query = 'autoplay=0&fps=8'): Promise<Opened> {
  const page = await browser.context.newPage();
  const errors: string[] = [];
  await page.addInitScript(() => {
    (window as unknown as { __csp: string[] }).__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => {
      (window as unknown as { __csp: string[] }).__csp.push(`${e.violatedDirective} ${e.blockedURI}`);
    });
  });
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${server.url}?${query}${scenario === null ? '' : scenarioHash(scenario)}`);
  await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 20000 });
  return { page, errors };
}

type State = { state: string; t: number; rows: number; lastRowTime: number; failure: string | null; pending: string[]; epoch: number };
const state = (page: Page) => page.evaluate(() => (window as any).__seakeep.state()) as Promise<State>;
/** Clicks a panel button without Playwright's animation-frame stability checks (SwiftShader frames are slow). */
const act = (page: Page, name: string) => page.evaluate((n) => (document.querySelector(`[data-action="${n}"] button`) as HTMLButtonElement).click(), name);
const waitT = (page: Page, t: number) => page.waitForFunction((tt) => (window as any).__seakeep.state().t >= tt, t, { timeout: 30000, polling: 100 });
const setSpeed = (page: Page, s: number) => page.selectOption('[data-path="ui.speed"] select', String(s));
/** Types a value into a panel field and commits it (Enter), without waiting for animation frames. */
async function type(page: Page, path: string, value: string): Promise<void> {
  // Open the folders it is in (a closed folder's fields cannot take focus); lil-gui animates that.
  await page.evaluate((p) => {
    const input = document.querySelector(`[data-path="${p}"] input`) as HTMLInputElement;
    const closed: HTMLElement[] = [];
    for (let f = input.closest('.lil-closed'); f; f = f.parentElement?.closest('.lil-closed') ?? null) closed.push(f as HTMLElement);
    for (const f of closed) (f.querySelector(':scope > .lil-title') as HTMLElement).click();
  }, path);
  await page.waitForFunction((p) => !document.querySelector(`[data-path="${p}"]`)?.closest('.lil-closed'), path, { polling: 50 });
  await page.evaluate(([p, v]) => {
    const input = document.querySelector(`[data-path="${p}"] input`) as HTMLInputElement;
    input.focus();
    input.value = v;
    input.dispatchEvent(new Event('input', { bubbles: true }));
    input.blur();
  }, [path, value]);
}

/** Mean period between zero up-crossings (linear interpolation). */
function period(t: readonly number[], y: readonly number[]): number {
  const ups: number[] = [];
  for (let i = 1; i < y.length; i++) if (y[i - 1] < 0 && y[i] >= 0) ups.push(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1] / (y[i] - y[i - 1])));
  if (ups.length < 3) return NaN;
  return (ups[ups.length - 1] - ups[0]) / (ups.length - 1);
}

beforeAll(async () => {
  server = await serveDist();
  browser = await launch();
});

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

describe('Seakeep in the browser', () => {
  it('loads without console errors or CSP violations, draws a non-blank canvas, plays and pauses', async () => {
    const { page, errors } = await open(calm({ initial: { roll_deg: 10 } }));
    const shot = decodePng(await page.locator('#viewport canvas').screenshot());
    const stats = pixelStats(shot);
    expect(stats.variance).toBeGreaterThan(50);
    expect(stats.colours).toBeGreaterThan(20);

    expect((await state(page)).t).toBe(0);
    await act(page, 'play');
    await waitT(page, 0.6);
    await act(page, 'pause');
    await page.waitForTimeout(100);
    const paused = await state(page);
    expect(paused.state).toBe('paused');
    await page.waitForTimeout(800);
    expect((await state(page)).t).toBe(paused.t);
    await act(page, 'play');
    await waitT(page, paused.t + 0.5);

    expect(errors).toEqual([]);
    expect(await page.evaluate(() => (window as unknown as { __csp: string[] }).__csp)).toEqual([]);
    await page.close();
  });

  it('stop goes back to the initial state and play works again, every time', async () => {
    const { page } = await open(calm({ initial: { roll_deg: 10 } }));
    await setSpeed(page, 5);
    for (let k = 0; k < 3; k++) {
      await act(page, 'play');
      await waitT(page, 1.5);
      await act(page, 'stop');
      await page.waitForFunction(() => { const s = (window as any).__seakeep.state(); return s.state === 'paused' && s.t === 0; }, null, { timeout: 10000 });
      const s = await state(page);
      expect(s.rows).toBe(1);
    }
    await act(page, 'play');
    await waitT(page, 1);
    await page.close();
  });

  it('plots a 10 deg roll decay with the CLI core\'s period (within 2 %)', async () => {
    const scenario = calm({ initial: { roll_deg: 10 } });
    const { page } = await open(scenario);
    await setSpeed(page, 20);
    await act(page, 'play');
    await waitT(page, 40);
    await act(page, 'pause');
    await page.waitForTimeout(500);
    const plotted = await page.evaluate(() => (window as any).__seakeep.plotted('roll_deg')) as { t: number[]; y: number[] };
    await page.close();
    expect(plotted.t.length).toBeGreaterThan(500);
    const browserPeriod = period(plotted.t, plotted.y);

    const p = prepareScenario(scenario);
    if (!p.ok) throw new Error('invalid');
    const t: number[] = [], y: number[] = [];
    const col = p.value.built.simulation.channels.indexOf('roll_deg');
    p.value.built.simulation.advance(40, (row) => { t.push(row[0]); y.push(row[col]); });
    const cliPeriod = period(t, y);
    expect(cliPeriod).toBeGreaterThan(2);
    expect(Math.abs(browserPeriod / cliPeriod - 1)).toBeLessThan(0.02);
  });

  // Byte-for-byte identity: the core uses its own elementary functions (src/physics/detmath.ts),
  // because Node's V8 and Chromium's differ in the last bit of Math.sin/cos/exp/pow, and its steps
  // do not depend on how playback slices the run (Simulation.advance).
  it('exports the CLI\'s CSV byte for byte, and the rows recorded while playing equal the CLI\'s rows', async () => {
    const scenario = { initial: { roll_deg: 5, z_m: 0.1 } };
    const { page } = await open(scenario);
    await setSpeed(page, 2);
    await act(page, 'play');
    await waitT(page, 2);
    await act(page, 'pause');
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-e2e-'));
    const [csvDownload] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), act(page, 'export-csv')]);
    await csvDownload.saveAs(join(dir, 'browser.csv'));
    const [recDownload] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), act(page, 'export-recorded')]);
    await recDownload.saveAs(join(dir, 'recorded.csv'));
    const [jsonDownload] = await Promise.all([page.waitForEvent('download'), act(page, 'download-scenario')]);
    expect(jsonDownload.suggestedFilename()).toBe('seakeep-scenario.json');
    await jsonDownload.saveAs(join(dir, 'seakeep-scenario.json'));
    await page.close();

    const browserCsv = readFileSync(join(dir, 'browser.csv'), 'utf8');
    const command = browserCsv.split('\n')[1];
    const m = /^# command: simulate seakeep-scenario\.json --duration (\S+)$/.exec(command);
    expect(m).not.toBeNull();
    let cli = '';
    const cwd = process.cwd();
    process.chdir(dir);
    try {
      const code = main(['seakeep-scenario.json', '--duration', m![1]], { stdout: (s) => { cli += s; }, stderr: () => {} });
      expect(code).toBe(0);
    } finally {
      process.chdir(cwd);
    }
    writeFileSync(join(dir, 'cli.csv'), cli);
    expect(browserCsv.length).toBeGreaterThan(1000);
    expect(browserCsv).toBe(cli);
    // The live recording: played in slices at 2x on the wall clock, yet the same rows as the CLI.
    const dataLines = (text: string) => text.split('\n').filter((l) => l !== '' && !l.startsWith('#'));
    const recorded = dataLines(readFileSync(join(dir, 'recorded.csv'), 'utf8'));
    const cliLines = dataLines(cli);
    expect(recorded[0]).toBe(cliLines[0]);
    expect(recorded.length).toBeGreaterThan(20);
    const n = Math.min(recorded.length, cliLines.length);
    expect(recorded.slice(0, n)).toEqual(cliLines.slice(0, n));
  });

  it('refuses an out-of-range value with a message next to the control and keeps running', async () => {
    const { page } = await open(calm());
    await act(page, 'play');
    await waitT(page, 0.3);
    const input = '[data-path="vessel.fullness"] input';
    await type(page, 'vessel.fullness', '2');
    const error = page.locator('[data-path="vessel.fullness"] + .sk-error');
    await expect.poll(() => error.textContent()).toContain('outside the valid range [0, 1]');
    expect(await page.inputValue(input)).toBe('0.5');
    const s = await state(page);
    expect(s.state).toBe('playing');
    expect(s.pending).toEqual([]);
    // A valid reset-type change is accepted and marked pending.
    await type(page, 'vessel.fullness', '0.6');
    await expect.poll(async () => (await state(page)).pending).toEqual(['vessel.fullness']);
    expect(await error.textContent()).toBe('');
    await page.close();
  });

  it('a shared URL reproduces the scenario', async () => {
    const { page } = await open(calm());
    const input = '[data-path="initial.roll_deg"] input';
    await type(page, 'initial.roll_deg', '7.5');
    await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/^#scenario=/);
    const url = await page.evaluate(() => location.href);
    const scenario = await page.evaluate(() => (window as any).__seakeep.scenario());
    await page.close();

    // A fresh page with the saved scenario cleared: only the link carries it.
    const p2 = await browser.context.newPage();
    await p2.goto(`${server.url}?autoplay=0`);
    await p2.evaluate(() => localStorage.clear());
    await p2.goto(url);
    await p2.reload();
    await p2.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 20000 });
    expect(await p2.evaluate(() => (window as any).__seakeep.scenario())).toEqual(scenario);
    expect(await p2.evaluate(() => (window as any).__seakeep.running().initial.roll_deg)).toBe(7.5);
    expect(await p2.inputValue(input)).toBe('7.5');
    await p2.close();
  });

  it('an integration failure pauses, shows the message, keeps the rows and offers a restart', async () => {
    // 100 steps of at most 10 ms: the run fails about 1 s in.
    const { page } = await open(calm({ initial: { roll_deg: 10 }, solver: { max_steps: 100, max_step_s: 0.01 } }));
    await act(page, 'play');
    await page.waitForFunction(() => (window as any).__seakeep.state().state === 'failed', null, { timeout: 20000 });
    const s = await state(page);
    expect(s.rows).toBeGreaterThan(1);
    expect(await page.locator('#banner').isVisible()).toBe(true);
    expect(await page.textContent('#banner-text')).toMatch(/Integration stopped/);
    expect(await page.locator('#banner-restart').isVisible()).toBe(true);
    const epoch = s.epoch;
    await page.evaluate(() => (document.getElementById('banner-restart') as HTMLButtonElement).click());
    await expect.poll(async () => (await state(page)).epoch).toBe(epoch + 1);
    await page.close();
  });
});
