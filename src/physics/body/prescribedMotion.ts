/**
 * Prescribed motion (forced oscillation): DOF i of the pose follows eta_i(t) = eta0_i + a_i
 * sin(omega_i t + p_i) (NED position, zyx Euler angles), and with hold_others the other DOFs stay
 * at the start pose. The body's equations of motion then carry these as constraints on the pose
 * rates, eta_dot = J(eta) nu (Fossen 2011, Eq. 2.53): with G the constrained rows of J,
 *   M nu_dot = f + G^T lambda,   G nu_dot = b,
 *   b = eta_ddot_c - (J_dot nu)_c + 2 alpha (eta_dot_c - (J nu)_c) + alpha^2 (eta_c - eta)_c
 * (Baumgarte's stabilisation, alpha = 2 rad/s, against drift), solved by the Schur complement
 * (G M^-1 G^T) lambda = b - G M^-1 f. The free DOFs answer the loads as before; G^T lambda is the
 * load the motion takes to drive the body. Allocation-free per evaluation.
 */
import { sincos } from '../math/detmath.ts';

/** Baumgarte rate (rad/s) pulling a constrained DOF back onto its path. */
export const PRESCRIBED_STABILISATION = 2;

export interface PrescribedDof {
  /** 0..5: surge (x), sway (y), heave (z), roll, pitch, yaw of the NED pose. */
  readonly dof: number;
  /** Amplitude (m, rad). */
  readonly amplitude: number;
  readonly period: number;
  /** Phase (rad). */
  readonly phase: number;
}

export class PrescribedMotion {
  /** Constrained DOFs (indices into eta), in increasing order. */
  readonly constrained: Int32Array;
  readonly dofs: readonly PrescribedDof[];
  readonly holdOthers: boolean;
  /** The start pose eta0 (set by the build). */
  readonly base = new Float64Array(6);
  private readonly amp = new Float64Array(6);
  private readonly omega = new Float64Array(6);
  private readonly phase = new Float64Array(6);
  private readonly sc = new Float64Array(2);
  // Scratch of the constrained solve.
  readonly target = new Float64Array(18);
  readonly G: Float64Array;
  readonly S: Float64Array;
  readonly rhs: Float64Array;
  readonly MinvGt: Float64Array;
  /** G^T lambda of the last evaluation (body frame, about CO). */
  readonly load = new Float64Array(6);

  constructor(dofs: readonly PrescribedDof[], holdOthers: boolean) {
    this.dofs = dofs;
    this.holdOthers = holdOthers;
    const set = new Set<number>(dofs.map((d) => d.dof));
    if (holdOthers) for (let i = 0; i < 6; i++) set.add(i);
    this.constrained = Int32Array.from([...set].sort((a, b) => a - b));
    for (const d of dofs) {
      this.amp[d.dof] = d.amplitude;
      this.omega[d.dof] = (2 * Math.PI) / d.period;
      this.phase[d.dof] = d.phase;
    }
    const k = this.constrained.length;
    this.G = new Float64Array(6 * k);
    this.S = new Float64Array(k * k);
    this.rhs = new Float64Array(k);
    this.MinvGt = new Float64Array(6 * k);
  }

  /** Target pose, rate and acceleration at t into target[0..5], [6..11], [12..17]. */
  evaluateTarget(time: Float64Array): Float64Array {
    const t = time[0], out = this.target, sc = this.sc;
    for (let i = 0; i < 6; i++) {
      const a = this.amp[i];
      if (a === 0) { out[i] = this.base[i]; out[6 + i] = 0; out[12 + i] = 0; continue; }
      const w = this.omega[i];
      sincos(w * t + this.phase[i], sc, 0);
      out[i] = this.base[i] + a * sc[0];
      out[6 + i] = a * w * sc[1];
      out[12 + i] = -a * w * w * sc[0];
    }
    return out;
  }

  /** Target pose and rate at t = 0 (the start state), into eta (6) and rate (6). */
  start(eta: Float64Array, rate: Float64Array): void {
    const t = this.evaluateTarget(Float64Array.of(0));
    for (let i = 0; i < 6; i++) { eta[i] = t[i]; rate[i] = t[6 + i]; }
  }
}
