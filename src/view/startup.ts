/**
 * What the page starts with: the scenario in the link, else the one saved in this browser, else
 * the first view: the report's second demo (the barge in a regular wave on four mooring lines),
 * playing, with a note that puts the calm free barge (and a roll decay) one click away. The main
 * thread only reads them (size, decoding, JSON limits); each is checked in the worker in turn
 * (scenarioCheck.ts). A refused link or saved scenario is said in a banner naming why and what
 * runs instead.
 */
import { presetScenario } from '../physics/scenario/presets.ts';
import { el, type Hud } from './hud.ts';
import type { ScenarioChecker } from './scenarioCheck.ts';
import { loadStored, scenarioFromHash } from './share.ts';
import { issueText } from './util.ts';

/** The first view of a new visitor: something moving. */
export const FIRST_VIEW_PRESET = 'wave-mooring';

export interface Start {
  readonly scenario: Record<string, unknown>;
  /** The preset the panel shows: the first view's, else '(custom)'. */
  readonly label: string;
  /** Nothing was given: the first view (FIRST_VIEW_PRESET). */
  readonly firstView: boolean;
}

/** Reads the link, then the saved scenario, and has each checked in turn; `start` gets the first accepted (the first view at the end). */
export function checkStart(hud: Hud, checker: ScenarioChecker, start: (s: Start) => void): void {
  const sources: [string, () => ReturnType<typeof loadStored>][] = [
    ['the link', () => scenarioFromHash(location.hash)],
    ['the saved scenario', () => loadStored()],
  ];
  const refused: string[] = [];
  const candidates: [string, unknown][] = [];
  for (const [what, get] of sources) {
    const read = get();
    if (read === null) continue;
    if (!read.ok) refused.push(`Could not read ${what}: ${issueText(read.issues)}.`);
    else candidates.push([what, read.value]);
  }
  const say = () => { if (refused.length) hud.banner(refused.join(' '), 'refusal'); };
  say();
  const next = (k: number): void => {
    if (k === candidates.length) {
      checker.check(presetScenario(FIRST_VIEW_PRESET), {
        what: 'the first view',
        accepted: (scenario) => {
          if (refused.length) { refused.push(`Running the ${FIRST_VIEW_PRESET} demo instead (Calm free barge below for the defaults).`); say(); }
          start({ scenario, label: FIRST_VIEW_PRESET, firstView: true });
        },
        refused: (issues) => { refused.push(`The first view's scenario was refused: ${issueText(issues)}.`); say(); },
      });
      return;
    }
    const [what, value] = candidates[k];
    checker.check(value, {
      what: `the scenario in ${what}`,
      cancelText: `Cancel runs ${k + 1 < candidates.length ? candidates[k + 1][0] : `the ${FIRST_VIEW_PRESET} demo`} instead`,
      accepted: (scenario) => {
        if (refused.length) { refused.push(`Running ${what} instead.`); say(); }
        start({ scenario, label: '(custom)', firstView: false });
      },
      refused: (issues) => { refused.push(`The scenario in ${what} is invalid and was not loaded: ${issueText(issues)}.`); say(); next(k + 1); },
      cancelled: () => { refused.push(`The check of the scenario in ${what} was cancelled.`); say(); next(k + 1); },
    });
  };
  next(0);
}

/** The first view's note: what plays, and the calm free barge and a roll decay one click away. */
export class Intro {
  private readonly box = el('intro');

  constructor(actions: { calm(): void; decay(): void }) {
    el('intro-calm').addEventListener('click', () => { this.hide(); actions.calm(); });
    el('intro-decay').addEventListener('click', () => { this.hide(); actions.decay(); });
    el('intro-close').addEventListener('click', () => this.hide());
  }

  show(): void {
    el('intro-text').textContent = `Playing the report's second demo: the barge in a regular wave (0.5 m, 11 s) on four catenary lines.`;
    this.box.hidden = false;
  }

  hide(): void { this.box.hidden = true; }
}
