/**
 * The bundled hulls' data for the page and the core: the hull part of each vessels.js ship
 * specification in src/physics/hull/specs/ (shiplab/vesseljs, MIT; the files themselves are kept
 * unchanged beside it) -> src/physics/hull/specs/bundled.json, a few kilobytes instead of 135.
 *   npx tsx scripts/hull/bundle-specs.ts [--check]
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { writeOrCheck } from '../bem/generated.ts';

const NAMES: readonly { id: string; file: string; label: string }[] = [
  { id: 'vesseljs-barge', file: 'barge.json', label: 'vessels.js barge (22.5 x 10 x 2.5 m)' },
  { id: 'gunnerus', file: 'gunnerus.json', label: 'R/V Gunnerus (NTNU research vessel, 36.25 m)' },
  { id: 'px121', file: 'PX121.json', label: 'PX121 offshore supply vessel (82 m)' },
];
const dir = new URL('../../src/physics/hull/specs/', import.meta.url);
const out = {
  source: 'structure.hull and designState.calculationParameters of shiplab/vesseljs examples/ship_specs/*.json at f5af042 (MIT, see LICENSE-vesseljs.md), made by scripts/hull/bundle-specs.ts',
  hulls: NAMES.map(({ id, file, label }) => {
    const s = JSON.parse(readFileSync(fileURLToPath(new URL(file, dir)), 'utf8'));
    return {
      id, file, label,
      structure: { hull: { attributes: s.structure.hull.attributes, halfBreadths: s.structure.hull.halfBreadths } },
      designState: { calculationParameters: { Draft_design: s.designState?.calculationParameters?.Draft_design ?? null } },
    };
  }),
};
writeOrCheck(fileURLToPath(new URL('bundled.json', dir)), JSON.stringify(out) + '\n', 'run npx tsx scripts/hull/bundle-specs.ts');
