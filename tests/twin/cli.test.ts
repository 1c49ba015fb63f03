/**
 * The CLI's `compare` and `calibrate` (in-process main()): the CMP.json and FIT.json layouts, the
 * shipped examples, the same fitted bits with one thread or two worker threads and from the
 * calibrated scenario's own record, and bad input refused naming the file, the row or the column.
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main, EXIT_INVALID, EXIT_OK } from '../../src/cli/main.ts';

const dir = mkdtempSync(join(tmpdir(), 'seakeep-twin-cli-'));
const DECAY = 'examples/twin/roll-decay.csv';
const DECAY_MAP = ['--map', 'time=Time [s]', '--map', 'roll=Roll [rad]:flip', '--map', 'sway=Sway [m]:flip', '--map', 'heave=Heave [mm]:flip'];

function cli(args: string[]) {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; } });
  return { code, out, err };
}

function file(name: string, text: string): string {
  const p = join(dir, name);
  writeFileSync(p, text);
  return p;
}

describe('compare', () => {
  it('CMP.json: metrics.before per channel, time_offset_s, the record, the decay analysis; the examples\' hidden values show in the extinction coefficients', () => {
    const out = join(dir, 'cmp.json');
    const r = cli(['compare', '--preset', 'free-roll', '--measured', DECAY, ...DECAY_MAP, '--out', out]);
    expect(r.code, r.err).toBe(EXIT_OK);
    const c = JSON.parse(readFileSync(out, 'utf8'));
    expect(Object.keys(c.metrics.before)).toEqual(['roll', 'sway', 'heave']);
    for (const k of ['rel_l2', 'sprague_geers_m', 'sprague_geers_p', 'sprague_geers_c', 'r2', 'period_measured_s', 'period_simulated_s', 'damping_ratio_measured', 'damping_ratio_simulated']) {
      expect(typeof c.metrics.before.roll[k], k).toBe('number');
    }
    expect(c.time_offset_s).toBe(0);
    expect(c.record).toMatchObject({ file: 'roll-decay.csv', kind: 'decay', decay_channel: 'roll', offset_source: 'decay start', gaps: 0 });
    // The extinction curve gives the hidden quadratic roll damping (2.5e7 N m s^2) within 10 %.
    expect(Math.abs(c.decay.b_quadratic_measured / 2.5e7 - 1)).toBeLessThan(0.1);
    expect(r.err).toMatch(/compare: decay record, window 816\.\d+-902\.\d+ s, time offset 0\.000 s \(decay start\): roll rel_l2/);
  });

  it('without --map the map is guessed from the header and printed; stdout by default', () => {
    const r = cli(['compare', '--preset', 'free-roll', '--measured', DECAY]);
    expect(r.code, r.err).toBe(EXIT_OK);
    expect(r.err).toMatch(/no --map given; guessed from the header: --map time=Time \[s\]:s --map roll=Roll \[rad\]:rad --map sway=Sway \[m\]:m --map heave=Heave \[mm\]:mm/);
    expect(JSON.parse(r.out).metrics.before.roll.rel_l2).toBeGreaterThan(0);
  });

  it.each([
    ['a row with a cell too many', 'Time [s],Roll [deg]\n0,1\n0.1,2,3\n', [], /bad\.csv: line 3: 3 cells, the header has 2 columns/],
    ['a time that does not increase', 'Time [s],Roll [deg]\n0,1\n0.1,2\n0.1,3\n0.3,4\n', [], /bad\.csv: line 4 \(row 3\), column 'Time \[s\]': the time 0\.1 s does not increase/],
    ['an unknown column', 'Time [s],Roll [deg]\n0,1\n0.1,2\n', ['--map', 'time=Time [s]', '--map', 'roll=Rol'], /--map roll=Rol: no column 'Rol' in the record/],
    ['an unknown unit', 'Time [s],Roll\n0,1\n0.1,2\n', ['--map', 'time=Time [s]', '--map', 'roll=Roll:grad'], /--map roll=Roll:grad: no column 'Roll:grad'|unknown unit 'grad'/],
    ['a record shorter than two periods', `Time [s],Roll [deg]\n${Array.from({ length: 80 }, (_, i) => `${0.1 * i},${10 * Math.cos(0.8 * i * 0.1)}`).join('\n')}\n`, [], /holds (less than one period|[\d.]+ periods) of roll.*at least two/],
    ['a window outside the record', `Time [s],Roll [deg]\n${Array.from({ length: 800 }, (_, i) => `${0.1 * i},${10 * Math.cos(0.8 * i * 0.1)}`).join('\n')}\n`, ['--window', '10:500'], /measured\.window_s: \[10, 500\] s is outside the record, which runs from t = 0 to 79\.9 s/],
  ])('refused with exit 2: %s', (_what, text, extra, message) => {
    const r = cli(['compare', '--preset', 'free-roll', '--measured', file('bad.csv', text), ...extra]);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(message);
    expect(r.out).toBe('');
  });

  it('refused: no record at all, --map without --measured, a missing file, a bad --window', () => {
    expect(cli(['compare', '--preset', 'free-roll']).err).toMatch(/compare needs a measured record: --measured FILE/);
    expect(cli(['compare', '--preset', 'free-roll', '--map', 'time=t']).err).toMatch(/--map needs --measured FILE/);
    expect(cli(['compare', '--measured', join(dir, 'none.csv')]).err).toMatch(/--measured .*none\.csv: cannot be read \(ENOENT\)/);
    expect(cli(['compare', '--measured', DECAY, '--window', '9:3']).err).toMatch(/--window must be T0:T1 .* with T1 > T0/);
  });
});

describe('calibrate', () => {
  const fit = ['--fit', 'damping.b44_N_m_s', '--fit', 'damping.b44_quadratic_N_m_s2=0:1e9', '--fit', 'vessel.r44_m'];

  it('FIT.json: parameters {initial, value, std}, metrics before and after, time_offset_s, the calibrated scenario; the same bits with 2 worker threads', () => {
    const one = join(dir, 'fit1.json'), two = join(dir, 'fit2.json');
    const a = cli(['calibrate', '--preset', 'free-roll', '--measured', DECAY, ...DECAY_MAP, ...fit, '--jobs', '1', '--max-iterations', '10', '--out', one]);
    expect(a.code, a.err).toBe(EXIT_OK);
    const b = cli(['calibrate', '--preset', 'free-roll', '--measured', DECAY, ...DECAY_MAP, ...fit, '--jobs', '2', '--max-iterations', '10', '--out', two]);
    expect(b.code, b.err).toBe(EXIT_OK);
    // --jobs 2 runs them on two worker threads (its summary says so); --jobs 1 and the decay's short runs in this thread.
    expect(b.err).toMatch(/runs \(on 2 worker threads and this one\)/);
    expect(a.err).not.toMatch(/worker threads/);
    const f1 = JSON.parse(readFileSync(one, 'utf8')), f2 = JSON.parse(readFileSync(two, 'utf8'));
    expect(Object.keys(f1.parameters)).toEqual(['damping.b44_N_m_s', 'damping.b44_quadratic_N_m_s2', 'vessel.r44_m']);
    for (const p of Object.values(f1.parameters) as { initial: number; value: number; std: number }[]) {
      expect(typeof p.initial).toBe('number'); expect(typeof p.value).toBe('number'); expect(typeof p.std).toBe('number');
    }
    expect(f1.parameters['damping.b44_N_m_s'].initial).toBe(3e6);
    expect(f1.parameters['damping.b44_quadratic_N_m_s2'].hi).toBe(1e9);
    expect(f1.metrics.after.roll.rel_l2).toBeLessThan(0.3 * f1.metrics.before.roll.rel_l2);
    expect(f1.time_offset_s).toBe(0);
    expect(f1.scenario.damping.b44_N_m_s).toBe(f1.parameters['damping.b44_N_m_s'].value);
    expect(f1.scenario.measured.window_s).toEqual(f1.window_s);
    expect(f1.scenario.initial.roll_deg).toBeLessThan(-6);
    // Parallel evaluation does not change the arithmetic.
    expect(f2.parameters).toEqual(f1.parameters);
    expect(f2.metrics).toEqual(f1.metrics);
    expect(f2.runs).toBe(f1.runs);
  }, 120_000);

  it('from the calibrated scenario itself (its record and map inside, no --measured): compare gives the after metrics bit for bit, calibrate stays put', () => {
    const out = join(dir, 'fit3.json');
    expect(cli(['calibrate', '--preset', 'free-roll', '--measured', DECAY, ...DECAY_MAP, ...fit, '--max-iterations', '10', '--out', out]).code).toBe(EXIT_OK);
    const f = JSON.parse(readFileSync(out, 'utf8'));
    const scenario = file('calibrated.json', JSON.stringify(f.scenario));
    const c = cli(['compare', scenario]);
    expect(c.code, c.err).toBe(EXIT_OK);
    expect(JSON.parse(c.out).metrics.before).toEqual(f.metrics.after);
    const again = cli(['calibrate', scenario, ...fit, '--max-iterations', '3']);
    expect(again.code, again.err).toBe(EXIT_OK);
    const g = JSON.parse(again.out);
    for (const p of Object.keys(f.parameters)) expect(Math.abs(g.parameters[p].value / f.parameters[p].value - 1)).toBeLessThan(0.01);
  }, 120_000);

  it('refused: no --fit, an unknown field, a reset-only or whole-number field, bounds outside the range, a field the record sets', () => {
    const base = ['calibrate', '--preset', 'free-roll', '--measured', DECAY, ...DECAY_MAP];
    expect(cli(base).err).toMatch(/--fit is required/);
    expect(cli([...base, '--fit', 'damping.b44']).err).toMatch(/--fit damping\.b44: unknown field/);
    expect(cli([...base, '--fit', 'vessel.length_m']).err).toMatch(/a reset-only field cannot be fitted/);
    expect(cli([...base, '--fit', 'vessel.tank_divisions']).err).toMatch(/only a continuous number field can be fitted/);
    expect(cli([...base, '--fit', 'damping.b44_N_m_s=-1:1e6']).err).toMatch(/the bounds must lie inside the field's valid range \[0, 10000000000\] N m s/);
    expect(cli([...base, '--fit', 'damping.b44_N_m_s=5:1']).err).toMatch(/HI must be above LO/);
    expect(cli([...base, '--fit', 'initial.roll_deg']).err).toMatch(/initial\.roll_deg: taken from the record at the window start/);
    expect(cli([...base, '--fit', 'mooring.ea_N']).err).toMatch(/no derived value to start from: give a start with --set mooring\.ea_N=VALUE/);
  });

  it('help lists every option with its unit and an example', () => {
    const h = cli(['help', 'calibrate']).out;
    for (const o of ['--measured FILE', '--map CHANNEL=COLUMN[:UNIT][:flip]', '--fit PATH[=LO:HI]', '--window T0:T1', '--out FILE.json', '--jobs N']) expect(h).toContain(o);
    expect(cli(['compare', '--help']).out).toMatch(/compare: a scenario beside a measured record/);
  });
});

describe('outputs that cannot be written (the shared output path, issue 26)', () => {
  it('compare and calibrate with stdout on /dev/full, and --out to a folder: exit 4, one line, no trace', async () => {
    const { spawnSync } = await import('node:child_process');
    spawnSync(process.execPath, ['scripts/build-cli.mjs']);
    const base = ['--preset', 'free-roll', '--measured', DECAY, ...DECAY_MAP];
    const runs = [['compare', ...base], ['calibrate', ...base, '--fit', 'damping.b44_N_m_s', '--max-iterations', '1']];
    for (const args of runs) {
      const { openSync, closeSync } = await import('node:fs');
      const full = openSync('/dev/full', 'w');
      const r = spawnSync(process.execPath, ['build/cli/seakeep.mjs', ...args], { stdio: ['ignore', full, 'pipe'], encoding: 'utf8' });
      closeSync(full);
      expect(r.status, r.stderr).toBe(4);
      expect(r.stderr.trimEnd().split('\n').filter((l) => !/warning /.test(l)).at(-1)).toMatch(/cannot write stdout: ENOSPC/);
      expect(r.stderr).not.toMatch(/\n\s+at /);
      const folder = cli([...args, '--out', dir]);
      expect(folder.code).toBe(4);
      expect(folder.err).toMatch(/cannot write .*: EISDIR \(it is a folder\)/);
    }
  }, 120_000);
});
