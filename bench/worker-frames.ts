/**
 * Where the worker pattern's extra time goes (a measurement, not a test):
 * `npx tsx bench/worker-frames.ts [PRESET] [SPEED] [SECONDS]` times 60 s (or SECONDS) of SimHost ticks at a 60 Hz fake
 * clock against one advance with the same rows (set-up outside both, CPU time, medians of 21
 * interleaved rounds), and the same ticks with the post replaced by dropping the batch, which
 * splits the overhead into the frames themselves and the posts (one copy into a handed-back buffer per post).
 */
import { prepareScenario } from '../src/physics/system/run.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';
import { SimHost } from '../src/worker/host.ts';

const preset = process.argv[2] ?? 'free-roll';
const speed = Number(process.argv[3] ?? 1);
const DURATION = Number(process.argv[4] ?? 60);
const scenario = process.env.MODEL ? { ...presetScenario(preset), hydrodynamics: { model: process.env.MODEL } } : presetScenario(preset);
if (!scenario) throw new Error(`no preset ${preset}`);
const cpuMs = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };
let last = 0;

function whole(): void {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error('invalid preset');
  const sim = p.value.built.simulation;
  const copy = new Float64Array(sim.channels.length);
  const t0 = cpuMs();
  sim.advance(DURATION, (row) => { copy.set(row); });
  last = cpuMs() - t0;
}

function ticks(post: boolean): () => void {
  return () => {
    let now = 0;
    let timer: (() => void) | null = null;
    let due = 0; // a timer fires at the first frame at or after its time, as setTimeout does
    // The post hands the buffer back as the page does ('recycle'; a transfer both ways in the browser).
    const host: SimHost = new SimHost({ post: (m) => { if (m.type === 'rows') host.handle({ type: 'recycle', data: m.data }); }, now: () => now, setTimer: (cb, ms) => { timer = cb; due = now + ms; return 1; }, clearTimer: () => { timer = null; } });
    // Without posts: the batch is dropped where flush would copy and post it.
    if (!post) (host as unknown as { flush(): void }).flush = function (this: { batchCount: number }) { this.batchCount = 0; };
    host.handle({ type: 'load', epoch: 1, scenario });
    host.handle({ type: 'play', epoch: 1, from: 0, speed });
    const frames = Math.round((DURATION * 60) / speed);
    const t0 = cpuMs();
    for (let k = 0; k < frames; k++) {
      now += 1000 / 60;
      const cb = timer as (() => void) | null;
      if (cb && now < due) continue;
      timer = null;
      if (cb) cb(); else host.tick();
    }
    last = cpuMs() - t0;
  };
}

const jobs: [string, () => void][] = [['one advance', whole], ['worker ticks', ticks(true)], ['ticks, no posts', ticks(false)]];
const times = new Map<string, number[]>(jobs.map(([n]) => [n, []]));
for (const [, job] of jobs) job();
for (let r = 0; r < 21; r++) for (const [n, job] of jobs) { job(); times.get(n)!.push(last); }
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
const base = median(times.get('one advance')!);
const frames = Math.round((DURATION * 60) / speed);
console.log(`${preset}, ${speed}x, ${DURATION} s simulated, ${frames} frames`);
for (const [n, xs] of times) {
  const m = median(xs);
  console.log(`${n.padEnd(16)} ${m.toFixed(3)} ms  x${(m / base).toFixed(2)}  extra ${(((m - base) * 1000) / frames).toFixed(3)} us/frame`);
}
