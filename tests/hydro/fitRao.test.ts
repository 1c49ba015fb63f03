/**
 * The built-in database's radiation fit against the database itself, measured where it matters:
 * the frequency-domain RAO [-w^2 (M + A) + i w (B + D) + C] x = F with the fitted state space's
 * A(w), B(w) (what the run integrates) against the same solve with the database's raw A, B
 * (src/physics/analysis/fitRao.ts; docs/hydrodynamics.md §4.2). Criterion (issue 11): amplitude
 * within 2 % of the DOF's peak over 0.3-2.0 rad/s, phase within 2 deg where the response is at
 * least 5 % of that peak, all six DOFs, headings 180, 90, 135 and 300 deg plus every 30 deg, at the
 * computed drafts and between them (0.25 m grid). Frequency domain only.
 */
import { describe, expect, it } from 'vitest';
import { discrepancyOf, fitRaoCases, fitRaoDiscrepancy, fittedRadiation } from '../../src/physics/analysis/fitRao.ts';
import { frequencyDomainRao } from '../../src/physics/analysis/rao.ts';
import { BemExcitationModel } from '../../src/physics/hydro/bemExcitation.ts';
import { fitRadiation } from '../../src/physics/hydro/radiationFit.ts';
import { bargeModelAtDraft, FIT_RAO_AMPLITUDE, FIT_RAO_DRAFTS_M, FIT_RAO_HEADINGS_DEG, FIT_RAO_OMEGAS, FIT_RAO_PHASE_DEG } from '../../scripts/bem/fitRaoCases.ts';

const HEADINGS = [...new Set([...FIT_RAO_HEADINGS_DEG, ...Array.from({ length: 12 }, (_, k) => 30 * k)])];

describe('fitted-vs-database frequency-domain RAO of the built-in barge database', () => {
  for (const draft of FIT_RAO_DRAFTS_M) {
    it(`T = ${draft} m: all six DOFs within ${100 * FIT_RAO_AMPLITUDE} % of the peak and ${FIT_RAO_PHASE_DEG} deg, ${HEADINGS.length} headings`, () => {
      const model = bargeModelAtDraft(draft);
      expect(model.radiation).not.toBeNull();
      let judged = 0;
      for (const h of fitRaoDiscrepancy(model, HEADINGS, FIT_RAO_OMEGAS)) {
        h.dofs.forEach((x, j) => {
          if (!x) return;
          judged++;
          expect(x.amplitude, `heading ${h.headingDeg}, DOF ${j + 1}, amplitude at ${x.amplitudeAt} rad/s`).toBeLessThan(FIT_RAO_AMPLITUDE);
          expect(x.phaseDeg, `heading ${h.headingDeg}, DOF ${j + 1}, phase at ${x.phaseAt} rad/s`).toBeLessThan(FIT_RAO_PHASE_DEG);
        });
      }
      // Head and following seas: surge, heave, pitch; the rest: all six or five.
      expect(judged).toBeGreaterThanOrEqual(3 * 2 + 5 * (HEADINGS.length - 2));
    });
  }

  it('the database side is frequencyDomainRao(model, eta0, "database") and the fit side its default', () => {
    const model = bargeModelAtDraft(2.5);
    const bem = model.forceModels.find((f): f is BemExcitationModel => f instanceof BemExcitationModel)!;
    const w = bem.sea.omega[0];
    const c = fitRaoCases(model, [180], [w]);
    const raw = frequencyDomainRao(model, [0, 0, 0, 0, 0, 0], 'database');
    const fit = frequencyDomainRao(model);
    const fitX = discrepancyOf(c, fittedRadiation(model.radiation!.fit, [w]));
    for (const j of [0, 2, 4]) {
      expect(Math.abs(Math.hypot(raw.re[j], raw.im[j]) / c.dbX[0][0].a[j] - 1)).toBeLessThan(1e-12);
      expect(Math.abs(Math.atan2(raw.im[j], raw.re[j]) - c.dbX[0][0].p[j])).toBeLessThan(1e-12);
      // The fitted side: the discrepancy of one frequency is that of frequencyDomainRao's default.
      const d = Math.abs(Math.hypot(fit.re[j], fit.im[j]) - Math.hypot(raw.re[j], raw.im[j])) / c.dbX[0][0].a[j];
      expect(Math.abs(fitX[0].dofs[j]!.amplitude - d)).toBeLessThan(1e-12);
    }
  });

  it('the criterion fails a poor fit: every pair at order 4 misses it', () => {
    const model = bargeModelAtDraft(3.0);
    const db = model.forceModels.find((f): f is BemExcitationModel => f instanceof BemExcitationModel)!.db;
    const poor = fitRadiation(db, { pairs: db.radiationFitPlan!.pairs.map((p) => ({ ...p, order: 4 })) });
    let worst = 0;
    for (const h of fitRaoDiscrepancy(model, FIT_RAO_HEADINGS_DEG, FIT_RAO_OMEGAS, poor)) {
      for (const x of h.dofs) if (x) worst = Math.max(worst, x.amplitude / FIT_RAO_AMPLITUDE, x.phaseDeg / FIT_RAO_PHASE_DEG);
    }
    expect(worst).toBeGreaterThan(1);
  });
});
