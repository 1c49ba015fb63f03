/**
 * What `hydro-info` prints and the page shows after an upload: a plain-JSON summary of a
 * HydroDatabase (degrees at this boundary, as everywhere outside the core).
 */
import type { ModelWarning } from '../body/forceModel.ts';
import { HYDRO_DOFS, type HydroDatabase } from './database.ts';
import { fittedAB, type RadiationFit } from './radiationFit.ts';

export interface HydroFitPairSummary {
  readonly pair: string;
  readonly order: number;
  readonly r2A: number;
  readonly r2B: number;
}

export interface HydroSummary {
  readonly name: string;
  readonly source: string;
  readonly dofs: readonly string[];
  readonly frequencies: { readonly count: number; readonly min_rad_s: number; readonly max_rad_s: number };
  readonly headings: { readonly count: number; readonly values_deg: readonly number[] };
  readonly excitationFrequencies: { readonly count: number; readonly min_rad_s: number | null; readonly max_rad_s: number | null };
  readonly addedMassInfiniteSource: 'file' | 'extrapolated';
  readonly rho_kg_m3: number;
  readonly g_m_s2: number;
  readonly waterDepth_m: number | 'infinite';
  readonly referencePoint_m: readonly number[];
  readonly hasHydrostaticStiffness: boolean;
  readonly hasInertiaMatrix: boolean;
  readonly centreOfGravity_m: readonly number[] | null;
  readonly displacedVolume_m3: number | null;
  readonly draft_m: number | null;
  /** The radiation-memory fit, when one was made. */
  readonly fit: { readonly stateCount: number; readonly pairs: readonly HydroFitPairSummary[]; readonly negligiblePairs: readonly string[] } | null;
  readonly warnings: readonly ModelWarning[];
  /** What the radiation fit left out of a database whose artefacts are documented (the built-in barge; imported files: none, they get warnings). */
  readonly notes: readonly ModelWarning[];
}

const round = (x: number, digits = 6) => Number(x.toPrecision(digits));

export function pairName(i: number, j: number): string {
  return `${HYDRO_DOFS[i]}-${HYDRO_DOFS[j]}`;
}

export interface FitLike {
  readonly pairs: readonly { readonly i: number; readonly j: number; readonly order: number; readonly r2A: number; readonly r2B: number }[];
  readonly skipped: readonly { readonly i: number; readonly j: number }[];
  readonly stateCount: number;
  readonly warnings: readonly ModelWarning[];
  readonly notes?: readonly ModelWarning[];
}

export function summarizeDatabase(db: HydroDatabase, fit: FitLike | null = null): HydroSummary {
  const n = db.omega.length, ne = db.excitationOmega.length;
  return {
    name: db.name,
    source: db.source,
    dofs: [...HYDRO_DOFS],
    frequencies: { count: n, min_rad_s: round(db.omega[0]), max_rad_s: round(db.omega[n - 1]) },
    headings: { count: db.headings.length, values_deg: Array.from(db.headings, (h) => round((h * 180) / Math.PI)) },
    excitationFrequencies: { count: ne, min_rad_s: ne ? round(db.excitationOmega[0]) : null, max_rad_s: ne ? round(db.excitationOmega[ne - 1]) : null },
    addedMassInfiniteSource: db.addedMassInfiniteSource,
    rho_kg_m3: db.rho,
    g_m_s2: db.g,
    waterDepth_m: Number.isFinite(db.waterDepth_m) ? db.waterDepth_m : 'infinite',
    referencePoint_m: [...db.referencePoint_m],
    hasHydrostaticStiffness: db.hydrostaticStiffness !== null,
    hasInertiaMatrix: db.inertiaMatrix !== null,
    centreOfGravity_m: db.centreOfGravity_m ? [...db.centreOfGravity_m] : null,
    displacedVolume_m3: db.displacedVolume_m3,
    draft_m: db.draft_m,
    fit: fit
      ? {
        stateCount: fit.stateCount,
        pairs: fit.pairs.map((p) => ({ pair: pairName(p.i, p.j), order: p.order, r2A: round(p.r2A, 5), r2B: round(p.r2B, 5) })),
        negligiblePairs: fit.skipped.map((p) => pairName(p.i, p.j)),
      }
      : null,
    warnings: [...db.warnings, ...(fit ? fit.warnings : [])],
    notes: [...(fit?.notes ?? [])],
  };
}

/** A(omega), B(omega) of one diagonal pair beside the fitted radiation model, for plotting. */
export interface HydroFitCurve {
  readonly pair: string;
  readonly omega: readonly number[];
  readonly A: readonly number[];
  readonly B: readonly number[];
  readonly Afit: readonly number[];
  readonly Bfit: readonly number[];
}

/** The diagonal pairs that were fitted, data and model at the database's frequencies. */
export function hydroFitCurves(db: HydroDatabase, fit: RadiationFit): HydroFitCurve[] {
  const out: HydroFitCurve[] = [];
  for (const p of fit.pairs) {
    if (p.i !== p.j) continue;
    const k = p.i * 7;
    const omega = Array.from(db.omega);
    const model = omega.map((w) => fittedAB(p, db.addedMassInfinite[k], w));
    out.push({
      pair: pairName(p.i, p.j),
      omega,
      A: db.addedMass.map((m) => m[k]),
      B: db.radiationDamping.map((m) => m[k]),
      Afit: model.map((m) => m.A),
      Bfit: model.map((m) => m.B),
    });
  }
  return out;
}
