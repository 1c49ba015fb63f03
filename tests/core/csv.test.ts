/**
 * The CSV row text: the join-per-row csvRow must print exactly what formatNumber prints per cell
 * (the same bytes as before the faster path), and every number must read back bit for bit.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { csvRow, formatNumber } from '../../src/physics/output/csv.ts';

const special = [0, -0, NaN, Infinity, -Infinity, 1e21, 1e-7, 9.999999999999999e20, 1.0000000000000001e-7, 5e-324, Number.MAX_VALUE, -2.5217287401658622e-14, 0.05, 19.9, 2 ** 53, 123456789012345680000];

describe('csvRow', () => {
  it('prints the cells formatNumber prints, joined by commas, special values included', () => {
    expect(csvRow(special)).toBe(special.map(formatNumber).join(',') + '\n');
    expect(csvRow(new Float64Array(special))).toBe(special.map(formatNumber).join(',') + '\n');
    expect(csvRow([-0])).toBe('0\n');
    expect(csvRow([])).toBe('\n');
  });

  it('random rows of doubles: the same text as per cell, and each cell reads back exactly', () => {
    fc.assert(fc.property(fc.array(fc.double(), { minLength: 1, maxLength: 60 }), (values) => {
      const text = csvRow(new Float64Array(values));
      if (text !== values.map(formatNumber).join(',') + '\n') return false;
      const back = text.trimEnd().split(',').map(Number);
      return back.every((v, i) => Object.is(v, values[i]) || (Object.is(values[i], -0) && v === 0));
    }), { numRuns: 2000, seed: 7 });
  });
});
