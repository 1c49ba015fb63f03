/**
 * Measured records in: delimited tables and OpenFAST .out text, parsed into columns (pure, no I/O;
 * the CLI and the page's worker hand in the text). Nothing here throws on bad input: a refusal
 * names the file, the line and the column.
 *
 * Delimited: `#` comment lines and blank lines anywhere; one header row (the first other line);
 * comma, semicolon, tab or whitespace separated (detected from the header); units in brackets or
 * parentheses in the names (`Roll [deg]`, `heave (m)`), or as a Seakeep CSV suffix (`roll_deg`);
 * with a semicolon, tab or whitespace separator a decimal comma is read as a point.
 * OpenFAST .out: free text, then a header line whose first name is `Time`, a units line of
 * parenthesised units (`(s)  (deg)`), then whitespace-separated rows.
 * A cell that is not a number (empty, NaN, text) is a bad cell: NaN in the column, counted. A row
 * with more or fewer cells than the header is refused.
 */
import { MAX_RECORD_FILE_COLUMNS, MAX_RECORD_ROWS, safeText } from '../scenario/limits.ts';

export type RecordFormat = 'delimited' | 'openfast';

export interface RecordColumn {
  /** The header text of the column, as in the file (units included). */
  readonly name: string;
  /** The unit the header gives (brackets, parentheses, a units line or a known suffix), or null. */
  readonly unit: string | null;
}

export interface ParsedRecord {
  readonly file: string;
  readonly format: RecordFormat;
  readonly delimiter: 'comma' | 'semicolon' | 'tab' | 'whitespace';
  readonly columns: readonly RecordColumn[];
  /** One array per column, NaN for a bad cell. */
  readonly data: readonly Float64Array[];
  /** File line (1-based) of each data row, for messages. */
  readonly lines: Int32Array;
  readonly badCells: number;
  readonly badCellsByColumn: readonly number[];
  readonly commentLines: number;
}

export type RecordResult<T> = { ok: true; value: T } | { ok: false; message: string };

const DECIMAL = /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/;
const DECIMAL_COMMA = /^[-+]?\d+,\d+([eE][-+]?\d+)?$/;

const finiteOrNaN = (v: number) => (Number.isFinite(v) ? v : NaN);

/** A cell as a number: plain decimal (optional exponent); a decimal comma where allowed; else NaN. */
export function cellValue(text: string, decimalComma: boolean): number {
  const t = text.trim();
  if (t.length === 0 || t.length > 64) return NaN;
  // '1e999' is a decimal but not a number: a bad cell like any other (found by npm run fuzz).
  if (DECIMAL.test(t)) return finiteOrNaN(Number(t));
  if (decimalComma && DECIMAL_COMMA.test(t)) return finiteOrNaN(Number(t.replace(',', '.')));
  return NaN;
}

const UNIT_WORDS: Readonly<Record<string, string>> = {
  s: 's', sec: 's', secs: 's', second: 's', seconds: 's', ms: 'ms',
  m: 'm', meter: 'm', meters: 'm', metre: 'm', metres: 'm', cm: 'cm', mm: 'mm',
  deg: 'deg', degs: 'deg', degree: 'deg', degrees: 'deg', '°': 'deg', rad: 'rad', rads: 'rad', radian: 'rad', radians: 'rad',
  n: 'N', kn: 'kN',
};

/** A unit text as one of the known units (s, ms, m, cm, mm, deg, rad, N, kN), or null. */
export function normaliseUnit(text: string): string | null {
  const t = text.trim();
  if (t === 'N') return 'N';
  if (t === 'kN' || t === 'KN') return 'kN';
  return UNIT_WORDS[t.toLowerCase()] ?? null;
}

/** Units Seakeep's own CSV writes as name suffixes (t_s, roll_deg, bow_port_tension_kN). */
const SUFFIX_UNITS: readonly [RegExp, string][] = [[/_kN$/, 'kN'], [/_N$/, 'N'], [/_deg$/, 'deg'], [/_rad$/, 'rad'], [/_mm$/, 'mm'], [/_cm$/, 'cm'], [/_ms$/, 'ms'], [/_m$/, 'm'], [/_s$/, 's']];

/** The unit a header name carries: `[deg]`, `(deg)` at its end, or a known suffix; null if none is recognised. */
export function unitOfName(name: string): string | null {
  const m = /[[(]\s*([^\])]*?)\s*[\])]\s*$/.exec(name);
  if (m) return normaliseUnit(m[1]);
  for (const [re, unit] of SUFFIX_UNITS) if (re.test(name)) return unit;
  return null;
}

function splitWhitespace(line: string): string[] {
  return line.trim().split(/\s+/).filter((s) => s.length > 0);
}

/** Whitespace-separated header names; a token that is only a bracketed unit belongs to the name before it. */
function whitespaceHeader(line: string): string[] {
  const names: string[] = [];
  for (const tok of splitWhitespace(line)) {
    if (/^[[(][^\])]*[\])]$/.test(tok) && names.length > 0) names[names.length - 1] += ` ${tok}`;
    else names.push(tok);
  }
  return names;
}

function where(file: string, line: number): string {
  return `${safeText(file)}: line ${line}`;
}

/** The lines of the text with their numbers (1-based), without line ends. */
function linesOf(text: string): string[] {
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  return body.split(/\r\n|\n|\r/);
}

/** Parses a record file's text: OpenFAST .out when it has a `Time` header with a units line under it, else a delimited table. */
export function parseRecordText(text: string, file: string): RecordResult<ParsedRecord> {
  if (typeof text !== 'string') return { ok: false, message: `${safeText(file)} is not text` };
  if (text.indexOf('\u0000') >= 0) return { ok: false, message: `${safeText(file)} holds NUL bytes: not a text table (a binary .outb is not read; write OpenFAST text output, OutFileFmt = 1)` };
  const lines = linesOf(text);
  const of = findOpenFastHeader(lines);
  return of >= 0 ? parseOpenFast(lines, of, file) : parseDelimited(lines, file);
}

function findOpenFastHeader(lines: readonly string[]): number {
  for (let i = 0; i + 1 < lines.length && i < 200; i++) {
    const toks = splitWhitespace(lines[i]);
    if (toks.length < 2 || toks[0] !== 'Time') continue;
    const units = splitWhitespace(lines[i + 1]);
    if (units.length === toks.length && units.every((u) => /^\(.*\)$/.test(u))) return i;
  }
  return -1;
}

function finish(
  file: string, format: RecordFormat, delimiter: ParsedRecord['delimiter'], columns: RecordColumn[],
  rows: number[][], lineNumbers: number[], comments: number,
): RecordResult<ParsedRecord> {
  if (rows.length < 2) return { ok: false, message: `${safeText(file)}: ${rows.length} data row${rows.length === 1 ? '' : 's'} under the header; a record needs at least 2` };
  const n = rows.length;
  const data = columns.map(() => new Float64Array(n));
  const badBy = columns.map(() => 0);
  let bad = 0;
  for (let r = 0; r < n; r++) {
    const row = rows[r];
    for (let c = 0; c < columns.length; c++) {
      const v = row[c];
      data[c][r] = v;
      if (!Number.isFinite(v)) { bad++; badBy[c]++; }
    }
  }
  return { ok: true, value: { file, format, delimiter, columns, data, lines: Int32Array.from(lineNumbers), badCells: bad, badCellsByColumn: badBy, commentLines: comments } };
}

function checkColumns(file: string, line: number, names: readonly string[]): string | null {
  if (names.length === 0) return `${where(file, line)}: the header row is empty`;
  if (names.length > MAX_RECORD_FILE_COLUMNS) return `${where(file, line)}: ${names.length} columns, beyond the limit of ${MAX_RECORD_FILE_COLUMNS}`;
  const seen = new Set<string>();
  for (const n of names) {
    if (n.length === 0) return `${where(file, line)}: a column without a name in the header`;
    if (n.length > 200) return `${where(file, line)}: a column name of ${n.length} characters ('${safeText(n)}'), beyond 200`;
    if (seen.has(n)) return `${where(file, line)}: column '${safeText(n)}' appears twice in the header`;
    seen.add(n);
  }
  return null;
}

function parseOpenFast(lines: readonly string[], header: number, file: string): RecordResult<ParsedRecord> {
  const names = splitWhitespace(lines[header]);
  const units = splitWhitespace(lines[header + 1]).map((u) => u.slice(1, -1));
  const bad = checkColumns(file, header + 1, names);
  if (bad) return { ok: false, message: bad };
  const columns = names.map((name, i) => ({ name, unit: normaliseUnit(units[i]) }));
  const rows: number[][] = [], at: number[] = [];
  for (let i = header + 2; i < lines.length; i++) {
    const toks = splitWhitespace(lines[i]);
    if (toks.length === 0) continue;
    if (toks.length !== names.length) return { ok: false, message: `${where(file, i + 1)}: ${toks.length} values, the header has ${names.length} columns` };
    if (rows.length >= MAX_RECORD_ROWS) return { ok: false, message: `${safeText(file)}: more than ${MAX_RECORD_ROWS} data rows, beyond the limit of ${MAX_RECORD_ROWS} (shorten or decimate the record)` };
    rows.push(toks.map((t) => cellValue(t, false)));
    at.push(i + 1);
  }
  return finish(file, 'openfast', 'whitespace', columns, rows, at, header);
}

function parseDelimited(lines: readonly string[], file: string): RecordResult<ParsedRecord> {
  let h = 0, comments = 0;
  for (; h < lines.length; h++) {
    const t = lines[h].trim();
    if (t.startsWith('#')) { comments++; continue; }
    if (t.length > 0) break;
  }
  if (h >= lines.length) return { ok: false, message: `${safeText(file)} has no header row (only comments or blank lines)` };
  const head = lines[h];
  const delimiter: ParsedRecord['delimiter'] = head.includes('\t') ? 'tab' : head.includes(';') ? 'semicolon' : head.includes(',') ? 'comma' : 'whitespace';
  const sep = delimiter === 'tab' ? '\t' : delimiter === 'semicolon' ? ';' : ',';
  const split = (line: string) => (delimiter === 'whitespace' ? splitWhitespace(line) : line.split(sep).map((c) => c.trim()));
  const names = (delimiter === 'whitespace' ? whitespaceHeader(head) : split(head)).map((n) => n.replace(/^"(.*)"$/, '$1').trim());
  // A trailing separator on every line makes an empty last column: dropped.
  const trailing = names.length > 1 && names[names.length - 1] === '';
  if (trailing) names.pop();
  const bad = checkColumns(file, h + 1, names);
  if (bad) return { ok: false, message: bad };
  if (names.every((n) => Number.isFinite(cellValue(n, delimiter !== 'comma')))) {
    return { ok: false, message: `${where(file, h + 1)}: the first row is numbers, not a header: give the column names in one header row (e.g. Time [s], Roll [deg])` };
  }
  const columns = names.map((name) => ({ name, unit: unitOfName(name) }));
  const decimalComma = delimiter !== 'comma';
  const rows: number[][] = [], at: number[] = [];
  for (let i = h + 1; i < lines.length; i++) {
    const t = lines[i].trim();
    if (t.length === 0) continue;
    if (t.startsWith('#')) { comments++; continue; }
    const cells = split(lines[i]);
    if (trailing && cells.length === names.length + 1 && cells[cells.length - 1] === '') cells.pop();
    if (cells.length !== names.length) return { ok: false, message: `${where(file, i + 1)}: ${cells.length} cells, the header has ${names.length} columns (${names.slice(0, 6).map((n) => `'${safeText(n, 30)}'`).join(', ')}${names.length > 6 ? ', ...' : ''})` };
    if (rows.length >= MAX_RECORD_ROWS) return { ok: false, message: `${safeText(file)}: more than ${MAX_RECORD_ROWS} data rows, beyond the limit of ${MAX_RECORD_ROWS} (shorten or decimate the record)` };
    rows.push(cells.map((c) => cellValue(c.replace(/^"(.*)"$/, '$1'), decimalComma)));
    at.push(i + 1);
  }
  return finish(file, 'delimited', delimiter, columns, rows, at, comments);
}
