/**
 * How a measured record lives in a scenario: the optional top-level `measured` object, saved,
 * shared and replayed with the rest (file, link, storage, worker messages pass the limits of
 * scenario/limits.ts first: MAX_RECORD_ROWS per column, MAX_RECORD_COLUMNS columns,
 * MAX_RECORD_CELLS values, the scenario's text size).
 *
 *   "measured": {
 *     "file": "roll-decay.csv",                  name of the source (messages, the page)
 *     "format": "delimited" | "openfast",
 *     "columns": ["Time [s]", "Roll [deg]"],    the columns kept (the mapped ones), as in the file
 *     "data": [[0, 0.05, ...], [5.01, 4.98, ...]],   column-major values as in the file; null = bad cell
 *     "map": [{ "channel": "time", "column": "Time [s]", "unit": "s", "flip": false }, ...],
 *     "window_s": [T0, T1] | null,               record time compared (null: automatic)
 *     "time_offset_s": dt | null,                null: automatic (cross-correlation for a wave record, 0 for a decay)
 *     "align_channel": "heave" | null            channel of the cross-correlation (null: automatic)
 *   }
 */
import type { ValidationIssue } from '../scenario/paramSpec.ts';
import { MAX_RECORD_CELLS, MAX_RECORD_COLUMNS, MAX_RECORD_ROWS, safeText } from '../scenario/limits.ts';
import { describe, isPlainObject } from '../scenario/validate.ts';
import { applyMap, checkMap, quantityOf, type MapEntry, type MappedRecord } from './channels.ts';
import type { RecordFormat, RecordResult } from './record.ts';
import type { ElevationInput } from '../waves/spec.ts';

export interface MeasuredSection {
  readonly file: string;
  readonly format: RecordFormat;
  readonly columns: readonly string[];
  readonly data: readonly (readonly (number | null)[])[];
  readonly map: readonly MapEntry[];
  readonly window_s: readonly [number, number] | null;
  readonly time_offset_s: number | null;
  readonly align_channel: string | null;
}

const KEYS = new Set(['file', 'format', 'columns', 'data', 'map', 'window_s', 'time_offset_s', 'align_channel']);

/** Every problem of a scenario's `measured` value (undefined: none), each naming its path. */
export function checkMeasured(raw: unknown): ValidationIssue[] {
  if (raw === undefined || raw === null) return [];
  // A field that is missing is named in the message, its issue at `measured` (which is there).
  const issue = (path: string, message: string): ValidationIssue[] => {
    const key = /^measured\.([a-z_]+)/.exec(path)?.[1];
    const present = key === undefined || Object.hasOwn(raw as object, key);
    return [{ path: present ? path : 'measured', message: `${path}: ${message}` }];
  };
  if (!isPlainObject(raw)) return issue('measured', `must be an object (a record, its map and window: docs/twin.md), got ${describe(raw)}`);
  const issues: ValidationIssue[] = [];
  for (const k of Object.keys(raw)) if (!KEYS.has(k)) issues.push(...issue(`measured.${safeText(k, 40)}`, `unknown field (fields: ${[...KEYS].join(', ')})`));
  const { file, format, columns, data, map, window_s: win, time_offset_s: offset, align_channel: align } = raw as Record<string, unknown>;
  if (file !== undefined && (typeof file !== 'string' || file.length > 200)) issues.push(...issue('measured.file', `must be a name of at most 200 characters, got ${describe(file)}`));
  if (format !== undefined && format !== 'delimited' && format !== 'openfast') issues.push(...issue('measured.format', `must be 'delimited' or 'openfast', got ${describe(format)}`));
  if (!Array.isArray(columns) || columns.length < 2 || columns.length > MAX_RECORD_COLUMNS || columns.some((c) => typeof c !== 'string' || c.length === 0 || c.length > 200)) {
    issues.push(...issue('measured.columns', `must be 2 to ${MAX_RECORD_COLUMNS} column names (texts of 1 to 200 characters), got ${describe(columns)}`));
    return issues;
  }
  if (new Set(columns).size !== columns.length) issues.push(...issue('measured.columns', 'a column name appears twice'));
  if (!Array.isArray(data) || data.length !== columns.length) {
    issues.push(...issue('measured.data', `must hold one array of values per column (${columns.length}), got ${describe(data)}`));
    return issues;
  }
  const rows = Array.isArray(data[0]) ? data[0].length : -1;
  let cells = 0;
  for (let c = 0; c < data.length; c++) {
    const col: unknown = data[c];
    if (!Array.isArray(col) || col.length !== rows) { issues.push(...issue(`measured.data[${c}]`, `must be an array of ${rows < 0 ? 'values' : `${rows} values (as many as measured.data[0])`}, got ${describe(col)}`)); return issues; }
    if (col.length > MAX_RECORD_ROWS) { issues.push(...issue(`measured.data[${c}]`, `has ${col.length} rows, beyond the limit of ${MAX_RECORD_ROWS}`)); return issues; }
    cells += col.length;
    for (let r = 0; r < col.length; r++) {
      const v: unknown = col[r];
      if (v !== null && (typeof v !== 'number' || !Number.isFinite(v))) { issues.push(...issue(`measured.data[${c}][${r}]`, `must be a finite number or null (a bad cell), got ${describe(v)}`)); return issues; }
    }
  }
  if (cells > MAX_RECORD_CELLS) { issues.push(...issue('measured.data', `holds ${cells} values, beyond the limit of ${MAX_RECORD_CELLS}`)); return issues; }
  if (rows < 2) { issues.push(...issue('measured.data', `has ${rows} rows; a record needs at least 2`)); return issues; }
  if (!Array.isArray(map) || map.length === 0 || map.length > MAX_RECORD_COLUMNS) {
    issues.push(...issue('measured.map', `must be a list of 1 to ${MAX_RECORD_COLUMNS} entries {channel, column, unit, flip}, got ${describe(map)}`));
    return issues;
  }
  const entries: MapEntry[] = [];
  map.forEach((e: unknown, i: number) => {
    const at = `measured.map[${i}]`;
    if (!isPlainObject(e)) { issues.push(...issue(at, `must be {channel, column, unit, flip}, got ${describe(e)}`)); return; }
    for (const k of Object.keys(e)) if (!['channel', 'column', 'unit', 'flip'].includes(k)) issues.push(...issue(`${at}.${safeText(k, 40)}`, 'unknown field (channel, column, unit, flip)'));
    if (typeof e.channel !== 'string' || typeof e.column !== 'string' || typeof e.unit !== 'string' || (e.flip !== undefined && typeof e.flip !== 'boolean')) {
      issues.push(...issue(at, 'channel, column and unit must be texts and flip true or false'));
      return;
    }
    entries.push({ channel: e.channel, column: e.column, unit: e.unit, flip: e.flip === true });
  });
  if (issues.length > 0) return issues;
  const problems = checkMap(entries, columns as string[], 'measured.map');
  if (problems.length > 0) return problems.map((m) => ({ path: 'measured.map', message: m }));
  const mapped = applyMap(typeof file === 'string' ? file : 'measured', columns as string[], (data as (number | null)[][]).map(toNumbers), entries);
  if (!mapped.ok) return [{ path: 'measured.data', message: mapped.message }];
  const t = mapped.value.t;
  const t0 = t[0], t1 = t[t.length - 1];
  if (win !== undefined && win !== null) {
    if (!Array.isArray(win) || win.length !== 2 || win.some((v) => typeof v !== 'number' || !Number.isFinite(v)) || !(win[1] > win[0])) {
      issues.push(...issue('measured.window_s', `must be [T0, T1] with T1 > T0 (s, record time) or null, got ${describe(win)}`));
    } else if (win[0] < t0 - 1e-9 || win[1] > t1 + 1e-9) {
      issues.push(...issue('measured.window_s', `[${win[0]}, ${win[1]}] s is outside the record, which runs from t = ${t0} to ${t1} s`));
    }
  }
  if (offset !== undefined && offset !== null && (typeof offset !== 'number' || !Number.isFinite(offset) || Math.abs(offset) > t1 - t0)) {
    issues.push(...issue('measured.time_offset_s', `must be null (automatic) or a number of seconds within the record's length ${t1 - t0} s, got ${describe(offset)}`));
  }
  if (align !== undefined && align !== null) {
    const q = typeof align === 'string' ? quantityOf(align) : null;
    if (q === null || q === 'time' || align === 'eta' || !entries.some((e) => e.channel === align)) {
      issues.push(...issue('measured.align_channel', `must be null or a mapped motion or tension channel (${entries.filter((e) => e.channel !== 'time' && e.channel !== 'eta').map((e) => e.channel).join(', ') || 'none mapped'}), got ${describe(align)}`));
    }
  }
  return issues;
}

function toNumbers(col: readonly (number | null)[]): Float64Array {
  const out = new Float64Array(col.length);
  for (let i = 0; i < col.length; i++) out[i] = col[i] === null ? NaN : (col[i] as number);
  return out;
}

/** The `measured` section of a validated scenario's freeform part, or null. */
export function measuredOf(freeform: Readonly<Record<string, unknown>>): MeasuredSection | null {
  const m = freeform.measured;
  if (!isPlainObject(m)) return null;
  const r = m as Record<string, unknown>;
  return {
    file: typeof r.file === 'string' ? r.file : 'measured',
    format: r.format === 'openfast' ? 'openfast' : 'delimited',
    columns: r.columns as string[],
    data: r.data as (number | null)[][],
    map: (r.map as MapEntry[]).map((e) => ({ channel: e.channel, column: e.column, unit: e.unit, flip: e.flip === true })),
    window_s: Array.isArray(r.window_s) ? [r.window_s[0] as number, r.window_s[1] as number] : null,
    time_offset_s: typeof r.time_offset_s === 'number' ? r.time_offset_s : null,
    align_channel: typeof r.align_channel === 'string' ? r.align_channel : null,
  };
}

const mappedCache = new WeakMap<object, RecordResult<MappedRecord>>();

/** The section's record with its map applied (remembered per data object: every run of a fit reads it). */
export function mappedRecordOf(section: MeasuredSection): RecordResult<MappedRecord> {
  const hit = mappedCache.get(section.data);
  if (hit && hit.ok && sameMap(hit.value.map, section.map)) return hit;
  const r = applyMap(section.file, section.columns, section.data.map(toNumbers), section.map);
  mappedCache.set(section.data, r);
  return r;
}

function sameMap(a: readonly MapEntry[], b: readonly MapEntry[]): boolean {
  return a.length === b.length && a.every((e, i) => e.channel === b[i].channel && e.column === b[i].column && e.unit === b[i].unit && e.flip === b[i].flip);
}

/** A scenario `measured` object from columns of a parsed file: only the mapped columns are kept. */
export function measuredSectionFrom(
  file: string, format: RecordFormat, columnNames: readonly string[], data: readonly ArrayLike<number>[], map: readonly MapEntry[],
  extra: { window_s?: readonly [number, number] | null; time_offset_s?: number | null; align_channel?: string | null } = {},
): Record<string, unknown> {
  const keep = columnNames.filter((c) => map.some((e) => e.column === c));
  return {
    file, format, columns: keep,
    data: keep.map((c) => Array.from(data[columnNames.indexOf(c)], (v) => (Number.isFinite(v) ? v : null))),
    map: map.map((e) => ({ channel: e.channel, column: e.column, unit: e.unit, flip: e.flip })),
    window_s: extra.window_s ? [extra.window_s[0], extra.window_s[1]] : null,
    time_offset_s: extra.time_offset_s ?? null,
    align_channel: extra.align_channel ?? null,
  };
}

/**
 * The elevation a measured sea is made from: the eta channel of the scenario's record (m, up),
 * with time 0 at the record's first time (a wave record's run starts there). Null when there is
 * no valid record with eta.
 */
export function elevationOf(freeform: Readonly<Record<string, unknown>>): ElevationInput | null {
  const section = measuredOf(freeform);
  if (!section || !section.map.some((e) => e.channel === 'eta')) return null;
  const mapped = mappedRecordOf(section);
  if (!mapped.ok) return null;
  const eta = mapped.value.channels.get('eta')!;
  return { t: mapped.value.t, eta, start: mapped.value.t[0], source: `${safeText(section.file)}, column '${safeText(section.map.find((e) => e.channel === 'eta')!.column)}'` };
}
