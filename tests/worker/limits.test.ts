/**
 * The worker under the heaviest scenarios it accepts: it looks at its clock inside an advance, so
 * a tick ends by its deadline however long the output interval or small the steps, and Pause,
 * Stop and a new scenario act at the next message. The clock is fake: it moves 1 ms each time it
 * is read, i.e. the test counts how often the worker looks at it, not how fast this machine is.
 */
import { describe, expect, it } from 'vitest';
import { EXPORT_MAX_BYTES, STEPS_PER_CLOCK_CHECK } from '../../src/physics/scenario/limits.ts';
import { SimHost, TICK_BUDGET_MS } from '../../src/worker/host.ts';
import type { FromWorker } from '../../src/worker/protocol.ts';
import { mooredWith, spreadLines } from '../limits/helpers.ts';

function harness() {
  let now = 0;
  const timers: { cb: () => void; id: number }[] = [];
  const out: FromWorker[] = [];
  let id = 1;
  const host = new SimHost({
    post: (m) => out.push(m),
    now: () => (now += 1),
    setTimer: (cb) => { timers.push({ cb, id: id++ }); return id - 1; },
    clearTimer: (h) => { const i = timers.findIndex((t) => t.id === h); if (i >= 0) timers.splice(i, 1); },
  });
  const fire = () => { const t = timers.shift(); t?.cb(); return t !== undefined; };
  return { host, out, fire, timers, get now() { return now; } };
}

/** The page hang: 40 lines, 1e-4 s steps, a row every 60 s (a 7.7 kB link). */
const HEAVY = mooredWith(spreadLines(40), { solver: { max_step_s: 1e-4 }, simulation: { output_interval_s: 60, duration_s: 600 } });

describe('SimHost with the heaviest accepted scenarios', () => {
  it('accepts the issue\'s scenario, and each tick ends within its budget: a few steps per look at the clock', () => {
    const h = harness();
    h.host.handle({ type: 'load', epoch: 1, scenario: HEAVY });
    expect(h.out[0].type).toBe('loaded');
    h.host.handle({ type: 'play', epoch: 1, from: 0, speed: 1000 });
    const sim = (h.host as unknown as { run: { prepared: { built: { simulation: { stats: { accepted: number } } } } } }).run.prepared.built.simulation;
    for (let tick = 0; tick < 5; tick++) {
      const before = sim.stats.accepted, t0 = h.now;
      expect(h.fire()).toBe(true);
      const steps = sim.stats.accepted - before, looks = h.now - t0;
      expect(steps).toBeGreaterThan(0);
      // The deadline is TICK_BUDGET_MS clock readings away; one chunk of steps between readings.
      expect(looks).toBeLessThanOrEqual(TICK_BUDGET_MS + 3);
      expect(steps).toBeLessThanOrEqual((looks + 1) * STEPS_PER_CLOCK_CHECK);
    }
    // Pause: nothing more is scheduled, and no rows come after it.
    h.host.handle({ type: 'pause', epoch: 1 });
    const posted = h.out.length;
    expect(h.timers).toHaveLength(0);
    h.host.tick();
    expect(h.out.length).toBe(posted);
    // A new scenario replaces it at once (loaded, with its first row).
    h.host.handle({ type: 'load', epoch: 2, scenario: { simulation: { duration_s: 1 } } });
    expect(h.out.slice(posted).map((m) => m.type)).toEqual(['loaded', 'rows']);
  });

  it('the largest accepted mooring (64 lines) runs tick by tick within the budget', () => {
    const h = harness();
    h.host.handle({ type: 'load', epoch: 1, scenario: mooredWith(spreadLines(64), { solver: { max_step_s: 2e-4 } }) });
    expect(h.out[0].type).toBe('loaded');
    h.host.handle({ type: 'play', epoch: 1, from: 0, speed: 1000 });
    const t0 = h.now;
    h.fire();
    expect(h.now - t0).toBeLessThanOrEqual(TICK_BUDGET_MS + 3);
  });

  it('an export too big for the page is refused before running, naming the size; an exception still gets a reply', () => {
    const h = harness();
    h.host.handle({ type: 'export', id: 3, scenario: { simulation: { output_interval_s: 0.001 } }, duration: 604800, command: 'simulate --duration 604800' });
    const csv = h.out.find((m) => m.type === 'csv');
    expect(csv && csv.type === 'csv' && csv.text).toBe('');
    expect(csv && csv.type === 'csv' && csv.failure).toMatch(new RegExp(`would be about [\\d.]+ GB \\(604800001 rows of 23 columns\\), beyond the page's ${EXPORT_MAX_BYTES / 1e6} MB export limit`));
    const hostile = new Proxy({}, { ownKeys() { throw new RangeError('Invalid string length'); } });
    h.host.handle({ type: 'export', id: 4, scenario: hostile, duration: 1, command: 'simulate' });
    const reply = h.out.find((m) => m.type === 'csv' && m.id === 4);
    expect(reply && reply.type === 'csv' && reply.failure).toMatch(/the export failed: RangeError: Invalid string length/);
  });
});
