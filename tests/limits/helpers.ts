/** Attack inputs shared by the limit tests: one per limit, as text and as a value. */
import { MAX_JSON_DEPTH, MAX_MOORING_LINES, MAX_SCENARIO_TEXT_CHARS, MAX_STRING_CHARS } from '../../src/physics/scenario/limits.ts';

/** n valid explicit mooring lines in 40 m of water, spread around the default barge. */
export function spreadLines(n: number, name = (k: number) => `line ${k + 1}`): Record<string, unknown>[] {
  const out = [];
  for (let k = 0; k < n; k++) {
    const a = (2 * Math.PI * k) / n;
    const fx = 21 * Math.cos(a), fy = 4 * Math.sin(a);
    out.push({
      name: name(k), anchor_ned_m: [fx + 200 * Math.cos(a), fy + 200 * Math.sin(a), 40], fairlead_body_m: [fx, fy, -1],
      length_m: 222, mass_kg_m: 200, breaking_load_kN: 50000,
    });
  }
  return out;
}

export function mooredWith(lines: unknown[], extra: Record<string, unknown> = {}): Record<string, unknown> {
  return { environment: { water_depth_m: 40 }, mooring: { enabled: true, lines }, simulation: { duration_s: 1 }, ...extra };
}

function nest(depth: number): unknown {
  let v: unknown = 0;
  for (let i = 0; i < depth; i++) v = [v];
  return v;
}

export interface Attack {
  readonly limit: string;
  /** The scenario as text. */
  readonly text: string;
  /** The same as a value (a worker message), where it can be one. */
  readonly value?: unknown;
  /** What the refusal must say. */
  readonly message: RegExp;
}

export const ATTACKS: readonly Attack[] = [
  {
    limit: 'MAX_SCENARIO_TEXT_CHARS',
    text: `{"description":"${'y'.repeat(MAX_SCENARIO_TEXT_CHARS)}"}`,
    message: /more than 1\.0 MB|is 1\.0 MB, beyond the 1\.0 MB limit/,
  },
  {
    limit: 'MAX_JSON_DEPTH',
    text: JSON.stringify({ vessel: nest(MAX_JSON_DEPTH + 3) }),
    value: { vessel: nest(MAX_JSON_DEPTH + 3) },
    message: /more than 32 deep \(at vessel(\[0\])+\)/,
  },
  {
    limit: 'MAX_MOORING_LINES',
    text: JSON.stringify(mooredWith(spreadLines(MAX_MOORING_LINES + 1))),
    value: mooredWith(spreadLines(MAX_MOORING_LINES + 1)),
    message: /mooring\.lines.* (more than 64|65) (entries|lines), beyond the limit of 64/,
  },
  {
    limit: 'MAX_STRING_CHARS',
    text: JSON.stringify({ description: 'd'.repeat(MAX_STRING_CHARS + 1) }),
    value: { description: 'd'.repeat(MAX_STRING_CHARS + 1) },
    message: /a text of 2001 characters at description, beyond the 2000-character limit/,
  },
  {
    limit: 'duplicate keys',
    text: '{"vessel": {"fullness": 0.5, "fullness": 0.6}}',
    message: /duplicate key 'fullness' in vessel/,
  },
];
