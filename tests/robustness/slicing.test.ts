/**
 * Determinism across slicings, every preset: the browser advances in slices that follow the wall
 * clock, the CLI in one call; the rows must be bit-identical whatever the slices, and sampling a
 * row must never change the solver's state (the mooring lines' warm starts included), so a run
 * sampled more often gives the same trajectory. `npm run fuzz` runs the same property on many more
 * random slicings (tests/robustness/slicings.ts).
 */
import fc from 'fast-check';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { describe, expect, it } from 'vitest';
import {
  HAWSER_PARTING, PARTING, PRESCRIBED, SLICING_CASES, SLICING_DURATION as DURATION, checkSlicing, rowsOf, simulationOf, slicingArb, slicingCaseArb,
} from './slicings.ts';

/**
 * A free barge yawing, both models: the wave-load models keep heading-dependent coefficients,
 * refreshed when the yaw moves by more than 1e-9 rad, and a row once refreshed the same copy the
 * steps use. In an oblique sea the yaw moves fast; with a yaw rate of 1e-6 deg/s in a head sea it
 * creeps through the tolerance, where a row's refresh changed the trajectory (this fails on the
 * old code: 192 motion cells of the 17 rows differed between the two samplings).
 */
const YAWING = (['bem', 'closed-form'] as const).flatMap((model) => [
  {
    name: `free-vessel yawing in an oblique sea, ${model}`, minYaw: 1e-4,
    scenario: { ...presetScenario('free-vessel'), hydrodynamics: { model }, sea: { type: 'regular', regular: { amplitude_m: 1, period_s: 7 }, direction_deg: 135, ramp_s: 2 } },
  },
  {
    name: `free-vessel creeping in yaw in a head sea, ${model}`, minYaw: 1e-7,
    scenario: { ...presetScenario('free-vessel'), hydrodynamics: { model }, sea: { type: 'regular', regular: { amplitude_m: 1, period_s: 7 }, direction_deg: 180, ramp_s: 2 }, initial: { r_deg_s: 1e-6 } },
  },
]);

describe('determinism across slicings (every preset)', () => {
  it('the yawing cases do yaw (their heading coefficients are refreshed along the run)', () => {
    for (const c of YAWING) {
      const sim = simulationOf(c.scenario);
      sim.advance(DURATION, () => {});
      const x = new Float64Array(sim.model.stateSize);
      sim.integrator.interpolate(x, sim.integrator.t);
      expect(Math.abs(x[11]), c.name).toBeGreaterThan(c.minYaw);
    }
  });

  for (const c of SLICING_CASES) {
    it(`${c.name}: random slicings give bit-identical rows to one advance`, () => {
      const whole = rowsOf(simulationOf(c.scenario), [DURATION]);
      expect(whole.length).toBe(Math.round(DURATION / 0.05) + 1);
      fc.assert(fc.property(slicingArb(), (ends) => {
        const sliced = rowsOf(simulationOf(c.scenario), ends);
        return sliced.length === whole.length && sliced.every((r, i) => r === whole[i]);
      }), { numRuns: 6, seed: 12 });
      // The browser's 60 Hz frames and the 0.2 s slices of the original report.
      for (const dt of [1 / 60, 0.2]) {
        const ends: number[] = [];
        for (let t = 0; t < DURATION;) { t = Math.min(DURATION, t + dt); ends.push(t); }
        expect(rowsOf(simulationOf(c.scenario), ends)).toEqual(whole);
      }
    });
  }

  it('random presets, slicings and worker tick patterns (the fuzz property, a few cases)', () => {
    fc.assert(fc.property(slicingCaseArb, (c) => {
      const problem = checkSlicing(c);
      if (problem) throw new Error(problem);
    }), { numRuns: 8, seed: 14 });
  });

  it('a line does part in the parting case (so the restart path is exercised)', () => {
    const sim = simulationOf(PARTING.scenario);
    sim.advance(DURATION, () => undefined);
    expect(sim.events.some((e) => e.code === 'mooring.line_parted')).toBe(true);
  });

  it('a hawser does part in the hawser case, and the prescribed case runs as a system', () => {
    const sim = simulationOf(HAWSER_PARTING.scenario);
    sim.advance(DURATION, () => undefined);
    expect(sim.events.some((e) => e.code === 'connection.parted')).toBe(true);
    expect(simulationOf(PRESCRIBED.scenario).system).not.toBeNull();
  });

  it('sampling never changes the trajectory: rows every 0.01 s and every 0.5 s agree bit for bit at common times', () => {
    for (const c of [...SLICING_CASES, ...YAWING]) {
      const at = (interval: number) => {
        const s = c.scenario as Record<string, Record<string, unknown>>;
        return rowsOf(simulationOf({ ...s, simulation: { ...s.simulation, output_interval_s: interval } }), [DURATION]);
      };
      const dense = at(0.01), sparse = at(0.5);
      expect(sparse.length).toBe(Math.round(DURATION / 0.5) + 1);
      sparse.forEach((row, i) => expect(row, `${c.name} row ${i}`).toBe(dense[i * 50]));
    }
  });
});
