/**
 * Validity warnings of the database excitation with a sea: a deep-water database (the built-in
 * barge's) in finite depth warns only for the waves that feel the bottom (kh < pi), with their
 * share of the energy and how far their wavenumber is from deep water's.
 */
import { describe, expect, it } from 'vitest';
import { bemExcitationWarnings } from '../../src/physics/hydro/bemExcitation.ts';
import { builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';
import { irregularSea, regularSea } from '../../src/physics/waves/sea.ts';

const db = builtinBargeDatabase(3);
const depthWarning = (sea: ReturnType<typeof regularSea>, d = db) => bemExcitationWarnings(sea, d).find((w) => w.code === 'hydro.depth_mismatch');

describe('hydro.depth_mismatch', () => {
  it('a 6 s wave in 40 m (kh about 4.5) is deep water: no warning', () => {
    const sea = regularSea({ amplitude_m: 0.5, period_s: 6, direction_deg: 0, depth_m: 40 });
    expect(sea.k[0] * 40).toBeGreaterThan(Math.PI);
    expect(depthWarning(sea)).toBeUndefined();
  });

  it('an 11 s wave in 40 m feels the bottom: the warning gives its energy share and wavenumber excess', () => {
    const sea = regularSea({ amplitude_m: 0.5, period_s: 11, direction_deg: 0, depth_m: 40 });
    const w = depthWarning(sea);
    expect(w).toBeDefined();
    const excess = 100 * (sea.k[0] * sea.g / (sea.omega[0] * sea.omega[0]) - 1);
    expect(excess).toBeGreaterThan(5);
    expect(w!.message).toContain('100.0 % of the wave energy');
    expect(w!.message).toContain(`wavenumber ${excess.toFixed(1)} % above deep water's`);
  });

  it('an irregular sea: the share of the energy below kh = pi, between 0 and 100 %', () => {
    const sea = irregularSea({ spectrum: 'jonswap', hs_m: 2, tp_s: 11, direction_deg: 0, depth_m: 40, components: 100, seed: 1 });
    let shallow = 0, total = 0;
    for (let i = 0; i < sea.n; i++) {
      const e = sea.amplitude[i] ** 2;
      total += e;
      if (sea.k[i] * 40 < Math.PI) shallow += e;
    }
    expect(shallow / total).toBeGreaterThan(0.05);
    expect(shallow / total).toBeLessThan(0.95);
    expect(depthWarning(sea)!.message).toContain(`${(100 * shallow / total).toFixed(1)} % of the wave energy`);
  });

  it('an 8 s wave in 40 m feels the bottom (kh < pi) but its wavenumber is only 1.2 % off: below the 2 % at which it is worth a warning', () => {
    const sea = regularSea({ amplitude_m: 0.5, period_s: 8, direction_deg: 0, depth_m: 40 });
    expect(sea.k[0] * 40).toBeLessThan(Math.PI);
    const excess = sea.k[0] * sea.g / (sea.omega[0] * sea.omega[0]) - 1;
    expect(excess).toBeGreaterThan(0.005);
    expect(excess).toBeLessThan(0.02);
    expect(depthWarning(sea)).toBeUndefined();
  });

  it('a database of finite depth in another depth warns whatever the waves', () => {
    const sea = regularSea({ amplitude_m: 0.5, period_s: 6, direction_deg: 0, depth_m: 40 });
    expect(depthWarning(sea, { ...db, waterDepth_m: 60 })!.message).toMatch(/computed for water depth 60 m, the sea has 40 m/);
    expect(depthWarning(sea, { ...db, waterDepth_m: 40 })).toBeUndefined();
  });
});
