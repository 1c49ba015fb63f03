/**
 * From a validated scenario to a Simulation of a system of bodies and connections
 * (system/bodySystem.ts): each floating body's equations from its values (vesselBuild.ts), the
 * fixed bodies, the dynamic mooring lines and the scenario's connections resolved against the
 * bodies by name, the checks at the start (unknown bodies, overlapping hulls, lines too short,
 * fenders inside what they press against, line steps that would be unstable), and the assembled
 * initial state. Every refusal names the connection or body, the field and the value.
 */
import type { ModelWarning } from '../body/forceModel.ts';
import { AppliedLoad } from '../body/appliedLoad.ts';
import { rotationZyx } from '../body/kinematics.ts';
import { MOTION_SPEC } from '../body/motionSpec.ts';
import { BodyKinematics, WORLD, pointPosition, type Attachment, type Connection } from '../connections/connection.ts';
import { DynamicLine, internalDampingFromRatio, volumeEquivalentDiameter } from '../connections/dynamicLine.ts';
import { Fender } from '../connections/fender.ts';
import { Hawser, lengthForPretension } from '../connections/hawser.ts';
import { LineConnection } from '../connections/lineConnection.ts';
import { parseConnections, type ConnectionSpec, type EndSpec } from '../connections/spec.ts';
import { HYDRO_SPEC } from '../hydro/spec.ts';
import { chainEaFromMass, lineChannelStems } from '../mooring/system.ts';
import { mooringParamSpecs, type DynamicMooringLine } from '../mooring/spec.ts';
import { BodySystem, type MassCoupling, type SystemBody } from '../system/bodySystem.ts';
import { RadiationCoupling } from '../connections/radiationCoupling.ts';
import { prepareCoupledFrames } from '../system/coupledFrame.ts';
import { fitCoupledRadiation, massCoupling } from '../hydro/coupling.ts';
import type { MultiBodyDatabase } from '../hydro/multiBody.ts';
import { Simulation } from '../system/simulation.ts';
import { SEA_SPEC } from '../waves/spec.ts';
import { parseBodies, bodyValues, type BodySpec, type FixedBodySpec, type FloatingBodySpec } from './bodies.ts';
import type { BuildResult } from './build.ts';
import { CORE_SPEC } from './coreSpec.ts';
import type { ParamSpec, ValidationIssue } from './paramSpec.ts';
import type { ScenarioValues, ValidScenario } from './validate.ts';
import { buildVessel, hasDynamicLines, num, str, type BuildOptions, type BuiltVessel, type SectionBuilder } from './vesselBuild.ts';

/** The name of the lone vessel when the scenario has no `bodies` (connections refer to it so). */
export const LONE_VESSEL_NAME = 'vessel';
/** A dynamic line whose stable step falls below this is refused (s): it would take millions of steps per simulated minute. */
export const MIN_LINE_STEP_S = 1e-4;
/** An attachment point further than this outside its body's box is warned about (m). */
const POINT_OUTSIDE_WARN_M = 2;

const SPEC_BY_PATH: ReadonlyMap<string, ParamSpec> = new Map([...CORE_SPEC, ...HYDRO_SPEC, ...MOTION_SPEC, ...SEA_SPEC, ...mooringParamSpecs].map((p) => [p.path, p]));

/** A body's box in its own frame: centre and half extents (m); null when its shape is not known (a database body). */
interface BodyBox { readonly centre: [number, number, number]; readonly half: [number, number, number] }

interface Built {
  readonly spec: BodySpec;
  readonly vessel: BuiltVessel | null;
  readonly applied: AppliedLoad | null;
  readonly box: BodyBox | null;
  readonly fixedPose: Float64Array | null;
}

function fail(issues: ValidationIssue[]): BuildResult { return { ok: false, issues }; }

/** The scenario's bodies: its `bodies`, or the lone vessel. */
function bodySpecs(scenario: ValidScenario): { bodies: BodySpec[]; issues: ValidationIssue[] } {
  const f = scenario.freeform;
  if (f.bodies === undefined) {
    return { bodies: [{ kind: 'floating', name: LONE_VESSEL_NAME, path: '(vessel)', overrides: {}, prescribed: f['motion.prescribed'], hydroBody: null }], issues: [] };
  }
  const parsed = parseBodies(f.bodies, (p) => SPEC_BY_PATH.get(p));
  if (parsed.issues.length === 0 && f['motion.prescribed'] !== undefined) {
    parsed.issues.push({ path: 'motion.prescribed', message: 'with bodies, give each body its own motion.prescribed (bodies[i].motion.prescribed)' });
  }
  return parsed;
}

/** The scenario with the mooring lines all catenary: the stand-ins of the static equilibrium solve. */
function catenaryTwin(values: ScenarioValues, freeform: Readonly<Record<string, unknown>>): ValidScenario {
  const lines = freeform['mooring.lines'];
  const f: Record<string, unknown> = { ...freeform };
  if (Array.isArray(lines)) f['mooring.lines'] = lines.map((l) => (typeof l === 'object' && l !== null ? { ...(l as Record<string, unknown>), model: 'catenary' } : l));
  return { values: { ...values, 'mooring.line_model': 'catenary' }, freeform: f };
}

function fixedPoseOf(b: FixedBodySpec): Float64Array {
  return Float64Array.of(b.position[0], b.position[1], b.position[2], 0, 0, b.yaw);
}

export function buildSystemSimulation(scenario: ValidScenario, builders: readonly SectionBuilder[], options: BuildOptions): BuildResult {
  const v = scenario.values;
  const specs = bodySpecs(scenario);
  if (specs.issues.length > 0) return fail(specs.issues);
  const parsed = parseConnections(scenario.freeform.connections);
  if (parsed.issues.length > 0) return fail(parsed.issues);
  const firstFloating = specs.bodies.findIndex((b) => b.kind === 'floating');
  const issues: ValidationIssue[] = [];
  const warnings: ModelWarning[] = [];
  const built: Built[] = [];
  const interBody = parsed.connections.some((c) => c.type !== 'line' || c.from.body !== null);
  specs.bodies.forEach((spec, k) => {
    if (spec.kind === 'fixed') {
      built.push({ spec, vessel: null, applied: null, box: { centre: [0, 0, 0], half: [spec.size[0] / 2, spec.size[1] / 2, spec.size[2] / 2] }, fixedPose: fixedPoseOf(spec) });
      return;
    }
    const first = k === firstFloating;
    const values = bodyValues(v, spec, first);
    const freeform: Record<string, unknown> = { ...scenario.freeform };
    delete freeform.bodies; delete freeform.connections;
    if (!first) delete freeform['mooring.lines'];
    freeform['motion.prescribed'] = spec.prescribed;
    if (spec.prescribed === undefined) delete freeform['motion.prescribed'];
    const own: ValidScenario = { values, freeform };
    let hydro = first ? options.hydro ?? null : null;
    if (spec.hydroBody !== null) {
      const set = options.hydroSet ?? null;
      const at = set ? set.bodyNames.indexOf(spec.hydroBody) : -1;
      const db = set && at >= 0 ? set.bodies[at] : null;
      if (!db) {
        const known = set ? set.bodyNames.join(', ') : 'none (no multi-body database was imported)';
        issues.push({ path: `${spec.path}.hydro_body`, message: `body '${spec.name}': hydro_body '${spec.hydroBody}' is not a body of the imported database (its bodies: ${known})` });
        return;
      }
      hydro = db;
    }
    // The static equilibrium with catenary stand-ins for the dynamic lines (a prescribed body starts on its path).
    let equilibrium: Float64Array | null = null;
    const prescribed = spec.prescribed !== undefined || values['motion.hold_others'] === true;
    const standIns = hasDynamicLines({ values, freeform });
    if (values['simulation.start_from_equilibrium'] === true && options.equilibrium !== false && !prescribed && standIns) {
      const twin = buildVessel(catenaryTwin(values, freeform), builders, { ...options, hydro }, { first, prescribedPath: 'motion.prescribed' });
      if (!twin.ok) { issues.push(...twin.issues); return; }
      equilibrium = twin.value.equilibrium;
      if (interBody && first) warnings.push({ code: 'system.equilibrium', message: 'simulation.start_from_equilibrium: each body is put at its own equilibrium (restoring, mooring, steady load); the connections between bodies are left out of that solve.' });
    }
    const applied = new AppliedLoad();
    const adapt = options.adaptForceModels;
    // Without dynamic lines the body solves its own equilibrium (its force models as in a lone run).
    const r = buildVessel(own, builders, { ...options, hydro, adaptForceModels: (m) => { adapt?.(m); m.push(applied); } }, { first, noEquilibrium: standIns || prescribed, equilibrium, coupled: spec.hydroBody !== null });
    if (r.ok && interBody && first && r.value.equilibrium && !standIns) warnings.push({ code: 'system.equilibrium', message: 'simulation.start_from_equilibrium: each body is put at its own equilibrium (restoring, mooring, steady load); the connections between bodies are left out of that solve.' });
    if (!r.ok) {
      for (const i of r.issues) issues.push(specs.bodies.length > 1 || scenario.freeform.bodies !== undefined ? { path: i.path, message: `body '${spec.name}': ${i.message}` } : i);
      return;
    }
    const p = r.value.particulars;
    const box: BodyBox | null = hydro && scenario.freeform.bodies !== undefined && spec.hydroBody !== null ? null
      : { centre: [0, 0, p.draft - p.depth / 2], half: [p.length / 2, p.breadth / 2, p.depth / 2] };
    built.push({ spec, vessel: r.value, applied, box, fixedPose: null });
    warnings.push(...r.value.warnings.map((w) => (specs.bodies.length > 1 ? { code: w.code, message: `${spec.name}: ${w.message}` } : w)));
  });
  if (issues.length > 0) return fail(issues);
  const coupled = couplingOf(built, options.hydroSet ?? null, v, issues, warnings);
  if (issues.length > 0) return fail(issues);

  // Kinematics at the start, for the checks and the connections' set-up.
  const kin = new BodyKinematics(built.length);
  built.forEach((b, k) => {
    const eta = b.fixedPose ?? b.vessel!.x0.subarray(6, 12);
    kin.eta.set(eta, 6 * k);
    kin.R.set(rotationZyx(new Float64Array(9), eta[3], eta[4], eta[5]), 9 * k);
  });
  issues.push(...overlapIssues(built, kin));
  if (issues.length > 0) return fail(issues);

  const byName = new Map(specs.bodies.map((b, k) => [b.name, k]));
  const connections: Connection[] = coupled ? [coupled.radiation] : [];
  const env = built[firstFloating].vessel!.environment;
  const seabedStiffness = num(v, 'mooring.seabed_stiffness_Pa_m'), seabedDamping = num(v, 'mooring.seabed_damping_Pa_s_m');
  const lineEnv = { rho: env.rho, g: env.g, depth: env.waterDepth, seabedStiffness, seabedDamping };

  // Dynamic mooring lines (the first body's mooring section): anchor fixed, fairlead on the body.
  const first = built[firstFloating].vessel!;
  const mooringStems = lineChannelStems(first.lineNames);
  for (const d of first.dynamicLines) connections.push(dynamicMooringLine(d, firstFloating, mooringStems[d.index], lineEnv));

  // The scenario's connections.
  const stems = lineChannelStems([...first.lineNames, ...parsed.connections.map((c) => c.name)]).slice(first.lineNames.length);
  parsed.connections.forEach((c, i) => {
    const made = makeConnection(c, stems[i], byName, built, kin, lineEnv, warnings, issues);
    if (made) connections.push(made);
  });
  if (issues.length > 0) return fail(issues);
  for (const c of connections) {
    const h = c.stableStep?.() ?? Infinity;
    if (h < MIN_LINE_STEP_S && c instanceof LineConnection) {
      const n = c.line.n;
      issues.push({ path: pathOfLine(c, parsed.connections), message: `line ${c.name}: ${n} segments give a largest stable step of ${h.toExponential(2)} s (its highest axial mode), below ${MIN_LINE_STEP_S} s: use fewer segments (segments = ${n})` });
    }
  }
  if (issues.length > 0) return fail(issues);

  const floating = built.filter((b) => b.vessel);
  const stemsOfBodies = lineChannelStems(specs.bodies.map((b) => b.name));
  const bodies: SystemBody[] = built.map((b, k) => ({
    name: b.spec.name,
    prefix: floating.length > 1 ? `${stemsOfBodies[k]}_` : '',
    model: b.vessel ? b.vessel.model : null,
    applied: b.applied,
    fixedPose: b.fixedPose,
    x0: b.vessel ? b.vessel.x0 : null,
    box: b.box,
  }));
  const system = new BodySystem(bodies, connections, coupled ? coupled.mass : null);
  const start = system.initialState();
  // The bodies' seakeeping frames predict their coupled motion, connections included (issue 25
  // item 1): set-up work at the system's calm equilibrium; the start state is made afresh after it.
  const coupledFrames = str(v, 'hydrodynamics.seakeeping_frame') === 'slow' ? prepareCoupledFrames(system, start) : null;
  const x0 = coupledFrames ? system.initialState() : start;
  system.coupledFrame = coupledFrames;
  if (coupledFrames) warnings.push(...coupledFrames.warnings);
  for (const c of connections) warnings.push(...c.warnings.splice(0));
  const tol = system.tolerances(num(v, 'solver.rtol'), num(v, 'solver.atol_m'), num(v, 'solver.atol_rad'));
  const simulation = new Simulation(system, {
    t0: 0, x0, outputInterval: num(v, 'simulation.output_interval_s'), rtol: tol.rtol, atol: tol.atol,
    maxStep: num(v, 'solver.max_step_s'), maxSteps: num(v, 'solver.max_steps'),
  });
  for (const w of warnings) if (!simulation.warnings.some((x) => x.code === w.code && x.message === w.message)) simulation.warnings.push(w);
  const lead = first;
  return {
    ok: true,
    value: {
      simulation, particulars: lead.particulars, environment: lead.environment, duration: num(v, 'simulation.duration_s'),
      equilibrium: lead.equilibrium, hydroModel: lead.hydroModel, database: lead.database,
      derived: floating.length > 1
        ? Object.fromEntries(floating.flatMap((b) => Object.entries(b.vessel!.derived).map(([key, value]) => [`${b.spec.name}.${key}`, value])))
        : lead.derived,
    },
  };
}

/**
 * The interaction through the water of the bodies taken from one multi-body database (two or
 * more): the coupled radiation memory (a connection) and the coupled added mass at infinite
 * frequency (hydro/coupling.ts). Null when fewer than two bodies come from the database. Refused:
 * prescribed motion on such a body (its constraint would need the coupled mass), and the
 * convolution radiation (the coupling is fitted in state space).
 */
function couplingOf(built: readonly Built[], set: MultiBodyDatabase | null, v: ScenarioValues, issues: ValidationIssue[], warnings: ModelWarning[]): { radiation: RadiationCoupling; mass: MassCoupling } | null {
  if (!set) return null;
  const members = built.map((b, k) => ({ b, k, at: b.spec.kind === 'floating' && b.spec.hydroBody !== null ? set.bodyNames.indexOf(b.spec.hydroBody) : -1 })).filter((m) => m.at >= 0 && m.b.vessel);
  if (members.length < 2) return null;
  const seen = new Set<number>();
  for (const m of members) {
    const spec = m.b.spec as FloatingBodySpec;
    if (seen.has(m.at)) issues.push({ path: `${spec.path}.hydro_body`, message: `body '${spec.name}': hydro_body '${spec.hydroBody}' is taken by another body already (each body of the database once)` });
    seen.add(m.at);
    if (m.b.vessel!.model.prescribed) issues.push({ path: `${spec.path}.motion.prescribed`, message: `body '${spec.name}': prescribed motion is not available for a body of a multi-body database that interacts with others (the coupled added mass); take it from a file of its own` });
  }
  if (str(v, 'hydrodynamics.radiation') === 'convolution') issues.push({ path: 'hydrodynamics.radiation', message: `the bodies of ${set.name} interact through a coupled radiation fitted in state space: hydrodynamics.radiation = "convolution" is not available with them (got "convolution")` });
  if (issues.length > 0) return null;
  const order = members.map((m) => m.at);
  const sub: MultiBodyDatabase = {
    name: set.name, source: set.source,
    bodyNames: order.map((a) => set.bodyNames[a]), bodies: order.map((a) => set.bodies[a]),
    coupling: set.coupling.filter((c) => order.includes(c.row) && order.includes(c.col)).map((c) => ({ ...c, row: order.indexOf(c.row), col: order.indexOf(c.col) })),
  };
  const fit = fitCoupledRadiation(sub);
  warnings.push(...fit.warnings);
  const models = members.map((m) => m.b.vessel!.model);
  const dofMass = models.flatMap((md) => Array.from({ length: 6 }, (_, i) => md.M[i * 7]));
  const atolM = num(v, 'solver.atol_m'), atolRad = num(v, 'solver.atol_rad');
  const dofAtol = models.flatMap(() => [atolM, atolM, atolM, atolRad, atolRad, atolRad]);
  const system = members.map((m) => m.k);
  return {
    radiation: new RadiationCoupling(fit.fit, system, dofMass, dofAtol),
    mass: { bodies: system, C: massCoupling(models.map((md) => md.M), sub) },
  };
}

function pathOfLine(c: LineConnection, specs: readonly ConnectionSpec[]): string {
  const s = specs.find((x) => x.name === c.name);
  return s ? `${s.path}.segments` : 'mooring.segments';
}

function dynamicMooringLine(d: DynamicMooringLine, body: number, stem: string, env: ConstructorParameters<typeof DynamicLine>[1]): LineConnection {
  const def = d.def, s = d.settings;
  const ba = s.damping ?? internalDampingFromRatio(s.dampingRatio, def.length, s.segments, def.ea, d.massPerLength);
  const line = new DynamicLine({
    length: def.length, segments: s.segments, massPerLength: d.massPerLength,
    diameter: s.diameter ?? volumeEquivalentDiameter(d.massPerLength), ea: def.ea, internalDamping: ba,
    caNormal: s.caNormal, caTangential: s.caTangential, cdNormal: s.cdNormal, cdTangential: s.cdTangential, friction: def.friction ?? 0,
  }, { ...env, seabedStiffness: d.seabedStiffness, seabedDamping: d.seabedDamping });
  return new LineConnection({
    name: def.name ?? `line ${d.index + 1}`, stem,
    ends: [{ body: WORLD, point: def.anchorNed }, { body, point: def.fairleadBody }],
    line, breakingLoad: def.mbl, warningFraction: d.warningFraction, allowParting: d.allowParting,
  });
}

/** An end's body index (or WORLD), or an issue naming the connection, the field and the value. */
function resolveEnd(e: EndSpec, at: string, label: string, byName: ReadonlyMap<string, number>, issues: ValidationIssue[]): Attachment | null {
  if (e.body === null) return { body: WORLD, point: e.point };
  const k = byName.get(e.body);
  if (k === undefined) {
    issues.push({ path: `${at}.body`, message: `${label}: body '${e.body.slice(0, 60)}' is unknown (bodies: ${[...byName.keys()].join(', ')})` });
    return null;
  }
  return { body: k, point: e.point };
}

/** How far a point (body frame) lies outside a box (m, 0 inside). */
function outside(box: BodyBox, p: readonly number[]): number {
  let s = 0;
  for (let i = 0; i < 3; i++) {
    const d = Math.abs(p[i] - box.centre[i]) - box.half[i];
    if (d > 0) s += d * d;
  }
  return Math.sqrt(s);
}

function checkPoint(a: Attachment, at: string, label: string, built: readonly Built[], warnings: ModelWarning[]): void {
  if (a.body < 0) return;
  const box = built[a.body].box;
  if (!box) return;
  const d = outside(box, a.point);
  if (d > POINT_OUTSIDE_WARN_M) warnings.push({ code: 'connection.point_outside', message: `${label}: ${at} [${a.point.join(', ')}] lies ${d.toFixed(1)} m outside body '${built[a.body].spec.name}''s hull box.` });
}

function distanceAt(kin: BodyKinematics, a: Attachment, b: Attachment): number {
  const p = new Float64Array(6);
  pointPosition(kin, a.body, a.point, p, 0);
  pointPosition(kin, b.body, b.point, p, 3);
  const dx = p[3] - p[0], dy = p[4] - p[1], dz = p[5] - p[2];
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
}

function makeConnection(
  c: ConnectionSpec, stem: string, byName: ReadonlyMap<string, number>, built: readonly Built[], kin: BodyKinematics,
  lineEnv: ConstructorParameters<typeof DynamicLine>[1], warnings: ModelWarning[], issues: ValidationIssue[],
): Connection | null {
  const label = `${c.type} '${c.name.slice(0, 60)}'`;
  if (c.type === 'hawser' || c.type === 'line') {
    const a = resolveEnd(c.from, `${c.path}.from`, label, byName, issues);
    const b = resolveEnd(c.to, `${c.path}.to`, label, byName, issues);
    if (!a || !b) return null;
    if (a.body === b.body) { issues.push({ path: `${c.path}.to.body`, message: `${label}: both ends are on ${a.body < 0 ? 'the world' : `body '${built[a.body].spec.name}'`}` }); return null; }
    checkPoint(a, 'from.point_m', label, built, warnings);
    checkPoint(b, 'to.point_m', label, built, warnings);
    const d0 = distanceAt(kin, a, b);
    if (c.type === 'hawser') {
      let length: number;
      if (c.length !== null) length = c.length;
      else {
        if (!(c.pretension! < c.breakingLoad)) { issues.push({ path: `${c.path}.pretension_kN`, message: `${label}: pretension_kN = ${c.pretension! / 1000} is at or above its breaking load ${c.breakingLoad / 1000} kN` }); return null; }
        length = lengthForPretension(d0, c.pretension!, c.ea);
      }
      const t0 = d0 > length ? (c.ea * (d0 - length)) / length : 0;
      if (t0 >= c.breakingLoad) {
        const minimum = d0 / (1 + c.breakingLoad / c.ea);
        issues.push({ path: `${c.path}.length_m`, message: `${label}: length_m = ${length.toFixed(3)} is too short to reach: at the start the ends are ${d0.toFixed(3)} m apart and it would carry ${(t0 / 1000).toFixed(1)} kN, at or above its breaking load ${(c.breakingLoad / 1000).toFixed(1)} kN (at least ${minimum.toFixed(3)} m)` });
        return null;
      }
      if (c.length !== null && (d0 - length) / length > 0.2) {
        issues.push({ path: `${c.path}.length_m`, message: `${label}: length_m = ${length} is too short to reach: the ends are ${d0.toFixed(3)} m apart at the start (a stretch of ${((d0 / length - 1) * 100).toFixed(0)} %)` });
        return null;
      }
      return new Hawser({ name: c.name, stem, ends: [a, b], ea: c.ea, length, damping: c.damping, breakingLoad: c.breakingLoad });
    }
    const ea = c.ea ?? chainEaFromMass(c.massPerLength);
    const strainLimit = c.breakingLoad < Infinity ? c.breakingLoad / ea : 0.1;
    if (d0 > c.length * (1 + strainLimit)) {
      issues.push({ path: `${c.path}.length_m`, message: `${label}: length_m = ${c.length} is too short to reach: the ends are ${d0.toFixed(3)} m apart at the start (at least ${(d0 / (1 + strainLimit)).toFixed(3)} m${c.breakingLoad < Infinity ? ' without exceeding its breaking load' : ' for a stretch below 10 %'})` });
      return null;
    }
    const ba = c.damping ?? internalDampingFromRatio(c.dampingRatio, c.length, c.segments, ea, c.massPerLength);
    const line = new DynamicLine({
      length: c.length, segments: c.segments, massPerLength: c.massPerLength, diameter: c.diameter ?? volumeEquivalentDiameter(c.massPerLength),
      ea, internalDamping: ba, caNormal: c.caNormal, caTangential: c.caTangential, cdNormal: c.cdNormal, cdTangential: c.cdTangential,
    }, lineEnv);
    return new LineConnection({ name: c.name, stem, ends: [a, b], line, breakingLoad: c.breakingLoad, warningFraction: 0.6, allowParting: true });
  }
  // A fender.
  const at = resolveEnd(c.at, `${c.path}`, label, byName, issues);
  if (!at) return null;
  let otherBody = WORLD;
  if (c.against.body !== null) {
    const k = byName.get(c.against.body);
    if (k === undefined) { issues.push({ path: `${c.path}.against`, message: `${label}: against body '${c.against.body.slice(0, 60)}' is unknown (bodies: ${[...byName.keys()].join(', ')})` }); return null; }
    otherBody = k;
  }
  if (otherBody === at.body) { issues.push({ path: `${c.path}.against`, message: `${label}: it presses against its own body` }); return null; }
  checkPoint(at, 'point_m', label, built, warnings);
  let point: [number, number, number], normal: [number, number, number];
  if (c.against.point && c.against.normal) { point = c.against.point; normal = c.against.normal; }
  else {
    const box = built[otherBody].box;
    if (!box) { issues.push({ path: `${c.path}.against`, message: `${label}: body '${built[otherBody].spec.name}' has no box to press against: give against.point_m and against.normal` }); return null; }
    const face = nearestFace(kin, at, otherBody, box);
    point = face.point; normal = face.normal;
  }
  const fender = new Fender({
    name: c.name, stem, at, against: { body: otherBody, point, normal }, reach: c.reach,
    law: { stiffness: c.stiffness, cubic: c.cubic, curve: c.curve ? { deflection: Float64Array.from(c.curve.deflection), force: Float64Array.from(c.curve.force) } : null },
    damping: c.damping, friction: c.friction,
  });
  fender.evaluate(kin, new Float64Array(0), null);
  kin.load.fill(0);
  if (fender.compression > c.reach) {
    issues.push({ path: `${c.path}.point_m`, message: `${label}: its centre starts ${(fender.compression - c.reach).toFixed(3)} m inside ${otherBody < 0 ? 'the plane it presses against' : `body '${built[otherBody].spec.name}'`} (compression ${fender.compression.toFixed(3)} m, reach ${c.reach} m): move the bodies apart or the fender out` });
    return null;
  }
  return fender;
}

/** The face of `box` (body `other`'s frame) facing the fender's centre at the start: a point of it and its outward normal. */
function nearestFace(kin: BodyKinematics, at: Attachment, other: number, box: BodyBox): { point: [number, number, number]; normal: [number, number, number] } {
  const p = new Float64Array(3);
  pointPosition(kin, at.body, at.point, p, 0);
  const R = kin.R, r = 9 * other, e = 6 * other;
  const d = [p[0] - kin.eta[e], p[1] - kin.eta[e + 1], p[2] - kin.eta[e + 2]];
  const local = [0, 1, 2].map((i) => R[r + i] * d[0] + R[r + 3 + i] * d[1] + R[r + 6 + i] * d[2]);
  // The face whose outward distance to the point is the largest (the point is outside it).
  let best = -Infinity, axis = 0, sign = 1;
  for (let i = 0; i < 3; i++) {
    for (const s of [1, -1]) {
      const dist = s * (local[i] - box.centre[i]) - box.half[i];
      if (dist > best) { best = dist; axis = i; sign = s; }
    }
  }
  const point: [number, number, number] = [box.centre[0], box.centre[1], box.centre[2]];
  point[axis] += sign * box.half[axis];
  const normal: [number, number, number] = [0, 0, 0];
  normal[axis] = sign;
  return { point, normal };
}

/**
 * Boxes of two bodies that overlap at the start (horizontal separating axes of the yawed boxes,
 * and their vertical extents), each pair named with the field that moves them apart.
 */
function overlapIssues(built: readonly Built[], kin: BodyKinematics): ValidationIssue[] {
  const out: ValidationIssue[] = [];
  const corners = (k: number): { c: [number, number]; u: [number, number][]; h: [number, number]; z: [number, number] } | null => {
    const box = built[k].box;
    if (!box) return null;
    const R = kin.R, r = 9 * k, e = 6 * k;
    const cx = kin.eta[e] + R[r] * box.centre[0] + R[r + 1] * box.centre[1] + R[r + 2] * box.centre[2];
    const cy = kin.eta[e + 1] + R[r + 3] * box.centre[0] + R[r + 4] * box.centre[1] + R[r + 5] * box.centre[2];
    const cz = kin.eta[e + 2] + R[r + 6] * box.centre[0] + R[r + 7] * box.centre[1] + R[r + 8] * box.centre[2];
    return { c: [cx, cy], u: [[R[r], R[r + 3]], [R[r + 1], R[r + 4]]], h: [box.half[0], box.half[1]], z: [cz - box.half[2], cz + box.half[2]] };
  };
  for (let i = 0; i < built.length; i++) {
    const a = corners(i);
    if (!a) continue;
    for (let j = i + 1; j < built.length; j++) {
      const b = corners(j);
      if (!b) continue;
      if (a.z[1] <= b.z[0] || b.z[1] <= a.z[0]) continue;
      let minOverlap = Infinity;
      for (const axis of [...a.u, ...b.u]) {
        const proj = (o: typeof a) => Math.abs(o.u[0][0] * axis[0] + o.u[0][1] * axis[1]) * o.h[0] + Math.abs(o.u[1][0] * axis[0] + o.u[1][1] * axis[1]) * o.h[1];
        const dist = Math.abs((b.c[0] - a.c[0]) * axis[0] + (b.c[1] - a.c[1]) * axis[1]);
        minOverlap = Math.min(minOverlap, proj(a) + proj(b) - dist);
      }
      if (minOverlap > 1e-9) {
        const sb = built[j].spec;
        const field = sb.kind === 'fixed' ? `${sb.path}.position_ned_m` : sb.path === '(vessel)' ? 'initial.y_m' : `${sb.path}.initial.y_m`;
        out.push({ path: field, message: `bodies '${built[i].spec.name}' and '${sb.name}' overlap at the start by ${minOverlap.toFixed(3)} m (their hull boxes): move them apart (${field})` });
      }
    }
  }
  return out;
}
