/**
 * A step allocates nothing while the vessel moves, in every preset: right-hand side, stepper,
 * mooring line solves, output sampling.
 * Measured as the growth of V8's young generation (new space, where every JavaScript object and
 * boxed double is born) over a few hundred steps after a warm-up that lets TurboFan optimise the
 * hot loop, with no garbage collection inside the window (a GC would hide allocations, so a
 * window with one is measured again). Code and old-space growth (concurrent compilation) are not
 * counted: they are not per-step allocations. Not a timing test.
 */
import { PerformanceObserver } from 'node:perf_hooks';
import v8 from 'node:v8';
import { describe, expect, it } from 'vitest';
import { spawn } from 'node:child_process';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { PRESETS, presetScenario } from '../../src/physics/scenario/presets.ts';
import type { BuildOptions } from '../../src/physics/scenario/build.ts';
import { readFileSync } from 'node:fs';
import { readHydroSetWith } from '../../src/physics/hydro/readers/index.ts';
import { readNetcdf4 } from '../../src/physics/hydro/readers/hdf5.ts';
import { readNetcdf3 } from '../../src/physics/hydro/readers/netcdf3.ts';
import { isMultiBody } from '../../src/physics/hydro/multiBody.ts';
import { quietJsfiveWarnings } from '../helpers/quietJsfive.ts';

function newSpaceUsed(): number {
  for (const s of v8.getHeapSpaceStatistics()) if (s.space_name === 'new_space') return s.space_used_size;
  throw new Error('no new_space in V8 heap statistics');
}

let gcCount = 0;
const observer = new PerformanceObserver((list) => { gcCount += list.getEntries().length; });
observer.observe({ entryTypes: ['gc'] });
const settle = () => new Promise((resolve) => setImmediate(resolve));
/** Measurement windows per case at most (the least is kept). */
const ATTEMPTS = 16;

/** Young-generation bytes per accepted step over `steps` steps, from a GC-free window. */
async function bytesPerStep(scenario: unknown, steps: number, options: BuildOptions = {}): Promise<{ perStep: number; steps: number; time: number }> {
  const p = prepareScenario(scenario, options);
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const sim = p.value.built.simulation;
  const copy = new Float64Array(sim.channels.length);
  const onRow = (row: Float64Array) => { copy.set(row); };
  // Warm-up: TurboFan optimises the loop (and the ramp of the sea is over for part of it).
  let mark = { t: 0, n: 0 };
  while (sim.stats.accepted < 6000) {
    if (sim.stats.accepted < 5000) mark = { t: sim.time, n: sim.stats.accepted };
    sim.advance(sim.time + 5, onRow);
  }
  // The window's length from the recent step size (steps lengthen as a free decay dies out).
  const recentStep = (sim.time - mark.t) / (sim.stats.accepted - mark.n);
  // The measurement's own overhead (two reads of the heap statistics), from an empty window.
  const base0 = newSpaceUsed(), base1 = newSpaceUsed();
  const overhead = Math.max(0, base1 - base0);
  // The least of several GC-free windows: an allocation per step shows in every window, while a
  // one-off (a deoptimisation and re-optimisation under load, concurrent JIT bookkeeping) does not.
  // Between windows the pause grows: on a loaded machine TurboFan's background compile of the hot
  // loop can finish late, and until it does the unoptimised code boxes doubles (seen in CI once
  // in four runs: 301 B/step in every one of 8 back-to-back windows of a case that measures 0).
  let best: { perStep: number; steps: number; time: number } | null = null;
  for (let attempt = 0; attempt < ATTEMPTS; attempt++) {
    await (attempt === 0 ? settle() : new Promise((resolve) => setTimeout(resolve, 25 * attempt)));
    const gcBefore = gcCount;
    const s0 = sim.stats.accepted;
    const h0 = newSpaceUsed();
    // One advance call for the whole window (a call's own number argument is boxed once).
    sim.advance(sim.time + steps * recentStep, onRow);
    const h1 = newSpaceUsed();
    const n = sim.stats.accepted - s0;
    await settle();
    if (gcCount !== gcBefore || h1 < h0) continue; // a GC ran inside the window: measure again
    expect(sim.failure).toBeNull();
    const r = { perStep: Math.max(0, h1 - h0 - overhead) / n, steps: n, time: sim.time };
    if (best === null || r.perStep < best.perStep) best = r;
    if (best.perStep < 1) break;
  }
  if (best === null) throw new Error(`no GC-free measurement window in ${ATTEMPTS} attempts`);
  return best;
}

// Every preset (free-vessel perturbed so that it moves), the moored ones with their catenary
// solves in the right-hand side and in every row.
// (A third entry: the time the window must end before, the end of the blend.)
const CASES: [string, unknown, number?][] = [
  ['free-vessel (perturbed)', { ...presetScenario('free-vessel'), initial: { roll_deg: 3, pitch_deg: 1, z_m: 0.1 } }],
  ...PRESETS.filter((p) => p.name !== 'free-vessel').map((p) => [p.name, presetScenario(p.name)] as [string, unknown]),
  // The presets again in the closed-form model (the default is bem).
  ['free-vessel (perturbed), closed-form', { ...presetScenario('free-vessel'), hydrodynamics: { model: 'closed-form' }, initial: { roll_deg: 3, pitch_deg: 1, z_m: 0.1 } }],
  ...PRESETS.filter((p) => p.name !== 'free-vessel').map((p) => [`${p.name}, closed-form`, { ...presetScenario(p.name), hydrodynamics: { model: 'closed-form' } }] as [string, unknown]),
  // A live sea change whose cross-fade (waves/blend.ts) lasts through the measurement, for both
  // hydrodynamics models (the blend's calls then see both wave-load classes).
  ...(['closed-form', 'bem'] as const).map((model): [string, unknown, number] => {
    const s = presetScenario('jonswap') as { sea: Record<string, unknown> };
    return [`jonswap, ${model}, during a sea cross-fade`, {
      // (Steps of at most 0.05 s, so that warm-up and window lie inside the 600 s blend.)
      ...s, hydrodynamics: { model }, sea: { ...s.sea, transition_s: 600 }, solver: { max_step_s: 0.05 },
      events: [{ t_s: 1, set: { 'sea.irregular.hs_m': 3, 'sea.irregular.tp_s': 10 } }],
    }, 601];
  }),
];

describe('zero allocation per step while moving', () => {
  for (const [name, scenario, before] of CASES) {
    it(`${name}: stepper, RHS and output rows allocate nothing`, async () => {
      const r = await bytesPerStep(scenario, 300);
      if (before !== undefined) expect(r.time).toBeLessThan(before);
      expect(r.steps).toBeGreaterThanOrEqual(200);
      // Any allocation per step is at least one 16-byte object; this allows a constant of a
      // few kB per window (JIT bookkeeping) and nothing that grows with the steps.
      expect(r.perStep, `${name}: ${r.perStep.toFixed(2)} bytes per step`).toBeLessThan(8);
    });
  }
});

// Two bodies of a multi-body database (WEC-Sim's RM3): the coupled radiation memory (a connection
// through the water) and the coupled added mass (issue 23).
describe('zero allocation per step with coupled bodies', () => {
  it('RM3 float and spar in a regular wave: stepper, RHS, coupling and output rows allocate nothing', async () => {
    quietJsfiveWarnings();
    const bytes = new Uint8Array(readFileSync(new URL('../reference/wecsim/rm3_hydrodynamics.nc', import.meta.url)));
    const set = readHydroSetWith({ readNetcdf4, readNetcdf3 }, [{ name: 'rm3_hydrodynamics.nc', bytes }]);
    if (!isMultiBody(set)) throw new Error('RM3 did not read as two bodies');
    const scenario = JSON.parse(readFileSync(new URL('../../examples/rm3/scenario.json', import.meta.url), 'utf8')) as Record<string, unknown>;
    const r = await bytesPerStep({ ...scenario, simulation: { duration_s: 1e5, output_interval_s: 0.2 } }, 300, { hydroSet: set });
    expect(r.steps).toBeGreaterThanOrEqual(200);
    expect(r.perStep, `RM3: ${r.perStep.toFixed(2)} bytes per step`).toBeLessThan(8);
  });
});

/**
 * The CLI's own CSV path, as `npm run simulate` drives it (main.ts): csvRunSteps with the rows as
 * ASCII bytes (CsvRowBytes, writeShortest) through a real file sink, the CLI's looks per yield,
 * each scenario in a fresh process of its own as a user's run is (no other scenario's type
 * feedback), measured from early in the run while the vessel moves (tests/helpers/cliAllocation.ts).
 */
const MOVING: readonly string[] = ['wave-mooring bem', 'wave-mooring closed-form', 'head-sea bem', 'beam-sea closed-form', 'jonswap bem', 'jonswap closed-form',
  // A long run's rows go to the CSV thread (cli/csvThread.ts): this thread pushes doubles.
  'wave-mooring bem thread', 'jonswap closed-form thread'];

function cliBytesPerStep(preset: string, model: string, how?: string): Promise<{ perStep: number; steps: number; time: number; speed: number; windows: string }> {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, ['--no-concurrent-recompilation', '--import', 'tsx', 'tests/helpers/cliAllocation.ts', preset, model, ...(how ? [how] : [])], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '', err = '';
    child.stdout.on('data', (d) => { out += String(d); });
    child.stderr.on('data', (d) => { err += String(d); });
    child.on('exit', (code) => (code === 0 ? resolve(JSON.parse(out)) : reject(new Error(`${preset} ${model}: exit ${code}: ${err}`))));
  });
}

describe("the CLI's CSV path allocates nothing per step while the vessel moves", () => {
  // Two processes at a time (each compiles on its main thread: --no-concurrent-recompilation).
  const results = new Map<string, ReturnType<typeof cliBytesPerStep>>();
  const started: (Promise<unknown> | undefined)[] = [];
  const measure = (c: string) => {
    if (!results.has(c)) {
      const i = MOVING.indexOf(c);
      const [preset, model, how] = c.split(' ');
      const after = (i >= 2 ? started[i - 2] : undefined) ?? Promise.resolve();
      const p = after.then(() => cliBytesPerStep(preset, model, how), () => cliBytesPerStep(preset, model, how));
      results.set(c, p);
      started[i] = p;
    }
    return results.get(c)!;
  };
  for (const c of MOVING) {
    it(`${c}: csvRunSteps with CSV bytes to a file, in a process of its own, early in the run`, async () => {
      // Start this one and the next, so that two run side by side.
      const next = MOVING[MOVING.indexOf(c) + 1];
      const mine = measure(c);
      if (next !== undefined) void measure(next).catch(() => undefined);
      const r = await mine;
      expect(r.steps).toBeGreaterThanOrEqual(500);
      expect(r.time, 'measured early in the run').toBeLessThan(3000);
      expect(r.speed, 'the vessel moves').toBeGreaterThan(1e-4);
      expect(r.perStep, `${c}: ${r.perStep.toFixed(2)} bytes per step (windows: ${r.windows})`).toBeLessThan(8);
    }, 60_000);
  }
});
