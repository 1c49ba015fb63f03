/**
 * npm run bench: a fair side-by-side bench of the physics core, written to docs/performance.md.
 * Prints figures and asserts nothing. Rules (issue 12): timed runs are warmed up and repeated in
 * interleaved rounds (A B A B ...), medians with min-max; both integrators produce the same output
 * grid through their own dense output; numeric.js gets an adapter that allocates only the array
 * its API requires; accuracy is measured on every state against a tight reference, and numeric's
 * tolerance is bisected to Seakeep's accuracy. `-- --quick` for fewer rounds and shorter runs.
 */
import { spawnSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import v8 from 'node:v8';
import numeric from 'numeric';
import { prepareScenario, runCsv, type Prepared } from '../src/physics/system/run.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';
import type { Simulation } from '../src/physics/system/simulation.ts';
import { SimHost } from '../src/worker/host.ts';
import { fmt } from './harness.ts';
import { sweepsBench } from './sweeps.ts';
import { twinBench } from './twin.ts';
import { bemBench } from './bem.ts';
import { dynamicLinesBench } from './dynamicLines.ts';

const QUICK = process.argv.includes('--quick');
const ROUNDS = QUICK ? 3 : 5;
const LONG = QUICK ? 120 : 600; // s, the real-time-factor runs
const HORIZON = QUICK ? 30 : 120; // s, the accuracy and numeric runs
const DT = 0.05; // the default output interval
/** "Steps only": a run with its rows 60 s apart (11 in 600 s), so its steps and step-end checks are timed, not its rows. */
const STEPS_ONLY = { simulation: { output_interval_s: 60 } };

type Scenario = Record<string, unknown>;

const PRESET_CASES: { name: string; scenario: Scenario }[] = [
  { name: 'free-roll', scenario: presetScenario('free-roll') as Scenario },
  { name: 'free-vessel perturbed', scenario: { ...presetScenario('free-vessel'), initial: { roll_deg: 3, pitch_deg: 1, z_m: 0.1, u_m_s: 0.2 } } },
  { name: 'wave-mooring', scenario: presetScenario('wave-mooring') as Scenario },
  { name: 'jonswap (200 components)', scenario: presetScenario('jonswap') as Scenario },
];
const withModel = (model: 'bem' | 'closed-form') => PRESET_CASES.map((c) => ({ name: `${c.name}, ${model}`, scenario: { ...c.scenario, hydrodynamics: { model } } }));
/** The presets as they run by default (the built-in BEM database: 110 states). */
const BEM_CASES = withModel('bem');
/** The report's model (12 states): also the one the numeric.js comparison and the original's pattern use. */
const CASES = withModel('closed-form');

function prepare(s: Scenario, over: Record<string, Record<string, unknown>> = {}): Prepared {
  const merged: Scenario = { ...s };
  for (const [k, v] of Object.entries(over)) merged[k] = { ...(s[k] as object ?? {}), ...v };
  const r = prepareScenario(merged);
  if (!r.ok) throw new Error(r.issues.map((i) => `${i.path}: ${i.message}`).join('; '));
  return r.value;
}

function nowMs(): number { return Number(process.hrtime.bigint()) / 1e6; }
function cpuMs(): number { const u = process.cpuUsage(); return (u.user + u.system) / 1000; }

interface Stat { median: number; min: number; max: number }
function stat(xs: number[]): Stat {
  const s = [...xs].sort((a, b) => a - b);
  return { median: s[Math.floor(s.length / 2)], min: s[0], max: s[s.length - 1] };
}
const showStat = (s: Stat, digits = 3) => `${fmt(s.median, digits)} (${fmt(s.min, 2)}-${fmt(s.max, 2)})`;

/**
 * Interleaved rounds: each round runs every job once, in order; returns each job's CPU times (ms:
 * user + system of this process, which a loaded machine distorts far less than wall time). A job
 * is `setup => run`: the setup (prepareScenario and the like) is not timed, the returned run is.
 */
function interleaved(jobs: (() => () => void)[], rounds = ROUNDS, clock: () => number = cpuMs): number[][] {
  const times = jobs.map(() => [] as number[]);
  for (const job of jobs) job()(); // warm-up round
  for (let r = 0; r < rounds; r++) {
    jobs.forEach((job, j) => { const run = job(); const t0 = clock(); run(); times[j].push(clock() - t0); });
  }
  return times;
}

// ------------------------------------------------------------------------------------------------
// Seakeep runs

/**
 * Grid states (12 per row, every DT) of a run to tEnd from Seakeep's dense output: the same
 * output work as numeric's sol.at() (states only; no wave or mooring channels).
 */
function seakeepGrid(p: Prepared, tEnd: number, out: Float64Array): number {
  const integ = p.built.simulation.integrator;
  const n = Math.round(tEnd / DT) + 1;
  // The model may carry more states than the 12 of the vessel (radiation memory, the wave-phase
  // filter): all are integrated, the 12 vessel states are compared.
  const x = new Float64Array(p.built.simulation.model.stateSize);
  for (let k = 0; k < n; k++) {
    const tk = Math.min(k * DT, tEnd);
    while (integ.t < tk) if (!integ.step(Infinity).ok) throw new Error('integration failed');
    integ.interpolate(x, tk);
    out.set(x.subarray(0, 12), 12 * k);
  }
  return n;
}

/** Normalised error on every state: max over states of max|y - ref| / max(range, floor). */
function stateErrors(a: Float64Array, ref: Float64Array, n: number): { maxOverRun: number; atEnd: number; worst: number } {
  const floors = [1e-6, 1e-6, 1e-6, 1e-8, 1e-8, 1e-8, 1e-6, 1e-6, 1e-6, 1e-8, 1e-8, 1e-8];
  let maxOverRun = 0, atEnd = 0, worst = 0;
  for (let i = 0; i < 12; i++) {
    let lo = Infinity, hi = -Infinity, e = 0;
    for (let k = 0; k < n; k++) {
      const r = ref[12 * k + i];
      lo = Math.min(lo, r); hi = Math.max(hi, r);
      e = Math.max(e, Math.abs(a[12 * k + i] - r));
    }
    const scale = Math.max(hi - lo, Math.max(Math.abs(hi), Math.abs(lo)) * 1e-3, floors[i]);
    const end = Math.abs(a[12 * (n - 1) + i] - ref[12 * (n - 1) + i]) / scale;
    if (e / scale > maxOverRun) { maxOverRun = e / scale; worst = i; }
    atEnd = Math.max(atEnd, end);
  }
  return { maxOverRun, atEnd, worst };
}
const STATE_NAMES = ['u', 'v', 'w', 'p', 'q', 'r', 'x', 'y', 'z', 'phi', 'theta', 'psi'];

// ------------------------------------------------------------------------------------------------
// numeric.js

/**
 * numeric.dopri on the same model. The adapter copies y into one reused Float64Array and returns
 * a fresh plain array (numeric keeps every returned array, so one per call is its API's minimum).
 */
function numericRun(p: Prepared, x0: Float64Array, tEnd: number, tol: number, out: Float64Array | null): { steps: number; rows: number } {
  const model = p.built.simulation.model;
  const S = model.stateSize;
  const xs = new Float64Array(S), dx = new Float64Array(S);
  const f = (t: number, y: number[]) => {
    for (let i = 0; i < S; i++) xs[i] = y[i];
    model.derivative(t, xs, dx);
    const r = new Array<number>(S);
    for (let i = 0; i < S; i++) r[i] = dx[i];
    return r;
  };
  const sol = numeric.dopri(0, tEnd, Array.from(x0), f, tol, 1e8);
  const n = Math.round(tEnd / DT) + 1;
  for (let k = 0; k < n; k++) {
    const y = sol.at(Math.min(k * DT, tEnd));
    if (out) for (let i = 0; i < 12; i++) out[12 * k + i] = y[i];
  }
  return { steps: sol.x.length - 1, rows: n };
}

function initialState(p: Prepared): Float64Array {
  const x0 = new Float64Array(p.built.simulation.model.stateSize);
  p.built.simulation.integrator.interpolate(x0, 0);
  return x0;
}

/**
 * Every RHS call (t, x) of a steps-only run to tEnd, in order (rejected steps' stages included):
 * replayed on a fresh model, it costs what the run's RHS calls cost, so "overhead/step" is the
 * step's own work (stepper, controller, step-end checks), not a difference of unrelated states.
 */
function recordRhsCalls(s: Scenario, tEnd: number): { count: number; total: number; stateSize: number; times: Float64Array; states: Float64Array } {
  const sim = prepare(s, STEPS_ONLY).built.simulation;
  const model = sim.model;
  const S = model.stateSize;
  const times: number[] = [], states: number[] = [];
  const before = sim.stats.rhsEvaluations; // the start (set-up, outside the timed runs too)
  const original = model.derivativeAt.bind(model);
  model.derivativeAt = (time, y, dy) => {
    times.push(time[0]);
    for (let j = 0; j < S; j++) states.push(y[j]);
    original(time, y, dy);
  };
  if (!sim.advance(tEnd, () => {})) throw new Error('failed');
  if (times.length !== sim.stats.rhsEvaluations - before) throw new Error('an RHS call went past the recorder');
  return { count: times.length, total: sim.stats.rhsEvaluations, stateSize: S, times: Float64Array.from(times), states: Float64Array.from(states) };
}

// ------------------------------------------------------------------------------------------------
// Allocation while moving (young generation, as tests/core/allocation.test.ts)

function newSpaceUsed(): number {
  for (const s of v8.getHeapSpaceStatistics()) if (s.space_name === 'new_space') return s.space_used_size;
  return NaN;
}

/**
 * Young-generation bytes per step while moving: the slope between a short and a long window (300
 * and 1500 steps), so that what one advance() call allocates (its boxed time argument and the
 * like, ~80 bytes: the 0.3-1 B/step this printed before) cancels and only per-step allocation is
 * left. The least over 5 pairs of windows without a GC in them.
 */
function bytesPerStep(s: Scenario): number {
  const sim = prepare(s).built.simulation;
  const copy = new Float64Array(sim.channels.length);
  const onRow = (row: Float64Array) => { copy.set(row); };
  while (sim.stats.accepted < 6000) sim.advance(sim.time + 5, onRow);
  const window = (steps: number): { bytes: number; steps: number } | null => {
    const s0 = sim.stats.accepted, h0 = newSpaceUsed();
    sim.advance(sim.time + steps * (sim.time / sim.stats.accepted), onRow);
    const h1 = newSpaceUsed();
    return h1 >= h0 ? { bytes: h1 - h0, steps: sim.stats.accepted - s0 } : null; // a GC ran: measure again
  };
  let best = Infinity;
  for (let a = 0; a < 5; a++) {
    const short = window(300), long = window(1500);
    if (short && long && long.steps > short.steps) best = Math.min(best, Math.max(0, (long.bytes - short.bytes) / (long.steps - short.steps)));
  }
  return best;
}

// ------------------------------------------------------------------------------------------------
// The worker's per-frame pattern (SimHost with a fake 60 Hz clock) vs one advance

function workerPattern(s: Scenario, duration: number): () => number {
  let now = 0;
  let timer: (() => void) | null = null;
  let due = 0; // a timer fires at the first frame at or after its time, as setTimeout does
  let rows = 0;
  const host = new SimHost({
    // As the page does: read the rows, hand the buffer back (a transfer both ways in the browser).
    post: (m) => { if (m.type === 'rows') { rows += m.count; host.handle({ type: 'recycle', data: m.data }); } },
    now: () => now,
    setTimer: (cb, ms) => { timer = cb; due = now + ms; return 1; },
    clearTimer: () => { timer = null; },
  });
  // Set-up (load: prepareScenario, the run info, the t0 row) is outside the timed part.
  host.handle({ type: 'load', epoch: 1, scenario: s });
  host.handle({ type: 'play', epoch: 1, from: 0, speed: 1 });
  const frames = Math.round(duration * 60);
  return () => {
    for (let k = 0; k < frames; k++) {
      now += 1000 / 60;
      const cb = timer as (() => void) | null;
      if (cb && now < due) continue;
      timer = null;
      if (cb) cb(); else host.tick();
    }
    return rows;
  };
}

// ------------------------------------------------------------------------------------------------

const md: string[] = [];
const say = (s = '') => { console.log(s); md.push(s); };
const tableMd = (rows: (string | number)[][]) => {
  const cells = rows.map((r) => r.map((c) => (typeof c === 'number' ? fmt(c) : c)));
  say(`| ${cells[0].join(' | ')} |`);
  say(`|${cells[0].map(() => '---').join('|')}|`);
  for (const r of cells.slice(1)) say(`| ${r.join(' | ')} |`);
};

const started = nowMs();
say('# Performance');
say();
say(`Written by \`npm run bench\`${QUICK ? ' (--quick)' : ''} on ${new Date().toISOString().slice(0, 10)}: Node ${process.version}, ${cpus().length} x ${cpus()[0]?.model ?? 'CPU'}.`);
say('The machine that wrote it may be shared and loaded: figures are lower bounds on speed, and');
say(`every timed figure is the CPU time (user + system) of the median of ${ROUNDS} interleaved rounds after a warm-up round,\nwith the min-max range; set-up (prepareScenario) is outside the timed part. The CLI rows are wall times.`);
say();

// 1. Per preset: RHS cost, steps, overhead, rows, real-time factors, allocation.
say(`## Per preset (rtol 1e-6, ${LONG} s simulated, output every ${DT} s)`);
say();
say('- **us/RHS**: one right-hand side, replaying every RHS call (t, x) of the steps-only run in its order on a fresh model (so mooring warm starts and wave caches are those of the run).');
say('- **overhead/step**: per round, the steps-only run minus that replay, over its steps (stepper, controller, step-end checks); the median of the rounds.');
say('- **us/row**: the extra cost of sampling a row (dense output, wave elevation and loads, mooring solves), without CSV text; **us/CSV row** adds the number formatting.');
say('- **x real time**: simulated s per CPU s, steps only (a run whose rows are 60 s apart: steps and step-end checks) / with rows / with CSV text (what `npm run simulate` does, the goal figure).');
say('- **worker/whole**: (with the extra CPU per simulated second: at 1x, per wall second) the worker\'s pattern (SimHost ticks with a 60 Hz clock at 1x, a row every third frame, batched: about seven wakes and posts a second, two or three rows each (BATCH_WALL_S in src/worker/host.ts); the buffer handed back as the page does) over one advance with the same rows; set-up (load, prepareScenario) outside both; 9 rounds over the same simulated time as the other runs (a 60 s free-roll run is under 1 ms, too short to time on a shared machine; `[MODEL=closed-form] npx tsx bench/worker-frames.ts PRESET SPEED SECONDS` splits the extra time into the ticks and the posts, 21 interleaved rounds).');
say('- **B/step**: young-generation bytes per step while moving, the slope between a 300-step and a 1500-step window (so what one advance() call allocates cancels; 0 = allocation-free); tests/core/allocation.test.ts enforces it on every preset.');
say();
const ALL_CASES = [...BEM_CASES, ...CASES];
const perPreset: (string | number)[][] = [['preset', 'us/RHS', 'steps', 'RHS/step', 'overhead/step us', 'us/row', 'us/CSV row', 'x real time steps', 'x rows', 'x CSV', 'worker/whole', 'B/step']];
const goals: Record<string, number> = {};
const WORKER_COLUMN = perPreset[0].indexOf('worker/whole');
for (const c of ALL_CASES) {
  // The RHS at the run's own (t, x), in the run's order (warm starts and caches as in the run).
  const calls = recordRhsCalls(c.scenario, LONG);
  const nRhs = calls.count;
  const rhsJob = () => {
    const model = prepare(c.scenario).built.simulation.model;
    const S = calls.stateSize, xs = calls.states, ts = calls.times;
    const x = new Float64Array(S), dx = new Float64Array(S), time = new Float64Array(1);
    return () => {
      for (let i = 0; i < nRhs; i++) {
        for (let j = 0, o = i * S; j < S; j++) x[j] = xs[o + j];
        time[0] = ts[i];
        model.derivativeAt(time, x, dx);
      }
    };
  };

  let stepsSim: Simulation | null = null;
  // Steps as a run takes them (step-end checks included), rows only every 60 s (STEPS_ONLY).
  const stepsOnly = () => {
    const sim = prepare(c.scenario, STEPS_ONLY).built.simulation;
    stepsSim = sim;
    return () => { if (!sim.advance(LONG, () => {})) throw new Error('failed'); };
  };
  const withRows = () => {
    const sim = prepare(c.scenario).built.simulation;
    const copy = new Float64Array(sim.channels.length);
    return () => { sim.advance(LONG, (row) => { copy.set(row); }); };
  };
  const withCsv = () => {
    const p = prepare(c.scenario);
    return () => {
      let n = 0;
      // As the CLI writes it: rows as bytes (writeRows), the comment lines as text.
      runCsv(p, 'bench', (chunk) => { n += chunk.length; }, { duration: LONG, writeRows: (bytes) => { n += bytes.length; } });
      if (n === 0) throw new Error('no CSV');
    };
  };
  const [tRhs, tSteps, tRows, tCsv] = interleaved([rhsJob, stepsOnly, withRows, withCsv]);
  const cpuCsv = tCsv;
  const usRhs = stat(tRhs.map((t) => (t * 1000) / nRhs));
  const sSteps = stepsSim as unknown as Simulation;
  const steps = sSteps.stats.accepted + sSteps.stats.rejected;
  const rhsPerStep = sSteps.stats.rhsEvaluations / steps;
  const rows = Math.round(LONG / DT) + 1;
  const mSteps = stat(tSteps).median, mRows = stat(tRows).median, mCsv = stat(tCsv).median;
  // Per round: the steps-only run minus the replay of its own RHS calls, over its steps.
  const overhead = stat(tSteps.map((t, i) => ((t - tRhs[i]) * 1000) / steps)).median;
  if (calls.total !== sSteps.stats.rhsEvaluations) throw new Error(`${c.name}: the recorded run made ${calls.total} RHS calls, the timed one ${sSteps.stats.rhsEvaluations}`);
  const bps = bytesPerStep(c.scenario);
  const rtfCsv = stat(cpuCsv.map((ms) => LONG / (ms / 1000)));
  goals[c.name] = rtfCsv.median;
  perPreset.push([
    c.name, showStat(usRhs), `${sSteps.stats.accepted} (+${sSteps.stats.rejected} rejected)`, rhsPerStep, overhead,
    ((mRows - mSteps) * 1000) / rows, ((mCsv - mSteps) * 1000) / rows,
    showStat(stat(tSteps.map((t) => LONG / (t / 1000)))), showStat(stat(tRows.map((t) => LONG / (t / 1000)))),
    showStat(rtfCsv), '', bps,
  ]);
  console.error(`  ${c.name} done (${fmt((nowMs() - started) / 1000)} s)`);
}
// The worker pattern, after every preset's CLI-like runs above: SimHost's calls into the same
// Simulation methods change what V8 compiles for them (in one run the CSV figure of wave-mooring
// dropped from 6.6e3 to 4.0e3 when the worker pattern's ticks changed), and the CLI never runs it.
for (const [k, c] of ALL_CASES.entries()) {
  // Interleaved with one advance producing the same rows; as long as the other runs (a 60 s
  // whole run of free-roll is under 1 ms, too short to time on a shared machine).
  const wDuration = LONG;
  const [tWorker, tWhole] = interleaved([
    () => { const frames = workerPattern(c.scenario, wDuration); return () => { frames(); }; },
    () => { const sim = prepare(c.scenario).built.simulation; const copy = new Float64Array(sim.channels.length); return () => { sim.advance(wDuration, (row) => { copy.set(row); }); }; },
  ], 9);
  const workerRatio = stat(tWorker.map((t, i) => t / tWhole[i])).median; // paired by round
  perPreset[k + 1][WORKER_COLUMN] = `${fmt(workerRatio)} (${fmt(stat(tWorker).median)} vs ${fmt(stat(tWhole).median)} ms, ${wDuration} s: +${fmt((1000 * (stat(tWorker).median - stat(tWhole).median)) / wDuration)} us per simulated s)`;
}
tableMd(perPreset);
say();

// 1b. How accurate the timed runs are: every preset, both models, default tolerances.
say(`## Accuracy of the runs above (default tolerances, ${HORIZON} s, vessel states)`);
say();
say('Error: the maximum over the 12 vessel states of max |y - y_ref| over the run on the output grid, divided by the');
say('state\'s range; reference: the same scenario at rtol 1e-11 (atol 1e-13), checked against rtol 1e-12. The BEM');
say('model\'s memory states are integrated with tolerances derived from their effect on the vessel (docs/hydrodynamics.md).');
say();
const acc: (string | number)[][] = [['preset', 'ref self-check', 'error (run / end, worst state)', 'steps']];
for (const c of ALL_CASES) {
  const n = Math.round(HORIZON / DT) + 1;
  const ref = new Float64Array(12 * n), ref2 = new Float64Array(12 * n), ours = new Float64Array(12 * n);
  const tight = (rtol: number) => prepare(c.scenario, { solver: { rtol, atol_m: 1e-13, atol_rad: 1e-13 } });
  seakeepGrid(tight(1e-11), HORIZON, ref);
  seakeepGrid(tight(1e-12), HORIZON, ref2);
  const p = prepare(c.scenario);
  seakeepGrid(p, HORIZON, ours);
  const e = stateErrors(ours, ref, n);
  acc.push([c.name, fmt(stateErrors(ref, ref2, n).maxOverRun), `${fmt(e.maxOverRun)} / ${fmt(e.atEnd)} (${STATE_NAMES[e.worst]})`, String(p.built.simulation.stats.accepted)]);
}
tableMd(acc);
say();

// 2. Against numeric.dopri at equal accuracy.
say(`## Against numeric.js \`dopri\` at equal accuracy (closed-form model, 12 states; ${HORIZON} s, the same ${DT} s output grid from each one's dense output)`);
say();
say('Reference: Seakeep at rtol 1e-11 (atol 1e-13), checked against rtol 1e-12. Error: the maximum over the 12 states of');
say('max |y - y_ref| over the run, divided by the state\'s range (and at the end time). numeric\'s tolerance is bisected');
say('(in log10, 12 halvings) to the loosest value whose error is at most Seakeep\'s at its default rtol 1e-6.');
say('Each timed run includes the output grid, for both; set-up is outside.');
say();
const cmp: (string | number)[][] = [['preset', 'ref self-check', 'Seakeep error (run / end, worst state)', 'Seakeep ms', 'numeric tol', 'numeric error (run / end)', 'numeric ms', 'numeric / Seakeep', 'steps S / n']];
for (const c of CASES) {
  const n = Math.round(HORIZON / DT) + 1;
  const ref = new Float64Array(12 * n), ref2 = new Float64Array(12 * n), ours = new Float64Array(12 * n), theirs = new Float64Array(12 * n);
  const tight = (rtol: number) => prepare(c.scenario, { solver: { rtol, atol_m: 1e-13, atol_rad: 1e-13 } });
  seakeepGrid(tight(1e-11), HORIZON, ref);
  seakeepGrid(tight(1e-12), HORIZON, ref2);
  const refCheck = stateErrors(ref, ref2, n).maxOverRun;
  const pOurs = prepare(c.scenario);
  seakeepGrid(pOurs, HORIZON, ours);
  const eOurs = stateErrors(ours, ref, n);
  const x0 = initialState(prepare(c.scenario));
  const pNum = prepare(c.scenario);
  // Bisection on log10(tol): error grows with tol (checked: the bracket ends are verified).
  const errAt = (tol: number) => {
    numericRun(pNum, x0, HORIZON, tol, theirs);
    const e = stateErrors(theirs, ref, n);
    if (!Number.isFinite(e.maxOverRun) || !Number.isFinite(e.atEnd)) throw new Error(`${c.name}: numeric's error at tol ${tol} is not finite`);
    return e.maxOverRun;
  };
  let lo = -12, hi = -3; // lo accurate enough, hi not
  if (errAt(10 ** hi) <= eOurs.maxOverRun) lo = hi;
  for (let k = 0; k < 12 && hi - lo > 1e-3; k++) {
    const mid = 0.5 * (lo + hi);
    if (errAt(10 ** mid) <= eOurs.maxOverRun) lo = mid; else hi = mid;
  }
  const tol = 10 ** lo;
  let numSteps = 0;
  numericRun(pNum, x0, HORIZON, tol, theirs);
  const eTheirs = stateErrors(theirs, ref, n);
  const buf = new Float64Array(12 * n);
  let ourSteps = 0;
  const [tOurs, tTheirs] = interleaved([
    () => { const p = prepare(c.scenario); return () => { seakeepGrid(p, HORIZON, buf); ourSteps = p.built.simulation.stats.accepted; }; },
    () => { const p = prepare(c.scenario); return () => { numSteps = numericRun(p, x0, HORIZON, tol, buf).steps; }; },
  ]);
  const ratio = stat(tTheirs.map((t, i) => t / tOurs[i]));
  cmp.push([
    c.name, fmt(refCheck), `${fmt(eOurs.maxOverRun)} / ${fmt(eOurs.atEnd)} (${STATE_NAMES[eOurs.worst]})`, showStat(stat(tOurs)),
    tol.toExponential(2), `${fmt(eTheirs.maxOverRun)} / ${fmt(eTheirs.atEnd)}`, showStat(stat(tTheirs)), showStat(ratio), `${ourSteps} / ${numSteps}`,
  ]);
  console.error(`  numeric ${c.name} done (${fmt((nowMs() - started) / 1000)} s)`);
}
tableMd(cmp);
say();

// 3. The original's restart-every-frame pattern on the same RHS.
say('## The original demos\' pattern: a fresh `numeric.dopri(t, t + 1/60, y, f, 1e-8, 10000)` per 60 Hz frame');
say();
const frameCases = [CASES[0], CASES[2]];
const frameRows: (string | number)[][] = [['preset', 'horizon s', 'original pattern ms', 'Seakeep, rows at 60 Hz, ms', 'original / Seakeep', 'original x real time']];
for (const c of frameCases) {
  const horizon = QUICK ? 10 : 30;
  const x0 = initialState(prepare(c.scenario));
  const frames = horizon * 60;
  const [tOrig, tOurs] = interleaved([
    () => {
      const model = prepare(c.scenario).built.simulation.model;
      const S = model.stateSize;
      const xs = new Float64Array(S), dx = new Float64Array(S);
      const f = (t: number, y: number[]) => { for (let i = 0; i < S; i++) xs[i] = y[i]; model.derivative(t, xs, dx); return Array.from(dx); };
      return () => {
        let y = Array.from(x0);
        for (let k = 0; k < frames; k++) y = numeric.dopri(k / 60, (k + 1) / 60, y, f, 1e-8, 10000).at((k + 1) / 60);
      };
    },
    () => {
      const sim = prepare(c.scenario, { simulation: { output_interval_s: 1 / 60 } }).built.simulation;
      const copy = new Float64Array(sim.channels.length);
      return () => { sim.advance(horizon, (row) => { copy.set(row); }); };
    },
  ], QUICK ? 3 : 5);
  const o = stat(tOrig), s = stat(tOurs);
  frameRows.push([c.name, horizon, showStat(o), showStat(s), o.median / s.median, horizon / (o.median / 1000)]);
}
tableMd(frameRows);
say();

// 4. The CLI: start-up and a short run, vs an empty node.
say('## The CLI (`node scripts/simulate.mjs`, what `npm run simulate` runs; without npm\'s own start-up)');
say();
const spawnMs = (args: string[]) => { const t0 = nowMs(); const r = spawnSync(process.execPath, args, { encoding: 'utf8', maxBuffer: 1 << 28 }); if (r.status !== 0) throw new Error(r.stderr); return nowMs() - t0; };
spawnMs(['scripts/build-cli.mjs']);
// Wall time (the child's CPU is not this process's): medians of 7 interleaved rounds.
const cliTimes = interleaved([
  () => () => { spawnMs(['scripts/simulate.mjs', '--preset', 'free-roll', '--duration', '1']); },
  () => () => { spawnMs(['-e', '0']); },
  () => () => { spawnMs(['scripts/simulate.mjs', '--preset', 'wave-mooring', '--duration', '600']); },
], 7, nowMs);
const cliRows: (string | number)[][] = [['command', 'wall ms'],
  ['`--preset free-roll --duration 1`', showStat(stat(cliTimes[0]))],
  ['`node -e 0`', showStat(stat(cliTimes[1]))],
  ['`--preset wave-mooring --duration 600` (CSV to a pipe)', showStat(stat(cliTimes[2]))],
];
tableMd(cliRows);
say();
say(`free-roll --duration 1 / empty node: ${fmt(stat(cliTimes[0]).median / stat(cliTimes[1]).median)}x.`);
say();

for (const line of twinBench(QUICK)) say(line);

say('## Goal figures (issue 12)');
say();
tableMd([
  ['figure', 'measured (median)'],
  ...(['bem', 'closed-form'] as const).flatMap((m) => [
    [`wave-mooring (${m}), 600 s, default rows, CSV, sim s per CPU s`, goals[`wave-mooring, ${m}`]],
    [`jonswap 200 components (${m}), 600 s, default rows, CSV, sim s per CPU s`, goals[`jonswap (200 components), ${m}`]],
    [`free-roll (${m}), default rows, CSV, sim s per CPU s`, goals[`free-roll, ${m}`]],
  ]),
  ['CLI `--duration 1` wall ms / empty node', `${fmt(stat(cliTimes[0]).median)} / ${fmt(stat(cliTimes[1]).median)}`],
]);
say();
// 5. Issue 24: whole processes, sweeps, Parquet (its own file).
md.push(...await sweepsBench(QUICK));
// 6. Issue 22: the BEM solver against Capytaine, and the page's solve (its own file).
md.push(...await bemBench(QUICK));
// 7. Issue 23: dynamic lines, against MoorDyn 2.7.2, and the page with them (its own file).
md.push(...await dynamicLinesBench(QUICK));

say(`Bench wall time: ${fmt((nowMs() - started) / 1000)} s.`);
if (!QUICK) writeFileSync(new URL('../docs/performance.md', import.meta.url), md.join('\n') + '\n');
