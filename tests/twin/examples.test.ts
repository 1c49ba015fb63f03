/**
 * The shipped twin examples are what their generator makes with the current model
 * (scripts/twin/make-examples.ts --check). Their hidden values (docs/twin.md) hold only for the model
 * that made them: a physics change that alters the runs must regenerate them (issue 25's full mass
 * solve left both records stale on main, and the wave example's fit moved from -1.7 % to -4.0 %).
 */
import { spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';

describe('shipped twin examples', () => {
  it('equal what scripts/twin/make-examples.ts makes now, byte for byte', () => {
    const r = spawnSync(process.execPath, ['--import', 'tsx', 'scripts/twin/make-examples.ts', '--check'], { encoding: 'utf8' });
    expect(r.stdout).toMatch(/roll-decay\.csv is up to date/);
    expect(r.stdout).toMatch(/wave-response\.csv is up to date/);
    expect(r.status, r.stdout + r.stderr).toBe(0);
  }, 60_000);
});
