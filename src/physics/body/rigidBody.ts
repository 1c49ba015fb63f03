/**
 * Rigid-body and added-mass inertia about the body origin CO, Fossen (2011) Sec. 3.3 and 6.3.
 */
import { skew3 } from '../math/linalg.ts';

/**
 * M_RB = [ m I3, -m S(r_g) ; m S(r_g), I_b ] with I_b = I_g - m S(r_g)^2 (Huygens-Steiner),
 * Fossen (2011) Eq. 3.44. `Ig` is the 3x3 inertia dyadic about the CG, row-major.
 */
export function rigidBodyMassMatrix(mass: number, rg: ArrayLike<number>, Ig: ArrayLike<number>): Float64Array {
  const M = new Float64Array(36);
  const S = skew3(new Float64Array(9), rg);
  const Ib = inertiaAboutOrigin(mass, rg, Ig);
  for (let i = 0; i < 3; i++) {
    M[i * 6 + i] = mass;
    for (let j = 0; j < 3; j++) {
      M[i * 6 + 3 + j] = -mass * S[i * 3 + j];
      M[(i + 3) * 6 + j] = mass * S[i * 3 + j];
      M[(i + 3) * 6 + 3 + j] = Ib[i * 3 + j];
    }
  }
  return M;
}

/** I_b = I_g + m ((r_g . r_g) I3 - r_g r_g^T): inertia about CO (Fossen 2011, Eq. 3.37). */
export function inertiaAboutOrigin(mass: number, rg: ArrayLike<number>, Ig: ArrayLike<number>): Float64Array {
  const Ib = new Float64Array(9);
  const rr = rg[0] * rg[0] + rg[1] * rg[1] + rg[2] * rg[2];
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      Ib[i * 3 + j] = Ig[i * 3 + j] + mass * ((i === j ? rr : 0) - rg[i] * rg[j]);
    }
  }
  return Ib;
}

/**
 * C(nu) from a 6x6 inertia matrix M by Fossen's Theorem 3.2 (MSS m2c): with the momenta
 * a = M11 nu1 + M12 nu2 and b = M21 nu1 + M22 nu2 of the symmetrised M,
 *   C = [ 0, -S(a) ; -S(a), -S(b) ]   (skew-symmetric).
 * Used for C_RB(nu) and C_A(nu); set-up and test use (the step uses coriolisTimesNu).
 */
export function coriolisMatrix(out: Float64Array, M: ArrayLike<number>, nu: ArrayLike<number>, nuOffset = 0): Float64Array {
  const ab = momenta(new Float64Array(6), M, nu, nuOffset);
  const Sa = skew3(new Float64Array(9), ab, 0);
  const Sb = skew3(new Float64Array(9), ab, 3);
  out.fill(0);
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      out[i * 6 + 3 + j] = -Sa[i * 3 + j];
      out[(i + 3) * 6 + j] = -Sa[i * 3 + j];
      out[(i + 3) * 6 + 3 + j] = -Sb[i * 3 + j];
    }
  }
  return out;
}

/**
 * out = C(nu) nu for the Theorem-3.2 C of a symmetric M, without forming C:
 *   C(nu) nu = [ nu2 x a ; nu1 x a + nu2 x b ].
 * Since C is linear in M, one call with M_RB + M_A gives C_RB(nu) nu + C_A(nu) nu.
 * `scratch` holds 6 numbers; nothing is allocated.
 */
export function coriolisTimesNu(
  out: Float64Array, M: ArrayLike<number>, nu: ArrayLike<number>, nuOffset: number, scratch: Float64Array,
): Float64Array {
  momenta(scratch, M, nu, nuOffset);
  const u = nu[nuOffset], v = nu[nuOffset + 1], w = nu[nuOffset + 2];
  const p = nu[nuOffset + 3], q = nu[nuOffset + 4], r = nu[nuOffset + 5];
  const a1 = scratch[0], a2 = scratch[1], a3 = scratch[2];
  const b1 = scratch[3], b2 = scratch[4], b3 = scratch[5];
  out[0] = q * a3 - r * a2;
  out[1] = r * a1 - p * a3;
  out[2] = p * a2 - q * a1;
  out[3] = v * a3 - w * a2 + q * b3 - r * b2;
  out[4] = w * a1 - u * a3 + r * b1 - p * b3;
  out[5] = u * a2 - v * a1 + p * b2 - q * b1;
  return out;
}

/** out = [a; b] = sym(M) nu: linear and angular momentum (Theorem 3.2 arguments). */
function momenta(out: Float64Array, M: ArrayLike<number>, nu: ArrayLike<number>, nuOffset: number): Float64Array {
  for (let i = 0; i < 6; i++) {
    let s = 0;
    for (let j = 0; j < 6; j++) s += 0.5 * (M[i * 6 + j] + M[j * 6 + i]) * nu[nuOffset + j];
    out[i] = s;
  }
  return out;
}
