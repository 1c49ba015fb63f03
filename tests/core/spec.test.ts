/** The parameter spec is the single source: defaults valid, docs generated from it and current. */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { ALL_PARAMS, validate } from '../../src/physics/scenario/sections.ts';
import { scenarioMarkdown } from '../../src/physics/scenario/docs.ts';
import { PRESETS } from '../../src/physics/scenario/presets.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';

describe('parameter spec', () => {
  it('every default is inside its own valid range and paths are unique', () => {
    const paths = new Set<string>();
    for (const p of ALL_PARAMS) {
      expect(paths.has(p.path), p.path).toBe(false);
      paths.add(p.path);
      if (p.kind === 'number' && !p.optional) {
        expect(p.default >= p.min && p.default <= p.max, p.path).toBe(true);
      }
      if (p.kind === 'enum') expect(p.options).toContain(p.default);
    }
    expect(validate({}).ok).toBe(true);
  });

  it('every preset validates and builds', () => {
    for (const preset of PRESETS) {
      const r = prepareScenario(preset.scenario);
      expect(r.ok, preset.name + (r.ok ? '' : JSON.stringify(r.issues))).toBe(true);
    }
  });

  it('lists every problem, each naming its field', () => {
    const r = validate({ vessel: { length_m: -3, fullness: 'full' }, initial: { roll_deg: NaN }, bogus: 1, restoring: { model: 'magic' } });
    expect(r.ok).toBe(false);
    if (r.ok) return;
    const paths = r.issues.map((i) => i.path).sort();
    expect(paths).toEqual(['bogus', 'initial.roll_deg', 'restoring.model', 'vessel.fullness', 'vessel.length_m']);
    expect(r.issues.find((i) => i.path === 'vessel.length_m')!.message).toMatch(/= -3 m is outside the valid range \[5, 400\] m/);
  });

  it('hydrodynamics.drift and hydrodynamics.seakeeping_frame take their options and refuse others, naming the field and the options', () => {
    for (const drift of ['newman', 'mean', 'off']) expect(validate({ hydrodynamics: { drift } }).ok, drift).toBe(true);
    for (const frame of ['slow', 'instantaneous']) expect(validate({ hydrodynamics: { seakeeping_frame: frame } }).ok, frame).toBe(true);
    const bad = validate({ hydrodynamics: { drift: 'full', seakeeping_frame: 'lagged' } });
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.issues.map((i) => i.path).sort()).toEqual(['hydrodynamics.drift', 'hydrodynamics.seakeeping_frame']);
    // The low-pass filter of issue 11 is gone (the slow frame needs none): its field is unknown now.
    expect(validate({ hydrodynamics: { phase_filter_s: 60 } }).ok).toBe(false);
  });

  it('docs/scenario.md is generated from the spec and up to date (run npm run docs)', () => {
    const doc = readFileSync(new URL('../../docs/scenario.md', import.meta.url), 'utf8');
    expect(doc).toBe(scenarioMarkdown(ALL_PARAMS));
  });
});
