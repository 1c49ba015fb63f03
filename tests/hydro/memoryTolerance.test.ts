/**
 * How the radiation memory is integrated (issue 12): its states' absolute tolerances come from
 * their effect on the vessel's velocities (VesselModel.tolerances), and the step is held inside
 * DOPRI5's stability region for the memory's poles (stableStepLimit). The vessel states keep the
 * accuracy the solver settings ask for, at rest the run stays at rest, and a live draft change
 * brings the limit of its new fit.
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { stableStepLimit } from '../../src/physics/system/simulation.ts';
import { dopri5StableStep } from '../../src/physics/integrator/dopri5.ts';
import { vesselStateGrid, worstRelativeError } from '../../src/physics/analysis/accuracy.ts';

type Scenario = Record<string, unknown>;
const TIGHT = { rtol: 1e-11, atol_m: 1e-13, atol_rad: 1e-14 };

/** The 12 vessel states every 0.05 s to tEnd. */
function grid(s: Scenario, tEnd: number): Float64Array[] {
  const p = prepareScenario(s);
  if (!p.ok) throw new Error(p.issues.map((i) => i.message).join('; '));
  return vesselStateGrid(p.value.built.simulation, tEnd);
}

describe('the radiation memory in the integrator', () => {
  it.each(['free-roll', 'wave-mooring'])('%s: at the default tolerances the vessel states are within 1e-3 of their range of a tight run', (name) => {
    const s = presetScenario(name as 'free-roll') as Scenario;
    expect((s.hydrodynamics as { model?: string } | undefined)?.model ?? 'bem').toBe('bem');
    const run = grid(s, 60), ref = grid({ ...s, solver: TIGHT }, 60);
    // Measured 5.5e-5 (free-roll) and 1.6e-6 (wave-mooring) over 120 s (scripts/bem/memory-steps.ts;
    // 1.6e-5 and 1.6e-6 with the step held to 0.325 s by the former fit); the closed-form model at
    // the same settings: 9e-3 and 2e-6 (npm run bench prints the comparison with numeric.js).
    expect(worstRelativeError(run, ref)).toBeLessThan(1e-3);
  });

  it('holds the step inside the stability region of every memory pole, below the scenario\'s max step', () => {
    // A max step of 5 s: the memory's limit (about 1.1 s for the built-in fit at 3 m) is what binds.
    const p = prepareScenario({ ...presetScenario('free-roll'), solver: { max_step_s: 5 } });
    if (!p.ok) throw new Error('set-up');
    const sim = p.value.built.simulation;
    const poles = sim.model.radiation!.poles();
    const limit = Math.min(...poles.map((q) => dopri5StableStep(q.re, q.im)));
    expect(0.9 * limit).toBeLessThan(5);
    expect(sim.integrator.largestStep).toBeCloseTo(0.9 * limit, 12);
    expect(stableStepLimit(sim.model)).toBe(sim.integrator.largestStep);
    // The default max step (1 s) is kept where it is smaller than the memory's limit.
    const d = prepareScenario(presetScenario('free-roll') as Scenario);
    if (!d.ok) throw new Error('set-up');
    expect(d.value.built.simulation.integrator.largestStep).toBe(Math.min(1, 0.9 * limit));
    // A user's smaller max step is kept.
    const q = prepareScenario({ ...presetScenario('free-roll'), solver: { max_step_s: 0.05 } });
    if (!q.ok) throw new Error('set-up');
    expect(q.value.built.simulation.integrator.largestStep).toBe(0.05);
  });

  it('a live draft change takes the stability limit of the new fit', () => {
    const p = prepareScenario({ ...presetScenario('free-roll'), events: [{ t_s: 5, set: { 'vessel.fullness': 0.1 } }] });
    if (!p.ok) throw new Error(p.issues.map((i) => i.message).join('; '));
    const sim = p.value.built.simulation;
    const before = sim.integrator.largestStep;
    expect(sim.advance(10, () => {})).toBe(true);
    expect(sim.model.particulars.draft).toBeLessThan(2.9); // a lighter loading: a new fit
    expect(sim.integrator.largestStep).toBe(stableStepLimit(sim.model));
    expect(sim.integrator.largestStep).not.toBe(before);
  });
});
