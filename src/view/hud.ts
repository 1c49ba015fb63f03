/**
 * The heads-up display: status line, particulars, compass, the log of warnings and events, the
 * red banner and the short-lived toast. Text only (textContent), never HTML.
 */
import type { ModelWarning, SimulationEvent } from '../physics/body/forceModel.ts';
import type { ParticularsInfo, SeaData } from '../worker/protocol.ts';

const DEG = Math.PI / 180;

export function el<T extends HTMLElement = HTMLElement>(id: string): T {
  const e = document.getElementById(id);
  if (!e) throw new Error(`missing #${id}`);
  return e as T;
}

/** One line of the log: its simulated time (null: raised when the run was built), text, and whether it is a warning. */
export interface LogEntry { readonly t: number | null; readonly text: string; readonly warning: boolean }

const logKey = (code: string, message: string) => `${code}\u0000${message}`;

/**
 * The run's log of warnings and events, in time order: the warnings of the build first (at the
 * start), then, batch by batch as the worker reports them (batches come in the order of
 * simulated time), each event and each warning raised while running, by time. A warning raised
 * as an event too is listed once, with the event's time; a warning without an event takes the time
 * its batch was reported at (`at`). A repeated warning (same code and wording) is listed once.
 * Pure: tested in Node (tests/view/hud.test.ts).
 */
export class RunLog {
  private readonly items: LogEntry[] = [];
  private readonly seen = new Set<string>();
  private warningCount = 0;
  private eventCount = 0;

  constructor(startWarnings: readonly ModelWarning[] = []) {
    for (const w of startWarnings) this.push(null, w.code, w.message, true);
  }

  get entries(): readonly LogEntry[] { return this.items; }
  get warnings(): number { return this.warningCount; }
  get events(): number { return this.eventCount; }

  add(events: readonly SimulationEvent[], warnings: readonly ModelWarning[], at: number): void {
    const timedKeys = new Set(events.map((e) => logKey(e.code, e.message)));
    const warned = new Set(warnings.map((w) => logKey(w.code, w.message)));
    const batch = [
      ...events.map((e) => ({ t: e.t, code: e.code, message: e.message, warning: warned.has(logKey(e.code, e.message)) })),
      ...warnings.filter((w) => !timedKeys.has(logKey(w.code, w.message))).map((w) => ({ t: at, code: w.code, message: w.message, warning: true })),
    ];
    batch.sort((a, b) => a.t - b.t); // stable: same-time entries keep the worker's order
    for (const b of batch) this.push(b.t, b.code, b.message, b.warning);
  }

  private push(t: number | null, code: string, message: string, warning: boolean): void {
    const k = logKey(code, message);
    if (this.seen.has(k)) return;
    this.seen.add(k);
    if (warning) this.warningCount++; else this.eventCount++;
    const kind = warning ? `warning ${code}` : code;
    this.items.push({ t, text: t === null ? `${kind}: ${message}` : `t = ${t.toFixed(2)} s ${kind}: ${message}`, warning });
  }
}

/** A banner's kind: a refused input (cleared by the next success) or the run's failure (cleared by the next run). */
export type BannerKind = 'refusal' | 'run';

/** A screen rectangle (CSS px from the window's top left). */
export interface ScreenRect { readonly left: number; readonly top: number; readonly right: number; readonly bottom: number }

export class Hud {
  private toastTimer = 0;
  private bannerKind: BannerKind = 'refusal';
  /** Entries of the log already in the list. */
  private logShown = 0;

  constructor(wide: boolean) {
    // The log starts open on a wide screen, closed (its summary line) on a small one.
    el<HTMLDetailsElement>('log-box').open = wide;
    // On a small screen the particulars are one line: a tap shows them all.
    const p = el('particulars');
    p.addEventListener('click', () => p.classList.toggle('sk-open'));
  }

  /** Time, state and speed; the compass from the camera bearing and the yaw (rad). */
  /** The run state alone, at once (a Stop or Reset shows before the next frame is drawn; status() says the rest). */
  runState(state: string): void {
    el('sim-state').textContent = state;
    el('status').dataset.state = state;
  }

  status(t: number, state: string, lagging: boolean, speed: number, bearing: number, yaw: number): void {
    el('sim-time').textContent = t.toFixed(2);
    el('sim-state').textContent = state === 'playing' && lagging ? 'playing (limited by CPU)' : state;
    el('sim-speed').textContent = `${speed}x`;
    const status = el('status');
    status.dataset.state = state;
    status.dataset.t = String(t);
    el('compass-rose').style.transform = `rotate(${-bearing}rad)`;
    el('compass-ship').style.transform = `rotate(${yaw - bearing}rad)`;
    // Rounded first, so 359.96 reads 0.0, not 360.0.
    const hdg = (((Math.round((10 * yaw) / DEG) / 10) % 360) + 360) % 360;
    el('heading').textContent = `heading ${hdg.toFixed(1)} deg`;
  }

  /**
   * The particulars line: the box, the sea (the newest layer during a cross-fade), the lines and
   * the hydrodynamic model in use. Called on load and after every live rebuild, so that it never
   * shows the values from before a live change.
   */
  particulars(p: ParticularsInfo, sea: SeaData | null, nLines: number, hydro: string): void {
    // A mesh's extents to the millimetre (the box's are as given).
    const mm = (x: number) => Number(x.toFixed(3));
    el('particulars').textContent = `L ${mm(p.length)} m  B ${mm(p.breadth)} m  D ${mm(p.depth)} m  draft ${p.draft.toFixed(3)} m  mass ${(p.mass / 1000).toFixed(1)} t  GM_T ${p.GM_T.toFixed(3)} m  GM_L ${p.GM_L.toFixed(1)} m` +
      (sea ? `  sea: ${sea.kind}${sea.kind !== 'none' ? `, period ${sea.characteristics.period_s.toFixed(2)} s, height ${sea.characteristics.height_m.toFixed(2)} m` : ''}` : '  sea: flat (no wave model)') +
      `  lines: ${nLines}  hydro: ${hydro}`;
  }

  /** Frames drawn per second and the render quality in force. */
  fps(fps: number, mode: string, level: string): void {
    el('sim-fps').textContent = Number.isFinite(fps) ? `${fps.toFixed(0)} fps` : '- fps';
    el('sim-fps').title = `render quality ${mode}${mode === 'auto' ? ` (now ${level})` : ''}`;
  }

  /** Not playing and nothing changed: the page draws no frames (until input, a resize or a message). */
  idle(): void {
    el('sim-fps').textContent = 'idle';
    el('sim-fps').title = 'not playing and nothing changed: no frames are drawn';
  }

  /** The visible notice once the record cap starts dropping the oldest rows. */
  rowsNotice(dropped: number, capacity: number, firstTime: number): void {
    const box = el('rows-notice');
    box.hidden = dropped === 0;
    if (dropped === 0) return;
    box.textContent = `Record full: keeping the newest ${capacity.toLocaleString('en-US')} rows (from t = ${firstTime.toFixed(1)} s); ${dropped.toLocaleString('en-US')} older rows dropped. Raise "record cap (rows)" under Playback; Export CSV (as CLI) is not limited.`;
  }

  /** The log box: every entry of the run, the newest last; the summary counts them (and names the newest while closed). */
  log(log: RunLog): void {
    const box = el<HTMLDetailsElement>('log-box'), list = el('log');
    const entries = log.entries;
    box.hidden = entries.length === 0;
    if (entries.length < this.logShown) { list.replaceChildren(); this.logShown = 0; }
    if (entries.length === this.logShown) return;
    const stick = list.scrollTop + list.clientHeight >= list.scrollHeight - 4;
    for (let i = this.logShown; i < entries.length; i++) {
      const li = document.createElement('li');
      li.textContent = entries[i].text;
      if (entries[i].warning) li.className = 'sk-warning';
      list.appendChild(li);
    }
    this.logShown = entries.length;
    const n = (k: number, what: string) => `${k} ${what}${k === 1 ? '' : 's'}`;
    el('log-summary').textContent = `Log: ${n(log.warnings, 'warning')}, ${n(log.events, 'event')}${entries.length ? ` (newest: ${entries[entries.length - 1].text})` : ''}`;
    if (stick) list.scrollTop = list.scrollHeight;
  }

  /** A new run: the log starts empty (its own build warnings come next). */
  clearLog(): void {
    el('log').replaceChildren();
    this.logShown = 0;
    el('log-box').hidden = true;
  }

  /** The log's entries as shown (tests). */
  logTexts(): string[] {
    return [...el('log').children].map((li) => li.textContent ?? '');
  }

  /**
   * Keeps the open log above the hull: where the two overlap side by side, the list's height is
   * what is left above the hull's top (scrolling inside); too little left, and only its summary
   * shows (`sk-squeezed`).
   */
  fitLog(hull: ScreenRect | null): void {
    const box = el('log-box'), list = el('log');
    if (box.hidden) return;
    box.classList.remove('sk-squeezed');
    list.style.maxHeight = '';
    if (!hull || !(box as HTMLDetailsElement).open) return;
    const b = box.getBoundingClientRect();
    if (hull.right <= b.left || hull.left >= b.right) return;
    const room = hull.top - list.getBoundingClientRect().top - 6;
    if (room < 28) box.classList.add('sk-squeezed');
    else if (room < list.scrollHeight) list.style.maxHeight = `${Math.floor(room)}px`;
  }

  /** The one banner (a new one replaces the last); `restart` offers Restart. */
  banner(text: string, kind: BannerKind, restart = false): void {
    this.bannerKind = kind;
    el('banner-text').textContent = text;
    el('banner-restart').hidden = !restart;
    el('banner').hidden = false;
  }

  hideBanner(): void { el('banner').hidden = true; }

  /** A new run: hides the banner if it shows the last run's failure (a refused input stays until a success). */
  clearRunBanner(): void { if (this.bannerKind === 'run') this.hideBanner(); }

  /**
   * Something the user did succeeded: the banner of an earlier refusal is out of date and goes (a
   * run's failure stays until the next run); the text, if any, shows as a toast.
   */
  success(text?: string): void {
    if (this.bannerKind === 'refusal') this.hideBanner();
    if (text) this.toast(text);
  }

  toast(text: string): void {
    const t = el('toast');
    t.textContent = text;
    t.hidden = false;
    clearTimeout(this.toastTimer);
    this.toastTimer = window.setTimeout(() => { t.hidden = true; }, 6000);
  }
}
