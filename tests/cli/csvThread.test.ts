/**
 * The CSV thread (src/cli/csvThread.ts), through real processes of the bundle: a run whose rows'
 * text is written by the thread gives the very bytes of the same run written in its own thread
 * (SEAKEEP_CSV_THREAD=1 forces the thread on a short run, =0 keeps it off on a long one), for a
 * moored run, an irregular sea, several bodies, an integration failure and a --max-wall stop's
 * trailer; a full disk is exit 4 with the file named.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { patchNetcdf4, referenceBytes } from '../helpers/hostileHydro.ts';

spawnSync(process.execPath, ['scripts/build-cli.mjs'], { stdio: 'inherit' });
const BUNDLE = 'build/cli/seakeep.mjs';
const dir = mkdtempSync(join(tmpdir(), 'seakeep-csvthread-'));

function run(args: string[], thread: '0' | '1', out: string): { code: number | null; err: string; text: string } {
  const r = spawnSync(process.execPath, [BUNDLE, ...args, '--out', out, '--quiet'], { encoding: 'utf8', env: { ...process.env, SEAKEEP_CSV_THREAD: thread } });
  let text = '';
  try { text = readFileSync(out, 'latin1'); } catch { /* no file */ }
  return { code: r.status, err: r.stderr, text };
}

/** The CSV without its `# command:` line (it names the --out file). */
const body = (text: string) => text.split('\n').filter((l) => !l.startsWith('# command:')).join('\n');

describe('the CSV thread writes the bytes the run would write itself', () => {
  const cases: [string, string[]][] = [
    ['wave-mooring (bem, moored)', ['--preset', 'wave-mooring', '--duration', '200']],
    ['jonswap closed-form', ['--preset', 'jonswap', '--set', 'hydrodynamics.model=closed-form', '--duration', '200']],
    ['side-by-side (several bodies)', ['--preset', 'side-by-side', '--duration', '60']],
  ];
  for (const [name, args] of cases) {
    it(name, () => {
      const a = run(args, '0', join(dir, 'a.csv')), b = run(args, '1', join(dir, 'b.csv'));
      expect(a.code).toBe(0);
      expect(b.code).toBe(0);
      expect(b.text.length).toBeGreaterThan(100_000);
      expect(body(b.text) === body(a.text), 'byte for byte').toBe(true);
    }, 120_000);
  }

  it('an integration failure keeps every row before it and its trailer; a --max-wall stop its own', () => {
    // A database with negative roll stiffness: a runaway ends the run (exit 3) with the rows before it.
    const unstable = join(dir, 'negroll.nc');
    writeFileSync(unstable, patchNetcdf4(referenceBytes('barge_T3.nc'), 'hydrostatic_stiffness', [[21, -1.3e7]]));
    const args = ['--preset', 'free-roll', '--duration', '20', '--hydro', unstable];
    const a = run(args, '0', join(dir, 'f0.csv')), b = run(args, '1', join(dir, 'f1.csv'));
    expect(a.code).toBe(3);
    expect(b.code).toBe(3);
    expect(b.text).toContain('# failure: ');
    expect(body(b.text) === body(a.text), 'byte for byte').toBe(true);
    // --max-wall: the trailer names the last row written, whichever thread wrote the rows. 5 s, not
    // 0.5: a landing at a load of 13 spent the 0.5 s in the bundle's start-up and the model's
    // build, so the stop came while preparing and no row was written; a 200,000 s run with a row
    // every 5 s (40,000 rows: the text thread's) cannot end within 5 s.
    const w = run(['--preset', 'wave-mooring', '--duration', '200000', '--set', 'simulation.output_interval_s=5', '--max-wall', '5'], '1', join(dir, 'w.csv'));
    expect(w.code, w.err).toBe(5);
    const lines = w.text.trimEnd().split('\n');
    const trailer = lines[lines.length - 1];
    const last = lines.filter((l) => !l.startsWith('#')).pop()!;
    const rows = lines.filter((l) => !l.startsWith('#')).length - 1;
    expect(rows).toBeGreaterThan(0);
    expect(trailer).toBe(`# stopped: wall-clock limit --max-wall 5 s reached at t = ${last.split(',')[0]} s: ${rows} rows written; the run to 200000 s is not complete`);
  }, 120_000);

  it('a full disk: exit 4, the file named, with the thread', () => {
    const r = spawnSync(process.execPath, [BUNDLE, '--preset', 'wave-mooring', '--duration', '600', '--out', '/dev/full', '--quiet'], { encoding: 'utf8', env: { ...process.env, SEAKEEP_CSV_THREAD: '1' } });
    expect(r.status).toBe(4);
    expect(r.stderr).toContain('cannot write /dev/full: ENOSPC');
  }, 60_000);
});
