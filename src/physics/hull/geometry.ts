/**
 * A hull as the loading model sees it: its closed mesh with the origin on the keel at midships
 * ({b} axes, z down), its extents, and where it floats for a given mass and centre of gravity
 * (floatHull). The box of today is one of these (boxHull), so the box and every other hull take the
 * same path: mesh -> floating position -> hydrostatics (docs/hulls.md).
 */
import { boxMesh } from './box.ts';
import { checkMesh } from './check.ts';
import { floatingPosition, sinCos, type FloatingResult } from './floating.ts';
import { boundingBox, posed, translated, triangulated, type HullMesh } from './mesh.ts';
import { specMesh, type HullSpec } from './spec.ts';
import type { WettedIntegrals } from './hydrostatics.ts';

export type HullKind = 'box' | 'spec' | 'mesh';

export interface HullGeometry {
  /** 'box', a bundled name ('gunnerus'), or 'uploaded'. */
  readonly id: string;
  readonly kind: HullKind;
  readonly label: string;
  /** Closed mesh, {b} axes, origin on the keel (z = 0, the hull at z <= 0) at midships. */
  readonly mesh: HullMesh;
  /** Extents: overall length, breadth and depth (m). */
  readonly length: number;
  readonly breadth: number;
  readonly depth: number;
  /** The specification's design draft, when it states one (m). */
  readonly designDraft: number | null;
  /** Moulded depth, keel to the main deck (a specification's Depth; the extent otherwise). */
  readonly mouldedDepth: number;
  /** What the checks repaired, as sentences. */
  readonly notes: readonly string[];
  /**
   * The same hull meshed again with panels of about `panel` m and a row of vertices at `draft`
   * (keel frame, checked), for the BEM solve; absent for a mesh file (solved on its own panels).
   */
  readonly remesh?: (panel: number, draft: number) => HullMesh;
}

/** The parametric box L x B x D (one panel per face: its hydrostatics are exact at any resolution). */
export function boxHull(length: number, breadth: number, depth: number): HullGeometry {
  return {
    id: 'box', kind: 'box', label: `box ${length} x ${breadth} x ${depth} m`, mesh: boxMesh({ length, breadth, depth }), length, breadth, depth, designDraft: null, mouldedDepth: depth, notes: [],
    remesh: (panel, draft) => boxMesh({ length, breadth, depth }, panel, draft),
  };
}

/** A vessels.js specification, meshed (panels of LOA / 40), checked. */
export function specHull(id: string, label: string, spec: HullSpec): HullGeometry {
  const c = checkMesh(spec.name, specMesh(spec));
  const bb = boundingBox(c.mesh);
  return {
    id, kind: 'spec', label, mesh: c.mesh, length: bb[1] - bb[0], breadth: bb[3] - bb[2], depth: bb[5] - bb[4], designDraft: spec.designDraft, mouldedDepth: spec.depth, notes: c.notes,
    remesh: (panel, draft) => checkMesh(spec.name, specMesh(spec, panel, draft)).mesh,
  };
}

/**
 * A closed mesh in {b} axes as a file gives it (calm water z = 0 in the file): moved up so that
 * its keel is at z = 0; x and y kept (midships and the centreline are the file's origin).
 */
export function meshHull(id: string, label: string, mesh: HullMesh, notes: readonly string[] = []): HullGeometry {
  const bb = boundingBox(mesh);
  const keel = bb[5];
  return {
    id, kind: 'mesh', label, mesh: translated(mesh, 0, 0, -keel), length: bb[1] - bb[0], breadth: bb[3] - bb[2], depth: bb[5] - bb[4],
    designDraft: keel > 0 && keel < bb[5] - bb[4] ? keel : null, mouldedDepth: bb[5] - bb[4], notes,
  };
}

/** A hull at its floating position: the body frame {b} of the run is this position (eta = 0). */
export interface FloatedHull {
  readonly hull: HullGeometry;
  /** Sinkage of the keel point at midships (the draft there), heel and trim of the floating position. */
  readonly draft: number;
  readonly heel: number;
  readonly trim: number;
  /** The closed mesh in the floating frame: CO on the calm water above the keel point at midships. */
  readonly mesh: HullMesh;
  /** Hydrostatics at eta = 0 (the floating frame's axes). */
  readonly wetted: WettedIntegrals;
  /** The centre of gravity in the floating frame (m). */
  readonly cg: readonly [number, number, number];
}

export type FloatedResult = { readonly ok: true; readonly value: FloatedHull } | { readonly ok: false; readonly message: string };

/** The last floating positions found, by hull, mass and centre of gravity (validation asks often). */
const FLOATED = new Map<string, FloatedResult>();
const FLOATED_MAX = 32;

/**
 * Where `hull` floats with mass m (kg) and centre of gravity cg (keel frame, m), by equilibrium
 * (floating.ts). A hull object is never changed once made, so the result is cached.
 */
export function floatHull(hull: HullGeometry, mass: number, cg: readonly [number, number, number], rho: number, g: number): FloatedResult {
  const key = `${hullKey(hull)}|${mass}|${cg[0]}|${cg[1]}|${cg[2]}|${rho}|${g}`;
  const hit = FLOATED.get(key);
  if (hit) return hit;
  // Triangles: the floating position sees exactly the surface the pressure restoring integrates.
  const f: FloatingResult = floatingPosition(triangulatedOf(hull), mass, cg, rho, g);
  let out: FloatedResult;
  if (!f.ok) out = f;
  else {
    const { z, phi, theta } = f.pose;
    const [sp, cp] = sinCos(phi), [st, ct] = sinCos(theta);
    const y1 = cp * cg[1] - sp * cg[2], z1 = sp * cg[1] + cp * cg[2];
    out = {
      ok: true,
      value: {
        hull, draft: z, heel: phi, trim: theta,
        mesh: posed(hull.mesh, z, phi, theta, sinCos, hull.mesh.name),
        wetted: f.pose.wetted,
        cg: [ct * cg[0] + st * z1, y1, -st * cg[0] + ct * z1 + z],
      },
    };
  }
  FLOATED.set(key, out);
  if (FLOATED.size > FLOATED_MAX) FLOATED.delete(FLOATED.keys().next().value as string);
  return out;
}

const TRIANGLES = new WeakMap<HullGeometry, HullMesh>();
function triangulatedOf(h: HullGeometry): HullMesh {
  let t = TRIANGLES.get(h);
  if (!t) { t = triangulated(h.mesh); TRIANGLES.set(h, t); }
  return t;
}

const KEYS = new WeakMap<HullGeometry, string>();
let serial = 0;
function hullKey(h: HullGeometry): string {
  if (h.kind === 'box') return `box:${h.length}:${h.breadth}:${h.depth}`;
  let k = KEYS.get(h);
  if (!k) { k = `${h.id}#${++serial}`; KEYS.set(h, k); }
  return k;
}
