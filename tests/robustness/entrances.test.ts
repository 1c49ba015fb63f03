/**
 * Issue 26, item 8: a sample of the fuzzing of this round's new entrances (measured records, hull
 * files, sweep specifications: tests/robustness/entrances.ts); `npm run fuzz` runs the large one.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { checkHull, checkRecord, checkSweep, hullBytesArb, recordTextArb, sweepSpecArb } from './entrances.ts';

const seed = Number(process.env.FUZZ_SEED ?? 20260501);

describe('new entrances under fuzzing', () => {
  it('measured records: refused with one clean line or read with finite values and bad cells counted', () => {
    fc.assert(fc.property(recordTextArb, (t) => checkRecord(t) === null), { numRuns: 40, seed });
  }, 60_000);
  it('hull files (STL, GDF, specifications, junk, counts beyond the bytes, NaN, 1e30): refused with a clean line or checked finite, quickly', () => {
    fc.assert(fc.property(hullBytesArb, (h) => checkHull(h) === null), { numRuns: 150, seed });
  });
  it('sweep specifications (junk keys, 1e20 declared cases, absurd values): refused with clean issues or within the case limit', () => {
    fc.assert(fc.property(sweepSpecArb, (s) => checkSweep(s) === null), { numRuns: 150, seed });
  });
  it('a record cell of 1e999 is a bad cell, not Infinity (found by npm run fuzz)', () => {
    expect(checkRecord('|m>e&\\qNW{\n1e999\t\nNaN')).toBeNull();
  });
  it('the bombs by hand: a binary STL declaring 2^31 - 1 triangles in 134 bytes, a GDF declaring 2e9 panels', () => {
    const stl = new Uint8Array(134);
    new DataView(stl.buffer).setUint32(80, 2 ** 31 - 1, true);
    expect(checkHull({ name: 'bomb.stl', bytes: stl })).toBeNull();
    expect(checkHull({ name: 'bomb.gdf', bytes: new TextEncoder().encode('header\n1 9.81\n0 0\n2000000000\n0 0 0\n') })).toBeNull();
  });
});
