/**
 * Integrals of the Rankine source 1/r over a flat polygonal panel (3 or 4 vertices), and their
 * gradient with respect to the field point, exactly (Hess & Smith 1964; Newman 1986, "Distributions
 * of sources and normal dipoles over a quadrilateral panel"). With the panel in its plane, z the
 * height of the field point x above it (along the panel's unit normal), and per edge k (from
 * vertex a to b, length s, in-plane outward normal m = t x n):
 *
 *   int 1/r dS       = sum_k d_k Q_k - z W,     Q_k = log((r_a + r_b + s) / (r_a + r_b - s)),
 *   grad_x int 1/r   = -sum_k m_k Q_k - n W,    d_k = m_k . (a - x),
 *
 * W = int z / r^3 dS the signed solid angle (Van Oosterom & Strackee's formula per triangle). At a
 * point on the panel itself W is taken as 0: the principal value; the jump of the normal
 * derivative is the solver's -2 pi sigma. Far from the panel (distance to the centroid above
 * FAR_FIELD_RADII panel radii) the one-point rule A / |x - c| is used, as Delhommeau's code does.
 */
import { atan2, log } from '../math/detmath.ts';

/** Beyond this many panel radii from the centroid, the one-point rule. */
export const FAR_FIELD_RADII = 7;

/**
 * Panel geometry: vertices (x, y, z) in v[0..3*nv-1], nv = 3 or 4, counter-clockwise seen from the
 * side the unit normal (nx, ny, nz) points to; centroid c; area; radius (largest centroid-vertex
 * distance).
 */
export interface FlatPanel {
  nv: number;
  readonly v: Float64Array;
  cx: number; cy: number; cz: number;
  nx: number; ny: number; nz: number;
  area: number;
  radius: number;
}

export function makeFlatPanel(): FlatPanel {
  return { nv: 0, v: new Float64Array(12), cx: 0, cy: 0, cz: 0, nx: 0, ny: 0, nz: 0, area: 0, radius: 0 };
}

/**
 * out[0] = int_panel 1/|x - xi| dS, out[1..3] = its gradient with respect to x. `self` marks x as
 * a point of the panel (the principal value of the normal derivative).
 */
export function rankineIntegral(p: FlatPanel, x: number, y: number, z: number, self: boolean, out: Float64Array): void {
  const dx = x - p.cx, dy = y - p.cy, dz = z - p.cz;
  const d2 = dx * dx + dy * dy + dz * dz;
  if (!self && d2 > FAR_FIELD_RADII * FAR_FIELD_RADII * p.radius * p.radius) {
    const d = Math.sqrt(d2);
    const s0 = p.area / d;
    const g = -s0 / d2;
    out[0] = s0; out[1] = g * dx; out[2] = g * dy; out[3] = g * dz;
    return;
  }
  const nx = p.nx, ny = p.ny, nz = p.nz, v = p.v, nv = p.nv;
  const h = dx * nx + dy * ny + dz * nz;
  let pot = 0, gx = 0, gy = 0, gz = 0;
  for (let k = 0; k < nv; k++) {
    const a = 3 * k, b = 3 * ((k + 1) % nv);
    const ex = v[b] - v[a], ey = v[b + 1] - v[a + 1], ez = v[b + 2] - v[a + 2];
    const s = Math.sqrt(ex * ex + ey * ey + ez * ez);
    if (s <= 1e-12 * p.radius) continue;
    // m = t x n (outward in-plane edge normal for a counter-clockwise panel)
    const tx = ex / s, ty = ey / s, tz = ez / s;
    const mx = ty * nz - tz * ny, my = tz * nx - tx * nz, mz = tx * ny - ty * nx;
    const ax = v[a] - x, ay = v[a + 1] - y, az = v[a + 2] - z;
    const bx = v[b] - x, by = v[b + 1] - y, bz = v[b + 2] - z;
    const ra = Math.sqrt(ax * ax + ay * ay + az * az), rb = Math.sqrt(bx * bx + by * by + bz * bz);
    const den = ra + rb - s;
    if (den <= 1e-14 * s) continue; // x on the edge: d_k = 0 there, and the field point is never on another panel's edge
    const q = log((ra + rb + s) / den);
    const dk = mx * ax + my * ay + mz * az;
    pot += dk * q;
    gx -= mx * q; gy -= my * q; gz -= mz * q;
  }
  let w = 0;
  if (!self) {
    // Signed solid angle, fan of triangles from vertex 0.
    const ox = v[0] - x, oy = v[1] - y, oz = v[2] - z;
    const ro = Math.sqrt(ox * ox + oy * oy + oz * oz);
    for (let k = 1; k + 1 < nv; k++) {
      const bx = v[3 * k] - x, by = v[3 * k + 1] - y, bz = v[3 * k + 2] - z;
      const cx = v[3 * k + 3] - x, cy = v[3 * k + 4] - y, cz = v[3 * k + 5] - z;
      const rb = Math.sqrt(bx * bx + by * by + bz * bz), rc = Math.sqrt(cx * cx + cy * cy + cz * cz);
      const triple = ox * (by * cz - bz * cy) + oy * (bz * cx - bx * cz) + oz * (bx * cy - by * cx);
      const denom = ro * rb * rc + (ox * bx + oy * by + oz * bz) * rc + (ox * cx + oy * cy + oz * cz) * rb + (bx * cx + by * cy + bz * cz) * ro;
      w += 2 * atan2(-triple, denom);
    }
  }
  out[0] = pot - h * w;
  out[1] = gx - nx * w;
  out[2] = gy - ny * w;
  out[3] = gz - nz * w;
}
