/**
 * Live changes as timed events (scenario `events`, src/physics/scenario/live.ts): continuity of
 * the sea cross-fade, the steady state after a blend, initial-state, loading and mooring changes,
 * replay bit for bit whatever the slicing, and the validation of events.
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario, runToCsv } from '../../src/physics/system/run.ts';
import { validate } from '../../src/physics/scenario/sections.ts';
import { MAX_EVENTS } from '../../src/physics/scenario/events.ts';
import { WAVE_CHANNELS, WaveLoadModel } from '../../src/physics/waves/waveLoads.ts';
import { WaveBlend, isWaveLayerModel, layeredElevation, type WaveLayerModel } from '../../src/physics/waves/blend.ts';
import { regularSea, type Sea } from '../../src/physics/waves/sea.ts';
import { BemExcitationModel } from '../../src/physics/hydro/bemExcitation.ts';
import { builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';

/** Both hydrodynamics models: the closed form and the BEM database (with its radiation memory). */
const MODELS = ['closed-form', 'bem'] as const;
type HydroModel = (typeof MODELS)[number];
const hydro = (model: HydroModel): Scenario => ({ hydrodynamics: { model } });

type Scenario = Record<string, unknown>;

function rowsOf(scenario: Scenario, tEnd: number, slices: number[] = []): number[][] {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error(p.issues.map((i) => i.message).join('; '));
  const sim = p.value.built.simulation;
  const out: number[][] = [];
  for (const t of [...slices, tEnd]) sim.advance(t, (r) => { out.push(Array.from(r)); });
  if (sim.failure) throw new Error(sim.failure.message);
  return out;
}

function channelsOf(scenario: Scenario): string[] {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error('invalid');
  return [...p.value.built.simulation.channels];
}

const moored = (extra: Scenario = {}): Scenario => ({
  sea: { type: 'regular', ramp_s: 0, direction_deg: 180, regular: { amplitude_m: 0.5, period_s: 6 }, transition_s: 10 },
  mooring: { enabled: true },
  damping: { roll_damping_ratio: 0.1 },
  simulation: { duration_s: 200 },
  ...extra,
});

/** Half the peak-to-peak of column j over rows with t in [t0, t1]. */
function amplitude(rows: number[][], j: number, t0: number, t1: number): number {
  const v = rows.filter((r) => r[0] >= t0 && r[0] <= t1).map((r) => r[j]);
  return (Math.max(...v) - Math.min(...v)) / 2;
}

describe.each(MODELS)('live sea change (%s): continuity of the cross-fade', (hydroModel) => {
  it('elevation and every wave-load component are continuous at the change and at the end of the blend; only transition 0 steps', () => {
    const vessel = { L: 42, B: 8, T: 3 };
    const db = builtinBargeDatabase(3);
    const waveModel = (sea: Sea): WaveLayerModel => (hydroModel === 'bem' ? new BemExcitationModel(sea, db) : new WaveLoadModel(sea, vessel));
    const oldSea = regularSea({ amplitude_m: 0.5, period_s: 6, direction_deg: 180, ramp_s: 0, depth_m: 40 });
    const newSea = regularSea({ amplitude_m: 1, period_s: 9, direction_deg: 90, ramp_s: 0, depth_m: 40 });
    const x = new Float64Array(12);
    x[6] = 3; x[7] = -2; x[11] = 0.1;
    const te = 23.4, tb = 10;
    const sample = (m: { sampleChannels(o: Float64Array, k: number, t: number, x: Float64Array): void }, t: number) => {
      const out = new Float64Array(WAVE_CHANNELS.length);
      m.sampleChannels(out, 0, t, x);
      return out;
    };
    const make = (duration: number) => new WaveBlend(waveModel(oldSea), waveModel(newSea), te, duration);
    // Load scale per channel: the larger of the two seas' amplitudes over a period.
    const scale = new Float64Array(WAVE_CHANNELS.length);
    for (const m of [waveModel(oldSea), waveModel(newSea)]) {
      for (let t = 0; t < 9; t += 0.05) sample(m, t).forEach((v, j) => { scale[j] = Math.max(scale[j], Math.abs(v)); });
    }
    const jump = (m: WaveBlend, t: number, d: number) => {
      const a = sample(m, t - d), b = sample(m, t + d);
      // (A channel that is zero throughout, the drift load without drift data, has no scale.)
      return Array.from(a, (v, j) => Math.abs(b[j] - v) / (scale[j] > 0 ? scale[j] : 1));
    };
    const blend = make(tb);
    for (const t of [te, te + tb]) {
      for (const r of jump(blend, t, 1e-12)) expect(r).toBeLessThan(1e-9);
    }
    // At the change the blend is the old sea exactly; after it, the new one exactly.
    expect(Array.from(sample(blend, te))).toEqual(Array.from(sample(waveModel(oldSea), te)));
    expect(Array.from(sample(blend, te + tb + 1))).toEqual(Array.from(sample(waveModel(newSea), te + tb + 1)));
    // Half-way through, each channel is the 50/50 mix of the two seas (the blend is in use).
    const mid = te + tb / 2, o = sample(waveModel(oldSea), mid), n = sample(waveModel(newSea), mid);
    sample(blend, mid).forEach((v, j) => expect(Math.abs(v - 0.5 * (o[j] + n[j]))).toBeLessThanOrEqual(1e-12 * Math.max(scale[j], 1e-300)));
    // transition_s = 0: the new sea at once, a step (the one discontinuity allowed).
    const step = jump(make(0), te, 1e-12);
    expect(Math.max(...step)).toBeGreaterThan(1e-2);
  });

  it('in a run, the row at the change equals the run without it (elevation, loads) and the equations of motion do not step', () => {
    const base = moored(hydro(hydroModel));
    const channels = channelsOf(base);
    const te = 20;
    const changed = { ...base, events: [{ t_s: te, set: { 'sea.regular.amplitude_m': 1, 'sea.regular.period_s': 8, 'sea.direction_deg': 90 } }] };
    const a = rowsOf(base, 30), b = rowsOf(changed, 30);
    const k = a.findIndex((r) => r[0] === te);
    // Identical up to the change (the same steps), the motion identical at it.
    expect(b.slice(0, k)).toEqual(a.slice(0, k));
    expect(b[k].slice(0, 13)).toEqual(a[k].slice(0, 13));
    for (const name of WAVE_CHANNELS) {
      const j = channels.indexOf(name);
      const loadScale = Math.max(...a.map((r) => Math.abs(r[j])));
      expect(Math.abs(b[k][j] - a[k][j]), `${name}: ${a[k][j]} vs ${b[k][j]}`).toBeLessThanOrEqual(1e-9 * loadScale);
    }
    // The whole right-hand side (loads, radiation damping, mooring) before and after the swap.
    const p = prepareScenario(changed), p0 = prepareScenario(base);
    if (!p.ok || !p0.ok) throw new Error('invalid');
    const sim = p.value.built.simulation;
    const before = p0.value.built.simulation.model;
    sim.advance(te, () => {});
    expect(sim.model).not.toBe(before);
    expect(sim.time).toBe(te);
    const y = Float64Array.from(sim.integrator.y);
    const f0 = new Float64Array(y.length), f1 = new Float64Array(y.length);
    before.derivative(te, y, f0);
    sim.model.derivative(te, y, f1);
    const accScale = Math.max(...Array.from(f0.subarray(0, 6), Math.abs));
    for (let i = 0; i < y.length; i++) expect(Math.abs(f1[i] - f0[i]), `state ${i}: ${f0[i]} vs ${f1[i]}`).toBeLessThanOrEqual(1e-9 * Math.max(accScale, Math.abs(f0[i])));
  });

  it('the steady state after a blend equals a fresh run of the new sea (RAO amplitude within 1 %)', () => {
    // Free barge, head sea -> beam sea. Its velocities are damped so that nothing slow lingers:
    // C_D linear 2 m/s because with the BEM memory the sway radiation damping vanishes at low
    // frequency and a sway-roll transient would take minutes (roll within 6 % at 170 s at 0.2 m/s).
    const free = (sea: Scenario, events: unknown[] = []): Scenario => ({ ...hydro(hydroModel), sea, damping: { roll_damping_ratio: 0.1, cd_linear_m_s: 2 }, simulation: { duration_s: 200 }, events });
    const oldSea = { type: 'regular', ramp_s: 20, direction_deg: 180, regular: { amplitude_m: 0.5, period_s: 6 }, transition_s: 10 };
    const newSea = { ...oldSea, direction_deg: 90, regular: { amplitude_m: 1, period_s: 8 } };
    const blended = free(oldSea, [{ t_s: 30, set: { 'sea.regular.amplitude_m': 1, 'sea.regular.period_s': 8, 'sea.direction_deg': 90 } }]);
    const channels = channelsOf(blended);
    const a = rowsOf(blended, 200), b = rowsOf(free(newSea), 200);
    for (const name of ['z_m', 'roll_deg']) {
      const j = channels.indexOf(name);
      const ampBlend = amplitude(a, j, 160, 200), ampFresh = amplitude(b, j, 160, 200);
      expect(ampFresh).toBeGreaterThan(0.1);
      expect(Math.abs(ampBlend / ampFresh - 1), name).toBeLessThan(0.01);
    }
  });

  it('the drawn sea (the wave model\'s layers) is the physics sea before, through and after the blend', () => {
    const te = 20, tb = 10;
    const s = moored({ ...hydro(hydroModel), events: [{ t_s: te, set: { 'sea.regular.amplitude_m': 1, 'sea.regular.period_s': 8, 'sea.direction_deg': 90 } }] });
    const p = prepareScenario(s);
    if (!p.ok) throw new Error('invalid');
    const sim = p.value.built.simulation;
    const je = sim.channels.indexOf('wave_elev_m');
    const checks: [number, number][] = [];
    const onRow = (r: Float64Array) => {
      const wave = sim.model.forceModels.find((m) => m.id === 'wave');
      if (!wave || !isWaveLayerModel(wave)) throw new Error('no wave layers');
      checks.push([r[je], layeredElevation(wave.seaLayers(), 0, 0, r[0])]);
    };
    sim.advance(te + tb / 2, onRow);
    expect(sim.model.forceModels.find((m) => m.id === 'wave')).toBeInstanceOf(WaveBlend);
    sim.advance(te + 2 * tb, onRow);
    expect(checks.length).toBeGreaterThan(100);
    for (const [channel, drawn] of checks) expect(Math.abs(drawn - channel)).toBeLessThanOrEqual(1e-12);
  });

  it('a calm run has the wave columns (zero), so the sea can be switched on live', () => {
    const calm = { ...hydro(hydroModel), sea: { type: 'none' }, simulation: { duration_s: 60 } };
    const on = { ...calm, events: [{ t_s: 5, set: { 'sea.type': 'regular', 'sea.regular.amplitude_m': 0.5, 'sea.regular.period_s': 6, 'sea.direction_deg': 90 } }] };
    const channels = channelsOf(calm);
    const je = channels.indexOf('wave_elev_m'), jr = channels.indexOf('roll_deg');
    expect(je).toBeGreaterThan(0);
    const rows = rowsOf(on, 40);
    expect(rows.filter((r) => r[0] <= 5).every((r) => r[je] === 0 && r[jr] === 0)).toBe(true);
    expect(amplitude(rows, je, 30, 40)).toBeGreaterThan(0.49);
    expect(amplitude(rows, jr, 30, 40)).toBeGreaterThan(0.1);
  });
});

describe('live initial state, loading and mooring', () => {
  it('a pose edit sets that coordinate at the change time and keeps the other coordinates and the velocities', () => {
    const s = moored({ events: [{ t_s: 12, set: { 'initial.roll_deg': 10 } }] });
    const a = rowsOf(moored(), 12), b = rowsOf(s, 30);
    const k = a.length - 1;
    expect(b[k][0]).toBe(12);
    expect(b[k][4]).toBe(10);
    for (const j of [1, 2, 3, 5, 6, 7, 8, 9, 10, 11, 12]) expect(b[k][j]).toBe(a[k][j]);
    // Then the roll decays (10 % of critical damping added in this scenario).
    expect(Math.max(...b.filter((r) => r[0] > 25).map((r) => Math.abs(r[4])))).toBeLessThan(5);
  });

  it.each(['bem', 'closed-form'])('%s: a loading change re-derives the particulars without moving the hull: the keel stays put, then the barge settles deeper', (model) => {
    const calm = { hydrodynamics: { model }, sea: { type: 'none' }, simulation: { duration_s: 120 }, damping: { roll_damping_ratio: 0.1 } };
    const s = { ...calm, events: [{ t_s: 5, set: { 'vessel.fullness': 0.6 } }] };
    const p0 = prepareScenario(calm), p1 = prepareScenario({ ...calm, vessel: { fullness: 0.6 } });
    if (!p0.ok || !p1.ok) throw new Error('invalid');
    const T0 = p0.value.built.particulars.draft, T1 = p1.value.built.particulars.draft;
    expect(T1).toBeGreaterThan(T0 + 0.1);
    const rows = rowsOf(s, 120);
    const k = rows.findIndex((r) => r[0] === 5);
    // Keel depth below the calm surface = T + z (z down): the same just before and at the change.
    expect(T1 + rows[k][3]).toBeCloseTo(T0 + rows[k - 1][3], 9);
    expect(rows[k][3]).toBeLessThan(-0.1);
    // It sinks to its new equilibrium through the physics: heaves about z = 0 at the new draft
    // (lightly damped in calm water: the mean over the last 30 s).
    const late = rows.filter((r) => r[0] >= 90).map((r) => r[3]);
    expect(Math.abs(late.reduce((x, y) => x + y, 0) / late.length)).toBeLessThan(0.05 * (T1 - T0));
  });

  it('a mooring change moves the anchors and the lines re-solve; a parted line can be reconnected', () => {
    const weak = moored({ mooring: { enabled: true, breaking_load_kN: 120 }, sea: { type: 'regular', ramp_s: 0, direction_deg: 0, regular: { amplitude_m: 1.5, period_s: 9 } } });
    const channels = channelsOf(weak);
    const statusCols = channels.flatMap((c, j) => (/_status$/.test(c) ? [j] : []));
    const rows = rowsOf(weak, 60);
    const partedRow = rows.find((r) => statusCols.some((j) => r[j] === 2));
    expect(partedRow).toBeDefined();
    const tPart = Math.ceil(partedRow![0]) + 1;
    const again = { ...weak, events: [{ t_s: tPart, set: { 'mooring.breaking_load_kN': 2000, 'mooring.radial_distance_m': 190 } }, { t_s: tPart + 1, set: { 'mooring.reconnect_lines': true } }] };
    const r2 = rowsOf(again, tPart + 10);
    const at = (t: number) => r2.find((r) => r[0] === t)!;
    // Still parted after the anchors moved (a change keeps the lines' state), reconnected after the action.
    expect(statusCols.some((j) => at(tPart)[j] === 2)).toBe(true);
    expect(statusCols.every((j) => at(tPart + 1)[j] !== 2)).toBe(true);
    const tension = channels.indexOf('bow_starboard_tension_kN');
    expect(r2.slice(-20).every((r) => Number.isFinite(r[tension]) && r[tension] > 0)).toBe(true);
  });
});

describe.each(MODELS)('event replay is bit for bit (%s)', (hydroModel) => {
  const scenario = moored({
    ...hydro(hydroModel),
    simulation: { duration_s: 40 },
    events: [
      { t_s: 4, set: { 'sea.regular.amplitude_m': 1 } },
      { t_s: 7.5, set: { 'initial.roll_deg': 6, 'damping.b44_N_m_s': 5e6 } },
      // With the built-in database a new draft is a new fit of the same structure (memory carried over).
      { t_s: 11, set: { 'vessel.fullness': 0.6, 'sea.direction_deg': 120 } },
      { t_s: 11, set: { 'mooring.radial_distance_m': 205 } },
    ],
  });

  it('the same CSV on every run, and the same rows for several slicings', () => {
    const csv = () => { let t = ''; const p = prepareScenario(scenario); if (!p.ok) throw new Error('x'); runToCsv(p.value, 'test', (c) => { t += c; }, 20); return t; };
    const first = csv();
    expect(first).toContain('live.change');
    expect(csv()).toBe(first);
    const whole = rowsOf(scenario, 20);
    for (const slice of [0.013, 0.05, 0.37, 1.7]) {
      const cuts: number[] = [];
      for (let t = slice; t < 20; t += slice) cuts.push(t);
      expect(rowsOf(scenario, 20, cuts), `slice ${slice}`).toEqual(whole);
    }
  });
});

describe('events are validated like every field', () => {
  const issuesOf = (events: unknown, extra: Scenario = {}) => {
    const v = validate({ simulation: { duration_s: 60 }, ...extra, events });
    return v.ok ? [] : v.issues;
  };

  it('accepts a valid list and refuses bad times, order, paths and values, naming the event, path, value and range', () => {
    expect(issuesOf([{ t_s: 0, set: { 'initial.roll_deg': 5 } }, { t_s: 60, set: { 'sea.regular.amplitude_m': 1 } }])).toEqual([]);
    const late = issuesOf([{ t_s: 61, set: { 'initial.roll_deg': 5 } }]);
    expect(late[0].path).toBe('events[0].t_s');
    expect(late[0].message).toMatch(/events\[0\]\.t_s = 61 must be a time in \[0, 60\] s/);
    expect(issuesOf([{ t_s: -1, set: { 'initial.roll_deg': 5 } }])[0].message).toMatch(/\[0, 60\]/);
    const order = issuesOf([{ t_s: 10, set: { 'initial.roll_deg': 5 } }, { t_s: 5, set: { 'initial.roll_deg': 1 } }]);
    expect(order[0].message).toMatch(/events\[1\]\.t_s = 5 s comes before events\[0\]\.t_s = 10 s/);
    const reset = issuesOf([{ t_s: 1, set: { 'solver.rtol': 1e-7 } }]);
    expect(reset[0].path).toBe('events[0].set.solver.rtol');
    expect(reset[0].message).toMatch(/cannot change during a run \(the integrator settings are fixed/);
    expect(issuesOf([{ t_s: 1, set: { 'vessel.colour': 1 } }])[0].message).toMatch(/events\[0\] at t_s = 1: unknown field 'vessel.colour'/);
    const value = issuesOf([{ t_s: 2, set: { 'sea.regular.amplitude_m': 20 } }]);
    expect(value[0].path).toBe('events[0].set.sea.regular.amplitude_m');
    expect(value[0].message).toBe('events[0] at t_s = 2: sea.regular.amplitude_m = 20 m is outside the valid range [0, 10] m');
    expect(issuesOf([{ t_s: 2, set: {} }])[0].message).toMatch(/'set' must be an object of one or more/);
    expect(issuesOf({ t_s: 2 })[0].message).toMatch(/events must be an array/);
    expect(issuesOf([{ t_s: 2, set: { 'mooring.reconnect_lines': false } }])[0].message).toMatch(/must be true/);
    // Cross-checks after the change (period and wavelength both given).
    const both = issuesOf([{ t_s: 2, set: { 'sea.regular.wavelength_m': 80 } }], { sea: { type: 'regular', regular: { period_s: 6 } } });
    expect(both[0].message).toMatch(/events\[0\] at t_s = 2: after this change, .*not both/);
    // What only a build finds (the draft against the water depth) is refused too.
    const shallow = issuesOf([{ t_s: 3, set: { 'environment.water_depth_m': 2.5 } }]);
    expect(shallow[0].message).toMatch(/events\[0\] at t_s = 3: after this change, environment.water_depth_m = 2.5 m must exceed the draft/);
  });

  it('has a size limit', () => {
    const many = Array.from({ length: MAX_EVENTS + 1 }, (_, i) => ({ t_s: i * 1e-3, set: { 'damping.b44_N_m_s': 1e6 } }));
    expect(issuesOf(many)[0].message).toMatch(new RegExp(`more than the limit of ${MAX_EVENTS}`));
  });
});
