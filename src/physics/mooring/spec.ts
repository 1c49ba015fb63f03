/**
 * Scenario parameters of the mooring (path prefix 'mooring.'), the validator for an explicit
 * 'mooring.lines' array, and the builder from a scenario's 'mooring' object to a MooringSystem.
 * The water depth is shared with the rest of the scenario (environment.water_depth_m) and comes
 * in as a function argument.
 */

import type { ParamSpec, ValidationIssue } from '../scenario/paramSpec.ts';
import { checkValue } from '../scenario/validate.ts';
import { validateCatenaryInputs, createCatenaryResult, solveCatenary } from './catenary.ts';
import {
  DEFAULT_WARNING_FRACTION, MooringSystem, STEEL_DENSITY, chainEaFromMass, defaultSpreadLines,
  submergedWeightFromMass, type HullBox, type MooringLineDef,
} from './system.ts';
import { hypot } from '../math/detmath.ts';
import { MAX_MOORING_LINES } from '../scenario/limits.ts';

/** Characters of a mooring line's name. */
export const MAX_LINE_NAME_CHARS = 200;

const GROUP = 'Mooring';

export const mooringParamSpecs: readonly ParamSpec[] = [
  {
    kind: 'boolean', path: 'mooring.enabled', label: 'Mooring', group: GROUP, applies: 'reset', default: false,
    description: 'Moor the barge with quasi-static elastic catenary lines (a four-corner spread, or mooring.lines when given). Reset only: it adds or removes the line columns of the output.',
  },
  {
    kind: 'number', path: 'mooring.spread_angle_deg', label: 'Spread angle', unit: 'deg', group: GROUP, applies: 'live',
    default: 45, min: 0, max: 90, step: 1,
    description: 'Horizontal angle of each corner line from the ship\'s x axis, splayed outward (0: along the hull, 90: abeam).',
  },
  {
    kind: 'number', path: 'mooring.line_mass_kg_m', label: 'Line mass', unit: 'kg/m', group: GROUP, applies: 'live',
    default: 200, min: 5, max: 1000, step: 1,
    description: 'Mass per metre in air of the steel line; the submerged weight is m g (1 - rho_w/7850). 200 kg/m is 100 mm R4 studless chain.',
  },
  {
    kind: 'number', path: 'mooring.breaking_load_kN', label: 'Breaking load (MBL)', unit: 'kN', group: GROUP, applies: 'live',
    default: 500, min: 0, minExclusive: true, max: 50000, step: 10,
    description: 'Minimum breaking load. A line whose fairlead tension reaches it parts (see allow_parting). The demo default 500 kN is far below the ~9.9 MN of real 100 mm chain.',
  },
  {
    kind: 'number', path: 'mooring.radial_distance_m', label: 'Radial distance', unit: 'm', group: GROUP, applies: 'live',
    default: 200, min: 10, max: 2000, step: 1,
    description: 'Horizontal distance from each fairlead to its anchor at the mean position.',
  },
  {
    kind: 'number', path: 'mooring.line_length_m', label: 'Line length', unit: 'm', group: GROUP, applies: 'live',
    default: 222, min: 0, minExclusive: true, max: 5000, step: 1,
    description: 'Unstretched length of each line. It must reach from fairlead to anchor without exceeding the MBL: at least sqrt(R^2 + h^2)/(1 + MBL/EA).',
  },
  {
    kind: 'number', path: 'mooring.ea_N', label: 'Axial stiffness EA', unit: 'N', group: GROUP, applies: 'live',
    default: chainEaFromMass(200), min: 0, minExclusive: true, max: 1e12, optional: true,
    description: 'Axial stiffness of the line. Leave empty for R4 studless chain of the given mass: EA = 85.6e9 d^2 - 3.93e7 d^3 with d = sqrt(m/20e3) (MoorPy default library).',
  },
  {
    kind: 'number', path: 'mooring.friction_coefficient', label: 'Seabed friction', unit: '-', group: GROUP, applies: 'live',
    default: 0, min: 0, max: 2, step: 0.05,
    description: 'Coulomb friction coefficient of the line on the seabed (fully mobilised toward the fairlead). Changes the anchor tension, hardly the fairlead tension. Chain on clay is about 0.7-1.0.',
  },
  {
    kind: 'number', path: 'mooring.warning_fraction', label: 'Warning at', unit: '-', group: GROUP, applies: 'live',
    default: DEFAULT_WARNING_FRACTION, min: 0, minExclusive: true, max: 1, step: 0.05,
    description: 'Fraction of the MBL above which a line is flagged as a warning (0.6 = 1/1.67, the API RP 2SK intact safety factor for dynamic analysis).',
  },
  {
    kind: 'boolean', path: 'mooring.allow_parting', label: 'Lines can part', group: GROUP, applies: 'live', default: true,
    description: 'When on, a line that reaches its MBL parts and stops pulling (an event is logged); when off it is only flagged.',
  },
  // Dynamic (lumped-mass) lines: docs/mooring.md, "Dynamic lines".
  {
    kind: 'enum', path: 'mooring.line_model', label: 'Line model', group: GROUP, applies: 'reset', options: ['catenary', 'dynamic'], default: 'catenary',
    description: 'catenary: quasi-static elastic catenaries (no line inertia or drag); dynamic: lumped-mass lines in MoorDyn v2\'s formulation, their nodes integrated with the vessel (inertia, drag, seabed contact: the dynamic tension of a fast-moving fairlead). mooring.lines[i].model sets it per line. Reset only: dynamic lines add states and columns.',
  },
  {
    kind: 'number', path: 'mooring.segments', label: 'Segments per dynamic line', unit: '-', group: GROUP, applies: 'reset', default: 20, min: 2, max: 200, integer: true, step: 1,
    description: 'Equal segments of each dynamic line (N + 1 nodes, N - 1 of them states). More segments resolve the shape and the axial waves better, and need a smaller step: the highest axial mode 2 (N/L) sqrt(EA/w) bounds it.',
  },
  {
    kind: 'number', path: 'mooring.diameter_m', label: 'Volume-equivalent diameter', unit: 'm', group: GROUP, applies: 'reset', default: 0.18, min: 0, minExclusive: true, max: 5, optional: true,
    description: 'Dynamic lines: the diameter d whose area pi d^2/4 displaces the line\'s volume, so that the submerged weight is the catenary\'s. Leave empty for steel of the line mass: d = sqrt(4 m/(pi 7850)) (0.180 m for 200 kg/m). Drag and added mass act on it (MoorDyn\'s convention).',
  },
  {
    kind: 'number', path: 'mooring.internal_damping_ratio', label: 'Internal damping ratio', unit: '-', group: GROUP, applies: 'reset', default: 1, min: 0, max: 10, step: 0.05,
    description: 'Dynamic lines: the axial (internal) damping BA = zeta (L/N) sqrt(EA w), zeta the damping ratio of the highest axial segment mode (MoorDyn\'s negative BA input); it acts also when a segment is slack.',
  },
  {
    kind: 'number', path: 'mooring.internal_damping_N_s', label: 'Internal damping BA', unit: 'N s', group: GROUP, applies: 'reset', default: 0, min: 0, max: 1e12, optional: true,
    description: 'Dynamic lines: BA (N s) itself, instead of the damping ratio, when given. The segment force is BA (rate of stretch)/l.',
  },
  {
    kind: 'number', path: 'mooring.ca_normal', label: 'Added mass Ca normal', unit: '-', group: GROUP, applies: 'reset', default: 1, min: 0, max: 10, step: 0.05,
    description: 'Dynamic lines: added-mass coefficient across the line, on rho pi d^2/4 per metre (MoorPy\'s chain value, volume-equivalent diameter).',
  },
  {
    kind: 'number', path: 'mooring.ca_tangential', label: 'Added mass Ca tangential', unit: '-', group: GROUP, applies: 'reset', default: 0.5, min: 0, max: 10, step: 0.05,
    description: 'Dynamic lines: added-mass coefficient along the line (MoorPy\'s chain value).',
  },
  {
    kind: 'number', path: 'mooring.cd_normal', label: 'Drag Cd normal', unit: '-', group: GROUP, applies: 'reset', default: 1.333, min: 0, max: 10, step: 0.01,
    description: 'Dynamic lines: drag coefficient across the line, on d l (MoorPy\'s chain value for the volume-equivalent diameter).',
  },
  {
    kind: 'number', path: 'mooring.cd_tangential', label: 'Drag Cd tangential', unit: '-', group: GROUP, applies: 'reset', default: 0.2034, min: 0, max: 10, step: 0.01,
    description: 'Dynamic lines: drag coefficient along the line, on the wetted circumference pi d l (MoorDyn\'s convention): MoorPy\'s chain 0.639 on d l divided by pi.',
  },
  {
    kind: 'number', path: 'mooring.seabed_stiffness_Pa_m', label: 'Seabed stiffness', unit: 'Pa/m', group: GROUP, applies: 'reset', default: 3e6, min: 0, minExclusive: true, max: 1e10,
    description: 'Dynamic lines: the seabed\'s penalty stiffness k_b; a node below the seabed is pushed up by k_b (penetration) d l (MoorDyn\'s kBot).',
  },
  {
    kind: 'number', path: 'mooring.seabed_damping_Pa_s_m', label: 'Seabed damping', unit: 'Pa s/m', group: GROUP, applies: 'reset', default: 3e5, min: 0, max: 1e9,
    description: 'Dynamic lines: the seabed\'s penalty damping c_b on the vertical velocity of a node below it, times d l (MoorDyn\'s cBot).',
  },
];

/** The per-line fields that set a dynamic line apart from the section's (mooring.lines[i].<field>). */
export const DYNAMIC_LINE_KEYS = ['model', 'segments', 'diameter_m', 'internal_damping_ratio', 'internal_damping_N_s', 'ca_normal', 'ca_tangential', 'cd_normal', 'cd_tangential'] as const;

/** A line's dynamic settings (SI), per line after the section's defaults. */
export interface DynamicLineSettings {
  readonly segments: number;
  /** Volume-equivalent diameter (m), or null: steel of the line mass. */
  readonly diameter: number | null;
  readonly dampingRatio: number;
  /** BA (N s) when given, else null (the ratio). */
  readonly damping: number | null;
  readonly caNormal: number;
  readonly caTangential: number;
  readonly cdNormal: number;
  readonly cdTangential: number;
}


export function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function isFiniteNumber(v: unknown): v is number {
  return typeof v === 'number' && Number.isFinite(v);
}

/** A short description of any value for a message: never the whole of a huge input, never throws (deep nesting). */
export function describe(v: unknown): string {
  if (v === undefined) return 'nothing';
  let s: string;
  try { s = JSON.stringify(v) ?? typeof v; } catch { s = Array.isArray(v) ? 'a deeply nested array' : 'a deeply nested value'; }
  return s.length > 60 ? `${s.slice(0, 60)}...` : s;
}

/** The fields a 'mooring.lines' entry may have; anything else is refused (a typo never passes silently). */
const LINE_KEYS = new Set<string>(['name', 'anchor_ned_m', 'fairlead_body_m', 'length_m', 'mass_kg_m', 'submerged_weight_N_m', 'ea_N', 'breaking_load_kN', 'friction_coefficient', ...DYNAMIC_LINE_KEYS]);

function isVec3(v: unknown): v is [number, number, number] {
  return Array.isArray(v) && v.length === 3 && v.every(isFiniteNumber);
}

/** The scalar mooring settings after defaults are applied, in scenario units. */
export interface MooringSettings {
  enabled: boolean;
  spread_angle_deg: number;
  line_mass_kg_m: number;
  breaking_load_kN: number;
  radial_distance_m: number;
  line_length_m: number;
  ea_N: number | null;
  friction_coefficient: number;
  warning_fraction: number;
  allow_parting: boolean;
  line_model: 'catenary' | 'dynamic';
  segments: number;
  diameter_m: number | null;
  internal_damping_ratio: number;
  internal_damping_N_s: number | null;
  ca_normal: number;
  ca_tangential: number;
  cd_normal: number;
  cd_tangential: number;
  seabed_stiffness_Pa_m: number;
  seabed_damping_Pa_s_m: number;
}

/**
 * Reads the scalar settings of a scenario's 'mooring' object (any JSON value), applying
 * defaults and checking types and ranges against mooringParamSpecs.
 */
export function readMooringSettings(mooring: unknown): { settings: MooringSettings; issues: ValidationIssue[] } {
  const issues: ValidationIssue[] = [];
  const obj = isRecord(mooring) ? mooring : {};
  if (mooring !== undefined && mooring !== null && !isRecord(mooring)) {
    issues.push({ path: 'mooring', message: `must be an object (got ${describe(mooring)})` });
  }
  const settings: Record<string, unknown> = {};
  for (const p of mooringParamSpecs) {
    const key = p.path.slice('mooring.'.length);
    const v = obj[key];
    const checked = checkValue(p, v, v !== undefined);
    if ('issue' in checked) {
      issues.push(checked.issue);
      settings[key] = p.kind === 'number' && p.optional ? null : p.default;
    } else settings[key] = checked.value;
  }
  return { settings: settings as unknown as MooringSettings, issues };
}

function fmt(v: number): string { return v.toFixed(2); }

/**
 * Checks that each spread line reaches its anchor without breaking at the mean position:
 * chord <= L (1 + MBL/EA), and the rest tension below the MBL.
 */
export function validateSpread(settings: MooringSettings, hull: HullBox, waterDepth: number, rhoWater: number, g: number): ValidationIssue[] {
  const issues: ValidationIssue[] = [];
  if (!(isFiniteNumber(waterDepth) && waterDepth > 0)) {
    return [{ path: 'environment.water_depth_m', message: `a moored barge needs a finite water depth > 0 m (got ${describe(waterDepth)})` }];
  }
  const h = waterDepth + (hull.depth - hull.draft); // deck fairlead above seabed
  const ea = settings.ea_N ?? chainEaFromMass(settings.line_mass_kg_m);
  const mbl = settings.breaking_load_kN * 1000;
  const chord = hypot(settings.radial_distance_m, h);
  const minLength = chord / (1 + mbl / ea);
  if (settings.line_length_m < minLength) {
    issues.push({
      path: 'mooring.line_length_m',
      message: `each line must be at least ${fmt(minLength)} m long to reach its anchor (${fmt(chord)} m from the deck fairlead) without exceeding the MBL; got ${fmt(settings.line_length_m)} m`,
    });
    return issues;
  }
  const w = submergedWeightFromMass(settings.line_mass_kg_m, rhoWater, g);
  const r = solveCatenary(createCatenaryResult(), settings.radial_distance_m, h, settings.line_length_m, w, ea, settings.friction_coefficient, false);
  if (r.converged && r.tension >= mbl) {
    issues.push({
      path: 'mooring.line_length_m',
      message: `at the mean position each line would carry ${fmt(r.tension / 1000)} kN, at or above the MBL ${fmt(mbl / 1000)} kN: lengthen the lines, shorten the radial distance or raise the MBL`,
    });
  }
  return issues;
}

/** A line's own choices beside the section's (mooring.lines[i].model and the dynamic fields), as given. */
export interface LineChoices {
  readonly model: 'catenary' | 'dynamic' | null;
  readonly dynamic: Partial<Record<(typeof DYNAMIC_LINE_KEYS)[number], number>>;
  /** Mass per metre in air (kg/m), given or derived from the submerged weight (steel). */
  readonly massPerLength: number;
}

/** An explicit line of 'mooring.lines' after validation, SI. */
export interface ParsedLines { lines: MooringLineDef[]; choices: LineChoices[]; issues: ValidationIssue[] }

const SPEC_BY_KEY = new Map(mooringParamSpecs.map((p) => [p.path.slice('mooring.'.length), p]));

/** A line's model and dynamic fields, checked against the section's specs under the line's path. */
function lineChoices(entry: Record<string, unknown>, at: string, issues: ValidationIssue[]): { model: LineChoices['model']; dynamic: LineChoices['dynamic'] } {
  let model: LineChoices['model'] = null;
  if (entry.model !== undefined) {
    if (entry.model === 'catenary' || entry.model === 'dynamic') model = entry.model;
    else issues.push({ path: `${at}.model`, message: `must be 'catenary' or 'dynamic' (got ${describe(entry.model)})` });
  }
  const dynamic: Record<string, number> = {};
  for (const key of DYNAMIC_LINE_KEYS) {
    if (key === 'model' || entry[key] === undefined) continue;
    const spec = SPEC_BY_KEY.get(key)!;
    const checked = checkValue({ ...spec, path: `${at}.${key}`, optional: false } as typeof spec, entry[key], true);
    if ('issue' in checked) issues.push(checked.issue);
    else dynamic[key] = checked.value as number;
  }
  return { model, dynamic };
}

/**
 * Validates an explicit 'mooring.lines' array (any JSON value; never throws). Each entry:
 * { anchor_ned_m: [x,y,z], fairlead_body_m: [x,y,z], length_m, mass_kg_m | submerged_weight_N_m,
 *   ea_N (optional with mass_kg_m: R4 studless chain), breaking_load_kN, friction_coefficient? }.
 * With waterDepth, anchors must lie on the seabed (z = depth) and each line must reach its anchor
 * from the fairlead at the mean pose (barge at the origin, level) without exceeding its MBL.
 */
export function parseMooringLines(value: unknown, waterDepth?: number, rhoWater = 1025, g = 9.81): ParsedLines {
  const issues: ValidationIssue[] = [];
  const lines: MooringLineDef[] = [];
  const choices: LineChoices[] = [];
  if (!Array.isArray(value)) {
    issues.push({ path: 'mooring.lines', message: `must be an array of line objects (got ${describe(value)})` });
    return { lines, choices, issues };
  }
  if (value.length === 0) issues.push({ path: 'mooring.lines', message: 'must hold at least one line (or leave it out for the four-corner spread)' });
  if (value.length > MAX_MOORING_LINES) {
    issues.push({ path: 'mooring.lines', message: `holds ${value.length} lines, beyond the limit of ${MAX_MOORING_LINES}` });
    return { lines, choices, issues };
  }
  value.forEach((entry: unknown, i: number) => {
    const at = `mooring.lines[${i}]`;
    if (!isRecord(entry)) { issues.push({ path: at, message: `must be an object (got ${describe(entry)})` }); return; }
    const before = issues.length;
    for (const key of Object.keys(entry)) {
      if (!LINE_KEYS.has(key)) issues.push({ path: `${at}.${key}`, message: `unknown field '${key.length > 80 ? `${key.slice(0, 80)}...` : key}' of ${at} (known: ${[...LINE_KEYS].join(', ')})` });
    }
    if (entry.name !== undefined && (typeof entry.name !== 'string' || entry.name.length > MAX_LINE_NAME_CHARS)) {
      issues.push({ path: `${at}.name`, message: `must be a text of at most ${MAX_LINE_NAME_CHARS} characters (got ${describe(entry.name)})` });
    }
    const num = (key: string, what: string, positive: boolean, required: boolean): number | null => {
      const v = entry[key];
      if (v === undefined || v === null) {
        if (required) issues.push({ path: `${at}.${key}`, message: `${what} is required` });
        return null;
      }
      if (!isFiniteNumber(v) || (positive ? v <= 0 : v < 0)) {
        issues.push({ path: `${at}.${key}`, message: `${what} must be a number ${positive ? '> 0' : '>= 0'} (got ${describe(v)})` });
        return null;
      }
      return v;
    };
    const anchor = entry.anchor_ned_m, fair = entry.fairlead_body_m;
    if (!isVec3(anchor)) issues.push({ path: `${at}.anchor_ned_m`, message: `must be [x, y, z] in m, NED (got ${describe(anchor)})` });
    if (!isVec3(fair)) issues.push({ path: `${at}.fairlead_body_m`, message: `must be [x, y, z] in m, body frame (got ${describe(fair)})` });
    const length = num('length_m', 'unstretched length (m)', true, true);
    const hasMass = entry.mass_kg_m !== undefined, hasW = entry.submerged_weight_N_m !== undefined;
    if (hasMass && hasW) issues.push({ path: `${at}.mass_kg_m`, message: 'give either mass_kg_m or submerged_weight_N_m, not both' });
    if (!hasMass && !hasW) issues.push({ path: `${at}.mass_kg_m`, message: 'mass_kg_m (in air) or submerged_weight_N_m is required' });
    const mass = hasMass ? num('mass_kg_m', 'mass per metre in air (kg/m)', true, true) : null;
    const wGiven = hasW ? num('submerged_weight_N_m', 'submerged weight (N/m)', true, true) : null;
    const eaGiven = num('ea_N', 'EA (N)', true, !hasMass);
    const mblKn = num('breaking_load_kN', 'breaking load (kN)', true, true);
    const cb = num('friction_coefficient', 'friction coefficient', false, false) ?? 0;
    const chosen = lineChoices(entry, at, issues);
    if (issues.length > before || !isVec3(anchor) || !isVec3(fair) || length === null || mblKn === null) return;
    const w = mass !== null ? submergedWeightFromMass(mass, rhoWater, g) : wGiven;
    const ea = eaGiven ?? (mass !== null ? chainEaFromMass(mass) : null);
    if (w === null || ea === null) return;
    if (waterDepth !== undefined && isFiniteNumber(waterDepth) && Math.abs(anchor[2] - waterDepth) > 0.01) {
      issues.push({ path: `${at}.anchor_ned_m`, message: `the anchor must lie on the seabed: z = water depth ${fmt(waterDepth)} m (got ${anchor[2]})` });
      return;
    }
    const xf = hypot(fair[0] - anchor[0], fair[1] - anchor[1]);
    const zf = anchor[2] - fair[2];
    if (!(zf > 0)) {
      issues.push({ path: `${at}.anchor_ned_m`, message: `the anchor must be below the fairlead (anchor z ${anchor[2]} m, fairlead z ${fair[2]} m)` });
      return;
    }
    const mbl = mblKn * 1000;
    const geo = validateCatenaryInputs(xf, zf, length, w, ea, cb, mbl, `${at}.`);
    for (const gi of geo) {
      // Map the solver's field names to the scenario's.
      const path = gi.path.endsWith('.length') ? `${at}.length_m` : gi.path;
      issues.push({ path, message: `line ${i + 1}: ${gi.message}` });
    }
    if (geo.length > 0) return;
    lines.push({
      name: typeof entry.name === 'string' ? entry.name : `line ${i + 1}`,
      anchorNed: [anchor[0], anchor[1], anchor[2]], fairleadBody: [fair[0], fair[1], fair[2]],
      length, submergedWeight: w, ea, mbl, friction: cb,
    });
    choices.push({ ...chosen, massPerLength: mass ?? w / (g * (1 - rhoWater / STEEL_DENSITY)) });
  });
  return { lines, choices, issues };
}

/** Validator for 'mooring.lines' alone: the issues of parseMooringLines. */
export function validateMooringLines(value: unknown, waterDepth?: number, rhoWater = 1025, g = 9.81): ValidationIssue[] {
  return parseMooringLines(value, waterDepth, rhoWater, g).issues;
}

/** A mooring line to be built as a dynamic line (connections/), with everything it needs. */
export interface DynamicMooringLine {
  readonly def: MooringLineDef;
  /** Its 0-based number among all the mooring's lines (the CSV stem keeps the catenary's naming). */
  readonly index: number;
  readonly massPerLength: number;
  readonly settings: DynamicLineSettings;
  readonly seabedStiffness: number;
  readonly seabedDamping: number;
  readonly warningFraction: number;
  readonly allowParting: boolean;
}

function dynamicSettings(settings: MooringSettings, own: LineChoices['dynamic']): DynamicLineSettings {
  return {
    segments: own.segments ?? settings.segments,
    diameter: own.diameter_m ?? settings.diameter_m,
    dampingRatio: own.internal_damping_ratio ?? settings.internal_damping_ratio,
    damping: own.internal_damping_N_s ?? (own.internal_damping_ratio !== undefined ? null : settings.internal_damping_N_s),
    caNormal: own.ca_normal ?? settings.ca_normal,
    caTangential: own.ca_tangential ?? settings.ca_tangential,
    cdNormal: own.cd_normal ?? settings.cd_normal,
    cdTangential: own.cd_tangential ?? settings.cd_tangential,
  };
}

/**
 * Builds the mooring of a scenario: null when disabled, else the spread (or explicit lines): the
 * catenary lines as one MooringSystem, the dynamic ones (mooring.line_model, mooring.lines[i].model)
 * as a list for the system of bodies to build. Never throws on junk input: problems come back as
 * issues, and then system is null and dynamic empty.
 */
export function mooringFromScenario(
  mooring: unknown, hull: HullBox, waterDepth: number, rhoWater: number, g: number,
): { system: MooringSystem | null; dynamic: DynamicMooringLine[]; names: string[]; issues: ValidationIssue[] } {
  const { settings, issues } = readMooringSettings(mooring);
  if (!settings.enabled) return { system: null, dynamic: [], names: [], issues };
  const explicit = isRecord(mooring) ? mooring.lines : undefined;
  let lines: MooringLineDef[];
  let choices: LineChoices[];
  if (explicit !== undefined) {
    const parsed = parseMooringLines(explicit, waterDepth, rhoWater, g);
    issues.push(...parsed.issues);
    lines = parsed.lines;
    choices = parsed.choices;
  } else {
    if (issues.length === 0) issues.push(...validateSpread(settings, hull, waterDepth, rhoWater, g));
    lines = issues.length === 0
      ? defaultSpreadLines({
        spreadAngle: (settings.spread_angle_deg * Math.PI) / 180,
        radialDistance: settings.radial_distance_m,
        lineLength: settings.line_length_m,
        massPerMetre: settings.line_mass_kg_m,
        mbl: settings.breaking_load_kN * 1000,
        ea: settings.ea_N ?? undefined,
        friction: settings.friction_coefficient,
      }, hull, waterDepth, rhoWater, g)
      : [];
    choices = lines.map(() => ({ model: null, dynamic: {}, massPerLength: settings.line_mass_kg_m }));
  }
  if (issues.length > 0) return { system: null, dynamic: [], names: [], issues };
  const dynamic: DynamicMooringLine[] = [];
  const catenary: MooringLineDef[] = [];
  lines.forEach((def, index) => {
    const model = choices[index].model ?? settings.line_model;
    if (model === 'catenary') { catenary.push(def); return; }
    dynamic.push({
      def, index, massPerLength: choices[index].massPerLength, settings: dynamicSettings(settings, choices[index].dynamic),
      seabedStiffness: settings.seabed_stiffness_Pa_m, seabedDamping: settings.seabed_damping_Pa_s_m,
      warningFraction: settings.warning_fraction, allowParting: settings.allow_parting,
    });
  });
  return {
    system: catenary.length > 0 ? new MooringSystem({ lines: catenary, warningFraction: settings.warning_fraction, allowParting: settings.allow_parting }) : null,
    dynamic, names: lines.map((l, i) => l.name ?? `line ${i + 1}`), issues,
  };
}
