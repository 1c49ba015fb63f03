import { describe, expect, it } from 'vitest';
import { logEntries } from '../../src/view/hud.ts';

describe('the on-screen log', () => {
  it('a warning that also came as an event is listed once, with its time', () => {
    const msg = 'at t = 17.24 s roll 9.1 deg passed the deck-edge/bilge angle 7.1 deg: the wall-sided hydrostatics no longer hold';
    const items = logEntries(
      [{ code: 'wave.steepness', message: 'steep' }, { code: 'restoring.large_angle', message: msg }],
      [{ t: 17.24, code: 'restoring.large_angle', message: msg }, { t: 30, code: 'mooring.parted', message: 'line 1 parted' }],
    );
    expect(items.map((i) => i.text)).toEqual([
      'warning wave.steepness: steep',
      `t = 17.24 s warning restoring.large_angle: ${msg}`,
      't = 30.00 s mooring.parted: line 1 parted',
    ]);
    expect(items.map((i) => i.warning)).toEqual([true, true, false]);
  });

  it('a repeated warning (same code and wording) is listed once', () => {
    const w = { code: 'wave.steepness', message: 'steep' };
    expect(logEntries([w, { ...w }], [])).toHaveLength(1);
  });
});
