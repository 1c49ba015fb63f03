/**
 * npm run bench: speed and allocation of the physics core, and a comparison with numeric.js's
 * dopri (the original demos' engine) on the same right-hand side. Prints figures; asserts nothing.
 * Run with --expose-gc (the npm script does) for the heap figures.
 */
import numeric from 'numeric';
import { prepareScenario, type Prepared } from '../src/physics/run.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';
import { fmt, gc, table, wall } from './harness.ts';
import { createCatenaryResult, solveCatenary } from '../src/physics/mooring/catenary.ts';

function prepare(preset: string, overrides: Record<string, unknown> = {}): Prepared {
  const s = presetScenario(preset);
  if (!s) throw new Error(`no preset ${preset}`);
  const r = prepareScenario({ ...s, ...overrides });
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('; '));
  return r.value;
}

/**
 * States of a run sampled every `dt` up to tEnd, from the dense output, into one preallocated
 * buffer (sample k is buffer.subarray(12 k, 12 k + 12)), as a consumer of the API would.
 */
function sampled(p: Prepared, tEnd: number, dt: number): Float64Array[] {
  const integ = p.built.simulation.integrator;
  const n = Math.floor(tEnd / dt + 1e-9) + 1;
  const buffer = new Float64Array(12 * n);
  const views: Float64Array[] = new Array(n);
  for (let k = 0; k < n; k++) views[k] = buffer.subarray(12 * k, 12 * k + 12);
  const run = wall(() => {
    for (let k = 0; k < n; k++) {
      const tk = k * dt;
      while (integ.t < tk - 1e-12) if (!integ.step(tEnd).ok) throw new Error('integration failed');
      integ.interpolate(views[k], tk);
    }
  });
  lastSampledMs = run.ms;
  return views;
}
let lastSampledMs = 0;

/** Largest error in roll (rad) against a reference over matching samples. */
function maxRollError(a: ArrayLike<number>[], ref: ArrayLike<number>[]): number {
  let e = 0;
  for (let i = 0; i < Math.min(a.length, ref.length); i++) e = Math.max(e, Math.abs(a[i][9] - ref[i][9]));
  return e;
}

function benchFreeBarge(): void {
  const preset = 'free-roll';
  const tol = { solver: { rtol: 1e-6 } };
  console.log(`\n== ${preset} at rtol 1e-6 ==`);

  // RHS evaluations per second.
  const p0 = prepare(preset, tol);
  const model = p0.built.simulation.model;
  const x = Float64Array.of(0.01, 0.02, 0.01, 0.02, 0.001, 0.001, 1, 2, 0.1, 0.08, 0.01, 0.1);
  const dx = new Float64Array(12);
  for (let i = 0; i < 200_000; i++) model.derivative(i * 1e-3, x, dx);
  const nRhs = 2_000_000;
  const rhs = wall(() => { for (let i = 0; i < nRhs; i++) model.derivative(i * 1e-3, x, dx); });
  const rhsPerSecond = nRhs / (rhs.ms / 1000);

  // Whole run, simulated seconds per wall second.
  const duration = 3600;
  const p1 = prepare(preset, tol);
  const sim = p1.built.simulation;
  let rows = 0;
  const run = wall(() => sim.advance(duration, () => { rows++; }));
  const stats = sim.stats;

  // Heap growth over a long run (6 simulated hours) and bytes per step.
  const p2 = prepare(preset, tol);
  const sim2 = p2.built.simulation;
  sim2.advance(600, () => undefined);
  gc();
  const heap0 = process.memoryUsage().heapUsed;
  const steps0 = sim2.stats.accepted;
  sim2.advance(600 + 6 * 3600, () => undefined);
  const heap1 = process.memoryUsage().heapUsed;
  gc();
  const heapRetained = process.memoryUsage().heapUsed - heap0;
  const steps = sim2.stats.accepted - steps0;
  // The stepper and right-hand side alone (no output rows), without GC in between.
  const integ = sim2.integrator;
  for (let i = 0; i < 20_000; i++) integ.step(1e9);
  gc();
  const h2 = process.memoryUsage().heapUsed;
  const nSteps = 200_000;
  for (let i = 0; i < nSteps; i++) integ.step(1e9);
  const stepBytes = (process.memoryUsage().heapUsed - h2) / nSteps;

  // Accuracy against a tight reference (rtol 1e-12) over 600 s, sampled at 60 Hz.
  const horizon = 600, frame = 1 / 60;
  const ref = sampled(prepare(preset, { solver: { rtol: 1e-12, atol_m: 1e-14, atol_rad: 1e-14 } }), horizon, frame);
  const pOurs = prepare(preset, tol);
  const oursValue = sampled(pOurs, horizon, frame);
  const ours = { value: oursValue, ms: lastSampledMs };
  const oursErr = maxRollError(ours.value, ref);

  // numeric.js dopri with the same RHS (arrays in and out, as numeric needs).
  const f = (t: number, y: number[]) => { model.derivative(t, Float64Array.from(y), dx); return Array.from(dx); };
  const y0 = Array.from(ref[0]);
  // Work-precision: numeric's tolerance is absolute on the whole mixed-unit state; find the loosest
  // that is at least as accurate as ours, for an equal-accuracy comparison.
  const numericRuns = [1e-5, 1e-6, 1e-7, 1e-8, 1e-9].map((numericTol) => {
    const whole = wall(() => {
      const sol = numeric.dopri(0, horizon, y0, f, numericTol, 1e7);
      return ref.map((_, k) => sol.at(k * frame));
    });
    return { numericTol, ms: whole.ms, err: maxRollError(whole.value, ref) };
  });
  const equal = numericRuns.find((r) => r.err <= oursErr) ?? numericRuns[numericRuns.length - 1];
  // The original's pattern: a fresh dopri(t, t + 1/60) per 60 Hz frame, tol 1e-8, maxit 10000.
  const perFrameHorizon = 60;
  const perFrame = wall(() => {
    let y = y0;
    const states: number[][] = [y];
    for (let k = 0; k < perFrameHorizon * 60; k++) {
      y = numeric.dopri(k * frame, (k + 1) * frame, y, f, 1e-8, 10000).at((k + 1) * frame);
      states.push(y);
    }
    return states;
  });
  const perFrameErr = maxRollError(perFrame.value, ref);
  const pShort = prepare(preset, tol);
  const oursShortValue = sampled(pShort, perFrameHorizon, frame);
  const oursShort = { value: oursShortValue, ms: lastSampledMs };

  console.log(table([
    ['figure', 'value'],
    ['RHS evaluations per second', rhsPerSecond],
    ['simulated s per wall s (3600 s run)', duration / (run.ms / 1000)],
    ['steps taken (3600 s)', stats.accepted],
    ['rejected steps (3600 s)', stats.rejected],
    ['RHS evaluations (3600 s)', stats.rhsEvaluations],
    ['heap retained after GC over 6 h simulated (bytes)', heapRetained],
    ['bytes allocated per step, whole run loop incl. 20 rows/step (no GC)', (heap1 - heap0) / steps],
    ['bytes allocated per step, stepper + RHS (no GC)', stepBytes],
  ]));
  console.log('\nAgainst numeric.js dopri on the same RHS (roll error vs an rtol 1e-12 reference, 60 Hz samples):');
  console.log(table([
    ['engine', 'horizon s', 'wall ms', 'max roll error rad', 'speed-up of Seakeep'],
    ['seakeep dopri5 rtol 1e-6', horizon, ours.ms, oursErr, 1],
    ...numericRuns.map((r) => [`numeric.dopri whole run tol ${r.numericTol}${r === equal ? ' (equal accuracy)' : ''}`, horizon, r.ms, r.err, r.ms / ours.ms]),
    ['seakeep dopri5 rtol 1e-6', perFrameHorizon, oursShort.ms, maxRollError(oursShort.value, ref), 1],
    ['numeric.dopri per 1/60 s frame (original)', perFrameHorizon, perFrame.ms, perFrameErr, perFrame.ms / oursShort.ms],
  ]));
  console.log(`rows written in the 3600 s run: ${rows}; real-time factor target >= 20000: ${fmt(duration / (run.ms / 1000))}`);
}

/** Cost per RHS and real-time factor of a preset (rtol 1e-6), with its loads models in place. */
function benchPreset(preset: string, overrides: Record<string, unknown> = {}, duration = 600): (string | number)[] {
  const p = prepare(preset, { ...overrides });
  const sim = p.built.simulation;
  const model = sim.model;
  const x = Float64Array.of(0.01, 0.02, 0.01, 0.02, 0.001, 0.001, 1, 2, 0.1, 0.08, 0.01, 0.1);
  const dx = new Float64Array(12);
  for (let i = 0; i < 20_000; i++) model.derivative(100 + i * 1e-3, x, dx);
  const n = 100_000;
  const rhs = wall(() => { for (let i = 0; i < n; i++) model.derivative(100 + i * 1e-3, x, dx); });
  const run = wall(() => sim.advance(duration, () => undefined));
  if (sim.failure) throw new Error(sim.failure.message);
  return [preset, (rhs.ms * 1000) / n, duration / (run.ms / 1000), sim.stats.accepted, sim.stats.rhsEvaluations];
}

function benchSeaAndMooring(): void {
  console.log('\n== presets with waves and moorings, rtol 1e-6 (600 s simulated) ==');
  console.log(table([
    ['preset', 'us per RHS', 'sim s per wall s', 'steps', 'RHS evals'],
    benchPreset('head-sea'),
    benchPreset('jonswap', { sea: { type: 'jonswap', direction_deg: 180, ramp_s: 30, irregular: { hs_m: 2, tp_s: 8, gamma: 3.3, components: 200, seed: 1 } } }),
    benchPreset('wave-mooring'),
    benchPreset('mooring-offset'),
  ]));

  // Single-line solves: cold (no warm start) and warm (a small span change from the last answer).
  const r = createCatenaryResult();
  const n = 200_000;
  const cold = wall(() => {
    for (let i = 0; i < n; i++) solveCatenary(r, 180 + (i % 100) * 0.2, 41, 222, 1706, 8.56e8, 0, false);
  });
  solveCatenary(r, 190, 41, 222, 1706, 8.56e8, 0, false);
  const warm = wall(() => {
    for (let i = 0; i < n; i++) solveCatenary(r, 190 + 0.01 * Math.sin(i * 0.01), 41, 222, 1706, 8.56e8, 0, true);
  });
  console.log('\nCatenary line solves per second:');
  console.log(table([
    ['mode', 'solves per second'],
    ['cold (no warm start, spans 180-200 m)', n / (cold.ms / 1000)],
    ['warm (1 cm span changes)', n / (warm.ms / 1000)],
  ]));

  // The original's pattern on the wave-mooring problem: a fresh numeric.dopri per 1/60 s frame.
  const p = prepare('wave-mooring', { solver: { rtol: 1e-6 } });
  const model = p.built.simulation.model;
  const dx = new Float64Array(12);
  const f = (t: number, y: number[]) => { model.derivative(t, Float64Array.from(y), dx); return Array.from(dx); };
  const x0 = new Float64Array(12);
  p.built.simulation.integrator.interpolate(x0, 0);
  const horizon = 30, frame = 1 / 60;
  const original = wall(() => {
    let y = Array.from(x0);
    for (let k = 0; k < horizon * 60; k++) y = numeric.dopri(k * frame, (k + 1) * frame, y, f, 1e-8, 10000).at((k + 1) * frame);
    return y;
  });
  const p2 = prepare('wave-mooring', { solver: { rtol: 1e-6 } });
  const ours = wall(() => p2.built.simulation.advance(horizon, () => undefined));
  console.log(`\nwave-mooring, ${horizon} s: numeric.dopri per 60 Hz frame (the original's pattern) ${fmt(original.ms)} ms = ${fmt(horizon / (original.ms / 1000))}x real time; Seakeep ${fmt(ours.ms)} ms = ${fmt(horizon / (ours.ms / 1000))}x real time`);
}

benchFreeBarge();
benchSeaAndMooring();
