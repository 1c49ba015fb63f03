/**
 * Opt-in set-up file (SEAKEEP_TEST_CPU=1, added by vitest.config.ts and vitest.e2e.config.ts):
 * appends each test file's CPU time to build/test-reports/cpu.jsonl, to find the files that cost
 * the most on a shared machine, where wall time mostly measures the others' load. Counted from
 * /proc/self/stat: the worker process's own user+system time (its threads included) plus that of
 * the child processes it has reaped (CLI runs, Chromium after closeBrowser). Linux only; elsewhere
 * it records nothing.
 */
import { appendFileSync, mkdirSync, readFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { afterAll, expect } from 'vitest';

const ROOT = resolve(import.meta.dirname, '../..');
const TICKS_PER_S = 100; // USER_HZ on Linux

/** [own, reaped children] CPU seconds of this process, or null where /proc is missing. */
function cpuSeconds(): [number, number] | null {
  try {
    const stat = readFileSync('/proc/self/stat', 'utf8');
    const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
    // Fields 14-17 of proc(5) (utime stime cutime cstime) are 11-14 after the command name.
    const [ut, st, cut, cst] = [11, 12, 13, 14].map((i) => Number(f[i]) / TICKS_PER_S);
    return [ut + st, cut + cst];
  } catch {
    return null;
  }
}

const started = cpuSeconds();
const wall0 = performance.now();
const epoch0 = Date.now() / 1000;
afterAll(() => {
  const ended = cpuSeconds();
  const file = relative(ROOT, expect.getState().testPath ?? '');
  if (!started || !ended) return;
  const dir = join(ROOT, 'build', 'test-reports');
  mkdirSync(dir, { recursive: true });
  const row = { file, cpu_s: +(ended[0] - started[0]).toFixed(2), children_cpu_s: +(ended[1] - started[1]).toFixed(2), wall_s: +((performance.now() - wall0) / 1000).toFixed(2), pid: process.pid, t0: epoch0, t1: Date.now() / 1000 };
  appendFileSync(join(dir, 'cpu.jsonl'), `${JSON.stringify(row)}\n`);
});
