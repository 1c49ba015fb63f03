/**
 * The CLI under attack, in-process with injected streams (fast): output errors exit 4 with one
 * line and keep what was written; caps and budgets refuse before the run; --max-wall and the
 * byte cap stop with a trailer and keep the rows; every text is escaped; options are refused
 * when repeated, unknown or not plain decimals; help lists every option.
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main, EXIT_INVALID, EXIT_LIMIT, EXIT_OK, EXIT_OUTPUT, type CliIo } from '../../src/cli/main.ts';
import { COMMANDS, EXIT_CODES, commandHelp } from '../../src/cli/options.ts';
import { parseCsv } from '../../src/physics/output/csv.ts';
import { mooredWith, spreadLines } from '../limits/helpers.ts';

const dir = mkdtempSync(join(tmpdir(), 'seakeep-attacks-'));

function cli(args: string[], more: Partial<CliIo> = {}) {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; }, ...more });
  return { code, out, err };
}

/** A stdout that takes `n` writes, then fails like a closed pipe. */
function brokenPipeAfter(n: number) {
  let out = '', writes = 0;
  return {
    get out() { return out; },
    stdout: (s: string) => {
      if (++writes > n) throw Object.assign(new Error('write EPIPE'), { code: 'EPIPE' });
      out += s;
    },
  };
}

const noStack = (err: string) => { expect(err).not.toMatch(/\n\s+at /); expect(err.trim().split('\n')).toHaveLength(1); };

describe('output errors: exit 4, one line, what was written stays', () => {
  it('--out to a folder, a missing folder and /dev/full, for every command that writes', () => {
    const commands: string[][] = [
      ['--preset', 'free-roll', '--duration', '1'],
      ['decay', '--preset', 'free-heave', '--duration', '5'],
      ['rao', '--heading', '180', '--omega', '1', '--jobs', '1'],
      ['mooring-curve', '--preset', 'wave-mooring', '--offsets', '-1:1:1'],
    ];
    for (const c of commands) {
      for (const [out, code] of [[dir, 'EISDIR'], [join(dir, 'no', 'such', 'x.csv'), 'ENOENT'], ['/dev/full', 'ENOSPC']]) {
        const r = cli([...c, '--out', out]);
        expect(r.code, `${c.join(' ')} --out ${out}`).toBe(EXIT_OUTPUT);
        expect(r.err).toContain(`cannot write ${out}: ${code}`);
        noStack(r.err.replace(/^(warning|event) .*\n/gm, ''));
      }
    }
  });

  it('a closed pipe (EPIPE) mid-run: exit 4, the rows before it were written in full', () => {
    const pipe = brokenPipeAfter(3);
    const r = cli(['--preset', 'free-roll', '--duration', '60'], { stdout: pipe.stdout });
    expect(r.code).toBe(EXIT_OUTPUT);
    expect(r.err).toBe('cannot write stdout: EPIPE (the reader closed the pipe)\n');
    const rows = parseCsv(pipe.out).rows;
    expect(rows.length).toBe(2 * 256);
    rows.forEach((row, i) => expect(row[0]).toBeCloseTo(i * 0.05, 9));
  });

  it('rao writes each row as it is done, so a failure keeps the rows before it', () => {
    const pipe = brokenPipeAfter(2);
    const r = cli(['rao', '--heading', '180', '--omega', '0.8,1.0,1.2', '--jobs', '1'], { stdout: pipe.stdout });
    expect(r.code).toBe(EXIT_OUTPUT);
    const lines = pipe.out.split('\n').filter((l) => l && !l.startsWith('#'));
    expect(lines).toHaveLength(2); // the header and the first frequency
    expect(Number(lines[1].split(',')[0])).toBe(0.8);
  });
});

describe('work and output caps, before anything runs', () => {
  it('the issue\'s 386 GB run is refused up front, naming rows and the way out; --max-rows/--max-bytes raise the caps', () => {
    const r = cli(['--preset', 'wave-mooring', '--set', 'simulation.output_interval_s=0.001', '--duration', '604800', '--out', join(dir, 'x.csv')]);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(/would write 604800001 rows .* beyond the limit of 10000000: .*--max-rows/);
    const bytes = cli(['--preset', 'free-roll', '--duration', '10', '--max-bytes', '1000']);
    expect(bytes.code).toBe(EXIT_INVALID);
    expect(bytes.err).toMatch(/would write about 122 kB \(201 rows of 23 columns\), beyond the limit of 1\.0 kB/);
    expect(cli(['--preset', 'free-roll', '--duration', '10', '--max-rows', '200']).code).toBe(EXIT_INVALID);
    expect(cli(['--preset', 'free-roll', '--duration', '10', '--max-rows', '201']).code).toBe(EXIT_OK);
  });

  it('a run over the work budget needs --allow-long; one too heavy per simulated second is refused at validation', () => {
    const file = join(dir, 'heavy.json');
    writeFileSync(file, JSON.stringify(mooredWith(spreadLines(64), { solver: { max_step_s: 0.002 }, simulation: { duration_s: 604800, output_interval_s: 60 } })));
    const r = cli([file]);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(/estimated to take about \d+ s of wall time .* beyond the 600 s budget: add --allow-long/);
    writeFileSync(file, JSON.stringify(mooredWith(spreadLines(64), { solver: { max_step_s: 1e-4 } })));
    const v = cli([file]);
    expect(v.code).toBe(EXIT_INVALID);
    expect(v.err).toMatch(/solver\.max_step_s: solver\.max_step_s = 0\.0001 s with 64 mooring lines .* beyond the 10 s limit/);
  });

  it('--max-wall stops the run with a trailer and keeps the rows, which equal a full run\'s', () => {
    let clock = 0;
    const r = cli(['--preset', 'free-roll', '--duration', '60', '--max-wall', '2'], { now: () => (clock += 500) });
    expect(r.code).toBe(EXIT_LIMIT);
    expect(r.err).toMatch(/stopped: wall-clock limit --max-wall 2 s reached at t = [\d.]+ s: \d+ rows written to stdout; the run is not complete/);
    const part = parseCsv(r.out);
    expect(part.comments.at(-1)).toMatch(/^# stopped: wall-clock limit --max-wall 2 s reached at t = [\d.]+ s: \d+ rows written; the run to 60 s is not complete$/);
    const full = parseCsv(cli(['--preset', 'free-roll', '--duration', '60']).out);
    expect(part.rows.length).toBeGreaterThan(0);
    expect(part.rows.length).toBeLessThan(full.rows.length);
    expect(part.rows).toEqual(full.rows.slice(0, part.rows.length));
  });
});

describe('text written is escaped', () => {
  it('a mooring line name with newlines cannot add a row to mooring-curve, and ESC never reaches the terminal', () => {
    const evil = 'a\n1,2,3,4,5,6\n\x1b[2J';
    const file = join(dir, 'evil.json');
    writeFileSync(file, JSON.stringify(mooredWith(spreadLines(4, (k) => (k === 0 ? evil : `l${k}`)))));
    const r = cli(['mooring-curve', file, '--offsets', '-1:1:1']);
    expect(r.code).toBe(EXIT_OK);
    const data = r.out.split('\n').filter((l) => l && !l.startsWith('#'));
    expect(data[0]).toMatch(/^offset_m,restoring_force_kN,/);
    expect(data).toHaveLength(4);
    expect(r.out).toContain('# lines: 1 a\\n1,2,3,4,5,6\\n\\x1b[2J; 2 l1');
    const bad = cli(['--set', `initial.roll_deg\x1b[31m=1`]);
    expect(bad.code).toBe(EXIT_INVALID);
    expect(bad.err).not.toContain('\x1b');
    expect(bad.err).toContain('initial.roll_deg\\x1b[31m');
  });

  it('the command comment of decay and rao escapes its arguments', () => {
    const file = join(dir, 'x\ny.json');
    writeFileSync(file, JSON.stringify({ initial: { z_m: 0.1 }, simulation: { duration_s: 10 } }));
    const r = cli(['decay', file, '--dof', 'heave']);
    expect(r.code).toBe(EXIT_OK);
    expect(r.out.split('\n')[0]).toBe(`# seakeep decay: decay ${dir}/x\\ny.json --dof heave`);
  });
});

describe('the smaller items', () => {
  it('repeated options are refused; hex and commas are not numbers anywhere; unknown options suggest', () => {
    expect(cli(['--preset', 'free-roll', '--duration', '1', '--duration', '2']).err).toMatch(/--duration is given more than once/);
    expect(cli(['rao', '--heading', '180', '--heading', '90', '--omega', '1']).err).toMatch(/--heading is given more than once/);
    const hex = cli(['line', '--xf', '0x10', '--zf', '41', '--length', '222', '--w', '1706', '--ea', '8.56e8']);
    expect(hex.code).toBe(EXIT_INVALID);
    expect(hex.err).toMatch(/--xf must be a number .* got '0x10'/);
    expect(cli(['--duration', '1,5']).err).toMatch(/--duration must be a number in \[0, 604800\] s/);
    expect(cli(['--duraton', '1']).err).toMatch(/unknown option --duraton \(did you mean --duration\?\)/);
  });

  it('duplicate keys in a file are refused with the path; a BOM is ignored', () => {
    const file = join(dir, 'dup.json');
    writeFileSync(file, '{"initial": {"roll_deg": 5, "roll_deg": 6}}');
    const r = cli([file]);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(/initial\.roll_deg: .*duplicate key 'roll_deg' in initial/);
    writeFileSync(file, '\uFEFF{"simulation": {"duration_s": 1}}');
    expect(cli([file]).code).toBe(EXIT_OK);
  });

  it('a 3 um draft exits 2 naming vessel.lightship_mass_kg (not exit 3 at t = 0)', () => {
    const r = cli(['--set', 'vessel.lightship_mass_kg=1', '--set', 'vessel.fullness=0']);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(/vessel\.lightship_mass_kg: this loading floats the barge at a draft of 2\.9\de-6 m/);
  });
});

describe('help', () => {
  it('help SUBCOMMAND and SUBCOMMAND --help list every option of its table with unit, default and example, and the exit codes', () => {
    for (const [name, spec] of Object.entries(COMMANDS)) {
      const viaHelp = cli(['help', name]);
      expect(viaHelp.code).toBe(EXIT_OK);
      expect(viaHelp.out).toBe(commandHelp(name));
      if (name !== 'simulate') expect(cli([name, '--help']).out).toBe(viaHelp.out);
      for (const o of spec.options) {
        const line = viaHelp.out.split('\n').find((l) => l.trimStart().startsWith(`--${o.name}`));
        expect(line, `${name} --${o.name}`).toBeDefined();
        if (o.unit && o.unit !== '-') expect(line).toContain(`unit ${o.unit}`);
        if (o.default !== undefined) expect(line).toContain(`default ${o.default}`);
        if (o.kind !== 'flag') expect(line).toContain(`e.g. --${o.name} ${o.example}`);
      }
      for (const e of EXIT_CODES) expect(viaHelp.out).toContain(e.what);
    }
    expect(cli(['--help']).out).toContain('npm run simulate -- help SUBCOMMAND');
  });
});

describe('progress', () => {
  it('on a terminal: progress lines in order, cleared at the end; silent otherwise and with --quiet', () => {
    let clock = 0;
    const now = () => (clock += 1000);
    const tty = cli(['--preset', 'free-roll', '--duration', '60'], { isTTY: true, now });
    expect(tty.code).toBe(EXIT_OK);
    const ts = [...tty.err.matchAll(/\rsimulate: t = ([\d.]+) of 60 s \((\d+) %\)/g)].map((m) => Number(m[1]));
    expect(ts.length).toBeGreaterThan(2);
    for (let i = 1; i < ts.length; i++) expect(ts[i]).toBeGreaterThan(ts[i - 1]);
    expect(tty.err.endsWith('\r\x1b[K')).toBe(true);
    expect(cli(['--preset', 'free-roll', '--duration', '60'], { isTTY: true, now }).out).toBe(tty.out);
    expect(cli(['--preset', 'free-roll', '--duration', '60', '--quiet'], { isTTY: true, now }).err).toBe('');
    expect(cli(['--preset', 'free-roll', '--duration', '60'], { now }).err).toBe('');
  });
});

describe('incremental output files', () => {
  it('rao --out holds every row in frequency order when done', () => {
    const out = join(dir, 'rao.csv');
    const r = cli(['rao', '--heading', '180', '--omega', '0.8,1.2,1.0', '--jobs', '2', '--out', out]);
    expect(r.code).toBe(EXIT_OK);
    const rows = readFileSync(out, 'utf8').split('\n').filter((l) => l && !l.startsWith('#')).slice(1);
    expect(rows.map((l) => Number(l.split(',')[0]))).toEqual([0.8, 1.2, 1.0]);
  });
});
