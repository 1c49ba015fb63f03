/**
 * The large fuzz run: `npm run fuzz` (10,000 cases by default), or `npm run fuzz -- 50000 SEED`.
 * The same generators and properties as tests/robustness/fuzz.test.ts (and random slicings of the
 * presets, as tests/robustness/slicing.test.ts), counted instead of
 * asserted: every case that fails is counted and the first few are printed with their input.
 * Exit code 1 if any case failed.
 */
import fc from 'fast-check';
import { argvArb, hashArb, scenarioArb, scenarioTextArb, subcommandArgvArb, safeStringify } from '../tests/robustness/arbitraries.ts';
import { checkCli, checkHash, checkScenario, checkText, cleanTmp, newStats, type FuzzStats } from '../tests/robustness/properties.ts';
import { checkSlicing, slicingCaseArb, type SlicingCase } from '../tests/robustness/slicings.ts';
import { checkHull, checkRecord, checkSweep, hullBytesArb, recordTextArb, sweepSpecArb } from '../tests/robustness/entrances.ts';

const total = Number(process.argv[2] ?? 10_000);
const seed = Number(process.argv[3] ?? 20260501);
if (!(total > 0) || !Number.isFinite(seed)) {
  console.error('usage: npm run fuzz -- [CASES] [SEED]');
  process.exit(2);
}

interface Target { name: string; share: number; arb: fc.Arbitrary<unknown>; check: (v: never, s: FuzzStats) => string | null }
const targets: Target[] = [
  { name: 'scenario objects', share: 0.4, arb: scenarioArb, check: (v: unknown, s) => checkScenario(v, s) },
  { name: 'uploaded files (text)', share: 0.2, arb: scenarioTextArb, check: (v: string, s) => checkText(v, s) },
  { name: 'files through the CLI', share: 0.05, arb: scenarioTextArb, check: (v: string, s) => checkText(v, s, true) },
  { name: 'CLI --set arguments', share: 0.2, arb: argvArb, check: (v: string[], s) => checkCli(v, s) },
  { name: 'CLI subcommands', share: 0.05, arb: subcommandArgvArb, check: (v: string[], s) => checkCli(v, s) },
  { name: 'URL hashes', share: 0.1, arb: hashArb, check: (v: string, s) => checkHash(v, s) },
  // Bit-identical rows whatever the slices (Simulation.advance) and the worker's ticks and speed.
  { name: 'random slicings', share: 0.02, arb: slicingCaseArb, check: (v: SlicingCase, s) => { s.ran++; return checkSlicing(v); } },
  // This round's new entrances (issue 26, item 8): measured records, hull files, sweep specifications.
  { name: 'measured records (text)', share: 0.04, arb: recordTextArb, check: (v: string, s) => { s.ran++; return checkRecord(v); } },
  { name: 'hull files (bytes)', share: 0.04, arb: hullBytesArb, check: (v: { name: string; bytes: Uint8Array }, s) => { s.ran++; return checkHull(v); } },
  { name: 'sweep specifications', share: 0.02, arb: sweepSpecArb, check: (v: unknown, s) => { s.ran++; return checkSweep(v); } },
];

const t0 = performance.now();
let tried = 0, failed = 0;
console.log(`seakeep fuzz: ${total} cases, seed ${seed}`);
for (const [k, target] of targets.entries()) {
  const n = Math.round(total * target.share);
  const stats = newStats();
  const t = performance.now();
  let fails = 0;
  const samples = fc.sample(target.arb, { numRuns: n, seed: seed + k });
  for (const v of samples) {
    let problem: string | null;
    try { problem = target.check(v as never, stats); } catch (e) { problem = `the harness itself threw ${String(e)}`; }
    if (problem) {
      fails++;
      if (fails <= 5) console.log(`  FAIL ${target.name}: ${problem}\n    input: ${safeStringify(v).slice(0, 400)}`);
    }
  }
  tried += n;
  failed += fails;
  const s = (performance.now() - t) / 1000;
  console.log(`${target.name.padEnd(24)} ${String(n).padStart(6)} tried ${String(fails).padStart(4)} failed | ${stats.rejected} rejected, ${stats.ran} ran (${stats.integrationFailures} stopped with an integration error, ${stats.slow} over the wall budget), ${stats.messagesWithoutPath} messages rely on the printed path, worst ${stats.worstWallPerSimSecond.toFixed(2)} s wall per simulated s | ${s.toFixed(1)} s`);
  if (process.env.FUZZ_VERBOSE) for (const [k, c] of [...stats.unnamed].sort((a, b) => b[1] - a[1]).slice(0, 30)) console.log(`    ${c} x ${k}`);
}
cleanTmp();
console.log(`total: ${tried} tried, ${failed} failed, ${((performance.now() - t0) / 1000).toFixed(1)} s`);
process.exitCode = failed === 0 ? 0 : 1;
