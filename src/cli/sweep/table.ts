/**
 * A case's result as written by `sweep run` (DIR/cases/CASE_ID.json, one file per case, written
 * atomically) and the table of many: one row per case, the case id and index, its status and
 * reason, every varied input, the statistics window and the `<channel>_<stat>` columns.
 */
import type { InputValue } from '../../physics/sweep/design.ts';
import { CHANNEL_STATS, MAX_OVER_MBL } from '../../physics/sweep/statistics.ts';
import { MOTION_CHANNELS } from '../../physics/system/simulation.ts';
import { DRIFT_CHANNELS, WAVE_CHANNELS } from '../../physics/waves/waveLoads.ts';
import type { CaseSettings } from '../../physics/sweep/runCase.ts';
import type { InputType } from './plan.ts';
import type { TableColumn } from '../parquet.ts';

/** JSON has no -0, NaN or infinities: those are written as text, so a record keeps every bit. */
export type EncodedNumber = number | '-0' | 'NaN' | 'Infinity' | '-Infinity' | null;

export function encodeNumber(v: number | null): EncodedNumber {
  if (v === null) return null;
  if (Object.is(v, -0)) return '-0';
  if (Number.isNaN(v)) return 'NaN';
  if (v === Infinity) return 'Infinity';
  if (v === -Infinity) return '-Infinity';
  return v;
}

export function decodeNumber(v: unknown): number | null {
  if (typeof v === 'number') return v;
  if (v === '-0') return -0;
  if (v === 'NaN') return NaN;
  if (v === 'Infinity') return Infinity;
  if (v === '-Infinity') return -Infinity;
  return null;
}

export interface CaseRecord {
  readonly plan: string;
  readonly id: string;
  readonly index: number;
  readonly inputs: Readonly<Record<string, InputValue>>;
  readonly status: 'ok' | 'failed';
  readonly error: string | null;
  readonly warnings: readonly string[];
  readonly from_s: EncodedNumber;
  readonly rows: number;
  readonly stats: Readonly<Record<string, EncodedNumber>>;
}

/** What the table's metadata says of the statistics (docs/sweeps.md). */
export function statisticsMetadata(settings: CaseSettings): Record<string, unknown> {
  return {
    window: settings.from_s === null
      ? "rows at or after stats_from_s: the end of the sea's start-up ramp (sea.ramp_s; 0 in calm water)"
      : `rows at or after stats_from_s = statistics.from_s = ${settings.from_s} s`,
    mpm_duration_s: settings.mpmDuration_s,
    definitions: {
      mean: 'arithmetic mean', std: 'population standard deviation (1/n), two-pass', min: 'minimum', max: 'maximum',
      sig: '4 std: significant height (elevation) or significant double amplitude (motions)',
      tz: 'mean zero-upcrossing period about the mean: (last - first upcrossing time) / (upcrossings - 1), crossings interpolated linearly; empty with fewer than 2',
      mpm: `most probable maximum over mpm_duration_s (Rayleigh, narrow-banded Gaussian): mean + std sqrt(2 ln(mpm_duration_s / tz))`,
      [MAX_OVER_MBL]: 'largest tension in the window over the line\'s minimum breaking load',
    },
    stats: [...CHANNEL_STATS, MAX_OVER_MBL],
  };
}

const STAT_ORDER: readonly string[] = [...CHANNEL_STATS, MAX_OVER_MBL];
const DEFAULT_CHANNEL_ORDER: readonly string[] = [...MOTION_CHANNELS, ...WAVE_CHANNELS, ...DRIFT_CHANNELS];

/**
 * The order of the statistics columns: by channel in `channels` (the plan's first case's columns;
 * a channel of other cases only comes after, by name), then by statistic. A fixed order, so the
 * table's columns do not depend on how the cases were sharded.
 */
function statColumnOrder(channels: readonly string[]): (a: string, b: string) => number {
  const rankOf = new Map(channels.map((c, i) => [c, i]));
  const key = (name: string): [number, string, number] => {
    const m = /^(.+?)_(max_over_mbl|mean|std|min|max|sig|tz|mpm)$/.exec(name);
    const channel = m ? m[1] : name;
    return [rankOf.get(channel) ?? 1e9, channel, m ? STAT_ORDER.indexOf(m[2]) : 99];
  };
  return (a, b) => {
    const ka = key(a), kb = key(b);
    return ka[0] - kb[0] || (ka[1] < kb[1] ? -1 : ka[1] > kb[1] ? 1 : 0) || ka[2] - kb[2] || (a < b ? -1 : a > b ? 1 : 0);
  };
}

/**
 * The table of `records` (rows in the order given): fixed columns, the inputs, then every
 * statistics column any case has, in a fixed order (statColumnOrder).
 */
export function tableColumns(records: readonly CaseRecord[], varied: readonly { key: string; type: InputType }[], channels: readonly string[] = DEFAULT_CHANNEL_ORDER): TableColumn[] {
  const seen = new Set<string>();
  for (const r of records) for (const k of Object.keys(r.stats)) seen.add(k);
  const statNames = [...seen].sort(statColumnOrder(channels));
  const text = (f: (r: CaseRecord) => string | null): (string | null)[] => records.map(f);
  const columns: TableColumn[] = [
    { name: 'case_id', type: 'STRING', nullable: false, data: records.map((r) => r.id) },
    { name: 'case_index', type: 'INT32', nullable: false, data: records.map((r) => r.index) },
    { name: 'status', type: 'STRING', nullable: false, data: records.map((r) => r.status) },
    { name: 'error', type: 'STRING', nullable: true, data: text((r) => r.error) },
    { name: 'warnings', type: 'STRING', nullable: true, data: text((r) => (r.warnings.length > 0 ? r.warnings.join('\n') : null)) },
  ];
  for (const v of varied) {
    const data = records.map((r) => (Object.hasOwn(r.inputs, v.key) ? r.inputs[v.key] : null));
    const type = v.type === 'number' ? 'DOUBLE' : v.type === 'boolean' ? 'BOOLEAN' : 'STRING';
    columns.push({ name: v.key, type, nullable: true, data });
  }
  columns.push({ name: 'stats_from_s', type: 'DOUBLE', nullable: true, data: records.map((r) => decodeNumber(r.from_s)) });
  columns.push({ name: 'stats_rows', type: 'INT32', nullable: false, data: records.map((r) => r.rows) });
  for (const name of statNames) {
    columns.push({ name, type: 'DOUBLE', nullable: true, data: records.map((r) => (Object.hasOwn(r.stats, name) ? decodeNumber(r.stats[name]) : null)) });
  }
  return columns;
}

/** One CSV cell: numbers in their shortest round-trip form, text quoted when it needs to be, null empty. */
function csvCell(v: unknown): string {
  if (v === null || v === undefined) return '';
  if (typeof v === 'number') return Object.is(v, -0) ? '-0' : String(v);
  if (typeof v === 'boolean') return v ? 'true' : 'false';
  const s = String(v);
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

export function tableCsv(columns: readonly TableColumn[]): string {
  const n = columns.length === 0 ? 0 : columns[0].data.length;
  const lines = [columns.map((c) => csvCell(c.name)).join(',')];
  for (let i = 0; i < n; i++) lines.push(columns.map((c) => csvCell(c.data[i])).join(','));
  return lines.join('\n') + '\n';
}
