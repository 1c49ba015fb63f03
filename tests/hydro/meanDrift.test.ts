/**
 * The wave drift model (issue 25 item 2, docs/hydrodynamics.md §4.8): the built-in barge's
 * far-field mean drift form (scripts/bem/drift.py builtin) evaluated with the run's own RAOs,
 * against Capytaine's own far-field mean drift with Capytaine's own RAO for the same loading
 * (tests/reference/bem/barge_drift_T3.json, scripts/bem/drift.py reference); its long- and
 * short-wave limits; that it follows the scenario's loading; and a moored barge's mean offset in
 * beam seas against a static solve with the mean drift force.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { FramedWaveLayer } from '../../src/physics/waves/framedLayer.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { builtinBargeDatabase } from '../../src/physics/hydro/builtin.ts';
import { matrixToNed } from '../../src/physics/hydro/convention.ts';
import { readHydroDatabaseWith } from '../../src/physics/hydro/readers/index.ts';
import { readNetcdf4 } from '../../src/physics/hydro/readers/hdf5.ts';
import { readNetcdf3 } from '../../src/physics/hydro/readers/netcdf3.ts';

type Scenario = Record<string, unknown>;
const REF = JSON.parse(readFileSync(new URL('../reference/bem/barge_drift_T3.json', import.meta.url), 'utf8')) as {
  omega: number[]; headings_deg: number[]; loading: { kg_above_keel_m: number; radii_of_gyration_m: number[]; mass_kg: number; inertia_matrix: number[]; hydrostatic_stiffness: number[] };
  drift_surge_N_per_m2: number[][]; drift_sway_N_per_m2: number[][]; drift_yaw_N_m_per_m2: number[][];
};
const RHO = 1025, G = 9.81, L = 42, B = 8;
/** A small amplitude (the scenario refuses breaking waves); the drift is per m^2 of it. */
const AMP = 0.01;

/** The reference's loading in scenario terms: draft 3 m (the default lightship and cargo), KG and radii, no damping beyond radiation. */
function referenceLoading(): Scenario {
  const [r44, r55, r66] = REF.loading.radii_of_gyration_m;
  return {
    vessel: { kg_m: REF.loading.kg_above_keel_m, r44_m: r44, r55_m: r55, r66_m: r66, free_surface: false },
    damping: { cd_linear_m_s: 0, b44_N_m_s: 0, b55_N_m_s: 0, b66_N_m_s: 0, roll_damping_ratio: 0 },
    restoring: { model: 'linear-consistent' },
  };
}

/** The mean drift (per m^2 of amplitude, seakeeping frame: surge, sway, yaw) of a regular sea of frequency omega travelling towards relative heading betaDeg (Seakeep's). */
function seakeepDrift(omega: number, betaDeg: number, extra: Scenario = {}, hydro: HydroDatabase | null = null): Float64Array {
  const s: Scenario = {
    ...referenceLoading(), ...extra,
    sea: { type: 'regular', direction_deg: betaDeg, ramp_s: 0, regular: { amplitude_m: AMP, period_s: 2 * Math.PI / omega } },
    environment: { water_depth_m: 1e4 },
  };
  const p = prepareScenario(s, { hydro });
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const wave = p.value.built.simulation.model.forceModels.find((f): f is FramedWaveLayer => f instanceof FramedWaveLayer);
  if (!wave) throw new Error('no wave model');
  const out = new Float64Array(3);
  wave.meanDriftAt(0, out);
  for (let d = 0; d < 3; d++) out[d] /= AMP * AMP;
  return out;
}

/**
 * The reference body as an imported file gives it: the Capytaine test file of the same mesh and
 * solve (tests/reference/bem/barge_T3.nc: the raw A, B and excitation, the surge-pitch pair as the
 * solver gave it, which the built-in database replaces by its reciprocal), the built-in drift form
 * at 3 m, and the reference's (Capytaine's) inertia matrix and hydrostatic stiffness, so that the
 * run's linear system is Capytaine's (the box's own C44 is 2.2 % above Capytaine's mesh integral
 * here, which near the roll resonance moves the drift by more than that).
 */
function referenceBody(): HydroDatabase {
  const warn = console.warn;
  console.warn = (...a: unknown[]) => { if (!/^Attribute .* type not implemented/.test(String(a[0]))) warn(...a); };
  const nc = readHydroDatabaseWith({ readNetcdf4, readNetcdf3 }, [{ name: 'barge_T3.nc', bytes: new Uint8Array(readFileSync(new URL('../reference/bem/barge_T3.nc', import.meta.url))) }]);
  console.warn = warn;
  return {
    ...nc, name: 'barge_T3.nc with the built-in drift form and the reference body',
    meanDrift: builtinBargeDatabase(3).meanDrift,
    inertiaMatrix: matrixToNed(Float64Array.from(REF.loading.inertia_matrix)),
    hydrostaticStiffness: matrixToNed(Float64Array.from(REF.loading.hydrostatic_stiffness)),
  };
}

describe('mean drift of the built-in barge against Capytaine\'s far-field values (T = 3 m)', () => {
  const body = referenceBody();
  it('the loading matches the reference body (mass within 1e-6)', () => {
    const p = prepareScenario(referenceLoading());
    if (!p.ok) throw new Error('scenario');
    expect(Math.abs(p.value.built.particulars.draft - 3)).toBeLessThan(1e-9);
    expect(Math.abs(p.value.built.particulars.mass / REF.loading.mass_kg - 1)).toBeLessThan(1e-6);
  });

  // Capytaine's axes: y to port, z up; its heading towards port is Seakeep's 360 - beta.
  const scale = [0, 1, 2].map((d) => Math.max(...[REF.drift_surge_N_per_m2, REF.drift_sway_N_per_m2, REF.drift_yaw_N_m_per_m2][d].flat().map(Math.abs)));
  const headings = [0, 45, 90, 135, 180];
  for (const hc of headings) {
    it(`wave direction ${hc} deg (Capytaine): surge, sway force and yaw moment within 2 % over 0.3-3.2 rad/s`, () => {
      const h = REF.headings_deg.indexOf(hc);
      let worst = 0;
      REF.omega.forEach((w, k) => {
        if (w < 2 * Math.PI / 30) return; // the scenario's longest wave period is 30 s
        const ref = [REF.drift_surge_N_per_m2[k][h], -REF.drift_sway_N_per_m2[k][h], -REF.drift_yaw_N_m_per_m2[k][h]];
        const ours = seakeepDrift(w, (360 - hc) % 360, {}, body);
        for (let d = 0; d < 3; d++) {
          // 2 % of the value, or of 5 % of the DOF's largest drift where it passes near zero.
          const err = Math.abs(ours[d] - ref[d]) / Math.max(Math.abs(ref[d]), 0.05 * scale[d]);
          worst = Math.max(worst, err);
          expect(err, `omega ${w}, dof ${d}: ${ours[d]} vs ${ref[d]}`).toBeLessThan(0.02);
        }
      });
      expect(worst).toBeGreaterThanOrEqual(0);
    }, 60_000);
  }
});

describe('long- and short-wave limits', () => {
  it('long waves (30 s, 1405 m): the drift vanishes (below 1e-3 of rho g L / 2), the free barge follows the waves', () => {
    for (const beta of [90, 180, 135]) {
      const f = seakeepDrift(2 * Math.PI / 30, beta);
      expect(Math.abs(f[0]) + Math.abs(f[1]), `beta ${beta}`).toBeLessThan(1e-3 * 0.5 * RHO * G * L);
    }
  });

  it('short waves: full reflection from the side the waves meet, rho g L / 2 in beam seas and rho g B / 2 in head seas (within 10 % at 3 rad/s, 6.8 m)', () => {
    const beam = seakeepDrift(3.0, 90), head = seakeepDrift(3.0, 180);
    expect(beam[1] / (0.5 * RHO * G * L)).toBeGreaterThan(0.9);
    expect(beam[1] / (0.5 * RHO * G * L)).toBeLessThan(1.1);
    // Head seas: the force is towards the waves' direction of travel (astern, -x).
    expect(-head[0] / (0.5 * RHO * G * B)).toBeGreaterThan(0.9);
    expect(-head[0] / (0.5 * RHO * G * B)).toBeLessThan(1.1);
  });

  it('it pushes down-wave: positive along the direction of travel in beam, head and oblique seas', () => {
    for (const [beta, w] of [[90, 1.4], [180, 1.4], [135, 1.4], [225, 1.6]] as const) {
      const f = seakeepDrift(w, beta);
      const b = beta * Math.PI / 180;
      expect(f[0] * Math.cos(b) + f[1] * Math.sin(b), `beta ${beta}`).toBeGreaterThan(0);
    }
  });
});

describe('the drift follows the scenario\'s loading and damping (not frozen at the database\'s)', () => {
  it('more roll damping or another KG changes the beam-sea drift near the roll resonance', () => {
    const base = seakeepDrift(1.0, 90);
    const damped = seakeepDrift(1.0, 90, { damping: { cd_linear_m_s: 0, b44_N_m_s: 0, b55_N_m_s: 0, b66_N_m_s: 0, roll_damping_ratio: 0.2 } });
    const kg = seakeepDrift(1.0, 90, { vessel: { kg_m: 2.6, r44_m: 3.2, r55_m: 10.5, r66_m: 10.5, free_surface: false } });
    expect(Math.abs(damped[1] - base[1])).toBeGreaterThan(0.05 * Math.abs(base[1]) + 10);
    expect(Math.abs(kg[1] - base[1])).toBeGreaterThan(0.05 * Math.abs(base[1]) + 10);
  });
});

describe('a moored barge\'s mean offset in beam seas', () => {
  it('the wave-mooring preset in a regular beam sea (T 4.5 s, a 0.5 m, drift "mean"): its mean sway over 1200-2400 s equals a static solve with the mean drift force as a steady load (within 1 %)', () => {
    const s = presetScenario('wave-mooring') as Scenario & { simulation?: object };
    const p = prepareScenario({
      ...s, hydrodynamics: { drift: 'mean' },
      sea: { type: 'regular', direction_deg: 90, ramp_s: 30, regular: { amplitude_m: 0.5, period_s: 4.5, phase_deg: 0 } },
      simulation: { duration_s: 2400, output_interval_s: 0.5, start_from_equilibrium: true },
    });
    if (!p.ok) throw new Error(JSON.stringify(p.issues));
    const sim = p.value.built.simulation;
    const wave = sim.model.forceModels.find((f): f is FramedWaveLayer => f instanceof FramedWaveLayer)!;
    const F = new Float64Array(3);
    wave.meanDriftAt(0, F);
    expect(F[1], 'a beam-sea drift of tens of kN').toBeGreaterThan(1e4);
    const yi = sim.channels.indexOf('y_m');
    let sum = 0, n = 0;
    sim.advance(2400, (r: Float64Array) => { if (r[0] >= 1200) { sum += r[yi]; n++; } });
    const q = prepareScenario({ ...s, environment: { steady_force_x_N: F[0], steady_force_y_N: F[1], steady_yaw_moment_N_m: F[2] }, simulation: { start_from_equilibrium: true } });
    if (!q.ok) throw new Error(JSON.stringify(q.issues));
    const offset = q.value.built.equilibrium![1];
    expect(offset).toBeGreaterThan(1);
    expect(Math.abs(sum / n / offset - 1)).toBeLessThan(0.01);
  }, 60_000);
});
