/**
 * A hydrodynamic database (BEM coefficients of one rigid body), already converted into Seakeep's
 * conventions. Readers (hydro/readers/) produce it from Capytaine or WAMIT files; the radiation
 * and excitation models (hydro/) consume it. Nothing here knows which file it came from.
 *
 * Conventions (see docs/hydrodynamics.md), the same as the rest of the core:
 * - Body frame {b}: x forward, y starboard, z down; DOF order [surge, sway, heave, roll, pitch, yaw].
 * - Every 6x6 matrix and every moment refers to the reference point (normally CO: midships,
 *   centreline, calm waterline); `referencePoint_m` says where it is in {b} relative to CO.
 * - Matrices are 6x6 row-major Float64Arrays: entry (i, j) = load in DOF i per unit motion of j.
 * - Time convention e^{+i omega t}: a wave whose elevation at the reference point (at rest) is
 *   Re{a e^{i omega t}} gives the load Re{a X e^{i omega t}}. Capytaine (e^{-i omega t}) data are
 *   conjugated by the reader.
 * - Headings are RELATIVE wave headings beta (rad): the direction the waves travel TOWARDS,
 *   measured from body +x towards body +y (starboard). beta = pi is a head sea, pi/2 waves
 *   travelling towards starboard (coming from port). This is Seakeep's sea convention with the
 *   vessel's yaw subtracted (beta = psi_wave - psi).
 */
import type { ModelWarning } from '../body/forceModel.ts';

export const HYDRO_DOFS = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'] as const;

export interface HydroDatabase {
  /** Short human-readable name (file name or 'built-in barge, T = 3.0 m'). */
  readonly name: string;
  /** Where the numbers come from (solver, version, file). */
  readonly source: string;
  readonly rho: number;
  readonly g: number;
  /** Water depth (m); Infinity for deep water. */
  readonly waterDepth_m: number;
  /** Reference point of all matrices and moments, in {b} relative to CO (m). */
  readonly referencePoint_m: readonly [number, number, number];

  /** Finite radiation frequencies (rad/s), strictly ascending, all > 0. */
  readonly omega: Float64Array;
  /** A(omega_k), one 36-entry row-major matrix per frequency (kg, kg m, kg m^2). */
  readonly addedMass: readonly Float64Array[];
  /** B(omega_k), one 36-entry row-major matrix per frequency (N s/m, N s, N m s). */
  readonly radiationDamping: readonly Float64Array[];
  /** A(infinity), 36 entries. */
  readonly addedMassInfinite: Float64Array;
  /** 'file' when the file had omega = infinity; 'extrapolated' when estimated (and a warning says so). */
  readonly addedMassInfiniteSource: 'file' | 'extrapolated';

  /** Excitation frequencies (rad/s), strictly ascending (often the same as omega). */
  readonly excitationOmega: Float64Array;
  /** Relative headings beta (rad), strictly ascending, within [-pi, 2 pi). */
  readonly headings: Float64Array;
  /**
   * Excitation (diffraction + Froude-Krylov) per unit wave amplitude, e^{+i omega t}:
   * index ((iw * headings.length) + ih) * 6 + dof, N/m and N m/m.
   */
  readonly excitationRe: Float64Array;
  readonly excitationIm: Float64Array;
  /** True when `headings` cover only half the circle and the body is stated port-starboard symmetric. */
  readonly mirroredHeadings: boolean;

  /** Hydrostatic stiffness C (36 entries) about the reference point, when the file has it. */
  readonly hydrostaticStiffness: Float64Array | null;
  /** Rigid-body mass matrix M_RB about the reference point (36 entries), when the file has it. */
  readonly inertiaMatrix: Float64Array | null;
  /** Centre of gravity in {b} relative to CO (m), when the file has it. */
  readonly centreOfGravity_m: readonly [number, number, number] | null;
  /** Displaced volume (m^3), when known. */
  readonly displacedVolume_m3: number | null;
  /** Draft (m) at which the body was computed, when known. */
  readonly draft_m: number | null;

  /**
   * Highest frequency (rad/s) the source's panel mesh resolves, when the source states its mesh
   * (the built-in barge: Capytaine's own rule, wavelength >= 8 times the largest panel radius).
   * The radiation fit leaves out the data above it (radiationFit.ts, screenRadiationData).
   * Absent or null: not known (imported files carry no mesh).
   */
  readonly meshOmegaMax_rad_s?: number | null;
  /**
   * True for a database whose unphysical data are known and documented (the built-in barge:
   * docs/hydrodynamics.md §3): what the radiation fit leaves out of it is a note (hydro-info,
   * RadiationFit.notes), not a warning on every run. Absent: a warning (imported files).
   */
  readonly artefactsDocumented?: boolean;

  /**
   * A fixed radiation-fit structure (pairs and order per pair) for databases of one family, so
   * that they give the same state layout (the built-in barge at every draft); absent or null: the
   * fit searches the order per pair (imported files).
   */
  readonly radiationFitPlan?: RadiationFitPlan | null;

  /**
   * Mean wave drift data (hydro/drift.ts), when the source has it: a quadratic form in the body's
   * motion (far-field Kochin functions: it follows the run's own loading and damping), or a table
   * computed by the source for its own mass properties (used as it is). Absent or null: none.
   */
  readonly meanDrift?: MeanDriftForm | MeanDriftTable | null;

  /** What the reader noticed (extrapolated A_inf, B not decaying at the last frequency, ...). */
  readonly warnings: readonly ModelWarning[];
}

/**
 * Far-field mean drift as a Hermitian form in v = [1, xi_1 .. xi_6] (xi: the motion RAO per m of
 * wave amplitude, this database's conventions), per frequency and heading, for d = surge force,
 * sway force (N per m^2 of amplitude), yaw moment (N m per m^2):
 *   F_d = Re(v^H Q_d v) = q00 + 2 Re(sum_n q0n_n xi_n) + Re(xi^H rr xi)
 * (Q_d[0][0] = q00, Q_d[0][n] = q0n_n, Q_d[n][0] = conj(q0n_n), Q_d[m][n] = rr_mn, Hermitian).
 * The radiation-radiation block rr is the same at every heading.
 */
export interface MeanDriftForm {
  readonly kind: 'form';
  readonly source: string;
  /** Frequencies (rad/s), ascending. */
  readonly omega: Float64Array;
  /** Relative headings (rad, Seakeep's convention), ascending in [0, 2 pi): the full circle. */
  readonly headings: Float64Array;
  /** [(iw * 3 + d) * 36 + m * 6 + n] */
  readonly rrRe: Float64Array;
  readonly rrIm: Float64Array;
  /** [(iw * nh + ih) * 3 + d] */
  readonly q00: Float64Array;
  /** [((iw * nh + ih) * 3 + d) * 6 + n] */
  readonly q0nRe: Float64Array;
  readonly q0nIm: Float64Array;
}

/**
 * Mean drift per m^2 of amplitude computed by the source for its own body and mass properties
 * (WAMIT .8/.9): used as it is, whatever the scenario's loading; `assumes` says what it was made for.
 */
export interface MeanDriftTable {
  readonly kind: 'table';
  readonly source: string;
  readonly assumes: string;
  readonly omega: Float64Array;
  readonly headings: Float64Array;
  /** [(iw * nh + ih) * 3 + d], d = surge force, sway force, yaw moment. */
  readonly values: Float64Array;
}

/** Which DOF pairs the radiation fit fits and at which order (see radiationFit.ts). */
export interface RadiationFitPlan {
  readonly pairs: readonly { readonly i: number; readonly j: number; readonly order: number }[];
  /**
   * Optional least-squares weighting of the fit (radiationFit.ts): rows inside
   * [lo_rad_s, hi_rad_s] weigh 1, rows outside `outside` (0 < outside <= 1). Absent: uniform.
   */
  readonly band?: RadiationFitBand | null;
}

export interface RadiationFitBand {
  readonly lo_rad_s: number;
  readonly hi_rad_s: number;
  readonly outside: number;
}
