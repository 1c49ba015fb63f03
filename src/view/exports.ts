/**
 * The two CSV exports: the running scenario re-run exactly as the CLI does (in a worker of its
 * own), and the rows as played (live changes included), both in the CLI's CSV format.
 */
import { csvPreamble, csvRow, csvTrailer } from '../physics/output/csv.ts';
import type { ModelWarning, SimulationEvent } from '../physics/body/forceModel.ts';
import type { FromWorker, HydroUploadFile, LiveEvent, RunInfo, ToWorker } from '../worker/protocol.ts';
import type { Hud } from './hud.ts';
import { download } from './share.ts';
import type { RowStore } from './store.ts';
import { spawnSimWorker } from './spawnWorker.ts';
import { withRunDuration } from '../physics/scenario/events.ts';
import { csvScenarioOf } from '../physics/scenario/sections.ts';

export const SCENARIO_FILE = 'seakeep-scenario.json';
export const CSV_FILE = 'seakeep.csv';
export const RECORDED_CSV_FILE = 'seakeep-recorded.csv';

/**
 * The command to type for a CSV's `# command:` line ('simulate FILE --duration T'): npm passes
 * the options to the CLI only after `--` (`npm run simulate FILE --duration T` would give
 * --duration to npm itself).
 */
export function runnableCommand(command: string): string {
  const rest = command.startsWith('simulate') ? command.slice('simulate'.length).trimStart() : command;
  return `npm run simulate -- ${rest}`;
}

/**
 * The CLI command line that reproduces a browser export byte for byte; with an uploaded database,
 * `--hydro` names its files (comma-separated, as the CLI takes them) as they were picked.
 */
export function cliCommand(duration: number, hydroNames: readonly string[] = []): string {
  const hydro = hydroNames.length ? ` --hydro ${hydroNames.join(',')}` : '';
  return `simulate ${SCENARIO_FILE} --duration ${duration}${hydro}`;
}

/** The scenario a run started from, with its live changes merged into its events in time order: what the CLI replays. */
export function replayScenarioOf(base: Record<string, unknown>, liveEvents: readonly LiveEvent[]): Record<string, unknown> {
  const copy = JSON.parse(JSON.stringify(base)) as Record<string, unknown>;
  if (liveEvents.length === 0) return copy;
  const events = Array.isArray(copy.events) ? [...(copy.events as LiveEvent[])] : [];
  for (const e of liveEvents) {
    let i = events.length;
    while (i > 0 && events[i - 1].t_s > e.t_s) i--;
    events.splice(i, 0, e);
  }
  return { ...copy, events };
}

let exportId = 0;

/** Re-runs `scenario` in a separate worker exactly as the CLI does, to the played time (or its duration). */
export function exportCliCsv(scenario: Record<string, unknown>, rows: RowStore | null, displayT: number, hud: Hud, hydro: readonly HydroUploadFile[] | null = null): void {
  const sim = scenario.simulation as Record<string, unknown> | undefined;
  let duration = Number(sim?.duration_s);
  if (rows && rows.length > 1) {
    const i = rows.indexAtOrBefore(displayT);
    const t = i >= 0 ? rows.get(i, 0) : 0;
    if (t > 0) duration = t;
  }
  const command = cliCommand(duration, hydro ? hydro.map((f) => f.name) : []);
  const id = ++exportId;
  const w = spawnSimWorker();
  hud.toast(`Exporting: running the scenario to ${duration} s as "${command}"...`);
  w.onmessage = (e: MessageEvent<FromWorker>) => {
    const msg = e.data;
    if (msg.type === 'error') { w.terminate(); hud.banner(`Export failed: ${msg.message}`, 'refusal'); return; }
    if (msg.type !== 'csv' || msg.id !== id) return;
    w.terminate();
    if (!msg.text) { hud.banner(`Export failed: ${msg.failure}`, 'refusal'); return; }
    download(CSV_FILE, msg.text, 'text/csv');
    if (msg.failure) { hud.banner(`Exported ${CSV_FILE}, but the run did not finish: ${msg.failure}`, 'refusal'); return; }
    hud.success(`Exported ${CSV_FILE}: identical to "${runnableCommand(command)}" with ${SCENARIO_FILE} from Download scenario JSON${hydro ? ' and the uploaded database\'s files beside it' : ''}.`);
  };
  w.onerror = (e) => { e.preventDefault(); w.terminate(); hud.banner(`Export failed: ${e.message || 'the export worker stopped (out of memory?)'}`, 'refusal'); };
  w.onmessageerror = () => { w.terminate(); hud.banner('Export failed: the CSV could not be passed back to the page', 'refusal'); };
  if (hydro) w.postMessage({ type: 'hydro', id, files: hydro } satisfies ToWorker);
  const msg: ToWorker = { type: 'export', id, scenario, duration, command };
  w.postMessage(msg);
}

export interface Recording {
  readonly rows: RowStore;
  readonly info: RunInfo;
  /** The run's scenario with its live changes as events (what Download scenario JSON gives). */
  readonly scenario: Record<string, unknown>;
  /** The run's warnings: info.warnings (its build), then those raised while it ran. */
  readonly warnings: readonly ModelWarning[];
  readonly events: readonly SimulationEvent[];
  readonly failure: string | null;
}

/** The time of the last row played (0: none). */
function lastRowTime(r: Recording): number {
  return r.rows.length > 0 ? r.rows.lastTime() : 0;
}

/** The scenario of a run to the last row played, as the CLI's --duration makes it (events after it left out). */
export function recordedScenario(r: Recording): Record<string, unknown> {
  return withRunDuration(r.scenario, lastRowTime(r)).scenario;
}

/**
 * The rows as played, in the CLI's CSV format. `scenario` is the run's scenario with its live
 * changes as events, so the file is byte for byte what `npm run <command line in it>` writes
 * with that scenario saved as SCENARIO_FILE (unless the oldest rows were dropped: then it says so).
 * `buildWarnings` are those of a build of recordedScenario(r) (the sea's record-length warning
 * depends on the run's length; the worker answers 'run-warnings'): the trailer lists them, then
 * the warnings raised while the rows were played.
 */
export function recordedCsvParts(r: Recording, buildWarnings: readonly ModelWarning[] = r.info.warnings): string[] {
  const { rows, info } = r;
  const last = lastRowTime(r);
  const command = rows.dropped
    ? `seakeep browser recording (live changes included; the first ${rows.dropped} rows were dropped)`
    : cliCommand(last);
  const parts = [csvPreamble({ command, scenario: csvScenarioOf(recordedScenario(r)), derived: info.derived }, info.channels)];
  const buf = new Float64Array(rows.columns);
  for (let i = 0; i < rows.length; i++) parts.push(csvRow(rows.row(i, buf)));
  // The worker may have integrated a little past the last row played: its later events (and the
  // warnings they raised) are not in it.
  const events = r.events.filter((e) => e.t <= last + 1e-9);
  const key = (code: string, message: string) => `${code}\u0000${message}`;
  const late = new Set(r.events.filter((e) => e.t > last + 1e-9).map((e) => key(e.code, e.message)));
  const raised = r.warnings.slice(info.warnings.length).filter((w) => !late.has(key(w.code, w.message)));
  parts.push(csvTrailer([...buildWarnings, ...raised], events, r.failure));
  return parts;
}

/**
 * Export recorded CSV: asks a worker of its own for the build warnings of the recorded scenario
 * (with the uploaded database's files, if any), then downloads the file. Should that fail, the
 * file still comes, with the run's own warnings, and the banner says why.
 */
export function exportRecordedCsv(r: Recording, hud: Hud, hydro: readonly HydroUploadFile[] | null = null): void {
  const id = ++exportId;
  const w = spawnSimWorker();
  const done = (warnings: readonly ModelWarning[] | null, failure: string | null) => {
    w.terminate();
    download(RECORDED_CSV_FILE, recordedCsvParts(r, warnings ?? r.info.warnings), 'text/csv'); // parts: no single huge string
    if (failure) hud.banner(`Exported ${RECORDED_CSV_FILE} with the run's warnings: the scenario could not be built again for its trailer (${failure})`, 'refusal');
    else hud.success(`Exported ${RECORDED_CSV_FILE}: the rows as played, as "${runnableCommand(cliCommand(lastRowTime(r)))}" writes them with ${SCENARIO_FILE}.`);
  };
  w.onmessage = (e: MessageEvent<FromWorker>) => {
    const msg = e.data;
    if (msg.type === 'error') { done(null, msg.message); return; }
    if (msg.type !== 'run-warnings' || msg.id !== id) return;
    done(msg.failure ? null : msg.warnings, msg.failure);
  };
  w.onerror = (e) => { e.preventDefault(); done(null, e.message || 'the worker stopped'); };
  if (hydro) w.postMessage({ type: 'hydro', id, files: hydro } satisfies ToWorker);
  w.postMessage({ type: 'run-warnings', id, scenario: recordedScenario(r) } satisfies ToWorker);
}
