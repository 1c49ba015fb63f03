/**
 * Free-decay analysis of a sampled record: the natural period from zero up-crossings (linear
 * interpolation between samples) and the damping ratio from the logarithmic decrement of
 * successive peaks, zeta = delta / sqrt(4 pi^2 + delta^2); and runDecayAnalysis, which runs a
 * scenario and puts the linear theory of the same model beside the measured values.
 */
import type { HydroDatabase } from '../hydro/database.ts';
import { prepareScenario } from '../system/run.ts';
import { STEPS_PER_CLOCK_CHECK } from '../scenario/limits.ts';
import type { ValidationIssue } from '../scenario/paramSpec.ts';
import { dampedModes, linearSystem, modeOf, DOF_NAMES, type DampedMode, type DofName } from './linearModes.ts';
import { log } from '../math/detmath.ts';
import { modelRadiationAt, ownFrequencyMode } from './memory.ts';
import { NumericalError } from '../math/numericalError.ts';

export interface DecayResult {
  /** Mean up-crossing interval (s); null with fewer than two up-crossings. */
  readonly period: number | null;
  readonly upCrossings: number;
  /** Mean damping ratio over the cycles used; null with fewer than two positive peaks. */
  readonly dampingRatio: number | null;
  /** Positive peak amplitudes, in order (for checking monotonic decay). */
  readonly peaks: readonly number[];
}

/** Analyses y(t) about `mean` (default: the record's last value is not assumed; pass the equilibrium). */
export function analyseDecay(t: ArrayLike<number>, y: ArrayLike<number>, mean = 0): DecayResult {
  const crossings: number[] = [];
  const peaks: number[] = [];
  let peak = -Infinity;
  let seenCrossing = false;
  for (let i = 1; i < y.length; i++) {
    const a = y[i - 1] - mean, b = y[i] - mean;
    if (a < 0 && b >= 0) {
      crossings.push(t[i - 1] + (t[i] - t[i - 1]) * (-a / (b - a)));
      seenCrossing = true;
    }
    if (b > 0) {
      peak = Math.max(peak, b);
    } else if (peak > 0 && b <= 0) {
      if (seenCrossing || peaks.length === 0) peaks.push(peak);
      peak = -Infinity;
    }
  }
  const period = crossings.length >= 2 ? (crossings[crossings.length - 1] - crossings[0]) / (crossings.length - 1) : null;
  let dampingRatio: number | null = null;
  const usable = peaks.filter((p) => p > 0);
  if (usable.length >= 2) {
    const n = Math.min(usable.length - 1, 5);
    const delta = log(usable[0] / usable[n]) / n;
    dampingRatio = delta / Math.sqrt(4 * Math.PI * Math.PI + delta * delta);
  }
  return { period, upCrossings: crossings.length, dampingRatio, peaks };
}

// ------------------------------------------------------------------------------------------------
// A free-decay run of a scenario, analysed beside the linear theory of the same model.


/** CSV column and unit of each DOF in a run's rows. */
export const DOF_COLUMNS: Readonly<Record<DofName, string>> = {
  surge: 'x_m', sway: 'y_m', heave: 'z_m', roll: 'roll_deg', pitch: 'pitch_deg', yaw: 'yaw_deg',
};

export interface DecayAnalysisOptions {
  /** DOF to analyse; default: the one with the largest initial offset (heave in m vs angles in deg / 10). */
  readonly dof?: DofName;
  /** Simulated time (s); default the scenario's duration. */
  readonly duration?: number;
  /** Called with the fraction done (0..1) every ~2 % of the run. */
  readonly onProgress?: (fraction: number) => void;
  /** An imported hydrodynamic database (prepareScenario's `hydro`). */
  readonly hydro?: HydroDatabase | null;
}

export interface DecayAnalysis {
  readonly dof: DofName;
  /** The run's column and its unit ('m' or 'deg'). */
  readonly column: string;
  readonly unit: string;
  /** The record (t in s, y in the column's unit) and the equilibrium it decays to. */
  readonly t: Float64Array;
  readonly y: Float64Array;
  readonly mean: number;
  /** Zero up-crossing period and log-decrement damping of the record. */
  readonly measured: DecayResult;
  /**
   * Linear theory of the same model (12x12 state matrix), or null if the DOF has no oscillatory
   * mode. With radiation memory: A and B at the mode's own natural frequency (iterated).
   */
  readonly theory: DampedMode | null;
  /** Which linear theory `theory` is: 'constant A and B' or 'A and B of the radiation memory at omega_n (iterated)'. */
  readonly theoryBasis: string;
  /** Every oscillatory mode of the linear model. */
  readonly modes: readonly DampedMode[];
  /** Relative differences simulated vs theory (null where either is missing). */
  readonly periodError: number | null;
  readonly dampingError: number | null;
  /** The integration failure message, if the run stopped early. */
  readonly failure: string | null;
  readonly warnings: readonly string[];
}

export type DecayAnalysisResult = { ok: true; value: DecayAnalysis } | { ok: false; issues: ValidationIssue[] };

function defaultDof(scenario: unknown): DofName {
  const init = ((scenario as { initial?: Record<string, unknown> } | null)?.initial ?? {}) as Record<string, unknown>;
  const n = (k: string) => Math.abs(typeof init[k] === 'number' ? (init[k] as number) : 0);
  const candidates: [DofName, number][] = [
    ['heave', n('z_m') * 10 + n('w_m_s') * 10], ['roll', n('roll_deg') + n('p_deg_s')], ['pitch', n('pitch_deg') + n('q_deg_s')],
    ['surge', n('x_m') * 10 + n('u_m_s') * 10], ['sway', n('y_m') * 10 + n('v_m_s') * 10], ['yaw', n('yaw_deg') + n('r_deg_s')],
  ];
  let best = candidates[0];
  for (const c of candidates) if (c[1] > best[1]) best = c;
  return best[0];
}

/**
 * The scenario with its sea switched off: a free decay is in calm water (in waves the record is
 * the forced response, whose period is the wave's and whose "damping" means nothing), said so.
 */
function inCalmWater(scenario: unknown): { scenario: unknown; warnings: string[] } {
  if (!scenario || typeof scenario !== 'object' || Array.isArray(scenario)) return { scenario, warnings: [] };
  const sea = (scenario as { sea?: unknown }).sea;
  if (!sea || typeof sea !== 'object' || Array.isArray(sea)) return { scenario, warnings: [] };
  const type = (sea as { type?: unknown }).type;
  if (type === undefined || type === 'none') return { scenario, warnings: [] };
  return {
    scenario: { ...scenario, sea: { ...sea, type: 'none' } },
    warnings: [`decay.calm_water: sea.type = ${JSON.stringify(type)} is switched off for the decay: a free decay runs in calm water (the rest of the scenario is kept).`],
  };
}

/**
 * Runs the scenario (a free decay: an initial offset, no waves) and analyses one DOF: natural
 * period from zero up-crossings about the equilibrium, damping ratio from the logarithmic decrement
 * over up to five cycles, beside the damped mode of the linear model about that equilibrium.
 * Pure and synchronous (call it in a worker for a responsive UI).
 */
export function runDecayAnalysis(scenario: unknown, opts: DecayAnalysisOptions = {}): DecayAnalysisResult {
  const steps = decayAnalysisSteps(scenario, opts);
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
  }
}

/**
 * runDecayAnalysis as steps: yields the simulated time reached every few integrator steps or
 * rows (STEPS_PER_CLOCK_CHECK), so a caller (the CLI) can look at signals and its wall clock
 * between them; returns the same result (the rows do not depend on the slicing).
 */
export function* decayAnalysisSteps(scenario: unknown, opts: DecayAnalysisOptions = {}): Generator<number, DecayAnalysisResult> {
  const calm = inCalmWater(scenario);
  const prepared = prepareScenario(calm.scenario, { hydro: opts.hydro ?? null });
  if (!prepared.ok) return { ok: false, issues: prepared.issues };
  const built = prepared.value.built;
  const sim = built.simulation;
  // An analysis runs the scenario as it starts: its timed changes (events) are not applied.
  sim.scheduleChanges(null);
  const dof = opts.dof ?? defaultDof(scenario);
  const column = DOF_COLUMNS[dof];
  const col = sim.channels.indexOf(column);
  const duration = opts.duration ?? built.duration;
  const eq = built.equilibrium ?? new Float64Array(6);
  const index = DOF_NAMES.indexOf(dof);
  const mean = index >= 3 ? eq[index] * 180 / Math.PI : eq[index];
  const n = Math.floor(duration / sim.outputInterval + 1e-9) + 1;
  const t = new Float64Array(n), y = new Float64Array(n);
  let k = 0;
  const chunks = 50;
  const onRow = (row: Float64Array) => { if (k < n) { t[k] = row[0]; y[k] = row[col]; k++; } };
  for (let c = 1; c <= chunks && !sim.failure; c++) {
    // A few steps (or rows) at a time, so that a caller looks at signals and its wall clock after
    // bounded work however long the record or costly a step.
    const target = duration * c / chunks;
    while (!sim.failure && !sim.reached(target)) {
      if (!sim.advance(target, onRow, STEPS_PER_CLOCK_CHECK)) break;
      if (!sim.reached(target) || c < chunks) yield k > 0 ? t[k - 1] : 0;
    }
    opts.onProgress?.(c / chunks);
  }
  // Use the record only while the motion is well above the integrator's noise: up to the last
  // sample whose offset exceeds 1e-3 of the largest (later crossings are rounding, not dynamics).
  let peak = 0;
  for (let i = 0; i < k; i++) peak = Math.max(peak, Math.abs(y[i] - mean));
  let used = k;
  while (used > 1 && Math.abs(y[used - 1] - mean) < 1e-3 * peak) used--;
  const measured = analyseDecay(t.subarray(0, used), y.subarray(0, used), mean);
  // The linear theory beside the record; when its eigen-analysis cannot answer, the record's own
  // period and damping still stand, and a warning says why there is no theory.
  let modes: DampedMode[] = [], theory: DampedMode | null = null, theoryWarning: string | null = null;
  try {
    const sys = linearSystem(sim.model, eq);
    modes = dampedModes(sys);
    theory = ownFrequencyMode(sim.model, sys, dof, modeOf(modes, dof));
  } catch (e) {
    if (!(e instanceof NumericalError)) throw e;
    theoryWarning = `decay.theory: no linear theory to compare with: ${e.message}; the simulated period and damping ratio are given alone`;
  }
  const theoryBasis = theory && modelRadiationAt(sim.model, theory.omegaN) ? 'A and B of the radiation memory at omega_n (iterated)' : 'constant A and B';
  const rel = (a: number | null | undefined, b: number | null | undefined) => (a != null && b != null && b !== 0 ? (a - b) / b : null);
  return {
    ok: true,
    value: {
      dof, column, unit: index >= 3 ? 'deg' : 'm', t: t.slice(0, k), y: y.slice(0, k), mean, measured, theory, theoryBasis, modes,
      periodError: rel(measured.period, theory?.dampedPeriod),
      dampingError: rel(measured.dampingRatio, theory?.zeta),
      failure: sim.failure ? sim.failure.message : null,
      warnings: [...calm.warnings, ...sim.warnings.map((w) => `${w.code}: ${w.message}`), ...(theoryWarning ? [theoryWarning] : [])],
    },
  };
}
