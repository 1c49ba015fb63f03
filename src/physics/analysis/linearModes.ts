/**
 * Linear theory of the same model: undamped natural periods of heave, roll and pitch from the
 * generalized eigenproblem G x = omega^2 M x in the CO, all six DOFs free (surge-pitch and
 * sway-roll couple through m z_g). Set-up work, so mathjs is fine here.
 */
import { eigs } from 'mathjs';
import type { VesselModel } from '../vesselModel.ts';

export interface NaturalPeriods {
  /** Seconds; null where the mode has no restoring or is unstable. */
  readonly heave: number | null;
  readonly roll: number | null;
  readonly pitch: number | null;
}

export function naturalPeriods(model: VesselModel): NaturalPeriods {
  const G = [0, 0, model.restoring.G33, model.restoring.G44, model.restoring.G55, 0];
  const S = G.map((g) => Math.sqrt(Math.max(g, 0)));
  // The nonzero eigenvalues of M^-1 G equal those of the symmetric S M^-1 S, S = G^(1/2).
  const A: number[][] = [];
  for (let i = 0; i < 6; i++) {
    const row: number[] = [];
    for (let j = 0; j < 6; j++) row.push(S[i] * 0.5 * (model.Minv[i * 6 + j] + model.Minv[j * 6 + i]) * S[j]);
    A.push(row);
  }
  const { eigenvectors } = eigs(A);
  const result: Record<number, number | null> = { 2: null, 3: null, 4: null };
  for (const { value, vector } of eigenvectors) {
    const w2 = Number(value);
    if (!(w2 > 1e-12)) continue;
    const vec = (Array.isArray(vector) ? vector : (vector as { toArray(): number[] }).toArray()).map(Number);
    let dominant = 0;
    for (let i = 1; i < 6; i++) if (Math.abs(vec[i]) > Math.abs(vec[dominant])) dominant = i;
    if (dominant in result) result[dominant] = 2 * Math.PI / Math.sqrt(w2);
  }
  return { heave: result[2], roll: result[3], pitch: result[4] };
}
