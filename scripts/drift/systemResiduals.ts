/**
 * The mean load the first-order model leaves on a SYSTEM of bodies with the drift model off,
 * against the physical mean drift of the same sea (issue 25 item 1 for systems, docs/hydrodynamics.md
 * §4.6): the multi-body presets and wave-mooring-dynamic (or a lone moored body, --presets
 * wave-mooring: its catenary lines' load counted as the world's), each floating body lightly held
 * (tests/helpers/systemDrift.ts), started at the coupled frame's calm equilibrium, in regular beam,
 * head and oblique seas; the mean external load on the system with hydrodynamics.drift = "off"
 * over the one with "mean", each less the same system's in calm water over the same window.
 * `npx tsx scripts/drift/systemResiduals.ts [--presets side-by-side,quay-barge] [--amplitude 0.3] [--period 6]
 * [--pretension-kN 200] [--friction 0] [--t-end 1200] [--window 600] [--dirs 90,180,135] [--dump DIR | --load DIR]`
 * (--amplitude/--period: override the preset's sea; --pretension-kN: every hawser's pretension.)
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { systemDriftResidual, systemDriftResidualOf, type SystemMeanLoad } from '../../tests/helpers/systemDrift.ts';

type Scenario = Record<string, unknown>;
const arg = (name: string, dflt: string) => { const k = process.argv.indexOf(name); return k > 0 ? process.argv[k + 1] : dflt; };
const presets = arg('--presets', 'side-by-side,quay-barge,wave-mooring-dynamic').split(',');
const amplitude = arg('--amplitude', ''), period = arg('--period', ''), pretension = arg('--pretension-kN', '');
const tEnd = Number(arg('--t-end', '1200')), window = Number(arg('--window', '600'));
const dirs = arg('--dirs', '90,180,135').split(',').map(Number);
const dumpDir = arg('--dump', ''), loadDir = arg('--load', '');

console.log('| preset | sea | drift (N, N m) | off / drift |');
console.log('|---|---|---|---|');
for (const name of presets) {
  for (const dir of dirs) {
    const s = presetScenario(name) as Scenario & { sea: Scenario & { regular: Scenario } ; connections?: Scenario[] };
    s.sea.direction_deg = dir;
    if (amplitude) s.sea.regular.amplitude_m = Number(amplitude);
    if (period) s.sea.regular.period_s = Number(period);
    if (pretension && s.connections) for (const c of s.connections) if (c.type === 'hawser') c.pretension_kN = Number(pretension);
    if (arg('--friction', '') && s.connections) for (const c of s.connections) if (c.type === 'fender') c.friction_coefficient = Number(arg('--friction', ''));
    // --dump DIR writes the scenarios run (started at the calm coupled equilibrium); --load DIR runs
    // those instead (the "before" of docs/hydrodynamics.md §4.6: the same starts in a tree without the coupled frame).
    const file = (run: string) => `${dumpDir || loadDir}/${name}-${dir}-${run}.json`;
    const names = ['calm', 'mean', 'off'];
    let on: SystemMeanLoad, off: SystemMeanLoad;
    if (loadDir) ({ on, off } = systemDriftResidualOf(Object.fromEntries(names.map((r) => [r, JSON.parse(readFileSync(file(r), 'utf8')) as Scenario])), { tEnd, window }));
    else {
      const made: Record<string, Scenario> = {};
      ({ on, off } = systemDriftResidual(s, { tEnd, window }, made));
      if (dumpDir) { mkdirSync(dumpDir, { recursive: true }); for (const r of names) writeFileSync(file(r), JSON.stringify(made[r])); }
    }
    const keys: ('fx' | 'fy' | 'mz')[] = ['fx', 'fy', 'mz'];
    const big = keys.filter((k) => Math.abs(on[k]) > 1e-3 * Math.max(Math.abs(on.fx), Math.abs(on.fy), Math.abs(on.mz) / 50));
    const sea = `${(s.sea.regular.amplitude_m as number)} m, ${(s.sea.regular.period_s as number)} s, ${dir} deg`;
    console.log(`| ${name} | ${sea} | ${keys.map((k) => `${k} ${on[k].toFixed(0)}`).join(', ')} | ${big.map((k) => `${k} ${(100 * off[k] / on[k]).toFixed(2)} %`).join(', ')} (off: ${keys.map((k) => off[k].toFixed(0)).join(', ')}) |`);
  }
}
