/**
 * The channel map of a measured record: which column is time, surge, sway, heave, roll, pitch, yaw,
 * the wave elevation eta at the reference point, or the tension of a named mooring line; in which
 * unit; and whether its sign is flipped. Applying it gives the record in Seakeep's conventions and
 * output units (s; m, heave positive down; deg, roll starboard down, pitch bow up, yaw clockwise
 * from above; eta in m, up; tension in kN), i.e. the columns of Seakeep's own CSV.
 */
import { safeText } from '../scenario/limits.ts';
import { lineChannelStems } from '../mooring/system.ts';
import { normaliseUnit, unitOfName, type RecordColumn, type RecordFormat, type RecordResult } from './record.ts';

export const MOTION_CHANNELS = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'] as const;
export type MotionChannel = (typeof MOTION_CHANNELS)[number];
/** The fixed channels (tension channels are `tension:<line name>`). */
export const FIXED_CHANNELS = ['time', ...MOTION_CHANNELS, 'eta'] as const;

type Quantity = 'time' | 'length' | 'angle' | 'force';

/** Units of each quantity and their factor to the output unit (s, m, deg, kN). */
export const UNIT_FACTORS: Readonly<Record<Quantity, Readonly<Record<string, number>>>> = {
  time: { s: 1, ms: 1e-3 },
  length: { m: 1, cm: 1e-2, mm: 1e-3 },
  angle: { deg: 1, rad: 180 / Math.PI },
  force: { kN: 1, N: 1e-3 },
};

export interface MapEntry {
  /** time, surge, ..., yaw, eta or tension:<line name>. */
  readonly channel: string;
  /** The column's header text, as in the file. */
  readonly column: string;
  /** s, ms, m, cm, mm, deg, rad, N or kN (must suit the channel). */
  readonly unit: string;
  /** Multiply by -1 (a sensor with z up, port positive, bow-down positive, ...). */
  readonly flip: boolean;
}

/** The quantity of a channel, or null for an unknown channel name. */
export function quantityOf(channel: string): Quantity | null {
  if (channel === 'time') return 'time';
  if (channel === 'surge' || channel === 'sway' || channel === 'heave' || channel === 'eta') return 'length';
  if (channel === 'roll' || channel === 'pitch' || channel === 'yaw') return 'angle';
  if (/^tension:.{1,80}$/.test(channel)) return 'force';
  return null;
}

/** Seakeep's CSV column of a channel (tension: the line's index, 1-based, from its name). */
export function simColumnOf(channel: string, lineNames: readonly string[] = []): string | null {
  const fixed: Record<string, string> = { time: 't_s', surge: 'x_m', sway: 'y_m', heave: 'z_m', roll: 'roll_deg', pitch: 'pitch_deg', yaw: 'yaw_deg', eta: 'wave_elev_m' };
  if (fixed[channel]) return fixed[channel];
  if (channel.startsWith('tension:')) {
    const i = lineNames.indexOf(channel.slice(8));
    return i >= 0 ? `${lineChannelStems(lineNames)[i]}_tension_kN` : null;
  }
  return null;
}

/** The output unit of a channel (its values after the map). */
export function outputUnitOf(channel: string): string {
  const q = quantityOf(channel);
  return q === 'time' ? 's' : q === 'length' ? 'm' : q === 'angle' ? 'deg' : 'kN';
}

/** Checks one map entry against the record's columns; the message names the entry, the value and what is valid. */
export function checkMapEntry(e: MapEntry, columns: readonly string[], at: string): string | null {
  const q = quantityOf(e.channel);
  if (q === null) return `${at}: unknown channel '${safeText(e.channel)}' (channels: ${FIXED_CHANNELS.join(', ')}, tension:<line name>)`;
  if (!columns.includes(e.column)) {
    return `${at}: no column '${safeText(e.column)}' in the record (columns: ${columns.slice(0, 12).map((c) => `'${safeText(c, 30)}'`).join(', ')}${columns.length > 12 ? ', ...' : ''})`;
  }
  const units = UNIT_FACTORS[q];
  if (!Object.hasOwn(units, e.unit)) return `${at}: unit '${safeText(e.unit)}' does not suit ${e.channel} (${Object.keys(units).join(', ')})`;
  if (e.channel === 'time' && e.flip) return `${at}: time cannot be flipped`;
  return null;
}

/** Every problem of a whole map: each entry, a channel mapped twice, no time. */
export function checkMap(map: readonly MapEntry[], columns: readonly string[], at = 'map'): string[] {
  const problems: string[] = [];
  const seen = new Set<string>();
  map.forEach((e, i) => {
    const p = checkMapEntry(e, columns, `${at}[${i}] (${safeText(e.channel)})`);
    if (p) problems.push(p);
    if (seen.has(e.channel)) problems.push(`${at}[${i}]: channel ${safeText(e.channel)} is mapped twice`);
    seen.add(e.channel);
  });
  if (!seen.has('time')) problems.push(`${at}: no column is mapped to time (e.g. time=Time:s)`);
  if (![...seen].some((c) => c !== 'time')) problems.push(`${at}: only time is mapped; map at least one motion, eta or tension channel`);
  return problems;
}

/** A record in Seakeep's conventions: time (s) and each mapped channel in its output unit. */
export interface MappedRecord {
  readonly file: string;
  /** Record time (s), strictly increasing. */
  readonly t: Float64Array;
  /** channel -> values (NaN for a bad cell), in the output unit and sign convention. */
  readonly channels: ReadonlyMap<string, Float64Array>;
  readonly map: readonly MapEntry[];
  /** Median time step (s), steps longer than 1.5 of it (gaps), and bad cells in mapped columns. */
  readonly dtMedian: number;
  readonly gaps: number;
  readonly badCells: number;
  /** All steps within 1e-6 of the median. */
  readonly evenlySpaced: boolean;
}

/**
 * Applies a map to columns of data (the parsed file or a scenario's measured.data). The time must
 * be finite and increase on every row: a row where it does not is refused, naming it (with its
 * file line when `lines` is given).
 */
export function applyMap(
  file: string, columnNames: readonly string[], data: readonly ArrayLike<number>[], map: readonly MapEntry[],
  lines?: ArrayLike<number>,
): RecordResult<MappedRecord> {
  const problems = checkMap(map, columnNames);
  if (problems.length > 0) return { ok: false, message: `${safeText(file)}: ${problems.join('; ')}` };
  const col = (name: string) => data[columnNames.indexOf(name)];
  const timeEntry = map.find((e) => e.channel === 'time')!;
  const raw = col(timeEntry.column);
  const n = raw.length;
  const ft = UNIT_FACTORS.time[timeEntry.unit];
  const t = new Float64Array(n);
  const rowText = (r: number) => (lines ? `line ${lines[r]} (row ${r + 1})` : `row ${r + 1}`);
  for (let r = 0; r < n; r++) {
    const v = raw[r];
    if (typeof v !== 'number' || !Number.isFinite(v)) return { ok: false, message: `${safeText(file)}: ${rowText(r)}, column '${safeText(timeEntry.column)}': the time is not a number` };
    t[r] = v * ft;
    if (r > 0 && !(t[r] > t[r - 1])) {
      return { ok: false, message: `${safeText(file)}: ${rowText(r)}, column '${safeText(timeEntry.column)}': the time ${raw[r]} ${timeEntry.unit} does not increase (the row before: ${raw[r - 1]} ${timeEntry.unit}); time must increase on every row` };
    }
  }
  if (n < 2) return { ok: false, message: `${safeText(file)}: ${n} row${n === 1 ? '' : 's'}; a record needs at least 2` };
  const channels = new Map<string, Float64Array>();
  let bad = 0;
  for (const e of map) {
    if (e.channel === 'time') continue;
    const q = quantityOf(e.channel)!;
    const f = UNIT_FACTORS[q][e.unit] * (e.flip ? -1 : 1);
    const src = col(e.column);
    const out = new Float64Array(n);
    for (let r = 0; r < n; r++) {
      const v = src[r];
      if (typeof v === 'number' && Number.isFinite(v)) out[r] = v * f;
      else { out[r] = NaN; bad++; }
    }
    channels.set(e.channel, out);
  }
  const steps = new Float64Array(n - 1);
  for (let r = 1; r < n; r++) steps[r - 1] = t[r] - t[r - 1];
  const sorted = Float64Array.from(steps).sort();
  const m = sorted.length >> 1;
  const dt = sorted.length % 2 ? sorted[m] : 0.5 * (sorted[m - 1] + sorted[m]);
  let gaps = 0, even = true;
  for (const s of steps) {
    if (s > 1.5 * dt) gaps++;
    if (Math.abs(s - dt) > 1e-6 * dt) even = false;
  }
  return { ok: true, value: { file, t, channels, map: map.map((e) => ({ ...e })), dtMedian: dt, gaps, badCells: bad, evenlySpaced: even } };
}

// ------------------------------------------------------------------------------------------------
// The map from a command line, and guessed from a header.

/**
 * One `--map CHANNEL=COLUMN[:UNIT][:flip]`. The unit may be left out when the header gives it
 * (`Roll [deg]`, an OpenFAST units line). Column names may hold ':' (the unit and flip are read
 * from the end).
 */
export function parseMapArgument(text: string, columns: readonly RecordColumn[]): RecordResult<MapEntry> {
  const eq = text.indexOf('=');
  if (eq <= 0) return { ok: false, message: `--map needs CHANNEL=COLUMN[:UNIT][:flip], got '${safeText(text)}'` };
  const channel = text.slice(0, eq).trim();
  let rest = text.slice(eq + 1);
  let flip = false;
  let unit: string | null = null;
  if (/:flip$/i.test(rest)) { flip = true; rest = rest.slice(0, -5); }
  const c = rest.lastIndexOf(':');
  if (c > 0 && !columns.some((col) => col.name === rest) && normaliseUnit(rest.slice(c + 1)) !== null) {
    unit = normaliseUnit(rest.slice(c + 1));
    rest = rest.slice(0, c);
  } else if (c > 0 && !columns.some((col) => col.name === rest) && columns.some((col) => col.name === rest.slice(0, c))) {
    return { ok: false, message: `--map ${safeText(text)}: unknown unit '${safeText(rest.slice(c + 1))}' (s, ms, m, cm, mm, deg, rad, N, kN)` };
  }
  const column = columns.find((col) => col.name === rest);
  if (!column) {
    return { ok: false, message: `--map ${safeText(text)}: no column '${safeText(rest)}' in the record (columns: ${columns.slice(0, 12).map((x) => `'${safeText(x.name, 30)}'`).join(', ')}${columns.length > 12 ? ', ...' : ''})` };
  }
  if (quantityOf(channel) === null) return { ok: false, message: `--map ${safeText(text)}: unknown channel '${safeText(channel)}' (${FIXED_CHANNELS.join(', ')}, tension:<line name>)` };
  const u = unit ?? column.unit;
  if (u === null) return { ok: false, message: `--map ${safeText(text)}: the header gives no unit for '${safeText(column.name)}': add it, e.g. ${safeText(channel)}=${safeText(column.name)}:${outputUnitOf(channel)}` };
  return { ok: true, value: { channel, column: column.name, unit: u, flip } };
}

/** Lower-case letters and digits of a name without its unit. */
function bare(name: string): string {
  return name.replace(/[[(][^\])]*[\])]\s*$/, '').replace(/_(kN|N|deg|rad|mm|cm|ms|m|s)$/, '').toLowerCase().replace(/[^a-z0-9]/g, '');
}

const NAME_GUESSES: readonly [string, RegExp][] = [
  ['time', /^(t|time|times|timestamp|ts)$/],
  ['surge', /^(surge|x|ptfmsurge|posx)$/],
  ['sway', /^(sway|y|ptfmsway|posy)$/],
  ['heave', /^(heave|z|ptfmheave|posz)$/],
  ['roll', /^(roll|phi|ptfmroll|rollangle)$/],
  ['pitch', /^(pitch|theta|ptfmpitch|pitchangle)$/],
  ['yaw', /^(yaw|psi|ptfmyaw|heading)$/],
  ['eta', /^(eta|zeta|wave|waveelev|wave1elev|waveelevation|waveelevm|elevation|wavelevel|waveheight)$/],
];

export interface GuessedMap {
  readonly map: MapEntry[];
  /** What was assumed (units taken as SI, flips from the OpenFAST conventions). */
  readonly notes: string[];
}

/**
 * A first map from the header: names (time, roll, PtfmRoll, roll_deg, Roll [deg], eta, Wave1Elev,
 * tension/FairTen columns ...) and their units. OpenFAST platform motions are in a frame with y to
 * port and z up: PtfmSway, PtfmHeave, PtfmPitch and PtfmYaw are flipped (notes say so). A column
 * without a unit gets the channel's output unit, said in the notes. The page shows it as an editable
 * table; the CLI uses it when no --map is given.
 */
export function guessMap(columns: readonly RecordColumn[], format: RecordFormat, lineNames: readonly string[] = []): GuessedMap {
  const map: MapEntry[] = [];
  const notes: string[] = [];
  const taken = new Set<string>();
  let tensions = 0;
  for (const col of columns) {
    const b = bare(col.name);
    let channel: string | null = null;
    for (const [ch, re] of NAME_GUESSES) if (!taken.has(ch) && re.test(b)) { channel = ch; break; }
    if (!channel && /(tension|fairten|ten\d|^t\d+$)/.test(b)) {
      // Seakeep's own column (bow_starboard_tension_kN): the line whose stem it is; else by number, else in order.
      const stem = /^(.+)_tension(_kN|_N)?$/.exec(col.name)?.[1];
      const stems = lineChannelStems(lineNames);
      const byStem = stem !== undefined ? stems.indexOf(stem) : -1;
      const k = /(\d+)/.exec(b);
      const index = byStem >= 0 ? byStem : k ? Number(k[1]) - 1 : tensions;
      const name = byStem < 0 && stem !== undefined && lineNames.length === 0 ? stem.replace(/_/g, ' ') : (lineNames[index] ?? `line ${index + 1}`);
      if (!taken.has(`tension:${name}`)) channel = `tension:${name}`;
      tensions++;
    }
    if (!channel) continue;
    taken.add(channel);
    const q = quantityOf(channel)!;
    let unit = col.unit;
    if (unit === null || !Object.hasOwn(UNIT_FACTORS[q], unit)) {
      unit = outputUnitOf(channel);
      notes.push(`${col.name}: no ${q} unit in the header, taken as ${unit}`);
    }
    const openfastFlip = format === 'openfast' && /^ptfm(sway|heave|pitch|yaw)$/.test(b);
    if (openfastFlip) notes.push(`${col.name}: flipped (OpenFAST's platform frame has y to port and z up)`);
    map.push({ channel, column: col.name, unit, flip: openfastFlip });
  }
  return { map, notes };
}

/** The unit text of a column for messages ('' when unknown). */
export function unitText(col: RecordColumn): string {
  return col.unit ?? unitOfName(col.name) ?? '';
}
