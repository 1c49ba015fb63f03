/**
 * The CSV format shared by the CLI and the browser export: '#' comment lines (version, command,
 * scenario JSON, derived values, warnings, events, failure), a header with units in the names,
 * then one row per output time. Numbers use JavaScript's shortest round-trip form, which is
 * exactly specified by ECMAScript, so the same run gives the same bytes in Node and browsers:
 * csvRow prints it with String(v), CsvRowBytes with writeShortest (the same characters).
 */
import type { ModelWarning, SimulationEvent } from '../body/forceModel.ts';
import { writeShortestAt } from './shortest.ts';
import { escapeControl, jsonText } from './text.ts';

export const SEAKEEP_VERSION = '0.1.0';

export interface CsvHeaderInfo {
  readonly command: string;
  readonly scenario: unknown;
  readonly derived?: Readonly<Record<string, number>>;
}

export function csvPreamble(info: CsvHeaderInfo, channels: readonly string[]): string {
  const lines = [
    `# seakeep ${SEAKEEP_VERSION}`,
    `# command: ${oneLine(info.command)}`,
    `# scenario: ${jsonText(info.scenario)}`,
  ];
  if (info.derived) {
    lines.push(`# derived: ${Object.entries(info.derived).map(([k, v]) => `${k}=${formatNumber(v)}`).join(' ')}`);
  }
  lines.push(channels.join(','));
  return lines.join('\n') + '\n';
}

/** Reused cell strings of csvRow (one join per row instead of a concatenation per cell). */
const cells: string[] = [];

/**
 * One CSV line. String(v) is formatNumber(v) for every number (ECMAScript's Number::toString
 * prints -0 as "0"), so this is the same text; joining once per row is ~12 % cheaper than
 * concatenating per cell (docs/performance.md). The digits themselves are V8's shortest
 * round-trip conversion, most of the cost.
 */
export function csvRow(row: ArrayLike<number>): string {
  const n = row.length;
  cells.length = n;
  for (let i = 0; i < n; i++) cells[i] = String(row[i]);
  return cells.join(',') + '\n';
}

/** Bytes a cell may take: sign, 17 digits, point, exponent (writeShortest's scratch room included). */
const MAX_CELL_BYTES = 32;

/**
 * Rows as ASCII bytes in one reused buffer: the same characters as csvRow (writeShortest is
 * String(v) for every double) without a string per cell or per row. A Node sink writes the bytes
 * as they are (the CLI); `text()` decodes them for a string sink.
 */
export class CsvRowBytes {
  bytes = new Uint8Array(1 << 16);
  length = 0;

  /** Appends one line; returns its length in bytes. */
  append(values: ArrayLike<number>): number {
    // The cells are read by writeShortestAt from the row itself (a double argument is boxed).
    const row = values instanceof Float64Array ? values : Float64Array.from(values);
    return this.appendAt(row, 0, row.length);
  }

  /** Appends the line of src[offset .. offset + n) (a row in a larger array); returns its length in bytes. */
  appendAt(src: Float64Array, offset: number, n: number): number {
    if (this.length + (n + 1) * MAX_CELL_BYTES > this.bytes.length) {
      const grown = new Uint8Array(Math.max(this.bytes.length * 2, this.length + (n + 1) * MAX_CELL_BYTES));
      grown.set(this.bytes.subarray(0, this.length));
      this.bytes = grown;
    }
    const out = this.bytes;
    const start = this.length;
    let pos = start;
    for (let i = offset; i < offset + n; i++) {
      if (i > offset) out[pos++] = 44;
      // Zero (a calm channel: often half a row) without the call.
      if (src[i] === 0) out[pos++] = 48;
      else pos = writeShortestAt(out, pos, src, i);
    }
    out[pos++] = 10;
    this.length = pos;
    return pos - start;
  }

  /** The bytes written so far (a view: valid until the next append or clear). */
  view(): Uint8Array { return this.bytes.subarray(0, this.length); }

  /** Drops the last `count` bytes (a row that would pass a size cap). */
  drop(count: number): void { this.length -= count; }

  clear(): void { this.length = 0; }

  /** The bytes as a string (ASCII), in pieces small enough for fromCharCode's argument list. */
  text(): string {
    let s = '';
    for (let i = 0; i < this.length; i += 8192) {
      s += String.fromCharCode.apply(null, this.bytes.subarray(i, Math.min(this.length, i + 8192)) as unknown as number[]);
    }
    return s;
  }
}

/** Trailing comment lines: warnings, events and an integration failure, if any. */
export function csvTrailer(warnings: readonly ModelWarning[], events: readonly SimulationEvent[], failure: string | null): string {
  const lines: string[] = [];
  for (const w of warnings) lines.push(`# warning ${w.code}: ${oneLine(w.message)}`);
  for (const e of events) lines.push(`# event t=${formatNumber(e.t)} ${e.code}: ${oneLine(e.message)}`);
  if (failure) lines.push(`# failure: ${oneLine(failure)}`);
  return lines.length ? lines.join('\n') + '\n' : '';
}

export function formatNumber(v: number): string {
  return Object.is(v, -0) ? '0' : String(v);
}

/** A comment line's text: every control character escaped (output/text.ts), so none can end the line or reach a terminal raw. */
function oneLine(s: string): string {
  return escapeControl(s);
}

/** Parses a Seakeep CSV back into comments, header and numeric rows (tests, upload, analysis). */
export function parseCsv(text: string): { comments: string[]; header: string[]; rows: number[][] } {
  const comments: string[] = [];
  let header: string[] = [];
  const rows: number[][] = [];
  for (const line of text.split('\n')) {
    if (line === '') continue;
    if (line.startsWith('#')) { comments.push(line); continue; }
    if (header.length === 0) { header = line.split(','); continue; }
    rows.push(line.split(',').map(Number));
  }
  return { comments, header, rows };
}
