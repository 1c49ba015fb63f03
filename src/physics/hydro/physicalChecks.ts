/**
 * Physical checks of a hydrodynamic database, made once on the HydroDatabase (after its reader,
 * for NetCDF3, NetCDF4/HDF5 and WAMIT alike, and for the built-in barge), before anything runs.
 * A database that no floating body can have is refused (HydroReadError naming the file, the
 * variable, the frequency and the DOF); one that floats unstably is accepted with a warning.
 *
 * The rules and their tolerances (docs/hydrodynamics.md, "Physical checks"):
 * - magnitudes: every coefficient (A, A_inf, B, C, M_RB, excitation) finite and at most
 *   MAX_HYDRO_COEFFICIENT in SI units (far above the largest ship: a 600,000 t tanker has heave
 *   added mass ~1e9 kg, pitch inertia ~1e14 kg m^2); frequencies in (0, MAX_HYDRO_OMEGA_RAD_S];
 *   rho and g of water on Earth (the readers refuse headings beyond one turn: degrees given as radians);
 * - the rigid-body mass matrix (inertia_matrix), when given: symmetric to SYMMETRY_TOLERANCE_MASS
 *   of sqrt(M_ii M_jj) and positive definite;
 * - the infinite-frequency added mass: symmetric to SYMMETRY_TOLERANCE_ADDED_MASS of
 *   sqrt(|A_ii A_jj|) and positive semi-definite to PSD_TOLERANCE (the fluid's kinetic energy is
 *   never negative); with inertia_matrix, M_RB + A_inf positive definite;
 * - radiation damping: its symmetric part non-negative definite (radiation only takes energy
 *   away). BEM output has isolated non-passive frequencies (irregular frequencies, the short-wave
 *   end the mesh does not resolve); the radiation fit leaves those out with a warning
 *   (radiationFit.ts screenRadiationData, tolerance PASSIVITY_TOLERANCE of the peak damping).
 *   Refused: a DOF whose damping is nowhere positive but somewhere negative, and a database
 *   non-passive at so many frequencies that fewer than MIN_FIT_FREQUENCIES passive ones remain;
 * - hydrostatic stiffness, when given: heave C33 > 0 (a waterplane always restores heave);
 *   roll and pitch restoring (the heave-roll-pitch block) positive definite, else a warning that
 *   the floating position is unstable (a run then stops when the motion runs away).
 */
import type { ModelWarning } from '../body/forceModel.ts';
import { notPositiveDefinite } from '../math/eigen.ts';
import { symmetricEigenvalues } from '../math/linalg.ts';
import type { HydroDatabase } from './database.ts';
import { HYDRO_DOFS } from './database.ts';
import { HydroReadError } from './readers/errors.ts';
import { MIN_FIT_FREQUENCIES, PASSIVITY_TOLERANCE } from './radiationFit.ts';

/** Largest magnitude of any coefficient, in SI units (kg, kg m, kg m^2, N s/m, N/m, N m, N/m per m ...). */
export const MAX_HYDRO_COEFFICIENT = 1e15;
/** Highest frequency a database may hold (rad/s): a 0.063 s wave period, beyond any BEM of a floating body. */
export const MAX_HYDRO_OMEGA_RAD_S = 100;
/** Water density and gravity accepted (kg/m^3, m/s^2). */
export const WATER_DENSITY_RANGE: readonly [number, number] = [500, 2000];
export const GRAVITY_RANGE: readonly [number, number] = [1, 30];
/** Asymmetry |M_ij - M_ji| allowed, relative to sqrt(M_ii M_jj): the rigid-body mass is exactly symmetric. */
export const SYMMETRY_TOLERANCE_MASS = 1e-6;
/** The same for A_inf, which BEM gives only nearly symmetric (the barge's: up to 5 % in sway-roll). */
export const SYMMETRY_TOLERANCE_ADDED_MASS = 0.25;
/** Lowest eigenvalue allowed of A_inf scaled by its diagonal (D^-1/2 A D^-1/2). */
export const PSD_TOLERANCE = 0.01;

export type HydroVariable = 'constants' | 'omega' | 'headings' | 'addedMass' | 'addedMassInfinite' | 'radiationDamping' | 'excitation' | 'hydrostaticStiffness' | 'inertiaMatrix';

/** Where each of the database's variables is in its file(s), for the messages: [file, variable]. */
export type HydroVariableNames = Readonly<Record<HydroVariable, readonly [string, string]>>;

/** Capytaine's variable names (NetCDF3 and NetCDF4 files). */
export function capytaineNames(file: string, addedMassInfiniteSource: HydroDatabase['addedMassInfiniteSource'] = 'file'): HydroVariableNames {
  return {
    constants: [file, ''], omega: [file, 'omega'], headings: [file, 'wave_direction'], addedMass: [file, 'added_mass'],
    addedMassInfinite: [file, addedMassInfiniteSource === 'file' ? 'added_mass at omega = inf' : 'added mass at omega = inf (estimated from added_mass and radiation_damping)'],
    radiationDamping: [file, 'radiation_damping'], excitation: [file, 'excitation_force (or diffraction_force + Froude_Krylov_force)'],
    hydrostaticStiffness: [file, 'hydrostatic_stiffness'], inertiaMatrix: [file, 'inertia_matrix'],
  };
}

/** WAMIT's: .1 (PER I J Abar Bbar), .3 (excitation), .hst; scales from the options. */
export function wamitNames(radiation: string, excitation: string | null, hydrostatics: string | null): HydroVariableNames {
  return {
    constants: [radiation, 'rho/g (options)'], omega: [radiation, 'PER'], headings: [excitation ?? radiation, 'BETA'], addedMass: [radiation, 'Abar'],
    addedMassInfinite: [radiation, 'Abar at PER = 0 (omega = inf)'], radiationDamping: [radiation, 'Bbar'], excitation: [excitation ?? radiation, 'Re, Im'],
    hydrostaticStiffness: [hydrostatics ?? radiation, 'Cbar'], inertiaMatrix: [radiation, 'mass (from the scenario)'],
  };
}

const fmt = (x: number) => (Number.isFinite(x) ? x.toPrecision(4) : String(x));

/**
 * Checks a database; returns the warnings to add (an unstable floating position) or throws
 * HydroReadError. `resolvedOmegaMax` leaves frequencies above a stated mesh limit out of the
 * damping rule (the built-in barge's meshOmegaMax_rad_s).
 */
export function checkHydroPhysics(db: HydroDatabase, names: HydroVariableNames = capytaineNames(db.name, db.addedMassInfiniteSource)): ModelWarning[] {
  const refuse = (variable: HydroVariable, problem: string): never => {
    const [file, name] = names[variable];
    throw new HydroReadError(file, name || null, problem);
  };
  const fileOf = (variable: HydroVariable) => names[variable][0];
  const warnings: ModelWarning[] = [];

  // Constants and grids.
  if (!(db.rho >= WATER_DENSITY_RANGE[0] && db.rho <= WATER_DENSITY_RANGE[1])) refuse('constants', `water density ${fmt(db.rho)} kg/m^3 is outside [${WATER_DENSITY_RANGE.join(', ')}] kg/m^3`);
  if (!(db.g >= GRAVITY_RANGE[0] && db.g <= GRAVITY_RANGE[1])) refuse('constants', `gravity ${fmt(db.g)} m/s^2 is outside [${GRAVITY_RANGE.join(', ')}] m/s^2`);
  for (const [label, grid] of [['radiation', db.omega], ['excitation', db.excitationOmega]] as const) {
    for (let k = 0; k < grid.length; k++) {
      if (!(grid[k] > 0 && grid[k] <= MAX_HYDRO_OMEGA_RAD_S)) refuse('omega', `${label} frequency ${fmt(grid[k])} rad/s (entry ${k}) is outside (0, ${MAX_HYDRO_OMEGA_RAD_S}] rad/s (a fill value or a wrong unit?)`);
    }
  }
  // Magnitudes of every coefficient.
  const bound = (variable: HydroVariable, m: ArrayLike<number>, unitOf: (i: number, j: number) => string, where: string) => {
    for (let p = 0; p < m.length; p++) {
      const x = m[p];
      if (Number.isFinite(x) && Math.abs(x) <= MAX_HYDRO_COEFFICIENT) continue;
      const i = Math.floor(p / 6), j = p % 6;
      refuse(variable, `${fmt(x)} ${unitOf(i, j)} at ${where}, ${HYDRO_DOFS[i]}-${HYDRO_DOFS[j]}, is ${Number.isFinite(x) ? `beyond the bound of ${MAX_HYDRO_COEFFICIENT.toExponential(0)} for any floating body` : 'not finite'}`);
    }
  };
  const massUnit = (i: number, j: number) => ['kg', 'kg m', 'kg m^2'][(i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0)];
  const dampingUnit = (i: number, j: number) => ['N s/m', 'N s', 'N m s'][(i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0)];
  const stiffnessUnit = (i: number, j: number) => ['N/m', 'N', 'N m'][(i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0)];
  db.addedMass.forEach((m, k) => bound('addedMass', m, massUnit, `omega ${fmt(db.omega[k])} rad/s`));
  db.radiationDamping.forEach((m, k) => bound('radiationDamping', m, dampingUnit, `omega ${fmt(db.omega[k])} rad/s`));
  bound('addedMassInfinite', db.addedMassInfinite, massUnit, 'omega = inf');
  if (db.inertiaMatrix) bound('inertiaMatrix', db.inertiaMatrix, massUnit, 'the matrix');
  if (db.hydrostaticStiffness) bound('hydrostaticStiffness', db.hydrostaticStiffness, stiffnessUnit, 'the matrix');
  const nh = db.headings.length;
  for (const part of [db.excitationRe, db.excitationIm]) {
    for (let p = 0; p < part.length; p++) {
      const x = part[p];
      if (Number.isFinite(x) && Math.abs(x) <= MAX_HYDRO_COEFFICIENT) continue;
      const d = p % 6, ih = Math.floor(p / 6) % nh, iw = Math.floor(p / 6 / nh);
      refuse('excitation', `${fmt(x)} ${d < 3 ? 'N/m' : 'N m/m'} at omega ${fmt(db.excitationOmega[iw])} rad/s, heading ${fmt(db.headings[ih] * 180 / Math.PI)} deg, ${HYDRO_DOFS[d]}, is ${Number.isFinite(x) ? `beyond the bound of ${MAX_HYDRO_COEFFICIENT.toExponential(0)}` : 'not finite'}`);
    }
  }

  // The rigid-body mass matrix.
  if (db.inertiaMatrix) {
    const M = db.inertiaMatrix;
    for (let i = 0; i < 6; i++) {
      if (!(M[i * 7] > 0)) refuse('inertiaMatrix', `the mass matrix is not positive definite: its ${HYDRO_DOFS[i]}-${HYDRO_DOFS[i]} entry is ${fmt(M[i * 7])} ${massUnit(i, i)} (a mass or moment of inertia must be positive)`);
    }
    asymmetry(M, SYMMETRY_TOLERANCE_MASS, (i, j, r) => refuse('inertiaMatrix', `the mass matrix is not symmetric: ${HYDRO_DOFS[i]}-${HYDRO_DOFS[j]} ${fmt(M[i * 6 + j])} vs ${HYDRO_DOFS[j]}-${HYDRO_DOFS[i]} ${fmt(M[j * 6 + i])} (${fmt(r)} of sqrt(M_ii M_jj), beyond ${SYMMETRY_TOLERANCE_MASS})`));
    const bad = notPositiveDefinite(scaled(M), 6);
    if (bad) refuse('inertiaMatrix', `the mass matrix is not positive definite (Cholesky pivot ${fmt(bad.pivot)} at ${HYDRO_DOFS[bad.index]}, scaled by the diagonal): check the mass, the centre of gravity and the inertia terms`);
  }

  // A_inf: symmetric and positive semi-definite; with M_RB, the total mass positive definite.
  const Ainf = db.addedMassInfinite;
  asymmetry(Ainf, SYMMETRY_TOLERANCE_ADDED_MASS, (i, j, r) => refuse('addedMassInfinite', `the added mass is not symmetric: ${HYDRO_DOFS[i]}-${HYDRO_DOFS[j]} ${fmt(Ainf[i * 6 + j])} vs ${HYDRO_DOFS[j]}-${HYDRO_DOFS[i]} ${fmt(Ainf[j * 6 + i])} (${fmt(r)} of sqrt(|A_ii A_jj|), beyond ${SYMMETRY_TOLERANCE_ADDED_MASS})`));
  for (let i = 0; i < 6; i++) {
    if (Ainf[i * 7] < 0) refuse('addedMassInfinite', `the ${HYDRO_DOFS[i]}-${HYDRO_DOFS[i]} added mass at infinite frequency is negative (${fmt(Ainf[i * 7])} ${massUnit(i, i)}): the fluid's kinetic energy cannot be negative`);
  }
  const lowest = lowestScaledEigenvalue(Ainf);
  if (lowest.value < -PSD_TOLERANCE) refuse('addedMassInfinite', `the added mass at infinite frequency is not positive semi-definite (an eigenvalue ${fmt(100 * lowest.value)} % of the diagonal, mostly ${HYDRO_DOFS[lowest.dof]}; tolerance ${100 * PSD_TOLERANCE} %): the fluid's kinetic energy cannot be negative`);
  if (db.inertiaMatrix) {
    const total = Float64Array.from(db.inertiaMatrix, (m, p) => m + Ainf[p]);
    const bad = notPositiveDefinite(scaled(total), 6);
    if (bad) refuse('inertiaMatrix', `the total mass matrix M_RB + A_inf (with ${names.addedMassInfinite[1]}) is not positive definite (Cholesky pivot ${fmt(bad.pivot)} at ${HYDRO_DOFS[bad.index]}): check ${names.inertiaMatrix[1]} and the added mass in ${fileOf('inertiaMatrix')}`);
  }

  // Radiation damping: non-passive at isolated frequencies is a BEM artefact the fit leaves out;
  // nowhere passive is refused.
  checkDamping(db, refuse);

  // Hydrostatic stiffness.
  const C = db.hydrostaticStiffness;
  if (C) {
    if (!(C[14] > 0)) refuse('hydrostaticStiffness', `the heave stiffness C33 = ${fmt(C[14])} N/m is not positive: a floating body's waterplane always restores heave (a sign error, or a body that does not float)`);
    const unstable: string[] = [];
    if (!(C[21] > 0)) unstable.push(`roll (C44 = ${fmt(C[21])} N m)`);
    if (!(C[28] > 0)) unstable.push(`pitch (C55 = ${fmt(C[28])} N m)`);
    if (unstable.length === 0) {
      // The coupled heave-roll-pitch block (scaled) must be positive definite too.
      const block = new Float64Array(9);
      for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) block[a * 3 + b] = 0.5 * (C[(2 + a) * 6 + 2 + b] + C[(2 + b) * 6 + 2 + a]) / Math.sqrt(C[(2 + a) * 7] * C[(2 + b) * 7]);
      const bad = notPositiveDefinite(block, 3);
      if (bad) unstable.push(`the coupled heave-roll-pitch restoring (not positive definite at ${HYDRO_DOFS[2 + bad.index]})`);
    }
    if (unstable.length) {
      warnings.push({
        code: 'hydro.unstable_floating_position',
        message: `${fileOf('hydrostaticStiffness')}: ${names.hydrostaticStiffness[1]}: the floating position is unstable in ${unstable.join(' and ')}: the body capsizes from the slightest offset; a run stops with an integration failure when its motion grows without bound.`,
      });
    }
  }
  return warnings;
}

/** D^-1/2 S D^-1/2 of the symmetric part S (D = |diag|, zeros left as 1). */
function scaled(m: ArrayLike<number>): Float64Array {
  const s = new Float64Array(36);
  const d = Array.from({ length: 6 }, (_, i) => (Math.abs(m[i * 7]) > 0 ? 1 / Math.sqrt(Math.abs(m[i * 7])) : 1));
  for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) s[i * 6 + j] = 0.5 * (m[i * 6 + j] + m[j * 6 + i]) * d[i] * d[j];
  return s;
}

function lowestScaledEigenvalue(m: ArrayLike<number>): { value: number; dof: number } {
  const s = scaled(m);
  const ev = symmetricEigenvalues(Float64Array.from(s), 6);
  let value = Infinity;
  for (const v of ev) value = Math.min(value, v);
  let dof = 0;
  for (let i = 1; i < 6; i++) if (s[i * 7] < s[dof * 7]) dof = i;
  return { value, dof };
}

function asymmetry(m: ArrayLike<number>, tolerance: number, fail: (i: number, j: number, relative: number) => void): void {
  for (let i = 0; i < 6; i++) for (let j = i + 1; j < 6; j++) {
    const scale = Math.sqrt(Math.abs(m[i * 7] * m[j * 7]));
    const diff = Math.abs(m[i * 6 + j] - m[j * 6 + i]);
    if (diff === 0) continue;
    const r = scale > 0 ? diff / scale : Infinity;
    if (r > tolerance) fail(i, j, r);
  }
}

function checkDamping(db: HydroDatabase, refuse: (variable: HydroVariable, problem: string) => never): void {
  const N = db.omega.length;
  const limit = db.meshOmegaMax_rad_s != null && Number.isFinite(db.meshOmegaMax_rad_s) ? db.meshOmegaMax_rad_s : Infinity;
  const peak = new Float64Array(6);
  const lowest = new Float64Array(6).fill(Infinity), lowestAt = new Int32Array(6);
  for (let k = 0; k < N; k++) {
    if (db.omega[k] > limit) continue;
    for (let i = 0; i < 6; i++) {
      const b = db.radiationDamping[k][i * 7];
      if (b > peak[i]) peak[i] = b;
      if (b < lowest[i]) { lowest[i] = b; lowestAt[i] = k; }
    }
  }
  for (let i = 0; i < 6; i++) {
    if (peak[i] === 0 && lowest[i] < 0) {
      refuse('radiationDamping', `the ${HYDRO_DOFS[i]} damping is negative (down to ${fmt(lowest[i])} at omega ${fmt(db.omega[lowestAt[i]])} rad/s) and nowhere positive: radiation damping only takes energy away (a sign error?)`);
    }
  }
  // Frequencies where the scaled symmetric part has an eigenvalue below -PASSIVITY_TOLERANCE.
  const scale = Float64Array.from(peak, (p) => (p > 0 ? 1 / Math.sqrt(p) : 0));
  const S = new Float64Array(36);
  let passive = 0, considered = 0, first = -1, worst = 0, worstAt = 0, worstDof = -1;
  for (let k = 0; k < N; k++) {
    if (db.omega[k] > limit) continue;
    considered++;
    const B = db.radiationDamping[k];
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) S[i * 6 + j] = 0.5 * (B[i * 6 + j] + B[j * 6 + i]) * scale[i] * scale[j];
    let diag = 0, dof = 0;
    for (let i = 0; i < 6; i++) if (S[i * 7] < diag) { diag = S[i * 7]; dof = i; }
    const ev = symmetricEigenvalues(S, 6);
    let min = Infinity;
    for (const v of ev) min = Math.min(min, v);
    if (min >= -PASSIVITY_TOLERANCE) { passive++; continue; }
    if (first < 0) first = k;
    if (min < worst) { worst = min; worstAt = k; worstDof = diag < -PASSIVITY_TOLERANCE ? dof : -1; }
  }
  if (first >= 0 && passive < Math.min(MIN_FIT_FREQUENCIES, considered)) {
    const where = worstDof >= 0 ? `${HYDRO_DOFS[worstDof]} damping` : 'a coupled mode';
    refuse('radiationDamping', `the damping is not passive at ${considered - passive} of ${considered} frequencies (from omega ${fmt(db.omega[first])} rad/s; worst at omega ${fmt(db.omega[worstAt])} rad/s, ${where}: an eigenvalue of the damping matrix ${fmt(100 * worst)} % of the peak damping), leaving ${passive} passive ones where at least ${MIN_FIT_FREQUENCIES} are needed: radiation damping only takes energy away`);
  }
}
