/**
 * A system of bodies and connections, assembled into one state and one right-hand side: the
 * place where the state of the whole system is laid out.
 *
 *   x = [ body 1 | body 2 | ... | body N | connection states ]
 *
 * Body k's block is its own equations' state (VesselModel: [nu; eta; radiation memory; phase
 * filter]), so a body reads its block exactly as a lone vessel reads the whole state; a fixed body
 * (a quay) has no block. Connection states follow (a dynamic line's internal nodes). One
 * evaluation: the bodies' kinematics from their blocks, every connection's loads on them (and its
 * state derivatives), then each body's equations with the connections' load added as one more
 * force model (AppliedLoad). Each body keeps its own hydrodynamics (its own database, radiation
 * memory and sea loads); the sea is shared. Bodies of one multi-body database also share their
 * radiation: the coupled memory is a connection (connections/radiationCoupling.ts) and the coupled
 * added mass at infinite frequency a MassCoupling applied after the bodies' own equations.
 */
import { ETA, NU, type ForceModel, type ModelWarning, type SimulationEvent } from '../body/forceModel.ts';
import type { AppliedLoad } from '../body/appliedLoad.ts';
import type { VesselModel } from '../body/vesselModel.ts';
import { rotationFromTrig } from '../body/kinematics.ts';
import { deckEdgeAngle } from '../body/restoring.ts';
import { sincosAt } from '../math/detmath.ts';
import { STABILITY_SAFETY, dopri5StableStep } from '../integrator/dopri5.ts';
import { BodyKinematics, type Connection } from '../connections/connection.ts';
import type { CoupledFrameReport } from './coupledFrame.ts';

const RAD_TO_DEG = 180 / Math.PI;

/** The motion columns of one body, after its prefix. */
export const BODY_MOTION_CHANNELS: readonly string[] = [
  'x_m', 'y_m', 'z_m', 'roll_deg', 'pitch_deg', 'yaw_deg',
  'u_m_s', 'v_m_s', 'w_m_s', 'p_deg_s', 'q_deg_s', 'r_deg_s',
];

export interface SystemBody {
  readonly name: string;
  /** Column prefix of its motion and force-model channels ('' for a lone floating body). */
  readonly prefix: string;
  /** Its equations (null: a fixed body, which does not move). */
  readonly model: VesselModel | null;
  /** Where the connections' load on it enters its equations (one of model.forceModels). */
  readonly applied: AppliedLoad | null;
  /** The pose of a fixed body (NED position, zyx Euler angles; 6). */
  readonly fixedPose: Float64Array | null;
  /** Its initial block (model.stateSize), for a floating body. */
  readonly x0: Float64Array | null;
  /** A fixed body's box in its frame (centre, half extents; m), for drawing. */
  readonly box?: { readonly centre: readonly [number, number, number]; readonly half: readonly [number, number, number] } | null;
}

/** Subarray views of a few parent buffers, made once per buffer (the integrator's stages and the simulation's scratch). */
class Views {
  private readonly parents: Float64Array[] = [];
  private readonly views: Float64Array[] = [];
  private next = 0;
  constructor(private readonly offset: number, private readonly length: number) {}
  of(parent: Float64Array): Float64Array {
    const p = this.parents;
    for (let i = 0; i < p.length; i++) if (p[i] === parent) return this.views[i];
    const view = parent.subarray(this.offset, this.offset + this.length);
    if (p.length < 24) { p.push(parent); this.views.push(view); }
    else { p[this.next] = parent; this.views[this.next] = view; this.next = (this.next + 1) % 24; }
    return view;
  }
}

/**
 * The coupled added mass of bodies of one multi-body database: their accelerations from their own
 * equations, a = blockdiag(M_b)^-1 f, become nu_dot = C a, C = M_sys^-1 blockdiag(M_b) (6n x 6n,
 * hydro/coupling.ts massCoupling), which solves M_sys nu_dot = f with the A_bc(inf) blocks in
 * M_sys. C is made once at the bodies' rest attitude (the seakeeping frame's Q = I): exact for
 * the linear problem, an error of second order in the angles otherwise.
 */
export interface MassCoupling {
  /** The coupled bodies (system indices), in C's order. */
  readonly bodies: readonly number[];
  readonly C: Float64Array;
}

export class BodySystem {
  readonly bodies: readonly SystemBody[];
  readonly connections: readonly Connection[];
  /** Offset of each body's block (-1 for a fixed body). */
  readonly offsets: Int32Array;
  readonly stateSize: number;
  /** Every column of a row: t_s, each floating body's motion and force-model channels, each connection's. */
  readonly channels: readonly string[];
  /** Every force model of every body (warnings, output grid). */
  readonly forceModels: readonly ForceModel[];
  /** [from, to) ranges of the states an output row reads, flattened. */
  readonly rowStates: Int32Array;
  readonly kinematics: BodyKinematics;
  readonly warnings: ModelWarning[] = [];
  private readonly views: Views[];
  private readonly trig = new Float64Array(6);
  private readonly angles = new Float64Array(3);
  private readonly stepTime = new Float64Array(1);
  private readonly warnedAngle: Uint8Array;
  private readonly angleLimits: Float64Array;

  /** The coupled first-order prediction its bodies' seakeeping frames were given (system/coupledFrame.ts), or null. */
  coupledFrame: CoupledFrameReport | null = null;

  private readonly massCoupling: MassCoupling | null;
  private readonly coupledAcc: Float64Array;

  constructor(bodies: readonly SystemBody[], connections: readonly Connection[], massCoupling: MassCoupling | null = null) {
    this.bodies = bodies;
    this.connections = connections;
    this.massCoupling = massCoupling;
    this.coupledAcc = new Float64Array(massCoupling ? 6 * massCoupling.bodies.length : 0);
    this.offsets = new Int32Array(bodies.length);
    let o = 0;
    bodies.forEach((b, k) => {
      if (b.model) { this.offsets[k] = o; o += b.model.stateSize; } else this.offsets[k] = -1;
    });
    for (const c of connections) { c.stateOffset = o; o += c.stateCount; }
    this.stateSize = o;
    this.views = bodies.map((b, k) => new Views(this.offsets[k], b.model ? b.model.stateSize : 0));
    const channels = ['t_s'];
    for (const b of bodies) if (b.model) channels.push(...BODY_MOTION_CHANNELS.map((c) => b.prefix + c));
    for (const b of bodies) if (b.model) for (const m of b.model.forceModels) channels.push(...m.channels.map((c) => b.prefix + c));
    for (const c of connections) channels.push(...c.channels);
    this.channels = channels;
    this.forceModels = bodies.flatMap((b) => b.model ? [...b.model.forceModels] : []);
    const ranges: number[] = [];
    bodies.forEach((b, k) => {
      const m = b.model;
      if (!m) return;
      const off = this.offsets[k];
      if (m.prescribed) { ranges.push(off, off + m.stateSize); return; }
      ranges.push(off, off + 12);
    });
    for (const c of connections) if (c.stateCount > 0) ranges.push(c.stateOffset, c.stateOffset + c.stateCount);
    this.rowStates = Int32Array.from(ranges);
    this.kinematics = new BodyKinematics(bodies.length);
    bodies.forEach((b, k) => {
      if (!b.fixedPose) return;
      this.kinematics.eta.set(b.fixedPose, 6 * k);
      this.rotationInto(b.fixedPose, 0, k);
    });
    this.warnedAngle = new Uint8Array(bodies.length);
    this.angleLimits = new Float64Array(2 * bodies.length);
    bodies.forEach((b, k) => {
      const p = b.model?.particulars;
      this.angleLimits[2 * k] = p ? deckEdgeAngle(p.breadth, p.draft, p.depth) : Infinity;
      this.angleLimits[2 * k + 1] = p ? deckEdgeAngle(p.length, p.draft, p.depth) : Infinity;
    });
  }

  /** The floating bodies' blocks of the initial state and each connection's start, as one vector. */
  initialState(): Float64Array {
    const x = new Float64Array(this.stateSize);
    this.bodies.forEach((b, k) => { if (b.model && b.x0) x.set(b.x0, this.offsets[k]); });
    this.fillKinematics(x);
    for (const c of this.connections) c.initialise?.(this.kinematics, x);
    return x;
  }

  /** Per-state tolerances (each body's own, then each connection's). */
  tolerances(rtol: number, atolM: number, atolRad: number): { rtol: number[]; atol: number[] } {
    const r: number[] = new Array<number>(this.stateSize).fill(rtol), a: number[] = new Array<number>(this.stateSize).fill(atolM);
    this.bodies.forEach((b, k) => {
      if (!b.model) return;
      const t = b.model.tolerances(rtol, atolM, atolRad), o = this.offsets[k];
      for (let i = 0; i < t.atol.length; i++) { a[o + i] = t.atol[i]; r[o + i] = t.rtol[i]; }
    });
    for (const c of this.connections) c.tolerances?.(a, r, rtol);
    return { rtol: r, atol: a };
  }

  /** The largest step that every body's radiation memory and every connection keep stable (s). */
  stableStep(): number {
    let h = Infinity;
    for (const b of this.bodies) for (const p of b.model?.radiation?.poles() ?? []) h = Math.min(h, STABILITY_SAFETY * dopri5StableStep(p.re, p.im));
    for (const c of this.connections) h = Math.min(h, c.stableStep?.() ?? Infinity);
    return h;
  }

  /** The block of x (or of any state-sized buffer) that body k reads. */
  blockOf(k: number, x: Float64Array): Float64Array { return this.views[k].of(x); }

  private rotationInto(eta: ArrayLike<number>, eo: number, k: number): void {
    const ang = this.angles, sc = this.trig;
    ang[0] = eta[eo + 3]; ang[1] = eta[eo + 4]; ang[2] = eta[eo + 5];
    sincosAt(ang, 0, sc, 0); sincosAt(ang, 1, sc, 2); sincosAt(ang, 2, sc, 4);
    rotationFromTrig(this.kinematics.R.subarray(9 * k, 9 * k + 9), sc);
  }

  private readonly rot = new Float64Array(9);

  /** Fills the kinematics of the floating bodies from x and clears every body's connection load. */
  fillKinematics(x: Float64Array): void {
    const kin = this.kinematics, eta = kin.eta, nu = kin.nu, R = kin.R, rot = this.rot, sc = this.trig, ang = this.angles;
    kin.load.fill(0);
    for (let k = 0; k < this.bodies.length; k++) {
      const o = this.offsets[k];
      if (o < 0) continue;
      for (let i = 0; i < 6; i++) { eta[6 * k + i] = x[o + ETA + i]; nu[6 * k + i] = x[o + NU + i]; }
      ang[0] = x[o + ETA + 3]; ang[1] = x[o + ETA + 4]; ang[2] = x[o + ETA + 5];
      sincosAt(ang, 0, sc, 0); sincosAt(ang, 1, sc, 2); sincosAt(ang, 2, sc, 4);
      rotationFromTrig(rot, sc);
      for (let i = 0; i < 9; i++) R[9 * k + i] = rot[i];
    }
  }

  /** dx = f(t, x) of the whole system. Allocation-free. */
  derivativeAt(time: Float64Array, x: Float64Array, dx: Float64Array): void {
    this.fillKinematics(x);
    const kin = this.kinematics, cs = this.connections;
    for (let i = 0; i < cs.length; i++) cs[i].evaluate(kin, x, dx);
    const bodies = this.bodies;
    for (let k = 0; k < bodies.length; k++) {
      const b = bodies[k], m = b.model;
      if (m === null) continue;
      const applied = b.applied;
      if (applied !== null) {
        const l = applied.load, src = kin.load, o = 6 * k;
        l[0] = src[o]; l[1] = src[o + 1]; l[2] = src[o + 2]; l[3] = src[o + 3]; l[4] = src[o + 4]; l[5] = src[o + 5];
      }
      const v = this.views[k];
      m.derivativeAt(time, v.of(x), v.of(dx));
    }
    if (this.massCoupling !== null) this.coupleAccelerations(dx);
  }

  /** nu_dot = C a over the coupled bodies' blocks of dx (MassCoupling). */
  private coupleAccelerations(dx: Float64Array): void {
    const mc = this.massCoupling!, a = this.coupledAcc, C = mc.C, n = a.length, cb = mc.bodies;
    for (let m = 0; m < cb.length; m++) {
      const o = this.offsets[cb[m]] + NU;
      for (let i = 0; i < 6; i++) a[6 * m + i] = dx[o + i];
    }
    for (let m = 0; m < cb.length; m++) {
      const o = this.offsets[cb[m]] + NU;
      for (let i = 0; i < 6; i++) {
        const row = (6 * m + i) * n;
        let s = 0;
        for (let j = 0; j < n; j++) s += C[row + j] * a[j];
        dx[o + i] = s;
      }
    }
  }

  /**
   * A row at time[0] from x (only the rowStates ranges need be valid); without `forces`, the
   * bodies' motions only (Simulation.rowForceChannels: the rest of the row left as it was).
   */
  writeRow(out: Float64Array, time: Float64Array, x: Float64Array, forces = true): void {
    out[0] = time[0];
    let c = 1;
    const bodies = this.bodies;
    for (let k = 0; k < bodies.length; k++) {
      const o = this.offsets[k];
      if (o < 0) continue;
      out[c] = x[o + ETA]; out[c + 1] = x[o + ETA + 1]; out[c + 2] = x[o + ETA + 2];
      out[c + 3] = x[o + ETA + 3] * RAD_TO_DEG; out[c + 4] = x[o + ETA + 4] * RAD_TO_DEG; out[c + 5] = x[o + ETA + 5] * RAD_TO_DEG;
      out[c + 6] = x[o + NU]; out[c + 7] = x[o + NU + 1]; out[c + 8] = x[o + NU + 2];
      out[c + 9] = x[o + NU + 3] * RAD_TO_DEG; out[c + 10] = x[o + NU + 4] * RAD_TO_DEG; out[c + 11] = x[o + NU + 5] * RAD_TO_DEG;
      c += 12;
    }
    if (!forces) return;
    for (let k = 0; k < bodies.length; k++) {
      const m = bodies[k].model;
      if (m === null) continue;
      const bx = this.views[k].of(x);
      const models = m.forceModels;
      for (let i = 0; i < models.length; i++) {
        const f = models[i];
        if (f.sampleChannelsAt) f.sampleChannelsAt(out, c, time, bx);
        else f.sampleChannels(out, c, time[0], bx);
        c += f.channels.length;
      }
    }
    this.fillKinematics(x);
    const cs = this.connections;
    for (let i = 0; i < cs.length; i++) {
      cs[i].evaluate(this.kinematics, x, null);
      cs[i].writeChannels(out, c);
      c += cs[i].channels.length;
    }
  }

  /**
   * The end-of-step work of every body's force models and every connection; true when something
   * changed discontinuously. Warnings given since the last call are appended to `warnings`.
   */
  afterStepAt(time: Float64Array, x: Float64Array, events: SimulationEvent[], warnings: ModelWarning[]): boolean {
    let changed = false;
    const bodies = this.bodies;
    for (let k = 0; k < bodies.length; k++) {
      const m = bodies[k].model;
      if (m === null) continue;
      const bx = this.views[k].of(x);
      const models = m.forceModels;
      for (let i = 0; i < models.length; i++) {
        const f = models[i];
        if (f.afterStepAt) { this.stepTime[0] = time[0]; if (f.afterStepAt(this.stepTime, bx, events)) changed = true; }
        else if (f.afterStep && f.afterStep(time[0], bx, events)) changed = true;
      }
    }
    const cs = this.connections;
    if (cs.length > 0) {
      this.fillKinematics(x);
      for (let i = 0; i < cs.length; i++) {
        const c = cs[i];
        if (!c.afterStep) continue;
        c.evaluate(this.kinematics, x, null);
        if (c.afterStep(time[0], this.kinematics, x, events)) changed = true;
      }
    }
    // Warnings the connections gave during the run (the bodies' force models keep theirs).
    let seen = 0;
    for (let i = 0; i < cs.length; i++) seen += cs[i].warnings.length;
    if (seen !== this.connectionWarnings) {
      for (let i = 0; i < cs.length; i++) for (const w of cs[i].warnings) if (!warnings.includes(w)) warnings.push(w);
      this.connectionWarnings = seen;
    }
    return changed;
  }

  private connectionWarnings = 0;

  /** Warns once per body when its roll or pitch passes the deck-edge/bilge angle. */
  checkValidity(t: number, x: Float64Array, warnings: ModelWarning[], events: SimulationEvent[]): void {
    for (let k = 0; k < this.bodies.length; k++) {
      const o = this.offsets[k];
      if (o < 0 || this.warnedAngle[k]) continue;
      const roll = Math.abs(x[o + ETA + 3]), pitch = Math.abs(x[o + ETA + 4]);
      const rl = this.angleLimits[2 * k], pl = this.angleLimits[2 * k + 1];
      if (!(roll > rl || pitch > pl)) continue;
      this.warnedAngle[k] = 1;
      const which = roll > rl
        ? `roll ${(roll * RAD_TO_DEG).toFixed(1)} deg passed the deck-edge/bilge angle ${(rl * RAD_TO_DEG).toFixed(1)} deg`
        : `pitch ${(pitch * RAD_TO_DEG).toFixed(1)} deg passed the deck-edge/bilge angle ${(pl * RAD_TO_DEG).toFixed(1)} deg`;
      const message = `${this.bodies[k].name}: at t = ${t.toFixed(2)} s ${which}: the wall-sided hydrostatics no longer hold`;
      warnings.push({ code: 'restoring.large_angle', message });
      events.push({ t, code: 'restoring.large_angle', message });
    }
  }

  /** The connections' warnings and the bodies' force models' warnings. */
  allWarnings(): ModelWarning[] {
    this.connectionWarnings = this.connections.reduce((s, c) => s + c.warnings.length, 0);
    return [...this.forceModels.flatMap((m) => m.warnings), ...this.connections.flatMap((c) => c.warnings), ...this.warnings];
  }
}
