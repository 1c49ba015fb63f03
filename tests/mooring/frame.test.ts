/**
 * The single-body catenary mooring in the seakeeping frame (issue 25h, docs/hydrodynamics.md §4.6):
 * wave-mooring's frame predicts the time domain's first harmonic (tests/helpers/systemMotion.ts:
 * softly held, drift off, the first harmonic of the last 300 s of 600 s under a Hann window). The
 * lines' stiffness enters the frame's RAOs in the slow-heading axes (MooringSystem.slowAxesStiffness);
 * the body-axes tangent it had held the static vertical pull times the pitch, a spurious surge
 * stiffness: surge 16.3 % (6 s following sea) and 6.8 % (6 s, 135 deg) off the time domain's.
 */
import { describe, expect, it } from 'vitest';
import { inSea } from '../helpers/presetSea.ts';
import { predictionError, systemMotion } from '../helpers/systemMotion.ts';

function motionAt(period: number, dir: number) {
  const r = systemMotion(inSea('wave-mooring', dir, period), { tEnd: 600, window: 300 });
  expect(r.bodies.length).toBe(1);
  return r.bodies[0];
}

describe('wave-mooring: the frame\'s RAOs against the time domain\'s first harmonic', () => {
  it('6 s, 135 deg: surge, sway and yaw within 1 % in phase and quadrature', () => {
    const b = motionAt(6, 135);
    for (const d of [0, 1, 5]) {
      const [re, im] = predictionError(b, d);
      expect(Math.abs(re), `dof ${d} in phase`).toBeLessThan(0.01);
      expect(Math.abs(im), `dof ${d} in quadrature`).toBeLessThan(0.01);
    }
  });

  it('6 s following sea (0 deg): surge within 1 %', () => {
    const [re, im] = predictionError(motionAt(6, 0), 0);
    expect(Math.abs(re)).toBeLessThan(0.01);
    expect(Math.abs(im)).toBeLessThan(0.01);
  });
});
