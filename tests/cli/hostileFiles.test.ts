/**
 * Issue 26, items 3-4, through real CLI processes (the built bundle): hostile hydrodynamic files
 * on hydro-info, --hydro runs and the analyses exit 2 with one line naming the file and the
 * variable, no stack trace; the bombs are refused in well under a second of their own work.
 * The files are written here (tests/helpers/hostileHydro.ts), a few kB each.
 */
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  editWamit, everyFrequency, netcdf3DimensionLength, netcdf4Bomb, patchNetcdf3, patchNetcdf4, referenceBytes,
} from '../helpers/hostileHydro.ts';

spawnSync(process.execPath, ['scripts/build-cli.mjs'], { stdio: 'inherit' });
const BUNDLE = 'build/cli/seakeep.mjs';
const dir = mkdtempSync(join(tmpdir(), 'seakeep-hostile-'));

function run(args: string[]): Promise<{ code: number | null; err: string; out: string }> {
  return new Promise((resolve) => {
    const child = spawn(process.execPath, [BUNDLE, ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
    let err = '', out = '';
    child.stdout!.on('data', (d) => { out += String(d); });
    child.stderr!.on('data', (d) => { err += String(d); });
    child.on('close', (code) => resolve({ code, err, out }));
  });
}

const TRACE = /\n\s+at |node:internal|RangeError|TypeError/;

describe('hostile hydrodynamic files through the CLI (processes)', () => {
  it('hydro-info, --hydro runs and decay: exit 2, one line naming the file and the variable', async () => {
    const write = (name: string, bytes: Uint8Array | string) => { const p = join(dir, name); writeFileSync(p, bytes); return p; };
    const wamit1 = new TextDecoder().decode(referenceBytes('barge_T3.1'));
    const files: [string, string, RegExp][] = [
      ['hydro-info', write('bomb_1e6.nc', netcdf4Bomb(1e6)), /bomb_1e6\.nc: omega: declares 1000000 frequencies, beyond the limit of 1000/],
      ['hydro-info', write('huge3.nc', netcdf3DimensionLength(referenceBytes('barge_T3_netcdf3.nc'), 'omega', 2 ** 31 - 1)), /huge3\.nc: omega: declares 2147483647 frequencies/],
      ['hydro-info', write('am.nc', patchNetcdf4(referenceBytes('barge_T3.nc'), 'added_mass', [[14, 1e300]])), /am\.nc: added_mass: 1\.000e\+300 kg at omega 0\.1000 rad\/s, heave-heave, is beyond the bound/],
      ['run', write('inertia.nc', patchNetcdf4(referenceBytes('barge_T3.nc'), 'inertia_matrix', [[21, -8.5e6]])), /inertia\.nc: inertia_matrix: the mass matrix is not positive definite: its roll-roll entry/],
      ['decay', write('inertia3.nc', patchNetcdf3(referenceBytes('barge_T3_netcdf3.nc'), 'inertia_matrix', [[21, -8.5e6]])), /inertia3\.nc: inertia_matrix: the mass matrix is not positive definite/],
      ['run', write('c33.nc', patchNetcdf3(referenceBytes('barge_T3_netcdf3.nc'), 'hydrostatic_stiffness', [[14, -3.4e6]])), /c33\.nc: hydrostatic_stiffness: the heave stiffness C33 = -3\.400e\+6 N\/m is not positive/],
      ['hydro-info', write('fill.nc', patchNetcdf3(referenceBytes('barge_T3_netcdf3.nc'), 'omega', [[3, 9.969209968386869e36]])), /fill\.nc: omega: holds the fill value 9\.969209968386869e\+36/],
      ['hydro-info', write('negb.nc', patchNetcdf4(referenceBytes('barge_T3.nc'), 'radiation_damping', everyFrequency(40, 2, 2, () => -5e5))), /negb\.nc: radiation_damping: the heave damping is negative/],
      ['hydro-info', `${write('neg.1', editWamit(wamit1, (r) => r[0] > 0 && r[1] === 3 && r[2] === 3, (r) => [r[0], r[1], r[2], r[3], -Math.abs(r[4]) - 1]))}`, /neg\.1: Bbar: the heave damping is negative/],
    ];
    const results = await Promise.all(files.map(([how, path]) => run(
      how === 'hydro-info' ? ['hydro-info', path]
        : how === 'decay' ? ['decay', '--preset', 'free-heave', '--hydro', path]
          : ['--preset', 'free-heave', '--duration', '1', '--hydro', path])));
    results.forEach((r, k) => {
      const [how, path, message] = files[k];
      const what = `${how} ${path}`;
      expect(r.code, `${what}: ${r.err}`).toBe(2);
      const lines = r.err.trimEnd().split('\n');
      expect(lines, what).toHaveLength(1);
      expect(lines[0], what).toMatch(message);
      expect(r.err, what).not.toMatch(TRACE);
      expect(r.out, what).toBe('');
    });
  }, 120_000);
});
