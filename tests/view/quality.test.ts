import { describe, expect, it } from 'vitest';
import { AUTO_MIN_PIXELS_PER_CSS_PX, DEFAULT_QUALITY_OPTIONS, QUALITY_LEVELS, QualityController, autoFloorLevel, startLevel } from '../../src/view/quality.ts';

const TOP = QUALITY_LEVELS.length - 1;
const budget = DEFAULT_QUALITY_OPTIONS.budgetMs;
const W = DEFAULT_QUALITY_OPTIONS.window;

/** Feeds n frames of the given time (ms, or a function of the current level). */
function feed(q: QualityController, n: number, ms: number | ((level: number) => number)): void {
  for (let i = 0; i < n; i++) q.frame(typeof ms === 'number' ? ms : ms(q.level));
}

describe('adaptive quality controller', () => {
  it('levels go from cheap to expensive', () => {
    for (let i = 1; i < QUALITY_LEVELS.length; i++) {
      expect(QUALITY_LEVELS[i].pixelScale).toBeGreaterThan(QUALITY_LEVELS[i - 1].pixelScale);
      expect(QUALITY_LEVELS[i].seaSegments).toBeGreaterThan(QUALITY_LEVELS[i - 1].seaSegments);
    }
  });

  it('steps down one level per slow window, to the lowest and no further', () => {
    const q = new QualityController();
    expect(q.level).toBe(TOP);
    feed(q, W - 1, 3 * budget);
    expect(q.level).toBe(TOP); // no decision before a full window
    feed(q, 1, 3 * budget);
    expect(q.level).toBe(TOP - 1);
    feed(q, 10 * W, 3 * budget);
    expect(q.level).toBe(0);
  });

  it('one slow frame in a window does not step down (median)', () => {
    const q = new QualityController();
    for (let i = 0; i < 5 * W; i++) q.frame(i % W === 0 ? 10 * budget : 0.7 * budget);
    expect(q.level).toBe(TOP);
  });

  it('steps up again only after several windows of headroom', () => {
    const q = new QualityController(DEFAULT_QUALITY_OPTIONS, 0);
    feed(q, W * (DEFAULT_QUALITY_OPTIONS.upWindows - 1), 0.2 * budget);
    expect(q.level).toBe(0);
    feed(q, W, 0.2 * budget);
    expect(q.level).toBe(1);
    feed(q, 20 * W, 0.2 * budget);
    expect(q.level).toBe(TOP);
  });

  it('settles on the best level that fits the budget instead of oscillating', () => {
    // Frame time grows with the level: levels 0-1 fit with headroom, level 2 fits, level 3 does not.
    const cost = [0.3, 0.5, 0.8, 1.6].map((f) => f * budget);
    const q = new QualityController();
    const seen: number[] = [];
    for (let i = 0; i < 400; i++) { q.frame(cost[q.level]); if (i % W === W - 1) seen.push(q.level); }
    expect(q.level).toBe(2);
    expect(seen.slice(-10).every((l) => l === 2)).toBe(true);
  });

  it('backs off after an up-step that did not fit', () => {
    // Level 1 fits with headroom, level 2 is too slow: every up-step to 2 is undone, less and less often.
    const cost = [0.3, 0.5, 1.5, 3].map((f) => f * budget);
    const q = new QualityController(DEFAULT_QUALITY_OPTIONS, 1);
    let ups = 0, prev = q.level;
    for (let i = 0; i < 200 * W; i++) {
      q.frame(cost[q.level]);
      if (q.level > prev) ups++;
      prev = q.level;
    }
    expect(q.level).toBeLessThanOrEqual(2);
    // Without back-off it would try every upWindows windows (about 66 times); with it, a handful.
    expect(ups).toBeLessThan(8);
  });

  it('a fixed mode holds its level whatever the frame times; auto resumes adapting', () => {
    const q = new QualityController();
    expect(q.setMode('low')).toBe(QUALITY_LEVELS.findIndex((l) => l.name === 'low'));
    feed(q, 10 * W, 10 * budget);
    expect(q.levelInfo.name).toBe('low');
    q.setMode('auto');
    feed(q, W, 10 * budget);
    expect(q.levelInfo.name).toBe('lowest');
  });

  it('ignores non-finite or negative frame times', () => {
    const q = new QualityController();
    feed(q, 5 * W, NaN);
    feed(q, 5 * W, -1);
    feed(q, 5 * W, Infinity);
    expect(q.level).toBe(TOP);
  });
});

describe('auto quality floor (issue 25: never below half the CSS resolution)', () => {
  it('on a 1x screen auto stops at low (0.55), on a 2x screen it may reach lowest (0.8 device px per CSS px)', () => {
    expect(QUALITY_LEVELS[autoFloorLevel(1)].name).toBe('low');
    expect(QUALITY_LEVELS[autoFloorLevel(2)].name).toBe('lowest');
    for (const r of [0.5, 1, 1.25, 1.5, 2, 3]) {
      const floor = autoFloorLevel(r);
      expect(QUALITY_LEVELS[floor].pixelScale * Math.min(r, 2)).toBeGreaterThanOrEqual(AUTO_MIN_PIXELS_PER_CSS_PX);
      if (floor > 0) expect(QUALITY_LEVELS[floor - 1].pixelScale * Math.min(r, 2)).toBeLessThan(AUTO_MIN_PIXELS_PER_CSS_PX);
    }
  });

  it('slow frames without end step down to the floor and no further; a fixed mode may go below it', () => {
    const q = new QualityController(DEFAULT_QUALITY_OPTIONS, startLevel(true), autoFloorLevel(1));
    feed(q, 20 * W, 10 * budget);
    expect(QUALITY_LEVELS[q.level].pixelScale).toBeGreaterThanOrEqual(AUTO_MIN_PIXELS_PER_CSS_PX);
    expect(q.level).toBe(autoFloorLevel(1));
    q.setMode('lowest');
    expect(q.level).toBe(0);
    q.setMode('auto');
    expect(q.level).toBe(autoFloorLevel(1));
  });
});
