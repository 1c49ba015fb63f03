/**
 * The built-in barge database as an imported file would carry it: its own A, B, A_inf and
 * excitation, plus the hydrostatic stiffness and rigid-body mass matrix of the default loading
 * (the scenario's box at the draft), so that a run takes mass and restoring from the "file"
 * (build.ts's imported path) and not from the loading model. For tests and measurements of the
 * imported path on the very data of the built-in path.
 */
import { builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';

/** A copy of the built-in database at `draft_m` with the default scenario's stiffness and M_RB (about CO). */
export function importedBuiltinCopy(draft_m: number, scenario: Record<string, unknown> = {}): HydroDatabase {
  const db = builtinBargeDatabase(draft_m);
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const model = p.value.built.simulation.model;
  const C = new Float64Array(36);
  C[14] = model.restoring.G33; C[21] = model.restoring.G44; C[28] = model.restoring.G55;
  return {
    ...db, name: `imported copy of ${db.name}`, radiationFitPlan: null, artefactsDocumented: db.artefactsDocumented,
    hydrostaticStiffness: C, inertiaMatrix: Float64Array.from(model.M_RB), warnings: [],
  };
}
