/**
 * The Francis QR eigen-solver (src/physics/math/eigen.ts): eigenpairs satisfy A v = lambda v to
 * rounding, the eigenvalues sum to the trace and match known roots, and it answers on the moored
 * barge's state matrix, where mathjs's eigs does not converge (issue 26).
 */
import { eigs } from 'mathjs';
import { describe, expect, it } from 'vitest';
import { eigenPairs, eigenvalues, notPositiveDefinite, type EigenPair } from '../../src/physics/math/eigen.ts';
import { dampedModes, linearSystem } from '../../src/physics/analysis/linearModes.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { invert } from '../../src/physics/math/linalg.ts';

function residual(a: ArrayLike<number>, n: number, p: EigenPair): number {
  let worst = 0;
  for (let i = 0; i < n; i++) {
    let sr = -(p.re * p.vectorRe[i] - p.im * p.vectorIm[i]), si = -(p.re * p.vectorIm[i] + p.im * p.vectorRe[i]);
    for (let j = 0; j < n; j++) { sr += a[i * n + j] * p.vectorRe[j]; si += a[i * n + j] * p.vectorIm[j]; }
    worst = Math.max(worst, Math.hypot(sr, si));
  }
  return worst;
}

const maxAbs = (a: ArrayLike<number>) => Array.from(a).reduce((m, v) => Math.max(m, Math.abs(v)), 0);

function stateMatrix(preset: string): Float64Array {
  const p = prepareScenario(presetScenario(preset)!);
  if (!p.ok) throw new Error('preset invalid');
  const sys = linearSystem(p.value.built.simulation.model, p.value.built.equilibrium ?? [0, 0, 0, 0, 0, 0]);
  const Minv = invert(sys.M, 6)!;
  const A = new Float64Array(144);
  for (let i = 0; i < 6; i++) {
    for (let j = 0; j < 6; j++) {
      let d = 0, c = 0;
      for (let k = 0; k < 6; k++) { d += Minv[i * 6 + k] * sys.D[k * 6 + j]; c += Minv[i * 6 + k] * sys.C[k * 6 + j]; }
      A[i * 12 + j] = -d; A[i * 12 + 6 + j] = -c;
    }
    A[(6 + i) * 12 + i] = 1;
  }
  return A;
}

describe('eigenPairs', () => {
  it('random matrices of 2-15: A v = lambda v to rounding, the trace is the sum, pairs conjugate', () => {
    let seed = 7;
    const rnd = () => { seed = (seed * 16807) % 2147483647; return seed / 2147483647 - 0.5; };
    for (let t = 0; t < 200; t++) {
      const n = 2 + (t % 14);
      const a = Float64Array.from({ length: n * n }, rnd);
      if (t % 3 === 0) for (let i = 0; i < n; i++) a[i * n + i] = 0;
      const pairs = eigenPairs(a, n);
      let trace = 0, sumRe = 0, sumIm = 0;
      for (let i = 0; i < n; i++) trace += a[i * n + i];
      for (const p of pairs) { sumRe += p.re; sumIm += p.im; expect(residual(a, n, p)).toBeLessThan(1e-12 * Math.max(1, maxAbs(a))); }
      expect(Math.abs(sumRe - trace)).toBeLessThan(1e-12 * n);
      expect(Math.abs(sumIm)).toBeLessThan(1e-12 * n);
    }
  });

  it('the companion matrix of (x - 1)(x - 2)(x^2 + 4): 1, 2, +-2i', () => {
    // x^4 - 3x^3 + 6x^2 - 12x + 8
    const a = Float64Array.from([3, -6, 12, -8, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]);
    const { re, im } = eigenvalues(a, 4);
    const got = Array.from(re, (r, k) => [r, im[k]]).sort((p, q) => p[0] - q[0] || p[1] - q[1]);
    const want = [[0, -2], [0, 2], [1, 0], [2, 0]];
    got.forEach(([r, i], k) => { expect(Math.abs(r - want[k][0])).toBeLessThan(1e-12); expect(Math.abs(i - want[k][1])).toBeLessThan(1e-12); });
  });

  it('defective and zero matrices: a Jordan block, the zero matrix', () => {
    expect(eigenPairs(Float64Array.from([0, 1, 0, 0]), 2).map((p) => [p.re, p.im])).toEqual([[0, 0], [0, 0]]);
    for (const p of eigenPairs(new Float64Array(9), 3)) expect([p.re, p.im]).toEqual([0, 0]);
  });

  it('the moored barge (mooring-offset): mathjs does not converge, this does, to rounding, with six damped modes', () => {
    const A = stateMatrix('mooring-offset');
    const rows = Array.from({ length: 12 }, (_, i) => Array.from(A.subarray(i * 12, i * 12 + 12)));
    expect(() => eigs(rows)).toThrow(/failed to converge/);
    const pairs = eigenPairs(A, 12);
    for (const p of pairs) expect(residual(A, 12, p)).toBeLessThan(1e-13 * maxAbs(A));
    const p = prepareScenario(presetScenario('mooring-offset')!);
    if (!p.ok) throw new Error('preset invalid');
    const modes = dampedModes(linearSystem(p.value.built.simulation.model, p.value.built.equilibrium!));
    expect(modes.map((m) => m.dof).sort()).toEqual(['heave', 'pitch', 'roll', 'surge', 'sway', 'yaw']);
  });

  it('agrees with mathjs where mathjs converges (wave-mooring, free-roll)', () => {
    for (const preset of ['wave-mooring', 'free-roll']) {
      const A = stateMatrix(preset);
      const rows = Array.from({ length: 12 }, (_, i) => Array.from(A.subarray(i * 12, i * 12 + 12)));
      const theirs = (eigs(rows, { eigenvectors: false }).values as unknown as (number | { re: number; im: number })[])
        .map((v) => (typeof v === 'number' ? [v, 0] : [v.re, v.im])).filter(([, i]) => i > 1e-9).sort((a, b) => a[1] - b[1]);
      const { re, im } = eigenvalues(A, 12);
      const ours = Array.from(re, (r, k) => [r, im[k]]).filter(([, i]) => i > 1e-9).sort((a, b) => a[1] - b[1]);
      expect(ours.length).toBe(theirs.length);
      ours.forEach(([r, i], k) => { expect(Math.abs(r - theirs[k][0])).toBeLessThan(1e-9); expect(Math.abs(i - theirs[k][1])).toBeLessThan(1e-9); });
    }
  });
});

describe('notPositiveDefinite', () => {
  it('null for SPD, the first failing pivot otherwise', () => {
    expect(notPositiveDefinite(Float64Array.from([4, 1, 1, 3]), 2)).toBeNull();
    expect(notPositiveDefinite(Float64Array.from([1, 2, 2, 1]), 2)).toMatchObject({ index: 1 });
    expect(notPositiveDefinite(Float64Array.from([-1, 0, 0, 1]), 2)).toMatchObject({ index: 0, pivot: -1 });
  });
});
