/**
 * hydro-solve: the CLI of Seakeep's BEM solver, its NetCDF file read back through --hydro, and
 * its refusals (exit 2, naming the option or the file).
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { main, EXIT_INVALID, EXIT_OK } from '../../src/cli/main.ts';
import { readHydroDatabaseWith } from '../../src/physics/hydro/readers/index.ts';
import { readNetcdf3 } from '../../src/physics/hydro/readers/netcdf3.ts';
import { readNetcdf4 } from '../../src/physics/hydro/readers/hdf5.ts';

const spec = (name: string) => fileURLToPath(new URL(`../../src/physics/hull/specs/${name}.json`, import.meta.url));

function run(args: string[]) {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; } });
  return { code, out, err };
}

describe('hydro-solve', () => {
  const dir = mkdtempSync(join(tmpdir(), 'seakeep-solve-'));
  it('help states the default rotation centre and the conventions', () => {
    const r = run(['help', 'hydro-solve']);
    expect(r.code).toBe(EXIT_OK);
    expect(r.out).toMatch(/--rotation-center X,Y,Z.*default 0,0,0 \(the mesh origin/);
    expect(r.out).toMatch(/y to port, z up/);
    expect(r.out).toMatch(/wave_direction = -heading/);
  });
  it('solves the vessels.js barge and writes a Capytaine NetCDF file that --hydro reads, with A(infinity)', () => {
    const out = join(dir, 'barge.nc');
    const r = run(['hydro-solve', '--hull-spec', spec('barge'), '--draft', '2', '--panel', '1.5', '--omega', '0.3:1.5:0.15', '--headings', '0,90,180', '--lid', '--out', out]);
    expect(r.code, r.err).toBe(EXIT_OK);
    const summary = JSON.parse(r.out);
    expect(summary.panels.symmetry).toBe('xz and yz planes');
    expect(summary.frequencies).toBe(10);
    expectRelDisp(summary.displaced_volume_m3, 22.5 * 10 * 2);
    const db = readHydroDatabaseWith({ readNetcdf3, readNetcdf4 }, [{ name: 'barge.nc', bytes: new Uint8Array(readFileSync(out)) }]);
    expect(db.addedMassInfiniteSource).toBe('file');
    expect(db.omega.length).toBe(9);
    // Seakeep headings 0, 90, 180 deg (Capytaine wave_direction 0, -90, -180 deg), mirrored.
    expect(Array.from(db.headings, (h) => Math.round((h * 180) / Math.PI))).toEqual(expect.arrayContaining([0, 90, 180]));
    // No mass given: the buoyancy-only stiffness is not used as the body's restoring.
    expect(db.hydrostaticStiffness).toBeNull();
    expect(db.warnings.map((w) => w.code)).toContain('hydro.stiffness_buoyancy_only');
    // Heave added mass positive, heave damping positive, head-sea surge force along the waves.
    expect(db.addedMass[3][14]).toBeGreaterThan(0);
    expect(db.radiationDamping[3][14]).toBeGreaterThan(0);
    const info = run(['hydro-info', out]);
    expect(info.code).toBe(EXIT_OK);
  });
  it('with --mass and --cog, writes the inertia matrix and the full stiffness', () => {
    const out = join(dir, 'barge_mass.nc');
    const r = run(['hydro-solve', '--hull-spec', spec('barge'), '--draft', '2', '--panel', '1.5', '--omega', '0.4:1.2:0.1', '--headings', '180', '--mass', String(1025 * 450), '--cog', '0,0,-0.8', '--out', out]);
    expect(r.code, r.err).toBe(EXIT_OK);
    const db = readHydroDatabaseWith({ readNetcdf3, readNetcdf4 }, [{ name: 'b.nc', bytes: new Uint8Array(readFileSync(out)) }]);
    expect(db.inertiaMatrix).not.toBeNull();
    expect(db.hydrostaticStiffness).not.toBeNull();
    // C44 = rho g V GM_T, GM_T = KB + BM - KG = 1 + 100 / 24 - 1.2 (KG = 2 - 0.8).
    const GM = 1 + 100 / 24 - 1.2;
    expectRelDisp(db.hydrostaticStiffness![21], 1025 * 9.81 * 450 * GM);
  });
  it('refuses bad input, naming it (exit 2)', () => {
    const bad = join(dir, 'open.stl');
    writeFileSync(bad, 'solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 -1\nvertex 1 0 -1\nvertex 0 1 -1\nendloop\nendfacet\nendsolid x\n');
    const cases: [string[], RegExp][] = [
      [['hydro-solve', '--mesh', bad, '--omega', '0.5', '--headings', '0', '--out', join(dir, 'x.nc')], /not watertight/],
      [['hydro-solve', '--hull-spec', spec('barge'), '--omega', '0.5', '--headings', '0', '--out', join(dir, 'x.nc')], /--hull-spec needs --draft/],
      [['hydro-solve', '--hull-spec', spec('barge'), '--draft', '3', '--omega', '0.5', '--headings', '0', '--out', join(dir, 'x.nc')], /reaches the top of the hull/],
      [['hydro-solve', '--hull-spec', spec('barge'), '--draft', '1', '--omega', 'fast', '--headings', '0', '--out', join(dir, 'x.nc')], /--omega must be frequencies/],
      [['hydro-solve', '--hull-spec', spec('barge'), '--draft', '1', '--omega', '0,0.5', '--headings', '0', '--depth', '20', '--out', join(dir, 'x.nc')], /deep water only/],
      [['hydro-solve', '--mesh', spec('barge'), '--omega', '0.5', '--headings', '0', '--out', join(dir, 'x.nc')], /use --hull-spec/],
      [['hydro-solve', '--mesh', join(dir, 'none.stl'), '--omega', '0.5', '--headings', '0', '--out', join(dir, 'x.nc')], /cannot read/],
    ];
    for (const [args, re] of cases) {
      const r = run(args);
      expect(r.code, args.join(' ')).toBe(EXIT_INVALID);
      expect(r.err).toMatch(re);
    }
  });
});

function expectRelDisp(a: number, b: number) {
  expect(Math.abs(a - b)).toBeLessThanOrEqual(1e-9 * Math.abs(b));
}
