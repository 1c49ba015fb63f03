/**
 * The free-surface Green function in water of finite depth h (Capytaine's axes: z up, sea bottom
 * z = -h, time e^{-i omega t}; docs/bem.md section 2.3). From John's integral form,
 *
 *   G = 1/r + 1/r_b + sum_{m=1..4} PV int_0^inf e^{k w_m} J0(kR) f(k) dk + i pi c0 sum_m e^{k0 w_m} J0(k0 R)
 *   f(k) = (k + K) / ((k - K) - (k + K) e^{-2kh}),
 *   w_1 = z + zeta, w_2 = z - zeta - 2h, w_3 = zeta - z - 2h, w_4 = -z - zeta - 4h,
 *
 * (r_b: to the image of xi below the bottom; k0 the wavenumber, k0 tanh(k0 h) = K; c0 the residue
 * of f at k0). f is split as f = 1 + c0 / (k - k0) + r(k): the 1 gives four Rankine images
 * (frequency-independent, integrated exactly by the solver), c0 / (k - k0) the deep-water integral
 * c0 F(k0 R, k0 w_m) of greenFunction.ts, and the smooth remainder r, fitted by exponentials
 * r(kh) ~ sum_i a_i e^{-lambda_i k h} over 0 <= kh <= 20 (least squares on a fixed set of rates,
 * within 1e-4 as Capytaine's Prony decomposition), more Rankine terms a_i / |x - image - lambda_i h|.
 * At omega = infinity f = -1 + e^{-2kh} / (1 + e^{-2kh}): the images change sign and the remainder
 * is fitted the same way. omega = 0 is not defined in finite depth (the potential grows like
 * log R); it is refused.
 */
import { exp, log, tanh } from '../math/detmath.ts';
import { greenTable, waveIntegrals } from './greenFunction.ts';
import { rankineIntegral, type FlatPanel } from './rankine.ts';

/** The exponential rates lambda_i (per unit kh) of the remainder's fit. */
const RATES = (() => {
  const n = 16, lo = 0.05, hi = 12;
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) out[i] = lo * exp(log(hi / lo) * i / (n - 1));
  return out;
})();
/** Fit range in kh and sample count. */
const FIT_MAX = 20;
const FIT_SAMPLES = 801;

export interface FiniteDepthGreen {
  readonly depth: number;
  /**
   * The frequency-independent images of 1/r beyond the free-surface one: out[0], out[1] = S, D of
   * 1/r_b (the bottom image, same sign at every frequency); out[2], out[3] = S, D of the images
   * w_2, w_3, w_4 (their sign follows the free-surface image: + at finite frequency, - at infinity).
   */
  rankineImages(p: FlatPanel, x: number, y: number, z: number, nx: number, ny: number, nz: number, out: Float64Array): void;
  /** Sets the frequency: K = omega^2 / g (Infinity at infinite frequency) and the wavenumber k0. */
  prepare(K: number, k0: number): void;
  /**
   * The frequency-dependent part at horizontal distance R between heights z (field point) and zeta:
   * out = [G re, G im, dG/dR re, dG/dR im, dG/dz re, dG/dz im].
   */
  wave(R: number, z: number, zeta: number, out: Float64Array): void;
  /** Largest error of the remainder's fit at the last prepare (relative to its largest value). */
  fitError: number;
}

const TMP = new Float64Array(4);

/**
 * The images w_2, w_3, w_4 lie at least 2 (h - T) from the panels (T the deepest panel): their
 * part of G is smooth there, and wave() reads it from a table made per frequency on a grid of
 * FAR_STEPS steps per that distance (bicubic, within 2e-6 of the direct sum, tests/bem/green.test.ts),
 * instead of three more Green-function integrals and 48 exponential terms per panel pair.
 */
const FAR_STEPS = 16;

/**
 * h the water depth; rMax the largest horizontal distance between two panels and tMax the depth of
 * the deepest panel (both m), which bound the far images' table.
 */
export function finiteDepthGreen(h: number, rMax = 0, tMax = 0): FiniteDepthGreen {
  const table = greenTable();
  let c0 = 0, k0 = 0, infinite = false;
  const a = new Float64Array(RATES.length), b = new Float64Array(RATES.length);
  const w = new Float64Array(4);
  const sgn = [1, 1, -1, -1]; // dw_m/dz
  const cache = new Map<number, { a: Float64Array; c0h: number; err: number }>();
  const fitRemainder = (x0: number, inf: boolean): { a: Float64Array; c0h: number; err: number } => {
    const key = inf ? -1 : x0;
    const hit = cache.get(key);
    if (hit) return hit;
    // Samples of the remainder r(x), x = k h.
    const xs: number[] = [], ys: number[] = [];
    let c0h = 0;
    if (!inf) {
      const t = tanh(x0), nu = x0 * t;
      // c0 h = x0 (1 + t)^2 / (2 (t + x0 (1 - t^2))): the residue of f at x0 (per unit h).
      c0h = (x0 * (1 + t) * (1 + t)) / (2 * (t + x0 * (1 - t * t)));
      for (let s = 0; s < FIT_SAMPLES; s++) {
        const x = (FIT_MAX * s) / (FIT_SAMPLES - 1);
        if (Math.abs(x - x0) < 1e-3) continue;
        const e = exp(-2 * x);
        const f = (x + nu) / ((x - nu) - (x + nu) * e);
        xs.push(x); ys.push(f - 1 - c0h / (x - x0));
      }
    } else {
      for (let s = 0; s < FIT_SAMPLES; s++) {
        const x = (FIT_MAX * s) / (FIT_SAMPLES - 1);
        const e = exp(-2 * x);
        xs.push(x); ys.push(e / (1 + e));
      }
    }
    // Least squares on the fixed rates (normal equations with a small ridge, Cholesky).
    const n = RATES.length, m = xs.length;
    const M = new Float64Array(n * n), r = new Float64Array(n);
    const row = new Float64Array(n);
    let ymax = 0;
    for (let k = 0; k < m; k++) {
      for (let i = 0; i < n; i++) row[i] = exp(-RATES[i] * xs[k]);
      for (let i = 0; i < n; i++) {
        r[i] += row[i] * ys[k];
        for (let j = 0; j <= i; j++) M[i * n + j] += row[i] * row[j];
      }
      ymax = Math.max(ymax, Math.abs(ys[k]));
    }
    let trace = 0;
    for (let i = 0; i < n; i++) trace += M[i * n + i];
    for (let i = 0; i < n; i++) M[i * n + i] += 1e-13 * trace;
    const coef = choleskySolve(M, r, n);
    let err = 0;
    for (let k = 0; k < m; k++) {
      let s = 0;
      for (let i = 0; i < n; i++) s += coef[i] * exp(-RATES[i] * xs[k]);
      err = Math.max(err, Math.abs(s - ys[k]));
    }
    const out = { a: coef, c0h, err: err / Math.max(ymax, 1e-300) };
    cache.set(key, out);
    return out;
  };
  const wave = new Float64Array(4);
  // The far images' table: H(R, w) for w in [-2h - T, -2h + T] (w_2, w_3) and [-4h, -4h + 2T] (w_4).
  const useTable = rMax > 0 && tMax < h;
  const ell = 2 * (h - tMax);
  const dR = ell / FAR_STEPS;
  const nR = useTable ? Math.ceil(rMax / dR) + 4 : 0;
  const bands = [[-2 * h - tMax, -2 * h + tMax], [-4 * h, -4 * h + 2 * tMax]];
  const nW = useTable ? Math.ceil((2 * tMax) / dR) + 4 : 0;
  // [band][iR][iw][6]: G re, G im, dG/dR re, dG/dR im, dG/dw re, dG/dw im.
  const far = useTable ? new Float64Array(2 * nR * nW * 6) : new Float64Array(0);
  const w0 = bands.map((b) => b[0] - dR);
  const direct = new Float64Array(6);
  /** The part of G of one image at w, direct (the F integral and the exponential terms). */
  const image = (R: number, wm: number, out: Float64Array) => {
    let gr = 0, gi = 0, rr = 0, ri = 0, zr = 0, zi = 0;
    if (!infinite) {
      waveIntegrals(table, k0 * R, k0 * wm, wave);
      const rm = Math.sqrt(R * R + wm * wm);
      const eJ0 = Math.PI * c0 * wave[2];
      const fr = c0 * wave[0];
      gr += fr; gi += eJ0;
      rr += c0 * k0 * wave[1]; ri -= Math.PI * c0 * k0 * wave[3];
      zr += k0 * fr + c0 / rm; zi += k0 * eJ0;
    }
    for (let i = 0; i < a.length; i++) {
      const dz = wm - b[i];
      const q2 = R * R + dz * dz;
      const inv = 1 / Math.sqrt(q2), inv3 = inv / q2;
      gr += a[i] * inv;
      rr -= a[i] * R * inv3;
      zr -= a[i] * dz * inv3;
    }
    out[0] = gr; out[1] = gi; out[2] = rr; out[3] = ri; out[4] = zr; out[5] = zi;
  };
  const buildFar = () => {
    for (let band = 0; band < 2; band++) for (let ir = 0; ir < nR; ir++) for (let iw = 0; iw < nW; iw++) {
      // Node ir at R = (ir - 1) dR: the one at -dR holds the even (G) and odd (dG/dR) extensions.
      const Rn = (ir - 1) * dR;
      image(Math.abs(Rn), w0[band] + iw * dR, direct);
      if (Rn < 0) { direct[2] = -direct[2]; direct[3] = -direct[3]; }
      far.set(direct, ((band * nR + ir) * nW + iw) * 6);
    }
  };
  /** Adds sign * (the tabulated image at R, w) to acc (6 numbers): G and dG/dR plus sgnZ * dG/dw. */
  const acc = new Float64Array(6);
  const farAdd = (band: number, R: number, wm: number, sgnZ: number) => {
    const sr = R / dR + 1, sw = (wm - w0[band]) / dR;
    let ir = Math.floor(sr) - 1, iw = Math.floor(sw) - 1;
    if (ir < 0) ir = 0; else if (ir > nR - 4) ir = nR - 4;
    if (iw < 0) iw = 0; else if (iw > nW - 4) iw = nW - 4;
    const ta = sr - ir, tb = sw - iw;
    const a0 = -(ta - 1) * (ta - 2) * (ta - 3) / 6, a1 = ta * (ta - 2) * (ta - 3) / 2, a2 = -ta * (ta - 1) * (ta - 3) / 2, a3 = ta * (ta - 1) * (ta - 2) / 6;
    const b0 = -(tb - 1) * (tb - 2) * (tb - 3) / 6, b1 = tb * (tb - 2) * (tb - 3) / 2, b2 = -tb * (tb - 1) * (tb - 3) / 2, b3 = tb * (tb - 1) * (tb - 2) / 6;
    for (let i = 0; i < 4; i++) {
      const wa = i === 0 ? a0 : i === 1 ? a1 : i === 2 ? a2 : a3;
      const base = ((band * nR + ir + i) * nW + iw) * 6;
      for (let c = 0; c < 6; c++) {
        const v = b0 * far[base + c] + b1 * far[base + 6 + c] + b2 * far[base + 12 + c] + b3 * far[base + 18 + c];
        acc[c] += (c >= 4 ? sgnZ : 1) * wa * v;
      }
    }
  };
  const self: FiniteDepthGreen = {
    depth: h,
    fitError: 0,
    rankineImages(p, x, y, z, nx, ny, nz, out) {
      // Bottom image: the field point reflected about z = -h.
      rankineIntegral(p, x, y, -2 * h - z, false, TMP);
      out[0] = TMP[0]; out[1] = nx * TMP[1] + ny * TMP[2] - nz * TMP[3];
      // w_2 = z - 2h - zeta: the field point moved down 2h; w_3: up 2h; w_4: reflected about z = -2h.
      rankineIntegral(p, x, y, z - 2 * h, false, TMP);
      let s = TMP[0], d = nx * TMP[1] + ny * TMP[2] + nz * TMP[3];
      rankineIntegral(p, x, y, z + 2 * h, false, TMP);
      s += TMP[0]; d += nx * TMP[1] + ny * TMP[2] + nz * TMP[3];
      rankineIntegral(p, x, y, -z - 4 * h, false, TMP);
      s += TMP[0]; d += nx * TMP[1] + ny * TMP[2] - nz * TMP[3];
      out[2] = s; out[3] = d;
    },
    prepare(K, kk) {
      infinite = K === Infinity;
      k0 = kk;
      const fit = fitRemainder(infinite ? 0 : k0 * h, infinite);
      c0 = infinite ? 0 : fit.c0h / h;
      for (let i = 0; i < RATES.length; i++) { a[i] = fit.a[i]; b[i] = RATES[i] * h; }
      self.fitError = fit.err;
      if (useTable) buildFar();
    },
    wave(R, z, zeta, out) {
      w[0] = z + zeta; w[1] = z - zeta - 2 * h; w[2] = zeta - z - 2 * h; w[3] = -z - zeta - 4 * h;
      if (useTable && R <= (nR - 3) * dR) {
        image(R, w[0], direct);
        acc.fill(0);
        farAdd(0, R, w[1], 1);
        farAdd(0, R, w[2], -1);
        farAdd(1, R, w[3], -1);
        out[0] = direct[0] + acc[0]; out[1] = direct[1] + acc[1];
        out[2] = direct[2] + acc[2]; out[3] = direct[3] + acc[3];
        out[4] = direct[4] + acc[4]; out[5] = direct[5] + acc[5];
        return;
      }
      let gr = 0, gi = 0, rr = 0, ri = 0, zr = 0, zi = 0;
      for (let m = 0; m < 4; m++) {
        const wm = w[m];
        if (!infinite) {
          waveIntegrals(table, k0 * R, k0 * wm, wave);
          const rm = Math.sqrt(R * R + wm * wm);
          const eJ0 = Math.PI * c0 * wave[2];
          const fr = c0 * wave[0];
          gr += fr; gi += eJ0;
          rr += c0 * k0 * wave[1]; ri -= Math.PI * c0 * k0 * wave[3];
          zr += sgn[m] * (k0 * fr + c0 / rm); zi += sgn[m] * k0 * eJ0;
        }
        for (let i = 0; i < a.length; i++) {
          const dz = wm - b[i];
          const q2 = R * R + dz * dz;
          const inv = 1 / Math.sqrt(q2), inv3 = inv / q2;
          gr += a[i] * inv;
          rr -= a[i] * R * inv3;
          zr -= sgn[m] * a[i] * dz * inv3;
        }
      }
      out[0] = gr; out[1] = gi; out[2] = rr; out[3] = ri; out[4] = zr; out[5] = zi;
    },
  };
  return self;
}

function choleskySolve(M: Float64Array, r: Float64Array, n: number): Float64Array {
  const L = Float64Array.from(M);
  for (let j = 0; j < n; j++) {
    let d = L[j * n + j];
    for (let k = 0; k < j; k++) d -= L[j * n + k] * L[j * n + k];
    const l = Math.sqrt(Math.max(d, 1e-300));
    L[j * n + j] = l;
    for (let i = j + 1; i < n; i++) {
      let s = L[i * n + j];
      for (let k = 0; k < j; k++) s -= L[i * n + k] * L[j * n + k];
      L[i * n + j] = s / l;
    }
  }
  const y = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let s = r[i];
    for (let k = 0; k < i; k++) s -= L[i * n + k] * y[k];
    y[i] = s / L[i * n + i];
  }
  for (let i = n - 1; i >= 0; i--) {
    let s = y[i];
    for (let k = i + 1; k < n; k++) s -= L[k * n + i] * y[k];
    y[i] = s / L[i * n + i];
  }
  return y;
}
