/**
 * Small dense linear algebra on Float64Array, gl-matrix style: every operation writes into a
 * caller-owned `out` and returns it, so hot loops allocate nothing. Matrices are row-major.
 */

/** out = S(a), the 3x3 skew-symmetric matrix with S(a) b = a x b (Fossen 2011, Eq. 2.10). */
export function skew3(out: Float64Array, a: ArrayLike<number>, aOffset = 0): Float64Array {
  const a1 = a[aOffset], a2 = a[aOffset + 1], a3 = a[aOffset + 2];
  out[0] = 0; out[1] = -a3; out[2] = a2;
  out[3] = a3; out[4] = 0; out[5] = -a1;
  out[6] = -a2; out[7] = a1; out[8] = 0;
  return out;
}

/** out[o..o+2] = a[ao..ao+2] x b[bo..bo+2]. `out` may not alias the inputs. */
export function cross3(
  out: Float64Array, o: number,
  a: ArrayLike<number>, ao: number,
  b: ArrayLike<number>, bo: number,
): Float64Array {
  const a1 = a[ao], a2 = a[ao + 1], a3 = a[ao + 2];
  const b1 = b[bo], b2 = b[bo + 1], b3 = b[bo + 2];
  out[o] = a2 * b3 - a3 * b2;
  out[o + 1] = a3 * b1 - a1 * b3;
  out[o + 2] = a1 * b2 - a2 * b1;
  return out;
}

/** out = M v for an n x n row-major M; v read from v[vo..vo+n). */
export function matVec(out: Float64Array, M: ArrayLike<number>, v: ArrayLike<number>, n: number, vo = 0): Float64Array {
  for (let i = 0; i < n; i++) {
    let s = 0;
    const row = i * n;
    for (let j = 0; j < n; j++) s += M[row + j] * v[vo + j];
    out[i] = s;
  }
  return out;
}

/** out = A B for n x n row-major matrices (set-up use). */
export function matMul(out: Float64Array, A: ArrayLike<number>, B: ArrayLike<number>, n: number): Float64Array {
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      let s = 0;
      for (let k = 0; k < n; k++) s += A[i * n + k] * B[k * n + j];
      out[i * n + j] = s;
    }
  }
  return out;
}

/** out = A^T (n x n). */
export function transpose(out: Float64Array, A: ArrayLike<number>, n: number): Float64Array {
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) out[j * n + i] = A[i * n + j];
  return out;
}

/** Converts a list of rows to a row-major Float64Array. */
export function fromRows(rows: readonly (readonly number[])[]): Float64Array {
  const n = rows.length;
  const out = new Float64Array(n * rows[0].length);
  rows.forEach((r, i) => r.forEach((v, j) => { out[i * r.length + j] = v; }));
  return out;
}

/** Row-major Float64Array to a list of rows (for mathjs and JSON). */
export function toRows(A: ArrayLike<number>, n: number): number[][] {
  const rows: number[][] = [];
  for (let i = 0; i < n; i++) {
    const r: number[] = [];
    for (let j = 0; j < n; j++) r.push(A[i * n + j]);
    rows.push(r);
  }
  return rows;
}

// ------------------------------------------------------------------------------------------------
// Set-up solvers. They repeat mathjs's dense algorithms operation for operation (inv: Gauss-Jordan
// with partial pivoting; lusolve: lup, then forward and backward substitution), so the results are
// bit-identical to mathjs (tests/core/linalg.test.ts) while the run path does not load mathjs.

/** mathjs's `larger(a, b)` for numbers: a > b and not nearly equal (relTol 1e-12, absTol 1e-15). */
function largerThan(a: number, b: number): boolean {
  if (!(a > b)) return false;
  if (!Number.isFinite(a) || !Number.isFinite(b)) return true;
  return !(Math.abs(a - b) <= Math.max(1e-12 * Math.max(Math.abs(a), Math.abs(b)), 1e-15));
}

/** mathjs's `isZero` for numbers: equal to 0 within absTol 1e-15. */
function nearZero(x: number): boolean {
  return Math.abs(x) <= 1e-15;
}

/**
 * The inverse of an n x n row-major matrix (n >= 3), or null when it is singular (a zero pivot).
 * Gauss-Jordan elimination with partial pivoting, in mathjs's order of operations.
 */
export function invert(a: ArrayLike<number>, n: number): Float64Array | null {
  const A: Float64Array[] = [], B: Float64Array[] = [];
  for (let r = 0; r < n; r++) {
    A.push(Float64Array.from({ length: n }, (_, j) => a[r * n + j]));
    const e = new Float64Array(n);
    e[r] = 1;
    B.push(e);
  }
  for (let c = 0; c < n; c++) {
    let big = Math.abs(A[c][c]), rBig = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(A[r][c]) > big) { big = Math.abs(A[r][c]); rBig = r; }
    if (big === 0) return null;
    if (rBig !== c) {
      let t = A[c]; A[c] = A[rBig]; A[rBig] = t;
      t = B[c]; B[c] = B[rBig]; B[rBig] = t;
    }
    const Ac = A[c], Bc = B[c];
    for (let r = 0; r < n; r++) {
      const Ar = A[r], Br = B[r];
      if (r !== c) {
        if (Ar[c] !== 0) {
          const f = -Ar[c] / Ac[c];
          for (let s = c; s < n; s++) Ar[s] = Ar[s] + f * Ac[s];
          for (let s = 0; s < n; s++) Br[s] = Br[s] + f * Bc[s];
        }
      } else {
        const f = Ac[c];
        for (let s = c; s < n; s++) Ar[s] = Ar[s] / f;
        for (let s = 0; s < n; s++) Br[s] = Br[s] / f;
      }
    }
  }
  const out = new Float64Array(n * n);
  for (let r = 0; r < n; r++) out.set(B[r], r * n);
  return out;
}

/**
 * x with A x = b for a square A given as rows, or null when A is singular. LU with partial
 * pivoting (Crout order), then forward and backward substitution, in mathjs's order of operations.
 */
export function luSolve(a: readonly (readonly number[])[], b: ArrayLike<number>): number[] | null {
  const n = a.length;
  const d = a.map((row) => Float64Array.from(row));
  const p: number[] = [];
  for (let i = 0; i < n; i++) p.push(i);
  for (let j = 0; j < n; j++) {
    if (j > 0) {
      for (let i = 0; i < n; i++) {
        const m = Math.min(i, j);
        let s = 0;
        for (let k = 0; k < m; k++) s = s + d[i][k] * d[k][j];
        d[i][j] = d[i][j] - s;
      }
    }
    let pi = j, pabs = 0, vjj = 0;
    for (let i = j; i < n; i++) {
      const v = d[i][j], av = Math.abs(v);
      if (largerThan(av, pabs)) { pi = i; pabs = av; vjj = v; }
    }
    if (j !== pi) {
      const t = p[j]; p[j] = p[pi]; p[pi] = t;
      const r = d[j]; d[j] = d[pi]; d[pi] = r;
    }
    for (let i = j + 1; i < n; i++) if (!nearZero(d[i][j])) d[i][j] = d[i][j] / vjj;
  }
  // Permute b: row k of the factors is row p[k] of A.
  const y = new Float64Array(n);
  for (let k = 0; k < n; k++) y[k] = b[p[k]];
  // L y = b' (unit lower triangle), then U x = y.
  const z = new Float64Array(n);
  for (let j = 0; j < n; j++) {
    const bj = y[j];
    if (!nearZero(bj)) {
      const xj = bj / 1;
      for (let i = j + 1; i < n; i++) y[i] = y[i] - xj * d[i][j];
      z[j] = xj;
    } else z[j] = 0;
  }
  const x: number[] = new Array<number>(n).fill(0);
  for (let j = n - 1; j >= 0; j--) {
    const bj = z[j];
    if (!nearZero(bj)) {
      const vjj = d[j][j];
      if (nearZero(vjj)) return null;
      const xj = bj / vjj;
      for (let i = j - 1; i >= 0; i--) z[i] = z[i] - xj * d[i][j];
      x[j] = xj;
    } else x[j] = 0;
  }
  return x;
}

/**
 * Eigenvalues of a symmetric n x n matrix (row-major, overwritten) by cyclic Jacobi rotations, in
 * no particular order. Set-up work (the radiation fit's passivity screen, at every BEM set-up):
 * here rather than mathjs's eigs, which the CLI loads only for the analyses that need it.
 */
export function symmetricEigenvalues(a: Float64Array, n: number): Float64Array {
  for (let sweep = 0; sweep < 50; sweep++) {
    let off = 0, diag = 0;
    for (let p = 0; p < n; p++) for (let q = 0; q < n; q++) {
      const v = a[p * n + q] * a[p * n + q];
      if (p === q) diag += v; else off += v;
    }
    if (!(off > 1e-30 * diag)) break;
    for (let p = 0; p < n - 1; p++) for (let q = p + 1; q < n; q++) {
      const apq = a[p * n + q];
      if (apq === 0) continue;
      const theta = (a[q * n + q] - a[p * n + p]) / (2 * apq);
      const t = (theta >= 0 ? 1 : -1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
      const c = 1 / Math.sqrt(t * t + 1), sn = t * c;
      for (let k = 0; k < n; k++) {
        const akp = a[k * n + p], akq = a[k * n + q];
        a[k * n + p] = c * akp - sn * akq; a[k * n + q] = sn * akp + c * akq;
      }
      for (let k = 0; k < n; k++) {
        const apk = a[p * n + k], aqk = a[q * n + k];
        a[p * n + k] = c * apk - sn * aqk; a[q * n + k] = sn * apk + c * aqk;
      }
    }
  }
  return Float64Array.from({ length: n }, (_, k) => a[k * n + k]);
}
