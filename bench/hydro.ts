/**
 * Bench of the BEM path (issue 11), separate from bench/run.ts: `npm run bench:hydro`.
 * Prints figures; asserts nothing. Timings on a shared machine are lower bounds.
 *  - load-and-fit time of the database (goal < 200 ms in Node),
 *  - RHS cost with the 6-DOF state-space radiation memory relative to the closed-form RHS (goal <= 2x),
 *  - wave-mooring with the database, real-time factor (goal >= 5,000x).
 * The database: the built-in barge's when src/physics/hydro/builtin.ts exists, else the synthetic
 * test database (tests/hydro/synthetic.ts), which is said in the output.
 */
import { prepareScenario, runCsv, type Prepared } from '../src/physics/system/run.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';
import { fitRadiation } from '../src/physics/hydro/radiationFit.ts';
import type { HydroDatabase } from '../src/physics/hydro/database.ts';
import { syntheticDatabase } from '../tests/hydro/synthetic.ts';
import { fmt, medianMs, table, wall } from './harness.ts';

async function database(): Promise<{ db: HydroDatabase; which: string; loadMs: number }> {
  try {
    const mod = await import('../src/physics/hydro/builtin.ts' as string) as { builtinBargeDatabase: (draft: number) => HydroDatabase };
    const r = wall(() => mod.builtinBargeDatabase(3.0));
    return { db: r.value, which: 'built-in barge, T = 3.0 m', loadMs: r.ms };
  } catch {
    const r = wall(() => syntheticDatabase());
    return { db: r.value, which: 'SYNTHETIC test database (no built-in yet)', loadMs: r.ms };
  }
}

function prepare(preset: string, overrides: Record<string, Record<string, unknown>>, hydro: HydroDatabase | null): Prepared {
  const s = presetScenario(preset) as Record<string, Record<string, unknown>> | undefined;
  if (!s) throw new Error(`no preset ${preset}`);
  // Section by section over the preset's own (a whole-section override dropped wave-mooring's
  // start_from_equilibrium: the 600 s run then began with a mooring transient the CLI run has not).
  const merged: Record<string, unknown> = { ...s };
  for (const [k, v] of Object.entries(overrides)) merged[k] = { ...(s[k] ?? {}), ...v };
  const r = prepareScenario(merged, { hydro });
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('; '));
  return r.value;
}

function rhsNs(p: Prepared): number {
  const model = p.built.simulation.model;
  const x = new Float64Array(model.stateSize);
  x.set([0.01, 0.02, 0.01, 0.02, 0.001, 0.001, 1, 2, 0.1, 0.08, 0.01, 0.1]);
  for (let k = 12; k < x.length; k++) x[k] = 1e-3 * ((k % 7) - 3);
  const dx = new Float64Array(model.stateSize);
  const n = 500_000;
  for (let i = 0; i < 50_000; i++) model.derivative(i * 1e-3, x, dx);
  const ms = medianMs(5, () => { for (let i = 0; i < n; i++) model.derivative(i * 1e-3, x, dx); });
  return (ms * 1e6) / n;
}

async function main(): Promise<void> {
  const { db, which, loadMs } = await database();
  console.log(`\n== BEM path (issue 11): database ${which} ==`);
  fitRadiation(db); // warm the JIT once
  const fitMs = medianMs(5, () => { fitRadiation(db); });
  const fit = fitRadiation(db);
  console.log(table([
    ['what', 'value', 'goal'],
    ['database load (ms)', loadMs, '-'],
    ['radiation fit (ms, median of 5)', fitMs, '-'],
    ['load and fit (ms)', loadMs + fitMs, '< 200'],
    ['fitted pairs / states', `${fit.pairs.length} / ${fit.stateCount}`, '-'],
  ]));

  const calm = { sea: { type: 'none' } };
  const cf = rhsNs(prepare('free-heave', { ...calm, hydrodynamics: { model: 'closed-form' } }, null));
  const bem = rhsNs(prepare('free-heave', { ...calm, hydrodynamics: { model: 'bem' } }, db));
  const cfW = rhsNs(prepare('wave-mooring', { hydrodynamics: { model: 'closed-form' } }, null));
  const bemW = rhsNs(prepare('wave-mooring', { hydrodynamics: { model: 'bem' } }, db));
  console.log(table([
    ['RHS (ns per call)', 'closed form', 'bem (memory)', 'ratio', 'goal'],
    ['calm water (RHS alone)', cf, bem, bem / cf, '<= 2'],
    ['wave-mooring (waves + 4 lines)', cfW, bemW, bemW / cfW, '-'],
  ]));

  const duration = 600;
  const rows: (string | number)[][] = [['wave-mooring, 600 s', 'wall (s)', 'steps', 'x real time', 'goal']];
  for (const [label, model, hydro] of [['closed form', 'closed-form', null], ['bem', 'bem', db]] as const) {
    const p = prepare('wave-mooring', { hydrodynamics: { model }, simulation: { duration_s: duration } }, hydro);
    const sim = p.built.simulation;
    const r = wall(() => sim.advance(duration, () => {}));
    rows.push([label, r.ms / 1000, sim.stats.accepted, duration / (r.ms / 1000), model === 'bem' ? '>= 5000' : '-']);
  }
  // As the CLI runs it (`--preset wave-mooring --duration 600`): rows formatted as CSV bytes (set-up
  // and fit excluded, reported above); median of 3, after the runs above warmed the JIT.
  for (const [label, model, hydro] of [['closed form, CSV rows', 'closed-form', null], ['bem, CSV rows', 'bem', db]] as const) {
    let steps = 0;
    const times: number[] = [];
    for (let rep = 0; rep < 3; rep++) {
      const p = prepare('wave-mooring', { hydrodynamics: { model }, simulation: { duration_s: duration } }, hydro);
      times.push(wall(() => runCsv(p, 'bench', () => {}, { duration, writeRows: () => {} })).ms);
      steps = p.built.simulation.stats.accepted;
    }
    const ms = times.sort((a, b) => a - b)[1];
    rows.push([label, ms / 1000, steps, duration / (ms / 1000), model === 'bem' ? '>= 5000' : '-']);
  }
  console.log(table(rows));
  console.log(`(figures from a shared machine: lower bounds; ${fmt(fit.stateCount)} radiation states)`);
}

void main();
