/**
 * Response amplitude operators two ways, from the same model:
 *  - time domain: a regular-wave run of the full 6-DOF simulator, ramped up, run until the free
 *    transient has decayed by a stated factor, then a least-squares fit at the wave frequency of
 *    every DOF, divided by the fit of the wave elevation at the earth origin;
 *  - frequency domain: [-omega^2 (M + A) + i omega B + C] x = F of the linearised model
 *    (linearModes.ts), with F the WaveLoadModel's closed-form transfer functions at the vessel, or,
 *    with a BEM model, [-omega^2 (M_RB + A(omega)) + i omega (B(omega) + D) + C] x = F with F the
 *    database's excitation at omega (interpolated linearly in omega and heading) and A, B those
 *    the run integrates: A_inf plus the fitted state-space memory's A(omega) - A_inf and B(omega)
 *    (the database's own values with the convolution form, or on request, see
 *    FrequencyDomainRadiation).
 * Phase convention: e^{+i omega t}, relative to the wave elevation at the earth origin (where the
 * vessel's origin rests); a response x(t) = a |X| cos(omega t + arg X) for zeta(0,0,t) = a cos(omega t).
 * Signs are the project's NED body frame (heave + down, roll + starboard down, pitch + bow up).
 * Rotations are in rad per m of wave amplitude inside the core (deg/m only in the CSV).
 * Each frequency is its own scenario (the radiation damping is taken at the wave frequency), so a
 * sweep is a list of independent cases: run them in parallel where the platform allows.
 */
import { prepareScenario } from '../system/run.ts';
import { STEPS_PER_CLOCK_CHECK } from '../scenario/limits.ts';
import type { ValidationIssue } from '../scenario/paramSpec.ts';
import { WaveLoadModel } from '../waves/waveLoads.ts';
import { BemExcitationModel } from '../hydro/bemExcitation.ts';
import type { HydroDatabase } from '../hydro/database.ts';
import type { Sea } from '../waves/sea.ts';
import type { VesselModel } from '../body/vesselModel.ts';
import { DOF_COLUMNS } from './decay.ts';
import { hasMemory, modelDatabase, radiationAt, systemAt } from './memory.ts';

export { modelDatabase, radiationAt } from './memory.ts';
import { dampedModes, frequencyResponse, linearSystem, DOF_NAMES, type ComplexVector, type LinearSystem } from './linearModes.ts';
import { atan2, cos, exp, hypot, log, sin } from '../math/detmath.ts';
import { NumericalError } from '../math/numericalError.ts';

const DEG = 180 / Math.PI;

// ------------------------------------------------------------------------------------------------
// Least-squares fit at a known frequency.

export interface SinusoidFit {
  /** Complex amplitude X = re + i im: y ~ Re{X e^{i omega t}} + trend. */
  readonly re: number;
  readonly im: number;
  readonly amplitude: number;
  /** arg X (rad), in (-pi, pi]. */
  readonly phase: number;
  /** Mean of the fitted trend over the window. */
  readonly mean: number;
  /** RMS of the residual. */
  readonly rmsResidual: number;
  readonly samples: number;
}

/**
 * Fits y(t) ~ c0 + c1 s + c2 s^2 + a cos(omega t) + b sin(omega t) by linear least squares (normal
 * equations, 5x5, partial pivoting), s = time scaled to [-1, 1] over the window; trendDegree 0..2
 * (default 2) absorbs the slow drift of DOFs without restoring (surge, sway, yaw). Then
 * X = a - i b. Exact (to rounding) for a sampled sinusoid plus a polynomial of that degree.
 */
export function fitSinusoid(t: ArrayLike<number>, y: ArrayLike<number>, omega: number, trendDegree: 0 | 1 | 2 = 2): SinusoidFit {
  const n = Math.min(t.length, y.length);
  const p = trendDegree + 3;
  const t0 = n > 0 ? t[0] : 0, t1 = n > 0 ? t[n - 1] : 1;
  const mid = 0.5 * (t0 + t1), half = Math.max(0.5 * (t1 - t0), 1e-300);
  const N = Array.from({ length: p }, () => new Float64Array(p + 1));
  const phi = new Float64Array(p);
  const basis = (i: number) => {
    const s = (t[i] - mid) / half;
    phi[0] = cos(omega * t[i]); phi[1] = sin(omega * t[i]); phi[2] = 1;
    if (p > 3) phi[3] = s;
    if (p > 4) phi[4] = s * s;
  };
  for (let i = 0; i < n; i++) {
    basis(i);
    for (let r = 0; r < p; r++) {
      for (let c = 0; c < p; c++) N[r][c] += phi[r] * phi[c];
      N[r][p] += phi[r] * y[i];
    }
  }
  // Gaussian elimination with partial pivoting.
  for (let c = 0; c < p; c++) {
    let piv = c;
    for (let r = c + 1; r < p; r++) if (Math.abs(N[r][c]) > Math.abs(N[piv][c])) piv = r;
    [N[c], N[piv]] = [N[piv], N[c]];
    for (let r = c + 1; r < p; r++) {
      const f = N[r][c] / N[c][c];
      for (let k = c; k <= p; k++) N[r][k] -= f * N[c][k];
    }
  }
  const coef = new Float64Array(p);
  for (let r = p - 1; r >= 0; r--) {
    let s = N[r][p];
    for (let k = r + 1; k < p; k++) s -= N[r][k] * coef[k];
    coef[r] = s / N[r][r];
  }
  let ss = 0, meanTrend = 0;
  for (let i = 0; i < n; i++) {
    basis(i);
    let f = 0;
    for (let r = 0; r < p; r++) f += coef[r] * phi[r];
    let trend = 0;
    for (let r = 2; r < p; r++) trend += coef[r] * phi[r];
    meanTrend += trend;
    ss += (y[i] - f) * (y[i] - f);
  }
  const re = coef[0], im = -coef[1];
  return {
    re, im, amplitude: hypot(re, im), phase: atan2(im, re),
    mean: n > 0 ? meanTrend / n : 0, rmsResidual: n > 0 ? Math.sqrt(ss / n) : 0, samples: n,
  };
}

// ------------------------------------------------------------------------------------------------
// Frequency domain of the same model.

/**
 * The linear RAO of a built model whose sea is one regular wave: F from the WaveLoadModel's
 * closed form (BoxBargeClosedForm.excitation) at the mean position eta0, phase-shifted from the
 * vessel's origin to the earth origin, and the linear system about eta0.
 */
/** The sea of a model's wave loads (closed form or BEM), or null. */
export function modelSea(model: VesselModel): Sea | null {
  for (const f of model.forceModels) {
    if (f instanceof WaveLoadModel || f instanceof BemExcitationModel) return f.sea;
  }
  return null;
}

/**
 * The radiation of a BEM model's frequency domain: 'model', what the time domain integrates (the
 * fitted state-space memory, else the database); 'database', the database's A(omega) and B(omega)
 * interpolated linearly (how far the two are apart is the fit's own tolerance).
 */
export type FrequencyDomainRadiation = 'model' | 'database';

export function frequencyDomainRao(model: VesselModel, eta0: ArrayLike<number> = [0, 0, 0, 0, 0, 0], radiation: FrequencyDomainRadiation = 'model'): ComplexVector {
  const bem = model.forceModels.find((f): f is BemExcitationModel => f instanceof BemExcitationModel);
  if (bem) {
    const sea = bem.sea;
    if (sea.kind !== 'regular') throw new Error('frequencyDomainRao needs a model with a regular sea');
    const omega = sea.omega[0], k = sea.k[0], dir = sea.direction[0];
    const re = new Float64Array(6), im = new Float64Array(6);
    bem.table.at(omega, k, dir - eta0[5], re, im);
    const shift = -k * (eta0[0] * cos(dir) + eta0[1] * sin(dir));
    const cs = cos(shift), sn = sin(shift);
    for (let i = 0; i < 6; i++) {
      const r = re[i] * cs - im[i] * sn, m = re[i] * sn + im[i] * cs;
      re[i] = r; im[i] = m;
    }
    const sys = linearSystem(model, eta0);
    if (!hasMemory(model)) return frequencyResponse(sys, omega, { re, im });
    if (radiation === 'model') return frequencyResponse(systemAt(model, sys, omega), omega, { re, im });
    const rad = radiationAt(bem.db, omega);
    return frequencyResponse(sys, omega, { re, im }, rad.B, rad.dA);
  }
  const wave = model.forceModels.find((f): f is WaveLoadModel => f instanceof WaveLoadModel);
  if (!wave || wave.sea.kind !== 'regular') throw new Error('frequencyDomainRao needs a model with a regular sea');
  const sea = wave.sea;
  const omega = sea.omega[0], k = sea.k[0], dir = sea.direction[0];
  const re = new Float64Array(6), im = new Float64Array(6);
  wave.closedForm.excitation(omega, k, dir - eta0[5], wave.speed, re, im, wave.includeFkHorizontal);
  // Elevation phase at the mean position relative to the earth origin: e^{-i k (x cos psi_w + y sin psi_w)}.
  const shift = -k * (eta0[0] * cos(dir) + eta0[1] * sin(dir));
  const cs = cos(shift), sn = sin(shift);
  for (let i = 0; i < 6; i++) {
    const r = re[i] * cs - im[i] * sn, m = re[i] * sn + im[i] * cs;
    re[i] = r; im[i] = m;
  }
  return frequencyResponse(linearSystem(model, eta0), omega, { re, im });
}

// ------------------------------------------------------------------------------------------------
// Time domain: one regular-wave case.

export interface RaoOptions {
  /** Wave amplitude (m), default 0.01: small, because the loads are evaluated at the displaced
   *  position, which gives a spurious mean drift force ~ a^2 on the free surge/sway (0.2 deg phase at 0.1 m). */
  readonly amplitude?: number;
  /** The free transient must have decayed to this fraction of its size before the fit (default 1e-3). */
  readonly settleTolerance?: number;
  /** Whole wave periods in the fit window (default 10; even, split in halves for the convergence check). */
  readonly windowCycles?: number;
  /** Upper bound on the settling wait after the ramp (s), default 1500. */
  readonly maxSettle?: number;
  /** Output samples per wave period (default 40). */
  readonly samplesPerPeriod?: number;
  /** Restoring model of the runs (default 'linear-consistent'; 'keep' keeps the scenario's). */
  readonly restoring?: 'linear-consistent' | 'linear' | 'wall-sided' | 'keep';
  /** Integrator relative tolerance of the runs (default 1e-9; absolute 1e-10 m and rad). */
  readonly rtol?: number;
  /** An imported hydrodynamic database (prepareScenario's options.hydro). */
  readonly hydro?: HydroDatabase | null;
}

export interface RaoCaseResult {
  /** Relative heading (deg): the direction the waves travel towards, from the bow clockwise (180 head, 90 beam from port). */
  readonly headingDeg: number;
  readonly omega: number;
  readonly period: number;
  readonly wavelength: number;
  readonly amplitude: number;
  /** Complex RAOs of surge, sway, heave (m/m) and roll, pitch, yaw (rad/m). */
  readonly timeDomain: ComplexVector;
  readonly frequencyDomain: ComplexVector;
  /** Fit of the elevation at the earth origin (m, rad): checks the phase reference. */
  readonly elevationAmplitude: number;
  readonly elevationPhase: number;
  readonly rampEnd: number;
  readonly windowStart: number;
  readonly windowEnd: number;
  /** Slowest decay rate -Re(lambda) of the oscillatory modes (1/s) and the settling time it gave (s). */
  readonly slowestDecayRate: number;
  readonly settleTime: number;
  /** Largest relative change of any DOF's complex RAO between the two halves of the window. */
  readonly convergence: number;
  readonly steps: number;
  /** The scenario JSON of the run (duration set to the window end). */
  readonly scenario: Record<string, unknown>;
  readonly warnings: readonly string[];
  readonly failure: string | null;
}

export type RaoCaseOutcome = { ok: true; value: RaoCaseResult } | { ok: false; issues: ValidationIssue[] };

function isObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function section(s: Record<string, unknown>, key: string): Record<string, unknown> {
  if (!isObject(s[key])) s[key] = {};
  return s[key] as Record<string, unknown>;
}

/** Ramp length for a period: whole periods, at least 3 and at least 30 s, at most 600 s. */
function rampFor(T: number): number {
  let n = Math.max(3, Math.ceil(30 / T));
  while (n * T > 600 && n > 1) n--;
  return n * T;
}

/**
 * The scenario of one RAO case: the base scenario at rest (initial state cleared, no steady
 * loads kept as they are) in a regular wave of the given heading and frequency, with the
 * linearising settings: small amplitude, no quadratic drag, the chosen restoring, radiation
 * coefficients at the wave frequency, tight solver tolerances.
 */
export function raoScenario(base: Readonly<Record<string, unknown>>, headingDeg: number, omega: number, opts: RaoOptions = {}): Record<string, unknown> {
  const s = JSON.parse(JSON.stringify(base ?? {})) as Record<string, unknown>;
  const T = 2 * Math.PI / omega;
  delete s.initial;
  let dir = headingDeg % 360;
  if (dir < -180) dir += 360;
  const sea = section(s, 'sea');
  sea.type = 'regular';
  sea.direction_deg = dir;
  sea.ramp_s = rampFor(T);
  sea.regular = { amplitude_m: opts.amplitude ?? 0.01, period_s: T, wavelength_m: null, phase_deg: 0 };
  section(sea, 'loads').radiation_frequency = 'wave';
  section(s, 'damping').quadratic_cd = 0;
  if ((opts.restoring ?? 'linear-consistent') !== 'keep') section(s, 'restoring').model = opts.restoring ?? 'linear-consistent';
  const sim = section(s, 'simulation');
  sim.output_interval_s = T / (opts.samplesPerPeriod ?? 40);
  const solver = section(s, 'solver');
  const rtol = opts.rtol ?? 1e-9;
  solver.rtol = rtol; solver.atol_m = rtol / 10; solver.atol_rad = rtol / 10;
  solver.max_step_s = Math.min(1, T / 8);
  return s;
}

/**
 * Slowest decay rate of the free transient (1/s). With radiation memory each mode is damped by
 * B at its own frequency: the modes at the wave frequency's A and B locate them, and each is
 * re-solved with A and B at its natural frequency.
 */
function slowestDecayRate(model: VesselModel, eq: ArrayLike<number>, omega: number): number {
  const sys = linearSystem(model, eq);
  const db = modelDatabase(model);
  const at = (w: number): LinearSystem => systemAt(model, sys, w);
  const modes = dampedModes(at(omega));
  if (modes.length === 0) return Infinity;
  if (!db || !hasMemory(model)) return Math.min(...modes.map((m) => -m.re));
  return Math.min(...modes.map((m) => {
    const own = dampedModes(at(m.omegaN)).find((x) => x.dof === m.dof);
    return own ? -own.re : -m.re;
  }));
}

/** Runs one RAO case (pure and synchronous; a worker thread or Web Worker can call it directly). */
export function runRaoCase(base: Readonly<Record<string, unknown>>, headingDeg: number, omega: number, opts: RaoOptions = {}): RaoCaseOutcome {
  const steps = raoCaseSteps(base, headingDeg, omega, opts);
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
  }
}

/**
 * runRaoCase as steps: yields every few integrator steps or rows (STEPS_PER_CLOCK_CHECK) of its
 * run (a case may simulate 1500 s and more), so that a caller can look at signals and its wall
 * clock inside a case; the result is the same.
 */
export function* raoCaseSteps(base: Readonly<Record<string, unknown>>, headingDeg: number, omega: number, opts: RaoOptions = {}): Generator<void, RaoCaseOutcome> {
  const scenario = raoScenario(base, headingDeg, omega, opts);
  const prepared = prepareScenario(scenario, { hydro: opts.hydro ?? null });
  if (!prepared.ok) return { ok: false, issues: prepared.issues };
  const built = prepared.value.built;
  const sim = built.simulation;
  // An analysis runs the scenario as it starts: its timed changes (events) are not applied.
  sim.scheduleChanges(null);
  const model = sim.model;
  const eq = built.equilibrium ?? new Float64Array(6);
  const T = 2 * Math.PI / omega;
  const sea = (scenario.sea as Record<string, unknown>);
  const rampEnd = sea.ramp_s as number;

  const warnings: string[] = sim.warnings.map((w) => `${w.code}: ${w.message}`);
  let sigma: number;
  try {
    sigma = slowestDecayRate(model, eq, omega);
  } catch (e) {
    if (!(e instanceof NumericalError)) throw e;
    // No modes: wait the longest (the cap) before the window, and say why.
    sigma = 0;
    warnings.push(`rao.modes: ${e.message}; the transient decay is unknown, so the wait before the fit window is the cap`);
  }
  const eps = opts.settleTolerance ?? 1e-3;
  const maxSettle = opts.maxSettle ?? 1500;
  let settleTime = sigma > 0 ? log(1 / eps) / sigma : maxSettle;
  if (settleTime > maxSettle) {
    warnings.push(`rao.settle: the slowest mode decays at ${sigma.toExponential(2)} 1/s; the wait was capped at ${maxSettle} s (transient about ${(exp(-sigma * maxSettle) * 100).toPrecision(2)} % left)`);
    settleTime = maxSettle;
  }
  let cycles = Math.max(2, Math.round(opts.windowCycles ?? 10));
  if (cycles % 2 === 1) cycles++;
  const windowStart = Math.ceil((rampEnd + settleTime) / T - 1e-9) * T;
  const windowEnd = windowStart + cycles * T;
  (scenario.simulation as Record<string, unknown>).duration_s = Math.ceil(windowEnd * 1e6) / 1e6;

  const cols = DOF_NAMES.map((d) => sim.channels.indexOf(DOF_COLUMNS[d]));
  const elevCol = sim.channels.indexOf('wave_elev_m');
  const t: number[] = [];
  const ys: number[][] = DOF_NAMES.map(() => []);
  const elev: number[] = [];
  const tol = 1e-6 * T;
  const onRow = (row: Float64Array) => {
    if (row[0] < windowStart - tol || row[0] > windowEnd + tol) return;
    t.push(row[0]);
    for (let j = 0; j < 6; j++) ys[j].push(j >= 3 ? row[cols[j]] / DEG : row[cols[j]]);
    elev.push(row[elevCol]);
  };
  while (!sim.failure && !sim.reached(windowEnd + tol)) {
    if (!sim.advance(windowEnd + tol, onRow, STEPS_PER_CLOCK_CHECK)) break;
    yield;
  }
  const failure = sim.failure ? sim.failure.message : null;
  // The window holds cycles periods plus one sample at each end; drop the last so it is whole periods.
  const nWin = t.length > 1 ? t.length - 1 : t.length;
  const fitAll = (a: number, b: number) => {
    const tt = t.slice(a, b);
    const e = fitSinusoid(tt, elev.slice(a, b), omega);
    const X = DOF_NAMES.map((_, j) => fitSinusoid(tt, ys[j].slice(a, b), omega));
    const den = e.re * e.re + e.im * e.im;
    const re = new Float64Array(6), im = new Float64Array(6);
    X.forEach((x, j) => {
      re[j] = (x.re * e.re + x.im * e.im) / den;
      im[j] = (x.im * e.re - x.re * e.im) / den;
    });
    return { elev: e, rao: { re, im } };
  };
  const full = fitAll(0, nWin);
  const halfN = Math.floor(nWin / 2);
  const h1 = fitAll(0, halfN), h2 = fitAll(halfN, nWin);
  const k = modelSea(built.simulation.model)!.k[0];
  let convergence = 0;
  for (let j = 0; j < 6; j++) {
    const floor = j >= 3 ? 1e-3 * k : 1e-3;
    const d = hypot(h1.rao.re[j] - h2.rao.re[j], h1.rao.im[j] - h2.rao.im[j]);
    convergence = Math.max(convergence, d / (hypot(full.rao.re[j], full.rao.im[j]) + floor));
  }
  return {
    ok: true,
    value: {
      headingDeg, omega, period: T, wavelength: 2 * Math.PI / k, amplitude: (sea.regular as Record<string, number>).amplitude_m,
      timeDomain: full.rao, frequencyDomain: frequencyDomainRao(model, eq),
      elevationAmplitude: full.elev.amplitude, elevationPhase: full.elev.phase,
      rampEnd, windowStart, windowEnd, slowestDecayRate: sigma, settleTime, convergence,
      steps: sim.stats.accepted, scenario, warnings, failure,
    },
  };
}

export interface RaoProgress {
  readonly done: number;
  readonly total: number;
  readonly omega: number;
}

/**
 * A sweep, sequentially (the browser worker's path; Node runs the cases in worker threads, see
 * src/cli/analysisCommands.ts). onProgress after each case. Stops at the first invalid case.
 */
export function raoSweep(
  base: Readonly<Record<string, unknown>>, headingDeg: number, omegas: readonly number[], opts: RaoOptions = {},
  onProgress?: (p: RaoProgress, result: RaoCaseResult) => void,
): { ok: true; value: RaoCaseResult[] } | { ok: false; issues: ValidationIssue[] } {
  const out: RaoCaseResult[] = [];
  for (let i = 0; i < omegas.length; i++) {
    const r = runRaoCase(base, headingDeg, omegas[i], opts);
    if (!r.ok) return r;
    out.push(r.value);
    onProgress?.({ done: i + 1, total: omegas.length, omega: omegas[i] }, r.value);
  }
  return { ok: true, value: out };
}

// ------------------------------------------------------------------------------------------------
// Reporting helpers.

/** Amplitude (m/m or deg/m) and phase (deg, in (-180, 180]) of DOF j of a complex RAO vector. */
export function amplitudePhase(v: ComplexVector, j: number): { amplitude: number; phaseDeg: number } {
  const a = hypot(v.re[j], v.im[j]);
  return { amplitude: j >= 3 ? a * DEG : a, phaseDeg: atan2(v.im[j], v.re[j]) * DEG };
}

/** Smallest signed difference a - b of two angles in degrees, in (-180, 180]. */
export function phaseDifferenceDeg(a: number, b: number): number {
  let d = (a - b) % 360;
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

export const RAO_UNITS = ['m_per_m', 'm_per_m', 'm_per_m', 'deg_per_m', 'deg_per_m', 'deg_per_m'] as const;

/** Column names of raoCsvRow, units in the names. */
export function raoCsvHeader(): string[] {
  const h = ['omega_rad_s', 'period_s', 'wavelength_m', 'heading_deg'];
  DOF_NAMES.forEach((d, j) => h.push(`${d}_td_amp_${RAO_UNITS[j]}`, `${d}_td_phase_deg`, `${d}_fd_amp_${RAO_UNITS[j]}`, `${d}_fd_phase_deg`));
  h.push('window_start_s', 'window_end_s', 'convergence');
  return h;
}

export function raoCsvRow(r: RaoCaseResult): number[] {
  const row = [r.omega, r.period, r.wavelength, r.headingDeg];
  for (let j = 0; j < 6; j++) {
    const a = amplitudePhase(r.timeDomain, j), b = amplitudePhase(r.frequencyDomain, j);
    row.push(a.amplitude, a.phaseDeg, b.amplitude, b.phaseDeg);
  }
  row.push(r.windowStart, r.windowEnd, r.convergence);
  return row;
}

/**
 * Agreement of time and frequency domain for DOF j: the relative amplitude difference and the
 * phase difference (deg), or null where the response is below `floor` (m/m, or rad/m for
 * rotations: then phase is meaningless).
 */
export function raoAgreement(r: RaoCaseResult, j: number, floor: number): { amplitudeError: number; phaseErrorDeg: number } | null {
  const a = hypot(r.timeDomain.re[j], r.timeDomain.im[j]);
  const b = hypot(r.frequencyDomain.re[j], r.frequencyDomain.im[j]);
  if (b < floor) return null;
  return {
    amplitudeError: (a - b) / b,
    phaseErrorDeg: phaseDifferenceDeg(atan2(r.timeDomain.im[j], r.timeDomain.re[j]) * DEG, atan2(r.frequencyDomain.im[j], r.frequencyDomain.re[j]) * DEG),
  };
}

/** Parses an omega list: 'a:b:step' (inclusive, rounded to 1e-9) or 'w1,w2,...'. Returns null if invalid. */
export function parseOmegaList(text: string): number[] | null {
  const num = (s: string) => (/^\s*\d*\.?\d+([eE][-+]?\d+)?\s*$/.test(s) ? Number(s) : NaN);
  let list: number[];
  if (text.includes(':')) {
    const parts = text.split(':').map(num);
    if (parts.length !== 3 || parts.some((p) => !Number.isFinite(p))) return null;
    const [a, b, step] = parts;
    if (!(step > 0) || b < a) return null;
    const n = Math.floor((b - a) / step + 1e-9);
    if (n > 10000) return null;
    list = Array.from({ length: n + 1 }, (_, i) => Math.round((a + i * step) * 1e9) / 1e9);
  } else {
    list = text.split(',').map(num);
  }
  if (list.length === 0 || list.some((w) => !(w > 0) || !Number.isFinite(w))) return null;
  return list;
}
