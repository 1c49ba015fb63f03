/**
 * Determinism across slicings, every preset: the browser advances in slices that follow the wall
 * clock, the CLI in one call; the rows must be bit-identical whatever the slices, and sampling a
 * row must never change the solver's state (the mooring lines' warm starts included), so a run
 * sampled more often gives the same trajectory.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/run.ts';
import { PRESETS, presetScenario } from '../../src/physics/scenario/presets.ts';
import type { Simulation } from '../../src/physics/simulation.ts';

const DURATION = 8;

function simulationOf(scenario: unknown): Simulation {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  return p.value.built.simulation;
}

/** Rows as exact bit patterns (hex of every double), so -0/+0 and NaN payloads count too. */
function rowsOf(sim: Simulation, ends: readonly number[]): string[] {
  const rows: string[] = [];
  const bits = new Uint32Array(2);
  const view = new Float64Array(bits.buffer);
  const onRow = (r: Float64Array) => {
    let s = '';
    for (let i = 0; i < r.length; i++) { view[0] = r[i]; s += bits[0].toString(16) + ':' + bits[1].toString(16) + ','; }
    rows.push(s);
  };
  for (const t of ends) sim.advance(t, onRow);
  return rows;
}

/** Slice ends from random positive slice lengths (some tiny, some past the end, some repeated). */
const slicing = fc.array(
  fc.oneof(fc.double({ min: 1e-4, max: 0.05, noNaN: true }), fc.double({ min: 0.05, max: 3, noNaN: true }), fc.constant(0)),
  { minLength: 1, maxLength: 60 },
).map((lengths) => {
  const ends: number[] = [];
  let t = 0;
  for (const dt of lengths) { t = Math.min(DURATION, t + dt); ends.push(t); }
  ends.push(DURATION);
  return ends;
});

// A moored run in which a line parts (an afterStep change and an integrator restart inside the
// sliced run): the rows of the parting step must come from that step's dense output either way.
const PARTING = {
  name: 'wave-mooring, a line parts',
  scenario: { ...presetScenario('wave-mooring'), sea: { type: 'regular', direction_deg: 0, ramp_s: 2, regular: { amplitude_m: 1, period_s: 11 } }, mooring: { enabled: true, breaking_load_kN: 110 } },
};

describe('determinism across slicings (every preset)', () => {
  const cases = [...PRESETS.map((p) => ({ name: p.name, scenario: presetScenario(p.name) })), PARTING];
  for (const c of cases) {
    it(`${c.name}: random slicings give bit-identical rows to one advance`, () => {
      const whole = rowsOf(simulationOf(c.scenario), [DURATION]);
      expect(whole.length).toBe(Math.round(DURATION / 0.05) + 1);
      fc.assert(fc.property(slicing, (ends) => {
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

  it('a line does part in the parting case (so the restart path is exercised)', () => {
    const sim = simulationOf(PARTING.scenario);
    sim.advance(DURATION, () => undefined);
    expect(sim.events.some((e) => e.code === 'mooring.line_parted')).toBe(true);
  });

  it('sampling never changes the trajectory: rows every 0.01 s and every 0.5 s agree bit for bit at common times', () => {
    for (const c of cases) {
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
