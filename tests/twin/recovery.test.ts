/**
 * Recovery: records made with known (hidden) values, then resampled onto a jittered clock, offset
 * in time, noised and written in another sign and unit convention, are calibrated back within 2 %,
 * on both hydrodynamic models: a roll decay (linear and quadratic roll damping and the roll radius
 * of gyration) and a moored barge in a beam sea (KG and the roll damping ratio). The record goes
 * through the file parser and the --map syntax, as a user's would.
 */
import { describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { parseRecordText } from '../../src/physics/twin/record.ts';
import { parseMapArgument } from '../../src/physics/twin/channels.ts';
import { measuredSectionFrom } from '../../src/physics/twin/scenario.ts';
import { calibrate, type CalibrationResult } from '../../src/physics/twin/calibrate.ts';
import { jitteredTimes, runColumns, sensorCsv, type SensorRecord } from '../../scripts/twin/synthetic.ts';

const DEG = Math.PI / 180;

function measuredFrom(text: string, maps: string[]) {
  const rec = parseRecordText(text, 'sensor.csv');
  if (!rec.ok) throw new Error(rec.message);
  const map = maps.map((m) => { const e = parseMapArgument(m, rec.value.columns); if (!e.ok) throw new Error(e.message); return e.value; });
  return measuredSectionFrom('sensor.csv', rec.value.format, rec.value.columns.map((c) => c.name), rec.value.data, map);
}

function expectRecovered(r: CalibrationResult, truth: Record<string, number>, tol = 0.02): void {
  for (const [path, value] of Object.entries(truth)) {
    const fitted = r.parameters[path].value;
    expect(Math.abs(fitted / value - 1), `${path}: ${fitted} vs ${value}`).toBeLessThan(tol);
  }
}

describe.each(['closed-form', 'bem'] as const)('recovery, %s model', (model) => {
  it('roll decay: b44, b44_quadratic and r44 within 2 % from a 10 Hz jittered, offset, noisy record in rad, mm, port-positive', () => {
    const truth = { 'damping.b44_N_m_s': 1.5e6, 'damping.b44_quadratic_N_m_s2': 3e7, 'vessel.r44_m': 3.3 };
    const run = runColumns({ hydrodynamics: { model }, initial: { roll_deg: 15 }, vessel: { r44_m: 3.3 }, damping: { b44_N_m_s: 1.5e6, b44_quadratic_N_m_s2: 3e7 }, simulation: { output_interval_s: 0.02 } }, 61);
    const sensor: SensorRecord = {
      times: jitteredTimes(-2, 60, 0.1, 0.1, 4), clockOffset: 1234.5, timeName: 'Time [ms]', timeFactor: 1000, seed: 8, delimiter: '\t',
      columns: [
        { name: 'Roll [rad]', source: 'roll_deg', factor: -DEG, noiseRms: 2e-4, decimals: 6 },
        { name: 'Sway [cm]', source: 'y_m', factor: -100, noiseRms: 0.1, decimals: 2 },
        { name: 'Heave [mm]', source: 'z_m', factor: -1000, noiseRms: 0.5, decimals: 1 },
      ],
    };
    const measured = measuredFrom(sensorCsv(run, sensor), ['time=Time [ms]', 'roll=Roll [rad]:flip', 'sway=Sway [cm]:flip', 'heave=Heave [mm]:flip']);
    const r = calibrate({ hydrodynamics: { model }, measured }, Object.keys(truth).map((path) => ({ path })));
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    expect(r.value.kind).toBe('decay');
    expect(r.value.converged).toBe(true);
    expectRecovered(r.value, truth);
    expect(r.value.metrics.after.roll.rel_l2!).toBeLessThan(0.2 * r.value.metrics.before.roll.rel_l2!);
    for (const f of Object.values(r.value.parameters)) expect(f.identifiable).toBe(true);
    console.log(`decay ${model}: ${Object.entries(r.value.parameters).map(([p, f]) => `${p} ${(100 * (f.value / truth[p as keyof typeof truth] - 1)).toFixed(2)} %`).join(', ')}; ${r.value.runs} runs`);
  });

  it('moored barge in a beam sea: KG and the roll damping ratio within 2 % from a 2 Hz record with noise, eta in cm, heave up', () => {
    const truth = { 'vessel.kg_m': 2.65, 'damping.roll_damping_ratio': 0.04 };
    const base = presetScenario('wave-mooring')!;
    const lead = 100;
    const run = runColumns({
      ...base, hydrodynamics: { model }, vessel: { kg_m: 2.65 }, damping: { ...(base.damping as object), roll_damping_ratio: 0.04 },
      sea: { type: 'jonswap', direction_deg: 90, ramp_s: 20, irregular: { hs_m: 1.5, tp_s: 7.5, components: 150, seed: 11 } },
      simulation: { output_interval_s: 0.05, start_from_equilibrium: true },
    }, lead + 301);
    const sensor: SensorRecord = {
      times: jitteredTimes(lead, lead + 300, 0.5, 0, 1), clockOffset: 7200 - lead, timeName: 'time (s)', seed: 3, delimiter: ';',
      columns: [
        { name: 'eta (cm)', source: 'wave_elev_m', factor: 100, noiseRms: 0.5, decimals: 2 },
        { name: 'heave (m)', source: 'z_m', factor: -1, noiseRms: 0.003, decimals: 4 },
        { name: 'roll (deg)', source: 'roll_deg', factor: 1, noiseRms: 0.02, decimals: 3 },
        { name: 'sway (m)', source: 'y_m', factor: 1, noiseRms: 0.005, decimals: 4 },
      ],
    };
    const measured = measuredFrom(sensorCsv(run, sensor), ['time=time (s)', 'eta=eta (cm)', 'heave=heave (m):flip', 'roll=roll (deg)', 'sway=sway (m)']);
    const r = calibrate({ ...base, hydrodynamics: { model }, sea: { ...(base.sea as object), direction_deg: 90, ramp_s: 20 }, damping: { ...(base.damping as object), roll_damping_ratio: 0.08 }, measured },
      Object.keys(truth).map((path) => ({ path })));
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    expect(r.value.kind).toBe('waves');
    expect(Math.abs(r.value.time_offset_s)).toBeLessThan(0.5);
    expectRecovered(r.value, truth);
    expect(r.value.metrics.after.roll.rel_l2!).toBeLessThan(r.value.metrics.before.roll.rel_l2!);
    console.log(`waves ${model}: ${Object.entries(r.value.parameters).map(([p, f]) => `${p} ${(100 * (f.value / truth[p as keyof typeof truth] - 1)).toFixed(2)} %`).join(', ')}; offset ${r.value.time_offset_s.toFixed(3)} s; ${r.value.runs} runs`);
  }, 240_000);
});
