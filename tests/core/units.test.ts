import { describe, expect, it } from 'vitest';
import { labelWithUnit } from '../../src/physics/scenario/paramSpec.ts';
import { ALL_PARAMS } from '../../src/physics/scenario/sections.ts';

describe('units in labels (from the spec unit field)', () => {
  const numbers = ALL_PARAMS.filter((p) => p.kind === 'number');

  it('every dimensional number shows its unit once, in parentheses', () => {
    for (const p of numbers) {
      if (p.kind !== 'number' || p.unit === '-') continue;
      const label = labelWithUnit(p);
      expect(label, p.path).toContain(`(${p.unit}`);
      expect(label.split(`(${p.unit}`).length - 1, p.path).toBe(1);
    }
  });

  it('a unit written into a label agrees with the spec unit', () => {
    const units = new Set(numbers.map((p) => (p.kind === 'number' ? p.unit : '')).filter((u) => u !== '-'));
    for (const p of numbers) {
      if (p.kind !== 'number') continue;
      for (const m of p.label.matchAll(/\(([^()]+)\)$/g)) {
        const first = m[1].split(',')[0].trim();
        if (units.has(first)) expect(first, p.path).toBe(p.unit);
      }
    }
  });

  it('dimensionless and non-number labels are left alone', () => {
    for (const p of ALL_PARAMS) if (p.kind !== 'number' || p.unit === '-') expect(labelWithUnit(p)).toBe(p.label);
  });
});
