/**
 * The worker side of the page's twin (src/view/twin.ts): parse a measured record's text, compare a
 * scenario with its record, and calibrate, in an analysis worker of its own so playback goes on.
 * A calibration is the core's generator (twin/calibrate.ts) stepped one run per timer callback, so a
 * 'cancel-analysis' (or a newer request) is seen between runs and progress is posted after each;
 * the runs are those of the CLI, in the same order: the same fitted bits.
 */
import { MAX_RECORD_FILE_BYTES, checkScenarioValue } from '../physics/scenario/limits.ts';
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';
import { parseRecordText } from '../physics/twin/record.ts';
import { guessMap } from '../physics/twin/channels.ts';
import { compareScenario, prepareTwin, type Comparison, type TwinSetup } from '../physics/twin/twin.ts';
import { calibratedScenario, calibrationSteps, evaluatePoint, metricsTable, parseFitSpec, type EvaluationBatch, type FitSpec } from '../physics/twin/calibrate.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';
import type { HostEnv } from './host.ts';
import type { TwinComparisonData, TwinSeriesData, ToWorker } from './protocol.ts';

export type TwinRequest = Extract<ToWorker, { type: 'twin-parse' | 'twin-compare' | 'twin-calibrate' | 'cancel-analysis' }>;

interface Job { readonly id: number; cancelled: boolean; timer: unknown }

function issuesText(issues: readonly ValidationIssue[]): string {
  return issues.map((i) => (i.path && i.path !== '(scenario)' && !i.message.startsWith(i.path) ? `${i.path}: ${i.message}` : i.message)).join('; ');
}

function seriesOf(c: Comparison, after: Comparison | null): TwinSeriesData[] {
  return c.series.map((s) => ({
    channel: s.channel, unit: s.unit, t: s.t, measured: s.measured, before: s.simulated,
    after: after ? after.series.find((x) => x.channel === s.channel)?.simulated ?? null : null,
  }));
}

function comparisonData(setup: TwinSetup, c: Comparison): TwinComparisonData {
  return {
    kind: c.kind, window_s: c.window_s, run_start_s: c.run_start_s, time_offset_s: c.time_offset_s, offset_source: c.offset_source,
    align_channel: c.align_channel, metrics: metricsTable(c), cost: c.cost,
    decay: c.decay ? { channel: c.decay.channel, unit: c.decay.unit, measured: c.decay.measured, simulated: c.decay.simulated, b_linear_measured: c.decay.b_linear_measured, b_quadratic_measured: c.decay.b_quadratic_measured } : null,
    series: seriesOf(c, null), failure: c.failure, warnings: [...c.warnings], initialFromRecord: { ...c.initial_from_record },
    scenario: calibratedScenario(setup, [], [], c.time_offset_s),
  };
}

export class TwinRunner {
  private job: Job | null = null;

  constructor(private readonly env: HostEnv, private readonly hydro: () => HydroDatabase | null = () => null) {}

  handle(msg: TwinRequest): void {
    if (msg.type === 'cancel-analysis') {
      if (this.job && this.job.id === msg.id) this.cancel(true);
      return;
    }
    this.cancel(false);
    try {
      if (msg.type === 'twin-parse') { this.parse(msg); return; }
      const structure = checkScenarioValue(msg.scenario);
      if (structure) { this.fail(msg.id, issuesText([structure]), [structure]); return; }
      if (msg.type === 'twin-compare') this.compare(msg);
      else this.calibrate(msg);
    } catch (e) {
      this.fail(msg.id, e instanceof Error ? `${e.name}: ${e.message}` : String(e));
    }
  }

  private cancel(report: boolean): void {
    const job = this.job;
    if (!job) return;
    job.cancelled = true;
    if (job.timer !== null) this.env.clearTimer(job.timer);
    this.job = null;
    if (report) this.env.post({ type: 'analysis-error', id: job.id, message: 'cancelled', cancelled: true, issues: [] });
  }

  private fail(id: number, message: string, issues: readonly ValidationIssue[] = []): void {
    this.env.post({ type: 'analysis-error', id, message, cancelled: false, issues: [...issues] });
  }

  private parse(msg: Extract<ToWorker, { type: 'twin-parse' }>): void {
    if (typeof msg.text !== 'string' || msg.text.length > MAX_RECORD_FILE_BYTES) {
      this.fail(msg.id, `${String(msg.name).slice(0, 80)}: a record text of at most ${MAX_RECORD_FILE_BYTES} characters is read`);
      return;
    }
    const r = parseRecordText(msg.text, String(msg.name).slice(0, 200));
    if (!r.ok) { this.fail(msg.id, r.message); return; }
    const v = r.value;
    const g = guessMap(v.columns, v.format);
    const data = v.data.map((d) => Float64Array.from(d));
    this.env.post({
      type: 'analysis-result', id: msg.id,
      result: {
        kind: 'twin-record',
        record: {
          file: v.file, format: v.format, delimiter: v.delimiter, columns: v.columns.map((c) => ({ ...c })), data, rows: data[0]?.length ?? 0,
          badCells: v.badCells, badCellsByColumn: [...v.badCellsByColumn], commentLines: v.commentLines, guessed: g.map, notes: g.notes,
        },
      },
    }, data.map((d) => d.buffer as ArrayBuffer));
  }

  private compare(msg: Extract<ToWorker, { type: 'twin-compare' }>): void {
    this.env.post({ type: 'analysis-progress', id: msg.id, fraction: 0, done: 0, total: 1 });
    const r = compareScenario(msg.scenario, { hydro: this.hydro() });
    if (!r.ok) { this.fail(msg.id, issuesText(r.issues), r.issues); return; }
    this.env.post({ type: 'analysis-result', id: msg.id, result: { kind: 'twin-compare', comparison: comparisonData(r.value.setup, r.value.comparison) } });
  }

  private calibrate(msg: Extract<ToWorker, { type: 'twin-calibrate' }>): void {
    const { id } = msg;
    const fits: FitSpec[] = [];
    for (const t of msg.fits ?? []) {
      const f = parseFitSpec(String(t));
      if (!f.ok) { this.fail(id, f.message); return; }
      fits.push(f.value);
    }
    const max = msg.maxIterations;
    if (max !== undefined && !(Number.isInteger(max) && max >= 1 && max <= 1000)) { this.fail(id, `max iterations must be a whole number from 1 to 1000, got ${max}`); return; }
    const steps = calibrationSteps(msg.scenario, fits, { hydro: this.hydro(), ...(max !== undefined ? { maxIterations: max } : {}) });
    const job: Job = { id, cancelled: false, timer: null };
    this.job = job;
    let setup: TwinSetup | null = null;
    let batch: EvaluationBatch | null = null;
    let replies: (Float64Array | null)[] = [];
    let runs = 0;
    this.env.post({ type: 'analysis-progress', id, fraction: 0, done: 0, total: 0 });
    const tick = () => {
      job.timer = null;
      if (job.cancelled || this.job !== job) return;
      try {
        if (batch && replies.length < batch.points.length) {
          // One run per callback: a cancel can arrive between runs.
          replies.push(evaluatePoint(setup!, batch.context, batch.points[replies.length]));
          runs++;
          const p = batch.context.paths.length;
          this.env.post({
            type: 'analysis-progress', id, fraction: Math.min(0.97, 1 - Math.exp(-runs / (6 * (p + 1)))), done: runs, total: 0,
            twin: { iteration: batch.iteration, cost: batch.cost, runs, purpose: batch.purpose },
          });
        } else {
          const next = steps.next(replies);
          if (next.done) {
            this.job = null;
            const r = next.value;
            if (!r.ok) { this.fail(id, issuesText(r.issues), r.issues); return; }
            const v = r.value;
            this.env.post({
              type: 'analysis-result', id,
              result: {
                kind: 'twin-calibrate',
                calibration: {
                  parameters: v.parameters, metrics: v.metrics, time_offset_s: v.time_offset_s, converged: v.converged, message: v.message,
                  iterations: v.iterations, runs: v.runs, cost_before: v.cost_before, cost_after: v.cost_after, window_s: v.window_s, kind: v.kind,
                  warnings: [...v.warnings], series: seriesOf(v.before, v.after), scenario: v.scenario,
                },
              },
            });
            return;
          }
          batch = next.value;
          replies = [];
          if (!setup) {
            const p = prepareTwin(batch.context.scenario, { hydro: this.hydro() });
            if (!p.ok) { this.job = null; this.fail(id, issuesText(p.issues), p.issues); return; }
            setup = p.value;
          }
        }
      } catch (e) {
        this.job = null;
        this.fail(id, e instanceof Error ? `${e.name}: ${e.message}` : String(e));
        return;
      }
      job.timer = this.env.setTimer(tick, 0);
    };
    job.timer = this.env.setTimer(tick, 0);
  }
}
