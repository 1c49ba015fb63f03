/**
 * What the page starts with: the scenario in the link, else the one saved in this browser, else
 * the first view: the report's second demo (the barge in a regular wave on four mooring lines),
 * playing, with a note that puts the calm free barge (and a roll decay) one click away. A refused
 * link or saved scenario is said in a banner naming why and what runs instead.
 */
import { presetScenario } from '../physics/scenario/presets.ts';
import { validateWithoutModels } from '../physics/scenario/sections.ts';
import { scenarioToJson } from '../physics/scenario/validate.ts';
import { el, type Hud } from './hud.ts';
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

export function startScenario(hud: Hud): Start {
  const sources: [string, () => ReturnType<typeof loadStored>][] = [
    ['the link', () => scenarioFromHash(location.hash)],
    ['the saved scenario', () => loadStored()],
  ];
  const refused: string[] = [];
  let start: Start | null = null;
  for (const [what, get] of sources) {
    const read = get();
    if (read === null) continue;
    if (!read.ok) { refused.push(`Could not read ${what}: ${issueText(read.issues)}.`); continue; }
    const v = validateWithoutModels(read.value);
    if (v.ok) {
      start = { scenario: scenarioToJson(v.scenario), label: '(custom)', firstView: false };
      if (refused.length) refused.push(`Running ${what} instead.`);
      break;
    }
    refused.push(`The scenario in ${what} is invalid and was not loaded: ${issueText(v.issues)}.`);
  }
  if (!start) {
    const v = validateWithoutModels(presetScenario(FIRST_VIEW_PRESET));
    if (!v.ok) throw new Error('first-view scenario invalid');
    start = { scenario: scenarioToJson(v.scenario), label: FIRST_VIEW_PRESET, firstView: true };
    if (refused.length) refused.push(`Running the ${FIRST_VIEW_PRESET} demo instead (Calm free barge below for the defaults).`);
  }
  if (refused.length) hud.banner(refused.join(' '), 'refusal');
  return start;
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
