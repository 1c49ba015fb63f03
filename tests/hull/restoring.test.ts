/**
 * Large-angle restoring by pressure integration over the instantaneous wetted mesh
 * (restoring.model = "pressure", hull/pressureRestoring.ts): zero at the floating position; for the
 * box equal to the wall-sided formula wherever that is exact (pure heel and pure trim before the
 * deck edge immerses or the bilge emerges, pure heave); for a ship its small-displacement
 * derivative is the hydrostatic stiffness matrix of the mesh; and it is the gradient of its
 * potential (conservative).
 */
import { describe, expect, it } from 'vitest';
import { Restoring, deckEdgeAngle } from '../../src/physics/body/restoring.ts';
import { deriveBargeParticulars, type BargeLoading, type BargeParticulars } from '../../src/physics/body/vessel.ts';
import { eulerRateMatrix, rotationZyx } from '../../src/physics/body/kinematics.ts';
import { stiffnessMatrix } from '../../src/physics/hull/hydrostatics.ts';
import { bundledHull, suggestedLoading } from '../../src/physics/hull/library.ts';
import { expectRel } from '../helpers/tolerance.ts';

const ENV = { rho: 1025, g: 9.81, waterDepth: 40 };
const LOAD: BargeLoading = {
  length: 42, breadth: 8, depth: 4, lightshipMass: 542_240, lightshipKG: 3.8, tankLength: 40, tankBreadth: 7.6, tankHeight: 3.8, tankBottom: 0.1,
  cargoDensity: 850, fullness: 0.5, tankDivisions: 4, tankLengthwiseDivisions: 4, freeSurface: false, kgOverride: null, r44Override: null, r55Override: null, r66Override: null,
};

function particulars(load: BargeLoading, hull?: ReturnType<typeof bundledHull>): BargeParticulars {
  const r = deriveBargeParticulars(load, ENV, hull);
  if (!r.ok) throw new Error(JSON.stringify(r.issues));
  return r.value;
}

function g(kind: 'pressure' | 'wall-sided', p: BargeParticulars, z: number, phi: number, theta: number): Float64Array {
  const rest = new Restoring(kind, p, ENV);
  const R = rotationZyx(new Float64Array(9), phi, theta, 0);
  const T = new Float64Array(9);
  eulerRateMatrix(T, phi, theta);
  const out = new Float64Array(6);
  rest.evaluate(out, [0, 0, 0, 0, 0, 0, 0, 0, z, phi, theta, 0], 6, R, T);
  return out;
}

describe('pressure restoring of the box', () => {
  const p = particulars(LOAD);
  const W = ENV.rho * ENV.g * p.volume;
  it('is zero at the floating position', () => {
    for (const v of g('pressure', p, 0, 0, 0)) expect(Math.abs(v)).toBeLessThan(1e-9 * W);
  });
  it('equals the wall-sided formula in pure heel, pure trim and pure heave, where that formula is exact', () => {
    const heelLimit = deckEdgeAngle(p.breadth, p.draft, p.depth), trimLimit = deckEdgeAngle(p.length, p.draft, p.depth);
    for (const f of [0.05, 0.4, 0.8, 0.98]) {
      const a = g('pressure', p, 0, f * heelLimit, 0), b = g('wall-sided', p, 0, f * heelLimit, 0);
      expectRel(a[3], b[3], 1e-9, 0, `roll moment at ${(f * heelLimit * 180 / Math.PI).toFixed(2)} deg`);
      for (const k of [0, 1, 2, 4, 5]) expect(Math.abs(a[k] - b[k])).toBeLessThan(1e-9 * W);
      const c = g('pressure', p, 0, 0, f * trimLimit), d = g('wall-sided', p, 0, 0, f * trimLimit);
      expectRel(c[4], d[4], 1e-9, 0, 'pitch moment');
    }
    for (const z of [-0.5, 0.2, 0.9]) expectRel(g('pressure', p, z, 0, 0)[2], g('wall-sided', p, z, 0, 0)[2], 1e-12, 0, `heave force at z = ${z}`);
  });
  it('goes on past the deck edge, where the wall-sided formula overestimates the righting moment', () => {
    const phi = 1.5 * deckEdgeAngle(p.breadth, p.draft, p.depth);
    expect(g('pressure', p, 0, phi, 0)[3]).toBeLessThan(g('wall-sided', p, 0, phi, 0)[3]);
  });
});

describe('pressure restoring of a ship (R/V Gunnerus)', () => {
  const hull = bundledHull('gunnerus');
  const s = suggestedLoading(hull, ENV.rho, ENV.g);
  const p = particulars({
    ...LOAD, lightshipMass: s['vessel.lightship_mass_kg'], lightshipKG: s['vessel.lightship_kg_m'], tankLength: s['vessel.tank_length_m'],
    tankBreadth: s['vessel.tank_breadth_m'], tankHeight: s['vessel.tank_height_m'], tankBottom: s['vessel.tank_bottom_m'], fullness: 0.5,
  }, hull);
  const W = ENV.rho * ENV.g * p.volume;
  it('floats trimmed, with the restoring zero there', () => {
    expect(Math.abs(p.hull!.trim)).toBeGreaterThan(0.001);
    for (const v of g('pressure', p, 0, 0, 0)) expect(Math.abs(v)).toBeLessThan(1e-9 * W * p.length);
  });
  it('its derivative at the floating position is the hydrostatic stiffness of the mesh (heave, roll, pitch and their couplings)', () => {
    const C = stiffnessMatrix(p.hull!.wetted, ENV.rho, ENV.g, [0, 0, 0], p.mass, p.rg);
    const e = 1e-6;
    const cols = [g('pressure', p, e, 0, 0), g('pressure', p, 0, e, 0), g('pressure', p, 0, 0, e)];
    for (let j = 0; j < 3; j++) for (const i of [2, 3, 4]) {
      const c = C[i * 6 + 2 + j];
      const scale = Math.sqrt(Math.abs(C[i * 7] * C[(2 + j) * 7]));
      expect(Math.abs(cols[j][i] / e - c), `C(${i + 1}, ${j + 3})`).toBeLessThan(1e-4 * scale);
    }
  });
  it('is the gradient of its potential: dU/ds along a path of heave, roll and pitch equals g . nu', () => {
    const rest = new Restoring('pressure', p, ENV);
    const rate = [0.3, 0.35, 0.06]; // d(z, phi, theta)/ds
    const x = new Float64Array(12), R = new Float64Array(9), T = new Float64Array(9), out = new Float64Array(6);
    const at = (s0: number) => { x[8] = rate[0] * s0; x[9] = rate[1] * s0; x[10] = rate[2] * s0; };
    const U = (s0: number) => { at(s0); return rest.potentialEnergy(x, 6); };
    for (const s0 of [0.2, 0.5, 0.9]) {
      const h = 1e-5;
      const dU = (U(s0 + h) - U(s0 - h)) / (2 * h);
      at(s0);
      const phi = x[9], th = x[10];
      rotationZyx(R, phi, th, 0); eulerRateMatrix(T, phi, th);
      rest.evaluate(out, x, 6, R, T);
      // nu = J^-1 eta_dot: R^T (0, 0, dz) and T^-1 (dphi, dtheta, 0).
      const v = [R[6] * rate[0], R[7] * rate[0], R[8] * rate[0]];
      const w = [rate[1], Math.cos(phi) * rate[2], -Math.sin(phi) * rate[2]];
      const power = out[0] * v[0] + out[1] * v[1] + out[2] * v[2] + out[3] * w[0] + out[4] * w[1] + out[5] * w[2];
      expectRel(power, dU, 1e-5, W * 1e-3, `dU/ds at s = ${s0}`);
    }
  });
});
