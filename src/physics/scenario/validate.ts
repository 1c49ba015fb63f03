/**
 * Scenario validation driven by the parameter spec. Any JSON value goes in; out comes either a
 * complete scenario (defaults filled in) or every problem found, each naming its field, the value
 * given and the valid range. Nothing here throws on bad input.
 */
import type { NumberParam, ParamSpec, ValidationIssue } from './paramSpec.ts';

/** A validated scenario, flat: dotted path -> value (null for an optional number left out). */
export type ScenarioValues = Readonly<Record<string, number | string | boolean | null>>;

/**
 * A part of the scenario with its own parameters and cross-field checks (the core, the sea, the
 * mooring). `freeform` paths hold structured data that the section validates itself (e.g. an
 * explicit list of mooring lines).
 */
export interface ScenarioSection {
  readonly spec: readonly ParamSpec[];
  readonly freeform?: readonly string[];
  readonly crossCheck?: (values: ScenarioValues, freeform: Readonly<Record<string, unknown>>) => ValidationIssue[];
}

export interface ValidScenario {
  readonly values: ScenarioValues;
  /** Freeform parts as given (already checked by their section). */
  readonly freeform: Readonly<Record<string, unknown>>;
}

export type ValidationResult =
  | { readonly ok: true; readonly scenario: ValidScenario }
  | { readonly ok: false; readonly issues: ValidationIssue[] };

/** Top-level keys that describe a scenario without being parameters. */
const DESCRIPTIVE_KEYS = new Set(['name', 'description', 'seakeep_version']);
const MAX_DEPTH = 8;
const MAX_ISSUES = 50;

export function validateScenario(input: unknown, sections: readonly ScenarioSection[]): ValidationResult {
  const issues: ValidationIssue[] = [];
  const specByPath = new Map<string, ParamSpec>();
  const prefixes = new Set<string>();
  const freeformPaths = new Set<string>();
  for (const section of sections) {
    for (const p of section.spec) {
      specByPath.set(p.path, p);
      addPrefixes(prefixes, p.path);
    }
    for (const f of section.freeform ?? []) {
      freeformPaths.add(f);
      addPrefixes(prefixes, f);
    }
  }
  const raw: Record<string, unknown> = {};
  const freeform: Record<string, unknown> = {};
  if (!isPlainObject(input)) {
    return { ok: false, issues: [{ path: '(scenario)', message: `a scenario must be a JSON object, got ${describe(input)}` }] };
  }
  const walk = (obj: Record<string, unknown>, prefix: string, depth: number): void => {
    for (const key of Object.keys(obj)) {
      const path = prefix ? `${prefix}.${key}` : key;
      const value = obj[key];
      if (depth === 0 && DESCRIPTIVE_KEYS.has(key)) {
        if (typeof value !== 'string' || value.length > 2000) issues.push({ path, message: `'${path}' must be a string of at most 2000 characters, got ${describe(value)}` });
        continue;
      }
      if (specByPath.has(path)) { raw[path] = value; continue; }
      if (freeformPaths.has(path)) { freeform[path] = value; continue; }
      if (prefixes.has(path)) {
        if (isPlainObject(value) && depth < MAX_DEPTH) walk(value, path, depth + 1);
        else issues.push({ path, message: `'${path}' must be an object of settings, got ${describe(value)}` });
        continue;
      }
      issues.push({ path, message: `unknown field '${truncate(path, 80)}'${suggestion(path, specByPath)}` });
    }
  };
  walk(input, '', 0);

  const values: Record<string, number | string | boolean | null> = {};
  for (const [path, p] of specByPath) {
    const has = Object.prototype.hasOwnProperty.call(raw, path);
    const checked = checkValue(p, has ? raw[path] : undefined, has);
    if ('issue' in checked) issues.push(checked.issue);
    else values[path] = checked.value;
  }
  if (issues.length === 0) {
    for (const section of sections) {
      if (section.crossCheck) issues.push(...section.crossCheck(values, freeform));
    }
  }
  if (issues.length > 0) return { ok: false, issues: issues.slice(0, MAX_ISSUES) };
  return { ok: true, scenario: { values, freeform } };
}

type Checked = { value: number | string | boolean | null } | { issue: ValidationIssue };

/** Checks one value against its spec entry; a missing value takes the default. */
export function checkValue(p: ParamSpec, v: unknown, present: boolean): Checked {
  if (!present || v === undefined) {
    if (p.kind === 'number' && p.optional) return { value: null };
    return { value: p.default };
  }
  switch (p.kind) {
    case 'number': {
      if (v === null && p.optional) return { value: null };
      if (typeof v !== 'number' || !Number.isFinite(v)) {
        return { issue: { path: p.path, message: `${p.path} must be a finite number in ${rangeText(p)}, got ${describe(v)}` } };
      }
      if (p.integer && !Number.isInteger(v)) {
        return { issue: { path: p.path, message: `${p.path} must be a whole number in ${rangeText(p)}, got ${v}` } };
      }
      if (p.orZero && v === 0) return { value: 0 };
      const low = p.minExclusive ? v <= p.min : v < p.min;
      const high = p.maxExclusive ? v >= p.max : v > p.max;
      if (low || high) return { issue: { path: p.path, message: `${p.path} = ${v} ${p.unit === '-' ? '' : p.unit + ' '}is outside the valid range ${rangeText(p)}` } };
      return { value: v };
    }
    case 'enum':
      if (typeof v !== 'string' || !p.options.includes(v)) {
        return { issue: { path: p.path, message: `${p.path} must be one of ${p.options.map((o) => `'${o}'`).join(', ')}, got ${describe(v)}` } };
      }
      return { value: v };
    case 'boolean':
      if (typeof v !== 'boolean') return { issue: { path: p.path, message: `${p.path} must be true or false, got ${describe(v)}` } };
      return { value: v };
  }
}

/** The valid range of a number parameter as text, e.g. '(0, 400] m', '0 or [1, 3600] s'. */
export function rangeText(p: NumberParam): string {
  const unit = p.unit === '-' ? '' : ` ${p.unit}`;
  const opt = p.optional ? ' (or null to derive it)' : '';
  return `${p.orZero ? '0 or ' : ''}${p.minExclusive ? '(' : '['}${p.min}, ${p.max}${p.maxExclusive ? ')' : ']'}${unit}${opt}`;
}

/**
 * Parses a CLI or URL text value for a parameter ('--set vessel.fullness=0.6').
 * Numbers must be plain decimal text; 'null' clears an optional number.
 */
export function parseTextValue(p: ParamSpec, text: string): unknown {
  switch (p.kind) {
    case 'number': {
      if (p.optional && text === 'null') return null;
      return parseDecimal(text) ?? text;
    }
    case 'boolean':
      return text === 'true' ? true : text === 'false' ? false : text;
    case 'enum':
      return text;
  }
}

/**
 * The one number grammar of every text entrance (--set, CLI options): a plain decimal with an
 * optional exponent ('12', '-0.5', '.5', '8.56e8'); no hex, no commas, no 'Infinity'. Null when
 * the text is not one or the value is not finite.
 */
export function parseDecimal(text: string): number | null {
  const t = text.trim();
  if (t.length > 400 || !/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

/** Nested JSON object of a validated scenario (every field, defaults included), for files and URLs. */
export function scenarioToJson(s: ValidScenario): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  const put = (path: string, value: unknown) => {
    const parts = path.split('.');
    let node = out;
    for (let i = 0; i < parts.length - 1; i++) {
      node[parts[i]] ??= {};
      node = node[parts[i]] as Record<string, unknown>;
    }
    node[parts[parts.length - 1]] = value;
  };
  for (const [path, v] of Object.entries(s.values)) put(path, v);
  for (const [path, v] of Object.entries(s.freeform)) if (v !== undefined) put(path, v);
  return out;
}

/** The value at a dotted path of a nested scenario object (undefined when absent). */
export function getPath(obj: Record<string, unknown>, path: string): unknown {
  let node: unknown = obj;
  for (const k of path.split('.')) {
    if (typeof node !== 'object' || node === null) return undefined;
    node = (node as Record<string, unknown>)[k];
  }
  return node;
}

/** Sets a dotted path in a nested plain object (creating levels), for --set and panel edits. */
export function setPath(obj: Record<string, unknown>, path: string, value: unknown): void {
  const parts = path.split('.');
  let node: Record<string, unknown> = obj;
  for (let i = 0; i < parts.length - 1; i++) {
    const next = node[parts[i]];
    if (!isPlainObject(next)) node[parts[i]] = {};
    node = node[parts[i]] as Record<string, unknown>;
  }
  node[parts[parts.length - 1]] = value;
}

export function isPlainObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/** A short, safe description of any value for a message (never the whole of a huge input). */
export function describe(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return `an array of ${v.length}`;
  if (typeof v === 'string') return `the text "${truncate(v, 40)}"`;
  if (typeof v === 'number') return String(v);
  if (typeof v === 'object') return 'an object';
  return `${typeof v} ${truncate(String(v), 40)}`;
}

function truncate(s: string, n: number): string {
  return s.length > n ? `${s.slice(0, n)}...` : s;
}

function addPrefixes(set: Set<string>, path: string): void {
  const parts = path.split('.');
  for (let i = 1; i < parts.length; i++) set.add(parts.slice(0, i).join('.'));
}

function suggestion(path: string, specByPath: Map<string, ParamSpec>): string {
  const leaf = path.split('.').pop() ?? '';
  for (const known of specByPath.keys()) {
    if (known.endsWith(`.${leaf}`) && known !== path) return ` (did you mean '${known}'?)`;
  }
  return '';
}
