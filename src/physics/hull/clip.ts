/**
 * Clipping a hull mesh at the calm-water plane: the wetted part of a mesh given in earth-fixed
 * axes (z down, calm water z = 0), i.e. what lies at z >= 0. Each face is cut by the plane
 * (Sutherland-Hodgman against one half-space); a cut face with five vertices becomes a
 * quadrilateral and a triangle. Vertices within `snap` of the plane are moved onto it first, so that
 * a mesh whose row of vertices lies on the waterline gives no sliver panels.
 */
import { meshFromFaces, type HullMesh } from './mesh.ts';

export interface ClipOptions {
  /** Vertices with |z| below this (m) are put on the plane (default 1e-9 of the mesh size). */
  readonly snap?: number;
}

/** The part of `m` (earth axes, z down) below the calm water (z >= 0). */
export function wettedPart(m: HullMesh, options: ClipOptions = {}): HullMesh {
  const src = m.vertices;
  let size = 0;
  for (let i = 0; i < src.length; i++) size = Math.max(size, Math.abs(src[i]));
  const snap = options.snap ?? 1e-9 * Math.max(size, 1);
  const verts: number[] = [];
  const z = new Float64Array(src.length / 3);
  for (let i = 0; i < z.length; i++) {
    z[i] = Math.abs(src[3 * i + 2]) <= snap ? 0 : src[3 * i + 2];
    verts.push(src[3 * i], src[3 * i + 1], z[i]);
  }
  const nOriginal = z.length;
  // Cut points on an edge (a, b), shared by the two faces of the edge.
  const cuts = new Map<number, number>();
  const cutPoint = (a: number, b: number): number => {
    const key = a < b ? a * nOriginal + b : b * nOriginal + a;
    let i = cuts.get(key);
    if (i === undefined) {
      const t = z[a] / (z[a] - z[b]);
      i = verts.length / 3;
      verts.push(src[3 * a] + t * (src[3 * b] - src[3 * a]), src[3 * a + 1] + t * (src[3 * b + 1] - src[3 * a + 1]), 0);
      cuts.set(key, i);
    }
    return i;
  };
  const polys: number[][] = [];
  const fc = m.faces;
  for (let f = 0; f < fc.length; f += 4) {
    const n = fc[f + 3] < 0 ? 3 : 4;
    let allIn = true, allOut = true;
    for (let k = 0; k < n; k++) {
      if (z[fc[f + k]] < 0) allIn = false; else if (z[fc[f + k]] > 0) allOut = false;
    }
    if (allOut) continue; // above the water (or lying in it: no wetted area)
    if (allIn) { polys.push(n === 3 ? [fc[f], fc[f + 1], fc[f + 2]] : [fc[f], fc[f + 1], fc[f + 2], fc[f + 3]]); continue; }
    const out: number[] = [];
    for (let k = 0; k < n; k++) {
      const a = fc[f + k], b = fc[f + ((k + 1) % n)];
      if (z[a] >= 0) out.push(a);
      if ((z[a] > 0 && z[b] < 0) || (z[a] < 0 && z[b] > 0)) out.push(cutPoint(a, b));
    }
    // Drop repeated consecutive vertices.
    const poly = out.filter((v, k) => v !== out[(k + out.length - 1) % out.length]);
    if (poly.length < 3) continue;
    if (poly.length <= 4) { polys.push(poly); continue; }
    // A fan of quadrilaterals (and a last triangle) from the first vertex.
    let k = 1;
    for (; k + 2 <= poly.length - 1; k += 2) polys.push([poly[0], poly[k], poly[k + 1], poly[k + 2]]);
    if (k + 1 <= poly.length - 1) polys.push([poly[0], poly[k], poly[k + 1]]);
  }
  return meshFromFaces(m.name, verts, polys);
}
