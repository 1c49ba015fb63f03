/** The CLI twin: presets run, CSV parses with the documented columns, bad input exits 2 naming the field. */
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main, EXIT_INTEGRATION, EXIT_INVALID, EXIT_OK } from '../../src/cli/main.ts';
import { parseCsv } from '../../src/physics/output/csv.ts';
import { MOTION_CHANNELS } from '../../src/physics/system/simulation.ts';

function run(args: string[]) {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; } });
  return { code, out, err };
}

describe('npm run simulate', () => {
  it('runs a preset and writes CSV with comment lines, the documented header and one row per output time', () => {
    const r = run(['--preset', 'free-roll', '--duration', '10']);
    expect(r.code).toBe(EXIT_OK);
    const csv = parseCsv(r.out);
    expect(csv.comments[0]).toMatch(/^# seakeep \d+\.\d+\.\d+$/);
    expect(csv.comments.some((c) => c.startsWith('# command: simulate --preset free-roll'))).toBe(true);
    const scenarioLine = csv.comments.find((c) => c.startsWith('# scenario: '))!;
    const scenario = JSON.parse(scenarioLine.slice('# scenario: '.length));
    expect(scenario.initial.roll_deg).toBe(5);
    expect(csv.header.slice(0, MOTION_CHANNELS.length)).toEqual([
      't_s', 'x_m', 'y_m', 'z_m', 'roll_deg', 'pitch_deg', 'yaw_deg', 'u_m_s', 'v_m_s', 'w_m_s', 'p_deg_s', 'q_deg_s', 'r_deg_s',
    ]);
    expect(csv.rows.length).toBe(201);
    expect(csv.rows[0][4]).toBe(5);
    expect(csv.rows[200][0]).toBe(10);
    for (const row of csv.rows) for (const v of row) expect(Number.isFinite(v)).toBe(true);
  });

  it('runs a scenario file with --set overrides and --out', () => {
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-'));
    const file = join(dir, 's.json'), out = join(dir, 'out.csv');
    writeFileSync(file, JSON.stringify({ initial: { pitch_deg: 0.5 }, simulation: { duration_s: 5 } }));
    const r = run([file, '--set', 'initial.z_m=0.1', '--set', 'vessel.free_surface=false', '--out', out]);
    expect(r.code).toBe(EXIT_OK);
    const csv = parseCsv(readFileSync(out, 'utf8'));
    expect(csv.rows[0][3]).toBe(0.1);
    expect(csv.rows[0][5]).toBe(0.5);
    expect(csv.rows.at(-1)![0]).toBe(5);
  });

  it('a bad --set value exits 2 and names the field, the value and the range', () => {
    const r = run(['--preset', 'free-roll', '--set', 'initial.roll_deg=95']);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(/initial\.roll_deg = 95 deg is outside the valid range \[-45, 45\] deg/);
    expect(r.out).toBe('');
  });

  it('an unknown --set field, a non-number and an unknown preset exit 2 with a message', () => {
    expect(run(['--set', 'vessel.lenght_m=3']).err).toMatch(/unknown field 'vessel\.lenght_m'/);
    const nan = run(['--set', 'vessel.fullness=abc']);
    expect(nan.code).toBe(EXIT_INVALID);
    expect(nan.err).toMatch(/vessel\.fullness must be a finite number in \[0, 1\], got the text "abc"/);
    expect(run(['--preset', 'nope']).code).toBe(EXIT_INVALID);
  });

  it('an integration failure exits 3 and keeps the rows before it', () => {
    // A step limit far too small for the run stops it early.
    const r = run(['--preset', 'free-roll', '--set', 'solver.max_steps=100', '--duration', '60']);
    expect(r.code).toBe(EXIT_INTEGRATION);
    const csv = parseCsv(r.out);
    expect(csv.rows.length).toBeGreaterThan(1);
    expect(csv.rows.length).toBeLessThan(1201);
    expect(csv.comments.some((c) => c.startsWith('# failure: integration stopped at t ='))).toBe(true);
    expect(r.err).toMatch(/integration stopped at t = /);
  });

  it('the real command gives exit code 2 on invalid input and bit-identical CSV twice', () => {
    // `npm run simulate` = node scripts/simulate.mjs: the precompiled bundle (built if stale).
    const cli = ['scripts/simulate.mjs'];
    const bad = spawnSync(process.execPath, [...cli, '--set', 'vessel.fullness=7'], { encoding: 'utf8' });
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(/vessel\.fullness/);
    const a = execFileSync(process.execPath, [...cli, '--preset', 'free-pitch', '--duration', '5'], { encoding: 'utf8' });
    const b = execFileSync(process.execPath, [...cli, '--preset', 'free-pitch', '--duration', '5'], { encoding: 'utf8' });
    expect(a.length).toBeGreaterThan(1000);
    expect(a).toBe(b);
    // The bundle writes the same bytes as the sources run in-process.
    expect(a).toBe(run(['--preset', 'free-pitch', '--duration', '5']).out);
  });
});
