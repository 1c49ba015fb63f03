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
import { recordShapes, systemInfoOf } from './systemInfo.ts';
import type { ForceModel, ModelWarning } from '../physics/body/forceModel.ts';
import { MooringSystem } from '../physics/mooring/system.ts';
import { addChange, prepareScenario, runCsv, type Prepared, type PrepareResult } from '../physics/system/run.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';
import { EXPORT_MAX_BYTES, STEPS_PER_CLOCK_CHECK, checkScenarioValue, estimateOutput, sizeText } from '../physics/scenario/limits.ts';
import { findParam, validate } from '../physics/scenario/sections.ts';
import { isPlainObject, scenarioToJson } from '../physics/scenario/validate.ts';
import { withRunDuration } from '../physics/scenario/events.ts';
import type { Simulation } from '../physics/system/simulation.ts';
import { isWaveLayerModel, type SeaLayer } from '../physics/waves/blend.ts';
import type { Sea } from '../physics/waves/sea.ts';
import { AnalysisRunner } from './analysis.ts';
import { TwinRunner } from './twin.ts';
import { hullInfoOf, registerUploadedHull } from './hullInfo.ts';
import { ScenarioCheck } from './scenarioCheck.ts';
import {
  assertNever, type FromWorker, type HydroUploadFile, type MooringData, type RunInfo, type SeaData, type SeaLayerData, type ToWorker, type ViewData,
} from './protocol.ts';

export interface HostEnv {
  post(msg: FromWorker, transfer?: Transferable[]): void;
  /** Milliseconds, monotonic. */
  now(): number;
  setTimer(cb: () => void, ms: number): unknown;
  clearTimer(handle: unknown): void;
}

/** Milliseconds between ticks while playing (the least: see IDLE_TICK_MAX_MS). */
export const TICK_MS = 15;
/**
 * Longest wait between ticks while playing: with no row due before it (1x, rows 0.05 s apart),
 * the next tick is set for when the lead will reach the next row, at most this far off, so a
 * waking worker is not spent on frames with nothing to do.
 */
export const IDLE_TICK_MAX_MS = 200;
/**
 * Once a row is due, a tick integrates this much wall-clock time of playback beyond the lead,
 * so that a worker wakes and posts about seven times a second at 1x (three rows of 0.05 s a
 * post) instead of once per row: the fixed cost of a wake and a post, paid per batch. It adds as much
 * to how far ahead of the playhead a live edit lands (the step in progress adds more: up to a
 * second of a calm free decay).
 */
export const BATCH_WALL_S = 0.1;
/** Integration time budget per tick (ms), so 'pause' and 'speed' are handled promptly. */
export const TICK_BUDGET_MS = 10;
/** How far ahead of the playhead the worker integrates, in wall-clock seconds of playback. */
export const LEAD_WALL_S = 0.12;
/** Row buffers the page handed back that the worker keeps for later posts (more are dropped). */
export const SPARE_BUFFERS = 4;
/** Rows a freshly allocated post buffer holds, so that a recycled one fits the usual batches. */
export const ROWS_PER_BUFFER = 8;

interface Run {
  readonly epoch: number;
  readonly prepared: Prepared;
  /** Flat values of the run after every live change added so far (what the next edit is compared with). */
  live: Record<string, unknown>;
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
  private batch: Float64Array = new Float64Array(0);
  private batchCount = 0;
  /** A system's dynamic lines: their nodes at each row of the batch (systemInfo.ts). */
  private shapeStride = 0;
  private shapeBatch: Float64Array = new Float64Array(0);
  private shapeSim: Simulation | null = null;
  /** Posted row buffers the page gave back ('recycle'), filled again by later posts. */
  private readonly spare: Float64Array[] = [];
  private readonly transfer: Transferable[] = [];
  /** Analyses (the page sends them to a worker instance of their own). */
  private readonly analysis: AnalysisRunner;
  /** The twin's record, comparison and calibration (the page sends them to a worker instance of their own). */
  private readonly twin: TwinRunner;
  /** A new scenario's check, between the ticks (scenarioCheck.ts). */
  private readonly check: ScenarioCheck;

  /** The uploaded hydrodynamic database, used by every load, export and analysis; null: none. */
  private hydro: HydroDatabase | null = null;
  private queue: ToWorker[] | null = null;

  constructor(private readonly env: HostEnv) {
    this.analysis = new AnalysisRunner(env, () => this.hydro);
    this.twin = new TwinRunner(env, () => this.hydro);
    this.check = new ScenarioCheck(env);
  }

  /**
   * Reads and fits the uploaded database (the readers and their parsers are imported only now).
   * On any refusal the previous database stays, and so does the running simulation.
   */
  private loadHydro(id: number, files: readonly HydroUploadFile[] | null): void {
    if (files === null) {
      this.hydro = null;
      this.env.post({ type: 'hydro-loaded', id, summary: null, curves: [], excitation: [] });
      return;
    }
    const work = async () => {
      const { readHydroDatabase } = await import('../physics/hydro/readers/index.ts');
      const { fitRadiation, fitSummary } = await import('../physics/hydro/radiationFit.ts');
      const { summarizeDatabase, hydroFitCurves } = await import('../physics/hydro/summary.ts');
      const { excitationCurves } = await import('../physics/hydro/excitationCurves.ts');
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
      return { db, summary: summarizeDatabase(db, fitSummary(fit)), curves: hydroFitCurves(db, fit), excitation: excitationCurves(db) };
    };
    this.queue ??= [];
    const release = () => {
      const waiting = this.queue ?? [];
      this.queue = null;
      for (const m of waiting) this.handle(m);
    };
    work().then(({ db, summary, curves, excitation }) => {
      this.hydro = db;
      this.env.post({ type: 'hydro-loaded', id, summary, curves, excitation });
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
      case 'hydro': this.check.forget(); this.loadHydro(msg.id, msg.files); return;
      case 'hull': this.check.forget(); registerUploadedHull(msg.file); return;
      case 'check': this.check.start(msg.id, msg.scenario, this.hydro); return;
      case 'cancel-check': this.check.cancel(msg.id); return;
      case 'bem-solve': {
        // The solve runs in a worker of its own (the page terminates it to cancel).
        void import('./bem.ts').then(({ runBemSolve }) => runBemSolve(this.env, msg)).catch((e: unknown) => {
          this.env.post({ type: 'bem-error', id: msg.id, message: e instanceof Error ? `${e.name}: ${e.message}` : String(e) });
        });
        return;
      }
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
        // A tick set for the old speed may be up to IDLE_TICK_MAX_MS off: tick now instead.
        if (r.playing && !r.failed) { this.stopTimer(); this.schedule(0); }
        return;
      }
      case 'live': this.live(msg.epoch, msg.scenario); return;
      case 'recycle': this.recycle(msg.data); return;
      case 'export': this.exportCsv(msg.id, msg.scenario, msg.duration, msg.command); return;
      case 'run-warnings': this.runWarnings(msg.id, msg.scenario); return;
      case 'analyse-decay':
      case 'analyse-rao':
      case 'analyse-hydro-fit':
        this.analysis.handle(msg);
        return;
      case 'cancel-analysis':
        this.analysis.handle(msg);
        this.twin.handle(msg);
        return;
      case 'twin-parse':
      case 'twin-compare':
      case 'twin-calibrate':
      case 'twin-ports':
      case 'twin-serve':
        this.twin.handle(msg);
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
      // As the CLI's --duration: the scenario says the run's length and holds only its events.
      const run = isPlainObject(scenario) ? withRunDuration(scenario, duration).scenario : scenario;
      const prepared = checkedPrepare(run, this.hydro);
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

  private runWarnings(id: number, scenario: unknown): void {
    let warnings: ModelWarning[] = [], failure: string | null = null;
    try {
      const prepared = checkedPrepare(scenario, this.hydro);
      if (prepared.ok) warnings = [...prepared.value.built.simulation.warnings];
      else failure = prepared.issues.map((i) => `${i.path}: ${i.message}`).join('; ');
    } catch (e) {
      failure = e instanceof Error ? `${e.name}: ${e.message}` : String(e);
    }
    this.env.post({ type: 'run-warnings', id, warnings, failure });
  }

  private current(epoch: number): Run | null {
    return this.run && this.run.epoch === epoch ? this.run : null;
  }

  private load(epoch: number, scenario: unknown): void {
    this.stopTimer();
    this.run = null;
    const checked = this.check.take(scenario, this.hydro);
    const prepared: PrepareResult = checked ? { ok: true, value: checked } : checkedPrepare(scenario, this.hydro);
    if (!prepared.ok) {
      this.env.post({ type: 'invalid', epoch, issues: prepared.issues });
      return;
    }
    const { built } = prepared.value;
    const sim = built.simulation;
    const run: Run = {
      epoch, prepared: prepared.value, live: flatten(prepared.value.scenarioJson),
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
      hull: hullInfoOf(p, built.environment),
      system: systemInfoOf(sim),
    };
    this.shapeStride = info.system?.shapeStride ?? 0;
    this.shapeSim = sim;
    run.warningsSent = sim.warnings.length;
    prepared.value.schedule.onApplied = (event, rebuilt) => {
      // The page redraws what a rebuild changed (hull draft, sea layers, anchors).
      if (rebuilt) this.env.post({ type: 'changed', epoch, t: event.t_s, view: viewDataOf(sim) });
    };
    this.env.post({ type: 'loaded', epoch, info });
    // The initial row (t0), so the page can draw the initial state at once.
    this.advance(run, sim.t0, Infinity);
  }

  /**
   * A live edit: the 'live' fields of this complete scenario that differ from the run become one
   * timed change at the earliest output-grid time the run can still take it exactly
   * (Simulation.earliestChangeTime), so the CLI replay of the run's scenario plus its recorded
   * changes gives the same rows. While paused the run advances to it, so the change shows now.
   */
  private live(epoch: number, scenario: unknown): void {
    const r = this.current(epoch);
    if (!r) return;
    const structure = checkScenarioValue(scenario);
    if (structure) { this.env.post({ type: 'live-rejected', epoch, issues: [structure] }); return; }
    const fresh = validate(scenario);
    if (!fresh.ok) { this.env.post({ type: 'live-rejected', epoch, issues: fresh.issues }); return; }
    const after = flatten(scenarioToJson(fresh.scenario));
    const set: Record<string, unknown> = {};
    const needsReset: string[] = [];
    for (const path of new Set([...Object.keys(r.live), ...Object.keys(after)])) {
      if (path === 'events' || path.startsWith('events.')) continue;
      if (JSON.stringify(r.live[path]) === JSON.stringify(after[path])) continue;
      const spec = findParam(path);
      if (!spec || spec.applies !== 'live') { needsReset.push(path); continue; }
      set[path] = after[path];
    }
    const applied = Object.keys(set);
    if (applied.length > 0 && !r.failed) {
      const sim = r.prepared.built.simulation;
      const t = sim.earliestChangeTime;
      const issues = addChange(r.prepared, t, set);
      if (issues.length > 0) { this.env.post({ type: 'live-rejected', epoch, issues }); return; }
      for (const path of applied) r.live[path] = set[path];
      this.env.post({ type: 'live-applied', epoch, applied, needsReset, event: { t_s: t, set } });
      if (!r.playing) this.advance(r, t, Infinity);
      return;
    }
    this.env.post({ type: 'live-applied', epoch, applied: [], needsReset, event: null });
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
      // Most frames at 1x have no row due: nothing to integrate, post or report (and no lag: the
      // last row is within one interval of target, lead >= 3 intervals ahead of the playhead).
      let due = !sim.reached(target);
      if (due) {
        const reached = this.advance(r, target + BATCH_WALL_S * r.speed, start + TICK_BUDGET_MS);
        if (reached < playhead) {
          // Behind: re-anchor so that the debt does not grow (the run slows down).
          r.anchorSim = reached;
          r.anchorWall = this.env.now();
          this.env.post({ type: 'rows', epoch: r.epoch, data: new Float64Array(0), columns: sim.channels.length, count: 0, simTime: Math.max(sim.lastRowTime, sim.t0), lagging: true });
        } else {
          // Caught up: sleep as below (not one more tick to find nothing to do).
          due = !(r.playing && !r.failed && sim.reached(target));
        }
      }
      if (!due) {
        // Wall time until playhead + lead reaches the next row (playhead moves at speed).
        const wait = ((sim.nextSampleTime - lead - playhead) / r.speed) * 1000;
        this.schedule(Math.min(Math.max(wait, TICK_MS), IDLE_TICK_MAX_MS));
        return;
      }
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
    if (this.shapeStride > 0 && this.shapeSim !== null) {
      const s = this.shapeStride, so = this.batchCount * s;
      if (so + s > this.shapeBatch.length) {
        const grown = new Float64Array(Math.max(64 * s, this.shapeBatch.length * 2));
        grown.set(this.shapeBatch.subarray(0, so));
        this.shapeBatch = grown;
      }
      recordShapes(this.shapeSim, this.shapeBatch, so);
    }
    this.batchCount++;
  };

  private flush(r: Run, lagging: boolean): void {
    if (this.batchCount === 0) return;
    const sim = r.prepared.built.simulation;
    const cols = sim.channels.length;
    // The batch itself is transferred, and a buffer the page gave back (or a new one) becomes the
    // next batch: no copy. The page reads count x columns values of it.
    const data = this.batch;
    let next = this.spare.pop();
    if (!next || next.length < data.length) next = new Float64Array(Math.max(data.length, ROWS_PER_BUFFER * cols));
    this.batch = next;
    // One transfer list, refilled: postMessage reads it during the call.
    const transfer = this.transfer;
    transfer[0] = data.buffer;
    const shapes = this.shapeStride > 0 ? this.shapeBatch.slice(0, this.batchCount * this.shapeStride) : undefined;
    this.env.post({ type: 'rows', epoch: r.epoch, data, columns: cols, count: this.batchCount, simTime: Math.max(sim.lastRowTime, sim.t0), lagging, shapes }, transfer);
    this.batchCount = 0;
  }

  /** Keeps a handed-back batch for a later post (not one still in use: a detached buffer is empty). */
  private recycle(data: unknown): void {
    if (!(data instanceof Float64Array) || data.length === 0 || data.byteOffset !== 0) return;
    if (data.length !== data.buffer.byteLength / Float64Array.BYTES_PER_ELEMENT) return;
    if (this.spare.length < SPARE_BUFFERS && !this.spare.includes(data)) this.spare.push(data);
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

function seaDataFrom(sea: Sea): SeaData {
  return {
    kind: sea.kind, amplitude: Float64Array.from(sea.amplitude), omega: Float64Array.from(sea.omega),
    direction: Float64Array.from(sea.direction), phase: Float64Array.from(sea.phase), depth: sea.depth, g: sea.g,
    rampDuration: sea.rampDuration, characteristics: { ...sea.characteristics }, derived: { ...sea.derived },
  };
}

/** The sea of the run's wave model (the newest layer during a blend); null without one or in calm water. */
function seaDataOf(models: readonly ForceModel[]): SeaData | null {
  const layers = seaLayersOf(models);
  const last = layers[layers.length - 1];
  return last && last.sea.n > 0 ? seaDataFrom(last.sea) : null;
}

function seaLayersOf(models: readonly ForceModel[]): SeaLayer[] {
  for (const m of models) if (m.id === 'wave' && isWaveLayerModel(m)) return m.seaLayers();
  return [];
}

/** What the page redraws after a live rebuild. */
function viewDataOf(sim: Simulation): ViewData {
  const p = sim.model.particulars;
  const layers: SeaLayerData[] = seaLayersOf(sim.model.forceModels)
    .filter((l) => l.sea.n > 0)
    .map((l) => ({ sea: seaDataFrom(l.sea), fades: l.fades.map((f) => ({ ...f })) }));
  return {
    particulars: { length: p.length, breadth: p.breadth, depth: p.depth, draft: p.draft, mass: p.mass, KG: p.KG, GM_T: p.GM_T, GM_L: p.GM_L },
    waterDepth: sim.model.environment.waterDepth,
    hull: hullInfoOf(p, sim.model.environment),
    seaLayers: layers,
    mooring: mooringDataOf(sim.model.forceModels),
  };
}

function mooringDataOf(models: readonly ForceModel[]): MooringData | null {
  for (const m of models) {
    if (!(m instanceof MooringSystem)) continue;
    const lines = [];
    for (let k = 0; k < m.lineCount; k++) {
      const d = m.lineDef(k);
      lines.push({
        name: m.lineName(k), channel: m.lineChannel(k), anchorNed: [d.anchorNed[0], d.anchorNed[1], d.anchorNed[2]] as const,
        fairleadBody: [d.fairleadBody[0], d.fairleadBody[1], d.fairleadBody[2]] as const,
        length: d.length, submergedWeight: d.submergedWeight, ea: d.ea, mbl: d.mbl, friction: d.friction ?? 0,
      });
    }
    return { id: m.id, lines, warningFraction: m.warningFraction, allowParting: m.allowParting };
  }
  return null;
}

/** Flat dotted-path view of a nested scenario object (leaves only; arrays are leaves). */
export function flatten(obj: Record<string, unknown>, prefix = '', out: Record<string, unknown> = {}): Record<string, unknown> {
  for (const [k, v] of Object.entries(obj)) {
    const path = prefix ? `${prefix}.${k}` : k;
    if (typeof v === 'object' && v !== null && !Array.isArray(v)) flatten(v as Record<string, unknown>, path, out);
    else out[path] = v;
  }
  return out;
}
