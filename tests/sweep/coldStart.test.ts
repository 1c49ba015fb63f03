/** The cold-process set-up's stored values (issue 24, item 7): each equals the computation it replaces, bit for bit. */
import { describe, expect, it } from 'vitest';
import STORED from '../../src/physics/waves/sectionRollInertia.stored.json';
import { QUARTER_PANELS, rectangleRollAddedInertiaPerRho, rectangleRollUnit } from '../../src/physics/waves/sectionRollInertia.ts';
import { PRESETS, presetScenario } from '../../src/physics/scenario/presets.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';

describe('the stored roll added-inertia units', () => {
  it('equal a fresh boundary-element solve bit for bit, and cover every preset in both models', () => {
    const stored = STORED as Record<string, number>;
    expect(Object.keys(stored).length).toBeGreaterThan(0);
    for (const [key, value] of Object.entries(stored)) {
      const [ratio, panels] = key.split('/').map(Number);
      expect(Object.is(rectangleRollUnit(ratio, panels), value), key).toBe(true);
    }
    for (const p of PRESETS) for (const model of ['bem', 'closed-form']) {
      const r = prepareScenario({ ...presetScenario(p.name), hydrodynamics: { model } });
      expect(r.ok).toBe(true);
      if (!r.ok) continue;
      const { breadth, draft } = r.value.built.particulars;
      expect(Object.hasOwn(stored, `${breadth / draft}/${QUARTER_PANELS}`), `${p.name} ${model}`).toBe(true);
      // The scaled value a build uses is the fresh solve's.
      const t2 = draft * draft;
      expect(Object.is(rectangleRollAddedInertiaPerRho(breadth, draft), rectangleRollUnit(breadth / draft) * t2 * t2)).toBe(true);
    }
  });
});
