import { describe, expect, it } from 'vitest';
import { RunLog } from '../../src/view/hud.ts';

describe('the on-screen log', () => {
  it('is in time order: the build\'s warnings first, then events and warnings as they happened; a warning that also came as an event is listed once, with its time', () => {
    const msg = 'at t = 17.24 s roll 9.1 deg passed the deck-edge/bilge angle 7.1 deg: the wall-sided hydrostatics no longer hold';
    const log = new RunLog([{ code: 'wave.steepness', message: 'steep' }]);
    // One batch: the worker's events of a tick, the warnings of the same tick after them.
    log.add([{ t: 30, code: 'mooring.line_parted', message: 'line 1 parted' }, { t: 17.24, code: 'restoring.large_angle', message: msg }],
      [{ code: 'restoring.large_angle', message: msg }], 30);
    log.add([], [{ code: 'mooring.anchor_uplift', message: 'uplift' }], 41);
    log.add([{ t: 55, code: 'mooring.line_parted', message: 'line 2 parted' }], [], 55);
    expect(log.entries.map((i) => i.text)).toEqual([
      'warning wave.steepness: steep',
      `t = 17.24 s warning restoring.large_angle: ${msg}`,
      't = 30.00 s mooring.line_parted: line 1 parted',
      't = 41.00 s warning mooring.anchor_uplift: uplift',
      't = 55.00 s mooring.line_parted: line 2 parted',
    ]);
    expect(log.entries.map((i) => i.warning)).toEqual([true, true, false, true, false]);
    expect([log.warnings, log.events]).toEqual([3, 2]);
    // Before: every warning first, then the events ("warnings before events instead of in time order").
    const times = log.entries.map((e) => e.t ?? -Infinity);
    expect([...times].sort((a, b) => a - b)).toEqual(times);
  });

  it('a repeated warning (same code and wording) is listed once', () => {
    const w = { code: 'wave.steepness', message: 'steep' };
    const log = new RunLog([w, { ...w }]);
    log.add([], [{ ...w }], 3);
    expect(log.entries).toHaveLength(1);
  });
});
