/**
 * Frames on demand: while playing, every animation frame (or at the ?fps cap, sleeping on a timer
 * in between rather than waking at every vsync); otherwise only for IDLE_AFTER_MS after something
 * that can change the picture (wake()), then no frame callbacks at all. Each drawn frame's time
 * (its start to the next frame callback) goes to the render-quality controller.
 */
import type { QualityController } from './quality.ts';

/** How long a page that is not playing keeps drawing after the last thing that could change it (ms). */
export const IDLE_AFTER_MS = 1000;

export interface FrameLoopHooks {
  /** Draws one frame at `now` (performance.now() ms). */
  draw(now: number): void;
  playing(): boolean;
  /** Nothing to draw any more (not playing, nothing changed). */
  idle(): void;
  /** The controller changed the level: apply it. */
  qualityChanged(): void;
}

export class FrameLoop {
  /** Frames drawn per second over the last second (NaN while idle). */
  fps = NaN;
  /**
   * Frames are drawn while playing, and otherwise only until this time (performance.now() ms):
   * a paused page redrew the same picture at full rate (1.7 CPU cores under SwiftShader, 0.5 at
   * 8 fps) though nothing in it moves.
   */
  private awakeUntil = Infinity;
  /** A frame callback (or the timer before one) is scheduled. */
  private pending = false;
  private lastDraw = -Infinity;
  /** Start of the last drawn frame, until the next frame callback measures it. */
  private drawnAt: number | null = null;
  private fpsFrames = 0;
  private fpsClock = 0;

  /** `minFrameMs`: the ?fps cap (0 = every animation frame). */
  constructor(private readonly minFrameMs: number, private readonly quality: QualityController, private readonly hooks: FrameLoopHooks, private readonly perf: boolean) {}

  /** Draws frames for the next IDLE_AFTER_MS even while not playing. */
  wake(): void {
    this.awakeUntil = performance.now() + IDLE_AFTER_MS;
    this.request();
  }

  request(): void {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(this.frame);
  }

  private readonly frame = (): void => {
    this.pending = false;
    const start = performance.now();
    if (this.drawnAt !== null) {
      if (this.quality.frame(start - this.drawnAt) !== null) this.hooks.qualityChanged();
      this.drawnAt = null;
    }
    // Idle: no callbacks at all until wake() (an empty animation frame still costs the page a frame).
    if (!this.hooks.playing() && start > this.awakeUntil) {
      this.hooks.idle();
      this.fps = NaN; this.fpsFrames = 0; this.fpsClock = start;
      return;
    }
    const wait = this.lastDraw + this.minFrameMs - 2 - start;
    if (wait > 0) {
      // Under a frame cap, sleep to just before the next frame is due rather than take every vsync.
      if (wait > 20) { this.pending = true; setTimeout(this.frameAfterSleep, wait - 12); } else this.request();
      return;
    }
    this.lastDraw = start;
    this.drawnAt = start;
    this.countFps(start);
    this.hooks.draw(start);
    if (this.perf) performance.measure('sk-frame', { start, end: performance.now() });
    this.request();
  };

  private readonly frameAfterSleep = (): void => { requestAnimationFrame(this.frame); };

  private countFps(now: number): void {
    this.fpsFrames++;
    if (now - this.fpsClock >= 1000) {
      this.fps = (1000 * this.fpsFrames) / (now - this.fpsClock);
      this.fpsFrames = 0;
      this.fpsClock = now;
    }
  }
}
