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

/** The log's entries: each warning once (timed if it also came as an event), then the other events. */
export function logEntries(warnings: readonly ModelWarning[], events: readonly SimulationEvent[]): { text: string; warning: boolean }[] {
  const seen = new Set<string>();
  const key = (code: string, message: string) => `${code}\u0000${message}`;
  const timed = new Map(events.map((e) => [key(e.code, e.message), e]));
  const out: { text: string; warning: boolean }[] = [];
  for (const w of warnings) {
    const k = key(w.code, w.message);
    if (seen.has(k)) continue;
    seen.add(k);
    const e = timed.get(k);
    out.push({ text: e ? `t = ${e.t.toFixed(2)} s warning ${w.code}: ${w.message}` : `warning ${w.code}: ${w.message}`, warning: true });
  }
  for (const e of events) {
    const k = key(e.code, e.message);
    if (seen.has(k)) continue;
    seen.add(k);
    out.push({ text: `t = ${e.t.toFixed(2)} s ${e.code}: ${e.message}`, warning: false });
  }
  return out;
}

export class Hud {
  private toastTimer = 0;

  /** Time, state and speed; the compass from the camera bearing and the yaw (rad). */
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
    el('particulars').textContent = `L ${p.length} m  B ${p.breadth} m  D ${p.depth} m  draft ${p.draft.toFixed(3)} m  mass ${(p.mass / 1000).toFixed(1)} t  GM_T ${p.GM_T.toFixed(3)} m  GM_L ${p.GM_L.toFixed(1)} m` +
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

  /**
   * One entry per warning: a warning raised during the run is also an event (with its time); it
   * is listed once, as the event, marked as a warning.
   */
  log(warnings: readonly ModelWarning[], events: readonly SimulationEvent[]): void {
    const log = el('log');
    log.replaceChildren();
    const items = logEntries(warnings, events);
    for (const item of items.slice(-8)) {
      const li = document.createElement('li');
      li.textContent = item.text;
      if (item.warning) li.className = 'sk-warning';
      log.appendChild(li);
    }
  }

  /** Whether the banner shows a failure of the current run (which the next scenario clears). */
  private bannerIsRun = false;

  /** The one banner; `run` marks a failure of the current run, cleared by clearRunBanner. */
  banner(text: string, restart: boolean, run = false): void {
    this.bannerIsRun = run;
    el('banner-text').textContent = text;
    el('banner-restart').hidden = !restart;
    el('banner').hidden = false;
  }

  hideBanner(): void { el('banner').hidden = true; }

  /** A new scenario: hides the banner if it shows the last run's failure (a refused input stays). */
  clearRunBanner(): void { if (this.bannerIsRun) this.hideBanner(); }

  toast(text: string): void {
    const t = el('toast');
    t.textContent = text;
    t.hidden = false;
    clearTimeout(this.toastTimer);
    this.toastTimer = window.setTimeout(() => { t.hidden = true; }, 6000);
  }
}
