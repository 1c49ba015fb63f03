/**
 * The built-in barge database (Capytaine 3.0.0, scripts/bem/barge.py): conventions checked against
 * physics and against an independent, finer Capytaine solve of the same box (tests/reference/
 * barge_bem.json, converted by the project's older, separate code in analysis/bem.ts).
 */
import { describe, expect, it } from 'vitest';
import { builtinBargeDatabase, BUILTIN_DRAFTS_M, DEFAULT_FIT_DRAFT_M, storedFitApplies } from '../../src/physics/hydro/builtin.ts';
import { bemExcitationNed, bemMatrixNed, type BemData } from '../../src/physics/analysis/bem.ts';
import { BoxBargeClosedForm } from '../../src/physics/waves/boxBargeClosedForm.ts';
import { PORT_STARBOARD_MIRROR_SIGN } from '../../src/physics/hydro/convention.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { modelDatabase } from '../../src/physics/analysis/memory.ts';
import { prepareScenario, runCsv } from '../../src/physics/system/run.ts';
import { fitInputFingerprint, fitRadiation, fitRadiationAnew } from '../../src/physics/hydro/radiationFit.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { readReference } from '../helpers/reference.ts';
import { expectRel } from '../helpers/tolerance.ts';

const DEG = Math.PI / 180;

function headingIndex(db: HydroDatabase, betaDeg: number): number {
  const i = Array.from(db.headings).findIndex((b) => Math.abs(b - betaDeg * DEG) < 1e-9);
  if (i < 0) throw new Error(`no heading ${betaDeg}`);
  return i;
}

function excitation(db: HydroDatabase, iw: number, ih: number, dof: number): { re: number; im: number } {
  const k = (iw * db.headings.length + ih) * 6 + dof;
  return { re: db.excitationRe[k], im: db.excitationIm[k] };
}

function omegaIndex(db: HydroDatabase, w: number): number {
  const i = Array.from(db.omega).findIndex((x) => Math.abs(x - w) < 1e-9);
  if (i < 0) throw new Error(`no omega ${w}`);
  return i;
}

describe('built-in barge BEM database', () => {
  const db = builtinBargeDatabase(3.0);

  it('covers 0.05-4 rad/s, A_inf from the solver, the full circle every 15 deg', () => {
    expect(db.omega[0]).toBeCloseTo(0.05, 12);
    expect(db.omega[db.omega.length - 1]).toBeCloseTo(4, 12);
    expect(db.addedMassInfiniteSource).toBe('file');
    expect(db.headings.length).toBe(24);
    db.headings.forEach((b, i) => expect(Math.abs(b - i * 15 * DEG)).toBeLessThan(1e-9));
    expect(db.referencePoint_m).toEqual([0, 0, 0]);
    expect(db.hydrostaticStiffness).toBeNull();
    expect(db.draft_m).toBe(3.0);
  });

  it('has positive diagonal added mass (incl. A_inf) and non-negative diagonal damping up to 3 rad/s', () => {
    for (let k = 0; k < db.omega.length; k++) {
      for (let d = 0; d < 6; d++) {
        expect(db.addedMass[k][d * 7], `A${d + 1}${d + 1}(${db.omega[k]})`).toBeGreaterThan(0);
        if (db.omega[k] <= 3) {
          expect(db.radiationDamping[k][d * 7], `B${d + 1}${d + 1}(${db.omega[k]})`).toBeGreaterThanOrEqual(-1e-6 * Math.abs(db.addedMass[k][d * 7]));
        }
      }
    }
    for (let d = 0; d < 6; d++) expect(db.addedMassInfinite[d * 7]).toBeGreaterThan(0);
  });

  it('sway-roll coupling has the NED sign (A24 = A42 < 0 about the waterline)', () => {
    // A starboard sway acceleration a meets the reaction F_y = -A22 a (to port) acting at depth
    // z > 0 below CO: K = -z F_y = z A22 a > 0 (starboard down), and K = -A42 a, so A42 < 0.
    const k = omegaIndex(db, 0.5);
    expect(db.addedMass[k][1 * 6 + 3]).toBeLessThan(0);
    expect(db.addedMass[k][3 * 6 + 1]).toBeLessThan(0);
  });

  it('gives no sway, roll or yaw excitation in head and following seas (symmetric box)', () => {
    for (const beta of [0, 180]) {
      const ih = headingIndex(db, beta);
      for (let iw = 0; iw < db.omega.length; iw++) {
        const heave = Math.hypot(excitation(db, iw, ih, 2).re, excitation(db, iw, ih, 2).im);
        for (const d of [1, 3, 5]) {
          const x = excitation(db, iw, ih, d);
          expect(Math.hypot(x.re, x.im), `dof ${d} at beta ${beta}, omega ${db.omega[iw]}`).toBeLessThan(1e-6 * heave);
        }
      }
    }
  });

  it('mirrored headings mirror the excitation: X(360 - beta) = P X(beta)', () => {
    for (const beta of [15, 45, 90, 120, 165]) {
      const a = headingIndex(db, beta), b = headingIndex(db, 360 - beta);
      for (const iw of [3, 20, 40, 79]) {
        for (let d = 0; d < 6; d++) {
          const xa = excitation(db, iw, a, d), xb = excitation(db, iw, b, d);
          expect(xb.re).toBe(PORT_STARBOARD_MIRROR_SIGN[d] * xa.re);
          expect(xb.im).toBe(PORT_STARBOARD_MIRROR_SIGN[d] * xa.im);
        }
      }
    }
  });

  it('beam-sea sway force at long waves has the phase of Seakeep\'s closed-form Froude-Krylov force', () => {
    const cf = new BoxBargeClosedForm({ L: 42, B: 8, T: 3 });
    const re = new Float64Array(6), im = new Float64Array(6);
    for (const beta of [90, 270]) {
      for (const w of [0.2, 0.3, 0.4]) {
        cf.excitation(w, (w * w) / 9.81, beta * DEG, 0, re, im);
        const x = excitation(db, omegaIndex(db, w), headingIndex(db, beta), 1);
        // Same sign of the dominant (imaginary, acceleration-like) part, phases within 10 deg.
        expect(Math.sign(x.im)).toBe(Math.sign(im[1]));
        const dphase = Math.atan2(x.im * re[1] - x.re * im[1], x.re * re[1] + x.im * im[1]);
        expect(Math.abs(dphase) / DEG, `beta ${beta}, omega ${w}`).toBeLessThan(10);
        // The heave force at long waves is the hydrostatic one: -rho g L B (z down, crest up).
        const z = excitation(db, omegaIndex(db, w), headingIndex(db, beta), 2);
        expect(z.re).toBeLessThan(0);
      }
    }
  });

  it('agrees with the independent 5724-panel Capytaine solve of tests/reference/barge_bem.json (T = 3 m)', () => {
    const ref = readReference<BemData>('barge_bem.json');
    // Stated tolerances: diagonal A within 8 %, diagonal B (where it is at least 5 % of its peak) and
    // excitation moduli within 15 %, phases within 10 deg, over 0.3-2.0 rad/s. The built-in mesh is
    // coarser (936 hull panels), which is what these tolerances allow for. Exception, stated in
    // docs/hydrodynamics.md: B44, the small and mesh-sensitive roll radiation damping, was measured
    // up to 43 % off; it is held to 50 % so that a worse mesh still fails.
    ref.omega.forEach((w, j) => {
      const k = omegaIndex(db, w);
      const A = bemMatrixNed(ref.bem.added_mass_6x6[j]);
      const B = bemMatrixNed(ref.bem.radiation_damping_6x6[j]);
      for (let d = 0; d < 6; d++) {
        expectRel(db.addedMass[k][d * 7], A[d * 7], 0.08, 0, `A${d + 1}${d + 1}(${w})`);
        const peak = Math.max(...ref.bem.radiation_damping_6x6.map((m) => Math.abs(m[d][d])));
        if (Math.abs(B[d * 7]) > 0.05 * peak) expectRel(db.radiationDamping[k][d * 7], B[d * 7], d === 3 ? 0.5 : 0.15, 0, `B${d + 1}${d + 1}(${w})`);
      }
      for (const beta of [90, 180]) {
        const F = bemExcitationNed(ref, beta, j)!;
        const ih = headingIndex(db, beta);
        const big = Math.max(...[0, 1, 2].map((d) => Math.hypot(F.re[d], F.im[d])));
        for (let d = 0; d < 6; d++) {
          const ampRef = Math.hypot(F.re[d], F.im[d]);
          const scale = d < 3 ? big : Math.max(...[3, 4, 5].map((e) => Math.hypot(F.re[e], F.im[e])));
          if (ampRef < 0.1 * scale) continue;
          const x = excitation(db, k, ih, d);
          expectRel(Math.hypot(x.re, x.im), ampRef, 0.15, 0, `|X${d + 1}| beta ${beta} omega ${w}`);
          const dphase = Math.atan2(x.im * F.re[d] - x.re * F.im[d], x.re * F.re[d] + x.im * F.im[d]);
          expect(Math.abs(dphase) / DEG, `phase X${d + 1} beta ${beta} omega ${w}`).toBeLessThan(10);
        }
      }
    });
  });

  it('returns the computed data unchanged at a computed draft and interpolates linearly between', () => {
    const a = builtinBargeDatabase(2.5), b = builtinBargeDatabase(3.0), mid = builtinBargeDatabase(2.75);
    expect(BUILTIN_DRAFTS_M).toEqual([1.5, 2.0, 2.5, 3.0, 3.5]);
    for (const k of [0, 10, 40, 79]) {
      for (let p = 0; p < 36; p++) {
        const expected = 0.5 * (a.addedMass[k][p] + b.addedMass[k][p]);
        expect(Math.abs(mid.addedMass[k][p] - expected)).toBeLessThanOrEqual(1e-12 * Math.abs(a.addedMass[k][p * 0 + 14]));
      }
    }
    const top = builtinBargeDatabase(3.5);
    expect(top.draft_m).toBe(3.5);
    expect(top.addedMass[20][14]).toBeGreaterThan(b.addedMass[20][14] * 0.5);
  });

  it('is made once per draft and fitted once: the same objects again, a fresh fit equal to the cached one, repeated runs byte-identical', () => {
    const a = builtinBargeDatabase(2.9), b = builtinBargeDatabase(2.9);
    expect(b).toBe(a);
    expect(builtinBargeDatabase(2.95)).not.toBe(a);
    const fit = fitRadiation(a);
    expect(fitRadiation(a)).toBe(fit);
    // Another plan (none: the free order search) is a fit of its own, not the cached one.
    expect(fitRadiation(a, null)).not.toBe(fit);
    // A database made afresh (a copy: fitRadiation's cache is per object) fits to the same poles and residues.
    expect(fitRadiation({ ...a })).toEqual(fit);
    // Three runs of one scenario, each building its model from the cached database and fit.
    const scenario = { ...presetScenario('wave-mooring'), vessel: { fullness: 0.45 } };
    const csv = () => {
      const p = prepareScenario(scenario);
      if (!p.ok) throw new Error(JSON.stringify(p.issues));
      let text = '';
      runCsv(p.value, 'test', (c) => { text += c; }, { duration: 30 });
      return text;
    };
    const first = csv();
    expect(first.length).toBeGreaterThan(10000);
    expect(csv()).toBe(first);
    expect(csv()).toBe(first);
  });

  it('the stored fit of the default draft is the one a fresh fit gives, bit for bit, and is used (else: npx tsx scripts/bem/fit-default.ts)', () => {
    const db = builtinBargeDatabase(DEFAULT_FIT_DRAFT_M);
    expect(storedFitApplies(db), 'builtin/barge_fit_default.json was made from other data or another plan').toBe(true);
    // toEqual compares numbers with Object.is: the same doubles, -0 included.
    expect(fitRadiation(db)).toEqual(fitRadiationAnew(db, db.radiationFitPlan ?? null));
    // Any other draft (or changed data) is fitted at first use.
    expect(storedFitApplies(builtinBargeDatabase(2.5))).toBe(false);
    const other = { ...db, radiationDamping: db.radiationDamping.map((b, k) => (k === 7 ? b.map((x, p) => (p === 14 ? x * (1 + 1e-15) : x)) : b)) };
    expect(fitInputFingerprint(other)).not.toBe(fitInputFingerprint(db));
    expect(storedFitApplies(other)).toBe(false);
  });

  it('refuses drafts outside 1.5-3.5 m with a message naming the draft and the range', () => {
    for (const t of [1.49, 3.51, Number.NaN, -1]) {
      expect(() => builtinBargeDatabase(t)).toThrow(/draft .* outside the computed range 1\.5-3\.5 m/);
    }
  });

  it('is the default (hydrodynamics.model = "bem"): the default scenario and the presets run it, closed-form on request', () => {
    const calm = prepareScenario({}), sea = prepareScenario(presetScenario('jonswap'));
    if (!calm.ok || !sea.ok) throw new Error('invalid');
    expect(calm.value.built.simulation.model.radiation).not.toBeNull();
    expect(modelDatabase(sea.value.built.simulation.model)?.name).toBe('built-in barge, T = 3 m');
    const cf = prepareScenario({ ...presetScenario('jonswap'), hydrodynamics: { model: 'closed-form' } });
    if (!cf.ok) throw new Error('invalid');
    expect(cf.value.built.simulation.model.radiation).toBeNull();
    expect(modelDatabase(cf.value.built.simulation.model)).toBeNull();
  });

  it('the derived values (CSV "# derived:") name the added masses for what they are: A(infinity) with bem, the constant ones with closed-form', () => {
    const bem = prepareScenario({}), cf = prepareScenario({ hydrodynamics: { model: 'closed-form' } });
    if (!bem.ok || !cf.ok) throw new Error('invalid');
    const Ainf = builtinBargeDatabase(3).addedMassInfinite;
    expect(bem.value.built.derived).toMatchObject({ A33_inf_kg: Ainf[14], A44_inf_kg_m2: Ainf[21], A55_inf_kg_m2: Ainf[28] });
    expect(Object.keys(bem.value.built.derived)).not.toContain('A44_kg_m2');
    expect(Object.keys(cf.value.built.derived)).toEqual(expect.arrayContaining(['A33_kg', 'A44_kg_m2', 'A55_kg_m2']));
    expect(Object.keys(cf.value.built.derived)).not.toContain('A44_inf_kg_m2');
  });
});
