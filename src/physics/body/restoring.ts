/**
 * Hydrostatic restoring g(eta) of a wall-sided box (Fossen 2011, Sec. 4.1), three choices:
 *  - 'linear':            g = G eta, Fossen's small-angle body-frame form (Gmtrx, Eq. 4.29 ff.).
 *  - 'linear-consistent': g = J(eta)^T G eta, the gradient of V = 1/2 eta^T G eta mapped to the body
 *                         frame. Identical to first order; with it the undamped model conserves
 *                         E = 1/2 nu^T M nu + V exactly (a departure from Fossen, documented).
 *  - 'wall-sided':        g = J(eta)^T grad V with the wall-sided large-angle potential
 *                         V = 1/2 G33 z^2 + W [GM (1 - cos a) + 1/2 BM (1/cos a + cos a - 2)] for a = phi
 *                         (transverse) and a = theta (longitudinal), whose derivative is the classic
 *                         GZ = sin a (GM + 1/2 BM tan^2 a). Valid until the deck edge immerses or
 *                         the bilge emerges (see deckEdgeAngle). Default. For a hull other than the
 *                         box, its wall-sided approximation (GM and BM from the hull's mesh).
 *  - 'pressure':          g = -(buoyancy + weight) by pressure integration over the instantaneous
 *                         wetted mesh of the hull (hull/pressureRestoring.ts): exact at any heel,
 *                         trim and heave the mesh covers, for any hull; equal to 'wall-sided' for
 *                         the box wherever that is exact.
 * z, phi, theta are measured from the calm-water equilibrium, so g(0) = 0 (W = B at rest).
 */
import type { BargeParticulars, Environment } from './vessel.ts';
import { atan, cos, sincosAt } from '../math/detmath.ts';
import { PressureRestoring } from '../hull/pressureRestoring.ts';
import { rotationZyx } from './kinematics.ts';

export type RestoringKind = 'linear' | 'linear-consistent' | 'wall-sided' | 'pressure';
export const RESTORING_KINDS: readonly RestoringKind[] = ['wall-sided', 'linear-consistent', 'linear', 'pressure'];

export class Restoring {
  /** Diagonal of G about CO (x_F = 0 for a box): G33 = rho g Awp, G44 = rho g nabla GM_T, G55 = rho g nabla GM_L. */
  readonly G33: number;
  readonly G44: number;
  readonly G55: number;
  private readonly weight: number;
  private readonly GM_T: number;
  private readonly GM_L: number;
  private readonly BM_T: number;
  private readonly BM_L: number;
  /** [phi, theta] for sincosAt (angles through an array: no boxed double argument). */
  private readonly angles = new Float64Array(2);
  private readonly trig = new Float64Array(4);

  /** The pressure integration of restoring.model = "pressure" (null otherwise). */
  private readonly pressure: PressureRestoring | null = null;
  private readonly rotation = new Float64Array(9);

  constructor(readonly kind: RestoringKind, p: BargeParticulars, env: Environment) {
    if (kind === 'pressure') {
      if (!p.hull) throw new Error('restoring.model = "pressure" needs the hull mesh of the particulars (deriveBargeParticulars)');
      this.pressure = new PressureRestoring(p.hull.mesh, env.rho, env.g, p.mass, p.rg);
    }
    this.weight = env.rho * env.g * p.volume;
    this.G33 = env.rho * env.g * p.waterplaneArea;
    this.G44 = this.weight * p.GM_T;
    this.G55 = this.weight * p.GM_L;
    this.GM_T = p.GM_T; this.GM_L = p.GM_L; this.BM_T = p.BM_T; this.BM_L = p.BM_L;
  }

  /**
   * out = g(eta) (6), eta read from x[e..e+5]. R (3x3) and T (3x3) are the current kinematic
   * matrices, already computed by the caller for eta_dot.
   */
  evaluate(out: Float64Array, x: ArrayLike<number>, e: number, R: Float64Array, T: Float64Array): void {
    if (this.pressure) { this.pressure.evaluate(out, x, e, R); return; }
    const z = x[e + 2], phi = x[e + 3], theta = x[e + 4];
    let fz: number, kphi: number, ktheta: number;
    if (this.kind === 'wall-sided') {
      fz = this.G33 * z;
      // W sin a (GM + BM tan^2 a / 2), inline with sincos (no boxed doubles in the hot path).
      const sc = this.trig;
      const ang = this.angles;
      ang[0] = phi; ang[1] = theta;
      sincosAt(ang, 0, sc, 0);
      sincosAt(ang, 1, sc, 2);
      const tphi = sc[0] / sc[1], tth = sc[2] / sc[3];
      kphi = this.weight * sc[0] * (this.GM_T + 0.5 * this.BM_T * tphi * tphi);
      ktheta = this.weight * sc[2] * (this.GM_L + 0.5 * this.BM_L * tth * tth);
    } else {
      fz = this.G33 * z;
      kphi = this.G44 * phi;
      ktheta = this.G55 * theta;
    }
    if (this.kind === 'linear') {
      out[0] = 0; out[1] = 0; out[2] = fz; out[3] = kphi; out[4] = ktheta; out[5] = 0;
      return;
    }
    // J^T grad V: R^T [0, 0, fz] and T^T [kphi, ktheta, 0].
    out[0] = R[6] * fz;
    out[1] = R[7] * fz;
    out[2] = R[8] * fz;
    out[3] = T[0] * kphi + T[3] * ktheta;
    out[4] = T[1] * kphi + T[4] * ktheta;
    out[5] = T[2] * kphi + T[5] * ktheta;
  }

  /** Potential energy V(eta) (J) whose gradient the consistent forms use. */
  potentialEnergy(x: ArrayLike<number>, e: number): number {
    if (this.pressure) return this.pressure.potentialEnergy(x, e, rotationZyx(this.rotation, x[e + 3], x[e + 4], x[e + 5]));
    const z = x[e + 2], phi = x[e + 3], theta = x[e + 4];
    if (this.kind === 'wall-sided') {
      return 0.5 * this.G33 * z * z
        + this.wallSidedPotential(phi, this.GM_T, this.BM_T)
        + this.wallSidedPotential(theta, this.GM_L, this.BM_L);
    }
    return 0.5 * (this.G33 * z * z + this.G44 * phi * phi + this.G55 * theta * theta);
  }

  private wallSidedPotential(a: number, GM: number, BM: number): number {
    const c = cos(a);
    return this.weight * (GM * (1 - c) + 0.5 * BM * (1 / c + c - 2));
  }
}

/**
 * Heel angle (rad) at which a wall-sided box leaves the wall-sided formula: the deck edge
 * immerses (freeboard) or the bilge emerges (draft), whichever comes first.
 */
export function deckEdgeAngle(breadthOrLength: number, draft: number, depth: number): number {
  return atan(Math.min(depth - draft, draft) / (breadthOrLength / 2));
}
