/* eslint-disable @typescript-eslint/no-explicit-any -- scenario JSON edited in place */
/** The worker's host, driven from Node with a fake clock and timer (no Web Worker needed). */
import { describe, expect, it } from 'vitest';
import { prepareScenario, runCsv, runToCsv } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { withRunDuration } from '../../src/physics/scenario/events.ts';
import { findParam } from '../../src/physics/scenario/sections.ts';
import { BATCH_WALL_S, LEAD_WALL_S, SPARE_BUFFERS, SimHost, TICK_MS } from '../../src/worker/host.ts';
import type { FromWorker, ToWorker } from '../../src/worker/protocol.ts';

/** A scenario without sea and mooring (when those sections exist), so runs are quick. */
function calm(extra: Record<string, unknown> = {}): Record<string, unknown> {
  return {
    ...(findParam('sea.type') ? { sea: { type: 'none' } } : {}),
    ...(findParam('mooring.enabled') ? { mooring: { enabled: false } } : {}),
    ...extra,
  };
}

function harness() {
  let now = 0;
  const timers: { at: number; cb: () => void; id: number }[] = [];
  let nextId = 1;
  const out: FromWorker[] = [];
  const host = new SimHost({
    post: (m) => out.push(m),
    now: () => now,
    setTimer: (cb, ms) => { const id = nextId++; timers.push({ at: now + ms, cb, id }); return id; },
    clearTimer: (h) => { const i = timers.findIndex((t) => t.id === h); if (i >= 0) timers.splice(i, 1); },
  });
  /** Advances the fake clock, firing due timers in order. */
  const run = (ms: number, step = TICK_MS) => {
    const end = now + ms;
    while (now < end) {
      now = Math.min(end, now + step);
      for (;;) {
        timers.sort((a, b) => a.at - b.at);
        const due = timers[0];
        if (!due || due.at > now) break;
        timers.shift();
        due.cb();
      }
    }
  };
  const send = (m: ToWorker) => host.handle(m);
  const rows = (epoch: number) => {
    const all: number[][] = [];
    for (const m of out) {
      if (m.type !== 'rows' || m.epoch !== epoch) continue;
      for (let i = 0; i < m.count; i++) all.push(Array.from(m.data.subarray(i * m.columns, (i + 1) * m.columns)));
    }
    return all;
  };
  return { host, out, run, send, rows, get now() { return now; } };
}

describe('SimHost', () => {
  it('loads a scenario: run info, then the initial row at t = 0, paused', () => {
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: calm({ initial: { roll_deg: 10 } }) });
    expect(h.out[0].type).toBe('loaded');
    const info = (h.out[0] as Extract<FromWorker, { type: 'loaded' }>).info;
    expect(info.channels.slice(0, 5)).toEqual(['t_s', 'x_m', 'y_m', 'z_m', 'roll_deg']);
    expect(info.particulars.draft).toBeCloseTo(3, 6);
    const r = h.rows(1);
    expect(r.length).toBe(1);
    expect(r[0][0]).toBe(0);
    expect(r[0][4]).toBe(10);
    h.run(1000);
    expect(h.rows(1).length).toBe(1); // paused: nothing more
  });

  it('plays in real time times the speed, on the fixed output grid, and pause stops it', () => {
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: calm({ initial: { roll_deg: 10 } }) });
    h.send({ type: 'play', epoch: 1, from: 0, speed: 4 });
    h.run(1000);
    const r = h.rows(1);
    const tLast = r[r.length - 1][0];
    expect(tLast).toBeGreaterThanOrEqual(4);
    expect(tLast).toBeLessThan(4 + (LEAD_WALL_S + BATCH_WALL_S) * 4 + 0.2); // at most the lead and a batch ahead
    r.forEach((row, i) => expect(row[0]).toBeCloseTo(i * 0.05, 9));
    h.send({ type: 'pause', epoch: 1 });
    const n = h.rows(1).length;
    h.run(1000);
    expect(h.rows(1).length).toBe(n);
    // Play again from the page's playhead.
    h.send({ type: 'play', epoch: 1, from: tLast, speed: 1 });
    h.run(500);
    expect(h.rows(1).length).toBeGreaterThan(n);
  });

  it('gives bit-identical rows to one uninterrupted run, whatever the ticks (free and moored)', () => {
    const cases = [
      { scenario: calm({ initial: { roll_deg: 10 } }), speed: 20, tick: 7 },
      { scenario: presetScenario('wave-mooring'), speed: 7, tick: 11 },
    ];
    for (const [k, c] of cases.entries()) {
      const h = harness();
      h.send({ type: 'load', epoch: 3 + k, scenario: c.scenario });
      h.send({ type: 'play', epoch: 3 + k, from: 0, speed: c.speed });
      h.run(1000, c.tick);
      const got = h.rows(3 + k);
      const p = prepareScenario(c.scenario);
      if (!p.ok) throw new Error('invalid');
      const ref: number[][] = [];
      p.value.built.simulation.advance(got[got.length - 1][0], (row) => ref.push(Array.from(row)));
      expect(got.length).toBeGreaterThan(100);
      expect(got.length).toBe(ref.length);
      for (let i = 0; i < ref.length; i++) expect(got[i].every((v, j) => Object.is(v, ref[i][j])), `row ${i}`).toBe(true);
    }
  });

  it('reuses the row buffers the page hands back, and the rows stay bit-identical to one run', () => {
    // As the page does: copy the rows out when they arrive, then hand the buffer back.
    const scenario = presetScenario('wave-mooring');
    let now = 0;
    let timer: (() => void) | null = null;
    const got: number[][] = [];
    const buffers = new Set<Float64Array>();
    let posts = 0, errors = 0;
    const host: SimHost = new SimHost({
      post: (m) => {
        if (m.type === 'error') errors++;
        if (m.type !== 'rows' || m.count === 0) return;
        posts++;
        buffers.add(m.data);
        for (let i = 0; i < m.count; i++) got.push(Array.from(m.data.subarray(i * m.columns, (i + 1) * m.columns)));
        host.handle({ type: 'recycle', data: m.data });
      },
      now: () => now,
      setTimer: (cb) => { timer = cb; return 1; },
      clearTimer: () => { timer = null; },
    });
    host.handle({ type: 'load', epoch: 1, scenario });
    host.handle({ type: 'play', epoch: 1, from: 0, speed: 3 });
    // 7 s of frames: about ten posts a second (BATCH_WALL_S).
    for (let k = 0; k < 420; k++) {
      now += 1000 / 60;
      const cb = timer as (() => void) | null;
      timer = null;
      if (cb) cb(); else host.tick();
    }
    const p = prepareScenario(scenario);
    if (!p.ok) throw new Error('invalid');
    const ref: number[][] = [];
    p.value.built.simulation.advance(got[got.length - 1][0], (row) => ref.push(Array.from(row)));
    expect(posts).toBeGreaterThan(50);
    // Handed back at once, one buffer serves every post after the first few (a batch larger than it gets a new one).
    expect(buffers.size).toBeLessThanOrEqual(SPARE_BUFFERS);
    expect(got.length).toBe(ref.length);
    for (let i = 0; i < ref.length; i++) expect(got[i].every((v, j) => Object.is(v, ref[i][j])), `row ${i}`).toBe(true);
    // What is not a whole posted buffer is ignored, never an error.
    const whole = new Float64Array(64);
    for (const data of [new Float64Array(0), whole.subarray(8), new Uint8Array(8), null, whole, whole] as unknown as Float64Array[]) host.handle({ type: 'recycle', data });
    host.tick();
    expect(errors).toBe(0);
  });

  it('at 1x posts a batch of rows up to about ten times a second (rows 0.05 s apart), not one post per row', () => {
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: calm({ initial: { roll_deg: 10 } }) });
    h.send({ type: 'play', epoch: 1, from: 0, speed: 1 });
    h.run(10000, 1000 / 60);
    const posts = h.out.filter((m) => m.type === 'rows' && m.count > 0).length;
    const rows = h.rows(1).length;
    expect(rows).toBeGreaterThanOrEqual(200); // 10 s of rows, none missing
    // Each post carries BATCH_WALL_S or more of rows (the old pattern: 20 posts a second, one row each).
    expect(posts).toBeLessThanOrEqual((10 / BATCH_WALL_S) * 1.2);
    expect(posts).toBeGreaterThanOrEqual(40);
    expect(rows / posts).toBeGreaterThanOrEqual(2);
  });

  it('a new load (stop, reset) starts a new epoch from the initial state, every time', () => {
    const h = harness();
    for (let epoch = 1; epoch <= 3; epoch++) {
      h.send({ type: 'load', epoch, scenario: calm({ initial: { roll_deg: 5 } }) });
      h.send({ type: 'play', epoch, from: 0, speed: 10 });
      h.run(300);
      const r = h.rows(epoch);
      expect(r[0][0]).toBe(0);
      expect(r[0][4]).toBe(5);
      expect(r[r.length - 1][0]).toBeGreaterThan(2.5);
    }
    // Messages for an old epoch are ignored.
    const before = h.out.length;
    h.send({ type: 'play', epoch: 1, from: 0, speed: 1 });
    h.send({ type: 'pause', epoch: 3 });
    h.run(200);
    expect(h.out.length).toBe(before);
  });

  it('refuses an invalid scenario with the issues', () => {
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: { vessel: { fullness: 2 } } });
    const m = h.out[0];
    expect(m.type).toBe('invalid');
    if (m.type === 'invalid') expect(m.issues[0].path).toBe('vessel.fullness');
  });

  it('applies live fields to the running simulation and reports reset fields', () => {
    const h = harness();
    const s = calm({ initial: { roll_deg: 10 } });
    h.send({ type: 'load', epoch: 1, scenario: s });
    const info = (h.out[0] as Extract<FromWorker, { type: 'loaded' }>).info;
    const next = JSON.parse(JSON.stringify(info.scenario));
    next.damping.b44_N_m_s = 5e7;
    next.environment.steady_force_y_N = 1e5;
    next.simulation.output_interval_s = 0.1;
    h.send({ type: 'live', epoch: 1, scenario: next });
    const reply = h.out.find((m) => m.type === 'live-applied');
    expect(reply).toBeDefined();
    if (reply?.type === 'live-applied') {
      expect([...reply.applied].sort()).toEqual(['damping.b44_N_m_s', 'environment.steady_force_y_N']);
      expect(reply.needsReset).toEqual(['simulation.output_interval_s']);
      // Paused after the initial row: the change takes effect at the next grid time.
      expect(reply.event).toEqual({ t_s: info.outputInterval, set: { 'damping.b44_N_m_s': 5e7, 'environment.steady_force_y_N': 1e5 } });
    }
    // The heavier roll damping shows: roll decays much faster than without it.
    h.send({ type: 'play', epoch: 1, from: 0, speed: 20 });
    h.run(1000);
    const r = h.rows(1);
    const late = r.filter((row) => row[0] > 15).map((row) => Math.abs(row[4]));
    expect(Math.max(...late)).toBeLessThan(2);
    const sway = r[r.length - 1][2];
    expect(sway).toBeGreaterThan(0); // pushed east by the steady force
  });

  it.each(['bem', 'closed-form'])('%s: live edits while playing are recorded as events whose replay gives the same rows bit for bit', (model) => {
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: { hydrodynamics: { model }, sea: { type: 'regular', regular: { amplitude_m: 0.5, period_s: 6 }, transition_s: 4 }, mooring: { enabled: true } } });
    const info = (h.out[0] as Extract<FromWorker, { type: 'loaded' }>).info;
    const edits: [number, (s: any) => void][] = [
      [900, (s) => { s.sea.regular.amplitude_m = 1; }],
      [1700, (s) => { s.initial.roll_deg = 8; }],
      [2600, (s) => { s.vessel.fullness = 0.6; s.mooring.radial_distance_m = 205; }],
    ];
    const current = JSON.parse(JSON.stringify(info.scenario));
    h.send({ type: 'play', epoch: 1, from: 0, speed: 4 });
    let elapsed = 0;
    for (const [at, edit] of edits) {
      h.run(at - elapsed);
      elapsed = at;
      edit(current);
      h.send({ type: 'live', epoch: 1, scenario: JSON.parse(JSON.stringify(current)) });
    }
    h.run(1500);
    h.send({ type: 'pause', epoch: 1 });
    const events = h.out.flatMap((m) => (m.type === 'live-applied' && m.event ? [m.event] : []));
    expect(events.length).toBe(3);
    const rows = h.rows(1);
    const last = rows[rows.length - 1][0];
    expect(last).toBeGreaterThan(events[2].t_s + 1);
    // Every change lies on the output grid, and the rows show it from there on.
    const dt = info.outputInterval;
    for (const e of events) expect(Math.abs(e.t_s / dt - Math.round(e.t_s / dt))).toBeLessThan(1e-6);
    const rollAt = rows.find((r) => r[0] === events[1].t_s);
    expect(rollAt?.[4]).toBe(8);
    // The CLI's replay of the run's scenario plus the recorded events: the same rows, bit for bit.
    const prepared = prepareScenario({ ...info.scenario, events });
    expect(prepared.ok).toBe(true);
    if (!prepared.ok) return;
    const replay: number[][] = [];
    prepared.value.built.simulation.advance(last, (r) => { replay.push(Array.from(r)); });
    expect(replay.length).toBe(rows.length);
    const firstDiff = replay.findIndex((r, i) => r.some((v, j) => !Object.is(v, rows[i][j])));
    expect(firstDiff === -1 ? null : { t: rows[firstDiff][0], events, cols: rows[firstDiff].flatMap((v, j) => (Object.is(v, replay[firstDiff][j]) ? [] : [[j, v, replay[firstDiff][j]]])) }).toBeNull();
  });

  it('bem: a live loading edit to a draft outside the built-in database is refused with the field, value and range; one inside is applied', () => {
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: calm({ hydrodynamics: { model: 'bem' } }) });
    const info = (h.out[0] as Extract<FromWorker, { type: 'loaded' }>).info;
    const next = JSON.parse(JSON.stringify(info.scenario));
    next.vessel.fullness = 0.7;
    h.send({ type: 'live', epoch: 1, scenario: next });
    const reply = h.out[h.out.length - 1];
    expect(reply.type).toBe('live-rejected');
    if (reply.type === 'live-rejected') {
      expect(reply.issues[0].path).toBe('vessel.fullness');
      expect(reply.issues[0].message).toMatch(/^vessel\.fullness = 0\.7: the loading gives a draft of 3\.570 m, outside the built-in barge BEM database's 1\.5-3\.5 m/);
    }
    next.vessel.fullness = 0.6;
    h.send({ type: 'live', epoch: 1, scenario: next });
    const ok = [...h.out].reverse().find((m) => m.type === 'live-applied');
    expect(ok?.type === 'live-applied' && ok.applied).toEqual(['vessel.fullness']);
    // The run goes on through the change (the memory carried over), no failure.
    h.send({ type: 'play', epoch: 1, from: 0, speed: 4 });
    h.run(2000);
    expect(h.rows(1).length).toBeGreaterThan(10);
    expect(h.out.some((m) => m.type === 'failed')).toBe(false);
  });

  it('refuses a live edit that the rebuild would fail on, and leaves the run untouched', () => {
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: calm() });
    const info = (h.out[0] as Extract<FromWorker, { type: 'loaded' }>).info;
    const next = JSON.parse(JSON.stringify(info.scenario));
    next.environment.water_depth_m = 2.5;
    h.send({ type: 'live', epoch: 1, scenario: next });
    const reply = h.out[h.out.length - 1];
    expect(reply.type).toBe('live-rejected');
    if (reply.type === 'live-rejected') expect(reply.issues[0]).toMatchObject({ path: 'environment.water_depth_m' });
    // The next edit is compared with the run as it is (the refused value is not taken).
    next.environment.water_depth_m = 40;
    next.damping.b44_N_m_s = 4e6;
    h.send({ type: 'live', epoch: 1, scenario: next });
    const ok = [...h.out].reverse().find((m) => m.type === 'live-applied');
    expect(ok?.type === 'live-applied' && ok.applied).toEqual(['damping.b44_N_m_s']);
  });

  it('reports an integration failure once, keeps the rows, and stops', () => {
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: calm({ initial: { roll_deg: 10 }, solver: { max_steps: 100 } }) });
    h.send({ type: 'play', epoch: 1, from: 0, speed: 50 });
    h.run(2000);
    const failed = h.out.filter((m) => m.type === 'failed');
    expect(failed.length).toBe(1);
    expect(h.rows(1).length).toBeGreaterThan(1);
    const n = h.out.length;
    h.run(1000);
    expect(h.out.length).toBe(n);
  });

  it('exports exactly the CLI run (runToCsv) for a scenario and duration', () => {
    const h = harness();
    const s = calm({ initial: { roll_deg: 10 } });
    h.send({ type: 'export', id: 7, scenario: s, duration: 3.5, command: 'simulate seakeep-scenario.json --duration 3.5' });
    const m = h.out[0];
    expect(m.type).toBe('csv');
    // As the CLI's --duration: the scenario written says the run's length (issue 25).
    const p = prepareScenario(withRunDuration(s, 3.5).scenario);
    if (!p.ok || m.type !== 'csv') throw new Error('bad');
    let ref = '';
    runToCsv(p.value, 'simulate seakeep-scenario.json --duration 3.5', (c) => { ref += c; }, 3.5);
    expect(m.text).toBe(ref);
    // The CLI's path: rows as bytes (writeShortest), the same characters.
    const p2 = prepareScenario(withRunDuration(s, 3.5).scenario);
    if (!p2.ok) throw new Error('bad');
    let cli = '';
    runCsv(p2.value, 'simulate seakeep-scenario.json --duration 3.5', (c) => { cli += c; }, { duration: 3.5, writeRows: (b) => { cli += Buffer.from(b).toString('latin1'); } });
    expect(m.text).toBe(cli);
    expect(m.failure).toBeNull();
  });

  it('sends the Sea components and mooring lines when the scenario has them', () => {
    if (!findParam('sea.type') || !findParam('mooring.enabled')) return;
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: { sea: { type: 'regular' }, mooring: { enabled: true } } });
    const m = h.out[0];
    expect(m.type).toBe('loaded');
    if (m.type !== 'loaded') return;
    expect(m.info.sea?.amplitude.length).toBe(1);
    expect(m.info.mooring?.lines.length).toBe(4);
    expect(m.info.channels).toContain('bow_starboard_tension_kN');
    expect(m.info.mooring?.lines.map((l) => [l.name, l.channel])).toEqual([['bow starboard', 'bow_starboard'], ['bow port', 'bow_port'], ['stern port', 'stern_port'], ['stern starboard', 'stern_starboard']]);
  });
});
