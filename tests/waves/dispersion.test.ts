import { describe, expect, it } from 'vitest';
import { groupSpeed, omegaFromK, periodFromWavelength, waveNumber, wavelengthFromPeriod } from '../../src/physics/waves/dispersion';
import { expectRel } from './helpers';

const g = 9.81;

describe('dispersion omega^2 = g k tanh(k h)', () => {
  it('deep water is exact: k = omega^2/g for h = Infinity and for large kh', () => {
    for (const w of [0.1, 0.5, 1, 2, 5, 20]) {
      expect(waveNumber(w, Infinity, g)).toBe((w * w) / g);
      if (((w * w) / g) * 1e4 > 20) expect(waveNumber(w, 1e4, g)).toBe((w * w) / g);
    }
    expectRel(wavelengthFromPeriod(10, Infinity, g), (g * 100) / (2 * Math.PI), 1e-14);
  });

  it('satisfies the relation to machine precision for all depths', () => {
    for (const h of [0.1, 1, 3.5, 10, 50, 200]) {
      for (const w of [0.01, 0.1, 0.3, 0.7, 1, 1.5, 3, 8]) {
        const k = waveNumber(w, h, g);
        expectRel(g * k * Math.tanh(k * h), w * w, 1e-13, 0, `h=${h} w=${w}`);
      }
    }
  });

  it('shallow-water limit k -> omega/sqrt(g h) and finite-depth inverse', () => {
    const h = 2;
    const w = 0.02; // kh ~ 0.01
    const k = waveNumber(w, h, g);
    expectRel(k, w / Math.sqrt(g * h), 1e-4);
    // group speed -> phase speed -> sqrt(gh)
    expectRel(groupSpeed(w, h, g), Math.sqrt(g * h), 1e-4);
    expectRel(groupSpeed(1, Infinity, g), g / 2, 1e-14);
    // inverse helpers round-trip
    for (const hh of [3, 10, Infinity]) {
      const lam = wavelengthFromPeriod(7, hh, g);
      expectRel(periodFromWavelength(lam, hh, g), 7, 1e-12);
      expectRel(omegaFromK((2 * Math.PI) / lam, hh, g), (2 * Math.PI) / 7, 1e-12);
    }
  });

  it('returns 0 for omega = 0', () => {
    expect(waveNumber(0, 10, g)).toBe(0);
  });
});
