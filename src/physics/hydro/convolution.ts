/**
 * The radiation memory by direct convolution (docs/hydrodynamics.md §3.4): the reference for the
 * state-space fit in tests and a selectable option (`hydrodynamics.radiation = "convolution"`).
 *   mu_i(t) = sum_j int_{t - T_K}^{t} K_ij(t - tau) nu_j(tau) d tau,
 * K_ij(t) = (2/pi) int B_ij cos(omega t) d omega (cosineTransformKernels), tabulated every DT_K up
 * to T_K and interpolated linearly. nu is stored at the end of every accepted step (afterStep)
 * and the integral is the trapezoid rule over those samples plus the open segment up to the
 * evaluation time with the current nu. Cost grows with the history length (pairs x samples per
 * evaluation): this is the slow, simple reference, not the default.
 */
import type { ForceModel, ModelWarning, SimulationEvent } from '../body/forceModel.ts';
import type { HydroDatabase } from './database.ts';
import { NEGLIGIBLE_PAIR, cosineTransformKernels } from './radiationFit.ts';
import { cos, sin } from '../math/detmath.ts';
import { FRAME_SIZE, aboutSlowPointInPlace, bodyToSeakeeping, seakeepingRotation, seakeepingToBodyInPlace } from '../body/seakeepingFrame.ts';

export const DT_K = 0.01;

export interface ConvolutionOptions {
  /** Kernel length T_K (s), default 40. */
  readonly kernelLength_s?: number;
  /** History capacity (samples); the oldest beyond T_K are dropped. Default 200000. */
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
  private readonly kernel: Float64Array[];
  private readonly nK: number;
  private readonly cap: number;
  private readonly ht: Float64Array;
  private readonly hv: Float64Array;
  private head = 0;
  private count = 0;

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
    this.kernel = Bs.map(() => new Float64Array(this.nK));
    const at = new Float64Array(Bs.length);
    for (let n = 0; n < this.nK; n++) {
      cosineTransformKernels(db.omega, Bs, n * DT_K, at);
      for (let q = 0; q < Bs.length; q++) this.kernel[q][n] = at[q];
    }
    this.pairI = Int32Array.from(I);
    this.pairJ = Int32Array.from(J);
    this.cap = opts.capacity ?? 200000;
    this.ht = new Float64Array(this.cap);
    this.hv = new Float64Array(this.cap * 6);
  }

  private kernelAt(p: number, s: number): number {
    const u = s / DT_K;
    const n = Math.floor(u);
    if (n >= this.nK - 1) return 0;
    const f = u - n, K = this.kernel[p];
    return (1 - f) * K[n] + f * K[n + 1];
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

  private push(t: number, xState: Float64Array): void {
    const x = this.seakeepingVelocity(xState);
    if (this.count > 0 && t <= this.ht[(this.head + this.count - 1) % this.cap]) return;
    // Drop samples older than T_K (keeping one before the window) and beyond the capacity.
    while (this.count > 2 && t - this.ht[(this.head + 1) % this.cap] > this.kernelLength) { this.head = (this.head + 1) % this.cap; this.count--; }
    if (this.count === this.cap) { this.head = (this.head + 1) % this.cap; this.count--; }
    const k = (this.head + this.count) % this.cap;
    this.ht[k] = t;
    for (let d = 0; d < 6; d++) this.hv[k * 6 + d] = x[d];
    this.count++;
  }

  addLoads(tau: Float64Array, time: Float64Array, xState: Float64Array): void {
    const t = time[0];
    if (this.count === 0) { this.push(t, xState); return; }
    const x = this.seakeepingVelocity(xState);
    const mu = this.muS;
    mu.fill(0);
    const cap = this.cap, ht = this.ht, hv = this.hv;
    for (let p = 0; p < this.pairI.length; p++) {
      const j = this.pairJ[p];
      let s = 0;
      // open segment [t_last, t] with the current nu
      let k1 = (this.head + this.count - 1) % cap;
      let tb = t, vb = x[j], kb = this.kernelAt(p, 0);
      for (let n = this.count - 1; n >= 0; n--) {
        const ta = ht[k1];
        const lag = t - ta;
        const ka = this.kernelAt(p, lag);
        const va = hv[k1 * 6 + j];
        s += 0.5 * (tb - ta) * (ka * va + kb * vb);
        if (lag > this.kernelLength) break;
        tb = ta; vb = va; kb = ka;
        k1 = k1 === 0 ? cap - 1 : k1 - 1;
      }
      mu[this.pairI[p]] += s;
    }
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
    for (let p = 0; p < this.pairI.length; p++) {
      const K = this.kernel[p];
      let pr = 1, pi = 0, sr = 0, si = 0;
      for (let n = 0; n + 1 < this.nK; n++) {
        const ar = K[n] * w0r + K[n + 1] * w1r, ai = K[n] * w0i + K[n + 1] * w1i;
        sr += pr * ar - pi * ai; si += pr * ai + pi * ar;
        const t = pr * rc - pi * rs; pi = pr * rs + pi * rc; pr = t;
      }
      const q = this.pairI[p] * 6 + this.pairJ[p];
      B[q] = sr;
      A[q] += si / omega;
    }
  }

  afterStep(t: number, x: Float64Array, _events: SimulationEvent[]): boolean {
    this.push(t, x);
    return false;
  }
}
