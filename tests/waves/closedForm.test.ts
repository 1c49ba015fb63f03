import { describe, expect, it } from 'vitest';
import { BoxBargeClosedForm, rollFitCoefficients } from '../../src/physics/waves/boxBargeClosedForm';
import { waveNumber } from '../../src/physics/waves/dispersion';
import { BEM, DOFS, G, RHO, SHIP, angleDiffDeg, expectRel, fileToNed, nedBetaDeg } from './helpers';

const OMEGA: number[] = BEM.omega;
const D2R = Math.PI / 180;
const re = new Float64Array(6);
const im = new Float64Array(6);

/** Closed form at the file's heading (converted to NED), deep water, U = 0. */
function cfAt(cf: BoxBargeClosedForm, w: number, fileBeta: number): void {
  cf.excitation(w, (w * w) / G, nedBetaDeg(fileBeta) * D2R, 0, re, im);
}

function expectComplexRel(r: number, i: number, er: number, ei: number, rel: number, what: string): void {
  const err = Math.hypot(r - er, i - ei);
  const mag = Math.hypot(er, ei);
  if (!(err <= rel * mag)) throw new Error(`${what}: (${r}, ${i}) vs (${er}, ${ei}), rel error ${err / mag}`);
  expect(err <= rel * mag).toBe(true);
}

describe('closed forms reproduce barge_bem.json closed_form (converted to NED) to 1e-3', () => {
  const cf1 = new BoxBargeClosedForm({ ...SHIP, rho: RHO, g: G }, { c3d: 1 });
  const CF = BEM.closed_form;

  it('heave force (90, 180) and pitch moment (180): amplitude and phase', () => {
    OMEGA.forEach((w, n) => {
      for (const fb of [90, 180]) {
        cfAt(cf1, w, fb);
        const [er, ei] = fileToNed(CF[fb].Heave_force.amp[n], CF[fb].Heave_force.phase_deg[n], 2);
        expectComplexRel(re[2], im[2], er, ei, 1e-3, `heave ${fb} w=${w}`);
        expectRel(Math.hypot(re[2], im[2]), CF[fb].Heave_force.amp[n], 1e-3);
      }
      cfAt(cf1, w, 180);
      const [er, ei] = fileToNed(CF['180'].Pitch_moment.amp[n], CF['180'].Pitch_moment.phase_deg[n], 4);
      expectComplexRel(re[4], im[4], er, ei, 1e-3, `pitch w=${w}`);
    });
  });

  it('roll moment amplitude (beam); about CO its file-frame phase is +90 deg x sgn(sin beta_n) (issue 11 item 7)', () => {
    OMEGA.forEach((w, n) => {
      cfAt(cf1, w, 90);
      expectRel(Math.hypot(re[3], im[3]), CF['90'].Roll_moment_amp[n], 1e-3, 0, `roll w=${w}`);
      // K_ned = K_file. The notes' §3.4 sign (-90) is the phase of the moment about G; about CO a
      // lateral force acting below the waterline gives the opposite sign, as BEM's moment about
      // the waterline has (+90 at low omega): file phase +90 at beta_n = 90.
      expect(re[3]).toBe(0);
      expect(im[3]).toBeGreaterThanOrEqual(0);
    });
  });

  it('A33, A55, B33, B55 (c3d = 1) and B44 (dimensional omega)', () => {
    OMEGA.forEach((w, n) => {
      const r = cf1.radiation(w);
      expectRel(r.A33, CF.A33[n], 1e-3);
      expectRel(r.A55, CF.A55[n], 1e-3);
      expectRel(r.B33, CF.B33[n], 1e-3);
      expectRel(r.B55, CF.B55[n], 1e-3);
      expectRel(r.B44pot, CF.B44_dimensional_omega[n], 1e-3);
    });
  });

  it('c3d scales only the radiation damping, not the excitation', () => {
    const cf5 = new BoxBargeClosedForm({ ...SHIP, rho: RHO, g: G }, { c3d: 0.5 });
    const w = 1.1;
    expectRel(cf5.radiation(w).B33, 0.5 * cf1.radiation(w).B33, 1e-14);
    cfAt(cf5, w, 180);
    const z5 = [re[2], im[2]];
    cfAt(cf1, w, 180);
    expect([re[2], im[2]]).toEqual(z5);
  });

  it('roll-fit coefficients for our B/T and both ranges', () => {
    const f = rollFitCoefficients(SHIP.B / SHIP.T);
    expectRel(f.a, 3.183, 1e-3);
    expectRel(f.b, -7.543, 1e-3);
    expectRel(f.d, -4.877, 1e-3);
    expect(f.inRange).toBe(true);
    const f2 = rollFitCoefficients(4);
    expectRel(f2.a, 0.256 * 4 - 0.286, 1e-14);
    expect(rollFitCoefficients(7).inRange).toBe(false);
    expect(rollFitCoefficients(0.8).inRange).toBe(false);
  });
});

describe('Froude-Krylov surge/sway: exact for the box (vs BEM froude_krylov, 0.5 % / 1 deg)', () => {
  const cf = new BoxBargeClosedForm({ ...SHIP, rho: RHO, g: G });
  it('surge at 180 and sway at 90', () => {
    OMEGA.forEach((w, n) => {
      for (const [fb, d] of [[180, 0], [90, 1]] as const) {
        cfAt(cf, w, fb);
        const e = BEM.bem.froude_krylov[String(fb)][DOFS[d]];
        const [er, ei] = fileToNed(e.amp[n], e.phase_deg[n], d);
        expectComplexRel(re[d], im[d], er, ei, 5e-3, `${DOFS[d]} FK w=${w}`);
      }
    });
  });

  it('X, Y, N (and the strip heave FK part) match numerical quadrature of the incident pressure over the box, oblique seas, finite depth', () => {
    // p = rho g a cosh(k(h - z))/cosh(kh) e^{-i(qx + sy)} (z down), force = -int p n dS, N = x F_y - y F_x.
    for (const h of [Infinity, 8]) {
      const c = new BoxBargeClosedForm({ ...SHIP, rho: RHO, g: G, depth: h });
      for (const [w, bdeg] of [[0.6, 30], [1.1, 135], [1.5, 250], [2.2, 315]] as const) {
        const k = waveNumber(w, h, G);
        const b = bdeg * D2R;
        const q = k * Math.cos(b);
        const s = k * Math.sin(b);
        const Zf = (z: number) => (h === Infinity ? Math.exp(-k * z) : Math.cosh(k * (h - z)) / Math.cosh(k * h));
        const { L, B, T } = SHIP;
        const nq = 60;
        // Gauss-Legendre would be tidier; midpoint with 60 points is plenty (error ~1e-4)
        const mid = (a0: number, a1: number, f: (u: number) => [number, number]): [number, number] => {
          let r = 0;
          let ii = 0;
          const du = (a1 - a0) / nq;
          for (let j = 0; j < nq; j++) {
            const [fr, fi] = f(a0 + (j + 0.5) * du);
            r += fr;
            ii += fi;
          }
          return [r * du, ii * du];
        };
        const p = (x: number, y: number, z: number): [number, number] => {
          const ph = -(q * x + s * y);
          const m = RHO * G * Zf(z);
          return [m * Math.cos(ph), m * Math.sin(ph)];
        };
        // X: ends
        const X = mid(0, T, (z) => mid(-B / 2, B / 2, (y) => {
          const [a1, b1] = p(-L / 2, y, z);
          const [a2, b2] = p(L / 2, y, z);
          return [a1 - a2, b1 - b2];
        }));
        const Y = mid(0, T, (z) => mid(-L / 2, L / 2, (x) => {
          const [a1, b1] = p(x, -B / 2, z);
          const [a2, b2] = p(x, B / 2, z);
          return [a1 - a2, b1 - b2];
        }));
        const Nside = mid(0, T, (z) => mid(-L / 2, L / 2, (x) => {
          const [a1, b1] = p(x, -B / 2, z);
          const [a2, b2] = p(x, B / 2, z);
          return [x * (a1 - a2), x * (b1 - b2)];
        }));
        const Nend = mid(0, T, (z) => mid(-B / 2, B / 2, (y) => {
          const [a1, b1] = p(-L / 2, y, z);
          const [a2, b2] = p(L / 2, y, z);
          return [y * (a1 - a2), y * (b1 - b2)];
        }));
        const N: [number, number] = [Nside[0] - Nend[0], Nside[1] - Nend[1]];
        c.excitation(w, k, b, 0, re, im);
        const scale = RHO * G * L * B * T; // reference magnitude
        const chk = (a: [number, number], j: number, what: string) => {
          const err = Math.hypot(re[j] - a[0], im[j] - a[1]);
          if (!(err <= 2e-3 * Math.hypot(a[0], a[1]) + 1e-5 * scale * (j === 5 ? L : 1))) {
            throw new Error(`${what} h=${h} w=${w} b=${bdeg}: (${re[j]}, ${im[j]}) vs quadrature (${a[0]}, ${a[1]})`);
          }
        };
        chk(X, 0, 'X');
        chk(Y, 1, 'Y');
        chk(N, 5, 'N');
        // strip heave "1" part equals the bottom FK force in head seas with sinc over L only:
        expectRel(c.smith(k), Zf(T), 1e-12);
      }
    }
  });

  it('symmetry: X, Z, M symmetric and Y, K, N antisymmetric under beta -> -beta', () => {
    const w = 1.0;
    const k = (w * w) / G;
    const r2 = new Float64Array(6);
    const i2 = new Float64Array(6);
    for (const bd of [20, 75, 130]) {
      cf.excitation(w, k, bd * D2R, 0, re, im);
      cf.excitation(w, k, (360 - bd) * D2R, 0, r2, i2);
      for (let d = 0; d < 6; d++) {
        const sg = d === 1 || d === 3 || d === 5 ? -1 : 1;
        expect(Math.abs(r2[d] - sg * re[d])).toBeLessThan(1e-6 * (1 + Math.abs(re[d])));
        expect(Math.abs(i2[d] - sg * im[d])).toBeLessThan(1e-6 * (1 + Math.abs(im[d])));
      }
    }
  });

  it('long-wave limits have the physical signs in NED (heave -1, pitch +i k, roll moment about CO against the slope)', () => {
    const o = new Float64Array(2);
    const w = 0.05;
    const k = (w * w) / G;
    cf.heaveRAO(w, k, Math.PI, 0, o);
    expectRel(o[0], -1, 1e-4); // body z down follows a rising surface
    cf.pitchRAO(w, k, Math.PI, 0, o); // head seas zeta = a cos(wt + kx): bow-up angle = d zeta/dx = +i k
    expectRel(o[1], k, 1e-3);
    // Waves towards starboard: the starboard-down slope leads by 90 deg; the moment about CO of the
    // sway force (acting below CO, pushing to starboard) is port-down: it lags by 90 (issue 11 item 7).
    cf.excitation(1.0, 1 / G, Math.PI / 2, 0, re, im);
    expect(im[3]).toBeLessThan(0);
  });
});

/**
 * Bands vs BEM (3-D potential flow, total = FK + diffraction). Closed form and BEM differ by design;
 * bands are stated per quantity over the frequency range where the closed form is meant to be used,
 * excluding head-sea cancellation frequencies. See docs/waves.md §8 for the justification.
 */
describe('closed forms vs BEM within stated bands', () => {
  const cf = new BoxBargeClosedForm({ ...SHIP, rho: RHO, g: G }, { c3d: 0.5 });
  const A = BEM.bem.added_mass_6x6;
  const Bd = BEM.bem.radiation_damping_6x6;

  type Band = { what: string; fb: number; d: number; src: string; key?: string; wMin: number; wMax: number; lo: number; hi: number; dPhase: number; phaseSrc?: string; phaseKey?: string };
  const bands: Band[] = [
    { what: 'heave head', fb: 180, d: 2, src: 'excitation', wMin: 0.3, wMax: 1.1, lo: 1.0, hi: 1.25, dPhase: 12 },
    { what: 'heave beam', fb: 90, d: 2, src: 'excitation', wMin: 0.3, wMax: 1.4, lo: 0.85, hi: 1.25, dPhase: 10 },
    { what: 'pitch head', fb: 180, d: 4, src: 'excitation', wMin: 0.3, wMax: 1.3, lo: 1.0, hi: 1.4, dPhase: 20 },
    { what: 'surge head (FK only)', fb: 180, d: 0, src: 'excitation', wMin: 0.3, wMax: 0.9, lo: 0.85, hi: 1.2, dPhase: 12 },
    { what: 'sway beam (FK only)', fb: 90, d: 1, src: 'excitation', wMin: 0.3, wMax: 2.0, lo: 0.45, hi: 1.0, dPhase: 26 },
    // roll about CO: amplitude and phase vs BEM's moment about the waterline (issue 11 item 7)
    { what: 'roll beam (about CO)', fb: 90, d: 3, src: 'excitation', wMin: 0.7, wMax: 2.0, lo: 0.95, hi: 1.25, dPhase: 26 },
  ];
  for (const b of bands) {
    it(`${b.what}: |CF/BEM| in [${b.lo}, ${b.hi}], phase within ${b.dPhase} deg for ${b.wMin}-${b.wMax} rad/s`, () => {
      OMEGA.forEach((w, n) => {
        if (w < b.wMin - 1e-9 || w > b.wMax + 1e-9) return;
        cfAt(cf, w, b.fb);
        const e = BEM.bem[b.src][String(b.fb)][b.key ?? DOFS[b.d]];
        const ratio = Math.hypot(re[b.d], im[b.d]) / e.amp[n];
        expect(ratio, `${b.what} w=${w}`).toBeGreaterThanOrEqual(b.lo);
        expect(ratio, `${b.what} w=${w}`).toBeLessThanOrEqual(b.hi);
        const ep = b.phaseSrc ? BEM.bem[b.phaseSrc][String(b.fb)][b.phaseKey as string] : e;
        const [er, ei] = fileToNed(1, ep.phase_deg[n], b.d);
        const dph = angleDiffDeg(Math.atan2(im[b.d], re[b.d]) / D2R, Math.atan2(ei, er) / D2R);
        expect(Math.abs(dph), `${b.what} phase w=${w}`).toBeLessThanOrEqual(b.dPhase);
      });
    });
  }

  it('roll moment vanishes below ~0.6 rad/s where BEM does not (known weakness, notes §3.4)', () => {
    cfAt(cf, 0.4, 90);
    expect(Math.hypot(re[3], im[3])).toBeLessThan(0.05 * BEM.bem.excitation['90'].Roll.amp[1]);
  });

  it('radiation: A33 +/-12 % and B33 (c3d 0.5) [0.75, 1.05] for 1.1-2.0 / 0.7-2.0 rad/s; A55 +/-16 %, B55 [1.0, 1.45] for 1.0/1.1-2.0; B44pot [0.9, 1.8] for 1.0-2.0', () => {
    OMEGA.forEach((w, n) => {
      const r = cf.radiation(w);
      const chk = (v: number, ref: number, lo: number, hi: number, wMin: number, what: string) => {
        if (w < wMin - 1e-9) return;
        expect(v / ref, `${what} w=${w}`).toBeGreaterThanOrEqual(lo);
        expect(v / ref, `${what} w=${w}`).toBeLessThanOrEqual(hi);
      };
      chk(r.A33, A[n][2][2], 0.88, 1.12, 1.1, 'A33');
      chk(r.B33, Bd[n][2][2], 0.75, 1.05, 0.7, 'B33');
      chk(r.A55, A[n][4][4], 0.84, 1.16, 1.0, 'A55');
      chk(r.B55, Bd[n][4][4], 1.0, 1.45, 1.1, 'B55');
      chk(r.B44pot, Bd[n][3][3], 0.9, 1.8, 1.0, 'B44');
    });
  });

  it('RAOs with c3d = 0.5 reproduce the notes §3.3 values (head heave 0.70/0.53/0.32, pitch 5.2 deg/m at 1.1)', () => {
    const o = new Float64Array(2);
    const heave = [0.7, 0.53, 0.32];
    [0.9, 1.0, 1.1].forEach((w, i) => {
      cf.heaveRAO(w, (w * w) / G, Math.PI, 0, o);
      expectRel(Math.hypot(o[0], o[1]), heave[i], 0.02);
    });
    cf.pitchRAO(1.1, 1.21 / G, Math.PI, 0, o);
    expectRel(Math.hypot(o[0], o[1]) / D2R, 5.2, 0.01);
  });
});
