/**
 * Every CLI option, as one declarative table per subcommand: name, kind and number grammar,
 * unit, default, example and help. Parsing (unknown and repeated options refused, one number
 * grammar: plain decimals, no hex), `--help`, `help SUBCOMMAND` and the exit-code list all come
 * from here. A new option is one row in a table.
 */
import { parseDecimal } from '../physics/scenario/validate.ts';
import { PRESETS } from '../physics/scenario/presets.ts';
import {
  MAX_RECORD_FILE_BYTES, CLI_MAX_BYTES, CLI_MAX_ROWS, MAX_ARGUMENT_CHARS, safeText,
} from '../physics/scenario/limits.ts';
import { SWEEP_COMMAND, SWEEP_SPECS } from './sweep/options.ts';
import { HYDRO_SOLVE_SPEC } from './hydroSolveSpec.ts';
import { ALLOW_LONG_OPTION, MAX_WALL_OPTION } from './stop.ts';

export class OptionError extends Error {}

export type OptionKind = 'number' | 'integer' | 'text' | 'enum' | 'flag';

export interface OptionSpec {
  readonly name: string;
  readonly kind: OptionKind;
  /** The value's placeholder in the usage line (DEG, FILE.csv). */
  readonly value?: string;
  readonly unit?: string;
  /** Default as shown; undefined: none (or required). */
  readonly default?: string;
  readonly required?: boolean;
  /** May be given more than once (collected in order). */
  readonly repeatable?: boolean;
  readonly min?: number;
  readonly max?: number;
  readonly choices?: readonly string[];
  readonly example: string;
  readonly help: string;
  /**
   * The scenario field the value sets (as `--set FIELD=value` would, after the --set options), so
   * that the run's warnings and the CSV's `# scenario:` line agree with what runs.
   */
  readonly field?: string;
}

export interface CommandSpec {
  readonly name: string;
  readonly summary: string;
  /** The positional argument (the scenario file), if the command takes one. */
  readonly positional?: { readonly name: string; readonly help: string; readonly noPreset?: true };
  readonly options: readonly OptionSpec[];
  readonly examples: readonly string[];
  /** A command of commands (sweep): its help is this text instead (each part from optionsHelp). */
  readonly helpText?: () => string;
}

/** Exit codes of every subcommand. */
export const EXIT_CODES: readonly { readonly code: string; readonly what: string }[] = [
  { code: '0', what: 'success' },
  { code: '1', what: 'internal error (a bug): one line naming the subcommand, its input and what it was doing; --debug prints the trace' },
  { code: '2', what: 'invalid input: every problem on stderr, naming the field or option, the value and the valid range' },
  { code: '3', what: 'integration failure (the rows up to the failure are written, with a "# failure:" line), or a numerical routine that cannot answer (one line naming the routine, the matrix and why)' },
  { code: '4', what: 'output error (a folder, a missing folder, a full disk, a closed pipe): one line on stderr; what was written stays' },
  { code: '5', what: 'stopped by a limit (--max-wall, --max-bytes): the rows so far are written, with a "# ... not complete" line' },
  { code: '130, 143', what: 'interrupted (SIGINT, SIGTERM): the rows so far are written, with a "# interrupted at t = ..." line (rao: "# interrupted at omega = ...", mooring-curve: "# interrupted at offset ...", decay: no result, said so)' },
];

const presetNames = PRESETS.map((p) => p.name);

const SCENARIO_OPTIONS: readonly OptionSpec[] = [
  { name: 'preset', kind: 'enum', value: 'NAME', choices: presetNames, example: 'wave-mooring', help: 'start from a preset instead of a file' },
  { name: 'set', kind: 'text', value: 'PATH=VALUE', repeatable: true, example: 'vessel.fullness=0.6', help: 'override one scenario field (docs/scenario.md lists them with units and ranges); repeat for more; numbers are plain decimals (1e3, not 0x10)' },
  { name: 'quiet', kind: 'flag', example: '', help: 'no progress line on stderr (it only appears when stderr is a terminal)' },
];

const SCENARIO_FILE = { name: 'FILE.json', help: 'scenario JSON file, or - for stdin (at most 1 MB; a leading BOM is ignored)' };

const HYDRO: OptionSpec = { name: 'hydro', kind: 'text', value: 'FILE[,FILE...]', default: 'none (the scenario\'s model)', example: 'body.nc', help: 'hydrodynamic database: one Capytaine NetCDF file, or WAMIT .1[,.3][,.hst][,.8|.9] (docs/hydrodynamics.md); the vessel is then the file\'s body' };

const OUT: OptionSpec = { name: 'out', kind: 'text', value: 'FILE.csv', default: 'stdout', example: 'roll.csv', help: 'write the CSV to this file' };

// The maps of the shipped records (examples/twin/, their headers and sign conventions; docs/twin.md),
// quoted as a shell needs them: the help's examples run as printed (tests/cli/helpExamples.test.ts).
const ROLL_DECAY_MAP = '--map "time=Time [s]" --map "roll=Roll [rad]:flip" --map "sway=Sway [m]:flip" --map "heave=Heave [mm]:flip"';
const WAVE_RESPONSE_MAP = '--map "time=time (s)" --map "eta=wave elevation (cm)" --map "heave=heave (m):flip" --map "roll=roll (deg)" --map "sway=sway (m)"';

/** The measured record of compare and calibrate (src/cli/twinCommands.ts). */
const TWIN_OPTIONS: readonly OptionSpec[] = [
  { name: 'measured', kind: 'text', value: 'FILE', default: 'the scenario\'s own measured record', example: 'examples/twin/roll-decay.csv', help: `measured record: a delimited table (comma, semicolon, tab or whitespace; # comments; units in [ ] or ( ) in the names) or OpenFAST .out text, at most ${MAX_RECORD_FILE_BYTES / 1048576} MiB` },
  { name: 'map', kind: 'text', value: 'CHANNEL=COLUMN[:UNIT][:flip]', repeatable: true, default: 'guessed from the header', example: '"roll=Roll [rad]:flip"', help: 'a channel (time, surge, sway, heave, roll, pitch, yaw, eta, tension:LINE) from a column, with its unit (s, ms, m, cm, mm, deg, rad, N, kN; may be left out when the header gives it) and :flip for the other sign convention; repeat for each' },
  { name: 'window', kind: 'text', value: 'T0:T1', unit: 's', default: 'decay: from the first complete half cycle; waves: after the ramp and a minute', example: '5:120', help: 'record time compared (and fitted)' },
  { name: 'time-offset', kind: 'number', value: 'S', unit: 's', default: 'decay 0, waves by cross-correlation', min: -604800, max: 604800, example: '1.5', help: 'the measured sample at record time t is compared with the run at t - start - S' },
  { name: 'align', kind: 'text', value: 'CHANNEL', default: 'heave, else the first motion', example: 'roll', help: 'channel of the cross-correlation (wave records)' },
];

const TWIN_OUT: OptionSpec = { name: 'out', kind: 'text', value: 'FILE.json', default: 'stdout', example: 'out.json', help: 'write the JSON to this file' };

export const COMMANDS: Readonly<Record<string, CommandSpec>> = {
  simulate: {
    name: 'simulate',
    summary: 'run a scenario and write its time series as CSV (the default command)',
    positional: SCENARIO_FILE,
    options: [
      ...SCENARIO_OPTIONS,
      { name: 'at', kind: 'text', value: 'T:PATH=VALUE', repeatable: true, example: '30:sea.regular.amplitude_m=1', help: 'a timed live change: set a live field at T s (added to the scenario\'s events, validated with them); repeat for more' },
      { name: 'duration', kind: 'number', value: 'S', unit: 's', default: 'simulation.duration_s (60)', min: 0, max: 604800, example: '120', help: 'simulated time, in (0, 604800]; the scenario\'s events after it are left out (said on stderr)', field: 'simulation.duration_s' },
      OUT,
      { name: 'max-rows', kind: 'integer', value: 'N', unit: 'rows', default: String(CLI_MAX_ROWS), min: 1, max: 1e12, example: '20000000', help: 'refuse a run that would write more rows (duration / output interval + 1), before it starts' },
      { name: 'max-bytes', kind: 'integer', value: 'N', unit: 'bytes', default: String(CLI_MAX_BYTES), min: 1, max: 1e15, example: '5000000000', help: 'refuse a run estimated to write more, and stop (exit 5) if the output reaches it' },
      MAX_WALL_OPTION,
      ALLOW_LONG_OPTION,
      HYDRO,
      { name: 'format', kind: 'enum', value: 'FORMAT', choices: ['csv', 'parquet'], default: 'csv', example: 'parquet', help: 'the time series as CSV text or as a Parquet file (every number the exact float64; the preamble, warnings and events in its key-value metadata)' },
    ],
    examples: [
      'npm run simulate -- --preset free-roll --duration 60 --out roll.csv',
      'npm run simulate -- --preset jonswap --duration 10800 --format parquet --out storm.parquet',
      'npm run simulate -- scenario.json --set vessel.fullness=0.6 --set initial.roll_deg=10',
      'npm run simulate -- --preset wave-mooring --at 60:sea.regular.amplitude_m=1 --at 90:initial.roll_deg=10',
      'cat scenario.json | npm run simulate -- - --max-wall 30',
    ],
  },
  line: {
    name: 'line',
    summary: 'solve one elastic catenary line; JSON on stdout',
    options: [
      { name: 'xf', kind: 'number', value: 'X', unit: 'm', required: true, min: -1e9, max: 1e9, example: '190', help: 'horizontal span from anchor to fairlead' },
      { name: 'zf', kind: 'number', value: 'Z', unit: 'm', required: true, min: -1e9, max: 1e9, example: '41', help: 'fairlead height above the anchor' },
      { name: 'length', kind: 'number', value: 'L', unit: 'm', required: true, min: -1e9, max: 1e9, example: '222', help: 'unstretched line length' },
      { name: 'w', kind: 'number', value: 'W', unit: 'N/m', required: true, min: -1e12, max: 1e12, example: '1706', help: 'submerged weight per metre' },
      { name: 'ea', kind: 'number', value: 'EA', unit: 'N', required: true, min: -1e15, max: 1e15, example: '8.56e8', help: 'axial stiffness' },
      { name: 'cb', kind: 'number', value: 'CB', unit: '-', default: '0', min: -1e6, max: 1e6, example: '0.7', help: 'seabed friction coefficient' },
    ],
    examples: ['npm run simulate -- line --xf 190 --zf 41 --length 222 --w 1706 --ea 8.56e8'],
  },
  static: {
    name: 'static',
    summary: 'static equilibrium under restoring, mooring and steady load; JSON on stdout',
    positional: SCENARIO_FILE,
    options: [...SCENARIO_OPTIONS],
    examples: ['npm run simulate -- static --preset mooring-offset'],
  },
  decay: {
    name: 'decay',
    summary: 'free decay (in calm water: the scenario\'s sea is switched off, with a warning): simulated period and damping ratio against linear theory; one CSV row',
    positional: SCENARIO_FILE,
    options: [
      ...SCENARIO_OPTIONS,
      { name: 'dof', kind: 'enum', value: 'DOF', choices: ['heave', 'roll', 'pitch', 'surge', 'sway', 'yaw'], default: 'the DOF of the initial offset', example: 'roll', help: 'degree of freedom to analyse' },
      { name: 'duration', kind: 'number', value: 'S', unit: 's', default: 'simulation.duration_s', min: 1e-3, max: 604800, example: '120', help: 'simulated time of the record', field: 'simulation.duration_s' },
      OUT,
      HYDRO,
      MAX_WALL_OPTION,
      ALLOW_LONG_OPTION,
    ],
    examples: ['npm run simulate -- decay --preset free-roll'],
  },
  rao: {
    name: 'rao',
    summary: 'RAO sweep: time-domain fit against the frequency domain of the same model; one CSV row per frequency, written as each is done in order',
    positional: SCENARIO_FILE,
    options: [
      ...SCENARIO_OPTIONS,
      { name: 'heading', kind: 'number', value: 'DEG', unit: 'deg', required: true, min: -360, max: 360, example: '180', help: 'wave heading: 180 head seas, 90 beam seas from port' },
      { name: 'omega', kind: 'text', value: 'LIST', unit: 'rad/s', required: true, example: '0.3:2.0:0.1', help: 'frequencies as A:B:STEP or W1,W2,... within 0.2094-12.566 rad/s (periods 0.5-30 s)' },
      { name: 'amplitude', kind: 'number', value: 'M', unit: 'm', default: '0.01', min: 1e-4, max: 1, example: '0.05', help: 'wave amplitude of each case' },
      { name: 'jobs', kind: 'integer', value: 'N', unit: 'threads', default: 'cores, at most one per 4 cases', min: 1, max: 256, example: '4', help: 'worker threads; more than the machine\'s cores are cut to the cores, with a note' },
      OUT,
      HYDRO,
      MAX_WALL_OPTION,
      ALLOW_LONG_OPTION,
    ],
    examples: ['npm run simulate -- rao --heading 180 --omega 0.3:2.0:0.1 --out rao.csv'],
  },
  'hydro-info': {
    name: 'hydro-info',
    summary: 'summary of a hydrodynamic database as JSON: DOFs, frequency and heading ranges, A_inf source, radiation-fit order and R^2 per pair, warnings',
    positional: { name: 'FILE[,FILE...]', help: 'one Capytaine NetCDF file, or WAMIT .1[,.3][,.hst][,.8|.9] separated by commas (at most 64 MiB each)', noPreset: true },
    options: [],
    examples: ['npm run simulate -- hydro-info body.nc', 'npm run simulate -- hydro-info body.1,body.3,body.hst'],
  },
  compare: {
    name: 'compare',
    summary: 'a scenario beside a measured record (docs/twin.md): per channel relative L2 error, Sprague-Geers M/P/C, R^2, decay period and damping, the time offset; JSON (CMP.json)',
    positional: SCENARIO_FILE,
    options: [...SCENARIO_OPTIONS, ...TWIN_OPTIONS, { ...TWIN_OUT, example: 'cmp.json' }, HYDRO],
    examples: [
      `npm run simulate -- compare --preset free-roll --measured examples/twin/roll-decay.csv ${ROLL_DECAY_MAP} --out cmp.json`,
      `npm run simulate -- compare --preset wave-mooring --set sea.direction_deg=90 --measured examples/twin/wave-response.csv ${WAVE_RESPONSE_MAP} --out cmp.json`,
    ],
  },
  calibrate: {
    name: 'calibrate',
    summary: 'fit scenario fields to a measured record by bounded Levenberg-Marquardt, each residual a run (docs/twin.md); JSON (FIT.json) with the values, their standard deviations, flags, metrics before and after, the calibrated scenario',
    positional: SCENARIO_FILE,
    options: [
      ...SCENARIO_OPTIONS, ...TWIN_OPTIONS,
      { name: 'fit', kind: 'text', value: 'PATH[=LO:HI]', repeatable: true, required: true, example: 'damping.b44_N_m_s=0:1e8', help: 'a live numeric scenario field to fit, within its valid range or LO:HI inside it (a field left to be derived, such as vessel.kg_m, starts from its derived value); repeat for more' },
      { name: 'max-iterations', kind: 'integer', value: 'N', unit: 'iterations', default: '30', min: 1, max: 1000, example: '10', help: 'Levenberg-Marquardt iterations at most (a fit that has not converged by then says so and returns its best point)' },
      { name: 'jobs', kind: 'integer', value: 'N', unit: 'threads', default: 'cores, at most one per fitted field (1 when a run takes under 0.15 s)', min: 1, max: 256, example: '2', help: 'worker threads that evaluate a Jacobian\'s runs side by side (the result is the same bits with any number)' },
      { ...TWIN_OUT, example: 'fit.json' },
      HYDRO,
    ],
    examples: [
      `npm run simulate -- calibrate --preset free-roll --measured examples/twin/roll-decay.csv ${ROLL_DECAY_MAP} --fit damping.b44_N_m_s --fit damping.b44_quadratic_N_m_s2 --fit vessel.r44_m --out fit.json`,
      `npm run simulate -- calibrate --preset wave-mooring --set sea.direction_deg=90 --measured examples/twin/wave-response.csv ${WAVE_RESPONSE_MAP} --fit vessel.kg_m --fit damping.roll_damping_ratio --fit damping.b44_quadratic_N_m_s2 --out fit.json`,
    ],
  },
  'hydro-solve': HYDRO_SOLVE_SPEC,
  'mooring-curve': {
    name: 'mooring-curve',
    summary: 'mooring restoring force and line tensions against an offset; CSV',
    positional: SCENARIO_FILE,
    options: [
      ...SCENARIO_OPTIONS,
      { name: 'dof', kind: 'enum', value: 'DOF', choices: ['surge', 'sway'], default: 'surge', example: 'sway', help: 'direction of the offset' },
      { name: 'offsets', kind: 'text', value: 'A:B:STEP', unit: 'm', default: '-20:20:1', example: '-10:10:0.5', help: 'offsets as A:B:STEP or a comma list, within +-150 m' },
      OUT,
      MAX_WALL_OPTION,
    ],
    examples: ['npm run simulate -- mooring-curve --preset wave-mooring --dof surge'],
  },
  sweep: { ...SWEEP_COMMAND, helpText: () => `${SWEEP_COMMAND.name}: ${SWEEP_COMMAND.summary}\n\n${SWEEP_SPECS.map(optionsHelp).join('\n')}\n${exitCodeText()}\n` },
};

export type OptionValue = number | string | boolean | string[];

export interface ParsedCommand {
  readonly spec: CommandSpec;
  readonly file: string | null;
  readonly values: ReadonlyMap<string, OptionValue>;
}

/** The command's options from argv; throws OptionError naming the option. '--help' is handled by the caller. */
export function parseCommand(spec: CommandSpec, argv: readonly string[]): ParsedCommand {
  const values = new Map<string, OptionValue>();
  let file: string | null = null;
  const byName = new Map(spec.options.map((o) => [o.name, o]));
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a.length > MAX_ARGUMENT_CHARS) throw new OptionError(`an argument of ${a.length} characters ('${safeText(a)}'), beyond the ${MAX_ARGUMENT_CHARS}-character limit`);
    if (a.startsWith('--')) {
      const o = byName.get(a.slice(2));
      if (!o) throw new OptionError(`unknown option ${safeText(a)}${suggest(a.slice(2), spec)}`);
      if (values.has(o.name) && !o.repeatable) throw new OptionError(`--${o.name} is given more than once: give each option once`);
      if (o.kind === 'flag') { values.set(o.name, true); continue; }
      if (i + 1 >= argv.length) throw new OptionError(`--${o.name} needs a value (e.g. --${o.name} ${o.example})`);
      const text = argv[++i];
      if (text.length > MAX_ARGUMENT_CHARS) throw new OptionError(`--${o.name}: a value of ${text.length} characters ('${safeText(text)}'), beyond the ${MAX_ARGUMENT_CHARS}-character limit`);
      const v = convert(o, text);
      if (o.repeatable) values.set(o.name, [...((values.get(o.name) as string[] | undefined) ?? []), v as string]);
      else values.set(o.name, v);
    } else if (spec.positional && file === null && (a === '-' || !a.startsWith('-'))) {
      file = a;
    } else {
      throw new OptionError(`unexpected argument '${safeText(a)}'`);
    }
  }
  for (const o of spec.options) {
    if (o.required && !values.has(o.name)) throw new OptionError(`--${o.name} is required (${o.unit ? `${o.unit}: ` : ''}${o.help}; e.g. --${o.name} ${o.example})`);
  }
  if (file !== null && values.has('preset')) throw new OptionError('give either a scenario file or --preset, not both');
  return { spec, file, values };
}

function convert(o: OptionSpec, text: string): OptionValue {
  switch (o.kind) {
    case 'number':
    case 'integer': {
      const v = parseDecimal(text);
      const range = `[${o.min}, ${o.max}]${o.unit && o.unit !== '-' ? ` ${o.unit}` : ''}`;
      const kind = o.kind === 'integer' ? 'a whole number' : 'a number';
      if (v === null || (o.kind === 'integer' && !Number.isInteger(v)) || (o.min !== undefined && v < o.min) || (o.max !== undefined && v > o.max)) {
        throw new OptionError(`--${o.name} must be ${kind} in ${range} (plain decimal, e.g. ${o.example}), got '${safeText(text)}'`);
      }
      return v;
    }
    case 'enum':
      if (!o.choices!.includes(text)) {
        const list = o.choices!.length === 2 ? `${o.choices![0]} or ${o.choices![1]}` : `one of ${o.choices!.join(', ')}`;
        throw new OptionError(o.name === 'preset' ? `unknown preset '${safeText(text)}'; presets: ${o.choices!.join(', ')}` : `--${o.name} must be ${list}, got '${safeText(text)}'`);
      }
      return text;
    case 'text':
      return text;
    case 'flag':
      return true;
  }
}

function suggest(name: string, spec: CommandSpec): string {
  const close = spec.options.find((o) => o.name.startsWith(name.slice(0, 3)) && name.length >= 3);
  return close ? ` (did you mean --${close.name}?)` : ` (see: npm run simulate -- help ${spec.name})`;
}

/** `help SUBCOMMAND` and `SUBCOMMAND --help`: every option with unit, default and example, and the exit codes. */
export function commandHelp(name: string): string {
  const spec = COMMANDS[name];
  if (!spec) return generalHelp();
  if (spec.helpText) return spec.helpText();
  return optionsHelp(spec) + '\n' + exitCodeText() + '\n';
}

/** A command's summary, usage, options and examples (commandHelp without the exit codes). */
export function optionsHelp(spec: CommandSpec): string {
  const name = spec.name;
  const prefix = name === 'simulate' ? 'npm run simulate --' : `npm run simulate -- ${name}`;
  const required = spec.options.filter((o) => o.required).map((o) => `--${o.name} ${o.value}`);
  const usage = [prefix, spec.positional ? (spec.positional.noPreset ? spec.positional.name : `[${spec.positional.name} | --preset NAME]`) : '', ...required, '[options]'].filter(Boolean).join(' ');
  const lines = [`${name}: ${spec.summary}`, '', `usage: ${usage}`, ''];
  if (spec.positional) lines.push(`  ${spec.positional.name.padEnd(22)} ${spec.positional.help}`);
  for (const o of spec.options) {
    const flag = `--${o.name}${o.value ? ` ${o.value}` : ''}`;
    const facts = [
      o.unit && o.unit !== '-' ? `unit ${o.unit}` : null,
      o.required ? 'required' : o.default !== undefined ? `default ${o.default}` : null,
      o.choices && o.name !== 'preset' ? `one of ${o.choices.join(', ')}` : null,
      o.choices && o.name === 'preset' ? `presets: ${o.choices.join(', ')}` : null,
      o.repeatable ? 'repeatable' : null,
      o.field ? `sets ${o.field}` : null,
      o.kind === 'flag' ? null : `e.g. --${o.name} ${o.example}`,
    ].filter(Boolean).join('; ');
    lines.push(`  ${flag.padEnd(22)} ${o.help}${facts ? ` (${facts})` : ''}`);
  }
  lines.push(`  ${'--help, -h'.padEnd(22)} this help`, `  ${'--debug'.padEnd(22)} on an internal error, print its stack trace too`, '', 'examples:', ...spec.examples.map((e) => `  ${e}`));
  return lines.join('\n') + '\n';
}

export function generalHelp(): string {
  const width = Math.max(...Object.keys(COMMANDS).map((n) => n.length));
  return [
    'usage: npm run simulate -- [SUBCOMMAND] [FILE.json | - | --preset NAME] [options]',
    '',
    'subcommands:',
    ...Object.values(COMMANDS).map((c) => `  ${c.name.padEnd(width)}  ${c.summary}`),
    '',
    'every option with its unit, default and example: npm run simulate -- help SUBCOMMAND (or SUBCOMMAND --help)',
    `presets: ${presetNames.join(', ')}`,
    '',
    exitCodeText(),
  ].join('\n') + '\n';
}

export function exitCodeText(): string {
  return ['exit codes:', ...EXIT_CODES.map((e) => `  ${e.code.padEnd(8)} ${e.what}`)].join('\n');
}

/** True when argv asks for help (anywhere, so `rao --heading 1 --help` shows it too). */
export function wantsHelp(argv: readonly string[]): boolean {
  return argv.includes('--help') || argv.includes('-h');
}
