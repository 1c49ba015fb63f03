/**
 * The set-up solvers that replace mathjs on the run path (so the CLI starts without loading it)
 * give bit-identical answers to mathjs's inv and lusolve, and solve their systems.
 */
import { eigs, inv, lusolve } from 'mathjs';
import { describe, expect, it } from 'vitest';
import { fromRows, invert, luSolve, symmetricEigenvalues, toRows } from '../../src/physics/math/linalg.ts';
import { Random } from '../../src/physics/math/random.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';

function randomMatrix(next: () => number, n: number, scale: number[]): number[][] {
  return Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => (next() - 0.5) * scale[i] * scale[j] + (i === j ? 0.01 * scale[i] * scale[j] : 0)));
}

describe('set-up linear algebra (mathjs replicas)', () => {
  it('invert equals mathjs inv bit for bit (random 6x6 and 12x12 with mixed scales) and inverts', () => {
    const rng = new Random(7); const next = () => rng.nextUint32() / 4294967296;
    for (let trial = 0; trial < 200; trial++) {
      const n = trial % 2 ? 6 : 12;
      const scale = Array.from({ length: n }, () => 10 ** Math.floor(next() * 10 - 2));
      const A = randomMatrix(next, n, scale);
      const mine = invert(fromRows(A), n)!;
      expect(Array.from(mine)).toEqual(Array.from(fromRows(inv(A) as number[][])));
      // A A^-1 = I, relative to the scales.
      for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
        let s = 0;
        for (let k = 0; k < n; k++) s += A[i][k] * mine[k * n + j];
        expect(Math.abs(s - (i === j ? 1 : 0))).toBeLessThan(1e-6 * (scale[i] / scale[j]) + 1e-6);
      }
    }
  });

  it("invert equals mathjs on every preset's mass matrix M = M_RB + M_A", () => {
    for (const name of ['free-roll', 'wave-mooring', 'jonswap']) {
      const p = prepareScenario(presetScenario(name));
      if (!p.ok) throw new Error('invalid');
      const M = p.value.built.simulation.model.M;
      expect(Array.from(invert(M, 6)!)).toEqual(Array.from(fromRows(inv(toRows(M, 6)) as number[][])));
    }
  });

  it('luSolve equals mathjs lusolve bit for bit and solves A x = b', () => {
    const rng = new Random(11); const next = () => rng.nextUint32() / 4294967296;
    for (let trial = 0; trial < 300; trial++) {
      const n = 6;
      const scale = Array.from({ length: n }, () => 10 ** Math.floor(next() * 8 - 2));
      const A = randomMatrix(next, n, scale);
      // Pivots that tie within mathjs's tolerance, and a singular system.
      if (trial % 10 === 0) { A[0][0] = 1e3 * scale[0] * scale[0]; A[3][0] = -A[0][0] * (1 + 1e-14); }
      if (trial % 10 === 5) A[2] = A[4].map((v) => v * 0.5);
      const b = Array.from({ length: n }, () => next() - 0.5);
      const mine = luSolve(A, b);
      let theirs: number[] | null;
      try { theirs = (lusolve(A, b) as number[][]).map((r) => r[0]); } catch { theirs = null; }
      if (theirs === null) { expect(mine === null || !mine.every(Number.isFinite)).toBe(true); continue; }
      expect(mine).toEqual(theirs);
    }
  });

  it('singular matrices give null, not garbage', () => {
    expect(invert(new Float64Array(36), 6)).toBeNull();
    const zero = Array.from({ length: 6 }, () => new Array<number>(6).fill(0));
    expect(luSolve(zero, [1, 0, 0, 0, 0, 0])).toBeNull();
  });

  it('symmetricEigenvalues (the radiation fit\'s passivity screen) agrees with mathjs eigs on random symmetric 6x6 matrices, indefinite ones included', () => {
    const rnd = new Random(7);
    for (let trial = 0; trial < 20; trial++) {
      const a = new Float64Array(36);
      for (let i = 0; i < 6; i++) for (let j = i; j < 6; j++) { const v = rnd.uniform(-1, 1); a[i * 6 + j] = v; a[j * 6 + i] = v; }
      const expected = (eigs(toRows(a, 6)).values as number[]).map(Number).sort((x, y) => x - y);
      const got = Array.from(symmetricEigenvalues(Float64Array.from(a), 6)).sort((x, y) => x - y);
      const scale = Math.max(...expected.map(Math.abs));
      got.forEach((v, k) => expect(Math.abs(v - expected[k]) / scale, `trial ${trial}, eigenvalue ${k}`).toBeLessThan(1e-12));
    }
  });
});
