/**
 * The wave channels of output rows (RowPhases, used by both load models' sampleChannelsAt): the
 * loads from the time phasors of the row form and a position anchored on a cell grid, against the
 * right-hand side's direct form (a sine and a cosine of each rounded phase). They may differ by
 * rounding only: the bound is 1e-12 of the largest force (moment) of the run (measured: 5e-14 to
 * 1.3e-13, the regular wave's one component the largest), the direct form's own rounding of
 * omega t being ~1e-13 rad at 600 s.
 */
import { describe, expect, it } from 'vitest';
import { WaveLoadModel } from '../../src/physics/waves/waveLoads.ts';
import { BemExcitationModel } from '../../src/physics/hydro/bemExcitation.ts';
import { builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';
import { irregularSea, regularSea, type Sea } from '../../src/physics/waves/sea.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import type { ForceModel } from '../../src/physics/body/forceModel.ts';
import { FramedWaveLayer, WAVE_CHANNELS } from '../../src/physics/waves/framedLayer.ts';

const VESSEL = { L: 42, B: 8, T: 3 };
const jonswap = (spreading_n = 0) => irregularSea({ spectrum: 'jonswap', hs_m: 2, tp_s: 8, gamma: 3.3, direction_deg: 150, components: 200, seed: 1, depth_m: 40, ramp_s: 30, spreading_n });
const models = (sea: Sea): [string, ForceModel][] => [
  ['closed-form', new WaveLoadModel(sea, VESSEL)],
  ['bem', new BemExcitationModel(sea, builtinBargeDatabase(3))],
];

/** The direct loads (seakeeping frame: roll and pitch zero, so the body rotation is the identity). */
/** The right-hand side's first-order loads in the seakeeping frame (the rows' frame) at (t, x). */
function direct(m: ForceModel, t: number, x: Float64Array): Float64Array {
  const tau = new Float64Array(6);
  (m as FramedWaveLayer).computeLoads(tau, t, x);
  return tau;
}

function row(m: ForceModel, t: number, x: Float64Array): Float64Array {
  const out = new Float64Array(WAVE_CHANNELS.length);
  m.sampleChannelsAt!(out, 0, Float64Array.of(t), x);
  return out;
}

/** Worst difference of the loads, over the run's largest force (DOFs 0-2) and moment (3-5). */
function worstRelative(rowLoads: Float64Array[], directLoads: Float64Array[]): number {
  let fMax = 0, mMax = 0;
  for (const d of directLoads) for (let j = 0; j < 6; j++) {
    if (j < 3) fMax = Math.max(fMax, Math.abs(d[j])); else mMax = Math.max(mMax, Math.abs(d[j]));
  }
  let worst = 0;
  rowLoads.forEach((r, i) => {
    for (let j = 0; j < 6; j++) worst = Math.max(worst, Math.abs(r[1 + j] - directLoads[i][j]) / (j < 3 ? fMax : mMax));
  });
  return worst;
}

/** A state at (x, y) with heading psi (rad). */
function state(x: number, y: number, psi: number): Float64Array {
  const s = new Float64Array(12);
  s[6] = x; s[7] = y; s[11] = psi;
  return s;
}

describe('the wave channels of output rows (RowPhases)', () => {
  it('a preset run, 600 s on the default grid, both models: within 1e-12 of the direct loads; the elevation is the row form\'s, bit for bit', () => {
    for (const model of ['bem', 'closed-form']) {
      const p = prepareScenario({ ...presetScenario('jonswap'), hydrodynamics: { model } });
      if (!p.ok) throw new Error('invalid');
      const sim = p.value.built.simulation;
      const wave = sim.model.forceModels.find((f) => f.id === 'wave')!;
      const seen: { t: number; x: Float64Array }[] = [];
      const sample = wave.sampleChannelsAt!.bind(wave);
      wave.sampleChannelsAt = (out, o, time, x) => { seen.push({ t: time[0], x: x.slice() }); sample(out, o, time, x); };
      const rows: Float64Array[] = [];
      const c = sim.channels.indexOf('wave_elev_m');
      sim.advance(600, (r) => { rows.push(r.slice(c, c + 7)); });
      wave.sampleChannelsAt = sample;
      expect(rows.length).toBe(12001);
      const sea = (wave as WaveLoadModel).sea;
      const elevation = new Float64Array(2);
      const directLoads = seen.map((s) => direct(wave, s.t, s.x));
      rows.forEach((r, i) => {
        sea.originElevationInto(elevation, 0, Float64Array.of(seen[i].t));
        expect(Object.is(r[0], elevation[1])).toBe(true);
      });
      const worst = worstRelative(rows, directLoads);
      expect(worst, model).toBeLessThan(1e-12);
      expect(worst, model).toBeGreaterThan(0); // the row form is in use
    }
  });

  it('any position, heading and sea (spread, regular, far from the origin, moving fast): within 1e-12 of the direct loads', () => {
    const seas: [string, Sea][] = [
      ['long-crested', jonswap()],
      ['spread cos^4', jonswap(4)],
      ['regular', regularSea({ amplitude_m: 1.5, period_s: 7, direction_deg: 200, phase_deg: 40, depth_m: Infinity, ramp_s: 10 })],
    ];
    for (const [seaName, sea] of seas) for (const [name, m] of models(sea)) {
      m.setOutputGrid?.(0, 0.05);
      const rowLoads: Float64Array[] = [], directLoads: Float64Array[] = [];
      for (let k = 1; k <= 4000; k++) {
        const t = Math.round(k * 0.05 * 3 * 1e9) / 1e9; // every third row of a 600 s run
        const far = k % 3 === 0 ? 1234.5 : 0;
        // slow drift, a fast excursion (no phase filter), and a heading that changes
        const x = state(far + 2 * Math.sin(t / 50) + (k % 2) * 0.8 * Math.sin(1.1 * t), -far / 3 + Math.cos(t / 70), 0.3 * Math.sin(t / 90));
        rowLoads.push(row(m, t, x));
        directLoads.push(direct(m, t, x));
      }
      expect(worstRelative(rowLoads, directLoads), `${seaName}, ${name}`).toBeLessThan(1e-12);
    }
  });

  it('is a function of (t, x) alone: another order, other rows in between, another output grid give the same bits', () => {
    const times = Array.from({ length: 200 }, (_, k) => Math.round(k * 0.35 * 1e9) / 1e9);
    const xs = times.map((t) => state(3 * Math.sin(t / 20), 0.5 * t / 70, 0.01 * Math.sin(t / 30)));
    for (const [name] of models(jonswap())) {
      const pick = (ms: [string, ForceModel][]) => ms.find((e) => e[0] === name)![1];
      const a = pick(models(jonswap())), b = pick(models(jonswap())), c = pick(models(jonswap()));
      a.setOutputGrid?.(0, 0.05); b.setOutputGrid?.(0, 0.35); c.setOutputGrid?.(0, 1 / 120); // c: no lag table
      const inOrder = times.map((t, i) => Array.from(row(a, t, xs[i])));
      const order = times.map((_, i) => i).sort((p, q) => ((p * 7919) % 200) - ((q * 7919) % 200));
      const shuffled: number[][] = [];
      for (const i of order) { row(b, times[i] + 0.0123, state(40, -20, 0.2)); shuffled[i] = Array.from(row(b, times[i], xs[i])); }
      expect(shuffled, name).toEqual(inOrder);
      expect(times.map((t, i) => Array.from(row(c, t, xs[i]))), name).toEqual(inOrder);
    }
  });

  it('zero before the ramp and in calm water; the ramp scales the loads', () => {
    for (const [name, m] of models(jonswap())) {
      expect(Array.from(row(m, 0, state(1, 2, 0))), name).toEqual(new Array(WAVE_CHANNELS.length).fill(0));
      const half = row(m, 15, state(1, 2, 0)), d = direct(m, 15, state(1, 2, 0));
      for (let j = 0; j < 6; j++) expect(Math.abs(half[1 + j] - d[j]), `${name} ${j}`).toBeLessThanOrEqual(1e-12 * Math.max(...Array.from(d, Math.abs)));
    }
  });
});
