/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * End-to-end: the analysis view (free decay and RAO sweep in a worker of their own) in the built
 * site under the strict CSP, and the built-in database's A and B beside the fit. Writes the RAO
 * overlay's screenshot to $SEAKEEP_SHOTS (default: the system temp dir)/seakeep-analysis-rao.png and
 * the built-in database plot's to seakeep-hydro-fit-builtin.png (and -chart.png).
 */
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { writeFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { runDecayAnalysis } from '../../src/physics/analysis/index.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { cspViolations, decodePng, pixelStats, scenarioHash, watchedPage } from './harness.ts';
import { servedPageAndBrowser } from './fixture.ts';

const fixture = servedPageAndBrowser();

type AnState = {
  running: boolean; kind: string | null; fraction: number; progressText: string; error: string | null; cancelled: boolean;
  decay: { dof: string; period: number | null; dampingRatio: number | null; theoryPeriod: number | null; samples: number } | null;
  rao: { omegas: number[]; td: number[]; fd: number[] } | null; chartPoints: number;
};
const an = (page: Page) => page.evaluate(() => (window as any).__seakeep.analysis()) as Promise<AnState>;
const act = (page: Page, name: string) => page.evaluate((n) => (document.querySelector(`[data-action="${n}"] button`) as HTMLButtonElement).click(), name);
const waitDone = (page: Page, timeout = 30000) => page.waitForFunction(() => { const s = (window as any).__seakeep.analysis(); return !s.running && s.kind !== null; }, null, { timeout, polling: 100 });

/** Sets a text field or a select of the Analysis folder and commits it (no animation-frame waits). */
async function set(page: Page, path: string, value: string): Promise<void> {
  await page.evaluate(([p, v]) => {
    const root = document.querySelector(`[data-path="${p}"]`)!;
    const select = root.querySelector('select');
    if (select) { select.value = v; select.dispatchEvent(new Event('change', { bubbles: true })); return; }
    const input = root.querySelector('input') as HTMLInputElement;
    input.value = v;
    input.dispatchEvent(new Event('input', { bubbles: true }));
    input.dispatchEvent(new Event('change', { bubbles: true }));
    input.dispatchEvent(new Event('blur'));
  }, [path, value]);
}

/** Pixels close to an sRGB colour. */
function countColour(img: ReturnType<typeof decodePng>, hex: string, tol = 40): number {
  const r0 = parseInt(hex.slice(1, 3), 16), g0 = parseInt(hex.slice(3, 5), 16), b0 = parseInt(hex.slice(5, 7), 16);
  let n = 0;
  for (let i = 0; i < img.data.length; i += img.channels) {
    if (Math.abs(img.data[i] - r0) < tol && Math.abs(img.data[i + 1] - g0) < tol && Math.abs(img.data[i + 2] - b0) < tol) n++;
  }
  return n;
}

describe('analysis view', () => {
  it('analysis: decay on free-roll and a 3-frequency RAO sweep in a worker, with progress, plots and the CLI\'s numbers', async () => {
    const T0 = Date.now();
    const mark = (what: string) => console.log(`${what}: ${((Date.now() - T0) / 1000).toFixed(1)} s`);
    const { page, errors } = await watchedPage(fixture.browser.context);
    await page.goto(`${fixture.server.url}?autoplay=0&fps=4${scenarioHash(presetScenario('free-roll'))}`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 20000 });
    // Open the Analysis folder (lil-gui).
    await page.evaluate(() => (document.querySelector('[data-folder="analysis"] > .lil-title') as HTMLElement).click());

    mark('loaded');
    // --- Free decay (the default DOF is the one with the largest offset: roll).
    await set(page, 'analysis.duration', '30');
    await act(page, 'analyse-decay');
    await waitDone(page);
    mark('decay done');
    const d = await an(page);
    expect(d.error).toBeNull();
    expect(d.fraction).toBe(1);
    expect(d.progressText).toBe('100 %');
    expect(await page.evaluate(() => (document.getElementById('analysis-progress') as HTMLProgressElement).value)).toBe(1);
    expect(d.decay?.dof).toBe('roll');
    const scenario = await page.evaluate(() => (window as any).__seakeep.scenario());
    const cli = runDecayAnalysis(scenario, { dof: 'roll', duration: 30 });
    if (!cli.ok) throw new Error('invalid scenario');
    expect(cli.value.measured.period).not.toBeNull();
    expect(Math.abs(d.decay!.period! / cli.value.measured.period! - 1)).toBeLessThan(0.01);
    expect(Math.abs(d.decay!.theoryPeriod! / cli.value.theory!.dampedPeriod - 1)).toBeLessThan(0.01);
    const table = await page.locator('#analysis-table').textContent();
    expect(table).toContain('damped period');
    // The page's format, 3 decimals (the period's 2-decimal rounding is a substring of it only when it rounds down: 8.415 s).
    expect(table).toContain(`${cli.value.measured.period!.toFixed(3)} s`);
    const decayImg = decodePng(await page.locator('#analysis-chart canvas').screenshot());
    expect(pixelStats(decayImg).variance).toBeGreaterThan(5);
    expect(countColour(decayImg, '#4363d8')).toBeGreaterThan(200);

    // --- An invalid omega range is refused next to the control; nothing runs.
    await set(page, 'analysis.omega', '0.9:0.5:0.1');
    expect(await page.locator('[data-path="analysis.omega"] + .sk-error').textContent()).toMatch(/max/);

    // --- RAO sweep: beam sea, 3 frequencies, roll.
    await set(page, 'analysis.heading', '90');
    await set(page, 'analysis.omega', '0.5:0.9:0.2');
    await set(page, 'analysis.plotDof', 'roll');
    expect(await page.locator('[data-path="analysis.omega"] + .sk-error').textContent()).toBe('');
    await act(page, 'analyse-rao');
    await waitDone(page, 40000);
    mark('rao done');
    const r = await an(page);
    expect(r.error).toBeNull();
    expect(r.fraction).toBe(1);
    expect(r.progressText).toBe('100 %');
    expect(r.rao?.omegas).toEqual([0.5, 0.7, 0.9]);
    expect(r.chartPoints).toBe(3);
    for (let i = 0; i < 3; i++) {
      expect(r.rao!.td[i]).toBeGreaterThan(0);
      expect(Math.abs(r.rao!.td[i] / r.rao!.fd[i] - 1)).toBeLessThan(0.05);
    }
    await page.waitForTimeout(200);
    const png = await page.locator('#analysis').screenshot();
    const file = join(process.env.SEAKEEP_SHOTS ?? tmpdir(), 'seakeep-analysis-rao.png');
    writeFileSync(file, png);
    await page.screenshot({ path: file.replace(/\.png$/, '-page.png') });
    console.log(`RAO overlay screenshot: ${file} (whole page: -page.png)`);
    const raoImg = decodePng(await page.locator('#analysis-chart canvas').screenshot());
    expect(pixelStats(raoImg).variance).toBeGreaterThan(5);
    expect(countColour(raoImg, '#e6194b')).toBeGreaterThan(50); // time-domain points
    expect(countColour(raoImg, '#4363d8')).toBeGreaterThan(50); // frequency-domain line

    // --- CSV download.
    const [dl] = await Promise.all([page.waitForEvent('download'), act(page, 'download-rao')]);
    const csvPath = await dl.path();
    const { readFileSync } = await import('node:fs');
    const lines = readFileSync(csvPath, 'utf8').split('\n').filter((l) => l && !l.startsWith('#'));
    expect(lines[0].startsWith('omega_rad_s,period_s')).toBe(true);
    expect(lines).toHaveLength(4);

    // --- Cancel a longer sweep after its first case.
    await set(page, 'analysis.omega', '0.4:1.6:0.1');
    // Start and cancel in one go (the page stays responsive whatever the CPU load).
    await page.evaluate(() => {
      (document.querySelector('[data-action="analyse-rao"] button') as HTMLButtonElement).click();
      (document.querySelector('[data-action="cancel-analysis"] button') as HTMLButtonElement).click();
    });
    await waitDone(page);
    mark('cancelled');
    const c = await an(page);
    expect(c.cancelled).toBe(true);
    expect(c.fraction).toBeLessThan(1);
    expect(await page.locator('#analysis-status').textContent()).toMatch(/^Cancelled/);

    // Playback still works (its worker was never used for the analyses).
    await act(page, 'play');
    await page.waitForFunction(() => (window as any).__seakeep.state().t >= 0.5, null, { timeout: 20000 });
    expect(errors).toEqual([]);
    expect(await cspViolations(page)).toEqual([]);
    await page.close();
  });

  it('analysis: Plot A, B vs fitted model draws the built-in barge database at the loading\'s draft (default scenario), and refuses the closed-form model', async () => {
    const watched = await watchedPage(fixture.browser.context);
    let page = watched.page;
    const errors = watched.errors;
    // The default scenario (hydrodynamics.model = "bem", draft 3 m), given explicitly: the first test's is stored.
    await page.goto(`${fixture.server.url}?autoplay=0&fps=4${scenarioHash({})}`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 20000 });
    expect(await page.evaluate(() => (window as any).__seakeep.scenario().hydrodynamics.model)).toBe('bem');
    await page.evaluate(() => (document.querySelector('[data-folder="analysis"] > .lil-title') as HTMLElement).click());
    await act(page, 'plot-hydro');
    await waitDone(page);
    await page.waitForSelector('#analysis-chart canvas', { timeout: 10000 });
    const s = await page.evaluate(() => (window as any).__seakeep.analysis()) as AnState & { hydroFit: { title: string; source: string; draft_m: number; pair: string; pairs: string[] } | null };
    expect(s.error).toBeNull();
    expect(s.hydroFit).toMatchObject({ source: 'built-in', draft_m: 3, pair: 'heave-heave' });
    expect(s.hydroFit!.pairs).toContain('roll-roll');
    expect(await page.locator('#analysis .sk-an-title').textContent()).toBe('Built-in barge database at T = 3 m, heave-heave: A and B beside the fitted radiation model');
    expect(await page.locator('#analysis-chart').textContent()).toContain('built-in barge database, T = 3 m');
    // What the fit left out of the data (the short-wave end above the mesh limit) is said with the plot.
    expect(await page.locator('#analysis-status').textContent()).toMatch(/the radiation fit leaves out \d+ of \d+ frequencies.*panel mesh/);
    expect(s.chartPoints).toBeGreaterThan(20);
    const png = await page.locator('#analysis').screenshot();
    const file = join(process.env.SEAKEEP_SHOTS ?? tmpdir(), 'seakeep-hydro-fit-builtin.png');
    writeFileSync(file, png);
    // The overlay scrolls on a short viewport: the whole chart (axes, legend) on its own too.
    const chartPng = await page.locator('#analysis-chart').screenshot();
    writeFileSync(file.replace(/\.png$/, '-chart.png'), chartPng);
    console.log(`built-in database plot screenshot: ${file} (the chart alone: -chart.png)`);
    const img = decodePng(await page.locator('#analysis-chart canvas').screenshot());
    expect(pixelStats(img).variance).toBeGreaterThan(5);
    expect(countColour(img, '#4363d8')).toBeGreaterThan(50); // A: points and fit
    expect(countColour(img, '#e6194b')).toBeGreaterThan(50); // B: points and fit
    // Another pair redraws from the same answer.
    await set(page, 'analysis.hydroPair', 'roll-roll');
    expect(await page.locator('#analysis .sk-an-title').textContent()).toMatch(/^Built-in barge database at T = 3 m, roll-roll:/);

    expect(errors).toEqual([]);
    expect(await cspViolations(page)).toEqual([]);
    await page.close();

    // The closed-form model has no database: the reason is shown, no chart (a new page: a hash change alone does not reload).
    const second = await watchedPage(fixture.browser.context);
    page = second.page;
    await page.goto(`${fixture.server.url}?autoplay=0&fps=4${scenarioHash({ hydrodynamics: { model: 'closed-form' } })}`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 20000 });
    await page.evaluate(() => (document.querySelector('[data-folder="analysis"] > .lil-title') as HTMLElement).click());
    await act(page, 'plot-hydro');
    await waitDone(page);
    expect((await an(page)).error).toMatch(/^the closed-form model has no database to plot/);
    expect(await page.locator('#analysis-status').textContent()).toMatch(/closed-form model has no database to plot/);
    expect(await page.locator('#analysis-chart canvas').count()).toBe(0);
    expect(second.errors).toEqual([]);
    expect(await cspViolations(page)).toEqual([]);
    await page.close();
  });
});
