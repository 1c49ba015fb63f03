/**
 * A synthetic HydroDatabase with a KNOWN radiation kernel (sums of second-order terms
 * c s/(s^2 + 2 zeta w_n s + w_n^2)), so the fit and the cosine transform can be checked against
 * an analytic answer, and the closed-form box-barge excitation on a (omega, heading) grid.
 */
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { BoxBargeClosedForm } from '../../src/physics/waves/boxBargeClosedForm.ts';

export interface KernelTerm { readonly c: number; readonly wn: number; readonly zeta: number }

/** (i, j) -> terms; symmetric pairs are listed once. */
export const SYNTHETIC_KERNELS: Readonly<Record<string, readonly KernelTerm[]>> = {
  '0,0': [{ c: 2e4, wn: 1.2, zeta: 0.6 }],
  '1,1': [{ c: 3e5, wn: 1.0, zeta: 0.7 }],
  '2,2': [{ c: 7.2e5, wn: 0.9, zeta: 0.5 }],
  '3,3': [{ c: 1.5e5, wn: 1.6, zeta: 0.35 }, { c: 4e4, wn: 2.4, zeta: 0.3 }],
  '4,4': [{ c: 6e7, wn: 1.1, zeta: 0.5 }, { c: -1.5e7, wn: 1.8, zeta: 0.4 }],
  '5,5': [{ c: 3e7, wn: 1.0, zeta: 0.6 }],
  '1,3': [{ c: -4e4, wn: 1.2, zeta: 0.6 }],
  '0,4': [{ c: 3e4, wn: 1.3, zeta: 0.5 }],
};

export const SYNTHETIC_AINF = (() => {
  const A = new Float64Array(36);
  const d = [5e4, 6e5, 1.0e6, 2.5e6, 1.3e8, 6e7];
  for (let i = 0; i < 6; i++) A[i * 7] = d[i];
  A[1 * 6 + 3] = A[3 * 6 + 1] = -1.5e5;
  A[0 * 6 + 4] = A[4 * 6 + 0] = 2e4;
  return A;
})();

/** K(i w) of the analytic kernel of pair (i, j). */
export function analyticK(i: number, j: number, w: number): [number, number] {
  const terms = SYNTHETIC_KERNELS[`${Math.min(i, j)},${Math.max(i, j)}`] ?? [];
  let re = 0, im = 0;
  for (const t of terms) {
    // c i w / (wn^2 - w^2 + 2 i zeta wn w)
    const dr = t.wn * t.wn - w * w, di = 2 * t.zeta * t.wn * w, d = dr * dr + di * di;
    re += (t.c * w * di) / d;
    im += (t.c * w * dr) / d;
  }
  return [re, im];
}

/** Analytic impulse response of pair (i, j). */
export function analyticKernel(i: number, j: number, t: number): number {
  const terms = SYNTHETIC_KERNELS[`${Math.min(i, j)},${Math.max(i, j)}`] ?? [];
  let k = 0;
  for (const term of terms) {
    const s = term.zeta * term.wn, wd = term.wn * Math.sqrt(1 - term.zeta * term.zeta);
    // impulse response of c s/(s^2 + 2 s z wn + wn^2) = c e^{-s t} (cos wd t - (s/wd) sin wd t)
    k += term.c * Math.exp(-s * t) * (Math.cos(wd * t) - (s / wd) * Math.sin(wd * t));
  }
  return k;
}

export function linspace(a: number, b: number, n: number): Float64Array {
  return Float64Array.from({ length: n }, (_, k) => a + ((b - a) * k) / (n - 1));
}

export function syntheticDatabase(opts: { omega?: Float64Array; headingsDeg?: number[]; L?: number; B?: number; T?: number } = {}): HydroDatabase {
  const omega = opts.omega ?? linspace(0.05, 8, 160);
  const L = opts.L ?? 42, B = opts.B ?? 8, T = opts.T ?? 3;
  const rho = 1025, g = 9.81;
  const addedMass: Float64Array[] = [], radiationDamping: Float64Array[] = [];
  for (const w of omega) {
    const A = new Float64Array(36), Bm = new Float64Array(36);
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) {
      const [kr, ki] = analyticK(i, j, w);
      A[i * 6 + j] = SYNTHETIC_AINF[i * 6 + j] + ki / w;
      Bm[i * 6 + j] = kr;
    }
    addedMass.push(A); radiationDamping.push(Bm);
  }
  const headingsDeg = opts.headingsDeg ?? Array.from({ length: 24 }, (_, k) => 15 * k);
  const headings = Float64Array.from(headingsDeg, (d) => (d * Math.PI) / 180);
  const cf = new BoxBargeClosedForm({ L, B, T, rho, g, depth: Infinity }, { c3d: 0.5 });
  const nH = headings.length;
  const excitationRe = new Float64Array(omega.length * nH * 6), excitationIm = new Float64Array(omega.length * nH * 6);
  const re = new Float64Array(6), im = new Float64Array(6);
  omega.forEach((w, iw) => {
    headings.forEach((b, ih) => {
      cf.excitation(w, (w * w) / g, b, 0, re, im, true);
      for (let d = 0; d < 6; d++) {
        excitationRe[(iw * nH + ih) * 6 + d] = re[d];
        excitationIm[(iw * nH + ih) * 6 + d] = im[d];
      }
    });
  });
  return {
    name: 'synthetic', source: 'tests/hydro/synthetic.ts', rho, g, waterDepth_m: Infinity, referencePoint_m: [0, 0, 0],
    omega, addedMass, radiationDamping, addedMassInfinite: SYNTHETIC_AINF, addedMassInfiniteSource: 'file',
    excitationOmega: omega, headings, excitationRe, excitationIm, mirroredHeadings: false,
    hydrostaticStiffness: null, inertiaMatrix: null, centreOfGravity_m: null, displacedVolume_m3: L * B * T, draft_m: T,
    warnings: [],
  };
}
