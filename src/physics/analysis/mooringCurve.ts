/**
 * Static restoring curve of a mooring: the horizontal restoring force and every line's fairlead
 * tension against a surge or sway offset of the barge (other DOFs held at the mean pose: heave,
 * heel and trim from the lines' vertical pull are not solved for), with the tangent stiffness at
 * the mean pose from MooringSystem.restoringStiffness beside it.
 */
import { prepareScenario } from '../system/run.ts';
import type { ValidationIssue } from '../scenario/paramSpec.ts';
import { MooringSystem } from '../mooring/system.ts';
import type { ModelWarning } from '../body/forceModel.ts';

export type OffsetDof = 'surge' | 'sway';

export interface MooringCurve {
  readonly dof: OffsetDof;
  /** Offsets from the mean pose (m, NED x for surge, y for sway). */
  readonly offsets: Float64Array;
  /** Restoring force -tau_dof (N): positive pulls back towards the mean pose for a positive offset. */
  readonly force: Float64Array;
  /** Fairlead tension of each line (N), tensions[line][offset]. */
  readonly tensions: Float64Array[];
  readonly lineNames: readonly string[];
  /** Tangent stiffness K_dof,dof at the mean pose (N/m) from restoringStiffness. */
  readonly stiffnessAtMean: number;
  /** The mean pose the offsets are taken from (the static equilibrium if the scenario asks for it). */
  readonly meanPose: Float64Array;
  /** The built scenario's warnings (the model's, the database's), for the caller to print. */
  readonly warnings: readonly ModelWarning[];
}

export type MooringCurveResult = { ok: true; value: MooringCurve } | { ok: false; issues: ValidationIssue[] };

/** The curve of a MooringSystem about a pose (default the origin). */
export function mooringStaticCurve(system: MooringSystem, dof: OffsetDof, offsets: readonly number[], meanPose: ArrayLike<number> = [0, 0, 0, 0, 0, 0]): MooringCurve {
  const steps = mooringStaticCurveSteps(system, dof, offsets, meanPose, () => false);
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
  }
}

/**
 * mooringStaticCurve as steps: yields after each offset; once `stop()` says so it ends early with
 * the curve of the offsets done so far (the stiffness then taken from the warm starts reached).
 */
export function* mooringStaticCurveSteps(
  system: MooringSystem, dof: OffsetDof, offsets: readonly number[], meanPose: ArrayLike<number>, stop: () => boolean,
): Generator<number, MooringCurve> {
  const j = dof === 'surge' ? 0 : 1;
  const eta = new Float64Array(6);
  const tau = new Float64Array(6);
  const n = system.lineCount;
  const force = new Float64Array(offsets.length);
  const tensions = Array.from({ length: n }, () => new Float64Array(offsets.length));
  let done = 0;
  for (; done < offsets.length && !stop(); done++) {
    const i = done, d = offsets[i];
    for (let k = 0; k < 6; k++) eta[k] = meanPose[k];
    eta[j] += d;
    system.loadsAtPose(eta, tau);
    // Body-frame load at the mean heading; for psi = 0 body x, y are NED x, y.
    force[i] = -tau[j];
    for (let k = 0; k < n; k++) tensions[k][i] = system.isParted(k) ? 0 : system.lineResult(k).tension;
    if (i + 1 < offsets.length) yield i + 1;
  }
  const K = system.restoringStiffness(meanPose, new Float64Array(36));
  const whole = done === offsets.length;
  return {
    dof, offsets: Float64Array.from(offsets.slice(0, done)),
    force: whole ? force : force.slice(0, done), tensions: whole ? tensions : tensions.map((t) => t.slice(0, done)),
    lineNames: Array.from({ length: n }, (_, k) => system.lineName(k)),
    stiffnessAtMean: K[j * 7], meanPose: Float64Array.from(Array.from({ length: 6 }, (_, k) => meanPose[k])), warnings: [],
  };
}

/** Builds the scenario and returns its mooring's static curve; an issue if the scenario is not moored. */
export function mooringCurveForScenario(scenario: unknown, dof: OffsetDof, offsets: readonly number[]): MooringCurveResult {
  const steps = mooringCurveForScenarioSteps(scenario, dof, offsets, () => false);
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
  }
}

/** mooringCurveForScenario as steps (mooringStaticCurveSteps): the curve may end early once `stop()` says so. */
export function* mooringCurveForScenarioSteps(scenario: unknown, dof: OffsetDof, offsets: readonly number[], stop: () => boolean): Generator<number, MooringCurveResult> {
  const prepared = prepareScenario(scenario);
  if (!prepared.ok) return { ok: false, issues: prepared.issues };
  const built = prepared.value.built;
  const system = built.simulation.model.forceModels.find((f): f is MooringSystem => f instanceof MooringSystem);
  if (!system) return { ok: false, issues: [{ path: 'mooring.enabled', message: 'the scenario has no mooring: set mooring.enabled = true (or give mooring.lines)' }] };
  const curve = yield* mooringStaticCurveSteps(system, dof, offsets, built.equilibrium ?? new Float64Array(6), stop);
  return { ok: true, value: { ...curve, warnings: [...built.simulation.warnings] } };
}
