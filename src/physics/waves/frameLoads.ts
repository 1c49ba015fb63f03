/**
 * The seakeeping frame of the wave loads (docs/hydrodynamics.md §4.6, issue 25): first-order loads
 * are defined about the vessel's SLOW pose, its pose less the wave-frequency motion that the run's
 * own RAOs predict for the sea (hydro/motionRao.ts). The loads are phased at the slow position,
 * headed at the slow heading psi_lf = psi - psi_wf, and applied in axes turned by psi_lf
 * (body/seakeepingFrame.ts); the vessel model's damping, radiation memory and added mass use the
 * same frame. In the inertial frame these loads are then linear in the waves: no product of the
 * wave-frequency position, roll, pitch or yaw with a wave-frequency load is left, whose mean
 * would be a spurious drift (0.3 m/s in `beam-sea` phased at the actual position; a 45 deg turn
 * in 160 s of an oblique sea headed at the actual yaw), and no lag either, unlike the low-pass
 * filter that issue 11 used (its lagging heading made a head-sea JONSWAP roll parametrically).
 *
 * Allocation-free; every number argument is in an array (V8 boxes doubles passed to calls it
 * does not inline).
 */
import { sincosAt } from '../math/detmath.ts';

/**
 * The wave-frequency motion (unit ramp) from the phases' cosines and sines at the actual
 * position: out = [surge, sway, yaw, yaw rate, surge rate, sway rate] (seakeeping axes), from the prediction
 * coefficients pc, ps (3 per component: surge, sway, yaw; motion = sum pc cos theta + ps sin theta).
 */
export function predictMotion(n: number, omega: Float64Array, ct: Float64Array, st: Float64Array, pc: Float64Array, ps: Float64Array, out: Float64Array): void {
  let x = 0, y = 0, p = 0, pd = 0, xd = 0, yd = 0;
  for (let i = 0; i < n; i++) {
    const c = ct[i], s = st[i], o = 3 * i, w = omega[i];
    x += pc[o] * c + ps[o] * s;
    y += pc[o + 1] * c + ps[o + 1] * s;
    p += pc[o + 2] * c + ps[o + 2] * s;
    xd += w * (ps[o] * c - pc[o] * s);
    yd += w * (ps[o + 1] * c - pc[o + 1] * s);
    pd += w * (ps[o + 2] * c - pc[o + 2] * s);
  }
  out[0] = x; out[1] = y; out[2] = p; out[3] = pd; out[4] = xd; out[5] = yd;
}

/** Largest phase shift handled by the series below (beyond it, a direct sine and cosine). */
const SERIES_MAX = 0.5;

/**
 * Turns the phases from the actual position to the slow one, in place: theta_i += eps_i,
 * eps_i = k_i (d[0] cos psi_i + d[1] sin psi_i) (d: the wave-frequency offset in NED). |eps| <=
 * 0.5 by series to eps^10 (error below 3e-10 of the phasor there, 1e-16 at eps = 0.05), beyond
 * it by a direct sine and cosine (scratch: 3).
 */
export function shiftPhases(n: number, k: Float64Array, cosDir: Float64Array, sinDir: Float64Array, d: Float64Array, ct: Float64Array, st: Float64Array, scratch: Float64Array): void {
  const dx = d[0], dy = d[1];
  if (dx === 0 && dy === 0) return;
  for (let i = 0; i < n; i++) {
    const e = k[i] * (dx * cosDir[i] + dy * sinDir[i]);
    let ce: number, se: number;
    if (Math.abs(e) <= SERIES_MAX) {
      const v = e * e;
      ce = 1 + v * (-0.5 + v * (0.041666666666666664 + v * (-0.001388888888888889 + v * (2.48015873015873e-5 + v * -2.755731922398589e-7))));
      se = e * (1 + v * (-0.16666666666666666 + v * (0.008333333333333333 + v * (-0.0001984126984126984 + v * 2.7557319223985893e-6))));
    } else {
      scratch[2] = e;
      sincosAt(scratch, 2, scratch, 0);
      se = scratch[0]; ce = scratch[1];
    }
    const c = ct[i], s = st[i];
    ct[i] = c * ce - s * se;
    st[i] = s * ce + c * se;
  }
}

/**
 * The six first-order loads (unit ramp) and, with drift coefficients T (3 per component: surge,
 * sway, yaw mean drift per square metre of amplitude), the drift load (squared ramp left to the
 * caller) into out[0..8]: loads = sum cc cos + ss sin; drift 'mean' = sum a^2 T; 'newman' =
 * Re(S_T conj(S_1)) with S_1 = sum a e^{i theta}, S_T = sum a T e^{i theta} (Newman's
 * approximation with the arithmetic mean of T_ii and T_jj: sum_ij a_i a_j (T_i + T_j)/2
 * cos(theta_i - theta_j)). driftMode 0 none, 1 mean, 2 newman.
 */
export function framedLoads(n: number, ct: Float64Array, st: Float64Array, cc: Float64Array, ss: Float64Array, amp: Float64Array, T: Float64Array, driftMode: number, out: Float64Array): void {
  let X = 0, Y = 0, Z = 0, K = 0, M = 0, N = 0;
  for (let i = 0; i < n; i++) {
    const c = ct[i], s = st[i], o = 6 * i;
    X += cc[o] * c + ss[o] * s;
    Y += cc[o + 1] * c + ss[o + 1] * s;
    Z += cc[o + 2] * c + ss[o + 2] * s;
    K += cc[o + 3] * c + ss[o + 3] * s;
    M += cc[o + 4] * c + ss[o + 4] * s;
    N += cc[o + 5] * c + ss[o + 5] * s;
  }
  out[0] = X; out[1] = Y; out[2] = Z; out[3] = K; out[4] = M; out[5] = N;
  let dx = 0, dy = 0, dn = 0;
  if (driftMode === 1) {
    for (let i = 0; i < n; i++) {
      const a2 = amp[i] * amp[i], o = 3 * i;
      dx += a2 * T[o]; dy += a2 * T[o + 1]; dn += a2 * T[o + 2];
    }
  } else if (driftMode === 2) {
    let s1r = 0, s1i = 0, xr = 0, xi = 0, yr = 0, yi = 0, nr = 0, ni = 0;
    for (let i = 0; i < n; i++) {
      const ac = amp[i] * ct[i], as = amp[i] * st[i], o = 3 * i;
      s1r += ac; s1i += as;
      xr += T[o] * ac; xi += T[o] * as;
      yr += T[o + 1] * ac; yi += T[o + 1] * as;
      nr += T[o + 2] * ac; ni += T[o + 2] * as;
    }
    dx = xr * s1r + xi * s1i; dy = yr * s1r + yi * s1i; dn = nr * s1r + ni * s1i;
  }
  out[6] = dx; out[7] = dy; out[8] = dn;
}

/**
 * shiftPhases and then framedLoads in one pass over the components (the same operations in the
 * same order, so the same bits; the shifted phases are not written back): the loads and drift of
 * the phases (ct, st) at the actual position turned by the frame's offset d to the slow one.
 */
export function shiftedLoads(n: number, k: Float64Array, cosDir: Float64Array, sinDir: Float64Array, d: Float64Array, ct: Float64Array, st: Float64Array, cc: Float64Array, ss: Float64Array, amp: Float64Array, T: Float64Array, driftMode: number, scratch: Float64Array, out: Float64Array): void {
  const dx = d[0], dy = d[1];
  if (dx === 0 && dy === 0) { framedLoads(n, ct, st, cc, ss, amp, T, driftMode, out); return; }
  let X = 0, Y = 0, Z = 0, K = 0, M = 0, N = 0;
  let s1r = 0, s1i = 0, xr = 0, xi = 0, yr = 0, yi = 0, nr = 0, ni = 0;
  const newman = driftMode === 2;
  for (let i = 0; i < n; i++) {
    const e = k[i] * (dx * cosDir[i] + dy * sinDir[i]);
    let ce: number, se: number;
    if (Math.abs(e) <= SERIES_MAX) {
      const v = e * e;
      ce = 1 + v * (-0.5 + v * (0.041666666666666664 + v * (-0.001388888888888889 + v * (2.48015873015873e-5 + v * -2.755731922398589e-7))));
      se = e * (1 + v * (-0.16666666666666666 + v * (0.008333333333333333 + v * (-0.0001984126984126984 + v * 2.7557319223985893e-6))));
    } else {
      scratch[2] = e;
      sincosAt(scratch, 2, scratch, 0);
      se = scratch[0]; ce = scratch[1];
    }
    const c0 = ct[i], s0 = st[i];
    const c = c0 * ce - s0 * se;
    const s = s0 * ce + c0 * se;
    const o = 6 * i;
    X += cc[o] * c + ss[o] * s;
    Y += cc[o + 1] * c + ss[o + 1] * s;
    Z += cc[o + 2] * c + ss[o + 2] * s;
    K += cc[o + 3] * c + ss[o + 3] * s;
    M += cc[o + 4] * c + ss[o + 4] * s;
    N += cc[o + 5] * c + ss[o + 5] * s;
    if (newman) {
      const ac = amp[i] * c, as = amp[i] * s, q = 3 * i;
      s1r += ac; s1i += as;
      xr += T[q] * ac; xi += T[q] * as;
      yr += T[q + 1] * ac; yi += T[q + 1] * as;
      nr += T[q + 2] * ac; ni += T[q + 2] * as;
    }
  }
  out[0] = X; out[1] = Y; out[2] = Z; out[3] = K; out[4] = M; out[5] = N;
  let ddx = 0, ddy = 0, ddn = 0;
  if (driftMode === 1) {
    for (let i = 0; i < n; i++) {
      const a2 = amp[i] * amp[i], o = 3 * i;
      ddx += a2 * T[o]; ddy += a2 * T[o + 1]; ddn += a2 * T[o + 2];
    }
  } else if (newman) {
    ddx = xr * s1r + xi * s1i; ddy = yr * s1r + yi * s1i; ddn = nr * s1r + ni * s1i;
  }
  out[6] = ddx; out[7] = ddy; out[8] = ddn;
}
