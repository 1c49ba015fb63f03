/**
 * A live sea change without a step in force: the wave-load model of the old sea and that of the
 * new sea are cross-faded over `sea.transition_s`,
 *   load(t) = (1 - w(t)) load_old(t) + w(t) load_new(t),   w = 0.5 (1 - cos(pi (t - t0) / Tb)),
 * so elevation, each load component and its first derivative in w are continuous at the change
 * (Tb = 0: the new sea at once, the one step allowed). The radiation damping taken at the wave
 * frequency is blended the same way (the closed form; the BEM excitation has none, its radiation is
 * the vessel's memory, so there only the excitation is blended). It wraps any wave-load ForceModel
 * that implements WaveLayerModel (WaveLoadModel, BemExcitationModel, CalmWaveModel), and nests: a
 * change during a blend fades the blend itself out, up to MAX_SEA_LAYERS seas alive at once;
 * beyond, a change folds into the newest unfinished blend (changeSea). The drawn sea uses the same
 * layers and weights (seaLayers).
 */
import type { ForceModel, ModelWarning } from '../body/forceModel.ts';
import { cos, sincosAt } from '../math/detmath.ts';
import type { Sea } from './sea.ts';
import type { LinearBodyMatrices } from '../hydro/motionRao.ts';
import type { DriftMode } from './framedLayer.ts';
import { FRAME_SIZE, aboutSlowPointInPlace, bodyToSeakeeping, seakeepingRotation, seakeepingToBodyInPlace } from '../body/seakeepingFrame.ts';

/** One factor of a layer's weight: a fade in (or out) starting at `start` over `duration` s. */
export interface Fade {
  readonly start: number;
  readonly duration: number;
  readonly out: boolean;
}

/** A sea component set and the fades that weight it (weight = product of the fades). */
export interface SeaLayer {
  readonly sea: Sea;
  readonly fades: readonly Fade[];
}

/** A wave-load model the blend can fade: its sea layers and its constant radiation damping. */
export interface WaveLayerModel extends ForceModel {
  /** Diagonal radiation damping (6) this sea adds to the vessel's D at time[0] (N s/m, N m s). */
  radiationDampingAt(time: Float64Array, out: Float64Array): void;
  /** sampleChannels with t = time[0] (allocation-free). */
  sampleChannelsAt(out: Float64Array, offset: number, time: Float64Array, x: Float64Array): void;
  /** The seas drawn for this model, with their weights. */
  seaLayers(): SeaLayer[];
  /**
   * The seakeeping frame of the last right-hand-side evaluation (body/seakeepingFrame.ts:
   * [dx, dy, dpsi, dpsi_dot], the predicted wave-frequency motion); zeros in calm water.
   */
  readonly frame: Float64Array;
  /** Builds the frame's RAO (and drift) tables from the run's linear system (waves/framedLayer.ts). */
  prepareFrame(body: LinearBodyMatrices, drift: DriftMode): void;
}

/** Smooth step in [0, 1]: 0 before start, 0.5 (1 - cos(pi s)) on the transition, 1 after. */
export function crossFadeWeight(t: number, start: number, duration: number): number {
  if (t < start) return 0;
  if (!(duration > 0) || t >= start + duration) return 1;
  return 0.5 * (1 - cos((Math.PI * (t - start)) / duration));
}

/** The weight of a layer at time t. */
export function layerWeight(layer: SeaLayer, t: number): number {
  let w = 1;
  for (const f of layer.fades) {
    const c = crossFadeWeight(t, f.start, f.duration);
    w *= f.out ? 1 - c : c;
  }
  return w;
}

export function isWaveLayerModel(m: ForceModel): m is WaveLayerModel {
  return typeof (m as Partial<WaveLayerModel>).seaLayers === 'function'
    && typeof (m as Partial<WaveLayerModel>).radiationDampingAt === 'function'
    && typeof (m as Partial<WaveLayerModel>).sampleChannelsAt === 'function';
}

export class WaveBlend implements ForceModel {
  readonly id: string;
  readonly channels: readonly string[];
  readonly warnings: ModelWarning[];
  private readonly sPrev = new Float64Array(6);
  private readonly sNext = new Float64Array(6);
  private readonly rPrev = new Float64Array(6);
  private readonly rNext = new Float64Array(6);
  private readonly rBlend = new Float64Array(6);
  private readonly trig = new Float64Array(8);
  private readonly P = new Float64Array(9);
  private readonly hDiff = new Float64Array(6);
  /** The blended frame (WaveLayerModel.frame). */
  readonly frame = new Float64Array(FRAME_SIZE);
  /** The new model's weight at the time last asked (weightAt), and its scratch. */
  private readonly w = new Float64Array(1);
  private readonly wTrig = new Float64Array(3);
  private readonly clock = new Float64Array(1);
  private readonly cPrev: Float64Array;
  private readonly cNext: Float64Array;

  /**
   * @param previous the model running until now (possibly a blend itself)
   * @param next the model of the new sea (or the same sea on a re-derived vessel)
   * @param start time of the change (s); duration the transition (s), 0 = at once
   */
  constructor(readonly previous: WaveLayerModel, readonly next: WaveLayerModel, readonly start: number, readonly duration: number) {
    if (previous.channels.length !== next.channels.length) throw new Error('a wave blend needs models with the same channels');
    this.id = next.id;
    this.channels = next.channels;
    this.warnings = next.warnings;
    this.cPrev = new Float64Array(this.channels.length);
    this.cNext = new Float64Array(this.channels.length);
  }

  /** Fade weight of the new model at t. */
  weight(t: number): number { return crossFadeWeight(t, this.start, this.duration); }

  /**
   * crossFadeWeight at time[0] into this.w[0]: the time in an array and the result written, as
   * V8 boxes doubles passed to or returned from calls it does not inline (hot path).
   */
  private weightAt(time: Float64Array): void {
    const t = time[0], d = this.duration;
    if (t < this.start) { this.w[0] = 0; return; }
    if (!(d > 0) || t >= this.start + d) { this.w[0] = 1; return; }
    this.wTrig[2] = (Math.PI * (t - this.start)) / d;
    sincosAt(this.wTrig, 2, this.wTrig, 0);
    this.w[0] = 0.5 * (1 - this.wTrig[1]);
  }

  /** True when the old model no longer contributes from time t on. */
  doneAt(t: number): boolean { return t >= this.start + this.duration; }

  addLoads(tau: Float64Array, time: Float64Array, x: Float64Array): void {
    this.weightAt(time);
    if (this.w[0] >= 1) { this.next.addLoads(tau, time, x); this.frame.set(this.next.frame); return; }
    this.addExcitation(tau, time, x);
    // The vessel's D holds the new model's radiation damping: add the difference to the blend's,
    // in the seakeeping frame the vessel model applies D in (nu_s = P nu, load P^T D nu_s,
    // body/seakeepingFrame.ts).
    this.radiationDampingAt(time, this.rPrev);
    this.next.radiationDampingAt(time, this.rNext);
    const P = this.P, h = this.hDiff;
    seakeepingRotation(P, x, this.frame, this.trig);
    bodyToSeakeeping(P, x, h);
    // The yaw rate as the vessel model's damping takes it: the Euler one (vesselModel.ts).
    const tr = this.trig;
    h[5] = (tr[0] * x[4] + tr[1] * x[5]) / tr[3];
    for (let j = 0; j < 6; j++) h[j] *= this.rPrev[j] - this.rNext[j];
    aboutSlowPointInPlace(this.frame, h, 0);
    seakeepingToBodyInPlace(P, h, 0);
    for (let j = 0; j < 6; j++) tau[j] -= h[j];
  }

  /** Adds the blended excitation only, weight this.w[0] (nested blends add theirs without a damping term). */
  private addExcitation(tau: Float64Array, time: Float64Array, x: Float64Array): void {
    const a = this.sPrev, b = this.sNext;
    a.fill(0); b.fill(0);
    const p = this.previous;
    if (p instanceof WaveBlend) { p.weightAt(time); p.addExcitation(a, time, x); }
    else p.addLoads(a, time, x);
    this.next.addLoads(b, time, x);
    const w = this.w[0], v = 1 - w;
    for (let j = 0; j < 6; j++) tau[j] += v * a[j] + w * b[j];
    // The frame of the blend: the layers' predicted motions, weighted as their loads.
    const fp = p.frame, fn = this.next.frame;
    for (let j = 0; j < FRAME_SIZE; j++) this.frame[j] = v * fp[j] + w * fn[j];
  }

  setOutputGrid(t0: number, interval: number): void {
    this.previous.setOutputGrid?.(t0, interval);
    this.next.setOutputGrid?.(t0, interval);
  }

  sampleChannels(out: Float64Array, offset: number, t: number, x: Float64Array): void {
    this.clock[0] = t;
    this.sampleChannelsAt(out, offset, this.clock, x);
  }

  sampleChannelsAt(out: Float64Array, offset: number, time: Float64Array, x: Float64Array): void {
    this.weightAt(time);
    if (this.w[0] >= 1) { this.next.sampleChannelsAt(out, offset, time, x); return; }
    this.previous.sampleChannelsAt(this.cPrev, 0, time, x);
    this.next.sampleChannelsAt(this.cNext, 0, time, x);
    const w = this.w[0], v = 1 - w;
    for (let j = 0; j < this.channels.length; j++) out[offset + j] = v * this.cPrev[j] + w * this.cNext[j];
  }

  /**
   * The new sea's model only: the old one keeps the tables it ran with (the closed form's damping,
   * the old sea's radiation damping, is in them) until it fades out.
   */
  prepareFrame(body: LinearBodyMatrices, drift: DriftMode): void {
    this.next.prepareFrame(body, drift);
  }

  radiationDampingAt(time: Float64Array, out: Float64Array): void {
    this.next.radiationDampingAt(time, out);
    this.weightAt(time);
    if (this.w[0] >= 1) return;
    const r = this.rBlend;
    this.previous.radiationDampingAt(time, r);
    const w = this.w[0];
    for (let j = 0; j < 6; j++) out[j] = (1 - w) * r[j] + w * out[j];
  }

  seaLayers(): SeaLayer[] {
    const fadeOut: Fade = { start: this.start, duration: this.duration, out: true };
    const fadeIn: Fade = { start: this.start, duration: this.duration, out: false };
    return [
      ...this.previous.seaLayers().map((l) => ({ sea: l.sea, fades: [...l.fades, fadeOut] })),
      ...this.next.seaLayers().map((l) => ({ sea: l.sea, fades: [...l.fades, fadeIn] })),
    ];
  }
}

/** The model to fade from at time t: a finished blend is replaced by its new model (no chains). */
export function settled(model: WaveLayerModel, t: number): WaveLayerModel {
  let m = model;
  while (m instanceof WaveBlend && m.doneAt(t)) m = m.next;
  return m;
}

/**
 * Most seas alive at once in a live change: the running sea, the one it fades to, and a newer
 * one. Each layer costs its components at every right-hand side, every row and every drawn frame;
 * without a bound, 115 changes within a 600 s transition stacked 116 layers of 2,000 components.
 */
export const MAX_SEA_LAYERS = 3;

/** Seas (layers) a wave-load model draws on: 1, or one more per unfinished blend in its chain. */
export function layerCount(model: WaveLayerModel): number {
  let n = 1;
  for (let m: WaveLayerModel = model; m instanceof WaveBlend; m = m.previous) n++;
  return n;
}

/** What a live sea change did: a new cross-fade, or a fold into the newest unfinished one. */
export interface SeaChange {
  readonly model: WaveLayerModel;
  /** Set when the change folded: the weight the replaced sea had (the step it makes in the wave load, relative). */
  readonly foldedWeight: number | null;
}

/**
 * The wave-load model after a live sea change at t: a cross-fade from the running model (its
 * finished blends dropped) to the fresh one over `duration`; or, when MAX_SEA_LAYERS seas are
 * already alive, a FOLD: the fresh sea takes the place of the newest unfinished one, on that one's
 * fade schedule, so the number of layers stays bounded. The newest sea is the least faded in (the
 * smallest weight), so the load steps by only that weight times the difference of the two seas
 * (said in an event); a change after the blends have finished is a plain cross-fade again.
 */
export function changeSea(running: WaveLayerModel, fresh: WaveLayerModel, t: number, duration: number): SeaChange {
  const base = settled(running, t);
  if (!(base instanceof WaveBlend) || layerCount(base) < MAX_SEA_LAYERS) return { model: new WaveBlend(base, fresh, t, duration), foldedWeight: null };
  return { model: new WaveBlend(base.previous, fresh, base.start, base.duration), foldedWeight: base.weight(t) };
}

/** Elevation of blended sea layers at (x, y, t) (m, up): the drawn sea and the physics agree. */
export function layeredElevation(layers: readonly SeaLayer[], x: number, y: number, t: number): number {
  let z = 0;
  for (const l of layers) {
    const w = layerWeight(l, t);
    if (w !== 0) z += w * l.sea.elevation(x, y, t);
  }
  return z;
}
