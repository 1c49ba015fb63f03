/** The CLI's hydrodynamic-database plumbing: hydro-info and --hydro on run and decay. */
import { mkdtempSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { main, EXIT_INVALID, EXIT_OK } from '../../src/cli/main.ts';
import type { HydroSummary } from '../../src/physics/hydro/summary.ts';

const ref = (name: string) => fileURLToPath(new URL(`../reference/bem/${name}`, import.meta.url));

function run(args: string[]) {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; } });
  return { code, out, err };
}

describe('hydro-info', () => {
  it('help hydro-info offers a FILE, not --preset (the command takes no scenario)', () => {
    const r = run(['help', 'hydro-info']);
    expect(r.code).toBe(EXIT_OK);
    expect(r.out).toMatch(/usage: npm run simulate -- hydro-info FILE\[,FILE\.\.\.\]/);
    expect(r.out).not.toMatch(/--preset/);
  });

  it('prints the summary of a Capytaine file as JSON: DOFs, ranges, A_inf source, fit order and R^2 per pair', () => {
    const r = run(['hydro-info', ref('barge_T3.nc')]);
    expect(r.code).toBe(EXIT_OK);
    const s = JSON.parse(r.out) as HydroSummary;
    expect(s.dofs).toEqual(['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw']);
    expect(s.frequencies).toEqual({ count: 40, min_rad_s: 0.1, max_rad_s: 4 });
    expect(s.headings.values_deg).toEqual([0, 180, 225, 270, 315]);
    expect(s.addedMassInfiniteSource).toBe('file');
    expect(s.fit).not.toBeNull();
    const heave = s.fit!.pairs.find((p) => p.pair === 'heave-heave')!;
    expect(heave.order).toBeGreaterThanOrEqual(2);
    expect(heave.r2A).toBeGreaterThanOrEqual(0.99);
    expect(heave.r2B).toBeGreaterThanOrEqual(0.99);
    expect(s.warnings.map((w) => w.code)).toContain('hydro.headings.partial');
    expect(r.err).not.toMatch(/REFERENCE_LIST/);
  });

  it('takes a WAMIT set separated by commas, and gives the same ranges', () => {
    const r = run(['hydro-info', ['barge_T3.1', 'barge_T3.3', 'barge_T3.hst'].map(ref).join(',')]);
    expect(r.code).toBe(EXIT_OK);
    const s = JSON.parse(r.out) as HydroSummary;
    expect(s.frequencies.count).toBe(40);
    expect(s.hasHydrostaticStiffness).toBe(true);
    expect(s.warnings.map((w) => w.code)).toContain('hydro.wamit.scales');
  });

  it('refuses a missing file, a file of another format and no argument, naming the file (exit 2)', () => {
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-hydro-'));
    const bad = join(dir, 'scenario.nc');
    writeFileSync(bad, '{"vessel": {}}');
    expect(run(['hydro-info', join(dir, 'missing.nc')])).toMatchObject({ code: EXIT_INVALID, err: expect.stringMatching(/missing\.nc: cannot be read/) });
    expect(run(['hydro-info', bad])).toMatchObject({ code: EXIT_INVALID, err: expect.stringMatching(/scenario\.nc: format not recognised/) });
    expect(run(['hydro-info'])).toMatchObject({ code: EXIT_INVALID });
  });
});

describe('--hydro on the run and decay commands', () => {
  it('a run with an imported database writes rows and carries the reader\'s warnings in the CSV trailer', () => {
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-hydro-'));
    const out = join(dir, 'run.csv');
    const r = run(['--preset', 'free-heave', '--hydro', ref('barge_T3.nc'), '--duration', '2', '--out', out]);
    expect(r.code).toBe(EXIT_OK);
    const csv = readFileSync(out, 'utf8');
    expect(csv.split('\n').filter((l) => /^\d/.test(l)).length).toBeGreaterThan(10);
    expect(csv).toMatch(/warning hydro\.headings\.partial/);
  });

  it('a sea from a wide gap of the file\'s headings is warned about, naming the gap; a covered heading is not; each warning is printed once', () => {
    // barge_T3.nc has relative headings 0, 180, 225, 270, 315 deg: nothing between 0 and 180.
    const beam = run(['--preset', 'beam-sea', '--hydro', ref('barge_T3.nc'), '--duration', '1', '--out', join(mkdtempSync(join(tmpdir(), 'seakeep-hydro-')), 'b.csv')]);
    expect(beam.code).toBe(EXIT_OK);
    expect(beam.err).toMatch(/warning hydro\.heading_gap: barge_T3\.nc: 100\.0 % of the wave energy .* no headings between 0\.0 and 180\.0 deg/);
    expect(beam.err).toMatch(/hydro\.headings\.partial: .*no headings between 0\.0 and 180\.0 deg \(a 180\.0 deg gap\)/);
    const head = run(['--preset', 'head-sea', '--hydro', ref('barge_T3.nc'), '--duration', '1', '--out', join(mkdtempSync(join(tmpdir(), 'seakeep-hydro-')), 'h.csv')]);
    expect(head.code).toBe(EXIT_OK);
    expect(head.err).not.toMatch(/heading_gap:/);
    for (const r of [beam, head]) {
      const lines = r.err.split('\n').filter((l) => l.startsWith('warning '));
      expect(new Set(lines).size).toBe(lines.length);
    }
    // The built-in database covers the circle (every 15 deg, mirrored): no gap in any sea.
    const builtin = run(['--preset', 'beam-sea', '--duration', '1', '--out', join(mkdtempSync(join(tmpdir(), 'seakeep-hydro-')), 'i.csv')]);
    expect(builtin.err).not.toMatch(/heading_gap|headings\.partial/);
  });

  it('a bad --hydro file stops the run before it starts, naming the file (exit 2)', () => {
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-hydro-'));
    const bad = join(dir, 'truncated.nc');
    writeFileSync(bad, readFileSync(ref('barge_T3.nc')).subarray(0, 5000));
    const r = run(['--preset', 'free-heave', '--hydro', bad, '--duration', '2']);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(/--hydro: truncated\.nc/);
    expect(r.out).toBe('');
    const d = run(['decay', '--preset', 'free-heave', '--hydro', bad]);
    expect(d.code).toBe(EXIT_INVALID);
    expect(d.err).toMatch(/decay: --hydro: truncated\.nc/);
  });

  it('decay uses the imported database (its heave period differs from the closed-form model\'s)', () => {
    const withDb = run(['decay', '--preset', 'free-heave', '--hydro', ref('barge_T3.nc'), '--duration', '40']);
    const closed = run(['decay', '--preset', 'free-heave', '--set', 'hydrodynamics.model=closed-form', '--duration', '40']);
    expect(withDb.code).toBe(EXIT_OK);
    expect(closed.code).toBe(EXIT_OK);
    const period = (csv: string) => Number(csv.trim().split('\n').pop()!.split(',')[3]);
    expect(Math.abs(period(withDb.out) / period(closed.out) - 1)).toBeGreaterThan(0.01);
  });
});

describe('every database warning reaches every subcommand\'s stderr (issue 25)', () => {
  const wecsim = (name: string) => fileURLToPath(new URL(`../reference/wecsim/${name}`, import.meta.url));
  const warningLines = (err: string) => err.split('\n').filter((l) => l.startsWith('warning '));

  it('rao: a heading inside the file\'s heading gap warns (its sway and roll are interpolated between zeros), with the reader\'s own warnings, each once', () => {
    const r = run(['rao', '--hydro', ref('barge_T3.nc'), '--heading', '90', '--omega', '1', '--jobs', '1', '--amplitude', '0.01']);
    expect(r.code).toBe(EXIT_OK);
    const lines = warningLines(r.err);
    expect(lines.some((l) => /^warning hydro\.heading_gap: barge_T3\.nc: 100\.0 % of the wave energy arrives/.test(l))).toBe(true);
    expect(lines.some((l) => /^warning hydro\.headings\.partial: barge_T3\.nc/.test(l))).toBe(true);
    expect(lines.some((l) => /^warning hydro\.radiation_data_left_out: barge_T3\.nc/.test(l))).toBe(true);
    expect(new Set(lines).size).toBe(lines.length);
  });

  it('rao, decay and a run with the sphere name its three left-out frequencies', () => {
    // (decay of the sphere itself stops in mathjs's eigen-solver on its repeated roll/pitch modes;
    // the barge file's decay carries the reader's warnings the same way.)
    const dropped = /warning hydro\.nonfinite_frequencies_dropped: sphere_hydrodynamics\.nc: 3 of 420 frequencies .* 0\.02, 0\.04, 0\.06 rad\/s/;
    const rao = run(['rao', '--hydro', wecsim('sphere_hydrodynamics.nc'), '--heading', '0', '--omega', '1.5', '--jobs', '1']);
    expect(rao.code).toBe(EXIT_OK);
    expect(rao.err).toMatch(dropped);
    const decay = run(['decay', '--preset', 'free-heave', '--hydro', ref('barge_T3.nc'), '--duration', '30']);
    expect(decay.code).toBe(EXIT_OK);
    expect(decay.err).toMatch(/warning hydro\.radiation_data_left_out: barge_T3\.nc/);
    const sim = run(['--preset', 'free-heave', '--hydro', wecsim('sphere_hydrodynamics.nc'), '--duration', '5']);
    expect(sim.code).toBe(EXIT_OK);
    expect(sim.err).toMatch(dropped);
    expect(sim.out).toMatch(/# warning hydro\.nonfinite_frequencies_dropped/);
  });

  it('static and mooring-curve print the built scenario\'s warnings (a draft outside the built-in database falls back, said so)', () => {
    const light = ['--set', 'vessel.lightship_mass_kg=3e5', '--set', 'vessel.fullness=0'];
    const st = run(['static', '--preset', 'mooring-offset', ...light]);
    expect(st.err).toMatch(/warning hydro\.builtin_draft_range/);
    const mc = run(['mooring-curve', '--preset', 'wave-mooring', '--offsets', '0:2:1', ...light]);
    expect(mc.code).toBe(EXIT_OK);
    expect(mc.err).toMatch(/warning hydro\.builtin_draft_range/);
  });
});
