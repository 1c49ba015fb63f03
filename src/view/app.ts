/**
 * The page: owns the worker, the playback clock, the record of rows, the scene, the plots and the
 * panel. The main thread never integrates: it draws rows computed by the worker (interpolating
 * linearly between grid rows for display) and solves the mooring lines' shapes at the drawn pose.
 */
import { csvPreamble, csvRow, csvTrailer } from '../physics/output/csv.ts';
import type { ModelWarning, SimulationEvent } from '../physics/forceModel.ts';
import { PRESETS, presetScenario } from '../physics/scenario/presets.ts';
import { ALL_PARAMS, findParam, validate } from '../physics/scenario/sections.ts';
import { scenarioToJson, setPath } from '../physics/scenario/validate.ts';
import { assertNever, type FromWorker, type RunInfo, type ToWorker } from '../worker/protocol.ts';
import { AnalysisView } from './analysis.ts';
import { Panel } from './panel.ts';
import { Plots } from './plots.ts';
import { SeakeepScene, type Pick } from './scene.ts';
import { download, hashOf, loadStored, pickScenarioFile, scenarioFromHash, store as storeScenario } from './share.ts';
import { RECORD_MAX_BYTES, RECORD_MAX_ROWS, safeText, sizeText } from '../physics/scenario/limits.ts';
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';
import { RowStore } from './store.ts';

const DEG = Math.PI / 180;
export const SCENARIO_FILE = 'seakeep-scenario.json';
export const CSV_FILE = 'seakeep.csv';

/** The CLI command line that reproduces a browser export byte for byte. */
export function cliCommand(duration: number): string {
  return `simulate ${SCENARIO_FILE} --duration ${duration}`;
}

type RunState = 'loading' | 'paused' | 'playing' | 'failed' | 'crashed' | 'invalid';

function el<T extends HTMLElement = HTMLElement>(id: string): T {
  const e = document.getElementById(id);
  if (!e) throw new Error(`missing #${id}`);
  return e as T;
}

function deepClone<T>(v: T): T { return JSON.parse(JSON.stringify(v)) as T; }

function getPath(obj: Record<string, unknown>, path: string): unknown {
  let node: unknown = obj;
  for (const k of path.split('.')) {
    if (typeof node !== 'object' || node === null) return undefined;
    node = (node as Record<string, unknown>)[k];
  }
  return node;
}

export class App {
  private worker: Worker | null = null;
  private epoch = 0;
  private state: RunState = 'loading';
  private info: RunInfo | null = null;
  private rows: RowStore | null = null;
  private panelScenario: Record<string, unknown>;
  private runningScenario: Record<string, unknown>;
  private readonly pending = new Set<string>();
  private wantPlay = false;
  private speed = 1;
  private anchorSim = 0;
  private anchorWall = 0;
  private displayT = 0;
  private lagging = false;
  private failure: string | null = null;
  private selection: Pick | null = null;
  private events: SimulationEvent[] = [];
  private warnings: ModelWarning[] = [];
  private exportId = 0;
  private droppingNoticed = false;
  private bannerIsRun = false;
  private frameCount = 0;
  private firstFrameMs: number | null = null;
  private readonly perf: boolean;
  /** Minimum milliseconds between drawn frames (?fps=N; 0 = every animation frame). */
  private readonly minFrameMs: number;
  private lastDraw = -Infinity;
  private readonly scene: SeakeepScene;
  private readonly plots: Plots;
  private readonly panel: Panel;
  private readonly analysis: AnalysisView;
  private sampleRow = new Float64Array(0);
  private readonly eta = new Float64Array(6);
  private utilisation = new Float64Array(0);
  private parted = new Uint8Array(0);
  private cols: Record<string, number> = {};
  private hudClock = 0;

  constructor() {
    const params = new URLSearchParams(location.search);
    this.perf = params.get('perf') === '1';
    this.wantPlay = params.get('autoplay') !== '0';
    const fps = Number(params.get('fps'));
    this.minFrameMs = fps > 0 ? 1000 / fps : 0;
    this.scene = new SeakeepScene(el('viewport'));
    this.plots = new Plots(el('plots'));
    this.panel = new Panel(ALL_PARAMS, PRESETS, {
      edit: (path, value) => this.edit(path, value),
      play: () => this.play(), pause: () => this.pause(), stop: () => this.stop(), reset: () => this.reset(),
      setSpeed: (s) => this.setSpeed(s), setFollow: (on) => { this.scene.follow = on; },
      preset: (name) => this.applyPreset(name), defaults: () => this.adopt({}, 'defaults'),
      exportCsv: () => this.exportCsv(), exportRecorded: () => this.exportRecorded(),
      downloadScenario: () => download(SCENARIO_FILE, JSON.stringify(this.panelScenario, null, 2) + '\n', 'application/json'),
      uploadScenario: () => { void this.upload(); },
      copyLink: () => { void this.copyLink(); },
    });
    this.panelScenario = this.initialScenario();
    this.runningScenario = deepClone(this.panelScenario);
    // Analyses run on the panel's scenario (every edit included), in a worker of their own.
    this.analysis = new AnalysisView(this.panel.gui, () => deepClone(this.panelScenario));
    this.panel.setValues((p) => getPath(this.panelScenario, p));
    el('banner-restart').addEventListener('click', () => this.restart());
    el('banner-close').addEventListener('click', () => { el('banner').hidden = true; });
    window.addEventListener('resize', () => { this.scene.resize(); this.plots.resize(); });
    this.installPicking();
    window.addEventListener('keydown', (e) => {
      if (e.key === ' ' && (e.target as HTMLElement).tagName !== 'INPUT') { e.preventDefault(); if (this.state === 'playing') this.pause(); else this.play(); }
    });
    this.exposeDebug();
    this.startWorker();
    this.load(this.panelScenario);
    requestAnimationFrame(this.frame);
  }

  // ---------------------------------------------------------------------------------------------
  // Scenario sources

  private initialScenario(): Record<string, unknown> {
    const sources: [string, () => ReturnType<typeof loadStored>][] = [
      ['the link', () => scenarioFromHash(location.hash)],
      ['the saved scenario', () => loadStored()],
    ];
    for (const [what, get] of sources) {
      const read = get();
      if (read === null) continue;
      if (!read.ok) { this.banner(`Could not read ${what}: ${issueText(read.issues)}. Using the defaults.`, false); continue; }
      const v = validate(read.value);
      if (v.ok) return scenarioToJson(v.scenario);
      this.banner(`The scenario in ${what} is invalid and was not loaded: ${issueText(v.issues)}`, false);
    }
    const v = validate({});
    if (!v.ok) throw new Error('default scenario invalid');
    return scenarioToJson(v.scenario);
  }

  /** Takes a new complete scenario into the panel and runs it from the start. */
  private adopt(raw: unknown, label: string): boolean {
    const v = validate(raw);
    if (!v.ok) {
      this.banner(`Scenario refused: ${issueText(v.issues)}`, false);
      return false;
    }
    this.panelScenario = scenarioToJson(v.scenario);
    this.panel.setValues((p) => getPath(this.panelScenario, p));
    this.panel.setPresetLabel(PRESETS.some((p) => p.name === label) ? label : '(custom)');
    this.persist();
    this.reset();
    return true;
  }

  private applyPreset(name: string): void {
    const s = presetScenario(name);
    if (s) this.adopt(s, name);
  }

  private async upload(): Promise<void> {
    const f = await pickScenarioFile();
    if (!f) return;
    if (!f.result.ok) { this.banner(`${safeText(f.name)} was not loaded: ${issueText(f.result.issues)}`, false); return; }
    this.adopt(f.result.value, 'upload');
  }

  private persist(): void {
    if (!storeScenario(this.panelScenario)) this.toast('The scenario could not be saved in this browser (storage full, disabled or over its limit); the link still holds it.');
    history.replaceState(null, '', `${location.pathname}${location.search}${hashOf(this.panelScenario)}`);
  }

  private async copyLink(): Promise<void> {
    this.persist();
    try {
      await navigator.clipboard.writeText(location.href);
      this.toast('Link copied: it encodes the whole scenario.');
    } catch {
      this.toast('The address bar now holds the share link.');
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Panel edits

  private edit(path: string, value: unknown): string | null {
    const candidate = deepClone(this.panelScenario);
    setPath(candidate, path, value);
    const v = validate(candidate);
    if (!v.ok) {
      const mine = v.issues.filter((i) => i.path === path);
      return (mine.length ? mine : v.issues).map((i) => i.message).join('; ');
    }
    this.panelScenario = scenarioToJson(v.scenario);
    this.panel.setPresetLabel('(custom)');
    this.persist();
    const spec = findParam(path);
    const now = getPath(this.panelScenario, path);
    if (spec?.applies === 'live' && this.info && this.state !== 'failed' && this.state !== 'crashed') {
      const next = deepClone(this.runningScenario);
      setPath(next, path, now);
      this.runningScenario = next;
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

  private startWorker(): void {
    this.worker?.terminate();
    const w = new Worker(new URL('../worker/worker.ts', import.meta.url), { type: 'module' });
    w.onmessage = (e: MessageEvent<FromWorker>) => {
      if (!this.perf) { this.onMessage(e.data); return; }
      const t0 = performance.now();
      this.onMessage(e.data);
      performance.measure('sk-message', { start: t0, end: performance.now() });
    };
    w.onerror = (e) => {
      e.preventDefault();
      this.crash(`The physics worker stopped: ${e.message || 'unknown error'}`);
    };
    w.onmessageerror = () => this.crash('A message from the physics worker could not be read.');
    this.worker = w;
  }

  private post(msg: ToWorker): void {
    this.worker?.postMessage(msg);
  }

  private load(scenario: Record<string, unknown>): void {
    this.epoch++;
    this.state = 'loading';
    this.failure = null;
    this.lagging = false;
    this.displayT = 0;
    // A new scenario clears the banner of the last run's failure (not a refusal of an input).
    if (this.bannerIsRun) el('banner').hidden = true;
    this.post({ type: 'load', epoch: this.epoch, scenario });
  }

  private onMessage(msg: FromWorker): void {
    switch (msg.type) {
      case 'loaded': {
        if (msg.epoch !== this.epoch) return;
        this.setRun(msg.info);
        this.state = 'paused';
        if (this.wantPlay) this.play();
        return;
      }
      case 'invalid':
        if (msg.epoch !== this.epoch) return;
        this.state = 'invalid';
        this.banner(`The scenario cannot run: ${issueText(msg.issues)}`, false, true);
        for (const i of msg.issues) this.panel.showError(i.path, i.message);
        return;
      case 'rows':
        if (msg.epoch !== this.epoch || !this.rows) return;
        if (msg.count > 0) this.rows.append(msg.data, msg.count);
        if (this.rows.dropped > 0 && !this.droppingNoticed) {
          this.droppingNoticed = true;
          this.toast(`The record is full (${this.rows.capacity} rows, ${sizeText(this.rows.capacity * this.rows.columns * 8)}): the oldest rows are now dropped; plots and Export recorded CSV keep the latest ${this.rows.capacity}.`);
        }
        this.lagging = msg.lagging;
        return;
      case 'events':
        if (msg.epoch !== this.epoch) return;
        this.events.push(...msg.events);
        this.warnings.push(...msg.warnings);
        this.renderLog();
        return;
      case 'failed':
        if (msg.epoch !== this.epoch) return;
        this.displayT = this.currentTime(performance.now());
        this.state = 'failed';
        this.failure = msg.message;
        // The core's message already says where it stopped ('integration stopped at t = ...').
        this.banner(`${/^integration stopped/i.test(msg.message) ? capitalise(msg.message) : `Integration stopped at t = ${msg.t.toFixed(3)} s: ${msg.message}`}. The rows up to it are kept (plots, Export recorded CSV).`, true, true);
        return;
      case 'live-applied':
        if (msg.epoch !== this.epoch) return;
        for (const p of msg.applied) this.pending.delete(p);
        for (const p of msg.needsReset) this.pending.add(p);
        this.panel.setPending(this.pending);
        return;
      case 'live-rejected':
        if (msg.epoch !== this.epoch) return;
        for (const i of msg.issues) this.panel.showError(i.path, i.message);
        return;
      case 'csv': return; // answered by export workers only
      case 'analysis-progress': case 'analysis-result': case 'analysis-error':
        return; // answered by the analysis worker only (AnalysisView)
      case 'error':
        this.crash(`Physics error: ${msg.message}`);
        return;
      default: assertNever(msg);
    }
  }

  private setRun(info: RunInfo): void {
    this.info = info;
    this.runningScenario = deepClone(info.scenario);
    // The record is held below RECORD_MAX_BYTES whatever the number of columns (many mooring lines).
    this.rows = new RowStore(info.channels, Math.max(1000, Math.min(RECORD_MAX_ROWS, Math.floor(RECORD_MAX_BYTES / (8 * info.channels.length)))));
    this.droppingNoticed = false;
    this.sampleRow = new Float64Array(info.channels.length);
    this.cols = Object.fromEntries(info.channels.map((c, i) => [c, i]));
    const nLines = info.mooring?.lines.length ?? 0;
    this.utilisation = new Float64Array(nLines).fill(NaN);
    this.parted = new Uint8Array(nLines);
    this.events = [];
    this.warnings = [...info.warnings];
    this.selection = null;
    el('probe').hidden = true;
    const depth = Number(getPath(info.scenario, 'environment.water_depth_m') ?? 40);
    this.scene.setRun(info.particulars, depth, info.sea, info.mooring);
    this.plots.setup(info.channels, info.mooring?.lines.map((l) => l.name) ?? [], info.mooring?.lines.map((l) => l.mbl / 1000) ?? [], info.mooring?.warningFraction ?? 0.6);
    this.displayT = info.t0;
    // Pending = panel values that differ from what now runs.
    this.pending.clear();
    for (const p of ALL_PARAMS) {
      if (JSON.stringify(getPath(this.panelScenario, p.path)) !== JSON.stringify(getPath(this.runningScenario, p.path))) this.pending.add(p.path);
    }
    this.panel.setPending(this.pending);
    const p = info.particulars;
    el('particulars').textContent = `L ${p.length} m  B ${p.breadth} m  D ${p.depth} m  draft ${p.draft.toFixed(3)} m  mass ${(p.mass / 1000).toFixed(1)} t  GM_T ${p.GM_T.toFixed(3)} m  GM_L ${p.GM_L.toFixed(1)} m` +
      (info.sea ? `  sea: ${info.sea.kind}${info.sea.kind !== 'none' ? `, ${info.sea.characteristics.period_s.toFixed(2)} s, ${info.sea.characteristics.height_m.toFixed(2)} m` : ''}` : '  sea: flat (no wave model)') +
      `  lines: ${nLines}`;
    this.renderLog();
  }

  private play(): void {
    if (this.state === 'failed' || this.state === 'crashed' || this.state === 'invalid') return;
    this.wantPlay = true;
    if (this.state !== 'paused' && this.state !== 'playing') return; // plays once loaded
    this.state = 'playing';
    this.anchorSim = this.displayT;
    this.anchorWall = performance.now();
    this.post({ type: 'play', epoch: this.epoch, from: this.displayT, speed: this.speed });
  }

  private pause(): void {
    this.wantPlay = false;
    if (this.state !== 'playing') return;
    this.displayT = this.currentTime(performance.now());
    this.state = 'paused';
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
    el('banner').hidden = true;
    if (this.state === 'crashed') this.startWorker();
    this.wantPlay = true;
    this.load(this.runningScenario);
  }

  private crash(message: string): void {
    this.displayT = this.currentTime(performance.now());
    this.state = 'crashed';
    this.failure = message;
    this.worker?.terminate();
    this.worker = null;
    this.banner(`${message}. The recorded rows are kept. Restart starts a fresh worker.`, true, true);
  }

  private setSpeed(s: number): void {
    const now = performance.now();
    const t = this.currentTime(now);
    this.speed = s;
    this.panel.setSpeedLabel(s);
    if (this.state === 'playing') {
      this.anchorSim = t;
      this.anchorWall = now;
      this.post({ type: 'speed', epoch: this.epoch, from: t, speed: s });
    }
  }

  /** The displayed simulated time: the playback clock, held back to the newest row received. */
  private currentTime(now: number): number {
    if (this.state !== 'playing' || !this.rows || this.rows.length === 0) return this.displayT;
    let t = this.anchorSim + ((now - this.anchorWall) / 1000) * this.speed;
    const last = this.rows.lastTime();
    if (t > last) {
      t = last;
      this.anchorSim = t;
      this.anchorWall = now;
    }
    return t;
  }

  // ---------------------------------------------------------------------------------------------
  // Frame

  private readonly frame = (): void => {
    requestAnimationFrame(this.frame);
    const start = performance.now();
    if (start - this.lastDraw < this.minFrameMs - 2) return;
    this.lastDraw = start;
    this.drawFrame(start);
    if (this.perf) performance.measure('sk-frame', { start, end: performance.now() });
  };

  private drawFrame(now: number): void {
    const rows = this.rows;
    if (!rows || rows.length === 0 || !this.info) return;
    const t = this.currentTime(now);
    if (this.state === 'playing') this.displayT = t;
    const r = rows.sample(t, this.sampleRow);
    const c = this.cols;
    const eta = this.eta;
    eta[0] = r[c.x_m]; eta[1] = r[c.y_m]; eta[2] = r[c.z_m];
    eta[3] = r[c.roll_deg] * DEG; eta[4] = r[c.pitch_deg] * DEG; eta[5] = r[c.yaw_deg] * DEG;
    const nearest = rows.indexAtOrBefore(t);
    for (let k = 0; k < this.utilisation.length; k++) {
      const tc = c[`line${k + 1}_tension_kN`], sc = c[`line${k + 1}_status`];
      const mbl = this.info.mooring!.lines[k].mbl / 1000;
      this.utilisation[k] = tc !== undefined ? r[tc] / mbl : NaN;
      this.parted[k] = sc !== undefined && nearest >= 0 && rows.get(nearest, sc) === 2 && rows.get(nearest, tc) === 0 ? 1 : 0;
    }
    const d0 = performance.now();
    this.scene.draw({ t, eta, utilisation: this.utilisation, parted: this.parted });
    if (this.perf) {
      const d1 = performance.now();
      performance.measure('sk-render', { start: d1 - this.scene.lastRenderMs, end: d1 });
      performance.measure('sk-draw', { start: d0, end: d1 });
    }
    this.frameCount++;
    if (this.firstFrameMs === null) {
      this.firstFrameMs = performance.now();
      performance.mark('sk-first-frame');
      el('viewport').dataset.firstFrame = String(Math.round(this.firstFrameMs));
    }
    if (this.frameCount % 2 === 0 || this.state !== 'playing') {
      const p0 = performance.now();
      this.plots.update(rows, t);
      if (this.perf) performance.measure('sk-plots', { start: p0, end: performance.now() });
    }
    if (now - this.hudClock > 100 || this.state !== 'playing') {
      this.hudClock = now;
      this.renderHud(t);
      this.renderProbe(t);
    }
  }

  private renderHud(t: number): void {
    const stateText = this.state === 'playing' && this.lagging ? 'playing (limited by CPU)' : this.state;
    el('sim-time').textContent = t.toFixed(2);
    el('sim-state').textContent = stateText;
    el('sim-speed').textContent = `${this.speed}x`;
    const status = el('status');
    status.dataset.state = this.state;
    status.dataset.t = String(t);
    const bearing = this.scene.viewBearing();
    el('compass-rose').style.transform = `rotate(${-bearing}rad)`;
    el('compass-ship').style.transform = `rotate(${this.eta[5] - bearing}rad)`;
    let hdg = (this.eta[5] / DEG) % 360;
    if (hdg < 0) hdg += 360;
    el('heading').textContent = `heading ${hdg.toFixed(1)} deg`;
  }

  private renderLog(): void {
    const log = el('log');
    log.replaceChildren();
    const items = [
      ...this.warnings.map((w) => `warning ${w.code}: ${w.message}`),
      ...this.events.map((e) => `t = ${e.t.toFixed(2)} s ${e.code}: ${e.message}`),
    ];
    for (const text of items.slice(-8)) {
      const li = document.createElement('li');
      li.textContent = text;
      log.appendChild(li);
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Picking

  private installPicking(): void {
    const canvas = this.scene.renderer.domElement;
    let down: { x: number; y: number } | null = null;
    canvas.addEventListener('pointerdown', (e) => { down = { x: e.clientX, y: e.clientY }; });
    canvas.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > 4) return;
      this.selection = this.scene.pick(e.clientX, e.clientY);
      el('probe').hidden = this.selection === null;
      this.renderProbe(this.displayT);
    });
  }

  private renderProbe(t: number): void {
    const sel = this.selection, rows = this.rows, info = this.info;
    const box = el('probe');
    if (!sel || !rows || !info || rows.length === 0) return;
    const lines: string[] = [];
    if (sel.kind === 'hull') {
      const r = sel.body;
      const dt = info.outputInterval;
      const p = this.pointState(rows.sample(t, new Float64Array(rows.columns)), r);
      const va = this.pointState(rows.sample(Math.max(t - dt, rows.firstTime()), new Float64Array(rows.columns)), r);
      const vb = this.pointState(rows.sample(Math.min(t + dt, rows.lastTime()), new Float64Array(rows.columns)), r);
      const span = Math.min(t + dt, rows.lastTime()) - Math.max(t - dt, rows.firstTime());
      const acc = span > 0 ? [0, 1, 2].map((i) => (vb.vel[i] - va.vel[i]) / span) : [NaN, NaN, NaN];
      const f = (v: readonly number[], d: number) => v.map((x) => x.toFixed(d).padStart(9)).join(' ');
      lines.push(`Hull point (body x fwd, y stbd, z down): ${f(r, 2)} m`);
      lines.push(`position NED (m)       ${f(p.pos, 3)}`);
      lines.push(`velocity NED (m/s)     ${f(p.vel, 4)}`);
      lines.push(`acceleration NED (m/s^2) ${f(acc, 4)}`);
      lines.push(`(t = ${t.toFixed(2)} s; acceleration by central differences of the output rows)`);
    } else {
      const m = this.scene.mooringSystem, def = info.mooring?.lines[sel.index];
      if (!m || !def) return;
      const res = m.lineResult(sel.index);
      const k = sel.index + 1, i = rows.indexAtOrBefore(t);
      const st = this.cols[`line${k}_status`];
      const status = this.parted[sel.index] ? 'parted' : st !== undefined && i >= 0 ? ['OK', 'warning', 'at or above MBL'][rows.get(i, st)] ?? '?' : '?';
      lines.push(`Line ${k}: ${def.name}`);
      if (this.parted[sel.index]) {
        lines.push('status: parted (no load)');
      } else {
        lines.push(`top tension ${(res.tension / 1000).toFixed(1)} kN  (${((100 * res.tension) / def.mbl).toFixed(1)} % of MBL ${(def.mbl / 1000).toFixed(0)} kN)`);
        lines.push(`H ${(res.hf / 1000).toFixed(1)} kN   V ${(res.vf / 1000).toFixed(1)} kN`);
        lines.push(`regime ${res.regime}   on seabed ${res.seabedLength.toFixed(1)} m of ${def.length} m`);
        lines.push(`status ${status}`);
      }
    }
    box.textContent = lines.join('\n');
  }

  /** Position and NED velocity of body point r at a row. */
  private pointState(row: Float64Array, r: readonly number[]): { pos: number[]; vel: number[] } {
    const c = this.cols;
    const phi = row[c.roll_deg] * DEG, th = row[c.pitch_deg] * DEG, psi = row[c.yaw_deg] * DEG;
    const cph = Math.cos(phi), sph = Math.sin(phi), cth = Math.cos(th), sth = Math.sin(th), cps = Math.cos(psi), sps = Math.sin(psi);
    const R = [cps * cth, -sps * cph + cps * sth * sph, sps * sph + cps * cph * sth,
      sps * cth, cps * cph + sph * sth * sps, -cps * sph + sth * sps * cph,
      -sth, cth * sph, cth * cph];
    const p = row[c.p_deg_s] * DEG, q = row[c.q_deg_s] * DEG, w_ = row[c.r_deg_s] * DEG;
    const vb = [row[c.u_m_s] + q * r[2] - w_ * r[1], row[c.v_m_s] + w_ * r[0] - p * r[2], row[c.w_m_s] + p * r[1] - q * r[0]];
    const pos = [0, 1, 2].map((i) => row[c[['x_m', 'y_m', 'z_m'][i]]] + R[3 * i] * r[0] + R[3 * i + 1] * r[1] + R[3 * i + 2] * r[2]);
    const vel = [0, 1, 2].map((i) => R[3 * i] * vb[0] + R[3 * i + 1] * vb[1] + R[3 * i + 2] * vb[2]);
    return { pos, vel };
  }

  // ---------------------------------------------------------------------------------------------
  // Export

  /** Re-runs the running scenario in a separate worker exactly as the CLI does, to the played time. */
  private exportCsv(): void {
    const rows = this.rows;
    let duration = Number(getPath(this.runningScenario, 'simulation.duration_s'));
    if (rows && rows.length > 1) {
      const i = rows.indexAtOrBefore(this.displayT);
      const t = i >= 0 ? rows.get(i, 0) : 0;
      if (t > 0) duration = t;
    }
    const command = cliCommand(duration);
    const id = ++this.exportId;
    const w = new Worker(new URL('../worker/worker.ts', import.meta.url), { type: 'module' });
    this.toast(`Exporting: running the scenario to ${duration} s as "${command}"...`);
    w.onmessage = (e: MessageEvent<FromWorker>) => {
      const msg = e.data;
      if (msg.type === 'error') { w.terminate(); this.banner(`Export failed: ${msg.message}`, false); return; }
      if (msg.type !== 'csv' || msg.id !== id) return;
      w.terminate();
      if (!msg.text) { this.banner(`Export failed: ${msg.failure}`, false); return; }
      download(CSV_FILE, msg.text, 'text/csv');
      if (msg.failure) { this.banner(`Exported ${CSV_FILE}, but the run did not finish: ${msg.failure}`, false); return; }
      this.toast(`Exported ${CSV_FILE}: identical to "npm run ${command}" with ${SCENARIO_FILE} from Download scenario JSON.`);
    };
    w.onerror = (e) => { e.preventDefault(); w.terminate(); this.banner(`Export failed: ${e.message || 'the export worker stopped (out of memory?)'}`, false); };
    w.onmessageerror = () => { w.terminate(); this.banner('Export failed: the CSV could not be passed back to the page', false); };
    const msg: ToWorker = { type: 'export', id, scenario: this.runningScenario, duration, command };
    w.postMessage(msg);
  }

  /** The rows as played (live changes included), in the CLI's CSV format. */
  private exportRecorded(): void {
    const rows = this.rows, info = this.info;
    if (!rows || !info) return;
    const parts = [csvPreamble({
      command: `seakeep browser recording (live changes included${rows.dropped ? `; the first ${rows.dropped} rows were dropped` : ''})`,
      scenario: this.runningScenario, derived: info.derived,
    }, info.channels)];
    const buf = new Float64Array(rows.columns);
    for (let i = 0; i < rows.length; i++) parts.push(csvRow(rows.row(i, buf)));
    parts.push(csvTrailer(this.warnings, this.events, this.failure));
    download('seakeep-recorded.csv', parts, 'text/csv');
  }

  // ---------------------------------------------------------------------------------------------
  // Messages

  /** The one banner: `run` marks a failure of the current run, which the next scenario clears. */
  private banner(text: string, restart: boolean, run = false): void {
    this.bannerIsRun = run;
    el('banner-text').textContent = text;
    el('banner-restart').hidden = !restart;
    el('banner').hidden = false;
  }

  private toast(text: string): void {
    const t = el('toast');
    t.textContent = text;
    t.hidden = false;
    clearTimeout((t as unknown as { _h?: number })._h);
    (t as unknown as { _h?: number })._h = window.setTimeout(() => { t.hidden = true; }, 6000);
  }

  private exposeDebug(): void {
    (window as unknown as { __seakeep: unknown }).__seakeep = {
      state: () => ({
        state: this.state, t: this.displayT, epoch: this.epoch, frames: this.frameCount, firstFrameMs: this.firstFrameMs,
        rows: this.rows?.length ?? 0, lastRowTime: this.rows?.lastTime() ?? NaN, failure: this.failure,
        pending: [...this.pending], channels: this.info?.channels ?? [], sea: this.info?.sea?.kind ?? null,
        lines: this.info?.mooring?.lines.length ?? 0,
      }),
      plotted: (channel: string) => this.plots.plotted(channel),
      scenario: () => deepClone(this.panelScenario),
      running: () => deepClone(this.runningScenario),
      analysis: () => this.analysis.debugState(),
    };
  }
}

/** Issues as one line, each with its field: 'mooring.lines[2].length_m: must be ...'. */
function issueText(issues: readonly ValidationIssue[]): string {
  return issues.map((i) => (i.path && i.path !== '(scenario)' ? `${i.path}: ${i.message}` : i.message)).join('; ');
}

function capitalise(s: string): string {
  return s.charAt(0).toUpperCase() + s.slice(1);
}
