/* eslint-disable @typescript-eslint/no-explicit-any -- page-side debug hooks are untyped */
/**
 * `npm run bench:page` (builds first): the page's own costs in headless Chromium under SwiftShader,
 * printed (measurements, not tests; moved out of the e2e suite, where they took 25 s of its time
 * and asserted little):
 * - CPU of the whole browser (every Chromium process, from /proc) per second: playing at 8 fps,
 *   and paused after the page has settled (a paused page draws nothing: ~0);
 * - the frame rate at 1280x800 with `auto` quality, uncapped, and the level it settles at;
 * - main-thread time of a live sea change on jonswap (200 components, Hs 2 -> 3 m): the 'changed'
 *   message and the frames before and during the cross-fade.
 * Linux only (reads /proc/PID/stat). Writes docs/performance-page.md.
 */
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { Page } from 'playwright-core';
import { presetScenario } from '../src/physics/scenario/presets.ts';
import { closeBrowser, DIST, launch, scenarioHash, serveDist, typeIntoField } from '../tests/e2e/harness.ts';

const WAVE = { sea: { type: 'regular', regular: { amplitude_m: 1, period_s: 6 }, direction_deg: 135, ramp_s: 0 }, mooring: { enabled: false }, initial: { roll_deg: 3 } };
const TICKS = 100; // USER_HZ: /proc/PID/stat's unit

/** CPU seconds used so far by every Chromium process. */
function chromiumCpu(): number {
  const out = execFileSync('ps', ['-eo', 'pid,comm']).toString().trim().split('\n').slice(1);
  let s = 0;
  for (const line of out) {
    const [pid, comm] = line.trim().split(/\s+/);
    if (!/chrom/i.test(comm ?? '')) continue;
    try {
      const f = readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
      s += (Number(f[11]) + Number(f[12])) / TICKS;
    } catch { /* exited */ }
  }
  return s;
}

const state = (page: Page) => page.evaluate(() => (window as any).__seakeep.state());
const act = (page: Page, name: string) => page.evaluate((n) => (document.querySelector(`[data-action="${n}"] button`) as HTMLButtonElement).click(), name);
const waitT = (page: Page, t: number) => page.waitForFunction((tt) => (window as any).__seakeep.state().t >= tt, t, { timeout: 60000, polling: 100 });

async function cpuOver(ms: number): Promise<number> {
  const c0 = chromiumCpu(), t0 = Date.now();
  await new Promise((r) => setTimeout(r, ms));
  return (chromiumCpu() - c0) / ((Date.now() - t0) / 1000);
}

const lines: string[] = [];
const say = (line: string) => { console.log(line); lines.push(`- ${line}`); };
const site = await serveDist();
{
  // What a first visit downloads: the page's script and its worker (the built site), and the single file.
  const entry = /<script[^>]+src="\.\/(assets\/index-[^"]+\.js)"/.exec(readFileSync(join(DIST, 'index.html'), 'utf8'))?.[1] ?? '';
  const page = readFileSync(join(DIST, entry));
  const worker = readFileSync(join(DIST, 'assets', /worker-[\w-]+\.js/.exec(page.toString('utf8'))?.[0] ?? ''));
  const single = readFileSync(join(DIST, 'seakeep.html'));
  const kB = (b: Buffer) => `${(b.length / 1024).toFixed(0)} kB (${(gzipSync(b).length / 1024).toFixed(0)} kB gzipped)`;
  say(`sizes: page script ${kB(page)}, its worker ${kB(worker)}, single-file page ${kB(single)}`);
}
const b = await launch({ width: 1280, height: 800 });
try {
  {
    const page = await b.context.newPage();
    await page.goto(`${site.url}?autoplay=0&fps=8${scenarioHash(presetScenario('wave-mooring'))}`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 45000 });
    await act(page, 'play');
    await waitT(page, 1);
    const playing = await cpuOver(5000);
    await act(page, 'pause');
    await new Promise((r) => setTimeout(r, 2000)); // the page draws for a second after the last change
    const paused = await cpuOver(5000);
    say(`Chromium CPU (every process), wave-mooring at 1280x800: playing at 8 fps ${playing.toFixed(2)} cores; paused ${paused.toFixed(3)} cores`);
    await page.close();
  }
  {
    const page = await b.context.newPage();
    await page.goto(`${site.url}?${scenarioHash(WAVE)}`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'playing', null, { timeout: 45000, polling: 100 });
    await page.waitForTimeout(6000); // let the quality controller settle
    const f0 = (await state(page)).frames, t0 = Date.now();
    await page.waitForTimeout(5000);
    const s = await state(page);
    const fps = ((s.frames - f0) * 1000) / (Date.now() - t0);
    say(`frame rate at 1280x800 (regular wave, auto quality, uncapped): ${fps.toFixed(1)} fps; quality ${JSON.stringify(s.quality)}`);
    await page.close();
  }
  {
    const page = await b.context.newPage();
    await page.goto(`${site.url}?autoplay=0&fps=8&perf=1${scenarioHash(presetScenario('jonswap'))}`);
    await page.waitForFunction(() => (window as any).__seakeep?.state().state === 'paused', null, { timeout: 45000 });
    await act(page, 'play');
    await waitT(page, 4);
    await typeIntoField(page, 'sea.irregular.hs_m', '3');
    await page.waitForFunction(() => (window as any).__seakeep.state().liveEvents.length >= 1, null, { timeout: 30000, polling: 50 });
    const te = (await state(page)).liveEvents[0].t_s as number;
    await waitT(page, te + 6);
    await act(page, 'pause');
    const m = await page.evaluate(() => ({
      change: performance.getEntriesByName('sk-live-change').map((e) => e.duration),
      frames: performance.getEntriesByName('sk-frame').map((e) => ({ at: e.startTime, d: e.duration })),
      drawn: (window as any).__seakeep.drawn() as { t: number; at: number }[],
    }));
    await page.close();
    const split = (lo: number, hi: number) => {
      const ats = m.drawn.filter((x) => x.t >= lo && x.t < hi).map((x) => x.at);
      const d = m.frames.filter((f) => ats.some((a) => Math.abs(a - f.at) < 0.5)).map((f) => f.d).sort((x, y) => x - y);
      return d.length ? `median ${d[Math.floor(d.length / 2)].toFixed(1)} ms, max ${d[d.length - 1].toFixed(1)} ms (${d.length} frames)` : 'no frames';
    };
    say(`live sea change (jonswap, 200 components, Hs 2 -> 3 m), main thread: the 'changed' message ${m.change.map((c) => `${c.toFixed(1)} ms`).join(', ')}; frames before the change ${split(0, te)}; during the blend ${split(te, te + 10)}`);
  }
} finally {
  await b.close();
  await closeBrowser();
  await site.close();
}
writeFileSync(new URL('../docs/performance-page.md', import.meta.url), [
  '# The page\'s performance',
  '',
  `Written by \`npm run bench:page\` on ${new Date().toISOString().slice(0, 10)}: headless Chromium (${process.env.CHROMIUM_PATH ?? '/usr/bin/chromium'}) with SwiftShader, no GPU, ${cpus().length} x ${cpus()[0]?.model ?? 'CPU'}; a shared machine, so lower bounds on speed. One run each (bench/page.ts).`,
  '',
  ...lines,
  '',
].join('\n'));
