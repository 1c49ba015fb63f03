/**
 * A dynamic (lumped-mass) line as a connection: end 0 (an anchor on the seabed, a fixed point or
 * a body point) and end 1 (normally a fairlead) follow what they are attached to, the internal
 * nodes are states of the system, integrated with the bodies' (docs/mooring.md, "Dynamic lines":
 * the choice and the stability bound that holds the step). The force on each end is that end
 * node's net force (MoorDyn's convention). Parting at the breaking load, in afterStep: the parted
 * line stops pulling and its nodes come to rest where they are (drawn as they lie).
 */
import type { ModelWarning, SimulationEvent } from '../body/forceModel.ts';
import { STABILITY_SAFETY, dopri5StableStep } from '../integrator/dopri5.ts';
import { applyForce, pointPosition, pointVelocity, type Attachment, type BodyKinematics, type Connection } from './connection.ts';
import { DynamicLine } from './dynamicLine.ts';
import { staticStart } from './lineStatics.ts';

/** Absolute tolerances of a line's node positions (m) and velocities (m/s): a position error of 1e-6 m is a tension error of EA 1e-6 / l (77 N on a 11 m segment of 100 mm chain). */
export const LINE_ATOL_POSITION_M = 1e-6;
export const LINE_ATOL_VELOCITY_M_S = 1e-5;

export interface LineConnectionDef {
  readonly name: string;
  readonly stem: string;
  readonly ends: readonly [Attachment, Attachment];
  readonly line: DynamicLine;
  /** Breaking load (N); Infinity: none. */
  readonly breakingLoad: number;
  /** Fraction of the breaking load flagged as a warning. */
  readonly warningFraction: number;
  readonly allowParting: boolean;
}

export class LineConnection implements Connection {
  readonly kind = 'dynamic-line' as const;
  readonly name: string;
  readonly channels: readonly string[];
  readonly warnings: ModelWarning[] = [];
  readonly ends: readonly [Attachment, Attachment];
  readonly stateCount: number;
  stateOffset = 0;
  readonly shapePoints: number;
  readonly line: DynamicLine;
  readonly def: LineConnectionDef;
  parted = false;
  private warnedOverload = false;
  private readonly p = new Float64Array(3);
  private readonly v = new Float64Array(3);
  private readonly f = new Float64Array(3);

  constructor(def: LineConnectionDef) {
    this.def = def;
    this.name = def.name;
    this.ends = def.ends;
    this.line = def.line;
    this.stateCount = def.line.stateCount;
    this.shapePoints = def.line.n + 1;
    const s = def.stem;
    this.channels = [`${s}_tension_kN`, `${s}_fairlead_H_kN`, `${s}_fairlead_V_kN`, `${s}_status`, `${s}_anchor_tension_kN`];
  }

  private setEnds(kin: BodyKinematics): void {
    const line = this.line, p = this.p, v = this.v;
    for (let e = 0; e < 2; e++) {
      const at = this.def.ends[e];
      pointPosition(kin, at.body, at.point, p, 0);
      pointVelocity(kin, at.body, at.point, v, 0);
      line.setEnd(e as 0 | 1, p, 0, v, 0);
    }
  }

  evaluate(kin: BodyKinematics, x: Float64Array, dx: Float64Array | null): void {
    const line = this.line, o = this.stateOffset;
    if (this.parted) {
      // The nodes stay where they lie and pull nothing.
      if (dx !== null) for (let i = 0; i < this.stateCount; i++) dx[o + i] = 0;
      line.evaluate(x, o, null);
      return;
    }
    this.setEnds(kin);
    line.evaluate(x, o, dx);
    const f = line.force, n3 = 3 * line.n, a = this.def.ends[0], b = this.def.ends[1];
    applyForce(kin, a.body, a.point, f, 0, 1);
    applyForce(kin, b.body, b.point, f, n3, 1);
  }

  initialise(kin: BodyKinematics, x: Float64Array): void {
    this.setEnds(kin);
    const r = staticStart(this.line);
    if (!r.converged) {
      this.warnings.push({ code: 'line.static_start', message: `line ${this.name}: its static shape did not converge (${r.iterations} iterations, ${r.residual.toExponential(2)} N left at a node); it starts from the ${r.start} shape and settles dynamically.` });
    }
    this.line.setStateFromNodes(x, this.stateOffset);
  }

  tolerances(atol: number[], rtol: number[], rtolRun: number): void {
    for (let i = 0; i < this.stateCount; i++) {
      const position = i % 6 < 3;
      atol[this.stateOffset + i] = position ? LINE_ATOL_POSITION_M : LINE_ATOL_VELOCITY_M_S;
      // Node coordinates lie hundreds of metres from the origin: a relative tolerance of a
      // coordinate says nothing about a segment's stretch, so positions take none.
      rtol[this.stateOffset + i] = position ? 0 : rtolRun;
    }
  }

  stableStep(): number {
    return this.line.stableStep(dopri5StableStep, STABILITY_SAFETY);
  }

  /** Magnitude of the force on end 1 (the fairlead) from the last evaluate (N). */
  get tension(): number { return this.parted ? 0 : this.line.endTension(1); }

  writeChannels(out: Float64Array, offset: number): void {
    const f = this.line.force, k = 3 * this.line.n;
    const pulls = !this.parted;
    const t = pulls ? this.line.endTension(1) : 0;
    out[offset] = t / 1000;
    out[offset + 1] = pulls ? Math.sqrt(f[k] * f[k] + f[k + 1] * f[k + 1]) / 1000 : 0;
    out[offset + 2] = pulls ? f[k + 2] / 1000 : 0;
    out[offset + 3] = this.parted ? 2 : t >= this.def.breakingLoad ? 2 : t >= this.def.warningFraction * this.def.breakingLoad ? 1 : 0;
    out[offset + 4] = pulls ? this.line.endTension(0) / 1000 : 0;
  }

  afterStep(t: number, _kin: BodyKinematics, _x: Float64Array, events: SimulationEvent[]): boolean {
    if (this.parted) return false;
    const tension = this.line.endTension(1);
    if (!(tension >= this.def.breakingLoad)) return false;
    const what = `line ${this.name}: fairlead tension ${(tension / 1000).toFixed(1)} kN >= MBL ${(this.def.breakingLoad / 1000).toFixed(1)} kN`;
    if (this.def.allowParting) {
      this.parted = true;
      events.push({ t, code: 'mooring.line_parted', message: `${what}: the line parted at t = ${t.toFixed(3)} s.` });
      return true;
    }
    if (!this.warnedOverload) {
      this.warnedOverload = true;
      this.warnings.push({ code: 'mooring.line_overload', message: `${what} at t = ${t.toFixed(3)} s; parting is disabled, so the line keeps pulling.` });
    }
    return false;
  }

  shape(out: Float64Array): number {
    const r = this.line.r, n = 3 * (this.line.n + 1);
    for (let i = 0; i < n; i++) out[i] = r[i];
    return this.line.n + 1;
  }

  endForces(out: Float64Array): void {
    const f = this.line.force, k = 3 * this.line.n;
    const z = this.parted ? 0 : 1;
    out[0] = z * f[0]; out[1] = z * f[1]; out[2] = z * f[2];
    out[3] = z * f[k]; out[4] = z * f[k + 1]; out[5] = z * f[k + 2];
  }
}
