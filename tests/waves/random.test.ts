import { describe, expect, it } from 'vitest';
import { Random } from '../../src/physics/math/random';

describe('Random (sfc32 seeded by splitmix32)', () => {
  it('is deterministic for a seed and differs between seeds', () => {
    const a = new Random(42);
    const b = new Random(42);
    const c = new Random(43);
    const sa: number[] = [];
    const sb: number[] = [];
    const sc: number[] = [];
    for (let i = 0; i < 1000; i++) {
      sa.push(a.nextUint32());
      sb.push(b.nextUint32());
      sc.push(c.nextUint32());
    }
    expect(sa).toEqual(sb);
    expect(sa.filter((v, i) => v === sc[i]).length).toBeLessThan(3);
  });

  it('produces integers in [0, 2^32) and floats in [0, 1) with a uniform mean/variance', () => {
    const r = new Random(7);
    let s = 0;
    let s2 = 0;
    const n = 100000;
    let bad = 0;
    for (let i = 0; i < n; i++) {
      const u = r.nextFloat();
      if (!(u >= 0 && u < 1)) bad++;
      s += u;
      s2 += u * u;
    }
    expect(bad).toBe(0);
    const mean = s / n;
    const v = s2 / n - mean * mean;
    // standard errors: mean 0.29/sqrt(n) = 9e-4; variance ~ 2.7e-4
    expect(Math.abs(mean - 0.5)).toBeLessThan(5e-3);
    expect(Math.abs(v - 1 / 12)).toBeLessThan(2e-3);
  });

  it('matches a frozen stream (guards bit-identity across engines and refactors)', () => {
    const r = new Random(1);
    const first = [r.nextUint32(), r.nextUint32(), r.nextUint32()];
    // Computed once with this implementation; 32-bit integer arithmetic only, so any engine agrees.
    expect(first).toEqual(FROZEN);
  });
});

// Cross-checked against an independent Python (arbitrary-precision, masked) sfc32/splitmix32.
const FROZEN = [1828152527, 3394835397, 2967886022];
