/**
 * The worker's logic as a plain class, with the clock, the timer and postMessage injected, so
 * Node tests drive it exactly as the Web Worker does (src/worker/worker.ts is the few lines that
 * touch `self`).
 *
 * Pacing: while playing, the simulated playhead is anchor + (now - wallAnchor) * speed; each tick
 * integrates to a little ahead of it (`lead`) within a time budget and posts the new output rows.
 * Rows come from Simulation.advance, i.e. from the dense output on the fixed output grid, so what
 * is drawn and plotted does not depend on the frame rate or the tick rate. If the integration
 * cannot keep up, the playhead is re-anchored (the run slows down instead of piling up debt).
 */
import type { ForceModel, ModelWarning } from '../physics/forceModel.ts';
import { MooringSystem } from '../physics/mooring/system.ts';
import { prepareScenario, runCsv, type Prepared, type PrepareResult } from '../physics/run.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';
import { EXPORT_MAX_BYTES, STEPS_PER_CLOCK_CHECK, checkScenarioValue, estimateOutput, sizeText } from '../physics/scenario/limits.ts';
import { findParam } from '../physics/scenario/sections.ts';
import { SteadyLoad } from '../physics/steadyLoad.ts';
import { Sea } from '../physics/waves/sea.ts';
import { AnalysisRunner } from './analysis.ts';
import {
  assertNever, type FromWorker, type HydroUploadFile, type MooringData, type RunInfo, type SeaData, type ToWorker,
} from './protocol.ts';

export interface HostEnv {
  post(msg: FromWorker, transfer?: Transferable[]): void;
  /** Milliseconds, monotonic. */
  now(): number;
  setTimer(cb: () => void, ms: number): unknown;
  clearTimer(handle: unknown): void;
}

/** Milliseconds between ticks while playing. */
export const TICK_MS = 15;
/** Integration time budget per tick (ms), so 'pause' and 'speed' are handled promptly. */
export const TICK_BUDGET_MS = 10;
/** How far ahead of the playhead the worker integrates, in wall-clock seconds of playback. */
export const LEAD_WALL_S = 0.12;

interface Run {
  readonly epoch: number;
  readonly prepared: Prepared;
  /** Scenario JSON of the run, live changes included. */
  scenario: Record<string, unknown>;
  playing: boolean;
  speed: number;
  anchorSim: number;
  anchorWall: number;
  failed: boolean;
  eventsSent: number;
  warningsSent: number;
}

export class SimHost {
  private run: Run | null = null;
  private timer: unknown = null;
  private batch = new Float64Array(0);
  private batchCount = 0;
  /** Analyses (the page sends them to a worker instance of their own). */
  private readonly analysis: AnalysisRunner;

  /** The uploaded hydrodynamic database, used by every load, export and analysis; null: none. */
  private hydro: HydroDatabase | null = null;
  private queue: ToWorker[] | null = null;

  constructor(private readonly env: HostEnv) {
    this.analysis = new AnalysisRunner(env, () => this.hydro);
  }

  /**
   * Reads and fits the uploaded database (the readers and their parsers are imported only now).
   * On any refusal the previous database stays, and so does the running simulation.
   */
  private loadHydro(id: number, files: readonly HydroUploadFile[] | null): void {
    if (files === null) {
      this.hydro = null;
      this.env.post({ type: 'hydro-loaded', id, summary: null, curves: [] });
      return;
    }
    const work = async () => {
      const { readHydroDatabase } = await import('../physics/hydro/readers/index.ts');
      const { fitRadiation, fitSummary } = await import('../physics/hydro/radiationFit.ts');
      const { summarizeDatabase, hydroFitCurves } = await import('../physics/hydro/summary.ts');
      // jsfive reports attributes it does not decode (NetCDF4's REFERENCE_LIST, unused) on console.warn.
      const warn = console.warn;
      console.warn = (...a: unknown[]) => { if (!/^Attribute .* type not implemented/.test(String(a[0]))) warn(...a); };
      let db;
      try {
        db = await readHydroDatabase(files.map((f) => ({ name: f.name, bytes: new Uint8Array(f.bytes) })));
      } finally {
        console.warn = warn;
      }
      const fit = fitRadiation(db);
      return { db, summary: summarizeDatabase(db, fitSummary(fit)), curves: hydroFitCurves(db, fit) };
    };
    this.queue ??= [];
    const release = () => {
      const waiting = this.queue ?? [];
      this.queue = null;
      for (const m of waiting) this.handle(m);
    };
    work().then(({ db, summary, curves }) => {
      this.hydro = db;
      this.env.post({ type: 'hydro-loaded', id, summary, curves });
      release();
    }, (e: unknown) => {
      this.env.post({ type: 'hydro-error', id, message: e instanceof Error ? e.message : String(e) });
      release();
    });
  }

  /** Entry point for every message from the page. Never throws. */
  handle(msg: ToWorker): void {
    // While a database is being read, later messages wait for it (a load after an upload must use it).
    if (this.queue && msg.type !== 'hydro') { this.queue.push(msg); return; }
    try {
      this.dispatch(msg);
    } catch (e) {
      this.stopTimer();
      if (this.run) this.run.playing = false;
      this.env.post({ type: 'error', epoch: this.run?.epoch ?? -1, message: e instanceof Error ? `${e.name}: ${e.message}` : String(e) });
    }
  }

  private dispatch(msg: ToWorker): void {
    switch (msg.type) {
      case 'hydro': this.loadHydro(msg.id, msg.files); return;
      case 'load': this.load(msg.epoch, msg.scenario); return;
      case 'play': {
        const r = this.current(msg.epoch);
        if (!r || r.failed) return;
        r.speed = clampSpeed(msg.speed);
        r.anchorSim = Math.max(msg.from, r.prepared.built.simulation.t0);
        r.anchorWall = this.env.now();
        r.playing = true;
        this.schedule(0);
        return;
      }
      case 'pause': {
        const r = this.current(msg.epoch);
        if (r) r.playing = false;
        this.stopTimer();
        return;
      }
      case 'speed': {
        const r = this.current(msg.epoch);
        if (!r) return;
        r.speed = clampSpeed(msg.speed);
        r.anchorSim = msg.from;
        r.anchorWall = this.env.now();
        return;
      }
      case 'live': this.live(msg.epoch, msg.scenario); return;
      case 'export': this.exportCsv(msg.id, msg.scenario, msg.duration, msg.command); return;
      case 'analyse-decay':
      case 'analyse-rao':
      case 'cancel-analysis':
        this.analysis.handle(msg);
        return;
      default: assertNever(msg);
    }
  }

  /**
   * Runs the scenario as the CLI does and replies with the CSV text, or with the reason it did
   * not: invalid, an estimated size beyond EXPORT_MAX_BYTES (named before anything runs), or an
   * exception (the reply always comes, with an empty text).
   */
  private exportCsv(id: number, scenario: unknown, duration: number, command: string): void {
    const reply = (text: string, failure: string | null) => this.env.post({ type: 'csv', id, text, failure });
    try {
      const prepared = checkedPrepare(scenario, this.hydro);
      if (!prepared.ok) { reply('', prepared.issues.map((i) => `${i.path}: ${i.message}`).join('; ')); return; }
      const sim = prepared.value.built.simulation;
      const size = estimateOutput(duration, sim.outputInterval, sim.channels.length);
      if (size.bytes > EXPORT_MAX_BYTES) {
        reply('', `the CSV to ${duration} s would be about ${sizeText(size.bytes)} (${size.rows} rows of ${sim.channels.length} columns), beyond the page's ${sizeText(EXPORT_MAX_BYTES)} export limit: use the CLI (npm run ${command}), a larger simulation.output_interval_s or a shorter run`);
        return;
      }
      const parts: string[] = [];
      const r = runCsv(prepared.value, command, (c) => { parts.push(c); }, { duration, maxBytes: EXPORT_MAX_BYTES });
      reply(parts.join(''), r.failure ?? (r.stopped ? `${r.stopped}: the file is not complete` : null));
    } catch (e) {
      reply('', `the export failed: ${e instanceof Error ? `${e.name}: ${e.message}` : String(e)}`);
    }
  }

  private current(epoch: number): Run | null {
    return this.run && this.run.epoch === epoch ? this.run : null;
  }

  private load(epoch: number, scenario: unknown): void {
    this.stopTimer();
    this.run = null;
    const prepared = checkedPrepare(scenario, this.hydro);
    if (!prepared.ok) {
      this.env.post({ type: 'invalid', epoch, issues: prepared.issues });
      return;
    }
    const { built } = prepared.value;
    const sim = built.simulation;
    const run: Run = {
      epoch, prepared: prepared.value, scenario: prepared.value.scenarioJson,
      playing: false, speed: 1, anchorSim: sim.t0, anchorWall: this.env.now(), failed: false,
      eventsSent: 0, warningsSent: 0,
    };
    this.run = run;
    const p = built.particulars;
    const info: RunInfo = {
      channels: [...sim.channels], outputInterval: sim.outputInterval, t0: sim.t0,
      particulars: { length: p.length, breadth: p.breadth, depth: p.depth, draft: p.draft, mass: p.mass, KG: p.KG, GM_T: p.GM_T, GM_L: p.GM_L },
      derived: { ...built.derived }, warnings: [...sim.warnings], scenario: prepared.value.scenarioJson,
      sea: seaDataOf(sim.model.forceModels), mooring: mooringDataOf(sim.model.forceModels),
    };
    run.warningsSent = sim.warnings.length;
    this.env.post({ type: 'loaded', epoch, info });
    // The initial row (t0), so the page can draw the initial state at once.
    this.advance(run, sim.t0, Infinity);
  }

  /** Applies the 'live' fields of a complete scenario to the running simulation. */
  private live(epoch: number, scenario: unknown): void {
    const r = this.current(epoch);
    if (!r) return;
    const fresh = checkedPrepare(scenario, this.hydro);
    if (!fresh.ok) { this.env.post({ type: 'live-rejected', epoch, issues: fresh.issues }); return; }
    const before = flatten(r.scenario), after = flatten(fresh.value.scenarioJson);
    const applied: string[] = [], needsReset: string[] = [];
    const running = r.prepared.built.simulation, next = fresh.value.built.simulation;
    let changed = false;
    for (const path of new Set([...Object.keys(before), ...Object.keys(after)])) {
      if (JSON.stringify(before[path]) === JSON.stringify(after[path])) continue;
      const spec = findParam(path);
      if (!spec || spec.applies !== 'live') { needsReset.push(path); continue; }
      const applier = LIVE_APPLIERS.find((a) => path.startsWith(a.prefix));
      if (!applier || !applier.apply(running.model, next.model)) { needsReset.push(path); continue; }
      applied.push(path);
      changed = true;
    }
    if (changed) {
      // Keep the applied live values in the run's scenario (a stop reloads it).
      for (const path of applied) setFlat(r.scenario, path, after[path]);
      if (!r.failed) {
        const restart = running.integrator.restart();
        if (!restart.ok) this.fail(r, restart.failure.t, restart.failure.message);
      }
    }
    this.env.post({ type: 'live-applied', epoch, applied, needsReset });
  }

  private schedule(ms: number): void {
    if (this.timer !== null) return;
    this.timer = this.env.setTimer(this.onTimer, ms);
  }

  /** The timer callback, bound once (not a closure per tick). */
  private readonly onTimer = (): void => { this.timer = null; this.tick(); };

  private stopTimer(): void {
    if (this.timer !== null) { this.env.clearTimer(this.timer); this.timer = null; }
  }

  /** One playback tick (also callable directly by tests). */
  tick(): void {
    const r = this.run;
    if (!r || !r.playing || r.failed) return;
    try {
      const start = this.env.now();
      const sim = r.prepared.built.simulation;
      const playhead = r.anchorSim + ((start - r.anchorWall) / 1000) * r.speed;
      const lead = Math.max(3 * sim.outputInterval, LEAD_WALL_S * r.speed);
      const target = playhead + lead;
      const reached = this.advance(r, target, start + TICK_BUDGET_MS);
      let lagging = false;
      if (reached < playhead) {
        // Behind: re-anchor so that the debt does not grow (the run slows down).
        lagging = true;
        r.anchorSim = reached;
        r.anchorWall = this.env.now();
      }
      if (lagging) this.env.post({ type: 'rows', epoch: r.epoch, data: new Float64Array(0), columns: sim.channels.length, count: 0, simTime: Math.max(sim.lastRowTime, sim.t0), lagging });
    } catch (e) {
      r.playing = false;
      this.env.post({ type: 'error', epoch: r.epoch, message: e instanceof Error ? `${e.name}: ${e.message}` : String(e) });
      return;
    }
    if (r.playing && !r.failed) this.schedule(TICK_MS);
  }

  /**
   * Integrates toward tEnd until the wall-clock deadline; posts the rows; returns the time reached.
   * Its fixed cost is what a frame pays when no row is due (most frames at 1x), so it allocates
   * nothing then: the row sink is bound once and rows go straight into the batch buffer.
   */
  private advance(r: Run, tEnd: number, deadline: number): number {
    const sim = r.prepared.built.simulation;
    this.batchCount = 0;
    // Rows, not the integrator's time, say how far the run has got (the integrator may be a
    // step ahead: its steps never depend on tEnd, so the rows match the CLI's).
    let ok = sim.failure === null;
    // A few steps at a time, looking at the clock in between: however long an output interval
    // or however small the steps, a tick ends by its deadline (Pause, Stop and a new scenario
    // are handled between ticks).
    while (ok && !sim.reached(tEnd)) {
      ok = sim.advance(tEnd, this.onRow, STEPS_PER_CLOCK_CHECK);
      if (this.env.now() >= deadline) break;
    }
    if (this.batchCount > 0) this.flush(r, false);
    this.reportEvents(r);
    if (!ok && sim.failure) this.fail(r, sim.failure.t, sim.failure.message);
    return Math.max(sim.lastRowTime, sim.t0);
  }

  /** The row sink given to Simulation.advance (bound once): appends a copy of the row to the batch. */
  private readonly onRow = (row: Float64Array): void => {
    const cols = row.length, at = this.batchCount * cols;
    if (at + cols > this.batch.length) {
      const grown = new Float64Array(Math.max(64 * cols, this.batch.length * 2));
      grown.set(this.batch.subarray(0, at));
      this.batch = grown;
    }
    const batch = this.batch;
    for (let i = 0; i < cols; i++) batch[at + i] = row[i];
    this.batchCount++;
  };

  private flush(r: Run, lagging: boolean): void {
    if (this.batchCount === 0) return;
    const sim = r.prepared.built.simulation;
    const cols = sim.channels.length;
    // A copy of the used part, transferred (the batch buffer itself is reused).
    const data = this.batch.slice(0, this.batchCount * cols);
    this.env.post({ type: 'rows', epoch: r.epoch, data, columns: cols, count: this.batchCount, simTime: Math.max(sim.lastRowTime, sim.t0), lagging }, [data.buffer]);
    this.batchCount = 0;
  }

  private reportEvents(r: Run): void {
    const sim = r.prepared.built.simulation;
    if (sim.events.length === r.eventsSent && sim.warnings.length === r.warningsSent) return;
    const events = sim.events.slice(r.eventsSent), warnings: ModelWarning[] = sim.warnings.slice(r.warningsSent);
    r.eventsSent = sim.events.length;
    r.warningsSent = sim.warnings.length;
    this.env.post({ type: 'events', epoch: r.epoch, events, warnings });
  }

  private fail(r: Run, t: number, message: string): void {
    if (r.failed) return;
    r.failed = true;
    r.playing = false;
    this.stopTimer();
    this.env.post({ type: 'failed', epoch: r.epoch, t, message });
  }
}

/** prepareScenario behind the structural limits (depth, arrays, strings) a message may break. */
function checkedPrepare(scenario: unknown, hydro: HydroDatabase | null): PrepareResult {
  const structure = checkScenarioValue(scenario);
  if (structure) return { ok: false, issues: [structure] };
  return prepareScenario(scenario, { hydro });
}

function clampSpeed(s: number): number {
  return Number.isFinite(s) ? Math.min(Math.max(s, 0.01), 10000) : 1;
}

function seaDataOf(models: readonly ForceModel[]): SeaData | null {
  for (const m of models) {
    const sea = (m as { sea?: unknown }).sea;
    if (m.id === 'wave' && sea instanceof Sea) {
      return {
        kind: sea.kind, amplitude: Float64Array.from(sea.amplitude), omega: Float64Array.from(sea.omega),
        direction: Float64Array.from(sea.direction), phase: Float64Array.from(sea.phase), depth: sea.depth, g: sea.g,
        rampDuration: sea.rampDuration, characteristics: { ...sea.characteristics }, derived: { ...sea.derived },
      };
    }
  }
  return null;
}

function mooringDataOf(models: readonly ForceModel[]): MooringData | null {
  for (const m of models) {
    if (!(m instanceof MooringSystem)) continue;
    const lines = [];
    for (let k = 0; k < m.lineCount; k++) {
      const d = m.lineDef(k);
      lines.push({
        name: m.lineName(k), anchorNed: [d.anchorNed[0], d.anchorNed[1], d.anchorNed[2]] as const,
        fairleadBody: [d.fairleadBody[0], d.fairleadBody[1], d.fairleadBody[2]] as const,
        length: d.length, submergedWeight: d.submergedWeight, ea: d.ea, mbl: d.mbl, friction: d.friction ?? 0,
      });
    }
    return { id: m.id, lines, warningFraction: m.warningFraction, allowParting: m.allowParting };
  }
  return null;
}

type VesselModelLike = Prepared['built']['simulation']['model'];

/**
 * How each 'live' field reaches a running simulation. A live field without an applier is
 * reported back as needing a reset (so the page can say so) instead of being ignored.
 */
const LIVE_APPLIERS: readonly { prefix: string; apply(running: VesselModelLike, next: VesselModelLike): boolean }[] = [
  {
    prefix: 'damping.',
    apply(running, next) {
      running.D_L.set(next.D_L);
      running.D_Q.set(next.D_Q);
      return true;
    },
  },
  {
    prefix: 'environment.steady_',
    apply(running, next) {
      const from = next.forceModels.find((m): m is SteadyLoad => m instanceof SteadyLoad);
      const to = running.forceModels.find((m): m is SteadyLoad => m instanceof SteadyLoad);
      if (!to) return false;
      to.forceNorth = from?.forceNorth ?? 0;
      to.forceEast = from?.forceEast ?? 0;
      to.yawMoment = from?.yawMoment ?? 0;
      return true;
    },
  },
  {
    prefix: 'mooring.warning_fraction',
    apply(running, next) {
      const to = running.forceModels.find((m): m is MooringSystem => m instanceof MooringSystem);
      const from = next.forceModels.find((m): m is MooringSystem => m instanceof MooringSystem);
      if (!to || !from) return false;
      to.warningFraction = from.warningFraction;
      return true;
    },
  },
];

/** Flat dotted-path view of a nested scenario object (leaves only; arrays are leaves). */
export function flatten(obj: Record<string, unknown>, prefix = '', out: Record<string, unknown> = {}): Record<string, unknown> {
  for (const [k, v] of Object.entries(obj)) {
    const path = prefix ? `${prefix}.${k}` : k;
    if (typeof v === 'object' && v !== null && !Array.isArray(v)) flatten(v as Record<string, unknown>, path, out);
    else out[path] = v;
  }
  return out;
}

function setFlat(obj: Record<string, unknown>, path: string, value: unknown): void {
  const parts = path.split('.');
  let node = obj;
  for (let i = 0; i < parts.length - 1; i++) {
    if (typeof node[parts[i]] !== 'object' || node[parts[i]] === null) node[parts[i]] = {};
    node = node[parts[i]] as Record<string, unknown>;
  }
  node[parts[parts.length - 1]] = value;
}
