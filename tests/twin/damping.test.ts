/**
 * The quadratic heave, roll and pitch damping fields in both hydrodynamic models: zero changes
 * nothing (bit for bit), a positive value damps its own DOF more at larger amplitude, and the
 * extinction curve of a simulated roll decay gives the quadratic coefficient back.
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario, runToCsv } from '../../src/physics/system/run.ts';
import { runColumns } from '../../scripts/twin/synthetic.ts';
import { analyseRecordDecay } from '../../src/physics/twin/decay.ts';

function csv(scenario: Record<string, unknown>): string {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  let out = '';
  runToCsv(p.value, 'x', (c) => { out += c; }, 20);
  return out.split('\n').filter((l) => !l.startsWith('#')).join('\n');
}

/** The largest |value| over 15-25 s against the start's: what is left of a decay. */
function leftOver(scenario: Record<string, unknown>, column: string): number {
  const r = runColumns(scenario, 25);
  const y = r.columns.get(column)!, t = r.columns.get('t_s')!;
  let late = 0;
  for (let i = 0; i < t.length; i++) if (t[i] >= 15) late = Math.max(late, Math.abs(y[i]));
  return late / Math.abs(y[0]);
}

describe.each(['closed-form', 'bem'] as const)('quadratic damping, %s', (model) => {
  it('zero is the field left out, bit for bit', () => {
    const base = { hydrodynamics: { model }, initial: { roll_deg: 8, z_m: 0.2, pitch_deg: 1 } };
    expect(csv({ ...base, damping: { b33_quadratic_N_s2_m2: 0, b44_quadratic_N_m_s2: 0, b55_quadratic_N_m_s2: 0 } })).toBe(csv(base));
  });

  it.each([
    ['heave', 'z_m', { initial: { z_m: 0.4 } }, { b33_quadratic_N_s2_m2: 2e6 }],
    ['roll', 'roll_deg', { initial: { roll_deg: 10 } }, { b44_quadratic_N_m_s2: 5e7 }],
    ['pitch', 'pitch_deg', { initial: { pitch_deg: 2 } }, { b55_quadratic_N_m_s2: 5e10 }],
  ])('%s: a decay loses more of its amplitude with the quadratic term', (_dof, column, init, damping) => {
    const base = { hydrodynamics: { model }, ...init, simulation: { output_interval_s: 0.05 } };
    expect(leftOver({ ...base, damping }, column)).toBeLessThan(0.9 * leftOver(base, column));
  });
});

describe('the extinction curve of a simulated roll decay', () => {
  it('gives the quadratic roll damping back (closed-form: constant added inertia), within 3 %', () => {
    const B2 = 2e7;
    const run = runColumns({ hydrodynamics: { model: 'closed-form' }, initial: { roll_deg: 15 }, damping: { b44_N_m_s: 5e5, b44_quadratic_N_m_s2: B2 }, simulation: { output_interval_s: 0.02 } }, 80);
    const p = prepareScenario({ hydrodynamics: { model: 'closed-form' } });
    if (!p.ok) throw new Error('invalid');
    const I = p.value.built.simulation.model.M[21];
    const d = analyseRecordDecay(run.columns.get('t_s')!, run.columns.get('roll_deg')!);
    const beta = d.beta_per_unit! * 180 / Math.PI;
    console.log('extinction B2 / set', beta * I / B2);
    expect(Math.abs(beta * I / B2 - 1)).toBeLessThan(0.03);
  });
});
