import { describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main.ts';
import { parseCsv } from '../../src/physics/output/csv.ts';
import { ETA, STATE_SIZE, type SimulationEvent } from '../../src/physics/body/forceModel.ts';
import { rotationZyx } from '../../src/physics/body/kinematics.ts';
import { createCatenaryResult, solveCatenary } from '../../src/physics/mooring/catenary.ts';
import {
  DEFAULT_SPREAD, LINE_BROKEN, LINE_OK, LINE_WARNING, MooringSystem, chainEaFromMass, defaultSpreadLines, lineChannelStems,
  submergedWeightFromMass, type MooringLineDef,
} from '../../src/physics/mooring/system.ts';
import { expectRel } from './helpers.ts';

const HULL = { length: 42, breadth: 8, depth: 4, draft: 3 };
const DEPTH = 40, RHO = 1025, G = 9.81;

function defaultSystem(overrides: Partial<typeof DEFAULT_SPREAD> = {}, allowParting = true): MooringSystem {
  return new MooringSystem({ lines: defaultSpreadLines({ ...DEFAULT_SPREAD, ...overrides }, HULL, DEPTH, RHO, G), allowParting });
}

function stateAt(eta: number[]): Float64Array {
  const x = new Float64Array(STATE_SIZE);
  x.set(eta, ETA);
  return x;
}

function loads(sys: MooringSystem, eta: number[]): Float64Array {
  const tau = new Float64Array(6);
  sys.addLoads(tau, Float64Array.of(0), stateAt(eta));
  return tau;
}

describe('mooring system: default spread', () => {
  it('places mirrored deck-corner fairleads and anchors at the spread angle and radial distance', () => {
    const lines = defaultSpreadLines(DEFAULT_SPREAD, HULL, DEPTH, RHO, G);
    expect(lines.map((l) => l.fairleadBody)).toEqual([[21, 4, -1], [21, -4, -1], [-21, -4, -1], [-21, 4, -1]]);
    for (const l of lines) {
      const dx = l.anchorNed[0] - l.fairleadBody[0], dy = l.anchorNed[1] - l.fairleadBody[1];
      expectRel(Math.hypot(dx, dy), 200, 1e-14);
      expectRel(Math.atan2(Math.abs(dy), Math.abs(dx)), Math.PI / 4, 1e-12, 0, 'angle from the x axis');
      expect(Math.sign(dx)).toBe(Math.sign(l.fairleadBody[0])); // splayed outward
      expect(Math.sign(dy)).toBe(Math.sign(l.fairleadBody[1]));
      expect(l.anchorNed[2]).toBe(DEPTH);
      expectRel(l.submergedWeight, 200 * 9.81 * (1 - 1025 / 7850), 1e-14);
      expectRel(l.ea, chainEaFromMass(200), 1e-14);
      expect(l.mbl).toBe(500e3);
    }
    // 200 kg/m is 100 mm R4 studless chain: MoorPy's EA for it.
    expectRel(chainEaFromMass(200), 85.6e9 * 0.01 - 3.93e7 * 0.001, 1e-12);
  });

  it('a symmetric 4-line system at rest exerts no net horizontal force, roll, pitch or yaw moment', () => {
    const sys = defaultSystem();
    const tau = loads(sys, [0, 0, 0, 0, 0, 0]);
    const r0 = sys.lineResult(0);
    expect(r0.regime).toBe('seabed_contact');
    for (const i of [0, 1, 3, 4, 5]) expect(Math.abs(tau[i])).toBeLessThan(1e-9 * r0.hf * 42);
    expectRel(tau[2], 4 * r0.vf, 1e-12); // the lines pull the barge down
    for (let k = 1; k < 4; k++) expectRel(sys.lineResult(k).tension, r0.tension, 1e-12);
    // The horizontal span is used (not the 3-D distance): the solve matches a direct one.
    const direct = solveCatenary(createCatenaryResult(), 200, DEPTH + 1, 222, submergedWeightFromMass(200, RHO, G), chainEaFromMass(200), 0, false);
    expectRel(r0.hf, direct.hf, 1e-10);
    expectRel(r0.vf, direct.vf, 1e-10);
  });

  it('a surge offset gives a restoring force that grows with offset; the rest stiffness matches the line stiffness', () => {
    const sys = defaultSystem();
    let prev = 0;
    for (let s = 1; s <= 12; s++) {
      const fx = loads(sys, [s, 0, 0, 0, 0, 0])[0];
      expect(fx).toBeLessThan(prev);
      prev = fx;
      const back = loads(sys, [-s, 0, 0, 0, 0, 0])[0];
      expectRel(back, -fx, 1e-9); // fore-aft symmetric
    }
    const K = new Float64Array(36);
    sys.restoringStiffness(new Float64Array(6), K);
    // Per line: K11 cos^2(theta) + (HF/XF) sin^2(theta) at theta = 45 deg.
    const r = sys.lineResult(0);
    const kLine = 0.5 * r.stiffness[0] + 0.5 * (r.hf / r.xf);
    expectRel(K[0], 4 * kLine, 1e-5, 0, 'K_surge');
    expectRel(K[7], 4 * kLine, 1e-5, 0, 'K_sway');
    expectRel(K[14], 4 * r.stiffness[3], 1e-5, 0, 'K_heave');
    expect(K[35]).toBeGreaterThan(0); // yaw restoring
    expect(Math.abs(K[1])).toBeLessThan(1e-6 * K[0]); // no surge-sway coupling at rest
  });

  it("the seakeeping frame's stiffness is the load's derivative in the slow-heading axes: the body-axes one less the turned static load (e_j x F_0)", () => {
    // K_body = -d(R^T F)/d eta holds -S(dTheta) F_0; the slow axes' Rz(psi_s)^T R tau_b (psi_s
    // held) do not: at zero roll and pitch (any heading) Rz^T dR/dTheta_j = S(e_j), so
    // K_slow[i][3+j] = K_body[i][3+j] - (e_j x F_0)_i, F_0 the force (rows 0-2) or moment (3-5);
    // the position columns are the same. Off the centre and turned, so every part of F_0 counts.
    const sys = defaultSystem();
    const eta = [4, -3, 0.2, 0, 0, 0.3];
    const tau0 = loads(sys, eta);
    const Kb = sys.restoringStiffness(eta, new Float64Array(36));
    const Ks = sys.slowAxesStiffness(eta, new Float64Array(36));
    const cross = (j: number, f: readonly number[]): number[] => {
      const e = [0, 0, 0]; e[j] = 1;
      return [e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]];
    };
    const F0 = [tau0[0], tau0[1], tau0[2]], M0 = [tau0[3], tau0[4], tau0[5]];
    expect(Math.abs(F0[0])).toBeGreaterThan(1e3); // an offset pose: a horizontal pull as well as the vertical one
    const scale = Math.max(...Array.from(Kb, Math.abs));
    for (let i = 0; i < 6; i++) {
      for (let j = 0; j < 3; j++) expectRel(Ks[6 * i + j], Kb[6 * i + j], 1e-9, 1e-9 * scale, `K[${i}][${j}]`);
      for (let j = 0; j < 3; j++) {
        const turned = cross(j, i < 3 ? F0 : M0)[i % 3];
        expectRel(Ks[6 * i + 3 + j], Kb[6 * i + 3 + j] - turned, 1e-6, 1e-7 * Math.abs(tau0[2]) * 42, `K[${i}][${3 + j}]`);
      }
    }
    // At the centre the static pull is the lines' vertical 4 VF: the body-axes surge-pitch term
    // holds 4 VF more (the spurious surge stiffness), the sway-roll one 4 VF less.
    const Kb0 = sys.restoringStiffness(new Float64Array(6), new Float64Array(36));
    const Ks0 = sys.slowAxesStiffness(new Float64Array(6), new Float64Array(36));
    const vf = 4 * sys.lineResult(0).vf;
    expectRel(Ks0[4] - Kb0[4], -vf, 1e-6, 0, 'surge-pitch');
    expectRel(Ks0[9] - Kb0[9], vf, 1e-6, 0, 'sway-roll');
    // addLinearisation (the frame's) adds the slow axes' one.
    const K = new Float64Array(36);
    sys.addLinearisation(new Float64Array(6), K);
    const top = Math.max(...Array.from(Ks0, Math.abs));
    for (let i = 0; i < 36; i++) expectRel(K[i], Ks0[i], 1e-8, 1e-9 * top, `addLinearisation K[${i}]`);
  });

  it('yaw turns the fairleads with the hull and gives a restoring yaw moment', () => {
    const sys = defaultSystem();
    const n = loads(sys, [0, 0, 0, 0, 0, 0.05])[5];
    expect(n).toBeLessThan(0);
    expectRel(loads(sys, [0, 0, 0, 0, 0, -0.05])[5], -n, 1e-9);
  });

  it('loads are frame-consistent: rotating the anchors and the heading together leaves body loads unchanged', () => {
    const base = defaultSpreadLines(DEFAULT_SPREAD, HULL, DEPTH, RHO, G);
    const psi = 1.1;
    const c = Math.cos(psi), s = Math.sin(psi);
    const px = 7, py = -3; // and translating the barge and anchors together
    const turned: MooringLineDef[] = base.map((l) => ({
      ...l,
      anchorNed: [px + c * l.anchorNed[0] - s * l.anchorNed[1], py + s * l.anchorNed[0] + c * l.anchorNed[1], l.anchorNed[2]],
    }));
    const pose = [3, 2, 0.3, 0.04, -0.02, 0.1];
    const a = loads(new MooringSystem({ lines: base }), pose);
    const rp = [pose[0], pose[1]];
    const moved = [px + c * rp[0] - s * rp[1], py + s * rp[0] + c * rp[1], pose[2], pose[3], pose[4], pose[5] + psi];
    const b = loads(new MooringSystem({ lines: turned }), moved);
    for (let i = 0; i < 6; i++) expectRel(b[i], a[i], 1e-8, 1e-6 * Math.abs(a[2]), `tau[${i}]`);
  });

  it('a single line at an arbitrary pose: force at the fairlead, moment r x f about CO', () => {
    const def: MooringLineDef = {
      anchorNed: [150, 60, 40], fairleadBody: [18, 3, -1], length: 170, submergedWeight: 800, ea: 4e8, mbl: 5e6,
    };
    const sys = new MooringSystem({ lines: [def] });
    const eta = [2, -1, 0.4, 0.05, 0.03, 0.3];
    const tau = loads(sys, eta);
    const R = rotationZyx(new Float64Array(9), eta[3], eta[4], eta[5]);
    const b = def.fairleadBody;
    const f = [0, 1, 2].map((i) => eta[i] + R[3 * i] * b[0] + R[3 * i + 1] * b[1] + R[3 * i + 2] * b[2]);
    const dx = f[0] - 150, dy = f[1] - 60, xf = Math.hypot(dx, dy);
    const r = solveCatenary(createCatenaryResult(), xf, 40 - f[2], 170, 800, 4e8, 0, false);
    const F = [-r.hf * dx / xf, -r.hf * dy / xf, r.vf];
    const fb = [0, 1, 2].map((j) => R[j] * F[0] + R[3 + j] * F[1] + R[6 + j] * F[2]);
    const m = [b[1] * fb[2] - b[2] * fb[1], b[2] * fb[0] - b[0] * fb[2], b[0] * fb[1] - b[1] * fb[0]];
    [...fb, ...m].forEach((v, i) => expectRel(tau[i], v, 1e-9, 1e-6, `tau[${i}]`));
    // The drawn profile runs from the anchor to the fairlead's NED position.
    const prof = new Float64Array(3 * 30);
    expect(sys.lineProfileNed(0, prof, 30)).toBe(30);
    expect([prof[0], prof[1], prof[2]]).toEqual([150, 60, 40]);
    for (let i = 0; i < 3; i++) expectRel(prof[87 + i], f[i], 0, 1e-7, `end[${i}]`);
  });

  it('is deterministic: the same state gives the same loads whatever was evaluated before', () => {
    const sys = defaultSystem();
    const a = loads(sys, [4, 1, 0.1, 0.01, 0.002, 0.03]);
    loads(sys, [-9, 6, -0.3, -0.05, 0.01, -0.2]);
    const b = loads(sys, [4, 1, 0.1, 0.01, 0.002, 0.03]);
    for (let i = 0; i < 6; i++) expectRel(b[i], a[i], 1e-10, 1e-7);
  });
});

describe('mooring system: channels, status and parting', () => {
  it('names four channels per line, as the page names the line, and writes tension, H, V (kN) and status', () => {
    const sys = defaultSystem();
    expect(sys.channels.slice(0, 4)).toEqual(['bow_starboard_tension_kN', 'bow_starboard_fairlead_H_kN', 'bow_starboard_fairlead_V_kN', 'bow_starboard_status']);
    expect(sys.channels.filter((c) => c.endsWith('_tension_kN'))).toEqual(['bow_starboard_tension_kN', 'bow_port_tension_kN', 'stern_port_tension_kN', 'stern_starboard_tension_kN']);
    expect(sys.channels).toHaveLength(16);
    const out = new Float64Array(2 + 16);
    const x = stateAt([0, 0, 0, 0, 0, 0]);
    sys.sampleChannels(out, 2, 0, x);
    // Sampling leaves the line's own answer (the integrator's warm start) alone...
    expect(sys.lineResult(0).hasSolution).toBe(false);
    // ...and writes what solving the line at that state gives.
    sys.update(x);
    const r = sys.lineResult(0);
    expectRel(out[2], r.tension / 1000, 1e-12);
    expectRel(out[3], r.hf / 1000, 1e-12);
    expectRel(out[4], r.vf / 1000, 1e-12);
    expect(out[5]).toBe(LINE_OK);
  });

  it('a line at or above MBL parts only in afterStep: it stops pulling and an event is recorded', () => {
    const sys = defaultSystem();
    const x = stateAt([21, 0, 0, 0, 0, 0]); // 21 m forward: the stern lines pass 500 kN
    const before = new Float64Array(6);
    sys.addLoads(before, Float64Array.of(0), x);
    const overloaded = [0, 1, 2, 3].filter((k) => sys.lineResult(k).tension >= 500e3);
    expect(overloaded.length).toBeGreaterThan(0);
    expect(sys.isParted(overloaded[0])).toBe(false); // addLoads never parts a line
    const events: SimulationEvent[] = [];
    expect(sys.afterStep(12.5, x, events)).toBe(true);
    expect(events.map((e) => e.code)).toEqual(overloaded.map(() => 'mooring.line_parted'));
    expect(events[0].t).toBe(12.5);
    expect(events[0].message).toMatch(/line \d\).*parted/);
    const after = new Float64Array(6);
    sys.addLoads(after, Float64Array.of(12.5), x);
    expect(Math.abs(after[0])).toBeLessThan(Math.abs(before[0]));
    const out = new Float64Array(16);
    sys.sampleChannels(out, 0, 12.5, x);
    for (const k of overloaded) { expect(out[4 * k]).toBe(0); expect(out[4 * k + 3]).toBe(LINE_BROKEN); }
    // Nothing new happens on the next step.
    expect(sys.afterStep(12.6, x, events)).toBe(false);
    expect(events).toHaveLength(overloaded.length);
    sys.reset();
    expect(sys.isParted(overloaded[0])).toBe(false);
  });

  it('with allowParting false an overloaded line is only flagged and keeps pulling', () => {
    const sys = defaultSystem({}, false);
    const x = stateAt([21, 0, 0, 0, 0, 0]);
    const before = new Float64Array(6);
    sys.addLoads(before, Float64Array.of(0), x);
    const events: SimulationEvent[] = [];
    expect(sys.afterStep(1, x, events)).toBe(false);
    expect(events).toHaveLength(0);
    expect(sys.warnings.some((w) => w.code === 'mooring.line_overload')).toBe(true);
    const after = new Float64Array(6);
    sys.addLoads(after, Float64Array.of(1), x);
    expectRel(after[0], before[0], 1e-10);
    const out = new Float64Array(16);
    sys.sampleChannels(out, 0, 1, x);
    expect(out.filter((_, i) => i % 4 === 3)).toContain(LINE_BROKEN);
  });

  it('flags a warning between the warning fraction and the MBL', () => {
    const sys = defaultSystem();
    let found = false;
    for (let s = 0; s < 21 && !found; s += 0.25) {
      sys.update(stateAt([s, 0, 0, 0, 0, 0]));
      for (let k = 0; k < 4; k++) {
        const t = sys.lineResult(k).tension;
        if (t >= 0.6 * 500e3 && t < 500e3) { expect(sys.lineStatus(k)).toBe(LINE_WARNING); found = true; }
      }
    }
    expect(found).toBe(true);
  });
});

describe('mooring system: the step-end check', () => {
  it('reuses the lines solved at the step-end pose by the last stage (no re-solve), within 1e-11 of a full re-solve there', () => {
    const a = defaultSystem(), b = defaultSystem();
    const events: SimulationEvent[] = [];
    const bits = (s: MooringSystem) => [0, 1, 2, 3].flatMap((i) => { const r = s.lineResult(i); return [r.hf, r.vf, r.tension, ...r.stiffness]; });
    let worst = 0;
    for (let k = 0; k < 50; k++) {
      const eta = [3 * Math.sin(0.1 * k), 1.5 * Math.sin(0.07 * k), 0.2 * Math.sin(0.3 * k), 0.02 * Math.sin(0.2 * k), 0.01 * Math.cos(0.15 * k), 0.05 * Math.sin(0.05 * k)];
      const x = stateAt(eta);
      // The last stage of a step is at its end state: a's check reuses it, b is made to re-solve.
      loads(a, eta); loads(b, eta);
      const stage = bits(a);
      a.afterStepAt(Float64Array.of(k), x, events);
      expect(bits(a)).toEqual(stage);
      b.update(x);
      b.afterStepAt(Float64Array.of(k), x, events);
      for (let i = 0; i < 4; i++) {
        const ra = a.lineResult(i), rb = b.lineResult(i);
        worst = Math.max(worst, Math.abs(ra.hf - rb.hf) / rb.tension, Math.abs(ra.vf - rb.vf) / rb.tension);
      }
    }
    expect(worst).toBeLessThan(1e-11);
    expect(events).toEqual([]);
  });
});

describe('mooring system: output rows', () => {
  it('a row between two solves agrees with the full warm solve there to 1e-11, and leaves the warm starts bit for bit', () => {
    const sampled = defaultSystem(), full = defaultSystem(), untouched = defaultSystem();
    const pose = (s: number) => [2 * Math.sin(0.09 * s), 1.2 * Math.sin(0.05 * s), 0.3 * Math.sin(0.6 * s), 0.02 * Math.sin(0.4 * s), 0.01 * Math.cos(0.5 * s), 0.03 * Math.sin(0.07 * s)];
    const out = new Float64Array(16);
    let worst = 0;
    for (let k = 1; k < 200; k++) {
      // A step of 0.25 s: the lines solved at its end, a row at 0.4 of it.
      for (const sys of [sampled, full, untouched]) loads(sys, pose(0.25 * k));
      const row = stateAt(pose(0.25 * (k - 0.6)));
      sampled.sampleChannels(out, 0, 0, row);
      full.update(row);
      for (let i = 0; i < 4; i++) {
        const r = full.lineResult(i);
        for (const [got, want] of [[out[4 * i], r.tension], [out[4 * i + 1], r.hf], [out[4 * i + 2], r.vf]]) {
          worst = Math.max(worst, Math.abs(got * 1000 - want) / r.tension);
        }
        const a = sampled.lineResult(i), b = untouched.lineResult(i);
        expect([a.hf, a.vf, ...a.stiffness]).toEqual([b.hf, b.vf, ...b.stiffness]);
      }
    }
    expect(worst).toBeLessThan(1e-11);
  });
});

describe('line channel names (issue 25: the CSV names the lines as the page does)', () => {
  it('derive from the display names: lower case, one _ per run of other characters, unique, never empty', () => {
    expect(lineChannelStems(['bow starboard', 'bow port', 'stern port', 'stern starboard'])).toEqual(['bow_starboard', 'bow_port', 'stern_port', 'stern_starboard']);
    expect(lineChannelStems(['Spring, fwd', 'spring fwd', '', '7', '  ', 'Bug-Steuerbord'])).toEqual(['spring_fwd', 'spring_fwd_2', 'line_3', 'line_7', 'line_5', 'bug_steuerbord']);
    expect(lineChannelStems(['line 1', 'line 2'])).toEqual(['line_1', 'line_2']);
    const long = lineChannelStems(['x'.repeat(39) + ' y'])[0];
    expect(long).toBe('x'.repeat(39));
  });

  it('the CLI header of wave-mooring and of named custom lines', () => {
    let out = '';
    expect(main(['--preset', 'wave-mooring', '--duration', '0.1'], { stdout: (s) => { out += s; }, stderr: () => undefined })).toBe(0);
    const header = parseCsv(out).header;
    for (const l of ['bow_starboard', 'bow_port', 'stern_port', 'stern_starboard']) {
      for (const q of ['tension_kN', 'fairlead_H_kN', 'fairlead_V_kN', 'status']) expect(header).toContain(`${l}_${q}`);
    }
    expect(header.some((h) => /^line\d/.test(h))).toBe(false);
  });
});
