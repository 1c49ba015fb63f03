/**
 * The calibrating worker's side of the page's pool of twin workers: the points of one batch (a
 * Jacobian's p points, a step's trial point and the p columns at it, a wave record's slow-state
 * runs) sent over MessagePorts straight to the pool workers (no hop
 * through the page's main thread), one point to each free worker, the next to the first that
 * answers, gathered in the order of the points, as the CLI's thread pool does (src/cli/twinPool.ts).
 * A worker gets the calibration's context with its first point of it (it prepares the twin once
 * per context: a wave record's slow-state runs have one, the fit's points another). A run
 * depends on the scenario and the point only: the residuals are the bits one worker would make.
 */
import type { HydroDatabase } from '../physics/hydro/database.ts';
import type { EvaluationContext } from '../physics/twin/calibrate.ts';
import type { TwinPort, TwinResidualMessage } from './protocol.ts';

interface Member {
  readonly port: TwinPort;
  /** The context it has prepared its twin for (null: none yet). */
  prepared: EvaluationContext | null;
  /** The point it runs (-1: idle). */
  busy: number;
  runs: number;
}

interface Pending {
  readonly context: EvaluationContext;
  readonly points: readonly Float64Array[];
  readonly out: (Float64Array | null)[];
  next: number;
  done: number;
  readonly onRun: () => void;
  readonly onDone: (residuals: (Float64Array | null)[]) => void;
  readonly onError: (message: string) => void;
}

function isResidual(m: unknown): m is TwinResidualMessage {
  const r = m as Partial<TwinResidualMessage> | null;
  return typeof r === 'object' && r !== null && r.type === 'twin-residual' && typeof r.index === 'number'
    && (r.residual === null || r.residual instanceof Float64Array) && (r.error === null || typeof r.error === 'string');
}

export class PortPool {
  private readonly members: Member[];
  private pending: Pending | null = null;

  /** `hydro`: the calibration's database, sent with each worker's first point of a context (null: the scenario's own). */
  constructor(ports: readonly TwinPort[], private readonly id: number, private readonly hydro: HydroDatabase | null = null) {
    this.members = ports.map((port) => ({ port, prepared: null, busy: -1, runs: 0 }));
    for (const m of this.members) m.port.onmessage = (ev) => this.onReply(m, ev.data);
  }

  get size(): number { return this.members.length; }

  /** Runs each worker did. */
  get runsByWorker(): number[] { return this.members.map((m) => m.runs); }

  /** Evaluates the points of a batch of this context: onRun after each residual, then onDone with all of them in order, or onError once. */
  run(context: EvaluationContext, points: readonly Float64Array[], onRun: () => void, onDone: (residuals: (Float64Array | null)[]) => void, onError: (message: string) => void): void {
    this.pending = { context, points, out: new Array<Float64Array | null>(points.length).fill(null), next: 0, done: 0, onRun, onDone, onError };
    if (points.length === 0) { this.finish(); return; }
    this.dispatch();
  }

  /** Drops the batch in progress (late answers are ignored) and closes the ports. */
  close(): void {
    this.pending = null;
    for (const m of this.members) { m.port.onmessage = null; m.port.close(); }
  }

  private dispatch(): void {
    const p = this.pending;
    if (!p) return;
    for (const m of this.members) {
      if (p.next >= p.points.length) return;
      if (m.busy >= 0) continue;
      const index = p.next++;
      m.busy = index;
      const first = m.prepared !== p.context;
      m.prepared = p.context;
      m.port.postMessage({ type: 'twin-evaluate', id: this.id, index, context: first ? p.context : null, hydro: first ? this.hydro : null, x: p.points[index] });
    }
  }

  private onReply(m: Member, msg: unknown): void {
    const p = this.pending;
    if (!p || !isResidual(msg) || msg.id !== this.id || msg.index !== m.busy) return;
    m.busy = -1;
    if (msg.error !== null) { this.pending = null; p.onError(`a twin pool worker could not run point ${msg.index}: ${msg.error}`); return; }
    p.out[msg.index] = msg.residual;
    p.done++;
    m.runs++;
    p.onRun();
    if (p.done === p.points.length) this.finish();
    else this.dispatch();
  }

  private finish(): void {
    const p = this.pending!;
    this.pending = null;
    p.onDone(p.out);
  }
}
