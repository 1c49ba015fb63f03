/**
 * Fields of the closed-form model only (constant added mass factors, c3D, FK horizontal, radiation
 * frequency): with hydrodynamics.model = "bem" they change nothing, and a warning says so when one
 * is set away from its default; with "closed-form" they act and no such warning appears.
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/system/run.ts';

type Scenario = Record<string, unknown>;
const beam = (model: string, extra: { vessel?: Scenario; sea?: Scenario } = {}): Scenario => ({
  hydrodynamics: { model },
  vessel: { ...extra.vessel },
  sea: { type: 'regular', ramp_s: 0, direction_deg: 60, regular: { amplitude_m: 0.5, period_s: 7 }, ...extra.sea },
  simulation: { duration_s: 10 },
});
const EDITS: { path: string; extra: { vessel?: Scenario; sea?: Scenario } }[] = [
  { path: 'vessel.heave_added_mass_factor', extra: { vessel: { heave_added_mass_factor: 2 } } },
  { path: 'vessel.roll_added_inertia_fraction', extra: { vessel: { roll_added_inertia_fraction: 0.3 } } },
  { path: 'sea.loads.c3d', extra: { sea: { loads: { c3d: 1.5 } } } },
  { path: 'sea.loads.include_fk_horizontal', extra: { sea: { loads: { include_fk_horizontal: false } } } },
  { path: 'sea.loads.radiation_frequency', extra: { sea: { loads: { radiation_frequency: 'natural' } } } },
];

function rowsAndWarnings(s: Scenario): { rows: number[][]; warnings: { code: string; message: string }[] } {
  const p = prepareScenario(s);
  if (!p.ok) throw new Error(p.issues.map((i) => i.message).join('; '));
  const sim = p.value.built.simulation;
  const rows: number[][] = [];
  sim.advance(10, (r) => { rows.push(Array.from(r)); });
  if (sim.failure) throw new Error(sim.failure.message);
  return { rows, warnings: [...sim.warnings] };
}

describe('closed-form-only fields', () => {
  const bemBase = rowsAndWarnings(beam('bem'));
  const cfBase = rowsAndWarnings(beam('closed-form'));

  it('the defaults give no such warning in either model', () => {
    expect(bemBase.warnings.map((w) => w.code)).not.toContain('hydro.closed_form_only');
    expect(cfBase.warnings.map((w) => w.code)).not.toContain('hydro.closed_form_only');
  });

  for (const e of EDITS) {
    it(`${e.path}: no effect with "bem" and a warning naming it; acts with "closed-form" without the warning`, () => {
      const bem = rowsAndWarnings(beam('bem', e.extra));
      expect(bem.rows).toEqual(bemBase.rows);
      const w = bem.warnings.find((x) => x.code === 'hydro.closed_form_only');
      expect(w?.message).toContain(`${e.path} = `);
      expect(w?.message).toMatch(/closed-form model only, no effect with hydrodynamics\.model = "bem"/);
      const cf = rowsAndWarnings(beam('closed-form', e.extra));
      expect(cf.warnings.map((x) => x.code)).not.toContain('hydro.closed_form_only');
      expect(cf.rows).not.toEqual(cfBase.rows);
    });
  }
});
