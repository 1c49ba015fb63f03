/**
 * The two CSV exports: the running scenario re-run exactly as the CLI does (in a worker of its
 * own), and the rows as played (live changes included), both in the CLI's CSV format.
 */
import { csvPreamble, csvRow, csvTrailer } from '../physics/output/csv.ts';
import type { ModelWarning, SimulationEvent } from '../physics/body/forceModel.ts';
import type { FromWorker, HydroUploadFile, RunInfo, ToWorker } from '../worker/protocol.ts';
import type { Hud } from './hud.ts';
import { download } from './share.ts';
import type { RowStore } from './store.ts';
import { spawnSimWorker } from './spawnWorker.ts';

export const SCENARIO_FILE = 'seakeep-scenario.json';
export const CSV_FILE = 'seakeep.csv';
export const RECORDED_CSV_FILE = 'seakeep-recorded.csv';

/**
 * The CLI command line that reproduces a browser export byte for byte; with an uploaded database,
 * `--hydro` names its files (comma-separated, as the CLI takes them) as they were picked.
 */
export function cliCommand(duration: number, hydroNames: readonly string[] = []): string {
  const hydro = hydroNames.length ? ` --hydro ${hydroNames.join(',')}` : '';
  return `simulate ${SCENARIO_FILE} --duration ${duration}${hydro}`;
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
    if (msg.type === 'error') { w.terminate(); hud.banner(`Export failed: ${msg.message}`, false); return; }
    if (msg.type !== 'csv' || msg.id !== id) return;
    w.terminate();
    if (!msg.text) { hud.banner(`Export failed: ${msg.failure}`, false); return; }
    download(CSV_FILE, msg.text, 'text/csv');
    if (msg.failure) { hud.banner(`Exported ${CSV_FILE}, but the run did not finish: ${msg.failure}`, false); return; }
    hud.toast(`Exported ${CSV_FILE}: identical to "npm run ${command}" with ${SCENARIO_FILE} from Download scenario JSON${hydro ? ' and the uploaded database\'s files beside it' : ''}.`);
  };
  w.onerror = (e) => { e.preventDefault(); w.terminate(); hud.banner(`Export failed: ${e.message || 'the export worker stopped (out of memory?)'}`, false); };
  w.onmessageerror = () => { w.terminate(); hud.banner('Export failed: the CSV could not be passed back to the page', false); };
  if (hydro) w.postMessage({ type: 'hydro', id, files: hydro } satisfies ToWorker);
  const msg: ToWorker = { type: 'export', id, scenario, duration, command };
  w.postMessage(msg);
}

export interface Recording {
  readonly rows: RowStore;
  readonly info: RunInfo;
  readonly scenario: Record<string, unknown>;
  readonly warnings: readonly ModelWarning[];
  readonly events: readonly SimulationEvent[];
  readonly failure: string | null;
}

/**
 * The rows as played, in the CLI's CSV format. `scenario` is the run's scenario with its live
 * changes as events, so the file is byte for byte what `npm run <command line in it>` writes
 * with that scenario saved as SCENARIO_FILE (unless the oldest rows were dropped: then it says so).
 */
export function recordedCsvParts(r: Recording): string[] {
  const { rows, info } = r;
  const last = rows.length > 0 ? rows.lastTime() : 0;
  const command = rows.dropped
    ? `seakeep browser recording (live changes included; the first ${rows.dropped} rows were dropped)`
    : cliCommand(last);
  const parts = [csvPreamble({ command, scenario: r.scenario, derived: info.derived }, info.channels)];
  const buf = new Float64Array(rows.columns);
  for (let i = 0; i < rows.length; i++) parts.push(csvRow(rows.row(i, buf)));
  // The worker may have integrated a little past the last row played: its later events are not in it.
  const events = r.events.filter((e) => e.t <= last + 1e-9);
  parts.push(csvTrailer(r.warnings, events, r.failure));
  return parts;
}

export function exportRecordedCsv(r: Recording): void {
  download(RECORDED_CSV_FILE, recordedCsvParts(r), 'text/csv'); // parts: no single huge string
}
