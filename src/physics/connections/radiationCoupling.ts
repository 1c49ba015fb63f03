/**
 * The radiation between the bodies of a multi-body database as a connection through the water
 * (hydro/coupling.ts fits it): its states are the coupled kernels' modal blocks, integrated with
 * the system's; its load on body b is -Q_b^T mu_b, mu_b = sum over c != b of K_bc * (Q_c nu_c),
 * as a body's own memory acts (vesselModel.ts: the seakeeping frame, Q = Ry(theta) Rx(phi)).
 * No columns and nothing to draw. Allocation-free.
 */
import type { ModelWarning } from '../body/forceModel.ts';
import { STABILITY_SAFETY, dopri5StableStep } from '../integrator/dopri5.ts';
import { sincosAt } from '../math/detmath.ts';
import { RadiationMemory, type RadiationFit } from '../hydro/radiationFit.ts';
import type { Attachment, BodyKinematics, Connection } from './connection.ts';

/**
 * The coupled radiation memory between the bodies `bodies` (system indices, in the database's
 * order; the fit's DOF 6 m + i is DOF i of bodies[m]). `dofMass` (6 per body): the diagonal of
 * each body's M_RB + A(inf), `dofAtol` the absolute tolerance of each DOF's velocity: a state's
 * tolerance is made from them as a body's own memory states' are (vesselModel.ts tolerances).
 */
export class RadiationCoupling implements Connection {
  readonly kind = 'radiation' as const;
  readonly name = 'radiation coupling';
  readonly channels: readonly string[] = [];
  readonly warnings: ModelWarning[] = [];
  readonly ends: readonly [Attachment, Attachment];
  readonly stateCount: number;
  stateOffset = 0;
  readonly shapePoints = 0;
  readonly memory: RadiationMemory;
  private readonly nuS: Float64Array;
  private readonly mu: Float64Array;
  private readonly trig = new Float64Array(4);
  private readonly q: Float64Array;

  private readonly dofMass: Float64Array;
  private readonly dofAtol: Float64Array;

  constructor(fit: RadiationFit, readonly bodies: readonly number[], dofMass: ArrayLike<number>, dofAtol: ArrayLike<number>) {
    this.dofMass = Float64Array.from(dofMass);
    this.dofAtol = Float64Array.from(dofAtol);
    this.memory = new RadiationMemory(fit);
    this.stateCount = this.memory.stateCount;
    this.nuS = new Float64Array(6 * bodies.length);
    this.mu = new Float64Array(6 * bodies.length);
    this.q = new Float64Array(9 * bodies.length);
    this.ends = [{ body: bodies[0], point: [0, 0, 0] }, { body: bodies[bodies.length - 1], point: [0, 0, 0] }];
  }

  evaluate(kin: BodyKinematics, x: Float64Array, dx: Float64Array | null): void {
    const bodies = this.bodies, ns = this.nuS, q = this.q, sc = this.trig;
    // Each body's seakeeping-frame velocities nu_s = Q nu, Q = Ry(theta) Rx(phi), both 3-vectors.
    for (let m = 0; m < bodies.length; m++) {
      const k = bodies[m], e = 6 * k;
      sincosAt(kin.eta, e + 3, sc, 0); sincosAt(kin.eta, e + 4, sc, 2);
      const sphi = sc[0], cphi = sc[1], sth = sc[2], cth = sc[3];
      const o = 9 * m;
      q[o] = cth; q[o + 1] = sth * sphi; q[o + 2] = sth * cphi;
      q[o + 3] = 0; q[o + 4] = cphi; q[o + 5] = -sphi;
      q[o + 6] = -sth; q[o + 7] = cth * sphi; q[o + 8] = cth * cphi;
      for (let h = 0; h < 6; h += 3) {
        const a = kin.nu[e + h], b = kin.nu[e + h + 1], c = kin.nu[e + h + 2];
        ns[6 * m + h] = q[o] * a + q[o + 1] * b + q[o + 2] * c;
        ns[6 * m + h + 1] = q[o + 4] * b + q[o + 5] * c;
        ns[6 * m + h + 2] = q[o + 6] * a + q[o + 7] * b + q[o + 8] * c;
      }
    }
    const mu = this.mu;
    mu.fill(0);
    if (dx !== null) this.memory.evaluate(ns, 0, x, this.stateOffset, mu, dx);
    else this.memory.memoryForce(x, this.stateOffset, mu);
    // The load -Q^T mu_s on each body.
    for (let m = 0; m < bodies.length; m++) {
      const k = bodies[m], l = kin.load, o = 9 * m, b = 6 * k;
      for (let h = 0; h < 6; h += 3) {
        const a = mu[6 * m + h], bb = mu[6 * m + h + 1], c = mu[6 * m + h + 2];
        l[b + h] -= q[o] * a + q[o + 6] * c;
        l[b + h + 1] -= q[o + 1] * a + q[o + 4] * bb + q[o + 7] * c;
        l[b + h + 2] -= q[o + 2] * a + q[o + 5] * bb + q[o + 8] * c;
      }
    }
  }

  writeChannels(): void { /* none */ }

  tolerances(atol: number[], rtol: number[], rtolRun: number): void {
    // As a body's own memory states: the error whose force over the block's time scale moves the
    // DOF's velocity by its tolerance, shared among the states feeding that DOF.
    const r = this.memory, feeding = new Float64Array(this.dofMass.length);
    for (let k = 0; k < r.stateCount; k++) feeding[r.stateOutput[k]]++;
    for (let k = 0; k < r.stateCount; k++) {
      const i = r.stateOutput[k];
      const a = this.dofAtol[i] * this.dofMass[i] / (feeding[i] * r.stateGain[k] * r.stateTimeScale[k]);
      atol[this.stateOffset + k] = Number.isFinite(a) ? Math.min(a, 1e100) : 1e100;
      rtol[this.stateOffset + k] = rtolRun;
    }
  }

  stableStep(): number {
    let h = Infinity;
    for (const p of this.memory.poles()) h = Math.min(h, STABILITY_SAFETY * dopri5StableStep(p.re, p.im));
    return h;
  }

  shape(): number { return 0; }

  endForces(out: Float64Array): void { out.fill(0, 0, 6); }
}
