/**
 * Readers of hydrodynamic databases, on files that scripts/bem/barge.py wrote from ONE Capytaine
 * 3.0.0 solve of the barge at T = 3 m (tests/reference/bem/, provenance.json there): the same
 * numbers through every format, axes found by name, signs against physics, every refusal.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { readHydroDatabase, sniffFormat, checkHydroFileSize, HydroReadError, MAX_HYDRO_FILE_BYTES } from '../../src/physics/hydro/readers/index.ts';
import { readNetcdf4 } from '../../src/physics/hydro/readers/hdf5.ts';
import { capytaineFromNc } from '../../src/physics/hydro/readers/capytaine.ts';
import type { NcDataset, NcVariable } from '../../src/physics/hydro/readers/ncModel.ts';
import { toHydroDatabase, estimateAddedMassInfinite, PORT_STARBOARD_MIRROR_SIGN } from '../../src/physics/hydro/convention.ts';
import { builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';
import { BoxBargeClosedForm } from '../../src/physics/waves/boxBargeClosedForm.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { expectRel } from '../helpers/tolerance.ts';
import { quietJsfiveWarnings } from '../helpers/quietJsfive.ts';

quietJsfiveWarnings();

const DEG = Math.PI / 180;
const dir = (name: string) => fileURLToPath(new URL(`../reference/bem/${name}`, import.meta.url));
const bytes = (name: string) => new Uint8Array(readFileSync(dir(name)));
const file = (name: string) => ({ name, bytes: bytes(name) });

const nc4 = () => readHydroDatabase([file('barge_T3.nc')]);
const wamit = () => readHydroDatabase([file('barge_T3.1'), file('barge_T3.3'), file('barge_T3.hst')]);

/** Every number of two databases agrees to rtol relative to the largest entry of its kind. */
function expectSameDatabase(a: HydroDatabase, b: HydroDatabase, rtol: number, transposed = false): void {
  const t = (p: number) => (transposed ? (p % 6) * 6 + Math.floor(p / 6) : p);
  expect(b.omega.length).toBe(a.omega.length);
  a.omega.forEach((w, k) => expectRel(b.omega[k], w, rtol, 0, `omega[${k}]`));
  expect(Array.from(b.headings)).toEqual(Array.from(a.headings).map((h) => expect.closeTo(h, 9)));
  const scaleOf = (ms: readonly Float64Array[], p: number) => Math.max(...ms.map((m) => Math.abs(m[p])), Math.abs(ms[0][(Math.floor(p / 6)) * 7]));
  for (let k = 0; k < a.omega.length; k++) {
    for (let p = 0; p < 36; p++) {
      expectRel(b.addedMass[k][t(p)], a.addedMass[k][p], rtol, scaleOf(a.addedMass, p), `A[${k}][${p}]`);
      expectRel(b.radiationDamping[k][t(p)], a.radiationDamping[k][p], rtol, scaleOf(a.radiationDamping, p), `B[${k}][${p}]`);
    }
  }
  for (let p = 0; p < 36; p++) expectRel(b.addedMassInfinite[t(p)], a.addedMassInfinite[p], rtol, Math.abs(a.addedMassInfinite[Math.floor(p / 6) * 7]), `Ainf[${p}]`);
  const exScale = Math.max(...Array.from(a.excitationRe, Math.abs), ...Array.from(a.excitationIm, Math.abs));
  const momentScale = (d: number) => Math.max(...Array.from(a.excitationRe).filter((_, i) => i % 6 === d).map(Math.abs), ...Array.from(a.excitationIm).filter((_, i) => i % 6 === d).map(Math.abs), 1e-300);
  for (let i = 0; i < a.excitationRe.length; i++) {
    const s = Math.max(momentScale(i % 6), 1e-9 * exScale);
    expectRel(b.excitationRe[i], a.excitationRe[i], rtol, s, `ReX[${i}]`);
    expectRel(b.excitationIm[i], a.excitationIm[i], rtol, s, `ImX[${i}]`);
  }
}

function ih(db: HydroDatabase, betaDeg: number): number {
  const i = Array.from(db.headings).findIndex((b) => Math.abs(b - betaDeg * DEG) < 1e-9);
  if (i < 0) throw new Error(`no heading ${betaDeg}`);
  return i;
}
const X = (db: HydroDatabase, iw: number, h: number, d: number) => {
  const k = (iw * db.headings.length + h) * 6 + d;
  return { re: db.excitationRe[k], im: db.excitationIm[k] };
};

describe('format sniffing from the first bytes', () => {
  it('tells HDF5, NetCDF3 and the WAMIT files apart, whatever their names', () => {
    expect(sniffFormat(bytes('barge_T3.nc'))).toBe('hdf5');
    expect(sniffFormat(bytes('barge_T3_netcdf3.nc'))).toBe('netcdf3');
    expect(sniffFormat(bytes('barge_T3.1'))).toBe('wamit-1');
    expect(sniffFormat(bytes('barge_T3.3'))).toBe('wamit-3');
    expect(sniffFormat(bytes('barge_T3.hst'))).toBe('wamit-hst');
    expect(sniffFormat(new Uint8Array([0x89, 0x50, 0x4e, 0x47, 13, 10, 26, 10]))).toBe('unknown'); // PNG
    expect(sniffFormat(new TextEncoder().encode('{"omega": [1, 2]}\n'))).toBe('unknown');
  });
});

describe('the same solve through every format', () => {
  it('NetCDF4 reads with A_inf from the file, 40 frequencies, every heading mapped to Seakeep\'s', async () => {
    const db = await nc4();
    expect(db.addedMassInfiniteSource).toBe('file');
    expect(db.omega.length).toBe(40);
    // Capytaine 0, 45, 90, 135, 180 (towards port) are Seakeep 0, 315, 270, 225, 180.
    expect(Array.from(db.headings, (h) => Math.round(h / DEG))).toEqual([0, 180, 225, 270, 315]);
    expect(db.warnings.map((w) => w.code)).toContain('hydro.headings.partial');
    expect(db.hydrostaticStiffness).not.toBeNull();
    expect(db.inertiaMatrix![0]).toBeGreaterThan(1e6); // 1033 t
    expect(db.centreOfGravity_m![2]).toBeCloseTo(1.0, 12); // KG 2 m, draft 3 m: 1 m below CO, z down
    expect(db.draft_m).toBe(3);
    expectRel(db.displacedVolume_m3!, 42 * 8 * 3, 1e-9);
  });

  it('WAMIT .1/.3/.hst give the NetCDF4 numbers to 2e-6 (the text has 7 significant digits)', async () => {
    const [a, b] = await Promise.all([nc4(), wamit()]);
    // The reader takes WAMIT's I J as (force mode, motion mode), as WAMIT and BEMIO define them;
    // Capytaine 3.0.0's exporter writes (radiating, influenced), i.e. the transpose. BEM matrices
    // are symmetric only to discretisation error, so the transpose is visible in A15 vs A51.
    expectSameDatabase(a, b, 2e-6, true);
    expect(Math.abs(a.addedMass[0][4] - a.addedMass[0][24])).toBeGreaterThan(1e-3 * Math.abs(a.addedMass[0][4]));
    for (let p = 0; p < 36; p++) {
      if (p === 14 || p === 21 || p === 28) expectRel(b.hydrostaticStiffness![p], a.hydrostaticStiffness![p], 2e-6, 0, `C[${p}]`);
    }
    expect(b.warnings.map((w) => w.code)).toContain('hydro.wamit.scales');
  });

  it('NetCDF3 (64-bit offset, char-array DOF names) gives exactly the NetCDF4 numbers', async () => {
    const [a, b] = await Promise.all([nc4(), readHydroDatabase([file('barge_T3_netcdf3.nc')])]);
    expectSameDatabase(a, b, 0);
    expect(Array.from(b.hydrostaticStiffness!)).toEqual(Array.from(a.hydrostaticStiffness!));
  });

  it('a file with Capytaine 2.3.x axis order (added_mass(omega, radiating_dof, influenced_dof)) gives the same database', async () => {
    const [a, b] = await Promise.all([nc4(), readHydroDatabase([file('barge_T3_axes_2_3.nc')])]);
    expectSameDatabase(a, b, 0);
    // The file really is permuted (else this test could not fail).
    const raw = readNetcdf4('barge_T3_axes_2_3.nc', bytes('barge_T3_axes_2_3.nc'));
    expect(raw.variables.get('added_mass')!.dims).toEqual(['omega', 'radiating_dof', 'influenced_dof']);
  });

  it('the built-in data (same mesh, JSON with 6 significant digits) agree with the NetCDF4 reader at T = 3 m to 1e-5', async () => {
    const a = await nc4();
    const b = builtinBargeDatabase(3.0);
    const b51Max = Math.max(...a.radiationDamping.map((m) => Math.abs(m[24])));
    const dofMax = [0, 1, 2, 3, 4, 5].map((d) => Math.max(...Array.from(a.excitationRe).map((re, i) => (i % 6 === d ? Math.hypot(re, a.excitationIm[i]) : 0))));
    a.omega.forEach((w, k) => {
      const j = Array.from(b.omega).findIndex((x) => Math.abs(x - w) < 1e-9);
      expect(j).toBeGreaterThanOrEqual(0);
      for (const p of [0, 7, 14, 21, 28, 35, 24, 9]) {
        expectRel(b.addedMass[j][p], a.addedMass[k][p], 1e-5, Math.abs(a.addedMass[k][Math.floor(p / 6) * 7]), `A[${w}][${p}]`);
      }
      // builtin.ts takes the surge-pitch (1,5) entry from the (5,1) one (reciprocity; B15 is the poor one).
      expectRel(b.addedMass[j][4], a.addedMass[k][24], 1e-5, Math.abs(a.addedMass[k][0]), `A[${w}][4] = A51`);
      expectRel(b.radiationDamping[j][4], a.radiationDamping[k][24], 1e-5, b51Max, `B[${w}][4] = B51`);
      for (const beta of [0, 180, 225, 270, 315]) {
        for (let d = 0; d < 6; d++) {
          const xa = X(a, k, ih(a, beta), d), xb = X(b, j, ih(b, beta), d);
          // 1e-5 relative, or 1e-6 of the DOF's largest excitation absolute (1e-5 x 0.1): the data
          // file writes entries below 1e-6 of that as 0.
          const s = Math.max(Math.hypot(xa.re, xa.im), 0.1 * dofMax[d]);
          expectRel(xb.re, xa.re, 1e-5, s, `ReX w ${w} beta ${beta} dof ${d}`);
          expectRel(xb.im, xa.im, 1e-5, s, `ImX w ${w} beta ${beta} dof ${d}`);
        }
      }
    });
  });
});

describe('conversion into Seakeep conventions, checked against physics', () => {
  it('diagonal added mass and A_inf are positive, damping non-negative up to 3 rad/s', async () => {
    const db = await nc4();
    db.omega.forEach((w, k) => {
      for (let d = 0; d < 6; d++) {
        expect(db.addedMass[k][d * 7]).toBeGreaterThan(0);
        if (w <= 3) expect(db.radiationDamping[k][d * 7]).toBeGreaterThanOrEqual(-1e-3 * Math.max(...db.radiationDamping.map((m) => m[d * 7])));
      }
    });
    for (let d = 0; d < 6; d++) expect(db.addedMassInfinite[d * 7]).toBeGreaterThan(0);
  });

  it('head and following seas give no sway, roll or yaw excitation on the symmetric box', async () => {
    const db = await nc4();
    for (const beta of [0, 180]) {
      db.omega.forEach((_, k) => {
        const heave = Math.hypot(X(db, k, ih(db, beta), 2).re, X(db, k, ih(db, beta), 2).im);
        for (const d of [1, 3, 5]) expect(Math.hypot(X(db, k, ih(db, beta), d).re, X(db, k, ih(db, beta), d).im)).toBeLessThan(1e-6 * heave);
      });
    }
  });

  it('beam-sea sway force (waves towards port, beta = 270 deg) has the sign and phase of the closed-form Froude-Krylov force at long waves', async () => {
    const db = await nc4();
    const cf = new BoxBargeClosedForm({ L: 42, B: 8, T: 3 });
    const re = new Float64Array(6), im = new Float64Array(6);
    for (const w of [0.2, 0.3, 0.4]) {
      const k = Array.from(db.omega).findIndex((x) => Math.abs(x - w) < 1e-9);
      cf.excitation(w, (w * w) / 9.81, 270 * DEG, 0, re, im);
      const x = X(db, k, ih(db, 270), 1);
      expect(Math.sign(x.im)).toBe(Math.sign(im[1]));
      expect(Math.sign(x.im)).toBe(-1); // waves travelling to port push the box to port a quarter period after the crest
      const dphase = Math.atan2(x.im * re[1] - x.re * im[1], x.re * re[1] + x.im * im[1]);
      expect(Math.abs(dphase) / DEG).toBeLessThan(10);
    }
  });

  it('mirrorPortStarboard fills the missing headings with P X(beta) and covers the circle every 45 deg', async () => {
    const plain = await nc4();
    const mirrored = await readHydroDatabase([file('barge_T3.nc')], { mirrorPortStarboard: true });
    expect(Array.from(mirrored.headings, (h) => Math.round(h / DEG))).toEqual([0, 45, 90, 135, 180, 225, 270, 315]);
    expect(mirrored.warnings.map((w) => w.code)).not.toContain('hydro.headings.partial');
    for (const beta of [45, 90, 135]) {
      for (const k of [0, 10, 39]) {
        for (let d = 0; d < 6; d++) {
          const m = X(mirrored, k, ih(mirrored, beta), d), o = X(plain, k, ih(plain, 360 - beta), d);
          expect(m.re).toBe(PORT_STARBOARD_MIRROR_SIGN[d] * o.re);
          expect(m.im).toBe(PORT_STARBOARD_MIRROR_SIGN[d] * o.im);
        }
      }
    }
  });

  it('without omega = infinity, A_inf is estimated by Ogilvie\'s relation (heave, roll, pitch within 1 %; surge, sway, yaw within 6 %) and a warning says so', async () => {
    const raw = capytaineFromNc(readNetcdf4('barge_T3.nc', bytes('barge_T3.nc')));
    const db = toHydroDatabase({ ...raw, addedMassInfinite: null });
    expect(db.addedMassInfiniteSource).toBe('extrapolated');
    expect(db.warnings.map((w) => w.code)).toContain('hydro.addedMassInfinite.extrapolated');
    const exact = toHydroDatabase(raw).addedMassInfinite;
    // Measured 0.4 %, 0.2 %, 0.3 % (heave, roll, pitch) and 5.1 %, 4.4 %, 4.9 % (surge, sway, yaw):
    // the latter's damping is still ~20 % of its peak at 4 rad/s, and the kernel is truncated there
    // (the reader warns of it).
    for (const d of [2, 3, 4]) expectRel(db.addedMassInfinite[d * 7], exact[d * 7], 0.01, 0, `A_inf ${d + 1}${d + 1}`);
    for (const d of [0, 1, 5]) expectRel(db.addedMassInfinite[d * 7], exact[d * 7], 0.06, 0, `A_inf ${d + 1}${d + 1}`);
    expect(db.warnings.find((w) => w.code === 'hydro.addedMassInfinite.extrapolated')!.message).toMatch(/less accurately for surge, sway, roll, yaw, whose damping has not decayed/);
    // Estimating from zero damping returns the last added mass (no memory to integrate).
    const zero = estimateAddedMassInfinite(raw.omega, raw.addedMass, raw.addedMass.map(() => new Float64Array(36)));
    expect(zero[14]).toBe(raw.addedMass[raw.addedMass.length - 1][14]);
  });
});

describe('bad input is refused with the file, the variable and what is wrong', () => {
  const refuse = async (p: Promise<unknown>, pattern: RegExp) => {
    await expect(p).rejects.toThrow(HydroReadError);
    await expect(p).rejects.toThrow(pattern);
  };

  it('files above the size limit are refused before parsing; empty files too', async () => {
    expect(() => checkHydroFileSize('big.nc', MAX_HYDRO_FILE_BYTES + 1)).toThrow(/big\.nc: .* above the 67108864 byte \(64 MiB\) limit/);
    await refuse(readHydroDatabase([{ name: 'big.nc', bytes: new Uint8Array(MAX_HYDRO_FILE_BYTES + 1) }]), /big\.nc: .*above/);
    await refuse(readHydroDatabase([{ name: 'empty.nc', bytes: new Uint8Array(0) }]), /empty\.nc: is empty/);
  });

  it('a wrong format is refused by its content', async () => {
    await refuse(readHydroDatabase([{ name: 'scenario.nc', bytes: '{"vessel": {}}' }]), /scenario\.nc: format not recognised/);
    await refuse(readHydroDatabase([{ name: 'x.1', bytes: new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0, 1, 2, 3]) }]), /x\.1: format not recognised/);
  });

  it('truncated or corrupt NetCDF4 and NetCDF3 files are refused', async () => {
    const h = bytes('barge_T3.nc');
    await refuse(readHydroDatabase([{ name: 'half.nc', bytes: h.slice(0, h.length >> 1) }]), /half\.nc/);
    const corrupt = h.slice();
    for (let i = 64; i < corrupt.length; i += 7) corrupt[i] ^= 0x5a;
    await refuse(readHydroDatabase([{ name: 'corrupt.nc', bytes: corrupt }]), /corrupt\.nc/);
    const n3 = bytes('barge_T3_netcdf3.nc');
    await refuse(readHydroDatabase([{ name: 'half3.nc', bytes: n3.slice(0, n3.length >> 1) }]), /half3\.nc/);
    await refuse(readHydroDatabase([{ name: 'head3.nc', bytes: n3.slice(0, 40) }]), /head3\.nc/);
  });

  const base = () => readNetcdf4('barge_T3.nc', bytes('barge_T3.nc'));
  const edit = (nc: NcDataset, f: (vars: Map<string, NcVariable>) => void): NcDataset => {
    const vars = new Map(nc.variables);
    f(vars);
    return { ...nc, variables: vars };
  };

  it('missing variables are named', () => {
    for (const name of ['added_mass', 'radiation_damping', 'omega', 'radiating_dof', 'wave_direction']) {
      expect(() => capytaineFromNc(edit(base(), (v) => v.delete(name)))).toThrow(new RegExp(`barge_T3\\.nc: ${name}: missing`));
    }
    expect(() => capytaineFromNc(edit(base(), (v) => { v.delete('excitation_force'); v.delete('diffraction_force'); }))).toThrow(/excitation_force: missing/);
  });

  it('excitation from diffraction + Froude-Krylov when excitation_force is absent', async () => {
    const a = toHydroDatabase(capytaineFromNc(base()));
    const b = toHydroDatabase(capytaineFromNc(edit(base(), (v) => v.delete('excitation_force'))));
    a.excitationRe.forEach((x, i) => expectRel(b.excitationRe[i], x, 1e-9, 1e-6 * Math.abs(a.excitationRe[14]), `ReX[${i}]`));
  });

  it('a frequency slice with a non-finite value is left out with a warning naming it; too few left is refused', () => {
    const nanAt = (ks: number[]) => edit(base(), (v) => {
      const am = v.get('added_mass')!;
      const data = Float64Array.from(am.data as ArrayLike<number>);
      for (const k of ks) data[36 * k + 14] = NaN;
      v.set('added_mass', { ...am, data });
    });
    const raw = capytaineFromNc(nanAt([5]));
    expect(raw.omega.length).toBe(39);
    expect(Array.from(raw.omega)).not.toContain(0.6);
    const w = raw.warnings.find((x) => x.code === 'hydro.nonfinite_frequencies_dropped');
    expect(w?.message).toMatch(/barge_T3\.nc: 1 of 40 frequencies hold non-finite values \(added_mass\) and are left out: 0\.6 rad\/s; 39 remain/);
    expect(raw.excitationOmega.length).toBe(39);
    // 33 of 40 bad: 7 left, fewer than the 8 a fit needs.
    expect(() => capytaineFromNc(nanAt(Array.from({ length: 33 }, (_, k) => k)))).toThrow(/omega: 33 of 40 frequencies hold non-finite values \(added_mass\) at 0\.1, 0\.2, .*only 7 finite frequencies remain, at least 8/);
    // A non-finite matrix that is not a frequency slice is still refused, naming where.
    const badC = edit(base(), (v) => {
      const c = v.get('hydrostatic_stiffness')!;
      const data = Float64Array.from(c.data as ArrayLike<number>);
      data[14] = Infinity;
      v.set('hydrostatic_stiffness', { ...c, data });
    });
    expect(() => capytaineFromNc(badC)).toThrow(/hydrostatic_stiffness: non-finite value Infinity at the matrix, influenced heave, radiating heave/);
  });

  it('inconsistent dimensions, a missing DOF and extra dimensions are refused', () => {
    const short = edit(base(), (v) => { const am = v.get('added_mass')!; v.set('added_mass', { ...am, data: (am.data as Float64Array).slice(0, 100) }); });
    expect(() => capytaineFromNc(short)).toThrow(/added_mass: holds 100 values/);
    const noRoll = edit(base(), (v) => { const d = v.get('influenced_dof')!; v.set('influenced_dof', { ...d, data: ['Surge', 'Sway', 'Heave', 'Spin', 'Pitch', 'Yaw'] }); });
    expect(() => capytaineFromNc(noRoll)).toThrow(/influenced_dof: has no rigid-body DOF 'roll'/);
    const extra = edit(base(), (v) => { const am = v.get('added_mass')!; v.set('added_mass', { ...am, dims: [...am.dims.slice(0, 2), 'body'], shape: am.shape }); });
    expect(() => capytaineFromNc(extra)).toThrow(/added_mass: has no dimension 'radiating_dof'/);
  });

  it('a frequency grid too coarse to fit is refused (WAMIT with 5 periods)', async () => {
    const text = new TextDecoder().decode(bytes('barge_T3.1'));
    const periods = [...new Set(text.trim().split('\n').map((l) => l.trim().split(/\s+/)[0]).filter((p) => Number(p) > 0))].slice(0, 5);
    const coarse = text.split('\n').filter((l) => { const p = l.trim().split(/\s+/)[0]; return Number(p) <= 0 || periods.includes(p); }).join('\n');
    await refuse(readHydroDatabase([{ name: 'coarse.1', bytes: coarse }]), /coarse\.1: PER: only 5 finite frequencies; at least 8/);
  });

  it('truncated WAMIT text, an incomplete .3 grid and two .1 files are refused', async () => {
    const one = new TextDecoder().decode(bytes('barge_T3.1'));
    const cut = one.slice(0, Math.floor(one.length / 2));
    await refuse(readHydroDatabase([{ name: 'cut.1', bytes: cut.slice(0, cut.lastIndexOf('\t')) }]), /cut\.1: line \d+: has \d columns/);
    const three = new TextDecoder().decode(bytes('barge_T3.3')).split('\n');
    three.splice(10, 6);
    await refuse(readHydroDatabase([file('barge_T3.1'), { name: 'gap.3', bytes: three.join('\n') }]), /gap\.3: PER\/BETA: no line for period/);
    await refuse(readHydroDatabase([file('barge_T3.1'), { name: 'again.1', bytes: bytes('barge_T3.1') }]), /more than one WAMIT \.1 file/);
    await refuse(readHydroDatabase([file('barge_T3.3')]), /no WAMIT \.1 file/);
    await refuse(readHydroDatabase([file('barge_T3.nc'), file('barge_T3.1')]), /give one Capytaine NetCDF file alone/);
  });

  it('two headings that are the same direction (0 and 360 deg) are refused', () => {
    const raw = capytaineFromNc(base());
    const headings = Float64Array.from(raw.headings);
    headings[headings.length - 1] = 2 * Math.PI;
    headings[headings.length - 2] = 0;
    expect(() => toHydroDatabase({ ...raw, headings })).toThrow(/wave_direction: two headings map to the same direction/);
  });
});
