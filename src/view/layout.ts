/**
 * The responsive shell: the settings panel is a drawer (open at start on wide screens, closed on a
 * phone) behind the Settings button, and the About box. Sizes come from style.css; this only
 * toggles classes and tells the scene and plots to fit again.
 */
import { el } from './hud.ts';

/** Below this width the panel starts closed and opens over the view. */
export const NARROW_PX = 700;

export function installLayout(panel: HTMLElement, refit: () => void): void {
  const toggle = el<HTMLButtonElement>('panel-toggle');
  const setOpen = (open: boolean) => {
    document.body.classList.toggle('sk-panel-closed', !open);
    toggle.setAttribute('aria-expanded', String(open));
    toggle.textContent = open ? 'Hide settings' : 'Settings';
    refit();
  };
  setOpen(window.innerWidth >= NARROW_PX);
  toggle.addEventListener('click', () => setOpen(document.body.classList.contains('sk-panel-closed')));
  panel.setAttribute('aria-label', 'Settings');

  const about = el('about'), aboutToggle = el<HTMLButtonElement>('about-toggle');
  const showAbout = (open: boolean) => { about.hidden = !open; aboutToggle.setAttribute('aria-expanded', String(open)); };
  aboutToggle.addEventListener('click', () => showAbout(about.hidden));
  el('about-close').addEventListener('click', () => showAbout(false));
  window.addEventListener('keydown', (e) => { if (e.key === 'Escape') showAbout(false); });
}
