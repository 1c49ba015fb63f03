/**
 * Issue 26, item 6: live sea changes keep at most MAX_SEA_LAYERS seas alive (a change while that
 * many are cross-fading folds into the newest unfinished one, on its schedule, said in an
 * event), and the work estimate counts the layers and the events. The frozen link's scenario
 * (115 Hs changes within 6 s, transition 600 s) stacked 116 layers.
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { MAX_SEA_LAYERS, WaveBlend, isWaveLayerModel, layerCount } from '../../src/physics/waves/blend.ts';
import { estimateWork } from '../../src/physics/scenario/limits.ts';
import { validate, workShapeOf } from '../../src/physics/scenario/sections.ts';

function frozen(components: number, changes = 115, model = 'bem') {
  return {
    hydrodynamics: { model },
    sea: { type: 'jonswap', direction_deg: 180, ramp_s: 1, transition_s: 600, irregular: { hs_m: 2, tp_s: 8, gamma: 3.3, components, seed: 1 } },
    simulation: { duration_s: 600 },
    events: Array.from({ length: changes }, (_, k) => ({ t_s: Math.round(((k + 1) * 6 * 1000) / (changes + 1)) / 1000, set: { 'sea.irregular.hs_m': Math.round((2 + 0.02 * (k % 40)) * 100) / 100 } })),
  };
}

describe('bounded live sea layers', () => {
  it('40 changes within a 600 s cross-fade keep 3 seas alive, the folds said in events; the load stays finite', () => {
    const p = prepareScenario(frozen(50, 40, 'closed-form'));
    if (!p.ok) throw new Error('invalid');
    const sim = p.value.built.simulation;
    let maxLayers = 1;
    const rows: number[] = [];
    for (let t = 0.5; t <= 7; t += 0.5) {
      sim.advance(t, (row) => rows.push(row[3]));
      const m = sim.model.forceModels.find(isWaveLayerModel)!;
      maxLayers = Math.max(maxLayers, layerCount(m), m.seaLayers().length);
    }
    expect(sim.failure).toBeNull();
    expect(maxLayers).toBe(MAX_SEA_LAYERS);
    const folds = sim.events.filter((e) => e.code === 'sea.folded');
    expect(folds.length).toBe(40 - (MAX_SEA_LAYERS - 1));
    expect(folds[0].message).toMatch(/^3 seas were alive \(unfinished cross-fades\): the new sea replaced the newest, which had faded in to [\d.e-]+ %, on its schedule/);
    for (const z of rows) expect(Number.isFinite(z)).toBe(true);
  });

  it('a change after the cross-fades finished starts a plain blend again (no fold)', () => {
    const s = { ...frozen(20, 0), sea: { ...frozen(20, 0).sea, transition_s: 1 }, events: [
      { t_s: 1, set: { 'sea.irregular.hs_m': 2.5 } }, { t_s: 1.2, set: { 'sea.irregular.hs_m': 2.6 } }, { t_s: 1.4, set: { 'sea.irregular.hs_m': 2.7 } },
      { t_s: 5, set: { 'sea.irregular.hs_m': 1.5 } },
    ] };
    const p = prepareScenario(s);
    if (!p.ok) throw new Error('invalid');
    const sim = p.value.built.simulation;
    sim.advance(1.5, () => undefined);
    expect(sim.events.filter((e) => e.code === 'sea.folded')).toHaveLength(1);
    sim.advance(5.5, () => undefined);
    const m = sim.model.forceModels.find(isWaveLayerModel)!;
    expect(m).toBeInstanceOf(WaveBlend);
    expect(layerCount(m)).toBe(2);
    expect(sim.events.filter((e) => e.code === 'sea.folded')).toHaveLength(1);
  });

  it('the work estimate counts the seas alive and the events; validation names them', () => {
    const v = validate(frozen(2000, 4));
    if (!v.ok) throw new Error(JSON.stringify(v.issues));
    const shape = workShapeOf(v.scenario.values, v.scenario.freeform);
    expect(shape.seaLayers).toBe(MAX_SEA_LAYERS);
    expect(shape.events).toBe(4);
    const layered = estimateWork(shape), single = estimateWork({ ...shape, seaLayers: 1, events: 0 });
    expect(layered.wallPerSimSecond).toBeGreaterThan(2.5 * single.wallPerSimSecond);
    expect(layered.eventsWall_s).toBeGreaterThan(0.1);
    expect(estimateWork({ ...shape, events: 115 }).eventsWall_s).toBeGreaterThan(5);
    // Beyond the per-second limit only because of the layers: refused, naming them.
    const heavy = { ...frozen(2000, 4), solver: { max_step_s: 0.0005 } };
    const r = validate(heavy);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.issues.map((i) => i.message).join('\n')).toMatch(/2000 wave components in up to 3 seas alive at once \(timed sea changes cross-fading\) would cost about \d+ s of wall time per simulated second/);
    expect(validate({ ...heavy, events: [] }).ok).toBe(true);
  });
});


describe('bounded work per advance call and timed changes', () => {
  it('advance(t, onRow, 1) again and again gives the rows of one call, changes and folds included (a row is a unit of work too)', () => {
    const s = { ...frozen(30, 6, 'closed-form'), simulation: { duration_s: 600, output_interval_s: 0.01 } };
    const whole = prepareScenario(s), sliced = prepareScenario(s);
    if (!whole.ok || !sliced.ok) throw new Error('invalid');
    const a: number[][] = [], b: number[][] = [];
    whole.value.built.simulation.advance(8, (r) => a.push(Array.from(r)));
    const sim = sliced.value.built.simulation;
    for (let k = 0; k < 1_000_000 && !sim.reached(8); k++) sim.advance(8, (r) => b.push(Array.from(r)), 1);
    expect(b.length).toBe(a.length);
    expect(b).toEqual(a);
    expect(sim.events.map((e) => e.code)).toEqual(whole.value.built.simulation.events.map((e) => e.code));
  });
});
