/**
 * A light linear mooring for the drift tests (issue 25): a spring and damper in NED surge, sway and
 * yaw about the start pose, soft enough (natural periods of minutes) that it does not change the
 * wave-frequency motion, stiff enough that a mean horizontal force shows as a mean offset:
 * F_mean = k (offset). Not part of the product (scenarios moor with catenary lines).
 */
import type { ForceModel, ModelWarning } from '../../src/physics/body/forceModel.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';

export class SoftMooring implements ForceModel {
  readonly id = 'soft-mooring';
  readonly channels: readonly string[] = [];
  readonly warnings: ModelWarning[] = [];
  private readonly f = new Float64Array(3);
  /**
   * k (N/m, N/m, N m/rad) and c (N s/m, N s/m, N m s/rad) in NED x, y and yaw, about the anchor
   * pose `at` (NED x, y in m, yaw in rad; the origin unless given).
   */
  constructor(readonly k: readonly [number, number, number], readonly c: readonly [number, number, number], readonly at: readonly [number, number, number] = [0, 0, 0]) {}
  /** Its load (NED fx, fy in N; yaw moment in N m) at pose (x, y, psi) and body velocities (u, v, r). */
  loadAt(x: number, y: number, psi: number, u: number, v: number, r: number, out: Float64Array): void {
    // NED velocity of CO (small roll and pitch: the horizontal rotation is enough for a soft spring)
    const cp = Math.cos(psi), sp = Math.sin(psi);
    out[0] = -this.k[0] * (x - this.at[0]) - this.c[0] * (cp * u - sp * v);
    out[1] = -this.k[1] * (y - this.at[1]) - this.c[1] * (sp * u + cp * v);
    out[2] = -this.k[2] * (psi - this.at[2]) - this.c[2] * r;
  }
  addLoads(tau: Float64Array, _time: Float64Array, x: Float64Array): void {
    const f = this.f;
    this.loadAt(x[6], x[7], x[11], x[0], x[1], x[5], f);
    const cp = Math.cos(x[11]), sp = Math.sin(x[11]);
    tau[0] += cp * f[0] + sp * f[1];
    tau[1] += -sp * f[0] + cp * f[1];
    tau[5] += f[2];
  }
  sampleChannels(): void { /* none */ }
  /** Its spring and damper for the seakeeping frame's RAOs (ForceModel.addLinearisation): Rz^T k Rz, Rz^T c Rz. */
  addLinearisation(eta: ArrayLike<number>, K: Float64Array, B: Float64Array): void {
    const cp = Math.cos(eta[5]), sp = Math.sin(eta[5]);
    const R = [[cp, -sp], [sp, cp]];
    for (let i = 0; i < 2; i++) for (let j = 0; j < 2; j++) {
      let k = 0, c = 0;
      for (let m = 0; m < 2; m++) { k += R[m][i] * this.k[m] * R[m][j]; c += R[m][i] * this.c[m] * R[m][j]; }
      K[i * 6 + j] += k; B[i * 6 + j] += c;
    }
    K[35] += this.k[2]; B[35] += this.c[2];
  }
}

/**
 * A SoftMooring for a body of mass matrix M (6 x 6 row-major, its added mass included): natural
 * period periodS in surge and sway and yawPeriodS in yaw, damping ratio zeta, about the pose `at`.
 */
export function softMooringFor(M: ArrayLike<number>, periodS: number, yawPeriodS: number, zeta: number, at?: readonly [number, number, number]): SoftMooring {
  const w = 2 * Math.PI / periodS, wy = 2 * Math.PI / yawPeriodS;
  return new SoftMooring([M[0] * w * w, M[7] * w * w, M[35] * wy * wy], [2 * zeta * M[0] * w, 2 * zeta * M[7] * w, 2 * zeta * M[35] * wy], at);
}

/**
 * The mean surge and sway force (N, NED) and yaw moment (N m) a run leaves on a softly moored
 * vessel: the mean of what the mooring applies against it (spring times offset, damper times the
 * velocity it sees) over the window [tEnd - window, tEnd].
 */
export function meanLoadOnSoftMooring(scenario: Record<string, unknown>, hydro: HydroDatabase | null, opts: { periodS?: number; yawPeriodS?: number; zeta?: number; tEnd?: number; window?: number } = {}): { fx: number; fy: number; mz: number } {
  const periodS = opts.periodS ?? 200, yawPeriodS = opts.yawPeriodS ?? periodS, zeta = opts.zeta ?? 0.05, tEnd = opts.tEnd ?? 2400, window = opts.window ?? 1200;
  const s = JSON.parse(JSON.stringify(scenario)) as Record<string, unknown>;
  s.simulation = { ...(s.simulation as object), duration_s: tEnd, output_interval_s: 0.5 };
  // Stiffness from the vessel's mass and added mass at the natural period; damping ratio zeta (light:
  // the frame's RAOs leave the mooring out, and at wave frequencies a light one changes nothing).
  const probe = prepareScenario(s, { hydro });
  if (!probe.ok) throw new Error(JSON.stringify(probe.issues));
  const mooring = softMooringFor(probe.value.built.simulation.model.M, periodS, yawPeriodS, zeta), { k, c } = mooring;
  const p = prepareScenario(s, { hydro, adaptForceModels: (models) => { models.push(mooring); } });
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const sim = p.value.built.simulation;
  const ch = (name: string) => sim.channels.indexOf(name);
  const xi = ch('x_m'), yi = ch('y_m'), pi = ch('yaw_deg'), ui = ch('u_m_s'), vi = ch('v_m_s'), ri = ch('r_deg_s');
  const DEG = Math.PI / 180;
  let sx = 0, sy = 0, sp = 0, su = 0, sv = 0, sr = 0, n = 0;
  sim.advance(tEnd, (row) => {
    if (row[0] < tEnd - window - 1e-9) return;
    const psi = row[pi] * DEG, cp = Math.cos(psi), sn = Math.sin(psi);
    sx += row[xi]; sy += row[yi]; sp += psi;
    // The damper's share of the mean: the velocities it sees (SoftMooring) have a second-order mean
    // (the body yaw rate r, for one, has a mean of -phi theta_dot where the Euler yaw has none).
    su += cp * row[ui] - sn * row[vi]; sv += sn * row[ui] + cp * row[vi]; sr += row[ri] * DEG;
    n++;
  });
  if (sim.failure) throw new Error(sim.failure.message);
  // The mean load the mooring balances: -(its own mean), spring and damper.
  return { fx: (k[0] * sx + c[0] * su) / n, fy: (k[1] * sy + c[1] * sv) / n, mz: (k[2] * sp + c[2] * sr) / n };
}
