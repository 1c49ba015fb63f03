/**
 * Issue 26, item 2, in-process: the top-level handler turns every error into one line and a
 * documented exit code (the trace only with --debug); numerical routines raise NumericalError,
 * which the CLI prints as one line (exit 3) and the analyses explain.
 */
import { describe, expect, it } from 'vitest';
import { main, EXIT_INTERNAL, type CliIo } from '../../src/cli/main.ts';
import { EXIT_CODES } from '../../src/cli/options.ts';
import { exitForError, inputOf } from '../../src/cli/failure.ts';
import { NumericalError } from '../../src/physics/math/numericalError.ts';
import { eigenvalues } from '../../src/physics/math/eigen.ts';
import { readFileSync } from 'node:fs';

function cli(args: string[], more: Partial<CliIo> = {}) {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; }, ...more });
  return { code, out, err };
}

const TRACE = /\n\s+at /;

describe('the top-level handler', () => {
  it('an unexpected exception is one line naming the subcommand, the input and the phase; exit 1', () => {
    // The clock breaks once the run has started (its first two looks, before and after the preparation, work).
    const boomAfter = () => { let calls = 0; return () => { if (++calls > 2) throw new TypeError('the clock is broken'); return 0; }; };
    for (const args of [['--preset', 'free-roll', '--duration', '1', '--max-wall', '100'], ['--preset', 'wave-mooring', '--duration', '1', '--max-wall', '100', '--hydro', 'tests/reference/bem/barge_T3.nc']]) {
      const r = cli(args, { now: boomAfter() });
      expect(r.code).toBe(EXIT_INTERNAL);
      const lines = r.err.trimEnd().split('\n').filter((l) => !l.startsWith('warning '));
      expect(lines).toHaveLength(1);
      expect(lines[0]).toMatch(/^simulate: internal error while running the simulation \(preset (free-roll|wave-mooring)(, database tests\/reference\/bem\/barge_T3\.nc)?\): TypeError: the clock is broken; run it again with --debug for the trace/);
      expect(r.err).not.toMatch(TRACE);
    }
  });

  it('--debug (anywhere) adds the trace and is not taken as an option', () => {
    let calls = 0;
    const r = cli(['--preset', 'free-roll', '--debug', '--duration', '1', '--max-wall', '100'], { now: () => { if (++calls > 2) throw new TypeError('the clock is broken'); return 0; } });
    expect(r.code).toBe(EXIT_INTERNAL);
    expect(r.err).toMatch(/^simulate: internal error while running the simulation \(preset free-roll\): TypeError: the clock is broken; the trace follows\n/);
    expect(r.err).toMatch(TRACE);
    expect(cli(['--preset', 'free-roll', '--duration', '1', '--debug']).code).toBe(0);
  });

  it('a NumericalError is one line (exit 3) naming the routine, the matrix, why and the input', () => {
    let err = '';
    const code = exitForError(new NumericalError('eigen-analysis', 'the 12 x 12 state matrix', 'the QR iteration did not converge'),
      { command: 'decay', argv: ['decay', 'x.json', '--hydro', 'b.nc'], debug: false }, { stdout: () => undefined, stderr: (s) => { err += s; } });
    expect(code).toBe(3);
    expect(err).toBe('decay: the eigen-analysis of the 12 x 12 state matrix failed: the QR iteration did not converge (scenario file x.json, database b.nc)\n');
  });

  it('inputOf names the file, the preset, stdin, the database', () => {
    expect(inputOf('simulate', ['-', '--out', 'x.csv'])).toBe('scenario on stdin');
    expect(inputOf('rao', ['rao', '--heading', '1', '--omega', '1', '--preset', 'jonswap'])).toBe('preset jonswap');
    expect(inputOf('static', ['static'])).toBe('the default scenario');
    expect(inputOf('hydro-info', ['hydro-info', 'a.1,a.3'])).toBe('database a.1,a.3');
  });

  it('exit code 1 is documented in the help and the README', () => {
    expect(EXIT_CODES.map((e) => e.code)).toContain('1');
    const readme = readFileSync('README.md', 'utf8');
    for (const e of EXIT_CODES) expect(readme, e.code).toContain(`| ${e.code} |`);
  });
});

describe('numerical routines raise NumericalError', () => {
  it('a non-finite matrix is refused by the eigen-analysis, naming the entry', () => {
    const a = new Float64Array(16).fill(1);
    a[6] = NaN;
    expect(() => eigenvalues(a, 4, 'the test matrix')).toThrow(NumericalError);
    expect(() => eigenvalues(a, 4, 'the test matrix')).toThrow(/the eigen-analysis of the test matrix failed: entry \(2, 3\) is NaN/);
  });
});
