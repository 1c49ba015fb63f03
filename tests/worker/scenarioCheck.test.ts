/**
 * A new scenario's check in the worker (src/worker/scenarioCheck.ts, issue 26): in slices between
 * the running scenario's ticks (the run plays on), with progress, Cancel, the CLI's refusals, and
 * the model it built taken by the load that follows: the same rows as a load that checks again.
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { validate } from '../../src/physics/scenario/sections.ts';
import { scenarioToJson } from '../../src/physics/scenario/validate.ts';
import { SimHost } from '../../src/worker/host.ts';
import type { FromWorker, ToWorker } from '../../src/worker/protocol.ts';
import { CHECK_SLICE_MS } from '../../src/worker/scenarioCheck.ts';

/** SimHost with a fake clock that moves `perLook` ms at every look (so every step of a check ends its slice). */
function harness(perLook = CHECK_SLICE_MS) {
  let now = 0;
  const timers: { at: number; cb: () => void; id: number }[] = [];
  let nextId = 1;
  const out: FromWorker[] = [];
  const host = new SimHost({
    post: (m) => out.push(m),
    now: () => (now += perLook),
    setTimer: (cb, ms) => { const id = nextId++; timers.push({ at: now + ms, cb, id }); return id; },
    clearTimer: (h) => { const i = timers.findIndex((t) => t.id === h); if (i >= 0) timers.splice(i, 1); },
  });
  /** Fires timers in time order until none is left or `until` says stop. */
  const drain = (until: () => boolean = () => false, max = 100_000) => {
    for (let k = 0; k < max && timers.length > 0 && !until(); k++) {
      timers.sort((a, b) => a.at - b.at);
      const t = timers.shift()!;
      now = Math.max(now, t.at);
      t.cb();
    }
  };
  const send = (m: ToWorker) => host.handle(m);
  const rows = (epoch: number) => out.flatMap((m) => (m.type === 'rows' && m.epoch === epoch ? Array.from({ length: m.count }, (_, i) => Array.from(m.data.subarray(i * m.columns, (i + 1) * m.columns))) : []));
  const checked = (id: number) => out.find((m): m is Extract<FromWorker, { type: 'checked' }> => m.type === 'checked' && m.id === id);
  return { out, send, drain, rows, checked };
}

/** A sea of 40 components with 8 timed Hs changes (each a build to check) and a calm first run. */
const HEAVY = {
  sea: { type: 'jonswap', transition_s: 5, irregular: { hs_m: 1.5, tp_s: 8, components: 40, seed: 3 } },
  simulation: { duration_s: 60 },
  events: Array.from({ length: 8 }, (_, k) => ({ t_s: 0.5 * (k + 1), set: { 'sea.irregular.hs_m': 1.5 + 0.1 * (k % 4) } })),
};
const CALM = { sea: { type: 'none' }, mooring: { enabled: false }, initial: { roll_deg: 5 } };

describe('the worker checks a new scenario', () => {
  it('in slices while the run plays on, with progress; the load then takes the checked model: the same rows as a fresh load, and Stop (remembered validation) the same again', () => {
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: CALM });
    h.send({ type: 'play', epoch: 1, from: 0, speed: 1 });
    h.send({ type: 'check', id: 7, scenario: HEAVY });
    const before = h.rows(1).length;
    h.drain(() => h.checked(7) !== undefined);
    const done = h.checked(7)!;
    expect(done.issues).toEqual([]);
    expect(done.cancelled).toBe(false);
    expect(done.scenario).toEqual(scenarioToJson((validate(HEAVY) as { ok: true; scenario: Parameters<typeof scenarioToJson>[0] }).scenario));
    // Progress after each timed change built; the run's rows went on between the slices.
    const progress = h.out.filter((m) => m.type === 'check-progress' && m.id === 7).map((m) => (m as { done: number }).done);
    expect(progress[0]).toBe(0);
    expect(new Set(progress).size).toBeGreaterThan(4);
    expect(progress[progress.length - 1]).toBe(8);
    expect(h.rows(1).length).toBeGreaterThan(before);
    // The page loads what the worker answered (as structured clone gives it).
    h.send({ type: 'load', epoch: 2, scenario: structuredClone(done.scenario) });
    h.send({ type: 'play', epoch: 2, from: 0, speed: 5 });
    h.drain(() => h.rows(2).length > 80);
    h.send({ type: 'load', epoch: 3, scenario: structuredClone(done.scenario) });
    h.send({ type: 'play', epoch: 3, from: 0, speed: 5 });
    h.drain(() => h.rows(3).length > 80);
    const fresh = harness();
    fresh.send({ type: 'load', epoch: 1, scenario: HEAVY });
    fresh.send({ type: 'play', epoch: 1, from: 0, speed: 5 });
    fresh.drain(() => fresh.rows(1).length > 80);
    const n = 80;
    expect(h.rows(2).slice(0, n)).toEqual(fresh.rows(1).slice(0, n));
    expect(h.rows(3).slice(0, n)).toEqual(fresh.rows(1).slice(0, n));
  });

  it('a refusal names the field, the value and the range, as the CLI does; the run is untouched', () => {
    const bad = { ...HEAVY, events: HEAVY.events.map((e, k) => (k === 6 ? { ...e, set: { 'sea.irregular.hs_m': 99 } } : e)) };
    const cli = prepareScenario(bad);
    expect(cli.ok).toBe(false);
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: CALM });
    h.send({ type: 'play', epoch: 1, from: 0, speed: 1 });
    h.send({ type: 'check', id: 1, scenario: bad });
    h.drain(() => h.checked(1) !== undefined);
    const r = h.checked(1)!;
    expect(r.scenario).toBeNull();
    expect(r.issues).toEqual((cli as { issues: unknown }).issues);
    expect(r.issues.map((i) => i.message).join(' ')).toMatch(/events\[6\].*sea\.irregular\.hs_m = 99 m is outside the valid range \(0, 20\] m/);
    // The calm run plays on, and nothing was built for a load.
    const n = h.rows(1).length;
    h.drain(() => h.rows(1).length > n + 5);
    expect(h.rows(1).length).toBeGreaterThan(n + 5);
    expect(h.out.some((m) => m.type === 'invalid' || m.type === 'error')).toBe(false);
  });

  it('Cancel stops it at once (no answer but cancelled; nothing kept); a new check replaces one in progress; hostile structure is refused by the limits', () => {
    const h = harness();
    h.send({ type: 'check', id: 1, scenario: HEAVY });
    h.drain(() => h.out.filter((m) => m.type === 'check-progress').length >= 3);
    h.send({ type: 'cancel-check', id: 1 });
    expect(h.checked(1)).toMatchObject({ cancelled: true, scenario: null });
    const count = h.out.length;
    h.drain();
    expect(h.out.length).toBe(count);
    h.send({ type: 'check', id: 2, scenario: HEAVY });
    h.send({ type: 'check', id: 3, scenario: CALM });
    expect(h.checked(2)).toMatchObject({ cancelled: true });
    h.drain(() => h.checked(3) !== undefined);
    expect(h.checked(3)!.scenario).not.toBeNull();
    let deep: Record<string, unknown> = {};
    const root = deep;
    for (let i = 0; i < 200; i++) { const next = {}; deep.a = next; deep = next; }
    h.send({ type: 'check', id: 4, scenario: root });
    h.drain(() => h.checked(4) !== undefined);
    expect(h.checked(4)!.issues.length).toBe(1);
    expect(h.checked(4)!.issues[0].message).toMatch(/deep|nest/i);
  });
});
