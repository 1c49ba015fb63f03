/**
 * Closed-form first-order wave loads and radiation coefficients of a rectangular box barge
 * (Cb = Cwp = 1), after Jensen, Mansour & Olsen (2004) as corrected in notes/waves.md §3, plus
 * Froude-Krylov surge/sway/yaw integrated exactly over the box (derivation in docs/waves.md).
 *
 * EVERYTHING HERE IS IN THE PROJECT FRAME, not the notes' frame:
 *   body axes x forward, y starboard, z down; origin CO = midships, centreline, calm waterline;
 *   roll + starboard down, pitch + bow up, yaw + bow to starboard; heave force + downwards.
 *   beta = relative heading of the direction the waves travel TOWARDS, measured from the bow
 *   clockwise seen from above (towards starboard): 180 deg head seas, 90 deg waves travelling
 *   towards starboard (coming from port), 0 deg following seas.
 *   Incident wave: zeta(x_b, y_b, t) = a cos(omega t - k x_b cos beta - k y_b sin beta), zeta up.
 *   A complex transfer function X means a load a |X| cos(omega t + arg X) relative to the
 *   elevation at CO (e^{+i omega t} convention).
 * Conversion from the notes (y port, z up, pitch bow-down, beta_n towards port):
 *   beta = -beta_n (mod 360), and body components (X, Y, Z, K, M, N) = (X, -Y, -Z, K, -M, -N)_n.
 *   With the notes' symmetry X(360-b) = +/-X(b), at the same numerical heading this gives
 *   X = X_n, Y = Y_n, Z = -Z_n, K = -K_n, M = -M_n, N = N_n (docs/waves.md §4).
 *
 * All functions are allocation-free when given output arrays; units SI, per metre of wave amplitude.
 */

import { G_DEFAULT } from './dispersion';
import { cos, exp, expm1, pow, sin } from '../math/detmath';

export interface BoxBargeGeometry {
  /** Length (m). */
  readonly L: number;
  /** Breadth (m). */
  readonly B: number;
  /** Draft (m). */
  readonly T: number;
  /** Water density (kg/m^3), default 1025. */
  readonly rho?: number;
  /** Gravity (m/s^2), default 9.81. */
  readonly g?: number;
  /** Water depth (m), default Infinity (deep). Used in the Smith factor and FK depth integral. */
  readonly depth?: number;
}

export interface ClosedFormOptions {
  /** Factor on the heave/pitch radiation damping (in D and B33/B55). Default 0.5 (notes §3.3). */
  readonly c3d?: number;
}

/** Whole-body radiation coefficients about CO (diagonal; same sign in NED and the notes' frame). */
export interface RadiationCoefficients {
  /** Frequency they were taken at (rad/s, encounter). */
  omega: number;
  /** Heave added mass (kg): rho B T L. */
  A33: number;
  /** Pitch added inertia (kg m^2): A33 L^2/12. */
  A55: number;
  /** Heave radiation damping (N s/m): c3d L rho g^2 A^2/omega_e^3. */
  B33: number;
  /** Pitch radiation damping (N m s): B33 L^2/12. */
  B55: number;
  /** Potential roll damping (N m s): L b44(omega_e) from the Jensen fit (no c3d, no viscous part). */
  B44pot: number;
}

/** Roll-fit coefficients b44/(rho A B^2) sqrt(B/2g) = a exp(b w^-1.3) w^d, w in rad/s. */
export interface RollFit {
  readonly a: number;
  readonly b: number;
  readonly d: number;
  /** True when 1 <= B/T <= 6 (the range of the paper's two fits). */
  readonly inRange: boolean;
}

/** Jensen et al. (2004) roll damping fit for B/T in [1,3) and [3,6]; outside, the nearest set is used. */
export function rollFitCoefficients(BoverT: number): RollFit {
  const r = BoverT;
  const inRange = r >= 1 && r <= 6;
  if (r < 3) return { a: -3.94 * r + 13.69, b: -2.12 * r - 1.89, d: 1.16 * r - 7.97, inRange };
  return { a: 0.256 * r - 0.286, b: -0.11 * r - 2.55, d: 0.033 * r - 1.419, inRange };
}

/** sin(x)/x with the x -> 0 limit. */
export function sinc(x: number): number {
  const ax = Math.abs(x);
  if (ax < 1e-4) return 1 - (x * x) / 6;
  return sin(x) / x;
}

/** p(x) = 3 (sin x - x cos x)/x^3, -> 1 as x -> 0 (pitch kernel shape). */
export function pitchKernel(x: number): number {
  const ax = Math.abs(x);
  if (ax < 2e-2) {
    const x2 = x * x;
    return 1 - x2 / 10 + (x2 * x2) / 280;
  }
  return (3 * (sin(x) - x * cos(x))) / (x * x * x);
}

/**
 * P(q, L) = 2 (sin x0 - x0 cos x0)/q^2 = q L^3/12 p(x0), x0 = qL/2; and
 * int_{-L/2}^{L/2} x e^{-iqx} dx = -i P(q, L).
 */
export function firstMomentKernel(q: number, L: number): number {
  return ((q * L * L * L) / 12) * pitchKernel(0.5 * q * L);
}

/** Roll parameters for the validation RAO (not used by the loads). */
export interface RollRaoParams {
  /** Natural roll period (s): I44 + A44 = C44 (T_N/2 pi)^2. */
  readonly TN: number;
  /** Roll restoring (N m/rad) = rho g V GM_T. */
  readonly C44: number;
  /** Extra linear (viscous) damping as a fraction of critical, B44crit = C44 T_N / pi. */
  readonly mu: number;
}

export class BoxBargeClosedForm {
  readonly L: number;
  readonly B: number;
  readonly T: number;
  readonly rho: number;
  readonly g: number;
  readonly depth: number;
  readonly c3d: number;
  readonly rollFit: RollFit;
  /** Scratch for f~ (complex), reused. */
  private readonly ft = new Float64Array(2);

  constructor(geom: BoxBargeGeometry, opts: ClosedFormOptions = {}) {
    this.L = geom.L;
    this.B = geom.B;
    this.T = geom.T;
    this.rho = geom.rho ?? 1025;
    this.g = geom.g ?? G_DEFAULT;
    this.depth = geom.depth ?? Infinity;
    this.c3d = opts.c3d ?? 0.5;
    this.rollFit = rollFitCoefficients(this.B / this.T);
  }

  /**
   * Smith factor kappa = cosh(k(h-T))/cosh(kh) (the incident pressure at the keel over rho g a);
   * deep water e^{-kT} exactly (notes §2 item 4: full k, not k cos beta).
   */
  smith(k: number): number {
    const T = this.T;
    const h = this.depth;
    const e = exp(-k * T);
    if (h === Infinity) return e;
    const e2h = exp(-2 * k * h);
    const e2hT = exp(-2 * k * (h - T));
    return (e * (1 + e2hT)) / (1 + e2h);
  }

  /** int_0^T cosh(k(h-z))/cosh(kh) dz (m): the FK depth integral; deep (1 - e^{-kT})/k; k->0: T. */
  depthIntegral(k: number): number {
    const T = this.T;
    const h = this.depth;
    if (k * T < 1e-8) return T;
    if (h === Infinity) return -expm1(-k * T) / k;
    const e2h = exp(-2 * k * h);
    const th = (1 - e2h) / (1 + e2h);
    const s = (exp(-k * T) * (1 - exp(-2 * k * (h - T)))) / (1 + e2h);
    return (th - s) / k;
  }

  /** Radiated-wave amplitude ratio A = 2 sin(w_e^2 B/2g) e^{-w_e^2 T/g} (deep-water form). */
  amplitudeRatio(omegaE: number): number {
    const ke = (omegaE * omegaE) / this.g;
    return 2 * sin(0.5 * ke * this.B) * exp(-ke * this.T);
  }

  /** Sectional heave damping b33 = rho g^2 A^2/w_e^3 (N s/m per m), without c3d. */
  b33(omegaE: number): number {
    const w = Math.abs(omegaE);
    if (w < 1e-9) return 0;
    const A = this.amplitudeRatio(w);
    return (this.rho * this.g * this.g * A * A) / (w * w * w);
  }

  /** Sectional potential roll damping b44 (N m s per m) from the fit, w_e DIMENSIONAL (rad/s). */
  b44(omegaE: number): number {
    const w = Math.abs(omegaE);
    if (w < 1e-3) return 0;
    const { a, b, d } = this.rollFit;
    const B = this.B;
    return (
      this.rho * B * this.T * B * B * Math.sqrt((2 * this.g) / B) * a * exp(b * pow(w, -1.3)) * pow(w, d)
    );
  }

  /** Whole-body radiation coefficients at encounter frequency omegaE (written into out). */
  radiation(omegaE: number, out?: RadiationCoefficients): RadiationCoefficients {
    const r = out ?? { omega: 0, A33: 0, A55: 0, B33: 0, B55: 0, B44pot: 0 };
    const L = this.L;
    r.omega = omegaE;
    r.A33 = this.rho * this.B * this.T * L;
    r.A55 = (r.A33 * L * L) / 12;
    r.B33 = this.c3d * L * this.b33(omegaE);
    r.B55 = (r.B33 * L * L) / 12;
    r.B44pot = L * this.b44(omegaE);
    return r;
  }

  /** Encounter frequency w_e = w - k U cos(beta) (U along +x body). */
  static encounter(omega: number, k: number, beta: number, U: number): number {
    return U === 0 ? omega : omega - k * U * cos(beta);
  }

  /**
   * f~ rho g B: the sectional relative-motion excitation per unit wave elevation (N/m per m),
   * kappa (rho g B - w^2 a33 + i w b33(w_e)), a33 = rho B T; written as [re, im] into out.
   */
  sectionalHeaveExcitation(omega: number, k: number, omegaE: number, out: Float64Array): void {
    const kap = this.smith(k);
    out[0] = kap * this.rho * this.B * (this.g - omega * omega * this.T);
    out[1] = kap * omega * this.b33(omegaE);
  }

  /**
   * Heave/pitch denominator D = [c33 - w_e^2 (m + a33) + i w_e c3d b33]/c33 with m = a33 = rho B T,
   * written [re, im] into out.
   */
  denominator(omegaE: number, out: Float64Array): void {
    const we = Math.abs(omegaE);
    out[0] = 1 - (2 * we * we * this.T) / this.g;
    out[1] = (this.c3d * we * this.b33(we)) / (this.rho * this.g * this.B);
  }

  /**
   * Six-component first-order excitation (project frame, about CO, N or N m per m of amplitude),
   * written as re[0..5], im[0..5]: surge X, sway Y, heave Z (down), roll K, pitch M (bow up), yaw N.
   * X, Y, N are the Froude-Krylov forces on the box (zero if includeFkHorizontal is false);
   * Z, M, K are the strip-theory closed forms. k is the (finite-depth) wave number of omega.
   */
  excitation(
    omega: number,
    k: number,
    beta: number,
    U: number,
    re: Float64Array,
    im: Float64Array,
    includeFkHorizontal: boolean = true,
  ): void {
    const L = this.L;
    const B = this.B;
    const cb = cos(beta);
    const sb = sin(beta);
    const omegaE = BoxBargeClosedForm.encounter(omega, k, beta, U);
    const ft = this.ft;
    this.sectionalHeaveExcitation(omega, k, omegaE, ft);
    const q = k * cb;
    const s = k * sb;
    const x0 = 0.5 * q * L;
    const sncL = sinc(x0);
    const P = firstMomentKernel(q, L);
    // Heave (down): Z = -L f~ sinc(qL/2)
    re[2] = -L * sncL * ft[0];
    im[2] = -L * sncL * ft[1];
    // Pitch (bow up): M = rho g B f~ int x e^{-iqx} dx = -i f~ P
    re[4] = ft[1] * P;
    im[4] = -ft[0] * P;
    // Roll (stbd down) about CO: K = -i sin(beta) sqrt(rho g^2 b44/w_e) L sinc(qL/2). The Haskind
    // amplitude with the sign of the moment about CO of a lateral force acting below the waterline
    // (opposite to the sway force's, issue 11 item 7); the report's sign was the phase of the
    // moment about G applied at CO. Checked against BEM's moment about the waterline.
    const we = Math.abs(omegaE);
    const haskind = we > 1e-3 ? Math.sqrt((this.rho * this.g * this.g * this.b44(we)) / we) : 0;
    re[3] = 0;
    im[3] = -sb * haskind * L * sncL;
    if (includeFkHorizontal) {
      const zi = 2 * this.rho * this.g * this.depthIntegral(k);
      const y0 = 0.5 * s * B;
      const sx = sin(x0);
      const sy = sin(y0);
      // X = 2i rho g B Zint sinc(sB/2) sin(qL/2);  Y = 2i rho g L Zint sinc(qL/2) sin(sB/2)
      re[0] = 0;
      im[0] = zi * B * sinc(y0) * sx;
      re[1] = 0;
      im[1] = zi * L * sncL * sy;
      // N = 2 rho g Zint [sin(sB/2) P(q,L) - sin(qL/2) P(s,B)]  (real)
      re[5] = zi * (sy * P - sx * firstMomentKernel(s, B));
      im[5] = 0;
    } else {
      re[0] = im[0] = re[1] = im[1] = re[5] = im[5] = 0;
    }
  }

  /** Heave RAO (m/m, + down) [re, im] = Z/(rho g B L D). */
  heaveRAO(omega: number, k: number, beta: number, U: number, out: Float64Array): void {
    const omegaE = BoxBargeClosedForm.encounter(omega, k, beta, U);
    const ft = this.ft;
    this.sectionalHeaveExcitation(omega, k, omegaE, ft);
    const f = -sinc(0.5 * k * cos(beta) * this.L) / (this.rho * this.g * this.B);
    const nr = f * ft[0];
    const ni = f * ft[1];
    this.denominator(omegaE, out);
    const dr = out[0];
    const di = out[1];
    const den = dr * dr + di * di;
    out[0] = (nr * dr + ni * di) / den;
    out[1] = (ni * dr - nr * di) / den;
  }

  /** Pitch RAO (rad/m, + bow up) [re, im] = M/(C55 D), C55 = rho g B L^3/12. */
  pitchRAO(omega: number, k: number, beta: number, U: number, out: Float64Array): void {
    const omegaE = BoxBargeClosedForm.encounter(omega, k, beta, U);
    const ft = this.ft;
    this.sectionalHeaveExcitation(omega, k, omegaE, ft);
    const c = (12 * firstMomentKernel(k * cos(beta), this.L)) / (this.rho * this.g * this.B * this.L * this.L * this.L);
    // numerator -i f~ c
    const nr = ft[1] * c;
    const ni = -ft[0] * c;
    this.denominator(omegaE, out);
    const dr = out[0];
    const di = out[1];
    const den = dr * dr + di * di;
    out[0] = (nr * dr + ni * di) / den;
    out[1] = (ni * dr - nr * di) / den;
  }

  /**
   * Uncoupled roll RAO (rad/m, + stbd down) [re, im] = K / (C44 (1 - (w_e T_N/2pi)^2) + i w_e B44),
   * B44 = L b44(w_e) + mu C44 T_N/pi. For validation; the simulator integrates the full equations.
   */
  rollRAO(omega: number, k: number, beta: number, U: number, p: RollRaoParams, out: Float64Array): void {
    const omegaE = Math.abs(BoxBargeClosedForm.encounter(omega, k, beta, U));
    const haskind = omegaE > 1e-3 ? Math.sqrt((this.rho * this.g * this.g * this.b44(omegaE)) / omegaE) : 0;
    const ki = sin(beta) * haskind * this.L * sinc(0.5 * k * cos(beta) * this.L);
    const r = (omegaE * p.TN) / (2 * Math.PI);
    const dr = p.C44 * (1 - r * r);
    const di = omegaE * (this.L * this.b44(omegaE) + (p.mu * p.C44 * p.TN) / Math.PI);
    const den = dr * dr + di * di;
    // (i ki)/(dr + i di)
    out[0] = (ki * di) / den;
    out[1] = (ki * dr) / den;
  }
}
