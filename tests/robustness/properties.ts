/**
 * The robustness properties, as plain functions that return null (the case passed) or the reason
 * it failed. The suite asserts them with fast-check at a small size; scripts/fuzz.ts counts
 * failures over a large sample. Every property: no exception escapes, no hang (runs are capped and
 * timed), no non-finite number in any output row, and every rejection names its field.
 */
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { main } from '../../src/cli/main.ts';
import { csvPreamble, csvRow, csvTrailer } from '../../src/physics/output/csv.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { parseScenarioText } from '../../src/physics/scenario/limits.ts';
import type { ValidationIssue } from '../../src/physics/scenario/paramSpec.ts';
import { ALL_PARAMS } from '../../src/physics/scenario/sections.ts';
import { scenarioFromHash } from '../../src/view/share.ts';

/** Counters a run accumulates (how many cases ran, were rejected, were slow ...). */
export interface FuzzStats {
  cases: number;
  rejected: number;
  ran: number;
  integrationFailures: number;
  slow: number;
  /** Issues whose message does not itself contain the path (the CLI and panel print `path: message`). */
  messagesWithoutPath: number;
  worstWallPerSimSecond: number;
  /** Which messages omit their path (path pattern and message start -> count). */
  unnamed: Map<string, number>;
}

export function newStats(): FuzzStats {
  return { cases: 0, rejected: 0, ran: 0, integrationFailures: 0, slow: 0, messagesWithoutPath: 0, worstWallPerSimSecond: 0, unnamed: new Map() };
}

/** Simulated time a fuzzed run is capped at, and the wall-time budget for it. */
export const RUN_CAP_S = 1;
export const WALL_BUDGET_MS = 3000;
const MAX_ROWS = 200;

const SPEC_PATHS = new Set(ALL_PARAMS.map((p) => p.path));
const SPEC_PREFIXES = new Set<string>();
for (const p of SPEC_PATHS) {
  const parts = p.split('.');
  for (let i = 1; i < parts.length; i++) SPEC_PREFIXES.add(parts.slice(0, i).join('.'));
}

/** Every dotted path present in an input (array entries as [i]), to bound how far back an issue may point. */
export function inputPaths(input: unknown, limit = 20_000): Set<string> {
  const out = new Set<string>();
  const stack: [unknown, string, number][] = [[input, '', 0]];
  while (stack.length > 0 && out.size < limit) {
    const [v, prefix, depth] = stack.pop()!;
    if (depth > 12 || typeof v !== 'object' || v === null) continue;
    if (Array.isArray(v)) {
      v.forEach((e, i) => { const p = `${prefix}[${i}]`; out.add(p); stack.push([e, p, depth + 1]); });
    } else {
      for (const k of Object.keys(v)) {
        const p = prefix ? `${prefix}.${k}` : k;
        out.add(p);
        stack.push([(v as Record<string, unknown>)[k], p, depth + 1]);
      }
    }
  }
  return out;
}

/** null, or why the issues fail to name real fields with a short, non-empty message. */
export function checkIssues(issues: readonly ValidationIssue[], input: unknown, stats?: FuzzStats): string | null {
  if (!Array.isArray(issues) || issues.length === 0) return 'rejected without any issue';
  const paths = inputPaths(input);
  for (const i of issues) {
    if (typeof i.path !== 'string' || (i.path === '' && !paths.has(''))) return `issue without a path: ${JSON.stringify(i).slice(0, 200)}`;
    if (typeof i.message !== 'string' || i.message.trim() === '') return `issue at ${i.path} without a message`;
    if (i.message.length > 1000) return `message at ${i.path.slice(0, 80)} is ${i.message.length} characters long (echoes the input?)`;
    // A missing required field of a mooring line is named under its line: its parent is in the input.
    const parent = i.path.replace(/\.[^.[\]]+$/, '');
    const known = i.path === '(scenario)' || SPEC_PATHS.has(i.path) || SPEC_PREFIXES.has(i.path) || paths.has(i.path) || i.path === 'mooring.lines'
      || (/^mooring\.lines\[\d+\]\.[a-zA-Z_]+$/.test(i.path) && paths.has(parent));
    if (!known) return `issue path '${i.path.slice(0, 80)}' is neither a field of the input nor of the spec (message: ${i.message.slice(0, 120)})`;
    if (stats && !i.message.includes(i.path.slice(0, 80))) {
      stats.messagesWithoutPath++;
      const key = `${i.path.replace(/\[\d+\]/g, '[]')}: ${i.message.slice(0, 50)}`;
      stats.unnamed.set(key, (stats.unnamed.get(key) ?? 0) + 1);
    }
  }
  return null;
}

function rowProblem(row: ArrayLike<number>, channels: readonly string[], t: string): string | null {
  for (let k = 0; k < row.length; k++) {
    if (!Number.isFinite(row[k])) return `non-finite ${channels[k]} = ${row[k]} in the row at t = ${t}`;
  }
  const text = csvRow(row).trimEnd().split(',');
  for (let k = 0; k < text.length; k++) if (!Number.isFinite(Number(text[k]))) return `CSV cell ${channels[k]} '${text[k]}' does not parse as a finite number`;
  return null;
}

/**
 * A scenario object: prepareScenario must not throw; a rejection must name its fields; a valid
 * scenario runs (capped at RUN_CAP_S simulated seconds, at most MAX_ROWS rows, WALL_BUDGET_MS of
 * wall time) with finite rows, and an integration failure keeps its rows and says when.
 */
export function checkScenario(input: unknown, stats: FuzzStats = newStats()): string | null {
  stats.cases++;
  let prepared;
  try { prepared = prepareScenario(input); } catch (e) { return `prepareScenario threw ${String(e).slice(0, 300)}`; }
  if (!prepared.ok) {
    stats.rejected++;
    return checkIssues(prepared.issues, input, stats);
  }
  stats.ran++;
  const { built, scenarioJson } = prepared.value;
  const sim = built.simulation;
  try {
    // The CSV preamble serialises the whole scenario: it must not throw on what validation let through.
    const pre = csvPreamble({ command: 'fuzz', scenario: scenarioJson, derived: built.derived }, sim.channels);
    if (!pre.endsWith('\n')) return 'preamble without a newline';
    for (const [k, v] of Object.entries(built.derived)) if (!Number.isFinite(v)) return `derived ${k} = ${v} is not finite`;
    const cap = Math.min(built.duration, RUN_CAP_S, MAX_ROWS * sim.outputInterval);
    const start = performance.now();
    let rows = 0, problem: string | null = null;
    const onRow = (row: Float64Array) => {
      rows++;
      if (row.length !== sim.channels.length) problem ??= `row of ${row.length} values for ${sim.channels.length} channels`;
      problem ??= rowProblem(row, sim.channels, String(row[0]));
    };
    const chunk = Math.max(cap / 20, sim.outputInterval);
    let t = 0, slow = false;
    do {
      t = Math.min(cap, t + chunk);
      sim.advance(t, onRow);
      if (problem) return problem;
      if (performance.now() - start > WALL_BUDGET_MS) { slow = true; break; }
    } while (t < cap - 1e-12 && !sim.failure);
    const wall = performance.now() - start;
    if (sim.time > 0) stats.worstWallPerSimSecond = Math.max(stats.worstWallPerSimSecond, wall / 1000 / sim.time);
    if (slow) stats.slow++;
    if (rows === 0) return 'no row was written (not even t = 0)';
    csvTrailer(sim.warnings, sim.events, sim.failure?.message ?? null);
    if (sim.failure) {
      stats.integrationFailures++;
      if (!/integration stopped at t = -?\d/.test(sim.failure.message)) return `integration failure without a time: ${sim.failure.message}`;
      if (!Number.isFinite(sim.failure.t)) return `integration failure at a non-finite time ${sim.failure.t}`;
    }
    return null;
  } catch (e) {
    return `running threw ${String(e).slice(0, 300)}`;
  }
}

export interface CliOutcome { code: number; out: string; err: string }

export function runCli(argv: readonly string[]): CliOutcome | { threw: unknown } {
  let out = '', err = '';
  try {
    const code = main(argv, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; } });
    return { code, out, err };
  } catch (e) {
    return { threw: e };
  }
}

/** Checks CSV text: a header, then rows of that many finite numbers. */
export function checkCsvText(text: string): string | null {
  const lines = text.split('\n').filter((l) => l !== '' && !l.startsWith('#'));
  if (lines.length === 0) return 'CSV without a header';
  const n = lines[0].split(',').length;
  for (let i = 1; i < lines.length; i++) {
    const cells = lines[i].split(',');
    if (cells.length !== n) return `CSV row ${i} has ${cells.length} cells for ${n} columns`;
    for (const c of cells) if (c === '' || !Number.isFinite(Number(c))) return `CSV row ${i} holds '${c.slice(0, 40)}', not a finite number`;
  }
  return null;
}

/**
 * The CLI in-process: main() never throws, exits 0, 2 or 3; CSV rows are finite; exit 2 prints
 * a message and each "invalid scenario" line names a field. Plain runs get '--duration 1'
 * appended (a later --duration wins) so a fuzzed case stays short.
 */
export function checkCli(argv: readonly string[], stats: FuzzStats = newStats()): string | null {
  stats.cases++;
  const isSub = argv[0] === 'line' || argv[0] === 'static';
  const full = isSub ? argv : [...argv, '--duration', '1'];
  const r = runCli(full);
  if ('threw' in r) return `main(${JSON.stringify(full).slice(0, 200)}) threw ${String(r.threw).slice(0, 300)}`;
  if (![0, 2, 3].includes(r.code)) return `exit code ${r.code}`;
  if (r.code === 2) {
    stats.rejected++;
    if (r.err.trim() === '') return 'exit 2 without a message';
    if (r.err.startsWith('invalid scenario:')) {
      for (const line of r.err.split('\n').slice(1).filter((l) => l.trim() !== '')) {
        if (!/^ {2}.*: \S/.test(line)) return `issue line without 'path: message': ${line.slice(0, 120)}`;
      }
    }
    // With only --set pairs, the first unknown field is the one refused, and it must be named.
    const pairs = argv.length % 2 === 0 && argv.every((a, i) => (i % 2 === 0 ? a === '--set' : a.indexOf('=') > 0));
    const unknown = pairs ? argv.find((a, i) => i % 2 === 1 && !SPEC_PATHS.has(a.slice(0, a.indexOf('=')))) : undefined;
    if (unknown && !r.err.includes(`'${unknown.slice(0, unknown.indexOf('='))}'`)) return `an unknown --set field is not named: ${r.err.slice(0, 200)}`;
    return null;
  }
  if (isSub) {
    if (r.out) { try { JSON.parse(r.out); } catch { return `subcommand output is not JSON: ${r.out.slice(0, 100)}`; } }
    if (/\bNaN\b|Infinity/.test(r.out)) return `subcommand output holds a non-finite number: ${r.out.slice(0, 200)}`;
    return null;
  }
  if (full.includes('--help') || full.includes('-h')) return null;
  stats.ran++;
  const bad = checkCsvText(r.out);
  if (bad) return bad;
  if (r.code === 3) {
    stats.integrationFailures++;
    if (!/integration stopped at t = /.test(r.err)) return `exit 3 without the failure time: ${r.err.slice(0, 200)}`;
    if (!r.out.includes('# failure: ')) return 'exit 3 without the failure line in the CSV';
  }
  return null;
}

let tmpDir: string | null = null;
function tmpFile(text: string): string {
  tmpDir ??= mkdtempSync(join(tmpdir(), 'seakeep-fuzz-'));
  const f = join(tmpDir, 'scenario.json');
  writeFileSync(f, text);
  return f;
}
export function cleanTmp(): void { if (tmpDir) { rmSync(tmpDir, { recursive: true, force: true }); tmpDir = null; } }

/**
 * An uploaded or pasted file's text: parseScenarioText never throws and accepts exactly the JSON
 * objects within the limits; what it accepts goes through checkScenario. With `viaCli`, the same
 * text is also written to a file and run by the CLI.
 */
export function checkText(text: string, stats: FuzzStats = newStats(), viaCli = false): string | null {
  let parsed;
  try { parsed = parseScenarioText(text, { name: 'upload.json' }); } catch (e) { return `parseScenarioText threw ${String(e).slice(0, 200)}`; }
  if (!parsed.ok) {
    stats.cases++;
    stats.rejected++;
    if (parsed.issues.length === 0 || parsed.issues.some((i) => !i.message || i.message.length > 1000)) return 'bad parse issue list';
    if (text.length <= 1000 && parsed.issues[0].message.includes('limit')) {
      // Only the size limit needs a big text; depth and array limits can be reached by small ones.
      if (!/nests|entries/.test(parsed.issues[0].message)) return `a small text refused for size: ${parsed.issues[0].message}`;
    }
  } else {
    const problem = checkScenario(parsed.value, stats);
    if (problem) return problem;
  }
  if (viaCli) return checkCli([tmpFile(text)], stats);
  return null;
}

/**
 * A location hash as the page would read it: the payload size is checked first, then decoded
 * (base64url, UTF-8), then parsed. Decoding errors are caught and must be Errors with a message;
 * what parses goes through checkScenario.
 */
export function checkHash(hash: string, stats: FuzzStats = newStats()): string | null {
  // The page's own reader: size before decoding, decoding, then the text limits; never throws.
  let read;
  try { read = scenarioFromHash(hash); } catch (e) { return `scenarioFromHash threw ${String(e).slice(0, 200)}`; }
  stats.cases++;
  if (read === null) return null;
  if (!read.ok) {
    stats.rejected++;
    return read.issues.length === 1 && read.issues[0].message && read.issues[0].message.length <= 1000 ? null : 'bad link refusal';
  }
  stats.cases--;
  return checkScenario(read.value, stats) ?? null;
}
