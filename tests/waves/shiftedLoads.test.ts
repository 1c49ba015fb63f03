/**
 * shiftedLoads (the seakeeping frame's loads in one pass: the phases turned to the slow position as
 * they are summed) is shiftPhases and then framedLoads, bit for bit: the same operations in the same
 * order, so a run's motions do not move (tests/twin/examples.test.ts, tests/twin/runShortcuts.test.ts
 * check that on whole runs). Every branch: no offset, the series and the direct sine beyond
 * |eps| = 0.5, each drift mode.
 */
import { describe, expect, it } from 'vitest';
import { framedLoads, shiftedLoads, shiftPhases } from '../../src/physics/waves/frameLoads.ts';
import { Random } from '../../src/physics/math/random.ts';

describe('shiftedLoads', () => {
  it('equals shiftPhases then framedLoads to the bit, and leaves the phases as they were', () => {
    const rng = new Random(11);
    const n = 57;
    const u = (len: number, a = 1) => Float64Array.from({ length: len }, () => a * (rng.nextFloat() - 0.5));
    const k = Float64Array.from({ length: n }, () => 0.02 + 0.6 * rng.nextFloat());
    const dir = u(n, 6);
    const cosDir = dir.map(Math.cos), sinDir = dir.map(Math.sin);
    const theta = u(n, 40);
    const ct = theta.map(Math.cos), st = theta.map(Math.sin);
    const cc = u(6 * n, 1e6), ss = u(6 * n, 1e6), amp = u(n, 2), T = u(3 * n, 1e4);
    let beyond = 0;
    for (const d of [[0, 0], [0.02, -0.01], [0.4, 0.3], [2.5, -1.5]]) {
      const off = Float64Array.from(d);
      for (let i = 0; i < n; i++) if (Math.abs(k[i] * (d[0] * cosDir[i] + d[1] * sinDir[i])) > 0.5) beyond++;
      for (const mode of [0, 1, 2]) {
        const c1 = Float64Array.from(ct), s1 = Float64Array.from(st), want = new Float64Array(9), got = new Float64Array(9);
        shiftPhases(n, k, cosDir, sinDir, off, c1, s1, new Float64Array(3));
        framedLoads(n, c1, s1, cc, ss, amp, T, mode, want);
        const c2 = Float64Array.from(ct), s2 = Float64Array.from(st);
        shiftedLoads(n, k, cosDir, sinDir, off, c2, s2, cc, ss, amp, T, mode, new Float64Array(3), got);
        expect(Array.from(got)).toEqual(Array.from(want));
        expect(Array.from(c2)).toEqual(Array.from(ct));
        expect(Array.from(s2)).toEqual(Array.from(st));
        if (mode === 2 && (d[0] !== 0 || d[1] !== 0)) expect(got[6]).not.toBe(0);
      }
    }
    expect(beyond).toBeGreaterThan(0);
  });
});
