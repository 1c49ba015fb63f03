/**
 * The help texts' examples run as printed (issue 26's noticed defect: `compare --map
 * time=time:s` was refused on examples/twin/roll-decay.csv, whose columns are `Time [s]` ...).
 * Every example of every subcommand's help that names a shipped file (under examples/) is split
 * as a shell would split it and run through the bundle, in a folder of its own that holds the
 * shipped examples: it must exit 0 and write what its --out names. The only change to the printed
 * line: a calibration runs one iteration (`--max-iterations 1`, appended), which reaches every
 * check of its input and its first runs in seconds (the wave fit runs 22 s to convergence).
 */
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { COMMANDS } from '../../src/cli/options.ts';
import { SWEEP_SPECS } from '../../src/cli/sweep/options.ts';

spawnSync(process.execPath, ['scripts/build-cli.mjs'], { stdio: 'inherit' });
const BUNDLE = resolve('build/cli/seakeep.mjs');
const PREFIX = 'npm run simulate -- ';

/** The words of a command line as a POSIX shell splits them (double and single quotes, no expansions). */
export function shellWords(line: string): string[] {
  const words: string[] = [];
  let word: string | null = null;
  let quote: '"' | "'" | null = null;
  for (const ch of line) {
    if (quote) {
      if (ch === quote) quote = null;
      else word += ch;
    } else if (ch === '"' || ch === "'") {
      quote = ch; word ??= '';
    } else if (/\s/.test(ch)) {
      if (word !== null) { words.push(word); word = null; }
    } else word = (word ?? '') + ch;
  }
  if (quote) throw new Error(`unclosed ${quote} in: ${line}`);
  if (word !== null) words.push(word);
  return words;
}

const allExamples = [...Object.values(COMMANDS), ...SWEEP_SPECS].flatMap((spec) => spec.examples.map((e) => ({ command: spec.name, example: e })));
const shipped = allExamples.filter((e) => /(^|\s|")examples\//.test(e.example));

function run(args: string[], cwd: string): Promise<{ code: number | null; err: string }> {
  return new Promise((done) => {
    const child = spawn(process.execPath, [BUNDLE, ...args], { cwd, stdio: ['ignore', 'ignore', 'pipe'] });
    let err = '';
    child.stderr.on('data', (d) => { err += String(d); });
    child.on('close', (code) => done({ code, err }));
  });
}

describe('help examples run as printed against the shipped examples', () => {
  it('the splitter splits as a shell does', () => {
    expect(shellWords('a --map "time=Time [s]" --map \'roll=Roll [rad]:flip\' b')).toEqual(['a', '--map', 'time=Time [s]', '--map', 'roll=Roll [rad]:flip', 'b']);
  });

  it('every example names files that ship, and the compare and calibrate examples all use them', () => {
    for (const { example } of shipped) {
      for (const w of shellWords(example)) if (w.startsWith('examples/')) expect(existsSync(w), `${example}: ${w}`).toBe(true);
    }
    for (const name of ['compare', 'calibrate']) {
      const own = allExamples.filter((e) => e.command === name);
      expect(own.length, name).toBeGreaterThan(0);
      for (const e of own) expect(shipped, e.example).toContainEqual(e);
    }
  });

  it('each exits 0 and writes its --out', { timeout: 240_000 }, async () => {
    expect(shipped.length).toBeGreaterThanOrEqual(4);
    const failures: string[] = [];
    // One at a time: the calibrations use every core for their runs.
    for (const { command, example } of shipped) {
      expect(example.startsWith(PREFIX), example).toBe(true);
      const cwd = mkdtempSync(join(tmpdir(), 'seakeep-example-'));
      symlinkSync(resolve('examples'), join(cwd, 'examples'));
      const args = shellWords(example.slice(PREFIX.length));
      if (command === 'calibrate') args.push('--max-iterations', '1');
      const r = await run(args, cwd);
      const out = args[args.indexOf('--out') + 1];
      if (r.code !== 0) failures.push(`${example}\n  exit ${r.code}: ${r.err.trim().split('\n').slice(-3).join('\n  ')}`);
      else if (args.includes('--out') && !existsSync(join(cwd, out))) failures.push(`${example}\n  wrote no ${out}`);
    }
    expect(failures).toEqual([]);
  });
});
