/**
 * One entry point from scenario JSON to CSV, used by the CLI and by the browser's export, so a
 * scenario gives byte-identical CSV in both.
 */
import { buildSimulation, type BuildOptions, type BuiltSimulation } from '../scenario/build.ts';
import type { ValidationIssue } from '../scenario/paramSpec.ts';
import { SECTION_BUILDERS, csvScenarioJson, findParam, validate, validateSteps } from '../scenario/sections.ts';
import { eventsOf } from '../scenario/events.ts';
import { LiveSchedule } from '../scenario/live.ts';
import { CsvRowBytes, csvPreamble, csvRow, csvTrailer } from '../output/csv.ts';
import { scenarioToJson } from '../scenario/validate.ts';
import { STEPS_PER_CLOCK_CHECK } from '../scenario/limits.ts';

export interface Prepared {
  readonly built: BuiltSimulation;
  /** The run's timed changes: the scenario's events, and the live edits the browser adds. */
  readonly schedule: LiveSchedule;
  /** The complete scenario (defaults filled), as JSON. */
  readonly scenarioJson: Record<string, unknown>;
  /** The scenario as the CSV's `# scenario:` line carries it (sections.ts csvScenarioJson). */
  readonly csvScenarioJson: Record<string, unknown>;
}

export type PrepareResult = { ok: true; value: Prepared } | { ok: false; issues: ValidationIssue[] };

/**
 * Validates and builds a scenario; every problem is returned, nothing throws. `options.hydro` is
 * an imported HydroDatabase (the --hydro file, the page's upload): the run uses the BEM model with
 * it, and the vessel is the file's body where the file gives mass, inertia and stiffness.
 */
export function prepareScenario(input: unknown, options: BuildOptions = {}): PrepareResult {
  return prepareValidated(validate(input), options);
}

/**
 * prepareScenario in steps: yields the index of each event whose changed state is being checked
 * (validateSteps), so that the CLI honours SIGINT/SIGTERM while a scenario with many events is
 * prepared (1,000 of them took 19 s); the same result.
 */
export function* prepareScenarioSteps(input: unknown, options: BuildOptions = {}): Generator<number, PrepareResult> {
  const valid = yield* validateSteps(input);
  return prepareValidated(valid, options);
}

/** The build of a scenario validated already (the page's worker validates in steps between its ticks: worker/scenarioCheck.ts). */
export function prepareValidated(valid: ReturnType<typeof validate>, options: BuildOptions): PrepareResult {
  if (!valid.ok) return { ok: false, issues: valid.issues };
  const built = buildSimulation(valid.scenario, SECTION_BUILDERS, options);
  if (!built.ok) return { ok: false, issues: built.issues };
  const events = eventsOf(valid.scenario.freeform);
  const schedule = new LiveSchedule(valid.scenario, SECTION_BUILDERS, findParam, built.value.equilibrium, events, options.hydro ?? null);
  // Installed when there is a change to make (the plain stepping loop stays as it was otherwise);
  // the worker installs it with the first live edit (addChange).
  if (events.length > 0) built.value.simulation.scheduleChanges(schedule);
  return { ok: true, value: { built: built.value, schedule, scenarioJson: scenarioToJson(valid.scenario), csvScenarioJson: csvScenarioJson(valid.scenario) } };
}

/**
 * Where a run's rows go to be written as CSV text elsewhere (the CLI's CSV thread, cli/csvThread.ts):
 * the same text as CsvRowBytes makes. push must not allocate; drain waits until every row pushed is
 * written and returns the bytes written. With one, the run does not look at maxBytes per row: the
 * caller guarantees the largest possible text is within it.
 */
export interface RowSink {
  push(row: Float64Array): void;
  drain(): number;
}

/** How a CSV run may end early, and its caps. */
export interface CsvRunOptions {
  /** Simulated end time (the scenario's when omitted). */
  readonly duration?: number;
  /** Looked at every STEPS_PER_CLOCK_CHECK steps: a reason ('interrupted') stops the run there. */
  readonly shouldStop?: () => string | null;
  /** Stop (reason 'output cap of N bytes reached') before writing more than this. */
  readonly maxBytes?: number;
  /** Called every STEPS_PER_CLOCK_CHECK steps with the simulated time reached (progress lines; throttle it). */
  readonly onProgress?: (t: number, end: number) => void;
  /**
   * Where the rows go as ASCII bytes (the same characters as through `write`; a view of a reused
   * buffer, valid during the call): the CLI writes them to its file descriptor as they are, with
   * no string per number. Without it rows go through `write` as text, String(v) per number (the
   * page's export: in Chromium String(v) is as fast, `npx tsx bench/csvFormat.ts --chromium`).
   */
  readonly writeRows?: (bytes: Uint8Array) => void;
  /**
   * Looks at the clock (shouldStop, onProgress) per yield of the generator (default 1). The CLI
   * yields every CLI_LOOKS_PER_YIELD looks: a yield (and its driver's look at the event loop)
   * allocates, a look does not, so its run allocates nothing per step.
   */
  readonly looksPerYield?: number;
  /** Rows as doubles to a RowSink that writes their text (instead of writeRows or write). */
  readonly rowSink?: RowSink;
}

/** The CLI's looks per yield: 32 looks of STEPS_PER_CLOCK_CHECK (8) steps, about 1 ms of a moored run. */
export const CLI_LOOKS_PER_YIELD = 32;

export interface CsvRunResult {
  /** The integration failure, if any (rows before it are written). */
  readonly failure: string | null;
  /** Why the run stopped early (a limit, a signal), if it did; the trailer says so. */
  readonly stopped: string | null;
  readonly rows: number;
  /** Characters written (the CSV is ASCII but for scenario strings). */
  readonly bytes: number;
  /** Time of the last row written (-Infinity when none). */
  readonly lastRowTime: number;
}

/**
 * A CSV run as a generator: it looks at shouldStop and onProgress every STEPS_PER_CLOCK_CHECK
 * steps and yields (the simulated time) every looksPerYield looks (default 1) so
 * that a driver can give an event loop a turn (signals) or look at a clock; its steps and rows
 * are exactly those of one advance call. A run stopped early ends with a trailer saying so:
 * `# interrupted at t = 12.35 s: 248 rows written; the run to 60 s is not complete`.
 */
export function* csvRunSteps(prepared: Prepared, command: string, write: (chunk: string) => void, options: CsvRunOptions = {}): Generator<number, CsvRunResult> {
  const { built, csvScenarioJson: scenarioJson } = prepared;
  const sim = built.simulation;
  const end = options.duration ?? built.duration;
  const maxBytes = options.maxBytes ?? Infinity;
  let bytes = 0, rows = 0, stopped: string | null = null;
  // The last row's time in an array: a double stored in a variable the row closure shares is a
  // new heap number per row.
  const lastRow = Float64Array.of(-Infinity);
  const put = (text: string) => { if (text) { bytes += text.length; write(text); } };
  // The cap counts the preamble too: a cap below it writes nothing at all.
  const preamble = csvPreamble({ command, scenario: scenarioJson, derived: built.derived }, sim.channels);
  if (preamble.length > maxBytes) {
    return { failure: null, stopped: `output cap of ${maxBytes} bytes reached`, rows: 0, bytes: 0, lastRowTime: -Infinity };
  }
  put(preamble);
  let buffer = '';
  const flushEvery = 256;
  let pending = 0;
  const writeRows = options.writeRows;
  const rowSink = options.rowSink ?? null;
  const rowBytes = writeRows && rowSink === null ? new CsvRowBytes() : null;
  const flush = () => {
    if (rowSink !== null) {
      bytes += rowSink.drain();
    } else if (rowBytes !== null && writeRows) {
      if (rowBytes.length > 0) { bytes += rowBytes.length; writeRows(rowBytes.view()); }
      rowBytes.clear();
    } else put(buffer);
    rows += pending; pending = 0; buffer = '';
  };
  const onRow = rowSink !== null
    ? (row: Float64Array) => {
      if (stopped !== null) return;
      rowSink.push(row);
      lastRow[0] = row[0];
      pending++;
    }
    : rowBytes !== null
    ? (row: Float64Array) => {
      if (stopped !== null) return;
      const n = rowBytes.append(row);
      if (bytes + rowBytes.length > maxBytes) { rowBytes.drop(n); stopped = `output cap of ${maxBytes} bytes reached`; return; }
      lastRow[0] = row[0];
      if (++pending % flushEvery === 0) flush();
    }
    : (row: Float64Array) => {
      if (stopped !== null) return;
      const line = csvRow(row);
      if (bytes + buffer.length + line.length > maxBytes) { stopped = `output cap of ${maxBytes} bytes reached`; return; }
      buffer += line;
      lastRow[0] = row[0];
      if (++pending % flushEvery === 0) flush();
    };
  const looksPerYield = Math.max(1, options.looksPerYield ?? 1);
  const { shouldStop, onProgress } = options;
  let looks = 0;
  // (sim.endReached after each slice, not sim.reached(end): a call per slice allocates.)
  while (stopped === null) {
    const ok = sim.advance(end, onRow, STEPS_PER_CLOCK_CHECK);
    if (!ok || sim.endReached) break;
    if (shouldStop) stopped ??= shouldStop();
    if (onProgress) onProgress(Math.min(sim.time, end), end);
    if (++looks === looksPerYield || stopped !== null) { looks = 0; yield sim.time; }
  }
  flush();
  const lastRowTime = lastRow[0];
  const failure = sim.failure ? sim.failure.message : null;
  put(csvTrailer(sim.warnings, sim.events, failure));
  if (stopped !== null) {
    put(`# ${stopped} at t = ${Number.isFinite(lastRowTime) ? lastRowTime : built.simulation.t0} s: ${rows} rows written; the run to ${end} s is not complete\n`);
  }
  return { failure, stopped, rows, bytes, lastRowTime };
}

/** Drives csvRunSteps to its end in one go (the worker's export, tests, scripts). */
export function runCsv(prepared: Prepared, command: string, write: (chunk: string) => void, options: CsvRunOptions = {}): CsvRunResult {
  const run = csvRunSteps(prepared, command, write, options);
  for (;;) {
    const r = run.next();
    if (r.done) return r.value;
  }
}

/**
 * Runs to `duration` (the scenario's when omitted), streaming CSV text through `write`.
 * Returns the failure message if the integration stopped early (rows before it are written).
 */
export function runToCsv(prepared: Prepared, command: string, write: (chunk: string) => void, duration?: number): string | null {
  return runCsv(prepared, command, write, { duration }).failure;
}

/** Adds a timed change to a prepared run (installing its schedule first): the worker's live edits. */
export function addChange(prepared: Prepared, t: number, set: Readonly<Record<string, unknown>>): ValidationIssue[] {
  const sim = prepared.built.simulation;
  if (sim.scheduledChanges === null) sim.scheduleChanges(prepared.schedule);
  return prepared.schedule.add(t, set);
}
