/**
 * Box-barge particulars derived from dimensions and loading, the way a naval architect does it:
 * lightship + cargo tank content -> displacement -> draft -> KB, BM, KG, free-surface
 * correction -> GM_T, GM_L; inertia from the mass items; added mass from standard estimates.
 * Nothing here is hard-coded to the 42 m barge: change L, B, D or the loading and all follows.
 */

import { pow } from '../math/detmath.ts';
import { rectangleRollAddedInertiaPerRho } from '../waves/sectionRollInertia.ts';
import { boxHull, floatHull, type FloatedHull, type HullGeometry } from '../hull/geometry.ts';

export interface Environment {
  /** Water density (kg/m^3). */
  readonly rho: number;
  /** Acceleration of gravity (m/s^2). */
  readonly g: number;
  /** Water depth (m); Infinity for deep water. */
  readonly waterDepth: number;
}

export interface BargeLoading {
  /** Hull length, breadth, depth (moulded), m. */
  readonly length: number;
  readonly breadth: number;
  readonly depth: number;
  /** Lightship mass (kg) and its vertical centre above keel (m); lightship sits on the centreline midships. */
  readonly lightshipMass: number;
  readonly lightshipKG: number;
  /** The cargo tank: a box on the centreline midships (m), bottom height above keel (m). */
  readonly tankLength: number;
  readonly tankBreadth: number;
  readonly tankHeight: number;
  readonly tankBottom: number;
  /** Density of the tank content (kg/m^3) and its fill fraction 0..1 ("fullness"). */
  readonly cargoDensity: number;
  readonly fullness: number;
  /** Equal side-by-side compartments across the tank (longitudinal bulkheads + 1); divides the free-surface moment by n^2. */
  readonly tankDivisions: number;
  /** Equal fore-and-aft compartments along the tank (transverse bulkheads + 1); divides the longitudinal free-surface moment by n^2. */
  readonly tankLengthwiseDivisions: number;
  /** Apply the free-surface correction of a slack tank to GM. */
  readonly freeSurface: boolean;
  /** Optional overrides. KG (m above keel) replaces the computed KG; radii of gyration about the CG (m). */
  readonly kgOverride: number | null;
  readonly r44Override: number | null;
  readonly r55Override: number | null;
  readonly r66Override: number | null;
}

/** Everything the equations of motion need about the hull, in SI, about CO (waterline, midships). */
export interface BargeParticulars {
  readonly length: number;
  readonly breadth: number;
  readonly depth: number;
  readonly draft: number;
  readonly mass: number;
  /** Displaced volume nabla (m^3) and waterplane area (m^2). */
  readonly volume: number;
  readonly waterplaneArea: number;
  readonly KB: number;
  readonly KG: number;
  readonly BM_T: number;
  readonly BM_L: number;
  /** Free-surface correction subtracted from both GMs (m). */
  readonly freeSurfaceCorrection: number;
  readonly GM_T: number;
  readonly GM_L: number;
  /** CO to CG in body axes (m); z_g > 0 means the CG is below the waterline. */
  readonly rg: readonly [number, number, number];
  /** Inertia dyadic about the CG (kg m^2), row-major 3x3. */
  readonly Ig: Float64Array;
  /** Radii of gyration about the CG (m). */
  readonly radiiOfGyration: readonly [number, number, number];
  /**
   * The hull at its floating position (its mesh in the body frame, heel and trim there), when the
   * particulars come from a hull mesh (deriveBargeParticulars: every hull, the box included).
   */
  readonly hull?: FloatedHull;
}

/** Result of deriving particulars: either the particulars or the reasons the loading is impossible. */
export type ParticularsResult =
  | { readonly ok: true; readonly value: BargeParticulars }
  | { readonly ok: false; readonly issues: { path: string; message: string }[] };

/** Radii of gyration of the lightship about its own CG, as fractions of B and L (common barge estimates). */
const LIGHTSHIP_R44_OVER_B = 0.4;
const LIGHTSHIP_R55_OVER_L = 0.25;

/** Smallest draft accepted, as a fraction of the depth. */
export const MIN_DRAFT_FRACTION = 0.01;

/**
 * The particulars of a hull (the parametric box L x B x D of the loading by default) under the
 * loading: mass and centre of gravity from the lightship and the tank, the floating position by
 * equilibrium on the hull's mesh (hull/geometry.ts), and the hydrostatics there from the mesh
 * (KB, BM_T, BM_L about the centre of flotation, the waterplane). For the box they equal the
 * wall-sided formulas (draft = nabla / (L B), KB = T / 2, BM = B^2 / 12 T) to round-off
 * (tests/hull/hull.test.ts).
 */
export function deriveBargeParticulars(load: BargeLoading, env: Environment, hullGiven?: HullGeometry): ParticularsResult {
  const hull = hullGiven ?? boxHull(load.length, load.breadth, load.depth);
  const isBox = hull.kind === 'box';
  const L = hull.length, B = hull.breadth, D = hull.depth;
  const what = isBox ? 'the barge' : `the hull (${hull.label})`;
  const issues: { path: string; message: string }[] = [];
  if (load.tankLength > L || load.tankBreadth > B || load.tankBottom + load.tankHeight > D) {
    // Name the first field that does not fit (a real field, so the panel can mark it).
    const path = load.tankLength > L ? 'vessel.tank_length_m' : load.tankBreadth > B ? 'vessel.tank_breadth_m' : 'vessel.tank_height_m';
    issues.push({ path, message: `the cargo tank (${load.tankLength} x ${load.tankBreadth} x ${load.tankHeight} m from ${load.tankBottom} m above keel) does not fit inside the ${roundDim(L)} x ${roundDim(B)} x ${roundDim(D)} m hull: check ${path}` });
  }
  const tankVolume = load.tankLength * load.tankBreadth * load.tankHeight;
  const cargoMass = load.cargoDensity * tankVolume * load.fullness;
  const mass = load.lightshipMass + cargoMass;
  const volume = mass / env.rho;
  if (isBox) {
    const draft = volume / (L * B);
    if (!(draft < D)) {
      issues.push({ path: 'vessel.fullness', message: `this loading sinks the barge: displacement ${(mass / 1000).toFixed(1)} t needs a draft of ${draft.toFixed(3)} m, more than the depth ${D} m (reduce vessel.fullness below ${maxFullness(load, env).toFixed(3)} or the lightship mass)` });
    }
    if (draft < MIN_DRAFT_FRACTION * D) {
      // A barge floating on a film of water: the closed-form coefficients (B/T, BM = B^2/12T) are meaningless there.
      issues.push({ path: 'vessel.lightship_mass_kg', message: `this loading floats the barge at a draft of ${draft.toExponential(2)} m, less than ${MIN_DRAFT_FRACTION * 100} % of the depth ${D} m (${(MIN_DRAFT_FRACTION * D).toPrecision(3)} m): raise vessel.lightship_mass_kg (${load.lightshipMass} kg) or vessel.fullness (${load.fullness})` });
    }
  }
  if (issues.length > 0) return { ok: false, issues };

  const cargoHeight = load.tankHeight * load.fullness;
  const cargoKG = load.tankBottom + cargoHeight / 2;
  const computedKG = (load.lightshipMass * load.lightshipKG + cargoMass * cargoKG) / mass;
  const KG = load.kgOverride ?? computedKG;
  const kgPath = load.kgOverride !== null ? 'vessel.kg_m' : 'vessel.lightship_kg_m';
  // Lightship and tank sit on the centreline at midships: the CG is above the keel point there.
  const floated = floatHull(hull, mass, [0, 0, -KG], env.rho, env.g);
  if (!floated.ok) {
    const unstable = /unstable|upright/.test(floated.message);
    return { ok: false, issues: [{ path: unstable ? kgPath : 'vessel.fullness', message: `this loading (displacement ${(mass / 1000).toFixed(1)} t, KG ${KG.toFixed(3)} m) does not float ${what}: ${floated.message}` }] };
  }
  const f = floated.value;
  const w = f.wetted;
  const draft = f.draft;
  if (!isBox && draft < MIN_DRAFT_FRACTION * D) {
    return { ok: false, issues: [{ path: 'vessel.lightship_mass_kg', message: `this loading floats ${what} at a draft of ${draft.toExponential(2)} m, less than ${MIN_DRAFT_FRACTION * 100} % of its depth ${roundDim(D)} m: raise vessel.lightship_mass_kg (${load.lightshipMass} kg) or vessel.fullness (${load.fullness})` }] };
  }
  const waterplaneArea = w.waterplaneArea;
  const KB = draft - w.zB;
  const BM_T = (w.Ixx0 - waterplaneArea * w.yF * w.yF) / w.volume;
  const BM_L = (w.Iyy0 - waterplaneArea * w.xF * w.xF) / w.volume;
  // A slack tank's free surface lowers the effective CG by rho_c i / (rho nabla); a full or empty tank has none.
  const slack = load.fullness > 0 && load.fullness < 1;
  const n = load.tankDivisions;
  const iT = load.tankLength * load.tankBreadth * load.tankBreadth * load.tankBreadth / (12 * n * n);
  const nL = load.tankLengthwiseDivisions;
  const iL = load.tankBreadth * load.tankLength * load.tankLength * load.tankLength / (12 * nL * nL);
  const fsT = load.freeSurface && slack ? load.cargoDensity * iT / (env.rho * volume) : 0;
  const fsL = load.freeSurface && slack ? load.cargoDensity * iL / (env.rho * volume) : 0;
  const GM_T = KB + BM_T - KG - fsT;
  const GM_L = KB + BM_L - KG - fsL;
  if (!(GM_T > 0)) {
    issues.push({ path: kgPath, message: `this loading is unstable in roll: GM_T = ${GM_T.toFixed(3)} m <= 0 (KB ${KB.toFixed(3)} + BM_T ${BM_T.toFixed(3)} - KG ${KG.toFixed(3)} - free surface ${fsT.toFixed(3)} m); lower the KG` });
    return { ok: false, issues };
  }

  // Inertia about the total CG: lightship with standard radii, cargo as a solid block (liquid inertia
  // is usually taken frozen for rigid-body motion; its free surface is in GM above).
  const zgKeel = KG; // vertical CG above keel used for parallel-axis shifts
  const lsIx = load.lightshipMass * (sq(LIGHTSHIP_R44_OVER_B * B) + sq(load.lightshipKG - zgKeel));
  const lsIy = load.lightshipMass * (sq(LIGHTSHIP_R55_OVER_L * L) + sq(load.lightshipKG - zgKeel));
  const lsIz = load.lightshipMass * sq(LIGHTSHIP_R55_OVER_L * L);
  const cw = load.tankBreadth, cl = load.tankLength, ch = cargoHeight;
  const cIx = cargoMass * ((cw * cw + ch * ch) / 12 + sq(cargoKG - zgKeel));
  const cIy = cargoMass * ((cl * cl + ch * ch) / 12 + sq(cargoKG - zgKeel));
  const cIz = cargoMass * (cl * cl + cw * cw) / 12;
  const r44 = load.r44Override ?? Math.sqrt((lsIx + cIx) / mass);
  const r55 = load.r55Override ?? Math.sqrt((lsIy + cIy) / mass);
  const r66 = load.r66Override ?? Math.sqrt((lsIz + cIz) / mass);
  return {
    ok: true,
    value: {
      length: L, breadth: B, depth: D, draft, mass, volume, waterplaneArea,
      KB, KG, BM_T, BM_L, freeSurfaceCorrection: fsT, GM_T, GM_L,
      // The box's CG lies on the vertical of CO: exactly the wall-sided formula's [0, 0, T - KG].
      rg: isBox ? [0, 0, draft - KG] : f.cg,
      Ig: diag3(mass * r44 * r44, mass * r55 * r55, mass * r66 * r66),
      radiiOfGyration: [r44, r55, r66],
      hull: f,
    },
  };
}

function roundDim(x: number): string {
  return String(Math.round(x * 1000) / 1000);
}

/** Particulars given directly (reference checks, or a user who knows the mass properties). */
export function bargeParticularsFromMassProperties(p: {
  length: number; breadth: number; depth: number; draft: number; rho: number; zg: number;
  r44: number; r55: number; r66: number;
}): BargeParticulars {
  const volume = p.length * p.breadth * p.draft;
  const mass = p.rho * volume;
  const KB = p.draft / 2;
  const KG = p.draft - p.zg;
  const BM_T = sq(p.breadth) / (12 * p.draft);
  const BM_L = sq(p.length) / (12 * p.draft);
  return {
    length: p.length, breadth: p.breadth, depth: p.depth, draft: p.draft, mass, volume,
    waterplaneArea: p.length * p.breadth, KB, KG, BM_T, BM_L, freeSurfaceCorrection: 0,
    GM_T: KB + BM_T - KG, GM_L: KB + BM_L - KG, rg: [0, 0, p.zg],
    Ig: diag3(mass * sq(p.r44), mass * sq(p.r55), mass * sq(p.r66)),
    radiiOfGyration: [p.r44, p.r55, p.r66],
  };
}

/** The fill fraction at which the barge floats with its deck at the waterline. */
export function maxFullness(load: BargeLoading, env: Environment): number {
  const capacityMass = env.rho * load.length * load.breadth * load.depth - load.lightshipMass;
  return Math.max(0, capacityMass / (load.cargoDensity * load.tankLength * load.tankBreadth * load.tankHeight));
}

/** Options of the constant added-mass estimates. */
export interface AddedMassOptions {
  /** A33 = kappa3 rho B T L; kappa3 = 1 gives a33 = rho B T per metre (the report's corrected value). */
  readonly heaveFactor: number;
  /**
   * A44 = fraction * I44 about CO (the report: 0.15); null: from 2-D potential theory, the
   * section's high-frequency roll added inertia about the waterline times L (sectionRollInertia.ts).
   */
  readonly rollFraction: number | null;
}

/**
 * Diagonal added mass M_A about CO (kg, kg m^2):
 * A11 Soding (1982) 2.7 rho nabla^(5/3) / L^2; A22, A66 Clarke et al. (1983) regressions;
 * A33 = kappa3 rho B T L; A44 = rho L a44(B, T) / rho (strip theory, high-frequency limit) or
 * fraction (I_x,CG + m z_g^2); A55 = A33 L^2 / 12 (uniform strips).
 */
export function addedMassDiagonal(p: BargeParticulars, env: Environment, opt: AddedMassOptions): Float64Array {
  const { length: L, breadth: B, draft: T, volume } = p;
  const rho = env.rho;
  const Cb = p.volume / (L * B * T);
  const A11 = 2.7 * rho * pow(volume, 5 / 3) / (L * L);
  const A22 = (rho * L * L * L / 2) * Math.PI * sq(T / L) * (1 + 0.16 * Cb * B / T - 5.1 * sq(B / L));
  const A66 = (rho * L * L * L * L * L / 2) * Math.PI * sq(T / L) * (1 / 12 + 0.017 * Cb * B / T - 0.33 * B / L);
  const A33 = opt.heaveFactor * rho * B * T * L;
  const I44co = p.Ig[0] + p.mass * p.rg[2] * p.rg[2];
  const A44 = opt.rollFraction === null ? rho * L * rectangleRollAddedInertiaPerRho(B, T) : opt.rollFraction * I44co;
  const A55 = A33 * L * L / 12;
  return Float64Array.of(A11, A22, A33, A44, A55, A66);
}

/** x squared (x ** 2 is avoided in the core: see detmath.ts). */
function sq(x: number): number {
  return x * x;
}

function diag3(a: number, b: number, c: number): Float64Array {
  return Float64Array.of(a, 0, 0, 0, b, 0, 0, 0, c);
}
