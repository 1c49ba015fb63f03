/**
 * Relative-tolerance assertions. Vitest's toBeCloseTo is absolute (decimal places), useless for
 * forces in meganewtons; these compare |a - e| <= rtol * max(|e|, scale) element-wise.
 */
import { expect } from 'vitest';

export function expectRel(actual: number, expected: number, rtol: number, scale = 0, label = ''): void {
  const tol = rtol * Math.max(Math.abs(expected), scale);
  const err = Math.abs(actual - expected);
  if (!(err <= tol)) {
    expect.fail(`${label ? label + ': ' : ''}${actual} differs from ${expected} by ${err.toExponential(3)} (relative ${(err / Math.max(Math.abs(expected), 1e-300)).toExponential(3)}, allowed ${tol.toExponential(3)})`);
  }
}

/**
 * Element-wise relative check of vectors/matrices; `scale` defaults to the largest |expected|
 * entry so that entries that should be ~0 are compared against the object's magnitude.
 */
export function expectAllRel(actual: ArrayLike<number>, expected: ArrayLike<number> | readonly (readonly number[])[], rtol: number, label = ''): void {
  const flat: number[] = Array.isArray(expected) && Array.isArray(expected[0])
    ? (expected as readonly (readonly number[])[]).flat()
    : Array.from(expected as ArrayLike<number>);
  expect(actual.length, `${label} length`).toBe(flat.length);
  const scale = Math.max(...flat.map(Math.abs));
  for (let i = 0; i < flat.length; i++) expectRel(actual[i], flat[i], rtol, scale, `${label}[${i}]`);
}
