/**
 * Worker-side cost of a live change (npx tsx bench/liveChange.ts): the check when it arrives
 * (validation and a trial build), the advance over the output interval that applies it (rebuild
 * of the vessel model, sea and lines, integrator restart), and
 * the cost of simulating through a sea cross-fade (two component sets) against a plain run.
 * Wall-clock medians on this machine (a lower bound on a loaded one); the same code runs in the
 * browser's worker.
 */
import { addChange, prepareScenario } from '../src/physics/system/run.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';

const median = (a: number[]) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];

function change(name: string, preset: string, set: Record<string, unknown>): void {
  const costs: number[] = [], checks: number[] = [];
  for (let rep = 0; rep < 15; rep++) {
    const p = prepareScenario(presetScenario(preset));
    if (!p.ok) throw new Error(p.issues.map((i) => i.message).join('; '));
    const sim = p.value.built.simulation;
    sim.advance(30, () => {});
    const te = sim.earliestChangeTime;
    const c0 = performance.now();
    const issues = addChange(p.value, te, set);
    if (rep >= 5) checks.push(performance.now() - c0);
    if (issues.length) throw new Error(issues[0].message);
    const t0 = performance.now();
    sim.advance(te, () => {});
    if (rep >= 5) costs.push(performance.now() - t0);
  }
  console.log(`${name.padEnd(44)} checked when it arrives ${median(checks).toFixed(2)} ms, applied ${median(costs).toFixed(2)} ms (medians of 10; max ${Math.max(...checks).toFixed(2)} / ${Math.max(...costs).toFixed(2)} ms)`);
}

function blend(name: string, preset: string, set: Record<string, unknown>): void {
  const withBlend: number[] = [], without: number[] = [];
  for (let rep = 0; rep < 5; rep++) {
    for (const on of [false, true]) {
      const p = prepareScenario(presetScenario(preset));
      if (!p.ok) throw new Error('invalid');
      const sim = p.value.built.simulation;
      sim.advance(30, () => {});
      if (on) addChange(p.value, sim.earliestChangeTime, set);
      const t0 = performance.now();
      sim.advance(40, () => {});
      (on ? withBlend : without).push(performance.now() - t0);
    }
  }
  console.log(`${name.padEnd(44)} 10 s simulated through the 10 s blend ${median(withBlend).toFixed(1)} ms, without a change ${median(without).toFixed(1)} ms`);
}

change('wave-mooring: amplitude 0.5 -> 1 m', 'wave-mooring', { 'sea.regular.amplitude_m': 1 });
change('wave-mooring: direction -> 90 deg', 'wave-mooring', { 'sea.direction_deg': 90 });
change('jonswap: Hs 2 -> 3 m (200 components)', 'jonswap', { 'sea.irregular.hs_m': 3 });
change('wave-mooring: fullness 0.5 -> 0.6', 'wave-mooring', { 'vessel.fullness': 0.6 });
change('wave-mooring: roll 10 deg (no rebuild)', 'wave-mooring', { 'initial.roll_deg': 10 });
blend('jonswap: Hs 2 -> 3 m', 'jonswap', { 'sea.irregular.hs_m': 3 });
blend('wave-mooring: amplitude 0.5 -> 1 m', 'wave-mooring', { 'sea.regular.amplitude_m': 1 });
