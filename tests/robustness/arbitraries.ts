/**
 * fast-check generators of adversarial inputs, shared by the fuzz tests (small runs in the suite)
 * and scripts/fuzz.ts (the large run). Built from the parameter spec, so a new field is fuzzed
 * without touching this file.
 */
import fc from 'fast-check';
import type { ParamSpec } from '../../src/physics/scenario/paramSpec.ts';
import { ALL_PARAMS } from '../../src/physics/scenario/sections.ts';
import { PRESETS } from '../../src/physics/scenario/presets.ts';
import { MAX_ARRAY_ITEMS, MAX_JSON_DEPTH, MAX_MOORING_LINES, MAX_SCENARIO_TEXT_CHARS, MAX_STRING_CHARS } from '../../src/physics/scenario/limits.ts';

/** Names with control characters, escapes and terminal sequences (CSV and terminal injection). */
export const nastyNameArb: fc.Arbitrary<string> = fc.oneof(
  fc.constantFrom('a\n1,2,3\n', '\x1b[2J\x1b[31mred', 'cr\rlf', 'tab\tname', '\u2028sep', '\x00nul', '\x7fdel\x9bcsi', '"quoted",x', '# comment'),
  fc.string({ unit: 'binary', maxLength: 30 }),
  fc.array(fc.integer({ min: 0, max: 0x9f }), { maxLength: 20 }).map((cs) => String.fromCharCode(...cs)),
);

export const SPEC_PATHS: readonly string[] = ALL_PARAMS.map((p) => p.path);
export const PRESET_NAMES: readonly string[] = PRESETS.map((p) => p.name);

/** Deeply nested junk: arrays of arrays, objects of objects. */
export function deepNest(depth: number, kind: 'array' | 'object' = 'array'): unknown {
  let v: unknown = 1;
  for (let i = 0; i < depth; i++) v = kind === 'array' ? [v] : { a: v };
  return v;
}

const numberJunk = fc.constantFrom(
  Number.NaN, Infinity, -Infinity, -0, 0, 1e308, -1e308, Number.MAX_VALUE, Number.MIN_VALUE, -Number.MIN_VALUE,
  Number.MAX_SAFE_INTEGER, 2 ** 53 + 2, 1e-300, -1, -1e9, 1e9, 1e21, 0.1 + 0.2,
);

/** Any value a JSON (or an in-memory panel object) could hold, biased to the nasty ones. */
export const junkValue: fc.Arbitrary<unknown> = fc.oneof(
  { weight: 4, arbitrary: numberJunk },
  { weight: 2, arbitrary: fc.double() },
  { weight: 1, arbitrary: fc.integer() },
  { weight: 2, arbitrary: fc.constantFrom(null, true, false, undefined, '', '0', '1e999', 'NaN', 'Infinity', ' 1 ', '0x10', 'null', '<img src=x onerror=alert(1)>', '__proto__') },
  { weight: 1, arbitrary: fc.string({ maxLength: 40 }) },
  { weight: 1, arbitrary: fc.constantFrom(1000, 100_000).map((n) => 'x'.repeat(n)) },
  { weight: 1, arbitrary: fc.constantFrom(3, 50, 5000).map((d) => deepNest(d)) },
  { weight: 1, arbitrary: fc.constantFrom(3, 50, 5000).map((d) => deepNest(d, 'object')) },
  { weight: 1, arbitrary: fc.array(fc.oneof(numberJunk, fc.string({ maxLength: 5 })), { maxLength: 5 }) },
  { weight: 1, arbitrary: fc.dictionary(fc.string({ maxLength: 8 }), fc.oneof(numberJunk, fc.string({ maxLength: 5 })), { maxKeys: 4 }) },
);

/** A value for one parameter: usually valid (so runs happen), sometimes at or past the bounds, sometimes junk. */
export function valueFor(p: ParamSpec): fc.Arbitrary<unknown> {
  switch (p.kind) {
    case 'number': {
      const lo = p.min, hi = p.max;
      const inRange = p.integer
        ? fc.integer({ min: Math.ceil(Math.max(lo, -(2 ** 31))), max: Math.floor(Math.min(hi, 2 ** 31 - 1)) })
        : fc.double({ min: lo, max: hi, noNaN: true, noDefaultInfinity: true });
      const edges = fc.constantFrom(lo, hi, p.default, lo - 1e-9 * Math.max(1, Math.abs(lo)), hi * (1 + 1e-9) + 1e-12, -hi, hi * 10, lo / 2);
      const arbs: fc.WeightedArbitrary<unknown>[] = [
        { weight: 6, arbitrary: inRange },
        { weight: 2, arbitrary: edges },
        { weight: 1, arbitrary: junkValue },
      ];
      if (p.optional) arbs.push({ weight: 1, arbitrary: fc.constant(null) });
      if (p.orZero) arbs.push({ weight: 1, arbitrary: fc.constantFrom(0, -0, p.min / 1e6, 1e-98) });
      if (p.integer) arbs.push({ weight: 1, arbitrary: fc.double({ min: lo, max: Math.min(hi, 1e6), noNaN: true }) });
      return fc.oneof(...arbs);
    }
    case 'enum':
      return fc.oneof({ weight: 6, arbitrary: fc.constantFrom(...p.options) }, { weight: 1, arbitrary: fc.constantFrom('', p.options[0].toUpperCase(), `${p.options[0]} `) }, { weight: 1, arbitrary: junkValue });
    case 'boolean':
      return fc.oneof({ weight: 6, arbitrary: fc.boolean() }, { weight: 1, arbitrary: fc.constantFrom('true', 0, 1, null) }, { weight: 1, arbitrary: junkValue });
  }
}

const specParam = fc.constantFrom(...ALL_PARAMS);

/** A value inside the parameter's valid range (every type and range check passes; cross-checks may not). */
export function validValueFor(p: ParamSpec): fc.Arbitrary<unknown> {
  switch (p.kind) {
    case 'number': {
      const arbs: fc.Arbitrary<unknown>[] = [p.integer
        ? fc.integer({ min: Math.ceil(Math.max(p.min, 0)), max: Math.floor(Math.min(p.max, 2 ** 31 - 1)) })
        : fc.double({ min: p.min, max: p.max, noNaN: true, noDefaultInfinity: true, minExcluded: p.minExclusive, maxExcluded: p.maxExclusive }),
      fc.constantFrom(p.default, p.minExclusive ? p.min + (p.max - p.min) * 1e-6 : p.min, p.maxExclusive ? p.max - (p.max - p.min) * 1e-6 : p.max)];
      if (p.optional) arbs.push(fc.constant(null));
      if (p.orZero) arbs.push(fc.constant(0));
      return fc.oneof(...arbs);
    }
    case 'enum': return fc.constantFrom(...p.options);
    case 'boolean': return fc.boolean();
  }
}

/** An edit that sets a spec field to a valid value. */
export const validEditArb: fc.Arbitrary<Edit> = specParam.chain((p) => validValueFor(p).map((value) => ({ path: p.path.split('.'), value })));

/** One edit of a scenario: a spec path with a value, an unknown or misplaced field, or junk at a section. */
export type Edit = { path: string[]; value: unknown };

const keyJunk = fc.oneof(
  fc.string({ maxLength: 12 }),
  fc.constantFrom('__proto__', 'constructor', 'toString', 'lenght_m', 'vessel', 'x'.repeat(5000), '', '.', 'a.b'),
);

export const editArb: fc.Arbitrary<Edit> = fc.oneof(
  { weight: 10, arbitrary: specParam.chain((p) => valueFor(p).map((value) => ({ path: p.path.split('.'), value }))) },
  // an unknown field next to a real one
  { weight: 1, arbitrary: fc.tuple(specParam, keyJunk, junkValue).map(([p, k, value]) => ({ path: [...p.path.split('.').slice(0, -1), k], value })) },
  // a whole section replaced with junk
  { weight: 1, arbitrary: fc.tuple(fc.constantFrom('vessel', 'damping', 'sea', 'sea.regular', 'sea.irregular', 'mooring', 'initial', 'solver', 'simulation', 'environment', 'restoring'), junkValue).map(([s, value]) => ({ path: s.split('.'), value })) },
  // descriptive fields
  { weight: 1, arbitrary: fc.tuple(fc.constantFrom('name', 'description', 'seakeep_version'), junkValue).map(([k, value]) => ({ path: [k], value })) },
  // top-level junk keys
  { weight: 1, arbitrary: fc.tuple(keyJunk, junkValue).map(([k, value]) => ({ path: [k], value })) },
);

const finiteCoord = fc.double({ min: -500, max: 500, noNaN: true, noDefaultInfinity: true });

/** A mooring line entry: mostly plausible (anchor on the seabed around the barge), sometimes absurd. */
export function lineArb(depth = 40): fc.Arbitrary<unknown> {
  const plausible = fc.record({
    anchor_ned_m: fc.tuple(fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }), fc.double({ min: 50, max: 400, noNaN: true })).map(([a, r]) => [r * Math.cos(a), r * Math.sin(a), depth]),
    fairlead_body_m: fc.tuple(fc.double({ min: -21, max: 21, noNaN: true }), fc.double({ min: -4, max: 4, noNaN: true }), fc.constantFrom(-1, 0, 1)),
    length_m: fc.double({ min: 1, max: 600, noNaN: true }),
    mass_kg_m: fc.double({ min: 5, max: 1000, noNaN: true }),
    breaking_load_kN: fc.double({ min: 10, max: 50000, noNaN: true }),
    friction_coefficient: fc.double({ min: 0, max: 1, noNaN: true }),
    name: nastyNameArb,
  }, { requiredKeys: ['anchor_ned_m', 'fairlead_body_m', 'length_m', 'mass_kg_m', 'breaking_load_kN'] });
  const absurd = fc.record({
    anchor_ned_m: fc.oneof(fc.tuple(finiteCoord, finiteCoord, finiteCoord), junkValue),
    fairlead_body_m: fc.oneof(fc.tuple(finiteCoord, finiteCoord, finiteCoord), junkValue),
    length_m: fc.oneof(fc.double(), junkValue),
    mass_kg_m: fc.oneof(fc.double(), junkValue),
    submerged_weight_N_m: fc.oneof(fc.double(), junkValue),
    ea_N: fc.oneof(fc.double(), junkValue),
    breaking_load_kN: fc.oneof(fc.double(), junkValue),
    friction_coefficient: junkValue,
    name: junkValue,
    lenght_m: junkValue,
  }, { requiredKeys: [] });
  return fc.oneof({ weight: 3, arbitrary: plausible }, { weight: 1, arbitrary: absurd }, { weight: 1, arbitrary: junkValue });
}

/** mooring.lines: empty, a few lines, duplicates of one line, or junk. */
export const linesArb: fc.Arbitrary<unknown> = fc.oneof(
  { weight: 4, arbitrary: fc.array(lineArb(), { minLength: 1, maxLength: 6 }) },
  { weight: 1, arbitrary: lineArb().chain((l) => fc.integer({ min: 2, max: 12 }).map((n) => Array.from({ length: n }, () => l))) },
  // around the line limit
  { weight: 1, arbitrary: lineArb().chain((l) => fc.constantFrom(MAX_MOORING_LINES - 1, MAX_MOORING_LINES, MAX_MOORING_LINES + 1).map((n) => Array.from({ length: n }, () => l))) },
  { weight: 1, arbitrary: fc.constantFrom([], {}, 'lines', null) },
  { weight: 1, arbitrary: junkValue },
);

function setIn(obj: Record<string, unknown>, path: readonly string[], value: unknown): void {
  let node = obj;
  for (let i = 0; i < path.length - 1; i++) {
    const next = node[path[i]];
    if (typeof next !== 'object' || next === null || Array.isArray(next)) {
      const fresh: Record<string, unknown> = {};
      Object.defineProperty(node, path[i], { value: fresh, enumerable: true, writable: true, configurable: true });
      node = fresh;
    } else node = next as Record<string, unknown>;
  }
  // defineProperty: a '__proto__' key becomes an own field, as JSON.parse makes it.
  Object.defineProperty(node, path[path.length - 1], { value, enumerable: true, writable: true, configurable: true });
}

/** A scenario object: a preset or nothing as the base, a handful of edits, sometimes explicit mooring lines. */
export const scenarioArb: fc.Arbitrary<unknown> = fc.oneof(
  {
    weight: 20,
    arbitrary: fc.record({
      base: fc.option(fc.constantFrom(...PRESETS.map((p) => p.scenario)), { nil: undefined }),
      edits: fc.array(editArb, { maxLength: 6 }),
      lines: fc.option(linesArb, { freq: 4, nil: undefined }),
      moored: fc.boolean(),
    }).map(({ base, edits, lines, moored }) => {
      const s = JSON.parse(JSON.stringify(base ?? {})) as Record<string, unknown>;
      for (const e of edits) setIn(s, e.path, e.value);
      if (lines !== undefined) {
        setIn(s, ['mooring', 'lines'], lines);
        if (moored) setIn(s, ['mooring', 'enabled'], true);
      }
      return s;
    }),
  },
  // valid values only: these mostly pass validation and exercise the physics
  {
    weight: 12,
    arbitrary: fc.record({
      base: fc.option(fc.constantFrom(...PRESETS.map((p) => p.scenario)), { freq: 3, nil: undefined }),
      edits: fc.array(validEditArb, { maxLength: 4 }),
    }).map(({ base, edits }) => {
      const s = JSON.parse(JSON.stringify(base ?? {})) as Record<string, unknown>;
      for (const e of edits) setIn(s, e.path, e.value);
      return s;
    }),
  },
  // not an object at all
  { weight: 1, arbitrary: junkValue },
);

/** Text of a scenario file or payload: valid JSON of a fuzzed scenario, or mangled, or junk. */
export const scenarioTextArb: fc.Arbitrary<string> = fc.oneof(
  { weight: 6, arbitrary: scenarioArb.map((s) => safeStringify(s)) },
  // mangled: truncated, a token replaced by JSON's out-of-range number, a BOM, trailing junk
  { weight: 2, arbitrary: fc.tuple(scenarioArb, fc.nat()).map(([s, n]) => { const t = safeStringify(s); return t.slice(0, n % (t.length + 1)); }) },
  { weight: 1, arbitrary: scenarioArb.map((s) => safeStringify(s).replace(/\d+(\.\d+)?/, '1e999')) },
  { weight: 1, arbitrary: scenarioArb.map((s) => `\uFEFF${safeStringify(s)}`) },
  { weight: 1, arbitrary: fc.tuple(scenarioArb, fc.string({ maxLength: 10 })).map(([s, j]) => safeStringify(s) + j) },
  { weight: 1, arbitrary: fc.string({ maxLength: 200 }) },
  { weight: 1, arbitrary: fc.string({ unit: 'binary', maxLength: 200 }) },
  // sizes around every text limit: total size, depth, array length, string length; duplicate keys
  { weight: 1, arbitrary: fc.constantFrom(-1, 0, 1).map((d) => `{"simulation":{"duration_s":1}}${' '.repeat(MAX_SCENARIO_TEXT_CHARS - 31 + d)}`) },
  { weight: 1, arbitrary: fc.constantFrom(-1, 0, 1).map((d) => `{"description":${'['.repeat(MAX_JSON_DEPTH - 1 + d)}${']'.repeat(MAX_JSON_DEPTH - 1 + d)}}`) },
  { weight: 1, arbitrary: fc.constantFrom(-1, 0, 1).map((d) => JSON.stringify({ description: new Array(MAX_ARRAY_ITEMS + d).fill(0) })) },
  { weight: 1, arbitrary: fc.constantFrom(-1, 0, 1).map((d) => JSON.stringify({ description: 'd'.repeat(MAX_STRING_CHARS + d) })) },
  { weight: 1, arbitrary: fc.tuple(fc.constantFrom(...SPEC_PATHS), fc.double({ noNaN: true })).map(([p, v]) => { const [a, b] = p.split('.'); return `{"${a}":{"${b}":${v},"${b}":${v}}}`; }) },
  { weight: 1, arbitrary: nastyNameArb.map((n) => JSON.stringify({ name: n, description: n })) },
  { weight: 1, arbitrary: fc.constantFrom('', ' ', 'null', '[]', '1', '"x"', '{', '{"vessel":', `${'['.repeat(100_000)}${']'.repeat(100_000)}`, `{"a":${'['.repeat(40)}${']'.repeat(40)}}`, '{"__proto__":{"x":1}}', '{"vessel":{"length_m":1e999}}', `{"name":"${'y'.repeat(1_100_000)}"}`) },
);

/** JSON.stringify that never throws (deep junk becomes a marker) and keeps -0/NaN/Infinity as JSON would (null). */
export function safeStringify(v: unknown): string {
  try { return JSON.stringify(v) ?? 'null'; } catch { return '"(too deep)"'; }
}

/** Text values for `--set path=TEXT`. */
export const setTextArb: fc.Arbitrary<string> = fc.oneof(
  { weight: 4, arbitrary: fc.double().map(String) },
  { weight: 2, arbitrary: fc.integer().map(String) },
  { weight: 3, arbitrary: fc.constantFrom('', ' ', 'null', 'true', 'false', 'NaN', 'Infinity', '-Infinity', '1e999', '-1e999', '0x10', '1_000', '1,5', '+.5', '.5e-3', '5.', '-0', '=', '==1', 'none', 'regular', 'jonswap', 'pm', 'wall-sided', 'linear', '1e-400', ' 3 ') },
  { weight: 1, arbitrary: fc.string({ maxLength: 20 }) },
  { weight: 1, arbitrary: fc.constant('9'.repeat(400)) },
);

/** An argv for the CLI's in-process main(): options in any order, any values. */
export const argvArb: fc.Arbitrary<string[]> = fc.array(fc.oneof(
  { weight: 6, arbitrary: fc.tuple(fc.oneof({ weight: 8, arbitrary: fc.constantFrom(...SPEC_PATHS) }, { weight: 1, arbitrary: fc.constantFrom('', 'vessel', 'vessel.lenght_m', '__proto__', 'mooring.lines', 'a=b') }), setTextArb).map(([p, t]) => ['--set', `${p}=${t}`]) },
  { weight: 1, arbitrary: fc.constantFrom(['--set'], ['--set', 'novalue'], ['--set', '=3']) },
  { weight: 2, arbitrary: fc.oneof(fc.constantFrom(...PRESET_NAMES), fc.constantFrom('', 'nope', '__proto__', 'FREE-ROLL')).map((n) => ['--preset', n]) },
  { weight: 1, arbitrary: fc.constantFrom('0', '-1', 'abc', '1e999', 'NaN', '604801', '', '0.5', '1e-9').map((d) => ['--duration', d]) },
  { weight: 1, arbitrary: fc.constantFrom(['--help'], ['-h'], ['--bogus'], ['--out'], ['--preset'], ['--duration'], ['stray.json'], ['a', 'b']) },
), { maxLength: 6 }).map((parts) => parts.flat());

/** Arguments of the 'line' and 'static' subcommands. */
export const subcommandArgvArb: fc.Arbitrary<string[]> = fc.oneof(
  fc.array(fc.tuple(fc.constantFrom('--xf', '--zf', '--length', '--w', '--ea', '--cb', '--bogus'), fc.oneof(setTextArb, fc.double({ min: -1000, max: 1e10 }).map(String))), { maxLength: 7 })
    .map((pairs) => ['line', ...pairs.flat()]),
  fc.array(fc.oneof(
    fc.tuple(fc.constantFrom(...SPEC_PATHS), setTextArb).map(([p, t]) => ['--set', `${p}=${t}`]),
    fc.constantFrom(...PRESET_NAMES, 'nope').map((n) => ['--preset', n]),
    fc.constantFrom(['--bogus'], ['--set']),
  ), { maxLength: 4 }).map((parts) => ['static', ...parts.flat()]),
  fc.constantFrom<string[][]>(['__proto__'], ['constructor'], ['toString'], ['hasOwnProperty'], ['line'], ['static', '--preset']),
);

/** Strings a browser could find in the location hash. */
export const hashArb: fc.Arbitrary<string> = fc.oneof(
  fc.string({ maxLength: 100 }),
  fc.string({ maxLength: 100 }).map((s) => `#scenario=${s}`),
  fc.constantFrom('', '#', '#scenario=', '#scenario', '#scenario=%', '#scenario=====', '#scenario=@@@', '#a=1&scenario=e30', '#scenario=e30&scenario=W10', '#scenario=bnVsbA', '#scenario=_w', '#scenario=' + 'A'.repeat(200_001)),
  // real payloads of fuzzed scenarios (valid base64url), sometimes cut
  fc.tuple(scenarioArb, fc.boolean(), fc.nat()).map(([s, cut, n]) => {
    const b64 = Buffer.from(safeStringify(s), 'utf8').toString('base64url');
    return `#scenario=${cut ? b64.slice(0, n % (b64.length + 1)) : b64}`;
  }),
);
