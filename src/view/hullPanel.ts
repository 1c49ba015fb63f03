/**
 * The Hull folder (docs/hulls.md, docs/bem.md): the hull the scenario floats (vessel.hull: the
 * box, the bundled vessels.js specifications, or an uploaded STL, GDF or vessels.js JSON), its
 * hydrostatics at the floating position (from the run's worker), and Compute hydrodynamics: the
 * hull solved by Seakeep's BEM solver in a worker of its own, with a progress bar and Cancel
 * (which terminates that worker). The result is cached in IndexedDB (bemCache.ts) under the
 * SHA-256 of what determines it, and handed to the app as a database like an uploaded one, so
 * that the run, the analyses and the exports use it; on every run the folder looks the run's hull
 * up in the cache and uses what it finds, and drops a solved database that no longer fits.
 */
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import { bundledHull, hullFromFile, setUploadedHull, suggestedLoading, uploadedHull } from '../physics/hull/library.ts';
import { checkHullFileSize } from '../physics/hull/readers.ts';
import { BEM_RESOLUTIONS, DEFAULT_SOLVE_SETTINGS, type BemResolution, type HullSolveSettings } from '../physics/bem/solveSettings.ts';
import { SEAKEEP_BEM_VERSION } from '../physics/bem/version.ts';
import type { FromWorker, HullInfo, HydroUploadFile, RunInfo, ToWorker } from '../worker/protocol.ts';
import { bytesDigest, digest, getSolved, getUploadedHullFile, putSolved, putUploadedHullFile } from './bemCache.ts';
import type { Hud } from './hud.ts';
import { pickFiles } from './share.ts';
import { spawnSimWorker } from './spawnWorker.ts';
import { broadcast } from './workerPreamble.ts';
import { safeText } from '../physics/scenario/limits.ts';
import { findParam } from '../physics/scenario/sections.ts';

/** What the folder needs from the app. */
export interface HullPanelHost {
  /** The panel's scenario (what Reset would run). */
  scenario(): Record<string, unknown>;
  /** Use these database files for every run (null: none; back to the scenario's own model). */
  useDatabase(files: readonly HydroUploadFile[] | null): void;
  /** Whether the database in use came from the user's own upload (Scenario > Upload hydrodynamic database): then the folder leaves it alone. */
  userDatabase(): boolean;
  /** The uploaded hull changed: reload the run. */
  hullChanged(): void;
  readonly hud: Hud;
}

const SETTINGS_KEY = 'seakeep.bem.settings';
/** Bumped whenever a change would alter a solved database for the same inputs. */
const CACHE_FORMAT = 1;

function loadSettings(): HullSolveSettings {
  try {
    const s = JSON.parse(localStorage.getItem(SETTINGS_KEY) ?? 'null') as Partial<HullSolveSettings> | null;
    if (s && (BEM_RESOLUTIONS as readonly string[]).includes(String(s.resolution)) && typeof s.lid === 'boolean') return { resolution: s.resolution as BemResolution, lid: s.lid };
  } catch { /* defaults */ }
  return DEFAULT_SOLVE_SETTINGS;
}

/** The uploaded hull's file, registered in the page and in every worker (workerPreamble.ts). */
let uploadedFile: { name: string; bytes: ArrayBuffer; digest: string } | null = null;

const UPLOADED_FLAG = 'seakeep.hull.uploaded';

function hasUploadedHull(): boolean {
  try { return localStorage.getItem(UPLOADED_FLAG) === '1'; } catch { return false; }
}

function registerHull(file: { name: string; bytes: ArrayBuffer; digest: string } | null): void {
  uploadedFile = file;
  try { if (file) localStorage.setItem(UPLOADED_FLAG, '1'); else localStorage.removeItem(UPLOADED_FLAG); } catch { /* not kept */ }
  setUploadedHull(file ? hullFromFile(file.name, new Uint8Array(file.bytes)) : null);
  broadcast({ type: 'hull', file: file ? { name: file.name, bytes: file.bytes } : null });
}

/**
 * Before the app starts: the hull uploaded in an earlier visit (IndexedDB), so that a scenario
 * naming "uploaded" runs after a reload. Gives up after `waitMs`.
 */
export async function restoreUploadedHull(waitMs = 600): Promise<void> {
  if (!hasUploadedHull()) return;
  const stored = await Promise.race([getUploadedHullFile(), new Promise<null>((r) => setTimeout(() => r(null), waitMs))]);
  if (!stored) return;
  try {
    registerHull({ ...stored, digest: await bytesDigest(stored.bytes) });
  } catch {
    registerHull(null);
    await putUploadedHullFile(null);
  }
}

const fmt = (x: number, d = 3) => (Number.isFinite(x) ? (Number(x.toFixed(d)) + 0).toLocaleString('en-US', { maximumFractionDigits: d }) : 'n/a');
const sci = (x: number) => (Number.isFinite(x) ? x.toExponential(3) : 'n/a');

export class HullPanel {
  private readonly ui: { resolution: BemResolution; lid: boolean };
  private readonly box: HTMLElement;
  private readonly summary: HTMLElement;
  private readonly table: HTMLElement;
  private readonly progress: HTMLProgressElement;
  private readonly status: HTMLElement;
  private readonly computeButton: Controller;
  private readonly cancelButton: Controller;
  private solving: { id: number; worker: Worker; key: string; started: number } | null = null;
  private solveId = 0;
  /** The solved database the folder gave the app, and the key it was solved for. */
  private inUse: { key: string; name: string } | null = null;
  /** The key the folder last asked the app to use (also while that is in flight). */
  private syncSerial = 0;
  /** For tests: the last cache look-up and solve. */
  private readonly debug = { cacheHits: 0, solves: 0, lastKey: '', lastSeconds: NaN, state: 'idle' as string };

  constructor(private readonly folder: GUI, private readonly host: HullPanelHost) {
    this.ui = { ...loadSettings() };
    folder.domElement.dataset.folder = 'hull';
    const upload = folder.add({ upload: () => { void this.uploadHull(); } }, 'upload').name('Upload hull (STL, GDF, vessels.js JSON)');
    upload.domElement.dataset.action = 'upload-hull';
    upload.domElement.title = 'A closed hull mesh (STL binary or text, WAMIT GDF: x forward, y to port, z up, calm water z = 0 as the file places it) or a vessels.js ship specification (JSON). It becomes vessel.hull = "uploaded"; the loading is set to float it at its design draft.';
    this.box = document.createElement('div');
    this.box.className = 'sk-hull';
    this.box.id = 'hull-info';
    this.summary = document.createElement('div');
    this.summary.className = 'sk-hull-summary';
    this.table = document.createElement('table');
    this.table.className = 'sk-hull-table';
    this.table.id = 'hull-hydrostatics';
    this.box.append(this.summary, this.table);
    folder.$children.appendChild(this.box);
    const res = folder.add(this.ui, 'resolution', [...BEM_RESOLUTIONS]).name('BEM panels').onChange(() => this.saveSettings());
    res.domElement.dataset.path = 'ui.bemResolution';
    res.domElement.title = 'Panel size of the solve: coarse L/16, medium L/24, fine L/40 (the frequencies solved stop where a wavelength holds fewer than 6 panels, at most 3 rad/s).';
    const lid = folder.add(this.ui, 'lid').name('lid (irregular frequencies)').onChange(() => this.saveSettings());
    lid.domElement.dataset.path = 'ui.bemLid';
    lid.domElement.title = 'Removes the irregular frequencies with a lid in the waterplane (docs/bem.md section 4); costs its panels.';
    this.computeButton = folder.add({ compute: () => { void this.compute(); } }, 'compute').name('Compute hydrodynamics');
    this.computeButton.domElement.dataset.action = 'compute-hydro';
    this.computeButton.domElement.title = 'Solve the hull at its floating position with Seakeep\'s panel method (radiation in 6 DOF, diffraction at 12 headings, A(infinity)) in a worker; the run then uses the result, which is cached in this browser.';
    this.progress = document.createElement('progress');
    this.progress.id = 'bem-progress';
    this.progress.max = 1;
    this.progress.value = 0;
    this.progress.hidden = true;
    this.status = document.createElement('div');
    this.status.id = 'bem-status';
    this.status.className = 'sk-bem-status';
    this.status.setAttribute('role', 'status');
    this.cancelButton = folder.add({ cancel: () => this.cancel() }, 'cancel').name('Cancel');
    this.cancelButton.domElement.dataset.action = 'cancel-hydro';
    this.cancelButton.disable();
    this.computeButton.domElement.after(this.progress, this.status);
  }

  private saveSettings(): void {
    try { localStorage.setItem(SETTINGS_KEY, JSON.stringify(this.ui)); } catch { /* not kept */ }
  }

  /**
   * The loading to set with a new choice of hull (bundled or uploaded): one that floats it at its
   * design draft (suggestedLoading). The box keeps the loading as it is.
   */
  loadingFor(choice: string, scenario: Record<string, unknown>): Record<string, unknown> {
    if (choice === 'box') {
      // Back to the box: the default barge's loading (a ship's would not fit it).
      const keys = ['vessel.lightship_mass_kg', 'vessel.lightship_kg_m', 'vessel.tank_length_m', 'vessel.tank_breadth_m', 'vessel.tank_height_m', 'vessel.tank_bottom_m', 'vessel.fullness'];
      return { ...Object.fromEntries(keys.map((k) => [k, findParam(k)?.default])), 'vessel.kg_m': null };
    }
    const hull = choice === 'uploaded' ? uploadedHull() : bundledHull(choice);
    if (!hull) return {};
    const env = (scenario.environment ?? {}) as Record<string, number>;
    const s = suggestedLoading(hull, Number(env.water_density_kg_m3 ?? 1025), Number(env.gravity_m_s2 ?? 9.81));
    const { draft_m: _draft, ...values } = s;
    void _draft;
    return { ...values, 'vessel.kg_m': null };
  }

  /** The cache key of a scenario's solve: everything that changes the result. */
  private async keyOf(scenario: Record<string, unknown>, settings: HullSolveSettings): Promise<string> {
    const vessel = (scenario.vessel ?? {}) as Record<string, unknown>;
    const env = (scenario.environment ?? {}) as Record<string, unknown>;
    return digest(JSON.stringify({
      format: CACHE_FORMAT, solver: SEAKEEP_BEM_VERSION, settings: { resolution: settings.resolution, lid: settings.lid },
      hull: vessel.hull ?? 'box', upload: vessel.hull === 'uploaded' ? uploadedFile?.digest ?? null : null,
      vessel: Object.keys(vessel).sort().map((k) => [k, vessel[k]]),
      water: [env.water_depth_m, env.water_density_kg_m3, env.gravity_m_s2],
    }));
  }

  /** A run was loaded: show its hull, and use the cached database that fits it (or drop one that does not). */
  runLoaded(info: RunInfo): void {
    this.show(info.hull);
    void this.sync(info.scenario);
  }

  private async sync(scenario: Record<string, unknown>): Promise<void> {
    const serial = ++this.syncSerial;
    if (this.host.userDatabase()) return;
    const key = await this.keyOf(scenario, this.ui);
    if (serial !== this.syncSerial || this.host.userDatabase()) return;
    if (this.inUse?.key === key) return;
    const hit = await getSolved(key);
    if (serial !== this.syncSerial) return;
    if (hit) {
      this.debug.cacheHits++;
      this.inUse = { key, name: hit.name };
      this.setStatus(`Using the cached database ${hit.name} (${hit.summary}; solved in ${fmt(hit.seconds, 1)} s on ${new Date(hit.created).toLocaleString()}).`, 'cached');
      this.host.useDatabase([{ name: hit.name, bytes: hit.bytes }]);
      return;
    }
    if (this.inUse) {
      // The hull, its loading or the water changed: the database solved for the old one no longer fits.
      this.setStatus(`The database ${this.inUse.name} was solved for another hull, loading or water depth: not used. Compute hydrodynamics for this one.`, 'idle');
      this.inUse = null;
      this.host.useDatabase(null);
    }
  }

  /** The hydrostatics table of the run's hull. */
  private show(h: HullInfo | null): void {
    if (!h) { this.summary.textContent = ''; this.table.replaceChildren(); return; }
    const s = h.hydrostatics;
    this.summary.textContent = `${safeText(h.label)}: ${h.triangles.length / 9} triangles.${h.notes.length ? ` ${h.notes.map(safeText).join(' ')}` : ''}`;
    const rows: [string, string][] = [
      ['displacement', `${fmt(s.displacement_t, 1)} t`], ['volume', `${fmt(s.volume_m3, 2)} m^3`],
      ['draft at midships', `${fmt(s.draft_m)} m`], ['heel, trim', `${fmt(s.heel_deg, 2)}, ${fmt(s.trim_deg, 2)} deg`],
      ['waterplane area', `${fmt(s.waterplane_m2, 2)} m^2`], ['wetted surface', `${fmt(s.wetted_m2, 2)} m^2`],
      ['LCB, LCF (fwd of midships)', `${fmt(s.LCB_m)}, ${fmt(s.LCF_m)} m`],
      ['KB', `${fmt(s.KB_m)} m`], ['KG', `${fmt(s.KG_m)} m`], ['BM_T, BM_L', `${fmt(s.BM_T_m)}, ${fmt(s.BM_L_m, 2)} m`],
      ['KM_T', `${fmt(s.KM_T_m)} m`], ['GM_T, GM_L', `${fmt(s.GM_T_m)}, ${fmt(s.GM_L_m, 2)} m`],
      ['C33', `${sci(s.C33_N_m)} N/m`], ['C44, C55', `${sci(s.C44_N_m_rad)}, ${sci(s.C55_N_m_rad)} N m/rad`],
    ];
    const body = document.createElement('tbody');
    for (const [k, v] of rows) {
      const tr = document.createElement('tr');
      const a = document.createElement('th'), b = document.createElement('td');
      a.textContent = k; b.textContent = v;
      tr.append(a, b);
      body.append(tr);
    }
    this.table.replaceChildren(body);
  }

  private setStatus(text: string, state: string): void {
    this.status.textContent = text;
    this.status.dataset.state = state;
    this.debug.state = state;
  }

  private async compute(): Promise<void> {
    if (this.solving) return;
    const scenario = this.host.scenario();
    const settings = { ...this.ui };
    const key = await this.keyOf(scenario, settings);
    this.debug.lastKey = key;
    const hit = await getSolved(key);
    if (hit) {
      this.debug.cacheHits++;
      this.inUse = { key, name: hit.name };
      this.setStatus(`Already solved: using the cached database ${hit.name} (${hit.summary}).`, 'cached');
      this.host.useDatabase([{ name: hit.name, bytes: hit.bytes }]);
      return;
    }
    const id = ++this.solveId;
    const worker = spawnSimWorker();
    this.solving = { id, worker, key, started: performance.now() };
    this.progress.hidden = false;
    this.progress.value = 0;
    this.computeButton.disable();
    this.cancelButton.enable();
    this.setStatus('Starting the solver...', 'solving');
    worker.onmessage = (e: MessageEvent<FromWorker>) => this.onMessage(e.data);
    worker.onerror = (e) => { e.preventDefault(); this.finish(`the solver's worker stopped: ${e.message || 'out of memory?'}`); };
    worker.postMessage({ type: 'bem-solve', id, scenario, settings } satisfies ToWorker);
  }

  private onMessage(msg: FromWorker): void {
    const s = this.solving;
    if (!s) return;
    switch (msg.type) {
      case 'bem-progress':
        if (msg.id !== s.id) return;
        this.progress.value = msg.total > 0 ? msg.done / msg.total : 0;
        this.setStatus(`Solving: ${msg.done} of ${msg.total} frequencies (${msg.stage}), ${fmt(msg.seconds, 1)} s...`, 'solving');
        return;
      case 'bem-result': {
        if (msg.id !== s.id) return;
        const summary = `${msg.panels} hull panels${msg.lidPanels ? ` + ${msg.lidPanels} lid` : ''}, ${msg.frequencies} frequencies, ${msg.headings} headings`;
        this.debug.solves++;
        this.debug.lastSeconds = msg.seconds;
        this.finish(null);
        this.inUse = { key: s.key, name: msg.name };
        void putSolved(s.key, { name: msg.name, bytes: msg.bytes.slice(0), created: Date.now(), seconds: msg.seconds, summary });
        this.setStatus(`Solved in ${fmt(msg.seconds, 1)} s (${summary}): the run restarts with ${msg.name}.${msg.warnings.length ? ` Warnings: ${msg.warnings.map(safeText).join(' ')}` : ''}`, 'done');
        this.host.useDatabase([{ name: msg.name, bytes: msg.bytes }]);
        return;
      }
      case 'bem-error':
        if (msg.id !== s.id) return;
        this.finish(msg.message);
        return;
      case 'error':
        this.finish(msg.message);
        return;
      default:
        return; // other workers' messages
    }
  }

  private finish(failure: string | null): void {
    this.solving?.worker.terminate();
    this.solving = null;
    this.progress.hidden = failure === null ? true : this.progress.hidden;
    this.computeButton.enable();
    this.cancelButton.disable();
    if (failure !== null) {
      this.progress.hidden = true;
      this.setStatus(`Not solved: ${safeText(failure)}`, 'failed');
    }
  }

  private cancel(): void {
    if (!this.solving) return;
    this.solving.worker.terminate();
    this.solving = null;
    this.progress.hidden = true;
    this.computeButton.enable();
    this.cancelButton.disable();
    this.setStatus('Cancelled: nothing was stored; the run goes on as it was.', 'cancelled');
  }

  private async uploadHull(): Promise<void> {
    const [f] = await pickFiles('.stl,.gdf,.json,model/stl,application/json');
    if (!f) return;
    try {
      checkHullFileSize(f.name, f.size);
      const bytes = await f.arrayBuffer();
      const file = { name: f.name, bytes, digest: await bytesDigest(bytes) };
      const hull = hullFromFile(f.name, new Uint8Array(bytes));
      registerHull(file);
      void putUploadedHullFile({ name: f.name, bytes });
      this.host.hud.success(`Hull ${safeText(hull.label)} uploaded (${hull.notes.length ? hull.notes.map(safeText).join(' ') : 'checked: watertight, consistent normals'}): vessel.hull = "uploaded".`);
      this.host.hullChanged();
    } catch (e) {
      this.host.hud.banner(`Hull refused: ${safeText(e instanceof Error ? e.message : String(e))}`, 'refusal');
    }
  }

  debugState(): Record<string, unknown> {
    return { ...this.debug, inUse: this.inUse?.name ?? null, solving: this.solving !== null, progress: this.progress.hidden ? null : this.progress.value, status: this.status.textContent, settings: { ...this.ui } };
  }
}
