/**
 * Dense complex LU factorisation with partial pivoting, in place, on an interleaved Float64Array
 * (entry (i, j) at 2 (i n + j): real, imaginary). Hand-written rather than mathjs: the BEM matrices
 * have up to a few thousand rows and are factored once per frequency and symmetry class; mathjs's
 * Complex objects would allocate an object per entry (10^6-10^7 of them) and run an order of
 * magnitude slower, while this is a plain loop over a typed array that the engine compiles to
 * straight-line floating point, and gives the same bits in Node and in browsers (no
 * transcendental functions).
 */

export interface ComplexLu {
  readonly n: number;
  /** L (unit lower, below the diagonal) and U, interleaved re/im. */
  readonly a: Float64Array;
  /** Row interchanges: row k was swapped with piv[k]. */
  readonly piv: Int32Array;
}

/** Factors a (n x n, interleaved) in place. Throws on an exactly singular matrix. */
export function luFactor(a: Float64Array, n: number): ComplexLu {
  const piv = new Int32Array(n);
  for (let k = 0; k < n; k++) {
    // Pivot: largest |a_ik| (1-norm of re, im) in column k at or below the diagonal.
    let p = k, best = -1;
    for (let i = k; i < n; i++) {
      const o = 2 * (i * n + k);
      const m = Math.abs(a[o]) + Math.abs(a[o + 1]);
      if (m > best) { best = m; p = i; }
    }
    piv[k] = p;
    if (!(best > 0)) throw new Error(`singular influence matrix (column ${k} is zero below the diagonal)`);
    if (p !== k) {
      const ok = 2 * k * n, op = 2 * p * n;
      for (let j = 0; j < 2 * n; j++) { const t = a[ok + j]; a[ok + j] = a[op + j]; a[op + j] = t; }
    }
    const kk = 2 * (k * n + k);
    const dr = a[kk], di = a[kk + 1];
    const dm = dr * dr + di * di;
    const ir = dr / dm, ii = -di / dm; // 1 / pivot
    const rowK = 2 * k * n;
    for (let i = k + 1; i < n; i++) {
      const rowI = 2 * i * n;
      const o = rowI + 2 * k;
      const xr = a[o], xi = a[o + 1];
      const lr = xr * ir - xi * ii, li = xr * ii + xi * ir;
      a[o] = lr; a[o + 1] = li;
      if (lr === 0 && li === 0) continue;
      for (let j = 2 * (k + 1); j < 2 * n; j += 2) {
        const ur = a[rowK + j], ui = a[rowK + j + 1];
        a[rowI + j] -= lr * ur - li * ui;
        a[rowI + j + 1] -= lr * ui + li * ur;
      }
    }
  }
  return { n, a, piv };
}

/** Solves A x = b in place (b interleaved, length 2 n) with a factorisation from luFactor. */
export function luSolve(lu: ComplexLu, b: Float64Array): void {
  const { n, a, piv } = lu;
  for (let k = 0; k < n; k++) {
    const p = piv[k];
    if (p !== k) {
      let t = b[2 * k]; b[2 * k] = b[2 * p]; b[2 * p] = t;
      t = b[2 * k + 1]; b[2 * k + 1] = b[2 * p + 1]; b[2 * p + 1] = t;
    }
  }
  // L y = b (unit diagonal)
  for (let i = 0; i < n; i++) {
    let sr = b[2 * i], si = b[2 * i + 1];
    const row = 2 * i * n;
    for (let j = 0; j < i; j++) {
      const lr = a[row + 2 * j], li = a[row + 2 * j + 1];
      const yr = b[2 * j], yi = b[2 * j + 1];
      sr -= lr * yr - li * yi;
      si -= lr * yi + li * yr;
    }
    b[2 * i] = sr; b[2 * i + 1] = si;
  }
  // U x = y
  for (let i = n - 1; i >= 0; i--) {
    let sr = b[2 * i], si = b[2 * i + 1];
    const row = 2 * i * n;
    for (let j = i + 1; j < n; j++) {
      const ur = a[row + 2 * j], ui = a[row + 2 * j + 1];
      const xr = b[2 * j], xi = b[2 * j + 1];
      sr -= ur * xr - ui * xi;
      si -= ur * xi + ui * xr;
    }
    const dr = a[row + 2 * i], di = a[row + 2 * i + 1];
    const dm = dr * dr + di * di;
    b[2 * i] = (sr * dr + si * di) / dm;
    b[2 * i + 1] = (si * dr - sr * di) / dm;
  }
}
