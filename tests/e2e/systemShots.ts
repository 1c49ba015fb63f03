/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * Screenshots of the systems of bodies (not part of `npm test`; run after `npm run build`):
 *   npx tsx tests/e2e/systemShots.ts [outDir]
 * quay-barge, side-by-side and wave-mooring-dynamic after a few seconds of play at 1280x800 and
 * 390x844, and the probe of a clicked connection; prints the frame rate and any page error.
 */
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { closeBrowser, launch, serveDist, scenarioHash } from './harness.ts';

const out = process.argv[2] ?? '/tmp/sk-system';
mkdirSync(out, { recursive: true });
const server = await serveDist();
const { browser } = await launch();
const click = (page: any, sel: string) => page.evaluate((s: string) => (document.querySelector(s) as HTMLElement).click(), sel);
for (const size of [{ width: 1280, height: 800 }, { width: 390, height: 844 }]) {
  const context = await browser.newContext({ viewport: size });
  for (const [name, seconds] of [['quay-barge', 12], ['side-by-side', 12], ['wave-mooring-dynamic', 8]] as const) {
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`${server.url}?autoplay=0${scenarioHash(presetScenario(name))}`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 60000 });
    await click(page, '[data-action="play"] button');
    await page.waitForFunction((t) => (window as any).__seakeep.state().t >= t, seconds, { timeout: 120000, polling: 100 });
    const fps = await page.evaluate(() => (window as any).__seakeep.state().fps);
    await click(page, '[data-action="pause"] button');
    await page.waitForTimeout(400);
    await page.screenshot({ path: join(out, `${name}-${size.width}x${size.height}.png`) });
    // The probe of what a user would click first: barge b, the bow breast line near the barge, a dynamic line.
    const tries: [string, number, number][] = name === 'side-by-side' ? [['body', 1, 0.5]] : name === 'quay-barge' ? [['connection', 0, 0.04]]
      : [0, 1, 2, 3].flatMap((i) => [0.5, 0.75, 0.9].map((f) => ['connection', i, f] as [string, number, number]));
    for (const [kind, index, fraction] of size.width > 1000 ? tries : []) {
      const at = await page.evaluate(([k, i, f]) => {
        const p = (window as any).__seakeep.systemPoint(k, i, f);
        return p && document.elementFromPoint(p.x, p.y)?.tagName === 'CANVAS' ? p : null;
      }, [kind, index, fraction] as const);
      if (!at) continue;
      await page.mouse.click(at.x, at.y);
      await page.waitForTimeout(400);
      const text = await page.evaluate(() => document.getElementById('probe')!.textContent ?? '');
      if (name === 'wave-mooring-dynamic' && !/Dynamic line/.test(text)) continue;
      await page.screenshot({ path: join(out, `${name}-probe.png`) });
      console.log(name, 'probe:', text);
      break;
    }
    console.log(name, `${size.width}x${size.height}`, 'fps', fps, errors.length ? errors : '');
    await page.close();
  }
  await context.close();
}
await closeBrowser();
server.close();
