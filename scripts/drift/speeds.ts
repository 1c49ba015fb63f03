/**
 * Drift speeds and yaw rates (issue 25): per case, the mean surge and sway speed (NED x, y) over
 * the last 100 s, the mean yaw rate over the second half of a run, the yaw at its end and the mean
 * position over its second half (for a moored body: the offset its mean load holds), for the free
 * barge in the wave presets in both hydrodynamic models, oblique seas and imported databases (the
 * Capytaine test file tests/reference/bem/barge_T3.nc and an in-memory copy of the built-in
 * database with its stiffness and inertia, as an imported file has them), and then EVERY preset
 * as it is (`preset NAME`; a multi-body one per body: its channels' prefix names the body).
 * `npx tsx scripts/drift/speeds.ts [--duration 600] [--drift off|mean|newman] [--cases a,b]`
 * Prints a Markdown table. The same file runs on an older tree (the "before" of docs/hydrodynamics.md
 * §4.6: copy it into that tree's scripts/drift/ and leave --drift out where the tree has no drift model).
 */
import { readFileSync } from 'node:fs';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { PRESETS, presetScenario } from '../../src/physics/scenario/presets.ts';
import { readHydroDatabaseWith } from '../../src/physics/hydro/readers/index.ts';
import { readNetcdf4 } from '../../src/physics/hydro/readers/hdf5.ts';
import { readNetcdf3 } from '../../src/physics/hydro/readers/netcdf3.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { importedBuiltinCopy } from '../../tests/helpers/importedCopy.ts';

type Scenario = Record<string, unknown>;
const arg = (name: string, dflt: string) => { const k = process.argv.indexOf(name); return k > 0 ? process.argv[k + 1] : dflt; };
const duration = Number(arg('--duration', '600'));
const drift = arg('--drift', '');
const only = arg('--cases', '').split(',').filter((s) => s);

function merge(a: Scenario, b: Scenario): Scenario {
  const out: Scenario = JSON.parse(JSON.stringify(a));
  for (const [k, v] of Object.entries(b)) {
    out[k] = v && typeof v === 'object' && !Array.isArray(v) && out[k] && typeof out[k] === 'object' ? merge(out[k] as Scenario, v as Scenario) : v;
  }
  return out;
}

const warn = console.warn;
console.warn = (...a: unknown[]) => { if (!/^Attribute .* type not implemented/.test(String(a[0]))) warn(...a); };
const nc = readHydroDatabaseWith({ readNetcdf4, readNetcdf3 }, [{ name: 'barge_T3.nc', bytes: new Uint8Array(readFileSync(new URL('../../tests/reference/bem/barge_T3.nc', import.meta.url))) }]);
console.warn = warn;

const oblique = { sea: { direction_deg: 135 } };
const obliqueJonswap = { sea: { direction_deg: 135 } };
const cases: { name: string; preset: string; extra: Scenario; hydro?: () => HydroDatabase }[] = [
  { name: 'head-sea, closed form', preset: 'head-sea', extra: { hydrodynamics: { model: 'closed-form' } } },
  { name: 'head-sea, bem', preset: 'head-sea', extra: {} },
  { name: 'beam-sea, closed form', preset: 'beam-sea', extra: { hydrodynamics: { model: 'closed-form' } } },
  { name: 'beam-sea, bem', preset: 'beam-sea', extra: {} },
  { name: 'beam-sea, bem, restoring linear', preset: 'beam-sea', extra: { restoring: { model: 'linear' } } },
  { name: 'oblique 135 deg regular, closed form', preset: 'beam-sea', extra: { ...oblique, hydrodynamics: { model: 'closed-form' } } },
  { name: 'oblique 135 deg regular, bem', preset: 'beam-sea', extra: oblique },
  { name: 'jonswap, closed form', preset: 'jonswap', extra: { hydrodynamics: { model: 'closed-form' } } },
  { name: 'jonswap, bem', preset: 'jonswap', extra: {} },
  { name: 'jonswap 135 deg, bem', preset: 'jonswap', extra: obliqueJonswap },
  { name: 'wave-mooring (moored), bem', preset: 'wave-mooring', extra: {} },
  { name: 'beam-sea (towards west), imported barge_T3.nc', preset: 'beam-sea', extra: { sea: { direction_deg: 270 } }, hydro: () => nc },
  { name: 'oblique 225 deg regular, imported barge_T3.nc', preset: 'beam-sea', extra: { sea: { direction_deg: 225 } }, hydro: () => nc },
  { name: 'beam-sea, imported copy of the built-in', preset: 'beam-sea', extra: {}, hydro: () => importedBuiltinCopy(3) },
  { name: 'oblique 135 deg regular, imported copy of the built-in', preset: 'beam-sea', extra: oblique, hydro: () => importedBuiltinCopy(3) },
];

for (const p of PRESETS) cases.push({ name: `preset ${p.name}`, preset: p.name, extra: {} });

function measure(s: Scenario, hydro: HydroDatabase | null): { body: string; vx: number; vy: number; r: number; yaw: number; mx: number; my: number }[] {
  const prepared = prepareScenario(merge(s, { simulation: { duration_s: duration, output_interval_s: 1 } }), { hydro });
  if (!prepared.ok) throw new Error(JSON.stringify(prepared.issues));
  const sim = prepared.value.built.simulation;
  // One body per prefix of its x_m channel ('' for a lone body, 'barge_a_' ...).
  const bodies = sim.channels.filter((c) => c.endsWith('x_m') && !c.includes('line') && sim.channels.includes(c.replace(/x_m$/, 'yaw_deg'))).map((c) => c.slice(0, -3));
  const idx = bodies.map((b) => [sim.channels.indexOf(`${b}x_m`), sim.channels.indexOf(`${b}y_m`), sim.channels.indexOf(`${b}yaw_deg`)]);
  const at = new Map<number, number[][]>();
  const t1 = duration - 100, th = duration / 2;
  const sum = bodies.map(() => [0, 0]); let n = 0;
  sim.advance(duration, (row) => {
    for (const t of [t1, th, duration]) if (Math.abs(row[0] - t) < 1e-6) at.set(t, idx.map((i) => i.map((k) => row[k])));
    if (row[0] >= th - 1e-6) { idx.forEach((i, b) => { sum[b][0] += row[i[0]]; sum[b][1] += row[i[1]]; }); n++; }
  });
  if (sim.failure) throw new Error(sim.failure.message);
  const a = at.get(t1)!, e = at.get(duration)!, h = at.get(th)!;
  return bodies.map((body, k) => ({
    body: body.replace(/_$/, '').replace(/_/g, ' '),
    vx: (e[k][0] - a[k][0]) / 100, vy: (e[k][1] - a[k][1]) / 100, r: (e[k][2] - h[k][2]) / (duration - th), yaw: e[k][2], mx: sum[k][0] / n, my: sum[k][1] / n,
  }));
}

console.log(`| case | surge speed (m/s) | sway speed (m/s) | yaw rate (deg/s) | yaw at ${duration} s (deg) | mean x, y over the second half (m) |`);
console.log('|---|---|---|---|---|---|');
for (const c of cases) {
  if (only.length && !only.some((o) => c.name.includes(o))) continue;
  const base = merge(presetScenario(c.preset)!, c.extra);
  const s = drift ? merge(base, { hydrodynamics: { drift } }) : base;
  for (const m of measure(s, c.hydro ? c.hydro() : null)) {
    console.log(`| ${c.name}${m.body ? `, ${m.body}` : ''} | ${m.vx.toExponential(2)} | ${m.vy.toExponential(2)} | ${m.r.toExponential(2)} | ${m.yaw.toFixed(2)} | ${m.mx.toFixed(3)}, ${m.my.toFixed(3)} |`);
  }
}
