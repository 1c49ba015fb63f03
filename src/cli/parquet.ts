/**
 * Parquet files through hyparquet-writer (write) and hyparquet (read): pure JavaScript, MIT, no
 * WebAssembly (docs/sweeps.md says why these and not apache-arrow + parquet-wasm). Every number is
 * a DOUBLE, written PLAIN (8 bytes, the exact float64: -0, NaN and subnormals included) and
 * Snappy-compressed; tables also carry text and whole-number columns. Files are written to a
 * temporary name beside the target and renamed into place, so a reader never sees half a file.
 */
import { closeSync, fsyncSync, openSync, readFileSync, renameSync, rmSync, statSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';
import { ByteWriter, ParquetWriter, schemaFromColumnData, type ColumnSource } from 'hyparquet-writer';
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

  override finish(): void { this.flush(); }
}

/**
 * A Parquet file written in row groups (a long time series: one group per `add`), with the
 * key-value metadata given at the end (what a run only knows when it ends: warnings, failure).
 */
export class ParquetStream {
  private readonly pq: ParquetWriter;
  private readonly schemaColumns: readonly TableColumn[];

  constructor(writer: SinkWriter, columns: readonly TableColumn[]) {
    this.schemaColumns = columns;
    this.pq = new ParquetWriter({ writer, schema: schemaFromColumnData({ columnData: sources(columns) }), codec: 'SNAPPY', statistics: false });
  }

  /** One row group: the columns' data, in the constructor's order. */
  add(data: readonly ArrayLike<unknown>[]): void {
    if (data.length === 0 || data[0].length === 0) return;
    const columnData = sources(this.schemaColumns.map((c, i) => ({ ...c, data: data[i] })));
    // One page per column chunk (pageSize 0): a group is at most ROWS_PER_GROUP rows, and the
    // writer's page splitting sizes every value first.
    void this.pq.write({ columnData, rowGroupSize: data[0].length, pageSize: 0 });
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
