/**
 * The slow state a wave record's run starts from (docs/twin.md, "The initial state of a wave
 * record").
 *
 * A moored vessel drifts at its lines' long periods (the wave-mooring barge's sway about 90 s,
 * decaying in about 150 s; surge 68 s, barely damped), driven by the waves' slowly varying drift
 * force, and a record starts in the middle of that motion. Started at rest, the run's slow-drift
 * transient outlasts the window's opening, and its offset and the heel the lines give it are
 * fitted as roll damping (the wave example: roll 13 % rel_l2 at the true values against 0.5 %
 * with drift off). A local fit of the record's first seconds does not find the slow state: the
 * wave-frequency sway is as large as the slow motion's change over the span that averages it out
 * (from 8 to 32 s of the example, the run's roll error went from 2.3 to 23 %).
 *
 * So the state is found from the whole window, as the free response of the moored vessel: for
 * the mapped horizontal motions (surge, sway, yaw) the run is linear in their initial pose and rate
 * to first order, y(t) = y0(t) + sum_k a_k h_k(t), with y0 the run from the scenario's state (at
 * rest) and h_k the change
 * per unit of the k-th initial field (a forward difference of one run each). a minimises the
 * mapped horizontal channels' residual over the window (each weighted as in the fit), by linear
 * least squares; 1 + 2n runs (3 for sway alone), independent of each other (one batch: side by side
 * where the driver has threads), at the scenario's own values (a Gauss-Newton
 * step from the estimate moved the example's y0 by 1.4 %, its roll error by 0.05 % of the record:
 * not taken). The result is written as initial.* into the scenario every run of the comparison
 * or the calibration uses.
 */
import { solveSmall } from './lm.ts';
import { sampleUniform } from './align.ts';
import { columnsOf, evaluatedChannels, fittedChannels, packRun, prepareTwin, runTwin, slowFromFitted, unpackRun, withValues, type RunColumns, type TwinResult, type TwinSetup } from './twin.ts';
import type { HydroDatabase } from '../hydro/database.ts';
import { cos, sin } from '../math/detmath.ts';

/** The horizontal motions (record channels) a wave record's slow state is found from. */
export const SLOW_STATE_CHANNELS = ['surge', 'sway', 'yaw'] as const;

/** Their initial pose and rate fields and the step of each (m, deg; m/s, deg/s). */
const SLOW_FIELDS: Readonly<Record<string, readonly [string, number, string, number]>> = {
  surge: ['initial.x_m', 1, 'initial.u_m_s', 0.05],
  sway: ['initial.y_m', 1, 'initial.v_m_s', 0.05],
  yaw: ['initial.yaw_deg', 1, 'initial.r_deg_s', 0.05],
};

export interface SlowState {
  /** The scenario with the slow state written in (the input itself when there is none to find). */
  readonly scenario: unknown;
  /** initial.* found (empty for a decay record or a wave record without horizontal motions). */
  readonly initial: Readonly<Record<string, number>>;
  /** Runs spent. */
  readonly runs: number;
  /**
   * The runs the state was found from (the one at the given state first, then one per field with
   * that field stepped), the fields and their steps: a calibration finds the state again from
   * them at every point (calibrate.ts). Null where no state was found.
   */
  readonly response: { readonly runs: readonly RunColumns[]; readonly fields: readonly string[]; readonly steps: readonly number[] } | null;
}

/**
 * The runs the slow state needs, asked for at once: the scenario (its prepared `setup`) with the
 * initial fields set to each point's values (`fields` order), each answered with its evaluated
 * channels' columns (slowStateRun: packRun) or null where it failed. They are independent: a driver
 * may run them side by side (the CLI's worker threads, the page's pool), in any order.
 */
export interface SlowStateBatch {
  readonly fields: readonly string[];
  readonly points: readonly Float64Array[];
}

/** One run of a slow-state batch (the setup prepared from the scenario as given): its evaluated channels' columns, packed, or null if it fails. */
export function slowStateRun(setup: TwinSetup, fields: readonly string[], x: ArrayLike<number>): Float64Array | null {
  const values: Record<string, number> = {};
  fields.forEach((f, k) => { values[f] = x[k]; });
  const run = runTwin(setup, values, null, evaluatedChannels(setup));
  return run.ok && !run.value.failure ? packRun(run.value, columnsOf(evaluatedChannels(setup))) : null;
}

/**
 * The scenario with its wave record's slow initial state found (above), as a generator of one
 * batch of runs (SlowStateBatch) over the scenario prepared as `setup`; a decay record, a record
 * without surge, sway or yaw, or a failed run leaves the scenario as it is (the failure is the
 * comparison's or the fit's to report).
 */
export function* slowStateSteps(scenario: unknown, setup: TwinSetup): Generator<SlowStateBatch, TwinResult<SlowState>, readonly (Float64Array | null)[]> {
  const none: SlowState = { scenario, initial: {}, runs: 0, response: null };
  if (setup.kind !== 'waves') return { ok: true, value: none };
  // A channel zero throughout (a beam sea's surge and yaw) has no residual to fit: its state stays as given.
  let channels = setup.compared.filter((c) => Object.hasOwn(SLOW_FIELDS, c.channel) && c.scale.some((w) => w > 0));
  let dofs = channels.map((c) => c.channel);
  if (slowFromFitted(setup)) {
    // No horizontal motion mapped: from the fitted motions, the slow state of the horizontal
    // motions the sea drives (sway in a beam component of it, surge in a head or following one).
    channels = fittedChannels(setup);
    const sea = setup.runScenario.sea as Record<string, unknown>, initial = (setup.runScenario.initial ?? {}) as Record<string, unknown>;
    const beta = ((Number(sea.direction_deg) || 0) - (Number(initial.yaw_deg) || 0)) * Math.PI / 180;
    const across = Math.abs(sin(beta)) > 0.1, along = Math.abs(cos(beta)) > 0.1;
    dofs = [...(along ? ['surge'] : []), ...(across ? ['sway'] : []), ...(along && across ? ['yaw'] : [])];
  }
  if (channels.length === 0 || dofs.length === 0) return { ok: true, value: none };
  const fields: string[] = [], steps: number[] = [];
  for (const d of dofs) {
    const [pose, dp, rate, dr] = SLOW_FIELDS[d];
    fields.push(pose, rate);
    steps.push(dp, dr);
  }
  // From the scenario's own values (a heading, an offset given), the least squares gives the change.
  const given = (setup.runScenario.initial ?? {}) as Record<string, unknown>;
  const zero = fields.map((f) => { const v = given[f.slice('initial.'.length)]; return typeof v === 'number' && Number.isFinite(v) ? v : 0; });
  // The run at the given state, then one per field with that field stepped: 1 + n runs, side by side.
  const n = fields.length;
  const points = [Float64Array.from(zero), ...fields.map((_, k) => { const q = Float64Array.from(zero); q[k] = zero[k] + steps[k]; return q; })];
  const packed = yield { fields, points };
  const columns = columnsOf(evaluatedChannels(setup));
  const runs: RunColumns[] = [];
  for (let k = 0; k <= n; k++) {
    const run = packed[k] ? unpackRun(packed[k]!, columns) : null;
    if (!run) return { ok: true, value: { ...none, runs: 1 + n } };
    runs.push(run);
  }
  const base = residualOf(setup, channels, runs[0]);
  // Columns of the linear model: the change of every channel's residual per unit of each field.
  const m = base.length;
  const H: Float64Array[] = [];
  for (let k = 0; k < n; k++) {
    const r = residualOf(setup, channels, runs[1 + k]);
    const h = new Float64Array(m);
    for (let i = 0; i < m; i++) h[i] = (r[i] - base[i]) / steps[k];
    H.push(h);
  }
  // Normal equations of min || base + H a ||.
  const A = new Float64Array(n * n), b = new Float64Array(n);
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < m; i++) b[j] -= H[j][i] * base[i];
    for (let k = 0; k < n; k++) {
      let s = 0;
      for (let i = 0; i < m; i++) s += H[j][i] * H[k][i];
      A[j * n + k] = s;
    }
  }
  const a = solveSmall(A, b, n);
  if (!a) return { ok: true, value: { ...none, runs: 1 + n } };
  const initial: Record<string, number> = {};
  for (let k = 0; k < n; k++) initial[fields[k]] = zero[k] + a[k];
  return { ok: true, value: { scenario: withValues(scenario as Record<string, unknown>, initial), initial, runs: 1 + n, response: { runs, fields, steps } } };
}

/** slowStateSteps with its runs in this thread, one after another (the CLI's and the page's `compare`, tests). */
export function withSlowState(scenario: unknown, opts: { hydro?: HydroDatabase | null } = {}): TwinResult<SlowState> {
  const prepared = prepareTwin(scenario, opts);
  if (!prepared.ok) return prepared;
  const setup = prepared.value;
  const steps = slowStateSteps(scenario, setup);
  let reply: readonly (Float64Array | null)[] = [];
  for (;;) {
    const s = steps.next(reply);
    if (s.done) return s.value;
    reply = s.value.points.map((x) => slowStateRun(setup, s.value.fields, x));
  }
}

/** The horizontal channels' weighted residual over the window (no time offset). */
function residualOf(setup: TwinSetup, channels: TwinSetup['compared'], run: RunColumns): Float64Array {
  let m = 0;
  for (const c of channels) m += c.t.length;
  const out = new Float64Array(m);
  let i = 0;
  for (const c of channels) {
    const col = run.columns.get(c.column)!;
    for (let j = 0; j < c.t.length; j++) out[i++] = (sampleUniform(col, 0, run.dt, c.t[j] - setup.runStart) - c.y[j]) * c.scale[j];
  }
  return out;
}
