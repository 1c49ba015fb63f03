/**
 * The built-in barge's drift data in the bundle is a compact pack (builtin/driftPack.ts, written by
 * scripts/bem/pack-drift.ts) of scripts/bem/drift.py's barge_drift.json: it must give back every
 * value of the JSON bit for bit (so the drift, and every preset's CSV, are those of the JSON), and
 * a stale pack (the JSON regenerated, the pack not) fails here.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { builtinDriftData } from '../../src/physics/hydro/builtin.ts';
import { decimalOf, packDecimals, packOrder, unpackDecimals, DRIFT_PACK_ENCODING } from '../../src/physics/hydro/builtin/driftPack.ts';

const dir = new URL('../../src/physics/hydro/builtin/', import.meta.url);
const json = JSON.parse(readFileSync(new URL('barge_drift.json', dir), 'utf8')) as {
  omega: number[]; headings_deg: number[];
  drafts: { draft_m: number; rr_re: number[]; rr_im: number[]; q00: number[]; q0n_re: number[]; q0n_im: number[] }[];
};

describe('built-in drift pack', () => {
  it('unpacks to barge_drift.json bit for bit', () => {
    const data = builtinDriftData();
    expect(data.omega).toEqual(json.omega);
    expect(data.headings_deg).toEqual(json.headings_deg);
    expect(data.drafts.map((d) => d.draft_m)).toEqual(json.drafts.map((d) => d.draft_m));
    let compared = 0, mismatched = 0;
    for (let d = 0; d < json.drafts.length; d++) {
      for (const key of ['rr_re', 'rr_im', 'q00', 'q0n_re', 'q0n_im'] as const) {
        const a = json.drafts[d][key], b = data.drafts[d][key];
        expect(b.length).toBe(a.length);
        for (let k = 0; k < a.length; k++) { compared++; if (!Object.is(a[k], b[k])) mismatched++; }
      }
    }
    expect(compared).toBe(json.drafts.length * json.omega.length * 3 * (72 + json.headings_deg.length * 13));
    expect(mismatched).toBe(0);
  });

  it('is under half the JSON', () => {
    const pack = readFileSync(new URL('barge_drift.pack.json', dir)).length;
    const full = readFileSync(new URL('barge_drift.json', dir)).length;
    expect(pack).toBeLessThan(full / 2);
  });

  it('the decimal coding is exact on awkward values and refuses what it cannot hold', () => {
    const vals = [1e-15, -9.99999e-15, 123456, -1.5, 0.1, 3.3, 7e5, 999999, 1.23457e-7, 4.5e9, -2.5e-16, 0];
    const packed = packDecimals(vals);
    const back = unpackDecimals({ encoding: DRIFT_PACK_ENCODING, count: vals.length, ...packed });
    for (let i = 0; i < vals.length; i++) expect(Object.is(back[i], vals[i])).toBe(true);
    expect(decimalOf(0)).toBeNull();
    expect(decimalOf(-1.5)).toEqual({ m: -150000, e: -5 });
    expect(() => decimalOf(Math.PI)).toThrow(/6 significant digits/);
    expect(() => decimalOf(1e-30)).toThrow(/6 significant digits/);
    expect(() => packDecimals([1e-16, 1e15])).toThrow(/span more than 31/);
    expect(() => unpackDecimals({ encoding: DRIFT_PACK_ENCODING, count: vals.length + 5, ...packed })).toThrow(/ends/);
    expect(() => unpackDecimals({ encoding: DRIFT_PACK_ENCODING, count: vals.length, exponentMin: packed.exponentMin, data: `${packed.data.slice(0, -1)}!` })).toThrow(/not base64/);
    expect(() => decimalOf(-0)).toThrow(/-0/);
    expect(() => packOrder([{ rr_re: new Float64Array(108).fill(0).map((_, i) => i), rr_im: new Float64Array(108), q00: [], q0n_re: [], q0n_im: [] }], 1)).toThrow(/Hermitian/);
    expect(() => unpackDecimals({ encoding: 'x', count: 0, exponentMin: 0, data: '' })).toThrow(/encoding 'x'/);
  });
});
