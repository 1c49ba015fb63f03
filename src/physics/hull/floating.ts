/**
 * The floating position of any hull by equilibrium: the sinkage z0, heel phi0 and trim theta0 at
 * which the buoyancy equals the weight and acts on the vertical through the centre of gravity.
 * Newton's method on (z, phi, theta) with the hydrostatic stiffness of the current wetted mesh as
 * the Jacobian (it is the derivative of the hydrostatic load for small displacements), from the
 * level-keel sinkage that gives the displacement (found by the secant method on V(z), which is
 * increasing). A box with a centred CG converges in one step.
 */
import { sincos } from '../math/detmath.ts';
import { wettedPart } from './clip.ts';
import { boundingBox, posed, type HullMesh } from './mesh.ts';
import { stiffnessMatrix, wettedIntegrals, type WettedIntegrals } from './hydrostatics.ts';

const SC = new Float64Array(2);
export function sinCos(a: number): [number, number] {
  sincos(a, SC, 0);
  return [SC[0], SC[1]];
}

export interface FloatingPose {
  /** Sinkage of the mesh origin below the calm water (m), heel and trim (rad). */
  readonly z: number;
  readonly phi: number;
  readonly theta: number;
  /** The wetted integrals at that pose (earth axes). */
  readonly wetted: WettedIntegrals;
  readonly iterations: number;
}

export type FloatingResult =
  | { readonly ok: true; readonly pose: FloatingPose }
  | { readonly ok: false; readonly message: string };

/** The wetted integrals of `mesh` at pose (z, phi, theta). */
export function wettedAt(mesh: HullMesh, z: number, phi: number, theta: number): WettedIntegrals {
  return wettedIntegrals(wettedPart(posed(mesh, z, phi, theta, sinCos)));
}

/**
 * Where a hull of mass `mass` (kg) with centre of gravity `cg` (mesh axes, z down) floats in water
 * of density rho. `mesh` must be closed; it is refused (ok false, with a message) when the mass
 * exceeds the displacement of the whole hull or when no equilibrium is found.
 */
export function floatingPosition(mesh: HullMesh, mass: number, cg: readonly [number, number, number], rho: number, g: number): FloatingResult {
  const bb = boundingBox(mesh);
  const zTop = bb[4], zKeel = bb[5]; // z down: deck is the smallest z
  const target = mass / rho;
  const full = wettedAt(mesh, -zTop, 0, 0).volume;
  const size = Math.max(bb[1] - bb[0], bb[3] - bb[2], zKeel - zTop);
  if (!(target > 0)) return { ok: false, message: `the mass ${mass} kg must be positive` };
  if (target >= full) return { ok: false, message: `the displacement ${(mass / 1000).toFixed(1)} t exceeds the whole hull's ${(rho * full / 1000).toFixed(1)} t: it sinks` };
  // Level keel: V(z) for z from -zKeel (just touching) to -zTop (deck awash), secant/bisection.
  let lo = -zKeel, hi = -zTop;
  let vlo = 0, vhi = full;
  let z = lo + (hi - lo) * (target / full);
  for (let it = 0; it < 200; it++) {
    const v = wettedAt(mesh, z, 0, 0).volume;
    if (Math.abs(v - target) <= 1e-13 * full) break;
    if (v < target) { lo = z; vlo = v; } else { hi = z; vhi = v; }
    let next = lo + (hi - lo) * (target - vlo) / (vhi - vlo);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (Math.abs(next - z) <= 1e-15 * size) { z = next; break; }
    z = next;
  }
  let phi = 0, theta = 0;
  const weight = mass * g;
  for (let it = 0; it < 60; it++) {
    const w = wettedAt(mesh, z, phi, theta);
    // The CG in earth axes at this pose.
    const [sp, cp] = sinCos(phi), [st, ct] = sinCos(theta);
    const y1 = cp * cg[1] - sp * cg[2], z1 = sp * cg[1] + cp * cg[2];
    const gx = ct * cg[0] + st * z1, gy = y1;
    const buoy = rho * g * w.volume;
    // Hydrostatic load on the body (earth axes, about the origin): heave force (down +), roll and pitch moments.
    const fz = weight - buoy;
    const mx = gy * weight - w.yB * buoy; // (r x F)_x = y F_z, F_z = W at G and -B at B
    const my = -(gx * weight - w.xB * buoy);
    const C = stiffnessMatrix(w, rho, g, [0, 0, 0], mass, [gx, gy, ct * z1 - st * cg[0] + z]);
    if (Math.abs(fz) <= 1e-11 * weight && Math.abs(mx) <= 1e-11 * weight * size && Math.abs(my) <= 1e-11 * weight * size) {
      // An equilibrium, but is it stable? (GM = C44 / (rho g V), C55 likewise.)
      const V = w.volume;
      if (!(C[21] > 0)) return { ok: false, message: `unstable in roll: GM_T = ${(C[21] / (rho * g * V)).toFixed(3)} m <= 0 at the floating position; lower the centre of gravity` };
      if (!(C[28] > 0)) return { ok: false, message: `unstable in pitch: GM_L = ${(C[28] / (rho * g * V)).toFixed(3)} m <= 0 at the floating position; lower the centre of gravity` };
      return { ok: true, pose: { z, phi, theta, wetted: w, iterations: it } };
    }
    // Solve C3 d = load for (z, phi, theta).
    const a = [C[14], C[15], C[16], C[20], C[21], C[22], C[26], C[27], C[28]];
    const b = [fz, mx, my];
    const d = solve3(a, b);
    if (!d) return { ok: false, message: 'no stable floating position: the hydrostatic stiffness is singular (GM <= 0?)' };
    // Damped step: at most 0.2 rad and a tenth of the hull size.
    const scale = Math.min(1, 0.2 / Math.max(Math.abs(d[1]), Math.abs(d[2]), 1e-300), 0.1 * size / Math.max(Math.abs(d[0]), 1e-300));
    z += scale * d[0]; phi += scale * d[1]; theta += scale * d[2];
    if (!(Math.abs(phi) < 1.2 && Math.abs(theta) < 1.2)) return { ok: false, message: `no upright floating position: the equilibrium search reached heel ${(phi * 180 / Math.PI).toFixed(1)} deg, trim ${(theta * 180 / Math.PI).toFixed(1)} deg (the hull is unstable with this loading)` };
  }
  return { ok: false, message: 'the floating position did not converge in 60 iterations' };
}

function solve3(a: number[], b: number[]): number[] | null {
  const det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * a[7] - a[4] * a[6]);
  if (!(Math.abs(det) > 0)) return null;
  const x = (b[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (b[1] * a[8] - a[5] * b[2]) + a[2] * (b[1] * a[7] - a[4] * b[2])) / det;
  const y = (a[0] * (b[1] * a[8] - a[5] * b[2]) - b[0] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * b[2] - b[1] * a[6])) / det;
  const z = (a[0] * (a[4] * b[2] - b[1] * a[7]) - a[1] * (a[3] * b[2] - b[1] * a[6]) + b[0] * (a[3] * a[7] - a[4] * a[6])) / det;
  return [x, y, z];
}
