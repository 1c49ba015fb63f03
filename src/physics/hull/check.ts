/**
 * Mesh checks and repairs, with messages that name what and where (positions in the file's axes:
 * x forward, y to port, z up):
 *
 * - coincident vertices merged (within 1e-7 of the mesh size);
 * - degenerate panels (repeated vertices, no area) and duplicate panels removed, and said;
 * - watertight: every edge shared by exactly two panels, except, for a wetted-surface mesh (WAMIT
 *   GDF style), edges on the waterline z = 0; otherwise refused, naming the first open edge;
 * - consistent normals: neighbouring panels must run through their shared edge in opposite
 *   directions; panels are flipped to agree with their neighbours (said), and the whole mesh
 *   when its normals point inwards (negative volume); a mesh that cannot be oriented is refused;
 * - a panel limit (MAX_MESH_PANELS).
 */
import { faceGeometry, meshFromFaces, type HullMesh } from './mesh.ts';

/** Most panels a hull mesh may have (file, specification or box). */
export const MAX_MESH_PANELS = 200_000;

export class HullMeshError extends Error {
  constructor(readonly file: string, readonly problem: string) {
    super(`${file}: ${problem}`);
    this.name = 'HullMeshError';
  }
}

export interface CheckedMesh {
  readonly mesh: HullMesh;
  /** What was repaired, as sentences (empty when nothing). */
  readonly notes: readonly string[];
  /** True when the mesh is open along the waterline only (a wetted surface, not a closed hull). */
  readonly openAtWaterline: boolean;
}

/** Whether two vertex lists are the same cycle in the same direction. */
function sameCycle(a: readonly number[], b: readonly number[]): boolean {
  const k = b.indexOf(a[0]);
  if (k < 0 || a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[(k + i) % b.length]) return false;
  return true;
}

function where(v: Float64Array, i: number): string {
  const f = (x: number) => (Math.abs(x) < 5e-7 ? 0 : x).toFixed(3);
  return `(${f(v[3 * i])}, ${f(-v[3 * i + 1])}, ${f(-v[3 * i + 2])}) m`;
}

export function checkMesh(file: string, m: HullMesh): CheckedMesh {
  const notes: string[] = [];
  const nf0 = m.faces.length >> 2;
  if (nf0 === 0) throw new HullMeshError(file, 'has no panels');
  if (nf0 > MAX_MESH_PANELS) throw new HullMeshError(file, `has ${nf0} panels, more than the ${MAX_MESH_PANELS} accepted`);
  const v0 = m.vertices;
  for (let i = 0; i < v0.length; i++) if (!Number.isFinite(v0[i])) throw new HullMeshError(file, `vertex ${Math.floor(i / 3) + 1} has a non-finite coordinate`);
  // Merge coincident vertices.
  let size = 0;
  for (let i = 0; i < v0.length; i++) size = Math.max(size, Math.abs(v0[i]));
  const tol = 1e-7 * Math.max(size, 1e-3);
  const nv0 = v0.length / 3;
  const remap = new Int32Array(nv0);
  const cells = new Map<string, number[]>();
  const verts: number[] = [];
  for (let i = 0; i < nv0; i++) {
    const x = v0[3 * i], y = v0[3 * i + 1], z = v0[3 * i + 2];
    const kx = Math.round(x / tol), ky = Math.round(y / tol), kz = Math.round(z / tol);
    let found = -1;
    for (let dx = -1; dx <= 1 && found < 0; dx++) for (let dy = -1; dy <= 1 && found < 0; dy++) for (let dz = -1; dz <= 1 && found < 0; dz++) {
      const list = cells.get(`${kx + dx},${ky + dy},${kz + dz}`);
      if (!list) continue;
      for (const j of list) {
        if (Math.abs(verts[3 * j] - x) <= tol && Math.abs(verts[3 * j + 1] - y) <= tol && Math.abs(verts[3 * j + 2] - z) <= tol) { found = j; break; }
      }
    }
    if (found < 0) {
      found = verts.length / 3;
      verts.push(x, y, z);
      const key = `${kx},${ky},${kz}`;
      const list = cells.get(key);
      if (list) list.push(found); else cells.set(key, [found]);
    }
    remap[i] = found;
  }
  const vertices = Float64Array.from(verts);
  // Faces: drop degenerate and duplicate ones.
  let degenerate = 0, firstDegenerate = -1, duplicate = 0, firstDuplicate = -1;
  const seen = new Map<string, number>();
  let wall = 0;
  const polys: number[][] = [];
  const geo = new Float64Array(7);
  for (let f = 0; f < nf0; f++) {
    const raw: number[] = [];
    for (let k = 0; k < 4; k++) {
      const i = m.faces[4 * f + k];
      if (i < 0) continue;
      if (i >= nv0) throw new HullMeshError(file, `panel ${f + 1} refers to vertex ${i + 1}, but there are ${nv0}`);
      raw.push(remap[i]);
    }
    const p = raw.filter((v, k) => v !== raw[(k + raw.length - 1) % raw.length]);
    let bad = p.length < 3 || new Set(p).size !== p.length;
    if (!bad) {
      faceGeometry(meshFromFaces('', vertices, [p]), 0, geo);
      bad = !(geo[6] > 1e-12 * size * size);
    }
    if (bad) { degenerate++; if (firstDegenerate < 0) firstDegenerate = raw[0]; continue; }
    const key = [...p].sort((a, b) => a - b).join(',');
    const twin = seen.get(key);
    if (twin !== undefined) {
      duplicate++;
      if (firstDuplicate < 0) firstDuplicate = p[0];
      // The same panel the other way round: a wall of no thickness; both go.
      if (!sameCycle(polys[twin], p)) { polys[twin] = []; wall++; }
      continue;
    }
    seen.set(key, polys.length);
    polys.push(p);
  }
  if (degenerate > 0) notes.push(`${degenerate} degenerate panel${degenerate > 1 ? 's' : ''} (no area) removed, the first at ${where(vertices, firstDegenerate)}`);
  if (duplicate > wall) notes.push(`${duplicate - wall} duplicate panel${duplicate - wall > 1 ? 's' : ''} removed, the first at ${where(vertices, firstDuplicate)}`);
  if (wall > 0) notes.push(`${wall} pair${wall > 1 ? 's' : ''} of coincident panels facing each other (a wall of no thickness) removed`);
  for (let k = polys.length - 1; k >= 0; k--) if (polys[k].length === 0) polys.splice(k, 1);
  if (polys.length === 0) throw new HullMeshError(file, 'has no panel with an area');
  // Edges: undirected edge -> the panels using it and their direction.
  const edges = new Map<number, { f: number; forward: boolean }[]>();
  const nv = vertices.length / 3;
  polys.forEach((p, f) => {
    for (let k = 0; k < p.length; k++) {
      const a = p[k], b = p[(k + 1) % p.length];
      const key = a < b ? a * nv + b : b * nv + a;
      const list = edges.get(key);
      const e = { f, forward: a < b };
      if (list) list.push(e); else edges.set(key, [e]);
    }
  });
  let open = 0, openNotWaterline = -1;
  for (const [key, list] of edges) {
    const a = Math.floor(key / nv), b = key % nv;
    if (list.length > 2) throw new HullMeshError(file, `is not a surface: the edge from ${where(vertices, a)} to ${where(vertices, b)} is shared by ${list.length} panels`);
    if (list.length === 1) {
      open++;
      const onWaterline = Math.abs(vertices[3 * a + 2]) <= 1e-6 * Math.max(size, 1) && Math.abs(vertices[3 * b + 2]) <= 1e-6 * Math.max(size, 1);
      if (!onWaterline && openNotWaterline < 0) openNotWaterline = key;
    }
  }
  if (openNotWaterline >= 0) {
    const a = Math.floor(openNotWaterline / nv), b = openNotWaterline % nv;
    throw new HullMeshError(file, `is not watertight: ${open} edge${open > 1 ? 's belong' : ' belongs'} to one panel only, e.g. the edge from ${where(vertices, a)} to ${where(vertices, b)} (only a wetted-surface mesh may be open, along the waterline z = 0)`);
  }
  // Orientation: breadth-first, each neighbour must run through the shared edge the other way.
  const flip = new Int8Array(polys.length).fill(-1);
  const direction = (f: number, a: number, b: number): boolean => {
    const p = polys[f];
    for (let k = 0; k < p.length; k++) if (p[k] === a && p[(k + 1) % p.length] === b) return true;
    return false;
  };
  let flipped = 0, components = 0;
  for (let s = 0; s < polys.length; s++) {
    if (flip[s] >= 0) continue;
    components++;
    flip[s] = 0;
    const queue = [s];
    while (queue.length > 0) {
      const f = queue.shift() as number;
      const p = polys[f];
      for (let k = 0; k < p.length; k++) {
        const a = p[k], b = p[(k + 1) % p.length];
        const list = edges.get(a < b ? a * nv + b : b * nv + a)!;
        if (list.length !== 2) continue;
        const g = list[0].f === f ? list[1].f : list[0].f;
        // As oriented now, f runs a -> b iff flip[f] = 0; g must then run b -> a.
        const fRunsAB = flip[f] === 0;
        const gRunsBA = direction(g, b, a);
        const want = fRunsAB === gRunsBA ? 0 : 1;
        if (flip[g] < 0) { flip[g] = want; queue.push(g); } else if (flip[g] !== want) {
          throw new HullMeshError(file, `cannot be oriented consistently (a Moebius-like surface) near ${where(vertices, a)}`);
        }
      }
    }
  }
  for (let f = 0; f < polys.length; f++) if (flip[f] === 1) { polys[f].reverse(); flipped++; }
  if (flipped > 0) notes.push(`${flipped} panel${flipped > 1 ? 's had their' : ' had its'} vertex order reversed to agree with their neighbours (normals made consistent)`);
  // Whole-mesh orientation: the enclosed volume (with the waterplane closing an open mesh) must be positive.
  let vol = 0;
  for (const p of polys) {
    for (let k = 1; k + 1 < p.length; k++) {
      const a = 3 * p[0], b = 3 * p[k], c = 3 * p[k + 1];
      const pz = (vertices[b] - vertices[a]) * (vertices[c + 1] - vertices[a + 1]) - (vertices[b + 1] - vertices[a + 1]) * (vertices[c] - vertices[a]);
      vol += 0.5 * pz * (vertices[a + 2] + vertices[b + 2] + vertices[c + 2]) / 3;
    }
  }
  if (vol < 0) {
    for (const p of polys) p.reverse();
    notes.push(`the normals pointed into the hull; all ${polys.length} panels were reversed`);
  }
  if (components > 1) notes.push(`the mesh has ${components} separate parts (treated as one body)`);
  return { mesh: meshFromFaces(m.name, vertices, polys), notes, openAtWaterline: open > 0 };
}
