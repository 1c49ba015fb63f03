/**
 * The lil-gui panel, generated from the parameter spec (ALL_PARAMS, grouped by `group`): a new
 * physics section shows up here without code changes. Every control is tagged 'live' (applies to
 * the running simulation at once, badge LIVE) or 'reset' (applies on Reset, shown as pending under
 * the control until then, with the reason it cannot change while running).
 * Edits are checked by the core's validate() (through the app's `edit` callback); a refused value
 * is reverted and the reason is shown next to the control. Nothing is ever inserted as HTML.
 */
import GUI, { type Controller } from 'lil-gui';
import { labelWithUnit, type ParamSpec } from '../physics/scenario/paramSpec.ts';
import { resetReason } from '../physics/scenario/events.ts';
import { RECORD_MAX_ROWS, safeText } from '../physics/scenario/limits.ts';
import { parseDecimal } from '../physics/scenario/validate.ts';
import { QUALITY_MODES, type QualityMode } from './quality.ts';

export interface PanelActions {
  /** Validate and take a new value; returns an error message to refuse it. */
  edit(path: string, value: unknown): string | null;
  play(): void;
  pause(): void;
  stop(): void;
  reset(): void;
  setSpeed(speed: number): void;
  setFollow(on: boolean): void;
  preset(name: string): void;
  defaults(): void;
  exportCsv(): void;
  exportRecorded(): void;
  downloadScenario(): void;
  uploadScenario(): void;
  uploadHydro(): void;
  copyLink(): void;
  /** Render quality: 'auto' adapts to the frame time; the others hold a level. */
  setQuality(mode: QualityMode): void;
  /** Grid lines on the sea (drawing only). */
  setSeaGrid(on: boolean): void;
  /** Most rows the page keeps (the oldest are dropped beyond it). */
  setRecordCap(rows: number): void;
}

export const RECORD_CAPS = [10_000, 50_000, 200_000, 500_000, 1_000_000];
/** The default cap: the limits' row maximum (the byte limit may lower it for many columns). */
export const DEFAULT_RECORD_CAP = RECORD_MAX_ROWS;

export const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];

interface Entry {
  readonly spec: ParamSpec;
  readonly controller: Controller;
  readonly error: HTMLElement;
  /** Under the control: 'waits for Reset' while a reset-only change is pending. */
  readonly note: HTMLElement;
  readonly holder: Record<string, unknown>;
}

export class Panel {
  readonly gui: GUI;
  private readonly entries = new Map<string, Entry>();
  private readonly pendingNote: HTMLElement;
  private readonly ui = { speed: 1, follow: true, preset: '(custom)', quality: 'auto' as QualityMode, seaGrid: true, recordCap: DEFAULT_RECORD_CAP, zeroVelocities: false };
  private speedController!: Controller;
  /** The folders of the spec's groups, by group name. */
  private readonly folders = new Map<string, GUI>();
  private presetController!: Controller;

  constructor(params: readonly ParamSpec[], presets: readonly { name: string; description: string }[], private readonly actions: PanelActions) {
    this.gui = new GUI({ title: 'Seakeep', injectStyles: false, width: 330 });
    this.gui.domElement.id = 'panel';

    const play = this.gui.addFolder('Playback');
    const a = actions;
    const buttons = { Play: () => a.play(), Pause: () => a.pause(), Stop: () => a.stop(), Reset: () => a.reset() };
    for (const name of Object.keys(buttons) as (keyof typeof buttons)[]) {
      const c = play.add(buttons, name);
      c.domElement.dataset.action = name.toLowerCase();
      c.domElement.title = {
        Play: 'Run the simulation in real time (times the speed factor).',
        Pause: 'Hold the simulation; Play continues from here.',
        Stop: 'Back to the initial state of the scenario that runs now (pending reset changes stay pending).',
        Reset: 'Apply every pending change and go back to the initial state.',
      }[name];
    }
    this.speedController = play.add(this.ui, 'speed', SPEEDS).name('speed (x real time)').onChange((v: number) => a.setSpeed(Number(v)));
    this.speedController.domElement.dataset.path = 'ui.speed';
    play.add(this.ui, 'follow').name('camera follows barge').onChange((v: boolean) => a.setFollow(v)).domElement.dataset.path = 'ui.follow';
    const quality = play.add(this.ui, 'quality', [...QUALITY_MODES]).name('render quality').onChange((v: QualityMode) => a.setQuality(v));
    quality.domElement.dataset.path = 'ui.quality';
    quality.domElement.title = 'auto: lower the pixel ratio and the sea mesh step by step when frames take too long, raise them again with headroom. Drawing only: the physics and the recorded rows do not change.';
    const grid = play.add(this.ui, 'seaGrid').name('sea grid lines').onChange((v: boolean) => a.setSeaGrid(v));
    grid.domElement.dataset.path = 'ui.seaGrid';
    grid.domElement.title = 'Lines 5 m apart, fixed to the earth, drawn on the moving sea surface: the waves\' shape and travel show in them (drawing only).';
    const caps = Object.fromEntries(RECORD_CAPS.map((n) => [`${n.toLocaleString('en-US')} rows`, n]));
    const cap = play.add(this.ui, 'recordCap', caps).name('record cap (rows)').onChange((v: number) => a.setRecordCap(Number(v)));
    cap.domElement.dataset.path = 'ui.recordCap';
    cap.domElement.title = 'Most rows the page keeps for the plots and Export recorded CSV; beyond it (or beyond the record byte limit, with many columns) the oldest are dropped (a notice says so). Export CSV (as CLI) re-runs and is not limited.';
    this.pendingNote = document.createElement('div');
    this.pendingNote.className = 'sk-pending-note';
    play.$children.appendChild(this.pendingNote);

    const file = this.gui.addFolder('Scenario');
    this.presetController = file.add(this.ui, 'preset', ['(custom)', ...presets.map((p) => p.name)]).name('preset').onChange((v: string) => {
      if (v !== '(custom)') a.preset(v);
    });
    this.presetController.domElement.dataset.path = 'ui.preset';
    this.presetController.domElement.title = presets.map((p) => `${p.name}: ${p.description}`).join('\n');
    const fileActions = {
      'Export CSV (as CLI)': () => a.exportCsv(),
      'Export recorded CSV': () => a.exportRecorded(),
      'Download scenario JSON': () => a.downloadScenario(),
      'Upload scenario JSON': () => a.uploadScenario(),
      'Upload hydrodynamic database': () => a.uploadHydro(),
      'Copy share link': () => a.copyLink(),
      'Calm free barge (all defaults)': () => a.defaults(),
    };
    const ids = ['export-csv', 'export-recorded', 'download-scenario', 'upload-scenario', 'upload-hydro', 'copy-link', 'defaults'];
    (Object.keys(fileActions) as (keyof typeof fileActions)[]).forEach((k, i) => { file.add(fileActions, k).domElement.dataset.action = ids[i]; });

    const folders = this.folders;
    for (const p of params) {
      let folder = folders.get(p.group);
      if (!folder) {
        folder = this.gui.addFolder(p.group);
        folders.set(p.group, folder);
        if (!/^(Initial state|Sea|Mooring|Damping)$/.test(p.group)) folder.close();
      }
      this.addParam(folder, p);
    }
    const initial = folders.get('Initial state');
    if (initial) {
      const c = initial.add(this.ui, 'zeroVelocities').name('pose edit zeroes velocities');
      c.domElement.dataset.path = 'ui.zero_velocities';
      c.domElement.title = 'When on, editing a pose coordinate while running also sets every velocity to 0 (the original kept them).';
    }
  }

  /** The folder of a group of the spec ('Hull': the hull view adds its controls there). */
  folder(group: string): GUI | undefined { return this.folders.get(group); }

  /** Whether a live pose edit also zeroes the velocities (the panel option). */
  get zeroVelocities(): boolean { return this.ui.zeroVelocities; }

  /** The summary of the uploaded hydrodynamic database, under the Scenario folder's buttons. */
  showHydroSummary(text: string): void {
    let box = this.gui.domElement.querySelector<HTMLElement>('#hydro-summary');
    if (!box) {
      box = document.createElement('div');
      box.id = 'hydro-summary';
      box.className = 'sk-hydro-summary';
      const upload = this.gui.domElement.querySelector('[data-action="upload-hydro"]');
      (upload ?? this.gui.domElement).after(box);
    }
    box.textContent = text;
  }

  private addParam(folder: GUI, p: ParamSpec): void {
    const holder: Record<string, unknown> = {};
    const key = 'v';
    let controller: Controller;
    switch (p.kind) {
      case 'number':
        if (p.optional) {
          holder[key] = '';
          controller = folder.add(holder, key);
        } else {
          holder[key] = p.default;
          controller = folder.add(holder, key);
          if (p.step !== undefined) (controller as unknown as { step(s: number, explicit: boolean): void }).step(p.step, false);
        }
        break;
      case 'enum':
        holder[key] = p.default;
        controller = folder.add(holder, key, [...p.options]);
        break;
      case 'boolean':
        holder[key] = p.default;
        controller = folder.add(holder, key);
        break;
    }
    controller.name(labelWithUnit(p));
    const badge = document.createElement('span');
    badge.className = `sk-badge sk-${p.applies}`;
    badge.textContent = p.applies === 'live' ? 'LIVE' : 'RESET';
    badge.title = p.applies === 'live'
      ? 'Acts on the running simulation at once (recorded as a timed event that the CLI replays).'
      : `Applies on Reset: ${resetReason(p)}.`;
    controller.$name.appendChild(badge);
    const el = controller.domElement;
    el.dataset.path = p.path;
    el.title = `${p.path}: ${p.description}${p.kind === 'number' && p.optional ? ' Leave empty to derive it.' : ''} (applies: ${p.applies})`;
    const error = document.createElement('div');
    error.className = 'sk-error';
    error.setAttribute('role', 'alert');
    el.after(error);
    const note = document.createElement('div');
    note.className = 'sk-pending-here';
    error.after(note);
    if (p.kind === 'number' && !p.optional) guardNumberText(controller, error, p.path);
    const entry: Entry = { spec: p, controller, error, note, holder };
    this.entries.set(p.path, entry);
    let last = holder[key];
    controller.onFinishChange((v: unknown) => {
      // lil-gui may report the same commit twice (change, then blur): only a new value counts.
      if (v === last) return;
      let value: unknown = v;
      if (p.kind === 'number' && p.optional) {
        const s = String(v).trim();
        value = s === '' ? null : /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(s) ? Number(s) : s;
      }
      const message = this.actions.edit(p.path, value);
      if (message) {
        error.textContent = message;
        holder[key] = last;
        controller.updateDisplay();
      } else {
        error.textContent = '';
        last = holder[key];
      }
    });
  }

  /** Shows the values of a complete scenario (after a preset, upload or reset). */
  setValues(get: (path: string) => unknown): void {
    for (const [path, e] of this.entries) {
      const v = get(path);
      if (e.spec.kind === 'number' && e.spec.optional) e.holder.v = v === null || v === undefined ? '' : String(v);
      else if (v !== undefined) e.holder.v = v;
      e.error.textContent = '';
      e.controller.updateDisplay();
    }
  }

  /** Marks the controls whose new value waits for a reset. */
  setPending(paths: ReadonlySet<string>): void {
    for (const [path, e] of this.entries) {
      const pending = paths.has(path);
      e.controller.domElement.classList.toggle('sk-is-pending', pending);
      // Said under the control itself, where the user is looking.
      e.note.textContent = pending ? `Pending: press Reset to apply (${resetReason(e.spec)}).` : '';
    }
    this.pendingNote.textContent = paths.size ? `${paths.size} change${paths.size > 1 ? 's' : ''} pending: press Reset to apply.` : '';
  }

  setPresetLabel(name: string): void {
    this.ui.preset = name;
    this.presetController.updateDisplay();
  }

  setSpeedLabel(speed: number): void {
    this.ui.speed = speed;
    this.speedController.updateDisplay();
  }

  showError(path: string, message: string): void {
    const e = this.entries.get(path);
    if (e) e.error.textContent = message;
  }

  /** Clears the refusals under these fields (all: none given), once their values run. */
  clearErrors(paths?: readonly string[]): void {
    for (const [path, e] of this.entries) if (!paths || paths.includes(path)) e.error.textContent = '';
  }
}

/**
 * lil-gui reads a typed number with parseFloat, a prefix ('0x1' is 0, '1,5' is 1, '0.7abc' is
 * 0.7, applied live as it is typed). The page takes the whole text with the CLI's number grammar
 * (parseDecimal: a plain decimal with an optional exponent) or nothing: an input that is not one
 * does not reach lil-gui (the value stays), and the field says why until it is corrected.
 */
function guardNumberText(controller: Controller, error: HTMLElement, path: string): void {
  const input = controller.domElement.querySelector('input');
  if (!input) return;
  const PREFIX = `${path}: `;
  const bad = () => { const t = input.value.trim(); return t !== '' && parseDecimal(t) === null; };
  controller.domElement.addEventListener('input', (e) => {
    if (e.target !== input) return;
    if (bad()) {
      e.stopPropagation();
      error.textContent = `${PREFIX}'${safeText(input.value, 40)}' is not a number: type a plain decimal such as 0.7 or 8.56e8 (no hex, no commas, nothing after it)`;
    } else if (error.textContent?.startsWith(PREFIX)) error.textContent = '';
  }, true);
  input.addEventListener('blur', () => { if (bad()) controller.updateDisplay(); });
}
