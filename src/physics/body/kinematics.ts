/**
 * Kinematics of the zyx (yaw-pitch-roll) Euler angles, Fossen (2011) Sec. 2.2.1.
 * eta_dot = J(eta) nu with J = blockdiag(R(Theta), T(Theta)).
 */
import { cos, sin } from '../math/detmath';

/** |cos(theta)| below this is treated as the Euler singularity at theta = +-90 deg. */
export const EULER_SINGULARITY_COS = 1e-9;

/**
 * R(Theta) = Rz(psi) Ry(theta) Rx(phi): body to NED rotation (Fossen 2011, Eq. 2.18).
 * Writes 9 numbers row-major.
 */
export function rotationZyx(out: Float64Array, phi: number, theta: number, psi: number): Float64Array {
  const sc = ROTATION_TRIG;
  sc[0] = sin(phi); sc[1] = cos(phi); sc[2] = sin(theta); sc[3] = cos(theta); sc[4] = sin(psi); sc[5] = cos(psi);
  return rotationFromTrig(out, sc);
}
const ROTATION_TRIG = new Float64Array(6);

/**
 * The same R(Theta) from sc = [sin phi, cos phi, sin theta, cos theta, sin psi, cos psi], the
 * layout of the hot paths' sincos scratch (nothing boxed: numbers travel in arrays).
 */
export function rotationFromTrig(out: Float64Array, sc: Float64Array): Float64Array {
  const sphi = sc[0], cphi = sc[1], sth = sc[2], cth = sc[3], spsi = sc[4], cpsi = sc[5];
  out[0] = cpsi * cth;
  out[1] = -spsi * cphi + cpsi * sth * sphi;
  out[2] = spsi * sphi + cpsi * cphi * sth;
  out[3] = spsi * cth;
  out[4] = cpsi * cphi + sphi * sth * spsi;
  out[5] = -cpsi * sphi + sth * spsi * cphi;
  out[6] = -sth;
  out[7] = cth * sphi;
  out[8] = cth * cphi;
  return out;
}

/**
 * T(Theta): Euler-angle rates from body rates, Theta_dot = T nu2 (Fossen 2011, Eq. 2.28).
 * Returns false (and leaves `out` unspecified) at the singularity theta = +-90 deg, where T
 * does not exist; floating-point cos(pi/2) is 6e-17, not 0, so the guard is explicit.
 */
export function eulerRateMatrix(out: Float64Array, phi: number, theta: number): boolean {
  const cth = cos(theta);
  if (Math.abs(cth) < EULER_SINGULARITY_COS) return false;
  const cphi = cos(phi), sphi = sin(phi);
  const tth = sin(theta) / cth;
  out[0] = 1; out[1] = sphi * tth; out[2] = cphi * tth;
  out[3] = 0; out[4] = cphi; out[5] = -sphi;
  out[6] = 0; out[7] = sphi / cth; out[8] = cphi / cth;
  return true;
}

/** J(eta) = blockdiag(R, T) as a 6x6 row-major matrix; false at the Euler singularity. */
export function kinematicMatrix(out: Float64Array, eta: ArrayLike<number>, etaOffset = 0): boolean {
  const R = scratchR, T = scratchT;
  rotationZyx(R, eta[etaOffset + 3], eta[etaOffset + 4], eta[etaOffset + 5]);
  const ok = eulerRateMatrix(T, eta[etaOffset + 3], eta[etaOffset + 4]);
  out.fill(0);
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      out[i * 6 + j] = R[i * 3 + j];
      out[(i + 3) * 6 + j + 3] = ok ? T[i * 3 + j] : NaN;
    }
  }
  return ok;
}

const scratchR = new Float64Array(9);
const scratchT = new Float64Array(9);

/**
 * A load (force then moment, 6 numbers at load[l..l+5], body axes whose rotation R(Theta) is
 * R[r..r+8]) turned to NED and then into the axes of heading psi: Rz(psi)^T R tau, into
 * out[o..o+5] (out may be load itself). The axes of a body's slow heading, in which the
 * seakeeping frame's first-order equations are written (system/coupledFrame.ts, mooring/system.ts).
 */
export function turnToHeadingAxes(R: ArrayLike<number>, r: number, load: ArrayLike<number>, l: number, psi: number, out: Float64Array, o: number): void {
  const c = cos(psi), s = sin(psi);
  for (let part = 0; part < 2; part++) {
    const b = l + 3 * part;
    const nx = R[r] * load[b] + R[r + 1] * load[b + 1] + R[r + 2] * load[b + 2];
    const ny = R[r + 3] * load[b] + R[r + 4] * load[b + 1] + R[r + 5] * load[b + 2];
    const nz = R[r + 6] * load[b] + R[r + 7] * load[b + 1] + R[r + 8] * load[b + 2];
    out[o + 3 * part] = c * nx + s * ny;
    out[o + 3 * part + 1] = -s * nx + c * ny;
    out[o + 3 * part + 2] = nz;
  }
}
