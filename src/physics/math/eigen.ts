/**
 * Eigenvalues and eigenvectors of a small real non-symmetric matrix (the 12 x 12 state matrix of
 * the linearised vessel): Householder reduction to upper Hessenberg form, then the implicit
 * double-shift QR iteration of Francis (Golub & Van Loan, Matrix Computations, 4th ed., Alg.
 * 7.4.2 and 7.5.2) with the classical exceptional shifts after 10 and 20 iterations without
 * deflation; each eigenvector by inverse iteration on the original matrix (complex LU with partial
 * pivoting). mathjs's eigs uses an unshifted-by-pairs QR that fails to converge on the moored
 * barge (two close complex pairs), hence this. Set-up work: allocation is fine. A failure is a
 * NumericalError, never a half answer.
 */
import { NumericalError } from './numericalError.ts';
import { hypot } from './detmath.ts';

export interface EigenPair {
  readonly re: number;
  readonly im: number;
  /** Unit-norm eigenvector (complex), n entries each. */
  readonly vectorRe: Float64Array;
  readonly vectorIm: Float64Array;
}

const EPS = 2.220446049250313e-16;
const MAX_ITERATIONS_PER_EIGENVALUE = 60;

/** Eigenvalues (re, im) of a real n x n row-major matrix; complex pairs adjacent, im > 0 first. */
export function eigenvalues(a: ArrayLike<number>, n: number, subject = `a ${n} x ${n} matrix`): { re: Float64Array; im: Float64Array } {
  for (let i = 0; i < n * n; i++) {
    if (!Number.isFinite(a[i])) throw new NumericalError('eigen-analysis', subject, `entry (${Math.floor(i / n) + 1}, ${(i % n) + 1}) is ${a[i]}`);
  }
  const h: Float64Array[] = [];
  for (let i = 0; i < n; i++) h.push(Float64Array.from({ length: n }, (_, j) => a[i * n + j]));
  toHessenberg(h, n);
  return francisQr(h, n, subject);
}

/** Householder similarity transforms to upper Hessenberg form, in place. */
function toHessenberg(h: Float64Array[], n: number): void {
  const v = new Float64Array(n);
  for (let k = 0; k < n - 2; k++) {
    let alpha = 0;
    for (let i = k + 1; i < n; i++) alpha += h[i][k] * h[i][k];
    alpha = Math.sqrt(alpha);
    if (alpha === 0) continue;
    if (h[k + 1][k] > 0) alpha = -alpha;
    // v = x - alpha e1, H = I - 2 v v^T / (v^T v)
    let vv = 0;
    for (let i = k + 1; i < n; i++) { v[i] = h[i][k]; }
    v[k + 1] -= alpha;
    for (let i = k + 1; i < n; i++) vv += v[i] * v[i];
    if (vv === 0) continue;
    for (let j = 0; j < n; j++) {
      let s = 0;
      for (let i = k + 1; i < n; i++) s += v[i] * h[i][j];
      s = (2 * s) / vv;
      for (let i = k + 1; i < n; i++) h[i][j] -= s * v[i];
    }
    for (let i = 0; i < n; i++) {
      let s = 0;
      for (let j = k + 1; j < n; j++) s += h[i][j] * v[j];
      s = (2 * s) / vv;
      for (let j = k + 1; j < n; j++) h[i][j] -= s * v[j];
    }
    for (let i = k + 2; i < n; i++) h[i][k] = 0;
  }
}

/** Applies the reflector I - 2 w w^T / (w^T w) (w of length m at rows/cols r..r+m-1) from both sides. */
function reflect(h: Float64Array[], n: number, r: number, w: readonly number[], colFrom: number, rowTo: number): void {
  const m = w.length;
  let ww = 0;
  for (let i = 0; i < m; i++) ww += w[i] * w[i];
  if (ww === 0) return;
  for (let j = colFrom; j < n; j++) {
    let s = 0;
    for (let i = 0; i < m; i++) s += w[i] * h[r + i][j];
    s = (2 * s) / ww;
    for (let i = 0; i < m; i++) h[r + i][j] -= s * w[i];
  }
  for (let i = 0; i <= rowTo; i++) {
    let s = 0;
    for (let j = 0; j < m; j++) s += h[i][r + j] * w[j];
    s = (2 * s) / ww;
    for (let j = 0; j < m; j++) h[i][r + j] -= s * w[j];
  }
}

/** Householder vector mapping x onto a multiple of e1: x + sign(x1) |x| e1. */
function householder(x: number[]): number[] {
  let norm = 0;
  for (const v of x) norm += v * v;
  norm = Math.sqrt(norm);
  const w = x.slice();
  w[0] += x[0] >= 0 ? norm : -norm;
  return w;
}

function francisQr(h: Float64Array[], n: number, subject: string): { re: Float64Array; im: Float64Array } {
  const re = new Float64Array(n), im = new Float64Array(n);
  let norm = 0;
  for (let i = 0; i < n; i++) for (let j = Math.max(0, i - 1); j < n; j++) norm += Math.abs(h[i][j]);
  let hi = n - 1, iterations = 0;
  while (hi >= 0) {
    // Deflate: the lowest l with a negligible subdiagonal H[l][l-1] bounds the active block.
    let l = hi;
    while (l > 0) {
      const s = Math.abs(h[l - 1][l - 1]) + Math.abs(h[l][l]);
      if (Math.abs(h[l][l - 1]) <= EPS * (s === 0 ? norm : s)) { h[l][l - 1] = 0; break; }
      l--;
    }
    if (l === hi) {
      re[hi] = h[hi][hi]; im[hi] = 0;
      hi--; iterations = 0;
      continue;
    }
    if (l === hi - 1) {
      const a = h[hi - 1][hi - 1], b = h[hi - 1][hi], c = h[hi][hi - 1], d = h[hi][hi];
      const p = 0.5 * (a - d), q = p * p + b * c, mid = 0.5 * (a + d);
      if (q >= 0) {
        const z = Math.sqrt(q);
        // The larger root from the sum, the other from the product (no cancellation).
        const big = mid + (p >= 0 ? z : -z);
        re[hi - 1] = big; im[hi - 1] = 0;
        re[hi] = big !== 0 ? (a * d - b * c) / big : mid - (p >= 0 ? z : -z); im[hi] = 0;
      } else {
        const z = Math.sqrt(-q);
        re[hi - 1] = mid; im[hi - 1] = z;
        re[hi] = mid; im[hi] = -z;
      }
      hi -= 2; iterations = 0;
      continue;
    }
    if (++iterations > MAX_ITERATIONS_PER_EIGENVALUE) {
      throw new NumericalError('eigen-analysis', subject, `the QR iteration did not converge after ${MAX_ITERATIONS_PER_EIGENVALUE} iterations (${n - hi - 1} of ${n} eigenvalues found)`);
    }
    // The two shifts: the eigenvalues of the trailing 2 x 2 block, or exceptional ones.
    let sum: number, prod: number;
    if (iterations % 10 === 0) {
      const s = Math.abs(h[hi][hi - 1]) + Math.abs(h[hi - 1][hi - 2]);
      sum = 1.5 * s; prod = s * s;
    } else {
      sum = h[hi - 1][hi - 1] + h[hi][hi];
      prod = h[hi - 1][hi - 1] * h[hi][hi] - h[hi - 1][hi] * h[hi][hi - 1];
    }
    // First column of (H - s1)(H - s2) on the active block, chased down by 3-reflectors.
    let x = h[l][l] * h[l][l] + h[l][l + 1] * h[l + 1][l] - sum * h[l][l] + prod;
    let y = h[l + 1][l] * (h[l][l] + h[l + 1][l + 1] - sum);
    let z = h[l + 1][l] * h[l + 2][l + 1];
    for (let k = l; k <= hi - 2; k++) {
      const w = householder([x, y, z]);
      reflect(h, n, k, w, Math.max(l, k - 1), Math.min(k + 3, hi));
      x = h[k + 1][k];
      y = h[k + 2][k];
      if (k < hi - 2) z = h[k + 3][k];
      if (k > l) { h[k + 1][k - 1] = 0; h[k + 2][k - 1] = 0; }
    }
    const w = householder([x, y]);
    reflect(h, n, hi - 1, w, hi - 2, hi);
    h[hi][hi - 2] = 0;
  }
  return { re, im };
}

/**
 * Eigenvalues with unit eigenvectors. Each vector by inverse iteration on A - mu I, mu the
 * eigenvalue moved by a relative 1e-10 so that the factorisation stays regular.
 */
export function eigenPairs(a: ArrayLike<number>, n: number, subject = `a ${n} x ${n} matrix`): EigenPair[] {
  const { re, im } = eigenvalues(a, n, subject);
  let norm = 0;
  for (let i = 0; i < n * n; i++) norm = Math.max(norm, Math.abs(a[i]));
  const out: EigenPair[] = [];
  for (let k = 0; k < n; k++) {
    const nudge = 1e-10 * (Math.max(norm, hypot(re[k], im[k])) || 1);
    const v = inverseIteration(a, n, re[k] + nudge, im[k] + (im[k] === 0 ? 0 : nudge * Math.sign(im[k])), subject);
    out.push({ re: re[k], im: im[k], vectorRe: v.re, vectorIm: v.im });
  }
  return out;
}

function inverseIteration(a: ArrayLike<number>, n: number, muRe: number, muIm: number, subject: string): { re: Float64Array; im: Float64Array } {
  // Complex LU of A - mu I with partial pivoting.
  const mr: Float64Array[] = [], mi: Float64Array[] = [];
  for (let i = 0; i < n; i++) {
    mr.push(Float64Array.from({ length: n }, (_, j) => a[i * n + j] - (i === j ? muRe : 0)));
    mi.push(Float64Array.from({ length: n }, (_, j) => (i === j ? -muIm : 0)));
  }
  const perm = Array.from({ length: n }, (_, i) => i);
  let scale = 0;
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) scale = Math.max(scale, hypot(mr[i][j], mi[i][j]));
  const tiny = EPS * (scale || 1);
  for (let c = 0; c < n; c++) {
    let p = c, best = -1;
    for (let r = c; r < n; r++) { const m = hypot(mr[r][c], mi[r][c]); if (m > best) { best = m; p = r; } }
    if (p !== c) { [mr[p], mr[c]] = [mr[c], mr[p]]; [mi[p], mi[c]] = [mi[c], mi[p]]; [perm[p], perm[c]] = [perm[c], perm[p]]; }
    if (best <= tiny) { mr[c][c] = tiny; mi[c][c] = 0; }
    const pr = mr[c][c], pi = mi[c][c], pd = pr * pr + pi * pi;
    for (let r = c + 1; r < n; r++) {
      const fr = (mr[r][c] * pr + mi[r][c] * pi) / pd, fi = (mi[r][c] * pr - mr[r][c] * pi) / pd;
      mr[r][c] = fr; mi[r][c] = fi;
      for (let j = c + 1; j < n; j++) {
        mr[r][j] -= fr * mr[c][j] - fi * mi[c][j];
        mi[r][j] -= fr * mi[c][j] + fi * mr[c][j];
      }
    }
  }
  let xr = new Float64Array(n).fill(1 / Math.sqrt(n)), xi = new Float64Array(n);
  for (let it = 0; it < 3; it++) {
    const yr = new Float64Array(n), yi = new Float64Array(n);
    for (let i = 0; i < n; i++) { yr[i] = xr[perm[i]]; yi[i] = xi[perm[i]]; }
    for (let i = 0; i < n; i++) for (let j = 0; j < i; j++) {
      yr[i] -= mr[i][j] * yr[j] - mi[i][j] * yi[j];
      yi[i] -= mr[i][j] * yi[j] + mi[i][j] * yr[j];
    }
    for (let i = n - 1; i >= 0; i--) {
      let sr = yr[i], si = yi[i];
      for (let j = i + 1; j < n; j++) { sr -= mr[i][j] * yr[j] - mi[i][j] * yi[j]; si -= mr[i][j] * yi[j] + mi[i][j] * yr[j]; }
      const pr = mr[i][i], pi = mi[i][i], pd = pr * pr + pi * pi;
      yr[i] = (sr * pr + si * pi) / pd; yi[i] = (si * pr - sr * pi) / pd;
    }
    let norm = 0;
    for (let i = 0; i < n; i++) norm += yr[i] * yr[i] + yi[i] * yi[i];
    norm = Math.sqrt(norm);
    if (!(norm > 0) || !Number.isFinite(norm)) throw new NumericalError('eigen-analysis', subject, 'inverse iteration for an eigenvector gave no finite vector');
    for (let i = 0; i < n; i++) { yr[i] /= norm; yi[i] /= norm; }
    xr = yr; xi = yi;
  }
  return { re: xr, im: xi };
}

/**
 * Cholesky test of a symmetric n x n matrix (its symmetric part is used): null when positive
 * definite, else the index of the first pivot that is not positive and its value.
 */
export function notPositiveDefinite(a: ArrayLike<number>, n: number): { index: number; pivot: number } | null {
  const l = new Float64Array(n * n);
  for (let j = 0; j < n; j++) {
    let d = 0.5 * (a[j * n + j] + a[j * n + j]);
    for (let k = 0; k < j; k++) d -= l[j * n + k] * l[j * n + k];
    if (!(d > 0)) return { index: j, pivot: d };
    const ljj = Math.sqrt(d);
    l[j * n + j] = ljj;
    for (let i = j + 1; i < n; i++) {
      let s = 0.5 * (a[i * n + j] + a[j * n + i]);
      for (let k = 0; k < j; k++) s -= l[i * n + k] * l[j * n + k];
      l[i * n + j] = s / ljj;
    }
  }
  return null;
}
