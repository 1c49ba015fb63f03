/* eslint-disable */
import { writeFileSync, readFileSync } from 'node:fs';
import { launch, serveDist, scenarioHash } from '/work/wt/walkthrough/tests/e2e/harness.ts';
import { presetScenario } from '/work/wt/walkthrough/src/physics/scenario/presets.ts';
const S = '/tmp/wk/shots/';
const server = await serveDist();
const b = await launch({ width: 1280, height: 800 });
const page = await b.context.newPage();
const logs: string[] = [];
page.on('pageerror', (e) => logs.push('PAGEERROR ' + e));
page.on('console', (m) => { if (m.type() === 'error') logs.push('CONSOLE ' + m.text()); });
const st = () => page.evaluate(() => (window as any).__seakeep.state());
const act = (n: string) => page.evaluate((n) => (document.querySelector(`[data-action="${n}"] button`) as HTMLButtonElement).click(), n);
const hud = () => page.evaluate(() => [...document.querySelectorAll('#particulars, #log, .sk-banner, .sk-toast, .sk-error:not(:empty), #hydro-summary')].map((e) => (e as HTMLElement).id + '.' + (e as HTMLElement).className + ': ' + (e as HTMLElement).innerText).join('\n'));
async function sel(path: string, value: string) {
  await page.evaluate(([p, v]) => { const s = document.querySelector(`[data-path="${p}"] select`) as HTMLSelectElement; s.value = v; s.dispatchEvent(new Event('change', { bubbles: true })); }, [path, value]);
}
async function upload(files: string[]) {
  const chooser = page.waitForEvent('filechooser');
  await act('upload-hydro');
  await (await chooser).setFiles(files);
}
await page.goto(`${server.url}?fps=8${scenarioHash(presetScenario('beam-sea'))}`);
await page.waitForFunction(() => (window as any).__seakeep?.state().t > 3, null, { timeout: 60000 });
console.log('A beam-sea', await hud());
await sel('hydrodynamics.model', 'closed-form'); await page.waitForTimeout(800);
console.log('B pending', JSON.stringify((await st()).pending));
await page.screenshot({ path: S + '20-pending-closedform.png' });
await act('reset'); await page.waitForTimeout(3000);
console.log('C after reset', await hud());
await sel('hydrodynamics.model', 'bem'); await act('reset'); await page.waitForTimeout(2000);
// upload
await upload(['/work/wt/walkthrough/tests/reference/bem/barge_T3.nc']);
await page.waitForFunction(() => document.getElementById('hydro-summary')?.textContent?.includes('barge_T3.nc'), null, { timeout: 60000 });
await page.waitForTimeout(2500);
console.log('D uploaded', await hud());
await page.screenshot({ path: S + '21-uploaded.png' });
const bytes = readFileSync('/work/wt/walkthrough/tests/reference/bem/barge_T3.nc');
writeFileSync('/tmp/wk/corrupt.nc', Buffer.concat([bytes.subarray(0, 3000), Buffer.alloc(5000, 7)]));
writeFileSync('/tmp/wk/notes.txt', 'hello world, not a database');
await upload(['/tmp/wk/corrupt.nc']); await page.waitForTimeout(3000);
console.log('E corrupt', await hud());
await upload(['/tmp/wk/notes.txt']); await page.waitForTimeout(3000);
console.log('F txt', await hud());
await page.screenshot({ path: S + '22-corrupt.png' });
// analysis
await page.evaluate(() => (document.querySelector('[data-folder="analysis"] > .lil-title') as HTMLElement).click());
await act('plot-hydro'); await page.waitForTimeout(1500);
await page.screenshot({ path: S + '23-hydro-fit.png' });
await act('analyse-rao');
await page.waitForFunction(() => /done|finished|RAO/.test(document.getElementById('analysis')?.innerText ?? '') && !!document.querySelector('#analysis-chart canvas'), null, { timeout: 120000 }).catch(() => console.log('rao wait timeout'));
await page.waitForTimeout(30000);
console.log('G rao', (await page.evaluate(() => document.getElementById('analysis')?.innerText ?? '')).slice(0, 1500));
await page.screenshot({ path: S + '24-rao.png' });
await act('analyse-decay'); await page.waitForTimeout(25000);
console.log('H decay', (await page.evaluate(() => document.getElementById('analysis')?.innerText ?? '')).slice(0, 1500));
await page.screenshot({ path: S + '25-decay.png' });
const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 60000 }), act('export-csv')]);
await dl.saveAs('/tmp/wk/page-export.csv');
console.log('I export', await hud());
await b.context.grantPermissions(['clipboard-read', 'clipboard-write']).catch(() => {});
await act('copy-link'); await page.waitForTimeout(1000);
console.log('J link', await hud(), await page.evaluate(() => navigator.clipboard.readText().catch((e) => 'clip err ' + e)).then((t) => String(t).slice(0, 200)));
console.log('LOGS', logs.join('\n'));
await b.close(); await server.close(); process.exit(0);
