import { expect } from 'vitest';
import bem from '../reference/barge_bem.json';

/** |actual - expected| <= rel * |expected| (+ abs floor). toBeCloseTo is absolute, so use this. */
export function expectRel(actual: number, expected: number, rel: number, abs = 0, what = ''): void {
  const err = Math.abs(actual - expected);
  const tol = rel * Math.abs(expected) + abs;
  if (!(err <= tol)) {
    throw new Error(`${what} expected ${actual} to be within ${rel} relative (+${abs}) of ${expected} (error ${err}, rel ${err / Math.abs(expected)})`);
  }
  expect(err <= tol).toBe(true);
}

/** Smallest signed difference of two angles in degrees, in (-180, 180]. */
export function angleDiffDeg(a: number, b: number): number {
  let d = (a - b) % 360;
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

export interface AmpPhase {
  amp: number[];
  phase_deg: number[];
}

// eslint-disable-next-line @typescript-eslint/no-explicit-any
export const BEM: any = bem;

export const DOFS = ['Surge', 'Sway', 'Heave', 'Roll', 'Pitch', 'Yaw'] as const;

/**
 * Reference frame conversion (done here in the test, never in the file):
 * the file uses x forward, y PORT, z UP, pitch + bow DOWN, yaw + bow to port, and beta_n measured
 * from the bow towards +y (port). The project body frame is x forward, y STARBOARD, z DOWN (a
 * rotation by 180 deg about x), so force and moment components map by
 *   (X, Y, Z, K, M, N)_ned = (X, -Y, -Z, K, -M, -N)_file,
 * and the heading measured towards starboard is beta = -beta_n (mod 360): the file's 90 (waves
 * travelling to port) is our 270, its 180 (head seas) is our 180.
 */
export const FRAME_SIGN = [1, -1, -1, 1, -1, -1] as const;

export function nedBetaDeg(fileBetaDeg: number): number {
  return (360 - fileBetaDeg) % 360;
}

/** Complex value (re, im) in NED of a file amp/phase entry for DOF index d. */
export function fileToNed(amp: number, phaseDeg: number, d: number): [number, number] {
  const ph = (phaseDeg * Math.PI) / 180;
  return [FRAME_SIGN[d] * amp * Math.cos(ph), FRAME_SIGN[d] * amp * Math.sin(ph)];
}

export const SHIP = { L: BEM.ship.L as number, B: BEM.ship.B as number, T: BEM.ship.T as number };
export const RHO: number = BEM.conventions.rho_g[0];
export const G: number = BEM.conventions.rho_g[1];
