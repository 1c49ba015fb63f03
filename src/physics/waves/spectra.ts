/**
 * Wave spectra in the DNV-RP-C205 forms (omega in rad/s, one-sided, S in m^2 s/rad),
 * omega_p = 2 pi / Tp, Hs = 4 sqrt(m0).
 */
import { exp, log, pow } from '../math/detmath';

/** Pierson-Moskowitz: S = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w/wp)^-4). */
export function pmSpectrum(omega: number, hs: number, tp: number): number {
  if (!(omega > 0)) return 0;
  const wp = (2 * Math.PI) / tp;
  const r = wp / omega;
  const r4 = r * r * r * r;
  return (5 / 16) * hs * hs * wp * wp * wp * wp * pow(omega, -5) * exp(-1.25 * r4);
}

/**
 * JONSWAP (DNV): S = A_gamma S_PM gamma^exp(-(w-wp)^2/(2 sigma^2 wp^2)), A_gamma = 1 - 0.287 ln gamma,
 * sigma = 0.07 (w <= wp), 0.09 (w > wp). gamma = 1 gives PM exactly.
 */
export function jonswapSpectrum(omega: number, hs: number, tp: number, gamma: number): number {
  const spm = pmSpectrum(omega, hs, tp);
  if (gamma === 1) return spm;
  const wp = (2 * Math.PI) / tp;
  const sigma = omega <= wp ? 0.07 : 0.09;
  const d = (omega - wp) / (sigma * wp);
  return (1 - 0.287 * log(gamma)) * spm * pow(gamma, exp(-0.5 * d * d));
}

/** DNV-RP-C205 recommended peak enhancement factor from Tp/sqrt(Hs). */
export function dnvGamma(hs: number, tp: number): number {
  const r = tp / Math.sqrt(hs);
  if (r <= 3.6) return 5;
  if (r >= 5) return 1;
  return exp(5.75 - 1.15 * r);
}

/**
 * Spectral moment m_n = int_lo^hi w^n S(w) dw by composite Simpson's rule (n steps, made even).
 */
export function spectralMoment(
  S: (omega: number) => number,
  n: number,
  omegaLo: number,
  omegaHi: number,
  steps: number = 4000,
): number {
  const m = steps % 2 === 0 ? steps : steps + 1;
  const h = (omegaHi - omegaLo) / m;
  let sum = 0;
  for (let i = 0; i <= m; i++) {
    const w = omegaLo + i * h;
    const f = w > 0 ? pow(w, n) * S(w) : 0;
    sum += f * (i === 0 || i === m ? 1 : i % 2 === 1 ? 4 : 2);
  }
  return (sum * h) / 3;
}

/** Fraction of the PM spectrum's m0 below omega (closed form): exp(-5/4 (wp/w)^4). */
export function pmCumulativeFraction(omega: number, tp: number): number {
  if (!(omega > 0)) return 0;
  const r = (2 * Math.PI) / tp / omega;
  return exp(-1.25 * r * r * r * r);
}
