/**
 * A run: the vessel model, its integrator and the fixed output grid. Rows are sampled from the
 * dense output at t0 + k * interval (computed by multiplication, so the grid does not drift),
 * independent of the step sizes. The same class runs in the CLI and in the browser's worker.
 */
import { ETA, NU, STATE_SIZE, type ModelWarning, type SimulationEvent } from '../body/forceModel.ts';
import { DormandPrince54, STABILITY_SAFETY, dopri5StableStep, type Derivative, type IntegrationFailure, type IntegratorStats } from '../integrator/dopri5.ts';
import { deckEdgeAngle } from '../body/restoring.ts';
import type { VesselModel } from '../body/vesselModel.ts';
import { BodySystem } from './bodySystem.ts';
import { connectionRunaway } from './runaway.ts';

const RAD_TO_DEG = 180 / Math.PI;
export { STABILITY_SAFETY };

/**
 * Bounds of a floating body's motion beyond which it has run away (an unstable floating position,
 * a line that explodes, negative damping): nothing that floats moves at 100 m/s or turns at
 * 20 rad/s (3 turns a second), nor sinks or flies 1 km. The run stops there with an integration
 * failure ('runaway') naming the state and the likely cause, keeping its rows, instead of
 * integrating an exponential growth with ever shorter steps until the numbers overflow.
 */
export const RUNAWAY_SPEED_M_S = 100;
export const RUNAWAY_RATE_RAD_S = 20;
export const RUNAWAY_HEAVE_M = 1000;

/**
 * The largest step that keeps h p inside DOPRI5's stability region for every pole p of the
 * model's linear radiation memory (times STABILITY_SAFETY); Infinity without memory. Beyond it
 * the error controller finds the limit by itself, but only through steps whose unstable growth
 * it tolerates up to the states' absolute tolerances: noise, seen as a rest state that drifts.
 */
export function stableStepLimit(model: VesselModel): number {
  let h = Infinity;
  for (const p of model.radiation?.poles() ?? []) h = Math.min(h, dopri5StableStep(p.re, p.im));
  return STABILITY_SAFETY * h;
}

/** The motion columns of every row (units in the names; angles in degrees at this boundary). */
export const MOTION_CHANNELS: readonly string[] = [
  't_s', 'x_m', 'y_m', 'z_m', 'roll_deg', 'pitch_deg', 'yaw_deg',
  'u_m_s', 'v_m_s', 'w_m_s', 'p_deg_s', 'q_deg_s', 'r_deg_s',
];

export interface SimulationOptions {
  readonly t0: number;
  readonly x0: ArrayLike<number>;
  readonly outputInterval: number;
  readonly rtol: ArrayLike<number>;
  readonly atol: ArrayLike<number>;
  readonly maxStep: number;
  readonly maxSteps: number;
}

/**
 * Discrete changes at given times (live edits, scenario `events`), applied between integrator
 * steps by the same code in the CLI and in the browser's worker. A change reached inside a step
 * is applied at its exact time from the step's dense output, the rest of the step is dropped and
 * the integrator restarts there (like a line parting), so the rows do not depend on how the run
 * is sliced, nor on whether the change was known from the start or added while running.
 */
export interface ScheduledChanges {
  /**
   * Time of the next pending change in element 0 (Infinity when none), kept current by the
   * schedule. An array, not a number: a double returned by a call is boxed (hot path).
   */
  readonly nextTime: Float64Array;
  /**
   * Applies every change due at t to the simulation: may replace the model (replaceModel, same
   * channels) and edit the state x (12) in place. Returns an error message if it could not.
   */
  applyDue(t: number, x: Float64Array, sim: Simulation): string | null;
}

export class Simulation {
  /**
   * The current model (a scheduled change may replace it: replaceModel). In a system of bodies
   * (`system`), the first floating body's.
   */
  model: VesselModel;
  /** The system of bodies and connections when the run is one (bodySystem.ts), else null: a lone vessel. */
  readonly system: BodySystem | null;
  readonly integrator: DormandPrince54;
  /** Column names: the motion columns, then each force model's channels. */
  readonly channels: readonly string[];
  readonly outputInterval: number;
  readonly t0: number;
  readonly events: SimulationEvent[] = [];
  readonly warnings: ModelWarning[];
  /** Set when the integration failed; the run stops there and keeps its rows. */
  failure: IntegrationFailure | null = null;
  /**
   * Whether rows carry the force models' channels (false: the motion columns only, the others left
   * as they were: for a caller that reads motions only, the twin's residuals, a row of a large sea
   * costing as much as a step). A lone vessel's; rows sample without changing any state, so the
   * motions are the same bits either way.
   */
  rowForceChannels = true;
  private nextSample = 0;
  /** The last accepted step still has rows to emit, so its afterStep work has not run yet. */
  private stepPending = false;
  private readonly row: Float64Array;
  private readonly xs: Float64Array;
  private readonly sampleTime = new Float64Array(1);
  private readonly stepTime = new Float64Array(1);
  private rollLimit: number;
  private pitchLimit: number;
  private warnedLargeAngle = false;
  private changes: ScheduledChanges | null = null;
  private readonly changeState: Float64Array;
  private readonly bound = Float64Array.of(Infinity);
  /** Work units (steps and rows) the current advance call may still do. */
  private readonly workLeft = Float64Array.of(Infinity);
  /** The scenario's solver.max_step_s (the integrator may be held below it: stableStepLimit). */
  private readonly userMaxStep: number;

  constructor(modelOrSystem: VesselModel | BodySystem, options: SimulationOptions) {
    const system = modelOrSystem instanceof BodySystem ? modelOrSystem : null;
    const model = system ? system.bodies.find((b) => b.model)?.model : modelOrSystem as VesselModel;
    if (!model) throw new Error('a system needs at least one floating body');
    this.system = system;
    this.model = model;
    this.t0 = options.t0;
    this.outputInterval = options.outputInterval;
    this.channels = system ? system.channels : [...MOTION_CHANNELS, ...model.forceModels.flatMap((m) => m.channels)];
    this.row = new Float64Array(this.channels.length);
    const n = system ? system.stateSize : model.stateSize;
    this.xs = new Float64Array(n);
    this.changeState = new Float64Array(n);
    const derivative: Derivative = system
      ? (time, y, dy) => system.derivativeAt(time, y, dy)
      : (time, y, dy) => this.model.derivativeAt(time, y, dy);
    this.integrator = new DormandPrince54(n, derivative, {
      rtol: options.rtol, atol: options.atol, maxStep: Math.min(options.maxStep, system ? system.stableStep() : stableStepLimit(model)), maxSteps: options.maxSteps,
    });
    this.userMaxStep = options.maxStep;
    this.warnings = system ? system.allWarnings() : model.forceModels.flatMap((m) => m.warnings);
    this.rollLimit = 0; this.pitchLimit = 0;
    this.setLimits();
    this.tellOutputGrid();
    const start = this.integrator.reset(options.t0, options.x0);
    if (!start.ok) this.failure = start.failure;
  }

  private setLimits(): void {
    const p = this.model.particulars;
    this.rollLimit = deckEdgeAngle(p.breadth, p.draft, p.depth);
    this.pitchLimit = deckEdgeAngle(p.length, p.draft, p.depth);
  }

  /** Installs the schedule of timed changes (see ScheduledChanges). */
  scheduleChanges(changes: ScheduledChanges | null): void { this.changes = changes; }

  /** The installed schedule, if any. */
  get scheduledChanges(): ScheduledChanges | null { return this.changes; }

  /**
   * Earliest time at which a change added now can take effect so that a run that knew it from the
   * start gives the same rows: the first output-grid time not yet emitted and strictly after the
   * integrator's time (at it only right after a (re)start, when no step has been taken).
   */
  get earliestChangeTime(): number {
    const integ = this.integrator;
    let k = this.nextSample;
    for (;;) {
      const t = this.gridTime(k);
      if (t > integ.t || (t === integ.t && integ.tPrev === integ.t)) return t;
      k++;
    }
  }

  /** Swaps in a rebuilt model (a live change); its output channels must be the same. */
  replaceModel(model: VesselModel): void {
    if (this.system) throw new Error('a live change of a system of bodies and connections needs a reset (not supported while running)');
    if (model.stateSize !== this.model.stateSize) {
      throw new Error(`a change cannot alter the number of states (${this.model.stateSize} -> ${model.stateSize}, e.g. the radiation memory of a new database): reset instead`);
    }
    const channels = [...MOTION_CHANNELS, ...model.forceModels.flatMap((m) => m.channels)];
    if (channels.length !== this.channels.length || channels.some((c, i) => c !== this.channels[i])) {
      throw new Error(`a change cannot alter the output columns (${this.channels.length} -> ${channels.length})`);
    }
    this.model = model;
    this.integrator.setMaxStep(Math.min(this.userMaxStep, stableStepLimit(model)));
    this.setLimits();
    this.tellOutputGrid();
  }

  private tellOutputGrid(): void {
    for (const m of this.system ? this.system.forceModels : this.model.forceModels) m.setOutputGrid?.(this.t0, this.outputInterval);
  }

  /** Simulated time reached. */
  get time(): number { return this.integrator.t; }

  /** Time of the next row on the output grid. */
  get nextSampleTime(): number { return this.gridTime(this.nextSample); }

  /** Grid time k, rounded to 1e-9 s so that 398 * 0.05 prints as 19.9 and not 19.900000000000002. */
  private gridTime(k: number): number {
    return Math.round((this.t0 + k * this.outputInterval) * 1e9) / 1e9;
  }
  // (emitUpTo repeats this expression inline: a call returning a double would box it.)

  /**
   * Emits (through onRow, with a reused buffer: copy it) every grid row with time <= tEnd,
   * integrating as far as needed. The integrator's steps never depend on tEnd: it steps past
   * tEnd when a row needs it and keeps that state, so advancing in many slices (the browser)
   * gives bit-identical rows to one call (the CLI). Sampling a row changes no state. Returns false if the integration failed
   * (see `failure`); the rows before the failure have been emitted.
   * With `maxSteps` it also returns (true) after that much work (steps and rows, one unit each), so that a caller can look at
   * its clock; calling again with the same tEnd continues exactly as one call would
   * (`reached(tEnd)` says whether it got there).
   */
  advance(tEnd: number, onRow: (row: Float64Array) => void, maxSteps = Infinity): boolean {
    this.endReached = false;
    if (this.failure) return false;
    // The work of one call: steps and rows, each one unit (a row of many wave components can cost
    // more than a step), so a caller's look at its clock comes after bounded work either way.
    this.workLeft[0] = maxSteps;
    if (this.changes !== null) return this.advanceWithChanges(tEnd, onRow);
    const integ = this.integrator;
    const eps = 1e-9 * this.outputInterval;
    for (;;) {
      this.emitUpTo(onRow, tEnd);
      if (this.nextSampleTime > tEnd + eps) { this.endReached = true; return true; }
      if (this.workLeft[0] <= 0) return true;
      this.workLeft[0]--;
      // Every row of the last step is out: finish that step, then take the next one.
      if (this.stepPending && !this.finishStep()) return false;
      const outcome = integ.step(Infinity);
      if (!outcome.ok) {
        this.failure = outcome.failure;
        return false;
      }
      this.stepPending = true;
    }
  }

  /**
   * advance() with scheduled changes (a separate loop: the plain one stays as small as it was).
   * The step tail (finish, step, failure) is written in both loops on purpose: moved into a shared
   * method it made the closed-form presets allocate per step (tests/core/allocation.test.ts).
   */
  private advanceWithChanges(tEnd: number, onRow: (row: Float64Array) => void): boolean {
    const integ = this.integrator;
    const eps = 1e-9 * this.outputInterval;
    for (;;) {
      const tChange = this.changes ? this.changes.nextTime[0] : Infinity;
      // Rows before a pending change come from the steps as taken.
      this.bound[0] = tChange;
      this.emitBefore(onRow, tEnd);
      if (this.nextSampleTime > tEnd + eps) { this.endReached = true; return true; }
      // Out of work with rows before the change still to emit: the next call goes on from here.
      if (this.workLeft[0] <= 0) return true;
      if (tChange <= integ.t) {
        // The change lies inside (or at the end of) the last step and every row before it is
        // out: it applies at tChange, and the rest of that step, with its end-of-step work, is
        // dropped (see ScheduledChanges).
        this.stepPending = false;
        if (!this.applyChanges(tChange)) return false;
        // A change rebuilds the model (tens of ms with a large sea): a caller that bounds its work
        // looks at its clock after each.
        if (this.workLeft[0] !== Infinity) this.workLeft[0] = 0;
        continue;
      }
      this.workLeft[0]--;
      // Every row of the last step is out: finish that step, then take the next one.
      if (this.stepPending && !this.finishStep()) return false;
      const outcome = integ.step(Infinity);
      if (!outcome.ok) {
        this.failure = outcome.failure;
        return false;
      }
      this.stepPending = true;
    }
  }

  private applyChanges(t: number): boolean {
    const integ = this.integrator;
    const x = this.changeState;
    this.sampleTime[0] = Math.max(t, integ.tPrev);
    integ.interpolateAt(x, this.sampleTime);
    const error = this.changes ? this.changes.applyDue(t, x, this) : null;
    if (error !== null) {
      this.failure = { reason: 'change-failed', t, message: error };
      return false;
    }
    const restart = integ.restartAt(t, x);
    if (!restart.ok) { this.failure = restart.failure; return false; }
    return true;
  }

  /**
   * Whether the last advance call emitted every row up to its tEnd (reached(tEnd) without a call
   * per slice: a slice-by-slice driver, the CLI, looks at this boolean instead).
   */
  endReached = false;

  /** Whether every row up to tEnd has been emitted. */
  reached(tEnd: number): boolean {
    return this.nextSampleTime > tEnd + 1e-9 * this.outputInterval;
  }

  /**
   * The end-of-step work (validity checks, afterStep: a line parting and the restart it needs).
   * It runs only once every row inside the step has been emitted, whichever advance call emits
   * them, so rows are sampled before any model changes at the step's end and the order of all
   * state changes is the same however the run is sliced (docs/determinism.md).
   */
  private finishStep(): boolean {
    this.stepPending = false;
    const integ = this.integrator;
    const system = this.system;
    if (system !== null) return this.finishSystemStep(system);
    if (this.runaway(integ.y)) return false;
    this.checkValidity(integ.y);
    let changed = false;
    const models = this.model.forceModels;
    for (let i = 0; i < models.length; i++) {
      const m = models[i];
      if (m.afterStepAt) {
        this.stepTime[0] = integ.t;
        if (m.afterStepAt(this.stepTime, integ.y, this.events)) changed = true;
      } else if (m.afterStep && m.afterStep(integ.t, integ.y, this.events)) changed = true;
    }
    if (changed) {
      const restart = integ.restart();
      if (!restart.ok) { this.failure = restart.failure; return false; }
    }
    return true;
  }

  /** finishStep for a system of bodies: its own checks and end-of-step work, and its new warnings. */
  private finishSystemStep(system: BodySystem): boolean {
    const integ = this.integrator;
    const offsets = system.offsets, bodies = system.bodies;
    for (let k = 0; k < offsets.length; k++) {
      if (offsets[k] >= 0 && this.runaway(integ.y, offsets[k], bodies.length > 1 ? bodies[k].name : null)) return false;
    }
    const line = connectionRunaway(system.connections, integ.y);
    if (line !== null) {
      this.failure = { reason: 'runaway', t: integ.t, message: `integration stopped at t = ${integ.t} s: runaway: ${line}` };
      return false;
    }
    system.checkValidity(integ.t, integ.y, this.warnings, this.events);
    this.stepTime[0] = integ.t;
    const changed = system.afterStepAt(this.stepTime, integ.y, this.events, this.warnings);
    if (changed) {
      const restart = integ.restart();
      if (!restart.ok) { this.failure = restart.failure; return false; }
    }
    return true;
  }

  /** Time of the last row emitted (-Infinity before the first). */
  get lastRowTime(): number {
    return this.nextSample === 0 ? -Infinity : this.gridTime(this.nextSample - 1);
  }

  /** Writes the row for time t and state x into out (length channels.length). */
  sampleRow(out: Float64Array, t: number, x: Float64Array): Float64Array {
    this.sampleTime[0] = t;
    return this.writeRow(out, this.sampleTime, x);
  }

  private writeRow(out: Float64Array, time: Float64Array, x: Float64Array): Float64Array {
    if (this.system !== null) { this.system.writeRow(out, time, x, this.rowForceChannels); return out; }
    const t = time[0];
    out[0] = t;
    out[1] = x[ETA]; out[2] = x[ETA + 1]; out[3] = x[ETA + 2];
    out[4] = x[ETA + 3] * RAD_TO_DEG; out[5] = x[ETA + 4] * RAD_TO_DEG; out[6] = x[ETA + 5] * RAD_TO_DEG;
    out[7] = x[NU]; out[8] = x[NU + 1]; out[9] = x[NU + 2];
    out[10] = x[NU + 3] * RAD_TO_DEG; out[11] = x[NU + 4] * RAD_TO_DEG; out[12] = x[NU + 5] * RAD_TO_DEG;
    if (!this.rowForceChannels) return out;
    let offset = MOTION_CHANNELS.length;
    const models = this.model.forceModels;
    for (let i = 0; i < models.length; i++) {
      const m = models[i];
      if (m.sampleChannelsAt) m.sampleChannelsAt(out, offset, time, x);
      else m.sampleChannels(out, offset, t, x);
      offset += m.channels.length;
    }
    return out;
  }

  /** State at any time inside the last accepted step (dense output), e.g. for a display frame. */
  stateAt(out: Float64Array, t: number): Float64Array {
    return this.integrator.interpolate(out, t);
  }

  get stats(): Readonly<IntegratorStats> { return this.integrator.stats; }

  /** Emits every grid row up to min(integrator time, tEnd) (allocation-free: times live in arrays). */
  private emitUpTo(onRow: (row: Float64Array) => void, tEnd: number): void {
    const integ = this.integrator;
    const eps = 1e-9 * this.outputInterval;
    const clock = this.sampleTime;
    for (;;) {
      if (this.workLeft[0] <= 0) return;
      const ts = Math.round((this.t0 + this.nextSample * this.outputInterval) * 1e9) / 1e9;
      if (ts > integ.t + eps || ts > tEnd + eps) return;
      clock[0] = Math.max(Math.min(ts, integ.t), integ.tPrev);
      this.interpolateRow(clock);
      clock[0] = ts;
      this.writeRow(this.row, clock, this.xs);
      onRow(this.row);
      this.nextSample++;
      this.workLeft[0]--;
    }
  }

  /** Rows before this.bound[0] only (a pending change); in an array, as a number argument is boxed. */
  private emitBefore(onRow: (row: Float64Array) => void, tEnd: number): void {
    const integ = this.integrator;
    const tBefore = this.bound[0];
    const eps = 1e-9 * this.outputInterval;
    const clock = this.sampleTime;
    for (;;) {
      if (this.workLeft[0] <= 0) return;
      const ts = Math.round((this.t0 + this.nextSample * this.outputInterval) * 1e9) / 1e9;
      if (ts > integ.t + eps || ts > tEnd + eps || ts >= tBefore - eps) return;
      clock[0] = Math.max(Math.min(ts, integ.t), integ.tPrev);
      this.interpolateRow(clock);
      clock[0] = ts;
      this.writeRow(this.row, clock, this.xs);
      onRow(this.row);
      this.nextSample++;
      this.workLeft[0]--;
    }
  }

  /**
   * The states a row reads into xs, from the dense output: nu and eta (not the radiation memory,
   * which no channel reads: 96 of the 108 states with the built-in database).
   */
  private interpolateRow(clock: Float64Array): void {
    const integ = this.integrator;
    if (this.system !== null) {
      const r = this.system.rowStates;
      for (let i = 0; i < r.length; i += 2) integ.interpolateRangeAt(this.xs, clock, r[i], r[i + 1]);
      return;
    }
    integ.interpolateRangeAt(this.xs, clock, 0, STATE_SIZE);
  }

  /**
   * Stops the run (failure 'runaway') when the state is beyond the RUNAWAY_* bounds: the block at
   * offset o (a body of a system: its name in the message).
   */
  private runaway(x: Float64Array, o = 0, body: string | null = null): boolean {
    let which = -1;
    for (let i = 0; i < 3; i++) if (!(Math.abs(x[o + NU + i]) <= RUNAWAY_SPEED_M_S)) which = i;
    for (let i = 3; i < 6; i++) if (!(Math.abs(x[o + NU + i]) <= RUNAWAY_RATE_RAD_S)) which = i;
    if (which < 0 && Math.abs(x[o + ETA + 2]) <= RUNAWAY_HEAVE_M) return false;
    const t = this.integrator.t;
    const names = ['surge velocity u', 'sway velocity v', 'heave velocity w', 'roll rate p', 'pitch rate q', 'yaw rate r'];
    const what = which < 0
      ? `heave z = ${x[o + ETA + 2].toPrecision(4)} m is beyond +-${RUNAWAY_HEAVE_M} m`
      : which < 3
        ? `${names[which]} = ${x[o + NU + which].toPrecision(4)} m/s is beyond +-${RUNAWAY_SPEED_M_S} m/s`
        : `${names[which]} = ${(x[o + NU + which] * RAD_TO_DEG).toPrecision(4)} deg/s is beyond +-${(RUNAWAY_RATE_RAD_S * RAD_TO_DEG).toFixed(0)} deg/s (${RUNAWAY_RATE_RAD_S} rad/s)`;
    const unstable = this.warnings.find((w) => w.code === 'hydro.unstable_floating_position');
    const cause = unstable
      ? `the floating position is unstable in ${unstable.message.split(': the floating position is unstable in ')[1]?.split(': the body')[0] ?? 'roll or pitch'} (warning hydro.unstable_floating_position)`
      : 'check the restoring (an unstable floating position), the mooring lines and the loads';
    this.failure = {
      reason: 'runaway', t,
      message: `integration stopped at t = ${t} s: runaway: ${body !== null ? `body '${body}': ` : ''}${what}: the motion grows without bound; ${cause}`,
    };
    return true;
  }

  private checkValidity(x: Float64Array): void {
    if (this.warnedLargeAngle) return;
    const roll = Math.abs(x[ETA + 3]), pitch = Math.abs(x[ETA + 4]);
    if (roll > this.rollLimit || pitch > this.pitchLimit) {
      this.warnedLargeAngle = true;
      const which = roll > this.rollLimit
        ? `roll ${(roll * RAD_TO_DEG).toFixed(1)} deg passed the deck-edge/bilge angle ${(this.rollLimit * RAD_TO_DEG).toFixed(1)} deg`
        : `pitch ${(pitch * RAD_TO_DEG).toFixed(1)} deg passed the deck-edge/bilge angle ${(this.pitchLimit * RAD_TO_DEG).toFixed(1)} deg`;
      const message = `at t = ${this.integrator.t.toFixed(2)} s ${which}: the wall-sided hydrostatics no longer hold`;
      this.warnings.push({ code: 'restoring.large_angle', message });
      this.events.push({ t: this.integrator.t, code: 'restoring.large_angle', message });
    }
  }
}
