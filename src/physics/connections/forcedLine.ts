/**
 * One dynamic line with its end 0 fixed and end 1 on a prescribed path: the forced-oscillation
 * test of a line alone (MoorDyn's coupled point driven through its API), integrated with the
 * project's Dormand-Prince stepper. Used by the reference tests against MoorDyn and by the bench.
 */
import { DormandPrince54, STABILITY_SAFETY, dopri5StableStep } from '../integrator/dopri5.ts';
import { DynamicLine } from './dynamicLine.ts';
import { staticStart, type LineStaticsResult } from './lineStatics.ts';
import { LINE_ATOL_POSITION_M, LINE_ATOL_VELOCITY_M_S } from './lineConnection.ts';

/** The end's position and velocity (NED) at time t, into pos[0..2] and vel[0..2]. */
export type EndPath = (t: number, pos: Float64Array, vel: Float64Array) => void;

export interface ForcedLineOptions {
  /** Absolute tolerance of node positions (m) and velocities (m/s); default those of a line in a run (lineConnection.ts). */
  readonly atol?: number;
  readonly rtol?: number;
  /** Largest step (s); default the line's stability limit (stableStep x STABILITY_SAFETY). */
  readonly maxStep?: number;
}

export interface ForcedLineRun {
  readonly t: Float64Array;
  /** Magnitude of the line's force on the moving end (N) at each sample time. */
  readonly tension: Float64Array;
  readonly statics: LineStaticsResult;
  readonly steps: number;
  readonly rhs: number;
  readonly maxStep: number;
}


/**
 * Runs `line` from its static equilibrium with end 0 at `anchor` and end 1 at path(0), then
 * along path, sampling the end-1 force at `times` (increasing, from 0) from the dense output.
 */
export function runForcedLine(line: DynamicLine, anchor: ArrayLike<number>, path: EndPath, times: ArrayLike<number>, options: ForcedLineOptions = {}): ForcedLineRun {
  const pos = new Float64Array(3), vel = new Float64Array(3), zero = new Float64Array(3);
  line.setEnd(0, anchor, 0, zero, 0);
  path(0, pos, vel);
  line.setEnd(1, pos, 0, zero, 0);
  const statics = staticStart(line);
  const n = line.stateCount;
  const x0 = new Float64Array(n);
  line.setStateFromNodes(x0, 0);
  const atol = new Float64Array(n), rtol = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    atol[i] = i % 6 < 3 ? LINE_ATOL_POSITION_M : LINE_ATOL_VELOCITY_M_S;
    // Node coordinates are hundreds of metres from the origin: a relative tolerance of a
    // coordinate says nothing about the stretch of a segment, so positions take none.
    rtol[i] = i % 6 < 3 ? 0 : (options.rtol ?? 1e-6);
  }
  if (options.atol !== undefined) atol.fill(options.atol);
  const maxStep = options.maxStep ?? line.stableStep(dopri5StableStep, STABILITY_SAFETY);
  const integ = new DormandPrince54(n, (time, y, dy) => {
    path(time[0], pos, vel);
    line.setEnd(1, pos, 0, vel, 0);
    line.evaluate(y, 0, dy);
  }, { rtol, atol, maxStep, maxSteps: 1e8 });
  const t = Float64Array.from(times), tension = new Float64Array(t.length);
  const ok = integ.reset(0, x0);
  if (!ok.ok) throw new Error(ok.failure.message);
  const xs = new Float64Array(n);
  let k = 0;
  const sample = (tk: number) => {
    integ.interpolate(xs, tk);
    path(tk, pos, vel);
    line.setEnd(1, pos, 0, vel, 0);
    line.evaluate(xs, 0, null);
    tension[k] = line.endTension(1);
  };
  while (k < t.length && t[k] <= integ.t) { sample(t[k]); k++; }
  while (k < t.length) {
    const outcome = integ.step(Infinity);
    if (!outcome.ok) throw new Error(outcome.failure.message);
    while (k < t.length && t[k] <= integ.t) { sample(t[k]); k++; }
  }
  return { t, tension, statics, steps: integ.stats.accepted, rhs: integ.stats.rhsEvaluations, maxStep };
}
