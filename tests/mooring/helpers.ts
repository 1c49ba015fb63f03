import { readFileSync } from 'node:fs';
import { expect } from 'vitest';

/** |actual - expected| <= rtol |expected| (+ atol, for values that may be 0). */
export function expectRel(actual: number, expected: number, rtol: number, atol = 0, what = ''): void {
  const err = Math.abs(actual - expected);
  const ok = Number.isFinite(actual) && err <= rtol * Math.abs(expected) + atol;
  if (!ok) {
    expect.fail(`${what} expected ${expected} got ${actual} (rel err ${(err / Math.abs(expected)).toExponential(2)}, rtol ${rtol}, atol ${atol})`);
  }
}

export interface CaseInputs { XF: number; ZF: number; L: number; EA: number; W: number; CB: number; EA_mode: string }
export interface MoorPyOut {
  HF: number; VF: number; HA: number; VA: number; LBot: number; ProfileType: number; T_fairlead: number;
  stiffnessB: number[][];
  profile: { s: number[]; X: number[]; Z: number[]; Te: number[] };
  profile_jonkman_nodes?: { X: number[]; Z: number[]; Te: number[] };
}
export interface RefCase {
  id: string; description: string; inputs: CaseInputs; moorpy: MoorPyOut;
  report_formula: { status: string; H?: number; V?: number };
}
export interface SweepRow { XF: number; HF: number; VF: number; T: number; LBot: number; ProfileType: number; kHH: number }
export interface Sweep { ZF: number; L: number; W: number; EA: number; rows: SweepRow[] }
export interface RefFile { cases: RefCase[]; span_sweeps: Sweep[]; EA_rigid: number }

export function loadReference(): RefFile {
  const url = new URL('../reference/catenary_cases.json', import.meta.url);
  return JSON.parse(readFileSync(url, 'utf8')) as RefFile;
}

/** Small deterministic PRNG (mulberry32) for the random-geometry tests. */
export function prng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
