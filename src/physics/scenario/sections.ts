/**
 * The registry of scenario sections: each contributes parameters (validation, panel, docs, --set)
 * and, optionally, force models at build time. Adding a physics model means adding a section here.
 */
import { MAX_SEA_LAYERS } from '../waves/blend.ts';
import { CORE_SPEC } from './coreSpec.ts';
import type { ParamSpec, ValidationIssue } from './paramSpec.ts';
import { buildIssues, buildSimulation, effectiveHydroModel, environmentOf, num, particularsOf, type SectionBuilder } from './build.ts';
import { checkWork, lineStepEstimate, type WorkShape } from './limits.ts';
import { MOTION_CHANNELS } from '../system/simulation.ts';
import { DRIFT_CHANNELS, WAVE_CHANNELS } from '../waves/waveLoads.ts';
import { isPlainObject, scenarioToJson, validateScenario, type ScenarioSection, type ScenarioValues, type ValidScenario, type ValidationResult } from './validate.ts';
import { SEA_SPEC, buildSea } from '../waves/spec.ts';
import { calmSea } from '../waves/sea.ts';
import { CalmWaveModel, WaveLoadModel, radiationCoefficientsFor } from '../waves/waveLoads.ts';
import { validateEvents, validateEventsSteps } from './events.ts';
import { BemExcitationModel, headingGapWarnings } from '../hydro/bemExcitation.ts';
import type { HydroDatabase } from '../hydro/database.ts';
import { HYDRO_SPEC } from '../hydro/spec.ts';
import { HULL_SPEC } from '../hull/scenarioSpec.ts';
import { mooringFromScenario, mooringParamSpecs, validateMooringLines } from '../mooring/spec.ts';
import { checkMeasured, elevationOf } from '../twin/scenario.ts';
import { MEASURED_MAX_COMPONENTS } from '../waves/measured.ts';
import { chainEaFromMass } from '../mooring/system.ts';
import { MOTION_SPEC, parsePrescribed } from '../body/motionSpec.ts';
import { parseConnections } from '../connections/spec.ts';
import { parseBodies } from './bodies.ts';

/** The nested `sea` object of a validated scenario, with the regular-wave period defaulted when neither period nor wavelength is given. */
function seaObject(values: ScenarioValues, freeform: Readonly<Record<string, unknown>>): Record<string, unknown> {
  const json = scenarioToJson({ values, freeform });
  const sea = (json.sea ?? {}) as Record<string, unknown>;
  const regular = (sea.regular ?? {}) as Record<string, unknown>;
  if (regular.period_s === null && regular.wavelength_m === null) {
    const p = SEA_SPEC.find((q) => q.path === 'sea.regular.period_s');
    regular.period_s = p && p.kind === 'number' ? p.default : null;
  }
  return sea;
}

const seaSection: ScenarioSection = {
  spec: SEA_SPEC,
  freeform: ['sea.spectrum.table'],
  crossCheck(values, freeform) {
    if (values['sea.type'] === 'none') return [];
    const r = buildSea(seaObject(values, freeform), num(values, 'environment.water_depth_m'), num(values, 'simulation.duration_s'), num(values, 'environment.gravity_m_s2'), elevationOf(freeform));
    return r.issues;
  },
};

/** `measured`: a measured record, its channel map, window and time offset (twin/scenario.ts, docs/twin.md). */
const measuredSection: ScenarioSection = {
  spec: [],
  freeform: ['measured'],
  crossCheck: (_values, freeform) => checkMeasured(freeform.measured),
};

/** The drift's channels are written where the drift model is on and the database has drift data (waves/framedLayer.ts). */
function driftChannels(v: ScenarioValues, db: HydroDatabase | null): boolean {
  return v['hydrodynamics.drift'] !== 'off' && !!db?.meanDrift;
}

const buildSeaSection: SectionBuilder = (scenario, p, env, ctx) => {
  const v = scenario.values;
  const vessel = { L: p.length, B: p.breadth, T: p.draft };
  if (v['sea.type'] === 'none') {
    // A calm sea still has its (zero) wave model, so that a live change can bring waves in
    // without changing the output columns; no radiation damping is added in calm water.
    return { ok: true, value: { forceModels: [new CalmWaveModel(calmSea(env.waterDepth, env.g), driftChannels(v, ctx.database))] } };
  }
  const r = buildSea(seaObject(v, scenario.freeform), env.waterDepth, num(v, 'simulation.duration_s'), env.g, elevationOf(scenario.freeform));
  if (!r.sea) return { ok: false, issues: r.issues };
  if (ctx.database) {
    // BEM: the database's excitation; radiation is A(infinity) + memory (build.ts), no constant damping.
    const gapWarnings = headingGapWarnings(r.sea, ctx.database, num(v, 'initial.yaw_deg') * Math.PI / 180);
    return { ok: true, value: { forceModels: [new BemExcitationModel(r.sea, ctx.database, driftChannels(v, ctx.database))], warnings: [...r.warnings, ...gapWarnings] } };
  }
  // The report's constant-coefficient approach: radiation damping at one frequency (the wave's,
  // the spectral peak's, or the heave natural frequency), added to the user's viscous damping.
  // The closed-form added mass A33 = rho B T L does not depend on frequency (vessel.heave_added_mass_factor = 1).
  const rad = radiationCoefficientsFor(r.sea, vessel, { c3d: r.loads.c3d, rho: env.rho, mode: r.loads.radiationFrequency, vesselHeading_rad: num(v, 'initial.yaw_deg') * Math.PI / 180 });
  const model = new WaveLoadModel(r.sea, vessel, {
    c3d: r.loads.c3d, includeFkHorizontal: r.loads.includeFkHorizontal, rho: env.rho,
    radiationDamping: [0, 0, rad.B33, rad.B44pot, rad.B55, 0],
  });
  return {
    ok: true,
    value: {
      forceModels: [model],
      extraDampingDiagonal: { 2: rad.B33, 3: rad.B44pot, 4: rad.B55 },
      warnings: [...r.warnings],
    },
  };
};

const mooringSection: ScenarioSection = {
  spec: mooringParamSpecs,
  freeform: ['mooring.lines'],
  crossCheck(values, freeform) {
    const lines = freeform['mooring.lines'];
    if (lines === undefined) return [];
    const issues: ValidationIssue[] = validateMooringLines(lines, num(values, 'environment.water_depth_m'), num(values, 'environment.water_density_kg_m3'), num(values, 'environment.gravity_m_s2'));
    return issues;
  },
};

const buildMooringSection: SectionBuilder = (scenario, p, env) => {
  const json = scenarioToJson(scenario);
  const r = mooringFromScenario(json.mooring, { length: p.length, breadth: p.breadth, depth: p.depth, draft: p.draft }, env.waterDepth, env.rho, env.g);
  if (r.issues.length > 0) return { ok: false, issues: r.issues };
  return { ok: true, value: { forceModels: r.system ? [r.system] : [], dynamicLines: r.dynamic, lineNames: r.names } };
};

/**
 * Lines, wave components, bodies, dynamic lines and their nodes, connections and row width of a
 * validated scenario: what its cost depends on (limits.ts estimateWork). The dynamic lines'
 * stable step is estimated from their segments, length, EA and mass (lineStepEstimate), without
 * building them.
 */
export function workShapeOf(values: ScenarioValues, freeform: Readonly<Record<string, unknown>>): WorkShape {
  const explicit = freeform['mooring.lines'];
  const moored = values['mooring.enabled'] === true;
  const mooringLines: Record<string, unknown>[] = moored ? (Array.isArray(explicit) ? explicit.filter(isObject) : [{}, {}, {}, {}]) : [];
  const sea = values['sea.type'];
  // A measured sea has at most one component per two samples of its record, and at most its cap.
  const data = (freeform.measured as { data?: unknown } | undefined)?.data;
  const rows = Array.isArray(data) && Array.isArray(data[0]) ? data[0].length : 0;
  const components = sea === 'none' ? 0 : sea === 'regular' ? 1
    : sea === 'measured' ? Math.min(num(values, 'sea.measured.max_components') ?? MEASURED_MAX_COMPONENTS, Math.ceil(rows / 2))
      : num(values, 'sea.irregular.components');
  const bodiesList = Array.isArray(freeform.bodies) ? freeform.bodies.filter(isObject) : [{}];
  const bodies = Math.max(1, bodiesList.filter((b) => b.kind !== 'fixed').length);
  const connections = Array.isArray(freeform.connections) ? freeform.connections.filter(isObject) : [];
  let dynamicLines = 0, dynamicNodes = 0, lineStep = Infinity, catenary = 0;
  const addLine = (segments: number, length: number, ea: number, mass: number) => {
    if (!(segments >= 2 && length > 0 && ea > 0 && mass > 0)) return;
    dynamicLines++;
    dynamicNodes += segments - 1;
    lineStep = Math.min(lineStep, lineStepEstimate(segments, length, ea, mass));
  };
  const sectionModel = values['mooring.line_model'];
  for (const l of mooringLines) {
    if ((l.model ?? sectionModel) !== 'dynamic') { catenary++; continue; }
    const mass = typeof l.mass_kg_m === 'number' ? l.mass_kg_m : typeof l.submerged_weight_N_m === 'number' ? l.submerged_weight_N_m / 8.5 : num(values, 'mooring.line_mass_kg_m');
    const ea = typeof l.ea_N === 'number' ? l.ea_N : optNumOf(values, 'mooring.ea_N') ?? chainEaFromMass(mass);
    const length = typeof l.length_m === 'number' ? l.length_m : num(values, 'mooring.line_length_m');
    addLine(typeof l.segments === 'number' ? l.segments : num(values, 'mooring.segments'), length, ea, mass);
  }
  let others = 0;
  for (const c of connections) {
    if (c.type !== 'line') { others++; continue; }
    const mass = typeof c.mass_kg_m === 'number' ? c.mass_kg_m : 0;
    addLine(typeof c.segments === 'number' ? c.segments : 20, typeof c.length_m === 'number' ? c.length_m : 0, typeof c.ea_N === 'number' ? c.ea_N : chainEaFromMass(mass), mass);
  }
  // Timed changes, and the seas they keep alive at once: each change of a sea field cross-fades.
  const events = Array.isArray(freeform.events) ? (freeform.events as unknown[]) : [];
  const seaChanges = events.filter((e) => e !== null && typeof e === 'object' && Object.keys((e as { set?: object }).set ?? {}).some((p) => /^(sea|environment|vessel)\./.test(p))).length;
  const transition = values['sea.transition_s'];
  return {
    lines: catenary, components, bodies, dynamicLines, dynamicNodes, lineStep_s: lineStep, connections: others,
    seaLayers: sea === 'none' || !(typeof transition === 'number' && transition > 0) ? 1 : Math.min(MAX_SEA_LAYERS, 1 + seaChanges),
    events: events.length,
    maxStep_s: num(values, 'solver.max_step_s'),
    outputInterval_s: num(values, 'simulation.output_interval_s'),
    // A calm sea keeps its (zero) wave columns, so that a live change can bring waves in.
    // (the drift's three where it is on with model bem: the built-in database has its data)
    channels: bodies * (MOTION_CHANNELS.length - 1 + WAVE_CHANNELS.length + (values['hydrodynamics.drift'] !== 'off' && values['hydrodynamics.model'] === 'bem' ? DRIFT_CHANNELS.length : 0)) + 1 + 4 * catenary + 5 * dynamicLines + 3 * others + 3,
  };
}

function isObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function optNumOf(v: ScenarioValues, path: string): number | null {
  const x = v[path];
  return typeof x === 'number' ? x : null;
}

const coreSection: ScenarioSection = {
  spec: CORE_SPEC,
  crossCheck(values, freeform) {
    // The loading (draft, stability) is checked here, so a panel edit is refused with the field named.
    const p = particularsOf(values, environmentOf(values));
    if (!p.ok) return p.issues;
    const work = checkWork(workShapeOf(values, freeform));
    return work ? [work] : [];
  },
};

/** Bodies, connections and prescribed motion (scenario/bodies.ts, connections/spec.ts, body/motionSpec.ts): their structure here, their geometry at the build. */
const systemSection: ScenarioSection = {
  spec: MOTION_SPEC,
  freeform: ['motion.prescribed', 'bodies', 'connections'],
  crossCheck(_values, freeform) {
    const issues: ValidationIssue[] = [];
    issues.push(...parsePrescribed(freeform['motion.prescribed']).issues);
    issues.push(...parseBodies(freeform.bodies, findParam).issues);
    issues.push(...parseConnections(freeform.connections).issues);
    return issues;
  },
};

const PARAM_SECTIONS: readonly ScenarioSection[] = [
  { spec: HULL_SPEC },
  coreSection,
  { spec: HYDRO_SPEC },
  measuredSection,
  seaSection,
  mooringSection,
  systemSection,
];

/** `events`: timed live changes, checked against the spec and the other sections' cross-checks, and by building the state after each. */
const eventsSection: ScenarioSection = {
  spec: [],
  freeform: ['events'],
  crossCheck: (values, freeform) => validateEvents(freeform.events, values, freeform, PARAM_SECTIONS, findParam, buildCheck(values, freeform)),
};

/** The events' full check (a build of each changed state), for validate() and validateSteps(). */
function buildCheck(values: ScenarioValues, freeform: Readonly<Record<string, unknown>>) {
  return (v: ScenarioValues) => {
    const built = buildSimulation({ values: v, freeform }, SECTION_BUILDERS, { equilibrium: false, requireHydroModel: effectiveHydroModel(values) });
    return built.ok ? null : built.issues;
  };
}

/** `events` taken as they are, checked afterwards in steps (validateSteps). */
const eventsSectionDeferred: ScenarioSection = { spec: [], freeform: ['events'] };

/** `events` as above, each changed state checked by buildIssues instead of a build (validateWithoutModels). */
const eventsSectionWithoutModels: ScenarioSection = {
  spec: [],
  freeform: ['events'],
  crossCheck: (values, freeform) => validateEvents(freeform.events, values, freeform, PARAM_SECTIONS, findParam,
    (v) => buildIssues({ values: v, freeform }, SECTION_BUILDERS, effectiveHydroModel(values))),
};

export const SECTIONS: readonly ScenarioSection[] = [...PARAM_SECTIONS, eventsSection];
const SECTIONS_WITHOUT_MODELS: readonly ScenarioSection[] = [...PARAM_SECTIONS, eventsSectionWithoutModels];
const SECTIONS_DEFERRED_EVENTS: readonly ScenarioSection[] = [...PARAM_SECTIONS, eventsSectionDeferred];

export const SECTION_BUILDERS: readonly SectionBuilder[] = [buildSeaSection, buildMooringSection];

/**
 * Fields of features a scenario may not use (dynamic lines, prescribed motion): the scenario a
 * CSV carries (csvScenarioJson) leaves them out while they are at their defaults, so that a
 * scenario without those features writes the CSV it wrote before they existed, byte for byte.
 * (Left out, they take the same defaults when the CSV's scenario is read back.)
 */
const QUIET_WHEN_DEFAULT: ReadonlyMap<string, unknown> = new Map(
  [...mooringParamSpecs.filter((p) => ['mooring.line_model', 'mooring.segments', 'mooring.diameter_m', 'mooring.internal_damping_ratio', 'mooring.internal_damping_N_s', 'mooring.ca_normal', 'mooring.ca_tangential', 'mooring.cd_normal', 'mooring.cd_tangential', 'mooring.seabed_stiffness_Pa_m', 'mooring.seabed_damping_Pa_s_m'].includes(p.path)), ...MOTION_SPEC]
    .map((p) => [p.path, p.kind === 'number' && p.optional ? null : p.default]),
);

/**
 * A complete scenario's JSON as a CSV's `# scenario:` line carries it: the QUIET_WHEN_DEFAULT
 * fields only when set (an object left empty goes too). The CLI's runs and the page's recorded
 * CSV both write it, so they stay byte for byte alike.
 */
export function csvScenarioOf(json: Readonly<Record<string, unknown>>): Record<string, unknown> {
  const out = JSON.parse(JSON.stringify(json)) as Record<string, unknown>;
  for (const [path, dflt] of QUIET_WHEN_DEFAULT) {
    const parts = path.split('.');
    const parent = parts.slice(0, -1).reduce<Record<string, unknown> | undefined>((node, key) => (node && typeof node[key] === 'object' && node[key] !== null ? node[key] as Record<string, unknown> : undefined), out);
    const key = parts[parts.length - 1];
    if (parent && key in parent && parent[key] === dflt) delete parent[key];
    if (parent && Object.keys(parent).length === 0 && parts.length === 2) delete out[parts[0]];
  }
  return out;
}

/** csvScenarioOf of a validated scenario. */
export function csvScenarioJson(scenario: ValidScenario): Record<string, unknown> {
  return csvScenarioOf(scenarioToJson(scenario));
}

/** Every parameter, in panel order. */
export const ALL_PARAMS: readonly ParamSpec[] = PARAM_SECTIONS.flatMap((s) => s.spec);
const PARAM_BY_PATH: ReadonlyMap<string, ParamSpec> = new Map(ALL_PARAMS.map((p) => [p.path, p]));

export function findParam(path: string): ParamSpec | undefined {
  return PARAM_BY_PATH.get(path);
}

/** Validates any JSON value as a scenario against every section. */
export function validate(input: unknown): ValidationResult {
  return remembered(input, SECTIONS, fullMemo);
}

/**
 * validate() in steps: the fields first, then the events' changed states one at a time, yielding
 * the index of each built (so the CLI honours a signal while a scenario with many events is
 * prepared); the same result as validate().
 */
export function* validateSteps(input: unknown): Generator<number, ValidationResult> {
  const base = validateScenario(input, SECTIONS_DEFERRED_EVENTS);
  const events = base.ok ? base.scenario.freeform.events : undefined;
  if (!base.ok || !Array.isArray(events) || events.length === 0) return validate(input);
  const { values, freeform } = base.scenario;
  const issues = yield* validateEventsSteps(events, values, freeform, PARAM_SECTIONS, findParam, buildCheck(values, freeform));
  return issues.length > 0 ? { ok: false, issues } : base;
}

/**
 * Timed changes cost a build of each changed state to check (2,000 sea components: tens of ms
 * each): the last scenario with events is remembered by its JSON text, so a Stop, a Reset or a
 * re-export of the same scenario is not checked again (validation is a function of the text).
 */
type Memo = { last: { readonly text: string; readonly result: ValidationResult } | null };
const fullMemo: Memo = { last: null }, pageMemo: Memo = { last: null };
function remembered(input: unknown, sections: readonly ScenarioSection[], memo: Memo): ValidationResult {
  if (!isPlainObject(input) || !Array.isArray(input.events) || input.events.length === 0) return validateScenario(input, sections);
  let text: string;
  try { text = JSON.stringify(input); } catch { return validateScenario(input, sections); }
  if (memo.last !== null && memo.last.text === text) return memo.last.result;
  const result = validateScenario(input, sections);
  memo.last = { text, result };
  return result;
}

/**
 * Remembers a validation made in steps (validateSteps) as validate()'s of `input`: the page's
 * worker checks a new scenario in steps and then loads its complete JSON, and Stop and Reset load
 * it again; validate() of that JSON gives the same result (validation is a function of the text,
 * and the complete JSON holds the values it found).
 */
export function rememberValidation(input: unknown, result: ValidationResult): void {
  let text: string;
  try { text = JSON.stringify(input); } catch { return; }
  fullMemo.last = { text, result };
}

/**
 * validate() with a scenario's events checked by buildIssues (the same refusals: the loading and
 * the draft after each change, the draft against the depth, the built-in database's draft range,
 * the sea and the lines) instead of building each changed state: the page's check. The page then
 * carries no vessel-model build and no built-in BEM database (565 kB, 190 kB gzipped), and a
 * panel edit of a scenario with events builds no model on the main thread. The worker loads every
 * scenario through validate().
 */
export function validateWithoutModels(input: unknown): ValidationResult {
  return remembered(input, SECTIONS_WITHOUT_MODELS, pageMemo);
}
