/**
 * The free-surface Green function's building blocks against independent evaluations:
 * - the wave-part integrals F and F_A (table and far-field series) against scipy quadrature of
 *   their definitions (tests/reference/bem/green_function.json, scripts/bem/green_reference.py);
 * - the exact Rankine panel integrals against brute-force quadrature, and their far-field rule;
 * - the complex LU against a direct product.
 */
import { describe, expect, it } from 'vitest';
import { greenTable, waveIntegrals } from '../../src/physics/bem/greenFunction.ts';
import { makeFlatPanel, rankineIntegral } from '../../src/physics/bem/rankine.ts';
import { luFactor, luSolve } from '../../src/physics/bem/lu.ts';
import { expE1, hankelAsymptotic } from '../../src/physics/bem/special.ts';
import { readReference } from '../helpers/reference.ts';

interface GreenRef { points: { A: number; B: number; F: number; F_A: number }[] }

describe('wave-part integrals F(A, B), F_A(A, B)', () => {
  const ref = readReference<GreenRef>('bem/green_function.json');
  const table = greenTable();
  const out = new Float64Array(4);
  it('match direct quadrature of their definitions at 131 points (table and far-field series)', () => {
    let worstF = 0, worstFA = 0;
    for (const p of ref.points) {
      waveIntegrals(table, p.A, p.B, out);
      worstF = Math.max(worstF, Math.abs(out[0] - p.F));
      if (p.A > 0) worstFA = Math.max(worstFA, Math.abs(out[1] - p.F_A) / Math.max(1, Math.abs(p.F_A)));
    }
    expect(worstF).toBeLessThan(1e-5);
    expect(worstFA).toBeLessThan(5e-5);
  });
  it('F_B = F + 1/r1 is consistent with a finite difference of the table', () => {
    for (const [A, B] of [[0.7, -0.4], [3, -2], [12, -0.3]]) {
      const h = 1e-4;
      waveIntegrals(table, A, B + h, out); const fp = out[0];
      waveIntegrals(table, A, B - h, out); const fm = out[0];
      waveIntegrals(table, A, B, out);
      const fb = (fp - fm) / (2 * h);
      expect(Math.abs(fb - (out[0] + 1 / Math.hypot(A, B)))).toBeLessThan(2e-4);
    }
  });
  it('the far-field Bessel functions and e^z E1(z) agree with series values', () => {
    const h = new Float64Array(4);
    hankelAsymptotic(20, h);
    // J0(20), Y0(20), J1(20), Y1(20) (A&S tables)
    expect(Math.abs(h[0] - 0.1670246643)).toBeLessThan(1e-9);
    expect(Math.abs(h[1] - 0.0626405968)).toBeLessThan(1e-9);
    expect(Math.abs(h[2] - 0.0668331242)).toBeLessThan(1e-9);
    expect(Math.abs(h[3] + 0.1655116144)).toBeLessThan(1e-9);
    const e = new Float64Array(2);
    // e^z E1(z) from scipy.special.exp1 at three points (series, continued fraction, cut)
    for (const [re, im, er, ei] of [[-0.3, 0.2, 0.4367200872832046, -1.6658131616705998], [-10, 20, -0.01862126783283168, -0.041542653360310815], [-29, 0.5, -0.03575224875066821, -0.0006402814935643486]]) {
      expE1(re, im, e);
      expect(Math.hypot(e[0] - er, e[1] - ei)).toBeLessThan(1e-12 * Math.hypot(er, ei) + 1e-15);
    }
  });
});

describe('Rankine panel integrals', () => {
  const p = makeFlatPanel();
  const th = 0.4;
  const rot = (q: number[]) => [q[0], q[1] * Math.cos(th) - q[2] * Math.sin(th), q[1] * Math.sin(th) + q[2] * Math.cos(th) + 0.3];
  [[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]].map(rot).forEach((q, i) => p.v.set(q, 3 * i));
  p.nv = 4;
  const c = rot([1, 0.5, 0]);
  p.cx = c[0]; p.cy = c[1]; p.cz = c[2];
  p.nx = 0; p.ny = -Math.sin(th); p.nz = Math.cos(th); p.area = 2; p.radius = Math.hypot(1, 0.5);
  const brute = (x: number[]) => {
    let s = 0; const g = [0, 0, 0]; const N = 400;
    for (let i = 0; i < N; i++) for (let j = 0; j < N; j++) {
      const q = rot([(i + 0.5) * 2 / N, (j + 0.5) / N, 0]);
      const d = [x[0] - q[0], x[1] - q[1], x[2] - q[2]];
      const r = Math.hypot(d[0], d[1], d[2]), w = 2 / (N * N);
      s += w / r;
      for (let k = 0; k < 3; k++) g[k] -= (w * d[k]) / (r * r * r);
    }
    return [s, ...g];
  };
  const out = new Float64Array(4);
  it('match brute-force quadrature near a tilted quadrilateral (potential and gradient)', () => {
    for (const x of [[1.2, 0.3, 1.0], [-0.5, 0.2, 0.4], [3, 2, -1], [0.7, 0.9, 0.1]]) {
      rankineIntegral(p, x[0], x[1], x[2], false, out);
      const b = brute(x);
      for (let k = 0; k < 4; k++) expect(Math.abs(out[k] - b[k])).toBeLessThan(2e-4 * Math.max(1, Math.abs(b[0])));
    }
  });
  it('on its own centroid: the closed form of a 2 x 1 rectangle, and no normal derivative', () => {
    rankineIntegral(p, c[0], c[1], c[2], true, out);
    const r = Math.hypot(1, 0.5);
    expect(Math.abs(out[0] - 2 * (Math.log((r + 0.5) / (r - 0.5)) + 0.5 * Math.log((r + 1) / (r - 1))))).toBeLessThan(1e-12);
    expect(Math.abs(out[1] * p.nx + out[2] * p.ny + out[3] * p.nz)).toBeLessThan(1e-12);
  });
  it('the one-point rule beyond 7 panel radii is within 0.6 % of the exact integral (0.47 % along the long side)', () => {
    const x = [c[0] + 7.05 * p.radius, c[1], c[2]];
    rankineIntegral(p, x[0], x[1], x[2], false, out);
    const b = brute(x);
    expect(Math.abs(out[0] - b[0]) / b[0]).toBeLessThan(6e-3);
  });
});

describe('complex LU', () => {
  it('solves a random complex system to round-off', () => {
    const n = 40;
    let seed = 1;
    const rnd = () => { seed = (seed * 16807) % 2147483647; return seed / 2147483647 - 0.5; };
    const a = new Float64Array(2 * n * n);
    for (let i = 0; i < a.length; i++) a[i] = rnd();
    for (let i = 0; i < n; i++) a[2 * (i * n + i)] += 4;
    const x = new Float64Array(2 * n);
    for (let i = 0; i < x.length; i++) x[i] = rnd();
    const b = new Float64Array(2 * n);
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
      const ar = a[2 * (i * n + j)], ai = a[2 * (i * n + j) + 1];
      b[2 * i] += ar * x[2 * j] - ai * x[2 * j + 1];
      b[2 * i + 1] += ar * x[2 * j + 1] + ai * x[2 * j];
    }
    const lu = luFactor(Float64Array.from(a), n);
    luSolve(lu, b);
    for (let i = 0; i < x.length; i++) expect(Math.abs(b[i] - x[i])).toBeLessThan(1e-12);
  });
});

describe('finite-depth Green function', () => {
  it('the far images read from the per-frequency table equal their direct sums within 5e-6', async () => {
    const { finiteDepthGreen } = await import('../../src/physics/bem/finiteDepth.ts');
    const { waveNumber } = await import('../../src/physics/waves/dispersion.ts');
    const h = 20, rMax = 45, tMax = 4;
    const tab = finiteDepthGreen(h, rMax, tMax), direct = finiteDepthGreen(h);
    const a = new Float64Array(6), b = new Float64Array(6);
    for (const omega of [0.3, 1.0, 2.0, Infinity]) {
      const K = omega === Infinity ? Infinity : (omega * omega) / 9.81;
      const k0 = omega === Infinity ? 0 : waveNumber(omega, h, 9.81);
      tab.prepare(K, k0); direct.prepare(K, k0);
      let worst = 0, scale = 0;
      for (let k = 1; k < 400; k++) {
        const R = (k * 0.1137) % rMax, z = -((k * 0.37) % tMax), zeta = -((k * 0.53) % tMax);
        tab.wave(R, z, zeta, a); direct.wave(R, z, zeta, b);
        for (let c = 0; c < 6; c++) { worst = Math.max(worst, Math.abs(a[c] - b[c])); scale = Math.max(scale, Math.abs(b[c])); }
      }
      expect(worst / scale, `omega ${omega}`).toBeLessThan(5e-6);
    }
  });
});
