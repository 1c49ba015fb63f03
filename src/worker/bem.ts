/**
 * The worker side of Hull > Compute hydrodynamics: the scenario's hull at its floating position,
 * solved by Seakeep's BEM solver (physics/bem/hullSolve.ts), written as the Capytaine-layout NetCDF
 * file the page then hands to every worker as an uploaded database ('hydro'). The page runs it in a
 * worker instance of its own and cancels by terminating that worker, so the solve is one
 * synchronous piece that posts a 'bem-progress' after each frequency. The solver code is imported
 * only when a solve is asked for.
 */
import { checkScenarioValue } from '../physics/scenario/limits.ts';
import { validate } from '../physics/scenario/sections.ts';
import { environmentOf, particularsOf } from '../physics/scenario/build.ts';
import type { HostEnv } from './host.ts';
import type { ToWorker } from './protocol.ts';

export type BemSolveMessage = Extract<ToWorker, { type: 'bem-solve' }>;

/** The file name of a solved database: the hull, the resolution, and Seakeep. */
export function solvedFileName(hullId: string, resolution: string): string {
  return `${hullId}-${resolution}-seakeep-bem.nc`;
}

export async function runBemSolve(env: HostEnv, msg: BemSolveMessage): Promise<void> {
  const { id } = msg;
  const fail = (message: string) => env.post({ type: 'bem-error', id, message });
  const structure = checkScenarioValue(msg.scenario);
  if (structure) { fail(`${structure.path}: ${structure.message}`); return; }
  const v = validate(msg.scenario);
  if (!v.ok) { fail(`the scenario is invalid: ${v.issues.map((i) => `${i.path}: ${i.message}`).join('; ')}`); return; }
  const environment = environmentOf(v.scenario.values);
  const p = particularsOf(v.scenario.values, environment);
  if (!p.ok) { fail(p.issues.map((i) => `${i.path}: ${i.message}`).join('; ')); return; }
  const floated = p.value.hull;
  if (!floated) { fail('the scenario\'s particulars have no hull mesh'); return; }
  const [{ hullSolvePlan }, { solveHydrodynamics, netcdfExport }] = await Promise.all([
    import('../physics/bem/hullSolve.ts'), import('../physics/bem/dataset.ts'),
  ]);
  const t0 = env.now();
  try {
    const plan = hullSolvePlan(floated, environment, msg.settings);
    env.post({ type: 'bem-progress', id, done: 0, total: plan.request.omega.length + 1, seconds: 0, stage: 'Green function table and influence matrices' });
    const steps = solveHydrodynamics(plan.request, () => env.now());
    let ds;
    for (;;) {
      const s = steps.next();
      if (s.done) { ds = s.value; break; }
      env.post({ type: 'bem-progress', id, done: s.value.done, total: s.value.total, seconds: (env.now() - t0) / 1000, stage: `omega ${Number.isFinite(s.value.omega) ? s.value.omega.toFixed(2) : 'infinity'} rad/s` });
    }
    const bytes = netcdfExport(ds, { source: `Seakeep page: Hull > Compute hydrodynamics, ${floated.hull.label}, ${msg.settings.resolution}${msg.settings.lid ? ', lid' : ''}` });
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
    env.post({
      type: 'bem-result', id, name: solvedFileName(floated.hull.id, msg.settings.resolution), bytes: buffer,
      panels: ds.panelsHull, lidPanels: ds.panelsLid, frequencies: ds.omega.length, headings: ds.waveDirection.length,
      seconds: (env.now() - t0) / 1000, warnings: ds.warnings.map((w) => w.message),
    }, [buffer]);
  } catch (e) {
    fail(e instanceof Error ? e.message : String(e));
  }
}
