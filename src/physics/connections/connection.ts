/**
 * What joins bodies to each other and to the world: the interface every connection (hawser,
 * fender, dynamic line, catenary line between a body and the seabed) implements, and the bodies'
 * kinematics they read. The system (system/bodySystem.ts) fills the kinematics from its state,
 * asks every connection for its loads (and, for a dynamic line, its state derivatives), and hands
 * each body the sum of the loads on it.
 *
 * Frames: NED for positions, velocities and forces in the world; body k's frame {b} (x forward, y
 * starboard, z down, origin CO) for its attachment points and for the loads on it, moments about
 * its origin. Body index -1 is the world: a fixed point (an anchor, a bollard on a quay given in
 * NED); a fixed body (a quay, a pier) is a body with a constant pose and no states.
 */
import type { ModelWarning, SimulationEvent } from '../body/forceModel.ts';

/** The world (fixed points given in NED). */
export const WORLD = -1;

/**
 * The bodies at one evaluation: per body k its pose eta (NED position of its origin and zyx
 * Euler angles), rotation R (body to NED, row-major 3 x 3) and body-frame velocity nu (zero for
 * a fixed body), and the load the connections put on it (body frame, about its origin).
 */
export class BodyKinematics {
  readonly count: number;
  readonly eta: Float64Array;
  readonly R: Float64Array;
  readonly nu: Float64Array;
  /** Loads of the connections on each body, [X, Y, Z, K, M, N] per body, accumulated by applyForce. */
  readonly load: Float64Array;

  constructor(count: number) {
    this.count = count;
    this.eta = new Float64Array(6 * count);
    this.R = new Float64Array(9 * count);
    this.nu = new Float64Array(6 * count);
    this.load = new Float64Array(6 * count);
  }
}

/** A point of a body (its frame, m) or of the world (NED, m, body = WORLD). */
export interface Attachment {
  readonly body: number;
  readonly point: readonly [number, number, number];
}

/** Position (NED) of attachment point p of `body` into out[o..o+2]. */
export function pointPosition(kin: BodyKinematics, body: number, p: ArrayLike<number>, out: Float64Array, o: number): void {
  if (body < 0) { out[o] = p[0]; out[o + 1] = p[1]; out[o + 2] = p[2]; return; }
  const R = kin.R, r = 9 * body, e = 6 * body, eta = kin.eta;
  out[o] = eta[e] + R[r] * p[0] + R[r + 1] * p[1] + R[r + 2] * p[2];
  out[o + 1] = eta[e + 1] + R[r + 3] * p[0] + R[r + 4] * p[1] + R[r + 5] * p[2];
  out[o + 2] = eta[e + 2] + R[r + 6] * p[0] + R[r + 7] * p[1] + R[r + 8] * p[2];
}

/** Velocity (NED) of attachment point p of `body` into out[o..o+2]: R (v + omega x p). */
export function pointVelocity(kin: BodyKinematics, body: number, p: ArrayLike<number>, out: Float64Array, o: number): void {
  if (body < 0) { out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; return; }
  const R = kin.R, r = 9 * body, n = 6 * body, nu = kin.nu;
  const px = p[0], py = p[1], pz = p[2];
  const vx = nu[n] + nu[n + 4] * pz - nu[n + 5] * py;
  const vy = nu[n + 1] + nu[n + 5] * px - nu[n + 3] * pz;
  const vz = nu[n + 2] + nu[n + 3] * py - nu[n + 4] * px;
  out[o] = R[r] * vx + R[r + 1] * vy + R[r + 2] * vz;
  out[o + 1] = R[r + 3] * vx + R[r + 4] * vy + R[r + 5] * vz;
  out[o + 2] = R[r + 6] * vx + R[r + 7] * vy + R[r + 8] * vz;
}

/**
 * Adds the force F (NED, F[fo..fo+2]) acting at attachment point p of `body` to that body's load:
 * f = R^T F and the moment p x f about its origin. Nothing for the world.
 */
export function applyForce(kin: BodyKinematics, body: number, p: ArrayLike<number>, F: ArrayLike<number>, fo: number, sign = 1): void {
  if (body < 0) return;
  const R = kin.R, r = 9 * body, l = kin.load, o = 6 * body;
  const Fx = sign * F[fo], Fy = sign * F[fo + 1], Fz = sign * F[fo + 2];
  const bx = R[r] * Fx + R[r + 3] * Fy + R[r + 6] * Fz;
  const by = R[r + 1] * Fx + R[r + 4] * Fy + R[r + 7] * Fz;
  const bz = R[r + 2] * Fx + R[r + 5] * Fy + R[r + 8] * Fz;
  l[o] += bx; l[o + 1] += by; l[o + 2] += bz;
  l[o + 3] += p[1] * bz - p[2] * by;
  l[o + 4] += p[2] * bx - p[0] * bz;
  l[o + 5] += p[0] * by - p[1] * bx;
}

export type ConnectionKind = 'hawser' | 'fender' | 'dynamic-line' | 'radiation';

export interface Connection {
  /** Display name ('bow breast'). */
  readonly name: string;
  readonly kind: ConnectionKind;
  /** Output channels (CSV columns), units in the names. */
  readonly channels: readonly string[];
  readonly warnings: ModelWarning[];
  /** The bodies it joins (for drawing and inspection): its two ends. */
  readonly ends: readonly [Attachment, Attachment];
  /** Number of states it integrates with the system (0 for a massless connection). */
  readonly stateCount: number;
  /** Offset of its states in the system's state vector (set by the system). */
  stateOffset: number;
  /**
   * Adds its loads to kin.load and writes its state derivatives into dx (null: loads only).
   * Called at every evaluation of the right-hand side: must not allocate.
   */
  evaluate(kin: BodyKinematics, x: Float64Array, dx: Float64Array | null): void;
  /** Its channels from the last evaluate into out[offset ..]. */
  writeChannels(out: Float64Array, offset: number): void;
  /** Once after each accepted step (a line or hawser parting): true when it changed discontinuously. */
  afterStep?(t: number, kin: BodyKinematics, x: Float64Array, events: SimulationEvent[]): boolean;
  /** Its states at the start (a dynamic line's static shape between its ends), into x. Set-up work. */
  initialise?(kin: BodyKinematics, x: Float64Array): void;
  /** Per-state tolerances into atol/rtol at its offset. */
  tolerances?(atol: number[], rtol: number[], rtolRun: number): void;
  /** The largest step its own dynamics keep stable (s); Infinity when none. */
  stableStep?(): number;
  /**
   * Its shape for drawing: (x, y, z) NED triples from end 0 to end 1 from the last evaluate into
   * out; returns the number of points (2 for a straight hawser).
   */
  shape(out: Float64Array): number;
  /** Largest number of points shape() writes. */
  readonly shapePoints: number;
  /** The force it puts on end 0 and end 1 (NED, N) from the last evaluate: [F0, F1] into out (6). */
  endForces(out: Float64Array): void;
}
