/**
 * Consistent first-order physics (issue 25 item 1, docs/hydrodynamics.md §4.6): excitation,
 * radiation, damping and restoring in one seakeeping frame that follows the slow motion (the pose
 * less the wave-frequency motion the run's own RAOs predict), so that with the drift model off the
 * mean horizontal force and yaw moment they leave on a body in a steady regular sea are below 1 %
 * of the physical mean drift of the same sea (the drift model on): a lightly, linearly moored
 * barge (tests/helpers/softMooring.ts) in beam, head and oblique seas at two amplitudes, the
 * built-in database and an imported copy of it. And the findings of the issue as tests that fail
 * on the code before it: the free barge's drift speeds and yaw in beam, head and oblique seas,
 * an imported file's drift, and `rao --hydro` near the roll resonance.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { readHydroDatabaseWith } from '../../src/physics/hydro/readers/index.ts';
import { readNetcdf4 } from '../../src/physics/hydro/readers/hdf5.ts';
import { readNetcdf3 } from '../../src/physics/hydro/readers/netcdf3.ts';
import { runRaoCase } from '../../src/physics/analysis/rao.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { meanLoadOnSoftMooring } from '../helpers/softMooring.ts';
import { importedBuiltinCopy } from '../helpers/importedCopy.ts';
import { quietJsfiveWarnings } from '../helpers/quietJsfive.ts';

quietJsfiveWarnings();

type Scenario = Record<string, unknown>;

function regular(direction: number, period: number, amplitude: number, drift: string, hydrodynamics: Scenario = {}): Scenario {
  const s = presetScenario('beam-sea') as Scenario;
  return { ...s, sea: { type: 'regular', direction_deg: direction, ramp_s: 30, regular: { amplitude_m: amplitude, period_s: period } }, hydrodynamics: { ...hydrodynamics, drift } };
}

describe('with the drift model off, the mean load of a steady regular sea is below 1 % of the physical drift', () => {
  // T = 4.5 s (1.4 rad/s, 32 m waves): a sea with a clear drift in every direction. The yaw spring
  // has a 100 s period (the others 200 s): softer, the drift's own yaw moment turns the barge 10 deg
  // at 0.5 m (weathervaning), and the runs with and without it would compare different headings.
  const cases: { name: string; dir: number; dofs: ('fx' | 'fy' | 'mz')[] }[] = [
    { name: 'beam', dir: 90, dofs: ['fy'] }, { name: 'head', dir: 180, dofs: ['fx'] }, { name: 'oblique 135 deg', dir: 135, dofs: ['fx', 'fy', 'mz'] },
  ];
  const opts = { yawPeriodS: 100 };
  // The built-in database's runs by scenario: the closed form's reference runs (drift on, 0.5 m)
  // are the built-in database's own 0.5 m ones: run once, not twice (three 2400 s runs fewer).
  const builtinRuns = new Map<string, { fx: number; fy: number; mz: number }>();
  const builtinMeanLoad = (scenario: Scenario) => {
    const key = JSON.stringify(scenario);
    if (!builtinRuns.has(key)) builtinRuns.set(key, meanLoadOnSoftMooring(scenario, null, opts));
    return builtinRuns.get(key)!;
  };
  // The closed form has no drift data: its residual is measured against the built-in database's drift.
  const models: { label: string; hydro: () => HydroDatabase | null; extra: Scenario; reference?: Scenario; amplitudes: number[] }[] = [
    { label: 'built-in database', hydro: () => null, extra: {}, amplitudes: [0.25, 0.5] },
    { label: 'imported copy of it', hydro: () => importedBuiltinCopy(3), extra: {}, amplitudes: [0.5] },
    { label: 'built-in database, convolution', hydro: () => null, extra: { radiation: 'convolution' }, amplitudes: [0.5] },
    { label: 'closed form', hydro: () => null, extra: { model: 'closed-form' }, reference: {}, amplitudes: [0.5] },
  ];
  for (const m of models) {
    for (const c of cases) {
      for (const a of m.amplitudes) {
        it(`${m.label}, ${c.name} sea, amplitude ${a} m, softly moored`, () => {
          const onScenario = regular(c.dir, 4.5, a, 'mean', m.reference ?? m.extra), onHydro = m.reference ? null : m.hydro();
          const on = onHydro === null ? builtinMeanLoad(onScenario) : meanLoadOnSoftMooring(onScenario, onHydro, opts);
          const off = meanLoadOnSoftMooring(regular(c.dir, 4.5, a, 'off', m.extra), m.hydro(), opts);
          for (const d of c.dofs) {
            expect(Math.abs(on[d]), `${d}: the drift is there`).toBeGreaterThan(1e3 * a * a);
            expect(Math.abs(off[d] / on[d]), `${d}: ${off[d]} with the drift off against ${on[d]} on`).toBeLessThan(0.01);
          }
        }, 60_000);
      }
    }
  }
});

describe('at 6 s too, where the barge is nearly transparent and the physical drift small (1-16 kN)', () => {
  // 6 s (1.05 rad/s) is near the roll resonance and the drift is 1/5-1/50 of the 4.5 s one, so
  // the frame's prediction must match the time domain's wave-frequency motion to about 0.1 %:
  // the RAOs take the mooring's stiffness and damping (ForceModel.addLinearisation), the A_inf the
  // time domain integrates (its full matrix), the convolution's own kernel, and the slow heading.
  // Before: 0.7 % beam, 1.8 % sway and 2.4 % yaw at 135 deg, the convolution 2.7 % and 5.2 %. The
  // soft mooring keeps its 5 % damper (a lightly damped one: the RAOs know it). One reference per
  // sea: the built-in database's drift, the physical one the others are measured against.
  const cases: { name: string; dir: number; dofs: ('fx' | 'fy' | 'mz')[] }[] = [
    { name: 'beam', dir: 90, dofs: ['fy'] }, { name: 'head', dir: 180, dofs: ['fx'] }, { name: 'oblique 135 deg', dir: 135, dofs: ['fx', 'fy', 'mz'] },
  ];
  const opts = { yawPeriodS: 100 };
  // The convolution at the default step (h ~ 0.45 s at 6 s): its memory integral is fourth order
  // in omega h (a cubic through the samples, 3 Gauss points per step); the trapezoid it replaced,
  // second order, left -2.7 % of the oblique yaw drift here and needed steps of at most 0.1 s to
  // pass (docs/hydrodynamics.md 4.6).
  const models: { label: string; hydro: () => HydroDatabase | null; extra: Scenario }[] = [
    { label: 'built-in database', hydro: () => null, extra: {} },
    { label: 'imported copy of it', hydro: () => importedBuiltinCopy(3), extra: {} },
    { label: 'built-in database, convolution', hydro: () => null, extra: { radiation: 'convolution' } },
    { label: 'closed form', hydro: () => null, extra: { model: 'closed-form' } },
  ];
  for (const c of cases) {
    it(`${c.name} sea, amplitude 0.5 m, softly moored: every model below 1 %`, () => {
      const on = meanLoadOnSoftMooring(regular(c.dir, 6, 0.5, 'mean'), null, opts);
      for (const d of c.dofs) expect(Math.abs(on[d]), `${d}: the drift is there`).toBeGreaterThan(900);
      for (const m of models) {
        const off = meanLoadOnSoftMooring(regular(c.dir, 6, 0.5, 'off', m.extra), m.hydro(), opts);
        for (const d of c.dofs) {
          expect(Math.abs(off[d] / on[d]), `${m.label}, ${d}: ${off[d]} with the drift off against ${on[d]} on`).toBeLessThan(0.01);
        }
      }
    }, 120_000);
  }
});

/** Mean NED speed over [t - 100, t] and yaw change over [t/2, t] of a free run. */
function freeDrift(scenario: Scenario, hydro: HydroDatabase | null, t = 600): { vx: number; vy: number; yaw: number; yawRate: number } {
  const p = prepareScenario({ ...scenario, simulation: { duration_s: t, output_interval_s: 1 } }, { hydro });
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const sim = p.value.built.simulation;
  const xi = sim.channels.indexOf('x_m'), yi = sim.channels.indexOf('y_m'), pi = sim.channels.indexOf('yaw_deg');
  const at = new Map<number, Float64Array>();
  sim.advance(t, (r) => { if ([t - 100, t / 2, t].some((s) => Math.abs(r[0] - s) < 1e-6)) at.set(Math.round(r[0]), Float64Array.from(r)); });
  const a = at.get(t - 100)!, b = at.get(t)!, h = at.get(t / 2)!;
  return { vx: (b[xi] - a[xi]) / 100, vy: (b[yi] - a[yi]) / 100, yaw: b[pi], yawRate: (b[pi] - h[pi]) / (t / 2) };
}

describe('the free barge with the drift model off (the issue\'s findings)', () => {
  const off = { hydrodynamics: { drift: 'off' } };
  it('beam-sea: creeps at most 6 mm/s (it crept 12.5 mm/s up-wave before)', () => {
    const v = freeDrift({ ...presetScenario('beam-sea'), ...off }, null);
    expect(Math.abs(v.vy)).toBeLessThan(0.006);
  });
  it('head-sea: at most 1 mm/s (1.75 before)', () => {
    const v = freeDrift({ ...presetScenario('head-sea'), ...off }, null);
    expect(Math.abs(v.vx)).toBeLessThan(0.001);
  });
  it('an oblique sea (beam-sea from 135 deg) turns it less than 10 deg in 600 s (45 deg before, into head seas)', () => {
    const s = presetScenario('beam-sea') as Scenario;
    const v = freeDrift({ ...s, sea: { ...(s.sea as object), direction_deg: 135 }, ...off }, null);
    expect(Math.abs(v.yaw)).toBeLessThan(10);
  });
  it('the Capytaine test file in a beam sea: at most 6 mm/s (0.40 m/s before: its stiffness acted in body axes)', () => {
    const nc = readHydroDatabaseWith({ readNetcdf4, readNetcdf3 }, [{ name: 'barge_T3.nc', bytes: new Uint8Array(readFileSync(fileURLToPath(new URL('../reference/bem/barge_T3.nc', import.meta.url)))) }]);
    const s = presetScenario('beam-sea') as Scenario;
    const v = freeDrift({ ...s, sea: { ...(s.sea as object), direction_deg: 270 }, ...off }, nc);
    expect(Math.abs(v.vy)).toBeLessThan(0.006);
  });
});

describe('rao --hydro near the roll resonance (the issue: time-domain phases off by up to 156 deg)', () => {
  it('Capytaine test file, beam sea, 1.1 rad/s, amplitude 1 m: sway, heave and roll within 3 % and their relative phases within 3 deg of the frequency domain', () => {
    const nc = readHydroDatabaseWith({ readNetcdf4, readNetcdf3 }, [{ name: 'barge_T3.nc', bytes: new Uint8Array(readFileSync(fileURLToPath(new URL('../reference/bem/barge_T3.nc', import.meta.url)))) }]);
    const o = runRaoCase({ hydrodynamics: { drift: 'off' } }, 270, 1.1, { amplitude: 1, hydro: nc });
    if (!o.ok) throw new Error(JSON.stringify(o.issues));
    const td = o.value.timeDomain, fd = o.value.frequencyDomain;
    const phase = (v: { re: Float64Array; im: Float64Array }, d: number) => Math.atan2(v.im[d], v.re[d]);
    const wrap = (x: number) => ((x + 3 * Math.PI) % (2 * Math.PI)) - Math.PI;
    for (const d of [1, 2, 3]) {
      expect(Math.abs(Math.hypot(td.re[d], td.im[d]) / Math.hypot(fd.re[d], fd.im[d]) - 1), `dof ${d}`).toBeLessThan(0.03);
    }
    // Relative to heave: a common phase is the barge's slow position, not the response.
    for (const d of [1, 3]) {
      const rel = wrap((phase(td, d) - phase(td, 2)) - (phase(fd, d) - phase(fd, 2)));
      expect(Math.abs(rel) * 180 / Math.PI, `dof ${d}`).toBeLessThan(3);
    }
  }, 60_000);
});
