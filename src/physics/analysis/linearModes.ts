/**
 * Linear theory of the same model: undamped natural periods of heave, roll and pitch from the
 * generalized eigenproblem G x = omega^2 M x in the CO, all six DOFs free (surge-pitch and
 * sway-roll couple through m z_g). Set-up work, so mathjs is fine here.
 */
import { complex, eigs, lusolve, type Complex } from 'mathjs';
import { invert } from '../math/linalg.ts';
import { eigenPairs } from '../math/eigen.ts';
import { NumericalError, numerically } from '../math/numericalError.ts';
import { staticResidual } from './statics.ts';
import type { VesselModel } from '../body/vesselModel.ts';
import { hypot } from '../math/detmath.ts';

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
  const { eigenvectors } = numerically('eigen-analysis', 'the restoring-weighted inverse mass matrix (natural periods)', () => eigs(A));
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

// ------------------------------------------------------------------------------------------------
// The linearised model as matrices, its damped modes, and its frequency response.

export interface LinearSystem {
  readonly M: Float64Array;
  readonly D: Float64Array;
  readonly C: Float64Array;
}

export function linearSystem(model: VesselModel, eta0: ArrayLike<number> = [0, 0, 0, 0, 0, 0]): LinearSystem {
  // Tangent stiffness of every non-wave load about eta0 by central differences of the static
  // residual tau(eta) - g(eta): at rest in calm water this is G; about a moored equilibrium it also
  // holds the mooring's stiffness and the rotation of the extra buoyancy and line pull with the body.
  const C = new Float64Array(36);
  const steps = [1e-4, 1e-4, 1e-4, 1e-6, 1e-6, 1e-6];
  const e = new Float64Array(6), fp = new Float64Array(6), fm = new Float64Array(6);
  for (let j = 0; j < 6; j++) {
    for (let i = 0; i < 6; i++) e[i] = eta0[i];
    e[j] = eta0[j] + steps[j];
    staticResidual(model, e, fp);
    e[j] = eta0[j] - steps[j];
    staticResidual(model, e, fm);
    for (let i = 0; i < 6; i++) C[i * 6 + j] = -(fp[i] - fm[i]) / (2 * steps[j]);
  }
  // Entries at the level of the differencing noise are zeros (they only slow the eigen-solver).
  let cmax = 0;
  for (let i = 0; i < 36; i++) cmax = Math.max(cmax, Math.abs(C[i] * (i % 6 < 3 ? 1 : 1e-3) * (Math.floor(i / 6) < 3 ? 1e3 : 1)));
  for (let i = 0; i < 36; i++) if (Math.abs(C[i] * (i % 6 < 3 ? 1 : 1e-3) * (Math.floor(i / 6) < 3 ? 1e3 : 1)) < 1e-9 * cmax) C[i] = 0;
  // Restore any warm starts (mooring line solves) at the pose itself.
  staticResidual(model, eta0, fp);
  return { M: Float64Array.from(model.M), D: Float64Array.from(model.D_L), C };
}

export const DOF_NAMES = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'] as const;
export type DofName = typeof DOF_NAMES[number];

/** One oscillatory mode of the linear system (a complex pair of eigenvalues of the 12x12 state matrix). */
export interface DampedMode {
  /** DOF with the largest share of the mode shape (displacements weighted by sqrt(M_ii)). */
  readonly dof: DofName;
  /** Eigenvalue lambda = -zeta omega_n + i omega_d (rad/s). */
  readonly re: number;
  readonly im: number;
  /** Undamped natural frequency |lambda| (rad/s), damped frequency Im lambda, damping ratio -Re/|lambda|. */
  readonly omegaN: number;
  readonly omegaD: number;
  readonly zeta: number;
  /** Damped period 2 pi/omega_d (what zero up-crossings of a free decay measure) (s). */
  readonly dampedPeriod: number;
  /** 2 pi/omega_n (s). */
  readonly undampedPeriod: number;
  /** Decoupled estimate D_ii/(2 sqrt(C_ii M_ii)) of the dominant DOF. */
  readonly zetaDecoupled: number;
}

function toNumberArray(v: unknown): unknown[] {
  return Array.isArray(v) ? v : (v as { toArray(): unknown[] }).toArray();
}

function reIm(v: unknown): [number, number] {
  if (typeof v === 'number') return [v, 0];
  const c = v as { re?: number; im?: number };
  return [Number(c.re ?? 0), Number(c.im ?? 0)];
}

/** The 12 x 12 state matrix of the linear system's damped modes. */
export const STATE_MATRIX = 'the 12 x 12 state matrix [[-M^-1 D, -M^-1 C], [I, 0]] of the linear model';

/**
 * Damped modes of the linear system: eigenvalues of A = [[-M^-1 D, -M^-1 C], [I, 0]] (state
 * [eta_dot; eta]) by the Francis QR iteration (math/eigen.ts), one entry per complex pair
 * (Im > 0), sorted by frequency. Real eigenvalues (surge, sway, yaw of a free body: velocity decay
 * without restoring) are left out. Throws NumericalError (a singular mass matrix, no convergence).
 */
export function dampedModes(sys: LinearSystem): DampedMode[] {
  const Minv = invert(sys.M, 6);
  if (!Minv) throw new NumericalError('inverse', 'the mass matrix M = M_RB + M_A of the linear model', 'it is singular');
  const A = new Float64Array(144);
  for (let i = 0; i < 6; i++) {
    for (let j = 0; j < 6; j++) {
      let d = 0, c = 0;
      for (let k = 0; k < 6; k++) { d += Minv[i * 6 + k] * sys.D[k * 6 + j]; c += Minv[i * 6 + k] * sys.C[k * 6 + j]; }
      A[i * 12 + j] = -d; A[i * 12 + 6 + j] = -c;
    }
    A[(6 + i) * 12 + i] = 1;
  }
  const modes: DampedMode[] = [];
  for (const pair of eigenPairs(A, 12, STATE_MATRIX)) {
    const { re, im } = pair;
    const wn = hypot(re, im);
    if (!(im > 1e-9 * Math.max(1, wn))) continue;
    let dominant = 0, best = -1;
    for (let i = 0; i < 6; i++) {
      const w = hypot(pair.vectorRe[6 + i], pair.vectorIm[6 + i]) * Math.sqrt(Math.abs(sys.M[i * 7]));
      if (w > best) { best = w; dominant = i; }
    }
    const Cii = sys.C[dominant * 7], Mii = sys.M[dominant * 7], Dii = sys.D[dominant * 7];
    modes.push({
      dof: DOF_NAMES[dominant], re, im, omegaN: wn, omegaD: im, zeta: -re / wn,
      dampedPeriod: 2 * Math.PI / im, undampedPeriod: 2 * Math.PI / wn,
      zetaDecoupled: Cii > 0 ? Dii / (2 * Math.sqrt(Cii * Mii)) : NaN,
    });
  }
  modes.sort((a, b) => a.omegaN - b.omegaN);
  return modes;
}

/** The mode dominated by a DOF (the lowest in frequency if several), or null. */
export function modeOf(modes: readonly DampedMode[], dof: DofName): DampedMode | null {
  return modes.find((m) => m.dof === dof) ?? null;
}

/** Complex amplitudes of the six DOFs (m or rad per unit input), e^{+i omega t}. */
export interface ComplexVector {
  readonly re: Float64Array;
  readonly im: Float64Array;
}

/**
 * Steady response of the linear system to tau = Re{F e^{i omega t}}: solves
 * [-omega^2 M + i omega D + C] x = F with mathjs's complex LU. F in N and N m (body axes, about CO).
 */
export function frequencyResponse(sys: LinearSystem, omega: number, F: ComplexVector, extraDamping?: Float64Array, extraMass?: Float64Array): ComplexVector {
  const w2 = omega * omega;
  const Z: Complex[][] = [];
  for (let i = 0; i < 6; i++) {
    const row: Complex[] = [];
    for (let j = 0; j < 6; j++) {
      const k = i * 6 + j;
      const m = sys.M[k] + (extraMass ? extraMass[k] : 0);
      const d = sys.D[k] + (extraDamping ? extraDamping[k] : 0);
      row.push(complex(-w2 * m + sys.C[k], omega * d));
    }
    Z.push(row);
  }
  const rhs = Array.from({ length: 6 }, (_, i) => [complex(F.re[i], F.im[i])]);
  const subject = `the 6 x 6 impedance matrix -omega^2 M + i omega D + C at omega = ${omega} rad/s`;
  const x = numerically('linear solve', subject, () => lusolve(Z as unknown as number[][], rhs as unknown as number[][]) as unknown as unknown[][]);
  const out = { re: new Float64Array(6), im: new Float64Array(6) };
  for (let i = 0; i < 6; i++) {
    const [r, m] = reIm(toNumberArray(x[i])[0]);
    if (!Number.isFinite(r) || !Number.isFinite(m)) throw new NumericalError('linear solve', subject, `the response of ${DOF_NAMES[i]} is not finite (the matrix is singular at this frequency)`);
    out.re[i] = r; out.im[i] = m;
  }
  return out;
}
