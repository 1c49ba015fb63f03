/**
 * The fitted-vs-database frequency-domain RAO discrepancy of the built-in barge database
 * (src/physics/analysis/fitRao.ts; docs/hydrodynamics.md §4.2) with the stored fit plan, per draft,
 * heading and DOF: `npx tsx scripts/bem/fit-rao.ts [--roll-damping 0.05]`.
 */
import { builtinFitPlan } from '../../src/physics/hydro/builtin.ts';
import { fitRadiation } from '../../src/physics/hydro/radiationFit.ts';
import type { RadiationFitPlan } from '../../src/physics/hydro/database.ts';
import { fitRaoDiscrepancy, type HeadingDiscrepancy } from '../../src/physics/analysis/fitRao.ts';
import { bargeModelAtDraft, FIT_RAO_DRAFTS_M, FIT_RAO_HEADINGS_DEG, FIT_RAO_OMEGAS } from './fitRaoCases.ts';

export function discrepancyAt(draft: number, plan: RadiationFitPlan, rollDamping: number): HeadingDiscrepancy[] {
  const model = bargeModelAtDraft(draft, rollDamping);
  const db = model.forceModels.map((f) => (f as { db?: unknown }).db).find((d) => d) as Parameters<typeof fitRadiation>[0];
  return fitRaoDiscrepancy(model, FIT_RAO_HEADINGS_DEG, FIT_RAO_OMEGAS, fitRadiation(db, plan));
}

if (process.argv[1]?.endsWith('fit-rao.ts')) {
  const k = process.argv.indexOf('--roll-damping');
  const zeta = k > 0 ? Number(process.argv[k + 1]) : 0;
  const plan = builtinFitPlan();
  const worst = new Map<number, { a: number; p: number; aAt: string; pAt: string }[]>();
  for (const d of FIT_RAO_DRAFTS_M) {
    const r = discrepancyAt(d, plan, zeta);
    const line = r.map((h) => `${h.headingDeg}: ` + h.dofs.map((x) => (x ? `${(100 * x.amplitude).toFixed(1)}%/${x.phaseDeg.toFixed(1)}d` : '-')).join(' ')).join(' | ');
    console.log(`T ${d.toFixed(2)}  ${line}`);
    for (const h of r) {
      const w = worst.get(h.headingDeg) ?? Array.from({ length: 6 }, () => ({ a: 0, p: 0, aAt: '', pAt: '' }));
      h.dofs.forEach((x, j) => {
        if (!x) return;
        if (x.amplitude > w[j].a) { w[j].a = x.amplitude; w[j].aAt = `T ${d} w ${x.amplitudeAt.toFixed(2)}`; }
        if (x.phaseDeg > w[j].p) { w[j].p = x.phaseDeg; w[j].pAt = `T ${d} w ${x.phaseAt.toFixed(2)}`; }
      });
      worst.set(h.headingDeg, w);
    }
  }
  const names = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'];
  console.log(`worst over the drafts (roll damping ratio ${zeta}):`);
  for (const [h, w] of worst) console.log(`  heading ${h}: ` + w.map((x, j) => `${names[j]} ${(100 * x.a).toFixed(2)} % (${x.aAt}) ${x.p.toFixed(2)} deg (${x.pAt})`).join('; '));
}
