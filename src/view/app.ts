/**
 * The page: a thin App that ties the modules together: the worker link and playback clock, the
 * record of rows, the scene, the plots, the HUD and log, the probe, the panel, the analyses, the
 * exports and the layout. The main thread never integrates: it draws rows computed by the worker
 * (interpolating linearly between grid rows for display) and solves the mooring lines' shapes at
 * the drawn pose.
 */
import type { ModelWarning, SimulationEvent } from '../physics/body/forceModel.ts';
import { PRESETS, presetScenario } from '../physics/scenario/presets.ts';
import { ALL_PARAMS, findParam, validateWithoutModels } from '../physics/scenario/sections.ts';
import { scenarioToJson, setPath } from '../physics/scenario/validate.ts';
import { assertNever, type FromWorker, type HydroExcitationCurve, type HydroFitCurve, type HydroSummary, type HydroUploadFile, type LiveEvent, type RunInfo, type ToWorker } from '../worker/protocol.ts';
import { AnalysisView } from './analysis.ts';
import { TwinView } from './twin.ts';
import { exportCliCsv, exportRecordedCsv, replayScenarioOf, SCENARIO_FILE } from './exports.ts';
import { FrameLoop } from './frameLoop.ts';
import { el, Hud, RunLog } from './hud.ts';
import { hydroSummaryText, pickHydroFiles } from './hydroUpload.ts';
import { HullPanel } from './hullPanel.ts';
import { Layout } from './layout.ts';
import { DEFAULT_RECORD_CAP, Panel } from './panel.ts';
import { PlaybackClock, SimLink } from './playback.ts';
import { Plots } from './plots.ts';
import { Probe } from './probe.ts';
import { QualityController, autoFloorLevel, startLevel, QUALITY_LEVELS, type QualityMode } from './quality.ts';
import { SeakeepScene } from './scene.ts';
import { SystemView, dynamicLineCount } from './systemView.ts';
import { Vector3 } from 'three';
import { download, hashOf, pickScenarioFile, store as storeScenario } from './share.ts';
import { Intro, checkStart, type Start } from './startup.ts';
import { ScenarioChecker } from './scenarioCheck.ts';
import { RowStore, withCapacity } from './store.ts';
import { capitalise, deepClone, getPath, issueText } from './util.ts';
import { MAX_URL_PAYLOAD_CHARS, RECORD_MAX_BYTES, safeText, sizeText } from '../physics/scenario/limits.ts';

export { cliCommand, CSV_FILE, SCENARIO_FILE } from './exports.ts';

const DEG = Math.PI / 180;

type RunState = 'loading' | 'paused' | 'playing' | 'failed' | 'crashed' | 'invalid';

export class App {
  private readonly link: SimLink;
  private readonly clock = new PlaybackClock();
  private epoch = 0;
  private state: RunState = 'loading';
  private info: RunInfo | null = null;
  private hydroLabel = '';
  private rows: RowStore | null = null;
  private panelScenario: Record<string, unknown>;
  private runningScenario: Record<string, unknown>;
  /** What the worker runs: the loaded scenario plus the live edits it applied. */
  private acceptedScenario: Record<string, unknown> | null = null;
  /** Live edits posted and not yet answered, in order (the worker answers each, in order). */
  private readonly liveInFlight: Record<string, unknown>[] = [];
  private readonly pending = new Set<string>();
  private wantPlay = false;
  private displayT = 0;
  private lagging = false;
  private droppingNoticed = false;
  private failure: string | null = null;
  private events: SimulationEvent[] = [];
  /** The live changes of this run, as applied (time on the output grid): the scenario's events for a replay. */
  private liveEvents: LiveEvent[] = [];
  private warnings: ModelWarning[] = [];
  /** The run's warnings and events in time order, as the log shows them. */
  private runLog = new RunLog();
  private frameCount = 0;
  private firstFrameMs: number | null = null;
  /** The first frame drawn at all (before the first run: the sky and a calm sea, drawWaiting). */
  private firstViewMs: number | null = null;
  private readonly perf: boolean;
  private readonly frames: FrameLoop;
  private readonly quality: QualityController;
  private readonly layout: Layout;
  private readonly intro: Intro;
  private readonly scene: SeakeepScene;
  private readonly plots: Plots;
  private readonly panel: Panel;
  private readonly analysis: AnalysisView;
  private readonly twin: TwinView;
  /** The accepted hydrodynamic database's files (each worker reads them itself), and an upload in flight. */
  private hydroFiles: readonly HydroUploadFile[] | null = null;
  private hydroPending: { id: number; files: readonly HydroUploadFile[] | null; origin: 'upload' | 'hull' } | null = null;
  private hydroId = 0;
  /** Who gave the database in use: the user's upload, or the Hull folder's solve (null: none). */
  private hydroOrigin: 'upload' | 'hull' | null = null;
  /** The Hull folder (hullPanel.ts): hull choice, hydrostatics, Compute hydrodynamics. */
  private readonly hullPanel: HullPanel;
  private readonly hud: Hud;
  /** New scenarios are checked in the worker (scenarioCheck.ts), the run playing on meanwhile. */
  private readonly checker: ScenarioChecker;
  private readonly probe: Probe;
  /** A system's bodies and connections in the scene (view/systemView.ts). */
  private readonly systemView = new SystemView();
  private sampleRow = new Float64Array(0);
  private readonly eta = new Float64Array(6);
  private utilisation = new Float64Array(0);
  private parted = new Uint8Array(0);
  private cols: Record<string, number> = {};
  private hudClock = 0;
  private readonly drawnLog: { t: number; roll_deg: number; at: number }[] = [];
  private plotClock = 0;
  private recordCap = DEFAULT_RECORD_CAP;

  constructor() {
    const params = new URLSearchParams(location.search);
    this.perf = params.get('perf') === '1';
    this.wantPlay = params.get('autoplay') !== '0';
    const fps = Number(params.get('fps'));
    this.scene = new SeakeepScene(el('viewport'));
    // Without a GPU start at 'low' (a slow first few seconds otherwise); the controller adapts from
    // there, never below half the CSS resolution in 'auto'.
    this.quality = new QualityController(undefined, startLevel(this.scene.software), autoFloorLevel(this.scene.deviceRatio));
    this.applyQuality();
    this.frames = new FrameLoop(fps > 0 ? 1000 / fps : 0, this.quality, {
      draw: (now) => this.drawFrame(now),
      playing: () => this.state === 'playing',
      idle: () => this.hud.idle(),
      qualityChanged: () => this.applyQuality(),
    }, this.perf);
    this.plots = new Plots(el('plots'));
    this.scene.scene.add(this.systemView.drawing.group);
    this.scene.extraPickables = () => this.systemView.drawing.pickables();
    this.link = new SimLink((m) => this.onMessage(m), (m) => this.crash(m), this.perf);
    this.checker = new ScenarioChecker((m) => this.post(m), () => this.hud.runState(this.shownState()));
    this.probe = new Probe(this.scene, () => ({ rows: this.rows, info: this.info, cols: this.cols, parted: this.parted, displayT: this.displayT }));
    this.panel = new Panel(ALL_PARAMS, PRESETS, {
      edit: (path, value) => this.edit(path, value),
      play: () => this.play(), pause: () => this.pause(), stop: () => this.stop(), reset: () => this.reset(),
      setSpeed: (s) => this.setSpeed(s), setFollow: (on) => { this.scene.follow = on; },
      preset: (name) => this.applyPreset(name), defaults: () => this.adopt({}, 'defaults'),
      exportCsv: () => exportCliCsv(this.replayScenario(), this.rows, this.displayT, this.hud, this.hydroFiles),
      exportRecorded: () => { if (this.rows && this.info) exportRecordedCsv({ rows: this.rows, info: this.info, scenario: this.replayScenario(), warnings: this.warnings, events: this.events, failure: this.failure }, this.hud, this.hydroFiles); },
      downloadScenario: () => { download(SCENARIO_FILE, JSON.stringify(this.shareScenario(), null, 2) + '\n', 'application/json'); this.hud.success(); },
      uploadScenario: () => { void this.upload(); },
      uploadHydro: () => { void this.uploadHydro(); },
      copyLink: () => { void this.copyLink(); },
      setQuality: (m) => this.setQuality(m),
      setSeaGrid: (on) => { this.scene.seaGrid = on; this.wake(); },
      setRecordCap: (n) => this.setRecordCap(n),
    });
    const refit = () => { this.wake(); this.scene.resize(); this.plots.resize(); };
    window.addEventListener('resize', refit);
    this.layout = new Layout(this.panel.gui.domElement, refit);
    this.hud = new Hud(this.layout.mode === 'wide');
    this.hullPanel = new HullPanel(this.panel.folder('Hull') ?? this.panel.gui.addFolder('Hull'), {
      scenario: () => deepClone(this.panelScenario),
      useDatabase: (files) => this.useHydro(files, 'hull'),
      userDatabase: () => this.hydroOrigin === 'upload' || this.hydroPending?.origin === 'upload',
      hullChanged: () => this.hullUploaded(),
      hud: this.hud,
    });
    this.intro = new Intro({ calm: () => this.adopt({}, 'defaults'), decay: () => this.applyPreset('free-roll') });
    // The defaults until the worker has checked what the page starts with (checkStart).
    const defaults = validateWithoutModels({});
    this.panelScenario = defaults.ok ? scenarioToJson(defaults.scenario) : {};
    this.runningScenario = deepClone(this.panelScenario);
    // Analyses run on the panel's scenario (every edit included), in a worker of their own.
    this.analysis = new AnalysisView(this.panel.gui, () => deepClone(this.panelScenario));
    // The twin (a measured record beside the run, its calibration), in a worker of its own.
    this.twin = new TwinView(this.panel.gui, {
      scenario: () => deepClone(this.panelScenario), adopt: (sc, label, done) => this.adopt(sc, label, done),
      setMeasured: (m) => this.plots.setMeasured(m), toast: (t) => this.hud.toast(t), banner: (t) => this.hud.banner(t, 'refusal'),
      preset: (name) => presetScenario(name) ?? null,
    });
    this.panel.setValues((p) => getPath(this.panelScenario, p));
    el('banner-restart').addEventListener('click', () => this.restart());
    el('banner-close').addEventListener('click', () => this.hud.hideBanner());
    const wake = () => { this.wake(); };
    for (const type of ['pointerdown', 'pointermove', 'pointerup', 'wheel', 'keydown', 'keyup', 'input', 'change', 'click', 'touchstart', 'touchmove', 'focusin', 'toggle']) {
      window.addEventListener(type, wake, { capture: true, passive: true });
    }
    this.scene.controls.addEventListener('change', wake);
    window.addEventListener('keydown', (e) => {
      if (e.key === ' ' && (e.target as HTMLElement).tagName !== 'INPUT') { e.preventDefault(); if (this.state === 'playing') this.pause(); else this.play(); }
    });
    this.exposeDebug();
    this.link.start();
    checkStart(this.hud, this.checker, (s) => this.started(s));
    this.frames.request();
  }

  /** What the page starts with, checked by the worker: into the panel, and run. */
  private started(start: Start): void {
    this.panelScenario = start.scenario;
    this.panel.setValues((p) => getPath(this.panelScenario, p));
    this.panel.setPresetLabel(start.label);
    if (start.firstView) this.intro.show();
    this.load(this.panelScenario);
  }

  /** The run state, or 'checking' while a new scenario is checked (the status bar). */
  private shownState(): string {
    return this.checker.checking ? 'checking' : this.state;
  }

  // ---------------------------------------------------------------------------------------------
  // Scenario sources

  /**
   * Takes a new complete scenario into the panel and runs it from the start, once the worker has
   * checked it (scenarioCheck.ts); a refusal leaves everything as it was.
   */
  private adopt(raw: unknown, label: string, done?: (accepted: boolean) => void): void {
    // An earlier refusal is out of date once something new is being checked (its own refusal comes back).
    this.hud.success();
    this.checker.check(raw, {
      what: label === 'upload' ? 'the uploaded scenario' : PRESETS.some((p) => p.name === label) || label === 'defaults' ? `the ${label} scenario` : 'the new scenario',
      accepted: (scenario) => { this.adoptChecked(scenario, label); done?.(true); },
      refused: (issues) => { this.hud.banner(`Scenario refused: ${issueText(issues)}`, 'refusal'); done?.(false); },
      cancelled: () => done?.(false),
    });
  }

  private adoptChecked(scenario: Record<string, unknown>, label: string): void {
    this.hud.success();
    this.intro.hide();
    this.panelScenario = scenario;
    this.panel.setValues((p) => getPath(this.panelScenario, p));
    this.panel.setPresetLabel(PRESETS.some((p) => p.name === label) ? label : '(custom)');
    this.persist();
    this.reset();
  }

  private applyPreset(name: string): void {
    const s = presetScenario(name);
    if (s) this.adopt(s, name);
  }

  private async upload(): Promise<void> {
    const f = await pickScenarioFile();
    if (!f) return;
    if (!f.result.ok) { this.hud.banner(`${safeText(f.name)} was not loaded: ${issueText(f.result.issues)}`, 'refusal'); return; }
    this.adopt(f.result.value, 'upload');
  }

  /** Upload hydrodynamic database (hydroUpload.ts): the worker reads the files; the run reloads once they are accepted. */
  private async uploadHydro(): Promise<void> {
    const files = await pickHydroFiles(this.hud);
    if (!files) return;
    this.hud.toast(`Reading ${files.map((f) => f.name).join(', ')}...`);
    this.useHydro(files, 'upload');
  }

  /** Hands database files (null: none) to the workers; the run restarts once they are accepted. */
  private useHydro(files: readonly HydroUploadFile[] | null, origin: 'upload' | 'hull'): void {
    this.hydroPending = { id: ++this.hydroId, files, origin };
    this.post({ type: 'hydro', id: this.hydroId, files });
  }

  private hydroAccepted(summary: HydroSummary | null, curves: readonly HydroFitCurve[], excitation: readonly HydroExcitationCurve[]): void {
    const files = this.hydroPending?.files ?? null;
    this.hydroOrigin = files ? this.hydroPending?.origin ?? null : null;
    this.hydroPending = null;
    this.hydroFiles = files;
    this.analysis.setHydro(files, curves, excitation);
    this.panel.showHydroSummary(summary ? hydroSummaryText(summary) : '');
    if (summary) this.hud.success(`Hydrodynamic database ${summary.name} in use: the run restarts with it.`);
    this.reset();
  }

  /** A hull was uploaded (Hull folder): the scenario floats it, with a loading at its design draft. */
  private hullUploaded(): void {
    const candidate = deepClone(this.panelScenario);
    setPath(candidate, 'vessel.hull', 'uploaded');
    for (const [p, v] of Object.entries(this.hullPanel.loadingFor('uploaded', candidate))) setPath(candidate, p, v);
    this.adopt(candidate, '(custom)');
  }

  private persist(): void {
    if (!storeScenario(this.panelScenario)) this.hud.toast('The scenario could not be saved in this browser (storage full, disabled or over its limit); the link still holds it.');
    // A scenario over the link's limit (a long measured record) keeps no link: it would be refused at load.
    const hash = hashOf(this.shareScenario());
    history.replaceState(null, '', `${location.pathname}${location.search}${hash.length - 10 <= MAX_URL_PAYLOAD_CHARS ? hash : ''}`);
  }

  /** The scenario the current run started from, with every live change as a timed event: the CLI replays it. */
  private replayScenario(): Record<string, unknown> {
    return replayScenarioOf(this.info?.scenario ?? this.runningScenario, this.liveEvents);
  }

  /** What Download and the share link carry: the run with its live changes once there are any, else the panel's scenario. */
  private shareScenario(): Record<string, unknown> {
    return this.liveEvents.length > 0 ? this.replayScenario() : this.panelScenario;
  }

  private async copyLink(): Promise<void> {
    this.persist();
    try {
      await navigator.clipboard.writeText(location.href);
      this.hud.success('Link copied: it encodes the whole scenario.');
    } catch {
      this.hud.toast('The address bar now holds the share link.');
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Panel edits

  private edit(path: string, value: unknown): string | null {
    const candidate = deepClone(this.panelScenario);
    setPath(candidate, path, value);
    // A new hull comes with a loading that floats it at its design draft (Hull folder).
    const hullLoading = path === 'vessel.hull' ? this.hullPanel.loadingFor(String(value), candidate) : {};
    for (const [p, v] of Object.entries(hullLoading)) setPath(candidate, p, v);
    const v = validateWithoutModels(candidate);
    if (!v.ok) {
      const mine = v.issues.filter((i) => i.path === path);
      return (mine.length ? mine : v.issues).map((i) => i.message).join('; ');
    }
    this.panelScenario = scenarioToJson(v.scenario);
    this.panel.setPresetLabel('(custom)');
    this.hud.success();
    this.intro.hide();
    this.persist();
    if (Object.keys(hullLoading).length > 0) {
      this.panel.setValues((p) => getPath(this.panelScenario, p));
      // A different hull is a new run (vessel.hull applies on reset): start it now.
      this.reset();
      return null;
    }
    const spec = findParam(path);
    const now = getPath(this.panelScenario, path);
    if (spec?.applies === 'live' && this.state === 'paused' && this.rows !== null && this.rows.length <= 1
      && this.liveEvents.length === 0 && this.pending.size === 0) {
      // Not started yet: the edit is the new initial scenario (no event at the first grid time).
      this.load(this.panelScenario);
    } else if (spec?.applies === 'live' && this.info && this.state !== 'failed' && this.state !== 'crashed') {
      const next = deepClone(this.runningScenario);
      setPath(next, path, now);
      if (this.panel.zeroVelocities && /^initial\.(x_m|y_m|z_m|roll_deg|pitch_deg|yaw_deg)$/.test(path)) {
        for (const v of ['u_m_s', 'v_m_s', 'w_m_s', 'p_deg_s', 'q_deg_s', 'r_deg_s']) {
          setPath(next, `initial.${v}`, 0);
          setPath(this.panelScenario, `initial.${v}`, 0);
        }
        this.panel.setValues((p) => getPath(this.panelScenario, p));
      }
      this.runningScenario = next;
      this.liveInFlight.push(deepClone(next));
      this.post({ type: 'live', epoch: this.epoch, scenario: next });
    } else {
      if (JSON.stringify(getPath(this.runningScenario, path)) === JSON.stringify(now)) this.pending.delete(path);
      else this.pending.add(path);
      this.panel.setPending(this.pending);
    }
    return null;
  }

  // ---------------------------------------------------------------------------------------------
  // Worker and playback

  private post(msg: ToWorker): void {
    this.link.post(msg);
  }

  private load(scenario: Record<string, unknown>): void {
    this.epoch++;
    this.setState('loading');
    this.failure = null;
    this.lagging = false;
    this.displayT = 0;
    // A new scenario clears the banner of the last run's failure (not a refusal of an input).
    this.hud.clearRunBanner();
    this.post({ type: 'load', epoch: this.epoch, scenario });
  }

  /** Every change of the run state goes through here: the picture may change with it. */
  private setState(state: RunState): void {
    this.state = state;
    this.hud.runState(this.shownState());
    this.wake();
  }

  /** Draws frames for a while even when not playing: something may have changed the picture (FrameLoop). */
  private wake(): void {
    this.frames.wake();
  }

  private onMessage(msg: FromWorker): void {
    // A check's progress changes no picture (a frame under SwiftShader costs the check's CPU).
    if (msg.type !== 'check-progress') this.wake();
    switch (msg.type) {
      case 'loaded': {
        if (msg.epoch !== this.epoch) return;
        this.setRun(msg.info);
        this.setState('paused');
        if (this.wantPlay) this.play();
        return;
      }
      case 'invalid':
        if (msg.epoch !== this.epoch) return;
        this.setState('invalid');
        this.hud.banner(`The scenario cannot run: ${issueText(msg.issues)}`, 'run');
        for (const i of msg.issues) this.panel.showError(i.path, i.message);
        return;
      case 'rows':
        if (msg.epoch !== this.epoch || !this.rows) { this.link.recycle(msg.data); return; }
        if (msg.count > 0) this.rows.append(msg.data, msg.count);
        this.systemView.onRows(msg.data, msg.columns, msg.count, msg.shapes);
        // The record holds a copy: the buffer goes back to the worker for a later batch.
        this.link.recycle(msg.data);
        if (this.rows.dropped > 0 && !this.droppingNoticed) {
          this.droppingNoticed = true;
          this.hud.toast(`The record is full (${this.rows.capacity} rows, ${sizeText(this.rows.capacity * this.rows.columns * 8)}): the oldest rows are now dropped; plots and Export recorded CSV keep the latest ${this.rows.capacity}.`);
        }
        this.lagging = msg.lagging;
        return;
      case 'events':
        if (msg.epoch !== this.epoch) return;
        this.events.push(...msg.events);
        this.warnings.push(...msg.warnings);
        this.runLog.add(msg.events, msg.warnings, this.rows?.lastTime() ?? 0);
        this.hud.log(this.runLog);
        return;
      case 'failed':
        if (msg.epoch !== this.epoch) return;
        this.displayT = this.currentTime(performance.now());
        this.setState('failed');
        this.failure = msg.message;
        // The core's message already says where it stopped ('integration stopped at t = ...').
        this.hud.banner(`${/^integration stopped/i.test(msg.message) ? capitalise(msg.message) : `Integration stopped at t = ${msg.t.toFixed(3)} s: ${msg.message}`}. The rows up to it are kept (plots, Export recorded CSV).`, 'run', true);
        return;
      case 'live-applied':
        if (msg.epoch !== this.epoch) return;
        this.acceptedScenario = this.liveInFlight.shift() ?? this.acceptedScenario;
        for (const p of msg.applied) this.pending.delete(p);
        for (const p of msg.needsReset) this.pending.add(p);
        // An earlier refusal of an applied field (a live draft change, say) no longer holds.
        this.panel.clearErrors(msg.applied);
        this.panel.setPending(this.pending);
        if (msg.event) {
          this.liveEvents.push(msg.event);
          this.persist();
          // Paused: the worker advances to the change, and the view shows it now.
          if (this.state === 'paused') this.displayT = Math.max(this.displayT, msg.event.t_s);
        }
        return;
      case 'changed': {
        if (msg.epoch !== this.epoch) return;
        const t0 = performance.now();
        this.scene.updateView(msg.view);
        const layers = msg.view.seaLayers;
        this.hud.particulars(msg.view.particulars, layers.length ? layers[layers.length - 1].sea : null, (msg.view.mooring?.lines.length ?? 0) + dynamicLineCount(this.info?.system ?? null), this.hydroLabel);
        if (this.perf) performance.measure('sk-live-change', { start: t0, end: performance.now() });
        return;
      }
      case 'live-rejected': {
        if (msg.epoch !== this.epoch) return;
        // The run keeps what it had: take the refused values back out of the running scenario,
        // or every later live edit would carry them and be refused too. They stay in the panel,
        // pending (the refusal says Reset runs them).
        const refused = this.liveInFlight.shift();
        if (refused && this.acceptedScenario) {
          for (const spec of ALL_PARAMS) {
            const was = getPath(this.acceptedScenario, spec.path);
            if (JSON.stringify(getPath(refused, spec.path)) === JSON.stringify(was)) continue;
            setPath(this.runningScenario, spec.path, was);
            this.pending.add(spec.path);
          }
          this.panel.setPending(this.pending);
        }
        for (const i of msg.issues) this.panel.showError(i.path, i.message);
        return;
      }
      case 'hydro-loaded':
        if (!this.hydroPending || msg.id !== this.hydroPending.id) return;
        this.hydroAccepted(msg.summary, msg.curves, msg.excitation);
        return;
      case 'hydro-error':
        if (!this.hydroPending || msg.id !== this.hydroPending.id) return;
        this.hydroPending = null;
        this.hud.banner(`Hydrodynamic database refused: ${msg.message}`, 'refusal');
        return;
      case 'csv': case 'run-warnings': return; // answered by export workers only
      case 'bem-progress': case 'bem-result': case 'bem-error': return; // answered by the Hull folder's solve worker only
      case 'analysis-progress': case 'analysis-result': case 'analysis-error': case 'twin-pool':
        return; // answered by the analysis and twin workers only (AnalysisView, TwinView)
      case 'check-progress': case 'checked':
        this.checker.onMessage(msg);
        return;
      case 'error':
        this.crash(`Physics error: ${msg.message}`);
        return;
      default: assertNever(msg);
    }
  }

  /** The hydrodynamic model of the run, for the HUD (a run cannot switch model live). */
  private hydroLabelOf(info: RunInfo): string {
    if (this.hydroFiles) return `BEM ${this.hydroFiles.map((f) => f.name).join(', ')}`;
    if (info.warnings.some((w) => w.code === 'hull.no_database')) return 'closed-form (equivalent box: no database of this hull yet)';
    if (info.warnings.some((w) => w.code === 'hydro.builtin_draft_range')) return 'closed-form (draft outside built-in BEM range)';
    return getPath(info.scenario, 'hydrodynamics.model') === 'closed-form' ? 'closed-form' : 'built-in BEM';
  }

  private setRun(info: RunInfo): void {
    this.info = info;
    this.runningScenario = deepClone(info.scenario);
    this.acceptedScenario = deepClone(info.scenario);
    this.liveInFlight.length = 0;
    this.rows = new RowStore(info.channels, this.recordRows(info.channels.length));
    this.droppingNoticed = false;
    el('rows-notice').hidden = true;
    this.sampleRow = new Float64Array(info.channels.length);
    this.cols = Object.fromEntries(info.channels.map((c, i) => [c, i]));
    this.systemView.setRun(info.system, info.channels, this.cols);
    const nLines = info.mooring?.lines.length ?? 0;
    this.utilisation = new Float64Array(nLines).fill(NaN);
    this.parted = new Uint8Array(nLines);
    this.events = [];
    this.liveEvents = [];
    this.warnings = [...info.warnings];
    this.runLog = new RunLog(info.warnings);
    this.hud.clearLog();
    this.probe.clear();
    const depth = Number(getPath(info.scenario, 'environment.water_depth_m') ?? 40);
    this.scene.setRun(info.particulars, depth, info.sea, info.mooring, info.hull);
    this.plots.setup(info);
    this.twin.runLoaded(info.scenario, info.mooring?.lines.map((l) => l.name) ?? []);
    this.displayT = info.t0;
    // Pending = panel values that differ from what now runs.
    this.pending.clear();
    for (const p of ALL_PARAMS) {
      if (JSON.stringify(getPath(this.panelScenario, p.path)) !== JSON.stringify(getPath(this.runningScenario, p.path))) this.pending.add(p.path);
    }
    this.panel.setPending(this.pending);
    // The panel's values run now: a live refusal shown under a field is out of date.
    this.panel.clearErrors();
    this.hydroLabel = this.hydroLabelOf(info);
    this.hud.particulars(info.particulars, info.sea, nLines + dynamicLineCount(info.system), this.hydroLabel);
    this.hud.log(this.runLog);
    this.hullPanel.runLoaded(info);
  }

  private play(): void {
    if (this.state === 'failed' || this.state === 'crashed' || this.state === 'invalid') return;
    this.wantPlay = true;
    if (this.state !== 'paused' && this.state !== 'playing') return; // plays once loaded
    this.setState('playing');
    this.clock.anchor(this.displayT, performance.now());
    this.post({ type: 'play', epoch: this.epoch, from: this.displayT, speed: this.clock.speed });
  }

  private pause(): void {
    this.wantPlay = false;
    if (this.state !== 'playing') return;
    this.displayT = this.currentTime(performance.now());
    this.setState('paused');
    this.post({ type: 'pause', epoch: this.epoch });
  }

  /** Back to the initial state of what runs now (live changes kept, pending changes stay pending). */
  private stop(): void {
    this.wantPlay = false;
    this.load(this.runningScenario);
  }

  /** Applies every pending change and starts over (keeps playing if it was). */
  private reset(): void {
    this.wantPlay = this.wantPlay || this.state === 'playing';
    this.load(this.panelScenario);
  }

  private restart(): void {
    this.hud.hideBanner();
    if (this.state === 'crashed') this.link.start();
    this.wantPlay = true;
    this.load(this.runningScenario);
  }

  private crash(message: string): void {
    this.displayT = this.currentTime(performance.now());
    this.setState('crashed');
    this.failure = message;
    this.link.terminate();
    this.hud.banner(`${message}. The recorded rows are kept. Restart starts a fresh worker.`, 'run', true);
  }

  private setSpeed(s: number): void {
    const now = performance.now();
    const t = this.currentTime(now);
    this.clock.speed = s;
    this.panel.setSpeedLabel(s);
    if (this.state === 'playing') {
      this.clock.anchor(t, now);
      this.post({ type: 'speed', epoch: this.epoch, from: t, speed: s });
    }
  }

  /** The displayed simulated time: the playback clock, held back to the newest row received. */
  private currentTime(now: number): number {
    if (this.state !== 'playing' || !this.rows || this.rows.length === 0) return this.displayT;
    return this.clock.time(now, this.rows.lastTime());
  }

  // ---------------------------------------------------------------------------------------------
  // Frame

  private drawFrame(now: number): void {
    const rows = this.rows;
    if (!rows || rows.length === 0 || !this.info) { if (!this.info) this.drawWaiting(); return; }
    const t = this.currentTime(now);
    if (this.state === 'playing') this.displayT = t;
    const r = rows.sample(t, this.sampleRow);
    const c = this.cols;
    const eta = this.eta;
    eta[0] = r[c.x_m]; eta[1] = r[c.y_m]; eta[2] = r[c.z_m];
    eta[3] = r[c.roll_deg] * DEG; eta[4] = r[c.pitch_deg] * DEG; eta[5] = r[c.yaw_deg] * DEG;
    const nearest = rows.indexAtOrBefore(t);
    for (let k = 0; k < this.utilisation.length; k++) {
      const line = this.info.mooring!.lines[k];
      const tc = c[`${line.channel}_tension_kN`], sc = c[`${line.channel}_status`];
      const mbl = line.mbl / 1000;
      this.utilisation[k] = tc !== undefined ? r[tc] / mbl : NaN;
      this.parted[k] = sc !== undefined && nearest >= 0 && rows.get(nearest, sc) === 2 && rows.get(nearest, tc) === 0 ? 1 : 0;
    }
    const d0 = performance.now();
    this.systemView.draw(r, t);
    this.scene.draw({ t, eta, utilisation: this.utilisation, parted: this.parted });
    // The last frames drawn (time, roll), for tests of what the user saw.
    this.drawnLog.push({ t, roll_deg: r[c.roll_deg], at: now });
    if (this.drawnLog.length > 240) this.drawnLog.shift();
    if (this.perf) {
      const d1 = performance.now();
      performance.measure('sk-render', { start: d1 - this.scene.lastRenderMs, end: d1 });
      performance.measure('sk-draw', { start: d0, end: d1 });
    }
    this.frameCount++;
    this.firstViewMs ??= performance.now();
    if (this.firstFrameMs === null) {
      this.firstFrameMs = performance.now();
      performance.mark('sk-first-frame');
      el('viewport').dataset.firstFrame = String(Math.round(this.firstFrameMs));
    }
    // Plots at most ~8 times a second: enough to read, and each redraw costs a repaint of their canvases.
    if (now - this.plotClock >= 120 || this.state !== 'playing') {
      this.plotClock = now;
      const p0 = performance.now();
      this.plots.update(rows, t);
      if (this.perf) performance.measure('sk-plots', { start: p0, end: performance.now() });
    }
    if (now - this.hudClock > 100 || this.state !== 'playing') {
      this.hudClock = now;
      this.hud.status(t, this.shownState(), this.lagging, this.clock.speed, this.scene.viewBearing(), this.eta[5]);
      this.hud.fps(this.frames.fps, this.quality.currentMode, this.quality.levelInfo.name);
      this.hud.rowsNotice(rows.dropped, rows.capacity, rows.firstTime());
      this.probe.render(t);
      this.hud.fitLog(this.scene.hullScreenRect());
    }
  }

  /** Before the first run (its scenario being checked in the worker): the sky and a calm sea, so that the page shows at once. */
  private drawWaiting(): void {
    this.scene.renderer.render(this.scene.scene, this.scene.camera);
    if (this.firstViewMs === null) {
      this.firstViewMs = performance.now();
      performance.mark('sk-first-view');
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Render quality and the record cap (drawing and memory only: the physics is untouched)

  private setQuality(mode: QualityMode): void {
    this.quality.setMode(mode);
    this.applyQuality();
  }

  private applyQuality(): void {
    const q = this.quality.levelInfo;
    this.scene.setQuality(q.pixelScale, q.seaSegments);
  }

  /** Rows the record keeps: the cap setting, held below RECORD_MAX_BYTES whatever the number of columns (many mooring lines). */
  private recordRows(columns: number): number {
    return Math.max(1000, Math.min(this.recordCap, Math.floor(RECORD_MAX_BYTES / (8 * columns))));
  }

  /** A new cap takes effect at once: the newest rows are kept. */
  private setRecordCap(rows: number): void {
    this.recordCap = rows;
    if (this.rows && this.info) this.rows = withCapacity(this.rows, this.recordRows(this.info.channels.length));
  }

  // ---------------------------------------------------------------------------------------------
  // Debug hooks (tests)

  private exposeDebug(): void {
    (window as unknown as { __seakeep: unknown }).__seakeep = {
      state: () => ({
        state: this.state, t: this.displayT, epoch: this.epoch, frames: this.frameCount, firstFrameMs: this.firstFrameMs, firstViewMs: this.firstViewMs,
        rows: this.rows?.length ?? 0, lastRowTime: this.rows?.lastTime() ?? NaN, failure: this.failure,
        pending: [...this.pending], liveEvents: deepClone(this.liveEvents), channels: this.info?.channels ?? [], sea: this.info?.sea?.kind ?? null,
        lines: this.info?.mooring?.lines.length ?? 0,
        fps: this.frames.fps, quality: { mode: this.quality.currentMode, level: this.quality.levelInfo.name, ...this.scene.qualityState() },
        dropped: this.rows?.dropped ?? 0, capacity: this.rows?.capacity ?? 0,
      }),
      log: () => this.hud.logTexts(),
      hull: () => this.scene.hullScreenRect(),
      systemPoint: (kind: 'body' | 'connection', index: number, fraction?: number) => {
        const v = new Vector3();
        return this.systemView.drawing.worldPointOf(kind, index, v, fraction) ? this.scene.screenOf(v) : null;
      },
      system: () => this.systemView.drawing.system,
      layout: () => this.layout.mode,
      qualityLevels: () => QUALITY_LEVELS.map((l) => l.name),
      plotted: (channel: string) => this.plots.plotted(channel),
      drawn: () => this.drawnLog.slice(),
      ticks: () => this.plots.ticks(),
      showPlot: (id: string) => this.plots.show(id),
      scenario: () => deepClone(this.panelScenario),
      running: () => deepClone(this.runningScenario),
      analysis: () => this.analysis.debugState(),
      chart: (id: string) => this.plots.chart(id),
      analysisChart: () => this.analysis.chartInstance,
      twin: () => this.twin.debugState(),
      seaDrawn: () => this.scene.seaDrawnState(),
      hull_panel: () => this.hullPanel.debugState(),
      check: () => this.checker.debugState(),
    };
  }
}
