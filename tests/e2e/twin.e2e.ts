/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * End-to-end: the twin in the built site under the strict CSP. Load the shipped roll-decay example
 * in one click, map it in the table, apply it (the measured channels drawn over the plots),
 * calibrate with the progress bar, apply the calibrated scenario: the plotted error falls. The
 * scenario the page started from, run through the CLI's `calibrate`, gives the page's fitted values
 * bit for bit (one thread and two), the page having run them in its pool of twin workers side by side;
 * the downloaded calibrated scenario through `compare` gives its after metrics, and
 * through `calibrate` stays put. Screenshots go to $SEAKEEP_SHOTS (default: the system temp dir).
 */
import { mkdtempSync, readFileSync, truncateSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main.ts';
import { MAX_RECORD_FILE_BYTES } from '../../src/physics/scenario/limits.ts';
import { cspViolations, watchedPage } from './harness.ts';
import { servedPageAndBrowser } from './fixture.ts';

const fixture = servedPageAndBrowser();
const SHOTS = process.env.SEAKEEP_SHOTS ?? tmpdir();
const FITS = ['damping.b44_N_m_s', 'damping.b44_quadratic_N_m_s2', 'vessel.r44_m'];

const twin = (page: Page) => page.evaluate(() => (window as any).__seakeep.twin());
const act = (page: Page, name: string) => page.evaluate((n) => (document.querySelector(`[data-action="${n}"] button`) as HTMLButtonElement).click(), name);

/** The plotted roll's rms difference from the plotted measured roll, over the points where both are drawn, against the measured rms. */
async function plottedError(page: Page): Promise<{ error: number; points: number }> {
  return page.evaluate(() => {
    const sim = (window as any).__seakeep.plotted('roll_deg') as { t: number[]; y: number[] };
    const meas = (window as any).__seakeep.plotted('measured:roll_deg') as { t: number[]; y: (number | null)[] };
    let e = 0, m = 0, n = 0;
    for (let i = 0; i < Math.min(sim.y.length, meas.y.length); i++) {
      const v = meas.y[i];
      if (v === null || !Number.isFinite(sim.y[i])) continue;
      e += (sim.y[i] - v) ** 2; m += v * v; n++;
    }
    return { error: Math.sqrt(e / m), points: n };
  });
}

/** Plays until at least `seconds` of the run are plotted. */
async function playFor(page: Page, seconds: number): Promise<void> {
  await page.waitForFunction((s) => (window as any).__seakeep.state().lastRowTime >= s && ((window as any).__seakeep.plotted('measured:roll_deg')?.y ?? []).filter((v: unknown) => v !== null).length > 20, seconds, { timeout: 60000, polling: 200 });
}

function cli(args: string[]): { code: number; out: string; err: string } {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; } });
  return { code, out, err };
}

describe('the twin', () => {
  it('twin: the roll-decay example loaded, mapped, applied, calibrated with progress and applied; the plotted error falls; the CLI gives the same values', async () => {
    const T0 = Date.now();
    const mark = (what: string) => console.log(`${what}: ${((Date.now() - T0) / 1000).toFixed(1)} s`);
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-e2e-twin-'));
    const { page, errors } = await watchedPage(fixture.browser.context);
    await page.setViewportSize({ width: 1280, height: 800 });
    await page.goto(`${fixture.server.url}?fps=4`);
    await page.waitForFunction(() => ['playing', 'paused'].includes((window as any).__seakeep?.state().state), null, { timeout: 30000 });
    await page.evaluate(() => (document.querySelector('[data-folder="twin"] > .lil-title') as HTMLElement).click());

    // Load the shipped example: one click.
    await act(page, 'twin-exampleDecay');
    await page.waitForFunction(() => (window as any).__seakeep.twin().record !== null, null, { timeout: 30000 });
    const loaded = await twin(page);
    expect(loaded.record).toMatchObject({ file: 'roll-decay.csv', columns: ['Time [s]', 'Roll [rad]', 'Sway [m]', 'Heave [mm]'] });
    mark('record loaded');

    // Map it in the table: take the roll's flip off and on again, and check what the table holds.
    const flip = '#twin-map tr[data-column="Roll [rad]"] input[data-role="flip"]';
    await page.click(flip);
    expect((await twin(page)).map.find((m: any) => m.channel === 'roll').flip).toBe(false);
    await page.click(flip);
    const map = (await twin(page)).map;
    expect(map).toEqual(expect.arrayContaining([
      { channel: 'time', column: 'Time [s]', unit: 's', flip: false }, { channel: 'roll', column: 'Roll [rad]', unit: 'rad', flip: true },
      { channel: 'sway', column: 'Sway [m]', unit: 'm', flip: true }, { channel: 'heave', column: 'Heave [mm]', unit: 'mm', flip: true },
    ]));
    await page.screenshot({ path: join(SHOTS, 'seakeep-twin-map.png') });

    // Apply: the run starts from the measured state; the measured channels are drawn over the plots.
    await act(page, 'twin-apply');
    await page.waitForFunction(() => { const t = (window as any).__seakeep.twin(); return t.comparison !== null && t.running === null; }, null, { timeout: 60000 });
    const applied = await twin(page);
    expect(applied.error).toBeNull();
    expect(applied.overlay).toEqual(expect.arrayContaining(['roll_deg', 'y_m', 'z_m']));
    expect(applied.comparison.kind).toBe('decay');
    await playFor(page, 12);
    const before = await plottedError(page);
    expect(before.points).toBeGreaterThan(20);
    const startScenario = await page.evaluate(() => (window as any).__seakeep.scenario());
    expect(startScenario.measured.window_s).toEqual(applied.comparison.window);
    await page.screenshot({ path: join(SHOTS, 'seakeep-twin-applied.png') });
    mark(`applied (plotted error ${before.error.toFixed(4)})`);

    // Calibrate in the worker, with the progress bar.
    await page.evaluate((f) => {
      const input = document.querySelector('[data-path="twin.fits"] input') as HTMLInputElement;
      input.value = f; input.dispatchEvent(new Event('input', { bubbles: true })); input.dispatchEvent(new Event('change', { bubbles: true }));
    }, FITS.join(', '));
    const calibrateStart = Date.now();
    await act(page, 'twin-calibrate');
    // The bar and its text while it runs, read in the same look (the fit may take a second only).
    const seen = await (await page.waitForFunction(() => {
      const t = (window as any).__seakeep.twin();
      const bar = document.getElementById('twin-progress') as HTMLProgressElement;
      return t.running === 'calibrate' && bar.value > 0.1 && bar.value < 1 ? { value: bar.value, text: document.getElementById('twin-progress-text')!.textContent } : null;
    }, null, { timeout: 60000, polling: 'raf' })).jsonValue() as { value: number; text: string };
    expect(seen.value).toBeGreaterThan(0);
    expect(seen.value).toBeLessThan(1);
    expect(seen.text).toMatch(/iteration \d+, \d+ runs, cost/);
    await page.waitForFunction(() => (window as any).__seakeep.twin().calibration !== null, null, { timeout: 240000, polling: 50 });
    const calibrateWall = (Date.now() - calibrateStart) / 1000;
    await page.screenshot({ path: join(SHOTS, 'seakeep-twin-calibrated.png') });
    const done = await twin(page);
    expect(done.error).toBeNull();
    expect(done.fraction).toBe(1);
    expect(done.progressSeen.filter((f: number) => f > 0 && f < 1).length).toBeGreaterThan(5);
    expect(done.calibration.converged).toBe(true);
    expect(done.calibration.after.roll.rel_l2).toBeLessThan(0.2 * done.calibration.before.roll.rel_l2);
    // The pool offered (the decay's 10 ms runs are the calibrating worker's own unless a loaded machine stretches the first).
    const cores = await page.evaluate(() => navigator.hardwareConcurrency);
    expect(done.pool.size).toBe(Math.min(cores, 4, FITS.length));
    mark(`calibrated in ${calibrateWall.toFixed(2)} s (${done.calibration.runs} runs, ${done.pool.used ? `pool: ${done.pool.runsByWorker.join(' + ')}` : 'in the calibrating worker'})`);

    // Download the calibrated scenario.
    const [file] = await Promise.all([page.waitForEvent('download'), act(page, 'twin-downloadCalibrated')]);
    expect(file.suggestedFilename()).toBe('seakeep-calibrated.json');
    const downloaded = join(dir, 'seakeep-calibrated.json');
    await file.saveAs(downloaded);
    const calibrated = JSON.parse(readFileSync(downloaded, 'utf8'));
    expect(calibrated).toEqual(done.calibratedScenario);

    // Apply it: the plotted error falls.
    await act(page, 'twin-applyCalibrated');
    await page.waitForFunction((b) => (window as any).__seakeep.scenario().damping.b44_N_m_s === b, done.calibration.parameters['damping.b44_N_m_s'].value, { timeout: 30000 });
    await page.waitForFunction(() => (window as any).__seakeep.state().lastRowTime < 5, null, { timeout: 30000 });
    await playFor(page, 12);
    const after = await plottedError(page);
    await page.screenshot({ path: join(SHOTS, 'seakeep-twin-after.png') });
    mark(`applied calibrated (plotted error ${after.error.toFixed(4)})`);
    expect(after.error).toBeLessThan(0.5 * before.error);

    // The CLI from the scenario the page started from, one thread and two: the same fitted values, bit for bit.
    const start = join(dir, 'start.json');
    writeFileSync(start, JSON.stringify(startScenario));
    for (const jobs of ['1', '2']) {
      const fit = cli(['calibrate', start, ...FITS.flatMap((f) => ['--fit', f]), '--max-iterations', '30', '--jobs', jobs, '--out', join(dir, `fit-${jobs}.json`)]);
      expect(fit.code, fit.err).toBe(0);
      const f = JSON.parse(readFileSync(join(dir, `fit-${jobs}.json`), 'utf8'));
      for (const p of FITS) {
        expect(f.parameters[p].value, `${p}, --jobs ${jobs}`).toBe(done.calibration.parameters[p].value);
        expect(f.parameters[p].std, `${p}, --jobs ${jobs}`).toBe(done.calibration.parameters[p].std);
      }
      expect(f.runs).toBe(done.calibration.runs);
      expect(f.metrics.after).toEqual(done.calibration.after);
    }
    // The downloaded calibrated scenario: compare gives the page's after metrics; calibrate stays put.
    const cmp = cli(['compare', downloaded]);
    expect(cmp.code, cmp.err).toBe(0);
    expect(JSON.parse(cmp.out).metrics.before).toEqual(done.calibration.after);
    const again = cli(['calibrate', downloaded, ...FITS.flatMap((p) => ['--fit', p]), '--max-iterations', '5']);
    expect(again.code, again.err).toBe(0);
    const g = JSON.parse(again.out);
    for (const p of FITS) expect(Math.abs(g.parameters[p].value / done.calibration.parameters[p].value - 1), p).toBeLessThan(0.01);
    mark('CLI checked');

    expect(await cspViolations(page)).toEqual([]);
    expect(errors).toEqual([]);
    console.log(`twin e2e: plotted roll error ${before.error.toFixed(4)} -> ${after.error.toFixed(4)}; rel_l2 ${done.calibration.before.roll.rel_l2.toFixed(4)} -> ${done.calibration.after.roll.rel_l2.toFixed(4)}; ${done.calibration.runs} runs, ${done.pool.used ? `pool: ${done.pool.runsByWorker.join(' + ')}` : 'in the calibrating worker'}, ${cores} cores; ${JSON.stringify(done.calibration.parameters)}`);
    await page.close();
  }, 400_000);

  it('twin: the wave example calibrated in the page\'s pool of twin workers side by side; the CLI with --jobs 1 and 2 gives the same bits', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-e2e-twin-'));
    const { page, errors } = await watchedPage(fixture.browser.context);
    await page.goto(`${fixture.server.url}?fps=2`);
    await page.waitForFunction(() => ['playing', 'paused'].includes((window as any).__seakeep?.state().state), null, { timeout: 30000 });
    await page.evaluate(() => (document.querySelector('[data-folder="twin"] > .lil-title') as HTMLElement).click());
    await act(page, 'twin-exampleWaves');
    await page.waitForFunction(() => (window as any).__seakeep.twin().record !== null, null, { timeout: 30000 });
    await act(page, 'twin-apply');
    await page.waitForFunction(() => { const t = (window as any).__seakeep.twin(); return t.comparison !== null && t.running === null; }, null, { timeout: 120000 });
    const startScenario = await page.evaluate(() => (window as any).__seakeep.scenario());
    const fits = ['vessel.kg_m', 'damping.roll_damping_ratio'];
    await page.evaluate((f) => {
      for (const [path, v] of [['twin.fits', f], ['twin.maxIterations', '1']]) {
        const input = document.querySelector(`[data-path="${path}"] input`) as HTMLInputElement;
        input.value = v; input.dispatchEvent(new Event('input', { bubbles: true })); input.dispatchEvent(new Event('change', { bubbles: true }));
      }
    }, fits.join(', '));
    const t0 = Date.now();
    await act(page, 'twin-calibrate');
    await page.waitForFunction(() => (window as any).__seakeep.twin().calibration !== null || (window as any).__seakeep.twin().error !== null, null, { timeout: 300000, polling: 100 });
    const wall = (Date.now() - t0) / 1000;
    const done = await twin(page);
    expect(done.error).toBeNull();
    const cores = await page.evaluate(() => navigator.hardwareConcurrency);
    expect(done.pool.size).toBe(Math.min(cores, 4, fits.length));
    if (cores >= 2) {
      // A 600 s run of the measured sea is long enough: every batched run after the one timed went to the pool, each worker ran some.
      expect(done.pool.used).toBe(true);
      expect(done.pool.runsByWorker).toHaveLength(done.pool.size);
      // All but the timed point (the first of the slow state's three runs, sway mapped: twin/slowState.ts;
      // the other two side by side in the pool), the start run and the final run.
      expect(done.pool.runsByWorker.reduce((a: number, b: number) => a + b, 0)).toBe(done.calibration.runs - 3);
      for (const n of done.pool.runsByWorker) expect(n).toBeGreaterThan(0);
    }
    const start = join(dir, 'start.json');
    writeFileSync(start, JSON.stringify(startScenario));
    for (const jobs of ['1', '2']) {
      const fit = cli(['calibrate', start, ...fits.flatMap((f) => ['--fit', f]), '--max-iterations', '1', '--jobs', jobs, '--out', join(dir, `fit-${jobs}.json`)]);
      expect(fit.code, fit.err).toBe(0);
      const f = JSON.parse(readFileSync(join(dir, `fit-${jobs}.json`), 'utf8'));
      for (const p of fits) {
        expect(f.parameters[p].value, `${p}, --jobs ${jobs}`).toBe(done.calibration.parameters[p].value);
        expect(f.parameters[p].std, `${p}, --jobs ${jobs}`).toBe(done.calibration.parameters[p].std);
      }
      expect(f.runs).toBe(done.calibration.runs);
      expect(f.metrics.after).toEqual(done.calibration.after);
    }
    expect(errors).toEqual([]);
    console.log(`twin e2e, waves: ${done.calibration.runs} runs in ${wall.toFixed(1)} s, pool of ${done.pool.size} (${done.pool.runsByWorker.join(' + ')} runs), ${cores} cores; ${JSON.stringify(done.calibration.parameters)}`);
    await page.close();
  }, 400_000);

  it('twin: a bad record file is refused naming the line; an oversize one before it is read', async () => {
    const { page, errors } = await watchedPage(fixture.browser.context);
    await page.goto(`${fixture.server.url}?autoplay=0`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 30000 });
    await page.evaluate(() => (document.querySelector('[data-folder="twin"] > .lil-title') as HTMLElement).click());
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), act(page, 'twin-load')]);
    await chooser.setFiles({ name: 'bad.csv', mimeType: 'text/csv', buffer: Buffer.from('Time [s],Roll [deg]\n0,1\n0.1,2,3\n') });
    await page.waitForFunction(() => (window as any).__seakeep.twin().error !== null, null, { timeout: 30000 });
    expect((await twin(page)).error).toMatch(/^bad\.csv: line 3: 3 cells, the header has 2 columns/);
    expect(await page.evaluate(() => document.getElementById('twin-status')!.textContent)).toMatch(/bad\.csv: line 3/);
    // One byte over the limit: refused from its size, before it is read.
    const [big] = await Promise.all([page.waitForEvent('filechooser'), act(page, 'twin-load')]);
    const bigFile = join(mkdtempSync(join(tmpdir(), 'seakeep-e2e-twin-')), 'big.csv');
    writeFileSync(bigFile, 'Time [s],Roll [deg]\n');
    truncateSync(bigFile, MAX_RECORD_FILE_BYTES + 1); // sparse: the browser reads its size, never its bytes
    await big.setFiles(bigFile);
    await page.waitForFunction(() => !document.getElementById('banner')!.hidden, null, { timeout: 30000 });
    expect(await page.evaluate(() => document.getElementById('banner-text')!.textContent)).toMatch(new RegExp(`big\\.csv was not loaded: ${MAX_RECORD_FILE_BYTES + 1} bytes, beyond the limit of a record file`));
    expect(errors).toEqual([]);
    await page.close();
  }, 60_000);
});
