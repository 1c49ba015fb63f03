/**
 * Reference shapes for checks and examples: a sphere and a vertical circular cylinder as closed
 * meshes ({b}: z down), with no panel on the xz or yz planes (their mirror symmetries kept).
 */
import { cos, sin } from '../math/detmath.ts';
import { meshFromFaces, type HullMesh } from './mesh.ts';

/**
 * Sphere of radius r centred at (0, 0, zc) ({b}, z down): nTheta bands from pole to pole (a band
 * edge on the equator when nTheta is even) and nPhi panels around (a multiple of 4).
 */
export function sphereMesh(r: number, zc: number, nTheta: number, nPhi: number): HullMesh {
  const verts: number[] = [];
  const ring: number[][] = [];
  for (let t = 0; t <= nTheta; t++) {
    const th = (Math.PI * t) / nTheta; // 0 at the top (z = zc - r)
    const row: number[] = [];
    if (t === 0 || t === nTheta) {
      row.push(verts.length / 3);
      verts.push(0, 0, zc + (t === 0 ? -r : r));
    } else {
      for (let k = 0; k < nPhi; k++) {
        const ph = (2 * Math.PI * k) / nPhi;
        row.push(verts.length / 3);
        verts.push(r * sin(th) * cos(ph), r * sin(th) * sin(ph), zc - r * cos(th));
      }
    }
    ring.push(row);
  }
  const polys: number[][] = [];
  for (let t = 0; t < nTheta; t++) {
    for (let k = 0; k < nPhi; k++) {
      const k1 = (k + 1) % nPhi;
      const a = ring[t].length === 1 ? ring[t][0] : ring[t][k], b = ring[t].length === 1 ? ring[t][0] : ring[t][k1];
      const c = ring[t + 1].length === 1 ? ring[t + 1][0] : ring[t + 1][k1], d = ring[t + 1].length === 1 ? ring[t + 1][0] : ring[t + 1][k];
      // {b} is right-handed with z down: seen from outside, (a, d, c, b) runs counter-clockwise.
      const p = [a, d, c, b].filter((v, i, arr) => v !== arr[(i + arr.length - 1) % arr.length]);
      polys.push(p);
    }
  }
  return meshFromFaces(`sphere r ${r} m`, verts, polys);
}

/** Vertical cylinder of radius r from z = -top to z = bottom ({b}, z down), closed by discs. */
export function cylinderMesh(r: number, top: number, bottom: number, nz: number, nPhi: number, nr: number): HullMesh {
  const verts: number[] = [];
  const id = new Map<string, number>();
  const vid = (x: number, y: number, z: number) => {
    const key = `${x},${y},${z}`;
    let i = id.get(key);
    if (i === undefined) { i = verts.length / 3; verts.push(x, y, z); id.set(key, i); }
    return i;
  };
  const at = (rr: number, k: number, z: number) => { const ph = (2 * Math.PI * k) / nPhi; return vid(rr * cos(ph), rr * sin(ph), z); };
  const polys: number[][] = [];
  for (let s = 0; s < nz; s++) {
    const z0 = -top + ((bottom + top) * s) / nz, z1 = s + 1 === nz ? bottom : -top + ((bottom + top) * (s + 1)) / nz;
    for (let k = 0; k < nPhi; k++) polys.push([at(r, k, z0), at(r, k + 1, z0), at(r, k + 1, z1), at(r, k, z1)]);
  }
  for (let q = 0; q < nr; q++) {
    const r0 = (r * q) / nr, r1 = (r * (q + 1)) / nr;
    for (let k = 0; k < nPhi; k++) {
      const bottomDisc = [at(r0, k, bottom), at(r1, k, bottom), at(r1, k + 1, bottom), at(r0, k + 1, bottom)];
      const topDisc = [at(r0, k, -top), at(r0, k + 1, -top), at(r1, k + 1, -top), at(r1, k, -top)];
      for (const p of [bottomDisc, topDisc]) polys.push(p.filter((v, i, arr) => v !== arr[(i + arr.length - 1) % arr.length]));
    }
  }
  return meshFromFaces(`cylinder r ${r} m`, verts, polys);
}
