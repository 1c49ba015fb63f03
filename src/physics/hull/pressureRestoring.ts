/**
 * Large-angle hydrostatic restoring by pressure integration over the instantaneous wetted mesh
 * (restoring.model = "pressure"; docs/hulls.md section 6). At the pose eta every triangle of the
 * hull's closed mesh ({b}, its floating position at eta = 0) is turned into earth axes (R p, heave
 * z), clipped at the calm water, and the pressure rho g depth integrated over its wetted part
 * exactly: the pressure is linear on a flat triangle, so the force is -rho g depth(centroid) S
 * (S the outward area vector) and the moment -rho g (1/3) sum over the edge midpoints of
 * depth(m) r(m) x S (the edge-midpoint rule is exact for the quadratic integrand). The weight m g
 * acts at the centre of gravity. g(eta) is minus the sum, in body axes and about CO: zero at the
 * floating position, elsewhere the exact gradient of the calm-water potential
 * U = rho g int_V(eta) depth dV - m g z_G (conservative), for any hull and attitude the mesh
 * covers. For the box it equals the wall-sided formula wherever that is exact
 * (tests/hull/restoring.test.ts). evaluate allocates nothing.
 */
import type { HullMesh } from './mesh.ts';

export class PressureRestoring {
  /** Triangle corners in {b}: 9 numbers a triangle. */
  private readonly tri: Float64Array;
  readonly triangles: number;
  /** Scratch: the corners of one triangle in earth axes relative to CO, their depths, the clipped polygon. */
  private readonly p = new Float64Array(9);
  private readonly dep = new Float64Array(3);
  private readonly poly = new Float64Array(12);
  private readonly polyDepth = new Float64Array(4);
  private readonly sum = new Float64Array(7);

  constructor(mesh: HullMesh, readonly rho: number, readonly g: number, readonly mass: number, readonly cg: readonly [number, number, number]) {
    const out: number[] = [];
    const v = mesh.vertices, f = mesh.faces;
    for (let k = 0; k < f.length; k += 4) {
      const n = f[k + 3] < 0 ? 3 : 4;
      for (let j = 1; j + 1 < n; j++) {
        for (const i of [f[k], f[k + j], f[k + j + 1]]) out.push(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
      }
    }
    this.tri = Float64Array.from(out);
    this.triangles = out.length / 9;
  }

  /** Buoyancy force and moment (earth axes, about CO) into sum[0..5]; sum[6] = int depth dV over the immersed volume. */
  private integrate(zc: number, R: ArrayLike<number>): void {
    const t = this.tri, p = this.p, dep = this.dep, poly = this.poly, pd = this.polyDepth, s = this.sum;
    for (let k = 0; k < 7; k++) s[k] = 0;
    const r0 = R[0], r1 = R[1], r2 = R[2], r3 = R[3], r4 = R[4], r5 = R[5], r6 = R[6], r7 = R[7], r8 = R[8];
    for (let k = 0; k < this.triangles; k++) {
      let wet = 0;
      for (let c = 0; c < 3; c++) {
        const o = 9 * k + 3 * c;
        const bx = t[o], by = t[o + 1], bz = t[o + 2];
        p[3 * c] = r0 * bx + r1 * by + r2 * bz;
        p[3 * c + 1] = r3 * bx + r4 * by + r5 * bz;
        const z = r6 * bx + r7 * by + r8 * bz;
        p[3 * c + 2] = z;
        dep[c] = z + zc;
        if (dep[c] > 0) wet++;
      }
      if (wet === 0) continue;
      if (wet === 3) { this.triangle(p, dep, 0, 1, 2); continue; }
      // The wetted polygon: one plane, Sutherland-Hodgman (a triangle or a quadrilateral).
      let n = 0;
      for (let c = 0; c < 3; c++) {
        const c1 = c === 2 ? 0 : c + 1;
        const da = dep[c], db = dep[c1];
        if (da >= 0) { poly[3 * n] = p[3 * c]; poly[3 * n + 1] = p[3 * c + 1]; poly[3 * n + 2] = p[3 * c + 2]; pd[n] = da; n++; }
        if ((da > 0 && db < 0) || (da < 0 && db > 0)) {
          const u = da / (da - db);
          poly[3 * n] = p[3 * c] + u * (p[3 * c1] - p[3 * c]);
          poly[3 * n + 1] = p[3 * c + 1] + u * (p[3 * c1 + 1] - p[3 * c + 1]);
          poly[3 * n + 2] = p[3 * c + 2] + u * (p[3 * c1 + 2] - p[3 * c + 2]);
          pd[n] = 0;
          n++;
        }
      }
      if (n >= 3) this.triangle(poly, pd, 0, 1, 2);
      if (n === 4) this.triangle(poly, pd, 0, 2, 3);
    }
  }

  /** Adds the pressure force and moment of triangle (a, b, c) of `q` (depths in d) to sum. */
  private triangle(q: Float64Array, d: Float64Array, a: number, b: number, c: number): void {
    const ax = q[3 * a], ay = q[3 * a + 1], az = q[3 * a + 2];
    const bx = q[3 * b], by = q[3 * b + 1], bz = q[3 * b + 2];
    const cx = q[3 * c], cy = q[3 * c + 1], cz = q[3 * c + 2];
    const ux = bx - ax, uy = by - ay, uz = bz - az, wx = cx - ax, wy = cy - ay, wz = cz - az;
    const sx = 0.5 * (uy * wz - uz * wy), sy = 0.5 * (uz * wx - ux * wz), sz = 0.5 * (ux * wy - uy * wx);
    const da = d[a], db = d[b], dc = d[c];
    const k = -this.rho * this.g;
    const mean = (da + db + dc) / 3;
    const s = this.sum;
    s[0] += k * mean * sx; s[1] += k * mean * sy; s[2] += k * mean * sz;
    // int depth r dA / A by the edge midpoints: (1/3) sum d(m) r(m).
    const d1 = 0.5 * (da + db), d2 = 0.5 * (db + dc), d3 = 0.5 * (dc + da);
    const rx = (d1 * (ax + bx) + d2 * (bx + cx) + d3 * (cx + ax)) / 6;
    const ry = (d1 * (ay + by) + d2 * (by + cy) + d3 * (cy + ay)) / 6;
    const rz = (d1 * (az + bz) + d2 * (bz + cz) + d3 * (cz + az)) / 6;
    s[3] += k * (ry * sz - rz * sy);
    s[4] += k * (rz * sx - rx * sz);
    s[5] += k * (rx * sy - ry * sx);
    // int depth dV = int depth^2 / 2 n_z dS (depth = z + zc: d(depth)/dz = 1), midpoint rule.
    s[6] += (sz * (d1 * d1 + d2 * d2 + d3 * d3)) / 6;
  }

  /**
   * out[0..5] = g(eta): minus (buoyancy + weight), body axes, about CO. x[e + 2] is the heave (m,
   * down), R the body-to-earth rotation (row-major 3x3) the caller has computed.
   */
  evaluate(out: Float64Array, x: ArrayLike<number>, e: number, R: Float64Array): void {
    this.integrate(x[e + 2], R);
    const s = this.sum;
    const W = this.mass * this.g, cg = this.cg;
    const gx = R[0] * cg[0] + R[1] * cg[1] + R[2] * cg[2];
    const gy = R[3] * cg[0] + R[4] * cg[1] + R[5] * cg[2];
    const fx = s[0], fy = s[1], fz = s[2] + W;
    const mx = s[3] + gy * W, my = s[4] - gx * W, mz = s[5];
    out[0] = -(R[0] * fx + R[3] * fy + R[6] * fz);
    out[1] = -(R[1] * fx + R[4] * fy + R[7] * fz);
    out[2] = -(R[2] * fx + R[5] * fy + R[8] * fz);
    out[3] = -(R[0] * mx + R[3] * my + R[6] * mz);
    out[4] = -(R[1] * mx + R[4] * my + R[7] * mz);
    out[5] = -(R[2] * mx + R[5] * my + R[8] * mz);
  }

  /** U(eta) = rho g int_V depth dV - m g z_G (J), relative to its value at eta = 0. */
  potentialEnergy(x: ArrayLike<number>, e: number, R: Float64Array, zero = true): number {
    this.integrate(x[e + 2], R);
    const zg = R[6] * this.cg[0] + R[7] * this.cg[1] + R[8] * this.cg[2] + x[e + 2];
    const u = this.rho * this.g * this.sum[6] - this.mass * this.g * zg;
    if (!zero) return u;
    const I = IDENTITY;
    this.integrate(0, I);
    return u - (this.rho * this.g * this.sum[6] - this.mass * this.g * this.cg[2]);
  }
}

const IDENTITY = Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1);
