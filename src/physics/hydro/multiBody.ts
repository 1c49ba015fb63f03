/**
 * A multi-body hydrodynamic database (Capytaine's multi-body data sets: DOFs named BODY__Dof, the
 * RM3 layout): each body's own database (its diagonal 6 x 6 blocks, its excitation in the presence
 * of the others, its mass and hydrostatics), and the coupling blocks between bodies (the radiation
 * force on body b from the motion of body c: A_bc(omega), B_bc(omega), A_bc(infinity)), all in
 * Seakeep's conventions (hydro/convention.ts, per body). The coupled radiation's fit and its
 * memory: hydro/coupling.ts.
 */
import type { HydroDatabase } from './database.ts';

export interface CouplingBlock {
  /** The body the load acts on (row) and the body whose motion makes it (column), indices into `bodies`. */
  readonly row: number;
  readonly col: number;
  /** 36-entry row-major blocks per frequency of the bodies' `omega`, and at infinity (NED, about each body's reference point). */
  readonly addedMass: readonly Float64Array[];
  readonly radiationDamping: readonly Float64Array[];
  readonly addedMassInfinite: Float64Array;
}

export interface MultiBodyDatabase {
  readonly name: string;
  readonly source: string;
  /** The bodies' names as the file gives them (rm3_float, rm3_spar). */
  readonly bodyNames: readonly string[];
  /** Each body's own database, usable alone (no interaction). */
  readonly bodies: readonly HydroDatabase[];
  /** Every off-diagonal block (b != c). */
  readonly coupling: readonly CouplingBlock[];
}

/** Whether a value is a multi-body database (rather than one body's). */
export function isMultiBody(x: HydroDatabase | MultiBodyDatabase): x is MultiBodyDatabase {
  return (x as MultiBodyDatabase).bodyNames !== undefined;
}
