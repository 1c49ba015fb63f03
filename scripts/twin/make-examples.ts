/**
 * Makes the twin's shipped examples (examples/twin/*.csv, loaded from the page in one click and
 * used in docs/twin.md), each a run of the built-in barge with hidden values, recorded as a sensor
 * would: its own clock, uneven samples, noise, another sign and unit convention.
 *
 *   npx tsx scripts/twin/make-examples.ts           writes them
 *   npx tsx scripts/twin/make-examples.ts --check   compares them with what it makes now (exit 1 if they differ)
 *
 * The hidden values are in HIDDEN below and in docs/twin.md.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { jitteredTimes, runColumns, sensorCsv } from './synthetic.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';

/** The values the examples were made with (docs/twin.md writes them down). */
export const HIDDEN = {
  rollDecay: { 'initial.roll_deg': 12, 'damping.b44_N_m_s': 1.2e6, 'damping.b44_quadratic_N_m_s2': 2.5e7, 'vessel.r44_m': 3.3 },
  waveResponse: { 'vessel.kg_m': 2.65, 'damping.roll_damping_ratio': 0.04, 'damping.b44_quadratic_N_m_s2': 1.5e7 },
} as const;

function nested(flat: Readonly<Record<string, unknown>>, base: Record<string, unknown> = {}): Record<string, unknown> {
  const out = structuredClone(base);
  for (const [path, v] of Object.entries(flat)) {
    const parts = path.split('.');
    let node = out;
    for (const k of parts.slice(0, -1)) node = (node[k] ??= {}) as Record<string, unknown>;
    node[parts[parts.length - 1]] = v;
  }
  return out;
}

const DEG = Math.PI / 180;

function rollDecay(): string {
  const scenario = nested(HIDDEN.rollDecay, { simulation: { output_interval_s: 0.02 } });
  const run = runColumns(scenario, 91);
  return sensorCsv(run, {
    times: jitteredTimes(-3, 90, 0.1, 0.05, 11), clockOffset: 812.4, timeName: 'Time [s]', seed: 12,
    comments: [
      'Seakeep example: a roll decay of the built-in barge (42 x 8 x 4 m, 3 m draft), released at t = 812.4 s',
      'made by scripts/twin/make-examples.ts with hidden values (docs/twin.md); 10 Hz MRU with a jittered clock',
      'sensor convention: roll positive PORT down, sway positive to PORT, heave positive UP (all three flip to Seakeep\'s)',
    ],
    columns: [
      { name: 'Roll [rad]', source: 'roll_deg', factor: -DEG, noiseRms: 3e-4, decimals: 6 },
      { name: 'Sway [m]', source: 'y_m', factor: -1, noiseRms: 0.002, decimals: 4 },
      { name: 'Heave [mm]', source: 'z_m', factor: -1000, noiseRms: 1, decimals: 1 },
    ],
  });
}

/** Seconds the wave example's run goes before its record starts (the record is of a steady sea). */
const WAVE_LEAD_S = 120;

function waveResponse(): string {
  const base = presetScenario('wave-mooring')!;
  const scenario = nested(HIDDEN.waveResponse, {
    ...base, sea: { type: 'jonswap', direction_deg: 90, ramp_s: 20, irregular: { hs_m: 1.5, tp_s: 7.5, gamma: 3.3, components: 200, seed: 7 } },
    simulation: { output_interval_s: 0.05, start_from_equilibrium: true },
  });
  const run = runColumns(scenario, WAVE_LEAD_S + 601);
  return sensorCsv(run, {
    times: jitteredTimes(WAVE_LEAD_S, WAVE_LEAD_S + 600, 0.5, 0, 1), clockOffset: 3600 - WAVE_LEAD_S, timeName: 'time (s)', seed: 21, delimiter: ';',
    comments: [
      'Seakeep example: the built-in barge on its four-line spread (the wave-mooring preset), heading north, in a long-crested',
      'JONSWAP beam sea travelling towards east (sea.direction_deg = 90); made by scripts/twin/make-examples.ts with hidden',
      'values (docs/twin.md); wave probe at the barge\'s mean position; 2 Hz',
      'convention: elevation in cm, up; heave in m, UP (flips to Seakeep\'s); roll positive starboard down; sway positive east',
    ],
    columns: [
      { name: 'wave elevation (cm)', source: 'wave_elev_m', factor: 100, noiseRms: 0.5, decimals: 2 },
      { name: 'heave (m)', source: 'z_m', factor: -1, noiseRms: 0.003, decimals: 4 },
      { name: 'roll (deg)', source: 'roll_deg', factor: 1, noiseRms: 0.02, decimals: 3 },
      { name: 'sway (m)', source: 'y_m', factor: 1, noiseRms: 0.005, decimals: 4 },
    ],
  });
}

const files: [string, () => string][] = [
  ['examples/twin/roll-decay.csv', rollDecay],
  ['examples/twin/wave-response.csv', waveResponse],
];
let stale = 0;
for (const [path, make] of files) {
  const url = new URL(`../../${path}`, import.meta.url);
  const text = make();
  if (process.argv.includes('--check')) {
    let old = '';
    try { old = readFileSync(url, 'utf8'); } catch { /* missing */ }
    const same = old === text;
    if (!same) stale++;
    console.log(same ? `${path} is up to date` : `${path} differs from what the script makes now: run npx tsx scripts/twin/make-examples.ts`);
  } else {
    writeFileSync(url, text);
    console.log(`wrote ${path} (${text.length} bytes)`);
  }
}
process.exit(stale > 0 ? 1 : 0);
