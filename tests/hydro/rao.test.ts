/**
 * Time-domain RAOs with radiation memory and database excitation against the database's own
 * frequency-domain solve [-omega^2 (M + A(omega)) + i omega (B(omega) + D) + C] x = F(omega):
 * 2 % in amplitude and 2 deg in phase in all six DOFs that respond (> 1e-3 m/m, 0.01 deg/m),
 * head, beam and oblique seas. D is the scenario's viscous damping (roll 5 % of critical, so the
 * roll transient settles in a modest time), the same in both.
 * With the built-in database the time domain is also held to the solve with the database's RAW
 * A(omega), B(omega) (not the fit's), amplitudes relative to the DOF's peak over 0.3-2.0 rad/s.
 * Run time: a few frequencies per heading (the case lists below); the full sweep is `npm run validate`.
 */
import { describe, expect, it } from 'vitest';
import { amplitudePhase, frequencyDomainRao, raoAgreement, runRaoCase } from '../../src/physics/analysis/rao.ts';
import { fitRaoCases, PHASE_FRACTION } from '../../src/physics/analysis/fitRao.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { syntheticDatabase } from './synthetic.ts';

const BASE = { hydrodynamics: { model: 'bem' }, damping: { roll_damping_ratio: 0.05 } };
const floorOf = (j: number) => (j >= 3 ? 0.01 * Math.PI / 180 : 1e-3);

/** 0.3-2.0 rad/s every 0.05: the band over which a DOF's peak response is taken. */
const BAND = Array.from({ length: 35 }, (_, k) => Math.round((0.3 + 0.05 * k) * 100) / 100);

export function checkRaoCases(db: HydroDatabase | null, cases: readonly (readonly [number, number])[], againstRawDatabase = false): void {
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
      if (!againstRawDatabase) return;
      // The issue's own criterion: against the solve with the DATABASE's A(omega), B(omega) (not
      // the fit's). Amplitude relative to the DOF's peak over 0.3-2.0 rad/s at this heading (a
      // DOF passing through zero is not judged by a ratio of two small numbers), phase where the
      // response is at least PHASE_FRACTION of that peak (src/physics/analysis/fitRao.ts).
      const p = prepareScenario(v.scenario, { hydro: db });
      if (!p.ok) throw new Error(JSON.stringify(p.issues));
      const model = p.value.built.simulation.model;
      const raw = frequencyDomainRao(model, p.value.built.equilibrium ?? new Float64Array(6), 'database');
      const peaks = fitRaoCases(model, [heading], BAND).dbX[0].reduce((m, x) => m.map((a, j) => Math.max(a, x.a[j])), [0, 0, 0, 0, 0, 0]);
      let judged = 0;
      for (let j = 0; j < 6; j++) {
        if (!(peaks[j] >= floorOf(j))) continue;
        judged++;
        // Amplitudes in m/m and rad/m, as the peaks.
        const tdA = Math.hypot(v.timeDomain.re[j], v.timeDomain.im[j]), fdA = Math.hypot(raw.re[j], raw.im[j]);
        expect(Math.abs(tdA - fdA) / peaks[j], `DOF ${j} amplitude against the raw database, relative to its peak ${peaks[j]}`).toBeLessThan(0.02);
        if (fdA >= Math.max(PHASE_FRACTION * peaks[j], floorOf(j))) {
          let d = amplitudePhase(v.timeDomain, j).phaseDeg - amplitudePhase(raw, j).phaseDeg;
          d -= 360 * Math.round(d / 360);
          expect(Math.abs(d), `DOF ${j} phase against the raw database`).toBeLessThan(2);
        }
      }
      expect(judged).toBeGreaterThanOrEqual(3);
    });
  }
}

describe('BEM RAOs, time domain against frequency domain (synthetic database)', () => {
  checkRaoCases(syntheticDatabase(), [[180, 0.6], [180, 1.2], [90, 0.8], [90, 1.4], [135, 1.0], [225, 0.7]]);
});

// The built-in barge database through the scenario (hydrodynamics.model = "bem", no file): the
// loading's draft (3.0 m) picks it; 0.3-2.0 rad/s, head, beam and two oblique headings.
describe('BEM RAOs, time domain against frequency domain (built-in barge database)', () => {
  checkRaoCases(null, [[180, 0.3], [180, 1.0], [180, 1.8], [90, 0.5], [90, 1.2], [90, 2.0], [135, 0.8], [135, 1.5], [300, 0.6]], true);
});
