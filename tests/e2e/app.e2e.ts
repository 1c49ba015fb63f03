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
import { describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { findParam } from '../../src/physics/scenario/sections.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { typeIntoField, decodePng, isolatedPage, pixelStats, scenarioHash } from './harness.ts';
import { servedPageAndBrowser } from './fixture.ts';

const fixture = servedPageAndBrowser();

/** Calm water, no lines (when those sections exist): the free barge. */
function calm(extra: Record<string, unknown> = {}): Record<string, unknown> {
  return {
    ...(findParam('sea.type') ? { sea: { type: 'none' } } : {}),
    ...(findParam('mooring.enabled') ? { mooring: { enabled: false } } : {}),
    ...extra,
  };
}

interface Opened { page: Page; errors: string[] }

async function open(scenario: unknown, query = 'autoplay=0&fps=4'): Promise<Opened> {
  const page = await fixture.browser.context.newPage();
  const errors: string[] = [];
  await page.addInitScript(() => {
    (window as unknown as { __csp: string[] }).__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => {
      (window as unknown as { __csp: string[] }).__csp.push(`${e.violatedDirective} ${e.blockedURI}`);
    });
  });
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${fixture.server.url}?${query}${scenario === null ? '' : scenarioHash(scenario)}`);
  await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 20000 });
  return { page, errors };
}

type State = { state: string; t: number; rows: number; lastRowTime: number; failure: string | null; pending: string[]; epoch: number; liveEvents: { t_s: number; set: Record<string, unknown> }[] };
const state = (page: Page) => page.evaluate(() => (window as any).__seakeep.state()) as Promise<State>;
/** Clicks a panel button without Playwright's animation-frame stability checks (SwiftShader frames are slow). */
const act = (page: Page, name: string) => page.evaluate((n) => (document.querySelector(`[data-action="${n}"] button`) as HTMLButtonElement).click(), name);
const waitT = (page: Page, t: number) => page.waitForFunction((tt) => (window as any).__seakeep.state().t >= tt, t, { timeout: 30000, polling: 100 });
const setSpeed = (page: Page, s: number) => page.selectOption('[data-path="ui.speed"] select', String(s));
const type = typeIntoField;

/** Mean period between zero up-crossings (linear interpolation). */
function period(t: readonly number[], y: readonly number[]): number {
  const ups: number[] = [];
  for (let i = 1; i < y.length; i++) if (y[i - 1] < 0 && y[i] >= 0) ups.push(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1] / (y[i] - y[i - 1])));
  if (ups.length < 3) return NaN;
  return (ups[ups.length - 1] - ups[0]) / (ups.length - 1);
}

describe.concurrent('Seakeep in the browser', () => {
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

  // Byte-for-byte identity: the core uses its own elementary functions (src/physics/math/detmath.ts),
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
    await csvDownload.saveAs(join(dir, 'fixture.browser.csv'));
    const [recDownload] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), act(page, 'export-recorded')]);
    await recDownload.saveAs(join(dir, 'recorded.csv'));
    const [jsonDownload] = await Promise.all([page.waitForEvent('download'), act(page, 'download-scenario')]);
    expect(jsonDownload.suggestedFilename()).toBe('seakeep-scenario.json');
    await jsonDownload.saveAs(join(dir, 'seakeep-scenario.json'));
    await page.close();

    const browserCsv = readFileSync(join(dir, 'fixture.browser.csv'), 'utf8');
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
    // A valid live change is taken at once (nothing pending) and clears the message.
    await type(page, 'vessel.fullness', '0.6');
    await expect.poll(() => error.textContent()).toBe('');
    await expect.poll(async () => (await state(page)).liveEvents.length).toBe(1);
    expect((await state(page)).pending).toEqual([]);
    // A valid reset-only change is accepted and marked pending, under the control itself.
    await type(page, 'simulation.output_interval_s', '0.1');
    await expect.poll(async () => (await state(page)).pending).toEqual(['simulation.output_interval_s']);
    expect(await page.locator('[data-path="simulation.output_interval_s"] ~ .sk-pending-here').first().textContent()).toMatch(/Pending: press Reset/);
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

    // A fresh profile (nothing saved): only the link carries the scenario.
    const p2 = await isolatedPage(fixture.browser.browser);
    await p2.goto(url);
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

  // ---------------------------------------------------------------------------------------------
  // Live instrument (issue 10): edits act on the running simulation as timed events.

  const liveEvents = (page: Page) => page.evaluate(() => (window as any).__seakeep.state().liveEvents) as Promise<{ t_s: number; set: Record<string, unknown> }[]>;
  const waitEvents = (page: Page, n: number) => page.waitForFunction((k) => (window as any).__seakeep.state().liveEvents.length >= k, n, { timeout: 20000, polling: 50 });
  const amp = (p: { t: number[]; y: number[] }, t0: number, t1: number) => {
    const v = p.y.filter((_, i) => p.t[i] >= t0 && p.t[i] <= t1);
    return (Math.max(...v) - Math.min(...v)) / 2;
  };
  const plottedOf = (page: Page, c: string) => page.evaluate((ch) => (window as any).__seakeep.plotted(ch), c) as Promise<{ t: number[]; y: number[] }>;

  it('(a) wave-mooring playing, amplitude 0.5 -> 1.0 m: the plotted heave amplitude doubles within two transition times', async () => {
    const { page } = await open(presetScenario('wave-mooring'));
    expect(await page.locator('[data-path="sea.regular.amplitude_m"] .sk-badge').first().textContent()).toBe('LIVE');
    await setSpeed(page, 20);
    await act(page, 'play');
    await waitT(page, 40);
    // Slower, so that the pause lands within the plots' 60 s window after the change.
    await setSpeed(page, 5);
    const epoch = (await state(page)).epoch;
    await type(page, 'sea.regular.amplitude_m', '1');
    await waitEvents(page, 1);
    const te = (await liveEvents(page))[0].t_s;
    await waitT(page, te + 32);
    await act(page, 'pause');
    const z = await plottedOf(page, 'z_m');
    const s = await state(page);
    await page.close();
    expect(s.epoch).toBe(epoch);
    expect(s.pending).toEqual([]);
    // The plots hold the last 60 s: both windows must be in them.
    expect(z.t[0]).toBeLessThanOrEqual(te - 11);
    const before = amp(z, te - 11, te), after = amp(z, te + 20, te + 31);
    console.log(`e2e (a): heave amplitude ${before.toFixed(4)} m before, ${after.toFixed(4)} m from ${te + 20} to ${te + 31} s: ratio ${(after / before).toFixed(4)}`);
    expect(Math.abs(after / before / 2 - 1)).toBeLessThan(0.05);
  });

  it('(b) the direction changed so that the waves come from the beam: roll appears without a reset', async () => {
    const { page } = await open(presetScenario('wave-mooring'));
    await setSpeed(page, 20);
    await act(page, 'play');
    await waitT(page, 30);
    await setSpeed(page, 5);
    const epoch = (await state(page)).epoch;
    await type(page, 'sea.direction_deg', '90');
    await waitEvents(page, 1);
    const te = (await liveEvents(page))[0].t_s;
    await waitT(page, te + 31);
    await act(page, 'pause');
    const roll = await plottedOf(page, 'roll_deg');
    const s = await state(page);
    await page.close();
    expect(s.epoch).toBe(epoch);
    expect(roll.t[0]).toBeLessThanOrEqual(te - 11);
    const before = amp(roll, te - 11, te), after = amp(roll, te + 20, te + 31);
    console.log(`e2e (b): roll amplitude ${before.toExponential(2)} deg before, ${after.toFixed(3)} deg after (t ${te} -> ${te + 31} s, no reset)`);
    expect(before).toBeLessThan(1e-6);
    // The roll a fresh beam-sea run of the same scenario settles to (the core, in Node).
    const beam = presetScenario('wave-mooring') as any;
    beam.sea.direction_deg = 90;
    const p = prepareScenario(beam);
    if (!p.ok) throw new Error('invalid');
    const fresh: number[] = [];
    p.value.built.simulation.advance(150, (row) => { if (row[0] >= 120) fresh.push(row[4]); });
    const freshAmp = (Math.max(...fresh) - Math.min(...fresh)) / 2;
    console.log(`e2e (b): fresh beam-sea roll amplitude ${freshAmp.toFixed(3)} deg`);
    expect(after).toBeGreaterThan(0.5 * freshAmp);
  });

  it('(c) roll set to 10 deg while playing: the next frame at the change shows 10 deg, then it decays', async () => {
    const { page } = await open(calm({ damping: { roll_damping_ratio: 0.05 } }), 'autoplay=0');
    await act(page, 'play');
    await waitT(page, 1);
    // The edit is made at a quarter of real time, so that the bound below (a quarter second of
    // simulated time) is about the page applying the change on its next frame, not about the frame
    // rate a loaded machine's software renderer reaches (1 s of wall time between frames still passes).
    await setSpeed(page, 0.25);
    const typed = await page.evaluate(() => performance.now());
    await type(page, 'initial.roll_deg', '10');
    await waitEvents(page, 1);
    const te = (await liveEvents(page))[0].t_s;
    // The first frame drawn at or after the change time (from the page's log of drawn frames).
    const frame = await page.waitForFunction((t) => {
      const log = (window as any).__seakeep.drawn() as { t: number; roll_deg: number }[];
      const i = log.findIndex((d) => d.t >= t);
      return i >= 0 ? { ...log[i], previous: i > 0 ? log[i - 1].t : NaN, at: performance.now() } : null;
    }, te, { timeout: 20000, polling: 100 }).then((h) => h.jsonValue()) as { t: number; roll_deg: number; previous: number; at: number };
    await setSpeed(page, 20);
    await waitT(page, te + 25);
    await act(page, 'pause');
    const roll = await plottedOf(page, 'roll_deg');
    await page.close();
    console.log(`e2e (c): change at t = ${te} s; first frame drawn at or after it: t = ${frame.t.toFixed(3)} s (the one before at ${frame.previous.toFixed(3)} s) shows roll ${frame.roll_deg.toFixed(3)} deg; seen ${(frame.at - typed).toFixed(0)} ms after the edit`);
    expect(frame.t - te).toBeLessThan(0.25);
    expect(Math.abs(frame.roll_deg - 10)).toBeLessThan(0.2);
    expect(roll.y[roll.t.indexOf(te)]).toBe(10);
    expect(amp(roll, te + 20, te + 25)).toBeLessThan(5);
  });

  it('(d) a run with three live edits, exported as recorded CSV, equals the CLI replay of its exported scenario byte for byte', async () => {
    const { page } = await open(presetScenario('wave-mooring'));
    await setSpeed(page, 5);
    await act(page, 'play');
    await waitT(page, 3);
    await type(page, 'sea.regular.amplitude_m', '0.8');
    await waitEvents(page, 1);
    await waitT(page, 6);
    await type(page, 'initial.roll_deg', '5');
    await waitEvents(page, 2);
    await waitT(page, 9);
    await type(page, 'vessel.fullness', '0.55');
    await waitEvents(page, 3);
    const events = await liveEvents(page);
    await waitT(page, events[2].t_s + 3);
    await act(page, 'pause');
    await page.waitForTimeout(300);
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-e2e-live-'));
    const [recDownload] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), act(page, 'export-recorded')]);
    await recDownload.saveAs(join(dir, 'recorded.csv'));
    const [jsonDownload] = await Promise.all([page.waitForEvent('download'), act(page, 'download-scenario')]);
    await jsonDownload.saveAs(join(dir, 'seakeep-scenario.json'));
    await page.close();
    const saved = JSON.parse(readFileSync(join(dir, 'seakeep-scenario.json'), 'utf8'));
    expect(saved.events).toEqual(events);
    const recorded = readFileSync(join(dir, 'recorded.csv'), 'utf8');
    const m = /^# command: simulate seakeep-scenario\.json --duration (\S+)$/m.exec(recorded);
    expect(m).not.toBeNull();
    let cli = '';
    const cwd = process.cwd();
    process.chdir(dir);
    try {
      expect(main(['seakeep-scenario.json', '--duration', m![1]], { stdout: (x) => { cli += x; }, stderr: () => {} })).toBe(0);
    } finally {
      process.chdir(cwd);
    }
    const rows = recorded.split('\n').filter((l) => l !== '' && !l.startsWith('#')).length;
    console.log(`e2e (d): events at ${events.map((e) => e.t_s).join(', ')} s; ${rows} lines, ${recorded.length} bytes; identical: ${recorded === cli}`);
    expect(recorded.length).toBeGreaterThan(1000);
    expect(recorded).toBe(cli);
  });
});
