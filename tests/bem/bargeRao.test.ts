/**
 * Issue 22: the barge run on a database solved by Seakeep against the same run on the built-in
 * Capytaine database (scripts/bem/barge.py: 42 x 8 m box, deep water, 1 m panels, a lid): heave,
 * roll and pitch RAOs of the simulator's own linear model (frequencyDomainRao on the built
 * models, the databases' A and B at each frequency), head, bow-quartering and beam seas, 0.3-2.0
 * rad/s, each within 2 % of that RAO's peak.
 */
import { describe, expect, it } from 'vitest';
import { solveHydrodynamics, netcdfExport } from '../../src/physics/bem/dataset.ts';
import { meshFromFaces, type HullMesh } from '../../src/physics/hull/mesh.ts';
import { readHydroDatabase } from '../../src/physics/hydro/readers/index.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { frequencyDomainRao, runRaoCase } from '../../src/physics/analysis/rao.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';

const OMEGAS = Array.from({ length: 18 }, (_, i) => Math.round((0.3 + 0.1 * i) * 10) / 10);
const HEADINGS = [180, 135, 90];

/** The default barge (42 x 8 x 4 m at its loading's draft), with 5 % of critical roll damping, in a regular wave. */
function scenario(omega: number, headingDeg: number): Record<string, unknown> {
  return {
    sea: { type: 'regular', direction_deg: headingDeg, ramp_s: 0, regular: { amplitude_m: 0.5, period_s: (2 * Math.PI) / omega } },
    environment: { water_depth_m: 10000 },
    damping: { roll_damping_ratio: 0.05 },
    hydrodynamics: { model: 'bem', radiation: 'state-space' },
  };
}

/**
 * The immersed 42 x 8 m box at draft T on the built-in database's panels (scripts/bem/barge.py:
 * Capytaine's mesh_parallelepiped at resolution (42, 8, 2 T / 1 m): 1 m along x and y, T / (2 T)
 * = 0.5 m up the sides), {b} (z down, calm water z = 0), open at the waterline.
 */
function bargeMesh(T: number): HullMesh {
  const verts: number[] = [], polys: number[][] = [], ids = new Map<string, number>();
  const lv = (a: number, b: number, n: number) => Array.from({ length: n + 1 }, (_, i) => a + ((b - a) * i) / n);
  const xs = lv(-21, 21, 42), ys = lv(-4, 4, 8), zs = lv(0, T, Math.round(2 * T));
  const v = (x: number, y: number, z: number) => {
    const k = `${x},${y},${z}`;
    let i = ids.get(k);
    if (i === undefined) { i = verts.length / 3; verts.push(x, y, z); ids.set(k, i); }
    return i;
  };
  const quad = (p: number[][], out: number[]) => {
    const [a, b, c] = p;
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    const ids4 = p.map((q) => v(q[0], q[1], q[2]));
    polys.push(n[0] * out[0] + n[1] * out[1] + n[2] * out[2] > 0 ? ids4 : ids4.reverse());
  };
  for (let i = 0; i < 42; i++) for (let j = 0; j < 8; j++) quad([[xs[i], ys[j], T], [xs[i + 1], ys[j], T], [xs[i + 1], ys[j + 1], T], [xs[i], ys[j + 1], T]], [0, 0, 1]);
  for (const y of [-4, 4]) for (let i = 0; i < 42; i++) for (let k = 0; k + 1 < zs.length; k++) quad([[xs[i], y, zs[k]], [xs[i + 1], y, zs[k]], [xs[i + 1], y, zs[k + 1]], [xs[i], y, zs[k + 1]]], [0, Math.sign(y), 0]);
  for (const x of [-21, 21]) for (let j = 0; j < 8; j++) for (let k = 0; k + 1 < zs.length; k++) quad([[x, ys[j], zs[k]], [x, ys[j + 1], zs[k]], [x, ys[j + 1], zs[k + 1]], [x, ys[j], zs[k + 1]]], [Math.sign(x), 0, 0]);
  return meshFromFaces('barge', verts, polys);
}

function rao(omega: number, headingDeg: number, hydro: HydroDatabase): number[] {
  const p = prepareScenario(scenario(omega, headingDeg), { hydro, equilibrium: false });
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const x = frequencyDomainRao(p.value.built.simulation.model, [0, 0, 0, 0, 0, 0], 'database');
  return [2, 3, 4].map((d) => Math.hypot(x.re[d], x.im[d]));
}

describe('the barge on a Seakeep-solved database against the built-in Capytaine one', () => {
  it('heave, roll and pitch RAOs within 2 % of their peaks, head, bow-quartering and beam seas', async () => {
    const built = prepareScenario(scenario(1, 180), { equilibrium: false });
    if (!built.ok) throw new Error('invalid');
    const T = built.value.built.particulars.draft;
    // The default loading floats the barge at 3.0 m, one of the built-in database's drafts (no interpolation in draft there).
    expect(T).toBe(3);
    const wetted = bargeMesh(T);
    const steps = solveHydrodynamics({
      name: 'barge', wetted, omega: OMEGAS, headings: HEADINGS.map((h) => (h * Math.PI) / 180), depth: Infinity, rho: 1025, g: 9.81, lid: true,
    });
    let ds;
    for (;;) { const s = steps.next(); if (s.done) { ds = s.value; break; } }
    const db = await readHydroDatabase([{ name: 'barge-seakeep.nc', bytes: netcdfExport(ds) }]);
    // The built-in database at 3.0 m, its A and B (and A_inf) taken as their symmetric parts
    // (X + X^T)/2, as Seakeep's solver gives them (A and B of a body at zero speed are symmetric;
    // Capytaine's raw coupling A24 and A42 of this box differ by 9 %, which moves the roll RAO at
    // its resonance by 7 % of its peak: the discretisation error of the coupling, not a difference
    // between the solvers).
    const raw = builtinBargeDatabase(3);
    const sym = (m: Float64Array) => { const o = Float64Array.from(m); for (let i = 0; i < 6; i++) for (let j = i + 1; j < 6; j++) o[i * 6 + j] = o[j * 6 + i] = 0.5 * (m[i * 6 + j] + m[j * 6 + i]); return o; };
    const builtin: HydroDatabase = { ...raw, name: 'built-in, symmetric parts', addedMass: raw.addedMass.map(sym), radiationDamping: raw.radiationDamping.map(sym), addedMassInfinite: sym(raw.addedMassInfinite) };
    const worst: Record<string, { rel: number; at: string }> = {};
    for (const h of HEADINGS) {
      const ours = OMEGAS.map((w) => rao(w, h, db));
      const theirs = OMEGAS.map((w) => rao(w, h, builtin));
      ['heave', 'roll', 'pitch'].forEach((name, d) => {
        const peak = Math.max(...theirs.map((r) => r[d]));
        if (peak < 1e-6) return; // roll in head seas
        OMEGAS.forEach((w, k) => {
          const rel = Math.abs(ours[k][d] - theirs[k][d]) / peak;
          const key = `${name} ${h} deg`;
          if (!worst[key] || rel > worst[key].rel) worst[key] = { rel, at: `${w} rad/s` };
        });
      });
    }
    console.log(Object.entries(worst).map(([k, v]) => `${k}: ${(100 * v.rel).toFixed(2)} % at ${v.at}`).join('; '));
    for (const [k, v] of Object.entries(worst)) expect(v.rel, k).toBeLessThan(0.02);
    // And the time-domain runs themselves (each on its database's own radiation fit): pitch in
    // head seas and roll at its resonance in beam seas.
    const t0 = performance.now();
    for (const [h, w, d] of [[180, 0.8, 4], [90, 0.9, 3]] as const) {
      const run = (hydro: HydroDatabase) => {
        const r = runRaoCase(scenario(w, h), h, w, { hydro });
        if (!r.ok) throw new Error(JSON.stringify(r.issues));
        return Math.hypot(r.value.timeDomain.re[d], r.value.timeDomain.im[d]);
      };
      const a = run(db), b = run(builtin);
      const peak = Math.max(...OMEGAS.map((x) => rao(x, h, builtin)[d - 2]));
      console.log(`time domain, ${h} deg, ${w} rad/s, DOF ${d}: ${a.toFixed(5)} vs ${b.toFixed(5)} (${(100 * Math.abs(a - b) / peak).toFixed(2)} % of the peak)`);
      expect(Math.abs(a - b) / peak).toBeLessThan(0.02);
    }
    console.log(`time domain: ${((performance.now() - t0) / 1000).toFixed(1)} s`);
  }, 240000);
});
