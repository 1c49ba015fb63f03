/**
 * The frequency dependence of a BEM model's radiation for the linear analyses: which database a
 * model uses, A(omega) - A_inf and B(omega) from it, and the damped modes with A and B taken at each
 * mode's own natural frequency (docs/hydrodynamics.md).
 */
import { BemExcitationModel } from '../hydro/bemExcitation.ts';
import { ConvolutionRadiation } from '../hydro/convolution.ts';
import type { HydroDatabase } from '../hydro/database.ts';
import { fittedAB } from '../hydro/radiationFit.ts';
import type { VesselModel } from '../body/vesselModel.ts';
import { dampedModes, type DampedMode, type DofName, type LinearSystem } from './linearModes.ts';

/** The database of a BEM model (its excitation model or radiation), or null for the closed form. */
export function modelDatabase(model: VesselModel): HydroDatabase | null {
  for (const f of model.forceModels) {
    if (f instanceof BemExcitationModel) return f.db;
  }
  return null;
}

/** A(omega) - A_inf and B(omega) of a database, linear in omega, clamped to its range (36 each). */
export function radiationAt(db: HydroDatabase, omega: number): { dA: Float64Array; B: Float64Array } {
  const om = db.omega, n = om.length;
  let lo = 0, f = 0;
  if (omega >= om[n - 1]) { lo = n - 1; } else if (omega > om[0]) {
    while (lo < n - 2 && om[lo + 1] <= omega) lo++;
    f = (omega - om[lo]) / (om[lo + 1] - om[lo]);
  }
  const hi = Math.min(lo + 1, n - 1);
  const dA = new Float64Array(36), B = new Float64Array(36);
  for (let p = 0; p < 36; p++) {
    dA[p] = (1 - f) * db.addedMass[lo][p] + f * db.addedMass[hi][p] - db.addedMassInfinite[p];
    B[p] = (1 - f) * db.radiationDamping[lo][p] + f * db.radiationDamping[hi][p];
  }
  return { dA, B };
}

/** Whether the model's radiation is frequency dependent (memory), so A(omega), B(omega) apply. */
export function hasMemory(model: VesselModel): boolean {
  return model.radiation !== null || model.forceModels.some((f) => f instanceof ConvolutionRadiation);
}

/**
 * A(omega) - A_inf and B(omega) that the model integrates: its fitted state-space memory where it
 * has one (what the run integrates; skipped pairs are zero), else its database's values; null
 * without memory (or a convolution model whose database is not reachable from its force models).
 */
export function modelRadiationAt(model: VesselModel, omega: number): { dA: Float64Array; B: Float64Array } | null {
  if (model.radiation) {
    const dA = new Float64Array(36), B = new Float64Array(36);
    for (const p of model.radiation.fit.pairs) {
      const r = fittedAB(p, 0, omega);
      dA[p.i * 6 + p.j] = r.A; B[p.i * 6 + p.j] = r.B;
    }
    return { dA, B };
  }
  const db = modelDatabase(model);
  return db && hasMemory(model) ? radiationAt(db, omega) : null;
}

/** The linear system with A(omega) - A_inf added to M and B(omega) to D (sys itself without memory). */
export function systemAt(model: VesselModel, sys: LinearSystem, omega: number): LinearSystem {
  const r = modelRadiationAt(model, omega);
  if (!r) return sys;
  const M = Float64Array.from(sys.M), D = Float64Array.from(sys.D);
  for (let p = 0; p < 36; p++) { M[p] += r.dA[p]; D[p] += r.B[p]; }
  return { M, D, C: sys.C };
}

/**
 * The damped mode dominated by a DOF with A and B at its own natural frequency: fixed-point
 * iteration omega <- omega_n(A(omega), B(omega)) from the A_inf mode (converges in a few steps:
 * A varies slowly near the natural frequencies). Without memory, the constant-coefficient mode.
 */
export function ownFrequencyMode(model: VesselModel, sys: LinearSystem, dof: DofName, start: DampedMode | null): DampedMode | null {
  if (!start || !modelRadiationAt(model, start.omegaN)) return start;
  let mode = start;
  for (let it = 0; it < 30; it++) {
    const next = dampedModes(systemAt(model, sys, mode.omegaN)).find((m) => m.dof === dof);
    if (!next) return mode;
    const done = Math.abs(next.omegaN - mode.omegaN) <= 1e-9 * mode.omegaN;
    mode = next;
    if (done) break;
  }
  return mode;
}
