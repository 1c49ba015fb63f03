/**
 * Seakeep's BEM solve of a reference case against Capytaine's (scripts/bem/capytaine_reference.py),
 * term by term, in Capytaine's conventions: the measures of tests/bem/capytaine.test.ts and of the
 * table in docs/bem.md (`npx tsx scripts/bem/compare-capytaine.ts`).
 *
 * - A and B: for every pair whose reference peak over the band is at least 1e-4 of the geometric
 *   mean of the two diagonal peaks (the "non-zero" terms), the largest |Seakeep - Capytaine| over
 *   the band as a fraction of that peak; both sides as their symmetric parts (X + X^T) / 2
 *   (reciprocity; Capytaine's raw matrices are not symmetric, Seakeep's data set is).
 * - Excitation: per heading and DOF whose peak is at least 1e-4 of the largest, the amplitude
 *   difference over the peak; the phase difference (deg) where the amplitude is at least 10 % of
 *   the peak (optionally only at the frequencies `phaseAt` accepts).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { readNetcdf4 } from '../../src/physics/hydro/readers/hdf5.ts';
import { capytaineFromNc } from '../../src/physics/hydro/readers/capytaine.ts';
import type { CapytaineConventionData } from '../../src/physics/hydro/convention.ts';
import { datasetToCapytaine, solveHydrodynamics } from '../../src/physics/bem/dataset.ts';
import { G, REFERENCE_HEADINGS_DEG, REFERENCE_OMEGA, RHO, type ReferenceCase } from './referenceCases.ts';

export const BAND: readonly [number, number] = [0.3, 2.0];
const DOF = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'];

export interface TermError { readonly what: string; readonly error: number }
export interface CaseComparison {
  readonly name: string;
  readonly added: TermError[];
  readonly damping: TermError[];
  readonly excitation: TermError[];
  readonly phaseDeg: TermError[];
  readonly addedInfinite: TermError[];
  readonly seconds: number;
}

export function readCapytaineReference(name: string): CapytaineConventionData {
  const path = fileURLToPath(new URL(`../../tests/reference/bem/capytaine/${name}.nc`, import.meta.url));
  const warn = console.warn;
  console.warn = (...a: unknown[]) => { if (!/^Attribute .* type not implemented/.test(String(a[0]))) warn(...a); };
  try { return capytaineFromNc(readNetcdf4(`${name}.nc`, new Uint8Array(readFileSync(path)))); } finally { console.warn = warn; }
}

export function solveCase(c: ReferenceCase): { data: CapytaineConventionData; seconds: number } {
  const t0 = performance.now();
  const steps = solveHydrodynamics({
    name: c.name, wetted: c.wetted, lidMesh: c.lid, omega: REFERENCE_OMEGA, headings: REFERENCE_HEADINGS_DEG.map((h) => (h * Math.PI) / 180),
    depth: c.depth, rho: RHO, g: G,
  });
  let r = steps.next();
  while (!r.done) r = steps.next();
  return { data: datasetToCapytaine(r.value), seconds: (performance.now() - t0) / 1000 };
}

const sym = (m: Float64Array, i: number, j: number) => 0.5 * (m[i * 6 + j] + m[j * 6 + i]);

/**
 * Which terms are "non-zero": a diagonal whose peak is at least 1e-5 of the largest translational
 * one times L^2 for rotations (L = the cube root of the displaced volume), an off-diagonal term of
 * two such DOFs whose peak is at least 1e-4 of the geometric mean of theirs, an excitation
 * component at least 1e-4 of the largest force (times L for moments). The rest is the solvers'
 * noise where symmetry makes a term vanish (a sphere's roll, pitch and yaw).
 */
export function compare(name: string, mine: CapytaineConventionData, ref: CapytaineConventionData, seconds = 0, phaseAt?: (omega: number) => boolean): CaseComparison {
  const L = Math.cbrt(ref.displacedVolume_m3 ?? 1);
  const band: number[] = [];
  ref.omega.forEach((w, k) => { if (w >= BAND[0] - 1e-9 && w <= BAND[1] + 1e-9) band.push(k); });
  const mineIndex = (k: number) => {
    const i = Array.from(mine.omega).findIndex((w) => Math.abs(w - ref.omega[k]) < 1e-9);
    if (i < 0) throw new Error(`${name}: omega ${ref.omega[k]} missing from the Seakeep solve`);
    return i;
  };
  const matrices = (a: readonly Float64Array[], b: readonly Float64Array[]): TermError[] => {
    const out: TermError[] = [];
    const peak = (i: number, j: number) => Math.max(...band.map((k) => Math.abs(sym(b[k], i, j))));
    const trans = Math.max(peak(0, 0), peak(1, 1), peak(2, 2));
    const counts = (i: number) => peak(i, i) >= 1e-5 * trans * (i < 3 ? 1 : L * L);
    for (let i = 0; i < 6; i++) for (let j = i; j < 6; j++) {
      const p = peak(i, j);
      if (!counts(i) || !counts(j) || !(p >= 1e-4 * Math.sqrt(peak(i, i) * peak(j, j))) || p === 0) continue;
      let e = 0;
      for (const k of band) e = Math.max(e, Math.abs(sym(a[mineIndex(k)], i, j) - sym(b[k], i, j)));
      out.push({ what: `(${DOF[i]}, ${DOF[j]})`, error: e / p });
    }
    return out.sort((x, y) => y.error - x.error);
  };
  const added = matrices(mine.addedMass, ref.addedMass);
  const damping = matrices(mine.radiationDamping, ref.radiationDamping);
  const excitation: TermError[] = [], phaseDeg: TermError[] = [];
  const nh = ref.headings.length, nhm = mine.headings.length;
  let overall = 0;
  for (const k of band) for (let h = 0; h < nh; h++) for (let d = 0; d < 3; d++) overall = Math.max(overall, Math.hypot(ref.excitationRe[(k * nh + h) * 6 + d], ref.excitationIm[(k * nh + h) * 6 + d]));
  for (let h = 0; h < nh; h++) {
    const hm = Array.from(mine.headings).findIndex((b) => Math.abs(Math.atan2(Math.sin(b - ref.headings[h]), Math.cos(b - ref.headings[h]))) < 1e-9);
    if (hm < 0) throw new Error(`${name}: heading ${ref.headings[h]} missing`);
    for (let d = 0; d < 6; d++) {
      const amp = (k: number) => Math.hypot(ref.excitationRe[(k * nh + h) * 6 + d], ref.excitationIm[(k * nh + h) * 6 + d]);
      const p = Math.max(...band.map(amp));
      if (!(p >= 1e-4 * overall * (d < 3 ? 1 : L))) continue;
      let ea = 0, ep = 0;
      for (const k of band) {
        const km = mineIndex(k);
        const rr = ref.excitationRe[(k * nh + h) * 6 + d], ri = ref.excitationIm[(k * nh + h) * 6 + d];
        const mr = mine.excitationRe[(km * nhm + hm) * 6 + d], mi = mine.excitationIm[(km * nhm + hm) * 6 + d];
        ea = Math.max(ea, Math.abs(Math.hypot(mr, mi) - Math.hypot(rr, ri)));
        if (Math.hypot(rr, ri) >= 0.1 * p && (!phaseAt || phaseAt(ref.omega[k]))) {
          const dphi = Math.atan2(mi * rr - mr * ri, mr * rr + mi * ri) * 180 / Math.PI;
          ep = Math.max(ep, Math.abs(dphi));
        }
      }
      const label = `${DOF[d]} at wave_direction ${(ref.headings[h] * 180 / Math.PI).toFixed(0)} deg`;
      excitation.push({ what: label, error: ea / p });
      phaseDeg.push({ what: label, error: ep });
    }
  }
  const addedInfinite: TermError[] = [];
  if (mine.addedMassInfinite && ref.addedMassInfinite) {
    const trans = Math.max(...[0, 1, 2].map((i) => Math.abs(ref.addedMassInfinite![i * 7])));
    for (let i = 0; i < 6; i++) {
      const r = ref.addedMassInfinite[i * 7];
      if (Math.abs(r) >= 1e-5 * trans * (i < 3 ? 1 : L * L)) addedInfinite.push({ what: `(${DOF[i]}, ${DOF[i]})`, error: Math.abs(mine.addedMassInfinite[i * 7] - r) / Math.abs(r) });
    }
    addedInfinite.sort((x, y) => y.error - x.error);
  }
  return { name, added, damping, excitation: excitation.sort((x, y) => y.error - x.error), phaseDeg: phaseDeg.sort((x, y) => y.error - x.error), addedInfinite, seconds };
}
