/**
 * The built-in BEM database of the default barge (42 x 8 m box), computed by
 * scripts/bem/barge.py with Capytaine 3.0.0 at drafts 1.5, 2.0, 2.5, 3.0 and 3.5 m (provenance in
 * builtin/barge.json and docs/hydrodynamics.md).
 *
 * Between computed drafts every coefficient (A, B, A_inf, and the real and imaginary parts of the
 * excitation) is interpolated LINEARLY in draft, entry by entry; at a computed draft the data are
 * returned unchanged. Outside 1.5-3.5 m it refuses. The file holds headings 0-180 deg (Capytaine's
 * half circle); the box is port-starboard symmetric, so the other half is its mirror image and the
 * database returned covers the full circle every 15 deg.
 *
 * The (1,5) entries of A, B and A_inf take the (5,1) ones (surgePitchReciprocity). The database
 * carries a fixed radiation-fit plan (builtinFitPlan): the same state layout at every draft.
 *
 * Mass, inertia, centre of gravity and hydrostatic stiffness are NOT taken from here (null): the
 * file's use a placeholder KG; Seakeep's loading model gives them.
 */
import bargeFile from './builtin/barge.json';
import fitPlanFile from './builtin/barge_fit_plan.json';
import defaultFitFile from './builtin/barge_fit_default.json';
import driftPackFile from './builtin/barge_drift.pack.json';
import { unpackDecimals, unpackOrder, type DriftPack } from './builtin/driftPack.ts';
import type { HydroDatabase, MeanDriftForm, RadiationFitBand, RadiationFitPlan } from './database.ts';
import { driftFormToSeakeep, toHydroDatabase } from './convention.ts';
import { fitFromJson, fitInputFingerprint, rememberFit } from './radiationFit.ts';
import { capytaineNames, checkHydroPhysics } from './physicalChecks.ts';

interface BargeDraft {
  readonly draft_m: number;
  readonly panels_hull: number;
  readonly panels_lid: number;
  /** Panels along x, y, z of the box (its length, beam, draft). */
  readonly resolution_xyz: readonly [number, number, number];
  readonly displaced_volume_m3: number;
  readonly added_mass: readonly number[];
  readonly radiation_damping: readonly number[];
  readonly added_mass_infinite: readonly number[];
  readonly excitation_re: readonly number[];
  readonly excitation_im: readonly number[];
}

interface BargeFile {
  readonly provenance: { readonly script: string; readonly solver: string; readonly mesh: string; readonly date: string };
  readonly rho: number;
  readonly g: number;
  readonly length_m: number;
  readonly beam_m: number;
  readonly omega: readonly number[];
  readonly headings_deg: readonly number[];
  readonly drafts: readonly BargeDraft[];
}

// Nothing here reads the file at module load: a bundle that imports this module only for the
// constants (the page's main thread, through the scenario sections) can then drop the 0.8 MB data.
const file = (): BargeFile => bargeFile as unknown as BargeFile;

/** Drafts at which the BEM was solved (m); builtinBargeDatabase checks them against the file. */
export const BUILTIN_DRAFTS_M: readonly number[] = [1.5, 2.0, 2.5, 3.0, 3.5];
export const BUILTIN_DRAFT_MIN_M = 1.5;
export const BUILTIN_DRAFT_MAX_M = 3.5;

/**
 * The radiation-fit structure of every draft (pairs, order per pair), derived once from the data by
 * scripts/bem/fit-plan.ts and stored: the same state layout at every draft (a live draft change
 * keeps it) and no order search at load time. tests/hydro/fitPlan.test.ts checks it on a fine
 * draft grid.
 */
export function builtinFitPlan(): RadiationFitPlan {
  const band = (fitPlanFile as { band?: RadiationFitBand | null }).band ?? null;
  return { pairs: fitPlanFile.pairs.map((p) => ({ i: p.i, j: p.j, order: p.order })), band };
}

function lerp(a: ArrayLike<number>, b: ArrayLike<number>, t: number): Float64Array {
  const out = new Float64Array(a.length);
  if (t === 0) {
    for (let i = 0; i < a.length; i++) out[i] = a[i];
  } else {
    for (let i = 0; i < a.length; i++) out[i] = a[i] + t * (b[i] - a[i]);
  }
  return out;
}

/**
 * Reciprocity for the surge-pitch pair, in place: A15 = A51 and B15 = B51 at zero speed (Green's
 * theorem), and the solver's (1,5) entries are the poor ones: B15 has spikes up to the size of the
 * pair's peak above 3.2 rad/s and differs from B51 by 7-9 % of the peak below it, while B51 is
 * smooth (docs/hydrodynamics.md §3). So the (1,5) entry takes the (5,1) one.
 */
function surgePitchReciprocity(flat: Float64Array): Float64Array {
  for (let k = 0; k < flat.length; k += 36) flat[k + 0 * 6 + 4] = flat[k + 4 * 6 + 0];
  return flat;
}

function split36(flat: Float64Array): Float64Array[] {
  const out: Float64Array[] = [];
  for (let k = 0; k < flat.length; k += 36) out.push(flat.slice(k, k + 36));
  return out;
}

/**
 * Databases already made, by draft, oldest first: the page's Stop, Reset and presets, every case
 * of an RAO sweep and the tests ask for the same few drafts again and again. A database is never
 * changed after it is made (every user copies what it adapts), so sharing one is the same as
 * making it anew; with it, fitRadiation's cache holds its fit.
 */
const MADE = new Map<number, HydroDatabase>();
const MADE_MAX = 8;

/**
 * The default barge's BEM database at `draft_m` (m), in Seakeep's conventions. Throws a
 * RangeError naming the draft and the valid range outside 1.5-3.5 m.
 */
export function builtinBargeDatabase(draft_m: number): HydroDatabase {
  const made = MADE.get(draft_m);
  if (made) {
    MADE.delete(draft_m);
    MADE.set(draft_m, made);
    return made;
  }
  const db = makeBuiltinBargeDatabase(draft_m);
  if (draft_m === DEFAULT_FIT_DRAFT_M) rememberStoredFit(db);
  MADE.set(draft_m, db);
  if (MADE.size > MADE_MAX) MADE.delete(MADE.keys().next().value as number);
  return db;
}

/** The draft of the stored fit (builtin/barge_fit_default.json): the default loading's. */
export const DEFAULT_FIT_DRAFT_M = 3;

/**
 * Hands the stored fit of the default draft to fitRadiation's cache, if it was made from this
 * very data and plan (scripts/bem/fit-default.ts; otherwise the fit is made at first use, as at
 * any other draft).
 */
function rememberStoredFit(db: HydroDatabase): void {
  if (storedFitApplies(db)) rememberFit(db, db.radiationFitPlan ?? null, fitFromJson(storedDefaultFit().fit));
}

const storedDefaultFit = () => defaultFitFile as unknown as { draft_m: number; plan: RadiationFitPlan | null; fingerprint: string; fit: unknown };

/** Whether the stored fit was made from this database's draft, data and plan. */
export function storedFitApplies(db: HydroDatabase): boolean {
  const stored = storedDefaultFit();
  return stored.draft_m === db.draft_m && JSON.stringify(stored.plan) === JSON.stringify(db.radiationFitPlan ?? null) && stored.fingerprint === fitInputFingerprint(db);
}

function makeBuiltinBargeDatabase(draft_m: number): HydroDatabase {
  if (!Number.isFinite(draft_m) || draft_m < BUILTIN_DRAFT_MIN_M || draft_m > BUILTIN_DRAFT_MAX_M) {
    throw new RangeError(
      `built-in barge BEM database: draft ${draft_m} m is outside the computed range ${BUILTIN_DRAFT_MIN_M}-${BUILTIN_DRAFT_MAX_M} m; ` +
      'change the loading, or choose hydrodynamics.model = "closed-form" or an imported database.');
  }
  const FILE = file();
  const drafts = FILE.drafts;
  if (drafts.length !== BUILTIN_DRAFTS_M.length || drafts.some((d, k) => d.draft_m !== BUILTIN_DRAFTS_M[k])) {
    throw new Error(`built-in barge BEM database: builtin/barge.json holds drafts ${drafts.map((d) => d.draft_m).join(', ')} m, not the ${BUILTIN_DRAFTS_M.join(', ')} m this module states`);
  }
  let i = 0;
  while (i < drafts.length - 2 && draft_m > drafts[i + 1].draft_m) i++;
  const lo = drafts[i], hi = drafts[i + 1] ?? drafts[i];
  let t = hi === lo ? 0 : (draft_m - lo.draft_m) / (hi.draft_m - lo.draft_m);
  // Exactly at the upper draft: return its own data unchanged.
  let base = lo, other = hi;
  if (t === 1) { base = hi; other = hi; t = 0; }

  const deg = Math.PI / 180;
  const omega = Float64Array.from(FILE.omega);
  const volume = FILE.length_m * FILE.beam_m * draft_m;
  const db = toHydroDatabase({
    name: `built-in barge, T = ${draft_m} m`,
    source: `${FILE.provenance.solver}; ${FILE.provenance.mesh}; ${FILE.provenance.script}, ${FILE.provenance.date}` +
      (t === 0 ? '' : `; linear in draft between ${base.draft_m} and ${other.draft_m} m`),
    rho: FILE.rho,
    g: FILE.g,
    waterDepth_m: Infinity,
    rotationCentre_m: [0, 0, 0],
    omega,
    addedMass: split36(surgePitchReciprocity(lerp(base.added_mass, other.added_mass, t))),
    radiationDamping: split36(surgePitchReciprocity(lerp(base.radiation_damping, other.radiation_damping, t))),
    addedMassInfinite: surgePitchReciprocity(lerp(base.added_mass_infinite, other.added_mass_infinite, t)),
    excitationOmega: omega,
    headings: Float64Array.from(FILE.headings_deg, (h) => h * deg),
    excitationRe: lerp(base.excitation_re, other.excitation_re, t),
    excitationIm: lerp(base.excitation_im, other.excitation_im, t),
    hydrostaticStiffness: null,
    inertiaMatrix: null,
    centreOfGravity_m: null,
    displacedVolume_m3: volume,
    draft_m,
    warnings: [],
  }, { mirrorPortStarboard: true });
  const out: HydroDatabase = {
    ...db, radiationFitPlan: builtinFitPlan(), meshOmegaMax_rad_s: Math.min(meshOmegaMax(FILE, base), meshOmegaMax(FILE, other)), artefactsDocumented: true,
    meanDrift: builtinDriftForm(base.draft_m, other.draft_m, t),
  };
  // The same physical checks as every file (it passes them with no warning: tests/hydro/physicalChecks.test.ts).
  const warnings = checkHydroPhysics(out, capytaineNames('builtin/barge.json'));
  return warnings.length ? { ...out, warnings: [...out.warnings, ...warnings] } : out;
}

/**
 * Capytaine's own rule for its mesh (it warns when a panel's radius, centre to farthest corner,
 * exceeds an eighth of the wavelength): the deep-water frequency whose wavelength is 8 times the
 * largest panel radius of the box's mesh at that draft (the lid's panels are smaller).
 */
const WAVELENGTH_PER_PANEL_RADIUS = 8;
function meshOmegaMax(f: BargeFile, d: BargeDraft): number {
  const [nx, ny, nz] = d.resolution_xyz;
  const dx = f.length_m / nx, dy = f.beam_m / ny, dz = d.draft_m / nz;
  const radius = 0.5 * Math.max(Math.sqrt(dx * dx + dy * dy), Math.sqrt(dx * dx + dz * dz), Math.sqrt(dy * dy + dz * dz));
  return Math.sqrt((2 * Math.PI * f.g) / (WAVELENGTH_PER_PANEL_RADIUS * radius));
}

interface BargeDriftDraft {
  readonly draft_m: number;
  readonly rr_re: Float64Array;
  readonly rr_im: Float64Array;
  readonly q00: Float64Array;
  readonly q0n_re: Float64Array;
  readonly q0n_im: Float64Array;
}
interface BargeDriftFile {
  readonly provenance: { readonly script: string; readonly solver: string; readonly date: string };
  readonly omega: readonly number[];
  readonly headings_deg: readonly number[];
  readonly drafts: readonly BargeDriftDraft[];
}
interface BargeDriftPackFile extends DriftPack {
  readonly provenance: BargeDriftFile['provenance'];
  readonly omega: readonly number[];
  readonly headings_deg: readonly number[];
  readonly drafts: readonly { readonly draft_m: number }[];
}

/**
 * The drift data (scripts/bem/drift.py's barge_drift.json, every value bit for bit) from its
 * compact pack (builtin/driftPack.ts), unpacked once at first use.
 */
let driftUnpacked: BargeDriftFile | null = null;
export function builtinDriftData(): BargeDriftFile {
  if (driftUnpacked) return driftUnpacked;
  const P = driftPackFile as unknown as BargeDriftPackFile;
  const arrays = unpackOrder(unpackDecimals(P), P.drafts.length, P.omega.length, P.headings_deg.length);
  driftUnpacked = { provenance: P.provenance, omega: P.omega, headings_deg: P.headings_deg, drafts: P.drafts.map((d, k) => ({ draft_m: d.draft_m, ...arrays[k] })) };
  return driftUnpacked;
}

/**
 * The far-field mean drift form (scripts/bem/drift.py builtin: Kochin functions of the same solve)
 * between two computed drafts, linear in draft entry by entry as the other coefficients, in
 * Seakeep's conventions and mirrored to the full circle.
 */
function builtinDriftForm(lo: number, hi: number, t: number): MeanDriftForm {
  const F = builtinDriftData();
  const a = F.drafts.find((d) => d.draft_m === lo), b = F.drafts.find((d) => d.draft_m === hi);
  if (!a || !b) throw new Error(`built-in barge drift data: builtin/barge_drift.json has no draft ${a ? hi : lo} m`);
  const deg = Math.PI / 180;
  return driftFormToSeakeep({
    source: `${F.provenance.solver}; ${F.provenance.script}, ${F.provenance.date}`,
    omega: Float64Array.from(F.omega),
    headings: Float64Array.from(F.headings_deg, (h) => h * deg),
    rrRe: lerp(a.rr_re, b.rr_re, t), rrIm: lerp(a.rr_im, b.rr_im, t),
    q00: lerp(a.q00, b.q00, t),
    q0nRe: lerp(a.q0n_re, b.q0n_re, t), q0nIm: lerp(a.q0n_im, b.q0n_im, t),
  }, { mirrorPortStarboard: true });
}
