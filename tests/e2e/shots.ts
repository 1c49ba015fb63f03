/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * Screenshots and performance figures (not part of `npm test`; run after `npm run build`):
 *   npx tsx tests/e2e/shots.ts [outDir]
 * Writes rest.png, roll.png (and sea.png, moored.png when the sea/mooring sections exist) and
 * prints main-thread scripting time per frame (median of the performance timeline's sk-frame +
 * sk-message measures), time to the first drawn frame and the gzipped bundle sizes.
 */
import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { findParam } from '../../src/physics/scenario/sections.ts';
import { DIST, launch, serveDist, scenarioHash } from './harness.ts';

const out = process.argv[2] ?? '/tmp/sk';
mkdirSync(out, { recursive: true });
const server = await serveDist();
const { context, close } = await launch();
const calm = { ...(findParam('sea.type') ? { sea: { type: 'none' } } : {}), ...(findParam('mooring.enabled') ? { mooring: { enabled: false } } : {}) };

async function shot(name: string, scenario: unknown, playSeconds: number, speed = 1, query = 'autoplay=0') {
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${server.url}?${query}${scenarioHash(scenario)}`);
  await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused');
  if (speed !== 1) await page.selectOption('[data-path="ui.speed"] select', String(speed));
  if (playSeconds > 0) {
    await page.click('[data-action="play"] button');
    await page.waitForTimeout(playSeconds * 1000);
    await page.click('[data-action="pause"] button');
  }
  await page.waitForTimeout(300);
  await page.screenshot({ path: join(out, `${name}.png`) });
  const st = await page.evaluate(() => (window as any).__seakeep.state());
  console.log(name, JSON.stringify({ t: st.t, state: st.state, sea: st.sea, lines: st.lines, firstFrameMs: st.firstFrameMs }), errors.length ? errors : '');
  await page.close();
}

const only = process.env.ONLY;
if (!only) await shot('rest', calm, 0);
if (!only) await shot('roll', { ...calm, initial: { roll_deg: 15 } }, 1.2);
if (!only && findParam('sea.type')) await shot('sea', { sea: { type: 'regular', regular: { amplitude_m: 2, period_s: 7 }, direction_deg: 135, ramp_s: 0 }, ...(findParam('mooring.enabled') ? { mooring: { enabled: false } } : {}) }, 3);
if (!only && findParam('mooring.enabled')) await shot('moored', { mooring: { enabled: true, line_length_m: 210 }, ...(findParam('sea.type') ? { sea: { type: 'regular', regular: { amplitude_m: 1, period_s: 8 } } } : {}) }, 6, 5);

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
