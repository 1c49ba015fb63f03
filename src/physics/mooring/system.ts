/**
 * A spread of quasi-static catenary mooring lines acting on the barge (ForceModel).
 *
 * Each line runs from an anchor fixed on the seabed (NED) to a fairlead fixed on the hull (body
 * frame). At every evaluation the fairlead moves with the full 6-DOF pose,
 *   r_fair_ned = p + R(Theta) r_fair_body,
 * the line is solved in its vertical plane for the HORIZONTAL span XF = |(r_fair - r_anchor)_xy|
 * and the vertical span ZF = z_anchor - z_fair (NED z down), and its pull at the fairlead,
 *   F_ned = (-HF u_x, -HF u_y, +VF),  u = horizontal unit vector anchor -> fairlead,
 * is applied as body-frame force f = R^T F_ned and moment r_fair_body x f about CO.
 *
 * Line parting is discrete and happens only in afterStep (never inside addLoads, which adaptive
 * integrators call for rejected trial stages too).
 */

import type { ForceModel, ModelWarning, SimulationEvent } from '../body/forceModel.ts';
import { ETA } from '../body/forceModel.ts';
import {
  copyCatenaryResult, createCatenaryResult, fillCatenaryProfile, solveCatenaryAt, type CatenaryResult,
} from './catenary.ts';
import { cos, sin, sincosAt } from '../math/detmath.ts';
import { rotationFromTrig, turnToHeadingAxes } from '../body/kinematics.ts';

/** Density of steel used to convert a chain's mass in air to submerged weight (kg/m^3). */
export const STEEL_DENSITY = 7850;
/** Default fraction of MBL above which a line is flagged 'warning' (API RP 2SK intact, dynamic analysis: SF 1.67). */
export const DEFAULT_WARNING_FRACTION = 0.6;

/** Line status as written to the `line{i}_status` channel. */
export const LINE_OK = 0;
export const LINE_WARNING = 1;
export const LINE_BROKEN = 2;
export type LineStatus = typeof LINE_OK | typeof LINE_WARNING | typeof LINE_BROKEN;

/** Submerged weight per metre W = m g (1 - rho_w / rho_steel) (N/m) of a steel line of mass m (kg/m in air). */
export function submergedWeightFromMass(massPerMetre: number, rhoWater: number, g: number, steelDensity = STEEL_DENSITY): number {
  return massPerMetre * g * (1 - rhoWater / steelDensity);
}

/**
 * Nominal diameter (m) of R4 studless chain of mass m kg/m: m = 20.0e3 d^2 (MoorPy
 * MoorProps_default.yaml, after DNV-OS-E301).
 */
export function chainDiameterFromMass(massPerMetre: number): number {
  return Math.sqrt(massPerMetre / 20.0e3);
}

/** Axial stiffness of R4 studless chain: EA = 85.6e9 d^2 - 3.93e7 d^3 N (MoorPy default library). */
export function chainEaFromMass(massPerMetre: number): number {
  const d = chainDiameterFromMass(massPerMetre);
  return 85.6e9 * d * d - 3.93e7 * d * d * d;
}

/** One line as the system needs it, SI units. */
export interface MooringLineDef {
  /** Anchor position in NED (m); z = water depth for an anchor on the seabed. */
  readonly anchorNed: readonly [number, number, number];
  /** Fairlead position in the body frame about CO (m). */
  readonly fairleadBody: readonly [number, number, number];
  /** Unstretched length (m). */
  readonly length: number;
  /** Submerged weight per metre (N/m). */
  readonly submergedWeight: number;
  /** Axial stiffness (N). */
  readonly ea: number;
  /** Minimum breaking load (N). */
  readonly mbl: number;
  /** Seabed friction coefficient (-), default 0. */
  readonly friction?: number;
  /** Display name ('bow starboard'); defaults to 'line i'. */
  readonly name?: string;
}

export interface MooringSystemOptions {
  readonly lines: readonly MooringLineDef[];
  /** Fraction of MBL above which status is 'warning' (default DEFAULT_WARNING_FRACTION). */
  readonly warningFraction?: number;
  /** When false, a line at or above MBL is only flagged (status 2) and keeps pulling. Default true. */
  readonly allowParting?: boolean;
  /** Id (channel prefix); default 'mooring'. */
  readonly id?: string;
}

interface LineState {
  readonly def: MooringLineDef;
  readonly name: string;
  readonly cb: number;
  /** Warm start and latest answer (changed by every solve). */
  readonly result: CatenaryResult;
  /** The answer for an output row: solved from a copy of `result`, so sampling never moves the warm start. */
  readonly sample: CatenaryResult;
  /**
   * The answer at the end of the previous step (the start of the current one), kept for the rows:
   * a row's solve starts from whichever of it and `result` (the current step's end) is nearer.
   */
  readonly stepStart: CatenaryResult;
  /** Horizontal unit vector anchor -> fairlead of the latest solve. */
  ux: number;
  uy: number;
  parted: boolean;
  partedAt: number;
  warnedOverload: boolean;
  warnedUplift: boolean;
  warnedSolver: boolean;
}

export class MooringSystem implements ForceModel {
  readonly id: string;
  readonly channels: readonly string[];
  /** Per line, the first part of its column names (lineChannelStems of the names). */
  private readonly channelStems: readonly string[];
  readonly warnings: ModelWarning[] = [];
  /** Fraction of the MBL above which a line is flagged (a live setting: it only changes the status). */
  warningFraction: number;
  readonly allowParting: boolean;
  private readonly lines: LineState[];
  private readonly rot = new Float64Array(9);
  private readonly fairNed = new Float64Array(3);
  private readonly tau6 = new Float64Array(6);
  private readonly etaScratch = new Float64Array(6);
  private readonly tauPlus = new Float64Array(6);
  private readonly tauMinus = new Float64Array(6);
  private readonly profile2d: Float64Array;
  private readonly noTime = new Float64Array(1);
  private readonly angles = new Float64Array(3);
  private readonly trig = new Float64Array(6);
  /** [XF, ZF, L, W, EA, CB] for solveCatenaryAt. */
  private readonly solveArgs = new Float64Array(6);
  /**
   * The pose (6) at which every intact line's result was last solved, valid while poseSolved[6]
   * is 1: the step-end check (afterStep) finds the lines already solved there by the step's last
   * stage (DOPRI5's FSAL stage is at the step's end state) and does not solve them again.
   */
  private readonly poseSolved = new Float64Array(7);

  constructor(options: MooringSystemOptions) {
    this.id = options.id ?? 'mooring';
    this.warningFraction = options.warningFraction ?? DEFAULT_WARNING_FRACTION;
    this.allowParting = options.allowParting ?? true;
    this.lines = options.lines.map((def, i) => ({
      def, name: def.name ?? `line ${i + 1}`, cb: def.friction ?? 0, result: createCatenaryResult(), sample: createCatenaryResult(), stepStart: createCatenaryResult(),
      ux: 0, uy: 0, parted: false, partedAt: Number.NaN,
      warnedOverload: false, warnedUplift: false, warnedSolver: false,
    }));
    this.channelStems = lineChannelStems(this.lines.map((l) => l.name));
    const channels: string[] = [];
    for (const stem of this.channelStems) {
      channels.push(`${stem}_tension_kN`, `${stem}_fairlead_H_kN`, `${stem}_fairlead_V_kN`, `${stem}_status`);
    }
    this.channels = channels;
    this.profile2d = new Float64Array(2 * 256);
  }

  get lineCount(): number { return this.lines.length; }

  /** Line k's minimum breaking load (N). */
  lineBreakingLoad(k: number): number { return this.lines[k].def.mbl; }

  /** Restores all lines (un-parts them) and clears warm starts, for a simulation reset. */
  reset(): void {
    this.poseSolved[6] = 0;
    for (const line of this.lines) {
      line.parted = false; line.partedAt = Number.NaN;
      line.warnedOverload = false; line.warnedUplift = false; line.warnedSolver = false;
      for (const r of [line.result, line.stepStart]) { r.hasSolution = false; r.converged = false; r.hf = 0; r.vf = 0; }
    }
  }

  /**
   * Takes over the state of the system it replaces after a live change (same line order): the
   * warm starts, the parted lines and the warnings given, so the lines re-solve from where they
   * were and a parted line stays parted.
   */
  adoptStateFrom(old: MooringSystem): void {
    this.poseSolved[6] = 0;
    for (let k = 0; k < Math.min(this.lines.length, old.lines.length); k++) {
      const a = this.lines[k], b = old.lines[k];
      copyCatenaryResult(a.result, b.result);
      copyCatenaryResult(a.stepStart, b.stepStart);
      a.ux = b.ux; a.uy = b.uy;
      a.parted = b.parted; a.partedAt = b.partedAt;
      a.warnedOverload = b.warnedOverload; a.warnedUplift = b.warnedUplift; a.warnedSolver = b.warnedSolver;
    }
  }

  /** Reconnects every parted line (a live action); returns the names of the lines reconnected. */
  reconnect(): string[] {
    this.poseSolved[6] = 0;
    const names: string[] = [];
    for (const line of this.lines) {
      if (!line.parted) continue;
      line.parted = false; line.partedAt = Number.NaN; line.warnedOverload = false;
      names.push(line.name);
    }
    return names;
  }

  /** Solves line k at pose eta (6 numbers at etaOffset) into its result; returns the result. */
  private solveLine(k: number, eta: ArrayLike<number>, etaOffset: number, oneStep = false): CatenaryResult {
    const line = this.lines[k];
    return this.solveLineInto(line.result, line, eta, etaOffset, oneStep);
  }

  /** Solves `line` at pose eta (rotation already in this.rot) into `into`, which is also the warm start. */
  private solveLineInto(into: CatenaryResult, line: LineState, eta: ArrayLike<number>, etaOffset: number, oneStep = false): CatenaryResult {
    const R = this.rot;
    const b = line.def.fairleadBody, a = line.def.anchorNed;
    const f = this.fairNed;
    for (let i = 0; i < 3; i++) {
      f[i] = eta[etaOffset + i] + R[3 * i] * b[0] + R[3 * i + 1] * b[1] + R[3 * i + 2] * b[2];
    }
    const dx = f[0] - a[0], dy = f[1] - a[1];
    // A plain square root (IEEE-exact): spans of metres to kilometres, far from overflow.
    const xf = Math.sqrt(dx * dx + dy * dy);
    const args = this.solveArgs;
    // Horizontal direction anchor -> fairlead; arbitrary (and irrelevant, HF = 0) when vertical.
    // Kept only for the line's own answer (a sample leaves the line as it was).
    if (into === line.result) {
      line.ux = xf > 0 ? dx / xf : 0;
      line.uy = xf > 0 ? dy / xf : 0;
    }
    args[0] = xf;
    args[1] = a[2] - f[2];
    args[2] = line.def.length; args[3] = line.def.submergedWeight; args[4] = line.def.ea; args[5] = line.cb;
    return solveCatenaryAt(into, args, true, oneStep);
  }

  /**
   * this.rot = R(phi, theta, psi), kinematics.ts rotationFromTrig on sincosAt (angles
   * and results through arrays, so nothing is boxed on the hot path).
   */
  private setRotation(eta: ArrayLike<number>, etaOffset: number): void {
    const ang = this.angles, sc = this.trig;
    ang[0] = eta[etaOffset + 3]; ang[1] = eta[etaOffset + 4]; ang[2] = eta[etaOffset + 5];
    sincosAt(ang, 0, sc, 0); sincosAt(ang, 1, sc, 2); sincosAt(ang, 2, sc, 4);
    rotationFromTrig(this.rot, sc);
  }

  /**
   * Adds the lines' body-frame load about CO at pose eta (6 numbers at etaOffset) to tau. oneStep
   * (the right-hand side): a warm solve may end after one small Newton step (solveCatenaryAt).
   */
  private accumulate(tau: Float64Array, eta: ArrayLike<number>, etaOffset: number, oneStep = false): void {
    this.setRotation(eta, etaOffset);
    this.notePose(eta, etaOffset);
    const R = this.rot;
    for (let k = 0; k < this.lines.length; k++) {
      const line = this.lines[k];
      if (line.parted) continue;
      const r = this.solveLine(k, eta, etaOffset, oneStep);
      if (!r.hasSolution) continue;
      const fx = -r.hf * line.ux, fy = -r.hf * line.uy, fz = r.vf;
      // f_body = R^T F_ned.
      const bx = R[0] * fx + R[3] * fy + R[6] * fz;
      const by = R[1] * fx + R[4] * fy + R[7] * fz;
      const bz = R[2] * fx + R[5] * fy + R[8] * fz;
      const p = line.def.fairleadBody;
      tau[0] += bx; tau[1] += by; tau[2] += bz;
      tau[3] += p[1] * bz - p[2] * by;
      tau[4] += p[2] * bx - p[0] * bz;
      tau[5] += p[0] * by - p[1] * bx;
    }
  }

  addLoads(tau: Float64Array, _time: Float64Array, x: Float64Array): void {
    this.accumulate(tau, x, ETA, true);
  }

  /** Body-frame mooring load [X, Y, Z, K, M, N] about CO at pose eta = [x, y, z, phi, theta, psi]. */
  loadsAtPose(eta: ArrayLike<number>, out: Float64Array): Float64Array {
    out.fill(0, 0, 6);
    this.accumulate(out, eta, 0);
    return out;
  }

  /**
   * Tangent restoring stiffness K_ij = -d tau_i / d eta_j (6x6 row-major into out, N/m, N, N m/rad),
   * tau in body axes about CO, eta the NED pose with zyx Euler angles; central differences with
   * steps 1e-3 m / 1e-5 rad. Exact to FD error because each line solve converges to ~1e-11.
   * The static curve's slope (analysis/mooringCurve.ts: its force is the body-axes load against a
   * surge or sway offset, angles held). Not the seakeeping frame's: that is slowAxesStiffness.
   */
  restoringStiffness(eta: ArrayLike<number>, out: Float64Array): Float64Array {
    const e = this.etaScratch;
    for (let j = 0; j < 6; j++) {
      const h = j < 3 ? 1e-3 : 1e-5;
      for (let i = 0; i < 6; i++) e[i] = eta[i];
      e[j] = eta[j] + h;
      this.loadsAtPose(e, this.tauPlus);
      e[j] = eta[j] - h;
      this.loadsAtPose(e, this.tauMinus);
      for (let i = 0; i < 6; i++) out[6 * i + j] = -(this.tauPlus[i] - this.tauMinus[i]) / (2 * h);
    }
    // Leave warm starts at the pose itself.
    this.loadsAtPose(eta, this.tau6);
    return out;
  }

  /**
   * Tangent stiffness of the load in the SLOW-HEADING axes, K_ij = -d tau_s,i / d eta_j (6x6
   * row-major into out): tau_s = Rz(psi_s)^T R(phi, theta, psi) tau_b, forces and moments about CO
   * alike, with psi_s = eta[5] held while differentiating (the axes the seakeeping frame's
   * first-order equations are written in; system/coupledFrame.ts's loadOf takes the same turn for
   * connections). restoringStiffness's body-axes derivative also holds the static load turned with
   * the body's roll, pitch and yaw, -S(Theta) F_0 (K_body[i][3+j] = K_slow[i][3+j] + (e_j x F_0)_i
   * at zero roll and pitch, F_0 the force for rows 0-2 and the moment for rows 3-5): in the time
   * domain the restoring's and the other loads' own turned static parts cancel it, and the frame's
   * hydrostatics (linear-consistent) leave it out. Same differences as restoringStiffness. Set-up
   * work (it allocates nothing, but moves the warm starts; they are left at eta).
   */
  slowAxesStiffness(eta: ArrayLike<number>, out: Float64Array): Float64Array {
    const e = this.etaScratch, psiS = eta[5];
    for (let j = 0; j < 6; j++) {
      const h = j < 3 ? 1e-3 : 1e-5;
      for (let i = 0; i < 6; i++) e[i] = eta[i];
      e[j] = eta[j] + h;
      this.loadsAtPose(e, this.tauPlus);
      turnToHeadingAxes(this.rot, 0, this.tauPlus, 0, psiS, this.tauPlus, 0); // this.rot: the pose just evaluated
      e[j] = eta[j] - h;
      this.loadsAtPose(e, this.tauMinus);
      turnToHeadingAxes(this.rot, 0, this.tauMinus, 0, psiS, this.tauMinus, 0);
      for (let i = 0; i < 6; i++) out[6 * i + j] = -(this.tauPlus[i] - this.tauMinus[i]) / (2 * h);
    }
    this.loadsAtPose(eta, this.tau6);
    return out;
  }

  /**
   * Its tangent stiffness at eta for the seakeeping frame's RAOs: slowAxesStiffness, the load's
   * derivative in the slow-heading axes (docs/hydrodynamics.md §4.6: the body-axes
   * restoringStiffness put the static pull times the pitch into surge, 6.8 % of wave-mooring's
   * surge at 6 s 135 deg); quasi-static lines have no damping.
   */
  addLinearisation(eta: ArrayLike<number>, K: Float64Array): void {
    const k = this.slowAxesStiffness(eta, new Float64Array(36));
    for (let i = 0; i < 36; i++) K[i] += k[i];
  }

  /** Status of line k from its latest solve. */
  lineStatus(k: number): LineStatus {
    const line = this.lines[k];
    if (line.parted) return LINE_BROKEN;
    return this.statusOf(line, line.result.tension);
  }

  private statusOf(line: LineState, t: number): LineStatus {
    if (t >= line.def.mbl) return LINE_BROKEN;
    if (t >= this.warningFraction * line.def.mbl) return LINE_WARNING;
    return LINE_OK;
  }

  isParted(k: number): boolean { return this.lines[k].parted; }

  lineName(k: number): string { return this.lines[k].name; }

  /** The first part of line k's CSV columns, from its name ('bow_starboard': bow_starboard_tension_kN, ...). */
  lineChannel(k: number): string { return this.channelStems[k]; }

  lineDef(k: number): MooringLineDef { return this.lines[k].def; }

  /** Latest solved state of line k (read-only view; changes with every evaluation). */
  lineResult(k: number): Readonly<CatenaryResult> { return this.lines[k].result; }

  /** Solves every intact line at state x (for outputs and drawing). */
  update(x: Float64Array): void {
    this.setRotation(x, ETA);
    this.notePose(x, ETA);
    for (let k = 0; k < this.lines.length; k++) if (!this.lines[k].parted) this.solveLine(k, x, ETA);
  }

  /** Records the pose every intact line is about to be solved at (see poseSolved). */
  private notePose(eta: ArrayLike<number>, etaOffset: number): void {
    const p = this.poseSolved;
    for (let i = 0; i < 6; i++) p[i] = eta[etaOffset + i];
    p[6] = 1;
  }

  /** Whether every intact line's result is already the solve at the pose of state x. */
  private solvedAt(x: Float64Array): boolean {
    const p = this.poseSolved;
    if (p[6] !== 1) return false;
    for (let i = 0; i < 6; i++) if (p[i] !== x[ETA + i]) return false;
    return true;
  }

  /**
   * Profile of line k in NED from its latest solve: nPoints (x, y, z) triples from anchor to
   * fairlead into out. A parted line is drawn lying on the seabed from its anchor toward the
   * fairlead's last position. Returns the number of points written.
   */
  lineProfileNed(k: number, out: Float64Array, nPoints: number): number {
    const line = this.lines[k];
    const a = line.def.anchorNed;
    const n = Math.min(Math.floor(nPoints), Math.floor(out.length / 3), this.profile2d.length / 2);
    if (line.parted || !line.result.hasSolution) {
      if (n < 2) return 0;
      for (let i = 0; i < n; i++) {
        const s = (line.def.length * i) / (n - 1);
        out[3 * i] = a[0] + line.ux * s; out[3 * i + 1] = a[1] + line.uy * s; out[3 * i + 2] = a[2];
      }
      return n;
    }
    const m = fillCatenaryProfile(line.result, this.profile2d, n);
    for (let i = 0; i < m; i++) {
      const xh = this.profile2d[2 * i], zUp = this.profile2d[2 * i + 1];
      out[3 * i] = a[0] + line.ux * xh;
      out[3 * i + 1] = a[1] + line.uy * xh;
      out[3 * i + 2] = a[2] - zUp;
    }
    return m;
  }

  /**
   * Each intact line solved at x into its own sample result, warm-started from a copy of the
   * line's latest answer: the integrator's warm starts (and so the trajectory) never depend on
   * which rows were sampled.
   */
  sampleChannels(out: Float64Array, offset: number, _t: number, x: Float64Array): void {
    this.sampleChannelsAt(out, offset, this.noTime, x);
  }

  sampleChannelsAt(out: Float64Array, offset: number, _time: Float64Array, x: Float64Array): void {
    this.setRotation(x, ETA);
    for (let k = 0; k < this.lines.length; k++) {
      const line = this.lines[k], o = offset + 4 * k;
      let r = line.result;
      if (!line.parted) {
        r = copyCatenaryResult(line.sample, this.nearerWarmStart(line, x));
        this.solveLineInto(r, line, x, ETA, true);
      }
      const pulls = !line.parted && r.hasSolution;
      out[o] = pulls ? r.tension / 1000 : 0;
      out[o + 1] = pulls ? r.hf / 1000 : 0;
      out[o + 2] = pulls ? r.vf / 1000 : 0;
      out[o + 3] = line.parted ? LINE_BROKEN : this.statusOf(line, r.tension);
    }
  }

  /**
   * The warm start for a row at state x (rotation in this.rot): the step's end (`result`) or its
   * start (`stepStart`), whichever solved a horizontal span nearer the row's. A choice between two
   * answers that depend only on the steps, so the row does not depend on the rows before it.
   */
  private nearerWarmStart(line: LineState, x: Float64Array): CatenaryResult {
    const a = line.stepStart, b = line.result;
    if (!(a.hasSolution && a.converged)) return b;
    const R = this.rot, f = line.def.fairleadBody, an = line.def.anchorNed;
    const dx = x[ETA] + R[0] * f[0] + R[1] * f[1] + R[2] * f[2] - an[0];
    const dy = x[ETA + 1] + R[3] * f[0] + R[4] * f[1] + R[5] * f[2] - an[1];
    const xf = Math.sqrt(dx * dx + dy * dy); // as solveLineInto
    return Math.abs(xf - a.xf) < Math.abs(xf - b.xf) ? a : b;
  }

  afterStep(t: number, x: Float64Array, events: SimulationEvent[]): boolean {
    this.noTime[0] = t;
    return this.afterStepAt(this.noTime, x, events);
  }

  afterStepAt(time: Float64Array, x: Float64Array, events: SimulationEvent[]): boolean {
    // Re-solving at the pose the lines were last solved at would start from their own answers
    // and take no Newton step: the same bits, so it is skipped.
    if (!this.solvedAt(x)) this.update(x);
    for (let k = 0; k < this.lines.length; k++) copyCatenaryResult(this.lines[k].stepStart, this.lines[k].result);
    let changed = false;
    for (let k = 0; k < this.lines.length; k++) {
      const line = this.lines[k], r = line.result, def = line.def;
      if (line.parted) continue;
      if (!r.converged && !line.warnedSolver) {
        line.warnedSolver = true;
        this.warnings.push({ code: 'mooring.solver', message: `${line.name} (line ${k + 1}): catenary solve failed at t = ${time[0].toFixed(3)} s (${r.reason}); using its last good answer.` });
      }
      if (r.anchorUplift && !line.warnedUplift) {
        line.warnedUplift = true;
        this.warnings.push({ code: 'mooring.anchor_uplift', message: `${line.name} (line ${k + 1}) lifts its anchor at t = ${time[0].toFixed(3)} s (VA = ${(r.va / 1000).toFixed(1)} kN); drag anchors need VA = 0.` });
      }
      if (r.tension < def.mbl) continue;
      const what = `${line.name} (line ${k + 1}) tension ${(r.tension / 1000).toFixed(1)} kN >= MBL ${(def.mbl / 1000).toFixed(1)} kN`;
      if (this.allowParting) {
        line.parted = true;
        line.partedAt = time[0];
        events.push({ t: time[0], code: 'mooring.line_parted', message: `${what}: the line parted at t = ${time[0].toFixed(3)} s.` });
        changed = true;
      } else if (!line.warnedOverload) {
        line.warnedOverload = true;
        this.warnings.push({ code: 'mooring.line_overload', message: `${what} at t = ${time[0].toFixed(3)} s; parting is disabled, so the line keeps pulling.` });
      }
    }
    return changed;
  }
}

// ------------------------------------------------------------------------------------------------
// Default four-point spread

/** Parameters of the symmetric four-corner spread (the original demo's 'Mooring Configuration'). */
export interface SpreadParams {
  /** Angle of each line from the ship's x axis in the horizontal plane (rad). */
  readonly spreadAngle: number;
  /** Horizontal fairlead-to-anchor distance (m). */
  readonly radialDistance: number;
  /** Unstretched line length (m). */
  readonly lineLength: number;
  /** Line mass per metre in air (kg/m). */
  readonly massPerMetre: number;
  /** Minimum breaking load (N). */
  readonly mbl: number;
  /** Axial stiffness (N); default: R4 studless chain of that mass (chainEaFromMass). */
  readonly ea?: number;
  /** Seabed friction coefficient, default 0. */
  readonly friction?: number;
}

export interface HullBox {
  readonly length: number;
  readonly breadth: number;
  readonly depth: number;
  readonly draft: number;
}

export const DEFAULT_SPREAD: SpreadParams = {
  spreadAngle: (45 * Math.PI) / 180,
  radialDistance: 200,
  lineLength: 222,
  massPerMetre: 200,
  mbl: 500e3,
};

/**
 * Four lines from the deck corners (x = +-L/2, y = +-B/2, z = -(D - T): deck edge, above the
 * waterline, as the original demo attached them), each splayed spreadAngle from the ship's x
 * axis outward, anchor radialDistance (horizontal) from its own fairlead, on the seabed
 * (z = waterDepth NED), for the barge at the NED origin with zero heading. Fairleads and anchors
 * are mirrored exactly. Order: 1 bow-starboard, 2 bow-port, 3 stern-port, 4 stern-starboard.
 */
export function defaultSpreadLines(
  spread: SpreadParams, hull: HullBox, waterDepth: number, rhoWater: number, g: number,
): MooringLineDef[] {
  const zDeck = -(hull.depth - hull.draft);
  const w = submergedWeightFromMass(spread.massPerMetre, rhoWater, g);
  const ea = spread.ea ?? chainEaFromMass(spread.massPerMetre);
  const c = cos(spread.spreadAngle), s = sin(spread.spreadAngle);
  const corners: [number, number, string][] = [
    [1, 1, 'bow starboard'], [1, -1, 'bow port'], [-1, -1, 'stern port'], [-1, 1, 'stern starboard'],
  ];
  return corners.map(([sx, sy, name]) => {
    const fx = (sx * hull.length) / 2, fy = (sy * hull.breadth) / 2;
    return {
      name,
      fairleadBody: [fx, fy, zDeck] as const,
      anchorNed: [fx + sx * spread.radialDistance * c, fy + sy * spread.radialDistance * s, waterDepth] as const,
      length: spread.lineLength,
      submergedWeight: w,
      ea,
      mbl: spread.mbl,
      friction: spread.friction ?? 0,
    };
  });
}

/**
 * The first part of each line's CSV columns, from its display name as the page shows it: 'bow
 * starboard' -> 'bow_starboard' (bow_starboard_tension_kN, ..._fairlead_H_kN, ..._fairlead_V_kN,
 * ..._status). Lower case, every run of other characters than a-z and 0-9 one '_'; a name that
 * leaves nothing is 'line_i', one that starts with a digit gets 'line_' before it, and a stem met
 * before gets '_i' after it (i the line's 1-based number), so every column is unique and safe in a
 * CSV header.
 */
export function lineChannelStems(names: readonly string[]): string[] {
  const used = new Set<string>();
  return names.map((name, k) => {
    let stem = name.toLowerCase().replace(/[^a-z0-9]+/g, '_').slice(0, 40).replace(/^_+|_+$/g, '');
    if (stem === '') stem = `line_${k + 1}`;
    else if (/^[0-9]/.test(stem)) stem = `line_${stem}`;
    while (used.has(stem)) stem = `${stem}_${k + 1}`;
    used.add(stem);
    return stem;
  });
}
