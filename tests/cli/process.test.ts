/** The few checks that need a real process: a signal mid-run, stdin from a pipe and stdout on a full device. */
import { spawn, spawnSync } from 'node:child_process';
import { closeSync, mkdtempSync, openSync, readFileSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseCsv } from '../../src/physics/output/csv.ts';

// `npm run simulate`: the precompiled CLI (rebuilt first if any source changed), as users run it.
const cliArgs = ['scripts/simulate.mjs'];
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

  /** Spawns the CLI, waits until `ready()` (at most 60 s), sends SIGTERM; the exit code and stderr. */
  async function terminated(args: readonly string[], ready: () => boolean): Promise<{ code: number | null; err: string }> {
    const child = spawn(process.execPath, [...cliArgs, ...args], { stdio: ['ignore', 'ignore', 'pipe'] });
    let err = '';
    child.stderr.on('data', (d) => { err += String(d); });
    const exited = new Promise<number | null>((r) => child.on('exit', (c) => r(c)));
    for (let i = 0; i < 600 && !ready(); i++) await new Promise((r) => setTimeout(r, 100));
    child.kill('SIGTERM');
    return { code: await exited, err };
  }
  const dataRows = (file: string) => { try { return parseCsv(readFileSync(file, 'utf8')).rows.length; } catch { return 0; } };

  for (const jobs of [1, 2]) {
    it(`rao --jobs ${jobs}, SIGTERM mid-sweep: exit 143, the rows so far in order and a "# interrupted at omega = ..." trailer`, async () => {
      const out = join(dir, `rao${jobs}.csv`);
      const omegas = Array.from({ length: 200 }, (_, i) => Math.round((0.3 + 0.05 * i) * 100) / 100);
      const { code, err } = await terminated(['rao', '--preset', 'free-roll', '--heading', '90', '--omega', omegas.join(','), '--jobs', String(jobs), '--out', out],
        () => dataRows(out) >= 2);
      expect(code).toBe(143);
      const csv = parseCsv(readFileSync(out, 'utf8'));
      const trailer = csv.comments.at(-1)!;
      const m = /^# interrupted at omega = ([\d.]+) rad\/s: (\d+) of 200 frequencies written; the sweep is not complete$/.exec(trailer);
      expect(m, trailer).not.toBeNull();
      const written = Number(m![2]);
      expect(written).toBeGreaterThanOrEqual(2);
      expect(written).toBeLessThan(200);
      expect(csv.rows.length).toBe(written);
      // The rows are the first frequencies of the list, whole, and the trailer names the next one.
      expect(csv.rows.map((r) => r[0])).toEqual(omegas.slice(0, written));
      for (const r of csv.rows) expect(r.length).toBe(csv.header.length);
      expect(Number(m![1])).toBe(omegas[written]);
      expect(readFileSync(out, 'utf8').endsWith(`${trailer}\n`)).toBe(true);
      expect(err).toMatch(new RegExp(`rao: interrupted at omega = [\\d.]+ rad/s: ${written} of 200 frequencies written to .*rao${jobs}\\.csv; the sweep is not complete`));
    }, 120_000);
  }

  it('decay, SIGTERM mid-run: exit 143 and a file that says it holds no result', async () => {
    const out = join(dir, 'decay.csv');
    const { code, err } = await terminated(['decay', '--preset', 'free-roll', '--duration', '200000', '--out', out], () => {
      try { return statSync(out) !== undefined; } catch { return false; }
    });
    expect(code).toBe(143);
    const text = readFileSync(out, 'utf8');
    const m = /^# seakeep decay: .*\n# interrupted at t = ([\d.]+) s of the decay run: no result; the analysis is not complete\n$/.exec(text);
    expect(m, text).not.toBeNull();
    expect(Number(m![1])).toBeLessThan(200000);
    expect(err).toMatch(/decay: interrupted at t = [\d.]+ s of the run: no result written to .*decay\.csv; the analysis is not complete/);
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
