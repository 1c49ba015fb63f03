/**
 * Microbench of the CSV number text (issue 12): String(v) against writeShortest on realistic
 * values, the rows of 60 s of each preset at the default 0.05 s interval, in interleaved rounds
 * (medians, min-max; ns per number). Prints figures and asserts nothing; a loaded machine makes
 * them lower bounds on speed. `npx tsx bench/csvFormat.ts [--rounds N] [--chromium]` (Chromium:
 * the same jobs bundled with esbuild, in /usr/bin/chromium through playwright-core).
 */
import { build } from 'esbuild';
import { chromium } from 'playwright-core';
import { prepareScenario } from '../src/physics/system/run.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';
import { measure } from './csvFormatCore.ts';

const argRounds = process.argv.indexOf('--rounds');
const ROUNDS = argRounds > 0 ? Number(process.argv[argRounds + 1]) : 15;
const PRESETS = ['free-roll', 'free-vessel', 'wave-mooring', 'jonswap'];

const rows: Float64Array[] = [];
for (const name of PRESETS) {
  const r = prepareScenario(presetScenario(name));
  if (!r.ok) throw new Error(name);
  r.value.built.simulation.advance(60, (row) => { rows.push(Float64Array.from(row)); });
}
let numbers = 0;
for (const r of rows) numbers += r.length;

const show = (res: ReturnType<typeof measure>) => {
  const base = res[1].median;
  for (const r of res) console.log(`  ${r.name.padEnd(44)} ${r.median.toFixed(1).padStart(7)} ns/number (${r.min.toFixed(1)}-${r.max.toFixed(1)})  ${(base / r.median).toFixed(2)}x vs csvRow  [${r.check}]`);
};

console.log(`${rows.length} rows, ${numbers} numbers (${PRESETS.join(', ')}, 60 s each, every 0.05 s); ${ROUNDS} interleaved rounds`);
console.log(`Node ${process.version} (CPU time):`);
const cpuMs = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };
show(measure(rows, ROUNDS, cpuMs, new TextDecoder('latin1')));

if (process.argv.includes('--chromium')) {
  const bundle = await build({
    entryPoints: [new URL('./csvFormatCore.ts', import.meta.url).pathname],
    bundle: true, write: false, format: 'iife', globalName: 'csvBench', target: 'es2022',
  });
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium', args: ['--no-sandbox'] });
  try {
    const page = await browser.newPage();
    await page.setContent('<html><body></body></html>');
    await page.addScriptTag({ content: bundle.outputFiles[0].text });
    const version = browser.version();
    const res = await page.evaluate(([plain, rounds]) => {
      const rs = (plain as number[][]).map((r) => Float64Array.from(r));
      const g = globalThis as unknown as { csvBench: { measure: typeof measure } };
      return g.csvBench.measure(rs, rounds as number, () => performance.now(), new TextDecoder('latin1'));
    }, [rows.map((r) => Array.from(r)), ROUNDS] as const);
    console.log(`Chromium ${version} (wall time):`);
    show(res);
  } finally {
    await browser.close();
  }
}
