/**
 * The measured sea reproduces its record at the reference point (an automatic band: within 1 %
 * rms of the record; a given band: exactly its part of the record); a simulated record replayed as
 * a measured sea gives the motions of the original run (within 1 % rms, both hydrodynamic models);
 * the tabulated-spectrum sea; both through the scenario and its refusals.
 */
import { describe, expect, it } from 'vitest';
import { dft } from '../../src/physics/math/fft.ts';
import { irregularSea, spectrumTableSea } from '../../src/physics/waves/sea.ts';
import { jonswapSpectrum } from '../../src/physics/waves/spectra.ts';
import { decomposeElevation, measuredSea } from '../../src/physics/waves/measured.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { validate } from '../../src/physics/scenario/sections.ts';
import { compareScenario } from '../../src/physics/twin/twin.ts';
import { runColumns } from '../../scripts/twin/synthetic.ts';

const rms = (a: ArrayLike<number>) => Math.sqrt(Array.from(a).reduce((s, v) => s + v * v, 0) / a.length);

function record(seconds: number, dt: number, jitter = 0) {
  const sea = irregularSea({ spectrum: 'jonswap', hs_m: 2, tp_s: 8, direction_deg: 90, depth_m: 40, ramp_s: 0, components: 200, seed: 3 });
  const t: number[] = [], y: number[] = [];
  for (let k = 0; k * dt <= seconds; k++) {
    const tk = 500 + k * dt + (k > 0 && jitter > 0 ? jitter * dt * Math.sin(7.3 * k) : 0);
    t.push(tk); y.push(sea.elevation(0, 0, tk - 500));
  }
  return { sea, t: Float64Array.from(t), y: Float64Array.from(y) };
}

describe('the decomposition', () => {
  it('the DFT of any length equals the direct sum', () => {
    for (const n of [7, 16, 100, 1201]) {
      const x = Array.from({ length: n }, (_, i) => Math.sin(0.37 * i) + (i % 5) * 0.1);
      const X = dft(x);
      for (const k of [0, 1, Math.floor(n / 3), n - 1]) {
        let re = 0, im = 0;
        for (let j = 0; j < n; j++) { const a = (-2 * Math.PI * j * k) / n; re += x[j] * Math.cos(a); im += x[j] * Math.sin(a); }
        expect(Math.hypot(X.re[k] - re, X.im[k] - im)).toBeLessThan(1e-10 * n);
      }
    }
  });

  it.each([[600, 0.5, 0], [300, 0.1, 0], [400, 0.25, 0.2]])('an automatic band reproduces a %s s record (dt %s s, jitter %s) within one percent rms at its samples', (seconds, dt, jitter) => {
    const { t, y } = record(seconds, dt, jitter);
    const r = decomposeElevation(t, y, { bandMinHz: null, bandMaxHz: null, maxComponents: 4000 });
    if (!r.ok) throw new Error(r.message);
    const d = r.value;
    const sea = measuredSea({ decomposition: d, direction_deg: 90, ramp_s: 0, depth_m: 40 });
    const err = Float64Array.from(t, (tk, i) => sea.elevation(0, 0, tk - t[0]) + d.mean - y[i]);
    const mean = y.reduce((a, b) => a + b, 0) / y.length;
    const dev = Float64Array.from(y, (v) => v - mean);
    expect(rms(err) / rms(dev)).toBeLessThan(0.01);
    expect(d.reproductionRmsFraction).toBeLessThan(0.01);
    // No component above 0.7 Hz or below 0.001 Hz for a JONSWAP sea of Tp 8 s (0.125 Hz).
    expect(d.bandMaxHz).toBeLessThan(0.7);
    expect(d.bandMinHz).toBeGreaterThan(0.001);
    expect(d.evenlySpaced).toBe(jitter === 0);
  });

  it('a given band keeps exactly the record\'s part in that band (and nothing else)', () => {
    const { t, y } = record(300, 0.2);
    const r = decomposeElevation(t, y, { bandMinHz: 0.08, bandMaxHz: 0.3, maxComponents: 4000 });
    if (!r.ok) throw new Error(r.message);
    const d = r.value;
    for (const w of d.omega) { expect(w / (2 * Math.PI)).toBeGreaterThanOrEqual(0.08 - 1e-12); expect(w / (2 * Math.PI)).toBeLessThanOrEqual(0.3 + 1e-12); }
    // Inside the band the decomposition is the record's own Fourier content: the kept components'
    // variance is the record's variance in the band (on the bridged grid), to rounding.
    const kept = Array.from(d.amplitude).reduce((s, a) => s + 0.5 * a * a, 0);
    expect(Math.abs(kept / d.keptVariance - 1)).toBeLessThan(1e-12);
    expect(d.reproductionRmsFraction).toBeGreaterThan(0.01);
  });

  it('the component cap keeps the most energetic bins, and the sea of the scenario warns', () => {
    const { t, y } = record(300, 0.1);
    const r = decomposeElevation(t, y, { bandMinHz: null, bandMaxHz: null, maxComponents: 20 });
    if (!r.ok) throw new Error(r.message);
    expect(r.value.omega.length).toBe(20);
    expect(r.value.binsInBand).toBeGreaterThan(20);
    expect(r.value.reproductionRmsFraction).toBeGreaterThan(0.01);
  });
});

/** A scenario `measured` section from columns (record time, values), the map naming them as they are. */
function section(cols: Record<string, ArrayLike<number>>, channels: Record<string, string>, extra: Record<string, unknown> = {}) {
  const names = Object.keys(cols);
  const unit = (ch: string) => (ch === 'time' ? 's' : ch === 'roll' || ch === 'pitch' || ch === 'yaw' ? 'deg' : 'm');
  return {
    file: 'sim.csv', format: 'delimited', columns: names, data: names.map((n) => Array.from(cols[n])),
    map: Object.entries(channels).map(([channel, column]) => ({ channel, column, unit: unit(channel), flip: false })), ...extra,
  };
}

describe('the measured sea in a scenario', () => {
  it('sea.type = "measured" reproduces the record\'s eta at the origin (ramp 0); its characteristics and derived values', () => {
    const { t, y } = record(300, 0.25);
    const measured = section({ t: t.map((v) => v - 500), eta: y }, { time: 't', eta: 'eta' });
    const p = prepareScenario({ sea: { type: 'measured', ramp_s: 0, direction_deg: 90 }, measured, simulation: { duration_s: 300, output_interval_s: 0.25 } });
    if (!p.ok) throw new Error(JSON.stringify(p.issues));
    const sim = p.value.built.simulation;
    const col = sim.channels.indexOf('wave_elev_m');
    const out: number[] = [];
    sim.advance(300, (row) => out.push(row[col]));
    const mean = y.reduce((a, b) => a + b, 0) / y.length;
    const err = out.map((v, i) => v - (y[i] - mean));
    expect(rms(err) / rms(y.map((v) => v - mean))).toBeLessThan(0.01);
    expect(sim.warnings.some((w) => w.code === 'sea.measured_band')).toBe(false);
  });

  it('refused: a measured sea without eta, a band upside down; a measured record that is not one', () => {
    const v = (s: unknown) => { const r = validate(s); return r.ok ? [] : r.issues.map((i) => i.message).join('\n'); };
    expect(v({ sea: { type: 'measured' } })).toMatch(/sea\.type = "measured" needs a measured record with an eta channel/);
    const m = section({ t: [0, 1, 2, 3], eta: [0, 1, 0, -1] }, { time: 't', eta: 'eta' });
    expect(v({ sea: { type: 'measured', measured: { band_min_hz: 0.5, band_max_hz: 0.2 } }, measured: m })).toMatch(/band_max_hz = 0.2 Hz must be above/);
    expect(v({ measured: { ...m, data: [[0, 1, 1, 2], [0, 1, 0, -1]] } })).toMatch(/row 3, column 't': the time 1 s does not increase/);
    expect(v({ measured: { ...m, data: [[0, 1, 2, 3], [0, 'x', 0, -1]] } })).toMatch(/measured\.data\[1\]\[1\]: must be a finite number or null/);
    expect(v({ measured: { ...m, window_s: [2, 9] } })).toMatch(/measured\.window_s: \[2, 9\] s is outside the record, which runs from t = 0 to 3 s/);
    expect(v({ measured: { ...m, map: [{ channel: 'time', column: 't', unit: 'furlong' }] } })).toMatch(/unit 'furlong' does not suit time/);
    expect(v({ measured: { ...m, lenght: 1 } })).toMatch(/measured\.lenght: unknown field/);
    expect(v({ measured: m })).toEqual([]);
  });

  // A simulated record of the moored barge (the wave-mooring preset's spread; a free barge drifts
  // away from its record in a few minutes) replayed as a measured sea. The first-order model (drift
  // off): the slowly varying drift of Newman's approximation is made of difference frequencies the
  // record's window cannot resolve (1/310 Hz), so the replay's slow drift and with it the phases
  // at the barge would differ by more than the 1 % judged here (heave 1.2-1.6 % with it on). The
  // slow motion damped (C_D linear 2 m/s): the waves are phased at the barge's slow position
  // (issue 25's seakeeping frame), and the start-up transient of the mooring's slow mode (84 s,
  // lightly damped at the preset's 0.2 m/s), which the replay starts differently, would still
  // differ in the window (heave 1.2-1.6 %; 0.2-0.4 % damped).
  it.each([['closed-form', 90, ['heave', 'roll']], ['bem', 90, ['heave', 'roll']], ['closed-form', 180, ['heave', 'pitch']], ['bem', 180, ['heave', 'pitch']]] as const)(
    '%s, waves towards %s deg: the replay gives the original motions within one percent rms', (model, dir, channels) => {
      const base = presetScenario('wave-mooring')!;
      const sc = {
        ...base, hydrodynamics: { model, drift: 'off' },
        sea: { type: 'jonswap', direction_deg: dir, ramp_s: 20, irregular: { hs_m: 1.5, tp_s: 7, components: 150, seed: 4 } },
        damping: { ...(base.damping as object), roll_damping_ratio: 0.05, cd_linear_m_s: 2 }, simulation: { output_interval_s: 0.1, start_from_equilibrium: true },
      };
      const run = runColumns(sc, 400);
      const measured = section({ t_s: run.columns.get('t_s')!, eta: run.columns.get('wave_elev_m')!, z: run.columns.get('z_m')!, roll: run.columns.get('roll_deg')!, pitch: run.columns.get('pitch_deg')!, ten: run.columns.get('bow_port_tension_kN')! },
        { time: 't_s', eta: 'eta', heave: 'z', roll: 'roll', pitch: 'pitch' }, { window_s: [60, 370], time_offset_s: 0 });
      measured.map.push({ channel: 'tension:bow port', column: 'ten', unit: 'kN', flip: false });
      // Both start at rest with the same ramp (the replay's then multiplies a record that already
      // ramps: the first 20 s differ, and the start-up transient they make is gone by the window).
      const r = compareScenario({ ...sc, measured });
      if (!r.ok) throw new Error(JSON.stringify(r.issues));
      const m = r.value.comparison.metrics;
      expect(m.eta.rel_l2).toBeLessThan(0.01);
      for (const ch of channels) expect(m[ch].rel_l2, ch).toBeLessThan(0.01);
      // The line's top tension (its mean and the slow drift's swing with it) follows within 2 %.
      expect(m['tension:bow port'].rel_l2).toBeLessThan(0.02);
      console.log(`replay ${model} ${dir}: ${Object.entries(m).map(([k, v]) => `${k} ${(100 * v.rel_l2).toFixed(2)} %`).join(', ')}`);
    });
});

describe('the tabulated-spectrum sea', () => {
  const f = Array.from({ length: 120 }, (_, i) => 0.03 + 0.005 * i);
  const Sf = f.map((x) => 2 * Math.PI * jonswapSpectrum(2 * Math.PI * x, 2, 8, 3.3));

  it('S(f) and the same S(omega) give the same sea; Hs = 4 sqrt(m0) of the table; seeded', () => {
    const a = spectrumTableSea({ x: f, s: Sf, variable: 'frequency_hz', components: 100, seed: 2, direction_deg: 180, depth_m: 40 });
    const b = spectrumTableSea({ x: f.map((x) => 2 * Math.PI * x), s: Sf.map((s) => s / (2 * Math.PI)), variable: 'omega_rad_s', components: 100, seed: 2, direction_deg: 180, depth_m: 40 });
    let m0 = 0;
    for (let i = 1; i < f.length; i++) m0 += 0.5 * (Sf[i - 1] + Sf[i]) * (f[i] - f[i - 1]);
    expect(Math.abs(a.characteristics.height_m / (4 * Math.sqrt(m0)) - 1)).toBeLessThan(1e-12);
    expect(Math.abs(a.characteristics.height_m / 2 - 1)).toBeLessThan(0.02);
    for (let i = 0; i < 100; i++) expect(Math.abs(a.omega[i] / b.omega[i] - 1)).toBeLessThan(1e-9);
    expect(Array.from(a.phase)).toEqual(Array.from(b.phase));
    expect(a.characteristics.period_s).toBeCloseTo(8, 0);
  });

  it('through the scenario (sea.spectrum.table), with its refusals naming the row', () => {
    const table = f.map((x, i) => [x, Sf[i]]);
    const p = prepareScenario({ sea: { type: 'spectrum', spectrum: { table, variable: 'frequency_hz' }, irregular: { components: 80, seed: 5 } } });
    if (!p.ok) throw new Error(JSON.stringify(p.issues));
    const v = (s: unknown) => { const r = validate(s); return r.ok ? '' : r.issues.map((i) => i.message).join('\n'); };
    expect(v({ sea: { type: 'spectrum' } })).toMatch(/needs sea\.spectrum\.table/);
    expect(v({ sea: { type: 'spectrum', spectrum: { table: [[0.1, 1], [0.1, 2]] } } })).toMatch(/sea\.spectrum\.table\[1\]: x = 0.1 does not increase/);
    expect(v({ sea: { type: 'spectrum', spectrum: { table: [[0.1, 1], [0.2, -2]] } } })).toMatch(/S = -2 must be in \[0, 10000\]/);
    expect(v({ sea: { type: 'spectrum', spectrum: { table: [[0.1, 0], [0.2, 0]] } } })).toMatch(/holds no energy/);
  });
});
