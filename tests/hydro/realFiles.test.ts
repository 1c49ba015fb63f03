/**
 * Real files with holes (issue 25 item 3): WEC-Sim's own Capytaine examples, copied unchanged into
 * tests/reference/wecsim/ (README there). The sphere holds NaN at 3 of its 420 frequencies
 * (0.02-0.06 rad/s, where the solve failed): they are left out with a warning naming them, the
 * rest reads and runs, and its heave RAO in the time domain is within 1 % of the file's own
 * frequency-domain answer. Its yaw (A66 ~ 1e-5 kg m^2 beside A44 ~ 2.5e5) is noise: not fitted, not
 * warned about. The two-body RM3 file, as one vessel, is refused with a message that names its
 * bodies and says how it is read (as several bodies: tests/hydro/rm3.test.ts, issue 23). WAMIT text with NaN rows is read the same way.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { readHydroDatabase } from '../../src/physics/hydro/readers/index.ts';
import { fitRadiation } from '../../src/physics/hydro/radiationFit.ts';
import { runRaoCase } from '../../src/physics/analysis/rao.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { quietJsfiveWarnings } from '../helpers/quietJsfive.ts';

quietJsfiveWarnings();

const ref = (path: string) => new Uint8Array(readFileSync(fileURLToPath(new URL(`../reference/${path}`, import.meta.url))));
const sphere = () => readHydroDatabase([{ name: 'sphere_hydrodynamics.nc', bytes: ref('wecsim/sphere_hydrodynamics.nc') }]);

/** The file's own heave answer: (C33 - w^2 (M33 + A33(w)) + i w B33(w)) z = X3(w, beta 0) at a grid frequency. */
function fileHeave(db: HydroDatabase, k: number): { amp: number; phase: number } {
  const w = db.omega[k];
  const m = db.inertiaMatrix![14], c = db.hydrostaticStiffness![14];
  const a = db.addedMass[k][14], b = db.radiationDamping[k][14];
  const i = (k * db.headings.length + 0) * 6 + 2;
  const xr = db.excitationRe[i], xi = db.excitationIm[i];
  const dr = c - w * w * (m + a), di = w * b, d = dr * dr + di * di;
  const zr = (xr * dr + xi * di) / d, zi = (xi * dr - xr * di) / d;
  return { amp: Math.hypot(zr, zi), phase: Math.atan2(zi, zr) };
}

describe("WEC-Sim's Capytaine sphere (3 NaN frequencies)", () => {
  it('reads with the three frequencies left out and a warning naming them', async () => {
    const db = await sphere();
    expect(db.omega.length).toBe(417);
    expect(db.omega[0]).toBeCloseTo(0.08, 12);
    const w = db.warnings.filter((x) => x.code === 'hydro.nonfinite_frequencies_dropped');
    expect(w).toHaveLength(1);
    expect(w[0].message).toMatch(/sphere_hydrodynamics\.nc: 3 of 420 frequencies hold non-finite values \(added_mass, radiation_damping, excitation_force\) and are left out: 0\.02, 0\.04, 0\.06 rad\/s; 417 remain\./);
  });

  it('its noise-level yaw is neither fitted nor warned about', async () => {
    const db = await sphere();
    expect(Math.abs(db.addedMass[100][35])).toBeLessThan(1e-6 * db.addedMass[100][21]); // the noise really is there
    const fit = fitRadiation(db);
    expect(fit.pairs.some((p) => p.i === 5 || p.j === 5)).toBe(false);
    const codes = [...db.warnings, ...fit.warnings].map((x) => x.code);
    expect(codes).not.toContain('hydro.fit_r2');
    expect(codes).not.toContain('hydro.damping_not_decaying');
    expect(codes).not.toContain('hydro.radiation_data_left_out');
  });

  it('heave RAO in the time domain within 1 % (amplitude) and 1 deg of the file\'s own frequency-domain answer', async () => {
    const db = await sphere();
    // No scenario damping on the heave (the box's C_D on the sphere is not the file's); grid frequencies.
    for (const k of [41, 63, 95]) {
      const w = db.omega[k];
      const o = runRaoCase({ damping: { cd_linear_m_s: 0 } }, 0, w, { hydro: db, windowCycles: 4 });
      if (!o.ok) throw new Error(JSON.stringify(o.issues));
      expect(o.value.failure).toBeNull();
      const own = fileHeave(db, k);
      const tdRe = o.value.timeDomain.re[2], tdIm = o.value.timeDomain.im[2];
      const amp = Math.hypot(tdRe, tdIm);
      expect(Math.abs(amp / own.amp - 1), `omega ${w}: ${amp} vs ${own.amp}`).toBeLessThan(0.01);
      const dphi = Math.abs(((Math.atan2(tdIm, tdRe) - own.phase + 3 * Math.PI) % (2 * Math.PI)) - Math.PI);
      expect(dphi * 180 / Math.PI, `omega ${w}`).toBeLessThan(1);
    }
  }, 120_000);
});

describe('multi-body files', () => {
  it("WEC-Sim's two-body RM3 file is refused as one vessel, its bodies named and how it is read said", async () => {
    await expect(readHydroDatabase([{ name: 'rm3_hydrodynamics.nc', bytes: ref('wecsim/rm3_hydrodynamics.nc') }]))
      .rejects.toThrow(/rm3_hydrodynamics\.nc: influenced_dof: is a multi-body data set: 2 bodies \(rm3_float, rm3_spar\), 12 DOFs .*read as several bodies by a scenario with `bodies`/);
  });
});

describe('WAMIT text with non-finite rows', () => {
  it('a period written as NaN is left out of .1 and .3 with a warning; garbage is still refused', async () => {
    const one = new TextDecoder().decode(ref('bem/barge_T3.1')).split('\n');
    const three = new TextDecoder().decode(ref('bem/barge_T3.3')).split('\n');
    const firstPeriod = (lines: string[]) => lines.map((l) => l.trim().split(/\s+/)[0]).find((p) => Number(p) > 0)!;
    const per = firstPeriod(one);
    const spoil = (lines: string[]) => lines.map((l) => { const f = l.trim().split(/\s+/); if (f[0] === per) { f[3] = 'NaN'; return f.join(' '); } return l; }).join('\n');
    const db = await readHydroDatabase([{ name: 'nan.1', bytes: spoil(one) }, { name: 'nan.3', bytes: spoil(three) }]);
    expect(db.omega.length).toBe(39);
    expect(db.excitationOmega.length).toBe(39);
    const msgs = db.warnings.filter((w) => w.code === 'hydro.nonfinite_frequencies_dropped').map((w) => w.message);
    expect(msgs.some((m) => /nan\.1: 1 of 40 frequencies hold non-finite values and are left out: .* \(PER .* s\); 39 remain/.test(m))).toBe(true);
    expect(msgs.some((m) => /nan\.3: 1 of 40 frequencies/.test(m))).toBe(true);
    const garbage = one.map((l) => { const f = l.trim().split(/\s+/); if (f[0] === per) { f[3] = 'x1'; return f.join(' '); } return l; }).join('\n');
    await expect(readHydroDatabase([{ name: 'bad.1', bytes: garbage }])).rejects.toThrow(/bad\.1: line \d+: column 4 is not a finite number: 'x1'/);
  });
});
