/**
 * Special functions of the free-surface Green function (bem/greenFunction.ts), written from their
 * textbook definitions (Abramowitz & Stegun 5.1, 9.2; Gautschi's continued fraction of E1) and built
 * on detmath.ts, so that a solve gives the same bits in Node and in every browser.
 *
 * - gaussLegendre(n): nodes and weights on [-1, 1] (Newton on P_n from Chebyshev starts).
 * - expE1(re, im, out): e^z E1(z) for complex z, the principal branch (cut along the negative real
 *   axis, approached from above when Im z = +0): the power series near the origin and near the
 *   cut, where it does not cancel; Lentz's evaluation of the continued fraction elsewhere; the
 *   asymptotic series for |z| > 30.
 * - hankelAsymptotic(x, out): J0, Y0, J1, Y1 for x >= 16 (A&S 9.2.5-10, accurate to ~1e-12 there).
 */
import { atan2, cos, exp, log, sin } from '../math/detmath.ts';

/** Euler-Mascheroni constant. */
export const EULER_GAMMA = 0.5772156649015329;

/** Gauss-Legendre nodes and weights on [-1, 1]. */
export function gaussLegendre(n: number): { x: Float64Array; w: Float64Array } {
  const x = new Float64Array(n), w = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let t = cos(Math.PI * (i + 0.75) / (n + 0.5));
    let dp = 0;
    for (let it = 0; it < 100; it++) {
      let p0 = 1, p1 = t;
      for (let k = 2; k <= n; k++) {
        const p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1; p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1);
      const dt = p1 / dp;
      t -= dt;
      if (Math.abs(dt) < 1e-16) break;
    }
    x[n - 1 - i] = t;
    w[n - 1 - i] = 2 / ((1 - t * t) * dp * dp);
  }
  return { x, w };
}

/**
 * out[0] + i out[1] = e^z E1(z), z = re + i im (principal branch; Im z = 0 with Re z < 0 is taken
 * on the upper side of the cut). z = 0 gives +Infinity.
 */
export function expE1(re: number, im: number, out: Float64Array): void {
  const mod = Math.sqrt(re * re + im * im);
  if (mod === 0) { out[0] = Infinity; out[1] = 0; return; }
  if (mod > 30) {
    // e^z E1(z) ~ sum_n (-1)^n n! / z^(n+1), stopped at the smallest term.
    const ir = re / (mod * mod), ii = -im / (mod * mod); // 1/z
    let tr = ir, ti = ii, sr = 0, si = 0;
    for (let n = 0; n < 40; n++) {
      sr += tr; si += ti;
      const f = -(n + 1);
      const nr = f * (tr * ir - ti * ii), ni = f * (tr * ii + ti * ir);
      if (nr * nr + ni * ni > tr * tr + ti * ti) break;
      tr = nr; ti = ni;
      if (Math.abs(tr) + Math.abs(ti) < 1e-17 * (Math.abs(sr) + Math.abs(si))) break;
    }
    out[0] = sr; out[1] = si;
    return;
  }
  if (mod < 1.5 || mod + re < 3) {
    // E1(z) = -gamma - log z - sum_{n>=1} (-z)^n / (n n!); no cancellation near the cut (terms in phase).
    let tr = 1, ti = 0, sr = 0, si = 0;
    for (let n = 1; n < 200; n++) {
      // t <- t * (-z) / n
      const nr = -(tr * re - ti * im) / n, ni = -(tr * im + ti * re) / n;
      tr = nr; ti = ni;
      const ar = tr / n, ai = ti / n;
      sr += ar; si += ai;
      if (Math.abs(ar) + Math.abs(ai) < 1e-17 * (Math.abs(sr) + Math.abs(si)) && n > mod) break;
    }
    const lr = log(mod), li = atan2(im, re);
    const er = -EULER_GAMMA - lr - sr, ei = -li - si;
    const m = exp(re), c = cos(im), s = sin(im);
    out[0] = m * (c * er - s * ei);
    out[1] = m * (s * er + c * ei);
    return;
  }
  // e^z E1(z) = 1 / (z + 1 - 1^2 / (z + 3 - 2^2 / (z + 5 - ...))), modified Lentz.
  const tiny = 1e-300;
  let fr = re + 1, fi = im;
  let Cr = fr, Ci = fi, Dr = 0, Di = 0;
  for (let k = 1; k < 2000; k++) {
    const a = -k * k, br = re + 2 * k + 1, bi = im;
    // D = 1 / (b + a D)
    let xr = br + a * Dr;
    const xi = bi + a * Di;
    if (xr === 0 && xi === 0) xr = tiny;
    let q = xr * xr + xi * xi;
    Dr = xr / q; Di = -xi / q;
    // C = b + a / C
    q = Cr * Cr + Ci * Ci;
    Cr = br + a * Cr / q; Ci = bi - a * Ci / q;
    if (Cr === 0 && Ci === 0) Cr = tiny;
    // f *= C D
    const dr = Cr * Dr - Ci * Di, di = Cr * Di + Ci * Dr;
    const nr = fr * dr - fi * di, ni = fr * di + fi * dr;
    fr = nr; fi = ni;
    if (Math.abs(dr - 1) + Math.abs(di) < 1e-16) break;
  }
  const q = fr * fr + fi * fi;
  out[0] = fr / q; out[1] = -fi / q;
}

/**
 * J0, Y0, J1, Y1 at x >= 16 from Hankel's asymptotic expansions (A&S 9.2.5-9.2.10), into
 * out[0..3].
 */
export function hankelAsymptotic(x: number, out: Float64Array): void {
  const e = 1 / (8 * x);
  // mu = 0 (order 0) and mu = 4 (order 1).
  for (let order = 0; order < 2; order++) {
    const mu = 4 * order * order;
    let p = 1, q = 0, term = 1;
    // terms: k-th coefficient (mu - (2k-1)^2) / (k (8x)), alternating into P and Q.
    for (let k = 1; k <= 12; k++) {
      term *= (mu - (2 * k - 1) * (2 * k - 1)) * e / k;
      if (k % 2 === 1) q += ((k - 1) / 2) % 2 === 0 ? term : -term;
      else p += (k / 2) % 2 === 1 ? -term : term;
      if (Math.abs(term) < 1e-17) break;
    }
    const chi = x - (order === 0 ? 0.25 : 0.75) * Math.PI;
    const amp = Math.sqrt(2 / (Math.PI * x));
    const c = cos(chi), s = sin(chi);
    out[2 * order] = amp * (p * c - q * s);
    out[2 * order + 1] = amp * (p * s + q * c);
  }
}
