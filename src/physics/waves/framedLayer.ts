/**
 * What both first-order wave-load models share (the closed form, waves/waveLoads.ts, and the
 * database's, hydro/bemExcitation.ts): the seakeeping frame of their loads (waves/frameLoads.ts,
 * body/seakeepingFrame.ts), the drift load on it, the right-hand side's evaluation and the output
 * rows'. A model supplies its heading-dependent coefficients:
 *   updateHeading(psi, cc, ss)      the loads, 6 per component: load = sum cc cos theta + ss sin theta
 *   updatePrediction(psi, pc, ps)   the predicted motion (surge, sway, yaw), 3 per component
 *   updateDrift(psi, T)             the mean drift per square metre of amplitude, 3 per component
 * at vessel heading psi, from tables it builds in prepareFrame (the run's linear system).
 *
 * Per evaluation (t, x): the phases at the actual position; the wave-frequency motion the RAOs
 * predict (the frame); the loads' coefficients at the slow heading psi - psi_wf; the phases turned
 * to the slow position; the loads and the drift. A function of (t, x) alone; the rows keep their own
 * coefficient caches, so sampling never changes what the next step sees.
 */
import type { ForceModel, ModelWarning } from '../body/forceModel.ts';
import type { Sea } from './sea.ts';
import type { SeaLayer, WaveLayerModel } from './blend.ts';
import { RowPhases, rowPhasorsInto } from './rowPhases.ts';
import { sincosArray, sincosAt } from '../math/detmath.ts';
import { FRAME_SIZE, aboutSlowPointInPlace, seakeepingRotation, seakeepingToBodyInPlace } from '../body/seakeepingFrame.ts';
import { predictMotion, shiftedLoads } from './frameLoads.ts';
import type { LinearBodyMatrices } from '../hydro/motionRao.ts';

/** Output channels, in order. wave_elev_m is the elevation at the EARTH origin x = y = 0 (m, up). */
export const WAVE_CHANNELS = ['wave_elev_m', 'wave_X_N', 'wave_Y_N', 'wave_Z_N', 'wave_K_Nm', 'wave_M_Nm', 'wave_N_Nm'] as const;
/**
 * The drift load's channels (seakeeping frame, as wave_X_N), after WAVE_CHANNELS: only where the
 * drift model is on and the database has drift data (the same columns whatever the sea, so that a
 * live change can bring waves in; drift off: the columns of before).
 */
export const DRIFT_CHANNELS = ['drift_X_N', 'drift_Y_N', 'drift_N_Nm'] as const;
/** The wave model's channels with or without the drift's. */
export function waveChannels(drift: boolean): readonly string[] {
  return drift ? [...WAVE_CHANNELS, ...DRIFT_CHANNELS] : WAVE_CHANNELS;
}

/** hydrodynamics.drift: none, the mean of the sea's components, or Newman's slowly varying approximation. */
export type DriftMode = 'off' | 'mean' | 'newman';
export const DRIFT_MODES: readonly DriftMode[] = ['newman', 'mean', 'off'];
const DRIFT_CODE: Readonly<Record<DriftMode, number>> = { off: 0, mean: 1, newman: 2 };

/** Heading change (rad) below which the heading-dependent coefficients are reused. */
export const HEADING_TOLERANCE = 1e-9;

/** A body's linear system as its frame's RAOs take it (FramedWaveLayer.frameSystem). */
export interface FrameSystem {
  readonly body: LinearBodyMatrices;
  /** A and B (36 each) at component i's frequency, as the frame takes them. */
  readonly radiationAt: (i: number, A: Float64Array, B: Float64Array) => void;
}

export abstract class FramedWaveLayer implements ForceModel, WaveLayerModel {
  readonly id = 'wave';
  readonly channels: readonly string[];
  /** Whether the channels hold the drift's (DRIFT_CHANNELS). */
  readonly driftChannels: boolean;
  abstract readonly warnings: ModelWarning[];
  readonly sea: Sea;
  /**
   * The seakeeping frame of the last right-hand-side evaluation (body/seakeepingFrame.ts):
   * [dx, dy, dpsi, dpsi_dot], the predicted wave-frequency motion; the vessel model reads it.
   */
  readonly frame = new Float64Array(FRAME_SIZE);
  /** 0 off, 1 mean, 2 newman. */
  protected driftCode = 0;
  /** Whether the model has drift coefficients at all (the closed form has none). */
  protected hasDrift = false;
  /** Whether prepareFrame has given the frame its RAOs (without: the actual pose, issue 11's frame). */
  protected framed = false;

  protected readonly n: number;
  private readonly cc: Float64Array;
  private readonly ss: Float64Array;
  private readonly pc: Float64Array;
  private readonly ps: Float64Array;
  private readonly dT: Float64Array;
  private cachedHeading = NaN;
  private predHeading = NaN;
  /** The prediction's coefficients at the slow heading (frameAt), and the heading they are for. */
  private readonly pcSlow: Float64Array;
  private readonly psSlow: Float64Array;
  private readonly slowHeading = Float64Array.of(NaN);
  private readonly rowPcSlow: Float64Array;
  private readonly rowPsSlow: Float64Array;
  private readonly rowSlowHeading = Float64Array.of(NaN);
  private readonly headScratch = new Float64Array(1);
  private readonly rowCc: Float64Array;
  private readonly rowSs: Float64Array;
  private readonly rowPc: Float64Array;
  private readonly rowPs: Float64Array;
  private readonly rowDT: Float64Array;
  private rowCachedHeading = NaN;
  private rowPredHeading = NaN;
  private readonly theta: Float64Array;
  private readonly sinTheta: Float64Array;
  private readonly cosTheta: Float64Array;
  private readonly rowPhases: RowPhases;
  private readonly rowFrame = new Float64Array(FRAME_SIZE);
  private readonly pred = new Float64Array(6);
  private readonly trig = new Float64Array(2);
  private readonly shiftScratch = new Float64Array(3);
  private readonly loads = new Float64Array(9);
  private readonly P = new Float64Array(9);
  private readonly frameScratch = new Float64Array(8);
  private readonly clock = new Float64Array(1);
  /** [ramp, elevation] from the sea's allocation-free forms. */
  private readonly rampValue = new Float64Array(2);

  constructor(sea: Sea, driftChannels = false) {
    this.sea = sea;
    this.driftChannels = driftChannels;
    this.channels = waveChannels(driftChannels);
    const n = sea.n;
    this.n = n;
    this.cc = new Float64Array(6 * n); this.ss = new Float64Array(6 * n);
    this.pc = new Float64Array(3 * n); this.ps = new Float64Array(3 * n);
    this.pcSlow = new Float64Array(3 * n); this.psSlow = new Float64Array(3 * n);
    this.rowPcSlow = new Float64Array(3 * n); this.rowPsSlow = new Float64Array(3 * n);
    this.dT = new Float64Array(3 * n);
    this.rowCc = new Float64Array(6 * n); this.rowSs = new Float64Array(6 * n);
    this.rowPc = new Float64Array(3 * n); this.rowPs = new Float64Array(3 * n);
    this.rowDT = new Float64Array(3 * n);
    this.theta = new Float64Array(n);
    this.sinTheta = new Float64Array(n);
    this.cosTheta = new Float64Array(n);
    this.rowPhases = new RowPhases(sea);
  }

  /** The loads' coefficients (6 per component, times the amplitude) at vessel heading psi. */
  protected abstract updateHeading(psi: number, cc: Float64Array, ss: Float64Array): void;
  /** The predicted motion's coefficients (surge, sway, yaw; times the amplitude) at vessel heading psi. */
  protected abstract updatePrediction(psi: number, pc: Float64Array, ps: Float64Array): void;
  /** The mean drift coefficients (surge, sway, yaw per m^2) at vessel heading psi. */
  protected abstract updateDrift(psi: number, T: Float64Array): void;
  /**
   * Builds the RAO (and drift) tables from the run's linear system (set-up; scenario/build.ts
   * calls it once the vessel model exists, and again at a live rebuild that keeps this model).
   */
  abstract prepareFrame(body: LinearBodyMatrices, drift: DriftMode): void;

  /**
   * The linear system prepareFrame last made the RAOs from (the body's matrices and A(omega),
   * B(omega) per sea component as the frame takes them), for a system of bodies' coupled
   * prediction (system/coupledFrame.ts); null before prepareFrame.
   */
  frameSystem: FrameSystem | null = null;
  /** Whether the drift model adds a drift load (a mode other than 'off' and drift data). */
  get driftOn(): boolean { return this.driftCode !== 0; }
  /** Whether the frame predicts the motion (prepareFrame ran and the loads are not phased at a fixed position). */
  get isFramed(): boolean { return this.framed; }
  /** Number of headings of the RAO table's grid. */
  abstract frameHeadingCount(): number;
  /** The vessel heading (rad) of heading g of the RAO table's grid for component i. */
  abstract frameHeadingAt(i: number, g: number): number;
  /**
   * Replaces the RAO table prepareFrame made (same layout, [((i * nG) + g) * 6 + d], re and im)
   * by a coupled one (set-up work; system/coupledFrame.ts). The drift keeps its own.
   */
  abstract useFrameRaos(re: Float64Array, im: Float64Array): void;

  /** X per unit amplitude of every component at vessel heading psi, into re/im [6 i + d] (set-up work: allocates). */
  excitationAt(psi: number, re: Float64Array, im: Float64Array): void {
    const n = this.n, c = new Float64Array(6 * n), s = new Float64Array(6 * n), amp = this.sea.amplitude;
    this.updateHeading(psi, c, s);
    for (let i = 0; i < n; i++) {
      const a = amp[i];
      for (let d = 0; d < 6; d++) {
        // load = c cos + s sin = a Re{X e^{i theta}}: X = (c - i s) / a
        re[6 * i + d] = a > 0 ? c[6 * i + d] / a : 0;
        im[6 * i + d] = a > 0 ? -s[6 * i + d] / a : 0;
      }
    }
  }

  /**
   * The horizontal position at which the loads are phased when fixed (phaseAtFixedPosition), else
   * null (the slow position of the seakeeping frame).
   */
  private fixedPosition: Float64Array | null = null;

  /**
   * Phases the loads at a fixed horizontal position (m, NED) with no seakeeping frame of motion
   * (the frame's RAO prediction is the body's own): a body of a multi-body database that interacts
   * with others, whose own RAOs are not its coupled motion (a wrong prediction would leave a
   * spurious mean of its own; scenario/system.ts). The heading still follows the body.
   */
  phaseAtFixedPosition(x: number, y: number): void {
    this.fixedPosition = Float64Array.of(x, y);
    this.framed = false;
    this.resetCaches();
  }

  /** Forgets the coefficient caches (after prepareFrame changed the tables). */
  protected resetCaches(): void {
    this.cachedHeading = NaN; this.predHeading = NaN; this.rowCachedHeading = NaN; this.rowPredHeading = NaN;
    this.slowHeading[0] = NaN; this.rowSlowHeading[0] = NaN;
    this.driftCode = this.hasDrift ? this.driftCode : 0;
  }

  /** Sets the drift mode (prepareFrame does; 'off' whatever the tables). */
  protected setDrift(mode: DriftMode): void { this.driftCode = this.hasDrift ? DRIFT_CODE[mode] : 0; }

  /**
   * The frame from the phases at the actual position (ct, st), for ramp r (rampValue[0]), the
   * prediction's coefficients pc, ps and the heading h[hi] that turns its surge and sway to NED.
   */
  private predictFrame(h: Float64Array, hi: number, ct: Float64Array, st: Float64Array, pc: Float64Array, ps: Float64Array, frame: Float64Array): void {
    const r = this.rampValue[0], p = this.pred;
    predictMotion(this.n, this.sea.omega, ct, st, pc, ps, p);
    sincosAt(h, hi, this.trig, 0);
    const s = this.trig[0], c = this.trig[1];
    const dxs = r * p[0], dys = r * p[1];
    frame[0] = c * dxs - s * dys;
    frame[1] = s * dxs + c * dys;
    frame[2] = r * p[2];
    frame[3] = r * p[3];
    frame[4] = dxs;
    frame[5] = dys;
    frame[6] = r * p[4];
    frame[7] = r * p[5];
  }

  /**
   * The frame at (x, phases ct, st at the actual position); the loads turn the phases to the slow
   * position as they sum them (frameLoads.ts shiftedLoads: one pass, the bits of turning them
   * first, 2026-12-25: the turn and the sums were a fifth of a wave-example run). The RAOs depend on the heading: they are taken at the SLOW heading psi - psi_wf, the
   * one the loads are taken at (a first pass at the actual heading gives psi_wf). At the actual
   * heading, the linear interpolation between the database's headings has a kink at every grid
   * heading that the wave-frequency yaw crosses: |psi_wf| times the motion left a first-harmonic
   * error of 0.8 % of the yaw at 0.5 m (6 s, 135 deg) and 1.3 % of the sway drift with it.
   * Head and beam seas (no yaw) take one pass. pc0/ps0: the coefficients at the actual heading;
   * pc1/ps1 (and slowHeading[0], the heading they were made for): at the slow one, refreshed here
   * when the heading moved by more than HEADING_TOLERANCE (exact: at all, for the rows: a row is a
   * function of (t, x) alone). No number argument: V8 boxes a double passed to a call it does not inline.
   */
  private frameAt(x: Float64Array, ct: Float64Array, st: Float64Array, pc0: Float64Array, ps0: Float64Array, pc1: Float64Array, ps1: Float64Array, slowHeading: Float64Array, exact: boolean, frame: Float64Array): void {
    if (!this.framed) { frame.fill(0); return; }
    this.predictFrame(x, 11, ct, st, pc0, ps0, frame);
    // (A yaw within the heading caches' tolerance, the closed form's 1e-19 rad in head seas, takes one pass.)
    if (Math.abs(frame[2]) > HEADING_TOLERANCE) {
      const h = this.headScratch;
      h[0] = x[11] - frame[2];
      if (exact ? h[0] !== slowHeading[0] : !(Math.abs(h[0] - slowHeading[0]) <= HEADING_TOLERANCE)) { this.updatePrediction(h[0], pc1, ps1); slowHeading[0] = h[0]; }
      this.predictFrame(h, 0, ct, st, pc1, ps1, frame);
    }
  }

  /**
   * The loads (6, seakeeping frame) and the drift (3) at (t, x) into out[0..8], the frame into
   * this.frame. False (zeros) before the sea's ramp starts.
   */
  private seakeepingLoads(out: Float64Array, time: Float64Array, x: Float64Array): boolean {
    const sea = this.sea;
    sea.rampInto(this.rampValue, 0, time);
    if (this.rampValue[0] === 0 || this.n === 0) { out.fill(0); this.frame.fill(0); return false; }
    const psi0 = x[11];
    if (!(Math.abs(psi0 - this.predHeading) <= HEADING_TOLERANCE)) { this.updatePrediction(psi0, this.pc, this.ps); this.predHeading = psi0; }
    // One call site, the position's array and index chosen (a second call would pass its doubles boxed).
    const fp = this.fixedPosition, px = fp === null ? x : fp, pi = fp === null ? 6 : 0;
    sea.phasesInto(this.theta, time[0], px[pi], px[pi + 1]);
    sincosArray(this.theta, this.n, this.sinTheta, this.cosTheta);
    this.frameAt(x, this.cosTheta, this.sinTheta, this.pc, this.ps, this.pcSlow, this.psSlow, this.slowHeading, false, this.frame);
    const psi = psi0 - this.frame[2];
    if (!(Math.abs(psi - this.cachedHeading) <= HEADING_TOLERANCE)) {
      this.updateHeading(psi, this.cc, this.ss);
      if (this.driftCode !== 0) this.updateDrift(psi, this.dT);
      this.cachedHeading = psi;
    }
    shiftedLoads(this.n, sea.k, sea.cosDir, sea.sinDir, this.frame, this.cosTheta, this.sinTheta, this.cc, this.ss, sea.amplitude, this.dT, this.driftCode, this.shiftScratch, out);
    const r = this.rampValue[0];
    for (let j = 0; j < 6; j++) out[j] *= r;
    const r2 = r * r;
    out[6] *= r2; out[7] *= r2; out[8] *= r2;
    return true;
  }

  /**
   * The mean drift of the whole sea (sum a_i^2 T_i, N and N m in the seakeeping frame: surge,
   * sway, yaw) at vessel heading psi, whatever the drift mode; zeros without drift data.
   */
  meanDriftAt(psi: number, out: Float64Array): void {
    out[0] = out[1] = out[2] = 0;
    if (!this.hasDrift) return;
    const T = new Float64Array(3 * this.n);
    this.updateDrift(psi, T);
    for (let i = 0; i < this.n; i++) {
      const a2 = this.sea.amplitude[i] * this.sea.amplitude[i];
      for (let d = 0; d < 3; d++) out[d] += a2 * T[3 * i + d];
    }
  }

  /** The six first-order loads at (t, x) in the seakeeping frame (before the attitude rotation), into out[0..5]. */
  computeLoads(out: Float64Array, t: number, x: Float64Array): void {
    this.clock[0] = t;
    const s = this.loads;
    this.seakeepingLoads(s, this.clock, x);
    for (let j = 0; j < 6; j++) out[j] = s[j];
  }

  addLoads(tau: Float64Array, time: Float64Array, x: Float64Array): void {
    const s = this.loads;
    if (!this.seakeepingLoads(s, time, x)) return;
    // The first-order moment about CO from the one about its slow point; the drift load adds
    // to the force and yaw moment, in the same frame.
    aboutSlowPointInPlace(this.frame, s, 0);
    s[0] += s[6]; s[1] += s[7]; s[5] += s[8];
    seakeepingRotation(this.P, x, this.frame, this.frameScratch);
    seakeepingToBodyInPlace(this.P, s, 0);
    for (let j = 0; j < 6; j++) tau[j] += s[j];
  }

  seaLayers(): SeaLayer[] { return [{ sea: this.sea, fades: [] }]; }

  /** The run's output grid, for the elevation channel's recurrence (Sea.originElevationInto). */
  setOutputGrid(t0: number, interval: number): void { this.sea.setOutputGrid(t0, interval); }

  sampleChannels(out: Float64Array, offset: number, t: number, x: Float64Array): void {
    this.clock[0] = t;
    this.sampleChannelsAt(out, offset, this.clock, x);
  }

  /**
   * The row's channels: the elevation at the earth origin, the first-order loads and the drift
   * load (seakeeping frame), the phases from the elevation's time phasors (RowPhases): they
   * differ from the right-hand side's direct form by rounding only, and are a function of (t, x)
   * alone. The right-hand side's coefficients where they hold for the row's headings, else the
   * rows' own: a row never refreshes what the next step sees.
   */
  sampleChannelsAt(out: Float64Array, offset: number, time: Float64Array, x: Float64Array): void {
    const e = this.rampValue, sea = this.sea;
    if (!sea.rowForm(e, 0, time) || this.n === 0) {
      for (let j = 0; j < this.channels.length; j++) out[offset + j] = 0;
      return;
    }
    const psi0 = x[11];
    const ownPred = !(Math.abs(psi0 - this.predHeading) <= HEADING_TOLERANCE);
    if (ownPred && psi0 !== this.rowPredHeading) { this.updatePrediction(psi0, this.rowPc, this.rowPs); this.rowPredHeading = psi0; }
    const ct = this.cosTheta, st = this.sinTheta;
    const fp = this.fixedPosition;
    rowPhasorsInto(out, offset, sea, this.rowPhases, fp === null ? x : fp, fp === null ? 6 : 0, e, ct, st);
    this.frameAt(x, ct, st, ownPred ? this.rowPc : this.pc, ownPred ? this.rowPs : this.ps, this.rowPcSlow, this.rowPsSlow, this.rowSlowHeading, true, this.rowFrame);
    const psi = psi0 - this.rowFrame[2];
    const own = !(Math.abs(psi - this.cachedHeading) <= HEADING_TOLERANCE);
    if (own && psi !== this.rowCachedHeading) {
      this.updateHeading(psi, this.rowCc, this.rowSs);
      if (this.driftCode !== 0) this.updateDrift(psi, this.rowDT);
      this.rowCachedHeading = psi;
    }
    const s = this.loads;
    shiftedLoads(this.n, sea.k, sea.cosDir, sea.sinDir, this.rowFrame, ct, st, own ? this.rowCc : this.cc, own ? this.rowSs : this.ss, sea.amplitude, own ? this.rowDT : this.dT, this.driftCode, this.shiftScratch, s);
    const r = e[0], r2 = r * r;
    for (let j = 0; j < 6; j++) out[offset + 1 + j] = r * s[j];
    if (this.driftChannels) for (let j = 0; j < 3; j++) out[offset + 7 + j] = r2 * s[6 + j];
  }

  abstract radiationDampingAt(time: Float64Array, out: Float64Array): void;
}
