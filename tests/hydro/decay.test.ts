/**
 * Free decay with radiation memory: the fitted state-space against direct convolution of the
 * cosine-transform kernel of the same database (issue 11): within 1 % in amplitude over 60 s.
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/system/run.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { syntheticDatabase } from './synthetic.ts';
import { builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';

export function decayRecord(db: HydroDatabase, radiation: 'state-space' | 'convolution', initial: Record<string, number>, column: string, duration = 60): { t: number[]; y: number[]; steps: number } {
  const prepared = prepareScenario({
    hydrodynamics: { model: 'bem', radiation },
    initial,
    restoring: { model: 'linear-consistent' },
    damping: { cd_linear_m_s: 0, b44_N_m_s: 0, b55_N_m_s: 0, b66_N_m_s: 0 },
    simulation: { duration_s: duration, output_interval_s: 0.1 },
    solver: { rtol: 1e-8, atol_m: 1e-9, atol_rad: 1e-10, max_step_s: 0.05 },
  }, { hydro: db });
  if (!prepared.ok) throw new Error(JSON.stringify(prepared.issues));
  const sim = prepared.value.built.simulation;
  const c = sim.channels.indexOf(column);
  const t: number[] = [], y: number[] = [];
  sim.advance(duration, (row) => { t.push(row[0]); y.push(row[c]); });
  if (sim.failure) throw new Error(sim.failure.message);
  return { t, y, steps: sim.stats.accepted };
}

const db = syntheticDatabase();
const CASES = [
  { dof: 'heave', initial: { z_m: 0.5 }, column: 'z_m' },
  { dof: 'roll', initial: { roll_deg: 5 }, column: 'roll_deg' },
  { dof: 'pitch', initial: { pitch_deg: 1 }, column: 'pitch_deg' },
] as const;

describe('free decay: state-space memory against direct convolution (synthetic database)', () => {
  for (const c of CASES) {
    it(`${c.dof}: the records agree within 1 % of the initial amplitude over 60 s`, () => {
      const ss = decayRecord(db, 'state-space', c.initial, c.column);
      const cv = decayRecord(db, 'convolution', c.initial, c.column);
      const a0 = Math.abs(ss.y[0]);
      expect(a0).toBeGreaterThan(0);
      let worst = 0;
      for (let k = 0; k < ss.y.length; k++) worst = Math.max(worst, Math.abs(ss.y[k] - cv.y[k]));
      expect(worst / a0).toBeLessThan(0.01);
      // The memory damps (potential roll damping is small, so only "less" is asserted).
      const late = Math.max(...ss.y.slice(-100).map(Math.abs));
      expect(late).toBeLessThan(0.99 * a0);
    });
  }
});

describe('free decay: state-space memory against direct convolution (built-in barge database, T = 3 m)', () => {
  const builtin = builtinBargeDatabase(3.0);
  for (const c of CASES) {
    it(`${c.dof}: the records agree within 1 % of the initial amplitude over 60 s`, () => {
      const ss = decayRecord(builtin, 'state-space', c.initial, c.column);
      const cv = decayRecord(builtin, 'convolution', c.initial, c.column);
      const a0 = Math.abs(ss.y[0]);
      let worst = 0;
      for (let k = 0; k < ss.y.length; k++) worst = Math.max(worst, Math.abs(ss.y[k] - cv.y[k]));
      expect(worst / a0).toBeLessThan(0.01);
    });
  }
});
