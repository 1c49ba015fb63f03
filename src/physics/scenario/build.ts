/**
 * From a validated scenario to a ready Simulation: particulars from the loading, added mass,
 * damping, restoring, the force models, the initial state and the solver settings. SI from here
 * on: degrees are converted here, once.
 */
import { type ForceModel, type ModelWarning } from '../body/forceModel.ts';
import { Simulation } from '../system/simulation.ts';
import { SteadyLoad } from '../body/steadyLoad.ts';
import type { RestoringKind } from '../body/restoring.ts';
import { addedMassDiagonal, deriveBargeParticulars, type BargeParticulars, type Environment, type ParticularsResult } from '../body/vessel.ts';
import { hullOfChoice } from '../hull/library.ts';
import { VesselModel } from '../body/vesselModel.ts';
import { solveStaticEquilibrium } from '../analysis/statics.ts';
import type { ValidationIssue } from './paramSpec.ts';
import { WaveBlend } from '../waves/blend.ts';
import type { ScenarioValues, ValidScenario } from './validate.ts';
import type { HydroDatabase } from '../hydro/database.ts';
import type { HydroModelKind, RadiationKind } from '../hydro/spec.ts';
import { RadiationMemory, fitRadiation } from '../hydro/radiationFit.ts';
import { ConvolutionRadiation } from '../hydro/convolution.ts';
import { BUILTIN_DRAFT_MAX_M, BUILTIN_DRAFT_MIN_M, builtinBargeDatabase } from '../hydro/builtin.ts';
import { BemExcitationModel } from '../hydro/bemExcitation.ts';
import { WaveLoadModel } from '../waves/waveLoads.ts';
import { CORE_SPEC } from './coreSpec.ts';
import { SEA_SPEC } from '../waves/spec.ts';

const DEG = Math.PI / 180;

/** Extra force models and hydrodynamic adjustments contributed by optional sections (sea, mooring). */
export interface SectionBuild {
  readonly forceModels: ForceModel[];
  /** Adds to the diagonal damping (e.g. radiation damping at the wave frequency). */
  readonly extraDampingDiagonal?: Partial<Record<0 | 1 | 2 | 3 | 4 | 5, number>>;
  readonly warnings?: ModelWarning[];
}

/** What the sections need to know about the hydrodynamic model. */
export interface BuildContext {
  readonly hydroModel: HydroModelKind;
  /** The database in use with model 'bem' (built-in or imported), else null. */
  readonly database: HydroDatabase | null;
}

export interface BuildOptions {
  /** An imported hydrodynamic database: the vessel is the file's body (mass, inertia, stiffness where present). */
  readonly hydro?: HydroDatabase | null;
  /** Solve the static equilibrium when the scenario asks for it (default true; a live rebuild does not). */
  readonly equilibrium?: boolean;
  /** Edits the force-model list before the vessel model is made (a live rebuild keeps running models). */
  readonly adaptForceModels?: (models: ForceModel[]) => void;
  /**
   * The hydrodynamic model the running simulation uses (a live change or an event): a build whose
   * model would differ (the built-in database's draft range left or re-entered) is refused, since
   * the number of states would change.
   */
  readonly requireHydroModel?: HydroModelKind;
}

export type SectionBuilder = (
  scenario: ValidScenario, p: BargeParticulars, env: Environment, ctx: BuildContext,
) => { ok: true; value: SectionBuild } | { ok: false; issues: ValidationIssue[] };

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

export function particularsOf(v: ScenarioValues, env: Environment): ParticularsResult {
  // The hull (vessel.hull): the box of the loading's L x B x D, a bundled or the uploaded hull.
  const choice = hullOfChoice((v['vessel.hull'] as string | undefined) ?? 'box');
  if (!choice.ok) return { ok: false, issues: [{ path: 'vessel.hull', message: choice.message }] };
  return deriveBargeParticulars({
    length: num(v, 'vessel.length_m'), breadth: num(v, 'vessel.breadth_m'), depth: num(v, 'vessel.depth_m'),
    lightshipMass: num(v, 'vessel.lightship_mass_kg'), lightshipKG: num(v, 'vessel.lightship_kg_m'),
    tankLength: num(v, 'vessel.tank_length_m'), tankBreadth: num(v, 'vessel.tank_breadth_m'),
    tankHeight: num(v, 'vessel.tank_height_m'), tankBottom: num(v, 'vessel.tank_bottom_m'),
    cargoDensity: num(v, 'vessel.cargo_density_kg_m3'), fullness: num(v, 'vessel.fullness'),
    tankDivisions: num(v, 'vessel.tank_divisions'), tankLengthwiseDivisions: num(v, 'vessel.tank_lengthwise_divisions'), freeSurface: bool(v, 'vessel.free_surface'),
    kgOverride: optNum(v, 'vessel.kg_m'), r44Override: optNum(v, 'vessel.r44_m'),
    r55Override: optNum(v, 'vessel.r55_m'), r66Override: optNum(v, 'vessel.r66_m'),
  }, env, choice.hull);
}

/** True when the scenario's hull is the parametric box (the built-in database and the closed form are the box's). */
export function isBoxHull(v: ScenarioValues): boolean {
  return ((v['vessel.hull'] as string | undefined) ?? 'box') === 'box';
}

/** True when the built-in barge database covers this draft (m). */
function inBuiltinRange(draft: number): boolean {
  return draft >= BUILTIN_DRAFT_MIN_M && draft <= BUILTIN_DRAFT_MAX_M;
}

/** Fields of the closed-form model only: with "bem" (A(infinity), radiation memory, database excitation) they do nothing. */
const CLOSED_FORM_ONLY = ['vessel.heave_added_mass_factor', 'vessel.roll_added_inertia_fraction', 'sea.loads.c3d', 'sea.loads.include_fk_horizontal', 'sea.loads.radiation_frequency'];
const CLOSED_FORM_ONLY_SPEC = [...CORE_SPEC, ...SEA_SPEC].filter((q) => CLOSED_FORM_ONLY.includes(q.path));

/**
 * One warning naming every closed-form-only field set away from its default while "bem" runs, so
 * that an edit without effect is never silent (a left-out optional field is its default).
 */
export function closedFormOnlyWarning(v: ScenarioValues): ModelWarning | null {
  const set = CLOSED_FORM_ONLY_SPEC.filter((q) => {
    const value = v[q.path];
    if (value === undefined || value === null) return false;
    return ('optional' in q && q.optional) || value !== q.default;
  });
  if (set.length === 0) return null;
  const list = set.map((q) => `${q.path} = ${JSON.stringify(v[q.path])}`).join(', ');
  return { code: 'hydro.closed_form_only', message: `${list}: closed-form model only, no effect with hydrodynamics.model = "bem" (added mass, radiation damping and wave loads come from the database).` };
}

/**
 * The database for model 'bem': the imported one, else the built-in barge's at this draft. Outside
 * the built-in range the closed-form model is used instead (db null, model 'closed-form') and a
 * warning says so.
 */
function resolveDatabase(model: HydroModelKind, options: BuildOptions, draft: number, hullLabel: string | null = null): { db: HydroDatabase | null; model: HydroModelKind; warning?: ModelWarning } {
  if (options.hydro) return { db: options.hydro, model: 'bem' };
  if (model !== 'bem') return { db: null, model };
  if (hullLabel !== null) {
    return {
      db: null, model: 'closed-form',
      warning: { code: 'hull.no_database', message: `hydrodynamics.model = "bem": the built-in database is the box barge's, and the hull ${hullLabel} has none of its own: compute its hydrodynamics (the page's Hull > Compute hydrodynamics, or hydro-solve and --hydro); the closed-form loads of the equivalent L x B x T box are used meanwhile.` },
    };
  }
  if (!inBuiltinRange(draft)) {
    return {
      db: null, model: 'closed-form',
      warning: { code: 'hydro.builtin_draft_range', message: `hydrodynamics.model = "bem": the loading gives a draft of ${draft.toFixed(3)} m, outside the built-in barge database's ${BUILTIN_DRAFT_MIN_M}-${BUILTIN_DRAFT_MAX_M} m; the closed-form model is used instead (import a database or change the loading for BEM).` },
    };
  }
  return { db: builtinBargeDatabase(draft), model: 'bem' };
}

/**
 * The hydrodynamic model a scenario's values give without building it: "bem" falls back to
 * "closed-form" outside the built-in database's draft range (imported database: always "bem").
 */
export function effectiveHydroModel(v: ScenarioValues, hydro: HydroDatabase | null = null): HydroModelKind {
  if (hydro) return 'bem';
  const model = str(v, 'hydrodynamics.model') as HydroModelKind;
  if (model !== 'bem') return model;
  if (!isBoxHull(v)) return 'closed-form';
  const derived = particularsOf(v, environmentOf(v));
  return derived.ok && !inBuiltinRange(derived.value.draft) ? 'closed-form' : 'bem';
}

/** The loading and the draft against the depth: what every build checks first. */
function loadingOf(v: ScenarioValues): { ok: true; env: Environment; p: BargeParticulars } | { ok: false; issues: ValidationIssue[] } {
  const env = environmentOf(v);
  const derived = particularsOf(v, env);
  if (!derived.ok) return { ok: false, issues: derived.issues };
  const p = derived.value;
  if (!(env.waterDepth > p.draft)) {
    return { ok: false, issues: [{ path: 'environment.water_depth_m', message: `environment.water_depth_m = ${env.waterDepth} m must exceed the draft ${p.draft.toFixed(3)} m` }] };
  }
  return { ok: true, env, p };
}

/** The refusal of a build whose hydrodynamic model differs from the one the run requires (null when it does not). */
function modelSwitchIssue(required: HydroModelKind | undefined, model: HydroModelKind, draft: number): ValidationIssue | null {
  if (!required || model === required) return null;
  const message = required === 'bem'
    ? `the loading gives a draft of ${draft.toFixed(3)} m, outside the built-in barge BEM database's ${BUILTIN_DRAFT_MIN_M}-${BUILTIN_DRAFT_MAX_M} m; the run uses hydrodynamics.model = "bem" and a change cannot switch it to the closed-form model (the number of states changes): reset instead`
    : `the loading gives a draft of ${draft.toFixed(3)} m, inside the built-in barge BEM database's ${BUILTIN_DRAFT_MIN_M}-${BUILTIN_DRAFT_MAX_M} m, but the run started outside it on the closed-form model; a change cannot switch it to "bem" (the number of states changes): reset instead`;
  return { path: 'hydrodynamics.model', message };
}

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
  const loading = loadingOf(v);
  if (!loading.ok) return { ok: false, issues: loading.issues };
  const { env, p } = loading;

  const forceModels: ForceModel[] = [];
  const issues: ValidationIssue[] = [];
  const warnings: ModelWarning[] = [];
  // An imported database implies the BEM model: the file's body has no closed form.
  const requested: HydroModelKind = options.hydro ? 'bem' : (str(v, 'hydrodynamics.model') as HydroModelKind);
  const resolved = resolveDatabase(requested, options, p.draft, isBoxHull(v) ? null : (p.hull?.hull.label ?? String(v['vessel.hull'])));
  const switched = modelSwitchIssue(options.requireHydroModel, resolved.model, p.draft);
  if (switched) return { ok: false, issues: [switched] };
  if (resolved.warning) warnings.push(resolved.warning);
  if (resolved.model === 'bem') {
    const ignored = closedFormOnlyWarning(v);
    if (ignored) warnings.push(ignored);
  }
  const db = resolved.db;
  const hydroModel = resolved.model;
  if (hydroModel === 'closed-form' && !isBoxHull(v) && !resolved.warning) {
    warnings.push({ code: 'hull.closed_form_box', message: `hydrodynamics.model = "closed-form": the closed-form loads are a box's; for the hull ${p.hull?.hull.label ?? String(v['vessel.hull'])} they are those of the equivalent ${p.length.toFixed(2)} x ${p.breadth.toFixed(2)} x ${p.draft.toFixed(2)} m box (compute its hydrodynamics for its own).` });
  }
  const ctx: BuildContext = { hydroModel, database: db };
  const A = addedMassDiagonal(p, env, {
    heaveFactor: num(v, 'vessel.heave_added_mass_factor'),
    rollFraction: optNum(v, 'vessel.roll_added_inertia_fraction'),
  });
  const extraDamping = new Float64Array(6);
  for (const build of sectionBuilders) {
    const r = build(scenario, p, env, ctx);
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
  options.adaptForceModels?.(forceModels);

  let M_A = new Float64Array(36);
  for (let i = 0; i < 6; i++) M_A[i * 7] = A[i];
  // Cummins: M_A = A(infinity) and the radiation memory replace the constant added mass and damping.
  let radiation: RadiationMemory | null = null;
  let restoringKind = str(v, 'restoring.model') as RestoringKind;
  let rigidBodyMass: Float64Array | null = null, stiffness: Float64Array | null = null;
  if (db) {
    M_A = Float64Array.from(db.addedMassInfinite);
    for (let i = 0; i < 6; i++) A[i] = M_A[i * 7];
    warnings.push(...db.warnings);
    if ((str(v, 'hydrodynamics.radiation') as RadiationKind) === 'convolution') {
      forceModels.push(new ConvolutionRadiation(db));
    } else {
      const fit = fitRadiation(db);
      warnings.push(...fit.warnings);
      radiation = new RadiationMemory(fit);
    }
    if (options.hydro) {
      const atCO = db.referencePoint_m.every((c) => c === 0);
      if ((db.inertiaMatrix || db.hydrostaticStiffness) && !atCO) {
        return { ok: false, issues: [{ path: 'hydro', message: `${db.name}: the inertia and stiffness matrices refer to ${JSON.stringify(db.referencePoint_m)} m, not to CO; moving them is not supported` }] };
      }
      rigidBodyMass = db.inertiaMatrix;
      stiffness = db.hydrostaticStiffness;
      if (stiffness && restoringKind === 'pressure') {
        // The hull's own pressure integration is asked for: the file's linear stiffness is not used.
        warnings.push({ code: 'hull.stiffness_not_used', message: `${db.name}: restoring.model = "pressure" integrates the pressure over the hull's wetted mesh; the file's linear hydrostatic_stiffness is not used.` });
        stiffness = null;
      }
      // The file's stiffness is linear: 'linear-consistent' (J^T C eta) and 'linear' (Fossen's
      // body-frame C eta) are honoured; the box's large-angle 'wall-sided' form cannot be, so the
      // consistent form is used and said so.
      if (stiffness && str(v, 'restoring.model') === 'wall-sided') {
        restoringKind = 'linear-consistent';
        warnings.push({ code: 'hydro.restoring_linear', message: `${db.name}: restoring.model = "wall-sided" is the box's large-angle form; the file's own linear stiffness is applied as "linear-consistent" (J^T C eta: the heave restoring stays vertical as the body rolls and pitches). Set restoring.model = "linear-consistent" to say so, or "linear" for Fossen's body-frame C eta.` });
      }
      if (!rigidBodyMass) warnings.push({ code: 'hydro.mass_from_scenario', message: `${db.name} has no inertia matrix: mass, inertia and centre of gravity come from the scenario's vessel fields (mass ${p.mass.toFixed(0)} kg).` });
      if (!stiffness) warnings.push({ code: 'hydro.stiffness_from_scenario', message: `${db.name} has no hydrostatic stiffness: the restoring is the scenario's box (${str(v, 'restoring.model')}).` });
    }
  }

  // Linear damping: the original's C_D per projected area, the panel's B44, B55, B66, and an
  // optional roll damping as a fraction of critical, 2 zeta sqrt(C44 (I44 + A44)).
  const rho = env.rho, L = p.length, B = p.breadth, T = p.draft;
  const cd = num(v, 'damping.cd_linear_m_s');
  const C44 = rho * env.g * p.volume * p.GM_T;
  const I44co = p.Ig[0] + p.mass * p.rg[2] * p.rg[2];
  const rollCritical = 2 * Math.sqrt(C44 * (I44co + A[3]));
  const D = new Float64Array(36);
  if (db) for (let i = 0; i < 6; i++) extraDamping[i] = 0; // radiation damping is in the memory
  D[0] = rho * B * T * cd;
  D[7] = rho * L * T * cd;
  D[14] = rho * L * B * cd;
  D[21] = num(v, 'damping.b44_N_m_s') + num(v, 'damping.roll_damping_ratio') * rollCritical;
  D[28] = num(v, 'damping.b55_N_m_s');
  D[35] = num(v, 'damping.b66_N_m_s');
  for (let i = 0; i < 6; i++) D[i * 7] += extraDamping[i];
  const cq = num(v, 'damping.quadratic_cd');
  // Quadratic damping, -DQ_i |nu_i| nu_i: the drag coefficient's surge, sway and heave, and the
  // heave, roll and pitch coefficients of their own (the twin's calibration fits them).
  const DQ = Float64Array.of(
    0.5 * rho * cq * B * T, 0.5 * rho * cq * L * T, 0.5 * rho * cq * L * B + num(v, 'damping.b33_quadratic_N_s2_m2'),
    num(v, 'damping.b44_quadratic_N_m_s2'), num(v, 'damping.b55_quadratic_N_m_s2'), 0,
  );

  const model = new VesselModel({
    particulars: p, environment: env, addedMass: M_A, linearDamping: D, quadraticDamping: DQ,
    restoring: restoringKind, forceModels, radiation, rigidBodyMass, stiffness,
    seakeepingAddedMass: false, seakeepingDamping: true, phaseFilter_s: num(v, 'hydrodynamics.phase_filter_s'),
  });
  for (const f of forceModels) {
    if (f instanceof WaveLoadModel || f instanceof BemExcitationModel) f.positionIndex = model.phasePositionIndex;
    // A live sea change: the new sea of the blend reads the same position.
    if (f instanceof WaveBlend && (f.next instanceof WaveLoadModel || f.next instanceof BemExcitationModel)) f.next.positionIndex = model.phasePositionIndex;
  }

  const x0 = new Float64Array(model.stateSize);
  x0[0] = num(v, 'initial.u_m_s'); x0[1] = num(v, 'initial.v_m_s'); x0[2] = num(v, 'initial.w_m_s');
  x0[3] = num(v, 'initial.p_deg_s') * DEG; x0[4] = num(v, 'initial.q_deg_s') * DEG; x0[5] = num(v, 'initial.r_deg_s') * DEG;
  x0[6] = num(v, 'initial.x_m'); x0[7] = num(v, 'initial.y_m'); x0[8] = num(v, 'initial.z_m');
  x0[9] = num(v, 'initial.roll_deg') * DEG; x0[10] = num(v, 'initial.pitch_deg') * DEG; x0[11] = num(v, 'initial.yaw_deg') * DEG;

  let equilibrium: Float64Array | null = null;
  const setFilterStart = () => {
    if (model.phaseFilter > 0) { x0[model.phasePositionIndex] = x0[6]; x0[model.phasePositionIndex + 1] = x0[7]; }
  };
  setFilterStart();
  if (bool(v, 'simulation.start_from_equilibrium') && options.equilibrium !== false) {
    const eq = solveStaticEquilibrium(model);
    if (!eq.ok) return { ok: false, issues: [{ path: 'simulation.start_from_equilibrium', message: eq.message }] };
    equilibrium = eq.eta;
    for (let i = 0; i < 6; i++) x0[6 + i] += eq.eta[i];
    setFilterStart();
  }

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
    value: {
      simulation, particulars: p, environment: env, duration: num(v, 'simulation.duration_s'), equilibrium, hydroModel, database: db,
      derived: {
        mass_kg: p.mass, draft_m: p.draft, KG_m: p.KG, GM_T_m: p.GM_T, GM_L_m: p.GM_L,
        free_surface_correction_m: p.freeSurfaceCorrection,
        r44_m: p.radiiOfGyration[0], r55_m: p.radiiOfGyration[1], r66_m: p.radiiOfGyration[2],
        // With a database these are A(infinity)'s diagonal (the rest of the added mass is the memory's): named so.
        ...(db ? { A33_inf_kg: A[2], A44_inf_kg_m2: A[3], A55_inf_kg_m2: A[4] } : { A33_kg: A[2], A44_kg_m2: A[3], A55_kg_m2: A[4] }),
      },
    },
  };
}
