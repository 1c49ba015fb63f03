/**
 * Writes src/physics/hydro/builtin/barge_fit_plan.json: the radiation-fit structure (pairs and
 * order per pair) of the built-in barge database, one for every draft (issue 11: a live draft
 * change keeps the state layout). Rule (planRadiationOrders): the pairs and orders of the free
 * order search at the default draft (3 m), with each pair's worst R^2 over the planning drafts
 * (1.5-3.5 m every 0.125 m) stated.
 * Run after a change of builtin/barge.json or of the fit: `npx tsx scripts/bem/fit-plan.ts`;
 * `--check` only compares with the committed file (exit 1 when it differs).
 * tests/hydro/fitPlan.test.ts checks the stored plan on a finer draft grid.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { BUILTIN_DRAFT_MAX_M, BUILTIN_DRAFT_MIN_M, builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';
import { MAX_ORDER, R2_GOAL, R2_TARGET, planRadiationOrders } from '../../src/physics/hydro/radiationFit.ts';

const path = fileURLToPath(new URL('../../src/physics/hydro/builtin/barge_fit_plan.json', import.meta.url));
const STEP = 0.125;
/** The default loading's draft: its fit stays what the free order search gives. */
const REFERENCE_DRAFT_M = 3.0;
const drafts: number[] = [];
for (let d = BUILTIN_DRAFT_MIN_M; d <= BUILTIN_DRAFT_MAX_M + 1e-9; d += STEP) drafts.push(Math.round(d * 1000) / 1000);
const t0 = performance.now();
// Planned from the data alone (no stored plan in the way).
const free = (d: number) => ({ ...builtinBargeDatabase(d), radiationFitPlan: null });
const plan = planRadiationOrders(drafts.map(free), free(REFERENCE_DRAFT_M));
const out = {
  provenance: {
    script: 'scripts/bem/fit-plan.ts',
    rule: `the pairs and orders of the free order search (R^2 goal ${R2_GOAL}, at most ${MAX_ORDER}) at the reference draft ${REFERENCE_DRAFT_M} m; worst_score: min(R^2(A), R^2(B)) over the planning drafts at that order (acceptance ${R2_TARGET})`,
    reference_draft_m: REFERENCE_DRAFT_M,
    planning_drafts_m: drafts,
  },
  pairs: plan.pairs.map((p, k) => ({ i: p.i, j: p.j, order: p.order, worst_score: Number(plan.worstScore[k].toFixed(6)) })),
};
const text = JSON.stringify(out, null, 1) + '\n';
if (process.argv.includes('--check')) {
  const same = readFileSync(path, 'utf8') === text;
  console.log(same ? 'barge_fit_plan.json is current' : 'barge_fit_plan.json differs from the plan derived now');
  process.exit(same ? 0 : 1);
}
writeFileSync(path, text);
console.log(`wrote ${path} (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
console.log(out.pairs.map((p) => `(${p.i + 1},${p.j + 1}) order ${p.order} worst ${p.worst_score}`).join('\n'));
