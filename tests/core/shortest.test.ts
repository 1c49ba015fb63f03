/**
 * writeShortest must write exactly String(v) (ECMAScript's shortest round-trip text) for every
 * double: edge cases, neighbours of powers of two and ten, subnormals, the exponent-form
 * boundaries, integers, random bit patterns and fast-check doubles. (scripts/verify-shortest.ts
 * runs the same comparison on more than 10 million doubles.)
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { writeShortest } from '../../src/physics/output/shortest.ts';

const buf = new Uint8Array(64);
const f64 = new Float64Array(1);
const u32 = new Uint32Array(f64.buffer);
const u64 = new BigUint64Array(f64.buffer);

function text(v: number): string {
  const n = writeShortest(buf, 0, v);
  let s = '';
  for (let i = 0; i < n; i++) s += String.fromCharCode(buf[i]);
  return s;
}

/** The values whose text differs from String's (empty when all agree). */
function mismatches(values: Iterable<number>): string[] {
  const bad: string[] = [];
  for (const v of values) {
    const n = writeShortest(buf, 0, v);
    const s = String(v);
    let same = n === s.length;
    for (let i = 0; same && i < n; i++) same = buf[i] === s.charCodeAt(i);
    if (!same) bad.push(`${s} -> ${text(v)}`);
  }
  return bad;
}

/** v and its neighbours k ulps either side, both signs. */
function* around(v: number, k: number): Generator<number> {
  f64[0] = v;
  const b = u64[0];
  for (let d = -k; d <= k; d++) {
    const bb = b + BigInt(d);
    if (bb < 0n || bb >= 0x7ff0000000000000n) continue;
    u64[0] = bb;
    const x = f64[0];
    yield x; yield -x;
  }
}

describe('writeShortest', () => {
  it('writes String(v) for the special values and the edges of the exponent form', () => {
    const special = [0, -0, NaN, Infinity, -Infinity, Number.MAX_VALUE, Number.MIN_VALUE, Number.EPSILON, 1e21, 1e-7, 1e-6,
      9.999999999999999e20, 1.0000000000000001e-7, 123456789012345680000, 0.1, 0.2 + 0.1, 0.05, 19.9, 1 / 3, 2 / 3, 5e-324];
    expect(mismatches(special)).toEqual([]);
    expect(text(-0)).toBe('0');
    expect(text(1e21)).toBe('1e+21');
    expect(text(1e-7)).toBe('1e-7');
    expect(text(123e-20)).toBe('1.23e-18');
  });

  it('agrees around every power of two (the asymmetric interval) and power of ten', () => {
    const values: number[] = [];
    for (let e = -1074, p = Number.MIN_VALUE; e <= 1023; e++, p *= 2) values.push(...around(p, 2));
    for (let e = -323; e <= 308; e++) values.push(...around(Number(`1e${e}`), 4));
    for (const v of [1e21, 1e-7, 1e-6]) values.push(...around(v, 1000));
    expect(values.length).toBeGreaterThan(15_000);
    expect(mismatches(values)).toEqual([]);
  });

  it('agrees on subnormals and integers (small, near 2^53, below 1e21)', () => {
    const values: number[] = [];
    for (let m = 1; m <= 5000; m++) values.push(m * Number.MIN_VALUE);
    values.push(...around(2.2250738585072014e-308, 200));
    for (let i = 1; i <= 20_000; i++) values.push(i, 9007199254740992 + 2 * i, 9007199254740992 - i, i * 1e16);
    expect(mismatches(values)).toEqual([]);
  });

  it('agrees on 100,000 random bit patterns (seeded) and on short decimals', () => {
    let seed = 2024;
    const next = () => { seed ^= seed << 13; seed >>>= 0; seed ^= seed >>> 17; seed ^= seed << 5; seed >>>= 0; return seed; };
    const values: number[] = [];
    for (let i = 0; i < 100_000; i++) { u32[0] = next(); u32[1] = next(); values.push(f64[0]); }
    for (let i = 0; i < 20_000; i++) values.push((next() % 100000) / Number(`1e${next() % 12}`));
    expect(mismatches(values)).toEqual([]);
  });

  it('the short-decimal path (m / 1000, m < 2^31): every thousandth below 2000, output-grid times, whole numbers, neighbours and edges', () => {
    function* values(): Generator<number> {
      for (let m = 1; m <= 2_000_000; m++) yield m / 1000;
      for (let k = 0; k <= 200_000; k++) yield Math.round(k * 0.05 * 1e9) / 1e9; // 10,000 s of 0.05 s rows
      for (let k = 0; k <= 100_000; k++) yield Math.round(k * 0.013 * 1e9) / 1e9;
      for (let m = 1; m < 2 ** 31; m = Math.floor(m * 1.37) + 1) { yield m / 1000; yield* around(m / 1000, 2); }
      for (let i = 0; i <= 3000; i++) yield i;
      yield* around(0.001, 3); yield* around(2097152, 3); yield* around(2097151.999, 3); yield* around(0.05, 3); yield* around(19.9, 3);
    }
    expect(mismatches(values())).toEqual([]);
  });

  it('agrees on fast-check doubles', () => {
    fc.assert(fc.property(fc.double(), (v) => text(v) === String(v)), { numRuns: 10_000, seed: 11 });
  });
});
