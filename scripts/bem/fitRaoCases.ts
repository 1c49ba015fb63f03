/** The cases of the fitted-vs-database RAO criterion (scripts/bem/fit-rao.ts, fit-plan.ts, tests/hydro/fitRao.test.ts). */
import { prepareScenario } from '../../src/physics/system/run.ts';
import type { VesselModel } from '../../src/physics/body/vesselModel.ts';

/** The criterion (issue 11): amplitude error relative to the DOF's peak, phase error in deg. */
export const FIT_RAO_AMPLITUDE = 0.02;
export const FIT_RAO_PHASE_DEG = 2;
export const FIT_RAO_HEADINGS_DEG: readonly number[] = [180, 90, 135, 300];
export const FIT_RAO_OMEGAS: readonly number[] = Array.from({ length: 69 }, (_, k) => Math.round((0.3 + 0.025 * k) * 1000) / 1000);
export const FIT_RAO_DRAFTS_M: readonly number[] = Array.from({ length: 9 }, (_, k) => 1.5 + 0.25 * k);

/** Default scenario's draft per kg of lightship (box: rho L B) and its reference mass. */
const KG_PER_M = 1025 * 42 * 8;

/** The default barge (bem, built-in database) loaded to `draft_m` by its lightship mass. */
export function bargeModelAtDraft(draft_m: number, rollDampingRatio = 0): VesselModel {
  const p = prepareScenario({
    hydrodynamics: { model: 'bem' },
    vessel: { lightship_mass_kg: 542_240 + (draft_m - 3) * KG_PER_M },
    damping: { roll_damping_ratio: rollDampingRatio },
    sea: { type: 'regular', ramp_s: 0, direction_deg: 180, regular: { amplitude_m: 0.01, period_s: 8 } },
  });
  if (!p.ok) throw new Error(p.issues.map((i) => i.message).join('; '));
  const model = p.value.built.simulation.model;
  return model;
}
