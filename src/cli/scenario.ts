/** The scenario of a command: a preset or a file (or stdin), then the --set overrides, within the limits. */
import { presetScenario } from '../physics/scenario/presets.ts';
import { findParam } from '../physics/scenario/sections.ts';
import { parseTextValue, setPath } from '../physics/scenario/validate.ts';
import { safeText } from '../physics/scenario/limits.ts';
import { readScenarioObject, type CliIo } from './io.ts';
import { OptionError, type ParsedCommand } from './options.ts';

export function scenarioOf(parsed: ParsedCommand, io: CliIo): Record<string, unknown> {
  const preset = parsed.values.get('preset') as string | undefined;
  let scenario: Record<string, unknown> = {};
  if (preset) scenario = presetScenario(preset)!;
  else if (parsed.file) scenario = readScenarioObject(parsed.file, io);
  for (const s of (parsed.values.get('set') as string[] | undefined) ?? []) applySet(scenario, s);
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
