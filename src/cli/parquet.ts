/**
 * Parquet files through hyparquet-writer (write) and hyparquet (read): pure JavaScript, MIT, no
 * WebAssembly (docs/sweeps.md says why these and not apache-arrow + parquet-wasm). Every number is
 * a DOUBLE, written PLAIN (8 bytes, the exact float64: -0, NaN and subnormals included) and
 * uncompressed; text is Snappy-compressed; tables also carry whole-number columns. Files are written to a
 * temporary name beside the target and renamed into place, so a reader never sees half a file.
 */
import { closeSync, fsyncSync, openSync, readFileSync, renameSync, rmSync, statSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';
import { ByteWriter, ParquetWriter, schemaFromColumnData, type ColumnSource } from 'hyparquet-writer';
import { writePageHeader } from 'hyparquet-writer/src/datapage.js';
import type { ColumnChunk } from 'hyparquet';
import { parquetMetadata, parquetReadObjects } from 'hyparquet';
import { OutputError, fsErrorText, writeAllBytes } from './io.ts';

export type ColumnType = 'DOUBLE' | 'STRING' | 'INT32' | 'BOOLEAN';

export interface TableColumn {
  readonly name: string;
  readonly type: ColumnType;
  readonly data: ArrayLike<unknown>;
  /** Nulls allowed (OPTIONAL); REQUIRED otherwise. */
  readonly nullable: boolean;
}

export type KeyValues = Readonly<Record<string, string>>;

function sources(columns: readonly TableColumn[]): ColumnSource[] {
  return columns.map((c) => ({
    name: c.name, type: c.type, nullable: c.nullable, data: c.data as ColumnSource['data'],
    // Doubles PLAIN and UNCOMPRESSED: no dictionary attempt (it costs more than it saves on float
    // channels), and no Snappy (a simulated channel's doubles shrink by about 13 %, for most of the
    // writer's time: docs/sweeps.md).
    ...(c.type === 'DOUBLE' ? { encoding: 'PLAIN' as const, codec: 'UNCOMPRESSED' as const } : {}),
  }));
}

function kv(meta: KeyValues): { key: string; value: string }[] {
  return Object.entries(meta).map(([key, value]) => ({ key, value }));
}

/** Blocks at least this large skip SinkWriter's buffer. */
const DIRECT_BYTES = 1 << 15;

/** PLAIN DOUBLE is little-endian: a Float64Array's own bytes are the page where the platform is too. */
const LITTLE_ENDIAN = new Uint8Array(Float64Array.of(1).buffer)[7] === 0x3f;

/**
 * A hyparquet writer that hands its bytes to `sink` in chunks of about 1 MB (a file descriptor,
 * stdout), instead of holding the whole file.
 */
export class SinkWriter extends ByteWriter {
  constructor(private readonly sink: (bytes: Uint8Array) => void) { super(1 << 20); }

  override ensure(size: number): void {
    if (this.index > (1 << 20)) this.flush();
    super.ensure(size);
  }

  flush(): void {
    if (this.index === 0) return;
    this.sink(new Uint8Array(this.buffer, 0, this.index));
    this.index = 0;
  }

  /** Appends bytes; a large block goes to the sink as it is (after what is buffered), not through the buffer. */
  appendLarge(bytes: Uint8Array): void {
    if (bytes.length < DIRECT_BYTES) { this.appendBytes(bytes); return; }
    this.flush();
    this.sink(bytes);
    this.offset += bytes.length;
  }

  override finish(): void { this.flush(); }
}

/**
 * A Parquet file written in row groups (a long time series: one group per `add`), with the
 * key-value metadata given at the end (what a run only knows when it ends: warnings, failure).
 */
export class ParquetStream {
  private readonly pq: ParquetWriter;
  private readonly schemaColumns: readonly TableColumn[];
  private readonly writer: SinkWriter;

  constructor(writer: SinkWriter, columns: readonly TableColumn[]) {
    this.writer = writer;
    this.schemaColumns = columns;
    this.pq = new ParquetWriter({ writer, schema: schemaFromColumnData({ columnData: sources(columns) }), codec: 'SNAPPY', statistics: false });
  }

  /** One row group: the columns' data, in the constructor's order. */
  add(data: readonly ArrayLike<unknown>[]): void {
    if (data.length === 0 || data[0].length === 0) return;
    if (LITTLE_ENDIAN && this.schemaColumns.every((c, i) => c.type === 'DOUBLE' && !c.nullable && data[i] instanceof Float64Array)) {
      this.addDoubles(data as readonly Float64Array[]);
      return;
    }
    const columnData = sources(this.schemaColumns.map((c, i) => ({ ...c, data: data[i] })));
    // One page per column chunk (pageSize 0): a group is at most ROWS_PER_GROUP rows, and the
    // writer's page splitting sizes every value first.
    void this.pq.write({ columnData, rowGroupSize: data[0].length, pageSize: 0 });
  }

  /**
   * A row group of REQUIRED DOUBLE columns (a run's time series) written as hyparquet-writer's
   * write() writes it (the same page header, by its writePageHeader; the same column chunk and row
   * group metadata, which its finish() then writes: the file is byte for byte the library's,
   * tests/sweep/parquet.test.ts), but each column's PLAIN values are the Float64Array's own
   * bytes, handed to the sink in one block, instead of one appendFloat64 per value through
   * copies of the group, of the page and growing page buffers (most of the writer's time).
   */
  private addDoubles(data: readonly Float64Array[]): void {
    const w = this.writer;
    const n = data[0].length;
    for (const d of data) if (d.length !== n) throw new Error('parquet columns must have the same length');
    const groupStart = w.offset;
    const columns: ColumnChunk[] = [];
    let totalBytes = 0n;
    for (let j = 0; j < data.length; j++) {
      const start = w.offset;
      const valueBytes = n * 8;
      writePageHeader(w, {
        type: 'DATA_PAGE_V2', uncompressed_page_size: valueBytes, compressed_page_size: valueBytes,
        data_page_header_v2: {
          num_values: n, num_nulls: 0, num_rows: n, encoding: 'PLAIN', definition_levels_byte_length: 0, repetition_levels_byte_length: 0,
          // As the library labels an UNCOMPRESSED codec's pages (the codec says what they are).
          is_compressed: true,
        },
      });
      const headerBytes = w.offset - start;
      w.appendLarge(new Uint8Array(data[j].buffer, data[j].byteOffset, valueBytes));
      const chunk: ColumnChunk = {
        meta_data: {
          type: 'DOUBLE', encodings: ['PLAIN'], path_in_schema: [this.schemaColumns[j].name], codec: 'UNCOMPRESSED',
          num_values: BigInt(n), total_compressed_size: BigInt(w.offset - start), total_uncompressed_size: BigInt(headerBytes + valueBytes),
          data_page_offset: BigInt(start),
        },
        file_offset: BigInt(start),
      };
      totalBytes += BigInt(headerBytes + valueBytes);
      columns.push(chunk);
      this.pq.pendingIndexes.push({ chunk });
    }
    this.pq.num_rows += BigInt(n);
    this.pq.row_groups.push({ columns, total_byte_size: totalBytes, num_rows: BigInt(n), total_compressed_size: BigInt(w.offset - groupStart) });
    w.flush();
  }

  finish(meta: KeyValues): void {
    this.pq.kvMetadata = kv(meta);
    void this.pq.finish();
  }
}

/** The whole file as bytes. */
export function parquetBytes(columns: readonly TableColumn[], meta: KeyValues): Uint8Array {
  const parts: Uint8Array[] = [];
  const writer = new SinkWriter((b) => parts.push(b.slice()));
  const stream = new ParquetStream(writer, columns);
  stream.add(columns.map((c) => c.data));
  stream.finish(meta);
  const total = parts.reduce((n, p) => n + p.length, 0);
  const out = new Uint8Array(total);
  let at = 0;
  for (const p of parts) { out.set(p, at); at += p.length; }
  return out;
}

/**
 * Writes bytes to `path` atomically: a temporary file in the same folder, flushed to disk (unless
 * `durable` is false), then renamed over the target. An error names the path (OutputError, exit 4)
 * and leaves no temporary. Not durable: a reader never sees half a file, and a process killed at
 * any point leaves the whole file or none; only a machine that loses power may leave it empty.
 * Only a regular file (or nothing) at the path is replaced so: a device, a pipe or a socket there
 * (or a link to one: /dev/stdout) is written where it stands. Renaming over them replaced the
 * device node itself when run as root: `sweep gather --out /dev/full` exited 0 having turned the
 * machine's /dev/full into a 3 kB Parquet file (/dev/null would have gone the same way).
 */
export function writeFileAtomic(path: string, bytes: Uint8Array | string, durable = true): void {
  let special = false;
  try { special = !statSync(path).isFile(); } catch { /* nothing there yet: the usual case */ }
  if (special) { writeInPlace(path, bytes); return; }
  const tmp = join(dirname(path), `.${basename(path)}.${process.pid}.${Date.now()}.tmp`);
  let fd: number | null = null;
  try {
    fd = openSync(tmp, 'w');
    writeAllBytes(fd, typeof bytes === 'string' ? Buffer.from(bytes, 'utf8') : bytes);
    if (durable) fsyncSync(fd);
    closeSync(fd);
    fd = null;
    renameSync(tmp, path);
  } catch (e) {
    if (fd !== null) { try { closeSync(fd); } catch { /* already failing */ } }
    try { rmSync(tmp, { force: true }); } catch { /* nothing more to do */ }
    throw new OutputError(fsErrorText('write', path, e));
  }
}

/** Writes bytes into what stands at `path` (a device, a pipe; a folder is refused by the open: EISDIR). */
function writeInPlace(path: string, bytes: Uint8Array | string): void {
  let fd: number | null = null;
  try {
    fd = openSync(path, 'w');
    writeAllBytes(fd, typeof bytes === 'string' ? Buffer.from(bytes, 'utf8') : bytes);
    closeSync(fd);
    fd = null;
  } catch (e) {
    if (fd !== null) { try { closeSync(fd); } catch { /* already failing */ } }
    throw new OutputError(fsErrorText('write', path, e));
  }
}

export function writeParquetFile(path: string, columns: readonly TableColumn[], meta: KeyValues): void {
  writeFileAtomic(path, parquetBytes(columns, meta));
}

export interface ParquetTable {
  readonly columns: readonly string[];
  readonly rows: readonly Record<string, unknown>[];
  readonly meta: KeyValues;
}

/** Reads a Parquet file (rows as objects, the key-value metadata); throws on a file that is not one. */
export async function readParquet(bytes: Uint8Array): Promise<ParquetTable> {
  const file = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  const metadata = parquetMetadata(file);
  const columns = metadata.schema.slice(1).map((s) => s.name);
  const rows = await parquetReadObjects({ file, metadata });
  const meta: Record<string, string> = {};
  for (const { key, value } of metadata.key_value_metadata ?? []) meta[key] = value ?? '';
  return { columns, rows, meta };
}

export async function readParquetFile(path: string): Promise<ParquetTable> {
  return readParquet(readFileSync(path));
}
