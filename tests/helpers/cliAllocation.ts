/**
 * One measurement of tests/core/allocation.test.ts, run in a process of its own:
 *   node --no-concurrent-recompilation --import tsx tests/helpers/cliAllocation.ts PRESET MODEL [thread]
 * drives the CLI's CSV path (csvRunSteps with CSV bytes to /dev/null through the CLI's file sink,
 * its looks per yield; with `thread`, the rows to the CSV thread as a long run's are, and this
 * thread's heap measured) and prints JSON: the least young-generation bytes per step of the GC-free
 * windows of 1,024 steps after a warm-up of 3,000 steps, the window's end time and the vessel's
 * largest velocity there (it must be moving: m/s or rad/s).
 */
import { PerformanceObserver } from 'node:perf_hooks';
import v8 from 'node:v8';
import { CLI_LOOKS_PER_YIELD, csvRunSteps, prepareScenario } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { CLI_MAX_BYTES, STEPS_PER_CLOCK_CHECK } from '../../src/physics/scenario/limits.ts';
import { openSink } from '../../src/cli/output.ts';
import { CsvThread } from '../../src/cli/csvThread.ts';
import { NU } from '../../src/physics/body/forceModel.ts';

const [preset, model, how] = process.argv.slice(2);
const base = presetScenario(preset) as { simulation?: object };
const p = prepareScenario({ ...base, hydrodynamics: { model }, simulation: { ...base.simulation, duration_s: 50000 } });
if (!p.ok) throw new Error(JSON.stringify(p.issues));
const sim = p.value.built.simulation;
const newSpace = () => v8.getHeapSpaceStatistics().find((s) => s.space_name === 'new_space')!.space_used_size;
let gcs = 0;
new PerformanceObserver((list) => { gcs += list.getEntries().length; }).observe({ entryTypes: ['gc'] });
const settle = () => new Promise((resolve) => setImmediate(resolve));
const sink = openSink('/dev/null', { stdout: () => undefined, stderr: () => undefined });
const thread = how === 'thread' ? new CsvThread(sink.fd!, sink.target, sim.channels.length) : null;
const steps = csvRunSteps(p.value, 'simulate', (c) => sink.write(c), {
  writeRows: (bytes) => sink.writeBytes(bytes), looksPerYield: CLI_LOOKS_PER_YIELD, maxBytes: CLI_MAX_BYTES, shouldStop: () => null,
  ...(thread ? { rowSink: thread } : {}),
});
const perWindow = Math.ceil(1024 / (STEPS_PER_CLOCK_CHECK * CLI_LOOKS_PER_YIELD));
while (sim.stats.accepted < 3000) steps.next();
const o0 = newSpace(), o1 = newSpace();
const overhead = Math.max(0, o1 - o0);
let best: { perStep: number; steps: number; time: number; speed: number } | null = null;
const measured: { perStep: number; steps: number; time: number; speed: number }[] = [];
const windows: string[] = [];
for (let attempt = 0; attempt < 12; attempt++) {
  await settle();
  const g = gcs, s0 = sim.stats.accepted, h0 = newSpace();
  // Whole yields until the window holds 1,024 steps (a look is STEPS_PER_CLOCK_CHECK units of
  // work, a step or a row each: with rows as dense as steps a yield covers fewer steps).
  for (let i = 0; i < perWindow || sim.stats.accepted - s0 < 1024; i++) steps.next();
  const h1 = newSpace(), n = sim.stats.accepted - s0;
  await settle();
  if (gcs !== g || h1 < h0) { windows.push('gc'); continue; }
  const y = sim.integrator.y;
  const r = { perStep: Math.max(0, h1 - h0 - overhead) / n, steps: n, time: sim.time, speed: Math.max(...[0, 1, 2, 3, 4, 5].map((i) => Math.abs(y[NU + i]))) };
  windows.push(r.perStep.toFixed(1));
  measured.push(r);
}
// The earliest window within 0.5 B/step of the least (measured early in the run, not wherever
// the noise puts the minimum).
if (measured.length > 0) {
  const least = Math.min(...measured.map((r) => r.perStep));
  best = measured.find((r) => r.perStep <= least + 0.5)!;
}
thread?.close();
sink.close();
if (best === null) throw new Error('no GC-free window');
process.stdout.write(JSON.stringify({ ...best, windows: windows.join(' ') }));
