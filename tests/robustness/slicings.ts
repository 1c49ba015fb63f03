/**
 * Random slicings of the presets, shared by tests/robustness/slicing.test.ts (a few cases) and
 * `npm run fuzz` (many): the browser advances in slices that follow the wall clock, the CLI in one
 * call, and the rows must be bit-identical whatever the slices.
 */
import fc from 'fast-check';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { PRESETS, presetScenario } from '../../src/physics/scenario/presets.ts';
import type { Simulation } from '../../src/physics/system/simulation.ts';
import { SimHost } from '../../src/worker/host.ts';

export const SLICING_DURATION = 8;

export function simulationOf(scenario: unknown): Simulation {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  return p.value.built.simulation;
}

const bits = new Uint32Array(2);
const bitsView = new Float64Array(bits.buffer);
/** A row as exact bit patterns (hex of every double), so -0/+0 and NaN payloads count too. */
export function rowBits(r: ArrayLike<number>): string {
  let s = '';
  for (let i = 0; i < r.length; i++) { bitsView[0] = r[i]; s += bits[0].toString(16) + ':' + bits[1].toString(16) + ','; }
  return s;
}

/** The rows of advancing through the given slice ends, as bit strings. */
export function rowsOf(sim: Simulation, ends: readonly number[]): string[] {
  const rows: string[] = [];
  const onRow = (r: Float64Array) => { rows.push(rowBits(r)); };
  for (const t of ends) sim.advance(t, onRow);
  return rows;
}

/** Slice ends from random positive slice lengths (some tiny, some past the end, some repeated). */
export function slicingArb(duration = SLICING_DURATION): fc.Arbitrary<number[]> {
  return fc.array(
    fc.oneof(fc.double({ min: 1e-4, max: 0.05, noNaN: true }), fc.double({ min: 0.05, max: 3, noNaN: true }), fc.constant(0)),
    { minLength: 1, maxLength: 60 },
  ).map((lengths) => {
    const ends: number[] = [];
    let t = 0;
    for (const dt of lengths) { t = Math.min(duration, t + dt); ends.push(t); }
    ends.push(duration);
    return ends;
  });
}

/**
 * A moored run in which a line parts (an afterStep change and an integrator restart inside the
 * sliced run): the rows of the parting step must come from that step's dense output either way.
 */
export const PARTING = {
  name: 'wave-mooring, a line parts',
  scenario: { ...presetScenario('wave-mooring'), sea: { type: 'regular', direction_deg: 0, ramp_s: 2, regular: { amplitude_m: 1, period_s: 11 } }, mooring: { enabled: true, breaking_load_kN: 110 } },
};

/** The quay preset with weak breast lines: a hawser parts (a connection's afterStep change and restart). */
export const HAWSER_PARTING = {
  name: 'quay-barge, a breast line parts',
  scenario: (() => {
    const s = presetScenario('quay-barge') as Record<string, unknown>;
    const connections = (s.connections as Record<string, unknown>[]).map((c) => (String(c.name).includes('breast') ? { ...c, breaking_load_kN: 45 } : c));
    return { ...s, connections, sea: { type: 'regular', direction_deg: 270, ramp_s: 1, regular: { amplitude_m: 0.5, period_s: 5 } } };
  })(),
};

/** Forced oscillation: the barge on prescribed heave and pitch, the rest held, on dynamic lines. */
export const PRESCRIBED = {
  name: 'wave-mooring-dynamic on prescribed heave and pitch',
  scenario: { ...presetScenario('wave-mooring-dynamic'), motion: { prescribed: { heave: { amplitude: 0.5, period_s: 6 }, pitch: { amplitude: 1, period_s: 6, phase_deg: 90 } }, hold_others: true } },
};

/** Every preset, and the parting and prescribed-motion cases. */
export const SLICING_CASES: readonly { name: string; scenario: unknown }[] = [
  ...PRESETS.map((p) => ({ name: p.name, scenario: presetScenario(p.name) })), PARTING, HAWSER_PARTING, PRESCRIBED,
];

/** The worker's pattern: SimHost ticks of `tickMs` on a fake clock at `speed`, rows as posted. */
export function hostRowsOf(scenario: unknown, speed: number, tickMs: number, duration = SLICING_DURATION): string[] {
  let now = 0;
  let timer: (() => void) | null = null;
  const rows: string[] = [];
  const host = new SimHost({
    post: (m) => {
      if (m.type !== 'rows') return;
      for (let i = 0; i < m.count; i++) rows.push(rowBits(m.data.subarray(i * m.columns, (i + 1) * m.columns)));
    },
    now: () => now,
    setTimer: (cb) => { timer = cb; return 1; },
    clearTimer: () => { timer = null; },
  });
  host.handle({ type: 'load', epoch: 1, scenario });
  host.handle({ type: 'play', epoch: 1, from: 0, speed });
  const endMs = (duration / speed) * 1000;
  while (now < endMs) {
    now += tickMs;
    const cb = timer as (() => void) | null;
    timer = null;
    if (cb) cb(); else host.tick();
  }
  return rows;
}

/** A random slicing case: which preset, slice ends for Simulation.advance, and a worker pattern. */
export const slicingCaseArb = fc.record({
  which: fc.nat({ max: SLICING_CASES.length - 1 }),
  ends: slicingArb(),
  speed: fc.oneof(fc.double({ min: 0.5, max: 5, noNaN: true }), fc.double({ min: 5, max: 200, noNaN: true })),
  tickMs: fc.double({ min: 1, max: 50, noNaN: true }),
});
export type SlicingCase = { which: number; ends: number[]; speed: number; tickMs: number };

const wholeCache = new Map<number, string[]>();
/** The rows of one advance to the end (cached per case). */
export function wholeRows(which: number): string[] {
  let rows = wholeCache.get(which);
  if (!rows) { rows = rowsOf(simulationOf(SLICING_CASES[which].scenario), [SLICING_DURATION]); wholeCache.set(which, rows); }
  return rows;
}

/** The property: null when the sliced rows and the worker's rows equal one advance's bit for bit. */
export function checkSlicing(c: SlicingCase): string | null {
  const name = SLICING_CASES[c.which].name, scenario = SLICING_CASES[c.which].scenario;
  const whole = wholeRows(c.which);
  const sliced = rowsOf(simulationOf(scenario), c.ends);
  if (sliced.length !== whole.length) return `${name}: ${sliced.length} rows sliced, ${whole.length} in one advance`;
  const bad = sliced.findIndex((r, i) => r !== whole[i]);
  if (bad >= 0) return `${name}: sliced row ${bad} differs from one advance's`;
  const posted = hostRowsOf(scenario, c.speed, c.tickMs);
  if (posted.length < whole.length) return `${name}: the worker posted only ${posted.length} rows of ${whole.length}`;
  // The worker integrates a little ahead of its playhead: compare its rows up to the end.
  for (let i = 0; i < whole.length; i++) if (posted[i] !== whole[i]) return `${name}: the worker's row ${i} (speed ${c.speed}, ticks of ${c.tickMs} ms) differs from one advance's`;
  return null;
}
