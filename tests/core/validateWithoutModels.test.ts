/**
 * The page's scenario check (validateWithoutModels) refuses exactly what validate() refuses, with
 * the same messages: it only checks a scenario's events without building each changed state
 * (buildIssues instead of buildSimulation), so that the page carries no model build and no
 * built-in BEM database.
 */
import { describe, expect, it } from 'vitest';
import { PRESETS, presetScenario } from '../../src/physics/scenario/presets.ts';
import { validate, validateWithoutModels } from '../../src/physics/scenario/sections.ts';

const EVENT_CASES: [string, Record<string, unknown>][] = [
  ['draft against depth', { events: [{ t_s: 3, set: { 'environment.water_depth_m': 2.5 } }] }],
  ['out of the built-in draft range', { events: [{ t_s: 5, set: { 'vessel.fullness': 0.7 } }] }],
  ['back into the range from closed-form', { vessel: { fullness: 0.8 }, events: [{ t_s: 5, set: { 'vessel.fullness': 0.5 } }] }],
  ['closed-form outside the range', { hydrodynamics: { model: 'closed-form' }, events: [{ t_s: 5, set: { 'vessel.fullness': 0.7 } }] }],
  ['lines too short for a deeper sea', { mooring: { enabled: true }, events: [{ t_s: 1, set: { 'environment.water_depth_m': 400 } }] }],
  ['shallower water on lines', { mooring: { enabled: true }, events: [{ t_s: 1, set: { 'environment.water_depth_m': 4 } }] }],
  ['a longer regular wave', { sea: { type: 'regular', regular: { period_s: 8 } }, events: [{ t_s: 1, set: { 'sea.regular.period_s': 30 } }] }],
  ['wavelength and period both', { sea: { type: 'regular', regular: { period_s: 6 } }, events: [{ t_s: 2, set: { 'sea.regular.wavelength_m': 80 } }] }],
  ['an unknown field and a value out of range', { events: [{ t_s: 1, set: { 'vessel.colour': 1 } }, { t_s: 2, set: { 'sea.regular.amplitude_m': 20 } }] }],
  ['two loading changes, the second too deep', { events: [{ t_s: 1, set: { 'vessel.fullness': 0.5 } }, { t_s: 2, set: { 'environment.water_depth_m': 2 } }] }],
];

describe('validateWithoutModels (the page) against validate (the worker, the CLI)', () => {
  it('the same verdict and the same issues on every preset and on events that only a build refuses', () => {
    const cases: [string, unknown][] = [...PRESETS.map((p) => [p.name, presetScenario(p.name)] as [string, unknown]), ...EVENT_CASES];
    let refused = 0;
    for (const [name, scenario] of cases) {
      const full = validate(scenario), light = validateWithoutModels(scenario);
      expect(light.ok, name).toBe(full.ok);
      if (!full.ok && !light.ok) { expect(light.issues, name).toEqual(full.issues); refused++; }
    }
    // The build-only refusals are among them (draft, range both ways, lines), and others.
    expect(refused).toBeGreaterThanOrEqual(6);
  });
});
