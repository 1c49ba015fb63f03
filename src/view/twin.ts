/**
 * The twin view (docs/twin.md): a lil-gui folder "Twin (measured record)" and an overlay. Load a
 * record (a file, or a shipped example in one click), correct the channel map guessed from its
 * header in a table, apply it (the record goes into the scenario and the run restarts from it: the
 * measured initial state of a decay, the measured sea of a wave record), see the measured channels
 * over the simulated ones on the plots, compare (window, time offset, metrics, the decay analysis),
 * calibrate in a worker of its own with a progress bar and Cancel, see before and after, and apply,
 * download or share the calibrated scenario. Parsing, comparison and calibration run in the worker
 * (src/worker/twin.ts) with the CLI's code; a calibration's runs in a small pool of twin workers
 * side by side (twinPool.ts) where the machine has the cores and the runs are long; here only the overlay's timing
 * (twin/window.ts) and the map's checks, which build no simulation. Nothing is inserted as HTML
 * (textContent only).
 */
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import uPlot from 'uplot';
import type { FromWorker, TwinCalibrationData, TwinComparisonData, TwinPort, TwinRecordData, TwinSeriesData, ToWorker } from '../worker/protocol.ts';
import { MAX_RECORD_FILE_BYTES, MAX_URL_PAYLOAD_CHARS, safeText } from '../physics/scenario/limits.ts';
import { applyMap, FIXED_CHANNELS, quantityOf, simColumnOf, UNIT_FACTORS, type MapEntry } from '../physics/twin/channels.ts';
import { mappedRecordOf, measuredOf, measuredSectionFrom } from '../physics/twin/scenario.ts';
import { decayChannelOf, runStartOf, windowOf } from '../physics/twin/window.ts';
import type { MeasuredSeries } from './plots.ts';
import { xAxis, yAxis } from './axes.ts';
import { download, hashOf, pickFiles, toBase64Url } from './share.ts';
import { spawnSimWorker } from './spawnWorker.ts';
import { twinPoolSize, TwinWorkerPool, type PoolWorker } from './twinPool.ts';

/** What the view needs from the page. */
export interface TwinHost {
  /** The panel's scenario (a copy). */
  scenario(): Record<string, unknown>;
  /** Checks the scenario (in the worker), then takes it into the panel and runs it from its start; `done(false)`: refused (the page's banner) or cancelled. */
  adopt(scenario: Record<string, unknown>, label: string, done?: (accepted: boolean) => void): void;
  /** The measured channels drawn over the simulated ones (empty: none). */
  setMeasured(series: MeasuredSeries[]): void;
  toast(text: string): void;
  banner(text: string): void;
  /** A preset's scenario (the examples start from one). */
  preset(name: string): Record<string, unknown> | null;
}

/** A shipped example: the record, the scenario it goes with, its map and the fields a first fit takes. */
interface Example {
  readonly name: string;
  readonly load: () => Promise<string>;
  readonly base: (host: TwinHost) => Record<string, unknown> | null;
  readonly map: readonly MapEntry[];
  readonly fits: string;
}

const e = (channel: string, column: string, unit: string, flip = false): MapEntry => ({ channel, column, unit, flip });

export const EXAMPLES: Readonly<Record<string, Example>> = {
  'roll-decay': {
    name: 'roll-decay.csv',
    load: async () => (await import('../../examples/twin/roll-decay.csv?raw')).default,
    base: (h) => h.preset('free-roll'),
    map: [e('time', 'Time [s]', 's'), e('roll', 'Roll [rad]', 'rad', true), e('sway', 'Sway [m]', 'm', true), e('heave', 'Heave [mm]', 'mm', true)],
    fits: 'damping.b44_N_m_s, damping.b44_quadratic_N_m_s2, vessel.r44_m',
  },
  'wave-response': {
    name: 'wave-response.csv',
    load: async () => (await import('../../examples/twin/wave-response.csv?raw')).default,
    base: (h) => { const s = h.preset('wave-mooring'); if (s) s.sea = { ...(s.sea as object), direction_deg: 90 }; return s; },
    map: [e('time', 'time (s)', 's'), e('eta', 'wave elevation (cm)', 'cm'), e('heave', 'heave (m)', 'm', true), e('roll', 'roll (deg)', 'deg'), e('sway', 'sway (m)', 'm')],
    fits: 'vessel.kg_m, damping.roll_damping_ratio',
  },
};

const LABELS: Readonly<Record<string, string>> = { surge: 'surge x', sway: 'sway y', heave: 'heave z', roll: 'roll', pitch: 'pitch', yaw: 'yaw', eta: 'elevation' };

function el(tag: string, className: string, parent?: HTMLElement): HTMLElement {
  const x = document.createElement(tag);
  if (className) x.className = className;
  parent?.appendChild(x);
  return x;
}

const num = (v: number | null | undefined, d = 4) => (v === null || v === undefined || !Number.isFinite(v) ? 'n/a' : Math.abs(v) >= 1e5 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(3) : v.toFixed(d));

export interface TwinDebugState {
  readonly record: { file: string; rows: number; columns: string[]; badCells: number } | null;
  readonly map: MapEntry[];
  readonly running: string | null;
  readonly fraction: number;
  readonly progressText: string;
  readonly error: string | null;
  readonly comparison: { kind: string; window: readonly [number, number]; offset: number; metrics: Record<string, Record<string, number | null>> } | null;
  readonly calibration: { parameters: Record<string, { initial: number; value: number; std: number | null }>; before: Record<string, Record<string, number | null>>; after: Record<string, Record<string, number | null>>; runs: number; converged: boolean } | null;
  readonly overlay: string[];
  readonly progressSeen: number[];
  readonly calibratedScenario: Record<string, unknown> | null;
  /**
   * The last calibration's pool: the size offered (navigator.hardwareConcurrency, at most 4 and the
   * fitted fields), whether the calibrating worker used it (its runs long enough) and each pool worker's runs.
   */
  readonly pool: { readonly size: number; readonly used: boolean; readonly runsByWorker: number[] };
}

export class TwinView {
  private worker: Worker | null = null;
  /** The calibration's pool of twin workers (started when the calibrating worker asks: 'twin-pool'). */
  private readonly pool = new TwinWorkerPool(() => spawnSimWorker() as unknown as PoolWorker, () => {
    const c = new MessageChannel();
    return { port1: c.port1 as unknown as TwinPort, port2: c.port2 as unknown as TwinPort };
  });
  /** The pool offered to the current or last calibration. */
  private poolSize = 1;
  private id = 0;
  private running: { id: number; kind: 'parse' | 'compare' | 'calibrate' } | null = null;
  private record: TwinRecordData | null = null;
  private map: MapEntry[] = [];
  /** The scenario the record goes with (an example's preset), else the panel's. */
  private base: Record<string, unknown> | null = null;
  private comparison: TwinComparisonData | null = null;
  private calibration: TwinCalibrationData | null = null;
  private fraction = 0;
  private error: string | null = null;
  private lineNames: string[] = [];
  private overlayColumns: string[] = [];
  private readonly progressSeen: number[] = [];
  private applyAfterCompare = false;
  /** An applied scenario being checked and loaded: the toast to show once its run has loaded (null: none). */
  private applying: string | null = null;
  private readonly ui = { window: '', offset: '', fits: EXAMPLES['roll-decay'].fits, maxIterations: '30' };
  private readonly buttons: Record<string, Controller> = {};
  private readonly box: HTMLElement;
  private readonly title: HTMLElement;
  private readonly progress: HTMLProgressElement;
  private readonly progressText: HTMLElement;
  private readonly status: HTMLElement;
  private readonly mapBox: HTMLElement;
  private readonly tables: HTMLElement;
  private readonly chartBox: HTMLElement;
  private readonly extinctionBox: HTMLElement;
  private charts: uPlot[] = [];

  constructor(gui: GUI, private readonly host: TwinHost) {
    const f = gui.addFolder('Twin (measured record)');
    f.domElement.dataset.folder = 'twin';
    const act = (name: string, label: string, fn: () => void, title: string) => {
      const c = f.add({ [name]: fn }, name).name(label);
      c.domElement.dataset.action = `twin-${name}`;
      c.domElement.title = title;
      this.buttons[name] = c;
      return c;
    };
    const text = (key: keyof typeof this.ui, label: string, title: string) => {
      const c = f.add(this.ui, key).name(label);
      c.domElement.dataset.path = `twin.${key}`;
      c.domElement.title = title;
      return c;
    };
    act('load', 'Load record file...', () => { void this.loadFile(); }, `A delimited table (comma, semicolon, tab or whitespace; # comments; units in [ ] or ( ) in the names) or OpenFAST .out text, at most ${MAX_RECORD_FILE_BYTES / 1048576} MiB.`);
    act('exampleDecay', 'Example: roll decay', () => { void this.loadExample('roll-decay'); }, 'The shipped roll-decay record of the barge (docs/twin.md: made with hidden damping and inertia), with the free-roll preset.');
    act('exampleWaves', 'Example: wave response', () => { void this.loadExample('wave-response'); }, 'The shipped 600 s record of the moored barge in a beam sea, with its wave elevation (docs/twin.md), with the wave-mooring preset.');
    act('map', 'Edit channel map', () => this.showMap(), 'The table of the record\'s columns: channel, unit and sign of each (guessed from the header).');
    text('window', 'window T0:T1 (s, record time)', 'Record time compared and fitted; empty: automatic (a decay from its first complete half cycle, a wave record after the ramp and a minute).');
    text('offset', 'time offset (s)', 'The measured sample at record time t is compared with the run at t - start - offset; empty: automatic (0 for a decay, cross-correlation for a wave record).');
    act('apply', 'Apply record', () => this.applyRecord(), 'Put the record and its map in the scenario and restart the run from it (the measured initial state, or the measured sea).');
    act('compare', 'Compare', () => this.compare(), 'Metrics of the running scenario against its record: relative L2, Sprague-Geers, R^2, decay period and damping.');
    text('fits', 'fit fields (PATH[=LO:HI], ...)', 'Live numeric scenario fields to fit, separated by commas, each within its range or LO:HI (docs/twin.md).');
    text('maxIterations', 'max iterations', 'Levenberg-Marquardt iterations at most (1 to 1000).');
    act('calibrate', 'Calibrate', () => this.calibrate(), 'Fit the fields to the record in a worker (each residual a run of the scenario); progress and Cancel here.');
    act('cancel', 'Cancel', () => this.cancel(), 'Stop the comparison or calibration.');
    act('applyCalibrated', 'Apply calibrated', () => this.applyCalibrated(), 'Run the calibrated scenario (the fitted values, the record, its window and offset).');
    act('downloadCalibrated', 'Download calibrated scenario', () => this.downloadCalibrated(), 'seakeep-calibrated.json: the calibrated scenario (npm run simulate -- compare FILE, or calibrate FILE --fit ...).');
    act('shareCalibrated', 'Copy calibrated link', () => { void this.shareCalibrated(); }, 'A link that holds the calibrated scenario (its record included), when it fits a link.');
    act('show', 'Show twin overlay', () => { this.box.hidden = false; }, 'Bring back the twin\'s overlay (the map, the metrics, the charts) after Close.');
    f.close();
    this.box = el('div', '', document.body);
    this.box.id = 'twin';
    this.box.hidden = true;
    const head = el('div', 'sk-an-head', this.box);
    this.title = el('span', 'sk-an-title', head);
    const close = el('button', '', head) as HTMLButtonElement;
    close.type = 'button';
    close.textContent = 'Close';
    close.dataset.action = 'twin-close';
    close.addEventListener('click', () => { this.box.hidden = true; });
    const prog = el('div', 'sk-an-progress', this.box);
    this.progress = el('progress', '', prog) as HTMLProgressElement;
    this.progress.id = 'twin-progress';
    this.progress.max = 1;
    this.progress.value = 0;
    this.progressText = el('span', '', prog);
    this.progressText.id = 'twin-progress-text';
    this.status = el('div', 'sk-an-status', this.box);
    this.status.id = 'twin-status';
    this.mapBox = el('div', 'sk-twin-map', this.box);
    this.tables = el('div', '', this.box);
    this.chartBox = el('div', 'sk-an-chart', this.box);
    this.chartBox.id = 'twin-chart';
    this.extinctionBox = el('div', 'sk-an-chart', this.box);
    this.extinctionBox.id = 'twin-extinction';
    this.updateButtons();
  }

  // ---------------------------------------------------------------------------------------------
  // The worker

  private ensureWorker(): Worker {
    if (this.worker) return this.worker;
    const w = spawnSimWorker();
    w.onmessage = (ev: MessageEvent<FromWorker>) => this.onMessage(ev.data);
    w.onerror = (ev) => { ev.preventDefault(); this.dropWorker(); this.finish(`the twin's worker stopped: ${ev.message || 'unknown error'}`); };
    this.worker = w;
    return w;
  }

  private dropWorker(): void { this.worker?.terminate(); this.worker = null; this.pool.close(); }

  /** The calibrating worker asks for the pool: start it and hand over its ports. */
  private openPool(id: number, size: number): void {
    const ports = this.pool.open(Math.max(1, Math.min(size, this.poolSize)), (message) => {
      if (this.running?.id !== id) return;
      this.worker?.postMessage({ type: 'cancel-analysis', id } satisfies ToWorker);
      this.pool.close();
      this.finish(message);
    });
    this.worker?.postMessage({ type: 'twin-ports', id, ports } satisfies ToWorker, ports as unknown as Transferable[]);
  }

  private start(kind: 'parse' | 'compare' | 'calibrate', msg: (id: number) => ToWorker, transfer: Transferable[] = []): void {
    const id = ++this.id;
    this.running = { id, kind };
    this.error = null;
    this.setProgress(0, kind === 'calibrate' ? 'starting' : '');
    this.box.hidden = false;
    this.box.dataset.state = 'running';
    this.updateButtons();
    this.ensureWorker().postMessage(msg(id), transfer);
  }

  private finish(error: string | null): void {
    this.running = null;
    this.error = error;
    this.box.dataset.state = error ? 'error' : 'done';
    if (error) this.status.textContent = error;
    this.updateButtons();
  }

  private cancel(): void {
    if (!this.running) return;
    const id = this.running.id;
    this.worker?.postMessage({ type: 'cancel-analysis', id } satisfies ToWorker);
    this.pool.close();
    // A run in progress finishes first; a long one (a 600 s wave run) is cut by a fresh worker.
    setTimeout(() => { if (this.running?.id === id) { this.dropWorker(); this.finish('cancelled'); } }, 3000);
  }

  private setProgress(f: number, text: string): void {
    this.fraction = f;
    this.progress.value = f;
    this.progress.dataset.fraction = String(f);
    this.progressText.textContent = text || `${Math.round(100 * f)} %`;
  }

  private onMessage(msg: FromWorker): void {
    switch (msg.type) {
      case 'analysis-progress':
        if (!this.running || msg.id !== this.running.id) return;
        this.progressSeen.push(msg.fraction);
        if (msg.twin) {
          this.setProgress(msg.fraction, `${Math.round(100 * msg.fraction)} % · iteration ${msg.twin.iteration}, ${msg.twin.runs} runs, cost ${Number.isFinite(msg.twin.cost) ? msg.twin.cost.toExponential(3) : '-'}`);
        } else this.setProgress(msg.fraction, '');
        return;
      case 'analysis-result': {
        if (!this.running || msg.id !== this.running.id) return;
        const r = msg.result;
        this.pool.close();
        this.setProgress(1, '100 %');
        this.finish(null);
        if (r.kind === 'twin-record') this.recordLoaded(r.record);
        else if (r.kind === 'twin-compare') this.compared(r.comparison);
        else if (r.kind === 'twin-calibrate') this.calibrated(r.calibration);
        return;
      }
      case 'analysis-error':
        if (!this.running || msg.id !== this.running.id) return;
        this.pool.close();
        this.finish(msg.cancelled ? 'cancelled' : msg.message);
        return;
      case 'twin-pool':
        if (!this.running || msg.id !== this.running.id || this.running.kind !== 'calibrate') return;
        this.openPool(msg.id, msg.size);
        return;
      default:
        return; // playback and export messages are not this worker's
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Loading a record and its map

  private async loadFile(): Promise<void> {
    const picked = await pickFiles('.csv,.txt,.tsv,.dat,.out,text/csv,text/plain');
    const f = picked[0];
    if (!f) return;
    if (f.size > MAX_RECORD_FILE_BYTES) {
      this.host.banner(`${safeText(f.name)} was not loaded: ${f.size} bytes, beyond the limit of a record file, ${MAX_RECORD_FILE_BYTES} bytes (${MAX_RECORD_FILE_BYTES / 1048576} MiB): shorten or decimate it`);
      return;
    }
    let text: string;
    try { text = await f.text(); } catch { this.host.banner(`${safeText(f.name)} could not be read`); return; }
    this.base = null;
    this.exampleMap = null;
    this.parse(f.name, text);
  }

  private exampleMap: readonly MapEntry[] | null = null;

  private async loadExample(key: keyof typeof EXAMPLES): Promise<void> {
    const ex = EXAMPLES[key];
    const text = await ex.load();
    this.base = ex.base(this.host);
    this.exampleMap = ex.map;
    this.ui.fits = ex.fits;
    this.refreshControllers();
    this.parse(ex.name, text);
  }

  private parse(name: string, text: string): void {
    this.record = null;
    this.comparison = null;
    this.calibration = null;
    this.title.textContent = `Twin: ${name}`;
    this.status.textContent = 'Reading the record in a worker...';
    this.start('parse', (id) => ({ type: 'twin-parse', id, name, text }));
  }

  private recordLoaded(r: TwinRecordData): void {
    this.record = r;
    this.map = (this.exampleMap ?? r.guessed).map((x) => ({ ...x }));
    this.status.textContent = `${r.file}: ${r.rows} rows, ${r.columns.length} columns (${r.format === 'openfast' ? 'OpenFAST .out' : `${r.delimiter}-separated`}), ${r.badCells} bad cell${r.badCells === 1 ? '' : 's'}.`
      + ` The map is ${this.exampleMap ? 'the example\'s' : 'guessed from the header'}: check each column's channel, unit and sign, then Apply record.${r.notes.length ? ` ${r.notes.join('; ')}.` : ''}`;
    this.showMap();
    this.updateButtons();
  }

  /** Every channel a column may be mapped to (the run's line names for tensions). */
  private channelOptions(): string[] {
    return ['', ...FIXED_CHANNELS, ...this.lineNames.map((n) => `tension:${n}`)];
  }

  private showMap(): void {
    const r = this.record;
    this.box.hidden = false;
    this.mapBox.replaceChildren();
    if (!r) { this.status.textContent = 'Load a record first (a file or an example).'; return; }
    const table = el('table', 'sk-an-table', this.mapBox) as HTMLTableElement;
    table.id = 'twin-map';
    const head = el('tr', '', el('thead', '', table));
    for (const h of ['column (header unit)', 'channel', 'unit', 'flip sign']) el('th', '', head).textContent = h;
    const body = el('tbody', '', table);
    r.columns.forEach((col, i) => {
      const tr = el('tr', '', body);
      tr.dataset.column = col.name;
      el('td', '', tr).textContent = `${col.name}${col.unit ? '' : ' (no unit)'}${r.badCellsByColumn[i] ? `, ${r.badCellsByColumn[i]} bad` : ''}`;
      const entry = this.map.find((m) => m.column === col.name);
      const chSel = el('select', '', el('td', '', tr)) as HTMLSelectElement;
      chSel.dataset.role = 'channel';
      for (const o of this.channelOptions()) {
        const opt = el('option', '', chSel) as HTMLOptionElement;
        opt.value = o;
        opt.textContent = o || '(not used)';
      }
      chSel.value = entry?.channel ?? '';
      const unitSel = el('select', '', el('td', '', tr)) as HTMLSelectElement;
      unitSel.dataset.role = 'unit';
      const flip = el('input', '', el('td', '', tr)) as HTMLInputElement;
      flip.type = 'checkbox';
      flip.dataset.role = 'flip';
      flip.checked = entry?.flip ?? false;
      const fillUnits = () => {
        const q = quantityOf(chSel.value);
        unitSel.replaceChildren();
        for (const u of q ? Object.keys(UNIT_FACTORS[q]) : []) {
          const opt = el('option', '', unitSel) as HTMLOptionElement;
          opt.value = u;
          opt.textContent = u;
        }
        const m = this.map.find((x) => x.column === col.name);
        unitSel.value = m && q && Object.hasOwn(UNIT_FACTORS[q], m.unit) ? m.unit : col.unit && q && Object.hasOwn(UNIT_FACTORS[q], col.unit) ? col.unit : (unitSel.options[0]?.value ?? '');
        unitSel.disabled = !q;
        flip.disabled = !q || chSel.value === 'time';
      };
      const commit = () => {
        this.map = this.map.filter((x) => x.column !== col.name && x.channel !== chSel.value);
        if (chSel.value) this.map.push({ channel: chSel.value, column: col.name, unit: unitSel.value, flip: flip.checked && chSel.value !== 'time' });
        this.checkMapShown();
      };
      chSel.addEventListener('change', () => { fillUnits(); commit(); this.showMap(); });
      unitSel.addEventListener('change', commit);
      flip.addEventListener('change', commit);
      fillUnits();
    });
    this.checkMapShown();
  }

  /** The map's problems (the core's checks), shown under the table; null when it can be applied. */
  private checkMapShown(): string | null {
    const r = this.record;
    if (!r) return 'no record';
    let note = this.mapBox.querySelector('.sk-error') as HTMLElement | null;
    if (!note) { note = el('div', 'sk-error', this.mapBox); note.setAttribute('role', 'alert'); }
    const applied = applyMap(r.file, r.columns.map((c) => c.name), r.data, this.map);
    note.textContent = applied.ok ? '' : applied.message;
    return applied.ok ? null : applied.message;
  }

  private refreshControllers(): void {
    for (const c of Object.values(this.buttons)) c.updateDisplay();
    const root = this.buttons.load.parent;
    for (const c of root.controllers) c.updateDisplay();
  }

  private updateButtons(): void {
    const busy = this.running !== null;
    const set = (k: string, on: boolean) => { if (on) this.buttons[k]?.enable(); else this.buttons[k]?.disable(); };
    for (const k of ['load', 'exampleDecay', 'exampleWaves']) set(k, !busy);
    set('map', this.record !== null);
    set('apply', !busy && this.record !== null);
    set('compare', !busy);
    set('calibrate', !busy);
    set('cancel', busy);
    for (const k of ['applyCalibrated', 'downloadCalibrated', 'shareCalibrated']) set(k, !busy && this.calibration !== null);
  }

  // ---------------------------------------------------------------------------------------------
  // Window and offset fields

  private windowField(): [number, number] | null | 'bad' {
    const t = this.ui.window.trim();
    if (t === '') return null;
    const m = /^\s*([-+]?\d*\.?\d+(?:[eE][-+]?\d+)?)\s*:\s*([-+]?\d*\.?\d+(?:[eE][-+]?\d+)?)\s*$/.exec(t);
    if (!m || !(Number(m[2]) > Number(m[1]))) { this.host.toast('window must be T0:T1 in seconds of record time, T1 > T0 (empty: automatic)'); return 'bad'; }
    return [Number(m[1]), Number(m[2])];
  }

  private offsetField(): number | null | 'bad' {
    const t = this.ui.offset.trim();
    if (t === '') return null;
    if (!/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t)) { this.host.toast('time offset must be a number of seconds (empty: automatic)'); return 'bad'; }
    return Number(t);
  }

  /** The panel's scenario (or the example's) with the loaded record, its map, window and offset. */
  private scenarioWithRecord(): Record<string, unknown> | null {
    const r = this.record;
    if (!r) return null;
    const problem = this.checkMapShown();
    if (problem) { this.box.hidden = false; this.status.textContent = `The map cannot be applied: ${problem}`; return null; }
    const win = this.windowField(), off = this.offsetField();
    if (win === 'bad' || off === 'bad') return null;
    const s = this.base ? JSON.parse(JSON.stringify(this.base)) as Record<string, unknown> : this.host.scenario();
    s.measured = measuredSectionFrom(r.file, r.format, r.columns.map((c) => c.name), r.data, this.map, { window_s: win, time_offset_s: off });
    return s;
  }

  // ---------------------------------------------------------------------------------------------
  // Apply, compare, calibrate

  /** Puts the record in the scenario: the worker resolves the run (initial state, measured sea, window, offset), then it runs. */
  private applyRecord(): void {
    const s = this.scenarioWithRecord();
    if (!s || this.running) return;
    this.applyAfterCompare = true;
    this.status.textContent = 'Preparing the run beside the record (the measured initial state or sea, the window and the time offset)...';
    this.start('compare', (id) => ({ type: 'twin-compare', id, scenario: s }));
  }

  private compare(): void {
    if (this.running) return;
    const s = this.host.scenario();
    if (!s.measured) { this.box.hidden = false; this.status.textContent = 'The running scenario has no measured record: load one and Apply record.'; return; }
    const win = this.windowField(), off = this.offsetField();
    if (win === 'bad' || off === 'bad') return;
    const m = { ...(s.measured as Record<string, unknown>) };
    if (win !== null) m.window_s = win;
    if (off !== null) m.time_offset_s = off;
    s.measured = m;
    this.applyAfterCompare = false;
    this.title.textContent = 'Twin: comparison';
    this.status.textContent = 'Running the scenario beside its record in a worker...';
    this.start('compare', (id) => ({ type: 'twin-compare', id, scenario: s }));
  }

  private compared(c: TwinComparisonData): void {
    this.comparison = c;
    if (this.applyAfterCompare) {
      this.applyAfterCompare = false;
      this.adoptThen(c.scenario, 'twin', `The record is in the scenario: the run ${c.kind === 'decay' ? `starts at record time ${c.window_s[0].toFixed(2)} s from the measured state` : 'is in the measured sea'}; the measured channels are drawn dashed over the simulated ones.`);
    }
    this.mapBox.replaceChildren();
    this.title.textContent = `Twin: ${c.kind} record, window ${c.window_s[0].toFixed(2)}-${c.window_s[1].toFixed(2)} s`;
    this.status.textContent = `Time offset ${c.time_offset_s.toFixed(3)} s (${c.offset_source}${c.align_channel ? `, ${c.align_channel}` : ''}); the run starts at record time ${c.run_start_s.toFixed(2)} s.`
      + `${c.failure ? ` The run failed: ${c.failure}.` : ''}${c.warnings.length ? ` ${c.warnings.join(' ')}` : ''}`;
    this.renderMetrics([['', c.metrics]]);
    this.renderSeries(c.series, c.kind, false);
    this.renderExtinction(c);
  }

  private calibrate(): void {
    if (this.running) return;
    const s = this.host.scenario();
    if (!s.measured) { this.box.hidden = false; this.status.textContent = 'The running scenario has no measured record: load one and Apply record.'; return; }
    const fits = this.ui.fits.split(',').map((x) => x.trim()).filter((x) => x.length > 0);
    const max = Number(this.ui.maxIterations);
    if (fits.length === 0) { this.host.toast('name at least one field to fit'); return; }
    if (!(Number.isInteger(max) && max >= 1 && max <= 1000)) { this.host.toast('max iterations must be a whole number from 1 to 1000'); return; }
    this.title.textContent = `Twin: calibrating ${fits.join(', ')}`;
    this.status.textContent = 'Calibrating in a worker: each residual is a run of the scenario...';
    this.progressSeen.length = 0;
    // Side by side in a pool where the machine has the cores (at most one worker per fitted field).
    this.poolSize = twinPoolSize(navigator.hardwareConcurrency, fits.length);
    this.start('calibrate', (id) => ({ type: 'twin-calibrate', id, scenario: s, fits, maxIterations: max, pool: this.poolSize }));
  }

  private calibrated(c: TwinCalibrationData): void {
    this.calibration = c;
    this.updateButtons();
    this.title.textContent = `Twin: calibrated (${c.converged ? 'converged' : 'NOT converged'})`;
    this.status.textContent = `${c.message}; ${c.iterations} iterations, ${c.runs} runs; cost ${num(c.cost_before)} -> ${num(c.cost_after)}.${c.warnings.length ? ` ${c.warnings.join(' ')}` : ''}`;
    this.tables.replaceChildren();
    const pt = el('table', 'sk-an-table', this.tables) as HTMLTableElement;
    pt.id = 'twin-parameters';
    const head = el('tr', '', el('thead', '', pt));
    for (const h of ['field', 'initial', 'fitted', 'std', 'flags']) el('th', '', head).textContent = h;
    const body = el('tbody', '', pt);
    for (const [path, p] of Object.entries(c.parameters)) {
      const tr = el('tr', '', body);
      const flags = [p.at_bound ? `at ${p.at_bound} bound` : '', ...p.correlated_with.map((x) => `|r| ${Math.abs(x.r).toFixed(3)} with ${x.path}`)].filter(Boolean).join('; ');
      for (const v of [path, num(p.initial, 5), num(p.value, 5), num(p.std, 5), flags || 'identifiable']) el('td', '', tr).textContent = v;
    }
    this.renderMetrics([['before ', c.metrics.before], ['after ', c.metrics.after]], false);
    this.renderSeries(c.series, c.kind, true);
    this.extinctionBox.replaceChildren();
  }

  private applyCalibrated(): void {
    const c = this.calibration;
    if (!c) return;
    this.adoptThen(c.scenario, 'calibrated', 'The calibrated scenario runs: the measured channels are drawn over it.');
  }

  /** Adopts a scenario; the toast once its run has loaded (runLoaded); until then the view reports it as running 'apply'. */
  private adoptThen(scenario: Record<string, unknown>, label: string, toast: string): void {
    this.applying = toast;
    this.host.adopt(scenario, label, (accepted) => { if (!accepted) this.applying = null; });
  }

  private downloadCalibrated(): void {
    if (this.calibration) download('seakeep-calibrated.json', `${JSON.stringify(this.calibration.scenario, null, 2)}\n`, 'application/json');
  }

  private async shareCalibrated(): Promise<void> {
    const c = this.calibration;
    if (!c) return;
    const payload = toBase64Url(JSON.stringify(c.scenario));
    if (payload.length > MAX_URL_PAYLOAD_CHARS) {
      this.host.toast(`The calibrated scenario with its record is ${payload.length} characters as a link, beyond the ${MAX_URL_PAYLOAD_CHARS} a link holds: download it instead.`);
      return;
    }
    const url = `${location.origin}${location.pathname}${location.search}${hashOf(c.scenario)}`;
    try { await navigator.clipboard.writeText(url); this.host.toast('Link copied: it holds the calibrated scenario and its record.'); } catch { this.host.toast('The clipboard refused the link.'); }
  }

  // ---------------------------------------------------------------------------------------------
  // Output

  private renderMetrics(sets: [string, Record<string, Record<string, number | null>>][], clear = true): void {
    if (clear) this.tables.replaceChildren();
    const t = el('table', 'sk-an-table', this.tables) as HTMLTableElement;
    t.id = clear ? 'twin-metrics' : 'twin-metrics-before-after';
    const cols = ['rel_l2', 'sprague_geers_m', 'sprague_geers_p', 'sprague_geers_c', 'r2', 'period_measured_s', 'period_simulated_s', 'damping_ratio_measured', 'damping_ratio_simulated'];
    const names = ['rel. L2', 'S-G M', 'S-G P', 'S-G C', 'R^2', 'T meas. (s)', 'T sim. (s)', 'zeta meas.', 'zeta sim.'];
    const head = el('tr', '', el('thead', '', t));
    for (const h of ['channel', ...names]) el('th', '', head).textContent = h;
    const body = el('tbody', '', t);
    for (const [label, m] of sets) {
      for (const [ch, row] of Object.entries(m)) {
        const tr = el('tr', '', body);
        el('td', '', tr).textContent = `${label}${ch}`;
        for (const k of cols) el('td', '', tr).textContent = k in row ? num(row[k], k.startsWith('period') ? 3 : 4) : '';
      }
    }
  }

  private destroyCharts(): void {
    for (const c of this.charts) c.destroy();
    this.charts = [];
    this.chartBox.replaceChildren();
  }

  private width(): number { return Math.max(300, (this.box.clientWidth || 560) - 16); }

  /** The fitted (or decaying) channel: measured, simulated before, and after a calibration. */
  private renderSeries(series: readonly TwinSeriesData[], kind: string, after: boolean): void {
    this.destroyCharts();
    const main = series.find((s) => s.channel === 'roll') ?? series.find((s) => s.channel !== 'eta') ?? series[0];
    if (!main) return;
    const n = main.t.length;
    const step = Math.max(1, Math.ceil(n / 2000));
    const pick = (a: Float64Array) => Array.from({ length: Math.ceil(n / step) }, (_, i) => (Number.isFinite(a[i * step]) ? a[i * step] : null));
    const data: (number | null)[][] = [pick(main.t), pick(main.measured), pick(main.before)];
    const s: uPlot.Series[] = [
      { label: 't (s, record)' },
      { label: `measured ${main.channel}`, stroke: '#111', width: 1.5, dash: [5, 3], points: { show: false } },
      { label: after ? 'before' : 'simulated', stroke: '#4363d8', width: 1.2, points: { show: false } },
    ];
    if (after && main.after) { data.push(pick(main.after)); s.push({ label: 'after', stroke: '#e6194b', width: 1.5, points: { show: false } }); }
    this.charts.push(new uPlot({
      title: `${main.channel} (${main.unit}), ${kind} record`, width: this.width(), height: 180,
      scales: { x: { time: false } }, axes: [xAxis('t (s, record time)'), yAxis('twin', `${main.channel} (${main.unit})`)],
      legend: { show: true, live: false }, cursor: { show: false }, series: s,
    }, data as unknown as uPlot.AlignedData, this.chartBox));
  }

  /** The decay analysis: each half cycle's equivalent linear damping ratio against its amplitude, and the fitted line, measured and simulated. */
  private renderExtinction(c: TwinComparisonData): void {
    this.extinctionBox.replaceChildren();
    const d = c.decay;
    if (!d || d.measured.points.length < 2) return;
    const xs = [...new Set([...d.measured.points, ...d.simulated.points].map((p) => p.amplitude))].sort((a, b) => a - b);
    const at = (pts: readonly { amplitude: number; zeta: number }[]) => xs.map((x) => pts.find((p) => p.amplitude === x)?.zeta ?? null);
    const line = (a: number | null, b: number | null) => xs.map((x) => (a === null || b === null ? null : (a + b * x) / Math.PI));
    const chart = new uPlot({
      title: `Decay of ${d.channel}: equivalent linear damping against amplitude (extinction curve dphi = a phi + b phi^2)`, width: this.width(), height: 160,
      scales: { x: { time: false } }, axes: [xAxis(`amplitude (${d.unit})`), yAxis('twin-ext', 'zeta_eq')],
      legend: { show: true, live: false }, cursor: { show: false },
      series: [
        { label: `amplitude (${d.unit})` },
        { label: 'measured', stroke: '#111', width: 0, paths: () => null, points: { show: true, size: 6, stroke: '#111', fill: '#111' } },
        { label: `fit a ${num(d.measured.a, 4)}, b ${num(d.measured.b, 4)}`, stroke: '#111', width: 1, dash: [5, 3], points: { show: false } },
        { label: 'simulated', stroke: '#4363d8', width: 0, paths: () => null, points: { show: true, size: 6, stroke: '#4363d8', fill: '#4363d8' } },
      ],
    }, [xs, at(d.measured.points), line(d.measured.a, d.measured.b), at(d.simulated.points)] as unknown as uPlot.AlignedData, this.extinctionBox);
    this.charts.push(chart);
    const p = el('div', 'sk-an-status', this.extinctionBox);
    p.textContent = `Extinction curve of the record: zeta_lin ${num(d.measured.zeta_linear, 4)}; with the model's inertia B_linear ${num(d.b_linear_measured)} and B_quadratic ${num(d.b_quadratic_measured)} (per rad).`;
  }

  // ---------------------------------------------------------------------------------------------
  // The overlay on the plots

  /**
   * A new run: its measured record (if any) is drawn over the plots on the run's clock (the
   * decay's window start or the wave record's first time, the time offset for the motions).
   */
  runLoaded(scenario: Record<string, unknown>, lineNames: readonly string[]): void {
    this.lineNames = [...lineNames];
    const section = measuredOf(scenario);
    const series: MeasuredSeries[] = [];
    if (section) {
      const mapped = mappedRecordOf(section);
      if (mapped.ok) {
        const rec = mapped.value;
        const kind = rec.channels.has('eta') ? 'waves' : 'decay';
        const ramp = ((scenario.sea as Record<string, unknown> | undefined)?.ramp_s as number) ?? 20;
        const w = windowOf(section, rec, kind, kind === 'decay' ? decayChannelOf(rec) : null, ramp);
        if (w.ok) {
          const start = runStartOf(rec, w.value);
          const offset = section.time_offset_s ?? 0;
          for (const [channel, y] of rec.channels) {
            const column = simColumnOf(channel, lineNames);
            if (!column) continue;
            const shift = start + (channel === 'eta' ? 0 : offset);
            series.push({ column, label: LABELS[channel] ?? channel, t: Float64Array.from(rec.t, (x) => x - shift), y });
          }
        }
      }
    }
    this.overlayColumns = series.map((s) => s.column);
    this.host.setMeasured(series);
    if (this.applying !== null) { this.host.toast(this.applying); this.applying = null; }
  }

  /** For tests and debugging. */
  debugState(): TwinDebugState {
    const r = this.record, c = this.comparison, k = this.calibration;
    return {
      record: r ? { file: r.file, rows: r.rows, columns: r.columns.map((x) => x.name), badCells: r.badCells } : null,
      map: this.map.map((x) => ({ ...x })), running: this.running?.kind ?? (this.applying !== null ? 'apply' : null), fraction: this.fraction,
      progressText: this.progressText.textContent ?? '', error: this.error,
      comparison: c ? { kind: c.kind, window: c.window_s, offset: c.time_offset_s, metrics: c.metrics as Record<string, Record<string, number | null>> } : null,
      calibration: k ? {
        parameters: Object.fromEntries(Object.entries(k.parameters).map(([p, v]) => [p, { initial: v.initial, value: v.value, std: v.std }])),
        before: k.metrics.before as Record<string, Record<string, number | null>>, after: k.metrics.after as Record<string, Record<string, number | null>>, runs: k.runs, converged: k.converged,
      } : null,
      overlay: [...this.overlayColumns], progressSeen: [...this.progressSeen],
      calibratedScenario: k ? JSON.parse(JSON.stringify(k.scenario)) as Record<string, unknown> : null,
      pool: { size: this.poolSize, used: (k?.poolRuns.length ?? 0) > 0, runsByWorker: [...(k?.poolRuns ?? [])] },
    };
  }
}
