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
