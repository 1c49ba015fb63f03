/**
 * `sweep plan SPEC.json --out cases.jsonl`: the specification's cases, each built from the base
 * scenario, its overrides and the case's inputs, validated like any scenario (the parameter
 * spec's own validation and cross-checks, timed changes included), and written one a line with
 * its id: the first 16 hex digits of the SHA-256 of the complete scenario's canonical JSON (keys
 * sorted, numbers in ECMAScript's shortest form), the same on every machine. The first line is
 * the plan: its hash (over the Seakeep version, the statistics settings and the ids in order),
 * the varied keys and the settings.
 */
import { createHash } from 'node:crypto';
import { StringDecoder } from 'node:string_decoder';
import { closeSync, openSync, readSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { presetScenario, PRESETS } from '../../physics/scenario/presets.ts';
import { findParam, validate, workShapeOf } from '../../physics/scenario/sections.ts';
import { scenarioToJson, setPath, isPlainObject, describe } from '../../physics/scenario/validate.ts';
import { estimateWork } from '../../physics/scenario/limits.ts';
import type { ValidationIssue } from '../../physics/scenario/paramSpec.ts';
import { SEAKEEP_VERSION } from '../../physics/output/csv.ts';
import { prepareScenario } from '../../physics/system/run.ts';
import {
  SWEEP_HARD_MAX_CASES, SWEEP_MAX_CASES, canonicalJson, designCases, parseVariedKey, type InputValue,
} from '../../physics/sweep/design.ts';
import { DEFAULT_MPM_DURATION_S } from '../../physics/sweep/statistics.ts';
import type { CaseSettings } from '../../physics/sweep/runCase.ts';
import { InputError, fsErrorText, readScenarioObject, type CliIo } from '../io.ts';

/** Largest specification or plan file read (bytes). */
export const MAX_SPEC_BYTES = 64 * 1024 * 1024;
export const MAX_PLAN_BYTES = 4 * 1024 * 1024 * 1024;

/** The type of a varied key's column: from its parameter's kind. */
export type InputType = 'number' | 'text' | 'boolean';

export interface PlanHeader {
  readonly kind: 'plan';
  readonly seakeep: string;
  readonly plan: string;
  readonly cases: number;
  readonly design: string;
  readonly varied: readonly { readonly key: string; readonly type: InputType }[];
  readonly statistics: CaseSettings;
  /** The first case's channels: the order of the table's statistics columns. */
  readonly channels: readonly string[];
  readonly spec: unknown;
}

export interface PlanCase {
  readonly kind: 'case';
  readonly plan: string;
  readonly index: number;
  readonly id: string;
  readonly inputs: Readonly<Record<string, InputValue>>;
  readonly scenario: Record<string, unknown>;
}

export interface Plan {
  readonly header: PlanHeader;
  readonly cases: readonly PlanCase[];
}

export function sha256Hex(text: string, digits = 16): string {
  return createHash('sha256').update(text, 'utf8').digest('hex').slice(0, digits);
}

/** A case's id: the hash of its complete scenario. */
export function caseId(scenario: unknown): string {
  return sha256Hex(canonicalJson(scenario));
}

export function planHash(statistics: CaseSettings, ids: readonly string[]): string {
  return sha256Hex(canonicalJson({ seakeep: SEAKEEP_VERSION, statistics, cases: ids }));
}

function inputType(key: string): InputType {
  const k = parseVariedKey(key);
  if ('message' in k) return 'number';
  return k.param.kind === 'number' ? 'number' : k.param.kind === 'enum' ? 'text' : 'boolean';
}

/** Reads a JSON file of at most `limit` bytes; InputError naming the file otherwise. */
export function readJsonFile(file: string, limit: number, what: string): unknown {
  let fd: number;
  try { fd = openSync(file, 'r'); } catch (e) { throw new InputError([{ path: what, message: fsErrorText('read', file, e) }]); }
  const chunks: Buffer[] = [];
  let total = 0;
  try {
    const buf = Buffer.alloc(1 << 20);
    for (;;) {
      const got = readSync(fd, buf, 0, buf.length, null);
      if (got === 0) break;
      total += got;
      if (total > limit) throw new InputError([{ path: what, message: `${file} is larger than ${limit} bytes, the limit of a ${what}` }]);
      chunks.push(Buffer.from(buf.subarray(0, got)));
    }
  } catch (e) {
    if (e instanceof InputError) throw e;
    throw new InputError([{ path: what, message: fsErrorText('read', file, e) }]);
  } finally { closeSync(fd); }
  try {
    return JSON.parse(Buffer.concat(chunks).toString('utf8'));
  } catch (e) {
    throw new InputError([{ path: what, message: `${file} is not JSON: ${(e as Error).message.slice(0, 200)}` }]);
  }
}

function inputsText(inputs: Readonly<Record<string, InputValue>>): string {
  return Object.entries(inputs).map(([k, v]) => `${k}=${JSON.stringify(v)}`).join(', ');
}

/** The case's scenario: the base, then its inputs (fields set, timed changes added as events in time order). */
function caseScenario(base: Record<string, unknown>, inputs: Readonly<Record<string, InputValue>>): Record<string, unknown> {
  const s = structuredClone(base);
  const timed: { t_s: number; set: Record<string, unknown> }[] = [];
  for (const [key, value] of Object.entries(inputs)) {
    const k = parseVariedKey(key);
    if ('message' in k) continue;
    if (k.at_s === null) setPath(s, k.path, value);
    else timed.push({ t_s: k.at_s, set: { [k.path]: value } });
  }
  if (timed.length > 0) {
    const events = Array.isArray(s.events) ? [...(s.events as { t_s: number }[])] : [];
    for (const e of timed) {
      let i = events.length;
      while (i > 0 && events[i - 1].t_s > e.t_s) i--;
      events.splice(i, 0, e);
    }
    s.events = events;
  }
  return s;
}

function statisticsSettings(spec: Record<string, unknown>, issues: ValidationIssue[]): CaseSettings {
  const st = spec.statistics ?? {};
  if (!isPlainObject(st)) { issues.push({ path: 'statistics', message: `statistics must be an object { "channels", "from_s", "mpm_duration_s" }, got ${describe(st)}` }); return { from_s: null, mpmDuration_s: DEFAULT_MPM_DURATION_S }; }
  for (const k of Object.keys(st)) if (!['channels', 'from_s', 'mpm_duration_s'].includes(k)) issues.push({ path: `statistics.${k}`, message: `statistics: unknown key '${k.slice(0, 40)}' (channels, from_s, mpm_duration_s)` });
  const from = st.from_s ?? null;
  if (from !== null && (typeof from !== 'number' || !Number.isFinite(from) || from < 0)) issues.push({ path: 'statistics.from_s', message: `statistics.from_s must be a time >= 0 s (or null: the sea's start-up ramp), got ${describe(from)}` });
  const mpm = st.mpm_duration_s ?? DEFAULT_MPM_DURATION_S;
  if (typeof mpm !== 'number' || !Number.isFinite(mpm) || mpm <= 0) issues.push({ path: 'statistics.mpm_duration_s', message: `statistics.mpm_duration_s must be a duration > 0 s, got ${describe(mpm)}` });
  const channels = st.channels;
  if (channels !== undefined && (!Array.isArray(channels) || channels.length === 0 || !channels.every((c) => typeof c === 'string'))) {
    issues.push({ path: 'statistics.channels', message: `statistics.channels must be a list of channel names (the CSV's columns, e.g. "z_m"), got ${describe(channels)}` });
  }
  return { from_s: from as number | null, mpmDuration_s: mpm as number, ...(Array.isArray(channels) ? { channels: channels as string[] } : {}) };
}

/** The base scenario of a specification: a preset, a file (relative to the specification) or an inline scenario, then `set`. */
function baseScenario(spec: Record<string, unknown>, specFile: string, io: CliIo, issues: ValidationIssue[]): Record<string, unknown> | null {
  const base = spec.base;
  if (!isPlainObject(base)) { issues.push({ path: 'base', message: `base must be an object { "preset" | "file" | "scenario", "set" }, got ${describe(base)}` }); return null; }
  for (const k of Object.keys(base)) if (!['preset', 'file', 'scenario', 'set'].includes(k)) issues.push({ path: `base.${k}`, message: `base: unknown key '${k.slice(0, 40)}' (preset, file, scenario, set)` });
  const given = ['preset', 'file', 'scenario'].filter((k) => base[k] !== undefined);
  if (given.length > 1) { issues.push({ path: 'base', message: `base: give one of preset, file or scenario, not ${given.join(' and ')}` }); return null; }
  let scenario: Record<string, unknown> = {};
  if (base.preset !== undefined) {
    const p = typeof base.preset === 'string' ? presetScenario(base.preset) : undefined;
    if (!p) { issues.push({ path: 'base.preset', message: `unknown preset ${describe(base.preset)}; presets: ${PRESETS.map((x) => x.name).join(', ')}` }); return null; }
    scenario = p;
  } else if (base.file !== undefined) {
    if (typeof base.file !== 'string') { issues.push({ path: 'base.file', message: `base.file must be a file name, got ${describe(base.file)}` }); return null; }
    scenario = readScenarioObject(resolve(dirname(specFile), base.file), io);
  } else if (base.scenario !== undefined) {
    if (!isPlainObject(base.scenario)) { issues.push({ path: 'base.scenario', message: `base.scenario must be a scenario object, got ${describe(base.scenario)}` }); return null; }
    scenario = structuredClone(base.scenario);
  }
  if (base.set !== undefined) {
    if (!isPlainObject(base.set)) { issues.push({ path: 'base.set', message: `base.set must be an object of "path": value, got ${describe(base.set)}` }); return null; }
    for (const [path, value] of Object.entries(base.set)) {
      if (!findParam(path)) { issues.push({ path: `base.set.${path}`, message: `base.set: unknown field '${path.slice(0, 80)}' (docs/scenario.md lists the fields)` }); continue; }
      setPath(scenario, path, value);
    }
  }
  return scenario;
}

/**
 * The plan of a specification (`specFile` resolves a base file's name); throws InputError with
 * every problem found. `allowLarge` lifts the case limit from SWEEP_MAX_CASES to SWEEP_HARD_MAX_CASES.
 */
export function makePlan(spec: unknown, specFile: string, io: CliIo, allowLarge = false): Plan & { estimatedCpuSeconds: number } {
  if (!isPlainObject(spec)) throw new InputError([{ path: '(specification)', message: `a sweep specification must be a JSON object, got ${describe(spec)}` }]);
  const issues: ValidationIssue[] = [];
  for (const k of Object.keys(spec)) {
    if (!['base', 'vary', 'design', 'samples', 'seed', 'table', 'seeds', 'statistics', 'name', 'description'].includes(k)) issues.push({ path: k, message: `unknown key '${k.slice(0, 40)}' in the specification (base, vary, design, samples, seed, table, seeds, statistics)` });
  }
  const base = baseScenario(spec, specFile, io, issues);
  const statistics = statisticsSettings(spec, issues);
  const limit = allowLarge ? SWEEP_HARD_MAX_CASES : SWEEP_MAX_CASES;
  const design = designCases(spec, limit);
  if (!design.ok) issues.push(...design.issues);
  if (design.ok && !allowLarge && design.value.cases.length > SWEEP_MAX_CASES) {
    issues.push({ path: 'vary', message: `the plan holds ${design.value.cases.length} cases, beyond the limit of ${SWEEP_MAX_CASES}: add --allow-large (up to ${SWEEP_HARD_MAX_CASES})` });
  }
  if (issues.length > 0 || base === null || !design.ok) throw new InputError(issues);

  const cases: { index: number; id: string; inputs: Record<string, InputValue>; scenario: Record<string, unknown> }[] = [];
  const byId = new Map<string, number>();
  let cpu = 0;
  const bad: ValidationIssue[] = [];
  design.value.cases.forEach((inputs, index) => {
    if (bad.length >= 20) return;
    const valid = validate(caseScenario(base, inputs));
    if (!valid.ok) {
      for (const i of valid.issues.slice(0, 3)) bad.push({ path: `case ${index}`, message: `case ${index} (${inputsText(inputs)}): ${i.path}: ${i.message}` });
      return;
    }
    const complete = scenarioToJson(valid.scenario);
    const id = caseId(complete);
    const same = byId.get(id);
    if (same !== undefined) { bad.push({ path: `case ${index}`, message: `case ${index} (${inputsText(inputs)}) is the same scenario as case ${same} (id ${id}): a plan runs each scenario once` }); return; }
    byId.set(id, index);
    const work = estimateWork(workShapeOf(valid.scenario.values, valid.scenario.freeform));
    cpu += work.wallPerSimSecond * (valid.scenario.values['simulation.duration_s'] as number);
    cases.push({ index, id, inputs, scenario: complete });
  });
  if (bad.length > 0) throw new InputError(bad);
  const first = prepareScenario(cases[0].scenario);
  const known = first.ok ? first.value.built.simulation.channels : [];
  if (statistics.channels) {
    // Channels named against the first case's columns.
    const all = new Set(known);
    const unknown = statistics.channels.filter((c) => !all.has(c));
    if (unknown.length > 0) throw new InputError([{ path: 'statistics.channels', message: `statistics.channels: unknown channel '${unknown[0].slice(0, 80)}' (the first case's channels: ${known.slice(1).join(', ')})` }]);
  }
  const plan = planHash(statistics, cases.map((c) => c.id));
  const header: PlanHeader = {
    kind: 'plan', seakeep: SEAKEEP_VERSION, plan, cases: cases.length, design: (spec.design as string | undefined) ?? 'full-factorial',
    varied: design.value.keys.map((key) => ({ key, type: inputType(key) })), statistics, channels: known, spec,
  };
  return { header, cases: cases.map((c) => ({ kind: 'case', plan, ...c })), estimatedCpuSeconds: cpu };
}

/** The plan as JSON lines: the header, then one case a line. */
export function planText(plan: Plan): string {
  return [plan.header, ...plan.cases].map((l) => JSON.stringify(l)).join('\n') + '\n';
}

/**
 * Reads and checks a plan file: the header first, every case of its plan, indices 0..n-1 in
 * order, and every id the hash of its scenario (an edited line is refused).
 */
export function readPlan(file: string): Plan {
  const data = readJsonLines(file);
  const issues: ValidationIssue[] = [];
  const [first, ...rest] = data;
  if (!isPlainObject(first) || first.kind !== 'plan' || typeof first.plan !== 'string') throw new InputError([{ path: file, message: `${file} is not a plan of sweep plan (its first line is not the plan's header)` }]);
  const header = first as unknown as PlanHeader;
  if (header.cases !== rest.length) issues.push({ path: file, message: `${file}: the header says ${header.cases} cases, the file holds ${rest.length} (a truncated or edited plan)` });
  rest.forEach((c, i) => {
    if (issues.length >= 10) return;
    const line = i + 2;
    if (!isPlainObject(c) || c.kind !== 'case' || c.plan !== header.plan || c.index !== i || typeof c.id !== 'string' || !isPlainObject(c.scenario)) {
      issues.push({ path: `${file}:${line}`, message: `${file} line ${line}: not case ${i} of plan ${header.plan}` });
      return;
    }
    if (caseId(c.scenario) !== c.id) issues.push({ path: `${file}:${line}`, message: `${file} line ${line}: case ${i}'s id ${c.id} is not the hash of its scenario (the line was edited): make the plan again with sweep plan` });
  });
  if (issues.length === 0 && planHash(header.statistics, rest.map((c) => (c as PlanCase).id)) !== header.plan) {
    issues.push({ path: file, message: `${file}: the plan's hash ${header.plan} does not match its cases and settings (an edited plan): make it again with sweep plan` });
  }
  if (issues.length > 0) throw new InputError(issues);
  return { header, cases: rest as unknown as PlanCase[] };
}

function readJsonLines(file: string): unknown[] {
  let fd: number;
  try { fd = openSync(file, 'r'); } catch (e) { throw new InputError([{ path: file, message: fsErrorText('read', file, e) }]); }
  const out: unknown[] = [];
  let carry = '';
  let lineNo = 0, total = 0;
  const push = (line: string) => {
    lineNo++;
    if (line.trim() === '') return;
    try { out.push(JSON.parse(line)); } catch { throw new InputError([{ path: `${file}:${lineNo}`, message: `${file} line ${lineNo} is not JSON` }]); }
  };
  try {
    const buf = Buffer.alloc(1 << 22);
    const decoder = new StringDecoder('utf8');
    for (;;) {
      const got = readSync(fd, buf, 0, buf.length, null);
      if (got === 0) break;
      total += got;
      if (total > MAX_PLAN_BYTES) throw new InputError([{ path: file, message: `${file} is larger than ${MAX_PLAN_BYTES} bytes, the limit of a plan` }]);
      const parts = (carry + decoder.write(buf.subarray(0, got))).split('\n');
      carry = parts.pop() ?? '';
      for (const p of parts) push(p);
    }
    push(carry);
  } catch (e) {
    if (e instanceof InputError) throw e;
    throw new InputError([{ path: file, message: fsErrorText('read', file, e) }]);
  } finally { closeSync(fd); }
  return out;
}
