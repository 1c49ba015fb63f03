/**
 * Figures for docs/robustness.md (issue 14): the worst wall time per simulated second that an
 * accepted scenario costs, the worker's longest tick (the wait of a Pause) on the heaviest
 * accepted scenarios, and the memory of the worker plus the page's row record at 1000x with the
 * largest accepted mooring (Node's process, a proxy for the page).
 *   npm run measure-limits -- [SECONDS_OF_PLAYBACK]
 * Timings on a loaded machine are lower bounds of what a quiet one does.
 */
import { prepareScenario } from '../src/physics/system/run.ts';
import { RECORD_MAX_BYTES, RECORD_MAX_ROWS } from '../src/physics/scenario/limits.ts';
import { validate } from '../src/physics/scenario/sections.ts';
import { RowStore } from '../src/view/store.ts';
import { SimHost } from '../src/worker/host.ts';
import type { FromWorker } from '../src/worker/protocol.ts';
import { mooredWith, spreadLines } from '../tests/limits/helpers.ts';

const playSeconds = Number(process.argv[2] ?? 30);

/** The smallest solver.max_step_s that validation accepts for a scenario family (bisection on log scale). */
function smallestAcceptedStep(make: (step: number) => Record<string, unknown>): number {
  let lo = 1e-4, hi = 1;
  if (validate(make(lo)).ok) return lo;
  for (let i = 0; i < 30; i++) {
    const mid = Math.sqrt(lo * hi);
    if (validate(make(mid)).ok) hi = mid; else lo = mid;
  }
  return hi;
}

const families: [string, (step: number) => Record<string, unknown>][] = [
  ['64 lines', (s) => mooredWith(spreadLines(64), { solver: { max_step_s: s } })],
  ['40 lines, output every 60 s', (s) => mooredWith(spreadLines(40), { solver: { max_step_s: s }, simulation: { output_interval_s: 60 } })],
  ['2000 wave components', (s) => ({ sea: { type: 'jonswap', irregular: { components: 2000 } }, solver: { max_step_s: s } })],
  ['64 lines + 2000 components', (s) => mooredWith(spreadLines(64), { sea: { type: 'jonswap', irregular: { components: 2000 } }, solver: { max_step_s: s } })],
  ['2000 components, output every 1 ms', () => ({ sea: { type: 'jonswap', irregular: { components: 2000 } }, simulation: { output_interval_s: 0.001 } })],
  ['64 lines, output every 1 ms', () => mooredWith(spreadLines(64), { simulation: { output_interval_s: 0.001 } })],
];

console.log('worst wall time per simulated second, accepted scenarios (smallest accepted max_step_s):');
let worst = 0, heaviest: Record<string, unknown> = {};
for (const [name, make] of families) {
  const step = smallestAcceptedStep(make);
  const scenario = make(step);
  const p = prepareScenario(scenario);
  if (!p.ok) { console.log(`  ${name}: refused at build: ${p.issues[0].message}`); continue; }
  const sim = p.value.built.simulation;
  // A few steps at a time (rows may be a minute apart), until 0.05 s (warm-up) then 0.3 s more.
  const to = (t: number) => { while (sim.time < t && sim.advance(1e9, () => undefined, 8)) { /* stepping */ } };
  to(0.05);
  const start = sim.time, t0 = performance.now();
  to(start + 0.3);
  const perSimSecond = (performance.now() - t0) / 1000 / (sim.time - start);
  console.log(`  ${name}: max_step_s ${step.toPrecision(3)} -> ${perSimSecond.toFixed(2)} s wall per simulated second`);
  if (perSimSecond > worst) { worst = perSimSecond; heaviest = scenario; }
}
console.log(`  worst: ${worst.toFixed(2)} s per simulated second (goal < 10)`);

/** The worker with the real clock: the longest tick is the longest a Pause waits. */
function playback(scenario: Record<string, unknown>, seconds: number, speed: number, record: boolean) {
  const timers: (() => void)[] = [];
  let store: RowStore | null = null;
  const host = new SimHost({
    post: (m: FromWorker) => {
      if (m.type === 'loaded' && record) store = new RowStore(m.info.channels, Math.max(1000, Math.min(RECORD_MAX_ROWS, Math.floor(RECORD_MAX_BYTES / (8 * m.info.channels.length)))));
      if (m.type === 'rows' && store && m.count > 0) store.append(m.data, m.count);
    },
    now: () => performance.now(),
    setTimer: (cb) => { timers.push(cb); return 0; },
    clearTimer: () => undefined,
  });
  host.handle({ type: 'load', epoch: 1, scenario });
  host.handle({ type: 'play', epoch: 1, from: 0, speed });
  const end = performance.now() + seconds * 1000;
  let longest = 0, ticks = 0, peakRss = 0;
  const durations: number[] = [];
  while (performance.now() < end && timers.length > 0) {
    const cb = timers.shift()!;
    const t0 = performance.now();
    cb();
    durations.push(performance.now() - t0);
    longest = Math.max(longest, durations[durations.length - 1]);
    ticks++;
    if (ticks % 50 === 0) peakRss = Math.max(peakRss, process.memoryUsage().rss);
  }
  const t0 = performance.now();
  host.handle({ type: 'pause', epoch: 1 });
  const pause = performance.now() - t0;
  durations.sort((a, b) => a - b);
  const pct = (q: number) => durations[Math.min(durations.length - 1, Math.floor(q * durations.length))] ?? NaN;
  return { longest, ticks, pause, peakRss, rows: (store as RowStore | null)?.length ?? 0, p50: pct(0.5), p90: pct(0.9), p99: pct(0.99) };
}

console.log('\nworker ticks (a Pause waits at most one tick):');
for (const [name, s] of [['heaviest accepted above', heaviest], ['40 lines, 1e-4 s steps, output every 60 s', families[1][1](1e-4)]] as const) {
  if (!validate(s).ok) { console.log(`  ${name}: refused by validation`); continue; }
  const r = playback(s, Math.min(10, playSeconds), 1000, false);
  console.log(`  ${name}: ticks p50 ${r.p50.toFixed(1)} / p90 ${r.p90.toFixed(1)} / p99 ${r.p99.toFixed(1)} / max ${r.longest.toFixed(1)} ms over ${r.ticks} ticks; the pause itself ${r.pause.toFixed(2)} ms`);
}

console.log(`\nmemory: worker + row record at 1000x, 64 lines, ${playSeconds} s of playback (Node process, a proxy for the page):`);
const big = mooredWith(spreadLines(64), { simulation: { duration_s: 604800 } });
const m = playback(big, playSeconds, 1000, true);
console.log(`  load average ${(await import('node:os')).loadavg().map((x) => x.toFixed(1)).join(' ')}`);
console.log(`  peak RSS ${(m.peakRss / 1e6).toFixed(0)} MB, ${m.rows} rows recorded (record cap ${RECORD_MAX_BYTES / 1e6} MB), longest tick ${m.longest.toFixed(1)} ms`);
