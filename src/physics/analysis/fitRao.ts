/**
 * How far a radiation fit moves the frequency-domain RAO from the database's own solve
 * [-w^2 (M + A(w)) + i w (B(w) + D) + C] x = F(w) (docs/hydrodynamics.md §4.2): the same model
 * (M, D, C, F), once with A, B of the fitted state space and once with the database's A, B
 * (linear in omega). Frequency domain only: cheap, for the fit plan's choice and its test.
 *
 * Per heading and DOF over the frequency list:
 *  - amplitude error: max_w ||X_fit| - |X_db|| / max_w |X_db| (relative to the DOF's peak over the
 *    list, so a DOF passing through zero is not judged by a ratio of two small numbers);
 *  - phase error (deg): max |arg X_fit - arg X_db| where |X_db| >= PHASE_FRACTION of that peak;
 *  - for reference, the pointwise relative amplitude error over the same points (large near a
 *    zero of the response, where the peak-relative error is small);
 *  - a DOF whose peak is below the response floor (1e-3 m/m, 0.01 deg/m) is not judged (null).
 */
import type { VesselModel } from '../body/vesselModel.ts';
import { BemExcitationModel } from '../hydro/bemExcitation.ts';
import { fittedAB, type RadiationFit } from '../hydro/radiationFit.ts';
import { waveNumber } from '../waves/dispersion.ts';
import { frequencyResponse, linearSystem, type ComplexVector, type LinearSystem } from './linearModes.ts';
import { radiationAt } from './memory.ts';
import { atan2, hypot } from '../math/detmath.ts';

export const PHASE_FRACTION = 0.05;
const DEG = 180 / Math.PI;
const floorOf = (j: number) => (j >= 3 ? 0.01 / DEG : 1e-3);

export interface DofDiscrepancy {
  /** Max amplitude difference over the peak of |X_db| (-). */
  readonly amplitude: number;
  /** Frequency (rad/s) of the largest amplitude difference. */
  readonly amplitudeAt: number;
  /** Max phase difference (deg) where the response is not negligible. */
  readonly phaseDeg: number;
  readonly phaseAt: number;
  /** For reference: max ||X_fit| / |X_db| - 1| pointwise, over the same points as the phase. */
  readonly relativeAmplitude: number;
  /** Peak |X_db| over the list (m/m, rad/m). */
  readonly peak: number;
}

export interface HeadingDiscrepancy {
  readonly headingDeg: number;
  /** Per DOF; null where the DOF does not respond (peak below the floor). */
  readonly dofs: readonly (DofDiscrepancy | null)[];
}

/** The fixed part of the comparison: the linear system, the excitation and the database's response. */
export interface FitRaoCases {
  readonly headingsDeg: readonly number[];
  readonly omegas: readonly number[];
  readonly sys: LinearSystem;
  /** Per heading, per frequency: F and X_db. */
  readonly F: readonly (readonly ComplexVector[])[];
  readonly dbX: readonly (readonly { a: Float64Array; p: Float64Array }[])[];
}

function polar(x: ComplexVector): { a: Float64Array; p: Float64Array } {
  const a = new Float64Array(6), p = new Float64Array(6);
  for (let j = 0; j < 6; j++) { a[j] = hypot(x.re[j], x.im[j]); p[j] = atan2(x.im[j], x.re[j]); }
  return { a, p };
}

/** The cases of a BEM model (built with the database to compare), about the rest position. */
export function fitRaoCases(model: VesselModel, headingsDeg: readonly number[], omegas: readonly number[]): FitRaoCases {
  const bem = model.forceModels.find((f): f is BemExcitationModel => f instanceof BemExcitationModel);
  if (!bem) throw new Error('fitRaoCases needs a BEM model');
  const db = bem.db;
  const sys = linearSystem(model);
  const raw = omegas.map((w) => radiationAt(db, w));
  const re = new Float64Array(6), im = new Float64Array(6);
  const F = headingsDeg.map((h) => omegas.map((w) => {
    // Excitation about CO at the rest position: the wave number only shifts a reference point off CO.
    bem.table.at(w, waveNumber(w, Infinity, db.g), h / DEG, re, im);
    return { re: Float64Array.from(re), im: Float64Array.from(im) };
  }));
  const dbX = F.map((row) => row.map((f, k) => polar(frequencyResponse(sys, omegas[k], f, raw[k].B, raw[k].dA))));
  return { headingsDeg, omegas, sys, F, dbX };
}

/** A(omega) - A_inf and B(omega) (36 each) of a fit at each of the frequencies. */
export function fittedRadiation(fit: RadiationFit, omegas: readonly number[]): { dA: Float64Array; B: Float64Array }[] {
  return omegas.map((w) => {
    const dA = new Float64Array(36), B = new Float64Array(36);
    for (const p of fit.pairs) {
      const r = fittedAB(p, 0, w);
      dA[p.i * 6 + p.j] = r.A; B[p.i * 6 + p.j] = r.B;
    }
    return { dA, B };
  });
}

/** The discrepancy of the cases' database response from the one with `radiation` (per frequency). */
export function discrepancyOf(c: FitRaoCases, radiation: readonly { dA: Float64Array; B: Float64Array }[]): HeadingDiscrepancy[] {
  const omegas = c.omegas;
  return c.headingsDeg.map((headingDeg, h) => {
    const dbX = c.dbX[h];
    const fitX = c.F[h].map((f, k) => polar(frequencyResponse(c.sys, omegas[k], f, radiation[k].B, radiation[k].dA)));
    const dofs = Array.from({ length: 6 }, (_, j): DofDiscrepancy | null => {
      let peak = 0;
      for (const x of dbX) peak = Math.max(peak, x.a[j]);
      if (!(peak >= floorOf(j))) return null;
      let amplitude = 0, amplitudeAt = omegas[0], phaseDeg = 0, phaseAt = omegas[0], relativeAmplitude = 0;
      for (let k = 0; k < omegas.length; k++) {
        const e = Math.abs(fitX[k].a[j] - dbX[k].a[j]) / peak;
        if (e > amplitude) { amplitude = e; amplitudeAt = omegas[k]; }
        if (dbX[k].a[j] >= Math.max(PHASE_FRACTION * peak, floorOf(j))) {
          relativeAmplitude = Math.max(relativeAmplitude, Math.abs(fitX[k].a[j] / dbX[k].a[j] - 1));
          let d = (fitX[k].p[j] - dbX[k].p[j]) * DEG;
          d -= 360 * Math.round(d / 360);
          if (Math.abs(d) > phaseDeg) { phaseDeg = Math.abs(d); phaseAt = omegas[k]; }
        }
      }
      return { amplitude, amplitudeAt, phaseDeg, phaseAt, relativeAmplitude, peak };
    });
    return { headingDeg, dofs };
  });
}

/** The fitted-vs-database RAO discrepancy of a BEM model for `fit` (by default the model's own). */
export function fitRaoDiscrepancy(model: VesselModel, headingsDeg: readonly number[], omegas: readonly number[], fit: RadiationFit | null = model.radiation?.fit ?? null): HeadingDiscrepancy[] {
  if (!fit) throw new Error('fitRaoDiscrepancy needs a radiation fit');
  return discrepancyOf(fitRaoCases(model, headingsDeg, omegas), fittedRadiation(fit, omegas));
}
