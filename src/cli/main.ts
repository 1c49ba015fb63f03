/**
 * The headless twin: the same physics core as the browser, from the command line.
 *   npm run simulate -- [FILE.json | --preset NAME] [--set path=value ...] [--duration S] [--out FILE.csv]
 * Exit codes: 0 success, 2 invalid input (message on stderr), 3 integration failure (rows up to
 * the failure are written).
 */
import { readFileSync, openSync, writeSync, closeSync } from 'node:fs';
import { prepareScenario, runToCsv } from '../physics/run.ts';
import { PRESETS, presetScenario } from '../physics/scenario/presets.ts';
import { findParam } from '../physics/scenario/sections.ts';
import { isPlainObject, parseTextValue, setPath } from '../physics/scenario/validate.ts';
import { installStatics, runSubcommand, SUBCOMMANDS } from './subcommands.ts';
import { loadHydroOption } from './hydroCommands.ts';
import { HydroReadError } from '../physics/hydro/readers/errors.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';

export const EXIT_OK = 0;
export const EXIT_INVALID = 2;
export const EXIT_INTEGRATION = 3;

export class UsageError extends Error {}

export interface CliIo {
  stdout(s: string): void;
  stderr(s: string): void;
}

const USAGE = `usage: npm run simulate -- [FILE.json | --preset NAME] [--set path=value ...] [--duration S] [--out FILE.csv] [--hydro FILE[,FILE...]]
       npm run simulate -- line --xf X --zf Z --length L --w W --ea EA [--cb CB]   (one catenary line, JSON)
       npm run simulate -- static [FILE.json | --preset NAME] [--set path=value ...]   (static equilibrium, JSON)
       npm run simulate -- hydro-info FILE[,FILE...]   (a Capytaine/WAMIT hydrodynamic database, JSON)
       subcommands: ${Object.keys(SUBCOMMANDS).join(', ')}
presets: ${PRESETS.map((p) => p.name).join(', ')}`;

/** Loads a scenario from a file or preset and applies --set overrides; throws UsageError on bad input. */
export function loadScenario(file: string | null, preset: string | null, sets: readonly string[]): Record<string, unknown> {
  let scenario: Record<string, unknown>;
  if (file && preset) throw new UsageError('give either a scenario file or --preset, not both');
  if (preset) {
    const s = presetScenario(preset);
    if (!s) throw new UsageError(`unknown preset '${preset}'; presets: ${PRESETS.map((p) => p.name).join(', ')}`);
    scenario = s;
  } else if (file) {
    let text: string;
    try { text = readFileSync(file, 'utf8'); } catch (e) { throw new UsageError(`cannot read ${file}: ${(e as Error).message}`); }
    let parsed: unknown;
    try { parsed = JSON.parse(text); } catch (e) { throw new UsageError(`${file} is not valid JSON: ${(e as Error).message}`); }
    if (!isPlainObject(parsed)) throw new UsageError(`${file} must hold a JSON object`);
    scenario = parsed;
  } else {
    scenario = {};
  }
  for (const s of sets) {
    const eq = s.indexOf('=');
    if (eq <= 0) throw new UsageError(`--set needs path=value, got '${s}'`);
    const path = s.slice(0, eq), text = s.slice(eq + 1);
    const p = findParam(path);
    if (!p) throw new UsageError(`--set ${path}: unknown field '${path}'`);
    setPath(scenario, path, parseTextValue(p, text));
  }
  return scenario;
}

installStatics(loadScenario);

export function main(argv: readonly string[], io: CliIo): number {
  try {
    if (argv.length > 0 && Object.hasOwn(SUBCOMMANDS, argv[0])) return runSubcommand(argv[0], argv.slice(1), io);
    let file: string | null = null, preset: string | null = null, out: string | null = null;
    let duration: number | undefined;
    let hydroSpec: string | null = null;
    const sets: string[] = [];
    for (let i = 0; i < argv.length; i++) {
      const a = argv[i];
      const next = () => {
        if (i + 1 >= argv.length) throw new UsageError(`${a} needs a value`);
        return argv[++i];
      };
      if (a === '--help' || a === '-h') { io.stdout(USAGE + '\n'); return EXIT_OK; }
      else if (a === '--preset') preset = next();
      else if (a === '--set') sets.push(next());
      else if (a === '--out') out = next();
      else if (a === '--hydro') hydroSpec = next();
      else if (a === '--duration') {
        const d = next();
        duration = Number(d);
        if (!/^\d+(\.\d*)?([eE][-+]?\d+)?$/.test(d) || !(duration > 0) || duration > 604800) throw new UsageError(`--duration must be a number of seconds in (0, 604800], got '${d}'`);
      } else if (a.startsWith('--')) throw new UsageError(`unknown option ${a}`);
      else if (file === null) file = a;
      else throw new UsageError(`unexpected argument '${a}'`);
    }
    const scenario = loadScenario(file, preset, sets);
    let hydro: HydroDatabase | null = null;
    if (hydroSpec !== null) {
      try { hydro = loadHydroOption(hydroSpec); } catch (e) {
        if (e instanceof HydroReadError) { io.stderr(`--hydro: ${e.message}\n`); return EXIT_INVALID; }
        throw e;
      }
      for (const w of hydro.warnings) io.stderr(`warning ${w.code}: ${w.message}\n`);
    }
    const prepared = prepareScenario(scenario, { hydro });
    if (!prepared.ok) {
      io.stderr(`invalid scenario:\n${prepared.issues.map((i) => `  ${i.path}: ${i.message}`).join('\n')}\n`);
      return EXIT_INVALID;
    }
    for (const w of prepared.value.built.simulation.warnings) io.stderr(`warning ${w.code}: ${w.message}\n`);
    const command = ['simulate', ...argv].join(' ');
    let failure: string | null;
    if (out) {
      const fd = openSync(out, 'w');
      try { failure = runToCsv(prepared.value, command, (c) => { if (c) writeSync(fd, c); }, duration); } finally { closeSync(fd); }
    } else {
      failure = runToCsv(prepared.value, command, (c) => { if (c) io.stdout(c); }, duration);
    }
    const sim = prepared.value.built.simulation;
    for (const e of sim.events) io.stderr(`event t=${e.t.toFixed(3)} s ${e.code}: ${e.message}\n`);
    if (failure) { io.stderr(`${failure}\n`); return EXIT_INTEGRATION; }
    return EXIT_OK;
  } catch (e) {
    if (e instanceof UsageError) {
      io.stderr(`${e.message}\n${USAGE}\n`);
      return EXIT_INVALID;
    }
    throw e;
  }
}

// Run when executed directly (not when imported by tests).
const invokedDirectly = typeof process !== 'undefined' && process.argv[1] && /cli[\\/]main\.ts$/.test(process.argv[1]);
if (invokedDirectly) {
  // A closed pipe (e.g. '| head') is not an error of the simulation.
  process.stdout.on('error', (e: NodeJS.ErrnoException) => { if (e.code === 'EPIPE') process.exit(0); throw e; });
  const code = main(process.argv.slice(2), {
    stdout: (s) => { process.stdout.write(s); },
    stderr: (s) => { process.stderr.write(s); },
  });
  process.exitCode = code;
}

