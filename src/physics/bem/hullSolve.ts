/**
 * The solve the page's Hull > Compute hydrodynamics runs (docs/bem.md, section 9): the scenario's
 * hull at the floating position its loading gives, re-meshed at the chosen resolution with a row
 * of vertices on the waterline, posed (heel, trim, sinkage) and clipped there; rotation centre CO
 * (the run's body-frame origin, on the calm water above the keel at midships), so the database
 * refers to the very point the simulator uses; the scenario's water depth, density and gravity.
 * No mass is given: the file's stiffness holds the buoyancy terms only and the run takes its mass
 * and restoring from the scenario's loading and hull (the reader says so).
 */
import type { FloatedHull } from '../hull/geometry.ts';
import { posed } from '../hull/mesh.ts';
import { sinCos } from '../hull/floating.ts';
import { wettedPart } from '../hull/clip.ts';
import type { BemRequest } from './dataset.ts';
import { PANELS_ALONG, SOLVE_HEADINGS_DEG, type HullSolveSettings } from './solveSettings.ts';

export { BEM_RESOLUTIONS, DEFAULT_SOLVE_SETTINGS, PANELS_ALONG, SOLVE_HEADINGS_DEG, type BemResolution, type HullSolveSettings } from './solveSettings.ts';

/**
 * The frequencies the page solves (rad/s): 0.1 to 2.0 in steps of 0.1, then 2.25, 2.5, 2.75 and 3
 * (the radiation fit needs the damping past its peak: hydro.damping_not_decaying otherwise), those
 * whose wavelength holds at least PAGE_PANELS_PER_WAVELENGTH panels of the target size. Checked on
 * the Gunnerus (docs/bem.md section 9): A and B are smooth to 2.75 rad/s at coarse (L/16) and to 3
 * at medium (L/24), and go wrong beyond (3.5-4 rad/s), where the solver warns anyway.
 */
export const SOLVE_OMEGAS: readonly number[] = [
  ...Array.from({ length: 20 }, (_, i) => Math.round((i + 1) * 1e8) / 1e9),
  2.25, 2.5, 2.75, 3,
];
export const PAGE_PANELS_PER_WAVELENGTH = 4;

/** SOLVE_OMEGAS up to the wavelength of PAGE_PANELS_PER_WAVELENGTH panels of `panel` m (deep-water dispersion). */
export function solveOmegas(panel: number, g: number): number[] {
  const top = Math.sqrt((2 * Math.PI * g) / (PAGE_PANELS_PER_WAVELENGTH * panel));
  return SOLVE_OMEGAS.filter((w) => w <= top + 1e-9);
}

export interface HullSolvePlan {
  readonly request: BemRequest;
  /** Panel size (m). */
  readonly panel: number;
}

/**
 * The BEM request for a floated hull (deriveBargeParticulars' `hull`) in water of this depth (m;
 * Infinity for deep water), density and gravity.
 */
export function hullSolvePlan(f: FloatedHull, env: { readonly rho: number; readonly g: number; readonly waterDepth: number }, s: HullSolveSettings): HullSolvePlan {
  const h = f.hull;
  const panel = h.length / PANELS_ALONG[s.resolution];
  // A hull that can be meshed again (the box, a specification) is, at this panel size and with
  // a row of vertices at the midships draft; an uploaded mesh is solved on its own panels.
  const closed = h.remesh ? posed(h.remesh(panel, f.draft), f.draft, f.heel, f.trim, sinCos, h.mesh.name) : f.mesh;
  const wetted = wettedPart(closed);
  const omega = solveOmegas(panel, env.g);
  if (!Number.isFinite(env.waterDepth)) omega.unshift(0);
  return {
    panel,
    request: {
      name: h.label, wetted, omega, headings: SOLVE_HEADINGS_DEG.map((d) => (d * Math.PI) / 180),
      depth: env.waterDepth, rho: env.rho, g: env.g, rotationCentre: [0, 0, 0], lid: s.lid,
    },
  };
}
