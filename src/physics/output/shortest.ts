/**
 * Exact shortest round-trip number text written as ASCII bytes into a caller's buffer: the same
 * characters as String(v) (ECMAScript Number::toString) for every double, without making a
 * string per number (the CSV rows' cost, issue 12).
 *
 * Method (a Schubfach-like scaling, done in double-double arithmetic): v = m * 2^e2 with m a
 * 53-bit integer is scaled to S = v * 10^(16 - k), k = floor(log10 2^(e2 + 52)), so S lies in
 * [1e16, 2e17), by a tabulated double-double T(e2) = 2^e2 * 10^(16 - k) and an exact Dekker
 * product. The rounding interval of v (half an ulp each side; a quarter below at a power of two)
 * scales by the same T. The shortest decimal that reads back as v is a multiple of the largest
 * power of ten with a multiple inside that interval, and of those the one nearest v (ECMAScript's
 * rule). The scaled quantities carry an absolute error below 1e-7 (in units of the 17th digit);
 * where a decision is closer than SAFETY to its threshold (a decimal on the interval's edge, where
 * round-half-even decides; two candidates equally near), and for NaN/Infinity, the text is
 * String(v)'s own, so the output is exact either way (the fallback is rare: about 1 in 10^5 of
 * random doubles; tests/core/shortest.test.ts and bench/csvFormat.ts check it against String).
 */

/** Decisions closer than this (units of the 17th significant digit) go to String(v). */
const SAFETY = 1e-6;
const TWO27 = 134217728;
const TWO52 = 4503599627370496;
const TWO32 = 4294967296;
/** 10^-j, j = 0..8 (rounded: only a first guess of a quotient). */
const INV_POW10 = [1, 0.1, 0.01, 0.001, 0.0001, 0.00001, 0.000001, 0.0000001, 0.00000001];
/** Table index of e2 = -1126 (the smallest exponent of a normalised subnormal). */
const E2_MIN = -1126;
const E2_MAX = 971;

/**
 * Per e2: k, T's high part split into two 26-bit halves (Veltkamp), T's high part and low part;
 * each entry made on its first use (exact BigInt arithmetic, some microseconds: a run meets a
 * few dozen exponents, so the CLI's start-up does not pay for all 2098).
 */
const TABLE_SIZE = E2_MAX - E2_MIN + 1;
const tReady = new Uint8Array(TABLE_SIZE);
const tK = new Int16Array(TABLE_SIZE);
const tHiHi = new Float64Array(TABLE_SIZE), tHiLo = new Float64Array(TABLE_SIZE), tHi = new Float64Array(TABLE_SIZE), tLo = new Float64Array(TABLE_SIZE);
const POW10: bigint[] = [];
const SCALE_DOWN = (() => { let c = 1; for (let i = 0; i < 124; i++) c *= 0.5; return c; })(); // 2^-124, exact

function pow10(p: number): bigint {
  if (POW10.length === 0) POW10.push(1n);
  while (POW10.length <= p) POW10.push(POW10[POW10.length - 1] * 10n);
  return POW10[p];
}

function buildEntry(i: number): void {
  const e2 = E2_MIN + i;
  // k: the largest with 10^k <= 2^(e2 + 52) (an estimate, corrected exactly).
  const b = e2 + 52;
  let k = Math.floor((b * 78913) / 262144);
  const le = (kk: number) => (kk >= 0 ? (b >= 0 ? pow10(kk) <= 1n << BigInt(b) : false) : (b >= 0 ? true : (1n << BigInt(-b)) <= pow10(-kk)));
  while (!le(k)) k--;
  while (le(k + 1)) k++;
  tK[i] = k;
  const q = 16 - k;
  let num = q >= 0 ? pow10(q) : 1n, den = q < 0 ? pow10(-q) : 1n;
  if (e2 >= 0) num <<= BigInt(e2); else den <<= BigInt(-e2);
  const x = (num << 124n) / den; // T * 2^124, in [2^124, 2^130)
  const hi = Number(x);
  const lo = Number(x - BigInt(hi));
  const h = hi * SCALE_DOWN;
  tHi[i] = h;
  tLo[i] = lo * SCALE_DOWN;
  const c = h * 134217729;
  const hh = c - (c - h);
  tHiHi[i] = hh;
  tHiLo[i] = h - hh;
  tReady[i] = 1;
}

const f64 = new Float64Array(1);
const u32 = new Uint32Array(f64.buffer);
f64[0] = 1;
/** Index of the 32-bit word holding the sign and exponent (1 on little-endian machines). */
const HI_WORD = u32[1] === 0x3ff00000 ? 1 : 0;
const LO_WORD = 1 - HI_WORD;

/** Writes the ASCII codes of s at pos; returns the position after them. */
function writeString(out: Uint8Array, pos: number, s: string): number {
  for (let i = 0; i < s.length; i++) out[pos++] = s.charCodeAt(i);
  return pos;
}

/** "0000" to "9999": four ASCII digits as a little-endian 32-bit word (DataView.setUint32(at, w, true)). */
const QUADS = new Uint32Array(10000);
for (let i = 0; i < 10000; i++) {
  QUADS[i] = (48 + Math.floor(i / 1000)) | ((48 + (Math.floor(i / 100) % 10)) << 8) | ((48 + (Math.floor(i / 10) % 10)) << 16) | ((48 + (i % 10)) << 24);
}
/** A view of the last output array, for the four-digit words (made again when the array changes). */
let dvOut: Uint8Array | null = null;
let dv: DataView<ArrayBufferLike> = new DataView(new ArrayBuffer(8));

/** ASCII pairs "00" to "99". */
const PAIRS = new Uint8Array(200);
for (let i = 0; i < 100; i++) { PAIRS[2 * i] = 48 + Math.floor(i / 10); PAIRS[2 * i + 1] = 48 + (i % 10); }

/**
 * Writes `count` decimal digits (ASCII) of the integer 0 <= x < 10^count < 2^31, leading zeros
 * included, into out[at..]; two at a time (int32 divisions by constants).
 */
function putDigits(out: Uint8Array, x: number, at: number, count: number): void {
  let i = at + count;
  x |= 0;
  for (; count >= 2; count -= 2) {
    const q = (x / 100) | 0;
    const d = (x - q * 100) << 1;
    out[--i] = PAIRS[d + 1];
    out[--i] = PAIRS[d];
    x = q;
  }
  if (count === 1) out[--i] = 48 + x;
}

const one = new Float64Array(1);

/**
 * Writes String(v) as ASCII codes into out at pos; returns the position after the text. out must
 * have room for 27 bytes from pos (the text is at most 25; the digits are written in words, and
 * bytes past the text's end may be overwritten). -0 prints as "0", as String(-0) does.
 */
export function writeShortest(out: Uint8Array, pos: number, v: number): number {
  one[0] = v;
  return writeShortestAt(out, pos, one, 0);
}

/**
 * writeShortest of src[i]: the value is read here, not passed, because a double passed to a
 * function that is not inlined is boxed (a heap number per call: 16 bytes per CSV cell).
 */
export function writeShortestAt(out: Uint8Array, pos: number, src: Float64Array, i: number): number {
  let v = src[i];
  if (v === 0) { out[pos] = 48; return pos + 1; }
  if (v !== v || v === Infinity || v === -Infinity) return writeString(out, pos, String(v));
  const start = pos;
  if (v < 0) { out[pos++] = 45; v = -v; }
  // Short decimals (a row's time on the output grid, a line's status, whole numbers): v is the
  // double nearest to m / 1000 for an integer m < 2^31. Distinct decimals of at most 15
  // significant digits are distinct doubles, so no other decimal as short reads back as v:
  // String(v) is m / 1000's digits, trailing zeros dropped.
  if (v >= 0.001 && v < 2097152) {
    // (v * 1000 is within 2 ulp of such an m: the product and abs screen out most others before
    // the exact test's division.)
    const f = v * 1000, m = Math.round(f);
    if (Math.abs(f - m) <= 5e-16 * f && m / 1000 === v) return writeMillis(out, pos, m);
  }
  f64[0] = v;
  const hiWord = u32[HI_WORD], loWord = u32[LO_WORD];
  const biased = hiWord >>> 20;
  const fracHi = hiWord & 0xfffff;
  let m: number, e2: number, half = 0.5, asymmetric = false;
  if (biased === 0) {
    // Subnormal: normalise m to 53 bits; the ulp stays 2^-1074 (half = 2^(s-1) in T's units).
    m = fracHi * TWO32 + loWord;
    e2 = -1074;
    while (m < TWO52) { m *= 2; e2--; half *= 2; }
  } else {
    m = fracHi * TWO32 + loWord + TWO52;
    e2 = biased - 1075;
    asymmetric = m === TWO52 && biased > 1;
  }
  const idx = e2 - E2_MIN;
  if (tReady[idx] === 0) buildEntry(idx);
  const k = tK[idx];
  const th = tHi[idx];
  // S = m * T exactly as p + err (Dekker), plus m * T_lo.
  // m's low 27 bits (the low word's, but for a normalised subnormal), as a signed half.
  let ml = biased === 0 ? m - Math.floor(m / TWO27) * TWO27 : loWord & 0x7ffffff;
  if (ml >= TWO27 / 2) ml -= TWO27;
  const mh = m - ml;
  const ah = tHiHi[idx], al = tHiLo[idx];
  const p = m * th;
  const err = ((mh * ah - p) + mh * al + ml * ah) + ml * al;
  const sLo = err + m * tLo[idx];
  // S = H * 1e8 + r, 0 <= r < 1e8 (r to about 1e-8).
  let hPart = Math.floor(p * 1e-8); // may be one off: corrected next
  let r = (p - hPart * 1e8) + sLo;
  if (r < 0) { hPart -= 1; r += 1e8; } else if (r >= 1e8) { hPart += 1; r -= 1e8; }
  const above = th * half;
  const below = asymmetric ? above * 0.5 : above;
  // The levels above 8 assume one multiple of 1e8 at most in the interval: true but for the
  // smallest subnormals (few significant bits, a wide interval).
  if (above > 1e7) return fallback(out, start, src, i);

  // The largest power of ten (10^level) with a multiple in (S - below, S + above); `chosen` is
  // that multiple over 10^level (of S's low eight digits while level < 8).
  let level = -1, chosen = 0, tie = false, pow = 1;
  // Levels 0 to 2 side by side (the usual answer: 15 to 17 digits), each the distance below S
  // to the multiple under it (d) and above S to the one over it (u), minus the half-width there
  // (negative: inside the interval).
  const q0 = Math.floor(r), rem0 = r - q0;
  let q1 = Math.floor(r * 0.1), rem1 = r - q1 * 10;
  if (rem1 < 0) { q1 -= 1; rem1 += 10; } else if (rem1 >= 10) { q1 += 1; rem1 -= 10; }
  let q2 = Math.floor(r * 0.01), rem2 = r - q2 * 100;
  if (rem2 < 0) { q2 -= 1; rem2 += 100; } else if (rem2 >= 100) { q2 += 1; rem2 -= 100; }
  const d0 = rem0 - below, u0 = (1 - rem0) - above;
  const d1 = rem1 - below, u1 = (10 - rem1) - above;
  const d2 = rem2 - below, u2 = (100 - rem2) - above;
  if (Math.abs(d0) < SAFETY || Math.abs(u0) < SAFETY || Math.abs(d1) < SAFETY || Math.abs(u1) < SAFETY
    || Math.abs(d2) < SAFETY || Math.abs(u2) < SAFETY) return fallback(out, start, src, i);
  if (d2 > 0 && u2 > 0) {
    // Of two candidates inside, the nearer (t > 0: the upper one).
    if (d1 < 0 || u1 < 0) {
      const t = rem1 + rem1 - 10;
      tie = d1 < 0 && u1 < 0 && Math.abs(t) < SAFETY;
      chosen = u1 < 0 && (d1 > 0 || t > 0) ? q1 + 1 : q1;
      level = 1; pow = 10;
    } else if (d0 < 0 || u0 < 0) {
      const t = rem0 + rem0 - 1;
      tie = d0 < 0 && u0 < 0 && Math.abs(t) < SAFETY;
      chosen = u0 < 0 && (d0 > 0 || t > 0) ? q0 + 1 : q0;
      level = 0; pow = 1;
    }
    pow *= 10; // as after the loop below: one past the level
  } else {
    // Level 2 holds: on up while the next holds (short decimals).
    pow = 100;
    for (let j = 2; j <= 8; j++, pow *= 10) {
      let q = Math.floor(r * INV_POW10[j]); // may be one off: corrected next
      let rem = r - q * pow;
      if (rem < 0) { q -= 1; rem += pow; } else if (rem >= pow) { q += 1; rem -= pow; }
      const dDown = rem - below, dUp = (pow - rem) - above;
      if (Math.abs(dDown) < SAFETY || Math.abs(dUp) < SAFETY) return fallback(out, start, src, i);
      if (dDown > 0 && dUp > 0) break;
      level = j;
      const t = rem + rem - pow;
      tie = dDown < 0 && dUp < 0 && Math.abs(t) < SAFETY;
      chosen = dUp < 0 && (dDown > 0 || t > 0) ? q + 1 : q;
    }
  }
  if (tie || level < 0) return fallback(out, start, src, i);

  // The digits: nd of them. Written as S's part above 1e8 (hDigits of them) and then, when the
  // level is below 8, the chosen multiple times 10^level as eight digits: the trailing zeros past
  // nd land in the caller's room (see writeShortest) and are overwritten or left past the end.
  let nd: number, hDigits: number, high: number, low8 = 0;
  if (level < 8) {
    if (chosen * pow >= 1e8 * 10) return fallback(out, start, src, i);
    hDigits = hPart >= 1e9 ? 10 : 9;
    high = hPart;
    low8 = chosen * (pow / 10);
    nd = hDigits + 8 - level;
  } else {
    // A multiple of 1e8 lies in the interval (only one can: it is narrower than 23 units);
    // its trailing zeros give the levels above 8.
    high = (hPart + chosen) | 0;
    hDigits = high >= 1e9 ? 10 : 9;
    let z = 0;
    for (let h = high, q = (h / 10) | 0; q * 10 === h; h = q, q = (h / 10) | 0) z++;
    nd = hDigits - z;
  }
  // ECMAScript's n: the value is 0.d1d2... * 10^n (S has 8 + hDigits digits before its point).
  const n = k - 8 + hDigits;
  // Where the digits go: after "0." and -n zeros, or at pos + 1, the first ones then moved left to
  // make room for a point (after n of them, or after the first in the exponent form).
  const small = -6 < n && n <= 0;
  let at: number;
  if (small) {
    out[pos++] = 48; out[pos++] = 46;
    for (let i = n; i < 0; i++) out[pos++] = 48;
    at = pos;
  } else at = pos + 1;
  const base = at;
  // The high part is at most 2e9: its leading digit(s) here, then eight digits a word at a time (a
  // ten-digit value is not a small integer: passed to a call it would be boxed).
  if (out !== dvOut) { dvOut = out; dv = new DataView(out.buffer, out.byteOffset, out.byteLength); }
  if (hDigits === 10) { const d = (high / 1e9) | 0; out[at++] = 48 + d; high -= d * 1e9; }
  const lead = (high / 1e8) | 0;
  out[at++] = 48 + lead;
  const rest = high - lead * 1e8, restHi = (rest / 10000) | 0;
  dv.setUint32(at, QUADS[restHi], true);
  dv.setUint32(at + 4, QUADS[rest - restHi * 10000], true);
  if (level < 8) {
    const lowHi = (low8 / 10000) | 0;
    dv.setUint32(at + 8, QUADS[lowHi], true);
    dv.setUint32(at + 12, QUADS[low8 - lowHi * 10000], true);
  }
  if (small) return base + nd;
  if (0 < n && n <= 21) {
    if (nd <= n) {
      // An integer: the digits one place left, then zeros.
      for (let i = 0; i < nd; i++) out[pos + i] = out[base + i];
      for (let i = nd; i < n; i++) out[pos + i] = 48;
      return pos + n;
    }
    for (let i = 0; i < n; i++) out[pos + i] = out[base + i];
    out[pos + n] = 46;
    return base + nd;
  }
  out[pos] = out[base];
  if (nd > 1) { out[base] = 46; pos = base + nd; } else pos = base;
  out[pos++] = 101;
  let x = n - 1;
  if (x < 0) { out[pos++] = 45; x = -x; } else out[pos++] = 43;
  const xd = x >= 100 ? 3 : x >= 10 ? 2 : 1;
  putDigits(out, x, pos, xd);
  return pos + xd;
}

/** Writes m / 1000 (0 < m < 2^31) as String prints it: the integer part, then the fraction's digits without trailing zeros. */
function writeMillis(out: Uint8Array, pos: number, m: number): number {
  const whole = (m / 1000) | 0;
  let frac = m - whole * 1000;
  let digits = 1;
  for (let p = 10; p <= whole; p *= 10) digits++;
  putDigits(out, whole, pos, digits);
  pos += digits;
  if (frac === 0) return pos;
  out[pos++] = 46;
  let fd = 3;
  while (frac % 10 === 0) { frac /= 10; fd--; }
  putDigits(out, frac, pos, fd);
  return pos + fd;
}

/**
 * String(src[i])'s text from `start` (over the sign already written). The cell is read again here
 * rather than passed: a double argument to a call that is not inlined is boxed, and TurboFan may
 * box it on every path into the function, not only this rare one (a heap number per cell).
 */
function fallback(out: Uint8Array, start: number, src: Float64Array, i: number): number {
  return writeString(out, start, String(src[i]));
}
