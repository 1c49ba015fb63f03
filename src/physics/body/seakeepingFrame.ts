/**
 * The seakeeping frame (docs/hydrodynamics.md §4.6, issue 25): earth-fixed axes turned by the
 * vessel's SLOW heading psi_lf = psi - psi_wf, where psi_wf is the wave-frequency yaw that the
 * run's RAOs predict for the sea (waves/frameLoads.ts; the wave-load model computes it at every
 * evaluation and publishes it in its `frame`). First-order loads (excitation, radiation memory,
 * linear and quadratic damping, added mass) are defined in these axes and enter the body-frame
 * equations rotated by
 *   P = Rz(psi_wf) Ry(theta) Rx(phi)      (body -> seakeeping axes)
 * as tau_b = P^T F_s, so that their inertial-frame value Rz(psi_lf) F_s has no product with the
 * wave-frequency roll, pitch or yaw (a vertical force tilting with roll, a horizontal one turning
 * with yaw: a spurious mean). In calm water psi_wf = 0 (P = Ry Rx, the frame of issue 11).
 *
 * The frame array a wave model publishes: [dx, dy, dpsi, dpsi_dot, sx, sy, sx_dot, sy_dot] =
 * the predicted wave-frequency motion of CO in NED (m), its yaw (rad) and yaw rate (rad/s), and
 * the same horizontal offset (m) and its rate (m/s) in the seakeeping axes.
 *
 * The first-order moments are taken about the SLOW point, CO less that offset: a load model
 * applies M_CO = M_s - r_wf x F_s, r_wf = (sx, sy, 0) (aboutSlowPointInPlace; the vertical
 * component, the one a mean drift has). About the moving CO, the product of the wave-frequency
 * surge and sway with the first-order force leaves a mean yaw moment: the force is the rigid
 * body's m a_G, so this is m z_g times roll and pitch accelerations crossed with the offset when
 * the CG is above or below CO (11 % of the physical yaw drift of an oblique 6 s sea with KG 2 m).
 * For the radiation inertia -d/dt(A nu_s), whose force is partly in the mass matrix, the same
 * product is applied in the form with the same mean, r x d/dt g = d/dt(r x g) - r_dot x g
 * (g = A nu_s's force): -r_dot x g (addedMassAboutSlowPoint).
 */
import { sincosAt } from '../math/detmath.ts';

/** Offsets in a frame array. */
export const FRAME_DX = 0;
export const FRAME_DY = 1;
export const FRAME_DPSI = 2;
export const FRAME_DPSI_DOT = 3;
export const FRAME_SX = 4;
export const FRAME_SY = 5;
export const FRAME_SXD = 6;
export const FRAME_SYD = 7;
export const FRAME_SIZE = 8;

/** P (row-major 3x3) into out[0..8] for the state x and the frame array (its FRAME_DPSI). scratch: 8 numbers. */
export function seakeepingRotation(out: Float64Array, x: Float64Array, frame: Float64Array, scratch: Float64Array): void {
  sincosAt(x, 9, scratch, 0);
  sincosAt(x, 10, scratch, 2);
  const sp = scratch[0], cp = scratch[1], st = scratch[2], ct = scratch[3];
  // Q = Ry(theta) Rx(phi)
  const q00 = ct, q01 = st * sp, q02 = st * cp;
  const q11 = cp, q12 = -sp;
  const q20 = -st, q21 = ct * sp, q22 = ct * cp;
  let sd = 0, cd = 1;
  if (frame[FRAME_DPSI] !== 0) { sincosAt(frame, FRAME_DPSI, scratch, 4); sd = scratch[4]; cd = scratch[5]; }
  out[0] = cd * q00; out[1] = cd * q01 - sd * q11; out[2] = cd * q02 - sd * q12;
  out[3] = sd * q00; out[4] = sd * q01 + cd * q11; out[5] = sd * q02 + cd * q12;
  out[6] = q20; out[7] = q21; out[8] = q22;
}

/** v[o..o+5] (force and moment, seakeeping axes) rotated in place into body axes: P^T v. */
export function seakeepingToBodyInPlace(P: Float64Array, v: Float64Array, o: number): void {
  for (let k = o; k < o + 6; k += 3) {
    const a = v[k], b = v[k + 1], c = v[k + 2];
    v[k] = P[0] * a + P[3] * b + P[6] * c;
    v[k + 1] = P[1] * a + P[4] * b + P[7] * c;
    v[k + 2] = P[2] * a + P[5] * b + P[8] * c;
  }
}

/** out[0..5] = P nu (the body velocities nu = x[0..5] in seakeeping axes). */
export function bodyToSeakeeping(P: Float64Array, x: Float64Array, out: Float64Array): void {
  for (let k = 0; k < 6; k += 3) {
    const a = x[k], b = x[k + 1], c = x[k + 2];
    out[k] = P[0] * a + P[1] * b + P[2] * c;
    out[k + 1] = P[3] * a + P[4] * b + P[5] * c;
    out[k + 2] = P[6] * a + P[7] * b + P[8] * c;
  }
}

/**
 * v[o..o+5] (force and moment about CO's slow point, seakeeping axes) to the moment about CO, in
 * place: M_z -= sx F_y - sy F_x (a linear map: it applies to a resisting load as to a load).
 */
export function aboutSlowPointInPlace(frame: Float64Array, v: Float64Array, o: number): void {
  v[o + 5] -= frame[FRAME_SX] * v[o + 1] - frame[FRAME_SY] * v[o];
}

/**
 * The yaw moment (seakeeping axes) to add to the radiation inertia's resisting load A d/dt(nu_s)
 * for its moment about CO (above): sx_dot g_y - sy_dot g_x, g = A nu_s's force (gx, gy).
 */
export function addedMassAboutSlowPoint(frame: Float64Array, gx: number, gy: number): number {
  return frame[FRAME_SXD] * gy - frame[FRAME_SYD] * gx;
}

/** A frame of zeros: calm water, or a model that predicts no wave-frequency motion. */
export const CALM_FRAME: Float64Array = new Float64Array(FRAME_SIZE);
