/**
 * Parquet files (hyparquet-writer, hyparquet): every value read back bit for bit, by our reader
 * and by pyarrow (that test runs when python3 with pyarrow is present, and says so when not);
 * `--format parquet` gives the CSV run's values.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ParquetStream, SinkWriter, readParquet, readParquetFile, parquetBytes, writeParquetFile, type TableColumn } from '../../src/cli/parquet.ts';
import { main } from '../../src/cli/main.ts';
import { Random } from '../../src/physics/math/random.ts';

const dir = mkdtempSync(join(tmpdir(), 'seakeep-parquet-'));

/** Doubles of every kind: signed zeros, subnormals, extremes, NaN, infinities and random bit patterns. */
function awkwardDoubles(n: number): Float64Array {
  const special = [0, -0, 5e-324, -5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, -1.7976931348623157e308, Infinity, -Infinity, NaN, 0.1, 1 / 3, Math.PI, -1e-300];
  const out = new Float64Array(n);
  const bits = new Uint32Array(out.buffer);
  const rng = new Random(42);
  for (let i = 0; i < n; i++) {
    if (i < special.length) { out[i] = special[i]; continue; }
    do { bits[2 * i] = rng.nextUint32(); bits[2 * i + 1] = rng.nextUint32(); } while (Number.isNaN(out[i]));
  }
  return out;
}

const bitsOf = (v: number) => { const f = new Float64Array([v]); return new BigUint64Array(f.buffer)[0]; };

function sameBits(a: unknown, b: number): boolean {
  return typeof a === 'number' && (Number.isNaN(b) ? Number.isNaN(a) : bitsOf(a) === bitsOf(b));
}

const values = awkwardDoubles(5000);
const nullable = Array.from(values.slice(0, 200), (v, i) => (i % 7 === 3 ? null : v));
const columns: TableColumn[] = [
  { name: 'x', type: 'DOUBLE', nullable: false, data: values },
  { name: 'text', type: 'STRING', nullable: true, data: Array.from({ length: 5000 }, (_, i) => (i % 5 === 0 ? null : `case ${i} "quoted", ü`)) },
  { name: 'n', type: 'INT32', nullable: false, data: Array.from({ length: 5000 }, (_, i) => i * 3 - 7) },
];

describe('Parquet read back', () => {
  it('every double bit for bit (-0, NaN, infinities, subnormals, random bit patterns), nulls, text and integers; the metadata', async () => {
    const t = await readParquet(parquetBytes(columns, { 'seakeep.test': 'ü ✓' }));
    expect(t.columns).toEqual(['x', 'text', 'n']);
    expect(t.rows.length).toBe(5000);
    t.rows.forEach((r, i) => {
      expect(sameBits(r.x, values[i]), `row ${i}: ${String(r.x)} vs ${values[i]}`).toBe(true);
      expect(r.text).toBe(columns[1].data[i]);
      expect(r.n).toBe(i * 3 - 7);
    });
    expect(t.meta['seakeep.test']).toBe('ü ✓');
    const withNulls = await readParquet(parquetBytes([{ name: 'y', type: 'DOUBLE', nullable: true, data: nullable }], {}));
    withNulls.rows.forEach((r, i) => (nullable[i] === null ? expect(r.y).toBe(null) : expect(sameBits(r.y, nullable[i]!)).toBe(true)));
  });

  it('a time series\' row groups (REQUIRED doubles from Float64Arrays: their bytes in one block) are byte for byte what hyparquet-writer writes value by value', async () => {
    const awkward = awkwardDoubles(18000);
    const cols = [0, 1, 2].map((c) => awkward.subarray(c * 6000, c * 6000 + 6000));
    const file = (asArrays: boolean) => {
      const parts: Uint8Array[] = [];
      const stream = new ParquetStream(new SinkWriter((b) => parts.push(b.slice())), cols.map((_, c) => ({ name: `c${c}`, type: 'DOUBLE', nullable: false, data: [] })));
      // Three row groups of different sizes, as parquetRun writes a long run (the last one short).
      for (const [a, b] of [[0, 2500], [2500, 5000], [5000, 6000]]) stream.add(cols.map((d) => (asArrays ? Array.from(d.subarray(a, b)) : d.subarray(a, b))));
      stream.finish({ 'seakeep.test': 'x' });
      return Buffer.concat(parts);
    };
    const fast = file(false);
    expect(fast.equals(file(true))).toBe(true);
    const t = await readParquet(fast);
    expect(t.rows.length).toBe(6000);
    let differ = 0;
    t.rows.forEach((r, i) => cols.forEach((d, c) => { if (!sameBits(r[`c${c}`], d[i])) differ++; }));
    expect(differ).toBe(0);
  });

  it('--format parquet: the values of the CSV run of the same scenario, the preamble and trailer in the metadata', async () => {
    const csv: string[] = [];
    expect(main(['--preset', 'wave-mooring', '--duration', '60'], { stdout: (s) => csv.push(s), stderr: () => undefined })).toBe(0);
    const file = join(dir, 'run.parquet');
    expect(main(['--preset', 'wave-mooring', '--duration', '60', '--format', 'parquet', '--out', file], { stdout: () => undefined, stderr: () => undefined })).toBe(0);
    const lines = csv.join('').split('\n').filter((l) => l !== '');
    const header = lines.find((l) => !l.startsWith('#'))!;
    const rows = lines.filter((l) => !l.startsWith('#')).slice(1);
    const t = await readParquetFile(file);
    expect(t.columns.join(',')).toBe(header);
    expect(t.rows.length).toBe(rows.length);
    rows.forEach((line, i) => line.split(',').forEach((cell, j) => {
      // The CSV's shortest text parses back to the very double (its -0 prints as 0).
      const v = t.rows[i][t.columns[j]] as number;
      expect(v === Number(cell), `${t.columns[j]} row ${i}`).toBe(true);
    }));
    expect(JSON.parse(t.meta['seakeep.scenario']).sea.regular.amplitude_m).toBe(0.5);
    expect(lines.filter((l) => l.startsWith('# warning')).join('\n') + '\n').toBe(t.meta['seakeep.trailer']);
    expect(t.meta['seakeep.command']).toBe('simulate --preset wave-mooring --duration 60 --format parquet --out ' + file);
  });
});

const hasPyarrow = spawnSync('python3', ['-c', 'import pyarrow'], { encoding: 'utf8' }).status === 0;
if (!hasPyarrow) console.log('tests/sweep/parquet.test.ts: python3 with pyarrow not found: the pyarrow read-back test is skipped');

describe.skipIf(!hasPyarrow)('Parquet read by pyarrow', () => {
  it('pyarrow reads every double bit for bit, the nulls, the text, the integers and the metadata', () => {
    const file = join(dir, 'py.parquet');
    writeParquetFile(file, [...columns, { name: 'y', type: 'DOUBLE', nullable: true, data: [...nullable, ...new Array(4800).fill(null)] }], { 'seakeep.test': 'ü ✓' });
    const script = `
import json, struct, sys
import pyarrow.parquet as pq
t = pq.read_table(sys.argv[1])
out = {
  'names': t.column_names,
  'x': [struct.pack('<d', v).hex() for v in t.column('x').to_pylist()],
  'y': [None if v is None else struct.pack('<d', v).hex() for v in t.column('y').to_pylist()],
  'text': t.column('text').to_pylist(),
  'n': t.column('n').to_pylist(),
  'types': [str(f.type) for f in t.schema],
  'meta': t.schema.metadata[b'seakeep.test'].decode('utf-8'),
}
print(json.dumps(out))
`;
    const p = spawnSync('python3', ['-c', script, file], { encoding: 'utf8', maxBuffer: 1 << 26 });
    expect(p.status, p.stderr).toBe(0);
    const r = JSON.parse(p.stdout) as { names: string[]; x: string[]; y: (string | null)[]; text: unknown[]; n: number[]; types: string[]; meta: string };
    expect(r.names).toEqual(['x', 'text', 'n', 'y']);
    expect(r.types).toEqual(['double', 'string', 'int32', 'double']);
    const hex = (v: number) => Buffer.from(new Float64Array([v]).buffer).toString('hex');
    r.x.forEach((h, i) => expect(Number.isNaN(values[i]) ? Number.isNaN(Buffer.from(h, 'hex').readDoubleLE(0)) : h === hex(values[i]), `row ${i}`).toBe(true));
    r.y.slice(0, 200).forEach((h, i) => expect(h).toBe(nullable[i] === null ? null : hex(nullable[i]!)));
    expect(r.text).toEqual(Array.from(columns[1].data));
    expect(r.n).toEqual(Array.from(columns[2].data as number[]));
    expect(r.meta).toBe('ü ✓');
  });

  it('pyarrow reads a --format parquet run: the CSV run\'s columns and values', () => {
    const file = join(dir, 'run-py.parquet'), csvFile = join(dir, 'run-py.csv');
    expect(main(['--preset', 'jonswap', '--duration', '30', '--format', 'parquet', '--out', file], { stdout: () => undefined, stderr: () => undefined })).toBe(0);
    expect(main(['--preset', 'jonswap', '--duration', '30', '--out', csvFile], { stdout: () => undefined, stderr: () => undefined })).toBe(0);
    const script = `
import sys, json, csv
import pyarrow.parquet as pq
t = pq.read_table(sys.argv[1])
rows = [r for r in csv.reader(l for l in open(sys.argv[2]) if not l.startswith('#'))]
header, body = rows[0], rows[1:]
bad = sum(1 for i, r in enumerate(body) for j, c in enumerate(r) if float(c) != t.column(j)[i].as_py())
print(json.dumps({'names': t.column_names == header, 'rows': t.num_rows == len(body), 'bad': bad}))
`;
    const p = spawnSync('python3', ['-c', script, file, csvFile], { encoding: 'utf8' });
    expect(p.status, p.stderr).toBe(0);
    expect(JSON.parse(p.stdout)).toEqual({ names: true, rows: true, bad: 0 });
  });
});
