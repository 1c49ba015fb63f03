/**
 * The 6-DOF equations of motion in body coordinates (Fossen 2011, Eqs. 7.190-7.191):
 *   nu_dot  = M^-1 [ tau - mu - C_RB(nu) nu - C_A(nu) nu - D(nu) nu - g(eta) ]
 *   eta_dot = J(eta) nu
 * with M = M_RB + M_A constant and inverted once at set-up (linalg.ts invert, mathjs's algorithm). C_A keeps all its terms,
 * Munk moments included (documented choice, docs/conventions.md). tau collects every ForceModel.
 * With a BEM database (Cummins 1962): M_A = A(infinity) and mu is the radiation memory, the output
 * of the fitted state-space blocks (hydro/radiationFit.ts) whose states follow eta in x:
 *   x = [nu; eta; x_r],  x_r_dot = A_r x_r + B_r nu,  mu = C_r x_r.
 * Without one the state is the 12 of [nu; eta] and nothing changes.
 */
import type { ForceModel } from './forceModel.ts';

// Offsets of nu and eta in x (forceModel.ts); local so the hot loop reads plain constants.
const NU = 0;
const ETA = 6;
import { EULER_SINGULARITY_COS, rotationFromTrig } from './kinematics.ts';
import { coriolisTimesNu, rigidBodyMassMatrix } from './rigidBody.ts';
import { invert } from '../math/linalg.ts';
import { NumericalError } from '../math/numericalError.ts';
import { Restoring, type RestoringKind } from './restoring.ts';
import type { BargeParticulars, Environment } from './vessel.ts';
import { sincosAt } from '../math/detmath.ts';
import type { RadiationMemory } from '../hydro/radiationFit.ts';
import { PRESCRIBED_STABILISATION, type PrescribedMotion } from './prescribedMotion.ts';
import { FRAME_DPSI, FRAME_DPSI_DOT, FRAME_SIZE, aboutSlowPointInPlace, addedMassAboutSlowPoint, seakeepingRotation } from './seakeepingFrame.ts';

/** Absolute tolerance of a radiation state that has no effect (zero gain). */
const MEMORY_ATOL_CAP = 1e100;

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
  /** Radiation memory states (Cummins); null or absent: constant added mass and damping only. */
  readonly radiation?: RadiationMemory | null;
  /** Rigid-body mass matrix about CO (36); default from the particulars (Fossen Eq. 3.44). */
  readonly rigidBodyMass?: Float64Array | null;
  /**
   * Linear restoring matrix about CO (36) replacing the box restoring (imported bodies). With
   * `restoring` 'linear', Fossen's body-frame g = C eta; otherwise the consistent form
   * g = J(eta)^T C eta (the heave restoring stays vertical as the body rolls: no mean horizontal
   * force in waves; docs/hydrodynamics.md §4.6).
   */
  readonly stiffness?: Float64Array | null;
  /**
   * Added mass fixed in the seakeeping frame (the BEM model): the radiation inertia force is
   * -Q^T A d/dt(Q nu), so the mass matrix is M_RB + Q^T A Q (solved each call) and C_A is left out.
   * Default false: M_A in body axes with Fossen's C_A (the closed-form model).
   */
  readonly seakeepingAddedMass?: boolean;
  /**
   * Linear damping and radiation memory act in the seakeeping frame: load Q^T D Q nu (the
   * scenarios; see derivativeAt). Default false: D nu in body axes, Fossen's form exactly.
   */
  readonly seakeepingDamping?: boolean;
  /**
   * The seakeeping frame's array (body/seakeepingFrame.ts), written by the wave-load model in every
   * evaluation before the vessel model reads it: the wave-frequency yaw that turns the frame of
   * damping, memory and added mass. Absent: calm water (no wave-frequency motion).
   */
  readonly frame?: Float64Array | null;
  /** Prescribed motion (forced oscillation) of some or all DOFs; absent: free. */
  readonly prescribed?: PrescribedMotion | null;
}

/** Offset of the radiation states in x. */
export const RADIATION = 12;

/**
 * Solves the symmetric positive definite 6x6 system M y = b (Cholesky, in place on a copy kept in
 * M's own storage: M is overwritten) into out[o .. o+5]. b is overwritten too. Allocation-free.
 */
function choleskySolve6(M: Float64Array, b: Float64Array, out: Float64Array, o: number): void {
  for (let j = 0; j < 6; j++) {
    let d = M[j * 7];
    for (let k = 0; k < j; k++) d -= M[j * 6 + k] * M[j * 6 + k];
    const l = Math.sqrt(d);
    M[j * 7] = l;
    for (let i = j + 1; i < 6; i++) {
      let s = M[i * 6 + j];
      for (let k = 0; k < j; k++) s -= M[i * 6 + k] * M[j * 6 + k];
      M[i * 6 + j] = s / l;
    }
  }
  for (let i = 0; i < 6; i++) {
    let s = b[i];
    for (let k = 0; k < i; k++) s -= M[i * 6 + k] * b[k];
    b[i] = s / M[i * 7];
  }
  for (let i = 5; i >= 0; i--) {
    let s = b[i];
    for (let k = i + 1; k < 6; k++) s -= M[k * 6 + i] * b[k];
    b[i] = s / M[i * 7];
    out[o + i] = b[i];
  }
}

/** Solves the k x k system S y = b in place (b becomes y; S is overwritten): Gaussian elimination with partial pivoting, allocation-free. */
function solveInPlace(S: Float64Array, b: Float64Array, k: number): void {
  for (let c = 0; c < k; c++) {
    let piv = c, best = Math.abs(S[c * k + c]);
    for (let r = c + 1; r < k; r++) { const a = Math.abs(S[r * k + c]); if (a > best) { best = a; piv = r; } }
    if (piv !== c) {
      for (let j = 0; j < k; j++) { const t = S[c * k + j]; S[c * k + j] = S[piv * k + j]; S[piv * k + j] = t; }
      const t = b[c]; b[c] = b[piv]; b[piv] = t;
    }
    const d = S[c * k + c];
    for (let r = c + 1; r < k; r++) {
      const f = S[r * k + c] / d;
      if (f === 0) continue;
      for (let j = c; j < k; j++) S[r * k + j] -= f * S[c * k + j];
      b[r] -= f * b[c];
    }
  }
  for (let c = k - 1; c >= 0; c--) {
    let s = b[c];
    for (let j = c + 1; j < k; j++) s -= S[c * k + j] * b[j];
    b[c] = s / S[c * k + c];
  }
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
  readonly radiation: RadiationMemory | null;
  /** Number of states: 12 + the radiation states. */
  readonly stateSize: number;
  /** The seakeeping frame's array (VesselModelConfig.frame); zeros in calm water. */
  frame: Float64Array;
  /** Linear restoring matrix replacing the box restoring, or null. */
  readonly stiffness: Float64Array | null;
  readonly seakeepingAddedMass: boolean;
  readonly seakeepingDamping: boolean;
  /**
   * Whether M_A is symmetric (then the seakeeping mass is solved by Cholesky on its lower
   * triangle). A database's A_inf need not be (the built-in barge's sway-roll terms differ by
   * 10 %): then the full matrix is solved, so that the time domain integrates the very A_inf the
   * frequency domain and the seakeeping frame's RAOs use (the lower triangle alone moved the
   * sway and roll response 0.1-0.2 % off the RAO, and the frame left 0.7 % of the beam 6 s drift).
   */
  private readonly symmetricAddedMass: boolean;
  /** Prescribed motion, or null. */
  readonly prescribed: PrescribedMotion | null;
  private readonly jdot = new Float64Array(6);
  private readonly Mq = new Float64Array(36);
  private readonly solveRhs = new Float64Array(6);
  private readonly AQ = new Float64Array(36);
  private readonly qdn = new Float64Array(6);
  private readonly R9q = new Float64Array(9);

  // Scratch, allocated once.
  private readonly tau = new Float64Array(6);
  private readonly coriolis = new Float64Array(6);
  private readonly restoringLoad = new Float64Array(6);
  private readonly stiffnessLoad = new Float64Array(6);
  private readonly momentum = new Float64Array(6);
  private readonly R = new Float64Array(9);
  private readonly T = new Float64Array(9);
  private readonly time = new Float64Array(1);
  private readonly loadTime = new Float64Array(1);
  private readonly trig = new Float64Array(6);
  private readonly mu = new Float64Array(6);
  private readonly nuS = new Float64Array(6);
  private readonly hydroS = new Float64Array(6);
  private readonly deltaTrig = new Float64Array(2);

  constructor(cfg: VesselModelConfig) {
    const p = cfg.particulars;
    this.particulars = p;
    this.environment = cfg.environment;
    this.M_RB = cfg.rigidBodyMass ? Float64Array.from(cfg.rigidBodyMass) : rigidBodyMassMatrix(p.mass, p.rg, p.Ig);
    this.M_A = Float64Array.from(cfg.addedMass);
    this.M = new Float64Array(36);
    for (let i = 0; i < 36; i++) this.M[i] = this.M_RB[i] + this.M_A[i];
    const Minv = invert(this.M, 6);
    if (!Minv) throw new NumericalError('inverse', 'the mass matrix M = M_RB + M_A', 'it is singular (check the mass, inertia and added mass)');
    this.Minv = Minv;
    this.D_L = Float64Array.from(cfg.linearDamping);
    this.D_Q = Float64Array.from(cfg.quadraticDamping);
    this.restoring = new Restoring(cfg.restoring, p, cfg.environment);
    this.forceModels = cfg.forceModels;
    this.radiation = cfg.radiation ?? null;
    this.stateSize = RADIATION + (this.radiation ? this.radiation.stateCount : 0);
    this.stiffness = cfg.stiffness ? Float64Array.from(cfg.stiffness) : null;
    this.seakeepingAddedMass = cfg.seakeepingAddedMass ?? false;
    this.seakeepingDamping = (cfg.seakeepingDamping ?? false) || this.seakeepingAddedMass;
    let symmetric = true;
    for (let i = 0; i < 6; i++) for (let j = 0; j < i; j++) if (this.M_A[i * 6 + j] !== this.M_A[j * 6 + i]) symmetric = false;
    this.symmetricAddedMass = symmetric;
    this.frame = cfg.frame ?? new Float64Array(FRAME_SIZE);
    this.prescribed = cfg.prescribed ?? null;
    if (this.prescribed && this.seakeepingAddedMass) throw new Error('prescribed motion needs the constant mass matrix (seakeepingAddedMass off)');
  }

  /**
   * Mq = M_RB + Q^T M_A Q for Q = Ry(theta) Rx(phi) (row-major 3x3 in q), both blocks. With
   * lowerOnly, only the lower triangle (diagonal included), which is all choleskySolve6 reads.
   */
  private massAt(q: Float64Array, lowerOnly = false): Float64Array {
    const A = this.M_A, W = this.AQ, Mq = this.Mq, MRB = this.M_RB;
    for (let k = 0; k < 6; k++) for (let j = 0; j < 6; j++) {
      const J = j < 3 ? 0 : 3, jj = j - J;
      W[k * 6 + j] = A[k * 6 + J] * q[jj] + A[k * 6 + J + 1] * q[3 + jj] + A[k * 6 + J + 2] * q[6 + jj];
    }
    for (let i = 0; i < 6; i++) {
      const I = i < 3 ? 0 : 3, ii = i - I;
      for (let j = 0, jEnd = lowerOnly ? i + 1 : 6; j < jEnd; j++) {
        Mq[i * 6 + j] = MRB[i * 6 + j] + q[ii] * W[I * 6 + j] + q[3 + ii] * W[(I + 1) * 6 + j] + q[6 + ii] * W[(I + 2) * 6 + j];
      }
    }
    return Mq;
  }

  /**
   * Per-state tolerances. nu and eta: atolM for lengths, atolRad for angles. A radiation state k
   * (gain g_k into mu_i, time scale T_k = 1/|p|) matters only through its force g_k x_k, which
   * acting over T_k changes nu_i by g_k x_k T_k / (M_RB + A_inf)_ii. Its absolute tolerance is the
   * state error whose effect is DOF i's own absolute tolerance shared among the n_i states that
   * feed mu_i (their errors may add): atol_k = atol_i (M_RB + A_inf)_ii / (n_i g_k T_k). Tighter
   * gave no accuracy in the vessel states, only steps: 4.4x the steps on free-roll (issue 12).
   */
  tolerances(rtol: number, atolM: number, atolRad: number): { rtol: number[]; atol: number[] } {
    const atol = [atolM, atolM, atolM, atolRad, atolRad, atolRad, atolM, atolM, atolM, atolRad, atolRad, atolRad];
    const r = this.radiation;
    if (r) {
      const feeding = [0, 0, 0, 0, 0, 0];
      for (let k = 0; k < r.stateCount; k++) feeding[r.stateOutput[k]]++;
      for (let k = 0; k < r.stateCount; k++) {
        const i = r.stateOutput[k];
        const mass = this.M_RB[i * 7] + this.M_A[i * 7];
        const a = atol[i] * mass / (feeding[i] * r.stateGain[k] * r.stateTimeScale[k]);
        // A state with no gain has no effect: any error is fine, but the integrator wants a number.
        atol.push(Number.isFinite(a) ? Math.min(a, MEMORY_ATOL_CAP) : MEMORY_ATOL_CAP);
      }
    }
    return { rtol: new Array<number>(this.stateSize).fill(rtol), atol };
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
    // sincos writes into an array: a double returned from a call V8 does not inline is boxed.
    const sc = this.trig;
    sincosAt(x, ETA + 3, sc, 0); sincosAt(x, ETA + 4, sc, 2); sincosAt(x, ETA + 5, sc, 4);
    const sphi = sc[0], cphi = sc[1], sth = sc[2], cth = sc[3];
    if (Math.abs(cth) < EULER_SINGULARITY_COS) {
      dx.fill(NaN);
      return;
    }
    // R = Rz Ry Rx from the trigonometry already in sc, and T inline (kinematics.ts has the reference forms).
    rotationFromTrig(R, sc);
    const tth = sth / cth;
    T[0] = 1; T[1] = sphi * tth; T[2] = cphi * tth;
    T[3] = 0; T[4] = cphi; T[5] = -sphi;
    T[6] = 0; T[7] = sphi / cth; T[8] = cphi / cth;

    const tau = this.externalLoadsAt(this.tau, time, x);
    const seakeepingA = this.seakeepingAddedMass;
    const c = coriolisTimesNu(this.coriolis, seakeepingA ? this.M_RB : this.M, x, NU, this.momentum);
    const g = this.restoringLoad;
    this.evaluateRestoring(g, x, R, T);
    // Linear and quadratic damping, radiation memory and (seakeepingAddedMass) the radiation
    // inertia act in the seakeeping frame (body/seakeepingFrame.ts): nu_s = P nu,
    // P = Rz(psi_wf) Ry(theta) Rx(phi) on both 3-vectors, load P^T h_s, psi_wf the wave-frequency
    // yaw the wave model predicted in this evaluation (its frame). Body axes would tilt the heave
    // damping with roll and turn the sway damping with the yaw: spurious mean forces.
    const ns = this.nuS, hs = this.hydroS;
    // (P = I when seakeepingDamping is off: Fossen's body-frame D nu.)
    const sk = this.seakeepingDamping;
    const q00 = sk ? cth : 1, q01 = sk ? sth * sphi : 0, q02 = sk ? sth * cphi : 0, q11 = sk ? cphi : 1;
    const q12 = sk ? -sphi : 0, q20 = sk ? -sth : 0, q21 = sk ? cth * sphi : 0, q22 = sk ? cth * cphi : 1;
    const fr = this.frame;
    const dsc = this.deltaTrig;
    if (sk && fr[FRAME_DPSI] !== 0) sincosAt(fr, FRAME_DPSI, dsc, 0); else { dsc[0] = 0; dsc[1] = 1; }
    const sd = dsc[0], cd = dsc[1];
    const p00 = cd * q00, p01 = cd * q01 - sd * q11, p02 = cd * q02 - sd * q12;
    const p10 = sd * q00, p11 = sd * q01 + cd * q11, p12 = sd * q02 + cd * q12;
    const p20 = q20, p21 = q21, p22 = q22;
    for (let o = 0; o < 6; o += 3) {
      const a = x[NU + o], b = x[NU + o + 1], cc = x[NU + o + 2];
      ns[o] = p00 * a + p01 * b + p02 * cc;
      ns[o + 1] = p10 * a + p11 * b + p12 * cc;
      ns[o + 2] = p20 * a + p21 * b + p22 * cc;
    }
    const DL = this.D_L, DQ = this.D_Q;
    // The damping's yaw rate is the Euler one, psi_dot: the frame's own (the inertial vertical
    // rate, psi_dot - sin(theta) phi_dot) has a second-order mean where roll and pitch move out of
    // phase (oblique seas), and the yaw damping times it would be a spurious mean yaw moment
    // (9 % of the physical drift of an oblique 6 s sea, closed form). The memory keeps the frame's
    // (its zero-frequency damping is nil).
    const r5 = ns[5];
    if (sk) ns[5] = T[6] * x[NU + 3] + T[7] * x[NU + 4] + T[8] * x[NU + 5];
    for (let i = 0; i < 6; i++) {
      let d = 0;
      for (let j = 0; j < 6; j++) d += DL[i * 6 + j] * ns[j];
      hs[i] = d + DQ[i] * Math.abs(ns[i]) * ns[i];
    }
    ns[5] = r5;
    if (this.radiation) {
      // mu_s from the states, the states' derivatives into dx (Cummins memory).
      const mu = this.mu;
      this.radiation.evaluate(ns, 0, x, RADIATION, mu, dx);
      for (let i = 0; i < 6; i++) hs[i] += mu[i];
    }
    // The loads above (damping, radiation memory) about CO from about its slow point
    // (body/seakeepingFrame.ts).
    if (sk) aboutSlowPointInPlace(fr, hs, 0);
    if (seakeepingA) {
      // Radiation inertia in the seakeeping frame: -A d/dt(nu_s), A fixed in its axes
      // (seakeepingA implies sk). d/dt(nu_s) = P nu_dot + Pdot nu; P nu_dot is in the mass matrix
      // M_RB + P^T A P (below); Pdot v = psi_wf_dot e_z x (P v) + Rz(psi_wf) Qdot v,
      // Qdot v = Ry (theta_dot e_y x Rx v) + Q (phi_dot e_x x v). Its power is
      // -d/dt(1/2 nu_s^T A nu_s): with a constant frame the model conserves energy. (No Kirchhoff
      // or Munk terms: at zero speed they are products of the wave-frequency velocities, whose mean
      // is a spurious yaw moment in oblique seas; docs/hydrodynamics.md §4.6.)
      const phiDot = x[NU + 3] + T[1] * x[NU + 4] + T[2] * x[NU + 5];
      const thDot = T[4] * x[NU + 4] + T[5] * x[NU + 5];
      const deltaDot = fr[FRAME_DPSI_DOT];
      const qd = this.qdn;
      for (let o = 0; o < 6; o += 3) {
        const a = x[NU + o], b = x[NU + o + 1], cc = x[NU + o + 2];
        const w0 = a, w2 = sphi * b + cphi * cc; // Rx v (x and z components)
        const t0 = thDot * w2, t2 = -thDot * w0; // theta_dot e_y x (Rx v)
        const s1 = -phiDot * cc, s2 = phiDot * b; // phi_dot e_x x v
        const d0 = cth * t0 + sth * t2 + q01 * s1 + q02 * s2;
        const d1 = q11 * s1 + q12 * s2;
        const d2 = -sth * t0 + cth * t2 + q21 * s1 + q22 * s2;
        qd[o] = cd * d0 - sd * d1 - deltaDot * ns[o + 1];
        qd[o + 1] = sd * d0 + cd * d1 + deltaDot * ns[o];
        qd[o + 2] = d2;
      }
      const MA = this.M_A;
      let gx = 0, gy = 0;
      for (let i = 0; i < 6; i++) {
        let d = 0;
        for (let j = 0; j < 6; j++) d += MA[i * 6 + j] * qd[j];
        hs[i] += d;
      }
      for (let j = 0; j < 6; j++) { gx += MA[j] * ns[j]; gy += MA[6 + j] * ns[j]; }
      // Its moment about CO from about the slow point, in the form with the same mean.
      hs[5] += addedMassAboutSlowPoint(fr, gx, gy);
    }
    // f = tau - C nu - P^T h_s - g, reusing tau as the accumulator.
    for (let o = 0; o < 6; o += 3) {
      const a = hs[o], b = hs[o + 1], cc = hs[o + 2];
      tau[o] -= p00 * a + p10 * b + p20 * cc + c[o] + g[o];
      tau[o + 1] -= p01 * a + p11 * b + p21 * cc + c[o + 1] + g[o + 1];
      tau[o + 2] -= p02 * a + p12 * b + p22 * cc + c[o + 2] + g[o + 2];
    }
    if (seakeepingA) {
      const qm = this.R9q;
      qm[0] = p00; qm[1] = p01; qm[2] = p02; qm[3] = p10; qm[4] = p11; qm[5] = p12; qm[6] = p20; qm[7] = p21; qm[8] = p22;
      if (this.symmetricAddedMass) choleskySolve6(this.massAt(qm, true), tau, dx, NU);
      else {
        const b = this.solveRhs;
        for (let i = 0; i < 6; i++) b[i] = tau[i];
        solveInPlace(this.massAt(qm), b, 6);
        for (let i = 0; i < 6; i++) dx[NU + i] = b[i];
      }
    } else {
      const Minv = this.Minv;
      for (let i = 0; i < 6; i++) {
        let s = 0;
        for (let j = 0; j < 6; j++) s += Minv[i * 6 + j] * tau[j];
        dx[NU + i] = s;
      }
    }
    const u = x[NU], v = x[NU + 1], w = x[NU + 2], p = x[NU + 3], q = x[NU + 4], r = x[NU + 5];
    dx[ETA] = R[0] * u + R[1] * v + R[2] * w;
    dx[ETA + 1] = R[3] * u + R[4] * v + R[5] * w;
    dx[ETA + 2] = R[6] * u + R[7] * v + R[8] * w;
    dx[ETA + 3] = T[0] * p + T[1] * q + T[2] * r;
    dx[ETA + 4] = T[4] * q + T[5] * r;
    dx[ETA + 5] = T[7] * q + T[8] * r;
    if (this.prescribed) this.constrain(time, x, dx, sphi, cphi, sth, cth);
  }

  /**
   * Replaces nu_dot (dx[NU..NU+5], the free acceleration M^-1 f on entry) by the acceleration
   * that keeps the prescribed DOFs on their paths (prescribedMotion.ts): nu_dot = a0 + M^-1 G^T
   * lambda with (G M^-1 G^T) lambda = b - G a0. Uses R and T of this evaluation.
   */
  private constrain(time: Float64Array, x: Float64Array, dx: Float64Array, sphi: number, cphi: number, sth: number, cth: number): void {
    const P = this.prescribed as PrescribedMotion, R = this.R, T = this.T, Minv = this.Minv;
    const target = P.evaluateTarget(time);
    const u = x[NU], v = x[NU + 1], w = x[NU + 2], p = x[NU + 3], q = x[NU + 4], r = x[NU + 5];
    // J_dot nu: R (omega x v) for the position, (dT/dphi phi_dot + dT/dtheta theta_dot) omega for the angles.
    const jd = this.jdot;
    const cx = q * w - r * v, cy = r * u - p * w, cz = p * v - q * u;
    jd[0] = R[0] * cx + R[1] * cy + R[2] * cz;
    jd[1] = R[3] * cx + R[4] * cy + R[5] * cz;
    jd[2] = R[6] * cx + R[7] * cy + R[8] * cz;
    const phiDot = dx[ETA + 3], thDot = dx[ETA + 4];
    const tth = sth / cth, c2 = 1 / (cth * cth);
    jd[3] = phiDot * (cphi * tth * q - sphi * tth * r) + thDot * (sphi * c2 * q + cphi * c2 * r);
    jd[4] = phiDot * (-sphi * q - cphi * r);
    jd[5] = phiDot * ((cphi / cth) * q - (sphi / cth) * r) + thDot * (sphi * sth * c2 * q + cphi * sth * c2 * r);
    const cons = P.constrained, k = cons.length, G = P.G, S = P.S, b = P.rhs, MG = P.MinvGt;
    const alpha = PRESCRIBED_STABILISATION;
    for (let m = 0; m < k; m++) {
      const c = cons[m];
      for (let j = 0; j < 6; j++) G[m * 6 + j] = 0;
      if (c < 3) { G[m * 6] = R[3 * c]; G[m * 6 + 1] = R[3 * c + 1]; G[m * 6 + 2] = R[3 * c + 2]; }
      else { G[m * 6 + 3] = T[3 * (c - 3)]; G[m * 6 + 4] = T[3 * (c - 3) + 1]; G[m * 6 + 5] = T[3 * (c - 3) + 2]; }
      let ga = 0;
      for (let j = 0; j < 6; j++) ga += G[m * 6 + j] * dx[NU + j];
      b[m] = target[12 + c] - jd[c] + 2 * alpha * (target[6 + c] - dx[ETA + c]) + alpha * alpha * (target[c] - x[ETA + c]) - ga;
    }
    // M^-1 G^T (6 x k) and S = G M^-1 G^T (k x k).
    for (let i = 0; i < 6; i++) for (let m = 0; m < k; m++) {
      let s = 0;
      for (let j = 0; j < 6; j++) s += Minv[i * 6 + j] * G[m * 6 + j];
      MG[i * k + m] = s;
    }
    for (let a = 0; a < k; a++) for (let m = 0; m < k; m++) {
      let s = 0;
      for (let j = 0; j < 6; j++) s += G[a * 6 + j] * MG[j * k + m];
      S[a * k + m] = s;
    }
    solveInPlace(S, b, k);
    const load = P.load;
    for (let i = 0; i < 6; i++) {
      let s = 0, l = 0;
      for (let m = 0; m < k; m++) { s += MG[i * k + m] * b[m]; l += G[m * 6 + i] * b[m]; }
      dx[NU + i] += s;
      load[i] = l;
    }
  }

  /**
   * g(eta) into out (6): the box restoring, or with an imported stiffness matrix C eta (restoring
   * 'linear', Fossen's body-frame form) or J(eta)^T C eta (the others: the gradient of
   * V = 1/2 eta^T C eta taken in NED and Euler angles, mapped to the body frame as restoring.ts does).
   */
  evaluateRestoring(out: Float64Array, x: ArrayLike<number>, R: Float64Array, T: Float64Array): void {
    const C = this.stiffness;
    if (C) {
      const c = this.stiffnessLoad;
      for (let i = 0; i < 6; i++) {
        let s = 0;
        for (let j = 0; j < 6; j++) s += C[i * 6 + j] * x[ETA + j];
        c[i] = s;
      }
      if (this.restoring.kind === 'linear') {
        for (let i = 0; i < 6; i++) out[i] = c[i];
        return;
      }
      // J^T: R^T on the force (NED), T^T on the Euler-angle moments.
      out[0] = R[0] * c[0] + R[3] * c[1] + R[6] * c[2];
      out[1] = R[1] * c[0] + R[4] * c[1] + R[7] * c[2];
      out[2] = R[2] * c[0] + R[5] * c[1] + R[8] * c[2];
      out[3] = T[0] * c[3] + T[3] * c[4] + T[6] * c[5];
      out[4] = T[1] * c[3] + T[4] * c[4] + T[7] * c[5];
      out[5] = T[2] * c[3] + T[5] * c[4] + T[8] * c[5];
      return;
    }
    this.restoring.evaluate(out, x, ETA, R, T);
  }

  /** Mechanical energy E = 1/2 nu^T M nu + V(eta) (J); conserved without damping and loads for consistent restoring. */
  energy(x: Float64Array): number {
    let M: Float64Array = this.M;
    if (this.seakeepingAddedMass) {
      // M_RB + P^T A P, P of the seakeeping frame (body/seakeepingFrame.ts) in its last state.
      const q = new Float64Array(9);
      seakeepingRotation(q, Float64Array.from(x), this.frame, new Float64Array(8));
      M = Float64Array.from(this.massAt(q));
    }
    let kinetic = 0;
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) kinetic += x[NU + i] * M[i * 6 + j] * x[NU + j];
    const C = this.stiffness;
    if (C) {
      let v = 0;
      for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) v += x[ETA + i] * 0.5 * (C[i * 6 + j] + C[j * 6 + i]) * x[ETA + j];
      return 0.5 * kinetic + 0.5 * v;
    }
    return 0.5 * kinetic + this.restoring.potentialEnergy(x, ETA);
  }

}
