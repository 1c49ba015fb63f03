/**
 * The radiation memory by direct convolution (docs/hydrodynamics.md §4.4): the reference for the
 * state-space fit in tests and a selectable option (`hydrodynamics.radiation = "convolution"`).
 *   mu_i(t) = sum_j int_{t - T_K}^{t} K_ij(t - tau) nu_j(tau) d tau,
 * K_ij(t) = (2/pi) int B_ij cos(omega t) d omega (cosineTransformKernels), tabulated every DT_K up
 * to T_K and interpolated linearly. nu is stored at the end of every accepted step (afterStepAt).
 * Between those samples nu is the cubic through the four nearest (a quadratic at the first steps),
 * and the integral over each step is a 3-point Gauss-Legendre rule: fourth order in omega h, where
 * the trapezoid over the samples was second order and left the time domain's motion 1 % off its
 * own kernel's RAO at the default step of a 6 s sea (docs/hydrodynamics.md §4.6). A closed step's
 * nodes (time and weighted nu) are made once, when the sample after it arrives (the cubic centred
 * on it); the last closed step and the open one up to the evaluation time, with the current nu as
 * the cubic's last point, per evaluation. Cost grows with the history length (nodes x pairs per
 * evaluation): this is the slow, simple reference, not the default.
 */
import type { ForceModel, ModelWarning, SimulationEvent } from '../body/forceModel.ts';
import type { HydroDatabase } from './database.ts';
import { NEGLIGIBLE_PAIR, cosineTransformKernels } from './radiationFit.ts';
import { cos, sin } from '../math/detmath.ts';
import { FRAME_SIZE, aboutSlowPointInPlace, bodyToSeakeeping, seakeepingRotation, seakeepingToBodyInPlace } from '../body/seakeepingFrame.ts';

export const DT_K = 0.01;
const INV_DT_K = 1 / DT_K;

/** Gauss-Legendre nodes on [0, 1] and weights (summing to 1): 3 points, exact to degree 5. */
const GAUSS_S = [0.5 - Math.sqrt(15) / 10, 0.5, 0.5 + Math.sqrt(15) / 10] as const;
const GAUSS_W = [5 / 18, 8 / 18, 5 / 18] as const;
const NG = GAUSS_S.length;
/** Samples kept for the interpolating cubic. */
const WINDOW = 4;

export interface ConvolutionOptions {
  /** Kernel length T_K (s), default 40. */
  readonly kernelLength_s?: number;
  /** History capacity (steps); the oldest beyond T_K are dropped. Default 100000. */
  readonly capacity?: number;
}

export class ConvolutionRadiation implements ForceModel {
  readonly id = 'radiation';
  readonly channels: readonly string[] = [];
  readonly warnings: ModelWarning[] = [];
  readonly kernelLength: number;
  /** Significant pairs and their kernels on the grid k DT_K. */
  readonly pairI: Int32Array;
  readonly pairJ: Int32Array;
  /** The pairs' kernels interleaved: K_p(n DT_K) at n * pairs + p (one node's lookups are adjacent). */
  private readonly kernel: Float64Array;
  private readonly nK: number;
  private readonly nP: number;
  /** Ring of the closed steps' Gauss nodes: time, and weight x step x nu (6 per node). */
  private readonly capNodes: number;
  private readonly nodeT: Float64Array;
  private readonly nodeWV: Float64Array;
  private nodeHead = 0;
  private nodeCount = 0;
  /** The last WINDOW samples of nu (oldest first) and how many there are. */
  private readonly winT = new Float64Array(WINDOW);
  private readonly winV = new Float64Array(WINDOW * 6);
  private winCount = 0;
  /** Scratch: the tail's stencil, its nodes, the Lagrange weights, the pairs' sums. */
  private readonly stT = new Float64Array(WINDOW);
  private readonly stV = new Float64Array(WINDOW * 6);
  private readonly tailT = new Float64Array(2 * NG);
  private readonly tailWV = new Float64Array(2 * NG * 6);
  private readonly lw = new Float64Array(WINDOW);
  private readonly span = new Float64Array(2);
  private readonly sums: Float64Array;

  constructor(db: HydroDatabase, opts: ConvolutionOptions = {}) {
    this.kernelLength = opts.kernelLength_s ?? 40;
    this.nK = Math.ceil(this.kernelLength / DT_K) + 1;
    const mag = new Float64Array(36);
    for (let p = 0; p < 36; p++) {
      for (let k = 0; k < db.omega.length; k++) {
        const kr = db.radiationDamping[k][p], ki = db.omega[k] * (db.addedMass[k][p] - db.addedMassInfinite[p]);
        mag[p] = Math.max(mag[p], Math.sqrt(kr * kr + ki * ki));
      }
    }
    const I: number[] = [], J: number[] = [];
    const Bs: Float64Array[] = [];
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) {
      const ref = Math.sqrt(mag[i * 7] * mag[j * 7]);
      if (!(ref > 0) || !(mag[i * 6 + j] > NEGLIGIBLE_PAIR * ref)) continue;
      const B = new Float64Array(db.omega.length);
      for (let k = 0; k < db.omega.length; k++) B[k] = db.radiationDamping[k][i * 6 + j];
      I.push(i); J.push(j); Bs.push(B);
    }
    // Every pair's kernel at once per time: the trigonometry is shared (cosineTransformKernels).
    this.nP = Bs.length;
    this.kernel = new Float64Array(this.nK * this.nP);
    const at = new Float64Array(Bs.length);
    for (let n = 0; n < this.nK; n++) {
      cosineTransformKernels(db.omega, Bs, n * DT_K, at);
      this.kernel.set(at, n * this.nP);
    }
    this.pairI = Int32Array.from(I);
    this.pairJ = Int32Array.from(J);
    this.sums = new Float64Array(this.nP);
    this.capNodes = (opts.capacity ?? 100000) * NG;
    this.nodeT = new Float64Array(this.capNodes);
    this.nodeWV = new Float64Array(this.capNodes * 6);
  }

  /** The seakeeping frame's array (body/seakeepingFrame.ts); set by the build. */
  frame: Float64Array = new Float64Array(FRAME_SIZE);
  private readonly P = new Float64Array(9);
  private readonly frameScratch = new Float64Array(8);
  private readonly nuS = new Float64Array(6);
  private readonly muS = new Float64Array(6);

  /** nu in the seakeeping frame (nu_s = P nu), as the state-space memory sees it (vesselModel.ts). */
  private seakeepingVelocity(x: Float64Array): Float64Array {
    seakeepingRotation(this.P, x, this.frame, this.frameScratch);
    bodyToSeakeeping(this.P, x, this.nuS);
    return this.nuS;
  }

  /**
   * The Gauss nodes of [span[0], span[1]] from the interpolant through the m points (ts, vs): their
   * times into outT[o..] and weight x step x nu into outWV[6 o..]. (The times travel in arrays:
   * a double argument of a call V8 does not inline is boxed, see integrator/dopri5.ts.)
   */
  private gaussNodes(ts: Float64Array, vs: Float64Array, m: number, outT: Float64Array, outWV: Float64Array, o: number): void {
    const ta = this.span[0], h = this.span[1] - ta, lw = this.lw;
    for (let g = 0; g < NG; g++) {
      const tq = ta + GAUSS_S[g] * h;
      // Lagrange weights of the m points at tq
      for (let i = 0; i < m; i++) {
        let w = 1;
        for (let k = 0; k < m; k++) if (k !== i) w *= (tq - ts[k]) / (ts[i] - ts[k]);
        lw[i] = w;
      }
      const w = GAUSS_W[g] * h, q = (o + g) * 6;
      outT[o + g] = tq;
      for (let d = 0; d < 6; d++) {
        let v = 0;
        for (let i = 0; i < m; i++) v += lw[i] * vs[i * 6 + d];
        outWV[q + d] = w * v;
      }
    }
  }

  private push(time: Float64Array, xState: Float64Array): void {
    const t = time[0];
    const wt = this.winT, wv = this.winV;
    if (this.winCount > 0 && t <= wt[this.winCount - 1]) return;
    const x = this.seakeepingVelocity(xState);
    if (this.winCount === WINDOW) {
      for (let i = 1; i < WINDOW; i++) { wt[i - 1] = wt[i]; for (let d = 0; d < 6; d++) wv[(i - 1) * 6 + d] = wv[i * 6 + d]; }
      this.winCount--;
    }
    const L = this.winCount;
    wt[L] = t;
    for (let d = 0; d < 6; d++) wv[L * 6 + d] = x[d];
    this.winCount = L + 1;
    // Drop the steps that no later evaluation reaches (the kernel is zero beyond T_K), and the
    // oldest beyond the capacity (whole steps: the ring holds NG nodes per step, never split).
    const cap = this.capNodes;
    while (this.nodeCount > 0 && t - this.nodeT[this.nodeHead + NG - 1] > this.kernelLength) { this.nodeHead = (this.nodeHead + NG) % cap; this.nodeCount -= NG; }
    if (this.nodeCount + NG > cap) { this.nodeHead = (this.nodeHead + NG) % cap; this.nodeCount -= NG; }
    // The step before the last is closed: its nodes from the cubic through the window (centred on
    // it once four samples are there, a quadratic through the first three).
    if (this.winCount >= 3) {
      const m = this.winCount;
      const k = (this.nodeHead + this.nodeCount) % cap;
      this.span[0] = wt[m - 3]; this.span[1] = wt[m - 2];
      this.gaussNodes(wt, wv, m, this.nodeT, this.nodeWV, k);
      this.nodeCount += NG;
    }
  }

  addLoads(tau: Float64Array, time: Float64Array, xState: Float64Array): void {
    const t = time[0];
    if (this.winCount === 0) { this.push(time, xState); return; }
    const x = this.seakeepingVelocity(xState);
    // The tail: the last closed step (not yet in the ring) and the open one [t_last, t], from the
    // interpolant through the last three samples and the current nu. An open step too short
    // against the last one to be a point of the stencil (a restart at t_last) is a trapezoid.
    const L = this.winCount, wt = this.winT, wv = this.winV, st = this.stT, sv = this.stV;
    const tLast = wt[L - 1];
    const open = t - tLast;
    const withCurrent = L === 1 ? open > 0 : open > 1e-6 * (tLast - wt[L - 2]);
    const first = Math.max(0, L - (withCurrent ? 3 : 4));
    let m = 0;
    for (let i = first; i < L; i++, m++) { st[m] = wt[i]; for (let d = 0; d < 6; d++) sv[m * 6 + d] = wv[i * 6 + d]; }
    if (withCurrent) { st[m] = t; for (let d = 0; d < 6; d++) sv[m * 6 + d] = x[d]; m++; }
    const tT = this.tailT, tW = this.tailWV;
    let nTail = 0;
    if (L >= 2) { this.span[0] = wt[L - 2]; this.span[1] = tLast; this.gaussNodes(st, sv, m, tT, tW, 0); nTail = NG; }
    if (withCurrent) { this.span[0] = tLast; this.span[1] = t; this.gaussNodes(st, sv, m, tT, tW, nTail); nTail += NG; }
    else if (open > 0) {
      tT[nTail] = tLast + 0.5 * open;
      for (let d = 0; d < 6; d++) tW[nTail * 6 + d] = 0.5 * open * (wv[(L - 1) * 6 + d] + x[d]);
      nTail++;
    }
    // sum over the nodes, newest first, of K_p(t - tau) (w h nu_j): one kernel lookup per node
    // shared by the pairs.
    const sums = this.sums, nP = this.nP, K = this.kernel, pj = this.pairJ, nK1 = this.nK - 1;
    sums.fill(0);
    for (let g = 0; g < nTail; g++) {
      const u = (t - tT[g]) / DT_K;
      const n = Math.floor(u);
      if (n >= nK1) continue;
      const f = u - n, b0 = n * nP, b1 = b0 + nP, q = g * 6;
      for (let p = 0; p < nP; p++) sums[p] += ((1 - f) * K[b0 + p] + f * K[b1 + p]) * tW[q + pj[p]];
    }
    const cap = this.capNodes, nt = this.nodeT, nw = this.nodeWV, lagMax = this.kernelLength, count = this.nodeCount;
    let k = (this.nodeHead + count) % cap;
    for (let c = 0; c < count; c++) {
      k = k === 0 ? cap - 1 : k - 1;
      const lag = t - nt[k];
      if (lag > lagMax) break;
      const u = lag * INV_DT_K;
      const n = Math.floor(u);
      if (n >= nK1) continue;
      const f = u - n, f0 = 1 - f, b0 = n * nP, b1 = b0 + nP, q = k * 6;
      for (let p = 0; p < nP; p++) sums[p] += (f0 * K[b0 + p] + f * K[b1 + p]) * nw[q + pj[p]];
    }
    const mu = this.muS;
    mu.fill(0);
    for (let p = 0; p < nP; p++) mu[this.pairI[p]] += sums[p];
    // The memory force of the seakeeping frame (about CO's slow point), in body axes: -P^T mu_s.
    aboutSlowPointInPlace(this.frame, mu, 0);
    seakeepingToBodyInPlace(this.P, mu, 0);
    for (let d = 0; d < 6; d++) tau[d] -= mu[d];
  }

  sampleChannels(): void { /* no channels */ }

  /**
   * A(omega), B(omega) as this memory integrates them (36 each; set-up work): A_inf plus the
   * transfer function of its tabulated, linearly interpolated kernel cut at T_K,
   * int_0^T_K K(s) e^{-i omega s} ds = B + i omega (A - A_inf), exact for the piecewise-linear
   * kernel; the pairs it leaves out are A_inf's and zero. Not the database's own A and B: the
   * kernel is the cosine transform of B alone, on its frequencies, and cut at T_K (the sway
   * kernel of the built-in barge at 6 s: B within 1 %, A - A_inf a few %), and the seakeeping
   * frame must predict the motion the time domain integrates (docs/hydrodynamics.md §4.6).
   */
  radiationAt(omega: number, addedMassInfinite: Float64Array, A: Float64Array, B: Float64Array): void {
    A.set(addedMassInfinite);
    B.fill(0);
    if (!(omega > 0)) return;
    const h = DT_K, th = omega * h;
    // Per segment [s_n, s_n + h]: e^{-i omega s_n} (K_n w0 + K_{n+1} w1), w1 = int_0^h (u/h) e^{-i omega u} du,
    // w0 = int_0^h e^{-i omega u} du - w1 (small theta: series, to avoid the cancellation).
    let w0r: number, w0i: number, w1r: number, w1i: number;
    if (th < 1e-3) {
      w1r = h * (0.5 - th * th / 8); w1i = -h * th / 3;
      w0r = h * (1 - th * th / 6) - w1r; w0i = -h * th / 2 - w1i;
    } else {
      const c = cos(th), sn = sin(th);
      // int_0^h e^{-i w u} du = (sin th + i (cos th - 1)) / w
      const er = sn / omega, ei = (c - 1) / omega;
      // int_0^h u e^{-i w u} du = (e^{-i th} (1 + i th) - 1) / w^2
      const ur = (c + th * sn - 1) / (omega * omega), ui = (th * c - sn) / (omega * omega);
      w1r = ur / h; w1i = ui / h;
      w0r = er - w1r; w0i = ei - w1i;
    }
    const rc = cos(th), rs = -sin(th);
    const K = this.kernel, nP = this.nP;
    for (let p = 0; p < nP; p++) {
      let pr = 1, pi = 0, sr = 0, si = 0;
      for (let n = 0; n + 1 < this.nK; n++) {
        const k0 = K[n * nP + p], k1 = K[(n + 1) * nP + p];
        const ar = k0 * w0r + k1 * w1r, ai = k0 * w0i + k1 * w1i;
        sr += pr * ar - pi * ai; si += pr * ai + pi * ar;
        const t = pr * rc - pi * rs; pi = pr * rs + pi * rc; pr = t;
      }
      const q = this.pairI[p] * 6 + this.pairJ[p];
      B[q] = sr;
      A[q] += si / omega;
    }
  }

  /** Stores nu at the end of the step (time[0]): an array, not a number, so that nothing is boxed. */
  afterStepAt(time: Float64Array, x: Float64Array, _events: SimulationEvent[]): boolean {
    this.push(time, x);
    return false;
  }
}
