import { describe, expect, it } from 'vitest';
import { SEA_SPEC, buildSea, defaultSeaScenario, validatePeriodOrWavelength } from '../../src/physics/waves/spec';
import { expectRel } from './helpers';

describe('sea ParamSpec', () => {
  it('every entry is under sea., unique, with sane ranges and defaults inside them', () => {
    const paths = SEA_SPEC.map((p) => p.path);
    expect(new Set(paths).size).toBe(paths.length);
    for (const p of SEA_SPEC) {
      expect(p.path.startsWith('sea.')).toBe(true);
      if (p.kind === 'number') {
        expect(p.min).toBeLessThan(p.max);
        expect(p.default).toBeGreaterThanOrEqual(p.min);
        expect(p.default).toBeLessThanOrEqual(p.max);
      }
      if (p.kind === 'enum') expect(p.options).toContain(p.default);
    }
    for (const k of ['sea.type', 'sea.regular.period_s', 'sea.regular.wavelength_m', 'sea.irregular.seed', 'sea.loads.c3d', 'sea.loads.include_fk_horizontal']) {
      expect(paths).toContain(k);
    }
  });

  it('period/wavelength validator: exactly one', () => {
    expect(validatePeriodOrWavelength({ period_s: 6 })).toEqual([]);
    expect(validatePeriodOrWavelength({ wavelength_m: 50, period_s: null })).toEqual([]);
    expect(validatePeriodOrWavelength({ period_s: 6, wavelength_m: 50 })).toHaveLength(1);
    expect(validatePeriodOrWavelength({})).toHaveLength(1);
  });
});

describe('buildSea', () => {
  it('builds the default scenario (regular, period given, wavelength derived)', () => {
    const r = buildSea(defaultSeaScenario(), Infinity, 600);
    expect(r.issues).toEqual([]);
    expect(r.sea?.kind).toBe('regular');
    expectRel(r.sea?.derived.wavelength_m ?? 0, (9.81 * 36) / (2 * Math.PI), 1e-12);
    expect(r.loads).toEqual({ c3d: 0.5, includeFkHorizontal: true, radiationFrequency: 'wave' });
  });

  it('derives and reports the period when the wavelength is given, with finite depth', () => {
    const r = buildSea({ type: 'regular', regular: { amplitude_m: 0.4, wavelength_m: 40 } }, 12, 100);
    expect(r.issues).toEqual([]);
    expect(r.sea?.derived.period_s).toBeGreaterThan(5);
    expect(r.sea?.depth).toBe(12);
  });

  it('returns issues instead of throwing', () => {
    const bad = [
      buildSea({ type: 'regular', regular: { amplitude_m: 0.4, period_s: 6, wavelength_m: 40 } }, Infinity, 100),
      buildSea({ type: 'regular', regular: { amplitude_m: 0.4 } }, Infinity, 100),
      buildSea({ type: 'regular', regular: { amplitude_m: -1, period_s: 6 } }, Infinity, 100),
      buildSea({ type: 'regular', regular: { amplitude_m: 4.5, period_s: 6 } }, Infinity, 100), // H/lambda 0.16 > 1/7
      buildSea({ type: 'regular', regular: { amplitude_m: 2, period_s: 10 } }, 4, 100), // H > 0.78 h
      buildSea({ type: 'storm' }, Infinity, 100),
      buildSea({ type: 'jonswap', irregular: { hs_m: 0 } }, Infinity, 100),
      buildSea({ type: 'jonswap', irregular: { components: 2.5 } }, Infinity, 100),
      buildSea({ type: 'pm', direction_deg: 'north' }, Infinity, 100),
      buildSea({ type: 'regular', regular: { period_s: 6 } }, -3, 100),
      buildSea({ type: 'regular', loads: { include_fk_horizontal: 'yes' } }, Infinity, 100),
    ];
    for (const r of bad) {
      expect(r.sea).toBeNull();
      expect(r.issues.length).toBeGreaterThan(0);
      for (const i of r.issues) expect(i.path.length).toBeGreaterThan(0);
    }
    expect(bad[3].issues[0].message).toContain('breaking');
  });

  it('builds irregular seas and calm water; warns about steep seas and short records', () => {
    const j = buildSea({ type: 'jonswap', irregular: { hs_m: 2, tp_s: 8, components: 100, seed: 7 } }, Infinity, 600);
    expect(j.issues).toEqual([]);
    expect(j.sea?.n).toBe(100);
    const p = buildSea({ type: 'pm', irregular: { hs_m: 2, tp_s: 8, components: 100, seed: 7, gamma: 3.3 } }, Infinity, 600);
    expect(p.sea?.derived.gamma).toBe(1);
    const calm = buildSea(undefined, Infinity, 100);
    expect(calm.sea?.kind).toBe('none');
    expect(buildSea({ type: 'none' }, 30, 100).sea?.n).toBe(0);
    const long = buildSea({ type: 'jonswap', irregular: { hs_m: 2, tp_s: 8, components: 20 } }, Infinity, 3600);
    expect(long.warnings.map((w) => w.code)).toContain('sea.record_length');
    const steep = buildSea({ type: 'jonswap', irregular: { hs_m: 6, tp_s: 6 } }, Infinity, 100);
    expect(steep.warnings.map((w) => w.code)).toContain('wave.steepness');
  });
});
