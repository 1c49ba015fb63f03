/**
 * Property-based fuzzing of every input path at a size that runs in CI (about 500 cases, a few
 * seconds); `npm run fuzz` runs the same properties over 10,000 cases. Each case either runs
 * (capped at 1 s simulated) with finite rows or is rejected with issues naming its fields; nothing
 * throws. A failing case is shrunk by fast-check and printed with its seed.
 */
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { argvArb, deepNest, hashArb, scenarioArb, scenarioTextArb, subcommandArgvArb } from './arbitraries.ts';
import { checkCli, checkHash, checkScenario, checkText, cleanTmp, newStats, runCli } from './properties.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { MAX_JSON_DEPTH, MAX_SCENARIO_TEXT_CHARS, MAX_URL_PAYLOAD_CHARS, checkInputSize, jsonDepth, parseScenarioText } from '../../src/physics/scenario/limits.ts';

const SEED = Number(process.env.FUZZ_SEED ?? 20260501);
const opts = (numRuns: number) => ({ numRuns, seed: SEED, endOnFailure: true });
const holds = (problem: string | null) => { if (problem) throw new Error(problem); return true; };

afterAll(() => cleanTmp());

describe('fuzz: scenario objects (the panel, uploads and the CLI all end here)', () => {
  it('prepareScenario never throws; rejections name real fields; valid scenarios run with finite rows', () => {
    const stats = newStats();
    fc.assert(fc.property(scenarioArb, (s) => holds(checkScenario(s, stats))), opts(200));
    // The generator must keep both sides exercised.
    expect(stats.ran).toBeGreaterThan(30);
    expect(stats.rejected).toBeGreaterThan(30);
  });

  it('the adversarial corners: NaN, Infinity, -0, huge and tiny numbers, wrong types, deep junk, long strings, prototype keys', () => {
    const corners: unknown[] = [
      undefined, null, 0, 'x', [], [{}], new Array(5),
      { vessel: { length_m: Number.NaN } }, { vessel: { length_m: Infinity } }, { vessel: { length_m: -Infinity } },
      { vessel: { length_m: -0 } }, { vessel: { length_m: 1e308 } }, { vessel: { length_m: 5e-324 } }, { vessel: { length_m: -42 } },
      { vessel: { length_m: '42' } }, { vessel: { length_m: [42] } }, { vessel: { length_m: { value: 42 } } }, { vessel: { tank_divisions: 2.5 } },
      { vessel: 'big' }, { vessel: deepNest(10_000, 'object') }, { junk: deepNest(10_000) }, { name: 'n'.repeat(1_000_000) },
      { ['k'.repeat(100_000)]: 1 }, JSON.parse('{"__proto__": {"vessel": 1}}'), JSON.parse('{"vessel": {"__proto__": 1}}'), { constructor: 1 },
      { mooring: { enabled: true, lines: [] } }, { mooring: { enabled: true, lines: [null] } }, { mooring: { enabled: true, lines: deepNest(10_000) } },
      { mooring: { enabled: true, lines: [{ anchor_ned_m: deepNest(10_000) }] } },
      { mooring: { enabled: true, lines: [{ anchor_ned_m: [190, 0, 40], fairlead_body_m: [0, 0, -1], length_m: 200, mass_kg_m: 200, breaking_load_kN: 5000, junk: deepNest(10_000) }] } },
      { mooring: { enabled: true, line_length_m: 1 } }, { mooring: { enabled: true, radial_distance_m: 2000, line_length_m: 10 } },
      { sea: { type: 'regular', regular: { amplitude_m: 10, period_s: 0.5 } } }, { sea: { type: 'regular', regular: { period_s: 6, wavelength_m: 56 } } },
      { sea: { type: 'regular', regular: { period_s: null, wavelength_m: null } } }, { sea: { type: 'jonswap', irregular: { hs_m: 20 } }, environment: { water_depth_m: 5 } },
      { environment: { water_depth_m: 1 } }, { vessel: { fullness: 1, cargo_density_kg_m3: 5000 } }, { vessel: { tank_length_m: 400 } },
    ];
    const stats = newStats();
    for (const c of corners) expect(checkScenario(c, stats)).toBeNull();
    // Deep junk must not reach a JSON.stringify of the CSV preamble: it is refused as an unknown field.
    const r = prepareScenario(corners[30]);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.issues[0].path).toBe('mooring.lines[0].junk');
  });
});

describe('fuzz: uploaded files and pasted text (parseScenarioText)', () => {
  it('never throws, accepts exactly the JSON objects within the limits, and their scenarios behave', () => {
    const stats = newStats();
    fc.assert(fc.property(scenarioTextArb, (t) => holds(checkText(t, stats))), opts(100));
  });

  it('limits: size, depth, BOM, empty and non-object texts each get one clear message', () => {
    const big = parseScenarioText(`{"name":"${'y'.repeat(MAX_SCENARIO_TEXT_CHARS)}"}`, { name: 'huge.json' });
    expect(big.ok).toBe(false);
    if (!big.ok) expect(big.issues[0].message).toMatch(/huge\.json \(a scenario file\) is 1\.0 MB, beyond the 1\.0 MB limit/);
    const deep = parseScenarioText(`{"a":${'['.repeat(MAX_JSON_DEPTH + 5)}${']'.repeat(MAX_JSON_DEPTH + 5)}}`);
    expect(deep.ok).toBe(false);
    if (!deep.ok) expect(deep.issues[0].message).toMatch(/nests arrays and objects more than 32 deep \(at a(\[0\]){31}\), beyond the limit of 32/);
    expect(parseScenarioText('\uFEFF{"vessel":{"fullness":0.6}}')).toEqual({ ok: true, value: { vessel: { fullness: 0.6 } } });
    const bad = parseScenarioText('{"vessel": {"fullness": 0.6,}}', { name: 's.json' });
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.issues[0].message).toMatch(/^s\.json is not valid JSON: /);
    for (const t of ['', '   ', 'null', '[1]', '"x"', '3']) {
      const r = parseScenarioText(t);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.issues).toEqual([{ path: '(scenario)', message: expect.stringMatching(/empty|must hold a JSON object/) }]);
    }
    expect(parseScenarioText(42 as unknown as string).ok).toBe(false);
    // Brackets inside strings do not count towards the depth.
    expect(jsonDepth(`{"a":"${'['.repeat(100)}"}`)).toBe(1);
    expect(checkInputSize(MAX_URL_PAYLOAD_CHARS, 'url')).toBeNull();
    expect(checkInputSize(MAX_URL_PAYLOAD_CHARS + 1, 'url')?.message).toMatch(/a scenario link is more than 100 kB, beyond the 100 kB limit/);
    expect(checkInputSize(Number.NaN, 'file')?.message).toMatch(/unknown size/);
  });

  it('files given to the CLI: same properties, exit 0/2/3', () => {
    const stats = newStats();
    fc.assert(fc.property(scenarioTextArb, (t) => holds(checkText(t, stats, true))), opts(25));
  });
});

describe('fuzz: the CLI in-process (main(argv, io))', () => {
  it('random --set, --preset and --duration arguments: never throws, exits 0, 2 or 3, CSV rows finite', () => {
    const stats = newStats();
    fc.assert(fc.property(argvArb, (a) => holds(checkCli(a, stats))), opts(100));
  });

  it('subcommands and prototype names: never throws', () => {
    fc.assert(fc.property(subcommandArgvArb, (a) => holds(checkCli(a, newStats()))), opts(30));
    for (const name of ['__proto__', 'constructor', 'toString', 'hasOwnProperty', 'valueOf']) {
      const r = runCli([name]);
      expect('code' in r && r.code).toBe(2);
    }
  });
});

describe('fuzz: URL hashes (#scenario=base64url)', () => {
  it('decoding errors are caught as errors, oversize payloads refused by the limit, the rest behaves like a file', () => {
    const stats = newStats();
    fc.assert(fc.property(hashArb, (h) => holds(checkHash(h, stats))), opts(60));
  });
});
