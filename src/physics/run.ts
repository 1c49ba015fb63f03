/**
 * One entry point from scenario JSON to CSV, used by the CLI and by the browser's export, so a
 * scenario gives byte-identical CSV in both.
 */
import { buildSimulation, type BuildOptions, type BuiltSimulation } from './scenario/build.ts';
import type { ValidationIssue } from './scenario/paramSpec.ts';
import { SECTION_BUILDERS, validate } from './scenario/sections.ts';
import { scenarioToJson } from './scenario/validate.ts';
import { csvPreamble, csvRow, csvTrailer } from './output/csv.ts';

export interface Prepared {
  readonly built: BuiltSimulation;
  /** The complete scenario (defaults filled), as JSON. */
  readonly scenarioJson: Record<string, unknown>;
}

export type PrepareResult = { ok: true; value: Prepared } | { ok: false; issues: ValidationIssue[] };

/**
 * Validates and builds a scenario; every problem is returned, nothing throws. `options.hydro` is
 * an imported HydroDatabase (the --hydro file, the page's upload): the run uses the BEM model with
 * it, and the vessel is the file's body where the file gives mass, inertia and stiffness.
 */
export function prepareScenario(input: unknown, options: BuildOptions = {}): PrepareResult {
  const valid = validate(input);
  if (!valid.ok) return { ok: false, issues: valid.issues };
  const built = buildSimulation(valid.scenario, SECTION_BUILDERS, options);
  if (!built.ok) return { ok: false, issues: built.issues };
  return { ok: true, value: { built: built.value, scenarioJson: scenarioToJson(valid.scenario) } };
}

/**
 * Runs to `duration` (the scenario's when omitted), streaming CSV text through `write`.
 * Returns the failure message if the integration stopped early (rows before it are written).
 */
export function runToCsv(prepared: Prepared, command: string, write: (chunk: string) => void, duration?: number): string | null {
  const { built, scenarioJson } = prepared;
  const sim = built.simulation;
  write(csvPreamble({ command, scenario: scenarioJson, derived: built.derived }, sim.channels));
  let buffer = '';
  const flushEvery = 256;
  let n = 0;
  sim.advance(duration ?? built.duration, (row) => {
    buffer += csvRow(row);
    if (++n % flushEvery === 0) { write(buffer); buffer = ''; }
  });
  write(buffer);
  const failure = sim.failure ? sim.failure.message : null;
  write(csvTrailer(sim.warnings, sim.events, failure));
  return failure;
}
