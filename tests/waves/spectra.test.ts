import { describe, expect, it } from 'vitest';
import { dnvGamma, jonswapSpectrum, pmCumulativeFraction, pmSpectrum, spectralMoment } from '../../src/physics/waves/spectra';
import { expectRel } from './helpers';

describe('spectra (DNV-RP-C205)', () => {
  it('JONSWAP with gamma = 1 equals PM', () => {
    for (const w of [0.2, 0.5, 0.8, 1, 1.3, 2, 4]) expect(jonswapSpectrum(w, 2.5, 8, 1)).toBe(pmSpectrum(w, 2.5, 8));
  });

  it('PM m0 = Hs^2/16 and peaks at omega_p', () => {
    const hs = 3;
    const tp = 9;
    const m0 = spectralMoment((w) => pmSpectrum(w, hs, tp), 0, 0.05, 20, 20000);
    expectRel(m0, (hs * hs) / 16, 1e-4);
    const wp = (2 * Math.PI) / tp;
    expect(pmSpectrum(wp, hs, tp)).toBeGreaterThan(pmSpectrum(wp * 0.99, hs, tp));
    expect(pmSpectrum(wp, hs, tp)).toBeGreaterThan(pmSpectrum(wp * 1.01, hs, tp));
    // Tz/Tp = 0.711 for PM (DNV): Tz = 2 pi sqrt(m0/m2); m2 diverges slowly, so use T1 = 2 pi m0/m1 = 0.772 Tp
    const m1 = spectralMoment((w) => pmSpectrum(w, hs, tp), 1, 0.05, 60, 60000);
    expectRel((2 * Math.PI * m0) / m1 / tp, 0.772, 3e-3);
    expectRel(pmCumulativeFraction(wp, tp), Math.exp(-1.25), 1e-15);
  });

  it('JONSWAP gamma = 3.3 m0 within the DNV A_gamma approximation (~2 %) of Hs^2/16, T1/Tp per DNV', () => {
    const hs = 2;
    const tp = 8;
    const S = (w: number) => jonswapSpectrum(w, hs, tp, 3.3);
    const m0 = spectralMoment(S, 0, 0.05, 30, 30000);
    expectRel(m0, (hs * hs) / 16, 0.02);
    const m1 = spectralMoment(S, 1, 0.05, 30, 30000);
    const g = 3.3;
    const t1tp = 0.7303 + 0.04936 * g - 0.006556 * g * g + 0.000361 * g * g * g;
    expectRel((2 * Math.PI * m0) / m1 / tp, t1tp, 5e-3);
  });

  it('DNV gamma rule', () => {
    expect(dnvGamma(4, 6)).toBe(5);
    expect(dnvGamma(1, 6)).toBe(1);
    expectRel(dnvGamma(1, 4), Math.exp(5.75 - 1.15 * 4), 1e-14);
  });
});
