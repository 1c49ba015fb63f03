/**
 * The hulls on which Seakeep's BEM solver is checked against Capytaine 3.0.0 (tests/bem/capytaine.test.ts):
 * each case builds its wetted mesh and lid with the project's own code, so the test and the
 * reference generator (scripts/bem/capytaine_reference.py, fed by scripts/bem/export-meshes.ts)
 * solve the very same panels.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { boxMesh } from '../../src/physics/hull/box.ts';
import { checkMesh } from '../../src/physics/hull/check.ts';
import { wettedPart } from '../../src/physics/hull/clip.ts';
import { lidDepth, lidMesh } from '../../src/physics/hull/lid.ts';
import { boundingBox, translated, type HullMesh } from '../../src/physics/hull/mesh.ts';
import { sphereMesh } from '../../src/physics/hull/shapes.ts';
import { parseHullSpec, specMesh } from '../../src/physics/hull/spec.ts';

export interface ReferenceCase {
  readonly name: string;
  readonly description: string;
  readonly wetted: HullMesh;
  readonly lid: HullMesh | null;
  readonly depth: number;
}

/** Frequencies (rad/s) and Seakeep headings (deg) of every case; A(infinity) is added. */
export const REFERENCE_OMEGA: readonly number[] = Array.from({ length: 18 }, (_, i) => Math.round((0.3 + 0.1 * i) * 1e9) / 1e9);
export const REFERENCE_HEADINGS_DEG: readonly number[] = [0, 45, 90, 135, 180];
export const RHO = 1025;
export const G = 9.81;

function withLid(wet: HullMesh, draft: number, panel: number): HullMesh {
  const bb = boundingBox(wet);
  return lidMesh(wet, lidDepth(bb[1] - bb[0], bb[3] - bb[2], draft, REFERENCE_OMEGA[REFERENCE_OMEGA.length - 1], G), panel);
}

export function referenceCases(): ReferenceCase[] {
  const sphere = wettedPart(checkMesh('sphere', sphereMesh(5, 0, 12, 24)).mesh);
  const box = wettedPart(translated(boxMesh({ length: 42, breadth: 8, depth: 4 }, 2, 3), 0, 0, 3));
  const specPath = fileURLToPath(new URL('../../src/physics/hull/specs/gunnerus.json', import.meta.url));
  const spec = parseHullSpec('gunnerus.json', JSON.parse(readFileSync(specPath, 'utf8')));
  const T = spec.designDraft as number;
  const ship = wettedPart(translated(checkMesh('gunnerus', specMesh(spec, 1.6, T)).mesh, 0, 0, T));
  return [
    { name: 'sphere_deep', description: 'half-immersed sphere, radius 5 m, 144 panels, deep water', wetted: sphere, lid: null, depth: Infinity },
    { name: 'sphere_h12', description: 'the same sphere in 12 m of water', wetted: sphere, lid: null, depth: 12 },
    { name: 'box_deep', description: 'box barge 42 x 8 m at 3 m draft, 2 m panels, with a lid, deep water', wetted: box, lid: withLid(box, 3, 2), depth: Infinity },
    { name: 'box_h15', description: 'the same box in 15 m of water', wetted: box, lid: withLid(box, 3, 2), depth: 15 },
    { name: 'gunnerus_deep', description: 'R/V Gunnerus (vessels.js specification) at 2.787 m draft, 1.6 m panels, with a lid, deep water', wetted: ship, lid: withLid(ship, T, 1.6), depth: Infinity },
    { name: 'gunnerus_h20', description: 'the same ship in 20 m of water', wetted: ship, lid: withLid(ship, T, 1.6), depth: 20 },
  ];
}
