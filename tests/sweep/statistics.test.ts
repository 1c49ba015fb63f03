import { describe, expect, it } from 'vitest';
import {
  caseStatistics, channelStatistics, firstIndexAtOrAfter, isSignificantChannel, SeriesRecorder,
} from '../../src/physics/sweep/statistics.ts';
import { runCase } from '../../src/physics/sweep/runCase.ts';
import { runRaoCase } from '../../src/physics/analysis/rao.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { expectRel } from '../helpers/tolerance.ts';

const expectRelativeClose = (a: number, e: number, rtol: number) => expectRel(a, e, rtol);

describe('channel statistics against hand computations', () => {
  it('a five-sample series: mean, population std, min, max, the interpolated mean upcrossings', () => {
    const t = [0, 1, 2, 3, 4, 5, 6];
    const x = [2, 0, 4, 1, 3, -1, 5];
    // mean 14/7 = 2; deviations 0,-2,2,-1,1,-3,3: sum of squares 28 -> std sqrt(4) = 2.
    const s = channelStatistics(t, x, 0, 7, 100);
    expect(s.mean).toBe(2);
    expect(s.std).toBe(2);
    expect(s.min).toBe(-1);
    expect(s.max).toBe(5);
    // Upcrossings of 2 (a < 0 <= b of x - 2): 0 -> 4 between t 1 and 2 at 1.5; 1 -> 3 between 3 and 4 at 3.5;
    // -1 -> 5 between 5 and 6 at 5.5. Tz = (5.5 - 1.5) / 2 = 2.
    expect(s.upcrossings).toBe(3);
    expect(s.tz).toBe(2);
    // mpm over 100 s: N = 100 / 2 = 50 cycles: 2 + 2 sqrt(2 ln 50).
    expectRelativeClose(s.mpm!, 2 + 2 * Math.sqrt(2 * Math.log(50)), 1e-15);
  });

  it('a window starts at the first row at or after from_s; an empty or constant window has no period', () => {
    const t = [0, 0.5, 1, 1.5, 2];
    expect(firstIndexAtOrAfter(t, 5, 1)).toBe(2);
    expect(firstIndexAtOrAfter(t, 5, 1 - 1e-12)).toBe(2);
    expect(firstIndexAtOrAfter(t, 5, 9)).toBe(5);
    const c = channelStatistics(t, [3, 3, 3, 3, 3], 0, 5, 100);
    expect([c.mean, c.std, c.tz, c.mpm]).toEqual([3, 0, null, null]);
    expect(channelStatistics(t, [1, 2, 1, 1, 1], 0, 5, 100).tz).toBe(null); // one upcrossing only
    expect(channelStatistics(t, [1, 2, 1, 2, 1], 0, 5, 100).tz).toBe(1);
    expect(Number.isNaN(channelStatistics(t, [1], 0, 0, 1).mean)).toBe(true);
  });

  it('a sampled sine over whole periods: std a/sqrt 2, tz the period, mpm the Rayleigh value', () => {
    const T = 8, a = 1.7, m = -0.4, dt = 0.05, n = Math.round(20 * T / dt);
    const t = Array.from({ length: n }, (_, i) => i * dt);
    const x = t.map((ti) => m + a * Math.sin(2 * Math.PI * ti / T + 0.3));
    const s = channelStatistics(t, x, 0, n, 10800);
    expectRelativeClose(s.mean, m, 1e-12);
    expectRelativeClose(s.std, a / Math.SQRT2, 1e-12);
    expectRelativeClose(s.tz!, T, 1e-6);
    expectRelativeClose(s.mpm!, m + (a / Math.SQRT2) * Math.sqrt(2 * Math.log(10800 / s.tz!)), 1e-12);
  });

  it('the case columns: sig (4 std) for elevations and motions only, status max only, tension over MBL per line', () => {
    const channels = ['t_s', 'z_m', 'wave_elev_m', 'wave_Z_N', 'line1_tension_kN', 'line1_status', 'line2_tension_kN'];
    const rec = new SeriesRecorder(channels.length, 2);
    for (let i = 0; i < 9; i++) rec.push([i, (i % 2) * 2, i % 3, 5, 100 + i, i === 7 ? 2 : 0, 50]);
    const out = caseStatistics({ channels, columns: rec.views(), count: rec.count, from_s: 1, mpmDuration_s: 3600, lines: [{ stem: 'line1', mbl_N: 500e3 }, { stem: 'line2', mbl_N: 250e3 }] });
    expect(out.rows).toBe(8);
    const v = out.values;
    // z over rows 1..8: 2,0,2,0,2,0,2,0: mean 1, std 1.
    expect(v.z_m_mean).toBe(1);
    expect(v.z_m_std).toBe(1);
    expect(v.z_m_sig).toBe(4);
    expect(v.wave_elev_m_sig).toBe(4 * v.wave_elev_m_std!);
    expect('wave_Z_N_sig' in v).toBe(false);
    expect(v.wave_Z_N_std).toBe(0);
    expect(v.line1_status_max).toBe(2);
    expect('line1_status_mean' in v).toBe(false);
    expect(v.line1_tension_kN_max_over_mbl).toBe(108 * 1000 / 500e3);
    expect(v.line2_tension_kN_max_over_mbl).toBe(50 * 1000 / 250e3);
    expect(isSignificantChannel('roll_deg')).toBe(true);
    expect(isSignificantChannel('t_s')).toBe(false);
  });
});

describe('a sweep case in a regular sea', () => {
  it('heave std = |heave RAO| x wave amplitude / sqrt 2 within 1 % (the RAO from the frequency domain of the same model)', () => {
    const base = presetScenario('head-sea')!;
    const omega = 2 * Math.PI / 7;
    const rao = runRaoCase(base, 180, omega, { amplitude: 0.05 });
    expect(rao.ok).toBe(true);
    if (!rao.ok) return;
    const r = rao.value;
    const heaveRao = Math.hypot(r.frequencyDomain.re[2], r.frequencyDomain.im[2]);
    // The RAO case's own scenario (settled after the ramp: statistics from the fit window).
    const c = runCase(r.scenario, { from_s: r.windowStart, mpmDuration_s: 10800 });
    expect(c.status).toBe('ok');
    const expected = heaveRao * 0.05 / Math.SQRT2;
    expect(Math.abs(c.stats.z_m_std! / expected - 1)).toBeLessThan(0.01);
    expectRelativeClose(c.stats.z_m_tz!, 7, 1e-3);
    expectRelativeClose(c.stats.z_m_sig!, 4 * c.stats.z_m_std!, 1e-15);
  }, 60_000);

  it('statistics start after the sea\'s start-up ramp; a window past the end fails the case with its reason', () => {
    const s = presetScenario('wave-mooring')!;
    (s.simulation as Record<string, unknown>).duration_s = 40;
    const c = runCase(s);
    expect(c.status).toBe('ok');
    expect(c.from_s).toBe(22);
    expect(c.rows).toBe(Math.round((40 - 22) / 0.05) + 1);
    const late = runCase(s, { from_s: 50, mpmDuration_s: 10800 });
    expect(late.status).toBe('failed');
    expect(late.error).toMatch(/window starts at 50 s.*end of the run \(40 s\)/);
  });
});
