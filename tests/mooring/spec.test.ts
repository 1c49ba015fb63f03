import { describe, expect, it } from 'vitest';
import {
  mooringFromScenario, mooringParamSpecs, parseMooringLines, readMooringSettings, validateMooringLines, validateSpread,
} from '../../src/physics/mooring/spec.ts';
import { chainEaFromMass } from '../../src/physics/mooring/system.ts';
import { prng } from './helpers.ts';

const HULL = { length: 42, breadth: 8, depth: 4, draft: 3 };

const goodLine = {
  anchor_ned_m: [170, 150, 40], fairlead_body_m: [21, 4, -1], length_m: 222, mass_kg_m: 200, breaking_load_kN: 500,
};

describe('mooring spec', () => {
  it('entries live under mooring., defaults lie inside their ranges', () => {
    for (const p of mooringParamSpecs) {
      expect(p.path.startsWith('mooring.')).toBe(true);
      if (p.kind === 'number') {
        expect(p.default).toBeGreaterThanOrEqual(p.min);
        expect(p.default).toBeLessThanOrEqual(p.max);
      }
    }
    const paths = mooringParamSpecs.map((p) => p.path);
    for (const k of ['enabled', 'spread_angle_deg', 'line_mass_kg_m', 'breaking_load_kN', 'radial_distance_m', 'line_length_m', 'ea_N', 'friction_coefficient', 'warning_fraction', 'allow_parting']) {
      expect(paths).toContain(`mooring.${k}`);
    }
  });

  it('reads settings with defaults and names bad fields', () => {
    const { settings, issues } = readMooringSettings(undefined);
    expect(issues).toEqual([]);
    expect(settings.line_length_m).toBe(222);
    expect(settings.ea_N).toBeNull();
    const bad = readMooringSettings({ spread_angle_deg: 'x', line_length_m: -5, allow_parting: 1, ea_N: 0 });
    expect(bad.issues.map((i) => i.path).sort()).toEqual(['mooring.allow_parting', 'mooring.ea_N', 'mooring.line_length_m', 'mooring.spread_angle_deg']);
    expect(readMooringSettings(7).issues[0].path).toBe('mooring');
  });

  it('rejects a spread whose lines cannot reach, naming the minimum length', () => {
    const { settings } = readMooringSettings({ line_length_m: 150 });
    const issues = validateSpread(settings, HULL, 40, 1025, 9.81);
    expect(issues).toHaveLength(1);
    expect(issues[0].path).toBe('mooring.line_length_m');
    const minLength = Math.hypot(200, 41) / (1 + 500e3 / chainEaFromMass(200));
    expect(issues[0].message).toContain(minLength.toFixed(2));
    expect(validateSpread(readMooringSettings({}).settings, HULL, 40, 1025, 9.81)).toEqual([]);
    // Reaches, but the pretension alone breaks it.
    const tight = validateSpread(readMooringSettings({ line_length_m: 204.1 }).settings, HULL, 40, 1025, 9.81);
    expect(tight.map((i) => i.path)).toEqual(['mooring.line_length_m']);
    expect(validateSpread(settings, HULL, Number.NaN, 1025, 9.81)[0].path).toBe('environment.water_depth_m');
  });

  it('validates explicit lines with named fields', () => {
    expect(validateMooringLines([goodLine], 40)).toEqual([]);
    expect(validateMooringLines('nope')[0].path).toBe('mooring.lines');
    const lines = [
      goodLine,
      { ...goodLine, ea_N: 1e9 },
      { ...goodLine, length_m: 150 },
      { ...goodLine, length_m: 'long' },
      { ...goodLine, mass_kg_m: undefined, submerged_weight_N_m: 1700 }, // EA missing
      { ...goodLine, anchor_ned_m: [1, 2] },
      { ...goodLine, anchor_ned_m: [170, 150, 35] },
      { ...goodLine, submerged_weight_N_m: 1700, ea_N: 1e9 },
      null,
      { ...goodLine, breaking_load_kN: 0, friction_coefficient: -1 },
    ];
    const issues = validateMooringLines(lines, 40);
    const paths = issues.map((i) => i.path);
    expect(paths).toEqual([
      'mooring.lines[2].length_m',
      'mooring.lines[3].length_m',
      'mooring.lines[4].ea_N',
      'mooring.lines[5].anchor_ned_m',
      'mooring.lines[6].anchor_ned_m',
      'mooring.lines[7].mass_kg_m',
      'mooring.lines[8]',
      'mooring.lines[9].breaking_load_kN',
      'mooring.lines[9].friction_coefficient',
    ]);
    expect(issues[0].message).toMatch(/line 3: .*at least \d+\.\d+ m/);
    const parsed = parseMooringLines([goodLine, { ...goodLine, mass_kg_m: undefined, submerged_weight_N_m: 1700, ea_N: 8e8 }], 40);
    expect(parsed.lines).toHaveLength(2);
    expect(parsed.lines[1].submergedWeight).toBe(1700);
    expect(parsed.lines[0].ea).toBe(chainEaFromMass(200));
  });

  it('builds systems from scenarios and never throws on junk', () => {
    // Mooring is off by default (the free barge); enabled, it is the four-corner spread.
    expect(mooringFromScenario(undefined, HULL, 40, 1025, 9.81).system).toBeNull();
    const built = mooringFromScenario({ enabled: true }, HULL, 40, 1025, 9.81);
    expect(built.issues).toEqual([]);
    expect(built.system?.lineCount).toBe(4);
    expect(mooringFromScenario({ enabled: false }, HULL, 40, 1025, 9.81).system).toBeNull();
    const explicit = mooringFromScenario({ enabled: true, lines: [goodLine] }, HULL, 40, 1025, 9.81);
    expect(explicit.system?.lineCount).toBe(1);
    const short = mooringFromScenario({ enabled: true, line_length_m: 100 }, HULL, 40, 1025, 9.81);
    expect(short.system).toBeNull();
    expect(short.issues[0].path).toBe('mooring.line_length_m');
    const rand = prng(7);
    const junk = (depth: number): unknown => {
      const r = rand();
      if (depth > 3 || r < 0.15) return [null, 0, -1, 1e308, Number.NaN, 'x', true, undefined][Math.floor(rand() * 8)];
      if (r < 0.5) return Array.from({ length: Math.floor(rand() * 4) }, () => junk(depth + 1));
      const keys = ['lines', 'anchor_ned_m', 'fairlead_body_m', 'length_m', 'mass_kg_m', 'submerged_weight_N_m', 'ea_N', 'breaking_load_kN', 'enabled', 'line_length_m'];
      const o: Record<string, unknown> = {};
      for (const k of keys) if (rand() < 0.4) o[k] = junk(depth + 1);
      return o;
    };
    for (let i = 0; i < 300; i++) {
      const v = junk(0);
      expect(() => mooringFromScenario(v, HULL, 40, 1025, 9.81)).not.toThrow();
      expect(() => validateMooringLines(v, 40)).not.toThrow();
      expect(() => validateMooringLines([v, v], 40)).not.toThrow();
    }
  });
});
