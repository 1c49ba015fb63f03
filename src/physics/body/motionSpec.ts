/**
 * Scenario fields of prescribed motion (prefix 'motion.'): `motion.prescribed` (freeform, one
 * entry per DOF) and `motion.hold_others`. Forced oscillation: prescribedMotion.ts.
 *
 *   "motion": { "prescribed": { "heave": { "amplitude": 1, "period_s": 8, "phase_deg": 0 } }, "hold_others": true }
 */
import type { ParamSpec, ValidationIssue } from '../scenario/paramSpec.ts';
import type { PrescribedDof } from './prescribedMotion.ts';

export const MOTION_DOFS = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'] as const;
/** Largest amplitude of a translation (m) and of a rotation (deg). */
export const MAX_PRESCRIBED_TRANSLATION_M = 100;
export const MAX_PRESCRIBED_ROTATION_DEG = 45;

export const MOTION_SPEC: readonly ParamSpec[] = [
  {
    kind: 'boolean', path: 'motion.hold_others', label: 'hold the other DOFs', group: 'Motion', applies: 'reset', default: false,
    description: 'With motion.prescribed: true holds every DOF not prescribed at the start pose (a fully forced body: forced-oscillation tests of lines, fenders and hydrodynamics); false leaves them free to answer the loads. Reset only: it changes the equations.',
  },
];

const ENTRY_KEYS = new Set(['amplitude', 'period_s', 'phase_deg']);

function describe(v: unknown): string {
  let s: string;
  try { s = JSON.stringify(v) ?? typeof v; } catch { s = 'a value'; }
  return s.length > 60 ? `${s.slice(0, 60)}...` : s;
}

/**
 * The prescribed DOFs of a `motion.prescribed` value (any JSON; never throws): per DOF name
 * { amplitude (m for surge, sway, heave; deg for roll, pitch, yaw), period_s, phase_deg (default
 * 0) }, SI. `at` is the path for messages ('motion.prescribed', 'bodies[1].motion.prescribed').
 */
export function parsePrescribed(value: unknown, at = 'motion.prescribed'): { dofs: PrescribedDof[]; issues: ValidationIssue[] } {
  const issues: ValidationIssue[] = [];
  const dofs: PrescribedDof[] = [];
  if (value === undefined || value === null) return { dofs, issues };
  if (typeof value !== 'object' || Array.isArray(value)) {
    return { dofs, issues: [{ path: at, message: `must be an object of DOFs (${MOTION_DOFS.join(', ')}), each { amplitude, period_s, phase_deg } (got ${describe(value)})` }] };
  }
  for (const [key, entry] of Object.entries(value as Record<string, unknown>)) {
    const path = `${at}.${key}`;
    const dof = (MOTION_DOFS as readonly string[]).indexOf(key);
    if (dof < 0) { issues.push({ path, message: `unknown DOF '${key.slice(0, 40)}' (known: ${MOTION_DOFS.join(', ')})` }); continue; }
    if (typeof entry !== 'object' || entry === null || Array.isArray(entry)) { issues.push({ path, message: `must be { amplitude, period_s, phase_deg } (got ${describe(entry)})` }); continue; }
    const e = entry as Record<string, unknown>;
    for (const k of Object.keys(e)) if (!ENTRY_KEYS.has(k)) issues.push({ path: `${path}.${k}`, message: `unknown field '${k.slice(0, 40)}' (known: amplitude, period_s, phase_deg)` });
    const rotation = dof >= 3;
    const maxA = rotation ? MAX_PRESCRIBED_ROTATION_DEG : MAX_PRESCRIBED_TRANSLATION_M;
    const unit = rotation ? 'deg' : 'm';
    const a = e.amplitude, T = e.period_s, ph = e.phase_deg ?? 0;
    let ok = true;
    if (typeof a !== 'number' || !Number.isFinite(a) || Math.abs(a) > maxA) { issues.push({ path: `${path}.amplitude`, message: `${path}.amplitude must be a number in [-${maxA}, ${maxA}] ${unit} (got ${describe(a)})` }); ok = false; }
    if (typeof T !== 'number' || !Number.isFinite(T) || !(T >= 0.5 && T <= 3600)) { issues.push({ path: `${path}.period_s`, message: `${path}.period_s must be a number in [0.5, 3600] s (got ${describe(T)})` }); ok = false; }
    if (typeof ph !== 'number' || !Number.isFinite(ph) || Math.abs(ph) > 360) { issues.push({ path: `${path}.phase_deg`, message: `${path}.phase_deg must be a number in [-360, 360] deg (got ${describe(ph)})` }); ok = false; }
    if (!ok) continue;
    const f = rotation ? Math.PI / 180 : 1;
    dofs.push({ dof, amplitude: (a as number) * f, period: T as number, phase: ((ph as number) * Math.PI) / 180 });
  }
  dofs.sort((p, q) => p.dof - q.dof);
  return { dofs, issues };
}
