/**
 * Static equilibrium of the vessel under restoring, mooring and steady loads (waves left out):
 * find eta with nu = 0 such that tau(eta) - g(eta) = 0. Damped Newton with a central-difference
 * Jacobian and an LU solve (linalg.ts luSolve, mathjs's algorithm): set-up work, run once before a simulation.
 */
import { luSolve } from '../math/linalg.ts';
import { ETA, STATE_SIZE } from '../body/forceModel.ts';
import { eulerRateMatrix, rotationZyx } from '../body/kinematics.ts';
import type { VesselModel } from '../body/vesselModel.ts';

export interface EquilibriumResult {
  readonly ok: boolean;
  /** Pose [x, y, z, phi, theta, psi] (m, rad) at equilibrium, or the best found. */
  readonly eta: Float64Array;
  readonly iterations: number;
  /** Largest residual force (N) and moment (N m). */
  readonly residualForce: number;
  readonly residualMoment: number;
  readonly message: string;
}

/** Force models that take part in the static solve (everything except the oscillatory waves). */
const STATIC_EXCLUDED = new Set(['wave', 'radiation']);

/** Generalized static load tau(eta) - g(eta) at nu = 0 (body frame, N and N m). */
export function staticResidual(model: VesselModel, eta: ArrayLike<number>, out: Float64Array): Float64Array {
  const x = new Float64Array(STATE_SIZE);
  for (let i = 0; i < 6; i++) x[ETA + i] = eta[i];
  const R = rotationZyx(new Float64Array(9), eta[3], eta[4], eta[5]);
  const T = new Float64Array(9);
  eulerRateMatrix(T, eta[3], eta[4]);
  const g = new Float64Array(6);
  model.evaluateRestoring(g, x, R, T);
  out.fill(0);
  const time = new Float64Array(1);
  for (const m of model.forceModels) if (!STATIC_EXCLUDED.has(m.id)) m.addLoads(out, time, x);
  for (let i = 0; i < 6; i++) out[i] -= g[i];
  return out;
}

export function solveStaticEquilibrium(model: VesselModel, start: ArrayLike<number> = new Float64Array(6), maxIterations = 50): EquilibriumResult {
  const p = model.particulars;
  const weight = model.environment.rho * model.environment.g * p.volume;
  const forceTol = 1e-9 * weight, momentTol = 1e-9 * weight * p.length;
  const eta = Float64Array.from(start);
  const F = new Float64Array(6), Fp = new Float64Array(6), Fm = new Float64Array(6), trial = new Float64Array(6);
  const steps = [1e-4, 1e-4, 1e-5, 1e-6, 1e-6, 1e-6];
  const norm = (f: Float64Array) => Math.max(
    Math.abs(f[0]) / forceTol, Math.abs(f[1]) / forceTol, Math.abs(f[2]) / forceTol,
    Math.abs(f[3]) / momentTol, Math.abs(f[4]) / momentTol, Math.abs(f[5]) / momentTol,
  );
  const result = (ok: boolean, iterations: number, message: string): EquilibriumResult => ({
    ok, eta, iterations, message,
    residualForce: Math.max(Math.abs(F[0]), Math.abs(F[1]), Math.abs(F[2])),
    residualMoment: Math.max(Math.abs(F[3]), Math.abs(F[4]), Math.abs(F[5])),
  });
  staticResidual(model, eta, F);
  for (let it = 0; it < maxIterations; it++) {
    const r0 = norm(F);
    if (r0 <= 1) return result(true, it, 'converged');
    // Jacobian dF/deta by central differences, column by column.
    const J: number[][] = Array.from({ length: 6 }, () => new Array<number>(6).fill(0));
    for (let j = 0; j < 6; j++) {
      trial.set(eta); trial[j] += steps[j];
      staticResidual(model, trial, Fp);
      trial.set(eta); trial[j] -= steps[j];
      staticResidual(model, trial, Fm);
      for (let i = 0; i < 6; i++) J[i][j] = (Fp[i] - Fm[i]) / (2 * steps[j]);
    }
    const dx = luSolve(J, Array.from(F, (f) => -f));
    if (!dx) {
      return result(false, it, 'no static equilibrium: the system has no stiffness in some direction (a steady load on a barge without mooring drifts away)');
    }
    if (!dx.every(Number.isFinite)) return result(false, it, 'no static equilibrium: the Jacobian is singular (no stiffness in surge, sway or yaw without mooring)');
    // Backtracking: halve the step until the residual falls.
    let lambda = 1;
    for (; lambda > 1e-4; lambda /= 2) {
      for (let i = 0; i < 6; i++) trial[i] = eta[i] + lambda * dx[i];
      staticResidual(model, trial, Fp);
      if (norm(Fp) < r0) break;
    }
    if (lambda <= 1e-4) return result(false, it, `static solve stalled at residual ${r0.toExponential(2)} x tolerance`);
    eta.set(trial);
    F.set(Fp);
  }
  return result(norm(F) <= 1, maxIterations, norm(F) <= 1 ? 'converged' : `no convergence in ${maxIterations} iterations`);
}
