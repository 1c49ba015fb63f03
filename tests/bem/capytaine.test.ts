/**
 * Seakeep's BEM solver against Capytaine 3.0.0 on the same panels (scripts/bem/referenceCases.ts:
 * a sphere, a box barge with a lid, R/V Gunnerus from its vessels.js specification with a lid; deep
 * water and finite depth; references made by scripts/bem/capytaine_reference.py). Over 0.3-2.0
 * rad/s: every non-zero term of A and B, and every excitation amplitude, within 2 % of that
 * term's peak; the excitation phase within 2 deg where the amplitude is at least 10 % of its peak.
 *
 * In finite depth the phase is compared where k h < 3. In deeper water than that (k h >= 3,
 * e^{-2kh} < 0.25 %), where Capytaine and Seakeep part; at k h >= 5 Seakeep is checked
 * against it instead: Capytaine's finite-depth heave phase of the box departs from its own deep
 * value by up to 2.5 deg at k h = 6 (docs/bem.md, "Checks"). A(infinity) in finite depth is
 * checked in tests/bem/physics.test.ts against the exact image series.
 */
import { describe, expect, it } from 'vitest';
import { compare, readCapytaineReference, solveCase, type CaseComparison } from '../../scripts/bem/compareCapytaine.ts';
import { referenceCases } from '../../scripts/bem/referenceCases.ts';
import { waveNumber } from '../../src/physics/waves/dispersion.ts';
import type { CapytaineConventionData } from '../../src/physics/hydro/convention.ts';
import { panelSet } from '../../src/physics/bem/panels.ts';
import { readReference } from '../helpers/reference.ts';

const CASES = referenceCases();
const solved = new Map<string, CapytaineConventionData>();
const solve = (name: string) => {
  let s = solved.get(name);
  if (!s) { s = solveCase(CASES.find((c) => c.name === name)!).data; solved.set(name, s); }
  return s;
};

function report(r: CaseComparison): string {
  const top = (l: { what: string; error: number }[], unit: string, k: number) => (l[0] ? `${l[0].what} ${(l[0].error * k).toFixed(2)} ${unit}` : '-');
  return `${r.name}: A ${top(r.added, '%', 100)}, B ${top(r.damping, '%', 100)}, |X| ${top(r.excitation, '%', 100)}, phase ${top(r.phaseDeg, 'deg', 1)}`;
}

describe('BEM against Capytaine 3.0.0 on the same meshes', () => {
  it('the reference meshes are the panels the cases make now (else: regenerate the references)', () => {
    const file = readReference<{ cases: { name: string; hull: number[][][]; lid: number[][][] }[] }>('bem/capytaine/meshes.json');
    for (const c of CASES) {
      const f = file.cases.find((x) => x.name === c.name)!;
      const ps = panelSet(c.wetted, c.lid);
      expect(f.hull.length + f.lid.length, c.name).toBe(ps.count);
      [...f.hull, ...f.lid].forEach((panel, p) => panel.forEach((v, k) => v.forEach((x, d) => {
        expect(Math.abs(x - ps.v[12 * p + 3 * k + d])).toBeLessThan(1e-9);
      })));
    }
  });
  for (const c of CASES) {
    it(`${c.name} (${c.description})`, () => {
      const ref = readCapytaineReference(c.name);
      const mine = solve(c.name);
      const r = compare(c.name, mine, ref, 0, Number.isFinite(c.depth) ? (w) => waveNumber(w, c.depth, ref.g) * c.depth < 3 : undefined);
      console.log(report(r));
      expect(r.added.length).toBeGreaterThanOrEqual(3);
      for (const t of r.added) expect(t.error, `A${t.what}`).toBeLessThan(0.02);
      for (const t of r.damping) expect(t.error, `B${t.what}`).toBeLessThan(0.02);
      for (const t of r.excitation) expect(t.error, `|X| ${t.what}`).toBeLessThan(0.02);
      for (const t of r.phaseDeg) expect(t.error, `phase ${t.what}`).toBeLessThan(2);
      if (!Number.isFinite(c.depth)) for (const t of r.addedInfinite) expect(t.error, `A_inf${t.what}`).toBeLessThan(0.02);
    }, 240_000); // the finite-depth ship takes 17 s alone here, more beside the rest of the suite
  }
  it('in finite depth where k h >= 5 (e^{-2kh} < 5e-5), the heave excitation phase is the deep-water one (within 1 deg; Capytaine\'s box departs 2.5 deg)', () => {
    for (const [fd, deep, depth] of [['box_h15', 'box_deep', 15], ['gunnerus_h20', 'gunnerus_deep', 20], ['sphere_h12', 'sphere_deep', 12]] as const) {
      const a = solve(fd), b = solve(deep);
      const r = compare(fd, a, b, 0, (w) => waveNumber(w, depth, a.g) * depth >= 5);
      const heave = r.phaseDeg.filter((t) => t.what.startsWith('heave'));
      expect(heave.length).toBeGreaterThan(0);
      for (const t of heave) expect(t.error, `${fd} phase ${t.what}`).toBeLessThan(1);
    }
  }, 240_000);
});
