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
    if (poly.length === 3) { polys.push(poly); continue; }
    if (poly.length === 4) { polys.push(canonicalQuad(poly, verts)); continue; }
    if (poly.length === 5) {
      // A quadrilateral cut by the plane: a quadrilateral and a triangle, split along the shortest
      // diagonal (ties: the lowest midpoint x, then z, then |y|), a choice that does not depend on
      // the order of the vertices: a mirror image (port of starboard) is split the same way, so
      // the wetted mesh keeps the hull's symmetry (bem/panels.ts detectSymmetry).
      let best = 0, bestKey: number[] | null = null;
      for (let s0 = 0; s0 < 5; s0++) {
        const a = 3 * poly[s0], b = 3 * poly[(s0 + 2) % 5];
        const dx = verts[b] - verts[a], dy = verts[b + 1] - verts[a + 1], dz = verts[b + 2] - verts[a + 2];
        const key = [dx * dx + dy * dy + dz * dz, verts[a] + verts[b], verts[a + 2] + verts[b + 2], Math.abs(verts[a + 1] + verts[b + 1])];
        if (bestKey === null || lexLess(key, bestKey)) { bestKey = key; best = s0; }
      }
      // Diagonal from poly[best] to poly[best + 2]: the triangle (best, best + 1, best + 2), the rest a quadrilateral.
      const at = (k: number) => poly[(best + k) % 5];
      polys.push([at(0), at(1), at(2)], canonicalQuad([at(0), at(2), at(3), at(4)], verts));
      continue;
    }
    // A fan of quadrilaterals (and a last triangle) from the first vertex.
    let k = 1;
    for (; k + 2 <= poly.length - 1; k += 2) polys.push([poly[0], poly[k], poly[k + 1], poly[k + 2]]);
    if (k + 1 <= poly.length - 1) polys.push([poly[0], poly[k], poly[k + 1]]);
  }
  return meshFromFaces(m.name, verts, polys);
}

/**
 * A cut quadrilateral turned (cyclically, its orientation kept) so that its first diagonal (0, 2),
 * along which faceGeometry splits a non-planar panel, is the shorter one (ties as above): its
 * mirror image is split along the mirror of the same diagonal.
 */
function canonicalQuad(q: number[], verts: readonly number[]): number[] {
  const key = (a: number, b: number) => {
    const i = 3 * a, j = 3 * b;
    const dx = verts[j] - verts[i], dy = verts[j + 1] - verts[i + 1], dz = verts[j + 2] - verts[i + 2];
    return [dx * dx + dy * dy + dz * dz, verts[i] + verts[j], verts[i + 2] + verts[j + 2], Math.abs(verts[i + 1] + verts[j + 1])];
  };
  return lexLess(key(q[1], q[3]), key(q[0], q[2])) ? [q[1], q[2], q[3], q[0]] : q;
}

/** a < b lexicographically, each entry compared within 1e-12 of its size. */
function lexLess(a: readonly number[], b: readonly number[]): boolean {
  for (let i = 0; i < a.length; i++) {
    const tol = 1e-12 * Math.max(Math.abs(a[i]), Math.abs(b[i]), 1e-300);
    if (a[i] < b[i] - tol) return true;
    if (a[i] > b[i] + tol) return false;
  }
  return false;
}
