/**
 * Issue 26, item 5, in-process: a run whose state grows without bound stops with an integration
 * failure naming the cause, keeping its rows (the CLI, the analyses and the worker); the work
 * budget and --max-wall hold for decay, rao and mooring-curve as for the run, within one slice of
 * bounded work (a few steps or rows); --jobs beyond the cores is cut to them.
 */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { availableParallelism, tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main, EXIT_INTEGRATION, EXIT_INVALID, EXIT_LIMIT, type CliIo } from '../../src/cli/main.ts';
import { cappedJobs } from '../../src/cli/analysisCommands.ts';
import { parseCsv } from '../../src/physics/output/csv.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { SimHost } from '../../src/worker/host.ts';
import type { FromWorker } from '../../src/worker/protocol.ts';
import { patchNetcdf4, referenceBytes } from '../helpers/hostileHydro.ts';
import { quietJsfiveWarnings } from '../helpers/quietJsfive.ts';

quietJsfiveWarnings();
const dir = mkdtempSync(join(tmpdir(), 'seakeep-runaway-'));
const unstable = join(dir, 'negroll.nc');
writeFileSync(unstable, patchNetcdf4(referenceBytes('barge_T3.nc'), 'hydrostatic_stiffness', [[21, -1.3e7]]));

function cli(args: string[], more: Partial<CliIo> = {}) {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; }, ...more });
  return { code, out, err };
}

const RUNAWAY = /integration stopped at t = ([\d.]+) s: runaway: roll rate p = [\d.]+ deg\/s is beyond \+-1146 deg\/s \(20 rad\/s\): the motion grows without bound; the floating position is unstable in roll \(C44 = -1\.300e\+7 N m\) \(warning hydro\.unstable_floating_position\)/;

describe('runaways stop', () => {
  it('a database with negative roll stiffness: the run stops with exit 3 naming the cause, rows kept, in a fraction of the time', () => {
    const t0 = performance.now();
    const r = cli(['--preset', 'free-roll', '--duration', '20', '--hydro', unstable]);
    expect(performance.now() - t0).toBeLessThan(20_000); // on 27da52b: 20 s simulated did not finish in 150 s
    expect(r.code).toBe(EXIT_INTEGRATION);
    const m = RUNAWAY.exec(r.err);
    expect(m, r.err).not.toBeNull();
    const csv = parseCsv(r.out);
    expect(csv.comments.some((c) => RUNAWAY.test(c) && c.startsWith('# failure: '))).toBe(true);
    const t = Number(m![1]);
    expect(t).toBeGreaterThan(1);
    expect(t).toBeLessThan(20);
    // Every grid row before the failure is there, all finite.
    expect(csv.rows.at(-1)![0]).toBeCloseTo(Math.floor(t / 0.05) * 0.05, 9);
    for (const row of csv.rows) for (const v of row) expect(Number.isFinite(v)).toBe(true);
  });

  it('decay on it: exit 3 with the runaway named', () => {
    const r = cli(['decay', '--preset', 'free-roll', '--hydro', unstable]);
    expect(r.code).toBe(EXIT_INTEGRATION);
    expect(r.err).toMatch(RUNAWAY);
  });

  it('the worker: a failure message naming the runaway, the rows before it posted', async () => {
    let now = 0;
    const timers: { at: number; cb: () => void; id: number }[] = [];
    let nextId = 1;
    const out: FromWorker[] = [];
    const host = new SimHost({
      post: (m) => out.push(m), now: () => now,
      setTimer: (cb, ms) => { const id = nextId++; timers.push({ at: now + ms, cb, id }); return id; },
      clearTimer: (h) => { const i = timers.findIndex((t) => t.id === h); if (i >= 0) timers.splice(i, 1); },
    });
    const bytes = patchNetcdf4(referenceBytes('barge_T3.nc'), 'hydrostatic_stiffness', [[21, -1.3e7]]);
    host.handle({ type: 'hydro', id: 1, files: [{ name: 'negroll.nc', bytes: bytes.buffer as ArrayBuffer }] });
    for (let i = 0; i < 400 && !out.some((m) => m.type === 'hydro-loaded' || m.type === 'hydro-error'); i++) await new Promise((r) => setTimeout(r, 25));
    expect(out.filter((m) => m.type === 'hydro-error')).toEqual([]);
    host.handle({ type: 'load', epoch: 2, scenario: presetScenario('free-roll') });
    host.handle({ type: 'play', epoch: 2, from: 0, speed: 50 });
    for (let k = 0; k < 20_000 && !out.some((m) => m.type === 'failed'); k++) {
      now += 16;
      timers.sort((a, b) => a.at - b.at);
      while (timers[0] && timers[0].at <= now) timers.shift()!.cb();
    }
    const failed = out.find((m) => m.type === 'failed');
    expect(failed?.type === 'failed' && failed.message).toMatch(RUNAWAY);
    const rows = out.filter((m) => m.type === 'rows' && m.epoch === 2).reduce((n, m) => n + (m.type === 'rows' ? m.count : 0), 0);
    expect(rows).toBeGreaterThan(20);
  });
});

describe('--max-wall and the work budget for every subcommand', () => {
  it('decay, rao and mooring-curve stop at --max-wall with exit 5 and a trailer, within one slice', () => {
    let clock = 0;
    const now = () => (clock += 50); // every look at the clock costs 50 ms
    const d = cli(['decay', '--preset', 'free-roll', '--duration', '100000', '--max-wall', '2', '--allow-long'], { now });
    expect(d.code).toBe(EXIT_LIMIT);
    expect(d.out).toMatch(/^# seakeep decay: .*\n# stopped: wall-clock limit --max-wall 2 s reached at t = [\d.]+ s of the decay run: no result; the analysis is not complete\n$/);
    clock = 0;
    const r = cli(['rao', '--preset', 'free-roll', '--heading', '90', '--omega', '0.5,0.6,0.7', '--jobs', '1', '--max-wall', '2'], { now });
    expect(r.code).toBe(EXIT_LIMIT);
    expect(parseCsv(r.out).comments.at(-1)).toMatch(/^# stopped: wall-clock limit --max-wall 2 s reached at omega = 0\.[567] rad\/s: [0-2] of 3 frequencies written; the sweep is not complete$/);
    clock = 0;
    const m = cli(['mooring-curve', '--preset', 'wave-mooring', '--offsets', '-20:20:0.5', '--max-wall', '1'], { now });
    expect(m.code).toBe(EXIT_LIMIT);
    expect(parseCsv(m.out).comments.at(-1)).toMatch(/^# stopped: wall-clock limit --max-wall 1 s reached at offset [-\d.]+ m: \d+ of 81 offsets written; the curve is not complete$/);
  });

  it('a decay or rao over the work budget is refused up front without --allow-long (exit 2)', () => {
    const file = join(dir, 'heavy.json');
    writeFileSync(file, JSON.stringify({ ...presetScenario('free-roll'), solver: { max_step_s: 0.001 } }));
    const d = cli(['decay', file, '--duration', '604800']);
    expect(d.code).toBe(EXIT_INVALID);
    expect(d.err).toMatch(/^decay: this decay run is estimated to take about \d+ s of wall time .* beyond the 600 s budget: add --allow-long/);
    const omegas = Array.from({ length: 400 }, (_, k) => (0.3 + k * 0.004).toFixed(3)).join(',');
    const r = cli(['rao', file, '--heading', '90', '--omega', omegas, '--jobs', '1']);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(/^rao: this sweep of 400 frequencies is estimated to take about \d+ s of wall time/);
  });

  it('--jobs beyond the cores is cut to the cores with a note', () => {
    const cores = availableParallelism();
    expect(cappedJobs(256, cores)).toEqual({ jobs: cores, note: `--jobs 256 is more than this machine's ${cores} core${cores === 1 ? '' : 's'}: ${cores} worker thread${cores === 1 ? '' : 's'} used` });
    expect(cappedJobs(1, cores)).toEqual({ jobs: 1, note: null });
    const r = cli(['rao', '--heading', '180', '--omega', '1', '--jobs', '256']);
    expect(r.code).toBe(0);
    expect(r.err).toContain(`rao: --jobs 256 is more than this machine's ${cores} core`);
  });
});
