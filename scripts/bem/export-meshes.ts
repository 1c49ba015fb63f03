/**
 * Writes the panels of every reference case (scripts/bem/referenceCases.ts) in Capytaine's axes,
 * for scripts/bem/capytaine_reference.py: tests/reference/bem/capytaine/meshes.json.
 *   npx tsx scripts/bem/export-meshes.ts
 */
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { panelSet } from '../../src/physics/bem/panels.ts';
import { G, REFERENCE_HEADINGS_DEG, REFERENCE_OMEGA, RHO, referenceCases } from './referenceCases.ts';

const out = referenceCases().map((c) => {
  const ps = panelSet(c.wetted, c.lid);
  const panels = (from: number, to: number) => {
    const list: number[][][] = [];
    for (let p = from; p < to; p++) {
      const q: number[][] = [];
      for (let k = 0; k < ps.nv[p]; k++) q.push([ps.v[12 * p + 3 * k], ps.v[12 * p + 3 * k + 1], ps.v[12 * p + 3 * k + 2]]);
      list.push(q);
    }
    return list;
  };
  return {
    name: c.name, description: c.description, depth: Number.isFinite(c.depth) ? c.depth : 'inf',
    hull: panels(0, ps.hullCount), lid: panels(ps.hullCount, ps.count),
  };
});
const path = fileURLToPath(new URL('../../tests/reference/bem/capytaine/meshes.json', import.meta.url));
writeFileSync(path, JSON.stringify({
  axes: 'Capytaine: x forward, y to port, z up; each panel its vertices, counter-clockwise seen from the fluid (lid: normals down)',
  rho: RHO, g: G, omega: REFERENCE_OMEGA, headings_seakeep_deg: REFERENCE_HEADINGS_DEG,
  wave_direction_rad: REFERENCE_HEADINGS_DEG.map((h) => (-h * Math.PI) / 180 + 0),
  cases: out,
}));
console.log('wrote', path, out.map((c) => `${c.name}: ${c.hull.length} + ${c.lid.length}`).join(', '));
