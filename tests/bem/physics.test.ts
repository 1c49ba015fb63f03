/**
 * Physical checks of Seakeep's BEM solver on itself (docs/bem.md, "Checks"):
 * - A and B symmetric (to 1e-8 relative: the data set holds the symmetric parts; the raw solve's
 *   asymmetry is measured and shrinks with the panels), B_ii >= 0;
 * - Haskind: excitation from the radiation potentials against diffraction + Froude-Krylov, 1 %;
 * - cross terms that the hull's symmetry forbids below 1e-10 of the diagonal, solving the whole
 *   system (no symmetry used);
 * - the half-immersed sphere's heave added mass converging with the panels to its analytic
 *   infinite-frequency limit, half the displaced mass (Hulme 1982);
 * - finite depth at infinite frequency against the exact image series;
 * - the lid removes the irregular frequency of a box.
 */
import { describe, expect, it } from 'vitest';
import { solveHydrodynamics, type BemDataset, type BemRequest } from '../../src/physics/bem/dataset.ts';
import { panelSet } from '../../src/physics/bem/panels.ts';
import { solveBem } from '../../src/physics/bem/solver.ts';
import { makeFlatPanel, rankineIntegral } from '../../src/physics/bem/rankine.ts';
import { luFactor, luSolve } from '../../src/physics/bem/lu.ts';
import { boxMesh } from '../../src/physics/hull/box.ts';
import { checkMesh } from '../../src/physics/hull/check.ts';
import { wettedPart } from '../../src/physics/hull/clip.ts';
import { translated } from '../../src/physics/hull/mesh.ts';
import { sphereMesh } from '../../src/physics/hull/shapes.ts';

const RHO = 1025, G = 9.81;
const HEADINGS = [0, Math.PI / 4, Math.PI / 2, (3 * Math.PI) / 4, Math.PI];

function solve(req: Partial<BemRequest> & Pick<BemRequest, 'wetted' | 'omega'>): BemDataset {
  const s = solveHydrodynamics({ name: 'test', headings: HEADINGS, depth: Infinity, rho: RHO, g: G, ...req });
  let r = s.next();
  while (!r.done) r = s.next();
  return r.value;
}

const sphere = (nt: number, np: number) => wettedPart(checkMesh('sphere', sphereMesh(5, 0, nt, np)).mesh);
const box = (panel: number) => wettedPart(translated(boxMesh({ length: 42, breadth: 8, depth: 4 }, panel, 3), 0, 0, 3));

describe('reciprocity and damping', () => {
  const ds = solve({ wetted: box(2), omega: [0.3, 0.6, 0.9, 1.2, 1.5, 1.8], lid: true });
  it('A and B are symmetric to 1e-8 relative, and B_ii >= 0', () => {
    for (let k = 0; k < ds.omega.length; k++) {
      for (const m of [ds.addedMass, ds.damping]) {
        for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) {
          const a = m[k * 36 + i * 6 + j], b = m[k * 36 + j * 6 + i];
          expect(Math.abs(a - b)).toBeLessThanOrEqual(1e-8 * Math.max(Math.abs(a), Math.abs(b), 1e-300));
        }
      }
      for (let i = 0; i < 6; i++) expect(ds.damping[k * 36 + i * 7]).toBeGreaterThanOrEqual(-1e-9 * Math.abs(ds.addedMass[k * 36 + i * 7]));
    }
  });
  it('the raw solve is reciprocal to discretisation error, shrinking with the panels (sphere)', () => {
    const coarse = solve({ wetted: sphere(8, 16), omega: [0.5, 1, 1.5] }).asymmetry;
    const fine = solve({ wetted: sphere(16, 32), omega: [0.5, 1, 1.5] }).asymmetry;
    expect(fine).toBeLessThan(coarse);
    expect(fine).toBeLessThan(0.02);
  });
});

describe('Haskind relation', () => {
  for (const depth of [Infinity, 12]) {
    it(`excitation from the radiation potentials equals diffraction + Froude-Krylov within 1 % (sphere, ${Number.isFinite(depth) ? depth + ' m' : 'deep water'})`, () => {
      const ds = solve({ wetted: sphere(12, 24), omega: [0.3, 0.6, 0.9, 1.2, 1.5, 2.0], depth, haskind: true });
      const nh = HEADINGS.length;
      for (let h = 0; h < nh; h++) for (let d = 0; d < 3; d++) {
        let peak = 0;
        const ex = (k: number) => { const o = ((k * nh + h) * 6 + d) * 2; return [ds.froudeKrylov[o] + ds.diffraction[o], ds.froudeKrylov[o + 1] + ds.diffraction[o + 1], ds.haskind![o], ds.haskind![o + 1]]; };
        for (let k = 0; k < ds.omega.length - 1; k++) peak = Math.max(peak, Math.hypot(ex(k)[0], ex(k)[1]));
        if (peak < 1) continue; // a vanishing component (sway in head seas)
        for (let k = 0; k < ds.omega.length - 1; k++) {
          const [a, b, c, e] = ex(k);
          expect(Math.hypot(a - c, b - e) / peak, `dof ${d} heading ${h} omega ${ds.omega[k]}`).toBeLessThan(0.01);
        }
      }
    });
  }
});

describe('symmetry', () => {
  it('cross terms that the xz and yz symmetry forbid are below 1e-10 of the diagonal, solving the whole system', () => {
    const ps = panelSet(box(2), null);
    const gen = solveBem({ panels: ps, symmetry: { xz: false, yz: false }, omega: [0.8], headings: [0.7], depth: Infinity, rho: RHO, g: G, rotationCentre: [0, 0, 0] });
    let r = gen.next();
    while (!r.done) r = gen.next();
    const f = r.value.frequencies[0];
    // Allowed couplings of a doubly symmetric hull: (surge, pitch), (sway, roll), (sway, yaw), (roll, yaw).
    const allowed = new Set(['0,4', '1,3', '1,5', '3,5']);
    for (const m of [f.addedMass, f.damping]) {
      for (let i = 0; i < 6; i++) for (let j = i + 1; j < 6; j++) {
        if (allowed.has(`${i},${j}`)) continue;
        const scale = Math.sqrt(Math.abs(m[i * 7] * m[j * 7]));
        expect(Math.abs(m[i * 6 + j]), `(${i}, ${j})`).toBeLessThan(1e-10 * scale);
        expect(Math.abs(m[j * 6 + i]), `(${j}, ${i})`).toBeLessThan(1e-10 * scale);
      }
    }
  });
  it('using the symmetry gives the whole system\'s result', () => {
    const ps = panelSet(box(2), null);
    const run = (xz: boolean, yz: boolean) => {
      const gen = solveBem({ panels: ps, symmetry: { xz, yz }, omega: [0.8], headings: [0.7], depth: Infinity, rho: RHO, g: G, rotationCentre: [0, 0, 0] });
      let r = gen.next();
      while (!r.done) r = gen.next();
      return r.value.frequencies[0];
    };
    const full = run(false, false), quarter = run(true, true);
    for (let k = 0; k < 36; k++) {
      expect(Math.abs(full.addedMass[k] - quarter.addedMass[k])).toBeLessThan(1e-9 * Math.abs(full.addedMass[14]) * 100);
      expect(Math.abs(full.damping[k] - quarter.damping[k])).toBeLessThan(1e-9 * Math.abs(full.damping[14]) * 100);
    }
    for (let k = 0; k < 12; k++) expect(Math.abs(full.diffraction[k] - quarter.diffraction[k])).toBeLessThan(1e-9 * Math.abs(full.diffraction[4]) * 100);
  });
});

describe('sphere heave added mass', () => {
  it('converges with the panels to the analytic infinite-frequency limit, half the displaced mass', () => {
    const half = 0.5 * RHO * (2 / 3) * Math.PI * 125;
    // The source method converges slowly here (the potential must vanish on the free surface at
    // infinite frequency): 3.9 %, 3.0 %, 1.7 % above the limit with 144, 400 and 1600 panels.
    const errors = [[12, 24], [20, 40], [40, 80]].map(([nt, np]) => {
      const ds = solve({ wetted: sphere(nt, np), omega: [], headings: [] });
      return Math.abs(ds.addedMass[(ds.omega.length - 1) * 36 + 14] / half - 1);
    });
    expect(errors[1]).toBeLessThan(errors[0]);
    expect(errors[2]).toBeLessThan(errors[1]);
    expect(errors[2]).toBeLessThan(0.02);
  });
});

describe('finite depth at infinite frequency', () => {
  it('matches the exact image series (phi = 0 on the surface, no flux through the bottom) within 1.5 %', () => {
    const h = 10, wet = box(2);
    const ds = solve({ wetted: wet, omega: [], headings: [], depth: h });
    const a33 = ds.addedMass[(ds.omega.length - 1) * 36 + 14];
    // Direct solve with the images zeta + 2hm (sign (-1)^m) and -zeta + 2hm (sign (-1)^(m+1)).
    const ps = panelSet(wet, null);
    const n = ps.count, M = 40;
    const flat = Array.from({ length: n }, (_, p) => {
      const f = makeFlatPanel();
      f.nv = ps.nv[p]; f.v.set(ps.v.subarray(12 * p, 12 * p + 12));
      f.cx = ps.c[3 * p]; f.cy = ps.c[3 * p + 1]; f.cz = ps.c[3 * p + 2];
      f.nx = ps.n[3 * p]; f.ny = ps.n[3 * p + 1]; f.nz = ps.n[3 * p + 2];
      f.area = ps.area[p]; f.radius = ps.radius[p];
      return f;
    });
    const K = new Float64Array(2 * n * n), S = new Float64Array(n * n), t = new Float64Array(4);
    for (let i = 0; i < n; i++) {
      const [x, y, z] = [ps.c[3 * i], ps.c[3 * i + 1], ps.c[3 * i + 2]], [nx, ny, nz] = [ps.n[3 * i], ps.n[3 * i + 1], ps.n[3 * i + 2]];
      for (let j = 0; j < n; j++) {
        let s = 0, d = 0;
        for (let m = -M; m <= M; m++) {
          for (const [a, sg] of [[1, m % 2 === 0 ? 1 : -1], [-1, m % 2 === 0 ? -1 : 1]]) {
            // image of zeta at a zeta + 2 h m: the field point moved to (z - 2 h m) / a
            const self = a === 1 && m === 0;
            rankineIntegral(flat[j], x, y, (z - 2 * h * m) / a, self && i === j, t);
            s += sg * t[0]; d += sg * (nx * t[1] + ny * t[2] + (nz * t[3]) / a);
          }
        }
        K[2 * (i * n + j)] = d; S[i * n + j] = s;
      }
      K[2 * (i * n + i)] -= 2 * Math.PI;
    }
    const lu = luFactor(K, n);
    const rhs = new Float64Array(2 * n);
    for (let i = 0; i < n; i++) rhs[2 * i] = ps.n[3 * i + 2];
    luSolve(lu, rhs);
    let exact = 0;
    for (let i = 0; i < n; i++) { let phi = 0; for (let j = 0; j < n; j++) phi += S[i * n + j] * rhs[2 * j]; exact -= RHO * phi * ps.n[3 * i + 2] * ps.area[i]; }
    expect(Math.abs(a33 / exact - 1)).toBeLessThan(0.015);
  });
});

describe('irregular frequencies', () => {
  it('the box has a spurious peak near its first irregular frequency (2.17 rad/s) without a lid, none with it', () => {
    const omega = [1.9, 2.0, 2.1, 2.15, 2.2, 2.25, 2.3, 2.4];
    const bare = solve({ wetted: box(1), omega, headings: [] });
    const lid = solve({ wetted: box(1), omega, headings: [], lid: true });
    expect(bare.warnings.some((w) => w.code === 'bem.irregular_frequency')).toBe(true);
    expect(lid.warnings.some((w) => w.code === 'bem.irregular_frequency')).toBe(false);
    // Second differences of B33 over the sweep: a spike without the lid, smooth with it.
    const rough = (ds: BemDataset) => {
      let worst = 0, peak = 0;
      for (let k = 0; k < omega.length; k++) peak = Math.max(peak, Math.abs(ds.damping[k * 36 + 14]));
      for (let k = 1; k + 1 < omega.length; k++) worst = Math.max(worst, Math.abs(ds.damping[(k - 1) * 36 + 14] - 2 * ds.damping[k * 36 + 14] + ds.damping[(k + 1) * 36 + 14]));
      return worst / peak;
    };
    expect(rough(bare)).toBeGreaterThan(5 * rough(lid));
  });
});
