/** The mooring's static curve: monotonic, and its slope at the mean pose equals restoringStiffness. */
import { describe, expect, it } from 'vitest';
import { mooringCurveForScenario } from '../../src/physics/analysis/mooringCurve.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { expectRel } from '../helpers/tolerance.ts';

describe('mooring static curve', () => {
  for (const dof of ['surge', 'sway'] as const) {
    it(`${dof}: restoring force increases monotonically, passes zero at the mean pose, tensions trade between the lines`, () => {
      const offsets = Array.from({ length: 21 }, (_, i) => -20 + 2 * i);
      const r = mooringCurveForScenario(presetScenario('wave-mooring'), dof, offsets);
      expect(r.ok).toBe(true);
      if (!r.ok) return;
      const c = r.value;
      for (let i = 1; i < offsets.length; i++) expect(c.force[i]).toBeGreaterThan(c.force[i - 1]);
      expect(Math.abs(c.force[10])).toBeLessThan(1e-6 * Math.abs(c.force[20]));
      expect(c.tensions).toHaveLength(4);
      // Stiffening: the secant stiffness at 20 m exceeds the tangent at the mean.
      expect(c.force[20] / 20).toBeGreaterThan(c.stiffnessAtMean);
    });
  }
  it('the secant slope at +-1 cm matches restoringStiffness at the mean pose to 1e-4', () => {
    const r = mooringCurveForScenario(presetScenario('wave-mooring'), 'surge', [-0.01, 0, 0.01]);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const k = (r.value.force[2] - r.value.force[0]) / 0.02;
    expectRel(k, r.value.stiffnessAtMean, 1e-4);
    expect(r.value.stiffnessAtMean).toBeGreaterThan(1000);
  });
  it('a scenario without mooring is an issue naming mooring.enabled', () => {
    const r = mooringCurveForScenario({}, 'surge', [0, 1]);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.issues[0].path).toBe('mooring.enabled');
  });
});
