/**
 * The settings of the page's Compute hydrodynamics (hullSolve.ts), apart from the solver so that
 * the page's main thread (the Hull folder) can name them without loading it.
 */
export const BEM_RESOLUTIONS = ['coarse', 'medium', 'fine'] as const;
export type BemResolution = (typeof BEM_RESOLUTIONS)[number];

/** Panels along the hull's length at each resolution (the panel size is L / n). */
export const PANELS_ALONG: Readonly<Record<BemResolution, number>> = { coarse: 16, medium: 24, fine: 32 };

export interface HullSolveSettings {
  readonly resolution: BemResolution;
  /** Irregular-frequency removal with a lid (docs/bem.md section 4). */
  readonly lid: boolean;
}

export const DEFAULT_SOLVE_SETTINGS: HullSolveSettings = { resolution: 'medium', lid: true };

/** Wave headings solved (deg, Seakeep's relative heading: the direction the waves travel towards, from the bow towards starboard; 180 = head seas). */
export const SOLVE_HEADINGS_DEG: readonly number[] = Array.from({ length: 12 }, (_, i) => 30 * i);

