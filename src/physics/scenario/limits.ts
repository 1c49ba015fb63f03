/**
 * Every input and work limit of Seakeep, in one place. Every entrance (CLI file and stdin, --set,
 * page upload, share link, localStorage, worker messages) refuses with these limits and these
 * messages; docs/robustness.md's table is checked against LIMITS by a test. Pure (ES library
 * only). Nothing here throws on any input.
 *
 * A complete scenario is about 3 kB of JSON; one with 64 explicit mooring lines about 15 kB.
 */
import type { ValidationIssue } from './paramSpec.ts';
import { isPlainObject } from './validate.ts';
import { escapeControl } from '../output/text.ts';

/** Largest scenario text accepted from a file, stdin, localStorage or a text box (characters; bytes for a File or a stream). */
export const MAX_SCENARIO_TEXT_CHARS = 1_000_000;
/** Largest '#scenario=' payload (base64url characters), well below what browsers keep in a URL. */
export const MAX_URL_PAYLOAD_CHARS = 100_000;
/** Deepest nesting of arrays and objects accepted in scenario JSON (a real scenario needs 4). */
export const MAX_JSON_DEPTH = 32;
/** Explicit mooring lines (mooring.lines). */
export const MAX_MOORING_LINES = 64;
/** Bodies of a system (bodies). */
export const MAX_BODIES = 8;
/** Connections of a system (connections: hawsers, fenders, dynamic lines). */
export const MAX_CONNECTIONS = 64;
/** Segments of one dynamic line. */
export const MAX_LINE_SEGMENTS = 200;
/** Scenario events (a scheduled list of changes); reserved for the `events` list. */
export const MAX_EVENTS = 1000;
/** Elements of any one JSON array in a scenario (the largest legitimate ones are the lists above). */
export const MAX_ARRAY_ITEMS = 1000;
/** Characters of any one JSON string or object key in a scenario. */
export const MAX_STRING_CHARS = 2000;
/** Characters of one CLI argument (a --set path=value, a file name). */
export const MAX_ARGUMENT_CHARS = 4096;
/** Shown part of a path, a name or a value echoed in a message. */
export const MAX_ECHO_CHARS = 80;
/** Estimated wall time per simulated second beyond which a scenario is refused at validation (s). */
export const MAX_WALL_PER_SIM_SECOND_S = 10;
/** Estimated wall time of a whole CLI run beyond which it needs --allow-long (s). */
export const CLI_WORK_BUDGET_S = 600;
/** CLI output caps, raised with --max-rows and --max-bytes. */
export const CLI_MAX_ROWS = 10_000_000;
export const CLI_MAX_BYTES = 2_000_000_000;
/** The page's CSV export (built in memory) refuses beyond this estimated size (bytes). */
export const EXPORT_MAX_BYTES = 200_000_000;
/** The page's record of rows is held below this many bytes (the oldest rows are dropped beyond). */
export const RECORD_MAX_BYTES = 100_000_000;
/** The page's record also keeps at most this many rows. */
export const RECORD_MAX_ROWS = 200_000;
/** Integrator steps between two looks at the clock in the worker and in the CLI. */
export const STEPS_PER_CLOCK_CHECK = 8;
/** Largest hydrodynamic database file (bytes), checked from its size before it is read or parsed. */
export const MAX_HYDRO_FILE_BYTES = 64 * 1024 * 1024;
/**
 * What a hydrodynamic file may declare, checked from its headers before anything is unpacked or
 * allocated (a compressed file can declare far more than it holds): frequencies, headings, DOFs,
 * and the bytes of all its variables once unpacked (no more than the largest file uncompressed).
 */
export const MAX_HYDRO_FREQUENCIES = 1000;
export const MAX_HYDRO_HEADINGS = 360;
export const MAX_HYDRO_DOFS = 60;
export const MAX_HYDRO_UNPACKED_BYTES = 64 * 1024 * 1024;
/** Largest measured-record file (a delimited table or an OpenFAST .out), checked from its size before it is read (bytes). */
export const MAX_RECORD_FILE_BYTES = 32 * 1024 * 1024;
/** Rows of a measured record (a file, or a scenario's `measured.data`). */
export const MAX_RECORD_ROWS = 50_000;
/** Columns of a measured-record file (an OpenFAST .out has many channels). */
export const MAX_RECORD_FILE_COLUMNS = 1000;
/** Columns a scenario's `measured` record keeps (the mapped ones: time, six motions, eta, line tensions). */
export const MAX_RECORD_COLUMNS = 24;
/** Values of a scenario's `measured.data` altogether. */
export const MAX_RECORD_CELLS = 400_000;

/** The table of docs/robustness.md (a test checks that the page lists exactly these). */
export const LIMITS: readonly { readonly name: string; readonly value: number; readonly unit: string; readonly what: string }[] = [
  { name: 'MAX_SCENARIO_TEXT_CHARS', value: MAX_SCENARIO_TEXT_CHARS, unit: 'characters (bytes for a file or stream)', what: 'scenario text: CLI file and stdin, upload, localStorage, decoded link; at most limit + 1 bytes are read' },
  { name: 'MAX_URL_PAYLOAD_CHARS', value: MAX_URL_PAYLOAD_CHARS, unit: 'base64url characters', what: '`#scenario=` payload, checked before decoding' },
  { name: 'MAX_JSON_DEPTH', value: MAX_JSON_DEPTH, unit: 'levels', what: 'nesting of arrays and objects, checked before parsing (text) or before validation (worker messages)' },
  { name: 'MAX_MOORING_LINES', value: MAX_MOORING_LINES, unit: 'lines', what: '`mooring.lines`' },
  { name: 'MAX_BODIES', value: MAX_BODIES, unit: 'bodies', what: '`bodies` (docs/bodies.md)' },
  { name: 'MAX_CONNECTIONS', value: MAX_CONNECTIONS, unit: 'connections', what: '`connections` (hawsers, fenders, dynamic lines)' },
  { name: 'MAX_LINE_SEGMENTS', value: MAX_LINE_SEGMENTS, unit: 'segments', what: 'one dynamic line (`mooring.segments`, `mooring.lines[i].segments`, `connections[i].segments`); a line whose stable step would fall below 1e-4 s is refused too' },
  { name: 'MAX_EVENTS', value: MAX_EVENTS, unit: 'entries', what: 'a scenario `events` list' },
  { name: 'MAX_ARRAY_ITEMS', value: MAX_ARRAY_ITEMS, unit: 'elements', what: 'any one JSON array of a scenario' },
  { name: 'MAX_STRING_CHARS', value: MAX_STRING_CHARS, unit: 'characters', what: 'any one JSON string or key of a scenario' },
  { name: 'MAX_ARGUMENT_CHARS', value: MAX_ARGUMENT_CHARS, unit: 'characters', what: 'one CLI argument (`--set path=value`, a file name)' },
  { name: 'MAX_ECHO_CHARS', value: MAX_ECHO_CHARS, unit: 'characters', what: 'a path, name or value echoed in a message (longer ones are cut, control characters escaped)' },
  { name: 'MAX_WALL_PER_SIM_SECOND_S', value: MAX_WALL_PER_SIM_SECOND_S, unit: 's', what: 'estimated wall time per simulated second (`estimateWork`); beyond it validation refuses the scenario' },
  { name: 'CLI_WORK_BUDGET_S', value: CLI_WORK_BUDGET_S, unit: 's', what: 'estimated wall time of a CLI run; beyond it the CLI needs `--allow-long`' },
  { name: 'CLI_MAX_ROWS', value: CLI_MAX_ROWS, unit: 'rows', what: 'CLI output rows, computed before the run (`--max-rows` raises it)' },
  { name: 'CLI_MAX_BYTES', value: CLI_MAX_BYTES, unit: 'bytes', what: 'CLI output size, estimated before the run and counted while writing (`--max-bytes` raises it)' },
  { name: 'EXPORT_MAX_BYTES', value: EXPORT_MAX_BYTES, unit: 'bytes', what: 'the page\'s *Export CSV (as CLI)*, estimated before the run' },
  { name: 'RECORD_MAX_BYTES', value: RECORD_MAX_BYTES, unit: 'bytes', what: 'the page\'s row record (oldest rows dropped beyond, with a notice)' },
  { name: 'RECORD_MAX_ROWS', value: RECORD_MAX_ROWS, unit: 'rows', what: 'the page\'s row record' },
  { name: 'MAX_HYDRO_FILE_BYTES', value: MAX_HYDRO_FILE_BYTES, unit: 'bytes', what: 'one hydrodynamic database file (`--hydro`, `hydro-info`, *Upload hydrodynamic database*), from its size before reading or parsing (docs/hydrodynamics.md)' },
  { name: 'MAX_HYDRO_FREQUENCIES', value: MAX_HYDRO_FREQUENCIES, unit: 'frequencies', what: 'declared in a hydrodynamic file (its `omega` dimension, WAMIT periods), checked before unpacking' },
  { name: 'MAX_HYDRO_HEADINGS', value: MAX_HYDRO_HEADINGS, unit: 'headings', what: 'declared in a hydrodynamic file (`wave_direction`, WAMIT BETA)' },
  { name: 'MAX_HYDRO_DOFS', value: MAX_HYDRO_DOFS, unit: 'DOFs', what: 'declared in a hydrodynamic file (`influenced_dof`, `radiating_dof`, WAMIT mode indices)' },
  { name: 'MAX_HYDRO_UNPACKED_BYTES', value: MAX_HYDRO_UNPACKED_BYTES, unit: 'bytes', what: 'all the variables of a hydrodynamic file once unpacked (decompressed), from the declared shapes before any is read; each compressed chunk is inflated at most to its declared size' },
  { name: 'MAX_RECORD_FILE_BYTES', value: MAX_RECORD_FILE_BYTES, unit: 'bytes', what: 'one measured-record file (`calibrate`/`compare --measured`, the page\'s *Load record file*), from its size before reading (docs/twin.md)' },
  { name: 'MAX_RECORD_ROWS', value: MAX_RECORD_ROWS, unit: 'rows', what: 'a measured record: the file\'s data rows, and each column of a scenario\'s `measured.data`' },
  { name: 'MAX_RECORD_FILE_COLUMNS', value: MAX_RECORD_FILE_COLUMNS, unit: 'columns', what: 'columns of a measured-record file' },
  { name: 'MAX_RECORD_COLUMNS', value: MAX_RECORD_COLUMNS, unit: 'columns', what: 'columns a scenario\'s `measured` record keeps (`measured.columns`, `measured.data`, `measured.map`)' },
  { name: 'MAX_RECORD_CELLS', value: MAX_RECORD_CELLS, unit: 'values', what: 'all values of a scenario\'s `measured.data` (the whole scenario stays within `MAX_SCENARIO_TEXT_CHARS`; a link within `MAX_URL_PAYLOAD_CHARS`)' },
  { name: 'STEPS_PER_CLOCK_CHECK', value: STEPS_PER_CLOCK_CHECK, unit: 'steps', what: 'integrator steps between looks at the clock (worker pause/stop, CLI `--max-wall`, signals)' },
];

export type InputSource = 'file' | 'url' | 'storage' | 'text' | 'stdin' | 'message';

const SOURCE_WORDS: Record<InputSource, string> = {
  file: 'a scenario file',
  url: 'a scenario link',
  storage: 'a stored scenario',
  text: 'scenario text',
  stdin: 'the scenario on stdin',
  message: 'a scenario message',
};

/** The size limit for a source (characters of text; the base64url payload for 'url'). */
export function sizeLimitFor(source: InputSource): number {
  return source === 'url' ? MAX_URL_PAYLOAD_CHARS : MAX_SCENARIO_TEXT_CHARS;
}

/**
 * Checks a length (characters, or a size in bytes) against the limit of its source.
 * Returns null when it fits, else one issue with a message naming the limit.
 */
export function checkInputSize(length: number, source: InputSource = 'file', name?: string): ValidationIssue | null {
  const limit = sizeLimitFor(source);
  if (Number.isFinite(length) && length >= 0 && length <= limit) return null;
  const what = name ? `${safeText(name)} (${SOURCE_WORDS[source]})` : SOURCE_WORDS[source];
  const over = length === limit + 1 ? `more than ${sizeText(limit)}` : sizeText(length);
  return {
    path: '(scenario)',
    message: `${what} is ${over}, beyond the ${sizeText(limit)} limit; a complete scenario is about 3 kB`,
  };
}

export type ParseTextResult =
  | { readonly ok: true; readonly value: Record<string, unknown> }
  | { readonly ok: false; readonly issues: ValidationIssue[] };

export interface ParseTextOptions {
  /** Where the text came from (chooses the size limit and the wording); default 'file'. */
  readonly source?: InputSource;
  /** A file name for the messages. */
  readonly name?: string;
}

/**
 * Safely turns scenario text into a JSON object, ready for validate()/prepareScenario():
 * refuses non-text, text over the size limit, nesting deeper than MAX_JSON_DEPTH, arrays,
 * strings or keys over their limits, duplicate keys (naming the path), invalid JSON (with the
 * parser's position) and JSON that is not an object. One BOM rule for every entrance: a leading
 * byte-order mark is ignored. Never throws. It does not validate the scenario's fields.
 */
export function parseScenarioText(text: unknown, options: ParseTextOptions = {}): ParseTextResult {
  const source = options.source ?? 'file';
  const what = options.name ? safeText(options.name) : SOURCE_WORDS[source];
  const fail = (message: string, path = '(scenario)'): ParseTextResult => ({ ok: false, issues: [{ path, message }] });
  if (typeof text !== 'string') return fail(`${what} must be text, got ${text === null ? 'null' : typeof text}`);
  // For a URL the limit applies to the encoded payload, checked by the caller with checkInputSize;
  // the decoded text is held to the general limit.
  const size = checkInputSize(text.length, source === 'url' ? 'text' : source, options.name);
  if (size) return { ok: false, issues: [size] };
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  if (body.trim() === '') return fail(`${what} is empty: expected a JSON object such as {"vessel": {"fullness": 0.6}}`);
  const structure = scanJsonText(body);
  if (structure) return fail(`${what}: ${structure.message}`, structure.path);
  let parsed: unknown;
  try {
    parsed = JSON.parse(body);
  } catch (e) {
    const detail = e instanceof Error ? e.message : String(e);
    return fail(`${what} is not valid JSON: ${safeText(detail, 200)}`);
  }
  if (!isPlainObject(parsed)) {
    const got = parsed === null ? 'null' : Array.isArray(parsed) ? 'an array' : typeof parsed;
    return fail(`${what} must hold a JSON object (a scenario), got ${got}`);
  }
  return { ok: true, value: parsed };
}

/** The deepest nesting of '[' and '{' outside strings (an upper bound for malformed text). Linear. */
export function jsonDepth(text: string): number {
  let depth = 0, max = 0, inString = false;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (inString) {
      if (c === 0x5c) i++;
      else if (c === 0x22) inString = false;
    } else if (c === 0x22) inString = true;
    else if (c === 0x5b || c === 0x7b) { if (++depth > max) max = depth; }
    else if (c === 0x5d || c === 0x7d) depth = Math.max(0, depth - 1);
  }
  return max;
}

interface Frame { readonly isObject: boolean; readonly path: string; keys: Set<string> | null; count: number; pendingKey: string | null }

/**
 * One linear pass over JSON text (no recursion, never throws): the first structural problem,
 * with the path where it is (`mooring.lines[3].name`), or null. Checks depth, array lengths,
 * string and key lengths and duplicate keys; the grammar itself is left to JSON.parse.
 */
export function scanJsonText(text: string): ValidationIssue | null {
  const stack: Frame[] = [];
  let expectKey = false;
  const here = (): string => {
    const top = stack[stack.length - 1];
    if (!top) return '(scenario)';
    if (top.isObject) return top.pendingKey !== null ? join(top.path, top.pendingKey) : top.path || '(scenario)';
    return `${top.path}[${top.count}]`;
  };
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c === 0x22) {
      const start = i;
      for (i++; i < text.length; i++) {
        const d = text.charCodeAt(i);
        if (d === 0x5c) i++;
        else if (d === 0x22) break;
      }
      const length = i - start - 1;
      const top = stack[stack.length - 1];
      if (top && top.isObject && expectKey) {
        let key: string;
        try { key = JSON.parse(text.slice(start, i + 1)) as string; } catch { return null; } // left to JSON.parse
        if (key.length > MAX_STRING_CHARS) return { path: top.path || '(scenario)', message: `a key of ${key.length} characters in ${top.path || 'the scenario'}, beyond the ${MAX_STRING_CHARS}-character limit` };
        if (top.keys!.has(key)) return { path: join(top.path, key), message: `duplicate key '${safeText(key)}' in ${top.path || 'the scenario'}: each field may be given once` };
        top.keys!.add(key);
        top.pendingKey = key;
        expectKey = false;
      } else if (length > MAX_STRING_CHARS) {
        return { path: here(), message: `a text of ${length} characters at ${here()}, beyond the ${MAX_STRING_CHARS}-character limit` };
      }
    } else if (c === 0x7b || c === 0x5b) {
      if (stack.length >= MAX_JSON_DEPTH) {
        return { path: here(), message: `nests arrays and objects more than ${MAX_JSON_DEPTH} deep (at ${here()}), beyond the limit of ${MAX_JSON_DEPTH}` };
      }
      const path = here();
      stack.push({ isObject: c === 0x7b, path: path === '(scenario)' ? '' : path, keys: c === 0x7b ? new Set() : null, count: 0, pendingKey: null });
      expectKey = c === 0x7b;
    } else if (c === 0x7d || c === 0x5d) {
      stack.pop();
      expectKey = false;
    } else if (c === 0x2c) {
      const top = stack[stack.length - 1];
      if (top && !top.isObject) {
        top.count++;
        const limit = arrayLimitFor(top.path);
        if (top.count + 1 > limit) return { path: top.path, message: `${top.path} has more than ${limit} entries, beyond the limit of ${limit}` };
      } else if (top) { top.pendingKey = null; expectKey = true; }
    }
  }
  return null;
}

/** Values checkScenarioValue visits at most: a full measured record and the rest of a scenario. */
const MAX_SCENARIO_VALUES = MAX_RECORD_CELLS + 200_000;

/** The length limit of the array at a path. */
export function arrayLimitFor(path: string): number {
  if (path === 'mooring.lines') return MAX_MOORING_LINES;
  if (path === 'bodies') return MAX_BODIES;
  if (path === 'connections') return MAX_CONNECTIONS;
  if (path === 'events') return MAX_EVENTS;
  if (path === 'measured.columns' || path === 'measured.data' || path === 'measured.map') return MAX_RECORD_COLUMNS;
  if (/^measured\.data\[\d+\]$/.test(path)) return MAX_RECORD_ROWS;
  return MAX_ARRAY_ITEMS;
}

/**
 * The same structural limits for a value that arrives already parsed (a worker message, a
 * deep-cloned panel scenario): depth, array lengths, string and key lengths. Iterative; stops at
 * the first problem. Never throws (a cyclic value is reported as too deep).
 */
export function checkScenarioValue(value: unknown): ValidationIssue | null {
  const stack: { v: unknown; path: string; depth: number }[] = [{ v: value, path: '', depth: 0 }];
  let visited = 0;
  while (stack.length > 0) {
    const { v, path, depth } = stack.pop()!;
    const at = path || '(scenario)';
    if (++visited > MAX_SCENARIO_VALUES) return { path: '(scenario)', message: `the scenario holds more than ${MAX_SCENARIO_VALUES} values, beyond any scenario the limits allow` };
    if (typeof v === 'string') {
      if (v.length > MAX_STRING_CHARS) return { path: at, message: `a text of ${v.length} characters at ${at}, beyond the ${MAX_STRING_CHARS}-character limit` };
      continue;
    }
    if (typeof v !== 'object' || v === null) continue;
    if (depth >= MAX_JSON_DEPTH) return { path: at, message: `nests arrays and objects more than ${MAX_JSON_DEPTH} deep (at ${at}), beyond the limit of ${MAX_JSON_DEPTH}` };
    if (Array.isArray(v)) {
      const limit = arrayLimitFor(path);
      if (v.length > limit) return { path: at, message: `${at} has ${v.length} entries, beyond the limit of ${limit}` };
      for (let i = v.length - 1; i >= 0; i--) stack.push({ v: v[i], path: `${path}[${i}]`, depth: depth + 1 });
    } else {
      const keys = Object.keys(v);
      for (let i = keys.length - 1; i >= 0; i--) {
        const k = keys[i];
        if (k.length > MAX_STRING_CHARS) return { path: at, message: `a key of ${k.length} characters in ${at}, beyond the ${MAX_STRING_CHARS}-character limit` };
        stack.push({ v: (v as Record<string, unknown>)[k], path: join(path, k), depth: depth + 1 });
      }
    }
  }
  return null;
}

// ------------------------------------------------------------------------------------------------
// Work

/** What the cost of a run depends on. */
export interface WorkShape {
  /** Mooring lines solved at every right-hand side (catenary lines). */
  readonly lines: number;
  /** Floating bodies (each has its own equations and sea loads; 1 when absent). */
  readonly bodies?: number;
  /** Dynamic lines and the internal nodes of all of them (their states, evaluated at every right-hand side). */
  readonly dynamicLines?: number;
  readonly dynamicNodes?: number;
  /** The smallest stable step of the dynamic lines (s; Infinity when none): it holds the integrator's step. */
  readonly lineStep_s?: number;
  /** Hawsers and fenders. */
  readonly connections?: number;
  /** Wave components summed at every right-hand side and row. */
  readonly components: number;
  readonly maxStep_s: number;
  readonly outputInterval_s: number;
  /** Columns of a row. */
  readonly channels: number;
  /**
   * Seas alive at once (1 without live sea changes; up to MAX_SEA_LAYERS while timed changes
   * cross-fade): each costs its components at every right-hand side and row.
   */
  readonly seaLayers?: number;
  /** Timed changes (events): each rebuilds the model once when validated and once when applied. */
  readonly events?: number;
}

/**
 * Cost coefficients (microseconds, measured on the shared 2-core development machine, rounded
 * up): one right-hand side, per line and per wave component; one output row likewise.
 */
const RHS_US = { base: 2, perLine: 4, perComponent: 0.15, perNode: 0.15, perConnection: 0.2 } as const;
const ROW_US = { base: 5, perLine: 4, perComponent: 0.2, perChannel: 0.3 } as const;
/** One timed change: validating it builds the changed model, applying it builds it again (microseconds). */
const EVENT_US = { base: 6000, perLine: 300, perComponent: 20 } as const;
/** Right-hand sides per Dormand-Prince step (FSAL: 6 new stages). */
const RHS_PER_STEP = 6;
/** Steps per simulated second when the step size is not the limit (typical of the presets, rounded up). */
const TYPICAL_STEPS_PER_S = 20;

export interface WorkEstimate {
  readonly stepsPerSimSecond: number;
  readonly rowsPerSimSecond: number;
  /** Estimated wall seconds per simulated second (a lower bound for stiff problems). */
  readonly wallPerSimSecond: number;
  /** Which of the two dominates: the integrator steps or the output rows. */
  readonly dominant: 'steps' | 'rows';
  /** One-off wall seconds of the timed changes (validated and applied), not per simulated second. */
  readonly eventsWall_s: number;
}

/**
 * The stable step (s) of a dynamic line of n segments, length L, stiffness EA and mass w per
 * metre: 2.8 / omega, omega = 2 (n/L) sqrt(EA/w) its highest axial mode (a little below DOPRI5's
 * 3.3 for a critically damped mode, so that an estimate does not promise more than the run takes).
 */
export function lineStepEstimate(segments: number, length: number, ea: number, massPerLength: number): number {
  return 2.8 / (2 * (segments / length) * Math.sqrt(ea / massPerLength));
}

/** Cost of a scenario per simulated second (lines x steps x components, dynamic nodes, bodies, and rows). */
export function estimateWork(w: WorkShape): WorkEstimate {
  const steps = Math.max(1 / w.maxStep_s, 1 / (w.lineStep_s ?? Infinity), TYPICAL_STEPS_PER_S);
  const rows = 1 / w.outputInterval_s;
  // Components summed at every right-hand side and row, in every sea alive at once (at every body).
  const summed = w.components * Math.max(1, w.seaLayers ?? 1);
  const bodies = w.bodies ?? 1;
  const stepUs = steps * RHS_PER_STEP * (RHS_US.base * bodies + RHS_US.perLine * w.lines + RHS_US.perComponent * summed * bodies
    + RHS_US.perNode * (w.dynamicNodes ?? 0) + RHS_US.perConnection * (w.connections ?? 0));
  const rowUs = rows * (ROW_US.base + ROW_US.perLine * w.lines + ROW_US.perComponent * summed + ROW_US.perChannel * w.channels);
  const eventsWall_s = 2 * (w.events ?? 0) * (EVENT_US.base + EVENT_US.perLine * w.lines + EVENT_US.perComponent * w.components) * 1e-6;
  return { stepsPerSimSecond: steps, rowsPerSimSecond: rows, wallPerSimSecond: (stepUs + rowUs) * 1e-6, dominant: stepUs >= rowUs ? 'steps' : 'rows', eventsWall_s };
}

/** Validation's refusal of a scenario too heavy to run near real time, naming the field that drives it. */
export function checkWork(w: WorkShape): ValidationIssue | null {
  const e = estimateWork(w);
  if (e.wallPerSimSecond <= MAX_WALL_PER_SIM_SECOND_S) return null;
  const lineBound = (w.lineStep_s ?? Infinity) < w.maxStep_s && e.dominant === 'steps';
  if (!lineBound && !w.dynamicLines && (w.bodies ?? 1) <= 1 && !w.connections) {
    const path = e.dominant === 'steps' ? 'solver.max_step_s' : 'simulation.output_interval_s';
    const value = e.dominant === 'steps' ? w.maxStep_s : w.outputInterval_s;
    return {
      path,
      message: `${path} = ${value} s with ${w.lines} mooring lines and ${w.components} wave components${(w.seaLayers ?? 1) > 1 ? ` in up to ${w.seaLayers} seas alive at once (timed sea changes cross-fading)` : ''} would cost about ${e.wallPerSimSecond.toFixed(0)} s of wall time per simulated second (${Math.round(e.stepsPerSimSecond)} steps and ${Math.round(e.rowsPerSimSecond)} rows per simulated second), beyond the ${MAX_WALL_PER_SIM_SECOND_S} s limit: raise ${path}, or use fewer lines or components`,
    };
  }
  const path = lineBound ? 'mooring.segments' : e.dominant === 'steps' ? 'solver.max_step_s' : 'simulation.output_interval_s';
  const value = lineBound ? `dynamic lines (${w.dynamicNodes} nodes) hold the step at ${(w.lineStep_s as number).toExponential(2)} s` : `${path} = ${e.dominant === 'steps' ? w.maxStep_s : w.outputInterval_s} s`;
  const what = [`${w.lines} catenary lines`, `${w.dynamicLines ?? 0} dynamic lines`, `${w.connections ?? 0} hawsers and fenders`, `${w.bodies ?? 1} bodies`, `${w.components} wave components`].join(', ');
  return {
    path,
    message: `${value} with ${what}${(w.seaLayers ?? 1) > 1 ? ` in up to ${w.seaLayers} seas alive at once (timed sea changes cross-fading)` : ''} would cost about ${e.wallPerSimSecond.toFixed(0)} s of wall time per simulated second (${Math.round(e.stepsPerSimSecond)} steps and ${Math.round(e.rowsPerSimSecond)} rows per simulated second), beyond the ${MAX_WALL_PER_SIM_SECOND_S} s limit: ${lineBound ? 'use fewer segments (a shorter segment needs a smaller step) or fewer dynamic lines' : `raise ${path}`}, or use fewer lines, bodies or components`,
  };
}

/**
 * Rows and bytes of a CSV run to `duration`, before it starts (an upper estimate of the bytes):
 * the preamble as it will be written (its `# scenario:` line alone is ~17 kB with 64 lines), the
 * rows, and 4 kB of trailing comments.
 */
export function estimateOutput(duration: number, outputInterval: number, channels: number, preambleBytes = 0): { rows: number; bytes: number } {
  const rows = Math.floor(duration / outputInterval + 1e-9) + 1;
  // Shortest round-trip numbers: at most 24 characters and a separator.
  return { rows, bytes: preambleBytes + rows * channels * 25 + 4096 };
}

// ------------------------------------------------------------------------------------------------
// Text

/**
 * Text safe to echo in a message, a CSV comment or a terminal: control characters (C0, DEL, C1,
 * line and paragraph separators) shown as escapes (\n, \x1b, \u2028), cut to `max` characters.
 */
export function safeText(s: string, max = MAX_ECHO_CHARS): string {
  const cut = s.length > max ? `${s.slice(0, max)}... (${s.length} characters)` : s;
  return escapeControl(cut);
}

export { escapeControl } from '../output/text.ts';

export function sizeText(n: number): string {
  if (!Number.isFinite(n) || n < 0) return `an unknown size (${String(n)})`;
  if (n >= 1e9) return `${(n / 1e9).toFixed(1)} GB`;
  if (n >= 1e6) return `${(n / 1e6).toFixed(n >= 1e7 ? 0 : 1)} MB`;
  if (n >= 1e3) return `${(n / 1e3).toFixed(n >= 1e4 ? 0 : 1)} kB`;
  return `${n} bytes`;
}

function join(prefix: string, key: string): string {
  return prefix ? `${prefix}.${key}` : key;
}

/** The limits table of docs/robustness.md (between its `limits-table` markers; a test checks it). */
export function limitsMarkdown(): string {
  const rows = LIMITS.map((l) => `| \`${l.name}\` | ${l.value.toLocaleString('en-US')} ${l.unit} | ${l.what} |`);
  return ['| limit | value | where |', '|---|---|---|', ...rows].join('\n');
}
