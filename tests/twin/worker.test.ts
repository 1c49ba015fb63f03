/**
 * The twin's worker messages through SimHost (as the page's twin worker gets them): parse a
 * record, compare, calibrate one run per timer callback with progress, Cancel between runs, and
 * the same fitted values as the CLI's calibration in this thread; refusals never throw.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { SimHost } from '../../src/worker/host.ts';
import type { FromWorker, TwinRecordData } from '../../src/worker/protocol.ts';
import { measuredSectionFrom } from '../../src/physics/twin/scenario.ts';
import { calibrate } from '../../src/physics/twin/calibrate.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';

function host() {
  const out: FromWorker[] = [];
  const timers: (() => void)[] = [];
  const h = new SimHost({ post: (m) => out.push(m), now: () => 0, setTimer: (cb) => { timers.push(cb); return cb; }, clearTimer: (t) => { const i = timers.indexOf(t as () => void); if (i >= 0) timers.splice(i, 1); } });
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
    const direct = calibrate(sc, FITS.map((f) => (f.includes('=') ? { path: f.split('=')[0], lo: 0, hi: 1e9 } : { path: f })), { maxIterations: 8 });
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
