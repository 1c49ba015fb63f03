/**
 * The barge in waves, through the public scenario path: very long waves carry it like a cork,
 * small-amplitude response is linear in the amplitude, head seas excite no roll, sway or yaw
 * (symmetry), beam seas roll it, and the CSV carries the wave elevation and loads.
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { expectRel } from '../helpers/tolerance.ts';

function runColumns(scenario: Record<string, unknown>, duration: number, columns: string[]) {
  const r = prepareScenario(scenario);
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('; '));
  const sim = r.value.built.simulation;
  const idx = columns.map((c) => sim.channels.indexOf(c));
  idx.forEach((i, j) => expect(i, columns[j]).toBeGreaterThanOrEqual(0));
  const data: number[][] = columns.map(() => []);
  expect(sim.advance(duration, (row) => idx.forEach((i, j) => data[j].push(row[i])))).toBe(true);
  return { data, sim };
}

/** Peak-to-peak / 2 of the last `n` samples. */
function amplitude(y: number[], n: number): number {
  const tail = y.slice(-n);
  return (Math.max(...tail) - Math.min(...tail)) / 2;
}

const regular = (a: number, T: number, dir: number, extra: Record<string, unknown> = {}) => ({
  sea: { type: 'regular', direction_deg: dir, ramp_s: 3 * T, regular: { amplitude_m: a, period_s: T } },
  damping: { roll_damping_ratio: 0.05 },
  ...extra,
});

describe('the barge in waves', () => {
  it('in very long waves heaves with the surface (z = -zeta at the origin)', () => {
    const T = 30;
    const { data } = runColumns(regular(0.5, T, 180, { environment: { water_depth_m: 2000 }, simulation: { output_interval_s: 0.5 } }), 12 * T, ['z_m', 'wave_elev_m']);
    const [z, zeta] = data;
    const n = Math.round(2 * T / 0.5);
    expectRel(amplitude(z, n), amplitude(zeta, n), 0.03, 0, 'heave amplitude / wave amplitude');
    // In phase with the surface: z (down) + zeta (up) stays small compared with zeta.
    const mismatch = Math.max(...z.slice(-n).map((v, i) => Math.abs(v + zeta[zeta.length - n + i])));
    expect(mismatch).toBeLessThan(0.1 * 0.5);
  });

  it('small-amplitude response scales linearly with the wave amplitude', () => {
    const cols = ['z_m', 'pitch_deg', 'x_m'];
    const a1 = runColumns(regular(0.05, 6, 180), 90, cols).data;
    const a2 = runColumns(regular(0.10, 6, 180), 90, cols).data;
    const n = 200;
    for (let j = 0; j < cols.length - 1; j++) {
      expectRel(amplitude(a2[j], n), 2 * amplitude(a1[j], n), 0.01, 0, `${cols[j]} doubles`);
    }
  });

  it('in head seas roll, sway and yaw stay zero by symmetry, while heave and pitch respond', () => {
    const { data } = runColumns(regular(0.5, 6, 180), 60, ['roll_deg', 'y_m', 'yaw_deg', 'z_m', 'pitch_deg']);
    const [roll, sway, yaw, heave, pitch] = data;
    for (const s of [roll, yaw]) expect(Math.max(...s.map(Math.abs))).toBeLessThan(1e-9);
    expect(Math.max(...sway.map(Math.abs))).toBeLessThan(1e-9);
    expect(amplitude(heave, 200)).toBeGreaterThan(0.05);
    expect(amplitude(pitch, 200)).toBeGreaterThan(0.3);
  });

  it('in beam seas the barge rolls and sways', () => {
    const { data } = runColumns(regular(0.5, 6, 90), 90, ['roll_deg', 'y_m']);
    expect(amplitude(data[0], 200)).toBeGreaterThan(1);
    expect(amplitude(data[1], 200)).toBeGreaterThan(0.05);
  });

  it('the CSV columns carry the wave elevation at the origin and the six wave loads with units', () => {
    const r = prepareScenario(regular(0.5, 6, 180));
    expect(r.ok).toBe(true);
    if (r.ok) {
      expect(r.value.built.simulation.channels).toEqual(expect.arrayContaining(['wave_elev_m', 'wave_X_N', 'wave_Y_N', 'wave_Z_N', 'wave_K_Nm', 'wave_M_Nm', 'wave_N_Nm']));
    }
  });

  it('the same JONSWAP seed gives the same motion bit for bit; another seed differs', () => {
    const s = (seed: number) => ({ sea: { type: 'jonswap', direction_deg: 135, ramp_s: 10, irregular: { hs_m: 2, tp_s: 8, seed, components: 50 } } });
    const a = runColumns(s(1), 30, ['roll_deg', 'z_m']).data;
    const b = runColumns(s(1), 30, ['roll_deg', 'z_m']).data;
    const c = runColumns(s(2), 30, ['roll_deg', 'z_m']).data;
    expect(b).toEqual(a);
    expect(c[1]).not.toEqual(a[1]);
  });
});
