/**
 * Deterministic elementary functions for the physics core.
 *
 * `Math.sin`, `Math.exp`, `x ** y` and the other transcendental functions are not specified to the
 * last bit by ECMAScript, and Node 20 and Chromium give different bits for some inputs. Everything
 * here is built only from operations IEEE 754 specifies exactly (+, -, *, /, Math.sqrt, comparisons,
 * Math.abs/floor/round) plus reinterpretation of a double's bits through a typed array, so the result
 * is the same on every conforming engine. See docs/determinism.md for ranges and accuracy.
 *
 * Methods (all standard, coefficients fitted for this file, see docs/determinism.md):
 * - sin, cos, tan: reduction by pi/2 (Cody-Waite with a three-part pi/2 up to |x| ~ 1.6e6, a
 *   four-part one up to ~8.4e8, and a Payne-Hanek reduction with 1248 bits of 2/pi beyond), the
 *   reduced argument kept as a double-double, and near-minimax polynomials on [-pi/4, pi/4].
 * - exp, expm1: x = k ln2 + r, |r| <= ln2/2, a polynomial for (e^r - 1 - r)/r^2, scaling by 2^k
 *   through the exponent bits.
 * - log, log1p: x = 2^e m with m in [sqrt(1/2), sqrt(2)), log m = 2 atanh(s), s = (m-1)/(m+1).
 * - pow: log in double-double (about 2^-65 relative), y log x as a double-double, exp of it.
 * - atan, atan2: reduction to |t| <= 0.4375 with atan(c) + atan((a-c)/(1+ac)), c in {1/2, 1, 3/2,
 *   infinity}, and a polynomial for atan.
 * - sinh, cosh, tanh, asinh, acosh, atanh: identities on expm1, exp, log1p and log.
 * - cbrt: polynomial start, Halley iterations, one double-double residual correction.
 * - hypot: scaled sqrt(a^2 + b^2) with a double-double correction.
 */

// ---------------------------------------------------------------------------------------------
// Bit access. Typed-array reinterpretation is exact and engine-independent; the word order is
// detected once so the code works on either endianness.

const F64 = new Float64Array(1);
const U32 = new Uint32Array(F64.buffer);
F64[0] = 1;
const HI = U32[1] === 0x3ff00000 ? 1 : 0;
const LO = 1 - HI;

/** 2^n for integer n in [-1022, 1023], exactly. */
function pow2(n: number): number {
  U32[LO] = 0;
  U32[HI] = (n + 1023) << 20;
  return F64[0];
}

/** v * 2^n with a single rounding (n integer in about [-1600, 2046]). */
function scale2(v: number, n: number): number {
  if (n > 1023) {
    if (n > 2046) return v * 8.98846567431158e307 * 8.98846567431158e307;
    return v * 8.98846567431158e307 * pow2(n - 1023);
  }
  if (n < -1022) return (v * pow2(n + 600)) * 2.409919865102884e-181; // 2^-600
  return v * pow2(n);
}

const SPLIT = 134217729; // 2^27 + 1, Dekker's splitter
const TWO54 = 18014398509481984;
const TWO_M54 = 5.551115123125783e-17;
const TWO_M27 = 7.450580596923828e-9;
const TWO_M28 = 3.725290298461914e-9;

// ---------------------------------------------------------------------------------------------
// Constants (double roundings of the exact values; parts of pi/2 and ln2 with trailing zero bits so
// that k * part is exact). The reduction constants are written as literals in reduce() and in
// sin/cos/sincos (see the note above the polynomial coefficients); their values:

//   TWO_OVER_PI = 0.6366197723675814
// pi/2 = A1 + A2 + A3 (+1e-37): A1, A2 have 33 significant bits, exact times k < 2^20.
//   PIO2_A1 = 1.5707963267341256
//   PIO2_A2 = 6.077100506303966e-11
//   PIO2_A3 = 2.0222662487959506e-21
//   TIER_A_MAX = 1647000 // < 2^20 * pi/2
// pi/2 = B1 + B2 + B3 + B4 (+5e-40): B1..B3 have 24 significant bits, exact times k < 2^29.
//   PIO2_B1 = 1.5707963705062866
//   PIO2_B2 = -4.371138828673793e-8
//   PIO2_B3 = -1.7151245100058819e-15
//   PIO2_B4 = 1.0562999066987428e-23
//   TIER_B_MAX = 843000000 // < 2^29 * pi/2
const PI_H = 3.141592653589793;
const PI_L = 1.2246467991473532e-16;
const PIO2_H = 1.5707963267948966;
const PIO2_L = 6.123233995736766e-17;
const PIO4_H = 0.7853981633974483;
const PIO4_L = 3.061616997868383e-17;
const PI3O4 = 2.356194490192345;
const ATAN_HALF_H = 0.4636476090008061;
const ATAN_HALF_L = 2.2698777452961687e-17;
const ATAN_3HALF_H = 0.982793723247329;
const ATAN_3HALF_L = 1.3903311031230998e-17;
const LN2 = 0.6931471805599453;
// ln2 = LN2_HI + LN2_LO (+2e-31): LN2_HI has 42 significant bits, exact times |k| < 2^11.
const LN2_HI = 0.6931471805598903;
const LN2_LO = 5.497923018708371e-14;
const INV_LN2 = 1.4426950408889634;
const TWO_THIRDS_H = 0.6666666666666666;
const TWO_THIRDS_L = 3.700743415417188e-17;
const SQRT2 = 1.4142135623730951;

// 2/pi in base 2^24: 2/pi = sum_i TWO_OVER_PI_24[i] * 2^(-24 (i + 1)), 52 digits (1248 bits).
const TWO_OVER_PI_24 = [
  10680707, 7228996, 1387004, 2578385, 16069853, 12639074, 9804092, 4427841, 16666979, 11263675,
  12935607, 2387514, 4345298, 14681673, 3074569, 13734428, 16653803, 1880361, 10960616, 8533493,
  3062596, 8710556, 7349940, 6258241, 3772886, 3769171, 3798172, 8675211, 12450088, 3874808,
  9961438, 366607, 15675153, 9132554, 7151469, 3571407, 2607881, 12013382, 4155038, 6285869,
  7677882, 13102053, 15825725, 473591, 9065106, 15363067, 6271263, 9264392, 5636912, 4652155,
  7056368, 13614112,
];

// The hot path (reduce, the sin/cos kernels, sin, cos, sincos) has these constants written out as
// literals: in V8 each read of a module-level binding is a load plus a hole check.
// Polynomial coefficients, fitted (Chebyshev, mpmath, 80 digits) and rounded to double.
// sin r = r + r z S(z), z = r^2 <= 0.6178; fit error 2.1e-17.
const S0 = -0.16666666666666666;
const S1 = 0.00833333333333093;
const S2 = -0.00019841269836730775;
const S3 = 2.7557316088142892e-6;
const S4 = -2.5051128844138243e-8;
const S5 = 1.591791326060528e-10;
// cos r = 1 - z/2 + z^2 C(z); fit error 1.3e-18.
const C0 = 0.041666666666666664;
const C1 = -0.0013888888888887387;
const C2 = 2.4801587298748298e-5;
const C3 = -2.755731726271544e-7;
const C4 = 2.087614439109986e-9;
const C5 = -1.1382497276277866e-11;
// e^r = 1 + r + r^2 E(r), |r| <= 0.3505; fit error 1.6e-18.
const E0 = 0.5;
const E1 = 0.1666666666666667;
const E2 = 0.04166666666666667;
const E3 = 0.008333333333325463;
const E4 = 0.0013888888888883267;
const E5 = 0.0001984126987714649;
const E6 = 2.4801587327208662e-5;
const E7 = 2.7557252483092994e-6;
const E8 = 2.755727155998039e-7;
const E9 = 2.5106417546141586e-8;
const E10 = 2.0915544280692293e-9;
// 2 atanh(s) = 2s + s z T(z), z = s^2 <= 0.0295; fit error 3.2e-16 (times z/2 in the result).
const T0 = 0.666666666666667;
const T1 = 0.3999999999989819;
const T2 = 0.28571428626570206;
const T3 = 0.2222221103781659;
const T4 = 0.18182896183483085;
const T5 = 0.15331487235865734;
const T6 = 0.14619343453512615;
// 2 atanh(s) = 2s + 2s^3/3 + s^5 U(z) (for pow's double-double log); fit error 1.9e-18.
const U0 = 0.4;
const U1 = 0.2857142857142938;
const U2 = 0.2222222222164882;
const U3 = 0.1818181833699257;
const U4 = 0.15384594791762352;
const U5 = 0.13334813971292003;
const U6 = 0.11705988156500907;
const U7 = 0.11725771221811145;
// atan t = t + t z A(z), z = t^2 <= 0.1915; fit error 3.9e-18.
const A0 = -0.3333333333333333;
const A1 = 0.19999999999999407;
const A2 = -0.1428571428556615;
const A3 = 0.11111111096587765;
const A4 = -0.09090908353049669;
const A5 = 0.0769228548876496;
const A6 = -0.06666240859375808;
const A7 = 0.0587693549653035;
const A8 = -0.05216607416783708;
const A9 = 0.044919637149159995;
const A10 = -0.033121323310643644;
const A11 = 0.01476642155379467;
// sinh a = a + a z H(z), z = a^2 <= 1; fit error 3.5e-19.
const H0 = 0.16666666666666666;
const H1 = 0.008333333333333299;
const H2 = 0.00019841269841324198;
const H3 = 2.7557319191381816e-6;
const H4 = 2.5052117695907823e-8;
const H5 = 1.6057679623801638e-10;
const H6 = 7.746178593018827e-13;
// cbrt start on [1, 8): error 0.0085.
const Q0 = 0.7167346418604423;
const Q1 = 0.3288364544631474;
const Q2 = -0.03402605365290486;
const Q3 = 0.0016274953380330931;

// ---------------------------------------------------------------------------------------------
// Trigonometric functions.

/** Reduced argument r = RED[0] + RED[1] (|r| <= pi/4 + tiny) set by reduce() (an array: see LOG_DD). */
const RED = new Float64Array(2);
const PH_D = new Float64Array(8);

/**
 * Reduces finite x to x - n pi/2 (double-double in redH/redL) and returns n mod 4 in 0..3.
 * x must be finite with |x| > pi/4.
 */
function reduce(x: number): number {
  const ax = Math.abs(x);
  if (ax < 1647000) {
    const k = Math.round(x * 0.6366197723675814);
    const t = x - k * 1.5707963267341256; // exact
    const w = k * 6.077100506303966e-11; // exact
    const y = t - w;
    const bv = y - t;
    const e = (t - (y - bv)) + (-w - bv); // two-sum error
    const tail = e - k * 2.0222662487959506e-21;
    const rh = y + tail;
    RED[1] = (y - rh) + tail;
    RED[0] = rh;
    return k & 3;
  }
  if (ax < 843000000) {
    const k = Math.round(x * 0.6366197723675814);
    const t = x - k * 1.5707963705062866;
    const w2 = k * -4.371138828673793e-8;
    const y2 = t - w2;
    let bv = y2 - t;
    const e2 = (t - (y2 - bv)) + (-w2 - bv);
    const w3 = k * -1.7151245100058819e-15;
    const y3 = y2 - w3;
    bv = y3 - y2;
    const e3 = (y2 - (y3 - bv)) + (-w3 - bv);
    const tail = (e2 + e3) - k * 1.0562999066987428e-23;
    const rh = y3 + tail;
    RED[1] = (y3 - rh) + tail;
    RED[0] = rh;
    return k & 3;
  }
  return reducePayneHanek(x);
}

/** Payne-Hanek reduction for |x| >= 2^29: x * 2/pi mod 4 from the digits of 2/pi. */
function reducePayneHanek(x: number): number {
  const ax = Math.abs(x);
  F64[0] = ax;
  const hi = U32[HI];
  const q = ((hi >>> 20) & 0x7ff) - 1075; // ax = M 2^q, M a 53-bit integer; q >= -23 here
  U32[HI] = (hi & 0x000fffff) | (1075 << 20);
  const m = F64[0]; // M
  const m0 = Math.floor(m * 3.552713678800501e-15); // 2^-48
  let rest = m - m0 * 281474976710656;
  const m1 = Math.floor(rest * 5.960464477539063e-8); // 2^-24
  const m2 = rest - m1 * 16777216;
  // Digit position p carries weight 2^(q + 24 - 24 p); positions with weight >= 4 are multiples of 4.
  const p0 = Math.floor((q + 22) / 24) + 1;
  for (let i = 0; i < 8; i++) {
    const p = p0 + i;
    let s = 0;
    if (p >= 0) s += m0 * TWO_OVER_PI_24[p];
    if (p >= 1) s += m1 * TWO_OVER_PI_24[p - 1];
    if (p >= 2) s += m2 * TWO_OVER_PI_24[p - 2];
    PH_D[i] = s;
  }
  for (let i = 7; i > 0; i--) {
    const c = Math.floor(PH_D[i] * 5.960464477539063e-8);
    PH_D[i] -= c * 16777216;
    PH_D[i - 1] += c;
  }
  const w0 = q + 24 - 24 * p0; // in [-22, 1]
  let v = PH_D[0] * pow2(w0);
  v -= 4 * Math.floor(v * 0.25); // [0, 4)
  let wgt = pow2(w0 - 24);
  const d1 = PH_D[1] * wgt;
  const n = Math.round(v + d1);
  let s = (v - n) + d1; // exact
  let acc = 0;
  for (let i = 2; i < 8; i++) {
    wgt *= 5.960464477539063e-8;
    const d = PH_D[i] * wgt;
    const sum = s + d;
    const bv = sum - s;
    acc += (s - (sum - bv)) + (d - bv);
    s = sum;
  }
  const fh = s + acc;
  const fl = (s - fh) + acc;
  // r = f * pi/2 as a double-double
  const c1 = SPLIT * fh;
  const ah = c1 - (c1 - fh);
  const al = fh - ah;
  const c2 = SPLIT * PIO2_H;
  const bh = c2 - (c2 - PIO2_H);
  const bl = PIO2_H - bh;
  const ph = fh * PIO2_H;
  const pl = ((ah * bh - ph) + ah * bl + al * bh) + al * bl;
  const tl = pl + (fh * PIO2_L + fl * PIO2_H);
  const rh = ph + tl;
  rest = (ph - rh) + tl;
  let quadrant = n & 3;
  if (x < 0) {
    RED[0] = -rh;
    RED[1] = -rest;
    quadrant = (4 - quadrant) & 3;
  } else {
    RED[0] = rh;
    RED[1] = rest;
  }
  return quadrant;
}

/** sin(rh + rl) for |rh| <= pi/4 + tiny. */
function sinKernel(rh: number, rl: number): number {
  const z = rh * rh;
  const s = -0.16666666666666666 + z * (0.00833333333333093 + z * (-0.00019841269836730775 + z * (2.7557316088142892e-6 + z * (-2.5051128844138243e-8 + z * 1.591791326060528e-10))));
  return rh + (z * (rh * s - 0.5 * rl) + rl);
}

/** cos(rh + rl) for |rh| <= pi/4 + tiny. */
function cosKernel(rh: number, rl: number): number {
  const z = rh * rh;
  const c = 0.041666666666666664 + z * (-0.0013888888888887387 + z * (2.4801587298748298e-5 + z * (-2.755731726271544e-7 + z * (2.087614439109986e-9 + z * -1.1382497276277866e-11))));
  return 1 - (0.5 * z - (z * z * c - rh * rl));
}

export function sin(x: number): number {
  if (Math.abs(x) <= 0.7853981633974483) return Math.abs(x) < 7.450580596923828e-9 ? x : sinKernel(x, 0); // keeps -0
  if (!(Math.abs(x) < Infinity)) return x - x; // NaN for NaN and +-Infinity
  let n: number;
  let rh: number;
  let rl: number;
  if (Math.abs(x) < 1647000) {
    // tier A of reduce(), inlined for the hot loop
    const k = Math.round(x * 0.6366197723675814);
    const t = x - k * 1.5707963267341256;
    const w = k * 6.077100506303966e-11;
    const y = t - w;
    const bv = y - t;
    const tail = ((t - (y - bv)) + (-w - bv)) - k * 2.0222662487959506e-21;
    rh = y + tail;
    rl = (y - rh) + tail;
    n = k & 3;
  } else {
    n = reduce(x);
    rh = RED[0];
    rl = RED[1];
  }
  switch (n) {
    case 0: return sinKernel(rh, rl);
    case 1: return cosKernel(rh, rl);
    case 2: return -sinKernel(rh, rl);
    default: return -cosKernel(rh, rl);
  }
}

export function cos(x: number): number {
  if (Math.abs(x) <= 0.7853981633974483) return cosKernel(x, 0);
  if (!(Math.abs(x) < Infinity)) return x - x;
  let n: number;
  let rh: number;
  let rl: number;
  if (Math.abs(x) < 1647000) {
    // tier A of reduce(), inlined for the hot loop
    const k = Math.round(x * 0.6366197723675814);
    const t = x - k * 1.5707963267341256;
    const w = k * 6.077100506303966e-11;
    const y = t - w;
    const bv = y - t;
    const tail = ((t - (y - bv)) + (-w - bv)) - k * 2.0222662487959506e-21;
    rh = y + tail;
    rl = (y - rh) + tail;
    n = k & 3;
  } else {
    n = reduce(x);
    rh = RED[0];
    rl = RED[1];
  }
  switch (n) {
    case 0: return cosKernel(rh, rl);
    case 1: return -sinKernel(rh, rl);
    case 2: return -cosKernel(rh, rl);
    default: return sinKernel(rh, rl);
  }
}

const SINCOS_IN = new Float64Array(1);

/** Writes sin(x) to out[offset] and cos(x) to out[offset + 1], sharing one reduction. */
export function sincos(x: number, out: Float64Array, offset = 0): void {
  SINCOS_IN[0] = x;
  sincosAt(SINCOS_IN, 0, out, offset);
}

/**
 * sinOut[j] = sin(src[j]), cosOut[j] = cos(src[j]) for j < n: sincosAt over an array, the same
 * operations (so the same bits) in one loop, for the wave components' phases (no call and no
 * array round trip per element).
 */
export function sincosArray(src: Float64Array, n: number, sinOut: Float64Array, cosOut: Float64Array): void {
  for (let j = 0; j < n; j++) {
    const x = src[j];
    let rh = x;
    let rl = 0;
    let q = 0;
    if (!(Math.abs(x) <= 0.7853981633974483)) {
      if (!(Math.abs(x) < Infinity)) {
        sinOut[j] = x - x;
        cosOut[j] = x - x;
        continue;
      }
      if (Math.abs(x) < 1647000) {
        const k = Math.round(x * 0.6366197723675814);
        const t = x - k * 1.5707963267341256;
        const w = k * 6.077100506303966e-11;
        const y = t - w;
        const bv = y - t;
        const tail = ((t - (y - bv)) + (-w - bv)) - k * 2.0222662487959506e-21;
        rh = y + tail;
        rl = (y - rh) + tail;
        q = k & 3;
      } else {
        q = reduce(x);
        rh = RED[0];
        rl = RED[1];
      }
    }
    const z = rh * rh;
    const sp = -0.16666666666666666 + z * (0.00833333333333093 + z * (-0.00019841269836730775 + z * (2.7557316088142892e-6 + z * (-2.5051128844138243e-8 + z * 1.591791326060528e-10))));
    const s = Math.abs(rh) < 7.450580596923828e-9 && q === 0 ? rh : rh + (z * (rh * sp - 0.5 * rl) + rl);
    const cp = 0.041666666666666664 + z * (-0.0013888888888887387 + z * (2.4801587298748298e-5 + z * (-2.755731726271544e-7 + z * (2.087614439109986e-9 + z * -1.1382497276277866e-11))));
    const c = 1 - (0.5 * z - (z * z * cp - rh * rl));
    // The quadrant by indexing and signs, not branches (a wave component's quadrant is random:
    // a branch on it mispredicts); a product by +-1 is exact, -0 included.
    const odd = q & 1;
    sinOut[j] = SIGN_SIN[q] * (odd === 0 ? s : c);
    cosOut[j] = SIGN_COS[q] * (odd === 0 ? c : s);
  }
}
/** Signs of sin and cos in quadrant q: sin = (s, c, -s, -c), cos = (c, -s, -c, s). */
const SIGN_SIN = Float64Array.of(1, 1, -1, -1);
const SIGN_COS = Float64Array.of(1, -1, -1, 1);

/**
 * sincos of src[i] into out[offset], out[offset + 1]: the hot-path form. A double passed to a
 * call that V8 does not inline is boxed (an allocation per call); an array element is not.
 */
export function sincosAt(src: Float64Array, i: number, out: Float64Array, offset: number): void {
  const x = src[i];
  let rh = x;
  let rl = 0;
  let n = 0;
  if (!(Math.abs(x) <= 0.7853981633974483)) {
    if (!(Math.abs(x) < Infinity)) {
      out[offset] = x - x;
      out[offset + 1] = x - x;
      return;
    }
    if (Math.abs(x) < 1647000) {
      const k = Math.round(x * 0.6366197723675814);
      const t = x - k * 1.5707963267341256;
      const w = k * 6.077100506303966e-11;
      const y = t - w;
      const bv = y - t;
      const tail = ((t - (y - bv)) + (-w - bv)) - k * 2.0222662487959506e-21;
      rh = y + tail;
      rl = (y - rh) + tail;
      n = k & 3;
    } else {
      n = reduce(x);
      rh = RED[0];
      rl = RED[1];
    }
  }
  // sinKernel and cosKernel written out: a double returned by a call that V8 does not inline is
  // boxed (an allocation per call), and sincos is on the hot path.
  const z = rh * rh;
  const sp = -0.16666666666666666 + z * (0.00833333333333093 + z * (-0.00019841269836730775 + z * (2.7557316088142892e-6 + z * (-2.5051128844138243e-8 + z * 1.591791326060528e-10))));
  const s = Math.abs(rh) < 7.450580596923828e-9 && n === 0 ? rh : rh + (z * (rh * sp - 0.5 * rl) + rl); // keeps -0
  const cp = 0.041666666666666664 + z * (-0.0013888888888887387 + z * (2.4801587298748298e-5 + z * (-2.755731726271544e-7 + z * (2.087614439109986e-9 + z * -1.1382497276277866e-11))));
  const c = 1 - (0.5 * z - (z * z * cp - rh * rl));
  switch (n) {
    case 0: out[offset] = s; out[offset + 1] = c; break;
    case 1: out[offset] = c; out[offset + 1] = -s; break;
    case 2: out[offset] = -s; out[offset + 1] = -c; break;
    default: out[offset] = -c; out[offset + 1] = s; break;
  }
}

export function tan(x: number): number {
  const ax = Math.abs(x);
  if (ax < TWO_M27) return x; // also +-0
  let rh = x;
  let rl = 0;
  let n = 0;
  if (!(ax <= PIO4_H)) {
    if (!(ax < Infinity)) return x - x;
    n = reduce(x);
    rh = RED[0];
    rl = RED[1];
  }
  // numerator sin r = nh + nl, denominator cos r = dh + dl, each to ~2^-100 relative
  const z = rh * rh;
  const s = S0 + z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * S5))));
  const st = z * (rh * s - 0.5 * rl) + rl;
  const nh = rh + st;
  const nl = st - (nh - rh);
  const cs = SPLIT * rh;
  const ah = cs - (cs - rh);
  const al = rh - ah;
  const zl = ((ah * ah - z) + 2 * ah * al) + al * al; // z + zl = rh^2 exactly
  const c = C0 + z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * C5))));
  const hz = 0.5 * z;
  let dh = 1 - hz;
  let dl = ((1 - dh) - hz) + ((z * z * c - rh * rl) - 0.5 * zl);
  const d = dh + dl;
  dl -= d - dh;
  dh = d;
  if ((n & 1) === 0) return ddDiv(nh, nl, dh, dl);
  return -ddDiv(dh, dl, nh, nl);
}

/** (ah + al) / (bh + bl) rounded to double (about 0.5 ulp). */
function ddDiv(ah: number, al: number, bh: number, bl: number): number {
  const q = ah / bh;
  const cq = SPLIT * q;
  const qh = cq - (cq - q);
  const ql = q - qh;
  const cb = SPLIT * bh;
  const bhh = cb - (cb - bh);
  const bhl = bh - bhh;
  const ph = q * bh;
  const pl = ((qh * bhh - ph) + qh * bhl + ql * bhh) + ql * bhl;
  const res = (((ah - ph) - pl) + al) - q * bl;
  return q + res / bh;
}

// ---------------------------------------------------------------------------------------------
// Exponentials.

/** e^(xh + xl) * 2^adj for |xh| <= ~746, |xl| <= ~ulp(xh); scaling rounds once. */
function expCore(xh: number, xl: number, adj: number): number {
  const k = Math.round(xh * INV_LN2);
  const hi = xh - k * LN2_HI; // exact
  const c = xl - k * LN2_LO;
  const rh = hi + c;
  const bv = rh - hi;
  const rl = (hi - (rh - bv)) + (c - bv);
  const p = E0 + rh * (E1 + rh * (E2 + rh * (E3 + rh * (E4 + rh * (E5 + rh * (E6 + rh * (E7 + rh * (E8 + rh * (E9 + rh * E10)))))))));
  const er = 1 + (rh + (rh * rh * p + rl * (1 + rh)));
  return scale2(er, k + adj);
}

const EXP_IN = new Float64Array(3);

/** expCore(EXP_IN[0], EXP_IN[1], EXP_IN[2]) into out[o], with no boxed double (pow's form). */
function expCoreInto(out: Float64Array, o: number): void {
  const xh = EXP_IN[0], xl = EXP_IN[1], adj = EXP_IN[2];
  const k = Math.round(xh * INV_LN2);
  const hi = xh - k * LN2_HI; // exact
  const c = xl - k * LN2_LO;
  const rh = hi + c;
  const bv = rh - hi;
  const rl = (hi - (rh - bv)) + (c - bv);
  const p = E0 + rh * (E1 + rh * (E2 + rh * (E3 + rh * (E4 + rh * (E5 + rh * (E6 + rh * (E7 + rh * (E8 + rh * (E9 + rh * E10)))))))));
  const er = 1 + (rh + (rh * rh * p + rl * (1 + rh)));
  // scale2(er, k + adj) written out, 2^m built in the exponent bits as pow2 does.
  const n = k + adj;
  if (n > 1023) {
    if (n > 2046) { out[o] = er * 8.98846567431158e307 * 8.98846567431158e307; return; }
    U32[LO] = 0; U32[HI] = (n - 1023 + 1023) << 20;
    out[o] = er * 8.98846567431158e307 * F64[0];
    return;
  }
  if (n < -1022) {
    U32[LO] = 0; U32[HI] = (n + 600 + 1023) << 20;
    out[o] = (er * F64[0]) * 2.409919865102884e-181;
    return;
  }
  U32[LO] = 0; U32[HI] = (n + 1023) << 20;
  out[o] = er * F64[0];
}

export function exp(x: number): number {
  if (!(x <= 709.8)) return x > 0 ? Infinity : x - x; // +Inf, or NaN
  if (x < -745.2) return 0; // also -Infinity
  return expCore(x, 0, 0);
}

export function expm1(x: number): number {
  const ax = Math.abs(x);
  if (ax < TWO_M54) return x; // also +-0
  if (!(x <= 709.8)) return x > 0 ? Infinity : x - x;
  if (x < -40) return -1;
  if (x > 40) return expCore(x, 0, 0);
  const k = Math.round(x * INV_LN2);
  let rh = x;
  let rl = 0;
  if (k !== 0) {
    const hi = x - k * LN2_HI;
    const c = -k * LN2_LO;
    rh = hi + c;
    const bv = rh - hi;
    rl = (hi - (rh - bv)) + (c - bv);
  }
  const p = E0 + rh * (E1 + rh * (E2 + rh * (E3 + rh * (E4 + rh * (E5 + rh * (E6 + rh * (E7 + rh * (E8 + rh * (E9 + rh * E10)))))))));
  const q = rh * rh * p + rl * (1 + rh);
  const emh = rh + q; // expm1(r) = emh + eml
  if (k === 0) return emh;
  const eml = q - (emh - rh);
  const t = pow2(k);
  if (k <= 53) {
    // 2^k (1 + em) - 1 = (2^k - 1) + 2^k em, with 2^k - 1 exact
    const a = t - 1;
    const b = t * emh;
    const s = a + b;
    const bv = s - a;
    const se = (a - (s - bv)) + (b - bv);
    return s + (se + t * eml);
  }
  const s = 1 + emh;
  const se = emh - (s - 1);
  return t * (s + (se + (eml - 1 / t)));
}

/** e^|x| / 2 without intermediate overflow. */
function expHalf(a: number): number {
  if (a > 711) return Infinity;
  return expCore(a, 0, -1);
}

export function sinh(x: number): number {
  const a = Math.abs(x);
  if (a < TWO_M28) return x; // also +-0
  if (!(a < Infinity)) return x; // NaN or +-Infinity
  let h: number;
  if (a < 1) {
    const z = a * a;
    h = a + a * z * (H0 + z * (H1 + z * (H2 + z * (H3 + z * (H4 + z * (H5 + z * H6))))));
  } else if (a < 22) {
    const e = expm1(a);
    h = 0.5 * (e + e / (e + 1));
  } else {
    h = expHalf(a);
  }
  return x < 0 ? -h : h;
}

export function cosh(x: number): number {
  const a = Math.abs(x);
  if (!(a < Infinity)) return a; // NaN or +Infinity
  if (a < 0.34657359027997264) {
    const e = expm1(a);
    return 1 + (e * e) / (2 * (1 + e));
  }
  if (a < 22) {
    const t = exp(a);
    return 0.5 * t + 0.5 / t;
  }
  return expHalf(a);
}

export function tanh(x: number): number {
  const a = Math.abs(x);
  if (a < TWO_M28) return x; // also +-0
  if (a !== a) return x;
  let t: number;
  if (a < 1) {
    // E / (E + 2) with E = expm1(2a), the denominator as a double-double
    const e = expm1(2 * a);
    const dh = e + 2;
    const dl = e >= 2 ? (e - dh) + 2 : (2 - dh) + e;
    t = ddDiv(e, 0, dh, dl);
  } else if (a < 22) {
    const e = expm1(2 * a);
    t = 1 - 2 / (e + 2);
  } else {
    t = 1;
  }
  return x < 0 ? -t : t;
}

// ---------------------------------------------------------------------------------------------
// Logarithms.

/**
 * log(x) + cc for finite x > 0, where cc is a small correction (|cc| < ~ulp(log x)) added before
 * the final rounding (used by log1p).
 */
function logCore(x: number, cc: number): number {
  F64[0] = x;
  let hi = U32[HI];
  let e = (hi >>> 20) - 1023;
  if (e === -1023) {
    // subnormal
    F64[0] = x * TWO54;
    hi = U32[HI];
    e = (hi >>> 20) - 1077;
  }
  U32[HI] = (hi & 0x000fffff) | 0x3ff00000;
  let m = F64[0]; // [1, 2)
  if (m > SQRT2) {
    m *= 0.5;
    e += 1;
  }
  const f = m - 1; // exact
  const s = f / (2 + f);
  const z = s * s;
  const r = z * (T0 + z * (T1 + z * (T2 + z * (T3 + z * (T4 + z * (T5 + z * T6))))));
  const hfsq = 0.5 * f * f;
  // log(1 + f) = f - (hfsq - s (hfsq + r))
  return e * LN2_HI - ((hfsq - (s * (hfsq + r) + (e * LN2_LO + cc))) - f);
}

export function log(x: number): number {
  if (!(x > 0)) return x === 0 ? -Infinity : NaN; // NaN, negative, +-0
  if (x === Infinity) return x;
  return logCore(x, 0);
}

export function log1p(x: number): number {
  if (!(x > -1)) return x === -1 ? -Infinity : NaN;
  const ax = Math.abs(x);
  if (ax < TWO_M54) return x; // also +-0
  if (x === Infinity) return x;
  const u = 1 + x;
  // c = (1 + x) - u exactly
  const c = ax <= 1 ? x - (u - 1) : 1 - (u - x);
  return logCore(u, c / u);
}

/** Double-double log: sets LOG_DD[0] + LOG_DD[1] = log(x) to about 2^-65 relative. x finite > 0. */
// (An array, not two module-level lets: storing a double in a module binding allocates.)
const LOG_DD = new Float64Array(2);
/** Double-double log of LOG_DD[0], in place (input through the array: no boxed double argument). */
function logDDInPlace(): void {
  const x = LOG_DD[0];
  F64[0] = x;
  let hi = U32[HI];
  let e = (hi >>> 20) - 1023;
  if (e === -1023) {
    F64[0] = x * TWO54;
    hi = U32[HI];
    e = (hi >>> 20) - 1077;
  }
  U32[HI] = (hi & 0x000fffff) | 0x3ff00000;
  let m = F64[0];
  if (m > SQRT2) {
    m *= 0.5;
    e += 1;
  }
  const f = m - 1;
  // s = f / (2 + f) as sh + sl
  const dh = 2 + f;
  const dl = f - (dh - 2);
  const sh = f / dh;
  let c = SPLIT * sh;
  const shh = c - (c - sh);
  const shl = sh - shh;
  c = SPLIT * dh;
  const dhh = c - (c - dh);
  const dhl = dh - dhh;
  const ph = sh * dh;
  const pl = ((shh * dhh - ph) + shh * dhl + shl * dhh) + shl * dhl;
  const sl = (((f - ph) - pl) - sh * dl) / dh;
  // s^2 = qh + ql
  const qh = sh * sh;
  const ql = (((shh * shh - qh) + 2 * shh * shl) + shl * shl) + 2 * sh * sl;
  // s^3 = ch + cl
  c = SPLIT * qh;
  const qhh = c - (c - qh);
  const qhl = qh - qhh;
  const ch = qh * sh;
  const cl = (((qhh * shh - ch) + qhh * shl + qhl * shh) + qhl * shl) + (qh * sl + ql * sh);
  // (2/3) s^3 = th + tl
  c = SPLIT * ch;
  const chh = c - (c - ch);
  const chl = ch - chh;
  c = SPLIT * TWO_THIRDS_H;
  const t3h = c - (c - TWO_THIRDS_H);
  const t3l = TWO_THIRDS_H - t3h;
  const th = ch * TWO_THIRDS_H;
  const tl = (((chh * t3h - th) + chh * t3l + chl * t3h) + chl * t3l) + (ch * TWO_THIRDS_L + cl * TWO_THIRDS_H);
  const tail = sh * qh * qh * (U0 + qh * (U1 + qh * (U2 + qh * (U3 + qh * (U4 + qh * (U5 + qh * (U6 + qh * U7)))))));
  // 2s + th
  const a0 = 2 * sh;
  let sum = a0 + th;
  let bv = sum - a0;
  let lo = ((a0 - (sum - bv)) + (th - bv)) + (2 * sl + tl + tail);
  // + e ln2
  const eh = e * LN2_HI;
  const s2 = eh + sum;
  bv = s2 - eh;
  lo += ((eh - (s2 - bv)) + (sum - bv)) + e * LN2_LO;
  sum = s2 + lo;
  LOG_DD[1] = lo - (sum - s2);
  LOG_DD[0] = sum;
}

function isOddInteger(y: number): boolean {
  return Math.abs(y) < 9007199254740992 && Math.floor(y) === y && Math.floor(y * 0.5) * 2 !== y;
}

const POW = new Float64Array(1);

/** x ** y with the special cases of Math.pow (ECMAScript Number::exponentiate). */
export function pow(x: number, y: number): number {
  powInto(POW, 0, x, y);
  return POW[0];
}

/**
 * out[o] = pow(x, y), with no allocation (a double returned from a call is boxed): the step-size
 * controller's form. The same operations as pow, so the same bits.
 */
export function powInto(out: Float64Array, o: number, x: number, y: number): void {
  POW_IN[0] = x;
  POW_IN[1] = y;
  powAt(out, o, POW_IN);
}

const POW_IN = new Float64Array(2);

/** out[o] = pow(args[0], args[1]): the hot-path form (no boxed double argument, see sincosAt). */
export function powAt(out: Float64Array, o: number, args: Float64Array): void {
  const x = args[0], y = args[1];
  if (y === 0) { out[o] = 1; return; }
  if (y !== y || x !== x) { out[o] = NaN; return; }
  const ax = Math.abs(x);
  const ay = Math.abs(y);
  if (ay === Infinity) {
    out[o] = ax === 1 ? NaN : (ax > 1) === (y > 0) ? Infinity : 0;
    return;
  }
  if (ax === Infinity || x === 0) {
    // x = +-Infinity or +-0
    const big = (ax === Infinity) === (y > 0);
    if (x > 0 || (x === 0 && 1 / x > 0)) { out[o] = big ? Infinity : 0; return; }
    const odd = isOddInteger(y);
    if (big) out[o] = odd ? -Infinity : Infinity;
    else out[o] = odd ? -0 : 0;
    return;
  }
  let neg = false;
  if (x < 0) {
    if (Math.floor(y) !== y) { out[o] = NaN; return; }
    neg = isOddInteger(y);
  }
  if (y === 1) { out[o] = x; return; }
  if (y === 2) { out[o] = x * x; return; }
  if (y === -1) { out[o] = 1 / x; return; }
  if (y === 0.5 && x > 0) { out[o] = Math.sqrt(x); return; }
  if (ax === 1) { out[o] = neg ? -1 : 1; return; }
  if (ay >= 9223372036854775808) {
    // |y log x| >= 2^63 * 2^-53 > 1000: certain overflow or underflow
    const r = (ax > 1) === (y > 0) ? Infinity : 0;
    out[o] = neg ? -r : r;
    return;
  }
  LOG_DD[0] = ax;
  logDDInPlace();
  const lh = LOG_DD[0];
  const ll = LOG_DD[1];
  let c = SPLIT * y;
  const yh = c - (c - y);
  const yl = y - yh;
  c = SPLIT * lh;
  const lhh = c - (c - lh);
  const lhl = lh - lhh;
  const zh = y * lh;
  const zl = (((yh * lhh - zh) + yh * lhl + yl * lhh) + yl * lhl) + y * ll;
  const z = zh + zl;
  if (z > 709.8) out[o] = Infinity;
  else if (z < -745.2) out[o] = 0;
  else {
    EXP_IN[0] = z; EXP_IN[1] = zl - (z - zh); EXP_IN[2] = 0;
    expCoreInto(out, o);
  }
  if (neg) out[o] = -out[o];
}

// ---------------------------------------------------------------------------------------------
// Inverse trigonometric functions.

function atanPoly(t: number): number {
  const z = t * t;
  return t * z * (A0 + z * (A1 + z * (A2 + z * (A3 + z * (A4 + z * (A5 + z * (A6 + z * (A7 + z * (A8 + z * (A9 + z * (A10 + z * A11)))))))))));
}

export function atan(x: number): number {
  const a = Math.abs(x);
  if (a < TWO_M27) return x; // also +-0
  if (a !== a) return x;
  let r: number;
  if (a < 0.4375) {
    r = a + atanPoly(a);
  } else if (a > 7.378697629483821e19) {
    r = PIO2_H; // 2^66 and beyond, Infinity included
  } else {
    let t: number;
    let bh: number;
    let bl: number;
    if (a < 0.6875) {
      t = (2 * a - 1) / (2 + a);
      bh = ATAN_HALF_H;
      bl = ATAN_HALF_L;
    } else if (a < 1.1875) {
      t = (a - 1) / (a + 1);
      bh = PIO4_H;
      bl = PIO4_L;
    } else if (a < 2.4375) {
      t = (2 * a - 3) / (2 + 3 * a);
      bh = ATAN_3HALF_H;
      bl = ATAN_3HALF_L;
    } else {
      t = -1 / a;
      bh = PIO2_H;
      bl = PIO2_L;
    }
    r = bh + (t + (atanPoly(t) + bl));
  }
  return x < 0 ? -r : r;
}

/** atan(y / x) in the quadrant of (x, y), with the special cases of Math.atan2. */
export function atan2(y: number, x: number): number {
  if (x !== x || y !== y) return NaN;
  const ax = Math.abs(x);
  const ay = Math.abs(y);
  const yneg = y < 0 || (y === 0 && 1 / y < 0);
  const xneg = x < 0 || (x === 0 && 1 / x < 0);
  let r: number;
  if (y === 0) {
    r = xneg ? PI_H : 0;
  } else if (x === 0) {
    r = PIO2_H;
  } else if (ax === Infinity) {
    if (ay === Infinity) r = xneg ? PI3O4 : PIO4_H;
    else r = xneg ? PI_H : 0;
  } else if (ay === Infinity) {
    r = PIO2_H;
  } else {
    const t = atan(ay / ax);
    r = xneg ? PI_H - (t - PI_L) : t;
  }
  return yneg ? -r : r;
}

// ---------------------------------------------------------------------------------------------
// Inverse hyperbolic functions.

export function asinh(x: number): number {
  const a = Math.abs(x);
  if (a < TWO_M28) return x; // also +-0
  if (!(a < Infinity)) return x;
  let r: number;
  if (a > 268435456) {
    r = a < 8.98846567431158e307 ? logCore(2 * a, 0) : logCore(a, 0) + LN2;
  } else if (a > 2) {
    r = logCore(2 * a + 1 / (Math.sqrt(a * a + 1) + a), 0);
  } else {
    const a2 = a * a;
    r = log1p(a + a2 / (1 + Math.sqrt(1 + a2)));
  }
  return x < 0 ? -r : r;
}

export function acosh(x: number): number {
  if (!(x >= 1)) return NaN;
  if (x === Infinity) return x;
  if (x > 268435456) return x < 8.98846567431158e307 ? logCore(2 * x, 0) : logCore(x, 0) + LN2;
  if (x === 1) return 0;
  if (x > 2) return logCore(2 * x - 1 / (x + Math.sqrt(x * x - 1)), 0);
  // log1p(t + sqrt(t (2 + t))), t = x - 1 exact, the argument as a double-double
  const t = x - 1;
  const ph = 2 + t;
  const pl = t - (ph - 2);
  let c = SPLIT * t;
  const th = c - (c - t);
  const tl = t - th;
  c = SPLIT * ph;
  const phh = c - (c - ph);
  const phl = ph - phh;
  const qh = t * ph;
  const ql = (((th * phh - qh) + th * phl + tl * phh) + tl * phl) + t * pl;
  const h = Math.sqrt(qh);
  c = SPLIT * h;
  const hh = c - (c - h);
  const hl = h - hh;
  const h2 = h * h;
  const hlo = ((((qh - h2) - (((hh * hh - h2) + 2 * hh * hl) + hl * hl)) + ql)) / (2 * h);
  const wh = t + h;
  const wl = ((h - wh) + t) + hlo; // h >= t
  const u = 1 + wh;
  const cc = (wh <= 1 ? wh - (u - 1) : 1 - (u - wh)) + wl;
  return logCore(u, cc / u);
}

export function atanh(x: number): number {
  const a = Math.abs(x);
  if (!(a <= 1)) return NaN;
  if (a < TWO_M28) return x; // also +-0
  let r: number;
  if (a === 1) r = Infinity;
  else if (a < 0.5) r = 0.5 * log1p(2 * a + (2 * a * a) / (1 - a));
  else r = 0.5 * log1p((2 * a) / (1 - a));
  return x < 0 ? -r : r;
}

// ---------------------------------------------------------------------------------------------
// Algebraic functions.

/** sqrt(x^2 + y^2) without undue overflow or underflow (two arguments). */
export function hypot(x: number, y: number): number {
  let a = Math.abs(x);
  let b = Math.abs(y);
  if (a === Infinity || b === Infinity) return Infinity;
  if (a !== a || b !== b) return NaN;
  if (a < b) {
    const t = a;
    a = b;
    b = t;
  }
  if (b === 0) return a;
  let sc = 1;
  if (a > 1e150) {
    a *= 2.409919865102884e-181; // 2^-600
    b *= 2.409919865102884e-181;
    sc = 4.149515568880993e180;
  } else if (a < 1e-150) {
    a *= 4.149515568880993e180;
    b *= 4.149515568880993e180;
    sc = 2.409919865102884e-181;
  }
  // a^2 + b^2 as a double-double
  let c = SPLIT * a;
  const ah = c - (c - a);
  const al = a - ah;
  const a2 = a * a;
  const a2l = ((ah * ah - a2) + 2 * ah * al) + al * al;
  c = SPLIT * b;
  const bh = c - (c - b);
  const bl = b - bh;
  const b2 = b * b;
  const b2l = ((bh * bh - b2) + 2 * bh * bl) + bl * bl;
  const s = a2 + b2;
  const sl = ((a2 - s) + b2) + (a2l + b2l); // a2 >= b2
  const h = Math.sqrt(s);
  c = SPLIT * h;
  const hh = c - (c - h);
  const hl = h - hh;
  const h2 = h * h;
  const h2l = ((hh * hh - h2) + 2 * hh * hl) + hl * hl;
  const res = ((s - h2) - h2l) + sl;
  return (h + res / (2 * h)) * sc;
}

export function cbrt(x: number): number {
  const a = Math.abs(x);
  if (a === 0 || !(a < Infinity)) return x; // +-0, +-Infinity, NaN
  F64[0] = a;
  let hi = U32[HI];
  let e = (hi >>> 20) - 1023;
  if (e === -1023) {
    F64[0] = a * TWO54;
    hi = U32[HI];
    e = (hi >>> 20) - 1077;
  }
  U32[HI] = (hi & 0x000fffff) | 0x3ff00000;
  let m = F64[0]; // [1, 2)
  const q = Math.floor(e / 3);
  const rem = e - 3 * q;
  if (rem === 1) m *= 2;
  else if (rem === 2) m *= 4; // m in [1, 8)
  let y = Q0 + m * (Q1 + m * (Q2 + m * Q3));
  for (let i = 0; i < 2; i++) {
    const y3 = y * y * y;
    y = y * (y3 + 2 * m) / (2 * y3 + m); // Halley
  }
  // one correction from the exact residual m - y^3
  const c = SPLIT * y;
  const yh = c - (c - y);
  const yl = y - yh;
  const y2 = y * y;
  const y2l = ((yh * yh - y2) + 2 * yh * yl) + yl * yl;
  const c2 = SPLIT * y2;
  const y2h = c2 - (c2 - y2);
  const y2lo = y2 - y2h;
  const y3 = y2 * y;
  const y3l = (((y2h * yh - y3) + y2h * yl + y2lo * yh) + y2lo * yl) + y2l * y;
  y += ((m - y3) - y3l) / (3 * y2);
  const r = y * pow2(q);
  return x < 0 ? -r : r;
}

// ---------------------------------------------------------------------------------------------
// Hot-path forms with arguments and results in arrays. A double passed to or returned from a
// call that V8 does not inline is boxed (an allocation per call); array elements are not. Each
// repeats the operations of its scalar twin, so the bits are the same.

/** out[o] = hypot(src[i], src[i + 1]). */
export function hypotInto(out: Float64Array, o: number, src: Float64Array, i: number): void {
  let a = Math.abs(src[i]);
  let b = Math.abs(src[i + 1]);
  if (a === Infinity || b === Infinity) { out[o] = Infinity; return; }
  if (a !== a || b !== b) { out[o] = NaN; return; }
  if (a < b) {
    const t = a;
    a = b;
    b = t;
  }
  if (b === 0) { out[o] = a; return; }
  let sc = 1;
  if (a > 1e150) {
    a *= 2.409919865102884e-181;
    b *= 2.409919865102884e-181;
    sc = 4.149515568880993e180;
  } else if (a < 1e-150) {
    a *= 4.149515568880993e180;
    b *= 4.149515568880993e180;
    sc = 2.409919865102884e-181;
  }
  let c = SPLIT * a;
  const ah = c - (c - a);
  const al = a - ah;
  const a2 = a * a;
  const a2l = ((ah * ah - a2) + 2 * ah * al) + al * al;
  c = SPLIT * b;
  const bh = c - (c - b);
  const bl = b - bh;
  const b2 = b * b;
  const b2l = ((bh * bh - b2) + 2 * bh * bl) + bl * bl;
  const s = a2 + b2;
  const sl = ((a2 - s) + b2) + (a2l + b2l);
  const h = Math.sqrt(s);
  c = SPLIT * h;
  const hh = c - (c - h);
  const hl = h - hh;
  const h2 = h * h;
  const h2l = ((hh * hh - h2) + 2 * hh * hl) + hl * hl;
  const res = ((s - h2) - h2l) + sl;
  out[o] = (h + res / (2 * h)) * sc;
}

const LOGC = new Float64Array(2);

/** out[o] = logCore(LOGC[0], LOGC[1]). */
function logCoreInto(out: Float64Array, o: number): void {
  const x = LOGC[0], cc = LOGC[1];
  F64[0] = x;
  let hi = U32[HI];
  let e = (hi >>> 20) - 1023;
  if (e === -1023) {
    F64[0] = x * TWO54;
    hi = U32[HI];
    e = (hi >>> 20) - 1077;
  }
  U32[HI] = (hi & 0x000fffff) | 0x3ff00000;
  let m = F64[0];
  if (m > SQRT2) {
    m *= 0.5;
    e += 1;
  }
  const f = m - 1;
  const s = f / (2 + f);
  const z = s * s;
  const r = z * (T0 + z * (T1 + z * (T2 + z * (T3 + z * (T4 + z * (T5 + z * T6))))));
  const hfsq = 0.5 * f * f;
  out[o] = e * LN2_HI - ((hfsq - (s * (hfsq + r) + (e * LN2_LO + cc))) - f);
}

/** out[o] = asinh(src[i]). */
export function asinhInto(out: Float64Array, o: number, src: Float64Array, i: number): void {
  const x = src[i];
  const a = Math.abs(x);
  if (a < TWO_M28 || !(a < Infinity)) { out[o] = x; return; } // also +-0, NaN, +-Infinity
  if (a > 268435456) {
    if (a < 8.98846567431158e307) { LOGC[0] = 2 * a; LOGC[1] = 0; logCoreInto(out, o); }
    else { LOGC[0] = a; LOGC[1] = 0; logCoreInto(out, o); out[o] = out[o] + LN2; }
  } else if (a > 2) {
    LOGC[0] = 2 * a + 1 / (Math.sqrt(a * a + 1) + a); LOGC[1] = 0;
    logCoreInto(out, o);
  } else {
    const a2 = a * a;
    // log1p(y), y = a + a2 / (1 + sqrt(1 + a2)) > TWO_M28 > 0 here.
    const y = a + a2 / (1 + Math.sqrt(1 + a2));
    if (y < TWO_M54) out[o] = y;
    else {
      const u = 1 + y;
      const c = y <= 1 ? y - (u - 1) : 1 - (u - y);
      LOGC[0] = u; LOGC[1] = c / u;
      logCoreInto(out, o);
    }
  }
  if (x < 0) out[o] = -out[o];
}
