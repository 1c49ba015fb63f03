/**
 * The one interface through which external loads (waves, mooring, steady wind/current) enter the
 * equations of motion. The core never knows which models exist; a scenario builds a list of them.
 *
 * State layout everywhere in the core: x = [nu; eta; x_r] (12 numbers, MSS order, then the
 * radiation-memory states of a BEM model, VesselModel.stateSize in all)
 *   x[0..5]  = nu  = [u, v, w, p, q, r]       body-frame velocities (m/s, rad/s)
 *   x[6..11] = eta = [x, y, z, phi, theta, psi] NED position (m) and zyx Euler angles (rad)
 * Force models read only x[0..11]: output rows interpolate only those states.
 * Loads tau = [X, Y, Z, K, M, N] are in the body frame, moments about the body origin CO
 * (midships, centreline, calm waterline), z down (Fossen 2011, Sec. 3.3).
 */

/** Index of nu (velocities) inside the state vector. */
export const NU = 0;
/** Index of eta (pose) inside the state vector. */
export const ETA = 6;
/** Number of states of [nu; eta] (the whole state without radiation memory; see VesselModel.stateSize). */
export const STATE_SIZE = 12;

/** A message that the model is used outside its validity range, carried with the result. */
export interface ModelWarning {
  /** Stable machine-readable code, e.g. 'wave.steepness'. */
  readonly code: string;
  /** One sentence for a person: what, the value, and the range where the model holds. */
  readonly message: string;
}

/** A discrete event in a run (a mooring line parting, for example). */
export interface SimulationEvent {
  readonly t: number;
  readonly code: string;
  readonly message: string;
}

export interface ForceModel {
  /** Short name used as a prefix of its output channels. */
  readonly id: string;
  /**
   * Adds (+=) this model's generalized load to tau (length 6) at time t = time[0] for state x.
   * Called inside every right-hand-side evaluation: must not allocate, must not change state.
   * (The time comes in a one-element array because V8 boxes a number argument of a call it does
   * not inline: see integrator/dopri5.ts, Derivative.)
   */
  addLoads(tau: Float64Array, time: Float64Array, x: Float64Array): void;
  /** Names of the extra output channels (CSV columns) with units in the name, e.g. 'wave_elev_m'. */
  readonly channels: readonly string[];
  /** Writes this model's channel values at (t, x) into out[offset .. offset + channels.length). */
  sampleChannels(out: Float64Array, offset: number, t: number, x: Float64Array): void;
  /**
   * The same with t = time[0], used for output rows when present: allocation-free (a number
   * argument is boxed, see addLoads). Must not change any state the loads depend on.
   */
  sampleChannelsAt?(out: Float64Array, offset: number, time: Float64Array, x: Float64Array): void;
  /**
   * The run's output grid t_k = round((t0 + k interval) 1e9)/1e9, told by the simulation when the
   * model joins a run: a model may sample its rows on it by exact-enough recurrences (the wave
   * elevation, Sea.originElevationInto), re-anchored at fixed grid rows so that a row never
   * depends on which rows were sampled before it.
   */
  setOutputGrid?(t0: number, interval: number): void;
  /**
   * Called once after each accepted integration step. A model that changes discontinuously
   * (a line parts) does it here, pushes an event and returns true, so the integrator restarts
   * cleanly at t. Must return false when nothing changed.
   */
  afterStep?(t: number, x: Float64Array, events: SimulationEvent[]): boolean;
  /** The same with t = time[0], called instead when present (allocation-free, see addLoads). */
  afterStepAt?(time: Float64Array, x: Float64Array, events: SimulationEvent[]): boolean;
  /** Validity warnings known at set-up (more may be appended during a run). */
  readonly warnings: ModelWarning[];
  /**
   * Adds (+=) the model's load linearised about the pose eta (NED, zyx Euler angles) at rest: its
   * stiffness K = -d tau / d eta and damping B = -d tau / d nu (6x6 row-major; tau in body axes
   * about CO, N/m, N, N m/rad, N s/m ...). The seakeeping frame's RAOs take them into the run's
   * linear system (a mooring's stiffness and damping at wave frequency: hydro/motionRao.ts,
   * docs/hydrodynamics.md §4.6). Set-up work (may allocate, may change warm starts). Absent: the
   * model adds nothing the RAOs should know of.
   */
  addLinearisation?(eta: ArrayLike<number>, K: Float64Array, B: Float64Array): void;
}
