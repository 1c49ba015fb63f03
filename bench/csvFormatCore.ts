/**
 * The timed jobs of bench/csvFormat.ts, free of Node APIs so that the same code runs in Node and,
 * bundled, in Chromium. Each job formats every row of `rows` (realistic values from preset runs)
 * and returns a checksum (so nothing is optimised away).
 */
import { csvRow } from '../src/physics/output/csv.ts';
import { writeShortest } from '../src/physics/output/shortest.ts';

export type Job = (rows: Float64Array[]) => number;

const bytes = new Uint8Array(1 << 20);

/** The bytes of each row written with writeShortest (commas, newline); returns the length. */
function writeRowsBytes(rows: Float64Array[], from: number, to: number): number {
  let pos = 0;
  for (let i = from; i < to; i++) {
    const row = rows[i];
    for (let c = 0; c < row.length; c++) {
      if (c > 0) bytes[pos++] = 44;
      pos = writeShortest(bytes, pos, row[c]);
    }
    bytes[pos++] = 10;
  }
  return pos;
}

function fromCharCodes(b: Uint8Array, n: number): string {
  let s = '';
  for (let i = 0; i < n; i += 4096) s += String.fromCharCode.apply(null, b.subarray(i, Math.min(n, i + 4096)) as unknown as number[]);
  return s;
}

const CHUNK = 256; // rows per decoded string, as the CSV run flushes

export function jobs(decoder: { decode(b: Uint8Array): string } | null): Record<string, Job> {
  const out: Record<string, Job> = {
    'String(v) per number (no row text)': (rows) => {
      let n = 0;
      for (const row of rows) for (let c = 0; c < row.length; c++) n += String(row[c]).length;
      return n;
    },
    'csvRow (String + join, today)': (rows) => {
      let n = 0;
      for (const row of rows) n += csvRow(row).length;
      return n;
    },
    'writeShortest to bytes (no string)': (rows) => writeRowsBytes(rows, 0, rows.length),
    'bytes + String.fromCharCode per 256 rows': (rows) => {
      let n = 0;
      for (let i = 0; i < rows.length; i += CHUNK) n += fromCharCodes(bytes, writeRowsBytes(rows, i, Math.min(rows.length, i + CHUNK))).length;
      return n;
    },
  };
  if (decoder) {
    out['bytes + TextDecoder latin1 per 256 rows'] = (rows) => {
      let n = 0;
      for (let i = 0; i < rows.length; i += CHUNK) n += decoder.decode(bytes.subarray(0, writeRowsBytes(rows, i, Math.min(rows.length, i + CHUNK)))).length;
      return n;
    };
  }
  return out;
}

/** Interleaved rounds (A B C A B C ...) after a warm-up; ns per number, median and range, per job. */
export function measure(rows: Float64Array[], rounds: number, clock: () => number, decoder: { decode(b: Uint8Array): string } | null): { name: string; median: number; min: number; max: number; check: number }[] {
  const all = jobs(decoder);
  const names = Object.keys(all);
  let numbers = 0;
  for (const r of rows) numbers += r.length;
  const times = names.map(() => [] as number[]);
  const checks = names.map(() => 0);
  for (let w = 0; w < 3; w++) names.forEach((n, j) => { checks[j] = all[n](rows); });
  for (let r = 0; r < rounds; r++) {
    names.forEach((n, j) => {
      const t0 = clock();
      checks[j] = all[n](rows);
      times[j].push(((clock() - t0) * 1e6) / numbers);
    });
  }
  return names.map((name, j) => {
    const s = [...times[j]].sort((a, b) => a - b);
    return { name, median: s[Math.floor(s.length / 2)], min: s[0], max: s[s.length - 1], check: checks[j] };
  });
}
