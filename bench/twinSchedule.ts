/**
 * The wave fit's critical path on two cores, from its own trace (issue 21's <= 15 s goal, measured
 * where the machine is shared: a wall time there measures the other users, not the schedule).
 *
 * Drives the CLI's calibration generator (calibrationSteps) on the wave example in this thread,
 * timing every run in CPU time (process.cpuUsage: one thread, so the process's time is the run's):
 * the batches' points and the generator's own work between them (the start run, the after run,
 * the set-up). Then replays that trace on C cores as the CLI schedules it (src/cli/twinCommands.ts
 * and twinPool.ts): the generator's work and the first batch's first point in the calibrating
 * thread alone (that point decides the worker threads), the rest of each batch on W = C workers,
 * plus the calibrating thread on the batch's k mod W odd ones out; threads sharing the cores
 * equally (processor sharing: n runnable threads on C cores each go at min(1, C / n)). A worker's
 * first run is charged the first run's cold start (the in-thread first run's excess over the median)
 * and 0.1 s of start-up.
 * The wall time it gives is that of two idle cores; the lead's quiet-machine bench is the check.
 *
 *     npx tsx bench/twinSchedule.ts [--cores 2] [--greedy] [--cold S]
 *
 * Both policies of the calibrating thread are replayed: k mod W (twinPool.ts) and greedy (a point
 * whenever every worker is busy: the policy before it); --greedy lists the batches of the latter.
 * --cold S: a worker's first run's extra seconds (default: the traced first run's excess over the
 * median, where the first run is the process's first: a tree whose first batch point is not, say
 * before its slow state was batched, needs it given to compare like with like).
 */
import { readFileSync } from 'node:fs';
import { calibrationSteps, evaluatePoint, type EvaluationContext } from '../src/physics/twin/calibrate.ts';
import { prepareTwin, type TwinSetup } from '../src/physics/twin/twin.ts';
import { parseRecordText } from '../src/physics/twin/record.ts';
import { parseMapArgument } from '../src/physics/twin/channels.ts';
import { measuredSectionFrom } from '../src/physics/twin/scenario.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';

const cores = Number(process.argv[process.argv.indexOf('--cores') + 1]) || 2;
const greedy = process.argv.includes('--greedy');
const coldArg = process.argv.indexOf('--cold');

const cpu = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1e6; };

function waveScenario(): Record<string, unknown> {
  const rec = parseRecordText(readFileSync('examples/twin/wave-response.csv', 'utf8'), 'wave-response.csv');
  if (!rec.ok) throw new Error(rec.message);
  const map = ['time=time (s)', 'eta=wave elevation (cm)', 'heave=heave (m):flip', 'roll=roll (deg)', 'sway=sway (m)'].map((m) => {
    const e = parseMapArgument(m, rec.value.columns);
    if (!e.ok) throw new Error(e.message);
    return e.value;
  });
  const base = presetScenario('wave-mooring')!;
  return { ...base, sea: { ...(base.sea as object), direction_deg: 90 }, measured: measuredSectionFrom('wave-response.csv', rec.value.format, rec.value.columns.map((c) => c.name), rec.value.data, map) };
}

interface Batch { purpose: string; costs: number[] }
/** The trace: the generator's own CPU before each batch (and after the last), each batch's run costs. */
const serial: number[] = [];
const batches: Batch[] = [];
const fits = ['vessel.kg_m', 'damping.roll_damping_ratio', 'damping.b44_quadratic_N_m_s2'].map((path) => ({ path }));
const steps = calibrationSteps(waveScenario(), fits);
let reply: readonly (Float64Array | null)[] = [];
let setup: TwinSetup | null = null, setupFor: EvaluationContext | null = null;
let values: Record<string, number> = {};
let runs = 0, iterations = 0;
for (;;) {
  const t0 = cpu();
  const s = steps.next(reply);
  serial.push(cpu() - t0);
  if (s.done) {
    if (!s.value.ok) throw new Error(JSON.stringify(s.value.issues));
    runs = s.value.value.runs; iterations = s.value.value.iterations;
    values = Object.fromEntries(Object.entries(s.value.value.parameters).map(([p, f]) => [p, f.value]));
    break;
  }
  const b = s.value;
  if (!setup || setupFor !== b.context) {
    const p = prepareTwin(b.context.scenario);
    if (!p.ok) throw new Error('prepare failed');
    setup = p.value; setupFor = b.context;
  }
  const costs: number[] = [];
  const su = setup;
  reply = b.points.map((x) => { const c0 = cpu(); const r = evaluatePoint(su, b.context, x); costs.push(cpu() - c0); return r; });
  batches.push({ purpose: b.purpose, costs });
}

const all = batches.flatMap((b) => b.costs);
const sorted = [...all].sort((a, b) => a - b);
const median = sorted[sorted.length >> 1];
const first = batches[0].costs[0];
const cold = coldArg > 0 ? Number(process.argv[coldArg + 1]) : Math.max(0, first - median);

/**
 * One batch on W workers and the calibrating thread: the workers take points in order as they free
 * up (a free worker's next point is the next undealt one), the calibrating thread its share. With
 * equal runs the dealing order is that of the CLI; the wall time is the processor-sharing makespan,
 * found by dealing the points by a discrete simulation.
 */
function batchWall(costs: number[], coldFor: boolean[], here: number): number {
  const W = coldFor.length - 1;
  // Simulate: W worker slots plus the calibrating thread; each takes its next point when free.
  const rem: number[] = new Array(W + 1).fill(0);
  let next = 0, mine = here, t = 0;
  const give = (i: number) => {
    if (i === W && !(mine > 0)) return;
    if (next < costs.length) {
      if (i === W) mine--;
      rem[i] = costs[next++] + (coldFor[i] ? cold + (i < W ? BOOT : 0) : 0);
      coldFor[i] = false;
    }
  };
  for (let i = 0; i < W; i++) give(i);
  give(W);
  for (;;) {
    const active = rem.map((r, i) => (r > 1e-12 ? i : -1)).filter((i) => i >= 0);
    if (active.length === 0) return t;
    const rate = Math.min(1, cores / active.length);
    const dt = Math.min(...active.map((i) => rem[i])) / rate;
    t += dt;
    for (const i of active) rem[i] -= dt * rate;
    for (const i of active) if (rem[i] <= 1e-12) { rem[i] = 0; give(i); }
  }
}

const W = Math.min(cores, fits.length);
/** A worker thread's start (the bundle loaded, the twin prepared), s: about `node build/cli/seakeep.mjs --help` less `node -e 0`. */
const BOOT = 0.1;
/** The trace replayed with the calibrating thread's policy: its wall time and the rows per batch. */
function replay(greedyHere: boolean): { wall: number; rows: string[] } {
  // Cold: the workers' first runs and, where the slow state's batch starts them all at once, the calibrating thread's.
  const coldFor = [...new Array(W).fill(true), batches[0].purpose === 'slow-state'];
  let wall = 0;
  const rows: string[] = [];
  batches.forEach((b, k) => {
    wall += serial[k];
    const share = (n: number) => (greedyHere ? n : n % W);
    let w: number;
    if (k === 0 && b.purpose === 'slow-state') {
      // The workers start at once and run the batch beside the calibrating thread (twinCommands.ts);
      // the traced first run's cold start is charged to each thread's first run instead.
      w = batchWall([b.costs[0] - cold, ...b.costs.slice(1)], coldFor, share(b.costs.length));
    } else if (k === 0) {
      // The first point timed alone in the calibrating thread, then the workers start.
      const rest = b.costs.slice(1);
      w = b.costs[0] + (rest.length > 1 ? batchWall(rest, coldFor, share(rest.length)) : rest.reduce((a, c) => a + c, 0));
    } else {
      w = b.costs.length > 1 ? batchWall(b.costs, coldFor, share(b.costs.length)) : b.costs[0];
    }
    wall += w;
    rows.push(`${b.purpose} ${b.costs.length}: ${serial[k].toFixed(2)} s serial + ${w.toFixed(2)} s (${((serial[k] + w) / median).toFixed(2)} run times)`);
  });
  wall += serial[batches.length];
  return { wall, rows };
}
const total = serial.reduce((a, b) => a + b, 0) + all.reduce((a, b) => a + b, 0);
console.log(`wave fit: ${runs} runs, ${iterations} iterations; fitted ${JSON.stringify(values)}`);
console.log(`CPU in one thread: ${total.toFixed(2)} s (runs ${all.reduce((a, b) => a + b, 0).toFixed(2)} s, median run ${median.toFixed(3)} s, the first ${first.toFixed(3)} s, a worker's first run charged ${cold.toFixed(3)} s more; the generator's own ${serial.reduce((a, b) => a + b, 0).toFixed(2)} s: ${serial.map((x) => x.toFixed(2)).join(', ')})`);
const mod = replay(false), greedyRun = replay(true);
for (const r of (greedy ? greedyRun : mod).rows) console.log(`  ${r}`);
const load = readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ');
console.log(`critical path on ${cores} idle cores, ${W} workers: ${mod.wall.toFixed(2)} s = ${(mod.wall / median).toFixed(1)} median run times with the calibrating thread on k mod W; ${greedyRun.wall.toFixed(2)} s = ${(greedyRun.wall / median).toFixed(1)} with it greedy; load average ${load}`);
