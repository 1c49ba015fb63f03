/**
 * NED <-> three.js, in one place (docs/conventions.md):
 *   three.x = east (y_ned), three.y = up (-z_ned), three.z = south (-x_ned).
 * As a matrix, v_three = C v_ned with C = [[0,1,0],[0,0,-1],[-1,0,0]] (det +1, so right-handed
 * frames stay right-handed).
 *
 * A body at pose eta = [x, y, z, phi, theta, psi] maps body point r_b to NED p + R(Theta) r_b
 * (R = Rz Ry Rx, the core's rotationZyx). Its three.js object gets position C p and the rotation
 * C R C^T, and its children are built in "body axes seen in three.js" coordinates C r_b:
 *   local.x = starboard, local.y = up (-z_b), local.z = aft (-x_b).
 * Nothing here depends on three.js itself (plain numbers), so it is unit-tested in Node.
 */
import { rotationZyx } from '../physics/body/kinematics.ts';

/** v_three = C v_ned, into out (length >= offset + 3). */
export function nedToThree(x: number, y: number, z: number, out: { x: number; y: number; z: number }): void {
  out.x = y; out.y = -z; out.z = -x;
}

/** The inverse: v_ned = C^T v_three. */
export function threeToNed(x: number, y: number, z: number, out: Float64Array | number[], offset = 0): void {
  out[offset] = -z; out[offset + 1] = x; out[offset + 2] = -y;
}

/** C R C^T (row-major 3x3) for zyx Euler angles (rad), into out (9). */
export function bodyRotationInThree(out: Float64Array, phi: number, theta: number, psi: number): Float64Array {
  const R = rotationZyx(new Float64Array(9), phi, theta, psi);
  // (C R C^T)_ij = sum C_ia R_ab C_jb; C maps index 0<-1 (+), 1<-2 (-), 2<-0 (-).
  const map = [[1, 1], [2, -1], [0, -1]] as const; // row i of C: (column, sign)
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const [a, sa] = map[i], [b, sb] = map[j];
      out[3 * i + j] = sa * sb * R[3 * a + b];
    }
  }
  return out;
}

/** Unit quaternion (x, y, z, w) of a proper rotation matrix (row-major), Shepperd's method. */
export function quaternionOfMatrix(m: ArrayLike<number>, out: { x: number; y: number; z: number; w: number }): void {
  const m00 = m[0], m01 = m[1], m02 = m[2], m10 = m[3], m11 = m[4], m12 = m[5], m20 = m[6], m21 = m[7], m22 = m[8];
  const tr = m00 + m11 + m22;
  if (tr > 0) {
    const s = 0.5 / Math.sqrt(tr + 1);
    out.w = 0.25 / s; out.x = (m21 - m12) * s; out.y = (m02 - m20) * s; out.z = (m10 - m01) * s;
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    out.w = (m21 - m12) / s; out.x = 0.25 * s; out.y = (m01 + m10) / s; out.z = (m02 + m20) / s;
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    out.w = (m02 - m20) / s; out.x = (m01 + m10) / s; out.y = 0.25 * s; out.z = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    out.w = (m10 - m01) / s; out.x = (m02 + m20) / s; out.y = (m12 + m21) / s; out.z = 0.25 * s;
  }
}

const scratch = new Float64Array(9);

/**
 * THE conversion of a NED pose to three.js: position (C p) and quaternion (C R C^T).
 * eta angles in radians.
 */
export function poseToThree(
  x: number, y: number, z: number, phi: number, theta: number, psi: number,
  position: { x: number; y: number; z: number }, quaternion: { x: number; y: number; z: number; w: number },
): void {
  nedToThree(x, y, z, position);
  quaternionOfMatrix(bodyRotationInThree(scratch, phi, theta, psi), quaternion);
}

/** Body point (x fwd, y stbd, z down) to the hull object's local three.js coordinates (C r_b). */
export function bodyToLocal(x: number, y: number, z: number, out: { x: number; y: number; z: number }): void {
  nedToThree(x, y, z, out);
}

/** Hull-local three.js point back to body coordinates (C^T). */
export function localToBody(x: number, y: number, z: number, out: Float64Array | number[]): void {
  threeToNed(x, y, z, out);
}
