/**
 * The built-in barge's drift data as a compact table (builtin/barge_drift.pack.json, written by
 * scripts/bem/pack-drift.ts from scripts/bem/drift.py's barge_drift.json): every number of the
 * JSON, bit for bit, at 48 % of its size in the bundle (no inflate: the page and the CLI start as fast).
 *
 * Encoding: the JSON's values have 6 significant digits (scripts/bem/barge.py short): each is
 * m * 10^e with m an integer of exactly 6 digits (100000 <= |m| <= 999999) and |e| <= 22; m and
 * 10^|e| are exact doubles, so m * 10^e or m / 10^-e is the correctly rounded value, the same
 * double JSON.parse gives. Each value is a 5-bit code (0: the value is 0; else e = code - 1 +
 * exponentMin), then, unless 0, a sign bit and m - 100000 in 20 bits, most significant bit first,
 * base64-coded. The rr blocks are Hermitian: only their upper triangle is stored (real parts on
 * and above the diagonal, imaginary parts above it).
 */

export interface DriftPack {
  readonly encoding: string;
  readonly count: number;
  readonly exponentMin: number;
  readonly data: string;
}

export const DRIFT_PACK_ENCODING = 'decimal6-bits26-base64 v1';
const CODE_BITS = 5, MANTISSA_BITS = 20, MANTISSA_MIN = 100000, MANTISSA_MAX = 999999;

const POW10: readonly number[] = [1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22];

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

/** The pack's values, in the order written (packOrder). */
export function unpackDecimals(pack: DriftPack): Float64Array {
  if (pack.encoding !== DRIFT_PACK_ENCODING) throw new Error(`drift pack: encoding '${pack.encoding}', not '${DRIFT_PACK_ENCODING}'`);
  const map = new Int8Array(128).fill(-1);
  for (let i = 0; i < 64; i++) map[B64.charCodeAt(i)] = i;
  const s = pack.data, n = pack.count, e0 = pack.exponentMin;
  // The text's 6-bit groups first, then the values from them (a 26-bit value spans 5 or 6 groups).
  const g = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    const v = c < 128 ? map[c] : -1;
    if (v < 0) throw new Error(`drift pack: character ${i} of its base64 text is not base64`);
    g[i] = v;
  }
  const out = new Float64Array(n);
  let at = 0, acc = 0, bits = 0; // acc holds `bits` unread bits, at most 31
  for (let i = 0; i < n; i++) {
    while (bits < CODE_BITS + 1 + MANTISSA_BITS && at < g.length) { acc = ((acc << 6) | g[at++]) & 0x7fffffff; bits += 6; }
    if (bits < CODE_BITS) throw new Error(`drift pack: its text ends before value ${i} of ${n}`);
    bits -= CODE_BITS;
    const code = (acc >>> bits) & 31;
    if (code === 0) { out[i] = 0; continue; }
    if (bits < 1 + MANTISSA_BITS) throw new Error(`drift pack: its text ends within value ${i} of ${n}`);
    bits -= 1 + MANTISSA_BITS;
    const word = (acc >>> bits) & 0x1fffff;
    const mag = (word & 0xfffff) + MANTISSA_MIN;
    const m = word >>> MANTISSA_BITS ? -mag : mag;
    const e = code - 1 + e0;
    if (e > 22 || e < -22) throw new Error(`drift pack: value ${i} has a decimal exponent ${e} beyond 22`);
    out[i] = e >= 0 ? m * POW10[e] : m / POW10[-e];
  }
  if (at < s.length) throw new Error(`drift pack: ${s.length - at} characters of its base64 text left after ${n} values`);
  return out;
}

/** The value as a sign, 6 digits and an exponent (v = m * 10^e), or null for 0. */
export function decimalOf(v: number): { m: number; e: number } | null {
  if (v === 0) {
    if (Object.is(v, -0)) throw new Error('drift pack: -0 is not packed');
    return null;
  }
  const s = String(v);
  const mm = /^(-?)(\d+)(?:\.(\d+))?(?:e([+-]\d+))?$/.exec(s);
  if (!mm) throw new Error(`drift pack: cannot pack ${s}`);
  let digits = (mm[2] + (mm[3] ?? '')).replace(/^0+/, '');
  let e = (mm[4] ? Number(mm[4]) : 0) - (mm[3] ?? '').length;
  while (digits.length > 6 && digits.endsWith('0')) { digits = digits.slice(0, -1); e++; }
  while (digits.length < 6) { digits += '0'; e--; }
  const m = Number(digits);
  if (digits.length > 6 || m < MANTISSA_MIN || m > MANTISSA_MAX || Math.abs(e) > 22) throw new Error(`drift pack: ${s} is not 6 significant digits within 1e-22..1e22`);
  return { m: mm[1] ? -m : m, e };
}

/** The pack of the values (scripts/bem/pack-drift.ts): exponentMin and the base64 text. */
export function packDecimals(values: readonly number[]): { exponentMin: number; data: string } {
  const dec = values.map(decimalOf);
  let e0 = Infinity, e1 = -Infinity;
  for (const d of dec) if (d) { e0 = Math.min(e0, d.e); e1 = Math.max(e1, d.e); }
  if (!Number.isFinite(e0)) e0 = e1 = 0;
  if (e1 - e0 + 1 >= 1 << CODE_BITS) throw new Error(`drift pack: decimal exponents ${e0}..${e1} span more than ${(1 << CODE_BITS) - 1} codes`);
  let text = '', acc = 0, bits = 0;
  const put = (v: number, k: number) => {
    for (let b = k - 1; b >= 0; b--) {
      acc = (acc << 1) | ((v >>> b) & 1);
      if (++bits === 6) { text += B64[acc]; acc = 0; bits = 0; }
    }
  };
  for (const d of dec) {
    if (!d) { put(0, CODE_BITS); continue; }
    put(d.e - e0 + 1, CODE_BITS);
    put(d.m < 0 ? 1 : 0, 1);
    put(Math.abs(d.m) - MANTISSA_MIN, MANTISSA_BITS);
  }
  if (bits > 0) put(0, 6 - bits);
  return { exponentMin: e0, data: text };
}

/** One draft's arrays (the layout of scripts/bem/drift.py's barge_drift.json). */
export interface DriftDraftArrays {
  rr_re: ArrayLike<number>;
  rr_im: ArrayLike<number>;
  q00: ArrayLike<number>;
  q0n_re: ArrayLike<number>;
  q0n_im: ArrayLike<number>;
}

/**
 * The values of the drafts in pack order: per draft, rr's real upper triangle and imaginary strict
 * upper triangle per (omega, d) block, then q00, q0n_re, q0n_im as they are. Throws if an rr block
 * is not exactly Hermitian (then the pack could not give it back).
 */
export function packOrder(drafts: readonly DriftDraftArrays[], nOmega: number): number[] {
  const out: number[] = [];
  for (const t of drafts) {
    if (t.rr_re.length !== nOmega * 108 || t.rr_im.length !== nOmega * 108) throw new Error(`drift pack: rr holds ${t.rr_re.length} entries, not ${nOmega} x 3 x 36`);
    for (let b = 0; b < nOmega * 3; b++) {
      for (let i = 0; i < 6; i++) for (let j = i; j < 6; j++) {
        const u = b * 36 + i * 6 + j, l = b * 36 + j * 6 + i;
        if (t.rr_re[u] !== t.rr_re[l] || t.rr_im[u] !== -t.rr_im[l] || (i === j && t.rr_im[u] !== 0)) throw new Error(`drift pack: rr block ${b} is not Hermitian at (${i}, ${j})`);
        out.push(t.rr_re[u]);
      }
      for (let i = 0; i < 6; i++) for (let j = i + 1; j < 6; j++) out.push(t.rr_im[b * 36 + i * 6 + j]);
    }
    for (const key of ['q00', 'q0n_re', 'q0n_im'] as const) for (let k = 0; k < t[key].length; k++) out.push(t[key][k]);
  }
  return out;
}

/** packOrder's inverse: the drafts' arrays from the values, for nOmega frequencies and nH headings. */
export function unpackOrder(v: Float64Array, nDrafts: number, nOmega: number, nH: number): { rr_re: Float64Array; rr_im: Float64Array; q00: Float64Array; q0n_re: Float64Array; q0n_im: Float64Array }[] {
  const out = [];
  let at = 0;
  for (let dr = 0; dr < nDrafts; dr++) {
    const rrRe = new Float64Array(nOmega * 108), rrIm = new Float64Array(nOmega * 108);
    for (let b = 0; b < nOmega * 3; b++) {
      for (let i = 0; i < 6; i++) for (let j = i; j < 6; j++) { const x = v[at++]; rrRe[b * 36 + i * 6 + j] = x; rrRe[b * 36 + j * 6 + i] = x; }
      for (let i = 0; i < 6; i++) for (let j = i + 1; j < 6; j++) { const x = v[at++]; rrIm[b * 36 + i * 6 + j] = x; rrIm[b * 36 + j * 6 + i] = 0 - x; }
    }
    const take = (n: number) => { const a = v.slice(at, at + n); at += n; return a; };
    const q00 = take(nOmega * 3 * nH), q0nRe = take(nOmega * 3 * nH * 6), q0nIm = take(nOmega * 3 * nH * 6);
    out.push({ rr_re: rrRe, rr_im: rrIm, q00, q0n_re: q0nRe, q0n_im: q0nIm });
  }
  if (at !== v.length) throw new Error(`drift pack: ${v.length} values, the layout takes ${at}`);
  return out;
}
