/**
 * Far-field mean wave drift from the solver's own source strengths (issue 25): the Kochin functions
 * of the diffraction and radiation problems, and from them the mean drift force (Maruo) and yaw
 * moment (Newman), in deep water or finite depth, as a Hermitian quadratic form in the body's motion (the form of
 * hydro/database.ts MeanDriftForm, here in Capytaine's axes and conventions; hydro/convention.ts
 * driftFormToSeakeep turns it into Seakeep's):
 *   F_d = Re(v^H Q_d v), v = [1, xi_1 .. xi_6] (xi: the motion RAO per m of wave amplitude).
 *
 * Kochin functions (Capytaine's normalisation, so the form is the one scripts/bem/drift.py makes
 * from Capytaine's sources): with the solver's sigma (phi = int sigma (1/r + ...) dS, while
 * Capytaine's G is -1/(4 pi r) + ...: sigma_c = -4 pi sigma) and S(theta) = sum over every panel
 * (images and lid included) of sigma a f(z) e^{-i k (x cos theta + y sin theta)}, f = e^{k z} (deep
 * water) or cosh(k (z + h)) / cosh(k h),
 *   H_diffraction = -S_diffraction,   H_j = i omega S_j
 * (Capytaine's radiation problem has the normal velocity -i omega n_j per unit motion, the solver's
 * n_j per unit velocity). With H_tot = i (H_diffraction + sum_j xi_j H_j), beta the wave direction:
 *   F_x = -2 pi rho omega cos(beta) Im H_tot(beta) - 2 pi rho k^2 int |H_tot|^2 cos(theta) dtheta
 *   F_y = -2 pi rho omega sin(beta) Im H_tot(beta) - 2 pi rho k^2 int |H_tot|^2 sin(theta) dtheta
 *   M_z = (2 pi rho omega / k) Re H_tot'(beta) - 2 pi rho k int Im(conj(H_tot) H_tot') dtheta
 * (Maruo 1960; Newman 1967; the same far-field expressions as Capytaine's
 * far_field_mean_drift_force). In depth h the integral terms' 2 pi rho k^2 becomes
 * 2 pi rho k^2 tanh(k h) C / (2 C_g) (and the yaw integral's 2 pi rho k that over k), with k the
 * finite-depth wave number. The theta-derivative is analytic; the integrals are periodic
 * trapezoid sums, exact for the trigonometric polynomial the integrand is once the angles exceed
 * its bandwidth 2 k R (R: the largest horizontal distance of a panel from the origin).
 */
import { cos, exp, sin } from '../math/detmath.ts';

export interface KochinDriftInput {
  readonly omega: number;
  /** Wave number (rad/m): omega^2 / g in deep water, else the root of omega^2 = g k tanh(k h). */
  readonly k: number;
  /** Water depth (m), Infinity for deep water. */
  readonly depth: number;
  readonly g: number;
  readonly rho: number;
  /** Capytaine wave directions (rad) of the diffraction problems. */
  readonly headings: readonly number[];
  /** Every panel (images and lid included): centroids [3 q ..], areas [q]. */
  readonly centres: Float64Array;
  readonly areas: Float64Array;
  /** The solver's sources, complex interleaved, [p][2 q]: p = 0 .. 5 radiation, 6 + h diffraction. */
  readonly sigma: Float64Array;
}

/** Numbers per frequency of a drift form: rrRe, rrIm (3 x 36 each), q00 (3 nh), q0nRe, q0nIm (3 nh 6 each). */
export function driftFormSize(nh: number): number {
  return 216 + 3 * nh + 36 * nh;
}

/** Angles of the trapezoid sums (a multiple of 8, at least 96): beyond the integrand's bandwidth 2 k R. */
export function kochinAngleCount(k: number, radius: number): number {
  return Math.max(96, 8 * Math.ceil((2.5 * k * radius + 48) / 8));
}

/**
 * The drift form of one frequency in Capytaine's conventions, layout (d = surge, sway, yaw):
 *   [0, 108) rrRe[d * 36 + m * 6 + n], [108, 216) rrIm, then q00[d * nh + h],
 *   then q0nRe[(d * nh + h) * 6 + n], then q0nIm.
 */
export function kochinDriftForm(inp: KochinDriftInput): Float64Array {
  const { omega, k, rho, headings, centres: c, areas: a, depth: h, g } = inp;
  const N = a.length, nh = headings.length;
  let radius = 0;
  for (let q = 0; q < N; q++) radius = Math.max(radius, Math.sqrt(c[3 * q] * c[3 * q] + c[3 * q + 1] * c[3 * q + 1]));
  const nt = kochinAngleCount(k, radius);
  const angles = new Float64Array(nt + nh);
  for (let t = 0; t < nt; t++) angles[t] = (2 * Math.PI * t) / nt;
  for (let h = 0; h < nh; h++) angles[nt + h] = headings[h];
  const nAng = angles.length;
  const { H, dH } = kochinFunctions(inp, angles);
  // H is kept as [a][t] for a = 0 (diffraction of the heading in hand) .. 6 (radiation DOFs).
  const Hr = new Float64Array(7 * nAng), Hi = new Float64Array(7 * nAng);
  const dHr = new Float64Array(7 * nAng), dHi = new Float64Array(7 * nAng);
  for (let j = 0; j < 6; j++) for (let t = 0; t < nAng; t++) {
    const o = 2 * (j * nAng + t), a1 = (1 + j) * nAng + t;
    Hr[a1] = H[o]; Hi[a1] = H[o + 1]; dHr[a1] = dH[o]; dHi[a1] = dH[o + 1];
  }
  const out = new Float64Array(driftFormSize(nh));
  const dth = (2 * Math.PI) / nt;
  // The integral terms' factor: 2 pi rho k^2 in deep water; in depth h, with k0 = omega^2 / g,
  // 2 pi rho k (k0 h)^2 / (h ((k h)^2 - (k0 h)^2 + k0 h)) (= 2 pi rho k^2 tanh(k h) C / (2 C_g)).
  const k0 = (omega * omega) / g;
  const kh = k * h, k0h = k0 * h;
  const coef2 = Number.isFinite(h) ? (2 * Math.PI * rho * k * k0h * k0h) / (h * (kh * kh - k0h * k0h + k0h)) : 2 * Math.PI * rho * k * k;
  const cx = -coef2 * dth, cn = -(coef2 / k) * dth;
  const cosT = new Float64Array(nt), sinT = new Float64Array(nt);
  for (let t = 0; t < nt; t++) { cosT[t] = cos((2 * Math.PI * t) / nt); sinT[t] = sin((2 * Math.PI * t) / nt); }
  // The integral parts Qx, Qy (conj(H_a) H_b cos, sin) and Qn ((G - G^H) / 2i, G_ab = conj(H_a) dH_b) of a, b in 0..6.
  const Qx = new Float64Array(98), Qy = new Float64Array(98), G = new Float64Array(98);
  const quad = (aFrom: number) => {
    for (let i = aFrom; i < 7; i++) for (let j = 0; j < 7; j++) {
      let xr = 0, xi = 0, yr = 0, yi = 0, gr = 0, gi = 0;
      const oi = i * nAng, oj = j * nAng;
      for (let t = 0; t < nt; t++) {
        // conj(H_i) H_j
        const pr = Hr[oi + t] * Hr[oj + t] + Hi[oi + t] * Hi[oj + t];
        const pi = Hr[oi + t] * Hi[oj + t] - Hi[oi + t] * Hr[oj + t];
        xr += pr * cosT[t]; xi += pi * cosT[t]; yr += pr * sinT[t]; yi += pi * sinT[t];
        gr += Hr[oi + t] * dHr[oj + t] + Hi[oi + t] * dHi[oj + t];
        gi += Hr[oi + t] * dHi[oj + t] - Hi[oi + t] * dHr[oj + t];
      }
      const o = 2 * (i * 7 + j);
      Qx[o] = cx * xr; Qx[o + 1] = cx * xi; Qy[o] = cx * yr; Qy[o + 1] = cx * yi; G[o] = gr; G[o + 1] = gi;
    }
  };
  // (G - G^H) / 2i at (i, j): G_ij - conj(G_ji) = (gr_ij - gr_ji) + i (gi_ij + gi_ji); / 2i.
  const qn = (i: number, j: number): [number, number] => {
    const o = 2 * (i * 7 + j), p = 2 * (j * 7 + i);
    const re = G[o] - G[p], im = G[o + 1] + G[p + 1];
    return [cn * im / 2, -cn * re / 2];
  };
  // The radiation block (rows and columns 1..6) needs no diffraction: once.
  quad(1);
  for (let d = 0; d < 3; d++) for (let m = 0; m < 6; m++) for (let n = 0; n < 6; n++) {
    const o = 2 * ((1 + m) * 7 + 1 + n);
    const [re, im] = d === 0 ? [Qx[o], Qx[o + 1]] : d === 1 ? [Qy[o], Qy[o + 1]] : qn(1 + m, 1 + n);
    out[d * 36 + m * 6 + n] = re;
    out[108 + d * 36 + m * 6 + n] = im;
  }
  const q00 = 216, q0r = 216 + 3 * nh, q0i = q0r + 18 * nh;
  for (let h = 0; h < nh; h++) {
    const beta = headings[h];
    for (let t = 0; t < nAng; t++) {
      const o = 2 * ((6 + h) * nAng + t);
      Hr[t] = H[o]; Hi[t] = H[o + 1]; dHr[t] = dH[o]; dHi[t] = dH[o + 1];
    }
    quad(0);
    // Row 0 also needs column 0's partners: quad(0) filled rows 0..6; rows 1..6, column 0 too.
    const tb = nt + h; // the heading itself
    const cb = cos(beta), sb = sin(beta);
    for (let d = 0; d < 3; d++) {
      // lin_a = -2 pi rho omega cos(beta) H_a(beta) (x), sin (y); (2 pi rho omega / k) i dH_a(beta) (yaw).
      const lin = (aa: number): [number, number] => {
        const hr = Hr[aa * nAng + tb], hi = Hi[aa * nAng + tb];
        if (d === 0) return [-2 * Math.PI * rho * omega * cb * hr, -2 * Math.PI * rho * omega * cb * hi];
        if (d === 1) return [-2 * Math.PI * rho * omega * sb * hr, -2 * Math.PI * rho * omega * sb * hi];
        const f = (2 * Math.PI * rho * omega) / k;
        return [-f * dHi[aa * nAng + tb], f * dHr[aa * nAng + tb]];
      };
      const quadAt = (i: number, j: number): [number, number] => {
        const o = 2 * (i * 7 + j);
        return d === 0 ? [Qx[o], Qx[o + 1]] : d === 1 ? [Qy[o], Qy[o + 1]] : qn(i, j);
      };
      out[q00 + d * nh + h] = quadAt(0, 0)[0] + lin(0)[0];
      for (let n = 0; n < 6; n++) {
        const [qr, qi] = quadAt(0, 1 + n);
        const [lr, li] = lin(1 + n);
        out[q0r + (d * nh + h) * 6 + n] = qr + lr / 2;
        out[q0i + (d * nh + h) * 6 + n] = qi + li / 2;
      }
    }
  }
  return out;
}

/**
 * The Kochin functions of every problem (p = 0 .. 5 radiation, 6 + h diffraction) and their
 * theta-derivatives at the angles, complex interleaved [p][t], in Capytaine's normalisation.
 */
export function kochinFunctions(inp: KochinDriftInput, angles: ArrayLike<number>): { H: Float64Array; dH: Float64Array } {
  const { omega, k, centres: c, areas: a, sigma, depth: h } = inp;
  const N = a.length, np = 6 + inp.headings.length, nAng = angles.length;
  const S = new Float64Array(2 * np * nAng), dS = new Float64Array(2 * np * nAng);
  // The vertical profile: e^{k z}, or cosh(k (z + h)) / cosh(k h) in finite depth (e^{k z} once
  // k h >= 20, as Capytaine: there they agree to e^{-40}).
  const depth = new Float64Array(N);
  for (let q = 0; q < N; q++) {
    const z = c[3 * q + 2];
    depth[q] = a[q] * (Number.isFinite(h) && k * h < 20 ? (exp(k * z) + exp(-k * (z + 2 * h))) / (1 + exp(-2 * k * h)) : exp(k * z));
  }
  for (let t = 0; t < nAng; t++) {
    const ct = cos(angles[t]), st = sin(angles[t]);
    for (let q = 0; q < N; q++) {
      const x = c[3 * q], y = c[3 * q + 1];
      const ph = -k * (x * ct + y * st);
      const er = depth[q] * cos(ph), ei = depth[q] * sin(ph);
      // d/dtheta e^{i ph} = i (dph/dtheta) e^{i ph}, dph/dtheta = -k (-x sin + y cos)
      const dph = -k * (-x * st + y * ct);
      const der = -dph * ei, dei = dph * er;
      for (let p = 0; p < np; p++) {
        const sr = sigma[2 * (p * N + q)], si = sigma[2 * (p * N + q) + 1];
        if (sr === 0 && si === 0) continue;
        const o = 2 * (p * nAng + t);
        S[o] += sr * er - si * ei; S[o + 1] += sr * ei + si * er;
        dS[o] += sr * der - si * dei; dS[o + 1] += sr * dei + si * der;
      }
    }
  }
  // H_j = i omega S_j (radiation), H_diffraction = -S (the same factors for the derivatives).
  for (let p = 0; p < np; p++) for (let t = 0; t < nAng; t++) {
    const o = 2 * (p * nAng + t);
    for (const A of [S, dS]) {
      const r = A[o], i = A[o + 1];
      if (p < 6) { A[o] = -omega * i; A[o + 1] = omega * r; } else { A[o] = -r; A[o + 1] = -i; }
    }
  }
  return { H: S, dH: dS };
}
