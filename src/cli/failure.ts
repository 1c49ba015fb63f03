/**
 * The CLI's top-level handler: whatever a command throws becomes one line on stderr and a
 * documented exit code (EXIT_CODES in options.ts), never a stack trace (unless --debug):
 *   invalid option or scenario, refused database     2
 *   a numerical routine that cannot answer           3 (NumericalError: the routine, the matrix, why)
 *   an output that cannot be written                 4 (OutputError: the output and the reason)
 *   anything else: an internal error                 1 (the subcommand, its input, what it was doing)
 */
import { HydroReadError } from '../physics/hydro/readers/errors.ts';
import { NumericalError } from '../physics/math/numericalError.ts';
import { safeText } from '../physics/scenario/limits.ts';
import type { CliIo } from './io.ts';
import { InputError } from './io.ts';
import { OptionError, COMMANDS } from './options.ts';
import { OutputError } from './output.ts';

export const EXIT_INTERNAL = 1;

/** A command line that makes no sense as a whole (exit 2). */
export class UsageError extends Error {}

/** What the handler names in its line: the subcommand and its arguments, and whether to print the trace. */
export interface FailureContext {
  /** 'simulate' for the default command. */
  readonly command: string;
  readonly argv: readonly string[];
  readonly debug: boolean;
}

let phase = 'starting';

/** What the command is doing now, in words ('reading the hydrodynamic database x.nc'): named if it fails unexpectedly. */
export function setPhase(what: string): void { phase = what; }

/** `--debug` anywhere in argv: removed, and reported. */
export function takeDebugFlag(argv: readonly string[]): { args: string[]; debug: boolean } {
  const args = argv.filter((a) => a !== '--debug');
  return { args, debug: args.length !== argv.length };
}

/** The command named by argv ('simulate' when the first argument is not a subcommand). */
export function commandOf(argv: readonly string[], subcommands: Readonly<Record<string, unknown>>): string {
  if (argv[0] === 'help') return 'help';
  return argv.length > 0 && Object.hasOwn(subcommands, argv[0]) ? argv[0] : 'simulate';
}

/** The input of a command line, in words: 'scenario file x.json, database body.nc'. */
export function inputOf(command: string, argv: readonly string[]): string {
  const spec = COMMANDS[command];
  const args = command === 'simulate' ? argv : argv.slice(1);
  const parts: string[] = [];
  let file: string | null = null;
  for (let i = 0; i < args.length; i++) {
    const a = args[i];
    if (a.startsWith('--')) {
      const o = spec?.options.find((x) => x.name === a.slice(2));
      if (o && o.kind !== 'flag') {
        const v = args[i + 1] ?? '';
        if (o.name === 'preset') parts.push(`preset ${safeText(v, 40)}`);
        if (o.name === 'hydro') parts.push(`database ${safeText(v, 60)}`);
        i++;
      }
    } else if (file === null) file = a;
  }
  if (file !== null) parts.unshift(command === 'hydro-info' ? `database ${safeText(file, 60)}` : file === '-' ? 'scenario on stdin' : `scenario file ${safeText(file, 60)}`);
  if (!parts.some((p) => p.startsWith('preset') || p.startsWith('scenario')) && command !== 'hydro-info' && command !== 'line' && command !== 'help') parts.unshift('the default scenario');
  return parts.join(', ') || 'no input';
}

export function invalidText(issues: readonly { path: string; message: string }[], what = 'scenario'): string {
  return `invalid ${what}:\n${issues.map((i) => `  ${i.path}: ${i.message}`).join('\n')}\n`;
}

/** The one line (or list, for an invalid scenario) for an error, and its exit code. */
export function exitForError(e: unknown, ctx: FailureContext, io: CliIo): number {
  const prefix = ctx.command === 'simulate' ? '' : `${ctx.command}: `;
  if (e instanceof OptionError || e instanceof UsageError) {
    io.stderr(`${prefix}${e.message}\n(every option: npm run simulate -- help ${ctx.command})\n`);
    return 2;
  }
  if (e instanceof InputError) { io.stderr(invalidText(e.issues)); return 2; }
  if (e instanceof OutputError) { io.stderr(`${prefix}${e.message}\n`); return 4; }
  if (e instanceof HydroReadError) { io.stderr(`${prefix}${ctx.command === 'hydro-info' ? '' : '--hydro: '}${e.message}\n`); return 2; }
  if (e instanceof NumericalError) {
    io.stderr(`${prefix}${e.message} (${inputOf(ctx.command, ctx.argv)})\n`);
    return 3;
  }
  const err = e instanceof Error ? e : new Error(String(e));
  const what = `${err.name}: ${err.message.split('\n')[0]}`;
  io.stderr(`${ctx.command}: internal error while ${phase} (${inputOf(ctx.command, ctx.argv)}): ${safeText(what, 300)}; `
    + (ctx.debug ? 'the trace follows\n' : 'run it again with --debug for the trace, and please report it\n'));
  if (ctx.debug) io.stderr(`${err.stack ?? what}\n`);
  return EXIT_INTERNAL;
}

/** Resets the phase at the start of a command (tests run many in one process). */
export function beginCommand(): void { phase = 'starting'; }
