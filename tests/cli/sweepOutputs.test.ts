/**
 * Issue 26, item 8 (sweeps and Parquet): sweep run, sweep gather and the Parquet time series
 * through real processes (the built bundle), their output on a full disk, a closed pipe and a
 * folder: exit 4 and one line naming the output, no trace, and the device left a device.
 *
 * Never the machine's /dev/full when root: `sweep gather --out /dev/full` renamed its table over
 * the device node (exit 0, the node a 3 kB file for every process of the machine). As root the
 * full device is a node of its own (mknod c 1 7) in a temporary folder, so a regression breaks
 * only that copy; otherwise /dev/full itself (a user cannot rename over it; a root that cannot make
 * device nodes, in a restricted container, uses it too).
 */
import { spawn, spawnSync } from 'node:child_process';
import { closeSync, lstatSync, mkdirSync, mkdtempSync, openSync, statSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';

spawnSync(process.execPath, ['scripts/build-cli.mjs'], { stdio: 'inherit' });
const BUNDLE = 'build/cli/seakeep.mjs';
const dir = mkdtempSync(join(tmpdir(), 'seakeep-sweep-outputs-'));

/** A full device: a private node as root (see above), else /dev/full. */
function fullDevice(): string {
  if (process.getuid?.() !== 0) return '/dev/full';
  const path = join(dir, 'full');
  const r = spawnSync('mknod', ['-m', '666', path, 'c', '1', '7']);
  // A root without the right to make device nodes (a restricted container): the machine's own.
  if (r.status !== 0) return '/dev/full';
  if (!statSync(path).isCharacterDevice()) throw new Error(`mknod made no device: ${String(r.stderr)}`);
  return path;
}

interface Result { code: number | null; err: string }

/** The bundle with stdout on a file descriptor (a device), on a pipe closed before it writes, or ignored. */
function cli(args: string[], stdout: 'ignore' | 'closed-pipe' | string = 'ignore'): Promise<Result> {
  return new Promise((resolve) => {
    const fd = stdout !== 'ignore' && stdout !== 'closed-pipe' ? openSync(stdout, 'w') : null;
    const child = spawn(process.execPath, [BUNDLE, ...args], { stdio: ['ignore', fd ?? (stdout === 'closed-pipe' ? 'pipe' : 'ignore'), 'pipe'] });
    if (fd !== null) closeSync(fd);
    if (stdout === 'closed-pipe') child.stdout!.destroy();
    let err = '';
    child.stderr!.on('data', (d) => { err += String(d); });
    child.on('close', (code) => resolve({ code, err }));
  });
}

const NO_TRACE = /\n\s+at |node:internal|node:fs|^\s*\^\s*$/m;
const REASON = { full: 'ENOSPC \\(no space left on the device\\)', pipe: 'EPIPE \\(the reader closed the pipe\\)', folder: 'EISDIR \\(it is a folder\\)' };

/** Exit 4, one line (progress and warning lines aside) naming the output and the reason, no trace. */
function expectOneLine(r: Result, line: RegExp): void {
  const lines = r.err.trimEnd().split('\n').filter((l) => !/^(warning|event) /.test(l) && !/^sweep run: case /.test(l));
  expect(r.code, r.err).toBe(4);
  expect(lines, r.err).toHaveLength(1);
  expect(lines[0]).toMatch(line);
  expect(r.err).not.toMatch(NO_TRACE);
}

const esc = (s: string) => s.replace(/[.*+?^${}()|[\]\\/]/g, '\\$&');
let FULL = '';
const CASES = join(dir, 'cases.jsonl'), RESULTS = join(dir, 'results');

beforeAll(() => {
  FULL = fullDevice();
  writeFileSync(join(dir, 'spec.json'), JSON.stringify({ base: { preset: 'free-roll', set: { 'simulation.duration_s': 2 } }, vary: { 'initial.roll_deg': [5, 10] } }));
  for (const args of [['sweep', 'plan', join(dir, 'spec.json'), '--out', CASES], ['sweep', 'run', CASES, '--jobs', '1', '--quiet', '--out', RESULTS]]) {
    const r = spawnSync(process.execPath, [BUNDLE, ...args], { encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`${args.join(' ')}: ${r.stderr}`);
  }
}, 120_000);

describe('sweep and Parquet outputs on a full disk, a closed pipe and a folder (processes)', () => {
  it('sweep gather: the table on a full device (Parquet and CSV), a folder, a closed pipe', async () => {
    const pipe = join(dir, 'stdout-link');
    symlinkSync('/dev/stdout', pipe);
    for (const format of ['parquet', 'csv']) {
      expectOneLine(await cli(['sweep', 'gather', RESULTS, '--format', format, '--out', FULL]), new RegExp(`^sweep: cannot write ${esc(FULL)}: ${REASON.full}$`));
      expect(statSync(FULL).isCharacterDevice(), 'the device is still a device').toBe(true);
      expectOneLine(await cli(['sweep', 'gather', RESULTS, '--format', format, '--out', dir]), new RegExp(`^sweep: cannot write ${esc(dir)}: ${REASON.folder}$`));
      // Through a link to the process's stdout, a pipe whose reader is gone (before the open: ENXIO; after it: EPIPE).
      expectOneLine(await cli(['sweep', 'gather', RESULTS, '--format', format, '--out', pipe], 'closed-pipe'), new RegExp(`^sweep: cannot write ${esc(pipe)}: (${REASON.pipe}|ENXIO \\(no reader at the other end\\))$`));
      expect(lstatSync(pipe).isSymbolicLink(), 'the link is still a link').toBe(true);
    }
  }, 120_000);

  it('sweep run: --out a device, its table path a folder or a link to a full device', async () => {
    expectOneLine(await cli(['sweep', 'run', CASES, '--jobs', '1', '--quiet', '--out', FULL]), new RegExp(`^sweep: cannot create the folder ${esc(FULL)}: EEXIST \\(it exists and is not a folder\\)$`));
    expect(statSync(FULL).isCharacterDevice()).toBe(true);
    const a = join(dir, 'run-a'), b = join(dir, 'run-b');
    mkdirSync(join(a, 'shard-0-of-1.parquet'), { recursive: true });
    expectOneLine(await cli(['sweep', 'run', CASES, '--jobs', '1', '--quiet', '--out', a]), new RegExp(`^sweep: cannot write ${esc(join(a, 'shard-0-of-1.parquet'))}: ${REASON.folder}$`));
    mkdirSync(b);
    symlinkSync(FULL, join(b, 'shard-0-of-1.parquet'));
    expectOneLine(await cli(['sweep', 'run', CASES, '--jobs', '1', '--quiet', '--out', b]), new RegExp(`^sweep: cannot write ${esc(join(b, 'shard-0-of-1.parquet'))}: ${REASON.full}$`));
    expect(statSync(FULL).isCharacterDevice()).toBe(true);
  }, 120_000);

  it('the Parquet time series: --out a full device or a folder, stdout full or a closed pipe', async () => {
    const run = ['--preset', 'free-roll', '--duration', '2', '--format', 'parquet'];
    expectOneLine(await cli([...run, '--out', FULL]), new RegExp(`^cannot write ${esc(FULL)}: ${REASON.full}$`));
    expectOneLine(await cli([...run, '--out', dir]), new RegExp(`^cannot write ${esc(dir)}: ${REASON.folder}$`));
    expectOneLine(await cli(run, FULL), new RegExp(`^cannot write stdout: ${REASON.full}$`));
    expectOneLine(await cli(run, 'closed-pipe'), new RegExp(`^cannot write stdout: ${REASON.pipe}$`));
    expect(statSync(FULL).isCharacterDevice()).toBe(true);
  }, 120_000);
});
