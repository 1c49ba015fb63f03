/**
 * The core against Fossen's own code (tests/reference/fossen_vectors.json, generated with
 * PythonVehicleSimulator gnc.py and MSS): kinematics, M_RB, C_RB(nu) nu, M_A, C_A(nu) nu,
 * restoring and the full state derivative, relative 1e-10 or better.
 */
import { describe, expect, it } from 'vitest';
import { ETA, type ForceModel } from '../../src/physics/body/forceModel.ts';
import { eulerRateMatrix, kinematicMatrix, rotationZyx } from '../../src/physics/body/kinematics.ts';
import { fromRows, matVec, skew3 } from '../../src/physics/math/linalg.ts';
import { coriolisMatrix, coriolisTimesNu, rigidBodyMassMatrix } from '../../src/physics/body/rigidBody.ts';
import { Restoring } from '../../src/physics/body/restoring.ts';
import { addedMassDiagonal, bargeParticularsFromMassProperties } from '../../src/physics/body/vessel.ts';
import { VesselModel } from '../../src/physics/body/vesselModel.ts';
import { naturalPeriods } from '../../src/physics/analysis/linearModes.ts';
import { expectAllRel, expectRel } from '../helpers/tolerance.ts';
import { readReference } from '../helpers/reference.ts';

const ref = readReference('fossen_vectors.json');
const RTOL = 1e-12;
const env = { rho: ref.meta.rho, g: ref.meta.g, waterDepth: Infinity };

function particularsFor(config: { rg: number[] }) {
  const b = ref.barge;
  return bargeParticularsFromMassProperties({
    length: b.L, breadth: b.B, depth: 4, draft: b.T, rho: ref.meta.rho, zg: config.rg[2],
    r44: b.R44, r55: b.R55, r66: b.R66,
  });
}

/** A constant tau, to reproduce the reference's forced derivative. */
function constantLoad(tau: readonly number[]): ForceModel {
  return {
    id: 'const', channels: [], warnings: [],
    addLoads(out) { for (let i = 0; i < 6; i++) out[i] += tau[i]; },
    sampleChannels() { /* none */ },
  };
}

describe('kinematics against gnc.py', () => {
  it('S(a) and S(a) b = a x b', () => {
    const s = ref.Smtrx_Hmtrx;
    const S = skew3(new Float64Array(9), s.a);
    expectAllRel(S, s.Smtrx_a, RTOL, 'S(a)');
    expectAllRel(matVec(new Float64Array(3), S, s.b, 3), s.Smtrx_a_times_b, RTOL, 'S(a) b');
  });
  for (const k of ref.kinematics) {
    const state = ref.states.find((s: { id: string }) => s.id === k.state) ?? ref.states[ref.kinematics.indexOf(k)];
    it(`R, T, J and eta_dot at ${state.id}`, () => {
      const [, , , phi, theta, psi] = state.eta;
      expectAllRel(rotationZyx(new Float64Array(9), phi, theta, psi), k.Rzyx, RTOL, 'R');
      const T = new Float64Array(9);
      expect(eulerRateMatrix(T, phi, theta)).toBe(true);
      expectAllRel(T, k.Tzyx, RTOL, 'T');
      const J = new Float64Array(36);
      expect(kinematicMatrix(J, state.eta)).toBe(true);
      expectAllRel(J, k.J, RTOL, 'J');
      expectAllRel(matVec(new Float64Array(6), J, state.nu, 6), k.eta_dot, RTOL, 'eta_dot');
    });
  }
  it('T refuses the singularity at theta = 90 deg', () => {
    expect(eulerRateMatrix(new Float64Array(9), 0.1, Math.PI / 2)).toBe(false);
    expect(eulerRateMatrix(new Float64Array(9), 0.1, -Math.PI / 2)).toBe(false);
  });
});

for (const config of ref.configs) {
  describe(`barge matrices, config ${config.id}`, () => {
    const p = particularsFor(config);
    it('mass, inertia and M_RB', () => {
      expectRel(p.mass, config.mass, RTOL);
      expectAllRel(p.Ig, config.inertia.Ig_CG, RTOL, 'Ig');
      expectAllRel(rigidBodyMassMatrix(p.mass, p.rg, p.Ig), config.MRB, RTOL, 'M_RB');
    });
    it('hydrostatics and G', () => {
      const h = config.hydrostatics;
      expectRel(p.GM_T, h.GM_T, RTOL);
      expectRel(p.GM_L, h.GM_L, RTOL);
      const r = new Restoring('linear', p, env);
      expectRel(r.G33, h.G33, RTOL);
      expectRel(r.G44, h.G44, RTOL);
      expectRel(r.G55, h.G55, RTOL);
    });
    it('added mass M_A (Soding, Clarke, kappa3 = 1, A44 = 0.2 I44,CF, strip A55)', () => {
      const A = addedMassDiagonal(p, env, { heaveFactor: 1, rollFraction: 0.2 });
      const MA = new Float64Array(36);
      for (let i = 0; i < 6; i++) MA[i * 7] = A[i];
      expectAllRel(MA, config.MA, RTOL, 'M_A');
    });
    config.per_state.forEach((ps: Record<string, any>, i: number) => { // eslint-disable-line @typescript-eslint/no-explicit-any
      const state = ref.states[i];
      it(`C_RB, C_A and restoring at ${state.id}`, () => {
        const MRB = fromRows(config.MRB), MA = fromRows(config.MA);
        const C = coriolisMatrix(new Float64Array(36), MRB, state.nu);
        expectAllRel(C, ps.CRB_m2c, RTOL, 'C_RB');
        const scratch = new Float64Array(6);
        expectAllRel(coriolisTimesNu(new Float64Array(6), MRB, state.nu, 0, scratch), ps.CRB_m2c_nu, RTOL, 'C_RB nu');
        expectAllRel(coriolisTimesNu(new Float64Array(6), MRB, state.nu, 0, scratch), ps.CRB_lvi_nu, 1e-11, 'C_RB nu (lvi form)');
        expectAllRel(coriolisMatrix(new Float64Array(36), MA, state.nu), ps.CA_m2c, RTOL, 'C_A');
        expectAllRel(coriolisTimesNu(new Float64Array(6), MA, state.nu, 0, scratch), ps.CA_m2c_nu, RTOL, 'C_A nu');
        const M = new Float64Array(36);
        for (let j = 0; j < 36; j++) M[j] = MRB[j] + MA[j];
        expectAllRel(coriolisTimesNu(new Float64Array(6), M, state.nu, 0, scratch), ps.C_total_nu, 1e-11, '(C_RB + C_A) nu');
        const R = rotationZyx(new Float64Array(9), state.eta[3], state.eta[4], state.eta[5]);
        const T = new Float64Array(9);
        eulerRateMatrix(T, state.eta[3], state.eta[4]);
        const x = [...state.nu, ...state.eta];
        const g = new Float64Array(6);
        new Restoring('linear', p, env).evaluate(g, x, ETA, R, T);
        expectAllRel(g, ps.G_eta, RTOL, 'G eta');
        new Restoring('linear-consistent', p, env).evaluate(g, x, ETA, R, T);
        expectAllRel(g, ps.JT_G_eta, RTOL, 'J^T G eta');
      });
    });
    it('C_RB and C_A are skew-symmetric at every state', () => {
      const MRB = fromRows(config.MRB), MA = fromRows(config.MA);
      for (const s of ref.states) {
        for (const Mx of [MRB, MA]) {
          const C = coriolisMatrix(new Float64Array(36), Mx, s.nu);
          const scale = Math.max(...Array.from(C, Math.abs));
          for (let a = 0; a < 6; a++) for (let b = 0; b < 6; b++) {
            expect(Math.abs(C[a * 6 + b] + C[b * 6 + a])).toBeLessThanOrEqual(1e-15 * scale);
          }
        }
      }
    });
  });
}

describe('the full state derivative (config zg_+0.5, tau and D of the reference)', () => {
  const config = ref.configs.find((c: { id: string }) => c.id === 'zg_+0.5');
  const p = particularsFor(config);
  const dyn = config.dynamics;
  const model = new VesselModel({
    particulars: p, environment: env, addedMass: fromRows(config.MA), linearDamping: fromRows(dyn.D),
    quadraticDamping: new Float64Array(6), restoring: 'linear', forceModels: [constantLoad(dyn.tau)],
  });
  it('M^-1 matches', () => {
    expectAllRel(model.Minv, config.M_inverse, 1e-10, 'M^-1');
  });
  for (const item of dyn.items) {
    it(`x_dot at ${item.state}`, () => {
      const dx = new Float64Array(12);
      model.derivative(0, Float64Array.from(item.x), dx);
      expectAllRel(dx, item.x_dot, 1e-10, 'x_dot');
    });
  }
  it('coupled natural periods equal the reference eigen-analysis', () => {
    const free = new VesselModel({
      particulars: p, environment: env, addedMass: fromRows(config.MA), linearDamping: new Float64Array(36),
      quadraticDamping: new Float64Array(6), restoring: 'linear', forceModels: [],
    });
    const T = naturalPeriods(free);
    expectRel(T.heave!, config.periods.T3_coupled, 1e-9, 0, 'T3');
    expectRel(T.roll!, config.periods.T4_coupled, 1e-9, 0, 'T4');
    expectRel(T.pitch!, config.periods.T5_coupled, 1e-9, 0, 'T5');
  });
});
