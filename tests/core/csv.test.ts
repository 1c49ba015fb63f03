/**
 * The CSV row text: the join-per-row csvRow must print exactly what formatNumber prints per cell
 * (the same bytes as before the faster path), and every number must read back bit for bit.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { CsvRowBytes, csvRow, formatNumber } from '../../src/physics/output/csv.ts';
import { prepareScenario, runCsv } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';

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

describe('CsvRowBytes', () => {
  it('writes the bytes of csvRow, row after row, and drops a row', () => {
    const w = new CsvRowBytes();
    let expected = '';
    fc.assert(fc.property(fc.array(fc.double(), { minLength: 1, maxLength: 60 }), (values) => {
      const line = csvRow(values);
      const n = w.append(values);
      expected += line;
      return n === line.length;
    }), { numRuns: 2000, seed: 3 });
    expect(w.text()).toBe(expected);
    const before = w.length;
    w.drop(w.append(special));
    expect(w.length).toBe(before);
    w.clear();
    expect(w.append(special)).toBe(csvRow(special).length);
    expect(w.text()).toBe(csvRow(special));
  });

  /** The CSV of a run, rows as text (the page's path) or as bytes (the CLI's). */
  function csvOf(name: string, duration: number, bytes: boolean, maxBytes?: number): { text: string; rows: number; stopped: string | null } {
    const p = prepareScenario(presetScenario(name));
    if (!p.ok) throw new Error(name);
    let text = '';
    const r = runCsv(p.value, 'test', (c) => { text += c; }, {
      duration, maxBytes,
      writeRows: bytes ? (b) => { text += Buffer.from(b).toString('latin1'); } : undefined,
    });
    return { text, rows: r.rows, stopped: r.stopped };
  }

  it('a run writes the same characters through writeRows as through write (a cap stops both at the same row)', () => {
    for (const [name, duration] of [['wave-mooring', 20], ['jonswap', 5], ['free-roll', 20]] as const) {
      const text = csvOf(name, duration, false), bytes = csvOf(name, duration, true);
      expect(bytes.rows).toBeGreaterThan(99);
      expect(bytes.text).toBe(text.text);
      expect(bytes.rows).toBe(text.rows);
    }
    const full = csvOf('free-roll', 20, false).text.length;
    const capText = csvOf('free-roll', 20, false, Math.floor(full / 2)), capBytes = csvOf('free-roll', 20, true, Math.floor(full / 2));
    expect(capText.stopped).toMatch(/output cap/);
    expect(capBytes.text).toBe(capText.text);
    expect(capBytes.rows).toBe(capText.rows);
  });
});
