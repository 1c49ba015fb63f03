/**
 * A new scenario's check in the worker (issue 26: the page's main thread only parses the link,
 * the file or the stored text): the structural limits, the validation with a build of each
 * timed change's state (validateSteps, the CLI's own) and the model build, in slices of at most
 * CHECK_SLICE_MS between the running scenario's ticks, so the run plays on and Pause, Stop, a
 * live edit or Cancel are taken meanwhile. It posts 'check-progress' (the timed changes checked)
 * and then 'checked': the complete scenario, or the refusals naming field, value and range. The
 * running simulation is not touched either way; the prepared model is kept for the 'load' of the
 * checked scenario that follows (no second check, no second build), and its validation is
 * remembered for Stop and Reset.
 */
import type { HydroDatabase } from '../physics/hydro/database.ts';
import { checkScenarioValue } from '../physics/scenario/limits.ts';
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';
import { rememberValidation, validateSteps } from '../physics/scenario/sections.ts';
import { prepareValidated, type Prepared, type PrepareResult } from '../physics/system/run.ts';
import type { FromWorker } from './protocol.ts';

/** Wall time of one slice of the check (ms): the worker answers other messages between slices. */
export const CHECK_SLICE_MS = 20;

export interface CheckEnv {
  post(msg: FromWorker): void;
  now(): number;
  setTimer(cb: () => void, ms: number): unknown;
  clearTimer(handle: unknown): void;
}

interface Running {
  readonly id: number;
  readonly steps: Generator<number, PrepareResult>;
  readonly total: number;
  readonly hydro: HydroDatabase | null;
  timer: unknown;
}

/** The checks of the scenario JSON: the structural limits, then the CLI's stepped validation, then the model build. */
function* checkSteps(input: unknown, hydro: HydroDatabase | null): Generator<number, PrepareResult> {
  const structure = checkScenarioValue(input);
  if (structure) return { ok: false, issues: [structure] };
  const valid = yield* validateSteps(input);
  if (!valid.ok) return { ok: false, issues: valid.issues };
  yield -1; // the model build is one piece: the slice before it ends here
  const prepared = prepareValidated(valid, { hydro });
  // The page loads the complete scenario next, and Stop and Reset load it again: validated once.
  if (prepared.ok) rememberValidation(prepared.value.scenarioJson, valid);
  return prepared;
}

export class ScenarioCheck {
  private running: Running | null = null;
  /** The last scenario checked and built, until a 'load' of it takes it (or the database or hull changes). */
  private ready: { readonly text: string; readonly prepared: Prepared; readonly hydro: HydroDatabase | null } | null = null;

  constructor(private readonly env: CheckEnv) {}

  /** Starts checking `scenario` (a check in progress is cancelled: its 'checked' says so). */
  start(id: number, scenario: unknown, hydro: HydroDatabase | null): void {
    this.cancel(null);
    const events = typeof scenario === 'object' && scenario !== null ? (scenario as { events?: unknown }).events : undefined;
    this.running = { id, steps: checkSteps(scenario, hydro), total: Array.isArray(events) ? events.length : 0, hydro, timer: null };
    this.env.post({ type: 'check-progress', id, done: 0, total: this.running.total });
    this.slice();
  }

  /** Cancels the check `id` (null: whichever runs); nothing is kept of it. */
  cancel(id: number | null): void {
    const r = this.running;
    if (!r || (id !== null && r.id !== id)) return;
    if (r.timer !== null) this.env.clearTimer(r.timer);
    this.running = null;
    r.steps.return({ ok: false, issues: [] });
    this.env.post({ type: 'checked', id: r.id, scenario: null, issues: [], cancelled: true });
  }

  /** The prepared model of the scenario just checked, once, when `scenario` is it (the same JSON text) and the database is the same. */
  take(scenario: unknown, hydro: HydroDatabase | null): Prepared | null {
    const ready = this.ready;
    if (!ready) return null;
    this.ready = null;
    let text: string;
    try { text = JSON.stringify(scenario); } catch { return null; }
    return text === ready.text && hydro === ready.hydro ? ready.prepared : null;
  }

  /** The database or the uploaded hull changed: a model built before is not the one a load would build. */
  forget(): void {
    this.ready = null;
  }

  private readonly slice = (): void => {
    const r = this.running;
    if (!r) return;
    r.timer = null;
    const until = this.env.now() + CHECK_SLICE_MS;
    let done = 0;
    try {
      for (;;) {
        const step = r.steps.next();
        if (step.done) { this.finish(r, step.value); return; }
        if (step.value >= 0) done = step.value + 1;
        if (this.env.now() >= until || step.value < 0) break;
      }
    } catch (e) {
      this.finish(r, { ok: false, issues: [{ path: '(scenario)', message: `the scenario could not be checked: ${e instanceof Error ? `${e.name}: ${e.message}` : String(e)}` }] });
      return;
    }
    if (done > 0) this.env.post({ type: 'check-progress', id: r.id, done, total: r.total });
    r.timer = this.env.setTimer(this.slice, 0);
  };

  private finish(r: Running, result: PrepareResult): void {
    this.running = null;
    if (result.ok) {
      this.ready = { text: JSON.stringify(result.value.scenarioJson), prepared: result.value, hydro: r.hydro };
      this.env.post({ type: 'checked', id: r.id, scenario: result.value.scenarioJson, issues: [], cancelled: false });
    } else {
      this.env.post({ type: 'checked', id: r.id, scenario: null, issues: result.issues as ValidationIssue[], cancelled: false });
    }
  }
}
