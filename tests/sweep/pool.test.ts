/**
 * A sweep's workers started before the CLI loads (src/cli/sweep/pool.ts): which arguments start
 * them, and that a process whose shard does not take them (invalid input, nothing left to run)
 * still ends at once with the right code. The results with them are tests/sweep/sweep.test.ts's
 * (3 shards of 2 threads through the process equal one shard of one thread, bit for bit).
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { availableParallelism, tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { fillsCores, startEarly, takeEarly, workersFor } from '../../src/cli/sweep/pool.ts';

const runTs = new URL('../../src/cli/sweep/run.ts', import.meta.url).href;
const dir = mkdtempSync(join(tmpdir(), 'seakeep-pool-'));

function proc(args: readonly string[]): { code: number; err: string } {
  const p = spawnSync(process.execPath, ['scripts/simulate.mjs', ...args], { encoding: 'utf8', timeout: 120_000 });
  return { code: p.status ?? -1, err: p.stderr };
}

describe('a sweep\'s early workers', () => {
  it('J case threads: all workers where they fill the cores, else J - 1 beside the shard\'s thread', () => {
    const cores = availableParallelism();
    expect(workersFor(1)).toBe(0);
    expect(fillsCores(cores)).toBe(true);
    expect(workersFor(cores)).toBe(cores === 1 ? 0 : cores);
    expect(workersFor(cores + 3)).toBe(cores + 3);
    if (cores > 2) expect(workersFor(2)).toBe(1);
  });

  it('only `sweep run` with 2 or more threads starts them; arguments the CLI would refuse start none', () => {
    for (const args of [
      ['sweep', 'plan', 'spec.json', '--out', 'cases.jsonl'],
      ['sweep', 'run', 'cases.jsonl', '--jobs', '1', '--out', 'r'],
      ['sweep', 'run', 'cases.jsonl', '--jobs', 'two', '--out', 'r'],
      ['sweep', 'run', 'cases.jsonl', '--jobs', '2', '--help'],
      ['--preset', 'wave-mooring'],
    ]) {
      startEarly(args, runTs);
      expect(takeEarly(), args.join(' ')).toBeNull();
    }
    startEarly(['sweep', 'run', 'cases.jsonl', '--jobs', '3', '--out', 'r'], runTs);
    const pool = takeEarly();
    expect(pool?.members.length).toBe(workersFor(3));
    expect(takeEarly()).toBeNull();
    pool!.close();
    expect(pool!.members.length).toBe(0);
  });

  it('a process whose shard does not take them ends at once: an invalid plan (exit 2), a shard with nothing left to run (exit 0)', () => {
    const spec = join(dir, 'spec.json'), plan = join(dir, 'cases.jsonl'), out = join(dir, 'out');
    writeFileSync(spec, JSON.stringify({ base: { preset: 'wave-mooring', set: { 'simulation.duration_s': 30 } }, vary: { 'sea.regular.amplitude_m': [0.5, 1] } }));
    expect(proc(['sweep', 'plan', spec, '--out', plan]).code).toBe(0);
    const missing = proc(['sweep', 'run', join(dir, 'missing.jsonl'), '--jobs', '2', '--out', out]);
    expect(missing.code).toBe(2);
    expect(missing.err).toMatch(/missing\.jsonl: cannot read/);
    const first = proc(['sweep', 'run', plan, '--jobs', '2', '--out', out]);
    expect(first.code, first.err).toBe(0);
    expect(first.err).toContain('2 run on 2 threads');
    const again = proc(['sweep', 'run', plan, '--jobs', '2', '--out', out]);
    expect(again.code, again.err).toBe(0);
    expect(again.err).toContain('0 run on 1 thread, 2 already done');
  });
});
