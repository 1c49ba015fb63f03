/**
 * The worker side of the analysis view: a free decay (runDecayAnalysis, one synchronous piece
 * that reports fractions) or an RAO sweep run case by case (runRaoCase), each case in its own
 * timer callback so that a 'cancel-analysis' (or a newer request) is seen between cases.
 * Everything the page needs is sent as plain data (protocol.ts); the analysis code (and mathjs)
 * stays in the worker bundle.
 */
import { checkScenarioValue } from '../physics/scenario/limits.ts';
import { amplitudePhase, raoCsvHeader, raoCsvRow, runDecayAnalysis, runRaoCase } from '../physics/analysis/index.ts';
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';
import type { HostEnv } from './host.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';
import { assertNever, type DecayAnalysisData, type RaoPoint, type ToWorker } from './protocol.ts';

export type AnalysisRequest = Extract<ToWorker, { type: 'analyse-decay' | 'analyse-rao' | 'cancel-analysis' }>;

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
      case 'analyse-rao': {
        this.cancel(false);
        const structure = checkScenarioValue(msg.scenario);
        if (structure) { this.fail(msg.id, issuesText([structure]), [structure]); return; }
        if (msg.type === 'analyse-decay') this.decay(msg); else this.rao(msg);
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
