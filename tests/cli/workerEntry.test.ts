/**
 * The CLI bundle's worker threads load their own entry bundles (scripts/build-cli.mjs): the CSV
 * text thread a small one, a sweep's worker one without the CLI's other commands; a bundle copied
 * without them falls back to itself.
 */
import { spawnSync } from 'node:child_process';
import { statSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { workerEntry } from '../../src/cli/workerEntry.ts';

spawnSync(process.execPath, ['scripts/build-cli.mjs'], { stdio: 'inherit' });
const cli = pathToFileURL(resolve('build/cli/seakeep.mjs')).href;

describe('worker entry bundles', () => {
  it('beside the CLI bundle: the CSV thread\'s is small, the sweep worker\'s smaller than the CLI', () => {
    const size = (name: string) => statSync(resolve('build/cli', name)).size;
    expect(workerEntry(cli, 'csv-thread.mjs')).toBe(pathToFileURL(resolve('build/cli/csv-thread.mjs')).href);
    expect(workerEntry(cli, 'sweep-worker.mjs')).toBe(pathToFileURL(resolve('build/cli/sweep-worker.mjs')).href);
    expect(size('csv-thread.mjs')).toBeLessThan(100_000);
    expect(size('sweep-worker.mjs')).toBeLessThan(0.8 * size('seakeep.mjs'));
  });

  it('a bundle without them loads itself', () => {
    expect(workerEntry('file:///nowhere/seakeep.mjs', 'csv-thread.mjs')).toBe('file:///nowhere/seakeep.mjs');
  });
});
