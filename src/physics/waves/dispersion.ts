/**
 * Linear (Airy) dispersion relation omega^2 = g k tanh(k h), for any depth h (h = Infinity is
 * deep water, where k = omega^2/g exactly).
 */
import { pow, sinh, tanh } from '../math/detmath';

export const G_DEFAULT = 9.81;

/**
 * Wave number k (rad/m) for angular frequency omega (rad/s) in water of depth h (m).
 * Deep-water limit is exact: if h is Infinity, or tanh(k0 h) rounds to 1 (k0 h > ~19), k = omega^2/g.
 * Otherwise Newton's method on F(x) = x tanh x - y, x = k h, y = omega^2 h / g, started from the
 * explicit Fenton-McKee approximation (1-2 % error), converging to machine precision in 2-4 steps.
 */
export function waveNumber(omega: number, h: number, g: number = G_DEFAULT): number {
  if (!(omega > 0)) return 0;
  const k0 = (omega * omega) / g;
  if (h === Infinity || k0 * h > 20) return k0; // tanh(20) == 1 in double precision
  if (!(h > 0)) return NaN;
  const y = k0 * h;
  // Fenton & McKee (1990): k h ~ y * coth(y^(3/4))^(2/3)
  let x = y * pow(1 / tanh(pow(y, 0.75)), 2 / 3);
  for (let it = 0; it < 50; it++) {
    const th = tanh(x);
    const f = x * th - y;
    const fp = th + x * (1 - th * th);
    const dx = f / fp;
    x -= dx;
    if (Math.abs(dx) <= 1e-15 * x) break;
  }
  return x / h;
}

/** Angular frequency (rad/s) of a wave with wave number k (rad/m) in depth h (m). */
export function omegaFromK(k: number, h: number, g: number = G_DEFAULT): number {
  if (!(k > 0)) return 0;
  const th = h === Infinity ? 1 : tanh(k * h);
  return Math.sqrt(g * k * th);
}

/** Wavelength (m) of a wave of period T (s) in depth h (m). */
export function wavelengthFromPeriod(T: number, h: number, g: number = G_DEFAULT): number {
  return (2 * Math.PI) / waveNumber((2 * Math.PI) / T, h, g);
}

/** Period (s) of a wave of wavelength lambda (m) in depth h (m). */
export function periodFromWavelength(lambda: number, h: number, g: number = G_DEFAULT): number {
  return (2 * Math.PI) / omegaFromK((2 * Math.PI) / lambda, h, g);
}

/** Phase speed omega/k (m/s). */
export function phaseSpeed(omega: number, h: number, g: number = G_DEFAULT): number {
  return omega / waveNumber(omega, h, g);
}

/** Group speed (m/s): c/2 (1 + 2kh / sinh 2kh); deep water c/2. */
export function groupSpeed(omega: number, h: number, g: number = G_DEFAULT): number {
  const k = waveNumber(omega, h, g);
  const c = omega / k;
  const kh2 = 2 * k * h;
  if (h === Infinity || kh2 > 700) return c / 2;
  return (c / 2) * (1 + kh2 / sinh(kh2));
}
