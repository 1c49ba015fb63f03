/**
 * A run: the vessel model, its integrator and the fixed output grid. Rows are sampled from the
 * dense output at t0 + k * interval (computed by multiplication, so the grid does not drift),
 * independent of the step sizes. The same class runs in the CLI and in the browser's worker.
 */
import { ETA, NU, type ModelWarning, type SimulationEvent } from './forceModel.ts';
import { DormandPrince54, type IntegrationFailure, type IntegratorStats } from './integrator/dopri5.ts';
import { deckEdgeAngle } from './restoring.ts';
import type { VesselModel } from './vesselModel.ts';

const RAD_TO_DEG = 180 / Math.PI;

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

export class Simulation {
  readonly model: VesselModel;
  readonly integrator: DormandPrince54;
  /** Column names: the motion columns, then each force model's channels. */
  readonly channels: readonly string[];
  readonly outputInterval: number;
  readonly t0: number;
  readonly events: SimulationEvent[] = [];
  readonly warnings: ModelWarning[];
  /** Set when the integration failed; the run stops there and keeps its rows. */
  failure: IntegrationFailure | null = null;
  private nextSample = 0;
  /** The last accepted step still has rows to emit, so its afterStep work has not run yet. */
  private stepPending = false;
  private readonly row: Float64Array;
  private readonly xs: Float64Array;
  private readonly sampleTime = new Float64Array(1);
  private readonly stepTime = new Float64Array(1);
  private readonly rollLimit: number;
  private readonly pitchLimit: number;
  private warnedLargeAngle = false;

  constructor(model: VesselModel, options: SimulationOptions) {
    this.model = model;
    this.t0 = options.t0;
    this.outputInterval = options.outputInterval;
    this.channels = [...MOTION_CHANNELS, ...model.forceModels.flatMap((m) => m.channels)];
    this.row = new Float64Array(this.channels.length);
    this.xs = new Float64Array(model.stateSize);
    this.integrator = new DormandPrince54(model.stateSize, (time, y, dy) => model.derivativeAt(time, y, dy), {
      rtol: options.rtol, atol: options.atol, maxStep: options.maxStep, maxSteps: options.maxSteps,
    });
    this.warnings = model.forceModels.flatMap((m) => m.warnings);
    const p = model.particulars;
    this.rollLimit = deckEdgeAngle(p.breadth, p.draft, p.depth);
    this.pitchLimit = deckEdgeAngle(p.length, p.draft, p.depth);
    const start = this.integrator.reset(options.t0, options.x0);
    if (!start.ok) this.failure = start.failure;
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
   * With `maxSteps` it also returns (true) after that many steps, so that a caller can look at
   * its clock; calling again with the same tEnd continues exactly as one call would
   * (`reached(tEnd)` says whether it got there).
   */
  advance(tEnd: number, onRow: (row: Float64Array) => void, maxSteps = Infinity): boolean {
    if (this.failure) return false;
    const integ = this.integrator;
    const eps = 1e-9 * this.outputInterval;
    for (let steps = 0; ; steps++) {
      this.emitUpTo(onRow, tEnd);
      if (this.nextSampleTime > tEnd + eps) return true;
      if (steps >= maxSteps) return true;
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
    const t = time[0];
    out[0] = t;
    out[1] = x[ETA]; out[2] = x[ETA + 1]; out[3] = x[ETA + 2];
    out[4] = x[ETA + 3] * RAD_TO_DEG; out[5] = x[ETA + 4] * RAD_TO_DEG; out[6] = x[ETA + 5] * RAD_TO_DEG;
    out[7] = x[NU]; out[8] = x[NU + 1]; out[9] = x[NU + 2];
    out[10] = x[NU + 3] * RAD_TO_DEG; out[11] = x[NU + 4] * RAD_TO_DEG; out[12] = x[NU + 5] * RAD_TO_DEG;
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
      const ts = Math.round((this.t0 + this.nextSample * this.outputInterval) * 1e9) / 1e9;
      if (ts > integ.t + eps || ts > tEnd + eps) return;
      clock[0] = Math.max(Math.min(ts, integ.t), integ.tPrev);
      integ.interpolateAt(this.xs, clock);
      clock[0] = ts;
      this.writeRow(this.row, clock, this.xs);
      onRow(this.row);
      this.nextSample++;
    }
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
