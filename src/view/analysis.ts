/**
 * The analysis view: a lil-gui folder "Analysis" (free decay of heave, roll or pitch; an RAO sweep
 * over a heading and an omega range) and an overlay with a progress bar, a table of numbers and a
 * uPlot chart. The analyses run in a Web Worker instance of their own (the playback worker is
 * never blocked); the page only validates the inputs, shows progress and draws. Nothing is
 * inserted as HTML (textContent only), and the analysis code (mathjs) and the built-in database
 * stay in the worker bundle: this file imports no physics module (the built-in database's curves
 * come from the analysis worker, 'analyse-hydro-fit').
 */
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import uPlot from 'uplot';
import {
  assertNever, RAO_DOF_ORDER, RAO_PLOT_DOFS, type AnalysisResult, type DecayAnalysisData, type DecayDof, type FromWorker,
  type HydroExcitationCurve, type HydroFitCurve, type HydroFitData, type HydroUploadFile, type RaoAnalysisData, type RaoPoint, type ToWorker,
} from '../worker/protocol.ts';
import { lineSeries, markPointLegend, pointSeries, xAxis, yAxis, yScale } from './axes.ts';
import { addSaveButtons } from './chartExport.ts';
import { download } from './share.ts';
import { spawnSimWorker } from './spawnWorker.ts';

/** Wave frequencies the sweep accepts (rad/s): periods 0.5 to 30 s, as the CLI. */
export const OMEGA_MIN = 2 * Math.PI / 30;
export const OMEGA_MAX = 4 * Math.PI;
export const MAX_CASES = 200;
export const RAO_CSV_FILE = 'seakeep-rao.csv';
/** How long a cancelled sweep may take to confirm before its worker is terminated (ms). */
export const CANCEL_GRACE_MS = 3000;

type PlotDof = (typeof RAO_PLOT_DOFS)[number];
type RunKind = 'decay' | 'rao' | 'hydro';

/**
 * Parses 'min:max:step' (inclusive) or 'w1,w2,...' (rad/s). Returns the list or the reason it is
 * refused.
 */
export function parseOmegaRange(text: string): { ok: true; omegas: number[] } | { ok: false; message: string } {
  const num = (s: string) => (/^\s*(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*$/.test(s) ? Number(s) : NaN);
  const s = text.trim();
  let list: number[];
  if (s.includes(':')) {
    const parts = s.split(':').map(num);
    if (parts.length !== 3 || parts.some((p) => !Number.isFinite(p))) return { ok: false, message: 'use min:max:step (rad/s), e.g. 0.3:1.5:0.1' };
    const [a, b, step] = parts;
    if (!(step > 0)) return { ok: false, message: 'step must be positive' };
    if (b < a) return { ok: false, message: 'max must not be below min' };
    const n = Math.floor((b - a) / step + 1e-9) + 1;
    if (n > MAX_CASES) return { ok: false, message: `${n} frequencies: at most ${MAX_CASES} (use a larger step)` };
    list = Array.from({ length: n }, (_, i) => Math.round((a + i * step) * 1e9) / 1e9);
  } else {
    list = s.split(',').map(num);
    if (list.some((w) => !Number.isFinite(w))) return { ok: false, message: 'use min:max:step or a comma list of numbers (rad/s)' };
    if (list.length > MAX_CASES) return { ok: false, message: `at most ${MAX_CASES} frequencies` };
  }
  if (list.some((w) => w < OMEGA_MIN - 1e-12 || w > OMEGA_MAX + 1e-12)) {
    return { ok: false, message: `omega must be within ${OMEGA_MIN.toFixed(3)} to ${OMEGA_MAX.toFixed(3)} rad/s (wave periods 0.5 to 30 s)` };
  }
  return { ok: true, omegas: list };
}

/** The DOF (heave, roll or pitch) with the largest initial offset (heave in m x 10 vs degrees). */
export function defaultDecayDof(scenario: Record<string, unknown>): DecayDof {
  const init = (scenario.initial ?? {}) as Record<string, unknown>;
  const n = (k: string) => Math.abs(typeof init[k] === 'number' ? (init[k] as number) : 0);
  const c: [DecayDof, number][] = [['heave', 10 * (n('z_m') + n('w_m_s'))], ['roll', n('roll_deg') + n('p_deg_s')], ['pitch', n('pitch_deg') + n('q_deg_s')]];
  let best = c[0];
  for (const x of c) if (x[1] > best[1]) best = x;
  return best[0];
}

/** Rounds up to 1, 2, 2.5 or 5 x 10^k (so the top tick of a 0-based axis is labelled). */
function niceCeil(v: number): number {
  const p = Math.pow(10, Math.floor(Math.log10(v)));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * p >= v * 0.999) return m * p;
  return 10 * p;
}

const fmt = (v: number | null | undefined, d: number) => (v === null || v === undefined || !Number.isFinite(v) ? 'n/a' : v.toFixed(d));
const pct = (v: number | null | undefined) => (v === null || v === undefined || !Number.isFinite(v) ? 'n/a' : `${(100 * v).toFixed(2)} %`);

function div(className: string, parent?: HTMLElement, tag = 'div'): HTMLElement {
  const e = document.createElement(tag);
  if (className) e.className = className;
  parent?.appendChild(e);
  return e;
}

export interface AnalysisDebugState {
  readonly running: boolean;
  readonly kind: RunKind | null;
  readonly fraction: number;
  readonly progressText: string;
  readonly error: string | null;
  readonly cancelled: boolean;
  readonly decay: { dof: string; period: number | null; dampingRatio: number | null; theoryPeriod: number | null; theoryZeta: number | null; samples: number } | null;
  readonly rao: { heading: number; omegas: number[]; plotDof: string; td: number[]; fd: number[] } | null;
  readonly chartPoints: number;
  readonly cancelConfirmed: number;
  /** The database plot shown last (null: none yet). */
  readonly hydroFit: { title: string; source: 'uploaded' | 'built-in'; draft_m: number | null; pair: string; pairs: string[] } | null;
}

export class AnalysisView {
  private worker: Worker | null = null;
  private id = 0;
  private running: { id: number; kind: RunKind; omegas?: number[] } | null = null;
  private fraction = 0;
  private error: string | null = null;
  private cancelled = false;
  /** Cancellations the worker confirmed itself (between cases). */
  private cancelConfirmed = 0;
  private lastKind: RunKind | null = null;
  private result: AnalysisResult | null = null;
  /** RAO cases received so far (plotted while the sweep runs). */
  private raoPoints: RaoPoint[] = [];
  private raoHeading = 180;
  private chart: uPlot | null = null;
  /** The uploaded hydrodynamic database (sent to the analysis worker too) and its fit curves. */
  private hydroFiles: readonly HydroUploadFile[] | null = null;
  private hydroCurves: readonly HydroFitCurve[] = [];
  private hydroExcitation: readonly HydroExcitationCurve[] = [];
  /** The database plot on show (uploaded or built-in), redrawn when the pair changes. */
  private hydroShown: HydroFitData | null = null;
  private hydroTitle = '';
  private readonly hydroUi = { pair: 'heave-heave' };
  private hydroPairController: Controller | null = null;
  private readonly ui = { dof: 'largest offset', duration: '', heading: '180', omega: '0.3:1.5:0.1', plotDof: 'heave' as PlotDof };
  private readonly errors: Record<'duration' | 'heading' | 'omega', HTMLElement>;
  private readonly runButtons: Controller[] = [];
  private readonly cancelButton: Controller;
  private readonly csvButton: Controller;
  private readonly box: HTMLElement;
  private readonly title: HTMLElement;
  private readonly progress: HTMLProgressElement;
  private readonly progressText: HTMLElement;
  private readonly status: HTMLElement;
  private readonly table: HTMLTableElement;
  private readonly chartBox: HTMLElement;
  /** The chart's box with its save buttons. */
  private readonly chartHolder: HTMLElement;

  constructor(gui: GUI, private readonly scenario: () => Record<string, unknown>) {
    const f = gui.addFolder('Analysis');
    f.domElement.dataset.folder = 'analysis';
    const tag = (c: Controller, path: string, title: string) => { c.domElement.dataset.path = path; c.domElement.title = title; return c; };
    const errorAfter = (c: Controller) => {
      const e = document.createElement('div');
      e.className = 'sk-error';
      e.setAttribute('role', 'alert');
      c.domElement.after(e);
      return e;
    };
    tag(f.add(this.ui, 'dof', ['largest offset', 'heave', 'roll', 'pitch']).name('decay DOF'), 'analysis.dof',
      'DOF of the free decay; "largest offset" picks the one with the largest initial offset of the scenario.');
    const dur = tag(f.add(this.ui, 'duration').name('decay duration (s)'), 'analysis.duration', 'Simulated seconds of the decay run; empty: the scenario duration.');
    const actions = {
      decay: () => this.runDecay(),
      rao: () => this.runRao(),
      cancel: () => this.cancel(),
      csv: () => this.downloadCsv(),
    };
    const decayBtn = f.add(actions, 'decay').name('Run decay analysis');
    decayBtn.domElement.dataset.action = 'analyse-decay';
    decayBtn.domElement.title = 'Free decay of the current scenario in a worker: period and damping beside the linear theory.';
    const head = tag(f.add(this.ui, 'heading').name('RAO heading (deg)'), 'analysis.heading', 'Relative wave heading: 180 head seas, 90 beam seas, 0 following.');
    const om = tag(f.add(this.ui, 'omega').name('RAO omega min:max:step'), 'analysis.omega',
      `Wave frequencies (rad/s) as min:max:step or w1,w2,...; ${OMEGA_MIN.toFixed(3)} to ${OMEGA_MAX.toFixed(3)}, at most ${MAX_CASES}.`);
    this.errors = { duration: errorAfter(dur), heading: errorAfter(head), omega: errorAfter(om) };
    tag(f.add(this.ui, 'plotDof', [...RAO_PLOT_DOFS]).name('RAO plot DOF'), 'analysis.plotDof', 'DOF whose RAO amplitude is plotted.')
      .onChange(() => { if (this.raoPoints.length) this.renderRao(); });
    const raoBtn = f.add(actions, 'rao').name('Run RAO sweep');
    raoBtn.domElement.dataset.action = 'analyse-rao';
    raoBtn.domElement.title = 'One regular-wave run per frequency in a worker (time domain) beside the frequency-domain solution of the same linear model.';
    this.cancelButton = f.add(actions, 'cancel').name('Cancel analysis');
    this.cancelButton.domElement.dataset.action = 'cancel-analysis';
    this.csvButton = f.add(actions, 'csv').name('Download RAO CSV');
    this.csvButton.domElement.dataset.action = 'download-rao';
    this.runButtons.push(decayBtn, raoBtn);
    this.cancelButton.disable();
    this.csvButton.disable();
    this.hydroPairController = tag(f.add(this.hydroUi, 'pair', ['heave-heave']).name('database pair'), 'analysis.hydroPair',
      'Diagonal DOF pair of the hydrodynamic database to plot (the uploaded or solved one, else the built-in barge database), or its excitation force (amplitude and phase per unit wave amplitude) at head, bow-quartering or beam seas.')
      .onChange(() => this.redrawHydroPair());
    const hydroBtn = f.add({ plot: () => this.showHydroFit() }, 'plot').name('Plot A, B vs fitted model');
    hydroBtn.domElement.dataset.action = 'plot-hydro';
    this.runButtons.push(hydroBtn);
    hydroBtn.domElement.title = 'Added mass and radiation damping of the database the run uses (uploaded, else the built-in barge database at the loading\'s draft) beside its state-space radiation fit.';
    dur.onFinishChange(() => this.checkDuration());
    head.onFinishChange(() => this.checkHeading());
    om.onFinishChange(() => this.checkOmega());
    f.close();

    // The overlay.
    this.box = div('', document.body);
    this.box.id = 'analysis';
    this.box.hidden = true;
    const bar = div('sk-an-head', this.box);
    this.title = div('sk-an-title', bar, 'span');
    const close = div('', bar, 'button') as HTMLButtonElement;
    close.type = 'button';
    close.textContent = 'Close';
    close.dataset.action = 'analysis-close';
    close.addEventListener('click', () => { this.box.hidden = true; });
    const prog = div('sk-an-progress', this.box);
    this.progress = div('', prog, 'progress') as HTMLProgressElement;
    this.progress.id = 'analysis-progress';
    this.progress.max = 1;
    this.progress.value = 0;
    this.progressText = div('', prog, 'span');
    this.progressText.id = 'analysis-progress-text';
    // The chart first, sized to what the overlay leaves (chartHeight), so its axes are in view;
    // the explanation and the table below it.
    this.chartHolder = div('sk-an-chart', this.box);
    this.chartBox = div('', this.chartHolder);
    this.chartBox.id = 'analysis-chart';
    this.status = div('sk-an-status', this.box);
    this.status.id = 'analysis-status';
    this.table = div('sk-an-table', this.box, 'table') as HTMLTableElement;
    this.table.id = 'analysis-table';
  }

  // ---------------------------------------------------------------------------------------------
  // Inputs

  private checkDuration(): number | undefined | null {
    const s = this.ui.duration.trim();
    const e = this.errors.duration;
    if (s === '') { e.textContent = ''; return undefined; }
    const v = /^(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(s) ? Number(s) : NaN;
    if (!(v >= 1 && v <= 3600)) { e.textContent = 'duration must be 1 to 3600 s (empty: the scenario duration)'; return null; }
    e.textContent = '';
    return v;
  }

  private checkHeading(): number | null {
    const s = this.ui.heading.trim();
    const v = /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(s) ? Number(s) : NaN;
    if (!(v >= -180 && v <= 360)) { this.errors.heading.textContent = 'heading must be a number of degrees from -180 to 360 (180 head, 90 beam)'; return null; }
    this.errors.heading.textContent = '';
    return v;
  }

  private checkOmega(): number[] | null {
    const r = parseOmegaRange(this.ui.omega);
    this.errors.omega.textContent = r.ok ? '' : r.message;
    return r.ok ? r.omegas : null;
  }

  // ---------------------------------------------------------------------------------------------
  // Runs

  private ensureWorker(): Worker {
    if (this.worker) return this.worker;
    const w = spawnSimWorker();
    w.onmessage = (e: MessageEvent<FromWorker>) => this.onMessage(e.data);
    if (this.hydroFiles) w.postMessage({ type: 'hydro', id: 0, files: this.hydroFiles } satisfies ToWorker);
    w.onerror = (e) => {
      e.preventDefault();
      this.dropWorker();
      this.finish(`the analysis worker stopped: ${e.message || 'unknown error'}`, false);
    };
    this.worker = w;
    return w;
  }

  private dropWorker(): void {
    this.worker?.terminate();
    this.worker = null;
  }

  private start(kind: RunKind, msg: (id: number) => ToWorker, omegas?: number[]): void {
    const id = ++this.id;
    this.running = { id, kind, omegas };
    this.lastKind = kind;
    this.fraction = 0;
    this.error = null;
    this.cancelled = false;
    this.result = null;
    this.raoPoints = [];
    this.box.hidden = false;
    this.box.dataset.kind = kind;
    this.box.dataset.state = 'running';
    this.table.replaceChildren();
    this.destroyChart();
    this.setProgress(0);
    for (const b of this.runButtons) b.disable();
    this.cancelButton.enable();
    this.csvButton.disable();
    this.ensureWorker().postMessage(msg(id));
  }

  private runDecay(): void {
    const duration = this.checkDuration();
    if (duration === null || this.running) return;
    const scenario = this.scenario();
    const dof: DecayDof = this.ui.dof === 'largest offset' ? defaultDecayDof(scenario) : (this.ui.dof as DecayDof);
    this.title.textContent = `Free decay: ${dof}`;
    this.status.textContent = `Running the scenario${duration !== undefined ? ` for ${duration} s` : ''} in a worker...`;
    this.start('decay', (id) => ({ type: 'analyse-decay', id, scenario, dof, ...(duration !== undefined ? { duration } : {}) }));
  }

  private runRao(): void {
    const heading = this.checkHeading();
    const omegas = this.checkOmega();
    if (heading === null || omegas === null || this.running) return;
    const scenario = this.scenario();
    this.raoHeading = heading;
    this.title.textContent = `RAO sweep: heading ${heading} deg, ${omegas.length} frequenc${omegas.length === 1 ? 'y' : 'ies'}`;
    this.status.textContent = `Case 1 of ${omegas.length} (omega ${omegas[0]} rad/s)...`;
    this.start('rao', (id) => ({ type: 'analyse-rao', id, scenario, headingDeg: heading, omegas }), omegas);
  }

  private cancel(): void {
    const r = this.running;
    if (!r) return;
    if (r.kind !== 'rao') {
      // A decay (or a database plot) is one synchronous piece inside the worker: stop the worker itself.
      this.dropWorker();
      this.finish('cancelled', true);
    } else {
      // The worker stops before its next case; if it does not confirm soon (a long case), stop it.
      this.worker?.postMessage({ type: 'cancel-analysis', id: r.id } satisfies ToWorker);
      this.status.textContent = 'Cancelling after the current case...';
      window.setTimeout(() => {
        if (this.running?.id !== r.id) return;
        this.dropWorker();
        this.finish('cancelled', true);
      }, CANCEL_GRACE_MS);
    }
  }

  private finish(error: string | null, cancelled: boolean): void {
    this.running = null;
    this.error = cancelled ? null : error;
    this.cancelled = cancelled;
    for (const b of this.runButtons) b.enable();
    this.cancelButton.disable();
    this.box.dataset.state = cancelled ? 'cancelled' : error ? 'error' : 'done';
    if (cancelled) this.status.textContent = `Cancelled${this.raoPoints.length ? ` after ${this.raoPoints.length} case${this.raoPoints.length > 1 ? 's' : ''}` : ''}.`;
    else if (error) this.status.textContent = `Analysis failed: ${error}`;
    if (this.raoPoints.length) this.csvButton.enable();
  }

  private setProgress(fraction: number): void {
    this.fraction = Math.min(1, Math.max(0, fraction));
    this.progress.value = this.fraction;
    this.progress.dataset.fraction = String(this.fraction);
    this.progressText.textContent = `${Math.round(100 * this.fraction)} %`;
  }

  private onMessage(msg: FromWorker): void {
    switch (msg.type) {
      case 'analysis-progress': {
        if (!this.running || msg.id !== this.running.id) return;
        this.setProgress(msg.fraction);
        if (msg.rao) {
          this.raoPoints.push(msg.rao);
          const om = this.running.omegas ?? [];
          this.status.textContent = msg.done < msg.total ? `Case ${msg.done + 1} of ${msg.total} (omega ${om[msg.done]} rad/s)...` : 'Finishing...';
          this.renderRao();
          this.csvButton.enable();
        }
        return;
      }
      case 'analysis-result': {
        if (!this.running || msg.id !== this.running.id) return;
        this.setProgress(1);
        this.result = msg.result;
        this.finish(null, false);
        switch (msg.result.kind) {
          case 'decay': this.renderDecay(msg.result.decay); return;
          case 'rao': this.raoPoints = [...msg.result.rao.points]; this.renderRao(msg.result.rao); return;
          case 'hydro-fit': this.showHydroData(msg.result.hydroFit); return;
          case 'twin-record': case 'twin-compare': case 'twin-calibrate': return; // the twin view's worker answers these
          default: assertNever(msg.result);
        }
        return;
      }
      case 'analysis-error':
        if (!this.running || msg.id !== this.running.id) return;
        if (msg.cancelled) this.cancelConfirmed++;
        this.finish(msg.message, msg.cancelled);
        return;
      case 'loaded': case 'invalid': case 'rows': case 'events': case 'failed': case 'live-applied': case 'live-rejected': case 'changed': case 'csv': case 'run-warnings': case 'check-progress': case 'checked':
        return; // playback messages: not sent to the analysis worker's page side
      case 'hydro-loaded': case 'hydro-error':
        return; // the page reports the upload from the playback worker's answer
      case 'bem-progress': case 'bem-result': case 'bem-error':
        return; // the Hull folder's solve worker only
      case 'twin-pool':
        return; // the twin's workers only (TwinView)
      case 'error':
        if (this.running) this.finish(msg.message, false);
        return;
      default: assertNever(msg);
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Hydrodynamic database

  /** The database the page uploaded (null: none): the analyses use it, the plot shows its fit. */
  setHydro(files: readonly HydroUploadFile[] | null, curves: readonly HydroFitCurve[], excitation: readonly HydroExcitationCurve[] = []): void {
    this.hydroFiles = files;
    this.hydroCurves = curves;
    this.hydroExcitation = excitation;
    this.worker?.postMessage({ type: 'hydro', id: 0, files } satisfies ToWorker);
    this.setHydroPairs(curves, excitation);
  }

  private setHydroPairs(curves: readonly HydroFitCurve[], excitation: readonly HydroExcitationCurve[] = []): void {
    const pairs = [...curves.map((c) => c.pair), ...excitation.map((x) => x.label)];
    if (!this.hydroPairController) return;
    this.hydroPairController = this.hydroPairController.options(pairs.length ? pairs : ['heave-heave']);
    if (pairs.length && !pairs.includes(this.hydroUi.pair)) this.hydroPairController.setValue(pairs.includes('heave-heave') ? 'heave-heave' : pairs[0]);
  }

  /**
   * An uploaded database is plotted from the curves its upload brought; otherwise the analysis
   * worker builds the scenario's model and answers with the built-in database at the loading's
   * draft and the run's fit (or why there is none: the closed-form model).
   */
  private showHydroFit(): void {
    if (this.running) return;
    if (this.hydroCurves.length) {
      const name = this.hydroFiles?.map((f) => f.name).join(', ') ?? 'uploaded database';
      this.showHydroData({ name, source: 'uploaded', draft_m: null, curves: this.hydroCurves, leftOut: [], excitation: this.hydroExcitation });
      return;
    }
    this.title.textContent = 'Hydrodynamic database';
    this.status.textContent = 'Building the scenario\'s hydrodynamic model in a worker...';
    this.hydroShown = null;
    const scenario = this.scenario();
    this.start('hydro', (id) => ({ type: 'analyse-hydro-fit', id, scenario }));
  }

  private showHydroData(d: HydroFitData): void {
    this.hydroShown = d;
    if (d.source === 'built-in') this.setHydroPairs(d.curves, d.excitation);
    this.renderHydroPair();
  }

  private redrawHydroPair(): void {
    if (this.hydroShown && this.box.dataset.kind === 'hydro' && !this.box.hidden && !this.running) this.renderHydroPair();
  }

  private renderHydroPair(): void {
    const d = this.hydroShown;
    if (!d) return;
    const x = d.excitation.find((e) => e.label === this.hydroUi.pair);
    if (x) { this.renderExcitation(d, x); return; }
    const c = d.curves.find((e) => e.pair === this.hydroUi.pair) ?? d.curves[0];
    this.box.hidden = false;
    this.box.dataset.kind = 'hydro';
    this.box.dataset.state = 'done';
    this.table.replaceChildren();
    this.destroyChart();
    const draft = d.draft_m === null ? 'n/a' : String(Number(d.draft_m.toFixed(3)));
    const which = d.source === 'built-in' ? `Built-in barge database at T = ${draft} m` : `Uploaded database ${d.name}`;
    if (!c) {
      this.hydroTitle = `${which}: no fitted diagonal pair`;
      this.title.textContent = this.hydroTitle;
      this.status.textContent = 'The radiation fit holds no diagonal pair to plot.';
      return;
    }
    const rot = (n: string) => ['roll', 'pitch', 'yaw'].includes(n);
    const [a, b] = c.pair.split('-');
    const units = rot(a) && rot(b) ? ['kg m^2', 'N m s'] : rot(a) || rot(b) ? ['kg m', 'N s'] : ['kg', 'N s/m'];
    this.hydroTitle = `${which}, ${c.pair}: A and B beside the fitted radiation model`;
    this.title.textContent = this.hydroTitle;
    this.status.textContent = `Points: the database${d.source === 'built-in' ? ' the run uses at the loading\'s draft (hydrodynamics.model = "bem")' : ''}; lines: the state-space fit the run integrates (A = A_inf + Re K/(i omega), B = Re K).${d.leftOut.length ? ` ${d.leftOut.join(' ')}` : ''}`;
    // Data as hollow points, the fit as lines drawn over them: A blue (left axis), B red (right).
    const data = [c.omega, c.A, c.Afit, c.B, c.Bfit];
    this.drawChart({
      title: `${c.pair}, ${d.source === 'built-in' ? `built-in barge database, T = ${draft} m` : d.name}`, width: this.chartWidth(), height: this.chartHeight(2),
      scales: { x: { time: false }, A: {}, B: {} },
      axes: [
        xAxis('omega (rad/s)'),
        { ...yAxis('hydro-A', `A (${units[0]})`), scale: 'A' },
        { ...yAxis('hydro-B', `B (${units[1]})`, 1), scale: 'B', grid: { show: false } },
      ],
      legend: { show: true, live: false }, cursor: { show: false },
      series: [
        { label: 'omega (rad/s)' },
        pointSeries('A database', '#4363d8', { scale: 'A' }),
        lineSeries('A fit', '#4363d8', { scale: 'A' }),
        pointSeries('B database', '#e6194b', { scale: 'B' }),
        lineSeries('B fit', '#e6194b', { scale: 'B' }),
      ],
    }, data as unknown as uPlot.AlignedData, `seakeep-hydro-${c.pair}`);
  }

  /** The excitation force of one DOF at one heading: amplitude (left axis) and phase (right). */
  private renderExcitation(d: HydroFitData, x: HydroExcitationCurve): void {
    this.box.hidden = false;
    this.box.dataset.kind = 'hydro';
    this.box.dataset.state = 'done';
    this.table.replaceChildren();
    this.destroyChart();
    const unit = ['roll', 'pitch', 'yaw'].includes(x.dof) ? 'N m/m' : 'N/m';
    const which = d.source === 'built-in' ? `Built-in barge database at T = ${d.draft_m === null ? 'n/a' : String(Number(d.draft_m.toFixed(3)))} m` : `Database ${d.name}`;
    this.hydroTitle = `${which}: ${x.dof} excitation at heading ${x.headingDeg} deg`;
    this.title.textContent = this.hydroTitle;
    this.status.textContent = `Excitation per unit wave amplitude (Froude-Krylov + diffraction); phase relative to the wave crest at CO, Seakeep's e^{+i omega t}; heading ${x.headingDeg} deg (180: head seas).`;
    this.drawChart({
      title: `${x.label}, ${d.source === 'built-in' ? 'built-in barge database' : d.name}`, width: this.chartWidth(), height: this.chartHeight(2),
      scales: { x: { time: false }, X: {}, P: {} },
      axes: [
        xAxis('omega (rad/s)'),
        { ...yAxis('hydro-X', `|X| (${unit})`), scale: 'X' },
        { ...yAxis('hydro-phase', 'phase (deg)', 1), scale: 'P', grid: { show: false } },
      ],
      legend: { show: true, live: false }, cursor: { show: false },
      series: [
        { label: 'omega (rad/s)' },
        lineSeries('|X|', '#4363d8', { scale: 'X' }),
        pointSeries('phase', '#e6194b', { scale: 'P' }),
      ],
    }, [x.omega, x.amplitude, x.phaseDeg] as unknown as uPlot.AlignedData, `seakeep-excitation-${x.dof}-${x.headingDeg}`);
  }

  // ---------------------------------------------------------------------------------------------
  // Output

  private rowsOf(rows: readonly (readonly string[])[], head: readonly string[]): void {
    this.table.replaceChildren();
    const thead = div('', this.table, 'thead');
    const tr = div('', thead, 'tr');
    for (const h of head) div('', tr, 'th').textContent = h;
    const tbody = div('', this.table, 'tbody');
    for (const r of rows) {
      const row = div('', tbody, 'tr');
      for (const c of r) div('', row, 'td').textContent = c;
    }
  }

  private destroyChart(): void {
    this.chart?.destroy();
    this.chart = null;
    this.chartBox.replaceChildren();
  }

  private chartWidth(): number {
    return Math.max(240, (this.box.clientWidth || 560) - 18);
  }

  /**
   * The plot's height: what the overlay's maximum height leaves under the header and progress bar
   * for the plot, after its title and a legend of `legendLines` lines (the axes are inside the
   * plot's canvas), between 110 and 240 px, so the whole chart is in view without scrolling.
   */
  private chartHeight(legendLines = 1): number {
    this.box.hidden = false;
    const max = parseFloat(getComputedStyle(this.box).maxHeight);
    const top = this.chartHolder.offsetTop;
    const room = (Number.isFinite(max) ? max : 400) - top - 16 - 14 * legendLines - 12;
    return Math.round(Math.min(240, Math.max(110, room)));
  }

  /** Draws a new chart in the overlay. */
  private drawChart(opts: uPlot.Options, data: uPlot.AlignedData, name: string): void {
    this.chart = new uPlot(opts, data, this.chartBox);
    markPointLegend(this.chart);
    addSaveButtons(this.chart, name);
  }

  private renderDecay(d: DecayAnalysisData): void {
    const m = d.measured, th = d.theory;
    const warn = [...(d.failure ? [`integration stopped: ${d.failure}`] : []), ...d.warnings];
    this.status.textContent = `${d.dof} (${d.column}) about its equilibrium ${d.mean.toFixed(4)} ${d.unit}; ${m.upCrossings} zero up-crossings, ${m.peaks.length} peaks.${warn.length ? ` ${warn.join('; ')}` : ''}`;
    this.rowsOf([
      ['damped period', `${fmt(m.period, 3)} s`, `${fmt(th?.dampedPeriod, 3)} s`, pct(d.periodError)],
      ['undamped period', '', `${fmt(th?.undampedPeriod, 3)} s`, ''],
      ['damping ratio', fmt(m.dampingRatio, 4), fmt(th?.zeta, 4), pct(d.dampingError)],
      ['damping ratio (decoupled)', '', fmt(th?.zetaDecoupled, 4), ''],
    ], ['', 'simulated', `linear theory (${d.theoryBasis})`, 'difference']);
    this.destroyChart();
    const n = d.t.length;
    const mean = new Float64Array(n).fill(d.mean);
    const series: uPlot.Series[] = [
      { label: 't (s)' },
      lineSeries(`${d.dof} (${d.unit}), simulated`, '#4363d8', { width: 1.5 }),
      lineSeries('equilibrium', '#888', { width: 1, dash: [4, 4] }),
    ];
    const data: Float64Array[] = [d.t, d.y, mean];
    if (th && n > 0) {
      // Linear-theory envelope of the free decay: mean +- a0 exp(-zeta omega_n t).
      let a0 = 0;
      const t0 = d.t[0];
      for (let i = 0; i < n && d.t[i] - t0 <= th.dampedPeriod; i++) a0 = Math.max(a0, Math.abs(d.y[i] - d.mean));
      const up = new Float64Array(n), lo = new Float64Array(n);
      for (let i = 0; i < n; i++) {
        const e = a0 * Math.exp(-th.zeta * th.omegaN * (d.t[i] - t0));
        up[i] = d.mean + e; lo[i] = d.mean - e;
      }
      series.push(lineSeries('linear theory envelope (upper)', '#e6194b', { width: 1.5, dash: [6, 4] }),
        lineSeries('linear theory envelope (lower)', '#e6194b', { width: 1.5, dash: [6, 4] }));
      data.push(up, lo);
    }
    this.drawChart({
      title: `Free decay of ${d.dof}`, width: this.chartWidth(), height: this.chartHeight(2),
      scales: { x: { time: false }, y: yScale(d.unit) },
      axes: [xAxis('t (s)'), yAxis('analysis', `${d.dof} (${d.unit})`)],
      legend: { show: true, live: false }, cursor: { show: false }, series,
    }, data as unknown as uPlot.AlignedData, `seakeep-decay-${d.dof}`);
  }

  private renderRao(full?: RaoAnalysisData): void {
    const dof = this.ui.plotDof;
    const j = RAO_DOF_ORDER.indexOf(dof);
    const unit = j >= 3 ? 'deg/m' : 'm/m';
    const pts = [...this.raoPoints].sort((a, b) => a.omega - b.omega);
    if (full) {
      const fails = full.points.filter((p) => p.failure).map((p) => `omega ${p.omega}: ${p.failure}`);
      // Every warning of every case (the database's and the model's too), once each.
      const warns = [...new Set(full.points.flatMap((p) => p.warnings))];
      const worst = Math.max(...full.points.map((p) => p.convergence));
      this.status.textContent = `${full.points.length} cases done; worst convergence (change between window halves) ${(100 * worst).toFixed(3)} %.${[...fails, ...warns].length ? ` ${[...fails, ...warns].join('; ')}` : ''}`;
    }
    this.rowsOf(pts.map((p) => {
      const td = p.tdAmplitude[j], fd = p.fdAmplitude[j];
      return [p.omega.toFixed(3), p.period.toFixed(2), td.toPrecision(4), fd.toPrecision(4), fd > 0 ? `${((td / fd - 1) * 100).toFixed(2)} %` : 'n/a',
        `${p.tdPhaseDeg[j].toFixed(1)} / ${p.fdPhaseDeg[j].toFixed(1)}`];
    }), ['omega (rad/s)', 'T (s)', `time domain (${unit})`, `freq. domain (${unit})`, 'difference', 'phase td / fd (deg)']);
    const xs = pts.map((p) => p.omega);
    const data = [xs, pts.map((p) => p.tdAmplitude[j]), pts.map((p) => p.fdAmplitude[j])] as uPlot.AlignedData;
    if (this.chart && this.chart.series.length === 3 && this.box.dataset.chartKind === `rao-${dof}`) {
      this.chart.setData([data[0], data[2], data[1]] as uPlot.AlignedData);
      return;
    }
    this.destroyChart();
    this.box.dataset.chartKind = `rao-${dof}`;
    const lo = OMEGA_MIN, hi = OMEGA_MAX;
    this.drawChart({
      title: `RAO ${dof}, heading ${this.raoHeading} deg`, width: this.chartWidth(), height: this.chartHeight(),
      scales: {
        x: { time: false, range: (_u, min, max) => (min === max ? [Math.max(lo, min - 0.1), Math.min(hi, max + 0.1)] : [min - 0.03 * (max - min), max + 0.03 * (max - min)]) },
        y: { range: (_u, _min, max) => [0, niceCeil(max > 0 ? max * 1.1 : 1)] },
      },
      axes: [xAxis('omega (rad/s)'), yAxis('analysis', `${dof} RAO (${unit})`)],
      legend: { show: true, live: false }, cursor: { show: false },
      series: [
        { label: 'omega (rad/s)' },
        lineSeries('frequency domain (linear model)', '#4363d8'),
        pointSeries('time domain (simulation)', '#e6194b', { size: 11 }),
      ],
    }, [data[0], data[2], data[1]] as uPlot.AlignedData, `seakeep-rao-${dof}`);
  }

  private downloadCsv(): void {
    if (!this.raoPoints.length) return;
    const header = this.result?.kind === 'rao' ? this.result.rao.csvHeader : null;
    const cols = header ?? null;
    const pts = [...this.raoPoints].sort((a, b) => a.omega - b.omega);
    let text = `# seakeep rao (browser): heading ${this.raoHeading} deg, omegas ${pts.map((p) => p.omega).join(',')}${this.result ? '' : ' (incomplete sweep)'}\n`;
    text += '# phase: e^{+i omega t}, relative to the wave elevation at the earth origin; NED signs (heave + down, roll + starboard down, pitch + bow up); td = time domain (least-squares fit), fd = frequency domain of the same linear model\n';
    if (cols) text += `${cols.join(',')}\n`;
    else text += `${['omega_rad_s', 'period_s', 'wavelength_m', 'heading_deg', ...RAO_DOF_ORDER.flatMap((d, j) => {
      const u = j >= 3 ? 'deg_per_m' : 'm_per_m';
      return [`${d}_td_amp_${u}`, `${d}_td_phase_deg`, `${d}_fd_amp_${u}`, `${d}_fd_phase_deg`];
    }), 'window_start_s', 'window_end_s', 'convergence'].join(',')}\n`;
    for (const p of pts) text += `${p.csvRow.map(String).join(',')}\n`;
    download(RAO_CSV_FILE, text, 'text/csv');
  }

  /** The chart on show (tests). */
  get chartInstance(): uPlot | null { return this.chart; }

  /** For tests and debugging. */
  debugState(): AnalysisDebugState {
    const r = this.result;
    const j = RAO_DOF_ORDER.indexOf(this.ui.plotDof);
    const pts = [...this.raoPoints].sort((a, b) => a.omega - b.omega);
    return {
      running: this.running !== null, kind: this.running?.kind ?? this.lastKind, fraction: this.fraction,
      progressText: this.progressText.textContent ?? '', error: this.error, cancelled: this.cancelled,
      decay: r?.kind === 'decay' ? {
        dof: r.decay.dof, period: r.decay.measured.period, dampingRatio: r.decay.measured.dampingRatio,
        theoryPeriod: r.decay.theory?.dampedPeriod ?? null, theoryZeta: r.decay.theory?.zeta ?? null, samples: r.decay.t.length,
      } : null,
      rao: pts.length ? { heading: this.raoHeading, omegas: pts.map((p) => p.omega), plotDof: this.ui.plotDof, td: pts.map((p) => p.tdAmplitude[j]), fd: pts.map((p) => p.fdAmplitude[j]) } : null,
      chartPoints: this.chart ? (this.chart.data[0]?.length ?? 0) : 0, cancelConfirmed: this.cancelConfirmed,
      hydroFit: this.hydroShown ? {
        title: this.hydroTitle, source: this.hydroShown.source, draft_m: this.hydroShown.draft_m, pair: this.hydroUi.pair,
        pairs: this.hydroShown.curves.map((c) => c.pair),
      } : null,
    };
  }
}
