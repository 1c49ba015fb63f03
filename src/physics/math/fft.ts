/**
 * Discrete Fourier transform of any length, deterministic: an iterative radix-2 FFT for powers of
 * two and Bluestein's chirp-z algorithm (three radix-2 FFTs of a padded length) for the others.
 * Twiddles come from detmath's sin and cos with the angle reduced exactly (integer index modulo
 * the length), so every engine gives the same bits.
 *
 *   X[k] = sum_j x[j] exp(-2 pi i j k / N)        (forward, no scaling)
 */
import { cos, sin } from './detmath.ts';

/** In-place radix-2 FFT of re/im (length a power of two). inverse: exp(+...), still unscaled. */
function radix2(re: Float64Array, im: Float64Array, inverse: boolean): void {
  const n = re.length;
  for (let i = 1, j = 0; i < n; i++) {
    let bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) {
      let t = re[i]; re[i] = re[j]; re[j] = t;
      t = im[i]; im[i] = im[j]; im[j] = t;
    }
  }
  const sign = inverse ? 1 : -1;
  for (let len = 2; len <= n; len <<= 1) {
    const half = len >> 1;
    for (let k = 0; k < half; k++) {
      // exp(sign 2 pi i k / len), the angle from the integer index: exact reduction.
      const a = (2 * Math.PI * k) / len;
      const wr = cos(a), wi = sign * sin(a);
      for (let s = 0; s < n; s += len) {
        const p = s + k, q = p + half;
        const xr = re[q] * wr - im[q] * wi;
        const xi = re[q] * wi + im[q] * wr;
        re[q] = re[p] - xr; im[q] = im[p] - xi;
        re[p] += xr; im[p] += xi;
      }
    }
  }
}

function isPowerOfTwo(n: number): boolean {
  return n > 0 && (n & (n - 1)) === 0;
}

/**
 * The forward DFT of a real or complex sequence of any length n >= 1 (re, im copied, not
 * modified). Returns new arrays.
 */
export function dft(reIn: ArrayLike<number>, imIn?: ArrayLike<number>): { re: Float64Array; im: Float64Array } {
  const n = reIn.length;
  const re = Float64Array.from(reIn);
  const im = imIn ? Float64Array.from(imIn) : new Float64Array(n);
  if (n <= 1) return { re, im };
  if (isPowerOfTwo(n)) { radix2(re, im, false); return { re, im }; }
  // Bluestein: X[k] = conj(w_k) sum_j (x_j conj(w_j)) w_{k-j}, w_j = exp(i pi j^2 / n).
  let m = 1;
  while (m < 2 * n - 1) m <<= 1;
  const wr = new Float64Array(n), wi = new Float64Array(n);
  const n2 = 2 * n;
  for (let j = 0; j < n; j++) {
    // j^2 mod 2n, exactly (j < 2^26 keeps j*j exact in a double).
    const r = (j * j) % n2;
    const a = (Math.PI * r) / n;
    wr[j] = cos(a); wi[j] = sin(a);
  }
  const ar = new Float64Array(m), ai = new Float64Array(m);
  for (let j = 0; j < n; j++) {
    // x_j * conj(w_j)
    ar[j] = re[j] * wr[j] + im[j] * wi[j];
    ai[j] = im[j] * wr[j] - re[j] * wi[j];
  }
  const br = new Float64Array(m), bi = new Float64Array(m);
  br[0] = wr[0]; bi[0] = wi[0];
  for (let j = 1; j < n; j++) {
    br[j] = wr[j]; bi[j] = wi[j];
    br[m - j] = wr[j]; bi[m - j] = wi[j];
  }
  radix2(ar, ai, false);
  radix2(br, bi, false);
  for (let k = 0; k < m; k++) {
    const xr = ar[k] * br[k] - ai[k] * bi[k];
    const xi = ar[k] * bi[k] + ai[k] * br[k];
    ar[k] = xr; ai[k] = xi;
  }
  radix2(ar, ai, true);
  for (let k = 0; k < n; k++) {
    const cr = ar[k] / m, ci = ai[k] / m;
    // times conj(w_k)
    re[k] = cr * wr[k] + ci * wi[k];
    im[k] = ci * wr[k] - cr * wi[k];
  }
  return { re, im };
}
