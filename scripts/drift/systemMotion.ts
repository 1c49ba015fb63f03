/**
 * The coupled frame's predicted wave-frequency motion against the time domain's first harmonic
 * (tests/helpers/systemMotion.ts; docs/hydrodynamics.md §4.6): amplitude and phase per unit wave
 * amplitude of each floating body's surge, sway (body axes at the slow heading) and yaw, and the
 * prediction's error as a share of it, in phase and in quadrature.
 * `npx tsx scripts/drift/systemMotion.ts [--preset wave-mooring-dynamic] [--period 6] [--dir 135]
 * [--amplitude A] [--t-end 600] [--window 300] [--set-json '{"mooring":{"enabled":false}}']`
 */
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { MOTION_NAMES, predictionError, systemMotion } from '../../tests/helpers/systemMotion.ts';

type Scenario = Record<string, unknown>;
const arg = (name: string, dflt: string) => { const k = process.argv.indexOf(name); return k > 0 ? process.argv[k + 1] : dflt; };
const preset = arg('--preset', 'wave-mooring-dynamic');
const s = presetScenario(preset) as Scenario & { sea: Scenario & { regular: Scenario } };
s.sea.direction_deg = Number(arg('--dir', '135'));
if (arg('--period', '')) s.sea.regular.period_s = Number(arg('--period', ''));
if (arg('--amplitude', '')) s.sea.regular.amplitude_m = Number(arg('--amplitude', ''));
// --set-json: merged into the scenario's sections.
if (arg('--set-json', '')) for (const [k, v] of Object.entries(JSON.parse(arg('--set-json', '')) as Record<string, object>)) s[k] = { ...(s[k] as object | undefined), ...v };
const r = systemMotion(s, { tEnd: Number(arg('--t-end', '600')), window: Number(arg('--window', '300')) });
console.log(`${preset} ${String(s.sea.regular.period_s)} s ${String(s.sea.direction_deg)} deg, elevation first harmonic ${r.elevation.toFixed(4)} m`);
const fmt = (v: readonly [number, number]) => `|X| ${Math.hypot(v[0], v[1]).toExponential(4)} arg ${(Math.atan2(v[1], v[0]) * 180 / Math.PI).toFixed(2)} deg`;
for (const b of r.bodies) {
  MOTION_NAMES.forEach((nm, d) => {
    const f = b.frame[d];
    const err = f ? predictionError(b, d) : null;
    console.log(`  ${b.name} ${nm}: time domain ${fmt(b.td[d])} (mean ${b.mean[d].toExponential(3)})${f && err ? `; frame ${fmt(f)}; (td - frame)/frame ${(100 * err[0]).toFixed(2)} % in phase, ${(100 * err[1]).toFixed(2)} % in quadrature` : ''}`);
  });
}
