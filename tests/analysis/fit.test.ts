/** The least-squares fit at a known frequency, and the omega-list parser. */
import { describe, expect, it } from 'vitest';
import { fitSinusoid, parseOmegaList, phaseDifferenceDeg } from '../../src/physics/analysis/rao.ts';

describe('fitSinusoid', () => {
  it('recovers a sampled sinusoid plus a quadratic trend exactly (to rounding)', () => {
    const w = 0.7, A = 1.3, ph = -2.1;
    const t: number[] = [], y: number[] = [];
    for (let i = 0; i <= 400; i++) {
      const ti = 100 + i * 0.0731;
      t.push(ti);
      y.push(A * Math.cos(w * ti + ph) + 0.4 - 0.01 * (ti - 110) + 2e-4 * (ti - 115) ** 2);
    }
    const f = fitSinusoid(t, y, w);
    expect(Math.abs(f.amplitude - A)).toBeLessThan(1e-10);
    expect(Math.abs(f.phase - ph)).toBeLessThan(1e-10);
    expect(f.rmsResidual).toBeLessThan(1e-10);
    expect(Math.abs(f.re - A * Math.cos(ph))).toBeLessThan(1e-10);
    expect(Math.abs(f.im - A * Math.sin(ph))).toBeLessThan(1e-10);
  });

  it('with trend degree 0 recovers a sinusoid about a constant mean over a non-integer window', () => {
    const t = Array.from({ length: 97 }, (_, i) => i * 0.13);
    const y = t.map((ti) => 0.25 + 0.05 * Math.sin(2.3 * ti));
    const f = fitSinusoid(t, y, 2.3, 0);
    expect(Math.abs(f.amplitude - 0.05)).toBeLessThan(1e-12);
    expect(Math.abs(f.phase + Math.PI / 2)).toBeLessThan(1e-10); // sin = cos(. - 90 deg)
    expect(Math.abs(f.mean - 0.25)).toBeLessThan(1e-12);
  });
});

describe('parseOmegaList and phaseDifferenceDeg', () => {
  it('parses ranges and lists and refuses nonsense', () => {
    expect(parseOmegaList('0.3:2.0:0.1')).toHaveLength(18);
    expect(parseOmegaList('0.3:2.0:0.1')!.at(-1)).toBe(2);
    expect(parseOmegaList('0.5,1,1.5')).toEqual([0.5, 1, 1.5]);
    for (const bad of ['', 'a', '1:0.5:0.1', '0.3:2:0', '-1,2', '1,,2']) expect(parseOmegaList(bad)).toBeNull();
  });
  it('wraps phase differences into (-180, 180]', () => {
    expect(phaseDifferenceDeg(179, -179)).toBeCloseTo(-2, 12);
    expect(phaseDifferenceDeg(-170, 170)).toBeCloseTo(20, 12);
    expect(phaseDifferenceDeg(180, 0)).toBe(180);
  });
});
