/**
 * One body's equations of motion from its scenario values (buildVessel): particulars from the
 * loading, added mass, damping, restoring, the sections' force models (sea, mooring), the steady
 * load, the BEM database and radiation memory, prescribed motion, and its initial state. SI from
 * here on: degrees are converted here, once. The lone vessel's simulation (build.ts) and the
 * system of bodies (system.ts) both build their bodies with it.
 */
import { type ForceModel, type ModelWarning } from '../body/forceModel.ts';
import { cos, sin } from '../math/detmath.ts';
import { SteadyLoad } from '../body/steadyLoad.ts';
import type { RestoringKind } from '../body/restoring.ts';
import { addedMassDiagonal, deriveBargeParticulars, type BargeParticulars, type Environment, type ParticularsResult } from '../body/vessel.ts';
import { hullOfChoice } from '../hull/library.ts';
import { VesselModel } from '../body/vesselModel.ts';
import { solveStaticEquilibrium } from '../analysis/statics.ts';
import type { ValidationIssue } from './paramSpec.ts';
import { isWaveLayerModel, type WaveLayerModel } from '../waves/blend.ts';
import { FramedWaveLayer, type DriftMode } from '../waves/framedLayer.ts';
import { fittedRadiationAt } from '../hydro/motionRao.ts';
import type { ScenarioValues, ValidScenario } from './validate.ts';
import type { MultiBodyDatabase } from '../hydro/multiBody.ts';
import type { HydroDatabase } from '../hydro/database.ts';
import type { HydroModelKind, RadiationKind } from '../hydro/spec.ts';
import { RadiationMemory, fitRadiation } from '../hydro/radiationFit.ts';
import { ConvolutionRadiation } from '../hydro/convolution.ts';
import { BUILTIN_DRAFT_MAX_M, BUILTIN_DRAFT_MIN_M, builtinBargeDatabase } from '../hydro/builtin.ts';
import { CORE_SPEC } from './coreSpec.ts';
import { SEA_SPEC } from '../waves/spec.ts';
import type { DynamicMooringLine } from '../mooring/spec.ts';
import { PrescribedMotion } from '../body/prescribedMotion.ts';
import { parsePrescribed } from '../body/motionSpec.ts';
import { kinematicMatrix } from '../body/kinematics.ts';

const DEG = Math.PI / 180;

/** Extra force models and hydrodynamic adjustments contributed by optional sections (sea, mooring). */
export interface SectionBuild {
  readonly forceModels: ForceModel[];
  /** Adds to the diagonal damping (e.g. radiation damping at the wave frequency). */
  readonly extraDampingDiagonal?: Partial<Record<0 | 1 | 2 | 3 | 4 | 5, number>>;
  readonly warnings?: ModelWarning[];
  /** Mooring lines to be built as dynamic lines (the system of bodies builds them: scenario/system.ts). */
  readonly dynamicLines?: readonly DynamicMooringLine[];
  /** Every mooring line's display name, in order (their CSV stems). */
  readonly lineNames?: readonly string[];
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
  /**
   * A multi-body database (the --hydro file of a `bodies` scenario, hydro/multiBody.ts): each body
   * naming one of its bodies (bodies[i].hydro_body) takes that body's own database, and the bodies
   * taken from it interact through the water (coupled added mass and radiation memory).
   */
  readonly hydroSet?: MultiBodyDatabase | null;
}

export type SectionBuilder = (
  scenario: ValidScenario, p: BargeParticulars, env: Environment, ctx: BuildContext,
) => { ok: true; value: SectionBuild } | { ok: false; issues: ValidationIssue[] };


/**
 * The drift load cannot follow hydrodynamics.drift: the closed-form model has no drift data, nor a
 * database without it; a table computed by its source for its own body is used as it is. Said so
 * when the sea has waves.
 */
function driftWarning(wave: WaveLayerModel, drift: DriftMode, model: HydroModelKind, db: HydroDatabase | null): ModelWarning | null {
  if (drift === 'off' || wave.seaLayers().every((l) => l.sea.n === 0)) return null;
  if (model === 'closed-form') return { code: 'hydro.drift_unavailable', message: `hydrodynamics.drift = "${drift}": the closed-form model has no wave drift data, so no drift load is applied (use hydrodynamics.model = "bem": the built-in barge database has it).` };
  const data = db?.meanDrift ?? null;
  if (!data) {
    return {
      code: 'hydro.drift_unavailable',
      message: `hydrodynamics.drift = "${drift}": ${db?.name ?? 'the database'} has no mean wave drift data, so no drift load is applied. ` +
        'A Capytaine NetCDF file carries no Kochin functions to make it from. To get drift: solve the hull with Seakeep\'s BEM ' +
        '(the page\'s Hull > Compute hydrodynamics, or hydro-solve), whose file holds the far-field drift; or give WAMIT .8/.9 files with the .1/.3/.hst set; ' +
        'or set hydrodynamics.drift = "off" to run without (and without this warning).',
    };
  }
  if (data.kind === 'table') return { code: 'hydro.drift_table', message: `${db!.name}: the mean drift is the source's own table (${data.source}), computed for ${data.assumes}; it does not follow this scenario's loading or damping.` };
  return null;
}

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
export function inBuiltinRange(draft: number): boolean {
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
export function loadingOf(v: ScenarioValues): { ok: true; env: Environment; p: BargeParticulars } | { ok: false; issues: ValidationIssue[] } {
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
export function modelSwitchIssue(required: HydroModelKind | undefined, model: HydroModelKind, draft: number): ValidationIssue | null {
  if (!required || model === required) return null;
  const message = required === 'bem'
    ? `the loading gives a draft of ${draft.toFixed(3)} m, outside the built-in barge BEM database's ${BUILTIN_DRAFT_MIN_M}-${BUILTIN_DRAFT_MAX_M} m; the run uses hydrodynamics.model = "bem" and a change cannot switch it to the closed-form model (the number of states changes): reset instead`
    : `the loading gives a draft of ${draft.toFixed(3)} m, inside the built-in barge BEM database's ${BUILTIN_DRAFT_MIN_M}-${BUILTIN_DRAFT_MAX_M} m, but the run started outside it on the closed-form model; a change cannot switch it to "bem" (the number of states changes): reset instead`;
  return { path: 'hydrodynamics.model', message };
}

/** One body's equations of motion and start, before it joins a simulation (buildVessel). */
export interface BuiltVessel {
  readonly model: VesselModel;
  readonly x0: Float64Array;
  readonly equilibrium: Float64Array | null;
  readonly particulars: BargeParticulars;
  readonly environment: Environment;
  readonly hydroModel: HydroModelKind;
  readonly database: HydroDatabase | null;
  readonly warnings: ModelWarning[];
  readonly derived: Readonly<Record<string, number>>;
  /** The mooring lines to be built dynamic, and every line's name (from the mooring section). */
  readonly dynamicLines: readonly DynamicMooringLine[];
  readonly lineNames: readonly string[];
}

export type BuildVesselResult = { ok: true; value: BuiltVessel } | { ok: false; issues: ValidationIssue[] };


export { hasDynamicLines, needsSystem } from './systemNeeds.ts';

/** Role of a body in its build: the first (or lone) vessel carries the scenario's mooring and steady load. */
export interface VesselRole {
  readonly first: boolean;
  /** Prescribed motion from this freeform path (default 'motion.prescribed'). */
  readonly prescribedPath?: string;
  /** Leave the static equilibrium solve out (the system solves it with its own stand-ins). */
  readonly noEquilibrium?: boolean;
  /** A static equilibrium pose found elsewhere (the system's, with catenary stand-ins for dynamic lines), to start from. */
  readonly equilibrium?: Float64Array | null;
  /**
   * A body of a multi-body database (bodies[i].hydro_body), which interacts with the others
   * through the water: the constant mass matrix (the coupled added mass is made at rest) and its
   * wave loads phased at its start position, not in the seakeeping frame of its own RAOs (not its
   * coupled motion; docs/hydrodynamics.md 4.6).
   */
  readonly coupled?: boolean;
}

/**
 * One body's equations (VesselModel) and initial state from its scenario values: particulars
 * from the loading, added mass, damping, restoring, the force models of the sections (sea,
 * mooring), the steady load, the BEM database and radiation memory, prescribed motion.
 */
export function buildVessel(scenario: ValidScenario, sectionBuilders: readonly SectionBuilder[] = [], options: BuildOptions = {}, role: VesselRole = { first: true }): BuildVesselResult {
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
  const dynamicLines: DynamicMooringLine[] = [];
  let lineNames: readonly string[] = [];
  for (const build of sectionBuilders) {
    const r = build(scenario, p, env, ctx);
    if (!r.ok) { issues.push(...r.issues); continue; }
    forceModels.push(...r.value.forceModels);
    for (const [i, b] of Object.entries(r.value.extraDampingDiagonal ?? {})) extraDamping[Number(i)] += b as number;
    warnings.push(...(r.value.warnings ?? []));
    if (r.value.dynamicLines) dynamicLines.push(...r.value.dynamicLines);
    if (r.value.lineNames) lineNames = r.value.lineNames;
  }
  if (issues.length > 0) return { ok: false, issues };

  // The scenario's steady load acts on the first vessel only.
  const fx = role.first ? num(v, 'environment.steady_force_x_N') : 0, fy = role.first ? num(v, 'environment.steady_force_y_N') : 0;
  const mz = role.first ? num(v, 'environment.steady_yaw_moment_N_m') : 0;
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
      if (!stiffness) warnings.push({ code: 'hydro.stiffness_from_scenario', message: `${db.name} has no hydrostatic stiffness: the restoring is the scenario's ${isBoxHull(v) ? 'box' : `hull (${p.hull?.hull.label ?? String(v['vessel.hull'])}, from its mesh)`} (${str(v, 'restoring.model')}).` });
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

  const prescribedPath = role.prescribedPath ?? 'motion.prescribed';
  const motion = parsePrescribed(scenario.freeform[prescribedPath], prescribedPath);
  if (motion.issues.length > 0) return { ok: false, issues: motion.issues };
  const holdOthers = v['motion.hold_others'] === true;
  const prescribed = motion.dofs.length > 0 || holdOthers ? new PrescribedMotion(motion.dofs, holdOthers) : null;
  // The wave model writes the seakeeping frame in every evaluation; the vessel model reads it.
  const wave = forceModels.find((f): f is WaveLayerModel => f.id === 'wave' && isWaveLayerModel(f)) ?? null;
  const model = new VesselModel({
    particulars: p, environment: env, addedMass: M_A, linearDamping: D, quadraticDamping: DQ,
    restoring: restoringKind, forceModels, radiation, rigidBodyMass, stiffness,
    // Prescribed motion needs the constant mass matrix (its constraint solve).
    seakeepingAddedMass: prescribed === null && !role.coupled, seakeepingDamping: true, frame: wave ? wave.frame : null,
    prescribed,
  });
  for (const f of forceModels) if (f instanceof ConvolutionRadiation) f.frame = model.frame;
  const x0 = new Float64Array(model.stateSize);
  x0[0] = num(v, 'initial.u_m_s'); x0[1] = num(v, 'initial.v_m_s'); x0[2] = num(v, 'initial.w_m_s');
  x0[3] = num(v, 'initial.p_deg_s') * DEG; x0[4] = num(v, 'initial.q_deg_s') * DEG; x0[5] = num(v, 'initial.r_deg_s') * DEG;
  x0[6] = num(v, 'initial.x_m'); x0[7] = num(v, 'initial.y_m'); x0[8] = num(v, 'initial.z_m');
  x0[9] = num(v, 'initial.roll_deg') * DEG; x0[10] = num(v, 'initial.pitch_deg') * DEG; x0[11] = num(v, 'initial.yaw_deg') * DEG;

  let equilibrium: Float64Array | null = null;
  if (role.equilibrium) {
    equilibrium = role.equilibrium;
    for (let i = 0; i < 6; i++) x0[6 + i] += equilibrium[i];
  } else if (bool(v, 'simulation.start_from_equilibrium') && options.equilibrium !== false && !role.noEquilibrium) {
    const eq = solveStaticEquilibrium(model);
    if (!eq.ok) return { ok: false, issues: [{ path: 'simulation.start_from_equilibrium', message: eq.message }] };
    equilibrium = eq.eta;
    for (let i = 0; i < 6; i++) x0[6 + i] += eq.eta[i];
  }
  if (prescribed) startPrescribed(prescribed, x0);
  if (wave && str(v, 'hydrodynamics.seakeeping_frame') === 'slow') {
    // The frame's RAOs (and the drift's) from this run's linear system (waves/framedLayer.ts),
    // with the other models' stiffness and damping about the start pose (a mooring's): without
    // them the predicted wave-frequency motion is not the time domain's, and the difference times
    // the first-order loads leaves a mean (docs/hydrodynamics.md §4.6).
    const C = new Float64Array(36);
    if (stiffness) C.set(stiffness); else { C[14] = model.restoring.G33; C[21] = model.restoring.G44; C[28] = model.restoring.G55; }
    const K = new Float64Array(36), B = new Float64Array(36);
    addLinearisations(forceModels, x0, K, B);
    const drift = str(v, 'hydrodynamics.drift') as DriftMode;
    // The frame predicts the time domain's motion: A(omega), B(omega) of the fitted memory, or of
    // the convolution's cut kernel; the drift takes the database's own (bemExcitation.ts).
    const convolution = forceModels.find((f): f is ConvolutionRadiation => f instanceof ConvolutionRadiation) ?? null;
    const radiationAt = radiation ? fittedRadiationAt(radiation.fit, model.M_A)
      : convolution ? (omega: number, Ai: Float64Array, Bi: Float64Array) => convolution.radiationAt(omega, model.M_A, Ai, Bi) : null;
    wave.prepareFrame({ rigidBodyMass: model.M_RB, addedMass: model.M_A, damping: model.D_L, stiffness: C, radiationAt, slowStiffness: K, slowDamping: B }, drift);
    const w = driftWarning(wave, drift, hydroModel, db);
    if (w) warnings.push(w);
  }
  if (role.coupled && wave instanceof FramedWaveLayer) wave.phaseAtFixedPosition(x0[6], x0[7]);

  return {
    ok: true,
    value: {
      model, x0, particulars: p, environment: env, equilibrium, hydroModel, database: db, warnings, dynamicLines, lineNames,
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

/**
 * Adds the force models' stiffness and damping about the pose of x0 (ForceModel.addLinearisation)
 * to C and D, in the axes of the RAOs (body axes at the start heading: the NED position columns
 * turned by it). The frame's RAOs are made once: a mooring's stiffness is taken where the run starts.
 */
function addLinearisations(models: readonly ForceModel[], x0: Float64Array, C: Float64Array, D: Float64Array): void {
  const eta = x0.subarray(6, 12);
  const K = new Float64Array(36), B = new Float64Array(36);
  for (const m of models) m.addLinearisation?.(eta, K, B);
  // d tau / d xi = d tau / d eta Rz(psi0) on the horizontal position's columns.
  const c = cos(eta[5]), s = sin(eta[5]);
  for (let i = 0; i < 6; i++) {
    const kx = K[i * 6], ky = K[i * 6 + 1];
    C[i * 6] += c * kx + s * ky;
    C[i * 6 + 1] += -s * kx + c * ky;
    for (let j = 2; j < 6; j++) C[i * 6 + j] += K[i * 6 + j];
  }
  for (let i = 0; i < 36; i++) D[i] += B[i];
}

/**
 * The start of a body in prescribed motion: its base pose is the start pose; the constrained DOFs
 * of the pose start on their paths and the velocities so that their rates do too (the free DOFs
 * keep the scenario's), nu = J^-1 eta_dot.
 */
function startPrescribed(P: PrescribedMotion, x0: Float64Array): void {
  for (let i = 0; i < 6; i++) P.base[i] = x0[6 + i];
  const eta = new Float64Array(6), rate = new Float64Array(6);
  P.start(eta, rate);
  const J = new Float64Array(36);
  kinematicMatrix(J, x0, 6);
  // The rates the state has now, then the constrained ones replaced by the path's.
  const etaDot = new Float64Array(6);
  for (let i = 0; i < 6; i++) { let s = 0; for (let j = 0; j < 6; j++) s += J[i * 6 + j] * x0[j]; etaDot[i] = s; }
  for (const c of P.constrained) { x0[6 + c] = eta[c]; etaDot[c] = rate[c]; }
  const Jc = new Float64Array(36);
  kinematicMatrix(Jc, x0, 6);
  const nu = solve6(Jc, etaDot);
  for (let i = 0; i < 6; i++) x0[i] = nu[i];
}

/** x = A^-1 b for a 6 x 6 row-major A (Gaussian elimination with pivoting; set-up). */
function solve6(A: Float64Array, b: Float64Array): Float64Array {
  const M = Float64Array.from(A), x = Float64Array.from(b);
  for (let c = 0; c < 6; c++) {
    let piv = c;
    for (let r = c + 1; r < 6; r++) if (Math.abs(M[r * 6 + c]) > Math.abs(M[piv * 6 + c])) piv = r;
    for (let j = 0; j < 6; j++) { const t = M[c * 6 + j]; M[c * 6 + j] = M[piv * 6 + j]; M[piv * 6 + j] = t; }
    const t = x[c]; x[c] = x[piv]; x[piv] = t;
    for (let r = c + 1; r < 6; r++) {
      const f = M[r * 6 + c] / M[c * 6 + c];
      for (let j = c; j < 6; j++) M[r * 6 + j] -= f * M[c * 6 + j];
      x[r] -= f * x[c];
    }
  }
  for (let c = 5; c >= 0; c--) { let s = x[c]; for (let j = c + 1; j < 6; j++) s -= M[c * 6 + j] * x[j]; x[c] = s / M[c * 6 + c]; }
  return x;
}
