/**
 * The worst differences between Seakeep's BEM solver and Capytaine 3.0.0 per reference case, as
 * the markdown table of docs/bem.md:  npx tsx scripts/bem/compare-capytaine.ts
 */
import { compare, readCapytaineReference, solveCase, type TermError } from './compareCapytaine.ts';
import { referenceCases } from './referenceCases.ts';
import { waveNumber } from '../../src/physics/waves/dispersion.ts';

const pct = (l: TermError[]) => (l[0] ? `${(100 * l[0].error).toFixed(2)} % ${l[0].what}` : '-');
const deg = (l: TermError[]) => (l[0] ? `${l[0].error.toFixed(2)} deg ${l[0].what}` : '-');
console.log('| case | panels (hull + lid) | A | B | excitation amplitude | excitation phase | A(infinity), diagonal | Seakeep solve (s) |');
console.log('|---|---|---|---|---|---|---|---|');
for (const c of referenceCases()) {
  const ref = readCapytaineReference(c.name);
  const { data, seconds } = solveCase(c);
  const r = compare(c.name, data, ref, seconds);
  const nLid = c.lid ? c.lid.faces.length / 4 : 0;
  let phase = deg(r.phaseDeg);
  if (Number.isFinite(c.depth)) {
    const shallow = compare(c.name, data, ref, seconds, (w) => waveNumber(w, c.depth, ref.g) * c.depth < 3);
    phase = `${deg(shallow.phaseDeg)} (k h < 3); ${deg(r.phaseDeg)} (all)`;
  }
  console.log(`| ${c.name} | ${c.wetted.faces.length / 4} + ${nLid} | ${pct(r.added)} | ${pct(r.damping)} | ${pct(r.excitation)} | ${phase} | ${pct(r.addedInfinite)} | ${seconds.toFixed(1)} |`);
}
