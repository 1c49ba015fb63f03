/** The worker's analysis messages, driven through SimHost from Node with a fake timer (no Web Worker). */
import { describe, expect, it } from 'vitest';
import { runDecayAnalysis, runRaoCase, amplitudePhase, raoCsvHeader } from '../../src/physics/analysis/index.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { hydroFitCurves } from '../../src/physics/hydro/summary.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { SimHost } from '../../src/worker/host.ts';
import type { FromWorker, ToWorker } from '../../src/worker/protocol.ts';

function harness() {
  const timers: { cb: () => void; id: number }[] = [];
  let nextId = 1;
  const out: FromWorker[] = [];
  const host = new SimHost({
    post: (m) => out.push(m),
    now: () => 0,
    setTimer: (cb) => { const id = nextId++; timers.push({ cb, id }); return id; },
    clearTimer: (h) => { const i = timers.findIndex((t) => t.id === h); if (i >= 0) timers.splice(i, 1); },
  });
  /** Fires pending timers (one at a time, in order), at most `n`. */
  const fire = (n = Infinity) => {
    let k = 0;
    while (timers.length && k < n) { timers.shift()!.cb(); k++; }
    return k;
  };
  const send = (m: ToWorker) => host.handle(m);
  const of = <T extends FromWorker['type']>(type: T) => out.filter((m): m is Extract<FromWorker, { type: T }> => m.type === type);
  return { out, send, fire, of, timers };
}

describe('analysis in the worker host', () => {
  it('decay: progress fractions up to 1, then the result, equal to runDecayAnalysis', () => {
    const h = harness();
    const scenario = presetScenario('free-roll')!;
    h.send({ type: 'analyse-decay', id: 7, scenario, dof: 'roll', duration: 30 });
    const progress = h.of('analysis-progress');
    expect(progress.length).toBeGreaterThan(10);
    expect(progress.every((p) => p.id === 7)).toBe(true);
    for (let i = 1; i < progress.length; i++) expect(progress[i].fraction).toBeGreaterThan(progress[i - 1].fraction);
    expect(progress[progress.length - 1].fraction).toBe(1);
    const results = h.of('analysis-result');
    expect(results).toHaveLength(1);
    expect(h.out[h.out.length - 1].type).toBe('analysis-result');
    const r = results[0].result;
    if (r.kind !== 'decay') throw new Error('not decay');
    const direct = runDecayAnalysis(scenario, { dof: 'roll', duration: 30 });
    if (!direct.ok) throw new Error('invalid');
    expect(r.decay.dof).toBe('roll');
    expect(r.decay.unit).toBe('deg');
    expect(r.decay.measured.period).toBe(direct.value.measured.period);
    expect(r.decay.measured.dampingRatio).toBe(direct.value.measured.dampingRatio);
    expect(r.decay.theory?.dampedPeriod).toBe(direct.value.theory?.dampedPeriod);
    expect(Array.from(r.decay.y)).toEqual(Array.from(direct.value.y));
    expect(Math.abs(r.decay.periodError!)).toBeLessThan(0.01);
  });

  it('decay: an invalid scenario or duration gives analysis-error with the issues', () => {
    const h = harness();
    h.send({ type: 'analyse-decay', id: 1, scenario: { hull: { length_m: -5 } } });
    const e = h.of('analysis-error');
    expect(e).toHaveLength(1);
    expect(e[0].cancelled).toBe(false);
    expect(e[0].issues.length).toBeGreaterThan(0);
    h.send({ type: 'analyse-decay', id: 2, scenario: {}, duration: -1 });
    expect(h.of('analysis-error')[1].message).toMatch(/duration/);
    expect(h.of('analysis-result')).toHaveLength(0);
  });

  it('rao: one case per timer callback, progress after each case, then the result', () => {
    const h = harness();
    const omegas = [0.5, 0.8, 1.1];
    h.send({ type: 'analyse-rao', id: 3, scenario: {}, headingDeg: 90, omegas });
    // Nothing heavy runs inside handle(): the first case waits for the timer.
    expect(h.of('analysis-progress').map((p) => p.done)).toEqual([0]);
    expect(h.fire(1)).toBe(1);
    expect(h.of('analysis-progress').map((p) => p.done)).toEqual([0, 1]);
    h.fire();
    const progress = h.of('analysis-progress');
    expect(progress.map((p) => p.fraction)).toEqual([0, 1 / 3, 2 / 3, 1]);
    expect(progress.slice(1).map((p) => p.rao?.omega)).toEqual(omegas);
    const res = h.of('analysis-result');
    expect(res).toHaveLength(1);
    const r = res[0].result;
    if (r.kind !== 'rao') throw new Error('not rao');
    expect(r.rao.headingDeg).toBe(90);
    expect(r.rao.csvHeader).toEqual(raoCsvHeader());
    expect(r.rao.points).toHaveLength(3);
    const direct = runRaoCase({}, 90, 0.8);
    if (!direct.ok) throw new Error('invalid');
    const p = r.rao.points[1];
    for (const j of [1, 2, 3]) {
      expect(p.tdAmplitude[j]).toBe(amplitudePhase(direct.value.timeDomain, j).amplitude);
      expect(p.fdAmplitude[j]).toBe(amplitudePhase(direct.value.frequencyDomain, j).amplitude);
    }
    expect(p.csvRow).toHaveLength(raoCsvHeader().length);
    // Beam sea: roll responds, and time and frequency domain agree.
    expect(p.tdAmplitude[3]).toBeGreaterThan(0.1);
    expect(Math.abs(p.tdAmplitude[3] / p.fdAmplitude[3] - 1)).toBeLessThan(0.02);
  });

  it('rao: cancel between cases stops the sweep (no result), and a new request replaces the old one', () => {
    const h = harness();
    h.send({ type: 'analyse-rao', id: 4, scenario: {}, headingDeg: 180, omegas: [0.6, 0.9, 1.2] });
    h.fire(1);
    h.send({ type: 'cancel-analysis', id: 4 });
    expect(h.timers).toHaveLength(0);
    h.fire();
    expect(h.of('analysis-progress').filter((p) => p.rao)).toHaveLength(1);
    const e = h.of('analysis-error');
    expect(e).toHaveLength(1);
    expect(e[0]).toMatchObject({ id: 4, cancelled: true });
    expect(h.of('analysis-result')).toHaveLength(0);
    // A cancel for another id does nothing; a new request drops the running one silently.
    h.send({ type: 'analyse-rao', id: 5, scenario: {}, headingDeg: 180, omegas: [0.6, 0.9] });
    h.send({ type: 'cancel-analysis', id: 99 });
    h.send({ type: 'analyse-rao', id: 6, scenario: {}, headingDeg: 180, omegas: [0.7] });
    h.fire();
    expect(h.of('analysis-result').map((m) => m.id)).toEqual([6]);
    expect(h.of('analysis-progress').filter((p) => p.id === 5 && p.rao)).toHaveLength(0);
  });

  it('rao: bad inputs are refused with a message', () => {
    const h = harness();
    h.send({ type: 'analyse-rao', id: 8, scenario: {}, headingDeg: 180, omegas: [] });
    h.send({ type: 'analyse-rao', id: 9, scenario: {}, headingDeg: Number.NaN, omegas: [0.5] });
    h.send({ type: 'analyse-rao', id: 10, scenario: {}, headingDeg: 180, omegas: [-1] });
    expect(h.of('analysis-error').map((e) => e.id)).toEqual([8, 9, 10]);
    expect(h.timers).toHaveLength(0);
  });

  /** The hydro-fit answer of one request (fails the test on anything else). */
  const hydroFitOf = (h: ReturnType<typeof harness>, id: number) => {
    const res = h.of('analysis-result').filter((m) => m.id === id);
    expect(h.of('analysis-error').filter((m) => m.id === id)).toEqual([]);
    expect(res).toHaveLength(1);
    const r = res[0].result;
    if (r.kind !== 'hydro-fit') throw new Error(`not hydro-fit: ${r.kind}`);
    return r.hydroFit;
  };

  it('hydro-fit: the default (bem) scenario answers the built-in database at the loading\'s draft with the run\'s own fit', () => {
    const h = harness();
    const light = { vessel: { fullness: 0.2 } };
    h.send({ type: 'analyse-hydro-fit', id: 11, scenario: {} });
    h.send({ type: 'analyse-hydro-fit', id: 12, scenario: light });
    expect(h.timers).toHaveLength(0); // one synchronous piece, no sweep left running
    for (const [id, scenario] of [[11, {}], [12, light]] as const) {
      const d = hydroFitOf(h, id);
      const direct = prepareScenario(scenario);
      if (!direct.ok) throw new Error('invalid');
      const model = direct.value.built.simulation.model;
      const db = direct.value.built.database!;
      expect(d.source).toBe('built-in');
      expect(d.name).toBe(db.name);
      expect(d.name).toMatch(/^built-in barge/);
      // The draft of the loading, not a fixed one: what the run uses.
      expect(d.draft_m).toBe(direct.value.built.derived.draft_m);
      expect(d.curves).toEqual(hydroFitCurves(db, model.radiation!.fit));
      expect(d.curves.map((c) => c.pair)).toContain('heave-heave');
    }
    const heavy = hydroFitOf(h, 11), lighter = hydroFitOf(h, 12);
    expect(heavy.draft_m).toBe(3);
    expect(lighter.draft_m!).toBeLessThan(heavy.draft_m! - 0.3);
    // A shallower draft has less heave added mass at the same frequency (A33 ~ rho L B^2: weakly in T,
    // but the interpolation between computed drafts must change it).
    const a33 = (d: typeof heavy) => d.curves.find((c) => c.pair === 'heave-heave')!.A;
    expect(a33(lighter)).not.toEqual(a33(heavy));
  });

  it('hydro-fit: the closed-form model and the direct convolution are refused with the reason, and a bad scenario with its issues', () => {
    const h = harness();
    h.send({ type: 'analyse-hydro-fit', id: 13, scenario: { hydrodynamics: { model: 'closed-form' } } });
    h.send({ type: 'analyse-hydro-fit', id: 14, scenario: { hydrodynamics: { radiation: 'convolution' } } });
    h.send({ type: 'analyse-hydro-fit', id: 15, scenario: { vessel: { length_m: -5 } } });
    expect(h.of('analysis-result')).toHaveLength(0);
    const e = h.of('analysis-error');
    expect(e.map((m) => m.id)).toEqual([13, 14, 15]);
    expect(e.every((m) => !m.cancelled)).toBe(true);
    expect(e[0].message).toMatch(/^the closed-form model has no database to plot/);
    expect(e[1].message).toMatch(/convolution.*no state-space fit/);
    expect(e[2].issues.map((i) => i.path)).toContain('vessel.length_m');
  });
});
