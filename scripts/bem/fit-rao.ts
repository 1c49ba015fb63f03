/**
 * The fitted-vs-database frequency-domain RAO discrepancy of the built-in barge database
 * (src/physics/analysis/fitRao.ts; docs/hydrodynamics.md §4.2) with the stored fit plan, per draft,
 * heading and DOF: `npx tsx scripts/bem/fit-rao.ts [--roll-damping 0.05] [--all-headings]`
 * (headings 180, 90, 135, 300 deg, or every 15 deg; 0.3-2.0 rad/s every 0.025; drafts 1.5-3.5 m every 0.25 m).
 */
import { builtinFitPlan } from '../../src/physics/hydro/builtin.ts';
import { fitRadiation } from '../../src/physics/hydro/radiationFit.ts';
import type { RadiationFitPlan } from '../../src/physics/hydro/database.ts';
import { fitRaoDiscrepancy, type HeadingDiscrepancy } from '../../src/physics/analysis/fitRao.ts';
import { bargeModelAtDraft, FIT_RAO_DRAFTS_M, FIT_RAO_HEADINGS_DEG, FIT_RAO_OMEGAS } from './fitRaoCases.ts';

export function discrepancyAt(draft: number, plan: RadiationFitPlan, rollDamping: number, headings: readonly number[] = FIT_RAO_HEADINGS_DEG): HeadingDiscrepancy[] {
  const model = bargeModelAtDraft(draft, rollDamping);
  const db = model.forceModels.map((f) => (f as { db?: unknown }).db).find((d) => d) as Parameters<typeof fitRadiation>[0];
  return fitRaoDiscrepancy(model, headings, FIT_RAO_OMEGAS, fitRadiation(db, plan));
}

if (process.argv[1]?.endsWith('fit-rao.ts')) {
  const k = process.argv.indexOf('--roll-damping');
  const zeta = k > 0 ? Number(process.argv[k + 1]) : 0;
  const plan = builtinFitPlan();
  const headings = process.argv.includes('--all-headings') ? Array.from({ length: 24 }, (_, k) => 15 * k) : FIT_RAO_HEADINGS_DEG;
  const worst = new Map<number, { a: number; p: number; r: number; aAt: string; pAt: string }[]>();
  for (const d of FIT_RAO_DRAFTS_M) {
    const r = discrepancyAt(d, plan, zeta, headings);
    const line = r.map((h) => `${h.headingDeg}: ` + h.dofs.map((x) => (x ? `${(100 * x.amplitude).toFixed(1)}%/${x.phaseDeg.toFixed(1)}d` : '-')).join(' ')).join(' | ');
    console.log(`T ${d.toFixed(2)}  ${line}`);
    for (const h of r) {
      const w = worst.get(h.headingDeg) ?? Array.from({ length: 6 }, () => ({ a: 0, p: 0, r: 0, aAt: '', pAt: '' }));
      h.dofs.forEach((x, j) => {
        if (!x) return;
        w[j].r = Math.max(w[j].r, x.relativeAmplitude);
        if (x.amplitude > w[j].a) { w[j].a = x.amplitude; w[j].aAt = `T ${d} w ${x.amplitudeAt.toFixed(2)}`; }
        if (x.phaseDeg > w[j].p) { w[j].p = x.phaseDeg; w[j].pAt = `T ${d} w ${x.phaseAt.toFixed(2)}`; }
      });
      worst.set(h.headingDeg, w);
    }
  }
  const names = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'];
  console.log(`worst over the drafts (roll damping ratio ${zeta}; amplitude: of the DOF's peak over the band; phase and [pointwise relative amplitude] where |X| >= 5 % of the peak; '-': peak below 1e-3 m/m, 0.01 deg/m):`);
  for (const [h, w] of worst) console.log(`  heading ${h}: ` + w.map((x, j) => (x.aAt ? `${names[j]} ${(100 * x.a).toFixed(2)} % (${x.aAt}) ${x.p.toFixed(2)} deg (${x.pAt}) [pointwise ${(100 * x.r).toFixed(1)} %]` : `${names[j]} -`)).join('; '));
}
