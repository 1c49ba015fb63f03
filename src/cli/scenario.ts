/**
 * The scenario of a command: a preset or a file (or stdin), then the --set overrides, then the
 * options that set a scenario field (`--duration`: OptionSpec.field), within the limits.
 */
import { presetScenario } from '../physics/scenario/presets.ts';
import { findParam } from '../physics/scenario/sections.ts';
import { checkValue, getPath, parseTextValue, setPath } from '../physics/scenario/validate.ts';
import { withRunDuration } from '../physics/scenario/events.ts';
import { safeText } from '../physics/scenario/limits.ts';
import { readScenarioObject, type CliIo } from './io.ts';
import { OptionError, type ParsedCommand } from './options.ts';

export function scenarioOf(parsed: ParsedCommand, io: CliIo): Record<string, unknown> {
  const preset = parsed.values.get('preset') as string | undefined;
  let scenario: Record<string, unknown> = {};
  if (preset) scenario = presetScenario(preset)!;
  else if (parsed.file) scenario = readScenarioObject(parsed.file, io);
  const sets = (parsed.values.get('set') as string[] | undefined) ?? [];
  for (const s of sets) applySet(scenario, s);
  for (const o of parsed.spec.options) {
    const value = parsed.values.get(o.name);
    if (!o.field || value === undefined) continue;
    if (sets.some((s) => s.startsWith(`${o.field}=`))) throw new OptionError(`give --${o.name} or --set ${o.field}=..., not both`);
    const p = findParam(o.field)!;
    const checked = checkValue(p, value, true);
    if ('issue' in checked) throw new OptionError(`--${o.name} ${String(value)}: ${checked.issue.message}`);
    if (o.field !== 'simulation.duration_s') { setPath(scenario, o.field, value); continue; }
    const run = withRunDuration(scenario, value as number);
    scenario = run.scenario;
    if (run.droppedTimes.length > 0) {
      io.stderr(`warning cli.events_after_duration: ${run.droppedTimes.length} of the scenario's events (t_s = ${run.droppedTimes.slice(0, 5).join(', ')}${run.droppedTimes.length > 5 ? ', ...' : ''} s) come after --${o.name} ${String(value)} s: they are not run, and the scenario written with the results leaves them out\n`);
    }
  }
  return withHydroModel(scenario, parsed, io);
}

/**
 * With --hydro the file's database is the model (effectiveHydroModel: an imported database is
 * always "bem"), so the scenario says "bem": it said "closed-form" in the CSV's `# scenario:` line
 * while the file's loads ran.
 */
function withHydroModel(scenario: Record<string, unknown>, parsed: ParsedCommand, io: CliIo): Record<string, unknown> {
  if (parsed.values.get('hydro') === undefined || getPath(scenario, 'hydrodynamics.model') !== 'closed-form') return scenario;
  io.stderr('warning cli.hydro_model: --hydro gives the hydrodynamic database, so hydrodynamics.model = "closed-form" is not run: the file\'s loads are ("bem"), and the scenario written with the results says so\n');
  setPath(scenario, 'hydrodynamics.model', 'bem');
  return scenario;
}

/** One `--set path=value`: the path must be a spec field; the value follows the one number grammar. */
export function applySet(scenario: Record<string, unknown>, s: string): void {
  const eq = s.indexOf('=');
  if (eq <= 0) throw new OptionError(`--set needs path=value, got '${safeText(s)}'`);
  const path = s.slice(0, eq), text = s.slice(eq + 1);
  const p = findParam(path);
  if (!p) throw new OptionError(`--set ${safeText(path)}: unknown field '${safeText(path)}' (docs/scenario.md lists the fields)`);
  setPath(scenario, path, parseTextValue(p, text));
}
