/**
 * Whether a scenario runs as a system of bodies (system/bodySystem.ts, scenario/system.ts) rather
 * than as the lone vessel: it has `bodies`, `connections`, prescribed motion or dynamic mooring
 * lines. Read from the validated values alone (no build), so the events' checks use it too.
 */
import type { ScenarioValues } from './validate.ts';

interface Shape { readonly values: ScenarioValues; readonly freeform: Readonly<Record<string, unknown>> }

/** Whether the scenario's mooring has dynamic lines (mooring.line_model, or a line's model). */
export function hasDynamicLines(s: Shape): boolean {
  const v = s.values;
  if (v['mooring.enabled'] !== true) return false;
  if (v['mooring.line_model'] === 'dynamic') return true;
  const lines = s.freeform['mooring.lines'];
  return Array.isArray(lines) && lines.some((l) => typeof l === 'object' && l !== null && (l as Record<string, unknown>).model === 'dynamic');
}

/** Whether the scenario needs the system of bodies: more bodies, connections, prescribed motion or dynamic lines. */
export function needsSystem(s: Shape): boolean {
  const f = s.freeform;
  return f.bodies !== undefined || f.connections !== undefined || f['motion.prescribed'] !== undefined
    || s.values['motion.hold_others'] === true || hasDynamicLines(s);
}
