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
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { readHydroDatabaseWith } from '../../src/physics/hydro/readers/index.ts';
import { readNetcdf4 } from '../../src/physics/hydro/readers/hdf5.ts';
import { readNetcdf3 } from '../../src/physics/hydro/readers/netcdf3.ts';
import { importedBuiltinCopy } from '../helpers/importedCopy.ts';
import { quietJsfiveWarnings } from '../helpers/quietJsfive.ts';

quietJsfiveWarnings();

function merge(a: Record<string, unknown>, b: Record<string, unknown>): Record<string, unknown> {
  const out: Record<string, unknown> = JSON.parse(JSON.stringify(a));
  for (const [k, v] of Object.entries(b)) {
    out[k] = v && typeof v === 'object' && !Array.isArray(v) && out[k] && typeof out[k] === 'object' ? merge(out[k] as Record<string, unknown>, v as Record<string, unknown>) : v;
  }
  return out;
}

export function meanDriftSpeed(scenario: Record<string, unknown>, hydro: HydroDatabase | null): { vx: number; vy: number } {
  // The first-order model alone: the wave drift model (issue 25) is what pushes a barge for real.
  const s = merge(merge({ hydrodynamics: { drift: 'off' } }, scenario), { simulation: { duration_s: 600, output_interval_s: 1 } });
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

/**
 * Imported bodies restore consistently (issue 25 item 1): the file's stiffness as J^T C eta, so
 * the heave restoring stays vertical as the body rolls. With Fossen's body-frame C eta (main
 * before issue 25, where restoring.model was ignored for imported files) the Capytaine test file
 * drifted 0.40 m/s in beam seas and the imported copy of the built-in database 0.21 m/s, like the
 * built-in database with restoring.model = "linear".
 */
describe('no spurious drift of imported bodies (restoring J^T C eta)', () => {
  const ncFile = () => readHydroDatabaseWith({ readNetcdf4, readNetcdf3 }, [{ name: 'barge_T3.nc', bytes: new Uint8Array(readFileSync(fileURLToPath(new URL('../reference/bem/barge_T3.nc', import.meta.url)))) }]);
  const beam = findPreset('beam-sea')!.scenario as Record<string, unknown>;
  it('the Capytaine test file in a beam sea (towards west, a heading it covers): below 0.02 m/s', () => {
    const v = meanDriftSpeed(merge(beam, { sea: { direction_deg: 270 } }), ncFile());
    expect(Math.abs(v.vx)).toBeLessThan(0.02);
    expect(Math.abs(v.vy)).toBeLessThan(0.02);
  });
  it('an imported copy of the built-in database (its own stiffness and M_RB) drifts as the built-in does', () => {
    const v = meanDriftSpeed(beam, importedBuiltinCopy(3));
    const builtin = meanDriftSpeed(beam, null);
    expect(Math.abs(v.vy)).toBeLessThan(0.02);
    expect(Math.abs(v.vy - builtin.vy)).toBeLessThan(1e-3);
  });
  it('restoring.model is honoured for an imported stiffness: "linear" is Fossen\'s body-frame C eta (and drifts), the default "wall-sided" is applied as "linear-consistent" and said so', () => {
    const linear = meanDriftSpeed(merge(beam, { restoring: { model: 'linear' } }), importedBuiltinCopy(3));
    expect(Math.abs(linear.vy)).toBeGreaterThan(0.1);
    const p = prepareScenario(beam, { hydro: importedBuiltinCopy(3) });
    if (!p.ok) throw new Error('scenario');
    expect(p.value.built.simulation.warnings.map((w) => w.code)).toContain('hydro.restoring_linear');
    const q = prepareScenario(merge(beam, { restoring: { model: 'linear-consistent' } }), { hydro: importedBuiltinCopy(3) });
    if (!q.ok) throw new Error('scenario');
    expect(q.value.built.simulation.warnings.map((w) => w.code)).not.toContain('hydro.restoring_linear');
  });
});
