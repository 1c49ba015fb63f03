/**
 * A wave record's slow state (twin/slowState.ts): a moored barge's record starts in the middle of
 * its slow drift; the replay in the measured sea at the true values reproduces it only when the
 * run starts from that state, found from the mapped sway over the window.
 */
import { describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { parseRecordText } from '../../src/physics/twin/record.ts';
import { parseMapArgument } from '../../src/physics/twin/channels.ts';
import { measuredSectionFrom } from '../../src/physics/twin/scenario.ts';
import { compareScenario, prepareTwin } from '../../src/physics/twin/twin.ts';
import { calibrate, calibrationSteps, evaluatePoint } from '../../src/physics/twin/calibrate.ts';
import { jitteredTimes, runColumns, sensorCsv } from '../../scripts/twin/synthetic.ts';

const base = presetScenario('wave-mooring')!;
const truth = { vessel: { kg_m: 2.65 }, damping: { ...(base.damping as object), roll_damping_ratio: 0.04 } };
const lead = 100;
const run = runColumns({
  ...base, ...truth, hydrodynamics: { model: 'bem' },
  sea: { type: 'jonswap', direction_deg: 90, ramp_s: 20, irregular: { hs_m: 1.5, tp_s: 7.5, components: 150, seed: 11 } },
  simulation: { output_interval_s: 0.05, start_from_equilibrium: true },
}, lead + 301);
const text = sensorCsv(run, {
  times: jitteredTimes(lead, lead + 300, 0.5, 0, 1), clockOffset: 500, timeName: 't (s)', seed: 3,
  columns: [
    { name: 'eta (m)', source: 'wave_elev_m', factor: 1, decimals: 6 },
    { name: 'heave (m)', source: 'z_m', factor: 1, decimals: 6 },
    { name: 'roll (deg)', source: 'roll_deg', factor: 1, decimals: 5 },
    { name: 'sway (m)', source: 'y_m', factor: 1, decimals: 6 },
  ],
});

function scenarioWith(maps: string[]) {
  const rec = parseRecordText(text, 'sensor.csv');
  if (!rec.ok) throw new Error(rec.message);
  const map = maps.map((m) => { const e = parseMapArgument(m, rec.value.columns); if (!e.ok) throw new Error(e.message); return e.value; });
  const measured = measuredSectionFrom('sensor.csv', rec.value.format, rec.value.columns.map((c) => c.name), rec.value.data, map);
  return { ...base, ...truth, hydrodynamics: { model: 'bem' }, sea: { ...(base.sea as object), direction_deg: 90, ramp_s: 20 }, measured };
}

describe('a wave record of a moored barge: the slow state', () => {
  it('with sway mapped the run starts from the slow state and reproduces roll and heave at the true values; without, the state comes from roll and heave, and a warning says to map sway', () => {
    const maps = ['time=t (s)', 'eta=eta (m)', 'heave=heave (m)', 'roll=roll (deg)'];
    const withSway = compareScenario(scenarioWith([...maps, 'sway=sway (m)']));
    const without = compareScenario(scenarioWith(maps));
    if (!withSway.ok || !without.ok) throw new Error('compare failed');
    const a = withSway.value.comparison, b = without.value.comparison;
    console.log(`slow state ${JSON.stringify(a.initial_from_record)} (without sway ${JSON.stringify(b.initial_from_record)}); roll rel_l2 ${a.metrics.roll.rel_l2} (sway mapped) vs ${b.metrics.roll.rel_l2}; heave ${a.metrics.heave.rel_l2} vs ${b.metrics.heave.rel_l2}; sway ${a.metrics.sway.rel_l2}`);
    expect(Object.keys(a.initial_from_record).sort()).toEqual(['initial.v_m_s', 'initial.y_m']);
    expect(a.metrics.roll.rel_l2!).toBeLessThan(0.005);
    expect(a.metrics.heave.rel_l2!).toBeLessThan(0.005);
    expect(a.warnings.some((w) => w.startsWith('twin.slow_state'))).toBe(false);
    expect(b.warnings.some((w) => w.startsWith('twin.slow_state'))).toBe(true);
    // Without sway the slow state comes from roll and heave (the lines' heel of the drift): the
    // same state within 5 cm and 5 mm/s, roll within 1 % (5.4 % when it started at rest).
    expect(Object.keys(b.initial_from_record).sort()).toEqual(['initial.v_m_s', 'initial.y_m']);
    expect(Math.abs(b.initial_from_record['initial.y_m'] - a.initial_from_record['initial.y_m'])).toBeLessThan(0.05);
    expect(Math.abs(b.initial_from_record['initial.v_m_s'] - a.initial_from_record['initial.v_m_s'])).toBeLessThan(0.005);
    expect(b.metrics.roll.rel_l2!).toBeLessThan(0.01);
  }, 120_000);

  it('the calibration starts from the same state, in every evaluation (its context scenario holds it), and does not fit sway', () => {
    const steps = calibrationSteps(scenarioWith(['time=t (s)', 'eta=eta (m)', 'heave=heave (m)', 'roll=roll (deg)', 'sway=sway (m)']), [{ path: 'vessel.kg_m' }]);
    // First the slow state's runs, one batch (the scenario as given, its initial sway and sway rate: 3 runs, answered as runs).
    const slowBatch = steps.next([]);
    if (slowBatch.done) throw new Error('no slow-state batch');
    expect(slowBatch.value.purpose).toBe('slow-state');
    expect(slowBatch.value.context.answer).toBe('run');
    expect(slowBatch.value.context.paths).toEqual(['initial.y_m', 'initial.v_m_s']);
    expect(slowBatch.value.points).toHaveLength(3);
    const given = prepareTwin(slowBatch.value.context.scenario);
    if (!given.ok) throw new Error('prepare failed');
    const first = steps.next(slowBatch.value.points.map((x) => evaluatePoint(given.value, slowBatch.value.context, x)));
    expect(first.done).toBe(false);
    if (first.done) return;
    expect(first.value.purpose).toBe('jacobian');
    const initial = first.value.context.scenario.initial as Record<string, number>;
    const c = compareScenario(scenarioWith(['time=t (s)', 'eta=eta (m)', 'heave=heave (m)', 'roll=roll (deg)', 'sway=sway (m)']));
    if (!c.ok) throw new Error('compare failed');
    expect(initial.y_m).toBe(c.value.comparison.initial_from_record['initial.y_m']);
    expect(initial.v_m_s).toBe(c.value.comparison.initial_from_record['initial.v_m_s']);
    // An evaluator prepares the twin from the context alone: the same slow state, and a residual of heave and roll
    // (fitted), then sway (the slow channel the calibration finds the slow state at each point from).
    const setup = prepareTwin(first.value.context.scenario);
    if (!setup.ok) throw new Error('prepare failed');
    expect((setup.value.runScenario.initial as Record<string, number>).y_m).toBe(initial.y_m);
    const r = evaluatePoint(setup.value, first.value.context, first.value.points[0]);
    const n = (ch: string) => setup.value.compared.find((x) => x.channel === ch)!.t.length;
    expect(r!.length).toBe(n('heave') + n('roll') + n('sway'));
    expect(c.value.comparison.metrics.sway.rel_l2).not.toBeNull();
  }, 120_000);

  it('a calibration finds the slow state again at each point: from start values far from the truth, the result runs from the slow state of the fitted values', () => {
    const maps = ['time=t (s)', 'eta=eta (m)', 'heave=heave (m)', 'roll=roll (deg)', 'sway=sway (m)'];
    const atTruth = compareScenario(scenarioWith(maps));
    if (!atTruth.ok) throw new Error('compare failed');
    const yTruth = atTruth.value.comparison.initial_from_record['initial.y_m'];
    // KG 2.3 m and no extra roll damping: the slow state found there is another one (5.8 cm off the
    // truth's; the fitted point's, found to first order about it, 1.1 cm off). (The derived KG,
    // 2.49 m, was 3.5 cm off while the frame took the lines' body-axes stiffness, whose static pull
    // times the roll was a spurious sway load; in the slow axes, issue 25h, its state is 1.3 mm off,
    // within the 3 mm the fitted point's is found to from there: no test of finding it again.)
    const start = { ...scenarioWith(maps), vessel: { kg_m: 2.3 }, damping: { ...(base.damping as object), roll_damping_ratio: 0 } };
    const r = calibrate(start, [{ path: 'vessel.kg_m' }, { path: 'damping.roll_damping_ratio' }]);
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    const yStart = r.value.before.initial_from_record['initial.y_m'];
    const yAfter = r.value.after.initial_from_record['initial.y_m'];
    console.log(`slow sway y0: start values ${yStart}, fitted ${yAfter}, truth's ${yTruth}; KG ${r.value.parameters['vessel.kg_m'].value}, ratio ${r.value.parameters['damping.roll_damping_ratio'].value}`);
    expect(Math.abs(yAfter - yTruth)).toBeLessThan(0.25 * Math.abs(yStart - yTruth));
    expect((r.value.scenario.initial as Record<string, number>).y_m).toBe(yAfter);
    expect(Math.abs(r.value.parameters['damping.roll_damping_ratio'].value / 0.04 - 1)).toBeLessThan(0.02);
  }, 240_000);
});
