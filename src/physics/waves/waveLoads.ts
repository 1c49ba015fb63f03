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
import { RowPhases, rowChannelsInto } from './rowPhases';
import type { SeaLayer, WaveLayerModel } from './blend';
import { cos, sin, sincos, sincosArray, sincosAt } from '../math/detmath';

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

/** Output channels, in order. wave_elev_m is the elevation at the EARTH origin x = y = 0 (m, up). */
export const WAVE_CHANNELS = ['wave_elev_m', 'wave_X_N', 'wave_Y_N', 'wave_Z_N', 'wave_K_Nm', 'wave_M_Nm', 'wave_N_Nm'] as const;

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

/** Heading change (rad) below which the heading-dependent coefficients are reused. */
const HEADING_TOLERANCE = 1e-9;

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

export class WaveLoadModel implements ForceModel, WaveLayerModel {
  readonly id = 'wave';
  readonly channels: readonly string[] = WAVE_CHANNELS;
  readonly warnings: ModelWarning[];
  readonly sea: Sea;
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
  /** Heading-dependent coefficients, 6 per component (X, Y, Z, K, M, N) for cos and sin of the phase. */
  private readonly coefCos: Float64Array;
  private readonly coefSin: Float64Array;
  private cachedHeading = NaN;
  /** The output rows' own heading coefficients and the heading they are for (see sampleChannelsAt). */
  private rowCachedHeading = NaN;
  private readonly rowCoefCos: Float64Array;
  private readonly rowCoefSin: Float64Array;
  private readonly clock = new Float64Array(1);
  /** Per component: the phase theta_i of the last evaluation, and its sine and cosine. */
  private readonly theta: Float64Array;
  private readonly sinTheta: Float64Array;
  private readonly cosTheta: Float64Array;
  private readonly rowPhases: RowPhases;
  private readonly scratch = new Float64Array(6);
  private readonly radiation = new Float64Array(6);
  private readonly rot = new Float64Array(4);
  /** Index in x of the horizontal position the wave phase is evaluated at (the vessel model's phase filter, or eta's x, y). */
  positionIndex = 6;
  /** [ramp, elevation] written by the sea's allocation-free forms. */
  private readonly rampValue = new Float64Array(2);

  constructor(sea: Sea, vessel: VesselBox, opts: WaveLoadOptions = {}) {
    this.sea = sea;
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
    this.coefCos = new Float64Array(6 * n);
    this.coefSin = new Float64Array(6 * n);
    this.rowCoefCos = new Float64Array(6 * n);
    this.rowCoefSin = new Float64Array(6 * n);
    this.theta = new Float64Array(n);
    this.sinTheta = new Float64Array(n);
    this.cosTheta = new Float64Array(n);
    this.rowPhases = new RowPhases(sea);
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
  private updateHeading(psi: number, c: Float64Array, sn: Float64Array): void {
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

  /** Writes (not adds) the six first-order loads at (t, x), seakeeping frame, into out[0..5]. Allocation-free. */
  computeLoads(out: Float64Array, t: number, x: Float64Array): void {
    this.clock[0] = t;
    this.computeLoadsAt(out, this.clock, x);
  }

  /** computeLoads with t = time[0] (allocation-free on the hot path). */
  private computeLoadsAt(out: Float64Array, time: Float64Array, x: Float64Array): void {
    const t = time[0];
    out[0] = out[1] = out[2] = out[3] = out[4] = out[5] = 0;
    const sea = this.sea;
    sea.rampInto(this.rampValue, 0, time);
    if (this.rampValue[0] === 0 || sea.n === 0) return;
    // Heading changes below HEADING_TOLERANCE (rad) reuse the coefficients: their effect on the
    // loads is of relative order 1e-9, far below the integrator's tolerance. (Written out here
    // and in sampleChannelsAt: as a method of its own it made the step allocate.)
    const psi = x[11];
    if (!(Math.abs(psi - this.cachedHeading) <= HEADING_TOLERANCE)) { this.updateHeading(psi, this.coefCos, this.coefSin); this.cachedHeading = psi; }
    sea.phasesInto(this.theta, t, x[this.positionIndex], x[this.positionIndex + 1]);
    const n = sea.n, r = this.rampValue[0];
    sincosArray(this.theta, n, this.sinTheta, this.cosTheta);
    const c = this.coefCos, sn = this.coefSin, sth = this.sinTheta, cth = this.cosTheta;
    let X = 0, Y = 0, Z = 0, K = 0, M = 0, N = 0;
    for (let i = 0; i < n; i++) {
      const st = sth[i], ct = cth[i];
      const o = 6 * i;
      X += sn[o] * st;
      Y += sn[o + 1] * st;
      Z += c[o + 2] * ct + sn[o + 2] * st;
      K += sn[o + 3] * st;
      M += c[o + 4] * ct + sn[o + 4] * st;
      N += c[o + 5] * ct;
    }
    out[0] = r * X;
    out[1] = r * Y;
    out[2] = r * Z;
    out[3] = r * K;
    out[4] = r * M;
    out[5] = r * N;
  }

  /** Adds the loads rotated from the seakeeping frame into the body frame (seakeepingToBody). */
  addLoads(tau: Float64Array, time: Float64Array, x: Float64Array): void {
    const s = this.scratch;
    this.computeLoadsAt(s, time, x);
    seakeepingToBodyAt(s, x, this.rot);
    for (let j = 0; j < 6; j++) tau[j] += s[j];
  }

  radiationDampingAt(_time: Float64Array, out: Float64Array): void { out.set(this.radiation); }

  seaLayers(): SeaLayer[] { return [{ sea: this.sea, fades: [] }]; }

  sampleChannels(out: Float64Array, offset: number, t: number, x: Float64Array): void {
    this.clock[0] = t;
    this.sampleChannelsAt(out, offset, this.clock, x);
  }

  /** The run's output grid, for the elevation channel's recurrence (Sea.originElevationInto). */
  setOutputGrid(t0: number, interval: number): void { this.sea.setOutputGrid(t0, interval); }

  /**
   * The row's channels: the elevation at the earth origin and the loads (seakeeping frame), their
   * phases from the elevation's time phasors (RowPhases): they differ from the right-hand side's
   * direct form by rounding only, and are a function of (t, x) alone.
   */
  sampleChannelsAt(out: Float64Array, offset: number, time: Float64Array, x: Float64Array): void {
    const e = this.rampValue;
    // The heading's coefficients first (where the loads are not 0, as the right-hand side does).
    this.sea.rampInto(e, 0, time);
    const psi = x[11];
    // The right-hand side's coefficients where they hold for this heading, else the rows' own at
    // exactly this heading: a row never refreshes what the next step sees (sampling must not change
    // the trajectory), and no row depends on the rows before it.
    const own = e[0] !== 0 && this.sea.n > 0 && !(Math.abs(psi - this.cachedHeading) <= HEADING_TOLERANCE);
    if (own && psi !== this.rowCachedHeading) { this.updateHeading(psi, this.rowCoefCos, this.rowCoefSin); this.rowCachedHeading = psi; }
    if (!this.sea.rowForm(e, 0, time) || this.sea.n === 0) {
      out[offset] = 0;
      for (let j = 0; j < 6; j++) out[offset + 1 + j] = 0;
      return;
    }
    rowChannelsInto(out, offset, this.sea, this.rowPhases, x, this.positionIndex, own ? this.rowCoefCos : this.coefCos, own ? this.rowCoefSin : this.coefSin, e);
  }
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
  readonly channels: readonly string[] = WAVE_CHANNELS;
  readonly warnings: ModelWarning[] = [];
  constructor(readonly sea: Sea) {}
  addLoads(): void {}
  sampleChannels(out: Float64Array, offset: number): void { for (let j = 0; j < WAVE_CHANNELS.length; j++) out[offset + j] = 0; }
  sampleChannelsAt(out: Float64Array, offset: number): void { for (let j = 0; j < WAVE_CHANNELS.length; j++) out[offset + j] = 0; }
  radiationDampingAt(_time: Float64Array, out: Float64Array): void { out.fill(0); }
  seaLayers(): SeaLayer[] { return [{ sea: this.sea, fades: [] }]; }
}
