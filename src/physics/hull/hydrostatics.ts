/**
 * Hydrostatics of a wetted mesh (earth-fixed axes, z down, calm water z = 0), from surface integrals
 * over the wetted faces alone. The immersed volume is bounded by the wetted surface S and the
 * waterplane W (outward normal -z, where z = 0), so by the divergence theorem, with n the outward
 * normal of S:
 *
 *   V      = int_S z n_z dS           V x_B = int_S x z n_z dS    V y_B = int_S y z n_z dS
 *   V z_B  = int_S z^2/2 n_z dS
 *   A_wp   = int_S n_z dS             (int_W f dA = int_S f n_z dS for any f(x, y))
 *   A_wp x_F = int_S x n_z dS, ...    I_xx = int_W y^2 dA, I_yy = int_W x^2 dA, I_xy = int_W x y dA
 *
 * The integrands are polynomials of degree <= 2: the edge-midpoint rule on each triangle of a face
 * is exact, so a polyhedral hull (the box) gets exact values. The 6x6 stiffness is Capytaine's
 * rigid-body formula (docs/hulls.md) written in {b} (z down, y starboard), about a rotation centre.
 */
import type { HullMesh } from './mesh.ts';

export interface WettedIntegrals {
  readonly volume: number;
  /** Centre of buoyancy (m), same axes as the mesh. */
  readonly xB: number; readonly yB: number; readonly zB: number;
  readonly waterplaneArea: number;
  /** Centre of flotation (m). */
  readonly xF: number; readonly yF: number;
  /** Waterplane second moments about the origin (m^4): int y^2, int x^2, int x y. */
  readonly Ixx0: number; readonly Iyy0: number; readonly Ixy0: number;
  /** Wetted surface (m^2). */
  readonly wettedArea: number;
  /** Deepest wetted point (m, z down). */
  readonly zMax: number;
}

export function wettedIntegrals(wet: HullMesh): WettedIntegrals {
  const v = wet.vertices, fc = wet.faces;
  let V = 0, Vx = 0, Vy = 0, Vz = 0, A = 0, Ax = 0, Ay = 0, Ixx = 0, Iyy = 0, Ixy = 0, S = 0, zMax = 0;
  const tri = (a: number, b: number, c: number) => {
    const ux = v[b] - v[a], uy = v[b + 1] - v[a + 1], uz = v[b + 2] - v[a + 2];
    const wx = v[c] - v[a], wy = v[c + 1] - v[a + 1], wz = v[c + 2] - v[a + 2];
    const px = uy * wz - uz * wy, py = uz * wx - ux * wz, pz = ux * wy - uy * wx;
    const az = 0.5 * pz; // area times n_z
    S += 0.5 * Math.sqrt(px * px + py * py + pz * pz);
    // Edge midpoints.
    const x1 = 0.5 * (v[a] + v[b]), y1 = 0.5 * (v[a + 1] + v[b + 1]), z1 = 0.5 * (v[a + 2] + v[b + 2]);
    const x2 = 0.5 * (v[b] + v[c]), y2 = 0.5 * (v[b + 1] + v[c + 1]), z2 = 0.5 * (v[b + 2] + v[c + 2]);
    const x3 = 0.5 * (v[c] + v[a]), y3 = 0.5 * (v[c + 1] + v[a + 1]), z3 = 0.5 * (v[c + 2] + v[a + 2]);
    const w = az / 3;
    V += w * (z1 + z2 + z3);
    Vx += w * (x1 * z1 + x2 * z2 + x3 * z3);
    Vy += w * (y1 * z1 + y2 * z2 + y3 * z3);
    Vz += 0.5 * w * (z1 * z1 + z2 * z2 + z3 * z3);
    A += az;
    Ax += w * (x1 + x2 + x3);
    Ay += w * (y1 + y2 + y3);
    Ixx += w * (y1 * y1 + y2 * y2 + y3 * y3);
    Iyy += w * (x1 * x1 + x2 * x2 + x3 * x3);
    Ixy += w * (x1 * y1 + x2 * y2 + x3 * y3);
  };
  for (let f = 0; f < fc.length; f += 4) {
    const i0 = 3 * fc[f], i1 = 3 * fc[f + 1], i2 = 3 * fc[f + 2];
    tri(i0, i1, i2);
    if (fc[f + 3] >= 0) tri(i0, i2, 3 * fc[f + 3]);
    for (let k = 0; k < 4; k++) if (fc[f + k] >= 0) zMax = Math.max(zMax, v[3 * fc[f + k] + 2]);
  }
  return {
    volume: V,
    xB: V > 0 ? Vx / V : 0, yB: V > 0 ? Vy / V : 0, zB: V > 0 ? Vz / V : 0,
    waterplaneArea: A,
    xF: A > 0 ? Ax / A : 0, yF: A > 0 ? Ay / A : 0,
    Ixx0: Ixx, Iyy0: Iyy, Ixy0: Ixy,
    wettedArea: S,
    zMax,
  };
}

/**
 * The hydrostatic stiffness C (6x6 row-major, {b}: z down, y starboard), about the rotation centre
 * rc, for a body of mass m with centre of gravity cg, or buoyancy terms only (mass and cg null:
 * the centre of gravity taken at rc, as Capytaine writes it for a body without mass). Capytaine's
 * rigid-body expressions (z up, y port), mapped to {b} by S C S with S = diag(1,-1,-1,1,-1,-1):
 *   C33 = rho g A_wp,  C34 = C43 = rho g int (y - yc),  C35 = C53 = -rho g int (x - xc)
 *   C44 = rho g [int (y - yc)^2 - V (z_B - zc)] + m g (z_G - zc)
 *   C55 = rho g [int (x - xc)^2 - V (z_B - zc)] + m g (z_G - zc)
 *   C45 = C54 = -rho g int (x - xc)(y - yc)
 *   C46 = rho g V (x_B - xc) - m g (x_G - xc),  C56 = rho g V (y_B - yc) - m g (y_G - yc)
 * (integrals over the waterplane).
 */
export function stiffnessMatrix(w: WettedIntegrals, rho: number, g: number, rc: readonly [number, number, number], mass: number | null, cg: readonly [number, number, number] | null): Float64Array {
  const [xc, yc, zc] = rc;
  const A = w.waterplaneArea;
  const Sx = A * w.xF - xc * A, Sy = A * w.yF - yc * A; // int (x - xc), int (y - yc)
  const Syy = w.Ixx0 - 2 * yc * A * w.yF + yc * yc * A;
  const Sxx = w.Iyy0 - 2 * xc * A * w.xF + xc * xc * A;
  const Sxy = w.Ixy0 - xc * A * w.yF - yc * A * w.xF + xc * yc * A;
  const m = mass ?? 0;
  const G = cg ?? rc;
  const rg = rho * g, V = w.volume;
  const C = new Float64Array(36);
  C[2 * 6 + 2] = rg * A;
  C[2 * 6 + 3] = C[3 * 6 + 2] = rg * Sy;
  C[2 * 6 + 4] = C[4 * 6 + 2] = -rg * Sx;
  C[3 * 6 + 3] = rg * (Syy - V * (w.zB - zc)) + m * g * (G[2] - zc);
  C[4 * 6 + 4] = rg * (Sxx - V * (w.zB - zc)) + m * g * (G[2] - zc);
  C[3 * 6 + 4] = C[4 * 6 + 3] = -rg * Sxy;
  C[3 * 6 + 5] = rg * V * (w.xB - xc) - m * g * (G[0] - xc);
  C[4 * 6 + 5] = rg * V * (w.yB - yc) - m * g * (G[1] - yc);
  return C;
}
