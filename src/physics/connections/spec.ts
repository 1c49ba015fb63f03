/**
 * The scenario's `connections` (freeform, validated here; never throws on any JSON): hawsers,
 * fenders and dynamic lines between bodies, or between a body and the world. Bodies are named
 * (the scenario's `bodies[i].name`, or the lone vessel's name when there is no `bodies`); a point
 * of the world is { point_ned_m }. SI after parsing; resolved against the bodies by the system's
 * build (scenario/system.ts), which names the connection, the field and the value of a reference
 * that does not resolve.
 *
 *   { "type": "hawser", "name": "bow breast", "from": { "body": "barge", "point_m": [20, -4, -1] },
 *     "to": { "body": "quay", "point_m": [18, 6, -2] }, "ea_N": 2e7, "pretension_kN": 50 }
 *   { "type": "fender", "name": "fender 1", "body": "barge", "point_m": [10, -4.5, 0], "against": "quay",
 *     "reach_m": 0.5, "stiffness_N_m": 1e6 }
 *   { "type": "line", "name": "riser", "from": { "point_ned_m": [0, 0, 40] }, "to": { "body": "barge", "point_m": [0, 0, -1] },
 *     "length_m": 60, "mass_kg_m": 100, "segments": 20 }
 */
import type { ValidationIssue } from '../scenario/paramSpec.ts';
import { MAX_CONNECTIONS, MAX_LINE_SEGMENTS } from '../scenario/limits.ts';
import { describe, isRecord } from '../mooring/spec.ts';

export { MAX_CONNECTIONS, MAX_LINE_SEGMENTS };
export const MAX_CURVE_POINTS = 50;

export type EndSpec = { readonly body: string; readonly point: [number, number, number] } | { readonly body: null; readonly point: [number, number, number] };

export interface HawserSpec {
  readonly type: 'hawser';
  readonly name: string;
  readonly path: string;
  readonly from: EndSpec;
  readonly to: EndSpec;
  readonly ea: number;
  /** Unstretched length (m), or null: from the pretension. */
  readonly length: number | null;
  /** Pretension (N) at the start, when the length is not given. */
  readonly pretension: number | null;
  readonly damping: number;
  readonly breakingLoad: number;
}

export interface FenderSpec {
  readonly type: 'fender';
  readonly name: string;
  readonly path: string;
  readonly at: EndSpec;
  /** The other body (by name, or null: the world) and, optionally, its contact plane (its frame; else the nearest face of its box). */
  readonly against: { readonly body: string | null; readonly point: [number, number, number] | null; readonly normal: [number, number, number] | null };
  readonly reach: number;
  readonly stiffness: number;
  readonly cubic: number;
  readonly curve: { deflection: number[]; force: number[] } | null;
  readonly damping: number;
  readonly friction: number;
}

export interface LineSpec {
  readonly type: 'line';
  readonly name: string;
  readonly path: string;
  readonly from: EndSpec;
  readonly to: EndSpec;
  readonly length: number;
  readonly massPerLength: number;
  readonly ea: number | null;
  readonly diameter: number | null;
  readonly segments: number;
  readonly dampingRatio: number;
  readonly damping: number | null;
  readonly caNormal: number;
  readonly caTangential: number;
  readonly cdNormal: number;
  readonly cdTangential: number;
  readonly breakingLoad: number;
}

export type ConnectionSpec = HawserSpec | FenderSpec | LineSpec;

const KEYS: Record<ConnectionSpec['type'], readonly string[]> = {
  hawser: ['type', 'name', 'from', 'to', 'ea_N', 'length_m', 'pretension_kN', 'damping_N_s_m', 'breaking_load_kN'],
  fender: ['type', 'name', 'body', 'point_m', 'point_ned_m', 'against', 'reach_m', 'stiffness_N_m', 'stiffness_cubic_N_m3', 'curve_m_kN', 'damping_N_s_m', 'friction_coefficient'],
  line: ['type', 'name', 'from', 'to', 'length_m', 'mass_kg_m', 'ea_N', 'diameter_m', 'segments', 'internal_damping_ratio', 'internal_damping_N_s', 'ca_normal', 'ca_tangential', 'cd_normal', 'cd_tangential', 'breaking_load_kN'],
};

function isVec3(v: unknown): v is [number, number, number] {
  return Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) <= 1e5);
}

/** Checks one entry's numbers; collects issues naming the connection, the field and the value. */
class Reader {
  constructor(private readonly e: Record<string, unknown>, private readonly at: string, private readonly label: string, private readonly issues: ValidationIssue[]) {}
  num(key: string, min: number, max: number, dflt: number | null, opts: { exclusiveMin?: boolean; integer?: boolean; unit?: string } = {}): number | null {
    const v = this.e[key];
    if (v === undefined || v === null) {
      if (dflt === null) return null;
      return dflt;
    }
    const low = opts.exclusiveMin ? !(typeof v === 'number' && v > min) : !(typeof v === 'number' && v >= min);
    if (typeof v !== 'number' || !Number.isFinite(v) || low || v > max || (opts.integer && !Number.isInteger(v))) {
      const range = `${opts.exclusiveMin ? '(' : '['}${min}, ${max}]`;
      this.issues.push({ path: `${this.at}.${key}`, message: `${this.label}: ${key} must be ${opts.integer ? 'a whole number' : 'a number'} in ${range}${opts.unit ? ` ${opts.unit}` : ''} (got ${describe(v)})` });
      return NaN;
    }
    return v;
  }
  required(key: string, what: string): unknown {
    const v = this.e[key];
    if (v === undefined) this.issues.push({ path: `${this.at}.${key}`, message: `${this.label}: ${key} (${what}) is required` });
    return v;
  }
}

/** An end: { body, point_m } on a body, or { point_ned_m } fixed in the world. */
function endOf(v: unknown, at: string, label: string, issues: ValidationIssue[]): EndSpec | null {
  if (!isRecord(v)) { issues.push({ path: at, message: `${label}: must be { "body": name, "point_m": [x, y, z] } or { "point_ned_m": [x, y, z] } (got ${describe(v)})` }); return null; }
  for (const k of Object.keys(v)) if (!['body', 'point_m', 'point_ned_m'].includes(k)) issues.push({ path: `${at}.${k}`, message: `${label}: unknown field '${k.slice(0, 40)}' (known: body, point_m, point_ned_m)` });
  if (v.point_ned_m !== undefined) {
    if (v.body !== undefined || v.point_m !== undefined) { issues.push({ path: at, message: `${label}: give either { body, point_m } or { point_ned_m }, not both` }); return null; }
    if (!isVec3(v.point_ned_m)) { issues.push({ path: `${at}.point_ned_m`, message: `${label}: point_ned_m must be [x, y, z] in m, NED (got ${describe(v.point_ned_m)})` }); return null; }
    return { body: null, point: [...v.point_ned_m] as [number, number, number] };
  }
  if (typeof v.body !== 'string' || v.body.length === 0 || v.body.length > 200) { issues.push({ path: `${at}.body`, message: `${label}: body must be the name of a body (got ${describe(v.body)})` }); return null; }
  if (!isVec3(v.point_m)) { issues.push({ path: `${at}.point_m`, message: `${label}: point_m must be [x, y, z] in m in the body's frame (got ${describe(v.point_m)})` }); return null; }
  return { body: v.body, point: [...v.point_m] as [number, number, number] };
}

/** Parses the `connections` array. */
export function parseConnections(value: unknown, at = 'connections'): { connections: ConnectionSpec[]; issues: ValidationIssue[] } {
  const issues: ValidationIssue[] = [];
  const out: ConnectionSpec[] = [];
  if (value === undefined) return { connections: out, issues };
  if (!Array.isArray(value)) return { connections: out, issues: [{ path: at, message: `must be an array of connections (hawser, fender, line) (got ${describe(value)})` }] };
  if (value.length > MAX_CONNECTIONS) return { connections: out, issues: [{ path: at, message: `holds ${value.length} connections, beyond the limit of ${MAX_CONNECTIONS}` }] };
  const names = new Set<string>();
  value.forEach((e: unknown, i: number) => {
    const path = `${at}[${i}]`;
    if (!isRecord(e)) { issues.push({ path, message: `must be an object (got ${describe(e)})` }); return; }
    const type = e.type;
    if (type !== 'hawser' && type !== 'fender' && type !== 'line') { issues.push({ path: `${path}.type`, message: `connection ${i + 1}: type must be 'hawser', 'fender' or 'line' (got ${describe(type)})` }); return; }
    if (e.name !== undefined && (typeof e.name !== 'string' || e.name.length === 0 || e.name.length > 200)) { issues.push({ path: `${path}.name`, message: `connection ${i + 1}: name must be a text of 1 to 200 characters (got ${describe(e.name)})` }); return; }
    const name = typeof e.name === 'string' ? e.name : `${type} ${i + 1}`;
    if (names.has(name)) { issues.push({ path: `${path}.name`, message: `connection ${i + 1}: the name '${name.slice(0, 60)}' is used twice` }); return; }
    names.add(name);
    const label = `${type} '${name.slice(0, 60)}'`;
    const before = issues.length;
    for (const k of Object.keys(e)) if (!KEYS[type].includes(k)) issues.push({ path: `${path}.${k}`, message: `${label}: unknown field '${k.slice(0, 40)}' (known: ${KEYS[type].join(', ')})` });
    const r = new Reader(e, path, label, issues);
    if (type === 'hawser') {
      r.required('from', 'its first end'); r.required('to', 'its second end');
      const from = e.from === undefined ? null : endOf(e.from, `${path}.from`, label, issues);
      const to = e.to === undefined ? null : endOf(e.to, `${path}.to`, label, issues);
      r.required('ea_N', 'its axial stiffness');
      const ea = r.num('ea_N', 0, 1e12, null, { exclusiveMin: true, unit: 'N' });
      const length = r.num('length_m', 0, 1e4, null, { exclusiveMin: true, unit: 'm' });
      const pre = r.num('pretension_kN', 0, 1e5, null, { unit: 'kN' });
      if (e.length_m === undefined && e.pretension_kN === undefined) issues.push({ path: `${path}.length_m`, message: `${label}: give length_m (unstretched) or pretension_kN (the length follows from the distance at the start)` });
      if (e.length_m !== undefined && e.pretension_kN !== undefined) issues.push({ path: `${path}.pretension_kN`, message: `${label}: give either length_m or pretension_kN, not both` });
      const damping = r.num('damping_N_s_m', 0, 1e10, 0, { unit: 'N s/m' })!;
      const mbl = r.num('breaking_load_kN', 0, 1e6, null, { exclusiveMin: true, unit: 'kN' });
      if (issues.length > before || !from || !to || ea === null) return;
      out.push({ type, name, path, from, to, ea, length, pretension: pre === null ? null : pre * 1000, damping, breakingLoad: mbl === null ? Infinity : mbl * 1000 });
      return;
    }
    if (type === 'fender') {
      let atEnd: EndSpec | null = null;
      if (e.point_ned_m !== undefined) {
        if (e.body !== undefined) issues.push({ path: `${path}.body`, message: `${label}: give body and point_m, or point_ned_m (a fender fixed in the world), not both` });
        else if (!isVec3(e.point_ned_m)) issues.push({ path: `${path}.point_ned_m`, message: `${label}: point_ned_m must be [x, y, z] in m, NED (got ${describe(e.point_ned_m)})` });
        else atEnd = { body: null, point: [...e.point_ned_m] as [number, number, number] };
      } else {
        r.required('body', 'the body the fender hangs on'); r.required('point_m', 'its centre in that body\'s frame');
        if (e.body !== undefined && (typeof e.body !== 'string' || e.body.length === 0)) issues.push({ path: `${path}.body`, message: `${label}: body must be the name of a body (got ${describe(e.body)})` });
        else if (e.point_m !== undefined && !isVec3(e.point_m)) issues.push({ path: `${path}.point_m`, message: `${label}: point_m must be [x, y, z] in m in the body's frame (got ${describe(e.point_m)})` });
        else if (typeof e.body === 'string' && isVec3(e.point_m)) atEnd = { body: e.body, point: [...e.point_m] as [number, number, number] };
      }
      r.required('against', 'the body it presses against');
      let against: FenderSpec['against'] | null = null;
      const a = e.against;
      if (typeof a === 'string' && a.length > 0) against = { body: a, point: null, normal: null };
      else if (isRecord(a)) {
        for (const k of Object.keys(a)) if (!['body', 'point_m', 'normal'].includes(k)) issues.push({ path: `${path}.against.${k}`, message: `${label}: unknown field '${k.slice(0, 40)}' of against (known: body, point_m, normal)` });
        const body = a.body === undefined || a.body === null ? null : a.body;
        if (body !== null && (typeof body !== 'string' || body.length === 0)) issues.push({ path: `${path}.against.body`, message: `${label}: against.body must be the name of a body (got ${describe(a.body)})` });
        const point = a.point_m === undefined ? null : a.point_m;
        const normal = a.normal === undefined ? null : a.normal;
        if (point !== null && !isVec3(point)) issues.push({ path: `${path}.against.point_m`, message: `${label}: against.point_m must be [x, y, z] in m (got ${describe(point)})` });
        if (normal !== null && !(isVec3(normal) && (normal[0] !== 0 || normal[1] !== 0 || normal[2] !== 0))) issues.push({ path: `${path}.against.normal`, message: `${label}: against.normal must be a non-zero [x, y, z] (got ${describe(normal)})` });
        if ((point === null) !== (normal === null)) issues.push({ path: `${path}.against`, message: `${label}: give the contact plane's point_m and normal together (or neither: the nearest face of the body's box)` });
        if (body === null && point === null) issues.push({ path: `${path}.against`, message: `${label}: against the world needs the plane's point_m and normal (NED)` });
        if (issues.length === before) {
          const nn = normal as [number, number, number] | null;
          const len = nn ? Math.sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]) : 1;
          against = { body: body as string | null, point: point as [number, number, number] | null, normal: nn ? [nn[0] / len, nn[1] / len, nn[2] / len] : null };
        }
      } else if (a !== undefined) issues.push({ path: `${path}.against`, message: `${label}: against must be a body's name or { body, point_m, normal } (got ${describe(a)})` });
      const reach = r.num('reach_m', 0, 20, 0.5, { exclusiveMin: true, unit: 'm' })!;
      // A negative stiffness is refused by name (the range check would say so too, less plainly).
      for (const key of ['stiffness_N_m', 'stiffness_cubic_N_m3']) {
        const v = e[key];
        if (typeof v === 'number' && v < 0) issues.push({ path: `${path}.${key}`, message: `${label}: ${key} = ${v} is negative; a fender only pushes back (compression-only, k >= 0)` });
      }
      let curve: FenderSpec['curve'] = null;
      if (e.curve_m_kN !== undefined) {
        const c = e.curve_m_kN;
        const ok = Array.isArray(c) && c.length >= 1 && c.length <= MAX_CURVE_POINTS && c.every((p) => Array.isArray(p) && p.length === 2 && p.every((x) => typeof x === 'number' && Number.isFinite(x)));
        if (!ok) issues.push({ path: `${path}.curve_m_kN`, message: `${label}: curve_m_kN must be 1 to ${MAX_CURVE_POINTS} pairs [deflection m, force kN] (got ${describe(c)})` });
        else {
          const pts = (c as number[][]).map((p) => [p[0], p[1]] as const);
          const d = [0, ...pts.map((p) => p[0])], F = [0, ...pts.map((p) => p[1] * 1000)];
          for (let k = 1; k < d.length; k++) {
            if (!(d[k] > d[k - 1])) { issues.push({ path: `${path}.curve_m_kN`, message: `${label}: curve_m_kN deflections must rise from 0 (point ${k}: ${d[k]} m after ${d[k - 1]} m)` }); break; }
            if (!(F[k] >= F[k - 1])) { issues.push({ path: `${path}.curve_m_kN`, message: `${label}: curve_m_kN forces must not fall (point ${k}: ${F[k] / 1000} kN after ${F[k - 1] / 1000} kN): a falling curve is a negative stiffness` }); break; }
          }
          curve = { deflection: d, force: F };
        }
        if (e.stiffness_N_m !== undefined || e.stiffness_cubic_N_m3 !== undefined) issues.push({ path: `${path}.curve_m_kN`, message: `${label}: give curve_m_kN or stiffness_N_m (and stiffness_cubic_N_m3), not both` });
      } else if (e.stiffness_N_m === undefined) issues.push({ path: `${path}.stiffness_N_m`, message: `${label}: stiffness_N_m (or curve_m_kN) is required` });
      const k = r.num('stiffness_N_m', 0, 1e12, 0, { unit: 'N/m' })!;
      const k3 = r.num('stiffness_cubic_N_m3', 0, 1e15, 0, { unit: 'N/m^3' })!;
      const damping = r.num('damping_N_s_m', 0, 1e10, 0, { unit: 'N s/m' })!;
      const friction = r.num('friction_coefficient', 0, 2, 0)!;
      if (issues.length > before || !atEnd || !against) return;
      out.push({ type, name, path, at: atEnd, against, reach, stiffness: k, cubic: k3, curve, damping, friction });
      return;
    }
    // A dynamic line between two ends.
    r.required('from', 'its first end'); r.required('to', 'its second end');
    const from = e.from === undefined ? null : endOf(e.from, `${path}.from`, label, issues);
    const to = e.to === undefined ? null : endOf(e.to, `${path}.to`, label, issues);
    r.required('length_m', 'its unstretched length'); r.required('mass_kg_m', 'its mass per metre in air');
    const length = r.num('length_m', 0, 1e4, null, { exclusiveMin: true, unit: 'm' });
    const mass = r.num('mass_kg_m', 0, 1e4, null, { exclusiveMin: true, unit: 'kg/m' });
    const ea = r.num('ea_N', 0, 1e12, null, { exclusiveMin: true, unit: 'N' });
    const diameter = r.num('diameter_m', 0, 5, null, { exclusiveMin: true, unit: 'm' });
    const segments = r.num('segments', 2, MAX_LINE_SEGMENTS, 20, { integer: true })!;
    const ratio = r.num('internal_damping_ratio', 0, 10, 1)!;
    const ba = r.num('internal_damping_N_s', 0, 1e12, null, { unit: 'N s' });
    const can = r.num('ca_normal', 0, 10, 1)!, cat = r.num('ca_tangential', 0, 10, 0.5)!;
    const cdn = r.num('cd_normal', 0, 10, 1.333)!, cdt = r.num('cd_tangential', 0, 10, 0.2034)!;
    const mbl = r.num('breaking_load_kN', 0, 1e6, null, { exclusiveMin: true, unit: 'kN' });
    if (issues.length > before || !from || !to || length === null || mass === null) return;
    out.push({
      type, name, path, from, to, length, massPerLength: mass, ea, diameter, segments, dampingRatio: ratio, damping: ba,
      caNormal: can, caTangential: cat, cdNormal: cdn, cdTangential: cdt, breakingLoad: mbl === null ? Infinity : mbl * 1000,
    });
  });
  return { connections: out, issues };
}
