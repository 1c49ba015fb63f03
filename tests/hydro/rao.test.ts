/**
 * Time-domain RAOs with radiation memory and database excitation against the database's own
 * frequency-domain solve [-omega^2 (M + A(omega)) + i omega (B(omega) + D) + C] x = F(omega):
 * 2 % in amplitude and 2 deg in phase in all six DOFs that respond (> 1e-3 m/m, 0.01 deg/m),
 * head, beam and oblique seas. D is the scenario's viscous damping (roll 5 % of critical, so the
 * roll transient settles in a modest time), the same in both.
 * Run time: a few frequencies per heading (the case lists below); the full sweep is `npm run validate`.
 */
import { describe, expect, it } from 'vitest';
import { amplitudePhase, raoAgreement, runRaoCase } from '../../src/physics/analysis/rao.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { syntheticDatabase } from './synthetic.ts';

const BASE = { hydrodynamics: { model: 'bem' }, damping: { roll_damping_ratio: 0.05 } };
const floorOf = (j: number) => (j >= 3 ? 0.01 * Math.PI / 180 : 1e-3);

export function checkRaoCases(db: HydroDatabase | null, cases: readonly (readonly [number, number])[]): void {
  for (const [heading, omega] of cases) {
    it(`heading ${heading} deg, omega ${omega} rad/s: all six DOFs within 2 % and 2 deg`, () => {
      const r = runRaoCase(BASE, heading, omega, { hydro: db });
      expect(r.ok, JSON.stringify(r)).toBe(true);
      if (!r.ok) return;
      const v = r.value;
      expect(v.failure).toBeNull();
      expect(v.convergence).toBeLessThan(0.01);
      let responding = 0;
      for (let j = 0; j < 6; j++) {
        const g = raoAgreement(v, j, floorOf(j));
        if (!g) continue;
        responding++;
        expect(Math.abs(g.amplitudeError), `DOF ${j} amplitude`).toBeLessThan(0.02);
        expect(Math.abs(g.phaseErrorDeg), `DOF ${j} phase`).toBeLessThan(2);
      }
      expect(responding).toBeGreaterThanOrEqual(3);
      if (heading === 180) for (const j of [1, 3, 5]) expect(amplitudePhase(v.timeDomain, j).amplitude).toBeLessThan(1e-6);
    });
  }
}

describe('BEM RAOs, time domain against frequency domain (synthetic database)', () => {
  checkRaoCases(syntheticDatabase(), [[180, 0.6], [180, 1.2], [90, 0.8], [90, 1.4], [135, 1.0], [225, 0.7]]);
});

// The built-in barge database through the scenario (hydrodynamics.model = "bem", no file): the
// loading's draft (3.0 m) picks it; 0.3-2.0 rad/s, head, beam and two oblique headings.
describe('BEM RAOs, time domain against frequency domain (built-in barge database)', () => {
  checkRaoCases(null, [[180, 0.3], [180, 1.0], [180, 1.8], [90, 0.5], [90, 1.2], [90, 2.0], [135, 0.8], [135, 1.5], [300, 0.6]]);
});
