/**
 * Issue 26, items 3, 4 and 7 (fill values, negative damping): hostile hydrodynamic files through
 * the readers every entrance uses (readHydroDatabase: the CLI's --hydro and hydro-info, the
 * page's upload worker). Physical checks on the HydroDatabase for NetCDF3, NetCDF4 and WAMIT
 * alike, refusals naming the file, the variable, the frequency and the DOF; bounded unpacking of
 * files that declare far more than they hold. The files are made here from the reference files
 * and by tests/helpers/hdf5Writer.ts.
 */
import { describe, expect, it } from 'vitest';
import { readHydroDatabase, HydroReadError } from '../../src/physics/hydro/readers/index.ts';
import { builtinBargeDatabase, BUILTIN_DRAFT_MAX_M, BUILTIN_DRAFT_MIN_M } from '../../src/physics/hydro/builtin.ts';
import { MAX_HYDRO_COEFFICIENT } from '../../src/physics/hydro/physicalChecks.ts';
import { MAX_HYDRO_FREQUENCIES, MAX_HYDRO_UNPACKED_BYTES } from '../../src/physics/scenario/limits.ts';
import {
  editWamit, everyFrequency, netcdf3DimensionLength, netcdf4Bomb, patchNetcdf3, patchNetcdf4, referenceBytes,
} from '../helpers/hostileHydro.ts';
import { netcdf4File } from '../helpers/hdf5Writer.ts';
import { quietJsfiveWarnings } from '../helpers/quietJsfive.ts';

quietJsfiveWarnings();

const NW = 40; // finite frequencies of the reference files (omega = inf is the 41st)
const I = (i: number, j: number) => i * 6 + j;
const wamitText = (ext: string) => new TextDecoder().decode(referenceBytes(`barge_T3.${ext}`));
const wamitFiles = (edit: Partial<Record<'1' | '3' | 'hst', string>> = {}) => (['1', '3', 'hst'] as const).map((ext) => ({ name: `barge_T3.${ext}`, bytes: edit[ext] ?? wamitText(ext) }));

async function refusal(files: { name: string; bytes: Uint8Array | string }[]): Promise<HydroReadError> {
  try {
    await readHydroDatabase(files);
  } catch (e) {
    expect(e).toBeInstanceOf(HydroReadError);
    return e as HydroReadError;
  }
  throw new Error(`${files[0].name} was accepted`);
}

/** The same edit of a (omega, 6, 6) or (6, 6) variable in the NetCDF3 and the NetCDF4 reference files. */
function bothNetcdf(variable: string, edits: [number, number][]) {
  return [
    { name: 'hostile_netcdf3.nc', bytes: patchNetcdf3(referenceBytes('barge_T3_netcdf3.nc'), variable, edits) },
    { name: 'hostile.nc', bytes: patchNetcdf4(referenceBytes('barge_T3.nc'), variable, edits) },
  ];
}

describe('physical checks of every database at load (NetCDF3, NetCDF4, WAMIT)', () => {
  it('the reference files and the built-in barge at every draft pass, the built-in with no warning from them', async () => {
    await readHydroDatabase([{ name: 'barge_T3.nc', bytes: referenceBytes('barge_T3.nc') }]);
    await readHydroDatabase([{ name: 'barge_T3_netcdf3.nc', bytes: referenceBytes('barge_T3_netcdf3.nc') }]);
    await readHydroDatabase(wamitFiles());
    for (let T = BUILTIN_DRAFT_MIN_M; T <= BUILTIN_DRAFT_MAX_M + 1e-9; T += 0.125) {
      expect(builtinBargeDatabase(Math.round(T * 1000) / 1000).warnings, `T = ${T}`).toEqual([]);
    }
  });

  it('added mass 1e300: refused naming the file, the variable, the frequency and the DOFs', async () => {
    for (const f of bothNetcdf('added_mass', [[5 * 36 + I(2, 2), 1e300]])) {
      const e = await refusal([f]);
      expect(e.message).toBe(`${f.name}: added_mass: 1.000e+300 kg at omega 0.6000 rad/s, heave-heave, is beyond the bound of 1e+15 for any floating body`);
    }
    const e = await refusal(wamitFiles({ 1: editWamit(wamitText('1'), (r) => r[0] > 0 && r[1] === 3 && r[2] === 3, (r) => [r[0], r[1], r[2], 1e300, r[4]]) }));
    expect(e.message).toMatch(/^barge_T3\.1: Abar: 1\.025e\+303 kg at omega [\d.]+ rad\/s, heave-heave, is beyond the bound of 1e\+15/);
    expect(MAX_HYDRO_COEFFICIENT).toBe(1e15);
  });

  it('a negative inertia: the mass matrix is not positive definite, naming inertia_matrix and the DOF', async () => {
    for (const f of bothNetcdf('inertia_matrix', [[I(3, 3), -8.5e6]])) {
      const e = await refusal([f]);
      expect(e.message).toBe(`${f.name}: inertia_matrix: the mass matrix is not positive definite: its roll-roll entry is -8.500e+6 kg m^2 (a mass or moment of inertia must be positive)`);
    }
    // Positive diagonal but a coupling too large for any body.
    for (const f of bothNetcdf('inertia_matrix', [[I(1, 3), 1e9], [I(3, 1), 1e9]])) {
      expect((await refusal([f])).message).toMatch(/inertia_matrix: the mass matrix is not positive definite \(Cholesky pivot .* at roll/);
    }
  });

  it('a negative heave stiffness is refused; a negative roll stiffness is a warning that the floating position is unstable', async () => {
    for (const f of bothNetcdf('hydrostatic_stiffness', [[I(2, 2), -3.4e6]])) {
      expect((await refusal([f])).message).toBe(`${f.name}: hydrostatic_stiffness: the heave stiffness C33 = -3.400e+6 N/m is not positive: a floating body's waterplane always restores heave (a sign error, or a body that does not float)`);
    }
    const hst = editWamit(wamitText('hst'), (r) => r[0] === 3 && r[1] === 3, (r) => [r[0], r[1], -Math.abs(r[2])]);
    expect((await refusal(wamitFiles({ hst }))).message).toMatch(/^barge_T3\.hst: Cbar: the heave stiffness C33 = -[\d.e+]+ N\/m is not positive/);
    for (const f of bothNetcdf('hydrostatic_stiffness', [[I(3, 3), -1.3e7]])) {
      const db = await readHydroDatabase([f]);
      const w = db.warnings.find((x) => x.code === 'hydro.unstable_floating_position');
      expect(w?.message).toBe(`${f.name}: hydrostatic_stiffness: the floating position is unstable in roll (C44 = -1.300e+7 N m): the body capsizes from the slightest offset; a run stops with an integration failure when its motion grows without bound.`);
    }
  });

  it('negative damping everywhere (a sign error) is refused; isolated non-passive frequencies of a real BEM are not', async () => {
    for (const f of bothNetcdf('radiation_damping', everyFrequency(NW, 2, 2, () => -5e5))) {
      expect((await refusal([f])).message).toMatch(new RegExp(`^${f.name.replace('.', '\\.')}: radiation_damping: the heave damping is negative \\(down to -5\\.000e\\+5 at omega 0\\.1000 rad/s\\) and nowhere positive`));
    }
    // Negative at most frequencies but positive at a few: non-passive at too many.
    for (const f of bothNetcdf('radiation_damping', everyFrequency(NW, 2, 2, (k) => (k < 4 ? 8e5 : -8e5)))) {
      expect((await refusal([f])).message).toMatch(/radiation_damping: the damping is not passive at 36 of 40 frequencies .*heave damping.* leaving 4 passive ones where at least 8 are needed/);
    }
    const one = editWamit(wamitText('1'), (r) => r[0] > 0 && r[1] === 3 && r[2] === 3, (r) => [r[0], r[1], r[2], r[3], -Math.abs(r[4]) - 1]);
    expect((await refusal(wamitFiles({ 1: one }))).message).toMatch(/^barge_T3\.1: Bbar: the heave damping is negative/);
  });

  it('a NetCDF fill value is refused as a missing value, not taken as a frequency or a coefficient', async () => {
    for (const f of bothNetcdf('omega', [[3, 9.969209968386869e36]])) {
      expect((await refusal([f])).message).toBe(`${f.name}: omega: holds the fill value 9.969209968386869e+36 (a missing value, not data) at entry 3`);
    }
    for (const f of bothNetcdf('added_mass', [[7 * 36 + I(0, 0), 9.969209968386869e36]])) {
      expect((await refusal([f])).message).toMatch(/added_mass: holds the fill value 9\.969209968386869e\+36 \(a missing value, not data\) at omega 7, influenced_dof 0, radiating_dof 0/);
    }
  });

  it('frequencies beyond 100 rad/s and headings beyond one turn (degrees given as radians) are refused', async () => {
    const [, nc4] = bothNetcdf('omega', [[39, 150]]);
    expect((await refusal([nc4])).message).toMatch(/hostile\.nc: omega: radiation frequency 150\.0 rad\/s \(entry 39\) is outside \(0, 100\] rad\/s/);
    const [, deg] = bothNetcdf('wave_direction', [[1, 90]]);
    expect((await refusal([deg])).message).toBe('hostile.nc: wave_direction: heading 90 (entry 1) is beyond one turn: headings are in radians (degrees given?)');
  });
});

describe('bounded unpacking: what a file declares is checked before anything is unpacked', () => {
  it('the issue\'s bombs: a NetCDF4 of a few kB declaring 1e5 and 1e6 frequencies is refused at once', async () => {
    for (const nw of [1e5, 1e6]) {
      const bytes = netcdf4Bomb(nw);
      expect(bytes.length).toBeLessThan(8e6);
      const t0 = performance.now();
      const e = await refusal([{ name: `bomb_${nw}.nc`, bytes }]);
      expect(performance.now() - t0).toBeLessThan(3000);
      expect(e.message).toBe(`bomb_${nw}.nc: omega: declares ${nw} frequencies, beyond the limit of ${MAX_HYDRO_FREQUENCIES} (MAX_HYDRO_FREQUENCIES); nothing was unpacked`);
    }
  });

  it('a NetCDF3 header claiming 2^31 - 1 frequencies is refused before any array is made', async () => {
    const bytes = netcdf3DimensionLength(referenceBytes('barge_T3_netcdf3.nc'), 'omega', 2 ** 31 - 1);
    expect((await refusal([{ name: 'huge3.nc', bytes }])).message).toBe(`huge3.nc: omega: declares 2147483647 frequencies, beyond the limit of ${MAX_HYDRO_FREQUENCIES} (MAX_HYDRO_FREQUENCIES); nothing was unpacked`);
  });

  it('within the dimension limits: the unpacked bytes, the chunk count and each chunk\'s inflated size are bounded', async () => {
    // 800 frequencies (allowed) but a variable of 800 x 6 x 6 x 4000 values: 900 MB once unpacked.
    const big = netcdf4File({ omega: 800, influenced_dof: 6, radiating_dof: 6, extra: 4000 }, [
      { name: 'omega', dims: ['omega'], data: Float64Array.from({ length: 800 }, (_, k) => 0.05 + k * 0.005) },
      { name: 'junk', dims: ['omega', 'influenced_dof', 'radiating_dof', 'extra'], chunking: { shape: [1, 6, 6, 4000], deflate: 9, shared: { inflatesTo: 6 * 6 * 4000 * 8 } } },
    ]);
    expect((await refusal([{ name: 'big.nc', bytes: big }])).message).toMatch(new RegExp(`big\\.nc: junk: declares 800 x 6 x 6 x 4000 values \\(922 MB once unpacked.*beyond the limit of ${(MAX_HYDRO_UNPACKED_BYTES / 1e6).toFixed(0)} MB \\(MAX_HYDRO_UNPACKED_BYTES\\)`));
    // A chunk index listing 1000 times the chunks the shape holds, all at one compressed block.
    const many = netcdf4File({ omega: 100 }, [{ name: 'omega', dims: ['omega'], chunking: { shape: [10], deflate: 9, shared: { inflatesTo: 80, entries: 10_000 } } }]);
    expect((await refusal([{ name: 'many.nc', bytes: many }])).message).toBe('many.nc: omega: its chunk index lists more than the 10 chunks its shape holds (a decompression bomb?); nothing was unpacked');
    // A chunk whose zlib stream inflates to 64 MB where 80 bytes are declared.
    const fat = netcdf4File({ omega: 10 }, [{ name: 'omega', dims: ['omega'], chunking: { shape: [10], deflate: 9, shared: { inflatesTo: 64e6 } } }]);
    expect(fat.length).toBeLessThan(200_000);
    expect((await refusal([{ name: 'fat.nc', bytes: fat }])).message).toBe('fat.nc: omega: a compressed chunk inflates to more than its declared 80 bytes (a decompression bomb?); refused');
  });

  it('WAMIT files with more periods or headings than the limits are refused while they are read', async () => {
    const lines: string[] = [];
    for (let k = 0; k < MAX_HYDRO_FREQUENCIES + 5; k++) lines.push(` ${(30 - k * 0.02).toExponential(6)}  3  3  1.0e+00  1.0e+00`);
    expect((await refusal([{ name: 'many.1', bytes: lines.join('\n') }])).message).toMatch(/^many\.1: line 1001: more than 1000 periods, beyond the limit of 1000 frequencies/);
  });
});
