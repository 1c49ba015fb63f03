import { describe, expect, it } from 'vitest';
import { MIN_SPAN, niceStep, tickLabels, yAxisSize, yRange } from '../../src/view/axes.ts';

describe('plot scales', () => {
  it('a flat record at rest gets the unit minimum span, centred, not 0-100', () => {
    const [lo, hi] = yRange(0, 0, MIN_SPAN.m);
    expect(hi - lo).toBeGreaterThanOrEqual(MIN_SPAN.m);
    expect(hi - lo).toBeLessThan(3 * MIN_SPAN.m);
    expect(lo).toBeLessThan(0);
    expect(hi).toBeGreaterThan(0);
  });

  it('the range covers the data with nice ends and room for at least 3 ticks', () => {
    for (const [min, max, unit] of [[-7.6, 7.6, 'deg'], [-30, 30, 'deg'], [-0.5, 0.5, 'm'], [-0.025, 0.013, 'm'], [310, 1900, 'kN'], [2.999, 3.001, 'm']] as const) {
      const [lo, hi] = yRange(min, max, MIN_SPAN[unit]);
      expect(lo).toBeLessThanOrEqual(min);
      expect(hi).toBeGreaterThanOrEqual(max);
      // both ends on one nice step grid with at least 3 grid values in the range
      const onGrid = (v: number, s: number) => Math.abs(v / s - Math.round(v / s)) < 1e-6;
      const steps = [3, 4, 5, 6, 8].map((n) => niceStep(hi - lo, n)).filter((s) => onGrid(lo, s) && onGrid(hi, s) && Math.round((hi - lo) / s) + 1 >= 3);
      expect(steps.length, `${lo}..${hi}`).toBeGreaterThan(0);
      // not absurdly wider than the data (or the minimum span)
      expect(hi - lo).toBeLessThan(2.5 * Math.max(max - min, MIN_SPAN[unit]));
    }
  });

  it('no data gives a finite symmetric range', () => {
    expect(yRange(null, null, 1)).toEqual([-0.5, 0.5]);
    expect(yRange(NaN, 1, 1)).toEqual([-0.5, 0.5]);
  });

  it('tick labels use the decimals of the step and never print -0', () => {
    expect(tickLabels([-0.05, -0.025, 0, 0.025, 0.05])).toEqual(['-0.050', '-0.025', '0.000', '0.025', '0.050']);
    expect(tickLabels([-10, -5, -1e-17, 5])).toEqual(['-10', '-5', '0', '5']);
    expect(tickLabels([0, 500, 1000])).toEqual(['0', '500', '1000']);
  });

  it('the y axis is wide enough for its longest label', () => {
    expect(yAxisSize(['-0.025', '0.000'])).toBeGreaterThan(yAxisSize(['0', '5']));
    expect(yAxisSize(['-0.025'])).toBeGreaterThanOrEqual(6 * 6.6);
  });
});
