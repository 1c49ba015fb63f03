/**
 * The mean load the first-order model leaves with the drift model off, against the physical mean
 * drift of the same sea (issue 25 item 1, docs/hydrodynamics.md §4.6): a softly moored barge
 * (tests/helpers/softMooring.ts: 200 s in surge and sway, 100 s in yaw, 5 % damping) in regular
 * seas, per hydrodynamic model, the mean mooring load with hydrodynamics.drift = "off" over the one
 * with "mean" (the closed form, which has no drift data, over the built-in database's).
 * `npx tsx scripts/drift/residuals.ts [--periods 4.5,6] [--amplitude 0.5] [--mooring-zeta 0.05] [--models convolution]
 * [--max-step 0.1]`; prints a Markdown table (--models: the models whose label contains one of these words; --max-step: the
 * solver's largest step). The mooring's damper acts on the whole velocity, wave-frequency motion included,
 * which the frame's RAOs leave out: --mooring-zeta 0 shows the residual without it (§4.6).
 */
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { meanLoadOnSoftMooring } from '../../tests/helpers/softMooring.ts';
import { importedBuiltinCopy } from '../../tests/helpers/importedCopy.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';

type Scenario = Record<string, unknown>;
const arg = (name: string, dflt: string) => { const k = process.argv.indexOf(name); return k > 0 ? process.argv[k + 1] : dflt; };
const periods = arg('--periods', '4.5,6').split(',').map(Number);
const amplitude = Number(arg('--amplitude', '0.5'));
const opts = { yawPeriodS: 100, zeta: Number(arg('--mooring-zeta', '0.05')) };
const only = arg('--models', '').split(',').filter((w) => w !== '');
const maxStep = arg('--max-step', '');

function regular(direction: number, period: number, drift: string, hydrodynamics: Scenario): Scenario {
  const s = presetScenario('beam-sea') as Scenario;
  const solver = maxStep === '' ? {} : { solver: { max_step_s: Number(maxStep) } };
  return { ...s, ...solver, sea: { type: 'regular', direction_deg: direction, ramp_s: 30, regular: { amplitude_m: amplitude, period_s: period } }, hydrodynamics: { ...hydrodynamics, drift } };
}

const models: { label: string; extra: Scenario; hydro: () => HydroDatabase | null; ownDrift: boolean }[] = [
  { label: 'built-in, state-space', extra: {}, hydro: () => null, ownDrift: true },
  { label: 'built-in, convolution', extra: { radiation: 'convolution' }, hydro: () => null, ownDrift: true },
  { label: 'imported copy', extra: {}, hydro: () => importedBuiltinCopy(3), ownDrift: true },
  { label: 'closed form', extra: { model: 'closed-form' }, hydro: () => null, ownDrift: false },
];
const dirs: [string, number, ('fx' | 'fy' | 'mz')[]][] = [['beam', 90, ['fy']], ['head', 180, ['fx']], ['oblique 135', 135, ['fx', 'fy', 'mz']]];
console.log(`| T (s) | sea | model | drift (N, N m) | off / drift |`);
console.log('|---|---|---|---|---|');
for (const T of periods) {
  for (const [name, dir, dofs] of dirs) {
    const ref = meanLoadOnSoftMooring(regular(dir, T, 'mean', {}), null, opts);
    for (const m of models.filter((x) => only.length === 0 || only.some((w) => x.label.includes(w)))) {
      const on = m.ownDrift && m.label !== 'built-in, state-space' ? meanLoadOnSoftMooring(regular(dir, T, 'mean', m.extra), m.hydro(), opts) : ref;
      const off = meanLoadOnSoftMooring(regular(dir, T, 'off', m.extra), m.hydro(), opts);
      const fmt = (d: 'fx' | 'fy' | 'mz') => `${d} ${(100 * off[d] / on[d]).toFixed(2)} %`;
      console.log(`| ${T} | ${name} | ${m.label} | ${dofs.map((d) => `${d} ${on[d].toFixed(0)}`).join(', ')} | ${dofs.map(fmt).join(', ')} |`);
    }
  }
}
