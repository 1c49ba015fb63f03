/**
 * From a validated scenario to a ready Simulation: the lone vessel (its equations from
 * vesselBuild.ts, the solver settings), or, with several bodies, connections, prescribed motion
 * or dynamic lines, the system of bodies (system.ts).
 */
import { Simulation } from '../system/simulation.ts';
import type { BargeParticulars, Environment } from '../body/vessel.ts';
import type { ValidationIssue } from './paramSpec.ts';
import type { ValidScenario } from './validate.ts';
import type { HydroDatabase } from '../hydro/database.ts';
import type { HydroModelKind } from '../hydro/spec.ts';
import {
  buildVessel, effectiveHydroModel, loadingOf, modelSwitchIssue, needsSystem, num,
  type BuildOptions, type SectionBuilder,
} from './vesselBuild.ts';
import { buildSystemSimulation } from './system.ts';

export {
  bool, buildVessel, closedFormOnlyWarning, effectiveHydroModel, environmentOf, needsSystem, num, optNum, particularsOf, str,
  type BuildContext, type BuildOptions, type BuildVesselResult, type BuiltVessel, type SectionBuild, type SectionBuilder, type VesselRole,
} from './vesselBuild.ts';

export interface BuiltSimulation {
  readonly simulation: Simulation;
  readonly particulars: BargeParticulars;
  readonly environment: Environment;
  readonly duration: number;
  /** The hydrodynamic model in use: 'closed-form' also when "bem" fell back (draft outside the built-in range). */
  readonly hydroModel: HydroModelKind;
  /**
   * The database the run's radiation (and, in waves, excitation) comes from: the imported one or
   * the built-in barge's at the loading's draft; null with the closed-form model. (In calm water
   * no force model holds it, so analysis/memory.ts's modelDatabase cannot find it.)
   */
  readonly database: HydroDatabase | null;
  /** The static equilibrium pose the run started from, when asked for (m, rad). */
  readonly equilibrium: Float64Array | null;
  /** Human-readable summary of derived quantities (for CSV comments and the panel). */
  readonly derived: Readonly<Record<string, number>>;
}

export type BuildResult = { ok: true; value: BuiltSimulation } | { ok: false; issues: ValidationIssue[] };

/**
 * What buildSimulation (no imported database, no equilibrium) would refuse, found without building
 * the vessel model or reading the built-in database: the loading, the draft against the depth, a
 * required hydrodynamic model the draft does not allow, and the sections' own builds on the
 * closed-form path (the sea and the lines do not depend on the hydrodynamic model). Null when
 * none. The page checks a scenario's events with it (sections.ts, validateWithoutModels).
 */
export function buildIssues(scenario: ValidScenario, sectionBuilders: readonly SectionBuilder[], requireHydroModel?: HydroModelKind): ValidationIssue[] | null {
  const loading = loadingOf(scenario.values);
  if (!loading.ok) return loading.issues;
  const model = effectiveHydroModel(scenario.values);
  const switched = modelSwitchIssue(requireHydroModel, model, loading.p.draft);
  if (switched) return [switched];
  const issues: ValidationIssue[] = [];
  for (const build of sectionBuilders) {
    const r = build(scenario, loading.p, loading.env, { hydroModel: model, database: null });
    if (!r.ok) issues.push(...r.issues);
  }
  return issues.length > 0 ? issues : null;
}

export function buildSimulation(scenario: ValidScenario, sectionBuilders: readonly SectionBuilder[] = [], options: BuildOptions = {}): BuildResult {
  const v = scenario.values;
  // Several bodies, connections, prescribed motion or dynamic lines: the system of bodies.
  if (needsSystem(scenario)) return buildSystemSimulation(scenario, sectionBuilders, options);
  const built = buildVessel(scenario, sectionBuilders, options);
  if (!built.ok) return built;
  const { model, x0, equilibrium, warnings, particulars: p, environment: env, hydroModel, database: db, derived } = built.value;
  const rtol = num(v, 'solver.rtol');
  const atolM = num(v, 'solver.atol_m'), atolR = num(v, 'solver.atol_rad');
  const tol = model.tolerances(rtol, atolM, atolR);
  const simulation = new Simulation(model, {
    t0: 0, x0, outputInterval: num(v, 'simulation.output_interval_s'),
    rtol: tol.rtol, atol: tol.atol,
    maxStep: num(v, 'solver.max_step_s'), maxSteps: num(v, 'solver.max_steps'),
  });
  // A section and its force model may raise the same warning (same code, same wording): list it once.
  for (const w of warnings) {
    if (!simulation.warnings.some((x) => x.code === w.code && x.message === w.message)) simulation.warnings.push(w);
  }
  return {
    ok: true,
    value: { simulation, particulars: p, environment: env, duration: num(v, 'simulation.duration_s'), equilibrium, hydroModel, database: db, derived },
  };
}
