/**
 * A fender: a compression-only nonlinear spring with damping and friction between a point of one
 * body (the fender's centre, p) and a plane of another (a hull side, a quay wall: point q, outward
 * normal n, both fixed in that body). With reach r (half the uncompressed fender), the gap and
 * compression are
 *   g = (p - q) . n,   delta = r - g   (NED vectors),
 * and while delta > 0 the normal force is F_n = max(0, f(delta) + c delta_dot): the spring law
 * f (a force-deflection curve, piecewise linear, or k delta + k3 delta^3) and a dashpot; the
 * maximum with 0 means the fender never pulls the bodies together (no sticking: the damping of a
 * fender opening faster than it springs back lets go instead). Friction opposes the relative
 * tangential velocity at p, F_t = -mu F_n v_t / sqrt(|v_t|^2 + v0^2) (Coulomb, regularised
 * below v0 = 0.02 m/s so that it is smooth).
 *
 * F_n acts along n on the fender's body at p and its reaction on the other body at the same
 * point: that pair is exactly the gradient of the potential V(delta) = int_0^delta f with respect
 * to both bodies' poses (d delta = -(d p_A - v_B(p) dt) . n to first order, the rotation of the
 * plane included), so without damping and friction the bodies' energy plus V is conserved
 * (tests/connections/fender.test.ts).
 */
import type { ModelWarning } from '../body/forceModel.ts';
import { applyForce, pointPosition, pointVelocity, type Attachment, type BodyKinematics, type Connection } from './connection.ts';

/** Velocity below which the friction is regularised (m/s). */
export const FENDER_FRICTION_VELOCITY_M_S = 0.02;

export interface FenderLaw {
  /** Linear stiffness k (N/m). */
  readonly stiffness: number;
  /** Cubic term k3 (N/m^3): f = k delta + k3 delta^3. */
  readonly cubic: number;
  /**
   * A force-deflection curve instead: deflections (m, increasing from 0) and forces (N), linear
   * between the points and beyond the last with the last slope. Null: the polynomial.
   */
  readonly curve: { readonly deflection: Float64Array; readonly force: Float64Array } | null;
}

export interface FenderDef {
  readonly name: string;
  readonly stem: string;
  /** The fender's body and centre (its frame). */
  readonly at: Attachment;
  /** The body it presses against, a point of the contact plane and its outward normal (that body's frame; unit). */
  readonly against: { readonly body: number; readonly point: readonly [number, number, number]; readonly normal: readonly [number, number, number] };
  /** Reach r (m): half the uncompressed fender, from its centre to the plane at first contact. */
  readonly reach: number;
  readonly law: FenderLaw;
  /** Linear damping c (N s/m) of the compression rate. */
  readonly damping: number;
  /** Friction coefficient mu. */
  readonly friction: number;
}

export class Fender implements Connection {
  readonly kind = 'fender' as const;
  readonly name: string;
  readonly channels: readonly string[];
  readonly warnings: ModelWarning[] = [];
  readonly ends: readonly [Attachment, Attachment];
  readonly stateCount = 0;
  stateOffset = 0;
  readonly shapePoints = 2;
  readonly def: FenderDef;
  /** Compression (m, < 0: open by that gap), normal and friction force (N) of the last evaluate. */
  compression = 0;
  normalForce = 0;
  frictionForce = 0;
  private readonly p = new Float64Array(6);
  private readonly v = new Float64Array(6);
  private readonly n = new Float64Array(3);
  private readonly f = new Float64Array(3);
  private warnedCurve = false;

  constructor(def: FenderDef) {
    this.def = def;
    this.name = def.name;
    this.ends = [def.at, { body: def.against.body, point: def.against.point }];
    this.channels = [`${def.stem}_force_kN`, `${def.stem}_compression_m`, `${def.stem}_friction_kN`];
  }

  /** The spring force f(delta) (N) of a compression delta >= 0. */
  springForce(delta: number): number {
    const law = this.def.law, c = law.curve;
    if (!c) return delta * (law.stiffness + law.cubic * delta * delta);
    const d = c.deflection, F = c.force, last = d.length - 1;
    let i = 1;
    while (i < last && d[i] < delta) i++;
    return F[i - 1] + ((F[i] - F[i - 1]) * (delta - d[i - 1])) / (d[i] - d[i - 1]);
  }

  /** The potential energy V(delta) = int_0^delta f (J). */
  energy(delta: number): number {
    if (!(delta > 0)) return 0;
    const law = this.def.law, c = law.curve;
    if (!c) return delta * delta * (0.5 * law.stiffness + 0.25 * law.cubic * delta * delta);
    const d = c.deflection, F = c.force, last = d.length - 1;
    let e = 0;
    for (let i = 1; i <= last; i++) {
      const hi = i === last ? delta : Math.min(delta, d[i]);
      if (hi <= d[i - 1]) break;
      const slope = (F[i] - F[i - 1]) / (d[i] - d[i - 1]);
      const w = hi - d[i - 1];
      e += F[i - 1] * w + 0.5 * slope * w * w;
    }
    return e;
  }

  evaluate(kin: BodyKinematics, _x: Float64Array, _dx: Float64Array | null): void {
    const def = this.def, a = def.at, b = def.against, p = this.p, n = this.n, f = this.f;
    pointPosition(kin, a.body, a.point, p, 0);
    pointPosition(kin, b.body, b.point, p, 3);
    // The plane's normal in NED.
    if (b.body < 0) { n[0] = b.normal[0]; n[1] = b.normal[1]; n[2] = b.normal[2]; }
    else {
      const R = kin.R, r = 9 * b.body, m = b.normal;
      n[0] = R[r] * m[0] + R[r + 1] * m[1] + R[r + 2] * m[2];
      n[1] = R[r + 3] * m[0] + R[r + 4] * m[1] + R[r + 5] * m[2];
      n[2] = R[r + 6] * m[0] + R[r + 7] * m[1] + R[r + 8] * m[2];
    }
    const gap = (p[0] - p[3]) * n[0] + (p[1] - p[4]) * n[1] + (p[2] - p[5]) * n[2];
    const delta = def.reach - gap;
    this.compression = delta;
    this.normalForce = 0; this.frictionForce = 0;
    f[0] = 0; f[1] = 0; f[2] = 0;
    if (!(delta > 0)) return;
    // Relative velocity of the fender's centre against the other body at the same point.
    const v = this.v;
    pointVelocity(kin, a.body, a.point, v, 0);
    this.otherBodyVelocityAt(kin, v);
    const rx = v[0] - v[3], ry = v[1] - v[4], rz = v[2] - v[5];
    const gapRate = rx * n[0] + ry * n[1] + rz * n[2];
    let fn = this.springForce(delta) - def.damping * gapRate;
    if (fn < 0) fn = 0;
    this.normalForce = fn;
    f[0] = fn * n[0]; f[1] = fn * n[1]; f[2] = fn * n[2];
    if (def.friction > 0 && fn > 0) {
      const tx = rx - gapRate * n[0], ty = ry - gapRate * n[1], tz = rz - gapRate * n[2];
      const vt = Math.sqrt(tx * tx + ty * ty + tz * tz);
      const s = (def.friction * fn) / Math.sqrt(vt * vt + FENDER_FRICTION_VELOCITY_M_S * FENDER_FRICTION_VELOCITY_M_S);
      f[0] -= s * tx; f[1] -= s * ty; f[2] -= s * tz;
      this.frictionForce = s * vt;
    }
    applyForce(kin, a.body, a.point, f, 0, 1);
    this.applyToOtherBodyAt(kin, f);
  }

  /** v[3..5] = velocity of the other body's material point at the fender's centre p[0..2]. */
  private otherBodyVelocityAt(kin: BodyKinematics, v: Float64Array): void {
    const body = this.def.against.body;
    if (body < 0) { v[3] = 0; v[4] = 0; v[5] = 0; return; }
    const local = this.localPointOfOther(kin);
    pointVelocity(kin, body, local, v, 3);
  }

  private readonly local = new Float64Array(3);

  /** The fender's centre in the other body's frame: R^T (p - origin). */
  private localPointOfOther(kin: BodyKinematics): Float64Array {
    const body = this.def.against.body, R = kin.R, r = 9 * body, e = 6 * body, p = this.p, q = this.local;
    const dx = p[0] - kin.eta[e], dy = p[1] - kin.eta[e + 1], dz = p[2] - kin.eta[e + 2];
    q[0] = R[r] * dx + R[r + 3] * dy + R[r + 6] * dz;
    q[1] = R[r + 1] * dx + R[r + 4] * dy + R[r + 7] * dz;
    q[2] = R[r + 2] * dx + R[r + 5] * dy + R[r + 8] * dz;
    return q;
  }

  private applyToOtherBodyAt(kin: BodyKinematics, f: Float64Array): void {
    const body = this.def.against.body;
    if (body < 0) return;
    applyForce(kin, body, this.localPointOfOther(kin), f, 0, -1);
  }

  writeChannels(out: Float64Array, offset: number): void {
    out[offset] = this.normalForce / 1000;
    out[offset + 1] = this.compression > 0 ? this.compression : 0;
    out[offset + 2] = this.frictionForce / 1000;
  }

  afterStep(t: number): boolean {
    const c = this.def.law.curve;
    if (c && !this.warnedCurve && this.compression > c.deflection[c.deflection.length - 1]) {
      this.warnedCurve = true;
      this.warnings.push({ code: 'fender.beyond_curve', message: `fender ${this.name}: compressed ${this.compression.toFixed(3)} m at t = ${t.toFixed(3)} s, beyond its curve's last deflection ${c.deflection[c.deflection.length - 1]} m; the force is extrapolated with the last slope.` });
    }
    return false;
  }

  shape(out: Float64Array): number {
    // The fender's centre and its contact point on the plane.
    const p = this.p, n = this.n;
    const gap = this.def.reach - this.compression;
    out[0] = p[0]; out[1] = p[1]; out[2] = p[2];
    out[3] = p[0] - gap * n[0]; out[4] = p[1] - gap * n[1]; out[5] = p[2] - gap * n[2];
    return 2;
  }

  endForces(out: Float64Array): void {
    const f = this.f;
    out[0] = f[0]; out[1] = f[1]; out[2] = f[2];
    out[3] = -f[0]; out[4] = -f[1]; out[5] = -f[2];
  }
}
