/**
 * Writes src/physics/waves/sectionRollInertia.stored.json: the roll added-inertia unit of the
 * built-in barge's section at the breadth over draft of every preset (the boundary-element solve
 * that is the largest part of a cold CLI run's set-up), so a run reads it instead of solving.
 *   npx tsx scripts/gen-roll-inertia.ts [--check]
 * --check compares instead of writing (exit 1 when the file is out of date).
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { PRESETS, presetScenario } from '../src/physics/scenario/presets.ts';
import { prepareScenario } from '../src/physics/system/run.ts';
import { QUARTER_PANELS, rectangleRollUnit } from '../src/physics/waves/sectionRollInertia.ts';

const file = new URL('../src/physics/waves/sectionRollInertia.stored.json', import.meta.url);
const units: Record<string, number> = {};
for (const p of PRESETS) {
  for (const model of ['bem', 'closed-form']) {
    const r = prepareScenario({ ...presetScenario(p.name), hydrodynamics: { model } });
    if (!r.ok) throw new Error(`${p.name}: ${JSON.stringify(r.issues)}`);
    const ratio = r.value.built.particulars.breadth / r.value.built.particulars.draft;
    units[`${ratio}/${QUARTER_PANELS}`] = rectangleRollUnit(ratio);
  }
}
const text = JSON.stringify(units, null, 2) + '\n';
if (process.argv.includes('--check')) {
  const now = readFileSync(file, 'utf8');
  if (now !== text) { console.error('sectionRollInertia.stored.json is out of date: run npx tsx scripts/gen-roll-inertia.ts'); process.exit(1); }
  console.log('sectionRollInertia.stored.json: up to date');
} else {
  writeFileSync(file, text);
  console.log(`wrote ${Object.keys(units).length} value(s): ${text.trim()}`);
}
