/** CLI subcommands beyond a plain run (line solver, statics, analysis). */
import type { CliIo } from './main.ts';

export type Subcommand = (args: readonly string[], io: CliIo) => number;

export const SUBCOMMANDS: Record<string, Subcommand> = {};

export function runSubcommand(name: string, args: readonly string[], io: CliIo): number {
  return SUBCOMMANDS[name](args, io);
}
