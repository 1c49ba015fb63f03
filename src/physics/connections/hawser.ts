/**
 * A hawser (mooring rope, breast or spring line) between two attachment points: massless,
 * elastic and tension-only, T = EA (d - L0)/L0 + c d_dot while the rope is longer than its
 * unstretched length L0 (and never below 0: a slack rope pushes nothing, and its damping does not
 * pull it taut); the tension acts along the chord on both ends. The unstretched length is given,
 * or follows from a pretension at the start: L0 = d0 / (1 + T0/EA). It parts at its breaking load
 * (at the end of a step, as the catenary lines do), when it has one.
 */
import type { ModelWarning, SimulationEvent } from '../body/forceModel.ts';
import {
  applyForce, pointPosition, pointVelocity, type Attachment, type BodyKinematics, type Connection,
} from './connection.ts';

export interface HawserDef {
  readonly name: string;
  /** CSV column stem ('bow_breast'). */
  readonly stem: string;
  readonly ends: readonly [Attachment, Attachment];
  /** Axial stiffness EA (N). */
  readonly ea: number;
  /** Unstretched length L0 (m). */
  readonly length: number;
  /** Linear damping c (N s/m) of the stretch rate, while taut. */
  readonly damping: number;
  /** Breaking load (N); Infinity: none. */
  readonly breakingLoad: number;
}

export class Hawser implements Connection {
  readonly kind = 'hawser' as const;
  readonly name: string;
  readonly channels: readonly string[];
  readonly warnings: ModelWarning[] = [];
  readonly ends: readonly [Attachment, Attachment];
  readonly stateCount = 0;
  stateOffset = 0;
  readonly shapePoints = 2;
  readonly def: HawserDef;
  parted = false;
  /** Tension (N), chord length (m) and the end points (NED) of the last evaluate. */
  tension = 0;
  distance = 0;
  private readonly p = new Float64Array(6);
  private readonly v = new Float64Array(6);
  private readonly f = new Float64Array(3);

  constructor(def: HawserDef) {
    this.def = def;
    this.name = def.name;
    this.ends = def.ends;
    this.channels = [`${def.stem}_tension_kN`, `${def.stem}_status`];
  }

  evaluate(kin: BodyKinematics, _x: Float64Array, _dx: Float64Array | null): void {
    const a = this.def.ends[0], b = this.def.ends[1], p = this.p, v = this.v, f = this.f;
    pointPosition(kin, a.body, a.point, p, 0);
    pointPosition(kin, b.body, b.point, p, 3);
    const dx = p[3] - p[0], dy = p[4] - p[1], dz = p[5] - p[2];
    const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
    this.distance = d;
    const L0 = this.def.length;
    let t = 0;
    if (!this.parted && d > L0) {
      pointVelocity(kin, a.body, a.point, v, 0);
      pointVelocity(kin, b.body, b.point, v, 3);
      const rate = (dx * (v[3] - v[0]) + dy * (v[4] - v[1]) + dz * (v[5] - v[2])) / d;
      t = (this.def.ea * (d - L0)) / L0 + this.def.damping * rate;
      if (t < 0) t = 0;
    }
    this.tension = t;
    if (t === 0) { f[0] = 0; f[1] = 0; f[2] = 0; return; }
    // The rope pulls end 0 towards end 1 and end 1 towards end 0.
    const s = t / d;
    f[0] = s * dx; f[1] = s * dy; f[2] = s * dz;
    applyForce(kin, a.body, a.point, f, 0, 1);
    applyForce(kin, b.body, b.point, f, 0, -1);
  }

  writeChannels(out: Float64Array, offset: number): void {
    out[offset] = this.tension / 1000;
    out[offset + 1] = this.parted ? 2 : this.tension >= 0.6 * this.def.breakingLoad ? 1 : 0;
  }

  afterStep(t: number, _kin: BodyKinematics, _x: Float64Array, events: SimulationEvent[]): boolean {
    if (this.parted || !(this.tension >= this.def.breakingLoad)) return false;
    this.parted = true;
    events.push({ t, code: 'connection.parted', message: `hawser ${this.name}: tension ${(this.tension / 1000).toFixed(1)} kN >= breaking load ${(this.def.breakingLoad / 1000).toFixed(1)} kN: it parted at t = ${t.toFixed(3)} s.` });
    return true;
  }

  shape(out: Float64Array): number {
    for (let i = 0; i < 6; i++) out[i] = this.p[i];
    return 2;
  }

  endForces(out: Float64Array): void {
    const f = this.f;
    out[0] = f[0]; out[1] = f[1]; out[2] = f[2];
    out[3] = -f[0]; out[4] = -f[1]; out[5] = -f[2];
  }
}

/** L0 of a hawser of stiffness EA that carries `pretension` (N) at the chord d0 (m). */
export function lengthForPretension(d0: number, pretension: number, ea: number): number {
  return d0 / (1 + pretension / ea);
}
