/**
 * The worker side of the analysis view: a free decay (runDecayAnalysis, one synchronous piece
 * that reports fractions) or an RAO sweep run case by case (runRaoCase), each case in its own
 * timer callback so that a 'cancel-analysis' (or a newer request) is seen between cases.
 * A 'hydro-fit' request plots the database the scenario's run uses beside its radiation fit (one
 * synchronous piece). Everything the page needs is sent as plain data (protocol.ts); the analysis
 * code, mathjs and the built-in database stay in the worker bundle.
 */
import { checkScenarioValue } from '../physics/scenario/limits.ts';
import { amplitudePhase, raoCsvHeader, raoCsvRow, runDecayAnalysis, runRaoCase } from '../physics/analysis/index.ts';
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';
import type { HostEnv } from './host.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';
import { hydroFitCurves } from '../physics/hydro/summary.ts';
import { excitationCurves } from '../physics/hydro/excitationCurves.ts';
import { prepareScenario } from '../physics/system/run.ts';
import { assertNever, type DecayAnalysisData, type HydroFitData, type RaoPoint, type ToWorker } from './protocol.ts';

export type AnalysisRequest = Extract<ToWorker, { type: 'analyse-decay' | 'analyse-rao' | 'analyse-hydro-fit' | 'cancel-analysis' }>;

/** Most frequencies in one sweep (the page validates the same limit). */
export const MAX_RAO_CASES = 200;

interface Job {
  readonly id: number;
  cancelled: boolean;
  timer: unknown;
}

function message(e: unknown): string {
  return e instanceof Error ? `${e.name}: ${e.message}` : String(e);
}

function issuesText(issues: readonly ValidationIssue[]): string {
  return `the scenario is invalid: ${issues.map((i) => `${i.path}: ${i.message}`).join('; ')}`;
}

export class AnalysisRunner {
  private job: Job | null = null;

  constructor(private readonly env: HostEnv, private readonly hydro: () => HydroDatabase | null = () => null) {}

  /** True while an RAO sweep has cases left. */
  get busy(): boolean { return this.job !== null; }

  handle(msg: AnalysisRequest): void {
    switch (msg.type) {
      case 'cancel-analysis':
        if (this.job && this.job.id === msg.id) this.cancel(true);
        return;
      case 'analyse-decay':
      case 'analyse-rao':
      case 'analyse-hydro-fit': {
        this.cancel(false);
        const structure = checkScenarioValue(msg.scenario);
        if (structure) { this.fail(msg.id, issuesText([structure]), [structure]); return; }
        switch (msg.type) {
          case 'analyse-decay': this.decay(msg); return;
          case 'analyse-rao': this.rao(msg); return;
          case 'analyse-hydro-fit': this.hydroFit(msg); return;
          default: assertNever(msg);
        }
        return;
      }
      default: assertNever(msg);
    }
  }

  /** Drops the running sweep; `report` posts the cancellation. */
  private cancel(report: boolean): void {
    const job = this.job;
    if (!job) return;
    job.cancelled = true;
    if (job.timer !== null) this.env.clearTimer(job.timer);
    this.job = null;
    if (report) this.env.post({ type: 'analysis-error', id: job.id, message: 'cancelled', cancelled: true, issues: [] });
  }

  private fail(id: number, text: string, issues: readonly ValidationIssue[] = []): void {
    this.env.post({ type: 'analysis-error', id, message: text, cancelled: false, issues: [...issues] });
  }

  private decay(msg: Extract<ToWorker, { type: 'analyse-decay' }>): void {
    const { id } = msg;
    if (msg.duration !== undefined && !(Number.isFinite(msg.duration) && msg.duration > 0)) {
      this.fail(id, `duration must be a positive number of seconds, got ${msg.duration}`);
      return;
    }
    let lastPosted = -1;
    try {
      const r = runDecayAnalysis(msg.scenario, {
        dof: msg.dof, duration: msg.duration, hydro: this.hydro(),
        onProgress: (fraction) => {
          if (fraction - lastPosted < 0.02 && fraction < 1) return;
          lastPosted = fraction;
          this.env.post({ type: 'analysis-progress', id, fraction, done: 0, total: 1 });
        },
      });
      if (!r.ok) { this.fail(id, issuesText(r.issues), r.issues); return; }
      const v = r.value;
      const th = v.theory;
      const data: DecayAnalysisData = {
        dof: v.dof, column: v.column, unit: v.unit, t: v.t, y: v.y, mean: v.mean,
        measured: { period: v.measured.period, dampingRatio: v.measured.dampingRatio, upCrossings: v.measured.upCrossings, peaks: [...v.measured.peaks] },
        theory: th ? { dampedPeriod: th.dampedPeriod, undampedPeriod: th.undampedPeriod, zeta: th.zeta, zetaDecoupled: th.zetaDecoupled, omegaN: th.omegaN } : null,
        theoryBasis: v.theoryBasis,
        periodError: v.periodError, dampingError: v.dampingError, failure: v.failure, warnings: [...v.warnings],
      };
      this.env.post({ type: 'analysis-result', id, result: { kind: 'decay', decay: data } }, [data.t.buffer as ArrayBuffer, data.y.buffer as ArrayBuffer]);
    } catch (e) {
      this.fail(id, message(e));
    }
  }

  /**
   * The database the scenario's run uses (the upload, else the built-in barge's at the loading's
   * draft) and the run's own radiation fit, as plot curves. Refused, with the reason, where the
   * run has no fitted database: the closed-form model (chosen, or the fallback outside the
   * built-in draft range) or the direct convolution.
   */
  private hydroFit(msg: Extract<ToWorker, { type: 'analyse-hydro-fit' }>): void {
    const { id } = msg;
    try {
      const uploaded = this.hydro();
      const prepared = prepareScenario(msg.scenario, { hydro: uploaded, equilibrium: false });
      if (!prepared.ok) { this.fail(id, issuesText(prepared.issues), prepared.issues); return; }
      const { built } = prepared.value;
      const model = built.simulation.model;
      const db = built.database;
      if (built.hydroModel === 'closed-form' || !db) {
        const fallback = built.simulation.warnings.find((w) => w.code === 'hydro.builtin_draft_range');
        this.fail(id, `the closed-form model has no database to plot${fallback ? ` (${fallback.message})` : ' (hydrodynamics.model = "closed-form"; choose "bem" or upload a database)'}`);
        return;
      }
      if (!model.radiation) {
        this.fail(id, `${db.name}: hydrodynamics.radiation = "convolution" convolves the database's kernel directly; there is no state-space fit to plot against (choose "state-space")`);
        return;
      }
      const hydroFit: HydroFitData = {
        name: db.name, source: uploaded ? 'uploaded' : 'built-in', draft_m: uploaded ? null : db.draft_m,
        curves: hydroFitCurves(db, model.radiation.fit),
        leftOut: [...model.radiation.fit.notes, ...model.radiation.fit.warnings].filter((w) => w.code === 'hydro.radiation_data_left_out').map((w) => w.message),
        excitation: excitationCurves(db),
      };
      this.env.post({ type: 'analysis-result', id, result: { kind: 'hydro-fit', hydroFit } });
    } catch (e) {
      this.fail(id, message(e));
    }
  }

  private rao(msg: Extract<ToWorker, { type: 'analyse-rao' }>): void {
    const { id, headingDeg } = msg;
    const omegas = [...msg.omegas];
    if (!Number.isFinite(headingDeg)) { this.fail(id, `heading must be a number of degrees, got ${headingDeg}`); return; }
    if (omegas.length === 0 || omegas.length > MAX_RAO_CASES || omegas.some((w) => !(Number.isFinite(w) && w > 0))) {
      this.fail(id, `omegas must be 1 to ${MAX_RAO_CASES} positive frequencies (rad/s)`);
      return;
    }
    if (msg.amplitude !== undefined && !(Number.isFinite(msg.amplitude) && msg.amplitude > 0)) {
      this.fail(id, `amplitude must be positive (m), got ${msg.amplitude}`);
      return;
    }
    const base = (typeof msg.scenario === 'object' && msg.scenario !== null ? msg.scenario : {}) as Record<string, unknown>;
    const opts = { ...(msg.amplitude !== undefined ? { amplitude: msg.amplitude } : {}), hydro: this.hydro() };
    const job: Job = { id, cancelled: false, timer: null };
    this.job = job;
    const points: RaoPoint[] = [];
    this.env.post({ type: 'analysis-progress', id, fraction: 0, done: 0, total: omegas.length });
    const step = () => {
      job.timer = null;
      if (job.cancelled || this.job !== job) return;
      const i = points.length;
      try {
        const r = runRaoCase(base, headingDeg, omegas[i], opts);
        if (!r.ok) { this.job = null; this.fail(id, issuesText(r.issues), r.issues); return; }
        const v = r.value;
        const td = [0, 1, 2, 3, 4, 5].map((j) => amplitudePhase(v.timeDomain, j));
        const fd = [0, 1, 2, 3, 4, 5].map((j) => amplitudePhase(v.frequencyDomain, j));
        const point: RaoPoint = {
          omega: v.omega, period: v.period, wavelength: v.wavelength,
          tdAmplitude: td.map((a) => a.amplitude), tdPhaseDeg: td.map((a) => a.phaseDeg),
          fdAmplitude: fd.map((a) => a.amplitude), fdPhaseDeg: fd.map((a) => a.phaseDeg),
          convergence: v.convergence, failure: v.failure, warnings: [...v.warnings], csvRow: raoCsvRow(v),
        };
        points.push(point);
        this.env.post({ type: 'analysis-progress', id, fraction: points.length / omegas.length, done: points.length, total: omegas.length, rao: point });
      } catch (e) {
        this.job = null;
        this.fail(id, message(e));
        return;
      }
      if (points.length < omegas.length) {
        // Yield to the message loop between cases (a cancel can arrive).
        job.timer = this.env.setTimer(step, 0);
        return;
      }
      this.job = null;
      this.env.post({ type: 'analysis-result', id, result: { kind: 'rao', rao: { headingDeg, points, csvHeader: raoCsvHeader() } } });
    };
    job.timer = this.env.setTimer(step, 0);
  }
}
