/**
 * The hulls a scenario can name (`vessel.hull`): the parametric box, the bundled vessels.js
 * specifications (specs/bundled.json, made from the MIT files beside it by
 * scripts/hull/bundle-specs.ts), or a hull uploaded in the page ('uploaded', given to the build
 * as BuildOptions.hull). Each bundled hull is meshed once per process.
 */
import bundledFile from './specs/bundled.json';
import { parseHullSpec } from './spec.ts';
import { meshHull, specHull, type HullGeometry } from './geometry.ts';
import { wettedAt } from './floating.ts';
import { readHullFile } from './readers.ts';
import { checkMesh, HullMeshError } from './check.ts';

interface BundledEntry { readonly id: string; readonly file: string; readonly label: string; readonly structure: unknown; readonly designState: unknown }

const file = (): { source: string; hulls: BundledEntry[] } => bundledFile as unknown as { source: string; hulls: BundledEntry[] };

/** The values of vessel.hull. */
export const HULL_CHOICES = ['box', 'vesseljs-barge', 'gunnerus', 'px121', 'uploaded'] as const;
export type HullChoice = (typeof HULL_CHOICES)[number];

/** The bundled specifications: id, label and file, for the page's list. */
export function bundledHulls(): { id: string; label: string; file: string }[] {
  return file().hulls.map(({ id, label, file: f }) => ({ id, label, file: f }));
}

const MADE = new Map<string, HullGeometry>();

/** A bundled hull by id, meshed and checked (cached). Throws on an unknown id. */
export function bundledHull(id: string): HullGeometry {
  const made = MADE.get(id);
  if (made) return made;
  const entry = file().hulls.find((h) => h.id === id);
  if (!entry) throw new RangeError(`unknown bundled hull '${id}' (bundled: ${file().hulls.map((h) => h.id).join(', ')})`);
  const spec = parseHullSpec(entry.file, { structure: entry.structure, designState: entry.designState });
  const hull = specHull(id, entry.label, spec);
  MADE.set(id, hull);
  return hull;
}

/** A loading of the scenario's form (lightship plus one cargo tank) for a hull. */
export interface SuggestedLoading {
  readonly 'vessel.lightship_mass_kg': number;
  readonly 'vessel.lightship_kg_m': number;
  readonly 'vessel.tank_length_m': number;
  readonly 'vessel.tank_breadth_m': number;
  readonly 'vessel.tank_height_m': number;
  readonly 'vessel.tank_bottom_m': number;
  readonly 'vessel.fullness': number;
  readonly draft_m: number;
}

/**
 * A loading that floats the hull at its design draft (or 60 % of its depth) with a half-full tank
 * of oil amidships (0.4 L x 0.5 B x 0.4 D, 0.05 D above the keel) and a centre of gravity at 60 %
 * of the depth, or lower where that leaves GM_T under 6 % of the beam: a starting point the page
 * offers when a bundled hull is chosen.
 */
export function suggestedLoading(hull: HullGeometry, rho: number, g: number, cargoDensity = 850): SuggestedLoading {
  const D = hull.mouldedDepth;
  const T = hull.designDraft ?? 0.6 * D;
  void g;
  // Hydrostatics at T with level keel.
  const w = wettedAt(hull.mesh, T, 0, 0);
  const V = w.volume;
  const tank = { L: 0.4 * hull.length, B: 0.5 * hull.breadth, H: 0.4 * D, bottom: 0.05 * D };
  const cargo = cargoDensity * tank.L * tank.B * tank.H * 0.5;
  const mass = rho * V;
  const lightship = Math.max(1, mass - cargo);
  // KM at T from the wetted integrals; KG for GM = 0.06 B, shared out to the lightship.
  const KB = T - w.zB;
  const BM = (w.Ixx0 - w.waterplaneArea * w.yF * w.yF) / w.volume;
  const KG = Math.min(KB + BM - 0.06 * hull.breadth, 0.6 * D);
  const cargoKG = tank.bottom + 0.25 * tank.H;
  const lightshipKG = Math.max(0.05 * D, (KG * mass - cargoKG * cargo) / lightship);
  return {
    'vessel.lightship_mass_kg': Math.round(lightship),
    'vessel.lightship_kg_m': Math.round(lightshipKG * 1000) / 1000,
    'vessel.tank_length_m': Math.round(tank.L * 100) / 100,
    'vessel.tank_breadth_m': Math.round(tank.B * 100) / 100,
    'vessel.tank_height_m': Math.round(tank.H * 100) / 100,
    'vessel.tank_bottom_m': Math.round(tank.bottom * 100) / 100,
    'vessel.fullness': 0.5,
    draft_m: T,
  };
}

/**
 * A hull from an uploaded file (STL, GDF or a vessels.js specification), checked: a mesh must be a
 * closed hull (a GDF wetted surface, open along the waterline, can be solved by hydro-solve but
 * cannot float at another draft). Throws HullMeshError or HullSpecError naming what and where.
 */
export function hullFromFile(name: string, bytes: Uint8Array): HullGeometry {
  const file = readHullFile(name, bytes);
  if (file.kind === 'spec') return specHull('uploaded', file.spec.name, file.spec);
  const checked = checkMesh(name, file.mesh);
  if (checked.openAtWaterline) {
    throw new HullMeshError(name, 'is a wetted surface open along the waterline, not a closed hull: a scenario needs the whole hull (to float it and integrate the pressure at any draft); solve a wetted surface with hydro-solve --mesh');
  }
  return meshHull('uploaded', name, checked.mesh, [...file.notes, ...checked.notes]);
}

/**
 * The hull of `vessel.hull = "uploaded"`: set by the entrance that received it (the page's
 * workers from an upload, the CLI from --hull), like a file the scenario names. Null: none yet.
 */
let UPLOADED: HullGeometry | null = null;

export function setUploadedHull(hull: HullGeometry | null): void {
  UPLOADED = hull;
}

export function uploadedHull(): HullGeometry | null {
  return UPLOADED;
}

/**
 * The hull a scenario's vessel.hull names: undefined for the box (the loading's L x B x D makes
 * it), the bundled hull, or the uploaded one; an issue when "uploaded" has no hull.
 */
export function hullOfChoice(choice: string): { ok: true; hull: HullGeometry | undefined } | { ok: false; message: string } {
  if (choice === 'box' || choice === undefined) return { ok: true, hull: undefined };
  if (choice === 'uploaded') {
    return UPLOADED ? { ok: true, hull: UPLOADED } : { ok: false, message: 'vessel.hull = "uploaded", but no hull has been uploaded: upload one (the page\'s Hull > Upload hull, or --hull FILE on the command line), or choose the box or a bundled hull' };
  }
  return { ok: true, hull: bundledHull(choice) };
}
