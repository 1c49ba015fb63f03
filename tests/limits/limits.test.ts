/** The limits module: its table is the one in docs/robustness.md, and each limit refuses naming where. */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  LIMITS, MAX_MOORING_LINES, checkScenarioValue, checkWork, escapeControl, estimateWork, limitsMarkdown, parseScenarioText, safeText, scanJsonText,
} from '../../src/physics/scenario/limits.ts';
import { validate } from '../../src/physics/scenario/sections.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { mooredWith, spreadLines } from './helpers.ts';

describe('limits.ts', () => {
  it('docs/robustness.md holds exactly the table of LIMITS', () => {
    const doc = readFileSync(new URL('../../docs/robustness.md', import.meta.url), 'utf8');
    const m = /<!-- limits-table:start -->\n([\s\S]*?)\n<!-- limits-table:end -->/.exec(doc);
    expect(m).not.toBeNull();
    expect(m![1]).toBe(limitsMarkdown());
    expect(new Set(LIMITS.map((l) => l.name)).size).toBe(LIMITS.length);
  });

  it('the text scan names the path of a duplicate key, at any depth and inside arrays', () => {
    expect(scanJsonText('{"a":1,"a":2}')).toEqual({ path: 'a', message: expect.stringMatching(/duplicate key 'a' in the scenario/) });
    const lines = spreadLines(2);
    const text = JSON.stringify(mooredWith(lines)).replace('"length_m":222', '"length_m":222,"length_m":223');
    expect(scanJsonText(text)?.path).toBe('mooring.lines[0].length_m');
    // Same key in two objects, escaped keys and keys that look like values are fine.
    expect(scanJsonText('{"a":{"x":1},"b":{"x":"x"},"c":[{"x":1},{"x":2}],"\\u0061b":1}')).toBeNull();
    expect(scanJsonText('{"a":1,"\\u0061":2}')?.path).toBe('a');
  });

  it('arrays: mooring.lines at 64 passes the scan, 65 is refused with the path; other arrays have their own limit', () => {
    expect(scanJsonText(JSON.stringify(mooredWith(spreadLines(MAX_MOORING_LINES))))).toBeNull();
    expect(scanJsonText(JSON.stringify(mooredWith(spreadLines(MAX_MOORING_LINES + 1))))?.path).toBe('mooring.lines');
    expect(scanJsonText(JSON.stringify({ x: new Array(1001).fill(0) }))?.message).toMatch(/x has more than 1000 entries/);
    expect(scanJsonText(JSON.stringify({ x: new Array(1000).fill(0) }))).toBeNull();
    expect(checkScenarioValue(mooredWith(spreadLines(65)))?.message).toMatch(/mooring\.lines has 65 entries, beyond the limit of 64/);
    expect(checkScenarioValue(mooredWith(spreadLines(64)))).toBeNull();
  });

  it('validation refuses 65 explicit lines (whatever the entrance) and runs 64', () => {
    const v = validate(mooredWith(spreadLines(65)));
    expect(v.ok).toBe(false);
    if (!v.ok) expect(v.issues[0]).toEqual({ path: 'mooring.lines', message: 'holds 65 lines, beyond the limit of 64' });
    expect(validate(mooredWith(spreadLines(64))).ok).toBe(true);
  });

  it('a cyclic or enormous value is refused, not walked forever', () => {
    const a: Record<string, unknown> = {};
    a.self = a;
    expect(checkScenarioValue(a)?.message).toMatch(/deep/);
  });

  it('the work estimate refuses a scenario too heavy to run in 10 s per simulated second, naming the field', () => {
    // The issue's page hang: 40 lines, max_step 1e-4, output every 60 s (about 9.7 s per simulated second: accepted).
    const heavy = estimateWork({ lines: 40, components: 0, maxStep_s: 1e-4, outputInterval_s: 60, channels: 180 });
    expect(heavy.wallPerSimSecond).toBeLessThan(10);
    const tooHeavy = checkWork({ lines: 64, components: 0, maxStep_s: 1e-4, outputInterval_s: 0.05, channels: 270 });
    expect(tooHeavy?.path).toBe('solver.max_step_s');
    expect(tooHeavy?.message).toMatch(/64 mooring lines .* beyond the 10 s limit/);
    const rows = checkWork({ lines: 0, components: 2000, maxStep_s: 1, outputInterval_s: 0.001, channels: 20 });
    expect(rows).toBeNull();
    const v = validate(mooredWith(spreadLines(64), { solver: { max_step_s: 1e-4 } }));
    expect(v.ok).toBe(false);
    if (!v.ok) expect(v.issues.map((i) => i.path)).toEqual(['solver.max_step_s']);
  });

  it('a 3 um draft is refused at validation naming the lightship mass (not a non-finite RHS at t = 0)', () => {
    const v = validate({ vessel: { lightship_mass_kg: 1, fullness: 0 } });
    expect(v.ok).toBe(false);
    if (!v.ok) {
      expect(v.issues[0].path).toBe('vessel.lightship_mass_kg');
      expect(v.issues[0].message).toMatch(/draft of 2\.9\de-6 m, less than 1 % of the depth 4 m \(0\.0400 m\): raise vessel\.lightship_mass_kg \(1 kg\)/);
    }
    expect(prepareScenario({ vessel: { lightship_mass_kg: 1, fullness: 0 } }).ok).toBe(false);
  });

  it('one BOM rule: a leading BOM is ignored by parseScenarioText (the CLI reads through it too)', () => {
    expect(parseScenarioText('\uFEFF{"vessel":{"fullness":0.6}}')).toEqual({ ok: true, value: { vessel: { fullness: 0.6 } } });
  });

  it('text echoed in messages has control characters escaped and is cut', () => {
    expect(escapeControl('a\nb\x1b[31m\r\t\u2028\x7f')).toBe('a\\nb\\x1b[31m\\r\\t\\u2028\\x7f');
    const s = safeText('x'.repeat(200_000));
    expect(s.length).toBeLessThan(120);
    expect(s).toMatch(/\(200000 characters\)$/);
  });
});
