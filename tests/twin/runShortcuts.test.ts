/**
 * The twin's two shortcuts change no bit of what a calibration sees:
 *  - rows without the force models' channels (Simulation.rowForceChannels = false, the twin's
 *    runs when only motions are compared) carry the same motion columns, on every preset and
 *    both hydrodynamic models, and in the measured sea of the wave example;
 *  - the calibration's start point is the first run's (no run of its own): its residual equals a
 *    run at the start values for the fit's duration, derived fields set to their derived values
 *    (KG, r44), for a decay and a wave record.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { PRESETS, presetScenario } from '../../src/physics/scenario/presets.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { MOTION_CHANNELS } from '../../src/physics/system/simulation.ts';
import { parseRecordText } from '../../src/physics/twin/record.ts';
import { parseMapArgument } from '../../src/physics/twin/channels.ts';
import { measuredSectionFrom } from '../../src/physics/twin/scenario.ts';
import { fitDuration, prepareTwin, runTwin, evaluationResidual, compareRun } from '../../src/physics/twin/twin.ts';
import { evaluatePoint, resolveFits } from '../../src/physics/twin/calibrate.ts';
import { withSlowState } from '../../src/physics/twin/slowState.ts';

function motionRows(scenario: Record<string, unknown>, duration: number, forceChannels: boolean): Float64Array {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const sim = p.value.built.simulation;
  sim.rowForceChannels = forceChannels;
  const out: number[] = [];
  sim.advance(duration, (row) => { for (let j = 0; j < MOTION_CHANNELS.length; j++) out.push(row[j]); });
  expect(sim.failure).toBeNull();
  return Float64Array.from(out);
}

function sameBits(a: Float64Array, b: Float64Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}

function measured(file: string, maps: string[]) {
  const rec = parseRecordText(readFileSync(file, 'utf8'), file);
  if (!rec.ok) throw new Error(rec.message);
  const map = maps.map((m) => { const e = parseMapArgument(m, rec.value.columns); if (!e.ok) throw new Error(e.message); return e.value; });
  return measuredSectionFrom(file, rec.value.format, rec.value.columns.map((c) => c.name), rec.value.data, map);
}

const WAVE = () => {
  const base = presetScenario('wave-mooring')!;
  return {
    ...base, sea: { ...(base.sea as object), direction_deg: 90 },
    measured: measured('examples/twin/wave-response.csv', ['time=time (s)', 'eta=wave elevation (cm)', 'heave=heave (m):flip', 'roll=roll (deg)', 'sway=sway (m)']),
  };
};
const DECAY = () => ({
  ...presetScenario('free-roll')!,
  measured: measured('examples/twin/roll-decay.csv', ['time=Time [s]', 'roll=Roll [rad]:flip', 'sway=Sway [m]:flip', 'heave=Heave [mm]:flip']),
});

describe('rows without the force channels', () => {
  it.each(PRESETS.flatMap((p) => (['closed-form', 'bem'] as const).map((model) => [p.name, model] as const)))('%s, %s: the same motion bits', (name, model) => {
    const s = { ...presetScenario(name)!, hydrodynamics: { model } };
    const on = motionRows(s, 12, true), off = motionRows(s, 12, false);
    expect(on.length).toBeGreaterThan(12 * MOTION_CHANNELS.length);
    expect(sameBits(on, off)).toBe(true);
  }, 60_000);

  it('the wave example in its measured sea (the twin\'s run): the same motion bits, both models', () => {
    for (const model of ['closed-form', 'bem'] as const) {
      const setup = prepareTwin({ ...WAVE(), hydrodynamics: { model } });
      if (!setup.ok) throw new Error(JSON.stringify(setup.issues));
      const s = { ...setup.value.runScenario, simulation: { ...(setup.value.runScenario.simulation as object), output_interval_s: setup.value.outputInterval } };
      const on = motionRows(s, 120, true), off = motionRows(s, 120, false);
      expect(sameBits(on, off)).toBe(true);
    }
  }, 120_000);
});

describe('the start point is the first run', () => {
  it.each([
    ['decay example, r44 derived', DECAY, ['damping.b44_N_m_s', 'damping.b44_quadratic_N_m_s2', 'vessel.r44_m']],
    ['wave example, KG derived', WAVE, ['vessel.kg_m', 'damping.roll_damping_ratio', 'damping.b44_quadratic_N_m_s2']],
  ] as const)('%s: the first run\'s residual is a run at the start values for the fit\'s duration, bit for bit', (_name, scenario, paths) => {
    // As the calibration does: a wave record's slow state first (the wave example maps sway).
    const slow = withSlowState(scenario());
    if (!slow.ok) throw new Error(JSON.stringify(slow.issues));
    const sc = slow.value.scenario as Record<string, unknown>;
    const setup = prepareTwin(sc);
    if (!setup.ok) throw new Error(JSON.stringify(setup.issues));
    const su = setup.value;
    const first = runTwin(su);
    if (!first.ok) throw new Error('first run');
    const before = compareRun(su, first.value);
    const rf = resolveFits(su, first.value, paths.map((path) => ({ path })));
    if (!rf.ok) throw new Error(JSON.stringify(rf.issues));
    const duration = fitDuration(su, before.time_offset_s, first.value.dt);
    const reused = evaluationResidual(su, first.value, before.time_offset_s)!;
    const own = evaluatePoint(su, { scenario: sc, paths: rf.value.paths, offset: before.time_offset_s, duration }, rf.value.x0)!;
    expect(reused.length).toBeGreaterThan(100);
    expect(sameBits(reused, own)).toBe(true);
  }, 120_000);
});
