/**
 * Noise-level terms of a database: a DOF whose radiation (its diagonal kernel
 * K_ii = B_ii + i omega (A_ii - A_inf,ii), or B_ii alone before A_inf is known) stays below
 * NOISE_LEVEL of the largest of its kind (translations 1-3 among themselves, rotations 4-6 among
 * themselves: the same units) is the solver's round-off, not data: the yaw of an axisymmetric body
 * (A66 ~ 1e-5 kg m^2 beside A44 ~ 1e5) is the usual case. Such a DOF is neither fitted (with the
 * couplings that involve it) nor judged by the warnings on damping tails, passivity or A_inf, which
 * would otherwise fire on noise (docs/hydrodynamics.md §4.3).
 */
import { hypot } from '../math/detmath.ts';

export const NOISE_LEVEL = 1e-6;

interface RadiationData {
  readonly omega: ArrayLike<number>;
  readonly addedMass: readonly ArrayLike<number>[];
  readonly radiationDamping: readonly ArrayLike<number>[];
}

/** Per DOF: true when its diagonal radiation is at noise level (see the module comment). */
export function noiseLevelDofs(db: RadiationData, addedMassInfinite: ArrayLike<number> | null): boolean[] {
  const mag = new Float64Array(6);
  for (let k = 0; k < db.omega.length; k++) {
    for (let i = 0; i < 6; i++) {
      const b = db.radiationDamping[k][i * 7];
      const a = addedMassInfinite ? db.omega[k] * (db.addedMass[k][i * 7] - addedMassInfinite[i * 7]) : 0;
      mag[i] = Math.max(mag[i], hypot(b, a));
    }
  }
  const kind = (i: number) => (i < 3 ? [0, 1, 2] : [3, 4, 5]);
  return Array.from({ length: 6 }, (_, i) => {
    const largest = Math.max(...kind(i).map((j) => mag[j]));
    return !(mag[i] > NOISE_LEVEL * largest);
  });
}
