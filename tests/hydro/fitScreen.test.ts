/**
 * What the radiation fit leaves out (radiationFit.ts screenRadiationData, docs/hydrodynamics.md
 * §4.3): non-passive damping (a BEM panel artefact) and the data above a stated mesh limit, with
 * the warning hydro.radiation_data_left_out; and the damping-ratio floor of the fitted poles, which keeps
 * a spike the screen cannot see (a positive one) from becoming a nearly undamped pole.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { readHydroDatabase } from '../../src/physics/hydro/readers/index.ts';
import { quietJsfiveWarnings } from '../helpers/quietJsfive.ts';
import {
  MIN_FIT_FREQUENCIES, MIN_POLE_DAMPING_RATIO, MIN_POLE_DAMPING_RATIO_BEYOND_DATA, R2_TARGET,
  fitRadiation, fittedAB, screenRadiationData, type RadiationFit,
} from '../../src/physics/hydro/radiationFit.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { BUILTIN_DRAFT_MAX_M, BUILTIN_DRAFT_MIN_M, builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';
import { dopri5StableStep } from '../../src/physics/integrator/dopri5.ts';
import { STABILITY_SAFETY } from '../../src/physics/system/simulation.ts';
import { analyticK, linspace, syntheticDatabase, SYNTHETIC_AINF } from './synthetic.ts';

const HEAVE = 2;
quietJsfiveWarnings();

/**
 * The synthetic database with an artefact in heave planted on grid frequency k: a nearly undamped
 * resonance c s/(s^2 + 2 zeta w_a s + w_a^2) (zeta 0.002), as an irregular frequency gives, that
 * makes B33(w_a) `peakFraction` of the heave damping's peak (negative: non-passive).
 */
function withSpike(k: number, peakFraction: number, base: HydroDatabase = syntheticDatabase()): HydroDatabase {
  const wa = base.omega[k], zeta = 0.002;
  let peak = 0;
  for (const B of base.radiationDamping) peak = Math.max(peak, B[HEAVE * 7]);
  // The term's B at w_a is c / (2 zeta w_a): B33(w_a) becomes peakFraction of the peak.
  const c = (peakFraction * peak - base.radiationDamping[k][HEAVE * 7]) * 2 * zeta * wa;
  const addedMass = base.addedMass.map((A) => A.slice());
  const radiationDamping = base.radiationDamping.map((B) => B.slice());
  base.omega.forEach((w, m) => {
    const dr = wa * wa - w * w, di = 2 * zeta * wa * w, d = dr * dr + di * di;
    radiationDamping[m][HEAVE * 7] += (c * w * di) / d;
    addedMass[m][HEAVE * 7] += (c * dr) / d;
  });
  return { ...base, addedMass, radiationDamping };
}

function dampingRatios(fit: RadiationFit): { zeta: number; mag: number; pair: string }[] {
  const out: { zeta: number; mag: number; pair: string }[] = [];
  for (const p of fit.pairs) for (const c of p.complexPoles) {
    const mag = Math.sqrt(c.re * c.re + c.im * c.im);
    out.push({ zeta: -c.re / mag, mag, pair: `(${p.i + 1},${p.j + 1})` });
  }
  return out;
}

/** The floor every complex pole must meet: beyond the highest frequency used, 1/sqrt(2). */
function expectFloors(fit: RadiationFit, db: HydroDatabase): void {
  let top = 0;
  db.omega.forEach((w, k) => { if (fit.frequencyUsed[k]) top = w; });
  for (const r of dampingRatios(fit)) {
    const floor = r.mag > top ? MIN_POLE_DAMPING_RATIO_BEYOND_DATA : MIN_POLE_DAMPING_RATIO;
    expect(r.zeta, `${r.pair} pole |p| ${r.mag}`).toBeGreaterThanOrEqual(floor * (1 - 1e-12));
  }
}

describe('the fit leaves out non-passive damping', () => {
  it('passive data (the synthetic database, the kernels of which are passive): nothing left out, no warning', () => {
    const db = syntheticDatabase();
    const s = screenRadiationData(db);
    expect(s.warnings).toEqual([]);
    expect([...s.used].every((u) => u === 1)).toBe(true);
  });

  it('a negative heave-damping spike in the short-wave tail: that frequency and those above it are left out, named in the warning; no nearly undamped pole; the fit stays on the clean kernel', () => {
    const clean = syntheticDatabase();
    const k = clean.omega.findIndex((w) => Math.abs(w - 5) < 1e-9);
    const db = withSpike(k, -0.3, clean);
    expect(db.radiationDamping[k][HEAVE * 7]).toBeLessThan(0);
    const fit = fitRadiation(db);
    const w = fit.warnings.filter((x) => x.code === 'hydro.radiation_data_left_out');
    expect(w).toHaveLength(1);
    expect(w[0].message).toMatch(/from 5\.00 rad\/s up/);
    expect(w[0].message).toMatch(/B33 = -\d+\.\d % of its peak/);
    db.omega.forEach((x, m) => expect(fit.frequencyUsed[m], `${x} rad/s`).toBe(m < k ? 1 : 0));
    expectFloors(fit, db);
    // Below the spike the heave fit follows the clean kernel (3 % of its peak), R^2 over the data used.
    const heave = fit.pairs.find((p) => p.i === HEAVE && p.j === HEAVE)!;
    expect(Math.min(heave.r2A, heave.r2B)).toBeGreaterThanOrEqual(R2_TARGET);
    let peak = 0;
    for (let m = 0; m < k; m++) peak = Math.max(peak, analyticK(HEAVE, HEAVE, clean.omega[m])[0]);
    for (let m = 0; m < k - 5; m++) {
      const om = clean.omega[m];
      expect(Math.abs(fittedAB(heave, SYNTHETIC_AINF[HEAVE * 7], om).B - analyticK(HEAVE, HEAVE, om)[0]), `B33 at ${om}`).toBeLessThanOrEqual(0.03 * peak);
    }
  });

  it('a non-passive frequency below the damping peaks is left out alone', () => {
    const clean = syntheticDatabase();
    const k = clean.omega.findIndex((w) => Math.abs(w - 0.5) < 1e-9);
    const db = withSpike(k, -0.2, clean);
    const fit = fitRadiation(db);
    const w = fit.warnings.find((x) => x.code === 'hydro.radiation_data_left_out');
    expect(w?.message).toMatch(/1 of 160 frequencies/);
    expect(w?.message).toMatch(/0\.50 rad\/s, where the damping is non-passive/);
    db.omega.forEach((x, m) => expect(fit.frequencyUsed[m], `${x} rad/s`).toBe(m === k ? 0 : 1));
    expectFloors(fit, db);
  });

  it('a coupling that makes B indefinite though every diagonal is positive is non-passive too', () => {
    const clean = syntheticDatabase();
    const k = clean.omega.findIndex((w) => Math.abs(w - 6) < 1e-9);
    const radiationDamping = clean.radiationDamping.map((B) => B.slice());
    // B24 = B42 = 1.5 sqrt(B22 B44) at one frequency: the 2 x 2 block has a negative eigenvalue.
    const B = radiationDamping[k], c = 1.5 * Math.sqrt(B[1 * 7] * B[3 * 7]);
    B[1 * 6 + 3] = c; B[3 * 6 + 1] = c;
    const s = screenRadiationData({ ...clean, radiationDamping });
    expect(s.used[k]).toBe(0);
    expect(s.warnings[0].message).toMatch(/an eigenvalue of the damping matrix -\d+\.\d % of the peak damping/);
  });

  it('a positive spike (passive, so kept) does not become a nearly undamped pole: the floor', () => {
    const clean = syntheticDatabase();
    const k = clean.omega.findIndex((w) => Math.abs(w - 5) < 1e-9);
    const db = withSpike(k, 0.3, clean);
    const fit = fitRadiation(db);
    expect(fit.warnings.some((x) => x.code === 'hydro.radiation_data_left_out')).toBe(false);
    expect(dampingRatios(fit).length).toBeGreaterThan(0);
    expectFloors(fit, db);
  });

  it('a stated mesh limit: the frequencies above it are left out, and the warning says why', () => {
    const db = { ...syntheticDatabase(), meshOmegaMax_rad_s: 4.025 };
    const fit = fitRadiation(db);
    const w = fit.warnings.find((x) => x.code === 'hydro.radiation_data_left_out');
    expect(w?.message).toMatch(/above 4\.03 rad\/s \(80 frequencies\), the highest frequency its panel mesh resolves/);
    db.omega.forEach((x, m) => expect(fit.frequencyUsed[m], `${x} rad/s`).toBe(x <= 4.025 ? 1 : 0));
    for (const p of fit.pairs) expect(Math.min(p.r2A, p.r2B), `(${p.i + 1},${p.j + 1})`).toBeGreaterThanOrEqual(R2_TARGET);
    expectFloors(fit, db);
  });

  it(`leaves nothing out when fewer than ${MIN_FIT_FREQUENCIES} frequencies would stay, and says so`, () => {
    const short = syntheticDatabase({ omega: linspace(2.6, 3.6, 12) });
    const db = withSpike(3, -0.5, short);
    const s = screenRadiationData(db);
    expect([...s.used].every((u) => u === 1)).toBe(true);
    expect(s.warnings[0].message).toMatch(/would keep only 3 of 12 frequencies .* the fit uses every frequency/);
  });
});

describe('an imported file', () => {
  it('the Capytaine test file (40 frequencies, 0.1-4 rad/s): its short-wave end is left out with a warning, and its poles meet the floor', async () => {
    const name = 'barge_T3.nc';
    const db = await readHydroDatabase([{ name, bytes: new Uint8Array(readFileSync(fileURLToPath(new URL(`../reference/bem/${name}`, import.meta.url)))) }]);
    const fit = fitRadiation(db);
    const w = fit.warnings.find((x) => x.code === 'hydro.radiation_data_left_out');
    expect(w?.message).toMatch(/^barge_T3\.nc: .* from \d\.\d\d rad\/s up .* where the damping is first non-passive \(B\d\d = -/);
    expect(fit.notes).toEqual([]);
    const top = db.omega.findIndex((_, k) => !fit.frequencyUsed[k]);
    expect(top).toBeGreaterThan(0);
    db.omega.forEach((x, k) => expect(fit.frequencyUsed[k], `${x} rad/s`).toBe(k < top ? 1 : 0));
    expectFloors(fit, db);
  });
});

describe('the built-in barge fit', () => {
  const drafts: number[] = [];
  for (let d = BUILTIN_DRAFT_MIN_M; d <= BUILTIN_DRAFT_MAX_M + 1e-9; d += 0.125) drafts.push(Math.round(d * 1000) / 1000);

  it('leaves out the short-wave end, with a note: above the mesh limit (Capytaine\'s wavelength >= 8 panel radii: 3.30 rad/s for 1 m panels), and from 3.25 rad/s at 3 m, where B33 is first negative', () => {
    const db = builtinBargeDatabase(3);
    expect(db.meshOmegaMax_rad_s).toBeCloseTo(Math.sqrt(2 * Math.PI * db.g / (8 * Math.SQRT1_2)), 12);
    const fit = fitRadiation(db);
    // Documented artefacts (docs/hydrodynamics.md §3): a note for hydro-info, not a warning on every run.
    expect(fit.warnings.some((x) => x.code === 'hydro.radiation_data_left_out')).toBe(false);
    const w = fit.notes.find((x) => x.code === 'hydro.radiation_data_left_out');
    expect(w?.message).toMatch(/above 3\.30 rad\/s/);
    expect(w?.message).toMatch(/from 3\.25 rad\/s up .*B33 = -/);
  });

  it(`every draft 1.5-3.5 m (0.125 m grid): every pole meets the damping-ratio floor, and the largest step the memory allows (${STABILITY_SAFETY} of DOPRI5's stability limit) is at least 0.9 s (the goal: the default solver.max_step_s, 1 s, binds rather than the memory)`, () => {
    for (const d of drafts) {
      const db = builtinBargeDatabase(d);
      const fit = fitRadiation(db);
      expectFloors(fit, db);
      let h = Infinity;
      for (const p of fit.pairs) {
        for (const r of p.realPoles) h = Math.min(h, dopri5StableStep(r, 0));
        for (const c of p.complexPoles) h = Math.min(h, dopri5StableStep(c.re, c.im));
      }
      // Before the screen and the floor: 0.305-0.358 s (poles of damping ratio 0.001 at 3.2-4.0 rad/s).
      expect(STABILITY_SAFETY * h, `T ${d} m`).toBeGreaterThanOrEqual(0.9);
    }
  });
});
