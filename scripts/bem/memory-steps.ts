/**
 * What the radiation memory costs the integrator (issue 12): per preset, the steps of a run
 * (accepted, rejected, right-hand sides), the largest step the memory's poles allow
 * (simulation.ts stableStepLimit: 0.9 of DOPRI5's stability limit), and the vessel states' error
 * against a tight run over the first `--check` seconds (the largest error of any of the 12 vessel
 * states relative to that state's range, as tests/hydro/memoryTolerance.test.ts measures it).
 * Also the stability limit of the built-in fit at every draft of a 0.125 m grid.
 * `npx tsx scripts/bem/memory-steps.ts [--duration 600] [--check 120] [--presets free-roll,wave-mooring,jonswap]`
 */
import { prepareScenario } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { stableStepLimit, STABILITY_SAFETY } from '../../src/physics/system/simulation.ts';
import { dopri5StableStep } from '../../src/physics/integrator/dopri5.ts';
import { BUILTIN_DRAFT_MAX_M, BUILTIN_DRAFT_MIN_M, builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';
import { fitRadiation } from '../../src/physics/hydro/radiationFit.ts';
import { vesselStateGrid, worstRelativeError } from '../../src/physics/analysis/accuracy.ts';

type Scenario = Record<string, unknown>;
const arg = (name: string, dflt: string) => { const k = process.argv.indexOf(name); return k > 0 ? process.argv[k + 1] : dflt; };
const duration = Number(arg('--duration', '600')), check = Number(arg('--check', '120'));
const presets = arg('--presets', 'free-roll,wave-mooring,jonswap').split(',');
const TIGHT = { rtol: 1e-11, atol_m: 1e-13, atol_rad: 1e-14 };

function build(s: Scenario) {
  const p = prepareScenario(s);
  if (!p.ok) throw new Error(p.issues.map((i) => i.message).join('; '));
  return p.value.built.simulation;
}

const grid = (s: Scenario, tEnd: number) => vesselStateGrid(build(s), tEnd);

for (const name of presets) {
  const s = presetScenario(name) as Scenario | undefined;
  if (!s) throw new Error(`no preset ${name}`);
  const sim = build(s), integ = sim.integrator;
  while (integ.t < duration) if (!integ.step(duration).ok) throw new Error(`${name}: integration failed at ${integ.t} s`);
  const st = integ.stats;
  const err = worstRelativeError(grid(s, check), grid({ ...s, solver: TIGHT }, check));
  console.log(`${name}: ${duration} s, ${st.accepted} accepted steps (${st.rejected} rejected, ${st.rhsEvaluations} RHS), largest step ${stableStepLimit(sim.model).toFixed(3)} s; vessel states vs a tight run over ${check} s: ${err.toExponential(2)} of their range`);
}

let worst = Infinity, at = 0;
const line: string[] = [];
for (let d = BUILTIN_DRAFT_MIN_M; d <= BUILTIN_DRAFT_MAX_M + 1e-9; d += 0.125) {
  const T = Math.round(d * 1000) / 1000;
  let h = Infinity;
  for (const p of fitRadiation(builtinBargeDatabase(T)).pairs) {
    for (const r of p.realPoles) h = Math.min(h, dopri5StableStep(r, 0));
    for (const c of p.complexPoles) h = Math.min(h, dopri5StableStep(c.re, c.im));
  }
  line.push(`${T}: ${(STABILITY_SAFETY * h).toFixed(3)}`);
  if (STABILITY_SAFETY * h < worst) { worst = STABILITY_SAFETY * h; at = T; }
}
console.log(`built-in fit, ${STABILITY_SAFETY} x DOPRI5 stability limit (s) per draft (m): ${line.join(', ')}`);
console.log(`least: ${worst.toFixed(3)} s at ${at} m`);
