/**
 * First-order wave excitation on the box barge as a ForceModel.
 *
 * For every sea component i, at the vessel's CURRENT horizontal position (eta x, y) and yaw psi:
 *   beta_i  = psi_i - psi                          (relative heading, 180 deg = head seas)
 *   theta_i = omega_i t - k_i (x cos psi_i + y sin psi_i) + phi_i    (wave phase at CO)
 *   tau_j  += ramp(t) a_i Re{ X_j(omega_i, beta_i) e^{i theta_i} }
 * with X_j from boxBargeClosedForm.ts (project frame, about CO). Evaluating theta_i at the moving
 * position gives the Doppler shift automatically; omega_e enters only the coefficients.
 * Roll, pitch and heave displacement do not enter (linear theory: loads refer to the mean position).
 * Radiation (added mass, damping) is NOT here: it belongs in the vessel's M_A and D (see
 * radiationCoefficientsFor).
 *
 * Cost: everything that depends only on omega_i (Smith factor, f~, Haskind roll amplitude, FK depth
 * integral) is precomputed at set-up when U = 0; the heading-dependent part is evaluated exactly on
 * every call with ~6 trig calls per component (cos/sin of beta come from angle-sum identities, no
 * trig). No heading bins, no interpolation, no allocation per call.
 */

import type { ForceModel, ModelWarning } from '../body/forceModel';
import { BoxBargeClosedForm, type RadiationCoefficients } from './boxBargeClosedForm';
import type { Sea } from './sea';
import { FramedWaveLayer, waveChannels, type DriftMode } from './framedLayer.ts';
import { FRAME_SIZE } from '../body/seakeepingFrame.ts';
import { motionRaoTable, type LinearBodyMatrices } from '../hydro/motionRao.ts';
import type { SeaLayer, WaveLayerModel } from './blend';
import { cos, sin, sincos, sincosAt } from '../math/detmath';

export interface VesselBox {
  /** Length (m), breadth (m), draft (m) of the box. */
  readonly L: number;
  readonly B: number;
  readonly T: number;
}

export interface WaveLoadOptions {
  /** Radiation-damping factor c3d used in the heave/pitch RAO denominators and B33/B55 (default 0.5). */
  readonly c3d?: number;
  /** Include Froude-Krylov surge, sway and yaw (default true). */
  readonly includeFkHorizontal?: boolean;
  /** Constant forward speed U (m/s) along body x for the encounter frequency (default 0). */
  readonly speed_mps?: number;
  /** Water density (kg/m^3), default 1025. Gravity is the sea's g. */
  readonly rho?: number;
  /**
   * Diagonal radiation damping (6) that the scenario adds to the vessel's D for this sea (it is
   * not applied here: a live sea change blends it, see blend.ts). Default zeros.
   */
  readonly radiationDamping?: ArrayLike<number>;
}

export { DRIFT_CHANNELS, WAVE_CHANNELS, waveChannels } from './framedLayer.ts';

/** Vessel headings of the closed form's RAO grid (every 10 deg). */
const RAO_HEADINGS = 36;
const TWO_PI = 2 * Math.PI;

/**
 * First-order loads are defined in the earth-fixed seakeeping frame (horizontal axes turned by the
 * yaw psi, z down) and enter the body-frame equations rotated by the attitude: with
 * R = Rz(psi) Ry(theta) Rx(phi), tau_b = R^T Rz(psi) F_s = Rx(phi)^T Ry(theta)^T F_s, for the force
 * and the moment alike (issue 11 item 6). Adding F_s to tau directly would tilt the vertical
 * heave force with roll, <-Z sin phi> != 0: a spurious mean sway force. In place on v[0..5];
 * trig is scratch (4).
 */
export function seakeepingToBody(v: Float64Array, phi: number, theta: number, trig: Float64Array): void {
  sincos(phi, trig, 0);
  sincos(theta, trig, 2);
  rotateSeakeepingToBody(v, trig);
}

/** seakeepingToBody with phi = x[9], theta = x[10] read from the state (hot path: no double argument to box). */
export function seakeepingToBodyAt(v: Float64Array, x: Float64Array, trig: Float64Array): void {
  sincosAt(x, 9, trig, 0);
  sincosAt(x, 10, trig, 2);
  rotateSeakeepingToBody(v, trig);
}

/** The rotation of seakeepingToBody, trig = [sin phi, cos phi, sin theta, cos theta]. */
function rotateSeakeepingToBody(v: Float64Array, trig: Float64Array): void {
  const sp = trig[0], cp = trig[1], st = trig[2], ct = trig[3];
  for (let o = 0; o < 6; o += 3) {
    // Ry^T
    const a = ct * v[o] - st * v[o + 2], b = v[o + 1], c = st * v[o] + ct * v[o + 2];
    // Rx^T
    v[o] = a;
    v[o + 1] = cp * b + sp * c;
    v[o + 2] = -sp * b + cp * c;
  }
}


function kernelSC(x: number, sx: number, cx: number): number {
  if (Math.abs(x) < 2e-2) {
    const x2 = x * x;
    return 1 - x2 / 10 + (x2 * x2) / 280;
  }
  return (3 * (sx - x * cx)) / (x * x * x);
}

function sincS(x: number, sx: number): number {
  return Math.abs(x) < 1e-4 ? 1 - (x * x) / 6 : sx / x;
}

/**
 * Validity warnings for the closed-form loads with this sea and vessel (never silent).
 */
/**
 * The one wording of the steepness warnings (the sea's validation and the load model both raise
 * them): H/lambda of a regular wave, 2 pi Hs/(g Tp^2) of a sea state.
 */
export function steepnessWarning(kind: 'regular' | 'irregular', steepness: number): ModelWarning {
  return kind === 'regular'
    ? { code: 'wave.steepness', message: `Wave steepness H/lambda = ${steepness.toFixed(3)} is above 1/10 (breaking at 1/7): linear theory and linear loads are increasingly inaccurate.` }
    : { code: 'wave.steepness', message: `Sea-state steepness 2 pi Hs/(g Tp^2) = ${steepness.toFixed(3)} exceeds the DNV-RP-C205 limit 1/15 for physically realistic seas.` };
}

export function waveValidityWarnings(sea: Sea, vessel: VesselBox, opts: WaveLoadOptions = {}): ModelWarning[] {
  const w: ModelWarning[] = [];
  const { B, T } = vessel;
  const bt = B / T;
  if (!(bt >= 1 && bt <= 6)) {
    w.push({
      code: 'wave.roll_fit_range',
      message: `B/T = ${bt.toFixed(2)} is outside the roll-damping fit range 1 <= B/T <= 6 of Jensen et al. (2004); roll damping and roll excitation are extrapolated.`,
    });
  }
  const h = sea.depth;
  if (h <= T) {
    w.push({ code: 'wave.grounded', message: `Water depth ${h} m is not greater than the draft ${T} m: the box is aground and the wave loads are meaningless.` });
  } else if (h - T < T) {
    w.push({
      code: 'wave.keel_clearance',
      message: `Keel clearance ${(h - T).toFixed(2)} m is less than the draft: heave/pitch added mass and damping grow strongly; the deep-water radiation coefficients are not valid.`,
    });
  }
  if (sea.kind === 'none') return w;
  const c = sea.characteristics;
  const lam = c.wavelength_m;
  // 'the wave wavelength' would read badly: name the wave, and the quantity's owner, apart.
  const wave = sea.kind === 'regular' ? 'regular wave' : 'spectral peak wave';
  const what = sea.kind === 'regular' ? 'wave' : 'spectral peak';
  if (B > lam / 4) {
    w.push({
      code: 'wave.small_body',
      message: `Breadth ${B} m exceeds a quarter of the ${what} wavelength (${lam.toFixed(1)} m): the small-body/strip assumptions of the closed forms (B < lambda/4) are violated.`,
    });
  }
  if (sea.kind === 'regular') {
    if (c.steepness > 1 / 7) {
      w.push({ code: 'wave.breaking', message: `Wave steepness H/lambda = ${c.steepness.toFixed(3)} exceeds the breaking limit 1/7: linear wave theory does not apply.` });
    } else if (c.steepness > 1 / 10) {
      w.push(steepnessWarning('regular', c.steepness));
    }
  } else if (c.steepness > 1 / 15) {
    w.push(steepnessWarning('irregular', c.steepness));
  }
  const kh = c.k * h;
  if (kh < Math.PI / 10) {
    w.push({ code: 'wave.shallow', message: `Shallow water: k h = ${kh.toFixed(3)} < pi/10 for the ${wave}. The closed forms assume deep water; only the Froude-Krylov parts use the finite depth.` });
  } else if (kh < Math.PI) {
    w.push({ code: 'wave.finite_depth', message: `Finite depth: k h = ${kh.toFixed(2)} < pi (depth < lambda/2) for the ${wave}. Wave numbers and Smith/FK depth factors use the depth; the radiation terms are deep-water forms.` });
  }
  if (c.omega < 0.7 && bt >= 1 && bt <= 6) {
    w.push({
      code: 'wave.roll_low_frequency',
      message: `The ${what} frequency ${c.omega.toFixed(2)} rad/s is below ~0.7 rad/s, where the roll-damping fit (and so the Haskind roll moment) vanishes while the true roll moment tends to the wave slope; roll is under-predicted.`,
    });
  }
  if ((opts.speed_mps ?? 0) !== 0) {
    w.push({ code: 'wave.forward_speed', message: 'Forward speed enters only through the encounter frequency; strip-theory speed coupling terms are not modelled.' });
  }
  return w;
}

export class WaveLoadModel extends FramedWaveLayer {
  readonly warnings: ModelWarning[];
  readonly closedForm: BoxBargeClosedForm;
  readonly includeFkHorizontal: boolean;
  readonly speed: number;
  private readonly L: number;
  private readonly B: number;
  /** Per-component omega-only factors (U = 0): f~ re/im (N/m per m), Haskind roll amplitude * L, 2 rho g Zint. */
  private readonly fr: Float64Array;
  private readonly fi: Float64Array;
  private readonly hasL: Float64Array;
  private readonly zint: Float64Array;
  private readonly ftmp = new Float64Array(2);
  private readonly radiation = new Float64Array(6);
  /**
   * The run's motion RAOs (prepareFrame) on a grid of VESSEL headings (the closed form has no
   * heading grid of its own): [((i * nG) + g) * 6 + d], heading g 2 pi g / nG.
   */
  private raoRe: Float64Array;
  private raoIm: Float64Array;

  constructor(sea: Sea, vessel: VesselBox, opts: WaveLoadOptions = {}) {
    super(sea);
    if (opts.radiationDamping) this.radiation.set(opts.radiationDamping);
    this.L = vessel.L;
    this.B = vessel.B;
    this.closedForm = new BoxBargeClosedForm(
      { L: vessel.L, B: vessel.B, T: vessel.T, rho: opts.rho ?? 1025, g: sea.g, depth: sea.depth },
      { c3d: opts.c3d ?? 0.5 },
    );
    this.includeFkHorizontal = opts.includeFkHorizontal ?? true;
    this.speed = opts.speed_mps ?? 0;
    this.warnings = waveValidityWarnings(sea, vessel, opts);
    const n = sea.n;
    this.fr = new Float64Array(n);
    this.fi = new Float64Array(n);
    this.hasL = new Float64Array(n);
    this.zint = new Float64Array(n);
    this.raoRe = new Float64Array(0);
    this.raoIm = new Float64Array(0);
    const cf = this.closedForm;
    for (let i = 0; i < n; i++) {
      const zi = 2 * cf.rho * cf.g * cf.depthIntegral(sea.k[i]);
      this.zint[i] = zi;
      this.omegaFactors(i, sea.omega[i]);
    }
  }

  /** Fills fr, fi, hasL of component i for encounter frequency omegaE. */
  private omegaFactors(i: number, omegaE: number): void {
    const cf = this.closedForm;
    const w = this.sea.omega[i];
    cf.sectionalHeaveExcitation(w, this.sea.k[i], omegaE, this.ftmp);
    this.fr[i] = this.ftmp[0];
    this.fi[i] = this.ftmp[1];
    const we = Math.abs(omegaE);
    this.hasL[i] = we > 1e-3 ? Math.sqrt((cf.rho * cf.g * cf.g * cf.b44(we)) / we) * this.L : 0;
  }

  /**
   * Recomputes the heading-dependent coefficients of every component for vessel heading psi:
   * load_j = sum_i (c_j,i cos(theta_i) + s_j,i sin(theta_i)). They change only with the heading
   * (and, with forward speed, the encounter frequency, which also depends on the heading only).
   */
  protected updateHeading(psi: number, c: Float64Array, sn: Float64Array): void {
    const sea = this.sea;
    const cv = cos(psi);
    const sv = sin(psi);
    const L = this.L;
    const B = this.B;
    const L3 = (L * L * L) / 12;
    const B3 = (B * B * B) / 12;
    const fk = this.includeFkHorizontal;
    const U = this.speed;
    const amp = sea.amplitude, om = sea.omega, kk = sea.k, cd = sea.cosDir, sd = sea.sinDir;
    for (let i = 0; i < sea.n; i++) {
      const k = kk[i];
      const cb = cd[i] * cv + sd[i] * sv; // cos(psi_i - psi)
      const sb = sd[i] * cv - cd[i] * sv; // sin(psi_i - psi)
      if (U !== 0) this.omegaFactors(i, om[i] - k * U * cb);
      const a = amp[i];
      const q = k * cb;
      const x0 = 0.5 * q * L;
      const sx = sin(x0);
      const cx = cos(x0);
      const snc = sincS(x0, sx);
      const P = q * L3 * kernelSC(x0, sx, cx);
      const fr = this.fr[i];
      const fi = this.fi[i];
      const o = 6 * i;
      // Z = -a L snc (fr cos - fi sin); M = a P (fi cos + fr sin); K = +a sb hasL snc sin (about CO, boxBargeClosedForm.ts).
      c[o + 2] = -a * L * snc * fr; sn[o + 2] = a * L * snc * fi;
      c[o + 4] = a * P * fi; sn[o + 4] = a * P * fr;
      c[o + 3] = 0; sn[o + 3] = a * sb * this.hasL[i] * snc;
      c[o] = 0; sn[o] = 0; c[o + 1] = 0; sn[o + 1] = 0; c[o + 5] = 0; sn[o + 5] = 0;
      if (fk) {
        const sk = k * sb;
        const y0 = 0.5 * sk * B;
        const sy = sin(y0);
        const cy = cos(y0);
        const zi = this.zint[i];
        sn[o] = -a * zi * B * sincS(y0, sy) * sx;
        sn[o + 1] = -a * zi * L * snc * sy;
        c[o + 5] = a * zi * (sy * P - sx * sk * B3 * kernelSC(y0, sy, cy));
      }
    }
  }

  protected updatePrediction(psi: number, pc: Float64Array, ps: Float64Array): void {
    const n = this.n, nG = RAO_HEADINGS, rr = this.raoRe, ri = this.raoIm;
    let u = (psi % TWO_PI) / TWO_PI * nG;
    if (u < 0) u += nG;
    let lo = Math.floor(u);
    const f = u - lo;
    if (lo >= nG) lo -= nG;
    const hi = lo + 1 < nG ? lo + 1 : 0;
    const amp = this.sea.amplitude;
    for (let i = 0; i < n; i++) {
      const p = (i * nG + lo) * 6, q = (i * nG + hi) * 6, o = 3 * i, a = amp[i];
      for (let m = 0; m < 3; m++) {
        const d = m < 2 ? m : 5; // surge, sway, yaw
        pc[o + m] = a * ((1 - f) * rr[p + d] + f * rr[q + d]);
        ps[o + m] = -a * ((1 - f) * ri[p + d] + f * ri[q + d]);
      }
    }
  }

  /** The closed form has no drift data. */
  protected updateDrift(_psi: number, T: Float64Array): void { T.fill(0); }

  /**
   * The run's RAOs on RAO_HEADINGS vessel headings, from its constant added mass and damping
   * (M_A, D with the radiation damping at the wave frequency) and the closed-form excitation.
   */
  prepareFrame(body: LinearBodyMatrices, drift: DriftMode): void {
    const n = this.n, nG = RAO_HEADINGS;
    const exRe = new Float64Array(n * nG * 6), exIm = new Float64Array(n * nG * 6);
    const c = new Float64Array(6 * n), sn = new Float64Array(6 * n);
    for (let g = 0; g < nG; g++) {
      this.updateHeading((TWO_PI * g) / nG, c, sn);
      for (let i = 0; i < n; i++) {
        const a = this.sea.amplitude[i];
        for (let d = 0; d < 6; d++) {
          // load = a Re{X e^{i theta}} = c cos + sn sin: X = (c - i sn) / a
          exRe[(i * nG + g) * 6 + d] = a > 0 ? c[6 * i + d] / a : 0;
          exIm[(i * nG + g) * 6 + d] = a > 0 ? -sn[6 * i + d] / a : 0;
        }
      }
    }
    const A = body.addedMass;
    const radiationAt = (_i: number, Ai: Float64Array, Bi: Float64Array): void => { Ai.set(A); Bi.fill(0); };
    const rao = motionRaoTable(this.sea.omega, nG, exRe, exIm, body, radiationAt);
    this.raoRe = rao.re; this.raoIm = rao.im;
    this.frameSystem = { body, radiationAt };
    this.framed = true;
    this.setDrift(drift);
    this.resetCaches();
  }

  frameHeadingCount(): number { return RAO_HEADINGS; }
  frameHeadingAt(_i: number, g: number): number { return (TWO_PI * g) / RAO_HEADINGS; }
  useFrameRaos(re: Float64Array, im: Float64Array): void { this.raoRe = re; this.raoIm = im; this.resetCaches(); }

  radiationDampingAt(_time: Float64Array, out: Float64Array): void { out.set(this.radiation); }
}

export type RadiationFrequencyMode = 'wave' | 'natural';

/**
 * Frequency (rad/s) at which the constant radiation coefficients are taken (the report's
 * constant-coefficient approach): 'wave' (default) = the regular wave frequency, or the peak
 * frequency 2 pi/Tp of an irregular sea, converted to encounter frequency for the mean heading if a
 * speed is given; 'natural' (or a calm sea) = the heave/pitch natural frequency sqrt(g/2T) of
 * Jensen's model (notes §9).
 */
export function radiationFrequency(
  sea: Sea,
  vessel: VesselBox,
  mode: RadiationFrequencyMode = 'wave',
  speed_mps: number = 0,
  vesselHeading_rad: number = 0,
): number {
  if (mode === 'natural' || sea.kind === 'none') return Math.sqrt(sea.g / (2 * vessel.T));
  const c = sea.characteristics;
  const we = c.omega - c.k * speed_mps * cos(c.direction_rad - vesselHeading_rad);
  return Math.abs(we);
}

/**
 * The constant radiation coefficients {A33, A55, B33, B55, B44pot} (about CO; diagonal, same in NED)
 * for the vessel's M_A and D, taken at radiationFrequency(...). B33/B55 include c3d (default 0.5);
 * B44pot is potential damping only: add the viscous part mu * B44crit separately.
 */
export function radiationCoefficientsFor(
  sea: Sea,
  vessel: VesselBox,
  opts: { c3d?: number; rho?: number; mode?: RadiationFrequencyMode; speed_mps?: number; vesselHeading_rad?: number } = {},
): RadiationCoefficients {
  const cf = new BoxBargeClosedForm(
    { L: vessel.L, B: vessel.B, T: vessel.T, rho: opts.rho ?? 1025, g: sea.g, depth: sea.depth },
    { c3d: opts.c3d ?? 0.5 },
  );
  return cf.radiation(radiationFrequency(sea, vessel, opts.mode ?? 'wave', opts.speed_mps ?? 0, opts.vesselHeading_rad ?? 0));
}

/**
 * Calm water's wave model: no loads, zero wave columns, so that a live change can bring waves in
 * without changing the output columns. A class of its own (not a WaveLoadModel of zero
 * components), so the hot path of the real wave loads never sees an empty sea.
 */
export class CalmWaveModel implements ForceModel, WaveLayerModel {
  readonly id = 'wave';
  readonly channels: readonly string[];
  readonly warnings: ModelWarning[] = [];
  readonly frame = new Float64Array(FRAME_SIZE);
  /** driftChannels: the drift's (zero) channels too, as the wave model a live change brings in will have. */
  constructor(readonly sea: Sea, driftChannels = false) { this.channels = waveChannels(driftChannels); }
  prepareFrame(): void {}
  addLoads(): void {}
  sampleChannels(out: Float64Array, offset: number): void { for (let j = 0; j < this.channels.length; j++) out[offset + j] = 0; }
  sampleChannelsAt(out: Float64Array, offset: number): void { for (let j = 0; j < this.channels.length; j++) out[offset + j] = 0; }
  radiationDampingAt(_time: Float64Array, out: Float64Array): void { out.fill(0); }
  seaLayers(): SeaLayer[] { return [{ sea: this.sea, fades: [] }]; }
}
