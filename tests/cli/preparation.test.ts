/**
 * Issue 26, item 7, through a real process: SIGINT while a heavy scenario is still being prepared
 * (each of its events' changed states is built to check it) ends it with exit 130, one line, and
 * an output file that says nothing was run. It used to kill the process with no trailer and no
 * file (19 s of preparation for 1,000 events).
 */
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

spawnSync(process.execPath, ['scripts/build-cli.mjs'], { stdio: 'inherit' });
const dir = mkdtempSync(join(tmpdir(), 'seakeep-prep-'));

describe('signals during preparation', () => {
  it('SIGINT while 1,000 sea changes are checked: exit 130, one line, a file saying nothing was run', async () => {
    const file = join(dir, 'heavy.json'), out = join(dir, 'heavy.csv');
    writeFileSync(file, JSON.stringify({
      sea: { type: 'jonswap', transition_s: 5, irregular: { hs_m: 2, tp_s: 8, components: 2000, seed: 1 } },
      simulation: { duration_s: 100 },
      events: Array.from({ length: 1000 }, (_, k) => ({ t_s: k * 0.1, set: { 'sea.irregular.hs_m': 1 + (k % 50) * 0.02 } })),
    }));
    const child = spawn(process.execPath, ['build/cli/seakeep.mjs', file, '--out', out], { stdio: ['ignore', 'ignore', 'pipe'] });
    let err = '';
    child.stderr!.on('data', (d) => { err += String(d); });
    const exited = new Promise<number | null>((r) => child.on('exit', (c) => r(c)));
    await new Promise((r) => setTimeout(r, 2500));
    const t0 = performance.now();
    child.kill('SIGINT');
    const code = await exited;
    const latency = performance.now() - t0;
    expect(code, err).toBe(130);
    expect(err).toMatch(/^interrupted while preparing the scenario \(checking event \d+ of 1000\): nothing was run; no rows written to .*heavy\.csv\n$/);
    expect(readFileSync(out, 'utf8')).toMatch(/^# seakeep [\d.]+\n# command: simulate .*heavy\.json --out .*heavy\.csv\n# interrupted while preparing the scenario \(checking event \d+ of 1000\): nothing was run; no rows\n$/);
    expect(latency).toBeLessThan(5000);
  }, 60_000);
});
