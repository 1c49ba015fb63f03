/**
 * One case of a sweep: a complete scenario run to its end, its rows recorded, its statistics
 * taken after the sea's start-up ramp (statistics.ts). A pure function of the scenario and the
 * settings: the same case gives the same bits in any thread, process or machine.
 */
import { prepareScenario } from '../system/run.ts';
import { MooringSystem } from '../mooring/system.ts';
import { DEFAULT_MPM_DURATION_S, SeriesRecorder, caseStatistics } from './statistics.ts';

export interface CaseSettings {
  /** Start of the statistics window (s); null: the sea's start-up ramp (sea.ramp_s; 0 in calm water). */
  readonly from_s: number | null;
  /** Duration of the most probable maximum (s). */
  readonly mpmDuration_s: number;
  /** Channels whose statistics are kept (default: all but time). */
  readonly channels?: readonly string[];
}

export const DEFAULT_CASE_SETTINGS: CaseSettings = { from_s: null, mpmDuration_s: DEFAULT_MPM_DURATION_S };

export interface CaseOutcome {
  readonly status: 'ok' | 'failed';
  /** Why the case failed (invalid scenario, integration failure, no rows in the window). */
  readonly error: string | null;
  readonly warnings: readonly string[];
  /** Start of the statistics window (s). */
  readonly from_s: number;
  /** Rows in the window. */
  readonly rows: number;
  /** `<channel>_<stat>` -> value (empty for a failed case). */
  readonly stats: Record<string, number | null>;
  /** The whole run's rows (every channel), when asked for. */
  readonly series?: { readonly channels: readonly string[]; readonly columns: Float64Array[] };
}

function failed(error: string, from_s = NaN, warnings: readonly string[] = []): CaseOutcome {
  return { status: 'failed', error, warnings, from_s, rows: 0, stats: {} };
}

/** The statistics window's start of a complete scenario JSON. */
export function windowStart(scenarioJson: Record<string, unknown>, settings: CaseSettings): number {
  if (settings.from_s !== null) return settings.from_s;
  const sea = (scenarioJson.sea ?? {}) as { type?: unknown; ramp_s?: unknown };
  return sea.type === 'none' || typeof sea.ramp_s !== 'number' ? 0 : sea.ramp_s;
}

/** Runs one case; never throws on a bad scenario or a failed integration (status 'failed', with the reason). */
export function runCase(scenario: unknown, settings: CaseSettings = DEFAULT_CASE_SETTINGS, options: { series?: boolean } = {}): CaseOutcome {
  const prepared = prepareScenario(scenario);
  if (!prepared.ok) return failed(`invalid scenario: ${prepared.issues.map((i) => `${i.path}: ${i.message}`).join('; ')}`);
  const { built, scenarioJson } = prepared.value;
  const sim = built.simulation;
  const from_s = windowStart(scenarioJson, settings);
  if (!(from_s < built.duration)) return failed(`no rows to take statistics of: the window starts at ${from_s} s (the sea's start-up ramp, or statistics.from_s), at or after the end of the run (${built.duration} s)`, from_s);
  const rows = Math.floor(built.duration / sim.outputInterval + 1e-9) + 1;
  const recorder = new SeriesRecorder(sim.channels.length, Math.min(rows + 1, 1 << 22));
  while (!sim.reached(built.duration)) {
    if (!sim.advance(built.duration, (row) => recorder.push(row))) break;
  }
  const warnings = sim.warnings.map((w) => `${w.code}: ${w.message}`);
  for (const e of sim.events) warnings.push(`event t=${e.t} s ${e.code}: ${e.message}`);
  if (sim.failure) return failed(`integration failure: ${sim.failure.message}`, from_s, warnings);
  const mooring = sim.model.forceModels.find((m): m is MooringSystem => m instanceof MooringSystem);
  const lines = mooring ? Array.from({ length: mooring.lineCount }, (_, k) => ({ stem: mooring.lineChannel(k), mbl_N: mooring.lineBreakingLoad(k) })) : [];
  const columns = recorder.views();
  const stats = caseStatistics({ channels: sim.channels, columns, count: recorder.count, from_s, mpmDuration_s: settings.mpmDuration_s, lines, keep: settings.channels });
  if (stats.rows === 0) return failed(`no rows at or after ${from_s} s`, from_s, warnings);
  return {
    status: 'ok', error: null, warnings, from_s, rows: stats.rows, stats: stats.values,
    ...(options.series ? { series: { channels: sim.channels, columns } } : {}),
  };
}
