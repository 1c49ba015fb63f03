/**
 * Mean wave drift of hulls solved by Seakeep's BEM (issue 25): the far-field form from the solver's
 * own sources (src/physics/bem/kochin.ts) against Capytaine 3.0.0's far_field_mean_drift_force on
 * the same panels (tests/reference/bem/drift/<case>.json, scripts/bem/drift_reference.py; the
 * cases of scripts/bem/referenceCases.ts: a sphere, a box with a lid and R/V Gunnerus with a lid in
 * deep water, the sphere in 12 m and the box in 15 m of water).
 *  - With Capytaine's own RAO: the drift form alone (Kochin functions, far-field formulas).
 *  - Through the file: the data set written as NetCDF (as the page and hydro-solve do), read back as
 *    a HydroDatabase, the form evaluated in Seakeep's axes with Seakeep's own RAO for the same loading.
 * Tolerance: each component within 2 % of its peak over 0.3-2.0 rad/s and the five headings (the
 * worst measured: 0.06 % with Capytaine's RAO, 1.4 % with Seakeep's own); the sphere's yaw moment
 * (zero by symmetry; Capytaine's is noise) below 5e-6 of the force peak in N m. The Kochin
 * functions themselves within 1 % of each function's peak (measured: 0.06 %).
 */
import { describe, expect, it } from 'vitest';
import { referenceCases, REFERENCE_OMEGA, REFERENCE_HEADINGS_DEG, RHO, G } from '../../scripts/bem/referenceCases.ts';
import { netcdfExport, solveHydrodynamics, type BemDataset } from '../../src/physics/bem/dataset.ts';
import { driftFormSize } from '../../src/physics/bem/kochin.ts';
import { solveBem } from '../../src/physics/bem/solver.ts';
import { detectSymmetry, panelSet } from '../../src/physics/bem/panels.ts';
import { readReference } from '../helpers/reference.ts';
import { readHydroDatabaseWith } from '../../src/physics/hydro/readers/index.ts';
import { readNetcdf4 } from '../../src/physics/hydro/readers/hdf5.ts';
import { readNetcdf3 } from '../../src/physics/hydro/readers/netcdf3.ts';
import { matrixToNed } from '../../src/physics/hydro/convention.ts';
import { evaluateForm } from '../../src/physics/hydro/drift.ts';
import { solveComplex6 } from '../../src/physics/hydro/motionRao.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';

interface DriftReference {
  omega: number[]; wave_direction_rad: number[];
  loading: { inertia_matrix: number[]; hydrostatic_stiffness: number[]; mass_kg: number };
  drift_surge_N_per_m2: number[][]; drift_sway_N_per_m2: number[][]; drift_yaw_N_m_per_m2: number[][];
  rao: { re: number[][][]; im: number[][][] };
}

const solved = new Map<string, BemDataset>();
function solve(name: string): BemDataset {
  let ds = solved.get(name);
  if (ds) return ds;
  const c = referenceCases().find((x) => x.name === name)!;
  // The ship at every other frequency (its solve is the longest here).
  const omega = name.startsWith('gunnerus') ? REFERENCE_OMEGA.filter((_, i) => i % 2 === 0) : REFERENCE_OMEGA;
  const steps = solveHydrodynamics({
    name: c.name, wetted: c.wetted, lidMesh: c.lid, omega, headings: REFERENCE_HEADINGS_DEG.map((h) => (h * Math.PI) / 180),
    depth: c.depth, rho: RHO, g: G,
  });
  let r = steps.next();
  while (!r.done) r = steps.next();
  ds = r.value;
  solved.set(name, ds);
  return ds;
}

/** F_d = q00 + 2 Re(q0n . xi) + Re(xi^H rr xi) of the data set's form (Capytaine axes) at frequency k, heading h. */
function evaluate(ds: BemDataset, k: number, h: number, xr: number[], xi: number[]): number[] {
  const nh = ds.waveDirection.length, size = driftFormSize(nh), o = k * size;
  const f = ds.drift!;
  const out: number[] = [];
  for (let d = 0; d < 3; d++) {
    let v = f[o + 216 + d * nh + h];
    for (let n = 0; n < 6; n++) {
      const qr = f[o + 216 + 3 * nh + (d * nh + h) * 6 + n], qi = f[o + 216 + 21 * nh + (d * nh + h) * 6 + n];
      v += 2 * (qr * xr[n] - qi * xi[n]);
    }
    for (let m = 0; m < 6; m++) for (let n = 0; n < 6; n++) {
      const ar = f[o + d * 36 + m * 6 + n], ai = f[o + 108 + d * 36 + m * 6 + n];
      // Re(conj(xi_m) a xi_n)
      const pr = ar * xr[n] - ai * xi[n], pi = ar * xi[n] + ai * xr[n];
      v += xr[m] * pr + xi[m] * pi;
    }
    out.push(v);
  }
  return out;
}

const CASES = ['sphere_deep', 'box_deep', 'gunnerus_deep', 'sphere_h12', 'box_h15'];

describe('BEM far-field mean drift against Capytaine 3.0.0 on the same panels', () => {
  for (const name of CASES) {
    it(`${name}: the form with Capytaine's RAO`, () => {
      const ref = readReference<DriftReference>(`bem/drift/${name}.json`);
      const ds = solve(name);
      expect(ds.drift).not.toBeNull();
      const refs = [ref.drift_surge_N_per_m2, ref.drift_sway_N_per_m2, ref.drift_yaw_N_m_per_m2];
      const peak = refs.map((r) => Math.max(...r.flat().map(Math.abs)));
      const worst = [0, 0, 0];
      let compared = 0;
      ref.omega.forEach((w, i) => {
        const k = Array.from(ds.omega).findIndex((x) => Math.abs(x - w) < 1e-9);
        if (k < 0) return;
        compared++;
        ref.wave_direction_rad.forEach((b, h) => {
          const hm = Array.from(ds.waveDirection).findIndex((x) => Math.abs(x - b) < 1e-9);
          expect(hm, `wave direction ${b}`).toBeGreaterThanOrEqual(0);
          const F = evaluate(ds, k, hm, ref.rao.re[i][h], ref.rao.im[i][h]);
          for (let d = 0; d < 3; d++) worst[d] = Math.max(worst[d], Math.abs(F[d] - refs[d][i][h]) / peak[d]);
        });
      });
      expect(compared).toBeGreaterThanOrEqual(9);
      console.log(`${name}: worst |F - F_capytaine| / peak: surge ${(100 * worst[0]).toFixed(3)} %, sway ${(100 * worst[1]).toFixed(3)} %, yaw ${(100 * worst[2]).toFixed(3)} % (peaks ${peak.map((p) => p.toExponential(3)).join(', ')})`);
      expect(worst[0]).toBeLessThan(0.02);
      expect(worst[1]).toBeLessThan(0.02);
      if (!name.startsWith('sphere')) expect(worst[2]).toBeLessThan(0.02);
    }, 120_000);
  }
});

describe('Kochin functions of the BEM sources against Capytaine 3.0.0', () => {
  it('sphere_deep and box_deep: radiation and diffraction at six angles within 1 % of each function\'s peak', () => {
    for (const name of ['sphere_deep', 'box_deep']) {
      const ref = readReference<DriftReference & { kochin_angles_deg: number[]; kochin_radiation: { re: number[][][]; im: number[][][] }; kochin_diffraction: { re: number[][][]; im: number[][][] } }>(`bem/drift/${name}.json`);
      const c = referenceCases().find((x) => x.name === name)!;
      const ps = panelSet(c.wetted, c.lid);
      const gen = solveBem({ panels: ps, symmetry: detectSymmetry(ps), omega: [ref.omega[4], ref.omega[12]], headings: ref.wave_direction_rad, depth: Infinity, rho: RHO, g: G, rotationCentre: [0, 0, 0], kochinAngles: ref.kochin_angles_deg.map((a) => (a * Math.PI) / 180) });
      let r = gen.next();
      while (!r.done) r = gen.next();
      const na = ref.kochin_angles_deg.length, nh = ref.wave_direction_rad.length;
      const lines: string[] = [];
      [4, 12].forEach((i, k) => {
        const Hk = r.value.frequencies[k].kochin!;
        let largest = 0;
        for (let p = 0; p < 6 + nh; p++) {
          const refRe = p < 6 ? ref.kochin_radiation.re[i][p] : ref.kochin_diffraction.re[i][p - 6];
          const refIm = p < 6 ? ref.kochin_radiation.im[i][p] : ref.kochin_diffraction.im[i][p - 6];
          largest = Math.max(largest, ...refRe.map((x, t) => Math.hypot(x, refIm[t])));
        }
        let worst = 0, checked = 0;
        for (let p = 0; p < 6 + nh; p++) {
          const refRe = p < 6 ? ref.kochin_radiation.re[i][p] : ref.kochin_diffraction.re[i][p - 6];
          const refIm = p < 6 ? ref.kochin_radiation.im[i][p] : ref.kochin_diffraction.im[i][p - 6];
          const peak = Math.max(...refRe.map((x, t) => Math.hypot(x, refIm[t])));
          // Functions that vanish by symmetry (a sphere's roll, yaw) are the solvers' noise.
          if (peak < 1e-6 * largest) { for (let t = 0; t < na; t++) expect(Math.hypot(Hk[2 * (p * na + t)], Hk[2 * (p * na + t) + 1])).toBeLessThan(1e-6 * largest); continue; }
          checked++;
          for (let t = 0; t < na; t++) worst = Math.max(worst, Math.hypot(Hk[2 * (p * na + t)] - refRe[t], Hk[2 * (p * na + t) + 1] - refIm[t]) / peak);
        }
        expect(checked).toBeGreaterThanOrEqual(8);
        expect(worst, `${name} omega ${ref.omega[i]}`).toBeLessThan(0.01);
        lines.push(`${name} omega ${ref.omega[i]}: ${checked} functions, worst ${(100 * worst).toFixed(3)} % of the peak`);
      });
      console.log(lines.join('\n'));
    }
  }, 120_000);
});

/** Seakeep's own RAO (NED, e^{+i omega t}) of a database at its frequency iw and heading ih, for M and C (NED). */
function ownRao(db: HydroDatabase, iw: number, ih: number, M: Float64Array, C: Float64Array): { re: Float64Array; im: Float64Array } {
  const w = db.omega[iw];
  const zr = new Float64Array(36), zi = new Float64Array(36);
  for (let k = 0; k < 36; k++) { zr[k] = C[k] - w * w * (M[k] + db.addedMass[iw][k]); zi[k] = w * db.radiationDamping[iw][k]; }
  const nh = db.headings.length;
  const re = Float64Array.from({ length: 6 }, (_, d) => db.excitationRe[(iw * nh + ih) * 6 + d]);
  const im = Float64Array.from({ length: 6 }, (_, d) => db.excitationIm[(iw * nh + ih) * 6 + d]);
  // Noise-level DOFs (a sphere's yaw: no inertia against zero A, B, C and X) stay at rest.
  for (let d = 0; d < 6; d++) if (Math.abs(zr[d * 7]) + Math.abs(zi[d * 7]) === 0) { zr[d * 7] = 1; }
  expect(solveComplex6(zr, zi, re, im, 1)).toBe(true);
  return { re, im };
}

describe('BEM drift through the file the page and hydro-solve write (NetCDF), with Seakeep\'s own RAO', () => {
  for (const name of CASES) {
    it(`${name}: the database read back has the drift form; its drift within 2 % of Capytaine's`, () => {
      const ref = readReference<DriftReference>(`bem/drift/${name}.json`);
      const bytes = netcdfExport(solve(name));
      const db = readHydroDatabaseWith({ readNetcdf4, readNetcdf3 }, [{ name: `${name}.nc`, bytes }]);
      const form = db.meanDrift;
      expect(form?.kind).toBe('form');
      if (form?.kind !== 'form') return;
      const M = matrixToNed(Float64Array.from(ref.loading.inertia_matrix)), C = matrixToNed(Float64Array.from(ref.loading.hydrostatic_stiffness));
      // Capytaine's axes to Seakeep's: sway force and yaw moment negated, heading beta = -beta_c.
      const refs = [ref.drift_surge_N_per_m2, ref.drift_sway_N_per_m2.map((r) => r.map((x) => -x)), ref.drift_yaw_N_m_per_m2.map((r) => r.map((x) => -x))];
      const peak = refs.map((r) => Math.max(...r.flat().map(Math.abs)));
      const worst = [0, 0, 0];
      const out = new Float64Array(3);
      ref.omega.forEach((w, i) => {
        const iw = Array.from(db.omega).findIndex((x) => Math.abs(x - w) < 1e-9);
        const iwf = Array.from(form.omega).findIndex((x) => Math.abs(x - w) < 1e-9);
        if (iw < 0) return;
        ref.wave_direction_rad.forEach((bc, h) => {
          const beta = ((-bc % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
          const ih = Array.from(db.headings).findIndex((x) => Math.abs(((x % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI) - beta) < 1e-9);
          const ihf = Array.from(form.headings).findIndex((x) => Math.abs(x - beta) < 1e-9);
          expect(iw >= 0 && iwf >= 0 && ih >= 0 && ihf >= 0, `omega ${w}, beta ${beta}`).toBe(true);
          const xi = ownRao(db, iw, ih, M, C);
          evaluateForm(form, iwf, ihf, xi.re, xi.im, 0, out, 0);
          for (let d = 0; d < 3; d++) worst[d] = Math.max(worst[d], Math.abs(out[d] - refs[d][i][h]) / peak[d]);
          if (name.startsWith('sphere')) expect(Math.abs(out[2]), 'the sphere\'s yaw moment').toBeLessThan(1e-6 * peak[0] * 5);
        });
      });
      console.log(`${name} through NetCDF, own RAO: worst |F - F_capytaine| / peak: surge ${(100 * worst[0]).toFixed(3)} %, sway ${(100 * worst[1]).toFixed(3)} %, yaw ${(100 * worst[2]).toFixed(3)} %`);
      expect(worst[0]).toBeLessThan(0.02);
      expect(worst[1]).toBeLessThan(0.02);
      if (!name.startsWith('sphere')) expect(worst[2]).toBeLessThan(0.02);
    }, 120_000);
  }

});
