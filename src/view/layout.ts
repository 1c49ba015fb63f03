/**
 * The responsive shell. Three layouts, set as body[data-layout] (style.css does the sizes):
 *   'wide'      the view above a strip of side-by-side charts, the panel open at the right;
 *   'narrow'    (a phone upright) the view above tabbed charts, the panel a drawer, closed at start;
 *   'landscape' (a phone on its side: short and wide) the view at the left at full height, the
 *               charts in a column at the right behind tabs, the panel a drawer over them.
 * The settings panel opens and closes behind the Settings button; the About box. A new panel
 * folder or chart needs nothing here: the drawer scrolls, the charts go behind tabs (plots.ts).
 */
import { el } from './hud.ts';

export type LayoutMode = 'wide' | 'narrow' | 'landscape';

/** Below this width the layout is 'narrow'... */
export const NARROW_PX = 700;
/** ...and below this height, on a screen wider than high, 'landscape'. */
export const SHORT_PX = 500;

export function layoutModeFor(width: number, height: number): LayoutMode {
  if (height < SHORT_PX && width > height) return 'landscape';
  return width < NARROW_PX ? 'narrow' : 'wide';
}

export class Layout {
  private current: LayoutMode;
  private readonly toggle = el<HTMLButtonElement>('panel-toggle');

  /** `refit` resizes the scene and the charts once the layout changed. */
  constructor(panel: HTMLElement, private readonly refit: () => void) {
    this.current = layoutModeFor(window.innerWidth, window.innerHeight);
    document.body.dataset.layout = this.current;
    this.setOpen(this.current === 'wide');
    this.toggle.addEventListener('click', () => this.setOpen(!this.panelOpen));
    panel.setAttribute('aria-label', 'Settings');
    window.addEventListener('resize', () => this.update());

    const about = el('about'), aboutToggle = el<HTMLButtonElement>('about-toggle');
    const showAbout = (open: boolean) => { about.hidden = !open; aboutToggle.setAttribute('aria-expanded', String(open)); };
    aboutToggle.addEventListener('click', () => showAbout(about.hidden));
    el('about-close').addEventListener('click', () => showAbout(false));
    window.addEventListener('keydown', (e) => { if (e.key === 'Escape') showAbout(false); });
  }

  get mode(): LayoutMode { return this.current; }

  get panelOpen(): boolean { return !document.body.classList.contains('sk-panel-closed'); }

  /** Opens or closes the settings drawer. */
  setOpen(open: boolean): void {
    document.body.classList.toggle('sk-panel-closed', !open);
    this.toggle.setAttribute('aria-expanded', String(open));
    this.toggle.textContent = open ? 'Hide settings' : 'Settings';
    this.refit();
  }

  /** A resize that changes the layout (a phone turned) starts it as it would start: the drawer open only when wide. */
  private update(): void {
    const mode = layoutModeFor(window.innerWidth, window.innerHeight);
    if (mode === this.current) return;
    this.current = mode;
    document.body.dataset.layout = mode;
    this.setOpen(mode === 'wide');
  }
}
