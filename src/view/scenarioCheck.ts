/**
 * Every new scenario the page adopts (a link, the saved scenario, an upload, a preset, the
 * defaults, the twin's, a new hull's) is checked in the physics worker (worker/scenarioCheck.ts:
 * the CLI's validation, its timed changes built one by one, and the model build), not on the main
 * thread: the main thread parses the text, posts it and shows "checking" at once, the run in
 * progress plays on meanwhile, and a long check shows its progress with Cancel. A refusal names
 * field, value and range (the caller's banner) and leaves the previous scenario as it was.
 */
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';
import type { FromWorker, ToWorker } from '../worker/protocol.ts';
import { el } from './hud.ts';

/** A check shorter than this shows no progress box (a preset's takes a few ms): only the status says "checking". */
export const CHECK_BOX_DELAY_MS = 150;

export interface CheckRequest {
  /** What is checked, for the progress box ('the scenario in the link', 'frozen.json'). */
  readonly what: string;
  accepted(scenario: Record<string, unknown>): void;
  refused(issues: readonly ValidationIssue[]): void;
  /** Cancel was clicked (or a newer check replaced this one: then nothing is called). */
  cancelled?(): void;
  /** What Cancel does, for the box (default: nothing changes). */
  readonly cancelText?: string;
}

type CheckMessage = Extract<FromWorker, { type: 'check-progress' | 'checked' }>;

export class ScenarioChecker {
  private nextId = 0;
  private pending: { readonly id: number; readonly request: CheckRequest; readonly at: number; done: number; total: number } | null = null;
  private boxTimer = 0;
  private readonly box = el('check');

  constructor(private readonly post: (msg: ToWorker) => void, private readonly changed: () => void) {
    el('check-cancel').addEventListener('click', () => this.cancel());
  }

  /** A check is in flight. */
  get checking(): boolean { return this.pending !== null; }

  /** Checks `raw` in the worker (a check in flight is replaced: its request hears nothing more). */
  check(raw: unknown, request: CheckRequest): void {
    this.pending = { id: ++this.nextId, request, at: performance.now(), done: 0, total: 0 };
    this.post({ type: 'check', id: this.nextId, scenario: raw });
    clearTimeout(this.boxTimer);
    this.boxTimer = window.setTimeout(() => this.render(), CHECK_BOX_DELAY_MS);
    this.changed();
  }

  /** Cancel: the worker drops the check; the page keeps what it had. */
  cancel(): void {
    const p = this.pending;
    if (!p) return;
    this.post({ type: 'cancel-check', id: p.id });
    this.end();
    p.request.cancelled?.();
  }

  /** The worker's answers ('check-progress', 'checked'); those of a replaced check are dropped. */
  onMessage(msg: CheckMessage): void {
    const p = this.pending;
    if (!p || msg.id !== p.id) return;
    if (msg.type === 'check-progress') {
      p.done = msg.done;
      p.total = msg.total;
      if (!this.box.hidden) this.render();
      return;
    }
    if (msg.cancelled) return; // a cancel of ours: already ended
    this.end();
    if (msg.scenario) p.request.accepted(msg.scenario);
    else p.request.refused(msg.issues);
  }

  debugState(): { checking: boolean; what: string | null; done: number; total: number; boxShown: boolean } {
    const p = this.pending;
    return { checking: p !== null, what: p?.request.what ?? null, done: p?.done ?? 0, total: p?.total ?? 0, boxShown: !this.box.hidden };
  }

  private end(): void {
    this.pending = null;
    clearTimeout(this.boxTimer);
    this.box.hidden = true;
    this.changed();
  }

  private render(): void {
    const p = this.pending;
    if (!p) return;
    const changes = p.total > 0 ? `: timed change ${p.done} of ${p.total} checked` : '';
    el('check-text').textContent = `Checking ${p.request.what}${changes}. The page stays live: ${p.request.cancelText ?? 'Cancel keeps what runs now'}.`;
    const bar = el<HTMLProgressElement>('check-progress');
    bar.hidden = p.total === 0;
    bar.value = p.total > 0 ? p.done / p.total : 0;
    this.box.hidden = false;
  }
}
