/**
 * `--at T:path=value` (repeatable): a timed live change from the command line, added to the
 * scenario's `events` (validated with them: time in [0, duration], live paths, valid values).
 */
import { EVENT_ACTIONS } from '../physics/scenario/events.ts';
import { findParam } from '../physics/scenario/sections.ts';
import { parseTextValue } from '../physics/scenario/validate.ts';

export const AT_FORM = "--at T:path=value, e.g. --at 30:sea.regular.amplitude_m=1 (T in seconds)";

/** Parses one --at argument; returns the event or a message that says what the form is. */
export function parseAt(text: string): { ok: true; event: { t_s: number; set: Record<string, unknown> } } | { ok: false; message: string } {
  const m = /^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*:\s*([A-Za-z0-9_.]+)\s*=(.*)$/.exec(text);
  if (!m) return { ok: false, message: `--at needs ${AT_FORM}; got '${text.slice(0, 80)}'` };
  const t = Number(m[1]), path = m[2], value = m[3].trim();
  if (value === '') return { ok: false, message: `--at ${text.slice(0, 80)}: no value after '='; the form is ${AT_FORM}` };
  if (Object.hasOwn(EVENT_ACTIONS, path)) return { ok: true, event: { t_s: t, set: { [path]: value === 'true' ? true : value } } };
  const p = findParam(path);
  if (!p) return { ok: false, message: `--at ${text.slice(0, 80)}: unknown field '${path}'` };
  return { ok: true, event: { t_s: t, set: { [path]: parseTextValue(p, value) } } };
}

/** Adds the --at events to the scenario's events, in time order (the file's first at equal times). */
export function addAtEvents(scenario: Record<string, unknown>, events: readonly { t_s: number; set: Record<string, unknown> }[]): void {
  if (events.length === 0) return;
  const existing = Array.isArray(scenario.events) ? (scenario.events as unknown[]) : scenario.events === undefined ? [] : null;
  // A malformed 'events' is left as it is, for validation to report.
  if (existing === null) return;
  const merged = [...existing];
  for (const e of events) {
    let i = merged.length;
    while (i > 0 && typeof (merged[i - 1] as { t_s?: unknown })?.t_s === 'number' && (merged[i - 1] as { t_s: number }).t_s > e.t_s) i--;
    merged.splice(i, 0, e);
  }
  scenario.events = merged;
}
