/**
 * The lumped-mass line against MoorDyn 2.7.2 (tests/reference/moordyn/line_cases.json, made by
 * scripts/moordyn/references.py): the same line (the wave-mooring preset's), the same
 * prescribed fairlead motions, the fairlead force sampled at the same times.
 */
import { describe, expect, it } from 'vitest';
import { DynamicLine, internalDampingFromRatio } from '../../src/physics/connections/dynamicLine.ts';
import { runForcedLine, type EndPath } from '../../src/physics/connections/forcedLine.ts';
import { staticStart } from '../../src/physics/connections/lineStatics.ts';
import { dopri5StableStep } from '../../src/physics/integrator/dopri5.ts';
import { createCatenaryResult, solveCatenary } from '../../src/physics/mooring/catenary.ts';
import { readReference } from '../helpers/reference.ts';
import { expectRel } from '../helpers/tolerance.ts';

interface Motion { direction_ned: number[]; amplitude_m: number; period_s: number; ramp_s: number }
interface Stats { max: number; min: number; mean: number; std: number }
interface Case {
  id: string; description: string; segments: number; motion: Motion | null; duration_s: number; window_s: [number, number];
  t_s: number[]; fairlead_tension_N: number[]; stats: Stats; catenary_tension_N?: number;
  quasi_static_tension_N?: number[]; quasi_static_stats?: Stats; fine?: { stats: Stats };
}
const ref = readReference<{ line: Record<string, any>; environment: Record<string, number>; cases: Case[] }>('moordyn/line_cases.json'); // eslint-disable-line @typescript-eslint/no-explicit-any
const L = ref.line, E = ref.environment;

function makeLine(segments: number): DynamicLine {
  return new DynamicLine({
    length: L.length_m, segments, massPerLength: L.mass_kg_m, diameter: L.diameter_m, ea: L.ea_N,
    internalDamping: internalDampingFromRatio(L.internal_damping_ratio, L.length_m, segments, L.ea_N, L.mass_kg_m),
    caNormal: L.ca_normal, caTangential: L.ca_tangential, cdNormal: L.cd_normal, cdTangential: L.cd_tangential,
  }, { rho: E.rho_kg_m3, g: E.g_m_s2, depth: E.depth_m, seabedStiffness: E.seabed_stiffness_Pa_m, seabedDamping: E.seabed_damping_Pa_s_m });
}

/** The generator's motion: amplitude ramp 10 s^3 - 15 s^4 + 6 s^5 over ramp_s, times sin(2 pi t / T), along direction_ned. */
function pathOf(m: Motion | null): EndPath {
  const f = L.fairlead_ned_m as number[];
  return (t, p, v) => {
    if (!m) { p[0] = f[0]; p[1] = f[1]; p[2] = f[2]; v.fill(0); return; }
    const s = Math.min(t / m.ramp_s, 1);
    const ramp = s * s * s * (10 - 15 * s + 6 * s * s), dramp = t < m.ramp_s ? (30 * s * s * (1 - s) * (1 - s)) / m.ramp_s : 0;
    const w = (2 * Math.PI) / m.period_s;
    const a = m.amplitude_m * ramp * Math.sin(w * t), da = m.amplitude_m * (dramp * Math.sin(w * t) + ramp * w * Math.cos(w * t));
    for (let i = 0; i < 3; i++) { p[i] = f[i] + a * m.direction_ned[i]; v[i] = da * m.direction_ned[i]; }
  };
}

function statsOver(t: ArrayLike<number>, y: ArrayLike<number>, [t0, t1]: [number, number]): Stats {
  const sel: number[] = [];
  for (let i = 0; i < t.length; i++) if (t[i] >= t0 - 1e-9 && t[i] <= t1 + 1e-9) sel.push(y[i]);
  const mean = sel.reduce((a, b) => a + b, 0) / sel.length;
  const std = Math.sqrt(sel.reduce((a, b) => a + (b - mean) ** 2, 0) / sel.length);
  return { max: Math.max(...sel), min: Math.min(...sel), mean, std };
}

/** Seakeep's elastic catenary (no discretisation, no seabed penalty) at the prescribed fairlead positions. */
function quasiStatic(c: Case): Float64Array {
  const path = pathOf(c.motion), p = new Float64Array(3), v = new Float64Array(3), a = L.anchor_ned_m as number[];
  const w = L.mass_kg_m * E.g_m_s2 * (1 - E.rho_kg_m3 / 7850);
  const res = createCatenaryResult();
  return Float64Array.from(c.t_s, (t) => {
    path(t, p, v);
    solveCatenary(res, Math.hypot(p[0] - a[0], p[1] - a[1]), a[2] - p[2], L.length_m, w, L.ea_N, 0, true);
    return res.tension;
  });
}

const runs = new Map<string, ReturnType<typeof runForcedLine>>();
function run(c: Case) {
  let r = runs.get(c.id);
  if (!r) { r = runForcedLine(makeLine(c.segments), L.anchor_ned_m, pathOf(c.motion), c.t_s); runs.set(c.id, r); }
  return r;
}

describe('dynamic line at rest: MoorDyn 2.7.2 and the elastic catenary', () => {
  for (const c of ref.cases.filter((k) => k.motion === null)) {
    it(`${c.id}: the static start equals MoorDyn's to 1e-5 and the elastic catenary to 1 %, and stays at rest`, () => {
      const r = run(c);
      expect(r.statics.converged).toBe(true);
      const ours = statsOver(r.t, r.tension, c.window_s);
      expectRel(ours.mean, c.stats.mean, 1e-5, 0, 'mean vs MoorDyn');
      expect(ours.max - ours.min, 'tension drift at rest (N)').toBeLessThan(1e-6 * ours.mean);
      const catenary = quasiStatic(c)[0];
      expectRel(ours.mean, catenary, 0.01, 0, 'vs the elastic catenary');
    });
  }
});

describe('dynamic line on prescribed fairlead motions: MoorDyn 2.7.2', () => {
  for (const c of ref.cases.filter((k) => k.motion !== null)) {
    it(`${c.id} (${c.description}): fairlead tension max, min and std within 3 %, dynamic amplification reproduced`, () => {
      const r = run(c);
      const ours = statsOver(r.t, r.tension, c.window_s);
      for (const k of ['max', 'min', 'std'] as const) expectRel(ours[k], c.stats[k], 0.03, 0, k);
      // Dynamic amplification: the tension's standard deviation over the quasi-static one
      // (Seakeep's catenary at the same positions, which MoorPy's confirms).
      const qs = quasiStatic(c);
      const qsStats = statsOver(r.t, qs, c.window_s);
      expectRel(qsStats.std, c.quasi_static_stats!.std, 1e-4, 0, 'quasi-static std vs MoorPy');
      const ampOurs = ours.std / qsStats.std, ampMoorDyn = c.stats.std / qsStats.std;
      expectRel(ampOurs, ampMoorDyn, 0.03, 0, 'dynamic amplification');
      if (c.id.startsWith('fast')) expect(ampOurs).toBeGreaterThan(1.25);
      else expectRel(ampOurs, 1, 0.03, 0, 'slow motion is quasi-static');
    });
  }
});

describe('dynamic line: formulation', () => {
  const line = makeLine(20);
  const zero = new Float64Array(3);
  line.setEnd(0, L.anchor_ned_m, 0, zero, 0);
  line.setEnd(1, L.fairlead_ned_m, 0, zero, 0);
  const statics = staticStart(line);

  it('starts from its static equilibrium: every internal node balanced to 1e-9 of the line weight', () => {
    expect(statics.converged).toBe(true);
    expect(statics.residual).toBeLessThan(1e-9 * L.mass_kg_m * E.g_m_s2 * L.length_m);
  });

  it('a line between two floating points (no seabed contact; slack, taut, unequal heights) starts balanced', () => {
    const cases: [number[], number[], number][] = [[[0, 0, 2], [60, 0, 2], 65], [[0, 0, 2], [60, 0, 5], 62], [[0, 0, 2], [60, 0, 2], 59.9], [[0, 0, 38], [30, 0, 10], 60]];
    for (const [a, b, length] of cases) {
      const hawser = new DynamicLine({ ...makeLine(20).props, length, internalDamping: internalDampingFromRatio(1, length, 20, L.ea_N, L.mass_kg_m) }, makeLine(20).env);
      hawser.setEnd(0, a, 0, zero, 0);
      hawser.setEnd(1, b, 0, zero, 0);
      const r = staticStart(hawser);
      expect(r.converged, `${JSON.stringify(a)} -> ${JSON.stringify(b)}, ${length} m`).toBe(true);
    }
  });

  it('is tension-only: a segment shorter than its length pushes nothing (only the damping acts)', () => {
    const x = new Float64Array(line.stateCount);
    line.setStateFromNodes(x, 0);
    // Move node 10 halfway towards node 9: segment 9 (nodes 9-10) is shorter than its length.
    for (let c = 0; c < 3; c++) x[6 * 9 + c] = 0.5 * (x[6 * 9 + c] + x[6 * 8 + c]);
    line.evaluate(x, 0, null);
    expect(line.segmentLength[9]).toBeLessThan(L.length_m / 20);
    expect(line.segmentTension[9]).toBe(0);
  });

  it('the force on the fairlead is the end node\'s net force: the top segment\'s pull plus the half-segment weight, larger than the top segment tension', () => {
    const x = new Float64Array(line.stateCount);
    line.setStateFromNodes(x, 0);
    line.evaluate(x, 0, null);
    const top = line.segmentTension[19], end = line.endTension(1);
    expect(end).toBeGreaterThan(top);
    // The difference is about the top half-segment's weight (the part above water weighs more).
    const halfSegment = 0.5 * (L.length_m / 20) * L.mass_kg_m * E.g_m_s2;
    expect(end - top).toBeGreaterThan(0.5 * halfSegment);
    expect(end - top).toBeLessThan(1.1 * halfSegment);
  });

  it('stability bound: with error control off, 0.9 of the bound stays at rest for 20 s and 1.15 of it diverges', () => {
    const bound = line.stableStep(dopri5StableStep, 1);
    const times = Array.from({ length: 21 }, (_, i) => i);
    const path = pathOf(null);
    const loose = { atol: 1e6, rtol: 1e6 };
    const stable = runForcedLine(makeLine(20), L.anchor_ned_m, path, times, { ...loose, maxStep: 0.9 * bound });
    expectRel(stable.tension[20], stable.tension[0], 1e-6, 0, 'at rest after 20 s');
    expect(() => {
      const r = runForcedLine(makeLine(20), L.anchor_ned_m, path, times, { ...loose, maxStep: 1.15 * bound });
      if (Math.abs(r.tension[20] / r.tension[0] - 1) < 0.01) throw new Error('still at rest');
    }).toThrow();
  });
});
