/**
 * Packs scripts/bem/drift.py's src/physics/hydro/builtin/barge_drift.json (1.5 MB of JSON) into
 * builtin/barge_drift.pack.json, the compact table the bundle carries (builtin/driftPack.ts), and
 * checks that it unpacks to every value bit for bit. Run after `drift.py builtin` or `compact`:
 *   npx tsx scripts/bem/pack-drift.ts
 * tests/hydro/driftPack.test.ts fails while the pack is stale.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { DRIFT_PACK_ENCODING, packDecimals, packOrder, unpackDecimals, unpackOrder, type DriftDraftArrays } from '../../src/physics/hydro/builtin/driftPack.ts';

const dir = new URL('../../src/physics/hydro/builtin/', import.meta.url);
const src = JSON.parse(readFileSync(new URL('barge_drift.json', dir), 'utf8')) as {
  provenance: Record<string, unknown>; conventions: Record<string, unknown>; rho: number; g: number;
  omega: number[]; headings_deg: number[]; drafts: (DriftDraftArrays & { draft_m: number; added_mass_agreement?: number; wall_s?: number })[];
};
const values = packOrder(src.drafts, src.omega.length);
const n = values.length;
const packed = packDecimals(values);
const pack = {
  provenance: { ...src.provenance, packed: 'scripts/bem/pack-drift.ts from barge_drift.json (bit for bit)' },
  conventions: src.conventions,
  rho: src.rho, g: src.g, omega: src.omega, headings_deg: src.headings_deg,
  drafts: src.drafts.map((d) => ({ draft_m: d.draft_m, added_mass_agreement: d.added_mass_agreement, wall_s: d.wall_s })),
  encoding: DRIFT_PACK_ENCODING,
  count: n,
  exponentMin: packed.exponentMin,
  data: packed.data,
};
// Check before writing: every value back bit for bit, in the drafts' own layout.
const back = unpackOrder(unpackDecimals(pack), src.drafts.length, src.omega.length, src.headings_deg.length);
for (let d = 0; d < src.drafts.length; d++) {
  for (const key of ['rr_re', 'rr_im', 'q00', 'q0n_re', 'q0n_im'] as const) {
    const a = src.drafts[d][key], b = back[d][key];
    if (a.length !== b.length) throw new Error(`draft ${d} ${key}: ${b.length} values back, not ${a.length}`);
    for (let k = 0; k < a.length; k++) if (!Object.is(a[k] === 0 ? 0 : a[k], b[k])) throw new Error(`draft ${d} ${key}[${k}]: ${b[k]} back, not ${a[k]}`);
  }
}
const path = new URL('barge_drift.pack.json', dir);
writeFileSync(path, `${JSON.stringify(pack)}\n`);
console.log(`wrote ${path.pathname}: ${n} values, ${readFileSync(path).length} bytes (the JSON: ${readFileSync(new URL('barge_drift.json', dir)).length})`);
