/**
 * Microbench of the wave excitation (issue 12): one right-hand side's wave loads (addLoads) at
 * every RHS call (t, x) of a 600 s jonswap run (200 components), and one output row's wave channels
 * (sampleChannelsAt: elevation and the six loads) at every row of it, both models; CPU time, the
 * least of interleaved rounds, us per call. Prints figures, asserts nothing; a loaded machine
 * makes them lower bounds on speed. `npx tsx bench/waveLoads.ts [rounds, default 12]`.
 */
import { prepareScenario } from '../src/physics/system/run.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';
import type { ForceModel } from '../src/physics/body/forceModel.ts';

const ROUNDS = Number(process.argv[2] ?? 12);
const cpuUs = () => { const u = process.cpuUsage(); return u.user + u.system; };

for (const model of ['bem', 'closed-form']) {
  const p = prepareScenario({ ...presetScenario('jonswap'), hydrodynamics: { model } });
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const sim = p.value.built.simulation;
  const vm = sim.model;
  const wave = vm.forceModels.find((f) => f.id === 'wave') as ForceModel;
  const rhs: { t: number; x: Float64Array }[] = [], rows: { t: number; x: Float64Array }[] = [];
  const derivative = vm.derivativeAt.bind(vm), sample = wave.sampleChannelsAt!.bind(wave);
  vm.derivativeAt = (time, y, dy) => { rhs.push({ t: time[0], x: y.slice() }); derivative(time, y, dy); };
  wave.sampleChannelsAt = (out, o, time, x) => { rows.push({ t: time[0], x: x.slice() }); sample(out, o, time, x); };
  sim.advance(600, () => {});
  vm.derivativeAt = derivative;
  wave.sampleChannelsAt = sample;
  const tau = new Float64Array(6), out = new Float64Array(7), time = new Float64Array(1);
  let bestRhs = Infinity, bestRow = Infinity, check = 0;
  for (let r = 0; r < ROUNDS; r++) {
    let t0 = cpuUs();
    for (const c of rhs) { time[0] = c.t; tau.fill(0); wave.addLoads(tau, time, c.x); check += tau[2]; }
    bestRhs = Math.min(bestRhs, (cpuUs() - t0) / rhs.length);
    t0 = cpuUs();
    for (const c of rows) { time[0] = c.t; wave.sampleChannelsAt!(out, 0, time, c.x); check += out[3]; }
    bestRow = Math.min(bestRow, (cpuUs() - t0) / rows.length);
  }
  console.log(`jonswap (200 components), ${model}: wave loads per RHS ${bestRhs.toFixed(2)} us (${rhs.length} calls), row wave channels ${bestRow.toFixed(2)} us (${rows.length} rows)  [${check.toPrecision(6)}]`);
}
