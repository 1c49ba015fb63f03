/**
 * No spurious drift (issue 11): first-order wave loads are defined in the earth-fixed seakeeping
 * frame and rotated into body axes, so their mean horizontal force is zero. The free barge in
 * `beam-sea` and in `jonswap` (and a beam-sea JONSWAP variant, where sway is not zero by symmetry)
 * keeps its mean horizontal speed over the last 100 s of a 600 s run below 0.02 m/s, with the
 * closed-form and with the BEM model. (The report's body-axis loads drifted 310 m in 300 s.)
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { findPreset } from '../../src/physics/scenario/presets.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { syntheticDatabase } from './synthetic.ts';

function merge(a: Record<string, unknown>, b: Record<string, unknown>): Record<string, unknown> {
  const out: Record<string, unknown> = JSON.parse(JSON.stringify(a));
  for (const [k, v] of Object.entries(b)) {
    out[k] = v && typeof v === 'object' && !Array.isArray(v) && out[k] && typeof out[k] === 'object' ? merge(out[k] as Record<string, unknown>, v as Record<string, unknown>) : v;
  }
  return out;
}

export function meanDriftSpeed(scenario: Record<string, unknown>, hydro: HydroDatabase | null): { vx: number; vy: number } {
  const s = merge(scenario, { simulation: { duration_s: 600, output_interval_s: 1 } });
  const prepared = prepareScenario(s, { hydro });
  if (!prepared.ok) throw new Error(JSON.stringify(prepared.issues));
  const sim = prepared.value.built.simulation;
  const xi = sim.channels.indexOf('x_m'), yi = sim.channels.indexOf('y_m');
  let x500 = NaN, y500 = NaN, x600 = NaN, y600 = NaN;
  sim.advance(600, (row) => {
    if (Math.abs(row[0] - 500) < 1e-6) { x500 = row[xi]; y500 = row[yi]; }
    if (Math.abs(row[0] - 600) < 1e-6) { x600 = row[xi]; y600 = row[yi]; }
  });
  if (sim.failure) throw new Error(sim.failure.message);
  return { vx: (x600 - x500) / 100, vy: (y600 - y500) / 100 };
}

const SCENARIOS: Record<string, Record<string, unknown>> = {
  'beam-sea': findPreset('beam-sea')!.scenario as Record<string, unknown>,
  jonswap: findPreset('jonswap')!.scenario as Record<string, unknown>,
  'jonswap, beam': merge(findPreset('jonswap')!.scenario as Record<string, unknown>, { sea: { direction_deg: 90 } }),
};

export function checkDrift(label: string, hydro: () => HydroDatabase | null, extra: Record<string, unknown>): void {
  for (const [name, scenario] of Object.entries(SCENARIOS)) {
    it(`${label}, ${name}: mean horizontal speed over 500-600 s below 0.02 m/s`, () => {
      const v = meanDriftSpeed(merge(scenario, extra), hydro());
      expect(Math.abs(v.vy)).toBeLessThan(0.02);
      expect(Math.abs(v.vx)).toBeLessThan(0.02);
    });
  }
}

describe('no spurious drift of the free barge', () => {
  checkDrift('closed form', () => null, { hydrodynamics: { model: 'closed-form' } });
  const db = syntheticDatabase();
  checkDrift('BEM (synthetic database)', () => db, {});
  checkDrift('BEM (built-in barge database)', () => null, { hydrodynamics: { model: 'bem' } });
});
