/**
 * Issue 25, item 4: an option that sets a scenario field (`--duration`) updates the scenario, so
 * the warnings and the CSV's `# scenario:` line agree with the run; `help X` for an unknown X is
 * an error naming the subcommands.
 */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main, EXIT_INVALID, EXIT_OK } from '../../src/cli/main.ts';
import { COMMANDS } from '../../src/cli/options.ts';
import { parseCsv } from '../../src/physics/output/csv.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';

function run(args: string[]) {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; } });
  return { code, out, err };
}

const scenarioLine = (csv: string) => JSON.parse(parseCsv(csv).comments.find((c) => c.startsWith('# scenario: '))!.slice('# scenario: '.length));
const warningCodes = (text: string, prefix: RegExp) => text.split('\n').filter((l) => prefix.test(l)).map((l) => /warning (\S+):/.exec(l)![1]);

describe('--hydro and the scenario\'s model', () => {
  it('a closed-form scenario run with --hydro FILE says "bem" in the CSV\'s scenario line (the file\'s loads run), with a warning; the line replays the same rows', () => {
    const r = run(['--preset', 'beam-sea', '--set', 'hydrodynamics.model=closed-form', '--hydro', 'tests/reference/bem/barge_T3.nc', '--duration', '2']);
    expect(r.code, r.err).toBe(EXIT_OK);
    expect(r.err).toMatch(/warning cli\.hydro_model: --hydro gives the hydrodynamic database/);
    const written = scenarioLine(r.out);
    // Before: "closed-form" here, while the file's database ran.
    expect(written.hydrodynamics.model).toBe('bem');
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-hydro-model-'));
    const file = join(dir, 's.json');
    writeFileSync(file, JSON.stringify(written));
    const again = run([file, '--hydro', 'tests/reference/bem/barge_T3.nc']);
    expect(again.code, again.err).toBe(EXIT_OK);
    expect(again.err).not.toMatch(/cli\.hydro_model/);
    expect(parseCsv(again.out).rows).toEqual(parseCsv(r.out).rows);
    // Without --hydro nothing changes.
    const closed = run(['--preset', 'beam-sea', '--set', 'hydrodynamics.model=closed-form', '--duration', '2']);
    expect(scenarioLine(closed.out).hydrodynamics.model).toBe('closed-form');
    expect(closed.err).not.toMatch(/cli\.hydro_model/);
  });
});

describe('--duration updates the scenario', () => {
  it('jonswap for 100 s: no warning about a 600 s record, and the scenario line says 100 s', () => {
    const r = run(['--preset', 'jonswap', '--duration', '100']);
    expect(r.code).toBe(EXIT_OK);
    // Before: "warning sea.record_length: ... < run duration 600 s" and "duration_s":600 in the file.
    expect(r.err).not.toMatch(/run duration 600 s/);
    expect(r.err).not.toMatch(/sea\.record_length/);
    expect(scenarioLine(r.out).simulation.duration_s).toBe(100);
    expect(parseCsv(r.out).rows.at(-1)![0]).toBe(100);
    // The CSV's trailer lists the warnings stderr gave up front (and those raised while running).
    expect(r.out).not.toMatch(/sea\.record_length/);
    expect(warningCodes(r.out, /^# warning /)).toEqual(expect.arrayContaining(warningCodes(r.err, /^warning /)));
  });

  it('a run longer than the record the sea resolves still says so, with the run\'s own length', () => {
    const r = run(['--preset', 'jonswap', '--duration', '400', '--set', 'simulation.output_interval_s=1']);
    expect(r.code).toBe(EXIT_OK);
    expect(r.err).toMatch(/sea\.record_length: .* < run duration 400 s/);
    expect(r.out).toMatch(/# warning sea\.record_length: .* < run duration 400 s/);
    expect(scenarioLine(r.out).simulation.duration_s).toBe(400);
  });

  it('the scenario file\'s events after --duration are left out, said on stderr; the CSV replays as written', () => {
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-duration-'));
    const file = join(dir, 's.json');
    const s = { ...presetScenario('free-roll')!, events: [{ t_s: 1, set: { 'initial.roll_deg': 3 } }, { t_s: 30, set: { 'initial.roll_deg': 8 } }] };
    writeFileSync(file, JSON.stringify(s));
    const r = run([file, '--duration', '10']);
    expect(r.code).toBe(EXIT_OK);
    expect(r.err).toMatch(/warning cli\.events_after_duration: 1 of the scenario's events \(t_s = 30 s\) come after --duration 10 s/);
    const written = scenarioLine(r.out);
    expect(written.events).toEqual([{ t_s: 1, set: { 'initial.roll_deg': 3 } }]);
    expect(written.simulation.duration_s).toBe(10);
    // The written scenario runs the same file again (nothing depends on the option any more).
    const again = join(dir, 'again.json');
    writeFileSync(again, JSON.stringify(written));
    const r2 = run([again]);
    expect(r2.code).toBe(EXIT_OK);
    expect(r2.out.split('\n').slice(2)).toEqual(r.out.split('\n').slice(2));
    // A longer run than the file's own duration_s (120 s) accepts events up to it.
    const long = run([file, '--duration', '130', '--set', 'simulation.output_interval_s=1']);
    expect(long.code).toBe(EXIT_OK);
    expect(scenarioLine(long.out).events).toHaveLength(2);
  });

  it('refuses --duration with --set simulation.duration_s, and a duration outside the field\'s range, naming the option', () => {
    const both = run(['--preset', 'free-roll', '--duration', '10', '--set', 'simulation.duration_s=20']);
    expect(both.code).toBe(EXIT_INVALID);
    expect(both.err).toMatch(/give --duration or --set simulation\.duration_s=\.\.\., not both/);
    const zero = run(['--preset', 'free-roll', '--duration', '0']);
    expect(zero.code).toBe(EXIT_INVALID);
    expect(zero.err).toMatch(/^--duration 0: simulation\.duration_s = 0 s is outside the valid range \(0, 604800\] s/);
  });

  it('decay --duration is the scenario\'s duration too', () => {
    const r = run(['decay', '--preset', 'free-roll', '--duration', '30']);
    expect(r.code).toBe(EXIT_OK);
    const short = run(['decay', '--preset', 'free-roll', '--set', 'simulation.duration_s=30']);
    expect(r.out.split('\n').slice(1)).toEqual(short.out.split('\n').slice(1));
    expect(run(['decay', '--preset', 'free-roll', '--duration', '30', '--set', 'simulation.duration_s=30']).code).toBe(EXIT_INVALID);
  });

  it('help lists the option as setting the field', () => {
    expect(run(['help', 'simulate']).out).toMatch(/--duration S .*sets simulation\.duration_s/);
  });
});

describe('help X', () => {
  it('an unknown X is an error (exit 2) naming the subcommands; nothing on stdout', () => {
    const r = run(['help', 'foo']);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.out).toBe('');
    expect(r.err).toMatch(/^help: unknown subcommand 'foo'; subcommands: /);
    for (const name of Object.keys(COMMANDS)) expect(r.err).toContain(name);
  });

  it('a known X, and help alone, succeed', () => {
    expect(run(['help']).code).toBe(EXIT_OK);
    for (const name of Object.keys(COMMANDS)) {
      const r = run(['help', name]);
      expect(r.code, name).toBe(EXIT_OK);
      expect(r.out.startsWith(`${name}: `), name).toBe(true);
    }
  });
});
