/**
 * Writes src/physics/hydro/builtin/barge_fit_plan.json: the radiation-fit structure (pairs, order
 * per pair, least-squares frequency band) of the built-in barge database, one for every draft
 * (issue 11: a live draft change keeps the state layout).
 * Rule: start from the pairs and orders of the free order search at the default draft (3 m,
 * planRadiationOrders); for each candidate band, coordinate descent over the orders (2..MAX_ORDER;
 * the (i, j) and (j, i) pairs moved together) minimising the fitted-vs-database frequency-domain
 * RAO criterion (src/physics/analysis/fitRao.ts: max over drafts, headings and DOFs of
 * max(amplitude error / 2 %, phase error / 2 deg)) over the planning drafts (1.5-3.5 m every
 * 0.125 m), subject to min(R^2(A), R^2(B)) >= R2_TARGET at every planning draft; among the plans
 * meeting the criterion (<= 1) first the one whose memory allows the integrator a step of at least
 * STEP_GOAL_S at every planning draft (STABILITY_SAFETY x DOPRI5's stability limit for the poles,
 * simulation.ts stableStepLimit; or the closest to it), then the lower criterion; on a tie the
 * lower mean square of the per-case criterion, then fewer states; the best (band, orders) is kept.
 * Run after a change of builtin/barge.json or of the fit: `npx tsx scripts/bem/fit-plan.ts`
 * (a few minutes); `--check` only compares with the committed file (exit 1 when it differs).
 * A new plan also needs a new stored default-draft fit: `npx tsx scripts/bem/fit-default.ts`
 * (until then the fit is made at first use; tests/hydro/builtin.test.ts fails to say so).
 * tests/hydro/fitPlan.test.ts checks the stored plan on a finer draft grid, tests/hydro/fitRao.test.ts
 * the RAO criterion.
 */
import { fileURLToPath } from 'node:url';
import { BUILTIN_DRAFT_MAX_M, BUILTIN_DRAFT_MIN_M, builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';
import { MAX_ORDER, MIN_ORDER, R2_GOAL, R2_TARGET, fitRadiation, fittedAB, planRadiationOrders } from '../../src/physics/hydro/radiationFit.ts';
import type { HydroDatabase, RadiationFitBand } from '../../src/physics/hydro/database.ts';
import { BemExcitationModel } from '../../src/physics/hydro/bemExcitation.ts';
import { discrepancyOf, fitRaoCases, PHASE_FRACTION, type FitRaoCases } from '../../src/physics/analysis/fitRao.ts';
import { bargeModelAtDraft, FIT_RAO_AMPLITUDE, FIT_RAO_HEADINGS_DEG, FIT_RAO_OMEGAS, FIT_RAO_PHASE_DEG } from './fitRaoCases.ts';
import { dopri5StableStep } from '../../src/physics/integrator/dopri5.ts';
import { STABILITY_SAFETY } from '../../src/physics/system/simulation.ts';
import { writeOrCheck } from './generated.ts';

const path = fileURLToPath(new URL('../../src/physics/hydro/builtin/barge_fit_plan.json', import.meta.url));
const STEP = 0.125;
/** The default loading's draft: the starting orders are its free order search. */
const REFERENCE_DRAFT_M = 3.0;
/** Candidate least-squares bands (null: uniform weighting over the whole grid). */
const BANDS: readonly (RadiationFitBand | null)[] = [
  null,
  { lo_rad_s: 0.25, hi_rad_s: 2.5, outside: 0.3 },
  { lo_rad_s: 0.3, hi_rad_s: 2.0, outside: 0.5 },
];
const SWEEPS = 3;
/**
 * The largest step the memory should allow (s): 0.9 s, so that the default solver.max_step_s
 * (1 s) rather than the memory's poles bounds a run's step (issue 12).
 */
const STEP_GOAL_S = 0.9;

const drafts: number[] = [];
for (let d = BUILTIN_DRAFT_MIN_M; d <= BUILTIN_DRAFT_MAX_M + 1e-9; d += STEP) drafts.push(Math.round(d * 1000) / 1000);
const t0 = performance.now();
const seconds = () => ((performance.now() - t0) / 1000).toFixed(0);
// Planned from the data alone (no stored plan in the way).
const free = (d: number): HydroDatabase => ({ ...builtinBargeDatabase(d), radiationFitPlan: null });
const start = planRadiationOrders([free(REFERENCE_DRAFT_M)], free(REFERENCE_DRAFT_M)).pairs;

const cases: { db: HydroDatabase; c: FitRaoCases }[] = drafts.map((d) => {
  const model = bargeModelAtDraft(d);
  const bem = model.forceModels.find((f): f is BemExcitationModel => f instanceof BemExcitationModel)!;
  return { db: bem.db, c: fitRaoCases(model, FIT_RAO_HEADINGS_DEG, FIT_RAO_OMEGAS) };
});

type Plan = { i: number; j: number; order: number }[];
interface PairCurve { dA: Float64Array; B: Float64Array; score: number; states: number; /** STABILITY_SAFETY x DOPRI5's stability limit for its poles (s). */ step: number }
const cache = new Map<string, PairCurve | null>();
function pairAt(di: number, i: number, j: number, order: number, band: RadiationFitBand | null): PairCurve | null {
  const key = `${di} ${i} ${j} ${order} ${JSON.stringify(band)}`;
  if (cache.has(key)) return cache.get(key)!;
  const f = fitRadiation(cases[di].db, { pairs: [{ i, j, order }], band });
  let v: PairCurve | null = null;
  if (f.pairs.length === 1) {
    const p = f.pairs[0];
    const dA = new Float64Array(FIT_RAO_OMEGAS.length), B = new Float64Array(FIT_RAO_OMEGAS.length);
    FIT_RAO_OMEGAS.forEach((w, k) => { const r = fittedAB(p, 0, w); dA[k] = r.A; B[k] = r.B; });
    let h = Infinity;
    for (const r of p.realPoles) h = Math.min(h, dopri5StableStep(r, 0));
    for (const c of p.complexPoles) h = Math.min(h, dopri5StableStep(c.re, c.im));
    v = { dA, B, score: Math.min(p.r2A, p.r2B), states: p.realPoles.length + 2 * p.complexPoles.length, step: STABILITY_SAFETY * h };
  }
  cache.set(key, v);
  return v;
}

interface Evaluation { J: number; minR2: number; states: number; worst: string; worstScore: number[]; /** Mean square of the per-case criterion (the tie-breaker). */ ms: number; /** The least step the memory allows over the planning drafts (s), and where. */ step: number; stepAt: string }
function evaluate(plan: Plan, band: RadiationFitBand | null): Evaluation {
  let J = 0, minR2 = 1, worst = '', ss = 0, n = 0, step = Infinity, stepAt = '';
  const worstScore = plan.map(() => 1);
  for (let di = 0; di < drafts.length; di++) {
    const rad = FIT_RAO_OMEGAS.map(() => ({ dA: new Float64Array(36), B: new Float64Array(36) }));
    for (const [k, p] of plan.entries()) {
      const v = pairAt(di, p.i, p.j, p.order, band);
      if (!v || v.states !== p.order) return { J: Infinity, minR2: -1, states: 0, ms: Infinity, step: 0, stepAt: '', worst: `no fit of (${p.i + 1},${p.j + 1}) at order ${p.order}, T ${drafts[di]} m`, worstScore };
      minR2 = Math.min(minR2, v.score);
      if (v.step < step) { step = v.step; stepAt = `T ${drafts[di]} m, pair (${p.i + 1},${p.j + 1})`; }
      worstScore[k] = Math.min(worstScore[k], v.score);
      rad.forEach((r, m) => { r.dA[p.i * 6 + p.j] = v.dA[m]; r.B[p.i * 6 + p.j] = v.B[m]; });
    }
    for (const h of discrepancyOf(cases[di].c, rad)) h.dofs.forEach((x, j) => {
      if (!x) return;
      const e = Math.max(x.amplitude / FIT_RAO_AMPLITUDE, x.phaseDeg / FIT_RAO_PHASE_DEG);
      ss += e * e; n++;
      if (e > J) { J = e; worst = `T ${drafts[di]} m, heading ${h.headingDeg} deg, DOF ${j + 1}: ${(100 * x.amplitude).toFixed(2)} % at ${x.amplitudeAt} rad/s, ${x.phaseDeg.toFixed(2)} deg at ${x.phaseAt} rad/s`; }
    });
  }
  const states = plan.reduce((s, p) => s + p.order, 0);
  return { J: minR2 < R2_TARGET ? Infinity : J, minR2, states, worst, worstScore, ms: ss / Math.max(n, 1), step, stepAt };
}
/**
 * Between plans missing the R^2 acceptance the higher min R^2; between plans meeting the RAO
 * criterion the one nearer the step goal first; otherwise the lower worst case, on a tie (the
 * worst case unmoved) the lower mean square, then fewer states.
 */
const stepShort = (e: Evaluation) => Math.max(0, STEP_GOAL_S - e.step);
function better(a: Evaluation, b: Evaluation): boolean {
  if (!Number.isFinite(a.J) && !Number.isFinite(b.J)) return a.minR2 > b.minR2 + 1e-9;
  if (a.J <= 1 && b.J <= 1 && Math.abs(stepShort(a) - stepShort(b)) > 1e-3) return stepShort(a) < stepShort(b);
  return a.J < b.J - 1e-6 || (Math.abs(a.J - b.J) <= 1e-6 && (a.ms < b.ms - 1e-9 || (Math.abs(a.ms - b.ms) <= 1e-9 && a.states < b.states)));
}

let best: { band: RadiationFitBand | null; plan: Plan; e: Evaluation } | null = null;
for (const band of BANDS) {
  const plan: Plan = start.map((p) => ({ ...p }));
  let cur = evaluate(plan, band);
  // (i, j) and (j, i) move together.
  const groups: number[][] = [];
  plan.forEach((p, k) => { const m = plan.findIndex((q) => q.i === p.j && q.j === p.i); if (m > k) groups.push([k, m]); else if (m === k || m < 0) groups.push([k]); });
  for (let sweep = 0; sweep < SWEEPS; sweep++) {
    let improved = false;
    for (const g of groups) {
      for (let o = MIN_ORDER; o <= MAX_ORDER; o++) {
        if (g.every((k) => plan[k].order === o)) continue;
        const trial = plan.map((p, k) => (g.includes(k) ? { ...p, order: o } : p));
        const e = evaluate(trial, band);
        if (better(e, cur)) { cur = e; for (const k of g) plan[k] = { ...plan[k], order: o }; improved = true; }
      }
    }
    if (!improved) break;
  }
  console.log(`band ${JSON.stringify(band)}: criterion ${cur.J.toFixed(3)} (worst ${cur.worst}), min R^2 ${cur.minR2.toFixed(4)}, least step ${cur.step.toFixed(3)} s (${cur.stepAt}), ${cur.states} states [${seconds()} s]`);
  if (!best || better(cur, best.e)) best = { band, plan: plan.map((p) => ({ ...p })), e: cur };
}
if (!best || !Number.isFinite(best.e.J)) { console.error('no plan meets R^2 >= ' + R2_TARGET); process.exit(1); }

const out = {
  provenance: {
    script: 'scripts/bem/fit-plan.ts',
    rule: `start: the free order search (R^2 goal ${R2_GOAL}, at most ${MAX_ORDER}) at ${REFERENCE_DRAFT_M} m; then per candidate band, coordinate descent over the orders minimising the fitted-vs-database frequency-domain RAO criterion max(amplitude error / ${100 * FIT_RAO_AMPLITUDE} % of the DOF's peak, phase error / ${FIT_RAO_PHASE_DEG} deg where |X| >= ${100 * PHASE_FRACTION} % of the peak) over the planning drafts, headings ${FIT_RAO_HEADINGS_DEG.join(', ')} deg, ${FIT_RAO_OMEGAS[0]}-${FIT_RAO_OMEGAS[FIT_RAO_OMEGAS.length - 1]} rad/s, subject to min(R^2(A), R^2(B)) >= ${R2_TARGET} at every planning draft; among plans meeting the criterion first the one whose poles allow the integrator (${STABILITY_SAFETY} x DOPRI5's stability limit) a step of at least ${STEP_GOAL_S} s at every planning draft, or the nearest; worst_score: that minimum per pair`,
    reference_draft_m: REFERENCE_DRAFT_M,
    planning_drafts_m: drafts,
    criterion: Number(best.e.J.toFixed(4)),
    criterion_worst: best.e.worst,
    least_step_s: Number(best.e.step.toFixed(4)),
    least_step_at: best.e.stepAt,
  },
  band: best.band,
  pairs: best.plan.map((p, k) => ({ i: p.i, j: p.j, order: p.order, worst_score: Number(best!.e.worstScore[k].toFixed(6)) })),
};
const text = JSON.stringify(out, null, 1) + '\n';
writeOrCheck(path, text, 'run npx tsx scripts/bem/fit-plan.ts, then scripts/bem/fit-default.ts');
console.log(`wrote ${path} (${seconds()} s)`);
console.log(out.pairs.map((p) => `(${p.i + 1},${p.j + 1}) order ${p.order} worst R^2 ${p.worst_score}`).join('\n'));
