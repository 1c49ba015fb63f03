/**
 * The run's own motion RAOs, per sea component and heading, from its linear system (set-up work,
 * no mathjs: the CLI's runs do not load it):
 *   [C - omega^2 (M_RB + A(omega)) + i omega (B(omega) + D)] xi = X(omega, beta)
 * with the database's A, B (linear in omega, held at the ends) or the closed form's constant
 * ones, the run's linear damping D and restoring C (the hydrostatics), and the other force models'
 * stiffness and damping (a mooring's) at the components well above their slow modes
 * (LinearBodyMatrices.slowStiffness).
 * Seakeeping convention e^{+i omega t}, NED body axes, phase relative to the wave elevation at CO:
 * a component of amplitude a moves the body by Re{a xi e^{i theta}}.
 *
 * Two users (docs/hydrodynamics.md §4.6): the seakeeping frame, which is the vessel's pose less
 * the wave-frequency motion these RAOs predict (no lag, unlike a low-pass filter), and the drift
 * model, whose mean drift is a quadratic form in them (hydro/drift.ts).
 */

import { evaluatePair, type RadiationFit } from './radiationFit.ts';

/** The linear system's frequency-independent matrices (36, row-major). */
export interface LinearBodyMatrices {
  readonly rigidBodyMass: Float64Array;
  /** The vessel model's constant added mass (the closed form's; with a database its A_inf, unused: A(omega) is the database's). */
  readonly addedMass: Float64Array;
  readonly damping: Float64Array;
  readonly stiffness: Float64Array;
  /**
   * A(omega) and B(omega) as the run integrates them (the fitted radiation memory: A_inf plus its
   * K(i omega)), for the frame's prediction of the time domain's motion; absent: the model's own
   * (the database's values, or the closed form's constants). The drift always takes the database's.
   */
  readonly radiationAt?: ((omega: number, A: Float64Array, B: Float64Array) => void) | null;
  /**
   * The other force models' stiffness and damping about the start pose (a mooring's, from
   * ForceModel.addLinearisation), 36 each: taken in at the wave frequencies only, where they are a
   * correction, omega^2 (M + A)_jj >= SLOW_MODE_RATIO^2 K_jj for surge, sway and yaw (at 6 s the
   * soft test mooring's yaw spring moves the yaw RAO 0.4 %). A component near or below a slow
   * mode's own frequency (a mooring's 84 s surge) would be predicted resonant: its motion is the
   * slow one the frame follows, and it keeps the free body's RAO.
   */
  readonly slowStiffness?: Float64Array | null;
  readonly slowDamping?: Float64Array | null;
}

/** A slow mode is left out of the RAO of components below this many times its natural frequency. */
export const SLOW_MODE_RATIO = 3;

/** A(omega), B(omega) of a fitted radiation memory: A_inf + Im K(i omega) / omega, Re K(i omega) per fitted pair. */
export function fittedRadiationAt(fit: RadiationFit, addedMassInfinite: Float64Array): (omega: number, A: Float64Array, B: Float64Array) => void {
  const k = new Float64Array(2);
  return (omega, A, B) => {
    A.set(addedMassInfinite);
    B.fill(0);
    for (const p of fit.pairs) {
      evaluatePair(p, omega, k);
      A[p.i * 6 + p.j] += k[1] / omega;
      B[p.i * 6 + p.j] = k[0];
    }
  };
}

/**
 * Solves Z xi = b for n right-hand sides (complex 6x6, Gaussian elimination with partial
 * pivoting; Z is overwritten). b and the result: re/im [k * 6 + d] for k < n. Returns false when
 * Z is singular (the result is then zeros).
 */
export function solveComplex6(zr: Float64Array, zi: Float64Array, br: Float64Array, bi: Float64Array, n: number): boolean {
  for (let c = 0; c < 6; c++) {
    let p = c, best = -1;
    for (let r = c; r < 6; r++) {
      const m = Math.abs(zr[r * 6 + c]) + Math.abs(zi[r * 6 + c]);
      if (m > best) { best = m; p = r; }
    }
    if (!(best > 0)) { br.fill(0, 0, 6 * n); bi.fill(0, 0, 6 * n); return false; }
    if (p !== c) {
      for (let j = 0; j < 6; j++) {
        let t = zr[c * 6 + j]; zr[c * 6 + j] = zr[p * 6 + j]; zr[p * 6 + j] = t;
        t = zi[c * 6 + j]; zi[c * 6 + j] = zi[p * 6 + j]; zi[p * 6 + j] = t;
      }
      for (let k = 0; k < n; k++) {
        let t = br[k * 6 + c]; br[k * 6 + c] = br[k * 6 + p]; br[k * 6 + p] = t;
        t = bi[k * 6 + c]; bi[k * 6 + c] = bi[k * 6 + p]; bi[k * 6 + p] = t;
      }
    }
    const pr = zr[c * 7], pi = zi[c * 7], pd = pr * pr + pi * pi;
    for (let r = c + 1; r < 6; r++) {
      // f = Z[r][c] / Z[c][c]
      const ar = zr[r * 6 + c], ai = zi[r * 6 + c];
      const fr = (ar * pr + ai * pi) / pd, fi = (ai * pr - ar * pi) / pd;
      if (fr === 0 && fi === 0) continue;
      for (let j = c; j < 6; j++) {
        const xr = zr[c * 6 + j], xi = zi[c * 6 + j];
        zr[r * 6 + j] -= fr * xr - fi * xi;
        zi[r * 6 + j] -= fr * xi + fi * xr;
      }
      for (let k = 0; k < n; k++) {
        const xr = br[k * 6 + c], xi = bi[k * 6 + c];
        br[k * 6 + r] -= fr * xr - fi * xi;
        bi[k * 6 + r] -= fr * xi + fi * xr;
      }
    }
  }
  for (let k = 0; k < n; k++) {
    for (let r = 5; r >= 0; r--) {
      let sr = br[k * 6 + r], si = bi[k * 6 + r];
      for (let j = r + 1; j < 6; j++) {
        const ar = zr[r * 6 + j], ai = zi[r * 6 + j], xr = br[k * 6 + j], xi = bi[k * 6 + j];
        sr -= ar * xr - ai * xi;
        si -= ar * xi + ai * xr;
      }
      const pr = zr[r * 7], pi = zi[r * 7], pd = pr * pr + pi * pi;
      br[k * 6 + r] = (sr * pr + si * pi) / pd;
      bi[k * 6 + r] = (si * pr - sr * pi) / pd;
    }
  }
  return true;
}

/**
 * The RAOs of every component at every heading of a grid: xi[(i * nH + h) * 6 + d] (re, im), for
 * excitation per unit amplitude exRe/exIm laid out the same way. addedMass(i, out) and
 * radiationDamping(i, out) give A and B at component i's frequency (36 each).
 */
export function motionRaoTable(
  omega: ArrayLike<number>, nH: number, exRe: Float64Array, exIm: Float64Array, body: LinearBodyMatrices,
  radiationAt: (i: number, A: Float64Array, B: Float64Array) => void,
): { re: Float64Array; im: Float64Array } {
  const n = omega.length;
  const re = Float64Array.from(exRe), im = Float64Array.from(exIm);
  const A = new Float64Array(36), B = new Float64Array(36), zr = new Float64Array(36), zi = new Float64Array(36);
  const M = body.rigidBodyMass, D = body.damping, C = body.stiffness;
  const Ks = body.slowStiffness ?? null, Bs = body.slowDamping ?? null;
  const r2 = SLOW_MODE_RATIO * SLOW_MODE_RATIO;
  for (let i = 0; i < n; i++) {
    const w = omega[i];
    radiationAt(i, A, B);
    let slow = Ks !== null || Bs !== null;
    if (Ks !== null) for (const j of [0, 7, 35]) if (w * w * (M[j] + A[j]) < r2 * Ks[j]) slow = false;
    for (let p = 0; p < 36; p++) {
      zr[p] = C[p] - w * w * (M[p] + A[p]) + (slow && Ks !== null ? Ks[p] : 0);
      zi[p] = w * (B[p] + D[p] + (slow && Bs !== null ? Bs[p] : 0));
    }
    const br = re.subarray(i * nH * 6, (i + 1) * nH * 6), bi = im.subarray(i * nH * 6, (i + 1) * nH * 6);
    solveComplex6(zr, zi, br, bi, nH);
  }
  return { re, im };
}
