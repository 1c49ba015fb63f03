/**
 * The panels a BEM solve works on, in Capytaine's axes (x forward, y to port, z up, calm water
 * z = 0; frame.ts converts from {b}), and the mirror symmetries of the mesh.
 *
 * A mesh symmetric about the xz plane (y -> -y) and/or the yz plane (x -> -x) is solved on its
 * base part only (y > 0 and/or x > 0): every panel's mirror images are generated exactly from it,
 * and the integral equation splits into one system per parity class (even or odd under each
 * mirror), each a quarter (or half) of the size (docs/bem.md section 3). A mesh that is not
 * symmetric to 1e-6 of its size, or that has a panel on a symmetry plane, is solved whole.
 */
import { faceGeometry, type HullMesh } from '../hull/mesh.ts';
import { verticesInFileFrame } from '../hull/frame.ts';

export interface BemPanelSet {
  /** Panels: hull panels first, then lid panels. */
  readonly count: number;
  readonly hullCount: number;
  /** Vertices: 12 per panel (x, y, z of 4 vertices; a triangle repeats nothing and has nv = 3). */
  readonly nv: Int8Array;
  readonly v: Float64Array;
  readonly c: Float64Array;
  readonly n: Float64Array;
  readonly area: Float64Array;
  readonly radius: Float64Array;
}

export interface BemSymmetry {
  /** Mirror about the xz plane (y -> -y), about the yz plane (x -> -x). */
  readonly xz: boolean;
  readonly yz: boolean;
}

/** The group of mirrors: element g as [sy, sx] with s = -1 where it mirrors. */
export function symmetryGroup(s: BemSymmetry): readonly (readonly [number, number])[] {
  const out: [number, number][] = [[1, 1]];
  if (s.xz) out.push([-1, 1]);
  if (s.yz) out.push([1, -1]);
  if (s.xz && s.yz) out.push([-1, -1]);
  return out;
}

/** Parity classes: [ey, ex], chi(g) = ey^(g mirrors y) ex^(g mirrors x). */
export function parityClasses(s: BemSymmetry): readonly (readonly [number, number])[] {
  const ys = s.xz ? [1, -1] : [1];
  const xs = s.yz ? [1, -1] : [1];
  const out: [number, number][] = [];
  for (const ey of ys) for (const ex of xs) out.push([ey, ex]);
  return out;
}

/** chi(g) for class [ey, ex] and element [sy, sx]. */
export function character(cls: readonly [number, number], g: readonly [number, number]): number {
  return (g[0] < 0 ? cls[0] : 1) * (g[1] < 0 ? cls[1] : 1);
}

/** Panels of a wetted hull mesh and an optional lid (both {b}), in Capytaine's axes. */
export function panelSet(hull: HullMesh, lid: HullMesh | null): BemPanelSet {
  const meshes = lid ? [hull, lid] : [hull];
  let count = 0;
  for (const m of meshes) count += m.faces.length >> 2;
  const nv = new Int8Array(count), v = new Float64Array(12 * count), c = new Float64Array(3 * count), n = new Float64Array(3 * count);
  const area = new Float64Array(count), radius = new Float64Array(count);
  const geo = new Float64Array(7);
  let p = 0;
  for (const m of meshes) {
    const fv = verticesInFileFrame(m);
    const fm: HullMesh = { name: m.name, vertices: fv, faces: m.faces };
    for (let f = 0; f < m.faces.length >> 2; f++, p++) {
      faceGeometry(fm, f, geo);
      const k = m.faces[4 * f + 3] < 0 ? 3 : 4;
      nv[p] = k;
      c[3 * p] = geo[0]; c[3 * p + 1] = geo[1]; c[3 * p + 2] = geo[2];
      n[3 * p] = geo[3]; n[3 * p + 1] = geo[4]; n[3 * p + 2] = geo[5];
      area[p] = geo[6];
      let r = 0;
      for (let q = 0; q < k; q++) {
        const i = 3 * m.faces[4 * f + q];
        // Projected onto the panel's mean plane (the exact Rankine integrals need a flat panel).
        const dx = fv[i] - geo[0], dy = fv[i + 1] - geo[1], dz = fv[i + 2] - geo[2];
        const h = dx * geo[3] + dy * geo[4] + dz * geo[5];
        const x = fv[i] - h * geo[3], y = fv[i + 1] - h * geo[4], z = fv[i + 2] - h * geo[5];
        v[12 * p + 3 * q] = x; v[12 * p + 3 * q + 1] = y; v[12 * p + 3 * q + 2] = z;
        r = Math.max(r, Math.sqrt((x - geo[0]) * (x - geo[0]) + (y - geo[1]) * (y - geo[1]) + (z - geo[2]) * (z - geo[2])));
      }
      // Area and centroid of the flat (projected) panel, the one the integrals see.
      let cx = 0, cy = 0, cz = 0, a = 0;
      const o = 12 * p;
      for (let q = 1; q + 1 < k; q++) {
        const ux = v[o + 3 * q] - v[o], uy = v[o + 3 * q + 1] - v[o + 1], uz = v[o + 3 * q + 2] - v[o + 2];
        const wx = v[o + 3 * q + 3] - v[o], wy = v[o + 3 * q + 4] - v[o + 1], wz = v[o + 3 * q + 5] - v[o + 2];
        const px = uy * wz - uz * wy, py = uz * wx - ux * wz, pz = ux * wy - uy * wx;
        const t = 0.5 * Math.sqrt(px * px + py * py + pz * pz);
        cx += t * (v[o] + v[o + 3 * q] + v[o + 3 * q + 3]) / 3;
        cy += t * (v[o + 1] + v[o + 3 * q + 1] + v[o + 3 * q + 4]) / 3;
        cz += t * (v[o + 2] + v[o + 3 * q + 2] + v[o + 3 * q + 5]) / 3;
        a += t;
      }
      if (a > 0) {
        area[p] = a;
        c[3 * p] = cx / a; c[3 * p + 1] = cy / a; c[3 * p + 2] = cz / a;
      }
      r = 0;
      for (let q = 0; q < k; q++) {
        const dx = v[o + 3 * q] - c[3 * p], dy = v[o + 3 * q + 1] - c[3 * p + 1], dz = v[o + 3 * q + 2] - c[3 * p + 2];
        r = Math.max(r, Math.sqrt(dx * dx + dy * dy + dz * dz));
      }
      radius[p] = r;
    }
  }
  return { count, hullCount: hull.faces.length >> 2, nv, v, c, n, area, radius };
}

/** The symmetries the panel set has (hull and lid both), to 1e-6 of its size. */
export function detectSymmetry(ps: BemPanelSet): BemSymmetry {
  let size = 0;
  for (let i = 0; i < ps.c.length; i++) size = Math.max(size, Math.abs(ps.c[i]));
  const tol = 1e-6 * Math.max(size, 1e-3);
  const key = (x: number, y: number, z: number) => `${Math.round(x / tol)},${Math.round(y / tol)},${Math.round(z / tol)}`;
  const has = (sy: number, sx: number): boolean => {
    const index = new Map<string, number[]>();
    for (let p = 0; p < ps.count; p++) {
      const k = key(ps.c[3 * p], ps.c[3 * p + 1], ps.c[3 * p + 2]);
      const l = index.get(k);
      if (l) l.push(p); else index.set(k, [p]);
    }
    for (let p = 0; p < ps.count; p++) {
      const x = ps.c[3 * p], y = ps.c[3 * p + 1], z = ps.c[3 * p + 2];
      if ((sy < 0 && Math.abs(y) <= tol) || (sx < 0 && Math.abs(x) <= tol)) return false; // on the plane
      const mx = sx * x, my = sy * y;
      let found = false;
      for (let ox = -1; ox <= 1 && !found; ox++) for (let oy = -1; oy <= 1 && !found; oy++) for (let oz = -1; oz <= 1 && !found; oz++) {
        const l = index.get(`${Math.round(mx / tol) + ox},${Math.round(my / tol) + oy},${Math.round(z / tol) + oz}`);
        if (!l) continue;
        for (const q of l) {
          if ((q < ps.hullCount) !== (p < ps.hullCount)) continue;
          if (Math.abs(ps.c[3 * q] - mx) <= 2 * tol && Math.abs(ps.c[3 * q + 1] - my) <= 2 * tol && Math.abs(ps.c[3 * q + 2] - z) <= 2 * tol
            && Math.abs(ps.area[q] - ps.area[p]) <= 1e-6 * ps.area[p]) { found = true; break; }
        }
      }
      if (!found) return false;
    }
    return true;
  };
  return { xz: has(-1, 1), yz: has(1, -1) };
}

/**
 * The base part (y > 0 where xz symmetry is used, x > 0 where yz is), panel indices into ps, hull
 * panels first.
 */
export function basePanels(ps: BemPanelSet, sym: BemSymmetry): Int32Array {
  const out: number[] = [];
  for (let p = 0; p < ps.count; p++) {
    if (sym.xz && !(ps.c[3 * p + 1] > 0)) continue;
    if (sym.yz && !(ps.c[3 * p] > 0)) continue;
    out.push(p);
  }
  return Int32Array.from(out);
}
