/**
 * The seakeeping frames of a system of bodies (issue 25 item 1, docs/hydrodynamics.md §4.6): each
 * body's frame removes the wave-frequency motion its RAOs predict, and in a system that motion is
 * the bodies' COUPLED first-order response, not each body's own. Set-up work (it allocates), done
 * once when the system is built:
 *
 * 1. the slow state: the static equilibrium of the system in calm water (every body's own
 *    restoring, mooring and steady load, and every connection: hawsers, fenders, dynamic lines),
 *    found by damped Newton on the bodies' poses from the system's own right-hand side at rest;
 * 2. the connections linearised there: K = -d(load)/d(xi) and B = -d(load)/d(nu) by central
 *    finite differences of every connection's load on every floating body (6N x 6N, the loads in
 *    the axes of each body's slow heading, as the RAOs: loadOf). A fender in compression acts with
 *    its tangent stiffness (and damping, and its friction's regularised viscous slope); one out of
 *    contact at the slow state contributes nothing (in a regular sea the harmonic balance, 3 below,
 *    takes its unilateral contact). A dynamic (lumped-mass) line acts by its quasi-static stiffness
 *    at the fairlead in K (its nodes relaxed to their static shape at every displaced pose,
 *    lineStatics.ts) and by its dynamics (inertia, added mass, internal damping, drag linearised by
 *    harmonic balance: LineDynamics, connections/lineImpedance.ts) per frequency on top;
 * 3. the coupled RAOs: for each body k and each heading g of its RAO grid, with the other bodies
 *    turned with it (their relative headings and positions kept), the 6N x 6N system
 *      [C - omega^2 (M_RB + A(omega)) + i omega (B(omega) + D)]_blockdiag + K_c + i omega B_c
 *    (each body's block exactly as its own frame takes it: hydro/motionRao.ts, the slow modes of
 *    its own force models included by the same rule) solved for every body's excitation, each
 *    phased at its own position relative to body k's; body k's block replaces its frame's RAO
 *    table (FramedWaveLayer.useFrameRaos). The drift keeps each body's own RAOs.
 *
 * 4. the validity: where a fender or hawser opens and closes within the predicted cycle of a
 *    regular sea, the motion is vibro-impact and no first-order prediction follows it: the
 *    warning frame.contact_cycling names them (docs §4.6).
 *
 * Not included: the hydrodynamic coupling of bodies of a multi-body database (their frames are
 * phased at a fixed position, unframed: scenario/system.ts); prescribed bodies (held still).
 */
import { ETA, NU } from '../body/forceModel.ts';
import { turnToHeadingAxes } from '../body/kinematics.ts';
import { atan2, cos, exp, sin } from '../math/detmath.ts';
import { SLOW_MODE_RATIO } from '../hydro/motionRao.ts';
import { FramedWaveLayer } from '../waves/framedLayer.ts';
import type { BodySystem } from './bodySystem.ts';
import type { ModelWarning } from '../body/forceModel.ts';
import { Fender } from '../connections/fender.ts';
import { Hawser } from '../connections/hawser.ts';
import type { Connection } from '../connections/connection.ts';
import { LineConnection } from '../connections/lineConnection.ts';
import { LineImpedance } from '../connections/lineImpedance.ts';

/** Finite-difference steps: position (m), angle (rad), velocity (m/s), angular velocity (rad/s). */
const FD_POSITION_M = 1e-3;
const FD_ANGLE_RAD = 1e-5;
const FD_VELOCITY_M_S = 1e-4;
const FD_RATE_RAD_S = 1e-6;
/** The equilibrium is not used (the start pose is) when it lies further than this from the start (m). */
const MAX_EQUILIBRIUM_SHIFT_M = 10;
/** Phases per wave period at which the harmonic balance samples the connections' loads. */
const HB_SAMPLES = 32;
/** Headings (rad) of a body's RAO grid within this of its slow heading are balanced; the others take the tangent. */
const HB_HEADING_SPAN = (40 * Math.PI) / 180;

/** What the coupled frames were made from (for the docs and the tests). */
export interface CoupledFrameReport {
  /** The system's body indices of the coupled (framed) bodies, in the matrices' order. */
  readonly bodies: readonly number[];
  /** The slow state's poses (6 per coupled body) at which the connections were linearised. */
  readonly poses: Float64Array;
  /** Whether the slow-state solve converged (else the start poses). */
  readonly equilibrium: boolean;
  /** The connections' tangent stiffness and damping there, 6N x 6N row-major, body axes. */
  readonly K: Float64Array;
  readonly B: Float64Array;
  /** Whether the hawsers and fenders were linearised by harmonic balance (a regular sea), and whether every balance converged. */
  readonly harmonicBalance: boolean;
  readonly balanced: boolean;
  /** The fenders and hawsers that open and close within the predicted cycle of a regular sea (and the share of it they are open or slack). */
  readonly cycling: readonly ContactCycling[];
  /** frame.contact_cycling when any does (scenario warnings). */
  readonly warnings: readonly ModelWarning[];
  /** The dynamic lines linearised with their inertia and drag (their count, the drag's harmonic-balance iterations), or null. */
  readonly lineDynamics: { readonly lines: number; readonly dragIterations: number } | null;
}

export interface ContactCycling {
  readonly name: string;
  readonly kind: string;
  /** Share of the cycle it is open (a fender) or slack (a hawser). */
  readonly openFraction: number;
}

/** Phases per period at which the contact check samples the predicted cycle. */
const CYCLE_CHECK_SAMPLES = 64;
/** An irregular sea's contact is said to cycle when open (or slack) between this share of the time and 1 less it. */
const IRREGULAR_OPEN_MIN = 0.01;

/** The standard normal distribution function (Abramowitz and Stegun 7.1.26 for erf: within 1.5e-7). */
function normalCdf(z: number): number {
  const x = Math.abs(z) / Math.SQRT2, t = 1 / (1 + 0.3275911 * x);
  const erf = 1 - ((((1.061405429 * t - 1.453152027) * t + 1.421413741) * t - 0.284496736) * t + 0.254829592) * t * exp(-x * x);
  return z >= 0 ? 0.5 * (1 + erf) : 0.5 * (1 - erf);
}

interface Member {
  readonly k: number;
  readonly layer: FramedWaveLayer;
  readonly offset: number;
}

/** The framed floating bodies whose connections couple them (null: nothing to couple). */
function members(system: BodySystem): Member[] {
  const out: Member[] = [];
  system.bodies.forEach((b, k) => {
    const m = b.model;
    if (!m || m.prescribed) return;
    const layer = m.forceModels.find((f): f is FramedWaveLayer => f instanceof FramedWaveLayer) ?? null;
    if (!layer || !layer.isFramed || !layer.frameSystem) return;
    out.push({ k, layer, offset: system.offsets[k] });
  });
  return out;
}

/** Whether a connection acts on the bodies' first-order motion (all but the coupled radiation memory, which the database's coupling owns). */
function mechanical(kind: string): boolean { return kind !== 'radiation'; }

/**
 * Makes every framed body's RAOs the coupled ones of the system (above). Null when there is
 * nothing to couple: no connection acting on a framed body (a lone body's frame stays exactly
 * as prepareFrame made it).
 */
export function prepareCoupledFrames(system: BodySystem, x0: Float64Array): CoupledFrameReport | null {
  const ms = members(system);
  const conns = system.connections.filter((c) => mechanical(c.kind));
  if (ms.length === 0 || conns.length === 0) return null;
  const touches = conns.some((c) => c.ends.some((e) => ms.some((m) => m.k === e.body)));
  if (!touches) return null;
  const N = ms.length, n6 = 6 * N;
  const stateless = conns.filter((c) => c.stateCount === 0);
  // A regular sea (one component, the same for every body): the hawsers and fenders by harmonic balance.
  const sea0 = ms[0].layer.sea;
  const regular = ms.every((m) => m.layer.sea.n === 1 && m.layer.sea.omega[0] === sea0.omega[0] && m.layer.sea.direction[0] === sea0.direction[0] && m.layer.sea.amplitude[0] === sea0.amplitude[0]);
  const hb = regular && stateless.length > 0 && sea0.amplitude[0] > 0;

  const x = Float64Array.from(x0);
  for (const m of ms) for (let i = 0; i < 6; i++) x[m.offset + NU + i] = 0;
  const relaxLines = (xs: Float64Array): void => {
    system.fillKinematics(xs);
    for (const c of system.connections) if (c.stateCount > 0 && mechanical(c.kind) && c.initialise) c.initialise(system.kinematics, xs);
  };
  /**
   * The loads of `list` on the members at xs into out (6N, body axes, about each body's origin;
   * lines relaxed first when withStates), and into slow (when given) the same loads in the axes of
   * each member's SLOW heading (slowPsi): R(eta) tau_b turned by Rz(psi_s)^T, the frame in which
   * the first-order equations are written. Their derivative is the connection's stiffness: the
   * body-axes derivative also holds the static load turned with the body's roll, pitch and yaw
   * (-S(Theta) F_0), which in the time domain the restoring's and the other loads' own turned
   * static parts cancel (their sum is nil at the slow state), and which the bodies' blocks leave
   * out (their restoring is linear-consistent): a dynamic line's static vertical pull times the
   * pitch was a spurious surge stiffness of 8 % of the barge's inertia at 6 s.
   */
  const slowPsi = new Float64Array(N);
  const setSlowHeadings = (): void => { ms.forEach((m, a) => { slowPsi[a] = x[m.offset + ETA + 5]; }); };
  const loadOf = (list: readonly Connection[], xs: Float64Array, out: Float64Array, withStates: boolean, slow: Float64Array | null = null): void => {
    if (withStates) relaxLines(xs); else system.fillKinematics(xs);
    const kin = system.kinematics;
    for (const c of list) if (withStates || c.stateCount === 0) c.evaluate(kin, xs, null);
    ms.forEach((m, a) => { for (let i = 0; i < 6; i++) out[6 * a + i] = kin.load[6 * m.k + i]; });
    if (slow) ms.forEach((m, a) => turnToHeadingAxes(kin.R, 9 * m.k, kin.load, 6 * m.k, slowPsi[a], slow, 6 * a));
  };

  // --- The predicted first-order motion of the members about the poses in x: Re{a X e^{i theta}}.
  const Xr = new Float64Array(n6), Xi = new Float64Array(n6);
  const xq = new Float64Array(x.length);
  const amp = sea0.amplitude[0], omega = sea0.omega[0];
  const setPhase = (theta: number): void => {
    xq.set(x);
    const c = cos(theta), s = sin(theta);
    ms.forEach((m, a) => {
      const o = m.offset, psi = x[o + ETA + 5], cp = cos(psi), sp = sin(psi);
      const d = (j: number): number => amp * (Xr[6 * a + j] * c - Xi[6 * a + j] * s);
      const v = (j: number): number => -amp * omega * (Xr[6 * a + j] * s + Xi[6 * a + j] * c);
      xq[o + ETA] += cp * d(0) - sp * d(1); xq[o + ETA + 1] += sp * d(0) + cp * d(1);
      for (let j = 2; j < 6; j++) xq[o + ETA + j] += d(j);
      for (let j = 0; j < 6; j++) xq[o + NU + j] = v(j);
    });
  };
  const Fq = new Float64Array(n6), Fqs = new Float64Array(n6), Fmean = new Float64Array(n6), F1r = new Float64Array(n6), F1i = new Float64Array(n6);
  /**
   * The stateless connections' mean load (body axes, for the slow state) and first harmonic (per
   * unit amplitude; in the slow axes, as the first-order equations: loadOf) over a period of the
   * predicted motion.
   */
  const cycle = (): void => {
    Fmean.fill(0); F1r.fill(0); F1i.fill(0);
    setSlowHeadings();
    for (let q = 0; q < HB_SAMPLES; q++) {
      const th = (2 * Math.PI * q) / HB_SAMPLES, c = cos(th), s = sin(th);
      setPhase(th);
      loadOf(stateless, xq, Fq, false, Fqs);
      for (let j = 0; j < n6; j++) { Fmean[j] += Fq[j] / HB_SAMPLES; F1r[j] += (2 * Fqs[j] * c) / (HB_SAMPLES * amp); F1i[j] -= (2 * Fqs[j] * s) / (HB_SAMPLES * amp); }
    }
  };
  let predicted = false;

  // --- The slow state: the bodies' poses where every load balances at rest (velocities and
  // memories zero, no waves) or, with a predicted motion, where the hawsers' and fenders' MEAN
  // load over the cycle does (and the mean drift, when the drift model is on).
  const dx = new Float64Array(system.stateSize), time = new Float64Array(1), d3 = new Float64Array(3), Fat = new Float64Array(n6);
  // The mean drift (drift model on) in the slow state: all of it where the system is held (an
  // anchor, a quay, a mooring), else (a free system that drifts away as a whole) only each body's
  // excess over its mass share of the system's, which its connections carry.
  let driftShare: 'full' | 'relative' | 'none' = ms.some((m) => m.layer.driftOn) ? 'full' : 'none';
  const drift = new Float64Array(n6);
  const driftAt = (xs: Float64Array): void => {
    drift.fill(0);
    if (driftShare === 'none') return;
    ms.forEach((m, a) => {
      if (!m.layer.driftOn) return;
      m.layer.meanDriftAt(xs[m.offset + ETA + 5], d3);
      drift[6 * a] = d3[0]; drift[6 * a + 1] = d3[1]; drift[6 * a + 5] = d3[2];
    });
    if (driftShare !== 'relative') return;
    let mx = 0, my = 0, fx = 0, fy = 0;
    ms.forEach((m, a) => { const M = system.bodies[m.k].model!.M; mx += M[0]; my += M[7]; fx += drift[6 * a]; fy += drift[6 * a + 1]; });
    ms.forEach((m, a) => { const M = system.bodies[m.k].model!.M; drift[6 * a] -= (fx * M[0]) / mx; drift[6 * a + 1] -= (fy * M[7]) / my; drift[6 * a + 5] = 0; });
  };
  const residual = (xs: Float64Array, out: Float64Array): void => {
    relaxLines(xs);
    system.derivativeAt(time, xs, dx);
    driftAt(xs);
    ms.forEach((m, a) => {
      const M = system.bodies[m.k].model!.M;
      // Force units: M nu_dot (the body's own mass matrix), so that the step is scaled as a stiffness solve.
      for (let i = 0; i < 6; i++) { let s = 0; for (let j = 0; j < 6; j++) s += M[i * 6 + j] * dx[m.offset + NU + j]; out[6 * a + i] = s + drift[6 * a + i]; }
    });
    if (predicted) {
      const keep = Float64Array.from(x);
      x.set(xs);
      cycle();
      loadOf(stateless, xs, Fat, false);
      x.set(keep);
      for (let j = 0; j < n6; j++) out[j] += Fmean[j] - Fat[j];
    }
  };
  const steps = new Float64Array(n6);
  for (let a = 0; a < N; a++) for (let i = 0; i < 6; i++) steps[6 * a + i] = i < 3 ? FD_POSITION_M : FD_ANGLE_RAD;
  const r = new Float64Array(n6), rp = new Float64Array(n6), rm = new Float64Array(n6), J = new Float64Array(n6 * n6);
  const start = Float64Array.from(x);
  const solveSlowState = (): boolean => {
    const xs = Float64Array.from(x);
    let ok = false;
    for (let it = 0; it < 30 && !ok; it++) {
      residual(xs, r);
      for (let c = 0; c < n6; c++) {
        const at = ms[Math.floor(c / 6)].offset + ETA + (c % 6), h = steps[c], keep = xs[at];
        xs[at] = keep + h; residual(xs, rp);
        xs[at] = keep - h; residual(xs, rm);
        xs[at] = keep;
        for (let rI = 0; rI < n6; rI++) J[rI * n6 + c] = (rp[rI] - rm[rI]) / (2 * h);
      }
      const step = dampedStep(J, r, n6);
      if (!step) break;
      let big = 0;
      for (let c = 0; c < n6; c++) big = Math.max(big, Math.abs(step[c]) / (c % 6 < 3 ? 1 : 0.1));
      const scale = big > 0.5 ? 0.5 / big : 1;
      for (let c = 0; c < n6; c++) xs[ms[Math.floor(c / 6)].offset + ETA + (c % 6)] -= scale * step[c];
      if (big * scale < 1e-7) ok = true;
    }
    let shift = 0;
    for (const m of ms) for (let i = 0; i < 3; i++) shift = Math.max(shift, Math.abs(xs[m.offset + ETA + i] - start[m.offset + ETA + i]));
    if (!ok || !(shift <= MAX_EQUILIBRIUM_SHIFT_M)) return false;
    for (const m of ms) for (let i = 0; i < 6; i++) x[m.offset + ETA + i] = xs[m.offset + ETA + i];
    return true;
  };

  // --- The connections' tangent stiffness and damping at the poses in x (body axes at the slow heading).
  const Fp = new Float64Array(n6), Fm = new Float64Array(n6);
  const tangent = (list: readonly Connection[], K: Float64Array, B: Float64Array): void => {
    const lines = list.some((c) => c.stateCount > 0);
    setSlowHeadings();
    ms.forEach((m, b) => {
      const psi = x[m.offset + ETA + 5], cp = cos(psi), sp = sin(psi), o = m.offset;
      for (let d = 0; d < 6; d++) {
        const col = 6 * b + d;
        // Displacement xi_d in the body's axes at its slow heading: surge and sway turned to NED.
        const move = (sign: number, h: number): void => displaceInSlowAxes(x, o + ETA, d, sign * h, cp, sp);
        const h = d < 3 ? FD_POSITION_M : FD_ANGLE_RAD;
        const keep = Float64Array.from(x.subarray(o + ETA, o + ETA + 6));
        move(1, h); loadOf(list, x, rp, lines, Fp); x.set(keep, o + ETA);
        move(-1, h); loadOf(list, x, rm, lines, Fm); x.set(keep, o + ETA);
        for (let rI = 0; rI < n6; rI++) K[rI * n6 + col] = -(Fp[rI] - Fm[rI]) / (2 * h);
        const hv = d < 3 ? FD_VELOCITY_M_S : FD_RATE_RAD_S, v = o + NU + d;
        x[v] = hv; loadOf(list, x, rp, false, Fp);
        x[v] = -hv; loadOf(list, x, rm, false, Fm);
        x[v] = 0;
        for (let rI = 0; rI < n6; rI++) B[rI * n6 + col] = -(Fp[rI] - Fm[rI]) / (2 * hv);
      }
    });
  };
  const K = new Float64Array(n6 * n6), B = new Float64Array(n6 * n6), Ks = new Float64Array(n6 * n6), Bs = new Float64Array(n6 * n6);
  const solver = new CoupledSolver(ms, K, B);
  const linear = new CoupledSolver(ms, new Float64Array(n6 * n6), new Float64Array(n6 * n6));
  const g0 = new Float64Array(2 * n6), g1 = new Float64Array(2 * n6), Jr = new Float64Array(4 * n6 * n6), Ji = new Float64Array(4 * n6 * n6);
  const u = new Float64Array(2 * n6), du = new Float64Array(2 * n6), dui = new Float64Array(2 * n6);
  /** G(X) = (Z_bodies + Z_lines) X - F1(X) - F_exc, re then im, for X in Xr, Xi (the linear system assembled in `linear`). */
  const hbResidual = (out: Float64Array): void => {
    cycle();
    const zr = linear.zr, zi = linear.zi, fr = linear.fr, fi = linear.fi;
    for (let p = 0; p < n6; p++) {
      let sr = -F1r[p] - fr[p], si = -F1i[p] - fi[p];
      for (let q = 0; q < n6; q++) {
        const ar = zr[p * n6 + q], ai = zi[p * n6 + q];
        sr += ar * Xr[q] - ai * Xi[q];
        si += ar * Xi[q] + ai * Xr[q];
      }
      out[p] = sr; out[n6 + p] = si;
    }
  };
  const norm = (v: Float64Array): number => { let s = 0; for (let j = 0; j < v.length; j++) s += v[j] * v[j]; return Math.sqrt(s); };
  /**
   * Harmonic balance of the hawsers and fenders for the sea relative to body t at heading psi:
   * the response X whose first-order equations hold with the stateless connections' exact first
   * harmonic over the cycle of the motion it predicts (their mean goes to the slow state):
   *   (Z_bodies + Z_lines) X = F_exc + F1(X)
   * (damped Newton, finite-difference Jacobian, from the tangent solution). Leaves X in Xr, Xi;
   * true when it converged (else the tangent solution).
   */
  const balance = (t: number, psi: number): boolean => {
    solver.solve(t, 0, psi, x, null, null, Xr, Xi);
    if (!hb) return true;
    const tr = Float64Array.from(Xr), ti = Float64Array.from(Xi);
    // The stateless connections' tangent out of the linear part (they enter through F1).
    for (let p = 0; p < n6 * n6; p++) { linear.K[p] = K[p] - Ks[p]; linear.B[p] = B[p] - Bs[p]; }
    linear.assemble(t, 0, psi, x);
    hbResidual(g0);
    let size = norm(g0);
    const scale = norm(linear.fr) + norm(linear.fi);
    for (let it = 0; it < 40; it++) {
      if (size <= 1e-9 * scale) return true;
      let xn = 0;
      for (let j = 0; j < n6; j++) xn = Math.max(xn, Math.abs(Xr[j]), Math.abs(Xi[j]));
      const h = 1e-6 * Math.max(xn, 1e-3);
      for (let j = 0; j < n6; j++) { u[j] = Xr[j]; u[n6 + j] = Xi[j]; }
      for (let c = 0; c < 2 * n6; c++) {
        const keep = u[c];
        const set = (v: number): void => { if (c < n6) Xr[c] = v; else Xi[c - n6] = v; };
        set(keep + h); hbResidual(g1); set(keep);
        for (let rI = 0; rI < 2 * n6; rI++) Jr[rI * 2 * n6 + c] = (g1[rI] - g0[rI]) / h;
      }
      for (let j = 0; j < 2 * n6; j++) { du[j] = -g0[j]; dui[j] = 0; }
      Ji.fill(0);
      if (!solveComplexN(Jr, Ji, du, dui, 2 * n6)) break;
      // Backtracking on |G|.
      let lambda = 1, accepted = false;
      for (let ls = 0; ls < 12; ls++) {
        for (let j = 0; j < n6; j++) { Xr[j] = u[j] + lambda * du[j]; Xi[j] = u[n6 + j] + lambda * du[n6 + j]; }
        hbResidual(g1);
        const s1 = norm(g1);
        if (s1 < size) { size = s1; g0.set(g1); accepted = true; break; }
        lambda *= 0.5;
      }
      if (!accepted) { for (let j = 0; j < n6; j++) { Xr[j] = u[j]; Xi[j] = u[n6 + j]; } break; }
    }
    if (size <= 1e-6 * scale) return true;
    Xr.set(tr); Xi.set(ti);
    return false;
  };

  let equilibrium = solveSlowState();
  if (!equilibrium && driftShare === 'full') { driftShare = 'relative'; equilibrium = solveSlowState(); }
  if (!equilibrium && driftShare === 'relative') { driftShare = 'none'; equilibrium = solveSlowState(); }
  let balanced = true;
  tangent(conns, K, B); tangent(stateless, Ks, Bs);
  if (hb) {
    // The slow state with the predicted motion (the hawsers' and fenders' mean over the cycle), alternated with the balance.
    // (Relaxed by half: the mean state and the response feed each other back.)
    for (let outer = 0; outer < 16; outer++) {
      const before = Float64Array.from(x);
      balanced = balance(0, x[ms[0].offset + ETA + 5]);
      predicted = true;
      const ok = solveSlowState();
      predicted = false;
      if (!ok) { equilibrium = false; break; }
      let moved = 0;
      for (let j = 0; j < x.length; j++) { moved = Math.max(moved, Math.abs(x[j] - before[j])); x[j] = before[j] + 0.5 * (x[j] - before[j]); }
      tangent(conns, K, B); tangent(stateless, Ks, Bs);
      if (moved < 1e-4) break;
    }
  }
  const poses = new Float64Array(n6);
  ms.forEach((m, a) => { for (let i = 0; i < 6; i++) poses[6 * a + i] = x[m.offset + ETA + i]; });

  // --- The dynamic lines' inertia, added mass and drag (the tangent K has their quasi-static
  // stiffness): Z += -G^T (H(omega) - H(0)) G per line, the drag linearised by harmonic balance
  // on the response it gives (LineDynamics).
  const dynamics = LineDynamics.make(system, ms, x, conns, relaxLines);
  let dragIterations = 0;
  if (dynamics) {
    solver.correction = linear.correction = (w) => dynamics.correction(w);
    dragIterations = dynamics.linearise((i, psi, br, bi) => solver.solve(0, i, psi, x, null, null, br, bi), ms[0].layer.sea, x[ms[0].offset + ETA + 5], n6);
  }

  // --- The coupled RAOs of every body on its own grid.
  for (let t = 0; t < N; t++) {
    const target = ms[t].layer, n = target.sea.n, nG = target.frameHeadingCount();
    const re = new Float64Array(n * nG * 6), im = new Float64Array(n * nG * 6);
    for (let i = 0; i < n; i++) {
      for (let g = 0; g < nG; g++) {
        const psi = target.frameHeadingAt(i, g);
        // The balance where the body heads now (within HB_HEADING_SPAN of its slow heading: the
        // headings the table is read at unless the system turns); the tangent elsewhere.
        const near = Math.abs(atan2(sin(psi - x[ms[t].offset + ETA + 5]), cos(psi - x[ms[t].offset + ETA + 5]))) <= HB_HEADING_SPAN;
        if (hb && near) { if (!balance(t, psi)) balanced = false; } else solver.solve(t, i, psi, x, null, null, Xr, Xi);
        for (let d = 0; d < 6; d++) { re[(i * nG + g) * 6 + d] = Xr[6 * t + d]; im[(i * nG + g) * 6 + d] = Xi[6 * t + d]; }
      }
    }
    target.useFrameRaos(re, im);
  }
  // --- The validity of the first-order prediction: a fender or hawser that opens and closes (goes
  // slack and taut) within the predicted cycle (a regular sea: the balance's motion at the first
  // body's slow heading) makes the motion vibro-impact, which no first-order prediction follows.
  const cycling: ContactCycling[] = [];
  if (regular && sea0.amplitude[0] > 0 && stateless.length > 0) {
    const psi0 = x[ms[0].offset + ETA + 5];
    if (!hb || !balance(0, psi0)) solver.solve(0, 0, psi0, x, null, null, Xr, Xi);
    const open = new Int32Array(stateless.length);
    for (let q = 0; q < CYCLE_CHECK_SAMPLES; q++) {
      setPhase((2 * Math.PI * q) / CYCLE_CHECK_SAMPLES);
      system.fillKinematics(xq);
      stateless.forEach((c, j) => {
        c.evaluate(system.kinematics, xq, null);
        if (c instanceof Fender ? !(c.compression > 0) : c instanceof Hawser ? !(c.tension > 0) : false) open[j]++;
      });
    }
    stateless.forEach((c, j) => {
      if (open[j] > 0 && open[j] < CYCLE_CHECK_SAMPLES && (c instanceof Fender || (c instanceof Hawser && !c.parted))) cycling.push({ name: c.name, kind: c.kind, openFraction: open[j] / CYCLE_CHECK_SAMPLES });
    });
  } else if (!regular && stateless.length > 0) {
    // An irregular sea (the tangent): each contact's gap or stretch c (fender compression, hawser
    // stretch d - L0) linearised at the slow state, its first-order motion Gaussian with
    // sigma^2 = sum_i a_i^2 |g . X_i|^2 / 2, open (c < 0) a share Phi(-c0 / sigma) of the time.
    const gap = (c: Connection): number => (c instanceof Fender ? c.compression : c instanceof Hawser ? c.distance - c.def.length : NaN);
    const c0 = new Float64Array(stateless.length), g = stateless.map(() => new Float64Array(n6));
    system.fillKinematics(x);
    stateless.forEach((c, j) => { c.evaluate(system.kinematics, x, null); c0[j] = gap(c); });
    ms.forEach((m, b) => {
      const psi = x[m.offset + ETA + 5], cp = cos(psi), sp = sin(psi), o = m.offset;
      for (let d = 0; d < 6; d++) {
        const h = d < 3 ? FD_POSITION_M : FD_ANGLE_RAD, keep = Float64Array.from(x.subarray(o + ETA, o + ETA + 6));
        const at = (sign: number): number[] => {
          displaceInSlowAxes(x, o + ETA, d, sign * h, cp, sp);
          system.fillKinematics(x);
          const out = stateless.map((c) => { c.evaluate(system.kinematics, x, null); return gap(c); });
          x.set(keep, o + ETA);
          return out;
        };
        const up = at(1), down = at(-1);
        stateless.forEach((_, j) => { g[j][6 * b + d] = (up[j] - down[j]) / (2 * h); });
      }
    });
    const var2 = new Float64Array(stateless.length), psi0 = x[ms[0].offset + ETA + 5];
    for (let i = 0; i < sea0.n; i++) {
      const a = sea0.amplitude[i];
      if (!(a > 0)) continue;
      solver.solve(0, i, psi0, x, null, null, Xr, Xi);
      stateless.forEach((_, j) => {
        let sr = 0, si = 0;
        for (let q = 0; q < n6; q++) { sr += g[j][q] * Xr[q]; si += g[j][q] * Xi[q]; }
        var2[j] += (a * a * (sr * sr + si * si)) / 2;
      });
    }
    stateless.forEach((c, j) => {
      const sigma = Math.sqrt(var2[j]);
      if (!(sigma > 0) || !Number.isFinite(c0[j]) || (c instanceof Hawser && c.parted)) return;
      const share = normalCdf(-c0[j] / sigma);
      if (share >= IRREGULAR_OPEN_MIN && share <= 1 - IRREGULAR_OPEN_MIN) cycling.push({ name: c.name, kind: c.kind, openFraction: share });
    });
  }
  const warnings: ModelWarning[] = [];
  if (cycling.length > 0) {
    const T = (2 * Math.PI) / sea0.omega[0], towards = ((sea0.direction[0] * 180) / Math.PI + 360) % 360;
    const list = cycling.map((c) => `${c.kind} '${c.name}' ${c.kind === 'fender' ? 'open' : 'slack'} ${(100 * c.openFraction).toFixed(0)} % of the ${regular ? 'cycle' : 'time'}`).join(', ');
    const what = regular
      ? `in the regular sea (${Number(sea0.amplitude[0].toPrecision(3))} m, ${Number(T.toPrecision(3))} s, towards ${towards.toFixed(0)} deg) the predicted motion opens and closes ${list}`
      : `in the irregular sea (${sea0.n} components) the predicted first-order motion (Gaussian, about the calm slow state) opens and closes ${list}`;
    warnings.push({
      code: 'frame.contact_cycling',
      message: `seakeeping frame: ${what}. ` +
        'The motion is then vibro-impact, outside the validity of the first-order prediction the frame removes (harmonic balance or tangent): with the drift model off such systems were measured to keep a spurious mean load of up to 48 % of the physical drift (quay-barge in every sea, side-by-side in its own 6 s sea and at 4.5 s oblique; below 1 % in side-by-side\'s 4.5 s beam sea, where the balance still follows the motion; docs/hydrodynamics.md §4.6).',
    });
  }

  relaxLines(x0);
  system.kinematics.load.fill(0);
  for (const c of system.connections) c.warnings.splice(0);
  return { bodies: ms.map((m) => m.k), poses, equilibrium, K, B, harmonicBalance: hb, balanced, lineDynamics: dynamics ? { lines: dynamics.lines.length, dragIterations } : null, cycling, warnings };
}

/** Drag linearisation's iterations at most, and its convergence (largest relative change of a node's c_eq). */
const DRAG_ITERATIONS = 30;
const DRAG_TOLERANCE = 1e-3;
/** Components used for an irregular sea's drag linearisation at most (every k-th; all for the correction itself). */
const DRAG_COMPONENTS = 24;

/**
 * The dynamic lines of a system in the coupled frame (docs/hydrodynamics.md §4.6): each line's
 * end impedance H(omega) (connections/lineImpedance.ts) about its static shape at the slow state,
 * mapped to the members' slow axes by G (end displacement from the body motion, u = xi_t +
 * theta x arm, turned to NED), its frequency-dependent part -G^T (H(omega) - H(0)) G added to the
 * system's Z (the quasi-static part H(0) is in the tangent K already).
 */
class LineDynamics {
  private readonly cache = new Map<number, { re: Float64Array; im: Float64Array }>();
  private readonly H0r: Float64Array[];
  private readonly H0i: Float64Array[];
  private constructor(readonly lines: readonly LineImpedance[], private readonly G: readonly Float64Array[], private readonly n6: number) {
    this.H0r = lines.map(() => new Float64Array(36)); this.H0i = lines.map(() => new Float64Array(36));
    lines.forEach((l, j) => l.endImpedance(0, this.H0r[j], this.H0i[j]));
  }

  static make(system: BodySystem, ms: readonly Member[], x: Float64Array, conns: readonly Connection[], relax: (xs: Float64Array) => void): LineDynamics | null {
    const own = conns.filter((c): c is LineConnection => c instanceof LineConnection && !c.parted && c.ends.some((e) => ms.some((m) => m.k === e.body)));
    if (own.length === 0) return null;
    const n6 = 6 * ms.length;
    relax(x);
    const kin = system.kinematics;
    for (const c of own) c.evaluate(kin, x, null);
    const lines = own.map((c) => new LineImpedance(c.line));
    const G = own.map((c) => {
      const g = new Float64Array(6 * n6);
      c.ends.forEach((e, end) => {
        const a = ms.findIndex((m) => m.k === e.body);
        if (a < 0) return;
        const k = e.body, R = kin.R, r = 9 * k, p = e.point;
        const arm = [0, 1, 2].map((i) => R[r + 3 * i] * p[0] + R[r + 3 * i + 1] * p[1] + R[r + 3 * i + 2] * p[2]);
        const psi = x[ms[a].offset + ETA + 5], cp = cos(psi), sp = sin(psi);
        const Rz = [cp, -sp, 0, sp, cp, 0, 0, 0, 1];
        // -S(arm) Rz: the rotation's displacement theta x arm = -arm x theta.
        const S = [0, -arm[2], arm[1], arm[2], 0, -arm[0], -arm[1], arm[0], 0];
        for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) {
          let sr = 0;
          for (let q = 0; q < 3; q++) sr -= S[3 * i + q] * Rz[3 * q + j];
          g[(3 * end + i) * n6 + 6 * a + j] = Rz[3 * i + j];
          g[(3 * end + i) * n6 + 6 * a + 3 + j] = sr;
        }
      });
      return g;
    });
    relax(x);
    return new LineDynamics(lines, G, n6);
  }

  /** -sum G^T (H(omega) - H(0)) G (n6 x n6, re/im), cached per omega until the drag changes. */
  correction(omega: number): { re: Float64Array; im: Float64Array } {
    let c = this.cache.get(omega);
    if (c) return c;
    const n6 = this.n6, re = new Float64Array(n6 * n6), im = new Float64Array(n6 * n6);
    const Hr = new Float64Array(36), Hi = new Float64Array(36), Tr = new Float64Array(6 * n6), Ti = new Float64Array(6 * n6);
    this.lines.forEach((l, j) => {
      l.endImpedance(omega, Hr, Hi);
      const G = this.G[j], H0r = this.H0r[j], H0i = this.H0i[j];
      // T = (H - H0) G (6 x n6), then re/im -= G^T T.
      for (let r = 0; r < 6; r++) for (let q = 0; q < n6; q++) {
        let sr = 0, si = 0;
        for (let k = 0; k < 6; k++) { const gk = G[k * n6 + q]; sr += (Hr[r * 6 + k] - H0r[r * 6 + k]) * gk; si += (Hi[r * 6 + k] - H0i[r * 6 + k]) * gk; }
        Tr[r * n6 + q] = sr; Ti[r * n6 + q] = si;
      }
      for (let p = 0; p < n6; p++) for (let q = 0; q < n6; q++) {
        let sr = 0, si = 0;
        for (let k = 0; k < 6; k++) { const gk = G[k * n6 + p]; sr += gk * Tr[k * n6 + q]; si += gk * Ti[k * n6 + q]; }
        re[p * n6 + q] -= sr; im[p * n6 + q] -= si;
      }
    });
    c = { re, im };
    this.cache.set(omega, c);
    return c;
  }

  /**
   * The drag's harmonic balance: solve the coupled response to the sea (body 0 at its slow heading
   * psi) with the lines' current equivalent drag, take each node's velocity amplitude from it,
   * set the drag from those, until it settles. Returns the iterations taken.
   */
  linearise(solve: (i: number, psi: number, br: Float64Array, bi: Float64Array) => void, sea: { n: number; omega: Float64Array; amplitude: Float64Array }, psi: number, n6: number): number {
    const regular = sea.n === 1;
    const stride = Math.max(1, Math.ceil(sea.n / DRAG_COMPONENTS));
    const Xr = new Float64Array(n6), Xi = new Float64Array(n6), uEr = new Float64Array(6), uEi = new Float64Array(6);
    const vn = this.lines.map((l) => new Float64Array(l.nodes)), vt = this.lines.map((l) => new Float64Array(l.nodes));
    for (let it = 1; it <= DRAG_ITERATIONS; it++) {
      vn.forEach((v) => v.fill(0)); vt.forEach((v) => v.fill(0));
      for (let i = 0; i < sea.n; i += stride) {
        if (!(sea.amplitude[i] > 0)) continue;
        solve(i, psi, Xr, Xi);
        this.lines.forEach((l, j) => {
          const G = this.G[j];
          for (let r = 0; r < 6; r++) {
            let sr = 0, si = 0;
            for (let q = 0; q < n6; q++) { sr += G[r * n6 + q] * Xr[q]; si += G[r * n6 + q] * Xi[q]; }
            uEr[r] = sr; uEi[r] = si;
          }
          l.addVelocity(sea.omega[i], sea.amplitude[i] * Math.sqrt(stride), uEr, uEi, vn[j], vt[j]);
        });
      }
      let change = 0;
      this.lines.forEach((l, j) => { change = Math.max(change, l.setDrag(vn[j], vt[j], regular)); });
      this.cache.clear();
      if (change < DRAG_TOLERANCE) return it;
    }
    return DRAG_ITERATIONS;
  }
}

/**
 * Moves the pose at x[e..e+5] by h along DOF d of the slow axes (cp, sp: the slow heading's cosine
 * and sine): surge and sway turned to NED, the others as they are (the finite differences' step).
 */
function displaceInSlowAxes(x: Float64Array, e: number, d: number, h: number, cp: number, sp: number): void {
  if (d === 0) { x[e] += cp * h; x[e + 1] += sp * h; }
  else if (d === 1) { x[e] -= sp * h; x[e + 1] += cp * h; }
  else x[e + d] += h;
}

/** Solves (J^T J + mu diag(J^T J)) s = J^T r (Levenberg-Marquardt, tiny mu: the free rigid modes of a system have no stiffness). */
function dampedStep(J: Float64Array, r: Float64Array, n: number): Float64Array | null {
  const A = new Float64Array(n * n), b = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) { let s = 0; for (let k = 0; k < n; k++) s += J[k * n + i] * J[k * n + j]; A[i * n + j] = s; }
    let s = 0; for (let k = 0; k < n; k++) s += J[k * n + i] * r[k]; b[i] = s;
  }
  let top = 0;
  for (let i = 0; i < n; i++) top = Math.max(top, A[i * n + i]);
  if (!(top > 0)) return null;
  for (let i = 0; i < n; i++) A[i * n + i] += 1e-10 * A[i * n + i] + 1e-14 * top;
  const zi = new Float64Array(n * n), bi = new Float64Array(n);
  return solveComplexN(A, zi, b, bi, n) ? b : null;
}

/** Solves Z x = b in place (complex n x n, Gaussian elimination with partial pivoting; Z overwritten). False when singular. */
export function solveComplexN(zr: Float64Array, zi: Float64Array, br: Float64Array, bi: Float64Array, n: number): boolean {
  for (let c = 0; c < n; c++) {
    let p = c, best = -1;
    for (let r = c; r < n; r++) { const m = Math.abs(zr[r * n + c]) + Math.abs(zi[r * n + c]); if (m > best) { best = m; p = r; } }
    if (!(best > 0)) { br.fill(0); bi.fill(0); return false; }
    if (p !== c) {
      for (let j = 0; j < n; j++) {
        let t = zr[c * n + j]; zr[c * n + j] = zr[p * n + j]; zr[p * n + j] = t;
        t = zi[c * n + j]; zi[c * n + j] = zi[p * n + j]; zi[p * n + j] = t;
      }
      let t = br[c]; br[c] = br[p]; br[p] = t;
      t = bi[c]; bi[c] = bi[p]; bi[p] = t;
    }
    const pr = zr[c * n + c], pi = zi[c * n + c], pd = pr * pr + pi * pi;
    for (let r = c + 1; r < n; r++) {
      const ar = zr[r * n + c], ai = zi[r * n + c];
      const fr = (ar * pr + ai * pi) / pd, fi = (ai * pr - ar * pi) / pd;
      if (fr === 0 && fi === 0) continue;
      for (let j = c; j < n; j++) {
        const xr = zr[c * n + j], xi = zi[c * n + j];
        zr[r * n + j] -= fr * xr - fi * xi;
        zi[r * n + j] -= fr * xi + fi * xr;
      }
      const xr = br[c], xi = bi[c];
      br[r] -= fr * xr - fi * xi;
      bi[r] -= fr * xi + fi * xr;
    }
  }
  for (let r = n - 1; r >= 0; r--) {
    let sr = br[r], si = bi[r];
    for (let j = r + 1; j < n; j++) {
      const ar = zr[r * n + j], ai = zi[r * n + j], xr = br[j], xi = bi[j];
      sr -= ar * xr - ai * xi;
      si -= ar * xi + ai * xr;
    }
    const pr = zr[r * n + r], pi = zi[r * n + r], pd = pr * pr + pi * pi;
    br[r] = (sr * pr + si * pi) / pd;
    bi[r] = (si * pr - sr * pi) / pd;
  }
  return true;
}

/**
 * The coupled first-order response of the members to component i with body t at heading psi (the
 * others turned with it, relative headings and positions kept), phased at body t's position:
 * every body's block as its own frame takes it, plus the connections' K + i omega B and an
 * optional complex correction (the harmonic balance's).
 */
class CoupledSolver {
  private readonly n6: number;
  /** The last assembled system and right-hand side (assemble). */
  readonly zr: Float64Array;
  readonly zi: Float64Array;
  readonly fr: Float64Array;
  readonly fi: Float64Array;
  private readonly A = new Float64Array(36);
  private readonly Bw = new Float64Array(36);
  private readonly cache: Map<number, { re: Float64Array; im: Float64Array }>[];
  /** A frequency-dependent addition to Z (the dynamic lines' inertia and drag: LineDynamics), or null. */
  correction: ((omega: number) => { re: Float64Array; im: Float64Array } | null) | null = null;
  constructor(private readonly ms: readonly Member[], readonly K: Float64Array, readonly B: Float64Array) {
    this.n6 = 6 * ms.length;
    this.zr = new Float64Array(this.n6 * this.n6); this.zi = new Float64Array(this.n6 * this.n6);
    this.fr = new Float64Array(this.n6); this.fi = new Float64Array(this.n6);
    this.cache = ms.map(() => new Map());
  }

  private excitation(a: number, psi: number): { re: Float64Array; im: Float64Array } {
    let e = this.cache[a].get(psi);
    if (!e) {
      const layer = this.ms[a].layer;
      e = { re: new Float64Array(6 * layer.sea.n), im: new Float64Array(6 * layer.sea.n) };
      layer.excitationAt(psi, e.re, e.im);
      this.cache[a].set(psi, e);
    }
    return e;
  }

  solve(t: number, i: number, psi: number, x: Float64Array, corrR: Float64Array | null, corrI: Float64Array | null, br: Float64Array, bi: Float64Array): void {
    this.assemble(t, i, psi, x);
    const n6 = this.n6, zr = Float64Array.from(this.zr), zi = Float64Array.from(this.zi);
    if (corrR && corrI) for (let p = 0; p < n6 * n6; p++) { zr[p] += corrR[p]; zi[p] += corrI[p]; }
    br.set(this.fr); bi.set(this.fi);
    solveComplexN(zr, zi, br, bi, n6);
  }

  /** Z (zr, zi) and the excitation (fr, fi) of the problem solve() solves. */
  assemble(t: number, i: number, psi: number, x: Float64Array): void {
    const br = this.fr, bi = this.fi;
    const ms = this.ms, N = ms.length, n6 = this.n6, zr = this.zr, zi = this.zi, A = this.A, Bw = this.Bw;
    const sea = ms[t].layer.sea, w = sea.omega[i], k = sea.k[i], cb = sea.cosDir[i], sb = sea.sinDir[i];
    const pose = (a: number, j: number): number => x[ms[a].offset + ETA + j];
    const turn = psi - pose(t, 5), ct = cos(turn), st = sin(turn);
    const r2 = SLOW_MODE_RATIO * SLOW_MODE_RATIO;
    zr.fill(0); zi.fill(0);
    for (let a = 0; a < N; a++) {
      const fs = ms[a].layer.frameSystem!, body = fs.body;
      fs.radiationAt(i, A, Bw);
      const M = body.rigidBodyMass, D = body.damping, C = body.stiffness;
      const Ks = body.slowStiffness ?? null, Bs = body.slowDamping ?? null;
      let slow = Ks !== null || Bs !== null;
      if (Ks !== null) for (const j of [0, 7, 35]) if (w * w * (M[j] + A[j]) < r2 * Ks[j]) slow = false;
      for (let p = 0; p < 6; p++) for (let q = 0; q < 6; q++) {
        const s = p * 6 + q, z = (6 * a + p) * n6 + 6 * a + q;
        zr[z] = C[s] - w * w * (M[s] + A[s]) + (slow && Ks !== null ? Ks[s] : 0);
        zi[z] = w * (Bw[s] + D[s] + (slow && Bs !== null ? Bs[s] : 0));
      }
      // Body a's excitation at its heading (turned with body t's), phased at its position relative
      // to body t's (the offset turned with it): e^{-i k (dx cos beta + dy sin beta)}.
      const e = this.excitation(a, pose(a, 5) + turn);
      const ox = pose(a, 0) - pose(t, 0), oy = pose(a, 1) - pose(t, 1);
      const dxT = ct * ox - st * oy, dyT = st * ox + ct * oy;
      const ph = -k * (dxT * cb + dyT * sb), cph = cos(ph), sph = sin(ph);
      for (let d = 0; d < 6; d++) {
        const xr = e.re[6 * i + d], xi = e.im[6 * i + d];
        br[6 * a + d] = xr * cph - xi * sph;
        bi[6 * a + d] = xr * sph + xi * cph;
      }
    }
    const K = this.K, Bc = this.B;
    for (let p = 0; p < n6 * n6; p++) { zr[p] += K[p]; zi[p] += w * Bc[p]; }
    const dz = this.correction ? this.correction(w) : null;
    if (dz) for (let p = 0; p < n6 * n6; p++) { zr[p] += dz.re[p]; zi[p] += dz.im[p]; }
  }
}
