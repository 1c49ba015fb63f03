/**
 * Adaptive render quality: a pure controller that watches frame times and steps the quality
 * level down when frames exceed their budget and up again when there is headroom. Each level is
 * a pixel ratio and a sea-mesh resolution (drawing only: the physics and the recorded rows never
 * depend on it). Frame times are injected, so it is tested without a browser.
 */

export interface QualityLevel {
  readonly name: string;
  /** Fraction of the device pixel ratio the canvas is drawn at. */
  readonly pixelScale: number;
  /** Sea grid cells per side (the grid has (n+1)^2 vertices). */
  readonly seaSegments: number;
}

/** Lowest first. */
export const QUALITY_LEVELS: readonly QualityLevel[] = [
  { name: 'lowest', pixelScale: 0.4, seaSegments: 48 },
  { name: 'low', pixelScale: 0.55, seaSegments: 80 },
  { name: 'medium', pixelScale: 0.75, seaSegments: 128 },
  { name: 'high', pixelScale: 1, seaSegments: 200 },
];

export type QualityMode = 'auto' | 'high' | 'medium' | 'low' | 'lowest';
export const QUALITY_MODES: readonly QualityMode[] = ['auto', 'high', 'medium', 'low', 'lowest'];

export interface QualityOptions {
  /** Frame-time budget (ms): a window whose median exceeds it steps down. */
  readonly budgetMs: number;
  /** Step up when the window's median is below headroom x budget. */
  readonly headroom: number;
  /** Frames per decision window. */
  readonly window: number;
  /** Windows of headroom needed before stepping up (doubles after an up-step that had to be undone). */
  readonly upWindows: number;
}

export const DEFAULT_QUALITY_OPTIONS: QualityOptions = { budgetMs: 1000 / 30, headroom: 0.55, window: 12, upWindows: 3 };

/** The auto controller never draws the canvas at fewer device pixels per CSS pixel than this. */
export const AUTO_MIN_PIXELS_PER_CSS_PX = 0.5;

/**
 * The lowest level 'auto' may step down to on a screen of `deviceRatio` device pixels per CSS
 * pixel (capped at 2, as the scene): the first whose canvas keeps at least half the CSS
 * resolution (on a 1x screen 'low', 0.55; 'lowest', 0.4, drew a 1280 x 550 view as 512 x 220).
 */
export function autoFloorLevel(deviceRatio: number): number {
  const r = Math.min(Math.max(deviceRatio || 1, 0.5), 2);
  const i = QUALITY_LEVELS.findIndex((l) => l.pixelScale * r >= AUTO_MIN_PIXELS_PER_CSS_PX - 1e-9);
  return i < 0 ? QUALITY_LEVELS.length - 1 : i;
}

/** Where 'auto' starts: 'low' on a software rasteriser (a slow first few seconds otherwise), else 'high'. */
export function startLevel(software: boolean): number {
  return software ? QUALITY_LEVELS.findIndex((l) => l.name === 'low') : QUALITY_LEVELS.length - 1;
}

export class QualityController {
  private mode: QualityMode = 'auto';
  private current: number;
  private readonly samples: number[] = [];
  private goodWindows = 0;
  private upWindowsNeeded: number;
  /** Set right after an up-step: a slow window straight after it means the step did not fit. */
  private justRaised = false;

  /** `floor`: the lowest level 'auto' steps down to (autoFloorLevel); a fixed mode may go lower. */
  constructor(private readonly opts: QualityOptions = DEFAULT_QUALITY_OPTIONS, start = QUALITY_LEVELS.length - 1, private readonly floor = 0) {
    this.current = Math.max(start, floor);
    this.upWindowsNeeded = opts.upWindows;
  }

  get level(): number { return this.current; }
  get levelInfo(): QualityLevel { return QUALITY_LEVELS[this.current]; }
  get currentMode(): QualityMode { return this.mode; }

  /** A fixed level, or 'auto'. Returns the level now in force. */
  setMode(mode: QualityMode): number {
    this.mode = mode;
    this.samples.length = 0;
    this.goodWindows = 0;
    if (mode !== 'auto') this.current = QUALITY_LEVELS.findIndex((l) => l.name === mode);
    else this.current = Math.max(this.current, this.floor);
    return this.current;
  }

  /**
   * One drawn frame's time (ms, from its start to the next frame callback). Returns the new level
   * index when it changes, else null.
   */
  frame(ms: number): number | null {
    if (this.mode !== 'auto' || !(ms >= 0) || !Number.isFinite(ms)) return null;
    this.samples.push(ms);
    if (this.samples.length < this.opts.window) return null;
    const sorted = [...this.samples].sort((a, b) => a - b);
    const median = sorted[sorted.length >> 1];
    this.samples.length = 0;
    const { budgetMs, headroom } = this.opts;
    if (median > budgetMs) {
      this.goodWindows = 0;
      if (this.justRaised) this.upWindowsNeeded = Math.min(this.upWindowsNeeded * 2, 64);
      this.justRaised = false;
      if (this.current > this.floor) { this.current--; return this.current; }
      return null;
    }
    this.justRaised = false;
    if (median < headroom * budgetMs && this.current < QUALITY_LEVELS.length - 1) {
      if (++this.goodWindows >= this.upWindowsNeeded) {
        this.goodWindows = 0;
        this.justRaised = true;
        this.current++;
        return this.current;
      }
    } else {
      this.goodWindows = 0;
    }
    return null;
  }
}
