/**
 * The scenario's `bodies` (freeform, validated here; never throws): every body of a system, in
 * order. A floating body takes the scenario's top-level sections (vessel, damping, restoring,
 * hydrodynamics, initial, motion) and overrides any of their fields in its own entry, so that two
 * like barges differ only in what their entries say; a fixed body (a quay, a pier) is a box that
 * does not move. The top-level mooring and steady load act on the first body; the sea, the
 * environment and the solver are the system's.
 *
 *   "bodies": [ { "name": "barge a", "initial": { "y_m": -6 } },
 *               { "name": "barge b", "initial": { "y_m": 6 }, "vessel": { "fullness": 0.7 } },
 *               { "name": "quay", "kind": "fixed", "size_m": [100, 20, 6], "position_ned_m": [0, 20, 1] } ]
 */
import type { ParamSpec, ValidationIssue } from './paramSpec.ts';
import { checkValue, type ScenarioValues } from './validate.ts';
import { MAX_BODIES } from './limits.ts';
import { describe, isRecord } from '../mooring/spec.ts';

export { MAX_BODIES };

/** The sections a floating body may override, by their path prefix. */
const BODY_SECTIONS = ['vessel', 'damping', 'restoring', 'hydrodynamics', 'initial', 'motion'] as const;

export interface FloatingBodySpec {
  readonly kind: 'floating';
  readonly name: string;
  readonly path: string;
  /** Its overrides of the top-level values (dotted paths, checked against the spec). */
  readonly overrides: Readonly<Record<string, number | string | boolean | null>>;
  /** Its own motion.prescribed (the top-level one is the first body's when there is no `bodies`). */
  readonly prescribed: unknown;
  /** The body of an imported multi-body database it is (by that file's body name), or null. */
  readonly hydroBody: string | null;
}

export interface FixedBodySpec {
  readonly kind: 'fixed';
  readonly name: string;
  readonly path: string;
  /** Box length (along its x), breadth (y) and height (z), m. */
  readonly size: [number, number, number];
  /** NED position of the box centre (its frame's origin), m. */
  readonly position: [number, number, number];
  readonly yaw: number;
}

export type BodySpec = FloatingBodySpec | FixedBodySpec;

/**
 * Parses `bodies` against the parameter spec (`findParam`). Names are unique; a floating body's
 * overrides are checked like the top-level fields (type, range), under its own path in messages.
 */
export function parseBodies(value: unknown, findParam: (path: string) => ParamSpec | undefined, at = 'bodies'): { bodies: BodySpec[]; issues: ValidationIssue[] } {
  const issues: ValidationIssue[] = [];
  const bodies: BodySpec[] = [];
  if (value === undefined) return { bodies, issues };
  if (!Array.isArray(value) || value.length === 0) return { bodies, issues: [{ path: at, message: `must be a non-empty array of bodies (got ${describe(value)})` }] };
  if (value.length > MAX_BODIES) return { bodies, issues: [{ path: at, message: `holds ${value.length} bodies, beyond the limit of ${MAX_BODIES}` }] };
  const names = new Set<string>();
  value.forEach((e: unknown, i: number) => {
    const path = `${at}[${i}]`;
    if (!isRecord(e)) { issues.push({ path, message: `must be an object (got ${describe(e)})` }); return; }
    const name = e.name;
    if (typeof name !== 'string' || name.trim().length === 0 || name.length > 80) { issues.push({ path: `${path}.name`, message: `body ${i + 1}: name must be a text of 1 to 80 characters (got ${describe(name)})` }); return; }
    if (names.has(name)) { issues.push({ path: `${path}.name`, message: `body ${i + 1}: the name '${name}' is used twice` }); return; }
    names.add(name);
    const kind = e.kind ?? 'floating';
    if (kind === 'fixed') {
      for (const k of Object.keys(e)) if (!['name', 'kind', 'size_m', 'position_ned_m', 'yaw_deg'].includes(k)) issues.push({ path: `${path}.${k}`, message: `fixed body '${name}': unknown field '${k.slice(0, 40)}' (known: name, kind, size_m, position_ned_m, yaw_deg)` });
      const size = e.size_m, pos = e.position_ned_m, yaw = e.yaw_deg ?? 0;
      const okSize = Array.isArray(size) && size.length === 3 && size.every((x) => typeof x === 'number' && Number.isFinite(x) && x > 0 && x <= 5000);
      const okPos = Array.isArray(pos) && pos.length === 3 && pos.every((x) => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) <= 1e5);
      if (!okSize) issues.push({ path: `${path}.size_m`, message: `fixed body '${name}': size_m must be [length, breadth, height] in (0, 5000] m (got ${describe(size)})` });
      if (!okPos) issues.push({ path: `${path}.position_ned_m`, message: `fixed body '${name}': position_ned_m must be the NED position [x, y, z] of the box centre in m (got ${describe(pos)})` });
      if (typeof yaw !== 'number' || !Number.isFinite(yaw) || Math.abs(yaw) > 360) issues.push({ path: `${path}.yaw_deg`, message: `fixed body '${name}': yaw_deg must be a number in [-360, 360] deg (got ${describe(yaw)})` });
      if (!okSize || !okPos || typeof yaw !== 'number' || !Number.isFinite(yaw) || Math.abs(yaw) > 360) return;
      bodies.push({ kind: 'fixed', name, path, size: [...(size as number[])] as [number, number, number], position: [...(pos as number[])] as [number, number, number], yaw: (yaw * Math.PI) / 180 });
      return;
    }
    if (kind !== 'floating') { issues.push({ path: `${path}.kind`, message: `body '${name}': kind must be 'floating' or 'fixed' (got ${describe(kind)})` }); return; }
    const overrides: Record<string, number | string | boolean | null> = {};
    let prescribed: unknown;
    let hydroBody: string | null = null;
    for (const [key, section] of Object.entries(e)) {
      if (key === 'name' || key === 'kind') continue;
      if (key === 'hydro_body') {
        if (typeof section !== 'string' || section.length === 0 || section.length > 200) issues.push({ path: `${path}.hydro_body`, message: `body '${name}': hydro_body must be the name of a body of the imported database (got ${describe(section)})` });
        else hydroBody = section;
        continue;
      }
      if (!(BODY_SECTIONS as readonly string[]).includes(key)) { issues.push({ path: `${path}.${key}`, message: `body '${name}': unknown field '${key.slice(0, 40)}' (known: name, kind, hydro_body, ${BODY_SECTIONS.join(', ')})` }); continue; }
      if (!isRecord(section)) { issues.push({ path: `${path}.${key}`, message: `body '${name}': ${key} must be an object of settings (got ${describe(section)})` }); continue; }
      for (const [field, v] of Object.entries(section)) {
        const full = `${key}.${field}`;
        if (full === 'motion.prescribed') { prescribed = v; continue; }
        const spec = findParam(full);
        if (!spec) { issues.push({ path: `${path}.${full}`, message: `body '${name}': unknown field '${full.slice(0, 60)}'` }); continue; }
        const checked = checkValue({ ...spec, path: `${path}.${full}` } as ParamSpec, v, true);
        if ('issue' in checked) issues.push(checked.issue);
        else overrides[full] = checked.value;
      }
    }
    bodies.push({ kind: 'floating', name, path, overrides, prescribed, hydroBody });
  });
  if (issues.length === 0 && !bodies.some((b) => b.kind === 'floating')) issues.push({ path: at, message: 'must hold at least one floating body' });
  return { bodies, issues };
}

/** A floating body's values: the top-level ones with its overrides. */
export function bodyValues(top: ScenarioValues, body: FloatingBodySpec, first: boolean): ScenarioValues {
  const v: Record<string, number | string | boolean | null> = { ...top, ...body.overrides };
  // The top-level mooring is the first body's.
  if (!first) v['mooring.enabled'] = false;
  return v;
}
