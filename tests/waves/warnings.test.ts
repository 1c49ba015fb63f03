import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/system/run.ts';

/** Warnings of a built run, for a scenario. */
function warningsOf(raw: unknown) {
  const p = prepareScenario(raw);
  if (!p.ok) throw new Error(p.issues.map((i) => i.message).join('; '));
  return p.value.built.simulation.warnings;
}

describe('one warning per code, one wording per code', () => {
  it('a steep regular wave is warned about once, though the sea and the load model both check it', () => {
    const w = warningsOf({ sea: { type: 'regular', regular: { amplitude_m: 2.5, period_s: 5 } } });
    const steep = w.filter((x) => x.code === 'wave.steepness');
    expect(steep).toHaveLength(1);
  });

  it('a steep sea state is warned about once', () => {
    const w = warningsOf({ sea: { type: 'jonswap', irregular: { hs_m: 6, tp_s: 6 } } });
    expect(w.filter((x) => x.code === 'wave.steepness')).toHaveLength(1);
  });

  it('no code appears with two wordings in one run', () => {
    for (const raw of [
      { sea: { type: 'regular', regular: { amplitude_m: 2.5, period_s: 5 } } },
      { sea: { type: 'jonswap', irregular: { hs_m: 6, tp_s: 6 } } },
      { sea: { type: 'regular', regular: { amplitude_m: 1, period_s: 8 } }, environment: { water_depth_m: 8 } },
    ]) {
      const byCode = new Map<string, Set<string>>();
      for (const x of warningsOf(raw)) byCode.set(x.code, (byCode.get(x.code) ?? new Set()).add(x.message));
      for (const [code, msgs] of byCode) expect(msgs.size, code).toBe(1);
    }
  });
});
