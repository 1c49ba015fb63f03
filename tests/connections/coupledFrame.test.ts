/**
 * The seakeeping frames of a system of bodies (issue 25 item 1 for systems, docs/hydrodynamics.md
 * §4.6, system/coupledFrame.ts): each body's frame removes the COUPLED first-order motion of the
 * system (the connections linearised at the slow state, the hawsers and fenders by harmonic
 * balance in a regular sea, dynamic lines by their fairlead impedance: tests/connections/lineDynamics.test.ts), so that with
 * the drift model off the mean load the sea leaves on the system is below 1 % of its physical
 * mean drift where that prediction follows the motion. Each floating body lightly held about its start
 * (tests/helpers/systemDrift.ts), the mean external load with the drift off against the one with
 * the drift on, each less the calm run's. On main before it (each body's own RAOs) the
 * side-by-side barges' beam-sea residual was 7.5 % and oblique surge 7.1 %, wave-mooring-dynamic's
 * oblique yaw moment -1.9 % (`npx tsx scripts/drift/systemResiduals.ts --period 4.5 --load DIR`
 * in that tree on the scenarios `--dump DIR` writes in this one).
 */
import { describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { inSea } from '../helpers/presetSea.ts';
import type { BodySystem } from '../../src/physics/system/bodySystem.ts';
import { systemDriftResidual } from '../helpers/systemDrift.ts';


describe('coupled seakeeping frames of a system of bodies', () => {
  it('a lone body keeps its own frame (no coupled prediction: its results are as before)', () => {
    const p = prepareScenario(presetScenario('beam-sea')!, { hydro: null });
    if (!p.ok) throw new Error(JSON.stringify(p.issues));
    expect(p.value.built.simulation.system?.coupledFrame ?? null).toBeNull();
  });

  it('side-by-side: the slow state is the hawsers-and-fenders balance, linearised by harmonic balance', () => {
    const p = prepareScenario({ ...presetScenario('side-by-side')!, hydrodynamics: { drift: 'off' } }, { hydro: null });
    if (!p.ok) throw new Error(JSON.stringify(p.issues));
    const rep = (p.value.built.simulation.system as BodySystem).coupledFrame!;
    expect(rep.bodies).toEqual([0, 1]);
    expect(rep.equilibrium).toBe(true);
    expect(rep.harmonicBalance).toBe(true);
    // In the preset's 0.3 m, 6 s sea the fenders slam (open every cycle): their mean over the
    // predicted cycle holds the barges further apart than at rest (10.39 m; 10.61 m here, the
    // time domain's mean about 10.9 m), with the hawsers' mean tension to balance it.
    const gap = rep.poses[7] - rep.poses[1];
    expect(gap).toBeGreaterThan(10.45);
    expect(gap).toBeLessThan(11);
    // There the fenders are open (the sides 2.61 m apart, contact at 2.4 m): the tangent is the
    // hawsers' (surge stiffness between the barges, equal and opposite across); the fenders act
    // through the balance's first harmonic.
    const kxx = rep.K[0], kxb = rep.K[6];
    expect(kxx).toBeGreaterThan(5e5);
    expect(Math.abs(kxb + kxx) / kxx).toBeLessThan(0.05);
  });

  // The limits (600 s) stop a hang; they do not time the runs: the dynamic-line case took 193 s
  // against its former 180 s at load 17-20 on 2 cores, beside the e2e suite (2026-12-25).
  // 4.5 s: a sea with a clear drift (35 kN on the pair in beam seas at 0.3 m). The fenders still open
  // and the hawsers go slack every cycle there: the balance's first harmonic is what makes it.
  const opts = { tEnd: 1200, window: 600 };
  it('side-by-side barges, beam and head seas 0.3 m 4.5 s: below 1 % (beam 7.5 % before)', () => {
    for (const [dir, d] of [[90, 'fy'], [180, 'fx']] as const) {
      const { on, off } = systemDriftResidual(inSea('side-by-side', dir, 4.5), opts);
      expect(Math.abs(on[d]), `${dir} deg ${d}: the drift is there`).toBeGreaterThan(1e3);
      expect(Math.abs(off[d] / on[d]), `${dir} deg ${d}: ${off[d]} with the drift off against ${on[d]} on`).toBeLessThan(0.01);
    }
  }, 600_000);

  it('side-by-side barges, oblique sea 135 deg: surge below 1 % (7.1 % before); sway and yaw moment not yet (2.2 and 14 %: docs §4.6)', () => {
    const { on, off } = systemDriftResidual(inSea('side-by-side', 135, 4.5), opts);
    expect(Math.abs(off.fx / on.fx), `fx ${off.fx} against ${on.fx}`).toBeLessThan(0.01);
    // What is left, bounded as measured so that it cannot grow unnoticed (before: 4.8 and 49 %).
    expect(Math.abs(off.fy / on.fy), `fy ${off.fy} against ${on.fy}`).toBeLessThan(0.03);
    expect(Math.abs(off.mz / on.mz), `mz ${off.mz} against ${on.mz}`).toBeLessThan(0.2);
  }, 600_000);

  // (At 4.5 s every direction is below 1 %: 0.12, -0.02, -0.02 % at 135 deg, -1.88 % yaw before issue
  // 25f. The lines make these runs slow, so the 6 s oblique sea alone is run here, over a shorter
  // window: 2.19, 1.44, -48.4 % with 25f's quasi-static lines in body axes, -0.30, -0.55, -0.58 %
  // over 600-1200 s with their dynamics in the slow axes, issue 25g.)
  it('wave-mooring-dynamic (lumped-mass lines), oblique sea 0.5 m 6 s: below 1 % (yaw moment -48 % before)', () => {
    for (const [dir, dofs] of [[135, ['fx', 'fy', 'mz']]] as const) {
      const { on, off } = systemDriftResidual(inSea('wave-mooring-dynamic', dir, 6), { tEnd: 900, window: 450 });
      for (const d of dofs) {
        expect(Math.abs(on[d]), `${dir} deg ${d}: the drift is there`).toBeGreaterThan(1e3);
        expect(Math.abs(off[d] / on[d]), `${dir} deg ${d}: ${off[d]} with the drift off against ${on[d]} on`).toBeLessThan(0.01);
      }
    }
  }, 600_000);
});
