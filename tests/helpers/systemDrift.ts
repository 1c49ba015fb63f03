/**
 * The mean horizontal load the first-order model leaves on a SYSTEM of bodies (issue 25 item 1,
 * docs/hydrodynamics.md §4.6): every floating body held by a light spring and damper about its
 * start pose (tests/helpers/softMooring.ts's, 200 s in surge and sway, 100 s in yaw, 5 %), the
 * system started at the calm equilibrium its coupled frame was linearised at (so that only the
 * sea's ramp starts it), and the mean over a window of the load the world exerts on the system
 * (the soft springs, and the connections to the world or to a fixed body such as a quay), its
 * calm value at t = 0 taken off: F_x, F_y (NED) and the yaw moment about the NED origin. Loads
 * between two floating bodies are internal and cancel. With the drift model off that is the
 * spurious mean the model leaves; with it on, the physical drift (plus that). A lone body (no
 * system: wave-mooring) is held by its soft spring and its catenary lines (a force model, whose
 * load is taken from a copy of its MooringSystem at each row's pose, so the run's warm starts are
 * never touched); it starts where the scenario starts it (its static equilibrium).
 */
import { prepareScenario } from '../../src/physics/system/run.ts';
import type { BodySystem } from '../../src/physics/system/bodySystem.ts';
import { SoftMooring, softMooringFor } from './softMooring.ts';
import { MooringSystem } from '../../src/physics/mooring/system.ts';
import { rotationZyx } from '../../src/physics/body/kinematics.ts';

type Scenario = Record<string, unknown>;
const DEG = Math.PI / 180;

function deepCopy<T>(v: T): T { return JSON.parse(JSON.stringify(v)) as T; }

/** The scenario with every floating body's initial pose moved to the coupled frame's slow state. */
export function atCoupledEquilibrium(scenario: Scenario): Scenario {
  const s = deepCopy(scenario);
  const probe = prepareScenario(s, { hydro: null });
  if (!probe.ok) throw new Error(JSON.stringify(probe.issues));
  const system = probe.value.built.simulation.system as BodySystem | null;
  const rep = system?.coupledFrame;
  if (!system || !rep) return s;
  const x0 = system.initialState();
  rep.bodies.forEach((k, a) => {
    const o = system.offsets[k] + 6;
    const target = s.bodies === undefined ? s : (s.bodies as Scenario[])[k];
    const init = { ...((target.initial as Scenario | undefined) ?? {}) } as Record<string, number>;
    const names = ['x_m', 'y_m', 'z_m', 'roll_deg', 'pitch_deg', 'yaw_deg'];
    names.forEach((nm, i) => {
      const d = rep.poses[6 * a + i] - x0[o + i];
      init[nm] = (init[nm] ?? 0) + (i < 3 ? d : d / DEG);
    });
    target.initial = init;
  });
  return s;
}

export interface SystemMeanLoad { fx: number; fy: number; mz: number }

/**
 * The scenario prepared with a soft hold (softMooringFor) on every floating body about its start
 * pose; a lone body (no system) is itself, at offset 0. The holds in the order of `floating`.
 */
export function softlyHeld(s: Scenario, periodS: number, yawPeriodS: number, zeta: number) {
  const probe = prepareScenario(s, { hydro: null });
  if (!probe.ok) throw new Error(JSON.stringify(probe.issues));
  const psim = probe.value.built.simulation;
  const probeSystem = (psim.system ?? { bodies: [{ name: 'vessel', model: psim.model }], offsets: [0], initialState: () => Float64Array.from(psim.integrator.y) }) as unknown as BodySystem;
  const x0 = probeSystem.initialState();
  const floating = probeSystem.bodies.map((b, k) => ({ b, k })).filter((e) => e.b.model !== null);
  const moorings: SoftMooring[] = [];
  let next = 0;
  const p = prepareScenario(s, {
    hydro: null,
    adaptForceModels: (models) => {
      // (A body with dynamic lines is built twice, its catenary stand-in first: the last one made is the run's.)
      const j = floating.length === 1 ? 0 : next++;
      const { b, k } = floating[j];
      const o = probeSystem.offsets[k];
      const m = softMooringFor(b.model!.M, periodS, yawPeriodS, zeta, [x0[o + 6], x0[o + 7], x0[o + 11]]);
      moorings[j] = m;
      models.push(m);
    },
  });
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  return { p, floating, moorings };
}

/** The mean external load on the system over [tEnd - window, tEnd] less its value at t = 0 (above). */
export function systemMeanLoad(scenario: Scenario, opts: { tEnd?: number; window?: number; periodS?: number; yawPeriodS?: number; zeta?: number } = {}): SystemMeanLoad {
  const tEnd = opts.tEnd ?? 1200, window = opts.window ?? 600, periodS = opts.periodS ?? 200, yawPeriodS = opts.yawPeriodS ?? 100, zeta = opts.zeta ?? 0.05;
  const s = deepCopy(scenario);
  s.simulation = { ...(s.simulation as object), duration_s: tEnd, output_interval_s: 0.5 };
  const { p, floating, moorings } = softlyHeld(s, periodS, yawPeriodS, zeta);
  const sim = p.value.built.simulation;
  const system = sim.system as BodySystem | null;
  const kin = system?.kinematics;
  const catenary = system ? null : sim.model.forceModels.find((f): f is MooringSystem => f instanceof MooringSystem) ?? null;
  const lines = catenary ? new MooringSystem({ lines: Array.from({ length: catenary.lineCount }, (_, k) => catenary.lineDef(k)), allowParting: false }) : null;
  const pose = new Float64Array(6), tb = new Float64Array(6), Rl = new Float64Array(9);
  const ch = sim.channels;
  const cols = floating.map(({ b }) => {
    const pre = system && system.bodies.length > 1 && floating.length > 1 ? b.name.replace(/[^A-Za-z0-9]+/g, '_') + '_' : '';
    return ['x_m', 'y_m', 'yaw_deg', 'u_m_s', 'v_m_s', 'r_deg_s', 'z_m', 'roll_deg', 'pitch_deg'].map((c) => ch.indexOf(pre + c));
  });
  if (cols.some((c) => c.some((i) => i < 0))) throw new Error(`channels not found: ${JSON.stringify(cols)}`);
  const f = new Float64Array(3);
  const external = (row: Float64Array, out: number[]): void => {
    out[0] = out[1] = out[2] = 0;
    floating.forEach(({ k }, j) => {
      const c = cols[j];
      const x = row[c[0]], y = row[c[1]], psi = row[c[2]] * DEG;
      moorings[j].loadAt(x, y, psi, row[c[3]], row[c[4]], row[c[5]] * DEG, f);
      if (!kin) {
        out[0] += f[0]; out[1] += f[1]; out[2] += f[2] + x * f[1] - y * f[0];
        if (!lines) return;
        // The lone body's catenary lines: body-frame load about CO to NED, the moment about the origin.
        pose[0] = x; pose[1] = y; pose[2] = row[c[6]]; pose[3] = row[c[7]] * DEG; pose[4] = row[c[8]] * DEG; pose[5] = psi;
        lines.loadsAtPose(pose, tb);
        rotationZyx(Rl, pose[3], pose[4], pose[5]);
        const Fx = Rl[0] * tb[0] + Rl[1] * tb[1] + Rl[2] * tb[2];
        const Fy = Rl[3] * tb[0] + Rl[4] * tb[1] + Rl[5] * tb[2];
        const Mz = Rl[6] * tb[3] + Rl[7] * tb[4] + Rl[8] * tb[5];
        out[0] += Fx; out[1] += Fy; out[2] += Mz + x * Fy - y * Fx;
        return;
      }
      // The connections' load on body k (body frame, about its origin) to NED, its moment about the origin.
      const R = kin.R, r = 9 * k, l = kin.load, o = 6 * k;
      const Fx = R[r] * l[o] + R[r + 1] * l[o + 1] + R[r + 2] * l[o + 2];
      const Fy = R[r + 3] * l[o] + R[r + 4] * l[o + 1] + R[r + 5] * l[o + 2];
      const Mz = R[r + 6] * l[o + 3] + R[r + 7] * l[o + 4] + R[r + 8] * l[o + 5];
      const ex = kin.eta[o], ey = kin.eta[o + 1];
      out[0] += f[0] + Fx; out[1] += f[1] + Fy;
      out[2] += f[2] + ex * f[1] - ey * f[0] + Mz + ex * Fy - ey * Fx;
    });
  };
  const now = [0, 0, 0], start = [0, 0, 0], sum = [0, 0, 0];
  let n = 0, first = true;
  sim.advance(tEnd, (row) => {
    if (first) { external(row, start); first = false; }
    if (row[0] < tEnd - window - 1e-9) return;
    external(row, now);
    for (let i = 0; i < 3; i++) sum[i] += now[i];
    n++;
  });
  if (sim.failure) throw new Error(sim.failure.message);
  return { fx: sum[0] / n - start[0], fy: sum[1] / n - start[1], mz: sum[2] / n - start[2] };
}

/**
 * The drift-off residual and the physical drift of a system's sea (the scenario's own, drift
 * field ignored): both runs and a calm one started at the calm coupled equilibrium, each less the
 * calm run's mean over the same window (any slow transient of the start and the connections'
 * static load cancel). `scenarios` (optional) receives the three scenarios run.
 */
export function systemDriftResidual(scenario: Scenario, opts: { tEnd?: number; window?: number } = {}, scenarios?: Record<string, Scenario>): { on: SystemMeanLoad; off: SystemMeanLoad } {
  const calm = atCoupledEquilibrium({ ...scenario, hydrodynamics: { ...(scenario.hydrodynamics as object | undefined), drift: 'off' } });
  const runs: Record<string, Scenario> = {
    calm: { ...calm, sea: { type: 'none' } },
    mean: { ...calm, hydrodynamics: { ...(calm.hydrodynamics as object), drift: 'mean' } },
    off: calm,
  };
  if (scenarios) Object.assign(scenarios, runs);
  return systemDriftResidualOf(runs, opts);
}

/** systemDriftResidual from the three scenarios as given (calm, mean, off). */
export function systemDriftResidualOf(runs: Record<string, Scenario>, opts: { tEnd?: number; window?: number } = {}): { on: SystemMeanLoad; off: SystemMeanLoad } {
  const still = systemMeanLoad(runs.calm, opts);
  const minus = (a: SystemMeanLoad): SystemMeanLoad => ({ fx: a.fx - still.fx, fy: a.fy - still.fy, mz: a.mz - still.mz });
  return { on: minus(systemMeanLoad(runs.mean, opts)), off: minus(systemMeanLoad(runs.off, opts)) };
}
