/**
 * Loading (draft) changes with hydrodynamics.model = "bem" and the built-in database (issue 11):
 * live, the radiation memory is carried over (continuous force, same state layout) and the run
 * converges to a fresh run at the new draft; outside the database's 1.5-3.5 m the set-up falls
 * back to the closed-form model with a warning, and a live change there is refused.
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario, runToCsv } from '../../src/physics/system/run.ts';
import { RADIATION } from '../../src/physics/body/vesselModel.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { syntheticDatabase } from './synthetic.ts';

type Scenario = Record<string, unknown>;
const BEM = { hydrodynamics: { model: 'bem' } };
const beam: Scenario = {
  ...BEM,
  sea: { type: 'regular', ramp_s: 0, direction_deg: 90, regular: { amplitude_m: 0.5, period_s: 7 } },
  damping: { roll_damping_ratio: 0.05 },
  simulation: { duration_s: 300 },
};

function run(s: Scenario, onChange?: (before: Float64Array, after: Float64Array) => void, hydro: HydroDatabase | null = null): number[][] {
  const p = prepareScenario(s, { hydro });
  if (!p.ok) throw new Error(p.issues.map((i) => i.message).join('; '));
  const sim = p.value.built.simulation;
  const sch = sim.scheduledChanges;
  if (onChange && sch) {
    const apply = sch.applyDue.bind(sch);
    sch.applyDue = (t, x, s2) => {
      const before = new Float64Array(6), after = new Float64Array(6);
      s2.model.radiation!.memoryForce(x, RADIATION, before);
      const r = apply(t, x, s2);
      s2.model.radiation!.memoryForce(x, RADIATION, after);
      onChange(before, after);
      return r;
    };
  }
  const rows: number[][] = [];
  sim.advance(s.simulation ? (s.simulation as { duration_s: number }).duration_s : 60, (r) => { rows.push(Array.from(r)); });
  if (sim.failure) throw new Error(sim.failure.message);
  return rows;
}

const amplitude = (rows: number[][], j: number, t0: number, t1: number) => {
  const v = rows.filter((r) => r[0] >= t0 && r[0] <= t1).map((r) => r[j]);
  return (Math.max(...v) - Math.min(...v)) / 2;
};

describe('live draft change with the built-in BEM database', () => {
  it('keeps the state count, the memory force is continuous (1e-6 of its scale), and the run converges to a fresh run at the new draft (0.5 %)', () => {
    const te = 60;
    let jump = Infinity, scale = 0;
    const changed = run({ ...beam, events: [{ t_s: te, set: { 'vessel.fullness': 0.6 } }] }, (b, a) => {
      scale = Math.max(...b.map(Math.abs));
      jump = Math.max(...b.map((v, i) => Math.abs(a[i] - v)));
    });
    expect(scale).toBeGreaterThan(1e4); // N: a real memory force at the change (beam sea)
    expect(jump).toBeLessThan(1e-6 * scale);
    const fresh = run({ ...beam, vessel: { fullness: 0.6 } });
    // Heave (z) and roll amplitudes over the last 42 s (6 periods), 198 s after the change.
    for (const j of [3, 4]) {
      const a = amplitude(changed, j, 258, 300), b = amplitude(fresh, j, 258, 300);
      expect(Math.abs(a / b - 1), `column ${j}`).toBeLessThan(0.005);
    }
  });
});

describe('live loading change with an imported (single-draft) database', () => {
  it('the fit does not change, so the radiation states and the memory force are kept bit for bit', () => {
    let same = false, scale = 0;
    run({ ...beam, simulation: { duration_s: 40 }, events: [{ t_s: 20, set: { 'vessel.fullness': 0.6 } }] }, (b, a) => {
      scale = Math.max(...b.map(Math.abs));
      same = b.every((v, i) => Object.is(v, a[i]));
    }, syntheticDatabase());
    expect(scale).toBeGreaterThan(0);
    expect(same).toBe(true);
  });
});

describe('drafts outside the built-in database (1.5-3.5 m) with model "bem"', () => {
  const deep = { ...BEM, vessel: { fullness: 0.8 }, simulation: { duration_s: 2 } };

  it('at set-up: the closed-form model, with a warning naming the draft, the range and the fallback (CSV # warning)', () => {
    const p = prepareScenario(deep);
    expect(p.ok).toBe(true);
    if (!p.ok) return;
    expect(p.value.built.hydroModel).toBe('closed-form');
    expect(p.value.built.simulation.model.radiation).toBeNull();
    const w = p.value.built.simulation.warnings.find((x) => x.code === 'hydro.builtin_draft_range');
    expect(w?.message).toMatch(/draft of 3\.855 m, outside the built-in barge database's 1\.5-3\.5 m; the closed-form model is used/);
    let csv = '';
    runToCsv(p.value, 'test', (c) => { csv += c; });
    expect(csv).toMatch(/^# warning.*hydro\.builtin_draft_range/m);
    // Inside the range: no such warning, the BEM model.
    const q = prepareScenario({ ...BEM, simulation: { duration_s: 2 } });
    expect(q.ok && q.value.built.hydroModel).toBe('bem');
  });

  it('live: a change to such a draft is refused naming the field, the value and the range; the run is untouched', () => {
    const p = prepareScenario({ ...BEM, simulation: { duration_s: 30 } });
    if (!p.ok) throw new Error('invalid');
    const issues = p.value.schedule.add(5, { 'vessel.fullness': 0.7 });
    expect(issues.length).toBe(1);
    expect(issues[0].path).toBe('vessel.fullness');
    expect(issues[0].message).toMatch(/^vessel\.fullness = 0\.7: the loading gives a draft of 3\.570 m, outside the built-in barge BEM database's 1\.5-3\.5 m; .*reset instead/);
    expect(p.value.schedule.queued.length).toBe(0);
    // The other way: a run that fell back may not switch to "bem" either.
    const f = prepareScenario({ ...BEM, vessel: { fullness: 0.8 }, simulation: { duration_s: 30 } });
    if (!f.ok) throw new Error('invalid');
    expect(f.value.schedule.add(5, { 'vessel.fullness': 0.5 })[0].message).toMatch(/^vessel\.fullness = 0\.5: .*inside the built-in barge BEM database's 1\.5-3\.5 m, but the run started outside it/);
    // And as a scenario event.
    const e = prepareScenario({ ...BEM, simulation: { duration_s: 30 }, events: [{ t_s: 5, set: { 'vessel.fullness': 0.7 } }] });
    expect(e.ok).toBe(false);
    if (!e.ok) expect(e.issues[0].message).toMatch(/events\[0\] at t_s = 5: after this change, the loading gives a draft of 3\.570 m, outside the built-in barge BEM database's 1\.5-3\.5 m/);
  });
});
