/** The few checks that need a real process: a signal mid-run, stdin from a pipe and stdout on a full device. */
import { spawn, spawnSync } from 'node:child_process';
import { closeSync, mkdtempSync, openSync, readFileSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseCsv } from '../../src/physics/output/csv.ts';

const cliArgs = ['--import', 'tsx', 'src/cli/main.ts'];
const dir = mkdtempSync(join(tmpdir(), 'seakeep-proc-'));

describe('the CLI as a process', () => {
  it('SIGTERM mid-run: exit 143, the rows so far and a "# interrupted at t = ..." trailer', async () => {
    const out = join(dir, 'sig.csv');
    const child = spawn(process.execPath, [...cliArgs, '--preset', 'free-roll', '--duration', '100000', '--out', out], { stdio: ['ignore', 'ignore', 'pipe'] });
    let err = '';
    child.stderr.on('data', (d) => { err += String(d); });
    const size = () => { try { return statSync(out).size; } catch { return 0; } };
    for (let i = 0; i < 600 && size() < 200_000; i++) await new Promise((r) => setTimeout(r, 100));
    child.kill('SIGTERM');
    const code = await new Promise<number | null>((r) => child.on('exit', (c) => r(c)));
    expect(code).toBe(143);
    const csv = parseCsv(readFileSync(out, 'utf8'));
    const trailer = csv.comments.at(-1)!;
    const m = /^# interrupted at t = ([\d.]+) s: (\d+) rows written; the run to 100000 s is not complete$/.exec(trailer);
    expect(m, trailer).not.toBeNull();
    expect(Number(m![2])).toBe(csv.rows.length);
    expect(csv.rows.at(-1)![0]).toBe(Number(m![1]));
    expect(err).toMatch(/interrupted at t = [\d.]+ s: \d+ rows written to .*sig\.csv; the run is not complete/);
  }, 120_000);

  it('a scenario on stdin from a pipe, stdout on /dev/full: exit 4 with one line', () => {
    const full = openSync('/dev/full', 'w');
    try {
      const r = spawnSync(process.execPath, [...cliArgs, '-'], { input: '{"simulation":{"duration_s":1}}', stdio: ['pipe', full, 'pipe'], encoding: 'utf8' });
      expect(r.status).toBe(4);
      expect(r.stderr).toBe('cannot write stdout: ENOSPC (no space left on the device)\n');
    } finally { closeSync(full); }
  }, 60_000);
});
