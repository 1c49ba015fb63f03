/**
 * When a CLI command stops early, for every command alike (the run, decay, rao, mooring-curve, and
 * the sweeps and calibrations to come): a signal (SIGINT 130, SIGTERM 143), the wall-clock limit
 * `--max-wall S` (exit 5), and the work budget checked before anything runs (`--allow-long`).
 * A command built as steps (a generator that yields after bounded work: a few integrator steps
 * or rows) calls `stop.check()` between them, so it stops within one slice of its limit.
 */
import { CLI_WORK_BUDGET_S, estimateWork } from '../physics/scenario/limits.ts';
import { validate, workShapeOf } from '../physics/scenario/sections.ts';
import type { CliIo } from './io.ts';

export const EXIT_LIMIT = 5;

/** Set by the signal handlers of an async run (130 or 143); null while the command may go on. */
export interface Interrupt { code: number | null }

/** A command's stop: a signal (through `interrupt`) or its wall-clock limit, whichever first. */
export class StopControl {
  code: number | null = null;
  /** Says why, as trailers begin: 'interrupted', 'stopped: wall-clock limit --max-wall 5 s reached'. */
  reason = 'interrupted';
  private readonly now: () => number;
  private readonly began: number;

  constructor(private readonly interrupt: Interrupt, io: CliIo, readonly maxWallS: number | undefined) {
    this.now = io.now ?? (() => performance.now());
    this.began = this.now();
  }

  /** Looks at the signals and the clock; true once the command must stop (code and reason set). */
  check(): boolean {
    if (this.code !== null) return true;
    if (this.interrupt.code !== null) { this.code = this.interrupt.code; this.reason = 'interrupted'; return true; }
    if (this.maxWallS !== undefined && this.now() - this.began >= this.maxWallS * 1000) {
      this.code = EXIT_LIMIT;
      this.reason = `stopped: wall-clock limit --max-wall ${this.maxWallS} s reached`;
      return true;
    }
    return false;
  }
}

/** The `--max-wall` and `--allow-long` options, the same in every command's table. */
export const MAX_WALL_OPTION = {
  name: 'max-wall', kind: 'number', value: 'S', unit: 's', default: 'none', min: 0, max: 1e7, example: '30',
  help: 'stop after this much wall-clock time (exit 5), keeping what is computed, with a trailer saying so',
} as const;
export const ALLOW_LONG_OPTION = {
  name: 'allow-long', kind: 'flag', example: '',
  help: `run work whose estimated wall time exceeds ${CLI_WORK_BUDGET_S} s (otherwise refused before it starts)`,
} as const;

/**
 * The work budget: `simulatedSeconds` of the scenario (its cost per simulated second from
 * estimateWork), divided over `parallel` threads; a message when beyond CLI_WORK_BUDGET_S without
 * --allow-long (exit 2), else null. An invalid scenario passes here (its validation says why).
 */
export function workBudgetRefusal(scenario: unknown, simulatedSeconds: number, what: string, allowLong: boolean, parallel = 1): string | null {
  if (allowLong) return null;
  const valid = validate(scenario);
  if (!valid.ok) return null;
  const work = estimateWork(workShapeOf(valid.scenario.values, valid.scenario.freeform));
  const wall = (work.wallPerSimSecond * simulatedSeconds) / Math.max(1, parallel) + work.eventsWall_s;
  if (!(wall > CLI_WORK_BUDGET_S)) return null;
  return `${what} is estimated to take about ${wall.toFixed(0)} s of wall time (${work.wallPerSimSecond.toPrecision(2)} s per simulated second for ${simulatedSeconds.toFixed(0)} simulated s${parallel > 1 ? ` over ${parallel} threads` : ''}), beyond the ${CLI_WORK_BUDGET_S} s budget: add --allow-long to run it anyway, or shorten it`;
}
