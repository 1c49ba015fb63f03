/**
 * Issue 26, items 1-2, through real processes (the built bundle, as users run it): every
 * subcommand and every help text, with stdout on /dev/full and on a closed pipe, exits 4 with one
 * line naming the output; no stack trace ever reaches the terminal. The processes run a few at a
 * time (they are mostly Node's start-up).
 */
import { spawn, spawnSync } from 'node:child_process';
import { closeSync, mkdtempSync, openSync, writeFileSync } from 'node:fs';
import { availableParallelism, tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { COMMANDS } from '../../src/cli/options.ts';

// The precompiled CLI as `npm run simulate` runs it, (re)built once here rather than hashed at every spawn.
spawnSync(process.execPath, ['scripts/build-cli.mjs'], { stdio: 'inherit' });
const BUNDLE = 'build/cli/seakeep.mjs';
const SWEEP_SPEC = join(mkdtempSync(join(tmpdir(), 'seakeep-outputs-')), 'spec.json');
writeFileSync(SWEEP_SPEC, JSON.stringify({ base: { preset: 'free-roll' }, vary: { 'initial.roll_deg': [5, 10] } }));

/** One run of every subcommand, cheap, that writes to stdout. */
const COMMAND_RUNS: Record<string, string[]> = {
  simulate: ['--preset', 'free-roll', '--duration', '1'],
  line: ['line', '--xf', '190', '--zf', '41', '--length', '222', '--w', '1706', '--ea', '8.56e8'],
  static: ['static', '--preset', 'mooring-offset'],
  decay: ['decay', '--preset', 'free-heave', '--duration', '5'],
  rao: ['rao', '--heading', '180', '--omega', '1', '--jobs', '1', '--amplitude', '0.01'],
  'hydro-info': ['hydro-info', 'tests/reference/bem/barge_T3.nc'],
  'mooring-curve': ['mooring-curve', '--preset', 'wave-mooring', '--offsets', '-1:1:1'],
  // This round's new subcommands (issue 26, item 8).
  compare: ['compare', '--preset', 'free-roll', '--measured', 'examples/twin/roll-decay.csv', '--map', 'time=Time [s]', '--map', 'roll=Roll [rad]'],
  calibrate: ['calibrate', '--preset', 'free-roll', '--measured', 'examples/twin/roll-decay.csv', '--map', 'time=Time [s]', '--map', 'roll=Roll [rad]', '--fit', 'damping.b44_N_m_s'],
  sweep: ['sweep', 'plan', SWEEP_SPEC],
};

function helpRuns(): string[][] {
  const runs: string[][] = [['help'], ['--help']];
  for (const name of Object.keys(COMMANDS)) {
    runs.push(['help', name]);
    if (name !== 'simulate') runs.push([name, '--help']);
  }
  return runs;
}

interface Result { args: string[]; target: string; code: number | null; signal: string | null; err: string }

/** Runs the CLI with stdout on /dev/full or on a pipe whose reader is gone before the child starts writing. */
function run(args: string[], target: 'full' | 'closed-pipe'): Promise<Result> {
  return new Promise((resolve) => {
    const full = target === 'full' ? openSync('/dev/full', 'w') : null;
    const child = spawn(process.execPath, [BUNDLE, ...args], { stdio: ['ignore', full ?? 'pipe', 'pipe'] });
    if (full !== null) closeSync(full);
    else child.stdout!.destroy();
    let err = '';
    child.stderr!.on('data', (d) => { err += String(d); });
    child.on('close', (code, signal) => resolve({ args, target, code, signal, err }));
  });
}

async function runAll(jobs: [string[], 'full' | 'closed-pipe'][]): Promise<Result[]> {
  const out: Result[] = [];
  let next = 0;
  const width = Math.max(2, availableParallelism());
  await Promise.all(Array.from({ length: width }, async () => {
    while (next < jobs.length) {
      const [args, target] = jobs[next++];
      out.push(await run(args, target));
    }
  }));
  return out;
}

const NO_TRACE = /\n\s+at |node:internal|node:fs|^\s*\^\s*$/m;

describe('every subcommand and every help text on a full disk and a closed pipe (processes)', () => {
  it('exit 4, one line naming stdout and the reason, no trace', async () => {
    const runs = [...Object.values(COMMAND_RUNS), ...helpRuns()];
    const results = await runAll(runs.flatMap((a) => [[a, 'full'], [a, 'closed-pipe']] as [string[], 'full' | 'closed-pipe'][]));
    expect(results).toHaveLength(runs.length * 2);
    for (const r of results) {
      const what = `${r.args.join(' ')} > ${r.target}`;
      // Database and model warnings may precede the one line; the line itself is last.
      const lines = r.err.trimEnd().split('\n').filter((l) => !/^(warning|event) /.test(l));
      expect(r.code, `${what}: ${r.err}`).toBe(4);
      expect(lines, what).toHaveLength(1);
      const reason = r.target === 'full' ? 'ENOSPC \\(no space left on the device\\)' : 'EPIPE \\(the reader closed the pipe\\)';
      expect(lines[0], what).toMatch(new RegExp(`^(\\S+: )?cannot write stdout: ${reason}$`));
      expect(r.err, what).not.toMatch(NO_TRACE);
    }
  }, 180_000);

  it('hydro-solve (which writes only a file): --out a folder and /dev/full exit 4 with one line naming it', async () => {
    const results = await Promise.all(['/tmp', '/dev/full'].map((out) => new Promise<Result>((resolve) => {
      const child = spawn(process.execPath, [BUNDLE, 'hydro-solve', '--hull-spec', 'src/physics/hull/specs/barge.json', '--draft', '2', '--omega', '1', '--headings', '180', '--out', out], { stdio: ['ignore', 'ignore', 'pipe'] });
      let err = '';
      child.stderr!.on('data', (d) => { err += String(d); });
      child.on('close', (code, signal) => resolve({ args: [out], target: out, code, signal, err }));
    })));
    for (const r of results) {
      const lines = r.err.trimEnd().split('\n').filter((l) => !/^warning /.test(l));
      expect(r.code, r.err).toBe(4);
      expect(lines).toEqual([`hydro-solve: cannot write ${r.target}: ${r.target === '/tmp' ? 'EISDIR (it is a folder)' : 'ENOSPC (no space left on the device)'}`]);
    }
  }, 120_000);

  it('the analyses on the mooring-offset preset (the eigenvalue failure of old) answer, with no trace', async () => {
    const results = await Promise.all([
      new Promise<Result & { out: string }>((resolve) => {
        const child = spawn(process.execPath, [BUNDLE, 'decay', '--preset', 'mooring-offset'], { stdio: ['ignore', 'pipe', 'pipe'] });
        let out = '', err = '';
        child.stdout!.on('data', (d) => { out += String(d); });
        child.stderr!.on('data', (d) => { err += String(d); });
        child.on('close', (code, signal) => resolve({ args: ['decay'], target: 'stdout', code, signal, err, out }));
      }),
    ]);
    const decay = results[0];
    expect(decay.code, decay.err).toBe(0);
    expect(decay.err).not.toMatch(NO_TRACE);
    const row = decay.out.trim().split('\n').at(-1)!.split(',');
    expect(row[0]).toBe('heave');
    // The linear theory is there: a damped heave period of a few seconds.
    expect(Number(row[4])).toBeGreaterThan(3);
    expect(Number(row[4])).toBeLessThan(8);
  }, 60_000);
});
