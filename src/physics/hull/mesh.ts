/**
 * A hull as a panel mesh, in Seakeep's body frame {b} (docs/conventions.md): x forward, y to
 * starboard, z DOWN, origin CO (midships, centreline, calm waterline). Files use x forward, y to
 * port, z up (frame.ts converts, in one place). Faces are triangles or quadrilaterals whose
 * vertices run counter-clockwise seen from outside the hull (the fluid side), so that the
 * right-hand rule gives the outward normal. Every source (STL, GDF, vessels.js specification, the
 * parametric box) becomes one of these, checked by check.ts.
 */

export interface HullMesh {
  readonly name: string;
  /** Vertex coordinates, 3 per vertex, {b} (m). */
  readonly vertices: Float64Array;
  /** 4 vertex indices per face; a triangle has -1 as its 4th. */
  readonly faces: Int32Array;
}

/** The number of faces. */
export function faceCount(m: HullMesh): number {
  return m.faces.length >> 2;
}

/** 3 or 4. */
export function faceSize(m: HullMesh, f: number): number {
  return m.faces[4 * f + 3] < 0 ? 3 : 4;
}

/**
 * Area-weighted geometry of face f (split into triangles (0,1,2), (0,2,3)): out[0..2] centroid,
 * out[3..5] unit normal, out[6] area. A degenerate face gets a zero normal and area.
 */
export function faceGeometry(m: HullMesh, f: number, out: Float64Array): void {
  const v = m.vertices, fc = m.faces;
  const i0 = 3 * fc[4 * f], i1 = 3 * fc[4 * f + 1], i2 = 3 * fc[4 * f + 2], i3 = fc[4 * f + 3] < 0 ? -1 : 3 * fc[4 * f + 3];
  let nx = 0, ny = 0, nz = 0, cx = 0, cy = 0, cz = 0, area = 0;
  const tri = (a: number, b: number, c: number) => {
    const ux = v[b] - v[a], uy = v[b + 1] - v[a + 1], uz = v[b + 2] - v[a + 2];
    const wx = v[c] - v[a], wy = v[c + 1] - v[a + 1], wz = v[c + 2] - v[a + 2];
    const px = uy * wz - uz * wy, py = uz * wx - ux * wz, pz = ux * wy - uy * wx;
    const ar = 0.5 * Math.sqrt(px * px + py * py + pz * pz);
    nx += px; ny += py; nz += pz;
    cx += ar * (v[a] + v[b] + v[c]) / 3; cy += ar * (v[a + 1] + v[b + 1] + v[c + 1]) / 3; cz += ar * (v[a + 2] + v[b + 2] + v[c + 2]) / 3;
    area += ar;
  };
  tri(i0, i1, i2);
  if (i3 >= 0) tri(i0, i2, i3);
  const nn = Math.sqrt(nx * nx + ny * ny + nz * nz);
  if (area > 0) { out[0] = cx / area; out[1] = cy / area; out[2] = cz / area; } else { out[0] = v[i0]; out[1] = v[i0 + 1]; out[2] = v[i0 + 2]; }
  if (nn > 0) { out[3] = nx / nn; out[4] = ny / nn; out[5] = nz / nn; } else { out[3] = 0; out[4] = 0; out[5] = 0; }
  out[6] = area;
}

/** Bounding box [xmin, xmax, ymin, ymax, zmin, zmax] of the vertices used by faces. */
export function boundingBox(m: HullMesh): Float64Array {
  const b = Float64Array.of(Infinity, -Infinity, Infinity, -Infinity, Infinity, -Infinity);
  const v = m.vertices;
  for (let k = 0; k < m.faces.length; k++) {
    const i = m.faces[k];
    if (i < 0) continue;
    for (let c = 0; c < 3; c++) {
      const x = v[3 * i + c];
      if (x < b[2 * c]) b[2 * c] = x;
      if (x > b[2 * c + 1]) b[2 * c + 1] = x;
    }
  }
  return b;
}

/** Builds a mesh from a list of polygons (3 or 4 vertex indices each). */
export function meshFromFaces(name: string, vertices: ArrayLike<number>, polygons: readonly (readonly number[])[]): HullMesh {
  const faces = new Int32Array(4 * polygons.length);
  polygons.forEach((p, k) => {
    faces[4 * k] = p[0]; faces[4 * k + 1] = p[1]; faces[4 * k + 2] = p[2]; faces[4 * k + 3] = p.length > 3 ? p[3] : -1;
  });
  return { name, vertices: Float64Array.from(vertices), faces };
}

/** A copy with every vertex moved by (dx, dy, dz). */
export function translated(m: HullMesh, dx: number, dy: number, dz: number, name = m.name): HullMesh {
  const v = Float64Array.from(m.vertices);
  for (let i = 0; i < v.length; i += 3) { v[i] += dx; v[i + 1] += dy; v[i + 2] += dz; }
  return { name, vertices: v, faces: m.faces };
}

/**
 * A copy rotated by roll phi then pitch theta about the origin (p' = Ry(theta) Rx(phi) p, Fossen's
 * zyx convention without yaw) and then moved down by dz: the hull at heel phi, trim theta and
 * sinkage dz, in the earth-fixed axes whose z = 0 is the calm water.
 */
export function posed(m: HullMesh, dz: number, phi: number, theta: number, sincos: (a: number) => [number, number], name = m.name): HullMesh {
  const [sp, cp] = sincos(phi), [st, ct] = sincos(theta);
  const v = new Float64Array(m.vertices.length);
  const s = m.vertices;
  for (let i = 0; i < v.length; i += 3) {
    const x = s[i], y = s[i + 1], z = s[i + 2];
    // Rx(phi): y' = c y - s z, z' = s y + c z; then Ry(theta): x'' = c x + s z', z'' = -s x + c z'.
    const y1 = cp * y - sp * z, z1 = sp * y + cp * z;
    v[i] = ct * x + st * z1;
    v[i + 1] = y1;
    v[i + 2] = -st * x + ct * z1 + dz;
  }
  return { name, vertices: v, faces: m.faces };
}

/**
 * The same surface with every quadrilateral split into the triangles (0, 1, 2) and (0, 2, 3): the
 * form in which clipping is exact for non-planar quadrilaterals too (the floating position and the
 * pressure restoring see the same wetted surface).
 */
export function triangulated(m: HullMesh): HullMesh {
  const f = m.faces;
  let n = 0;
  for (let k = 0; k < f.length; k += 4) n += f[k + 3] < 0 ? 1 : 2;
  if (n === f.length >> 2) return m;
  const out = new Int32Array(4 * n);
  let o = 0;
  for (let k = 0; k < f.length; k += 4) {
    out[o++] = f[k]; out[o++] = f[k + 1]; out[o++] = f[k + 2]; out[o++] = -1;
    if (f[k + 3] >= 0) { out[o++] = f[k]; out[o++] = f[k + 2]; out[o++] = f[k + 3]; out[o++] = -1; }
  }
  return { name: m.name, vertices: m.vertices, faces: out };
}
