/**
 * The worker side of the page's twin (src/view/twin.ts): parse a measured record's text, compare a
 * scenario with its record, and calibrate, in an analysis worker of its own so playback goes on.
 * A calibration is the core's generator (twin/calibrate.ts) stepped one run per timer callback, so a
 * 'cancel-analysis' (or a newer request) is seen between runs and progress is posted after each;
 * the runs are those of the CLI, in the same order: the same fitted bits.
 * With `pool` offered, when its first evaluated point took POOL_MIN_RUN_MS or more, the worker asks the page for its pool of twin workers ('twin-pool'), gets a MessagePort to
 * each ('twin-ports') and sends them each batch's points side by side (twinPorts.ts), running none
 * itself; a pool worker answers on its port ('twin-serve', serve()). A run is a function of the
 * scenario and the point only, so the fit is the same bits either way.
 */
import { MAX_RECORD_FILE_BYTES, checkScenarioValue } from '../physics/scenario/limits.ts';
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';
import { parseRecordText } from '../physics/twin/record.ts';
import { guessMap } from '../physics/twin/channels.ts';
import { compareScenario, prepareTwin, type Comparison, type TwinSetup } from '../physics/twin/twin.ts';
import { calibratedScenario, calibrationProgress, calibrationSteps, evaluatePoint, evaluationWorkers, metricsTable, parseFitSpec, POOL_MIN_RUN_MS, type EvaluationBatch, type EvaluationContext, type FitSpec } from '../physics/twin/calibrate.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';
import type { HostEnv } from './host.ts';
import type { TwinComparisonData, TwinEvaluateMessage, TwinPort, TwinSeriesData, ToWorker } from './protocol.ts';
import { PortPool } from './twinPorts.ts';

export type TwinRequest = Extract<ToWorker, { type: 'twin-parse' | 'twin-compare' | 'twin-calibrate' | 'cancel-analysis' | 'twin-ports' | 'twin-serve' }>;

interface Job {
  readonly id: number;
  cancelled: boolean;
  timer: unknown;
  /** A calibration waiting for the page's pool ports (null: not waiting). */
  awaitingPorts: ((ports: readonly TwinPort[]) => void) | null;
  /** Its pool, once it has one (closed when the job ends). */
  pool: PortPool | null;
}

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
  /** A pool worker's prepared twin: the calibration it is for and its setup. */
  private evaluator: { readonly id: number; readonly context: EvaluationContext; readonly setup: TwinSetup } | null = null;

  constructor(private readonly env: HostEnv, private readonly hydro: () => HydroDatabase | null = () => null) {}

  handle(msg: TwinRequest): void {
    if (msg.type === 'cancel-analysis') {
      if (this.job && this.job.id === msg.id) this.cancel(true);
      return;
    }
    if (msg.type === 'twin-ports') { this.ports(msg); return; }
    if (msg.type === 'twin-serve') { this.serve(msg.port); return; }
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
    job.pool?.close();
    this.job = null;
    if (report) this.env.post({ type: 'analysis-error', id: job.id, message: 'cancelled', cancelled: true, issues: [] });
  }

  private fail(id: number, message: string, issues: readonly ValidationIssue[] = []): void {
    this.env.post({ type: 'analysis-error', id, message, cancelled: false, issues: [...issues] });
  }

  /** The pool's ports a calibration asked for (a foreign or late answer: its ports are closed). */
  private ports(msg: Extract<ToWorker, { type: 'twin-ports' }>): void {
    const job = this.job;
    const ports = Array.isArray(msg.ports) ? msg.ports : [];
    if (!job || job.id !== msg.id || !job.awaitingPorts) { for (const p of ports) p?.close?.(); return; }
    const take = job.awaitingPorts;
    job.awaitingPorts = null;
    take(ports);
  }

  /** A pool worker: answers each 'twin-evaluate' on the port with its 'twin-residual'. */
  private serve(port: TwinPort): void {
    if (!port || typeof port.postMessage !== 'function') return;
    port.onmessage = (ev) => this.evaluate(ev.data as TwinEvaluateMessage, port);
  }

  /** A pool worker's run: prepares the twin once per calibration (its first point brings the context), then runs the point. */
  private evaluate(msg: TwinEvaluateMessage, port: TwinPort): void {
    if (typeof msg !== 'object' || msg === null || msg.type !== 'twin-evaluate') return;
    const answer = (residual: Float64Array | null, error: string | null) =>
      port.postMessage({ type: 'twin-residual', id: msg.id, index: msg.index, residual, error }, residual ? [residual.buffer as ArrayBuffer] : []);
    try {
      if (msg.context) {
        const structure = checkScenarioValue(msg.context.scenario);
        if (structure) { answer(null, issuesText([structure])); return; }
        // The calibrating worker's database (an uploaded or solved one), not this pool worker's own
        // (none: it was started for the pool), which ran the pool's points on the built-in barge.
        const p = prepareTwin(msg.context.scenario, { hydro: msg.hydro ?? null });
        if (!p.ok) { answer(null, issuesText(p.issues)); return; }
        this.evaluator = { id: msg.id, context: msg.context, setup: p.value };
      }
      const ev = this.evaluator;
      if (!ev || ev.id !== msg.id) { answer(null, `no calibration ${msg.id} prepared in this worker (its first point brings the context)`); return; }
      if (!(msg.x instanceof Float64Array) || msg.x.length !== ev.context.paths.length) { answer(null, `a point of ${ev.context.paths.length} values is evaluated`); return; }
      answer(evaluatePoint(ev.setup, ev.context, msg.x), null);
    } catch (e) {
      answer(null, e instanceof Error ? `${e.name}: ${e.message}` : String(e));
    }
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
    // The database as the calibration starts: every run of it (here and in the pool) uses this one,
    // whatever is uploaded meanwhile.
    const hydro = this.hydro();
    const steps = calibrationSteps(msg.scenario, fits, { hydro, ...(max !== undefined ? { maxIterations: max } : {}) });
    const job: Job = { id, cancelled: false, timer: null, awaitingPorts: null, pool: null };
    this.job = job;
    const offered = typeof msg.pool === 'number' && Number.isInteger(msg.pool) && msg.pool >= 2 ? Math.min(msg.pool, 16) : 0;
    // The page's pool when it offers one and a run is long enough to pay for it: the worker times
    // its first evaluated point (after the first run, which also compiles the code).
    let wantPool = false, decided = false;
    let setup: TwinSetup | null = null, setupFor: EvaluationContext | null = null;
    let batch: EvaluationBatch | null = null;
    let replies: (Float64Array | null)[] = [];
    let runs = 0;
    const end = () => { job.pool?.close(); if (this.job === job) this.job = null; };
    this.env.post({ type: 'analysis-progress', id, fraction: 0, done: 0, total: 0 });
    const tick = () => {
      job.timer = null;
      if (job.cancelled || this.job !== job) return;
      try {
        if (batch && replies.length < batch.points.length && wantPool && !job.pool) {
          // Ask the page for its pool once; go on when the ports come (a cancel meanwhile ends the job).
          const b = batch;
          job.awaitingPorts = (ports) => {
            const good = ports.filter((p) => p && typeof p.postMessage === 'function');
            if (good.length === 0) wantPool = false;
            else job.pool = new PortPool(good, id, hydro);
            job.timer = this.env.setTimer(tick, 0);
          };
          this.env.post({ type: 'twin-pool', id, size: evaluationWorkers(b.context, offered) });
          return;
        }
        if (batch && replies.length < batch.points.length && job.pool) {
          // The pool runs the batch's points side by side (those not run here): progress after each run, then the next step.
          const b = batch, done = replies;
          job.pool.run(b.context, b.points.slice(done.length), () => {
            runs++;
            this.env.post({
              type: 'analysis-progress', id, fraction: calibrationProgress(runs, b.context.paths.length), done: runs, total: 0,
              twin: { iteration: b.iteration, cost: b.cost, runs, purpose: b.purpose },
            });
          }, (residuals) => {
            if (job.cancelled || this.job !== job) return;
            replies = [...done, ...residuals];
            job.timer = this.env.setTimer(tick, 0);
          }, (message) => {
            if (job.cancelled || this.job !== job) return;
            end();
            this.fail(id, message);
          });
          return;
        }
        if (batch && replies.length < batch.points.length) {
          // One run per callback: a cancel can arrive between runs.
          if (!setup || setupFor !== batch.context) {
            // A twin per context (a wave record's slow-state runs have theirs, the fit's points
            // theirs); or a pool was wanted but no port came: the worker's own runs after all.
            const p = prepareTwin(batch.context.scenario, { hydro });
            if (!p.ok) { end(); this.fail(id, issuesText(p.issues), p.issues); return; }
            setup = p.value;
            setupFor = batch.context;
          }
          const t0 = this.env.now();
          replies.push(evaluatePoint(setup, batch.context, batch.points[replies.length]));
          if (!decided) { decided = true; wantPool = offered >= 2 && this.env.now() - t0 >= POOL_MIN_RUN_MS; }
          runs++;
          this.env.post({
            type: 'analysis-progress', id, fraction: calibrationProgress(runs, batch.context.paths.length), done: runs, total: 0,
            twin: { iteration: batch.iteration, cost: batch.cost, runs, purpose: batch.purpose },
          });
        } else {
          const next = steps.next(replies);
          if (next.done) {
            const poolRuns = job.pool ? job.pool.runsByWorker : [];
            end();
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
                  warnings: [...v.warnings], series: seriesOf(v.before, v.after), scenario: v.scenario, poolRuns,
                },
              },
            });
            return;
          }
          batch = next.value;
          replies = [];
        }
      } catch (e) {
        end();
        this.fail(id, e instanceof Error ? `${e.name}: ${e.message}` : String(e));
        return;
      }
      job.timer = this.env.setTimer(tick, 0);
    };
    job.timer = this.env.setTimer(tick, 0);
  }
}
