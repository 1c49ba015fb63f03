/**
 * The dynamic line against MoorDyn 2.7.2, case by case (tests/reference/moordyn/line_cases.json):
 * fairlead tension max, min, mean and standard deviation over each case's window, ours against
 * MoorDyn RK2 at its step and against MoorDyn RK4 at a quarter of it (the reference's own time
 * step error), the dynamic amplification, and our steps. Prints a markdown table (docs/mooring.md).
 *
 *   npx tsx scripts/moordyn/compare.ts
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { DynamicLine, internalDampingFromRatio } from '../../src/physics/connections/dynamicLine.ts';
import { runForcedLine, type EndPath } from '../../src/physics/connections/forcedLine.ts';
import { createCatenaryResult, solveCatenary } from '../../src/physics/mooring/catenary.ts';

/* eslint-disable @typescript-eslint/no-explicit-any */
const ref = JSON.parse(readFileSync(fileURLToPath(new URL('../../tests/reference/moordyn/line_cases.json', import.meta.url)), 'utf8'));
const L = ref.line, E = ref.environment;

function pathOf(m: any): EndPath {
  const f = L.fairlead_ned_m as number[];
  return (t, p, v) => {
    if (!m) { p[0] = f[0]; p[1] = f[1]; p[2] = f[2]; v.fill(0); return; }
    const s = Math.min(t / m.ramp_s, 1);
    const ramp = s * s * s * (10 - 15 * s + 6 * s * s), dramp = t < m.ramp_s ? (30 * s * s * (1 - s) * (1 - s)) / m.ramp_s : 0;
    const w = (2 * Math.PI) / m.period_s;
    const a = m.amplitude_m * ramp * Math.sin(w * t), da = m.amplitude_m * (dramp * Math.sin(w * t) + ramp * w * Math.cos(w * t));
    for (let i = 0; i < 3; i++) { p[i] = f[i] + a * m.direction_ned[i]; v[i] = da * m.direction_ned[i]; }
  };
}

function stats(t: ArrayLike<number>, y: ArrayLike<number>, [t0, t1]: number[]) {
  const sel: number[] = [];
  for (let i = 0; i < t.length; i++) if (t[i] >= t0 - 1e-9 && t[i] <= t1 + 1e-9) sel.push(y[i]);
  const mean = sel.reduce((a, b) => a + b, 0) / sel.length;
  return { max: Math.max(...sel), min: Math.min(...sel), mean, std: Math.sqrt(sel.reduce((a, b) => a + (b - mean) ** 2, 0) / sel.length) };
}

const pct = (a: number, b: number) => `${((a / b - 1) * 100).toFixed(2)} %`;
console.log('| case | statistic | MoorDyn RK2 (kN) | ours (kN) | ours vs RK2 | ours vs RK4 dt/4 | RK2 vs RK4 dt/4 |');
console.log('|---|---|---|---|---|---|---|');
for (const c of ref.cases) {
  const line = new DynamicLine({
    length: L.length_m, segments: c.segments, massPerLength: L.mass_kg_m, diameter: L.diameter_m, ea: L.ea_N,
    internalDamping: internalDampingFromRatio(L.internal_damping_ratio, L.length_m, c.segments, L.ea_N, L.mass_kg_m),
    caNormal: L.ca_normal, caTangential: L.ca_tangential, cdNormal: L.cd_normal, cdTangential: L.cd_tangential,
  }, { rho: E.rho_kg_m3, g: E.g_m_s2, depth: E.depth_m, seabedStiffness: E.seabed_stiffness_Pa_m, seabedDamping: E.seabed_damping_Pa_s_m });
  const run = runForcedLine(line, L.anchor_ned_m, pathOf(c.motion), c.t_s);
  const ours = stats(run.t, run.tension, c.window_s);
  const md = c.stats, fine = c.fine?.stats;
  const keys = c.motion ? ['max', 'min', 'std'] : ['mean'];
  for (const k of keys) {
    console.log(`| ${c.id} | ${k} | ${(md[k] / 1000).toFixed(2)} | ${((ours as any)[k] / 1000).toFixed(2)} | ${pct((ours as any)[k], md[k])} | ${fine ? pct((ours as any)[k], fine[k]) : '-'} | ${fine ? pct(md[k], fine[k]) : '-'} |`);
  }
  if (!c.motion) {
    const w = L.mass_kg_m * E.g_m_s2 * (1 - E.rho_kg_m3 / 7850);
    const r = solveCatenary(createCatenaryResult(), Math.hypot(L.fairlead_ned_m[0] - L.anchor_ned_m[0], L.fairlead_ned_m[1] - L.anchor_ned_m[1]), L.anchor_ned_m[2] - L.fairlead_ned_m[2], L.length_m, w, L.ea_N, 0, false);
    console.log(`| ${c.id} | vs the elastic catenary ${(r.tension / 1000).toFixed(2)} kN | | | ${pct(ours.mean, r.tension)} | | |`);
  } else {
    const p = new Float64Array(3), v = new Float64Array(3), res = createCatenaryResult();
    const path = pathOf(c.motion), a = L.anchor_ned_m;
    const w = L.mass_kg_m * E.g_m_s2 * (1 - E.rho_kg_m3 / 7850);
    const qs = Float64Array.from(c.t_s as number[], (t) => { path(t, p, v); solveCatenary(res, Math.hypot(p[0] - a[0], p[1] - a[1]), a[2] - p[2], L.length_m, w, L.ea_N, 0, true); return res.tension; });
    const q = stats(run.t, qs, c.window_s);
    console.log(`| ${c.id} | amplification std/std_quasi-static | ${(md.std / q.std).toFixed(3)} | ${(ours.std / q.std).toFixed(3)} | ${pct(ours.std / q.std, md.std / q.std)} | | |`);
  }
  console.error(`${c.id}: ${run.steps} steps (${(run.steps / c.duration_s).toFixed(0)} per s), ${run.rhs} right-hand sides, largest step ${(run.maxStep * 1000).toFixed(2)} ms`);
}
