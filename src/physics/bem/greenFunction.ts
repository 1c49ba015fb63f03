/**
 * The wave part of the infinite-depth free-surface Green function, in Capytaine's conventions
 * (z up, fluid z < 0, time e^{-i omega t}; docs/bem.md section 2):
 *
 *   G(x, xi) = 1/r + 1/r1 + G_w,   G_w = 2K F(A, B) + 2 pi i K e^B J0(A),
 *   A = K R,  B = K (z + zeta) <= 0,  K = omega^2 / g,
 *   F(A, B) = PV int_0^inf e^{tB} J0(tA) / (t - 1) dt
 *
 * (R horizontal distance, r1 distance to the image of xi above the free surface). With
 * J0(tA) = (1/pi) int_{-pi/2}^{pi/2} cos(tA cos theta) d theta and zeta_theta = B + i A cos theta,
 * the t-integral is e^zeta (E1(zeta) + i pi) (the principal value on the pole at t = 1), so
 *
 *   F   = (2/pi) int_0^{pi/2} Re[e^zeta E1(zeta)] d theta - pi e^B H0(A)
 *   F_A = (2/pi) int_0^{pi/2} Re[i cos(theta) e^zeta E1(zeta)] d theta - (r1 - |B|) / (A r1) - pi e^B H0'(A)
 *   F_B = F + 1 / r1                     (r1 = sqrt(A^2 + B^2) here, dimensionless)
 *
 * with H0 Struve's function. These are tabulated once, on a grid graded towards the origin, for
 * r1 <= 26 (the log singularity -log(r1 + |B|) of F and the term (r1 - |B|)/(A r1) of F_A are taken
 * out and added back exactly), together with e^B J0(A) and e^B J1(A); beyond, the large-r1 series
 *   F ~ -pi e^B Y0(A) - sum_n n! P_n(|B|/r1) / r1^(n+1)
 * is used (Legendre polynomials P_n; Hankel's expansions for the Bessel functions). The table is
 * interpolated with 4 x 4-point Lagrange weights in the graded coordinates. Accuracy against direct
 * quadrature (tests/bem/green.test.ts, reference from scripts/bem/green_reference.py): 4e-6
 * absolute on F, 1e-5 relative on F_A (measured).
 */
import { cos as cosOf, exp, log, sin as sinOf } from '../math/detmath.ts';
import { EULER_GAMMA, expE1, gaussLegendre, hankelAsymptotic } from './special.ts';

/** Largest dimensionless r1 = K sqrt(R^2 + (z + zeta)^2) read from the table; beyond, the series. */
export const TABLE_R1_MAX = 26;
/** Grid step in the graded coordinate s (A = s^2 / (s + CA), |B| = s^2 / (s + CB)). */
const STEP = 0.1;
const TABLE_EXTENT = 27.5;
/** Terms of the large-r1 series (n! / r1^(n+1) is below 1e-11 of 1/r1 at r1 = 26 for n <= 12). */
const SERIES_TERMS = 12;
/** Gauss points of the theta integrals (graded towards theta = pi/2 for the singular part). */
const THETA_POINTS = 24;

/** Grading of the grid: A = s^2 / (s + CA), |B| = s^2 / (s + CB) (fine near the origin, where F is log-singular, and near B = 0). */
const CA = 2, CB = 4;
function gradedToPlain(s: number, c: number): number { return (s * s) / (s + c); }
function plainToGraded(a: number, c: number): number { return 0.5 * (a + Math.sqrt(a * a + 4 * c * a)); }

export interface GreenTable {
  /** Nodes per axis (A and |B| share the grid). */
  readonly n: number;
  /** [(iA * n + iB) * 4 + k]: k = 0 F + log(r1 + |B|), 1 F_A + (r1 - |B|)/(A r1), 2 e^B J0(A), 3 e^B J1(A). */
  readonly values: Float64Array;
}

let TABLE: GreenTable | null = null;

/** The table, made on first use (about half a second) and kept for the process. */
export function greenTable(): GreenTable {
  if (!TABLE) TABLE = buildTable();
  return TABLE;
}

function buildTable(): GreenTable {
  const n = Math.ceil(plainToGraded(TABLE_EXTENT, Math.max(CA, CB)) / STEP) + 4;
  const values = new Float64Array(n * n * 4);
  const gl = gaussLegendre(THETA_POINTS);
  // Singular part: theta = pi/2 - phi, phi = (pi/2) u^3, u in [0, 1]: clusters points where
  // zeta -> B (cos theta -> 0), the log singularity when B = 0.
  const cosGraded = new Float64Array(THETA_POINTS), wGraded = new Float64Array(THETA_POINTS);
  // Smooth oscillatory part (Struve and Bessel functions): plain Gauss on theta in [0, pi/2].
  const cosPlain = new Float64Array(THETA_POINTS), wPlain = new Float64Array(THETA_POINTS);
  for (let q = 0; q < THETA_POINTS; q++) {
    const u = 0.5 * (gl.x[q] + 1);
    const phi = 0.5 * Math.PI * u * u * u;
    cosGraded[q] = sinOf(phi); // cos(pi/2 - phi)
    wGraded[q] = 0.5 * gl.w[q] * 1.5 * Math.PI * u * u;
    const theta = 0.25 * Math.PI * (gl.x[q] + 1);
    cosPlain[q] = cosOf(theta);
    wPlain[q] = 0.25 * Math.PI * gl.w[q];
  }
  const e = new Float64Array(2);
  const struve = new Float64Array(4); // H0, H0', J0, J1 at one A
  for (let ia = 0; ia < n; ia++) {
    const A = gradedToPlain(ia * STEP, CA);
    let h0 = 0, h0d = 0, j0 = 0, j1 = 0;
    for (let q = 0; q < THETA_POINTS; q++) {
      const c = cosPlain[q], w = wPlain[q], arg = A * c;
      const sv = sinOf(arg), cv = cosOf(arg);
      h0 += w * sv; h0d += w * c * cv; j0 += w * cv; j1 += w * c * sv;
    }
    struve[0] = (2 / Math.PI) * h0; struve[1] = (2 / Math.PI) * h0d; struve[2] = (2 / Math.PI) * j0; struve[3] = (2 / Math.PI) * j1;
    for (let ib = 0; ib < n; ib++) {
      const B = -gradedToPlain(ib * STEP, CB);
      const r1 = Math.sqrt(A * A + B * B);
      const k = (ia * n + ib) * 4;
      const eB = exp(B);
      values[k + 2] = eB * struve[2];
      values[k + 3] = eB * struve[3];
      if (r1 > TABLE_EXTENT + 2) continue; // never read
      if (r1 === 0) {
        values[k] = Math.LN2 - EULER_GAMMA;
        values[k + 1] = 0;
        continue;
      }
      let iF = 0, iFA = 0;
      for (let q = 0; q < THETA_POINTS; q++) {
        const c = cosGraded[q];
        expE1(B, A * c, e);
        iF += wGraded[q] * e[0];
        iFA -= wGraded[q] * c * e[1];
      }
      values[k] = (2 / Math.PI) * iF - Math.PI * eB * struve[0] + eB * log(r1 - B) + r1;
      values[k + 1] = (2 / Math.PI) * iFA - Math.PI * eB * struve[1] + (A > 0 ? A / r1 - (1 - eB) * (r1 + B) / (A * r1) : 0);
    }
  }
  return { n, values };
}

/**
 * The wave part and its derivatives at dimensionless (A, B) (A >= 0, B <= 0), into out:
 * out[0] = F, out[1] = F_A, out[2] = e^B J0(A), out[3] = e^B J1(A). F_B = F + 1/sqrt(A^2 + B^2).
 */
export function waveIntegrals(table: GreenTable, A: number, B: number, out: Float64Array): void {
  const r1 = Math.sqrt(A * A + B * B);
  if (r1 > TABLE_R1_MAX) {
    farField(A, B, r1, out);
    return;
  }
  const n = table.n, v = table.values;
  const sa = plainToGraded(A, CA) / STEP, sb = plainToGraded(-B, CB) / STEP;
  let ia = Math.floor(sa) - 1, ib = Math.floor(sb) - 1;
  if (ia < 0) ia = 0; else if (ia > n - 4) ia = n - 4;
  if (ib < 0) ib = 0; else if (ib > n - 4) ib = n - 4;
  const ta = sa - ia, tb = sb - ib;
  // Cubic Lagrange weights on nodes 0..3.
  const a0 = -(ta - 1) * (ta - 2) * (ta - 3) / 6, a1 = ta * (ta - 2) * (ta - 3) / 2, a2 = -ta * (ta - 1) * (ta - 3) / 2, a3 = ta * (ta - 1) * (ta - 2) / 6;
  const b0 = -(tb - 1) * (tb - 2) * (tb - 3) / 6, b1 = tb * (tb - 2) * (tb - 3) / 2, b2 = -tb * (tb - 1) * (tb - 3) / 2, b3 = tb * (tb - 1) * (tb - 2) / 6;
  let f0 = 0, f1 = 0, f2 = 0, f3 = 0;
  for (let i = 0; i < 4; i++) {
    const wa = i === 0 ? a0 : i === 1 ? a1 : i === 2 ? a2 : a3;
    let k = ((ia + i) * n + ib) * 4;
    const g0 = b0 * v[k] + b1 * v[k + 4] + b2 * v[k + 8] + b3 * v[k + 12];
    k++;
    const g1 = b0 * v[k] + b1 * v[k + 4] + b2 * v[k + 8] + b3 * v[k + 12];
    k++;
    const g2 = b0 * v[k] + b1 * v[k + 4] + b2 * v[k + 8] + b3 * v[k + 12];
    k++;
    const g3 = b0 * v[k] + b1 * v[k + 4] + b2 * v[k + 8] + b3 * v[k + 12];
    f0 += wa * g0; f1 += wa * g1; f2 += wa * g2; f3 += wa * g3;
  }
  const eB = exp(B);
  out[0] = f0 - eB * log(r1 - B) - r1;
  out[1] = A > 0 ? f1 - eB * (r1 + B) / (A * r1) - A / r1 : 0;
  out[2] = f2;
  out[3] = f3;
}

const HANKEL = new Float64Array(4);

/** The large-r1 series (r1 > TABLE_R1_MAX). */
function farField(A: number, B: number, r1: number, out: Float64Array): void {
  // sum_n n! P_n(c) / r1^(n+1) and its A-derivative, c = |B| / r1 = -B / r1.
  const c = -B / r1;
  const inv = 1 / r1;
  let pPrev = 1, p = c; // P_0, P_1
  let dPrev = 0, d = 1; // P_0', P_1'
  let fact = 1, pow = inv; // n!, r1^-(n+1)
  // d/dA [P_n(c) r1^-(n+1)] = P_n'(c) dc/dA r1^-(n+1) - (n+1) P_n(c) r1^-(n+2) A / r1, dc/dA = -c A / r1^2.
  const dcdA = -c * A * inv * inv, drdA = A * inv;
  let s = pPrev * pow, sA = -pPrev * pow * inv * drdA;
  for (let m = 1; m < SERIES_TERMS; m++) {
    fact *= m;
    pow *= inv;
    s += fact * p * pow;
    sA += fact * (d * dcdA * pow - (m + 1) * p * pow * inv * drdA);
    // Next Legendre polynomial and derivative: (m+1) P_{m+1} = (2m+1) c P_m - m P_{m-1}; P'_{m+1} = P'_{m-1} + (2m+1) P_m.
    const pNext = ((2 * m + 1) * c * p - m * pPrev) / (m + 1);
    const dNext = dPrev + (2 * m + 1) * p;
    pPrev = p; p = pNext; dPrev = d; d = dNext;
  }
  let y0 = 0, y1 = 0, j0 = 0, j1 = 0;
  const eB = B > -745 ? exp(B) : 0;
  if (A >= 16 && eB > 0) {
    hankelAsymptotic(A, HANKEL);
    j0 = HANKEL[0]; y0 = HANKEL[1]; j1 = HANKEL[2]; y1 = HANKEL[3];
  }
  // Below A = 16 here |B| > 19: e^B < 6e-9, and the wave-like terms are below 1e-8 of the rest.
  out[0] = -Math.PI * eB * y0 - s;
  out[1] = Math.PI * eB * y1 - sA;
  out[2] = eB * j0;
  out[3] = eB * j1;
}
