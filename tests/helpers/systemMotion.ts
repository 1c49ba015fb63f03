/**
 * The coupled frame's predicted wave-frequency motion against the time domain's (issue 25 item 1
 * for systems, docs/hydrodynamics.md §4.6): a scenario in a regular sea, every floating body lightly
 * held as in systemDrift.ts, started at the coupled slow state (a system), drift off; the first
 * harmonic of each body's motion (surge and sway in body axes at the slow heading) over whole wave
 * periods of [tEnd - window, tEnd] under a Hann window (the slow motion leaks less), per unit of the
 * sea's first harmonic at the earth origin (wave_elev_m) turned to the body's mean position, against the frame's RAO at the slow heading
 * (the prediction the seakeeping frame removes: surge, sway, yaw).
 */
import { prepareScenario } from '../../src/physics/system/run.ts';
import type { BodySystem } from '../../src/physics/system/bodySystem.ts';
import { FramedWaveLayer } from '../../src/physics/waves/framedLayer.ts';
import { atCoupledEquilibrium, softlyHeld } from './systemDrift.ts';

type Scenario = Record<string, unknown>;
const DEG = Math.PI / 180;
export const MOTION_NAMES = ['x', 'y', 'z', 'roll', 'pitch', 'yaw'] as const;

export interface BodyMotion {
  readonly name: string;
  /** Time domain's first harmonic per unit wave amplitude (re, im), surge .. yaw (m/m, rad/m). */
  readonly td: readonly (readonly [number, number])[];
  /** The frame's prediction (surge, sway, yaw; null for heave, roll, pitch). */
  readonly frame: readonly ((readonly [number, number]) | null)[];
  /** Mean of each motion over the window. */
  readonly mean: readonly number[];
}

/** (td - frame) / frame, re and im (the error of the prediction as a share of it). */
export function predictionError(m: BodyMotion, d: number): [number, number] {
  const p = m.frame[d]!, x = m.td[d], pm = p[0] * p[0] + p[1] * p[1];
  const er = x[0] - p[0], ei = x[1] - p[1];
  return [(er * p[0] + ei * p[1]) / pm, (ei * p[0] - er * p[1]) / pm];
}

export function systemMotion(scenario: Scenario, opts: { tEnd?: number; window?: number } = {}): { bodies: BodyMotion[]; elevation: number } {
  const s0 = JSON.parse(JSON.stringify(scenario)) as Scenario & { sea: { regular: { period_s: number } } };
  s0.hydrodynamics = { ...(s0.hydrodynamics as object | undefined), drift: 'off' };
  const tEnd = opts.tEnd ?? 600, T = s0.sea.regular.period_s, w = 2 * Math.PI / T;
  const window = Math.floor((opts.window ?? 300) / T) * T;
  const lone = (() => { const q = prepareScenario(s0, { hydro: null }); return q.ok && q.value.built.simulation.system === null; })();
  const s = lone ? s0 : atCoupledEquilibrium(s0);
  s.simulation = { ...(s.simulation as object), duration_s: tEnd, output_interval_s: T / 40 };
  const { p, floating } = softlyHeld(s, 200, 100, 0.05);
  const sim = p.value.built.simulation, ch = sim.channels;
  const system = (sim.system ?? { bodies: [{ name: 'vessel', model: sim.model }], coupledFrame: null }) as unknown as BodySystem;
  const eIdx = ch.indexOf(ch.find((c) => c.endsWith('wave_elev_m'))!);
  const names = ['x_m', 'y_m', 'z_m', 'roll_deg', 'pitch_deg', 'yaw_deg'];
  const prefix = (name: string) => (system.bodies.length > 1 && floating.length > 1 ? name.replace(/[^A-Za-z0-9]+/g, '_') + '_' : '');
  const cols = floating.map(({ b }) => names.map((c) => ch.indexOf(prefix(b.name) + c)));
  const slowPsi = floating.map((_, j) => (system.coupledFrame ? system.coupledFrame.poses[6 * j + 5] : 0));
  const acc = floating.map(() => names.map(() => [0, 0]));
  const mean = floating.map(() => names.map(() => 0));
  const e = [0, 0];
  let n = 0;
  sim.advance(tEnd, (row) => {
    if (row[0] < tEnd - window - 1e-9 || row[0] >= tEnd - 1e-9) return;
    const hann = 1 - Math.cos(2 * Math.PI * (row[0] - (tEnd - window)) / window);
    const c = hann * Math.cos(w * row[0]), sn = hann * Math.sin(w * row[0]);
    e[0] += row[eIdx] * c; e[1] -= row[eIdx] * sn;
    floating.forEach((_, j) => {
      const cp = Math.cos(slowPsi[j]), sp = Math.sin(slowPsi[j]);
      const v = cols[j].map((i) => row[i]);
      const q = [cp * v[0] + sp * v[1], -sp * v[0] + cp * v[1], v[2], v[3] * DEG, v[4] * DEG, v[5] * DEG];
      q.forEach((val, d) => { acc[j][d][0] += val * c; acc[j][d][1] -= val * sn; mean[j][d] += val; });
    });
    n++;
  });
  if (sim.failure) throw new Error(sim.failure.message);
  const den = e[0] * e[0] + e[1] * e[1];
  const sea = (floating[0].b.model!.forceModels.find((f): f is FramedWaveLayer => f instanceof FramedWaveLayer)!).sea;
  const bodies = floating.map(({ b }, j) => {
    // The frame's RAO is phased at the body's own (slow) position: the elevation there is the
    // origin's times e^{-i k (x cos psi + y sin psi)} (waves/sea.ts), so X = (H_x / H_eta(0)) e^{+i k ...}.
    const mx = mean[j][0] / n, my = mean[j][1] / n, cp = Math.cos(slowPsi[j]), sp = Math.sin(slowPsi[j]);
    const px = cp * mx - sp * my, py = sp * mx + cp * my;
    const ph = sea.k[0] * (px * sea.cosDir[0] + py * sea.sinDir[0]), cph = Math.cos(ph), sph = Math.sin(ph);
    const layer = b.model!.forceModels.find((f): f is FramedWaveLayer => f instanceof FramedWaveLayer)!;
    const pc = new Float64Array(3), pss = new Float64Array(3);
    (layer as unknown as { updatePrediction(p: number, a: Float64Array, b: Float64Array): void }).updatePrediction(slowPsi[j], pc, pss);
    const a0 = layer.sea.amplitude[0];
    const pr = (m: number): [number, number] => [pc[m] / a0, -pss[m] / a0];
    return {
      name: b.name,
      td: acc[j].map(([ar, ai]) => {
        const xr = (ar * e[0] + ai * e[1]) / den, xi = (ai * e[0] - ar * e[1]) / den;
        return [xr * cph - xi * sph, xr * sph + xi * cph] as const;
      }),
      frame: [pr(0), pr(1), null, null, null, pr(2)],
      mean: mean[j].map((v) => v / n),
    };
  });
  return { bodies, elevation: (Math.hypot(e[0], e[1]) * 2) / n };
}
