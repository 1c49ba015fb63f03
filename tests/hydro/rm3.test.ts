/**
 * Multi-body databases (issue 23 item 4): WEC-Sim's RM3 (tests/reference/wecsim/, Capytaine 2.3.1,
 * a float and a spar, 12 DOFs, 260 frequencies, head seas only) read as two bodies and their
 * coupling blocks; the bodies of a `bodies` scenario interacting through the water (the coupled
 * added mass at infinite frequency and the coupled radiation memory). The RAOs of both bodies in
 * the time domain against the coupled 12 x 12 frequency-domain problem at 0.3-1.2 rad/s: heave
 * within 0.5 % and 1 deg of the problem with the radiation the run integrates (the fits), within
 * 2 % of the problem with the file's own A and B (the issue's test); surge and pitch the same
 * (against the file from 0.5 rad/s, against the fits from 0.8). Without the coupling the spar's heave is 8-12 % off: the comparison sees it.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { readHydroDatabase, readHydroSetWith } from '../../src/physics/hydro/readers/index.ts';
import { readNetcdf4 } from '../../src/physics/hydro/readers/hdf5.ts';
import { readNetcdf3 } from '../../src/physics/hydro/readers/netcdf3.ts';
import { isMultiBody, type MultiBodyDatabase } from '../../src/physics/hydro/multiBody.ts';
import { coupledFrequencyRao, runSystemRao, type BodyRao } from '../../src/physics/analysis/multiBodyRao.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { quietJsfiveWarnings } from '../helpers/quietJsfive.ts';
import { rowsOf } from '../robustness/slicings.ts';

quietJsfiveWarnings();

const here = (path: string) => fileURLToPath(new URL(path, import.meta.url));
const bytes = new Uint8Array(readFileSync(here('../reference/wecsim/rm3_hydrodynamics.nc')));
let cached: MultiBodyDatabase | null = null;
function rm3(): MultiBodyDatabase {
  if (cached) return cached;
  const set = readHydroSetWith({ readNetcdf4, readNetcdf3 }, [{ name: 'rm3_hydrodynamics.nc', bytes }]);
  if (!isMultiBody(set)) throw new Error('RM3 did not read as a multi-body database');
  cached = set;
  return set;
}
const scenario = (): Record<string, unknown> => JSON.parse(readFileSync(here('../../examples/rm3/scenario.json'), 'utf8')) as Record<string, unknown>;
const dof = (r: BodyRao, d: number) => ({ amp: Math.hypot(r.re[d], r.im[d]), phase: Math.atan2(r.im[d], r.re[d]) });
const heave = (r: BodyRao) => dof(r, 2);
const DOF = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'];
const deg = (rad: number) => (rad * 180 / Math.PI).toFixed(2);
const dphiDeg = (a: number, b: number) => Math.abs((((a - b) * 180 / Math.PI) + 540) % 360 - 180);

describe("WEC-Sim's RM3 as two bodies", () => {
  it('reads as the float and the spar with their own blocks and both coupling blocks', () => {
    const set = rm3();
    expect(set.bodyNames).toEqual(['rm3_float', 'rm3_spar']);
    expect(set.bodies.map((b) => b.omega.length)).toEqual([260, 260]);
    expect(set.bodies[0].inertiaMatrix![0]).toBeCloseTo(725_833, -1);
    expect(set.bodies[1].inertiaMatrix![0]).toBeCloseTo(886_688, -1);
    expect(set.bodies[0].hydrostaticStiffness![14]).toBeCloseTo(2.801e6, -3);
    expect(set.coupling.map((c) => [c.row, c.col])).toEqual([[0, 1], [1, 0]]);
    // The heave-heave coupling at 0.8 rad/s (the file's, NED signs as a lone body's: heave twice flipped).
    const k = 39;
    expect(set.bodies[0].omega[k]).toBeCloseTo(0.8, 12);
    expect(set.coupling[0].addedMass[k][14]).toBeCloseTo(-1.1396e5, -2);
  });

  it('as one vessel it is refused, naming its bodies and saying how it is read', async () => {
    await expect(readHydroDatabase([{ name: 'rm3_hydrodynamics.nc', bytes }]))
      .rejects.toThrow(/is a multi-body data set: 2 bodies \(rm3_float, rm3_spar\).*read as several bodies by a scenario with `bodies`/);
  });

  it('heave (and surge, pitch) RAOs of both bodies, time domain vs the coupled frequency domain', () => {
    const set = rm3();
    const seen: string[] = [];
    for (const k of [14, 24, 39, 49, 59]) {
      const w = set.bodies[0].omega[k];
      const td = runSystemRao(scenario(), 0, w, { hydroSet: set, settle: 600 });
      if (!td.ok) throw new Error(JSON.stringify(td.issues));
      expect(td.value.failure).toBeNull();
      // Heave's change between the window's halves: 3e-4 to 3e-3, 5.8e-3 at 1.2 rad/s (the spar's
      // heave there is 6 mm per m of wave).
      expect(td.value.convergence).toBeLessThan(1e-2);
      const model = coupledFrequencyRao(set, k, 0, 'model'), file = coupledFrequencyRao(set, k, 0, 'database');
      for (let b = 0; b < 2; b++) {
        for (const d of [2, 0, 4]) {
          const t = dof(td.value.bodies[b], d), m = dof(model[b], d), f = dof(file[b], d);
          seen.push(`${w.toFixed(2)} ${set.bodyNames[b]} ${DOF[d]}: TD ${t.amp.toExponential(4)} (${deg(t.phase)} deg) FD(fit) ${m.amp.toExponential(4)} (${deg(m.phase)}) FD(file) ${f.amp.toExponential(4)} (${deg(f.phase)})`);
          // Surge and pitch from 0.5 rad/s (against the fits from 0.8): below, the spar's lightly
          // damped pitch still carries its start after 600 s (TD 5.8 % below the fits' answer at
          // 0.3 rad/s, 1.0 % at 0.5).
          if (d !== 2 && w < 0.5) continue;
          if (d === 2 || w >= 0.8) {
            expect(Math.abs(t.amp / m.amp - 1), seen.at(-1)).toBeLessThan(0.005);
            expect(dphiDeg(t.phase, m.phase), seen.at(-1)).toBeLessThan(1);
          }
          expect(Math.abs(t.amp / f.amp - 1), seen.at(-1)).toBeLessThan(0.02);
        }
      }
    }
  }, 240_000);

  it('the coupling matters: without it the spar heave is 8 % or more off at 0.3-0.8 rad/s', () => {
    const set = rm3();
    const alone: MultiBodyDatabase = { ...set, coupling: [] };
    for (const k of [14, 24, 39]) {
      const a = heave(coupledFrequencyRao(set, k, 0, 'database')[1]).amp, b = heave(coupledFrequencyRao(alone, k, 0, 'database')[1]).amp;
      expect(Math.abs(b / a - 1)).toBeGreaterThan(0.08);
    }
  });

  it('determinism across slicings: the coupled run gives the same rows bit for bit in one advance or in slices', () => {
    const set = rm3();
    const s = { ...scenario(), simulation: { duration_s: 60, output_interval_s: 0.2 } };
    const make = () => { const p = prepareScenario(s, { hydroSet: set }); if (!p.ok) throw new Error(JSON.stringify(p.issues)); return p.value.built.simulation; };
    const whole = rowsOf(make(), [60]);
    const ends: number[] = [];
    for (let t = 0.013, k = 0; t < 60; t += 0.37 + 1.9 * ((k++ * 7919) % 13) / 13) ends.push(t);
    ends.push(60);
    expect(whole.length).toBe(301);
    expect(rowsOf(make(), ends)).toEqual(whole);
  });

  it('refuses what the coupling cannot do, naming the body, field and value', () => {
    const set = rm3();
    const issues = (s: Record<string, unknown>) => {
      const r = prepareScenario(s, { hydroSet: set });
      return r.ok ? [] : r.issues.map((i) => `${i.path}: ${i.message}`);
    };
    const twice = scenario();
    (twice.bodies as Record<string, unknown>[])[1].hydro_body = 'rm3_float';
    expect(issues(twice).join('\n')).toMatch(/bodies\[1\]\.hydro_body: body 'spar': hydro_body 'rm3_float' is taken by another body already/);
    const unknown = scenario();
    (unknown.bodies as Record<string, unknown>[])[1].hydro_body = 'rm3_plate';
    expect(issues(unknown).join('\n')).toMatch(/bodies\[1\]\.hydro_body: body 'spar': hydro_body 'rm3_plate' is not a body of the imported database \(its bodies: rm3_float, rm3_spar\)/);
    const conv = { ...scenario(), hydrodynamics: { radiation: 'convolution' } };
    expect(issues(conv).join('\n')).toMatch(/hydrodynamics\.radiation: .*not available with them \(got "convolution"\)/);
    const none = prepareScenario(scenario(), {});
    expect(none.ok).toBe(false);
    if (!none.ok) expect(none.issues[0].message).toMatch(/hydro_body 'rm3_float' is not a body of the imported database \(its bodies: none/);
  });
});
