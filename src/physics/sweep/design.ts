/**
 * A sweep's specification and its designs (docs/sweeps.md): the varied fields, each a value list,
 * a range { from, to, step } or, in a Latin hypercube, { from, to }; a full-factorial product, a
 * Latin hypercube with a seed (the project's PRNG, so every machine draws the same cases), or an
 * explicit table; and seeds for irregular seas crossed with every case. The result is each case's
 * inputs (path -> value), in a fixed order. Pure: the CLI reads files and hashes the cases.
 */
import { safeText } from '../scenario/limits.ts';
import { Random } from '../math/random.ts';
import { EVENT_ACTIONS } from '../scenario/events.ts';
import { findParam } from '../scenario/sections.ts';
import type { ParamSpec, ValidationIssue } from '../scenario/paramSpec.ts';
import { describe, isPlainObject } from '../scenario/validate.ts';

export type Design = 'full-factorial' | 'latin-hypercube' | 'table';
export const DESIGNS: readonly Design[] = ['full-factorial', 'latin-hypercube', 'table'];

/** Most cases a plan may hold without --allow-large, and with it. */
export const SWEEP_MAX_CASES = 10_000;
export const SWEEP_HARD_MAX_CASES = 1_000_000;

export type InputValue = number | string | boolean | null;

/** A varied key: a scenario field, or a timed change '@T:path' (a live field set at T s). */
export interface VariedKey {
  readonly key: string;
  readonly path: string;
  /** The time of a timed change (s), or null for a scenario field. */
  readonly at_s: number | null;
  readonly param: ParamSpec;
}

/** One varied key's values: a list, or a continuous range (Latin hypercube only). */
type Factor = { key: VariedKey; values: InputValue[] } | { key: VariedKey; range: { from: number; to: number } };

export interface DesignResult {
  readonly keys: readonly string[];
  readonly cases: readonly Record<string, InputValue>[];
}

const SEED_PATH = 'sea.irregular.seed';

/** Parses a varied key ('sea.regular.amplitude_m', '@60:sea.regular.amplitude_m'); an issue names it. */
export function parseVariedKey(key: string, where = 'vary'): VariedKey | ValidationIssue {
  const m = /^@([0-9]+(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?):(.+)$/.exec(key);
  const path = m ? m[2] : key;
  const at_s = m ? Number(m[1]) : null;
  if (Object.hasOwn(EVENT_ACTIONS, path)) {
    return { path: `${where}.${key}`, message: `${where}: '${path}' is an event-only action (${EVENT_ACTIONS[path]}), not a field a case can vary` };
  }
  const param = findParam(path);
  if (!param) return { path: `${where}.${key}`, message: `${where}: unknown field '${safeText(path)}' (docs/scenario.md lists the fields; a timed change is '@T:path')` };
  if (at_s !== null && param.applies !== 'live') {
    return { path: `${where}.${key}`, message: `${where}: '${key}' is a timed change of ${path}, a reset-only field: it cannot change during a run (vary '${path}' itself to start each case with it)` };
  }
  return { key, path, at_s, param };
}

function isNumberArray(v: unknown): v is number[] {
  return Array.isArray(v) && v.every((x) => typeof x === 'number' && Number.isFinite(x));
}

/** The values of { from, to, step } (to included when it lands on the grid within 1e-9 of a step). */
function rangeValues(key: string, r: Record<string, unknown>, issues: ValidationIssue[], limit: number): number[] | null {
  const { from, to, step } = r;
  if (typeof from !== 'number' || typeof to !== 'number' || typeof step !== 'number' || ![from, to, step].every(Number.isFinite)) {
    issues.push({ path: `vary.${key}`, message: `vary.${key}: a range is { "from": number, "to": number, "step": number }, got from ${describe(from)}, to ${describe(to)}, step ${describe(step)}` });
    return null;
  }
  if (!(step > 0)) { issues.push({ path: `vary.${key}.step`, message: `vary.${key}: step must be > 0, got ${step}` }); return null; }
  if (to < from) { issues.push({ path: `vary.${key}`, message: `vary.${key}: the range from ${from} to ${to} is empty (to < from)` }); return null; }
  const n = Math.floor((to - from) / step + 1e-9) + 1;
  if (n > limit) { issues.push({ path: `vary.${key}`, message: `vary.${key}: the range from ${from} to ${to} by ${step} holds ${n} values, beyond the plan's limit of ${limit} cases` }); return null; }
  // Rounded to 12 significant digits, so 0.1 steps give 0.3 and not 0.30000000000000004.
  return Array.from({ length: n }, (_, i) => Number((from + i * step).toPrecision(12)));
}

function factorOf(key: VariedKey, spec: unknown, design: Design, issues: ValidationIssue[], limit: number): Factor | null {
  const k = key.key;
  if (Array.isArray(spec)) {
    if (spec.length === 0) { issues.push({ path: `vary.${k}`, message: `vary.${k}: the list of values is empty` }); return null; }
    if (spec.length > limit) { issues.push({ path: `vary.${k}`, message: `vary.${k}: ${spec.length} values, beyond the plan's limit of ${limit} cases` }); return null; }
    const bad = spec.find((v) => !(v === null || typeof v === 'number' || typeof v === 'string' || typeof v === 'boolean'));
    if (bad !== undefined) { issues.push({ path: `vary.${k}`, message: `vary.${k}: values must be numbers, text, true/false or null, got ${describe(bad)}` }); return null; }
    return { key, values: spec as InputValue[] };
  }
  if (isPlainObject(spec)) {
    const extra = Object.keys(spec).filter((x) => !['from', 'to', 'step'].includes(x));
    if (extra.length > 0) { issues.push({ path: `vary.${k}`, message: `vary.${k}: unknown key '${extra[0].slice(0, 40)}' (a range has from, to and step)` }); return null; }
    if (key.param.kind !== 'number') { issues.push({ path: `vary.${k}`, message: `vary.${k}: ${key.path} is not a number field: give a list of values` }); return null; }
    if (design === 'latin-hypercube' && spec.step === undefined) {
      const { from, to } = spec;
      if (typeof from !== 'number' || typeof to !== 'number' || !Number.isFinite(from) || !Number.isFinite(to)) {
        issues.push({ path: `vary.${k}`, message: `vary.${k}: a Latin-hypercube range is { "from": number, "to": number }, got from ${describe(from)}, to ${describe(to)}` });
        return null;
      }
      if (!(to > from)) { issues.push({ path: `vary.${k}`, message: `vary.${k}: the range from ${from} to ${to} is empty (to must be > from)` }); return null; }
      return { key, range: { from, to } };
    }
    const values = rangeValues(k, spec, issues, limit);
    return values ? { key, values } : null;
  }
  issues.push({ path: `vary.${k}`, message: `vary.${k}: give a list of values or a range { "from", "to", "step" }, got ${describe(spec)}` });
  return null;
}

/** A Fisher-Yates permutation of 0..n-1 from the generator. */
function permutation(n: number, rng: Random): number[] {
  const p = Array.from({ length: n }, (_, i) => i);
  for (let i = n - 1; i > 0; i--) {
    const j = Math.floor(rng.nextFloat() * (i + 1));
    const tmp = p[i]; p[i] = p[j]; p[j] = tmp;
  }
  return p;
}

function integerParam(p: ParamSpec): boolean {
  return p.kind === 'number' && p.integer === true;
}

/**
 * The cases of a specification's `vary`, `design`, `samples`, `seed`, `table` and `seeds`; every
 * problem is returned (the field and the value named). `limit`: most cases allowed.
 */
export function designCases(spec: Record<string, unknown>, limit: number): { ok: true; value: DesignResult } | { ok: false; issues: ValidationIssue[] } {
  const issues: ValidationIssue[] = [];
  const design = (spec.design ?? 'full-factorial') as Design;
  if (!DESIGNS.includes(design)) return { ok: false, issues: [{ path: 'design', message: `design must be one of ${DESIGNS.map((d) => `'${d}'`).join(', ')}, got ${describe(spec.design)}` }] };

  const factors: Factor[] = [];
  const keys: VariedKey[] = [];
  if (design === 'table') {
    if (spec.vary !== undefined) issues.push({ path: 'vary', message: "a 'table' design takes its values from table, not vary" });
  } else if (!isPlainObject(spec.vary) || Object.keys(spec.vary).length === 0) {
    issues.push({ path: 'vary', message: `vary must be an object of one or more "path": values (a list or a range), got ${describe(spec.vary)}` });
  } else {
    for (const [k, v] of Object.entries(spec.vary)) {
      const key = parseVariedKey(k);
      if ('message' in key) { issues.push(key); continue; }
      keys.push(key);
      const f = factorOf(key, v, design, issues, limit);
      if (f) factors.push(f);
    }
  }

  let cases: Record<string, InputValue>[] = [];
  if (design === 'table') {
    const table = spec.table;
    if (!isPlainObject(table) || !Array.isArray(table.columns) || !Array.isArray(table.rows)) {
      issues.push({ path: 'table', message: `table must be { "columns": ["path", ...], "rows": [[value, ...], ...] }, got ${describe(table)}` });
    } else {
      for (const c of table.columns) {
        if (typeof c !== 'string') { issues.push({ path: 'table.columns', message: `table.columns must be field paths (text), got ${describe(c)}` }); continue; }
        const key = parseVariedKey(c, 'table.columns');
        if ('message' in key) issues.push(key); else keys.push(key);
      }
      if (new Set(table.columns).size !== table.columns.length) issues.push({ path: 'table.columns', message: 'table.columns names a field more than once' });
      if (table.rows.length === 0) issues.push({ path: 'table.rows', message: 'table.rows is empty: a table design needs one row per case' });
      if (table.rows.length > limit) issues.push({ path: 'table.rows', message: `table.rows holds ${table.rows.length} cases, beyond the plan's limit of ${limit}` });
      if (issues.length === 0) {
        table.rows.forEach((row: unknown, i: number) => {
          if (!Array.isArray(row) || row.length !== keys.length) {
            issues.push({ path: `table.rows[${i}]`, message: `table.rows[${i}] must be a list of ${keys.length} values (one per column), got ${describe(row)}` });
            return;
          }
          const bad = row.find((v) => !(v === null || typeof v === 'number' || typeof v === 'string' || typeof v === 'boolean'));
          if (bad !== undefined) { issues.push({ path: `table.rows[${i}]`, message: `table.rows[${i}]: values must be numbers, text, true/false or null, got ${describe(bad)}` }); return; }
          cases.push(Object.fromEntries(keys.map((k, j) => [k.key, row[j] as InputValue])));
        });
      }
    }
  } else if (issues.length === 0 && design === 'full-factorial') {
    const ranges = factors.filter((f) => 'range' in f);
    if (ranges.length > 0) issues.push({ path: `vary.${ranges[0].key.key}`, message: `vary.${ranges[0].key.key}: a full-factorial range needs a step: { "from", "to", "step" }` });
    let total = 1;
    for (const f of factors) total *= (f as { values: InputValue[] }).values.length;
    if (total > limit) issues.push({ path: 'vary', message: `the full factorial holds ${total} cases, beyond the plan's limit of ${limit}` });
    if (issues.length === 0) {
      cases = [{}];
      // The first key varies slowest, the last fastest (nested loops in the order given).
      for (const f of factors) {
        const next: Record<string, InputValue>[] = [];
        for (const c of cases) for (const v of (f as { values: InputValue[] }).values) next.push({ ...c, [f.key.key]: v });
        cases = next;
      }
    }
  } else if (issues.length === 0) {
    const n = spec.samples, seed = spec.seed ?? 1;
    if (typeof n !== 'number' || !Number.isInteger(n) || n < 1) issues.push({ path: 'samples', message: `a Latin hypercube needs samples, a whole number >= 1, got ${describe(n)}` });
    else if (n > limit) issues.push({ path: 'samples', message: `samples = ${n}, beyond the plan's limit of ${limit} cases` });
    if (typeof seed !== 'number' || !Number.isInteger(seed) || seed < 0 || seed > 4294967295) issues.push({ path: 'seed', message: `seed must be a whole number in [0, 4294967295], got ${describe(seed)}` });
    if (issues.length === 0) {
      const count = n as number;
      const rng = new Random(seed as number);
      cases = Array.from({ length: count }, () => ({}));
      // One stratified column per factor: stratum perm[i] of n, a uniform point inside it.
      for (const f of factors) {
        const perm = permutation(count, rng);
        for (let i = 0; i < count; i++) {
          const u = (perm[i] + rng.nextFloat()) / count;
          if ('range' in f) {
            const v = f.range.from + (f.range.to - f.range.from) * u;
            cases[i][f.key.key] = integerParam(f.key.param) ? Math.round(v) : v;
          } else {
            cases[i][f.key.key] = f.values[Math.min(f.values.length - 1, Math.floor(u * f.values.length))];
          }
        }
      }
    }
  }

  // Seeds of irregular seas: each case once per seed.
  if (spec.seeds !== undefined && issues.length === 0) {
    let seeds: number[] | null = null;
    if (isNumberArray(spec.seeds)) seeds = spec.seeds;
    else if (isPlainObject(spec.seeds) && typeof spec.seeds.from === 'number' && typeof spec.seeds.count === 'number' && Number.isInteger(spec.seeds.count) && spec.seeds.count >= 1) {
      const { from, count } = spec.seeds as { from: number; count: number };
      seeds = Array.from({ length: Math.min(count, limit + 1) }, (_, i) => from + i);
    }
    if (seeds === null || seeds.length === 0) issues.push({ path: 'seeds', message: `seeds must be a list of whole numbers or { "from": N, "count": N >= 1 }, got ${describe(spec.seeds)}` });
    else if (keys.some((k) => k.path === SEED_PATH)) issues.push({ path: 'seeds', message: `seeds and a varied ${SEED_PATH} both set the sea's seed: give one` });
    else if (cases.length * seeds.length > limit) issues.push({ path: 'seeds', message: `${cases.length} cases x ${seeds.length} seeds = ${cases.length * seeds.length} cases, beyond the plan's limit of ${limit}` });
    else {
      const param = findParam(SEED_PATH)!;
      keys.push({ key: SEED_PATH, path: SEED_PATH, at_s: null, param });
      const withSeeds: Record<string, InputValue>[] = [];
      for (const c of cases) for (const s of seeds) withSeeds.push({ ...c, [SEED_PATH]: s });
      cases = withSeeds;
    }
  }
  if (issues.length > 0) return { ok: false, issues };
  return { ok: true, value: { keys: keys.map((k) => k.key), cases } };
}

/** JSON with every object's keys sorted (arrays keep their order): the text a case id hashes. */
export function canonicalJson(v: unknown): string {
  if (Array.isArray(v)) return `[${v.map(canonicalJson).join(',')}]`;
  if (isPlainObject(v)) return `{${Object.keys(v).sort().map((k) => `${JSON.stringify(k)}:${canonicalJson(v[k])}`).join(',')}}`;
  return JSON.stringify(v) ?? 'null';
}
