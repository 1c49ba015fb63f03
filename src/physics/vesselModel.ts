/**
 * The 6-DOF equations of motion in body coordinates (Fossen 2011, Eqs. 7.190-7.191):
 *   nu_dot  = M^-1 [ tau - C_RB(nu) nu - C_A(nu) nu - D(nu) nu - g(eta) ]
 *   eta_dot = J(eta) nu
 * with M = M_RB + M_A constant and inverted once at set-up (linalg.ts invert, mathjs's algorithm). C_A keeps all its terms,
 * Munk moments included (documented choice, docs/conventions.md). tau collects every ForceModel.
 */
import type { ForceModel } from './forceModel.ts';

// Offsets of nu and eta in x (forceModel.ts); local so the hot loop reads plain constants.
const NU = 0;
const ETA = 6;
import { EULER_SINGULARITY_COS } from './kinematics.ts';
import { coriolisTimesNu, rigidBodyMassMatrix } from './rigidBody.ts';
import { invert } from './linalg.ts';
import { Restoring, type RestoringKind } from './restoring.ts';
import type { BargeParticulars, Environment } from './vessel.ts';
import { sincos } from './detmath.ts';

export interface VesselModelConfig {
  readonly particulars: BargeParticulars;
  readonly environment: Environment;
  /** Added mass M_A about CO, 6x6 row-major (symmetric). */
  readonly addedMass: Float64Array;
  /** Linear damping D_L, 6x6 row-major (N s/m, N m s). */
  readonly linearDamping: Float64Array;
  /** Quadratic damping: load_i = -quadraticDamping[i] |nu_i| nu_i (N s^2/m^2, N m s^2). */
  readonly quadraticDamping: Float64Array;
  readonly restoring: RestoringKind;
  readonly forceModels: readonly ForceModel[];
}

export class VesselModel {
  /** M_RB (Fossen Eq. 3.44), M_A, M = M_RB + M_A and its inverse, 6x6 row-major. */
  readonly M_RB: Float64Array;
  readonly M_A: Float64Array;
  readonly M: Float64Array;
  readonly Minv: Float64Array;
  readonly D_L: Float64Array;
  readonly D_Q: Float64Array;
  readonly restoring: Restoring;
  readonly forceModels: readonly ForceModel[];
  readonly particulars: BargeParticulars;
  readonly environment: Environment;

  // Scratch, allocated once.
  private readonly tau = new Float64Array(6);
  private readonly coriolis = new Float64Array(6);
  private readonly restoringLoad = new Float64Array(6);
  private readonly momentum = new Float64Array(6);
  private readonly R = new Float64Array(9);
  private readonly T = new Float64Array(9);
  private readonly time = new Float64Array(1);
  private readonly loadTime = new Float64Array(1);
  private readonly trig = new Float64Array(6);

  constructor(cfg: VesselModelConfig) {
    const p = cfg.particulars;
    this.particulars = p;
    this.environment = cfg.environment;
    this.M_RB = rigidBodyMassMatrix(p.mass, p.rg, p.Ig);
    this.M_A = Float64Array.from(cfg.addedMass);
    this.M = new Float64Array(36);
    for (let i = 0; i < 36; i++) this.M[i] = this.M_RB[i] + this.M_A[i];
    const Minv = invert(this.M, 6);
    if (!Minv) throw new Error('Cannot calculate inverse, determinant is zero');
    this.Minv = Minv;
    this.D_L = Float64Array.from(cfg.linearDamping);
    this.D_Q = Float64Array.from(cfg.quadraticDamping);
    this.restoring = new Restoring(cfg.restoring, p, cfg.environment);
    this.forceModels = cfg.forceModels;
  }

  /** Generalized external load tau(t, x) from all force models, into out (6). */
  externalLoads(out: Float64Array, t: number, x: Float64Array): Float64Array {
    this.loadTime[0] = t;
    return this.externalLoadsAt(out, this.loadTime, x);
  }

  private externalLoadsAt(out: Float64Array, time: Float64Array, x: Float64Array): Float64Array {
    out.fill(0);
    for (let i = 0; i < this.forceModels.length; i++) this.forceModels[i].addLoads(out, time, x);
    return out;
  }

  /**
   * dx = f(t, x). Writes NaN at the Euler singularity (|cos theta| ~ 0), which the integrator
   * reports as a non-finite derivative at that time. Allocates nothing.
   */
  derivative(t: number, x: Float64Array, dx: Float64Array): void {
    this.time[0] = t;
    this.derivativeAt(this.time, x, dx);
  }

  /** The hot-path form used by the integrator: t = time[0] (see integrator/dopri5.ts, Derivative). */
  derivativeAt(time: Float64Array, x: Float64Array, dx: Float64Array): void {
    const R = this.R, T = this.T;
    const phi = x[ETA + 3], theta = x[ETA + 4], psi = x[ETA + 5];
    // sincos writes into an array: a double returned from a call V8 does not inline is boxed.
    const sc = this.trig;
    sincos(phi, sc, 0); sincos(theta, sc, 2); sincos(psi, sc, 4);
    const sphi = sc[0], cphi = sc[1], sth = sc[2], cth = sc[3], spsi = sc[4], cpsi = sc[5];
    if (Math.abs(cth) < EULER_SINGULARITY_COS) {
      dx.fill(NaN);
      return;
    }
    // R = Rz Ry Rx and T, inline to avoid recomputing the trigonometry (kinematics.ts has the reference forms).
    R[0] = cpsi * cth; R[1] = -spsi * cphi + cpsi * sth * sphi; R[2] = spsi * sphi + cpsi * cphi * sth;
    R[3] = spsi * cth; R[4] = cpsi * cphi + sphi * sth * spsi; R[5] = -cpsi * sphi + sth * spsi * cphi;
    R[6] = -sth; R[7] = cth * sphi; R[8] = cth * cphi;
    const tth = sth / cth;
    T[0] = 1; T[1] = sphi * tth; T[2] = cphi * tth;
    T[3] = 0; T[4] = cphi; T[5] = -sphi;
    T[6] = 0; T[7] = sphi / cth; T[8] = cphi / cth;

    const tau = this.externalLoadsAt(this.tau, time, x);
    const c = coriolisTimesNu(this.coriolis, this.M, x, NU, this.momentum);
    const g = this.restoringLoad;
    this.restoring.evaluate(g, x, ETA, R, T);
    const DL = this.D_L, DQ = this.D_Q;
    // f = tau - C nu - D nu - g, reusing tau as the accumulator.
    for (let i = 0; i < 6; i++) {
      let d = DQ[i] * Math.abs(x[NU + i]) * x[NU + i];
      for (let j = 0; j < 6; j++) d += DL[i * 6 + j] * x[NU + j];
      tau[i] = tau[i] - c[i] - d - g[i];
    }
    const Minv = this.Minv;
    for (let i = 0; i < 6; i++) {
      let s = 0;
      for (let j = 0; j < 6; j++) s += Minv[i * 6 + j] * tau[j];
      dx[NU + i] = s;
    }
    const u = x[NU], v = x[NU + 1], w = x[NU + 2], p = x[NU + 3], q = x[NU + 4], r = x[NU + 5];
    dx[ETA] = R[0] * u + R[1] * v + R[2] * w;
    dx[ETA + 1] = R[3] * u + R[4] * v + R[5] * w;
    dx[ETA + 2] = R[6] * u + R[7] * v + R[8] * w;
    dx[ETA + 3] = T[0] * p + T[1] * q + T[2] * r;
    dx[ETA + 4] = T[4] * q + T[5] * r;
    dx[ETA + 5] = T[7] * q + T[8] * r;
  }

  /** Mechanical energy E = 1/2 nu^T M nu + V(eta) (J); conserved without damping and loads for consistent restoring. */
  energy(x: Float64Array): number {
    let kinetic = 0;
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) kinetic += x[NU + i] * this.M[i * 6 + j] * x[NU + j];
    return 0.5 * kinetic + this.restoring.potentialEnergy(x, ETA);
  }

}
