/**
 * Issue 25: a hull solved the way the page's Hull > Compute hydrodynamics solves it (the worker's
 * steps, src/worker/bem.ts: the scenario's hull at its floating position, hullSolvePlan with the
 * default settings, the scenario's 40 m of water, the NetCDF file the page hands to the run) runs
 * with the mean drift from its own Kochin functions: no hydro.drift_unavailable, and in regular
 * seas the mean drift of the run's own RAOs, beside the built-in barge's (Capytaine, deep water, a
 * finer mesh) where the water is deep for the wave (k h > 3).
 */
import { describe, expect, it } from 'vitest';
import { validate } from '../../src/physics/scenario/sections.ts';
import { environmentOf, particularsOf } from '../../src/physics/scenario/build.ts';
import { hullSolvePlan, DEFAULT_SOLVE_SETTINGS } from '../../src/physics/bem/hullSolve.ts';
import { netcdfExport, solveHydrodynamics } from '../../src/physics/bem/dataset.ts';
import { readHydroDatabase } from '../../src/physics/hydro/readers/index.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { FramedWaveLayer } from '../../src/physics/waves/framedLayer.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';

const AMP = 0.1;

function meanDrift(periodS: number, directionDeg: number, hydro: HydroDatabase | null, depth = 40): { drift: Float64Array; warnings: string[] } {
  const p = prepareScenario({
    sea: { type: 'regular', direction_deg: directionDeg, ramp_s: 0, regular: { amplitude_m: AMP, period_s: periodS } },
    environment: { water_depth_m: depth },
    hydrodynamics: { model: 'bem', drift: 'mean' },
  }, { hydro, equilibrium: false });
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const wave = p.value.built.simulation.model.forceModels.find((f): f is FramedWaveLayer => f instanceof FramedWaveLayer)!;
  const out = new Float64Array(3);
  wave.meanDriftAt(0, out);
  for (let d = 0; d < 3; d++) out[d] /= AMP * AMP;
  return { drift: out, warnings: p.value.built.simulation.warnings.map((w) => w.code) };
}

describe('the drift of a hull solved as the page solves it', () => {
  it('the default box in 40 m of water: drift from its own file, down-wave, beside the built-in barge', async () => {
    const v = validate({});
    if (!v.ok) throw new Error('scenario');
    const env = environmentOf(v.scenario.values);
    expect(env.waterDepth).toBe(40);
    const p = particularsOf(v.scenario.values, env);
    if (!p.ok || !p.value.hull) throw new Error('particulars');
    const plan = hullSolvePlan(p.value.hull, env, DEFAULT_SOLVE_SETTINGS);
    const steps = solveHydrodynamics(plan.request);
    let r = steps.next();
    while (!r.done) r = steps.next();
    expect(r.value.drift).not.toBeNull();
    const db = await readHydroDatabase([{ name: 'box-medium-seakeep-bem.nc', bytes: netcdfExport(r.value) }]);
    expect(db.meanDrift?.kind).toBe('form');
    const lines: string[] = [];
    // On the solve's heading grid (every 30 deg; between its headings the drift, like the
    // excitation, is interpolated linearly in heading).
    for (const [T, dir] of [[4.5, 90], [6, 90], [10, 90], [4.5, 180], [4.5, 120], [4.5, 150]] as const) {
      const mine = meanDrift(T, dir, db);
      expect(mine.warnings).not.toContain('hydro.drift_unavailable');
      const builtin = meanDrift(T, dir, null, 10000);
      const b = (dir * Math.PI) / 180;
      // Down-wave: the force along the waves' direction of travel is positive.
      expect(mine.drift[0] * Math.cos(b) + mine.drift[1] * Math.sin(b), `T ${T} s, ${dir} deg`).toBeGreaterThan(0);
      const rel = [0, 1].map((d) => (Math.abs(builtin.drift[d]) > 1e-3 * Math.hypot(builtin.drift[0], builtin.drift[1]) ? mine.drift[d] / builtin.drift[d] - 1 : 0));
      for (const r of rel) expect(Math.abs(r), `T ${T} s, ${dir} deg: page solve [${Array.from(mine.drift)}] against the built-in [${Array.from(builtin.drift)}]`).toBeLessThan(0.25);
      lines.push(`T ${T} s, ${dir} deg: page solve / built-in - 1: surge ${(100 * rel[0]).toFixed(1)} %, sway ${(100 * rel[1]).toFixed(1)} %, yaw moment ${mine.drift[2].toExponential(3)} vs ${builtin.drift[2].toExponential(3)} N m/m^2`);
    }
    console.log(lines.join('\n'));
  }, 300_000);
});
