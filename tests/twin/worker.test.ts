/**
 * The twin's worker messages through SimHost (as the page's twin worker gets them): parse a
 * record, compare, calibrate one run per timer callback with progress, Cancel between runs, and
 * the same fitted values as the CLI's calibration in this thread; refusals never throw. The
 * page's pool (src/view/twinPool.ts) with SimHost-backed workers behind structured clones, their
 * messages interleaved in a seeded random order: the same bits as in this thread, as one worker
 * and as the CLI with --jobs 1 and 2; Cancel, malformed and stale residuals, a worker's refusal.
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { SimHost } from '../../src/worker/host.ts';
import type { FromWorker, HydroUploadFile, ToWorker, TwinCalibrationData, TwinPort, TwinRecordData } from '../../src/worker/protocol.ts';
import { measuredSectionFrom } from '../../src/physics/twin/scenario.ts';
import { calibrate } from '../../src/physics/twin/calibrate.ts';
import { parseRecordText } from '../../src/physics/twin/record.ts';
import { parseMapArgument } from '../../src/physics/twin/channels.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { Random } from '../../src/physics/math/random.ts';
import { main } from '../../src/cli/main.ts';
import { twinPoolSize, TwinWorkerPool, type PoolWorker } from '../../src/view/twinPool.ts';

/** A SimHost with a timer queue; `slow`: its clock moves 1 s a look (every run looks long enough for the pool). */
function host(slow = false) {
  const out: FromWorker[] = [];
  const timers: (() => void)[] = [];
  let clock = 0;
  const h = new SimHost({ post: (m) => out.push(m), now: () => (slow ? (clock += 1000) : 0), setTimer: (cb) => { timers.push(cb); return cb; }, clearTimer: (t) => { const i = timers.indexOf(t as () => void); if (i >= 0) timers.splice(i, 1); } });
  const drain = (max = 100_000) => { for (let i = 0; i < max && timers.length > 0; i++) timers.shift()!(); };
  return { h, out, drain, timers };
}

const TEXT = readFileSync('examples/twin/roll-decay.csv', 'utf8');
const FITS = ['damping.b44_N_m_s', 'damping.b44_quadratic_N_m_s2=0:1e9'];

function parsed(): TwinRecordData {
  const { h, out } = host();
  h.handle({ type: 'twin-parse', id: 1, name: 'roll-decay.csv', text: TEXT });
  const r = out.find((m) => m.type === 'analysis-result');
  if (!r || r.type !== 'analysis-result' || r.result.kind !== 'twin-record') throw new Error(JSON.stringify(out));
  return r.result.record;
}

function scenario(rec: TwinRecordData) {
  const map = [
    { channel: 'time', column: 'Time [s]', unit: 's', flip: false }, { channel: 'roll', column: 'Roll [rad]', unit: 'rad', flip: true },
    { channel: 'sway', column: 'Sway [m]', unit: 'm', flip: true }, { channel: 'heave', column: 'Heave [mm]', unit: 'mm', flip: true },
  ];
  return { ...presetScenario('free-roll')!, vessel: { r44_m: 3.3 }, measured: measuredSectionFrom(rec.file, rec.format, rec.columns.map((c) => c.name), rec.data, map) };
}

const specs = (fits: readonly string[]) => fits.map((f) => { const [path, b] = f.split('='); if (!b) return { path }; const [lo, hi] = b.split(':').map(Number); return { path, lo, hi }; });
/** The in-thread calibration of the decay record (FITS, 8 iterations) that two tests compare with: run once. */
let decayFit: ReturnType<typeof calibrate> | undefined;
const directDecayFit = () => (decayFit ??= calibrate(scenario(parsed()), specs(FITS), { maxIterations: 8 }));

describe('the twin worker', () => {
  it('parses a record: columns, units, data, the guessed map; a bad file is an analysis-error naming the line', () => {
    const rec = parsed();
    expect(rec.columns.map((c) => c.unit)).toEqual(['s', 'rad', 'm', 'mm']);
    expect(rec.rows).toBe(931);
    expect(rec.guessed.map((m) => m.channel)).toEqual(['time', 'roll', 'sway', 'heave']);
    const { h, out } = host();
    h.handle({ type: 'twin-parse', id: 2, name: 'bad.csv', text: 'a,b\n1,2\n3\n' });
    expect(out[0]).toMatchObject({ type: 'analysis-error', id: 2, cancelled: false });
    expect((out[0] as { message: string }).message).toMatch(/^bad\.csv: line 3: 1 cells/);
  });

  it('compares: the metrics and the run scenario with the window and offset written in', () => {
    const { h, out } = host();
    h.handle({ type: 'twin-compare', id: 3, scenario: scenario(parsed()) });
    const r = out.find((m) => m.type === 'analysis-result');
    if (!r || r.type !== 'analysis-result' || r.result.kind !== 'twin-compare') throw new Error(JSON.stringify(out).slice(0, 500));
    const c = r.result.comparison;
    expect(c.kind).toBe('decay');
    expect((c.scenario.measured as { window_s: number[] }).window_s).toEqual(c.window_s);
    expect((c.scenario.measured as { time_offset_s: number }).time_offset_s).toBe(0);
    expect((c.scenario.initial as { roll_deg: number }).roll_deg).toBeLessThan(-6);
    expect(c.metrics.roll.rel_l2).toBeGreaterThan(0.05);
  });

  it('calibrates one run per timer callback, with progress after each; the fitted values are the in-thread calibration\'s bit for bit', () => {
    const sc = scenario(parsed());
    const { h, out, drain } = host();
    h.handle({ type: 'twin-calibrate', id: 4, scenario: sc, fits: FITS, maxIterations: 8 });
    drain();
    const progress = out.filter((m) => m.type === 'analysis-progress');
    const r = out.find((m) => m.type === 'analysis-result');
    if (!r || r.type !== 'analysis-result' || r.result.kind !== 'twin-calibrate') throw new Error(JSON.stringify(out.at(-1)).slice(0, 500));
    const c = r.result.calibration;
    expect(progress.length).toBeGreaterThanOrEqual(c.runs - 2);
    const direct = directDecayFit();
    if (!direct.ok) throw new Error('direct failed');
    for (const [p, v] of Object.entries(direct.value.parameters)) {
      expect(c.parameters[p].value).toBe(v.value);
      expect(c.parameters[p].std).toBe(v.std);
    }
    expect(c.runs).toBe(direct.value.runs);
    expect(c.metrics).toEqual(direct.value.metrics);
  });

  it('Cancel between runs: one analysis-error "cancelled", no result', () => {
    const { h, out, timers } = host();
    h.handle({ type: 'twin-calibrate', id: 5, scenario: scenario(parsed()), fits: FITS });
    for (let i = 0; i < 5; i++) timers.shift()!();
    h.handle({ type: 'cancel-analysis', id: 5 });
    expect(timers).toHaveLength(0);
    expect(out.filter((m) => m.type === 'analysis-error')).toEqual([{ type: 'analysis-error', id: 5, message: 'cancelled', cancelled: true, issues: [] }]);
    expect(out.some((m) => m.type === 'analysis-result')).toBe(false);
  });

  it('refusals: an oversize scenario value, a bad fit, an unknown field: analysis-error, never a throw', () => {
    const { h, out, drain } = host();
    h.handle({ type: 'twin-compare', id: 6, scenario: { measured: { data: [Array.from({ length: 60_000 }, () => 0)] } } });
    h.handle({ type: 'twin-calibrate', id: 7, scenario: scenario(parsed()), fits: ['damping.b44_N_m_s=9:1'] });
    h.handle({ type: 'twin-calibrate', id: 8, scenario: scenario(parsed()), fits: ['damping.nope'] });
    drain();
    const errs = out.filter((m) => m.type === 'analysis-error') as { id: number; message: string }[];
    expect(errs.map((e) => e.id)).toEqual([6, 7, 8]);
    expect(errs[0].message).toMatch(/beyond the limit of 50000/);
    expect(errs[1].message).toMatch(/HI must be above LO/);
    expect(errs[2].message).toMatch(/--fit damping\.nope: unknown field/);
  });
});

/**
 * Fake Workers and MessageChannels: SimHosts behind structured clones, each direction of each
 * worker and port a FIFO channel, the channels served in a seeded random order (messages of
 * different workers interleave as they will).
 */
class Channels {
  private readonly queues: (() => void)[][] = [];
  constructor(private readonly rng: Random) {}
  channel(): (task: () => void) => void {
    const q: (() => void)[] = [];
    this.queues.push(q);
    return (task) => q.push(task);
  }
  drain(max = 1_000_000): number {
    let n = 0;
    for (; n < max; n++) {
      const live = this.queues.filter((q) => q.length > 0);
      if (live.length === 0) break;
      live[Math.floor(this.rng.nextFloat() * live.length)].shift()!();
    }
    return n;
  }
}

type FakePort = TwinPort & { closed: boolean; received: unknown[] };

function fakeChannel(ch: Channels): { port1: FakePort; port2: FakePort } {
  // As a MessagePort: messages wait until onmessage is set (that starts the port).
  const make = (): FakePort & { deliver(c: unknown): void } => {
    let handler: TwinPort['onmessage'] = null;
    const early: unknown[] = [];
    const port = {
      closed: false, received: [] as unknown[], postMessage: (_m: unknown) => {}, close() { port.closed = true; },
      get onmessage() { return handler; },
      set onmessage(f: TwinPort['onmessage']) { handler = f; while (f && early.length > 0) f({ data: early.shift() }); },
      deliver(c: unknown) { port.received.push(c); if (handler) handler({ data: c }); else early.push(c); },
    };
    return port;
  };
  const a = make(), b = make();
  const wire = (from: typeof a, to: typeof a) => {
    const q = ch.channel();
    from.postMessage = (m) => { const c = structuredClone(m); q(() => { if (!to.closed && !from.closed) to.deliver(c); }); };
  };
  wire(a, b); wire(b, a);
  return { port1: a, port2: b };
}

type FakeWorker = PoolWorker & { terminated: boolean; onmessage: ((ev: { data: FromWorker }) => void) | null };

/** Ports travel as they are (transferred); everything else as a structured clone. */
const cloneMessage = (m: ToWorker): ToWorker => (m.type === 'twin-ports' ? { ...m, ports: [...m.ports] } : m.type === 'twin-serve' ? { ...m } : structuredClone(m));

function fakeWorker(ch: Channels, slow = false): FakeWorker {
  const toWorker = ch.channel(), toPage = ch.channel(), timers = ch.channel();
  const pending = new Set<() => void>();
  const w: FakeWorker = {
    terminated: false, onmessage: null, onerror: null,
    postMessage: (m) => { const c = cloneMessage(m); toWorker(() => { if (!w.terminated) host.handle(c); }); },
    terminate: () => { w.terminated = true; },
  };
  let clock = 0;
  const host = new SimHost({
    post: (m) => { const c = structuredClone(m); toPage(() => { if (!w.terminated) w.onmessage?.({ data: c }); }); },
    now: () => (slow ? (clock += 1000) : 0),
    setTimer: (cb) => { const t = () => { if (pending.delete(t) && !w.terminated) cb(); }; pending.add(t); timers(t); return t; },
    clearTimer: (t) => { pending.delete(t as () => void); },
  });
  return w;
}

/** The page's side of a pool calibration (TwinView's): on 'twin-pool' the pool is started and its ports handed over. */
function poolCalibration(msg: Extract<ToWorker, { type: 'twin-calibrate' }>, seed: number, slow = true, hydro: HydroUploadFile[] | null = null) {
  const ch = new Channels(new Random(seed));
  const spawned: FakeWorker[] = [];
  const ports: FakePort[] = [];
  const pool = new TwinWorkerPool(() => { const w = fakeWorker(ch); spawned.push(w); return w; }, () => { const c = fakeChannel(ch); ports.push(c.port2); return c; });
  const coordinator = fakeWorker(ch, slow);
  const out: FromWorker[] = [];
  const errors: string[] = [];
  coordinator.onmessage = (ev) => {
    const m = ev.data;
    out.push(m);
    if (m.type === 'twin-pool') coordinator.postMessage({ type: 'twin-ports', id: m.id, ports: pool.open(m.size, (e) => errors.push(e)) });
    if (m.type === 'analysis-result' || m.type === 'analysis-error') pool.close();
  };
  // An uploaded database first (the host queues the calibration behind its read).
  if (hydro) coordinator.postMessage({ type: 'hydro', id: 99, files: hydro });
  coordinator.postMessage(msg);
  const result = () => {
    const r = out.find((m) => m.type === 'analysis-result');
    return r && r.type === 'analysis-result' && r.result.kind === 'twin-calibrate' ? r.result.calibration : null;
  };
  const runsDone = () => out.filter((m) => m.type === 'analysis-progress').length - 1;
  return { ch, pool, coordinator, out, errors, spawned, ports, result, runsDone };
}

function expectSameFit(a: Pick<TwinCalibrationData, 'parameters' | 'runs' | 'metrics'>, b: Pick<TwinCalibrationData, 'parameters' | 'runs' | 'metrics'>): void {
  for (const [p, v] of Object.entries(b.parameters)) {
    expect(a.parameters[p].value, p).toBe(v.value);
    expect(a.parameters[p].std, p).toBe(v.std);
  }
  expect(a.runs).toBe(b.runs);
  expect(a.metrics).toEqual(b.metrics);
}

const FITS3 = ['damping.b44_N_m_s', 'damping.b44_quadratic_N_m_s2=0:1e9', 'vessel.r44_m'];

describe('the page\'s pool of twin workers', () => {
  it('sizes: the cores, at most 4 and at most the fitted fields; under 2 no pool', () => {
    expect([twinPoolSize(2, 3), twinPoolSize(16, 3), twinPoolSize(16, 9), twinPoolSize(1, 3), twinPoolSize(undefined, 3), twinPoolSize(8, 1)]).toEqual([2, 3, 4, 1, 1, 1]);
  });

  it('a decay calibration, 3 fields, pools of 2 and 3 workers in three interleavings: the in-thread, one-worker and CLI --jobs 1 and 2 bits; every worker ran points', () => {
    const sc = { ...scenario(parsed()), vessel: {} };
    const direct = calibrate(sc, specs(FITS3), { maxIterations: 8 });
    if (!direct.ok) throw new Error('direct failed');
    // One worker, its own runs (the serial path).
    const one = host();
    one.h.handle({ type: 'twin-calibrate', id: 1, scenario: sc, fits: FITS3, maxIterations: 8 });
    one.drain();
    const serial = one.out.find((m) => m.type === 'analysis-result');
    if (!serial || serial.type !== 'analysis-result' || serial.result.kind !== 'twin-calibrate') throw new Error('serial failed');
    expectSameFit(serial.result.calibration, direct.value);
    expect(serial.result.calibration.poolRuns).toEqual([]);
    // The CLI, one thread and two.
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-twin-pool-'));
    writeFileSync(join(dir, 'start.json'), JSON.stringify(sc));
    for (const jobs of ['1', '2']) {
      let err = '';
      const code = main(['calibrate', join(dir, 'start.json'), ...FITS3.flatMap((f) => ['--fit', f]), '--max-iterations', '8', '--jobs', jobs, '--out', join(dir, `fit-${jobs}.json`)], { stdout: () => {}, stderr: (t) => { err += t; } });
      expect(code, err).toBe(0);
      if (jobs === '2') expect(err).toMatch(/on 2 worker threads/);
      expectSameFit(JSON.parse(readFileSync(join(dir, `fit-${jobs}.json`), 'utf8')), direct.value);
    }
    for (const [size, seed] of [[2, 1], [3, 2], [3, 7]] as const) {
      const run = poolCalibration({ type: 'twin-calibrate', id: 9, scenario: sc, fits: FITS3, maxIterations: 8, pool: size }, seed);
      run.ch.drain();
      expect(run.errors).toEqual([]);
      const c = run.result();
      if (!c) throw new Error(JSON.stringify(run.out.at(-1)).slice(0, 400));
      expectSameFit(c, direct.value);
      // Every evaluated run but the one that timed a run went through the pool (the start is the first run, the after run the calibrating worker's).
      expect(c.poolRuns).toHaveLength(size);
      expect(c.poolRuns.reduce((a, b) => a + b, 0)).toBe(c.runs - 3);
      for (const n of c.poolRuns) expect(n).toBeGreaterThan(0);
      expect(run.runsDone()).toBe(c.runs - 2);
      // The context travelled once to each pool worker; the ports are closed and the pool stopped at the end.
      expect(run.ports).toHaveLength(size);
      for (const port of run.ports) expect(port.received.filter((m) => (m as { context: unknown }).context !== null)).toHaveLength(1);
      expect(run.spawned.every((w) => w.terminated)).toBe(true);
      expect(run.ports.every((port) => port.closed)).toBe(false);
    }
  }, 120_000);

  it('on an uploaded database, the pool runs its points on that database: the bits of the calibrating worker alone on it (not the built-in barge\'s)', async () => {
    const sc = { ...scenario(parsed()), vessel: {} };
    const upload = (): HydroUploadFile[] => {
      const b = readFileSync('tests/reference/bem/barge_T3.nc');
      return [{ name: 'barge_T3.nc', bytes: b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer }];
    };
    const settle = async (drain: () => void, done: () => boolean) => {
      for (let i = 0; i < 400 && !done(); i++) { drain(); if (!done()) await new Promise((r) => setTimeout(r, 25)); }
    };
    const msg = { type: 'twin-calibrate', id: 21, scenario: sc, fits: FITS, maxIterations: 4 } as const;
    // The calibrating worker alone on the uploaded database.
    const one = host();
    one.h.handle({ type: 'hydro', id: 20, files: upload() });
    one.h.handle(msg);
    await settle(() => one.drain(), () => one.out.some((m) => m.type === 'analysis-result' || m.type === 'analysis-error'));
    const serial = one.out.find((m) => m.type === 'analysis-result');
    if (!serial || serial.type !== 'analysis-result' || serial.result.kind !== 'twin-calibrate') throw new Error(JSON.stringify(one.out.at(-1)).slice(0, 400));
    expect(one.out.some((m) => m.type === 'hydro-loaded' && m.summary !== null)).toBe(true);
    // The database matters to the fit (else this test could not tell the two apart).
    const builtIn = calibrate(sc, specs(FITS), { maxIterations: 4 });
    if (!builtIn.ok) throw new Error('built-in calibration failed');
    expect(serial.result.calibration.parameters['damping.b44_N_m_s'].value).not.toBe(builtIn.value.parameters['damping.b44_N_m_s'].value);
    // A pool of 2 (a fresh worker each, with no database of its own) gives the same bits.
    const run = poolCalibration({ ...msg, pool: 2 }, 6, true, upload());
    await settle(() => run.ch.drain(), () => run.result() !== null || run.out.some((m) => m.type === 'analysis-error'));
    expect(run.errors).toEqual([]);
    const c = run.result();
    if (!c) throw new Error(JSON.stringify(run.out.at(-1)).slice(0, 400));
    expect(c.poolRuns.length === 2 && c.poolRuns.every((n) => n > 0)).toBe(true);
    expectSameFit(c, serial.result.calibration);
  }, 120_000);

  it('a wave calibration (the 600 s measured sea, 2 fields, one iteration) in a pool of 2: the in-thread bits; the slow state\'s runs side by side in the pool too', () => {
    const rec = parseRecordText(readFileSync('examples/twin/wave-response.csv', 'utf8'), 'wave-response.csv');
    if (!rec.ok) throw new Error(rec.message);
    const map = ['time=time (s)', 'eta=wave elevation (cm)', 'heave=heave (m):flip', 'roll=roll (deg)', 'sway=sway (m)'].map((m) => { const e = parseMapArgument(m, rec.value.columns); if (!e.ok) throw new Error(e.message); return e.value; });
    const base = presetScenario('wave-mooring')!;
    const sc = { ...base, sea: { ...(base.sea as object), direction_deg: 90 }, measured: measuredSectionFrom('wave-response.csv', rec.value.format, rec.value.columns.map((c) => c.name), rec.value.data, map) };
    const fits = ['vessel.kg_m', 'damping.roll_damping_ratio'];
    const direct = calibrate(sc, specs(fits), { maxIterations: 1 });
    if (!direct.ok) throw new Error('direct failed');
    const run = poolCalibration({ type: 'twin-calibrate', id: 3, scenario: sc, fits, maxIterations: 1, pool: 2 }, 5);
    run.ch.drain();
    const c = run.result();
    if (!c) throw new Error(JSON.stringify(run.out.at(-1)).slice(0, 400));
    expectSameFit(c, direct.value);
    expect(c.poolRuns.length === 2 && c.poolRuns.every((n) => n > 0)).toBe(true);
    // The calibrating worker ran the slow state's first run (timed), the start run and the after
    // run; the pool every other, the slow state's two more among them: each pool worker got the
    // slow state's context and then the fit's.
    expect(c.poolRuns.reduce((a, b) => a + b, 0)).toBe(c.runs - 3);
    for (const port of run.ports) expect(port.received.filter((m) => (m as { context: unknown }).context !== null).map((m) => (m as { context: { answer?: string } }).context.answer ?? 'residual')).toEqual(['run', 'residual']);
    // Two wave fits in this thread, CPU-bound: 57 s at load 15-20 beside the e2e lane, 256 s once at
    // load 15-19 (over the 180 s it had); the limit is there to stop a hang, not to time it.
  }, 600_000);

  it('a pool offered but runs shorter than POOL_MIN_RUN_MS, or no usable ports: the calibrating worker runs them itself, the same bits', () => {
    const sc = scenario(parsed());
    const direct = directDecayFit();
    if (!direct.ok) throw new Error('direct failed');
    const short = poolCalibration({ type: 'twin-calibrate', id: 10, scenario: sc, fits: FITS, maxIterations: 8, pool: 2 }, 4, false);
    short.ch.drain();
    expect(short.out.some((m) => m.type === 'twin-pool')).toBe(false);
    expect(short.spawned).toHaveLength(0);
    expectSameFit(short.result()!, direct.value);
    const { h, out, drain } = host(true);
    h.handle({ type: 'twin-calibrate', id: 11, scenario: sc, fits: FITS, maxIterations: 8, pool: 2 });
    drain();
    expect(out.filter((m) => m.type === 'twin-pool')).toEqual([{ type: 'twin-pool', id: 11, size: 2 }]);
    h.handle({ type: 'twin-ports', id: 12, ports: [] }); // another calibration's: ignored
    h.handle({ type: 'twin-ports', id: 11, ports: [] });
    drain();
    const r = out.find((m) => m.type === 'analysis-result');
    if (!r || r.type !== 'analysis-result' || r.result.kind !== 'twin-calibrate') throw new Error(JSON.stringify(out.at(-1)).slice(0, 300));
    expectSameFit(r.result.calibration, direct.value);
  }, 60_000);

  it('Cancel while the pool runs a batch: the calibrating worker says cancelled at once, the pool is stopped, no result', () => {
    const run = poolCalibration({ type: 'twin-calibrate', id: 4, scenario: scenario(parsed()), fits: FITS3, pool: 3 }, 3);
    for (let i = 0; i < 100_000 && run.runsDone() < 5; i++) run.ch.drain(1);
    expect(run.runsDone()).toBe(5);
    run.coordinator.postMessage({ type: 'cancel-analysis', id: 4 });
    run.ch.drain();
    expect(run.out.filter((m) => m.type === 'analysis-error')).toEqual([{ type: 'analysis-error', id: 4, message: 'cancelled', cancelled: true, issues: [] }]);
    expect(run.result()).toBeNull();
    expect(run.spawned.every((w) => w.terminated)).toBe(true);
  }, 60_000);

  it('a pool worker without the context, or given a bad point, answers an error on its port; the calibration ends naming it', () => {
    const ch = new Channels(new Random(1));
    const { h } = host();
    const c = fakeChannel(ch);
    h.handle({ type: 'twin-serve', port: c.port2 });
    c.port1.postMessage({ type: 'twin-evaluate', id: 8, index: 0, context: null, x: Float64Array.of(1, 2) });
    ch.drain();
    expect(c.port1.received).toEqual([expect.objectContaining({ type: 'twin-residual', id: 8, index: 0, residual: null, error: expect.stringMatching(/no calibration 8 prepared/) })]);
    // A calibration whose pool worker refuses: an analysis-error naming the point.
    const run = poolCalibration({ type: 'twin-calibrate', id: 6, scenario: scenario(parsed()), fits: FITS, pool: 2 }, 2);
    for (let i = 0; i < 100_000 && run.ports.length === 0; i++) run.ch.drain(1);
    for (const port of run.ports) {
      const send = port.postMessage.bind(port);
      port.postMessage = (m) => send({ ...m, residual: null, error: 'out of memory' } as typeof m);
    }
    run.ch.drain();
    expect(run.out.filter((m) => m.type === 'analysis-error')).toEqual([expect.objectContaining({ id: 6, cancelled: false, message: expect.stringMatching(/twin pool worker could not run point \d: out of memory/) })]);
  }, 60_000);
});
