/**
 * Timed changes in a scenario: `events: [{ "t_s": 12.5, "set": { "sea.regular.amplitude_m": 1 } }]`.
 * Each sets live fields (dotted paths, the same values a scenario takes) at a simulation time; the
 * browser records every live edit as one, on the output grid, and the CLI replays them bit for
 * bit (see simulation.ts, ScheduledChanges, and live.ts). Validated like every other field.
 */
import { needsSystem } from './systemNeeds.ts';
import type { ParamSpec, ValidationIssue } from './paramSpec.ts';
import { checkValue, describe, isPlainObject, type ScenarioSection, type ScenarioValues } from './validate.ts';

/** One timed change: flat dotted path -> value. */
export interface ScenarioEvent {
  readonly t_s: number;
  readonly set: Readonly<Record<string, unknown>>;
}

/**
 * Most events a scenario may hold: the one limit of limits.ts (the same for a file's events, the
 * CLI's --at, the page's live edits), so every CSV a tool writes can be replayed.
 */
export { MAX_EVENTS } from './limits.ts';
import { MAX_EVENTS } from './limits.ts';

/** Event-only actions: paths that are not scenario fields. */
export const EVENT_ACTIONS: Readonly<Record<string, string>> = {
  'mooring.reconnect_lines': 'true reconnects every parted mooring line (anchor and length as now)',
};

/** Why a field cannot change in a run: the 'Reset only: ...' sentence of its description. */
export function resetReason(p: ParamSpec): string {
  const i = p.description.indexOf('Reset only:');
  return i >= 0 ? p.description.slice(i + 'Reset only:'.length).trim().replace(/\.$/, '') : 'it takes effect on the next reset';
}

/**
 * Checks one event's `set` against the spec: live paths only, every value valid. Returns the
 * issues, each naming the event, the path, the value and the valid range.
 */
export function checkEventSet(
  index: number, t: number, set: unknown, lookup: (path: string) => ParamSpec | undefined,
): { issues: ValidationIssue[]; values: Record<string, number | string | boolean | null>; actions: string[] } {
  const where = `events[${index}] at t_s = ${t}`;
  const issues: ValidationIssue[] = [];
  const values: Record<string, number | string | boolean | null> = {};
  const actions: string[] = [];
  if (!isPlainObject(set) || Object.keys(set).length === 0) {
    issues.push({ path: `events[${index}].set`, message: `${where}: 'set' must be an object of one or more "path": value pairs, got ${describe(set)}` });
    return { issues, values, actions };
  }
  for (const [path, value] of Object.entries(set)) {
    const at = `events[${index}].set.${path}`;
    if (Object.hasOwn(EVENT_ACTIONS, path)) {
      if (value !== true) issues.push({ path: at, message: `${where}: ${path} must be true (${EVENT_ACTIONS[path]}), got ${describe(value)}` });
      else actions.push(path);
      continue;
    }
    const p = lookup(path);
    if (!p) { issues.push({ path: at, message: `${where}: unknown field '${path.slice(0, 80)}'` }); continue; }
    if (p.applies !== 'live') {
      issues.push({ path: at, message: `${where}: ${path} cannot change during a run (${resetReason(p)})` });
      continue;
    }
    const checked = checkValue(p, value, true);
    if ('issue' in checked) issues.push({ path: at, message: `${where}: ${checked.issue.message}` });
    else values[path] = checked.value;
  }
  return { issues, values, actions };
}

/**
 * Validates a scenario's `events` (undefined: none): an array of at most MAX_EVENTS objects
 * { t_s, set }, times in [0, duration] and not decreasing, live paths with valid values, and the
 * scenario after each event passing every section's cross-checks.
 */
export function validateEvents(
  raw: unknown, values: ScenarioValues, freeform: Readonly<Record<string, unknown>>,
  sections: readonly ScenarioSection[], lookup: (path: string) => ParamSpec | undefined,
  /** Builds the changed scenario (the checks only a build makes: draft vs depth, spread geometry); null when fine. */
  tryBuild?: (values: ScenarioValues) => ValidationIssue[] | null,
): ValidationIssue[] {
  const steps = validateEventsSteps(raw, values, freeform, sections, lookup, tryBuild);
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
  }
}

/**
 * validateEvents as steps: yields the index of each event whose changed state was built (the
 * costly part: tens of ms with a large sea), so that a driver can look at signals while a
 * scenario with many events is prepared; returns the same issues.
 */
export function* validateEventsSteps(
  raw: unknown, values: ScenarioValues, freeform: Readonly<Record<string, unknown>>,
  sections: readonly ScenarioSection[], lookup: (path: string) => ParamSpec | undefined,
  tryBuild?: (values: ScenarioValues) => ValidationIssue[] | null,
): Generator<number, ValidationIssue[]> {
  if (raw === undefined) return [];
  if (!Array.isArray(raw)) return [{ path: 'events', message: `events must be an array of { "t_s": number, "set": { "path": value } }, got ${describe(raw)}` }];
  if (raw.length > MAX_EVENTS) return [{ path: 'events', message: `events holds ${raw.length} entries, more than the limit of ${MAX_EVENTS}` }];
  const issues: ValidationIssue[] = [];
  const duration = values['simulation.duration_s'] as number;
  let current: Record<string, number | string | boolean | null> = { ...values };
  let previous = 0;
  for (let i = 0; i < raw.length && issues.length < 50; i++) {
    const e: unknown = raw[i];
    if (!isPlainObject(e)) { issues.push({ path: `events[${i}]`, message: `events[${i}] must be an object { "t_s": number, "set": {...} }, got ${describe(e)}` }); continue; }
    for (const key of Object.keys(e)) {
      if (key !== 't_s' && key !== 'set') issues.push({ path: `events[${i}].${key.slice(0, 40)}`, message: `events[${i}]: unknown key '${key.slice(0, 40)}' (an event has t_s and set)` });
    }
    const t = e.t_s;
    if (typeof t !== 'number' || !Number.isFinite(t) || t < 0 || t > duration) {
      issues.push({ path: `events[${i}].t_s`, message: `events[${i}].t_s = ${describe(t)} must be a time in [0, ${duration}] s (simulation.duration_s)` });
      continue;
    }
    if (t < previous) {
      issues.push({ path: `events[${i}].t_s`, message: `events[${i}].t_s = ${t} s comes before events[${i - 1}].t_s = ${previous} s: events must be in time order` });
    }
    previous = t;
    const r = checkEventSet(i, t, e.set, lookup);
    issues.push(...r.issues);
    if (r.issues.length > 0) continue;
    current = { ...current, ...r.values };
    // A system of bodies takes only initial.* while it runs (live.ts).
    const rebuilds = Object.keys(r.values).filter((p) => !p.startsWith('initial.') && p !== 'mooring.reconnect_lines');
    if (rebuilds.length > 0 && needsSystem({ values: current, freeform })) {
      issues.push({ path: `events[${i}].set`, message: `events[${i}] at t_s = ${t}: ${rebuilds.join(', ')}: a run with several bodies, connections, dynamic lines or prescribed motion takes only initial.* as timed changes` });
      continue;
    }
    // The cross-checks and the build read the sea, the environment, the mooring and the loading
    // (not free): skipped for the initial state and damping.
    if (!Object.keys(r.values).some((p) => /^(sea|environment|mooring|vessel)\./.test(p))) continue;
    const found: ValidationIssue[] = [];
    for (const section of sections) found.push(...(section.crossCheck?.(current, freeform) ?? []));
    if (found.length === 0 && tryBuild) { found.push(...(tryBuild(current) ?? [])); yield i; }
    for (const issue of found) {
      issues.push({ path: `events[${i}].set`, message: `events[${i}] at t_s = ${t}: after this change, ${issue.message}` });
    }
  }
  return issues;
}

/** The events of a validated scenario's freeform part (validation guarantees the shape). */
export function eventsOf(freeform: Readonly<Record<string, unknown>>): ScenarioEvent[] {
  const raw = freeform.events;
  return Array.isArray(raw) ? (raw as ScenarioEvent[]).map((e) => ({ t_s: e.t_s, set: { ...e.set } })) : [];
}

/**
 * The scenario as a run of `duration` s makes it: `simulation.duration_s` set to it and the
 * events after it (which that run never reaches) left out, so that the scenario a run writes (the
 * CSV's `# scenario:` line) and the warnings it gives are those of the run. The CLI's `--duration`
 * and the page's exports (run to the played time) both go through here. Does not modify its input;
 * entries that are not well-formed events are kept, for validation to refuse.
 */
export function withRunDuration(scenario: Readonly<Record<string, unknown>>, duration: number): { scenario: Record<string, unknown>; droppedTimes: number[] } {
  const simulation = isPlainObject(scenario.simulation) ? scenario.simulation : {};
  const out: Record<string, unknown> = { ...scenario, simulation: { ...simulation, duration_s: duration } };
  const droppedTimes: number[] = [];
  if (Array.isArray(scenario.events)) {
    out.events = scenario.events.filter((e: unknown) => {
      const late = isPlainObject(e) && typeof e.t_s === 'number' && e.t_s > duration;
      if (late) droppedTimes.push(e.t_s as number);
      return !late;
    });
  }
  return { scenario: out, droppedTimes };
}
