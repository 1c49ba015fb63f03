/**
 * Dynamic lines in the coupled seakeeping frame (issue 25 item 1 for systems, docs/hydrodynamics.md
 * §4.6): the frequency-domain linearisation of the lumped-mass line about its static shape
 * (connections/lineImpedance.ts: node mass and added mass, the kernel's axial, geometric and
 * seabed stiffness, internal damping, drag by harmonic balance), condensed to the fairlead and
 * added to the body's block; and the connections' stiffness taken in the slow axes, not the body's
 * (the static pull turned with the body is no stiffness of the first-order equations).
 * On main before (8bb57f7) the frame's surge in wave-mooring-dynamic's 6 s oblique sea was 8.3 %
 * off the time domain's (the lines' static vertical pull times the pitch taken as a surge
 * stiffness), and its 11 s beam sway 3.5 % in phase, 2.6 % in quadrature (the lines' inertia and
 * drag left out): `npx tsx scripts/drift/systemMotion.ts --period 6 --dir 135`, `--period 11 --dir 90
 * --t-end 900 --window 440`.
 */
import { describe, expect, it } from 'vitest';
import { LineConnection } from '../../src/physics/connections/lineConnection.ts';
import { LineImpedance } from '../../src/physics/connections/lineImpedance.ts';
import { staticStart } from '../../src/physics/connections/lineStatics.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { inSea } from '../helpers/presetSea.ts';
import type { BodySystem } from '../../src/physics/system/bodySystem.ts';
import { predictionError, systemMotion } from '../helpers/systemMotion.ts';


/** One of wave-mooring-dynamic's lines at its static shape (relaxed as the system starts it). */
function aLine(): LineConnection {
  const p = prepareScenario(presetScenario('wave-mooring-dynamic')!, { hydro: null });
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const system = p.value.built.simulation.system as BodySystem;
  const line = system.connections.find((c): c is LineConnection => c instanceof LineConnection)!;
  const x = system.initialState();
  system.fillKinematics(x);
  line.initialise(system.kinematics, x);
  line.evaluate(system.kinematics, x, null);
  return line;
}

describe('dynamic lines linearised about their static shape', () => {
  it('H(0) is the quasi-static fairlead stiffness (the line re-relaxed with its fairlead moved), within 0.5 %', () => {
    const c = aLine(), line = c.line;
    const imp = new LineImpedance(line);
    const Hr = new Float64Array(36), Hi = new Float64Array(36);
    imp.endImpedance(0, Hr, Hi);
    const n3 = 3 * line.n, top = Float64Array.from(line.r.subarray(n3, n3 + 3)), zero = new Float64Array(3);
    const endForce = (d: number, dz: number) => {
      const p = Float64Array.from(top); p[d] += dz;
      line.setEnd(1, p, 0, zero, 0);
      expect(staticStart(line).converged).toBe(true);
      line.computeForces();
      return Float64Array.from(line.force.subarray(n3, n3 + 3));
    };
    let scale = 0;
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) scale = Math.max(scale, Math.abs(Hr[(3 + i) * 6 + 3 + j]));
    for (let d = 0; d < 3; d++) {
      const h = 0.01, fp = endForce(d, h), fm = endForce(d, -h);
      for (let i = 0; i < 3; i++) {
        const k = (fp[i] - fm[i]) / (2 * h);
        expect(Math.abs(Hr[(3 + i) * 6 + 3 + d] - k), `dF${i}/du${d}: ${Hr[(3 + i) * 6 + 3 + d]} against ${k}`).toBeLessThan(5e-3 * scale);
        expect(Math.abs(Hi[(3 + i) * 6 + 3 + d])).toBeLessThan(1e-9 * scale);
      }
    }
  });

  it('at wave frequency the line takes energy out of the fairlead motion (internal damping and drag)', () => {
    const imp = new LineImpedance(aLine().line);
    const w = (2 * Math.PI) / 11, Hr = new Float64Array(36), Hi = new Float64Array(36);
    const power = () => {
      imp.endImpedance(w, Hr, Hi);
      // Fairlead moving u = e_d cos(omega t), v = -omega e_d sin(omega t): the line's force on it F = Re(H u e^{i omega t}) = Hr cos - Hi sin, mean power F . v = omega Hi / 2.
      return [0, 1, 2].map((d) => 0.5 * w * Hi[(3 + d) * 6 + 3 + d]);
    };
    for (const p of power()) expect(p).toBeLessThan(0);
    // With the drag of a 0.5 m/s node velocity linearised on top, more is taken out.
    const before = power();
    const v2 = new Float64Array(imp.nodes).fill(0.25);
    imp.setDrag(v2, v2, true);
    power().forEach((p, d) => expect(p).toBeLessThan(before[d]));
  });

  it('wave-mooring-dynamic, 6 s oblique and 11 s beam: the frame predicts the time domain\'s surge, sway and yaw within 1 %', () => {
    const six = systemMotion(inSea('wave-mooring-dynamic', 135, 6), { tEnd: 600, window: 300 }).bodies[0];
    for (const d of [0, 1, 5]) {
      const [re, im] = predictionError(six, d);
      expect(Math.hypot(re, im), `6 s 135 deg, dof ${d}: ${re}, ${im}`).toBeLessThan(0.01);
    }
    const eleven = systemMotion(inSea('wave-mooring-dynamic', 90, 11), { tEnd: 900, window: 440 }).bodies[0];
    const [re, im] = predictionError(eleven, 1);
    expect(Math.hypot(re, im), `11 s 90 deg sway: ${re}, ${im}`).toBeLessThan(0.01);
  }, 120_000);

  it('the report says the lines were linearised with their dynamics, and the drag balance converged', () => {
    const p = prepareScenario(presetScenario('wave-mooring-dynamic')!, { hydro: null });
    if (!p.ok) throw new Error(JSON.stringify(p.issues));
    const rep = (p.value.built.simulation.system as BodySystem).coupledFrame!;
    expect(rep.lineDynamics?.lines).toBe(4);
    expect(rep.lineDynamics!.dragIterations).toBeLessThan(30);
  });
});
