/**
 * From a validated scenario to a ready Simulation: particulars from the loading, added mass,
 * damping, restoring, the force models, the initial state and the solver settings. SI from here
 * on: degrees are converted here, once.
 */
import { STATE_SIZE, type ForceModel, type ModelWarning } from '../forceModel.ts';
import { Simulation } from '../simulation.ts';
import { SteadyLoad } from '../steadyLoad.ts';
import type { RestoringKind } from '../restoring.ts';
import { addedMassDiagonal, deriveBargeParticulars, type BargeParticulars, type Environment } from '../vessel.ts';
import { VesselModel } from '../vesselModel.ts';
import { solveStaticEquilibrium } from '../analysis/statics.ts';
import type { ValidationIssue } from './paramSpec.ts';
import type { ScenarioValues, ValidScenario } from './validate.ts';

const DEG = Math.PI / 180;

/** Extra force models and hydrodynamic adjustments contributed by optional sections (sea, mooring). */
export interface SectionBuild {
  readonly forceModels: ForceModel[];
  /** Adds to the diagonal damping (e.g. radiation damping at the wave frequency). */
  readonly extraDampingDiagonal?: Partial<Record<0 | 1 | 2 | 3 | 4 | 5, number>>;
  readonly warnings?: ModelWarning[];
}

export type SectionBuilder = (
  scenario: ValidScenario, p: BargeParticulars, env: Environment,
) => { ok: true; value: SectionBuild } | { ok: false; issues: ValidationIssue[] };

export interface BuiltSimulation {
  readonly simulation: Simulation;
  readonly particulars: BargeParticulars;
  readonly environment: Environment;
  readonly duration: number;
  /** The static equilibrium pose the run started from, when asked for (m, rad). */
  readonly equilibrium: Float64Array | null;
  /** Human-readable summary of derived quantities (for CSV comments and the panel). */
  readonly derived: Readonly<Record<string, number>>;
}

export type BuildResult = { ok: true; value: BuiltSimulation } | { ok: false; issues: ValidationIssue[] };

/** Typed readers of the flat scenario values (validation guarantees the types). */
export function num(v: ScenarioValues, path: string): number { return v[path] as number; }
export function optNum(v: ScenarioValues, path: string): number | null { return v[path] as number | null; }
export function str(v: ScenarioValues, path: string): string { return v[path] as string; }
export function bool(v: ScenarioValues, path: string): boolean { return v[path] as boolean; }

export function environmentOf(v: ScenarioValues): Environment {
  return {
    rho: num(v, 'environment.water_density_kg_m3'),
    g: num(v, 'environment.gravity_m_s2'),
    waterDepth: num(v, 'environment.water_depth_m'),
  };
}

export function particularsOf(v: ScenarioValues, env: Environment) {
  return deriveBargeParticulars({
    length: num(v, 'vessel.length_m'), breadth: num(v, 'vessel.breadth_m'), depth: num(v, 'vessel.depth_m'),
    lightshipMass: num(v, 'vessel.lightship_mass_kg'), lightshipKG: num(v, 'vessel.lightship_kg_m'),
    tankLength: num(v, 'vessel.tank_length_m'), tankBreadth: num(v, 'vessel.tank_breadth_m'),
    tankHeight: num(v, 'vessel.tank_height_m'), tankBottom: num(v, 'vessel.tank_bottom_m'),
    cargoDensity: num(v, 'vessel.cargo_density_kg_m3'), fullness: num(v, 'vessel.fullness'),
    tankDivisions: num(v, 'vessel.tank_divisions'), tankLengthwiseDivisions: num(v, 'vessel.tank_lengthwise_divisions'), freeSurface: bool(v, 'vessel.free_surface'),
    kgOverride: optNum(v, 'vessel.kg_m'), r44Override: optNum(v, 'vessel.r44_m'),
    r55Override: optNum(v, 'vessel.r55_m'), r66Override: optNum(v, 'vessel.r66_m'),
  }, env);
}

export function buildSimulation(scenario: ValidScenario, sectionBuilders: readonly SectionBuilder[] = []): BuildResult {
  const v = scenario.values;
  const env = environmentOf(v);
  const derived = particularsOf(v, env);
  if (!derived.ok) return { ok: false, issues: derived.issues };
  const p = derived.value;
  if (!(env.waterDepth > p.draft)) {
    return { ok: false, issues: [{ path: 'environment.water_depth_m', message: `environment.water_depth_m = ${env.waterDepth} m must exceed the draft ${p.draft.toFixed(3)} m` }] };
  }

  const forceModels: ForceModel[] = [];
  const issues: ValidationIssue[] = [];
  const warnings: ModelWarning[] = [];
  const A = addedMassDiagonal(p, env, {
    heaveFactor: num(v, 'vessel.heave_added_mass_factor'),
    rollFraction: num(v, 'vessel.roll_added_inertia_fraction'),
  });
  const extraDamping = new Float64Array(6);
  for (const build of sectionBuilders) {
    const r = build(scenario, p, env);
    if (!r.ok) { issues.push(...r.issues); continue; }
    forceModels.push(...r.value.forceModels);
    for (const [i, b] of Object.entries(r.value.extraDampingDiagonal ?? {})) extraDamping[Number(i)] += b as number;
    warnings.push(...(r.value.warnings ?? []));
  }
  if (issues.length > 0) return { ok: false, issues };

  const fx = num(v, 'environment.steady_force_x_N'), fy = num(v, 'environment.steady_force_y_N');
  const mz = num(v, 'environment.steady_yaw_moment_N_m');
  // Always present (zero by default) so that the browser can change it live.
  forceModels.push(new SteadyLoad(fx, fy, mz));

  const M_A = new Float64Array(36);
  for (let i = 0; i < 6; i++) M_A[i * 7] = A[i];

  // Linear damping: the original's C_D per projected area, the panel's B44, B55, B66, and an
  // optional roll damping as a fraction of critical, 2 zeta sqrt(C44 (I44 + A44)).
  const rho = env.rho, L = p.length, B = p.breadth, T = p.draft;
  const cd = num(v, 'damping.cd_linear_m_s');
  const C44 = rho * env.g * p.volume * p.GM_T;
  const I44co = p.Ig[0] + p.mass * p.rg[2] * p.rg[2];
  const rollCritical = 2 * Math.sqrt(C44 * (I44co + A[3]));
  const D = new Float64Array(36);
  D[0] = rho * B * T * cd;
  D[7] = rho * L * T * cd;
  D[14] = rho * L * B * cd;
  D[21] = num(v, 'damping.b44_N_m_s') + num(v, 'damping.roll_damping_ratio') * rollCritical;
  D[28] = num(v, 'damping.b55_N_m_s');
  D[35] = num(v, 'damping.b66_N_m_s');
  for (let i = 0; i < 6; i++) D[i * 7] += extraDamping[i];
  const cq = num(v, 'damping.quadratic_cd');
  const DQ = Float64Array.of(0.5 * rho * cq * B * T, 0.5 * rho * cq * L * T, 0.5 * rho * cq * L * B, 0, 0, 0);

  const model = new VesselModel({
    particulars: p, environment: env, addedMass: M_A, linearDamping: D, quadraticDamping: DQ,
    restoring: str(v, 'restoring.model') as RestoringKind, forceModels,
  });

  const x0 = new Float64Array(STATE_SIZE);
  x0[0] = num(v, 'initial.u_m_s'); x0[1] = num(v, 'initial.v_m_s'); x0[2] = num(v, 'initial.w_m_s');
  x0[3] = num(v, 'initial.p_deg_s') * DEG; x0[4] = num(v, 'initial.q_deg_s') * DEG; x0[5] = num(v, 'initial.r_deg_s') * DEG;
  x0[6] = num(v, 'initial.x_m'); x0[7] = num(v, 'initial.y_m'); x0[8] = num(v, 'initial.z_m');
  x0[9] = num(v, 'initial.roll_deg') * DEG; x0[10] = num(v, 'initial.pitch_deg') * DEG; x0[11] = num(v, 'initial.yaw_deg') * DEG;

  let equilibrium: Float64Array | null = null;
  if (bool(v, 'simulation.start_from_equilibrium')) {
    const eq = solveStaticEquilibrium(model);
    if (!eq.ok) return { ok: false, issues: [{ path: 'simulation.start_from_equilibrium', message: eq.message }] };
    equilibrium = eq.eta;
    for (let i = 0; i < 6; i++) x0[6 + i] += eq.eta[i];
  }

  const rtol = num(v, 'solver.rtol');
  const atolM = num(v, 'solver.atol_m'), atolR = num(v, 'solver.atol_rad');
  const atol = [atolM, atolM, atolM, atolR, atolR, atolR, atolM, atolM, atolM, atolR, atolR, atolR];
  const simulation = new Simulation(model, {
    t0: 0, x0, outputInterval: num(v, 'simulation.output_interval_s'),
    rtol: new Array(STATE_SIZE).fill(rtol), atol,
    maxStep: num(v, 'solver.max_step_s'), maxSteps: num(v, 'solver.max_steps'),
  });
  // A section and its force model may raise the same warning (same code, same wording): list it once.
  for (const w of warnings) {
    if (!simulation.warnings.some((x) => x.code === w.code && x.message === w.message)) simulation.warnings.push(w);
  }
  return {
    ok: true,
    value: {
      simulation, particulars: p, environment: env, duration: num(v, 'simulation.duration_s'), equilibrium,
      derived: {
        mass_kg: p.mass, draft_m: p.draft, KG_m: p.KG, GM_T_m: p.GM_T, GM_L_m: p.GM_L,
        free_surface_correction_m: p.freeSurfaceCorrection,
        r44_m: p.radiiOfGyration[0], r55_m: p.radiiOfGyration[1], r66_m: p.radiiOfGyration[2],
        A33_kg: A[2], A44_kg_m2: A[3], A55_kg_m2: A[4],
      },
    },
  };
}
