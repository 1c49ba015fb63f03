/**
 * Quasi-static elastic catenary of one mooring line with seabed contact and seabed friction:
 * the Jonkman (2007) equations as used by FAST v7, MoorPy, MoorDyn and MAP++
 * (docs/mooring.md, notes/mooring.md Sec. 3). One set of equations covers every regime:
 *
 *   hanging_slack                L >= XF + L_hang: the line hangs vertically and lies slack (HF = 0)
 *   seabed_contact               part of the line on the seabed, anchor tension HA > 0
 *   seabed_contact_anchor_slack  friction absorbs all of H before the anchor (HA = 0, CB > 0)
 *   suspended                    no seabed contact, the line lifts the anchor (VA > 0)
 *   taut                         suspended and stretched: chord >= unstretched length
 *
 * 2-D frame: anchor at (0, 0) on the seabed, fairlead at (XF, ZF), ZF > 0 up. HF, VF > 0 are the
 * tension components at the fairlead (the line pulls the fairlead toward the anchor and down);
 * HA, VA at the anchor (VA > 0: the line pulls the anchor up).
 *
 * Unknowns (HF, VF); Newton with the analytic Jacobian J = d(XF, ZF)/d(HF, VF), backtracking and
 * positivity guards. The stiffness K = J^-1 comes out of the last iteration at no cost. Nothing
 * here allocates after set-up; the result object is owned (and reused) by the caller and doubles
 * as the warm start.
 */

import type { ValidationIssue } from '../scenario/paramSpec.ts';
import { asinh, asinhInto, atanh, exp, hypot, hypotInto, log, log1p, sinh, tanh } from '../math/detmath.ts';

export type CatenaryRegime =
  | 'invalid'
  | 'hanging_slack'
  | 'seabed_contact'
  | 'seabed_contact_anchor_slack'
  | 'suspended'
  | 'taut';

/** MoorPy's ProfileType for each regime (for comparisons with MoorPy output). */
export const MOORPY_PROFILE_TYPE: Readonly<Record<CatenaryRegime, number>> = {
  invalid: -1,
  hanging_slack: 4,
  seabed_contact: 2,
  seabed_contact_anchor_slack: 3,
  suspended: 1,
  taut: 1,
};

/** The solved state of one line. Create with createCatenaryResult(); solveCatenary() fills it. */
export interface CatenaryResult {
  /** Inputs of the last solve (so the profile can be drawn from the result alone). */
  xf: number;
  zf: number;
  length: number;
  w: number;
  ea: number;
  cb: number;
  /** Fairlead tension components and magnitude (N). */
  hf: number;
  vf: number;
  tension: number;
  /** Anchor tension components and magnitude (N). */
  ha: number;
  va: number;
  anchorTension: number;
  /** VA > 0: the line pulls the anchor up (drag anchors do not tolerate it). */
  anchorUplift: boolean;
  /** Unstretched length lying on the seabed (m). */
  seabedLength: number;
  regime: CatenaryRegime;
  /** Newton iterations of the last solve (all attempts together). */
  iterations: number;
  /** False when the last solve failed: the forces are then the last good answer (or 0). */
  converged: boolean;
  /** Why the last solve failed ('' when converged). */
  reason: string;
  /** True once any solve succeeded: the forces are a valid (possibly stale) answer. */
  hasSolution: boolean;
  /** Fairlead stiffness K = J^-1, row-major [dHF/dXF, dHF/dZF, dVF/dXF, dVF/dZF] (N/m). */
  readonly stiffness: Float64Array;
}

export function createCatenaryResult(): CatenaryResult {
  return {
    xf: 0, zf: 0, length: 0, w: 0, ea: 0, cb: 0,
    hf: 0, vf: 0, tension: 0, ha: 0, va: 0, anchorTension: 0, anchorUplift: false,
    seabedLength: 0, regime: 'invalid', iterations: 0, converged: false,
    reason: 'not solved yet', hasSolution: false, stiffness: new Float64Array(4),
  };
}

/** Copies every field of src into dst (no allocation). */
export function copyCatenaryResult(dst: CatenaryResult, src: CatenaryResult): CatenaryResult {
  dst.xf = src.xf; dst.zf = src.zf; dst.length = src.length; dst.w = src.w; dst.ea = src.ea; dst.cb = src.cb;
  dst.hf = src.hf; dst.vf = src.vf; dst.tension = src.tension; dst.ha = src.ha; dst.va = src.va;
  dst.anchorTension = src.anchorTension; dst.anchorUplift = src.anchorUplift;
  dst.seabedLength = src.seabedLength; dst.regime = src.regime; dst.iterations = src.iterations;
  dst.converged = src.converged; dst.reason = src.reason; dst.hasSolution = src.hasSolution;
  const k = dst.stiffness, ks = src.stiffness;
  k[0] = ks[0]; k[1] = ks[1]; k[2] = ks[2]; k[3] = ks[3]; // (not set(): a builtin call per copy)
  return dst;
}

// ------------------------------------------------------------------------------------------------
// Tolerances

/** Newton stops when a full step changes HF and VF by less than this fraction of the tension. */
const STEP_RTOL = 1e-11;
/** ...or when the closure error in (XF, ZF) is below this fraction of (L + XF + ZF): rounding level. */
const RESIDUAL_RTOL = 1e-13;
/** A closure error below this fraction is accepted when rounding stops any further decrease. */
const RESIDUAL_ACCEPT_RTOL = 1e-9;
const MAX_ITER_PER_ATTEMPT = 60;
/** A warm start far from the answer (a jump in geometry) gives up early for the cold seed. */
const MAX_ITER_WARM = 12;
const MAX_HALVINGS = 40;
/** HF never goes below this fraction of the line weight W*L (keeps VF/HF finite). */
const HF_FLOOR_FRACTION = 1e-10;
/** XF below this fraction of L is treated as an exactly vertical line (closed form). */
const VERTICAL_XF_FRACTION = 1e-9;
/** A seed with HF above this fraction of EA means 'strongly stretched': use the straight-bar seed. */
const BAR_SEED_EA_FRACTION = 0.05;

// ------------------------------------------------------------------------------------------------
// Residual and Jacobian (Jonkman 2007 Eqs. 2-38..2-39 / notes Sec. 3)

/**
 * asinh(vf/hf) - asinh(va/hf) for vf >= va >= 0 with vf - va = dv, tF = hypot(hf, vf),
 * tA = hypot(hf, va), by asinh(x) - asinh(y) = asinh((x^2 - y^2)/(x sqrt(1+y^2) + y sqrt(1+x^2))):
 * no cancellation when the line is taut (hf >> w L) and no division by hf.
 */
function asinhDifference(vf: number, va: number, dv: number, tF: number, tA: number): number {
  return asinh((dv * (vf + va)) / (vf * tA + va * tF));
}

// Scratch written by evalClosure: [XF_model - XF, ZF_model - ZF, dXF/dHF, dXF/dVF, dZF/dHF, dZF/dVF].
const ev = new Float64Array(6);

/**
 * Model spans minus target spans and J = d(XF, ZF)/d(HF, VF) at (hf, vf), hf > 0, vf > 0.
 * Branch by VF vs W L (C1-continuous at VF = W L). Written in cancellation-free forms:
 * (HF/W)(sqrt(1+v^2) - sqrt(1+va^2)) = L (VF + VA)/(|T_F| + |T_A|).
 */
function evalClosure(hf: number, vf: number, xf: number, zf: number, L: number, w: number, ea: number, cb: number): void {
  const e = EV_IN;
  e[0] = hf; e[1] = vf; e[2] = xf; e[3] = zf; e[4] = L; e[5] = w; e[6] = ea; e[7] = cb;
  evalClosureAt();
}

// Inputs of evalClosureAt: [HF, VF, XF, ZF, L, W, EA, CB]; scratch of its math calls.
const EV_IN = new Float64Array(8);
const EV_TMP = new Float64Array(8);

/**
 * evalClosure with its inputs in EV_IN: the Newton loop's form. Arguments and results of the
 * math calls go through arrays (a double passed to or returned from a call V8 does not inline is
 * boxed: an allocation per call); the operations are evalClosure's, so the bits are the same.
 */
function evalClosureAt(): void {
  const hf = EV_IN[0], vf = EV_IN[1], xf = EV_IN[2], zf = EV_IN[3], L = EV_IN[4], w = EV_IN[5], ea = EV_IN[6], cb = EV_IN[7];
  const m = EV_TMP;
  const wl = w * L;
  // |T| by a plain square root (IEEE-exact, so deterministic): within an ulp of hypot, and the
  // forces here (1e-7 .. 1e12 N) are far from overflow; the iteration's hottest operation.
  const tF = Math.sqrt(hf * hf + vf * vf);
  m[2] = tF;
  if (vf >= wl) {
    // Fully suspended (also taut): Jonkman 2-38 with VA = VF - WL >= 0.
    const va = vf - wl;
    const tA = Math.sqrt(hf * hf + va * va);
    m[3] = tA;
    // asinhDifference(vf, va, wl, tF, tA)
    m[4] = (wl * (vf + va)) / (vf * tA + va * tF);
    asinhInto(m, 5, m, 4);
    const dAsinh = m[5];
    ev[0] = (hf / w) * dAsinh + (hf * L) / ea - xf;
    ev[1] = (L * (vf + va)) / (tF + tA) + (vf * L - 0.5 * w * L * L) / ea - zf;
    const cross = (hf / tF - hf / tA) / w;
    ev[2] = dAsinh / w - (vf / tF - va / tA) / w + L / ea;
    ev[3] = cross;
    ev[4] = cross;
    ev[5] = (vf / tF - va / tA) / w + L / ea;
  } else {
    // Seabed contact: LB = L - VF/W on the seabed; friction CB*W per metre toward the anchor.
    const lb = L - vf / w;
    m[4] = vf / hf;
    asinhInto(m, 5, m, 4);
    const asinhF = m[5];
    let xSpan = lb + (hf / w) * asinhF + (hf * L) / ea;
    let dxdh = asinhF / w - vf / (tF * w) + L / ea;
    let dxdv = (hf / tF - 1) / w;
    if (cb > 0) {
      const fricWeight = cb * w;
      if (hf >= fricWeight * lb) {
        // HA = HF - CB W LB > 0: the whole seabed part is tensioned.
        xSpan -= (fricWeight * lb * lb) / (2 * ea);
        dxdv += (cb * lb) / ea;
      } else {
        // Tension vanishes at xB = LB - HF/(CB W) before the anchor (HA = 0).
        const xb = lb - hf / fricWeight;
        xSpan -= (fricWeight * (lb * lb - xb * xb)) / (2 * ea);
        dxdh -= xb / ea;
        dxdv += hf / (w * ea);
      }
    }
    ev[0] = xSpan - xf;
    ev[1] = (vf * vf) / (w * (tF + hf)) + (vf * vf) / (2 * w * ea) - zf;
    const cross = (hf / tF - 1) / w;
    ev[2] = dxdh;
    ev[3] = dxdv;
    ev[4] = cross;
    ev[5] = vf / (tF * w) + vf / (w * ea);
  }
}

// ------------------------------------------------------------------------------------------------
// Seeds

/** acosh(1 + x) for x >= 0 without cancellation. */
function acosh1p(x: number): number {
  return log1p(x + Math.sqrt(x * (x + 2)));
}

// Seed output: [HF, VF].
const seed = new Float64Array(2);

/**
 * Inextensible seabed-contact catenary (touchdown as origin): f(a) = L - sqrt(h^2 + 2ah)
 * + a acosh(1 + h/a) - d = 0 on (0, a_max], f strictly increasing (notes Sec. 2). Safeguarded
 * Newton-bisection. Returns a.
 */
function solveInextensibleContact(d: number, h: number, L: number, aMax: number): number {
  let lo = 0, hi = aMax;
  let a = Math.min(h, 0.5 * aMax);
  for (let i = 0; i < 100; i++) {
    const root = Math.sqrt(h * h + 2 * a * h);
    const f = L - root + a * acosh1p(h / a) - d;
    if (f > 0) hi = a; else lo = a;
    const df = acosh1p(h / a) - (2 * h) / root;
    let next = a - f / df;
    if (!(next > lo && next < hi) || !Number.isFinite(next)) next = 0.5 * (lo + hi);
    if (Math.abs(next - a) <= 1e-12 * a) return next;
    a = next;
  }
  return a;
}

/** ln(sinh y) - ln y - target, overflow-free. */
function logSinhOverY(y: number, target: number): number {
  return y + log1p(-exp(-2 * y)) - Math.LN2 - log(y) - target;
}

/** Solves sinh(y)/y = r (r > 1) for y > 0: ln(sinh y) - ln y = ln r, increasing in y. */
function solveSinhOverY(r: number): number {
  const target = log(r);
  let lo = 0, hi = 1;
  while (logSinhOverY(hi, target) < 0 && hi < 1e6) { lo = hi; hi *= 2; }
  let y = 0.5 * (lo + hi);
  for (let i = 0; i < 100; i++) {
    const gy = logSinhOverY(y, target);
    if (gy > 0) hi = y; else lo = y;
    const dg = 1 / tanh(y) - 1 / y;
    let next = y - gy / dg;
    if (!(next > lo && next < hi) || !Number.isFinite(next)) next = 0.5 * (lo + hi);
    if (Math.abs(next - y) <= 1e-13 * y) return next;
    y = next;
  }
  return y;
}

/** Straight elastic bar (taut) seed: T0 = max(EA (chord/L - 1), W L). */
function barSeed(xf: number, zf: number, L: number, w: number, ea: number): void {
  const chord = hypot(xf, zf);
  const t0 = Math.max(ea * (chord / L - 1), w * L);
  seed[0] = (t0 * xf) / chord;
  seed[1] = (t0 * zf) / chord + 0.5 * w * L;
}

/** Peyrot & Goulois (1979) seed, the FAST/MoorPy/MoorDyn first guess (kept as a last retry). */
function peyrotSeed(xf: number, zf: number, L: number, w: number): void {
  const lambda = L <= hypot(xf, zf) ? 0.2 : Math.sqrt(3 * ((L * L - zf * zf) / (xf * xf) - 1));
  seed[0] = Math.abs((w * xf) / (2 * lambda));
  seed[1] = 0.5 * w * (zf / tanh(lambda) + L);
}

/**
 * Seed from the inextensible solution of the right regime (notes Sec. 5.1): seabed contact by a
 * bracketed solve of the report's f(a); fully suspended from sinh(y)/y = sqrt(L^2 - ZF^2)/XF;
 * otherwise (taut, or ZF >= L) the straight bar.
 */
function inextensibleSeed(xf: number, zf: number, L: number, w: number, ea: number, lHang: number): void {
  const chord = hypot(xf, zf);
  if (L > zf && chord < L) {
    const aMax = (L * L - zf * zf) / (2 * zf);
    const dTouch = aMax * asinh(L / aMax);
    if (xf <= dTouch) {
      if (xf <= L - zf) {
        // Inextensibly slack, elastically just past the L-shape: tiny HF, VF = weight hanging.
        seed[0] = Math.max(w * (xf - (L - lHang)), HF_FLOOR_FRACTION * w * L * 10);
        seed[1] = w * lHang;
      } else {
        const a = solveInextensibleContact(xf, zf, L, aMax);
        seed[0] = w * a;
        seed[1] = w * Math.sqrt(zf * zf + 2 * a * zf);
      }
    } else {
      const y = solveSinhOverY(Math.sqrt(L * L - zf * zf) / xf);
      const a = xf / (2 * y);
      seed[0] = w * a;
      seed[1] = seed[0] * sinh(y + atanh(zf / L));
    }
    if (seed[0] > BAR_SEED_EA_FRACTION * ea || !Number.isFinite(seed[0]) || !Number.isFinite(seed[1])) {
      barSeed(xf, zf, L, w, ea);
    }
  } else {
    barSeed(xf, zf, L, w, ea);
  }
}

// ------------------------------------------------------------------------------------------------
// Newton

// Newton outcome: [HF, VF, iterations, K11, K12, K21, K22, |T_F|]; returns true when converged.
const nw = new Float64Array(8);

// Inputs of newtonAt: [HF0, VF0, XF, ZF, L, W, EA, CB].
const NW_IN = new Float64Array(8);

/**
 * A Newton step this small (relative to the tension) from a warm seed is taken as the answer when
 * asked (oneStep): the error after it is of the order of its square, ~1e-12 of the tension, within
 * the solver's own tolerance (STEP_RTOL), so no confirming evaluation is needed.
 */
const ONE_STEP_RTOL = 1e-6;

/**
 * Damped Newton on the closure from (HF0, VF0) in NW_IN (inputs through an array: allocation-free,
 * see evalClosureAt); the outcome in nw. With oneStep, a first full step below ONE_STEP_RTOL ends it.
 */
function newtonAt(maxIter: number, oneStep = false): boolean {
  const hf0 = NW_IN[0], vf0 = NW_IN[1], xf = NW_IN[2], zf = NW_IN[3], L = NW_IN[4], w = NW_IN[5], ea = NW_IN[6], cb = NW_IN[7];
  const e = EV_IN;
  e[2] = xf; e[3] = zf; e[4] = L; e[5] = w; e[6] = ea; e[7] = cb;
  const hfFloor = HF_FLOOR_FRACTION * w * L;
  const scale = L + xf + zf;
  let hf = Math.max(hf0, hfFloor);
  let vf = Math.max(vf0, 1e-6 * w * L);
  e[0] = hf; e[1] = vf;
  evalClosureAt();
  // hypot(HF, VF) at the current point, which evalClosureAt leaves in EV_TMP[2].
  let tF = EV_TMP[2];
  let ex = ev[0], ez = ev[1];
  let j11 = ev[2], j12 = ev[3], j21 = ev[4], j22 = ev[5];
  let norm = Math.max(Math.abs(ex), Math.abs(ez));
  let converged = false;
  let it = 0;
  if (!Number.isFinite(norm)) { nw[2] = 0; return false; }
  for (; it < maxIter; it++) {
    if (norm <= RESIDUAL_RTOL * scale) { converged = true; break; }
    const det = j11 * j22 - j12 * j21;
    if (!(Math.abs(det) > 0) || !Number.isFinite(det)) break;
    const dh = -(j22 * ex - j12 * ez) / det;
    const dv = -(-j21 * ex + j11 * ez) / det;
    if (oneStep && it === 0 && Math.max(Math.abs(dh), Math.abs(dv)) <= ONE_STEP_RTOL * tF && hf + dh > 0 && vf + dv > 0) {
      // |T| at the new point from |T| here to second order in the step (|d| <= 1e-6 |T|: the
      // third-order term is below 1e-18 |T|), instead of another hypot.
      const u = (hf * dh + vf * dv) / tF;
      tF += u + (dh * dh + dv * dv - u * u) / (2 * tF);
      hf += dh; vf += dv;
      converged = true; it = 1;
      break;
    }
    // Positivity: never let HF drop below 10 % of itself (or the floor), VF below 10 %.
    let lambda = 1;
    const hfTarget = Math.max(0.1 * hf, hfFloor);
    if (hf + dh < hfTarget) lambda = Math.min(lambda, (hfTarget - hf) / dh);
    if (vf + dv < 0.1 * vf) lambda = Math.min(lambda, (-0.9 * vf) / dv);
    if (!(lambda > 0)) {
      // Pinned at the HF floor (a line on the edge of the L-shape): accept a small closure error.
      if (hf <= hfFloor * (1 + 1e-12) && norm <= RESIDUAL_ACCEPT_RTOL * scale) converged = true;
      break;
    }
    let accepted = false;
    let hfT = hf, vfT = vf, normT = norm;
    for (let k = 0; k < MAX_HALVINGS; k++) {
      hfT = hf + lambda * dh;
      vfT = vf + lambda * dv;
      e[0] = hfT; e[1] = vfT;
      evalClosureAt();
      normT = Math.max(Math.abs(ev[0]), Math.abs(ev[1]));
      if (Number.isFinite(normT) && normT <= (1 - 1e-4 * lambda) * norm) { accepted = true; break; }
      lambda *= 0.5;
    }
    if (!accepted) {
      // No decrease possible: either rounding level (accept) or a genuine stall (fail attempt).
      if (norm <= RESIDUAL_ACCEPT_RTOL * scale) converged = true;
      break;
    }
    tF = EV_TMP[2]; // hypot(hfT, vfT) of the accepted trial's evaluation
    const relStep = (lambda * Math.max(Math.abs(dh), Math.abs(dv))) / tF;
    hf = hfT; vf = vfT; norm = normT;
    ex = ev[0]; ez = ev[1]; j11 = ev[2]; j12 = ev[3]; j21 = ev[4]; j22 = ev[5];
    if (lambda === 1 && relStep <= STEP_RTOL) { converged = true; it++; break; }
  }
  nw[0] = hf; nw[1] = vf; nw[2] = it; nw[7] = tF;
  const det = j11 * j22 - j12 * j21;
  nw[3] = j22 / det; nw[4] = -j12 / det; nw[5] = -j21 / det; nw[6] = j11 / det;
  return converged && Number.isFinite(det) && det !== 0;
}

/** VF that closes the ZF equation at a given HF (ZF increases with VF): bracket, then Newton-bisection. */
function vfOnZfClosure(hf: number, xf: number, zf: number, L: number, w: number, ea: number, cb: number): number {
  const wl = w * L;
  let lo = 1e-12 * wl, hi = Math.max(wl, seed[1]);
  for (let k = 0; k < 200; k++) { evalClosure(hf, hi, xf, zf, L, w, ea, cb); if (ev[1] > 0) break; lo = hi; hi *= 2; }
  let v = 0.5 * (lo + hi);
  for (let k = 0; k < 200; k++) {
    evalClosure(hf, v, xf, zf, L, w, ea, cb);
    if (ev[1] > 0) hi = v; else lo = v;
    let next = v - ev[1] / ev[5];
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (Math.abs(next - v) <= 1e-15 * v || hi - lo <= 1e-15 * hi) return next;
    v = next;
  }
  return v;
}

/**
 * Last-resort seed, slow but bracketed: for a trial HF solve the ZF closure for VF (increasing in
 * VF), then bisect log(HF) on the XF closure, which increases with HF along ZF = const because
 * K = J^-1 is positive definite. Needed for ill-conditioned lines (nearly vertical, on the edge of
 * the L-shape, with both HF and VA of a few newtons) where Newton wanders. Writes seed; false if
 * no bracket was found.
 */
function nestedBisectionSeed(xf: number, zf: number, L: number, w: number, ea: number, cb: number): boolean {
  const wl = w * L;
  let logLo = log(HF_FLOOR_FRACTION * wl);
  barSeed(xf, zf, L, w, ea);
  let logHi = log(Math.max(seed[0], wl));
  let found = false;
  for (let k = 0; k < 60; k++) {
    const hf = exp(logHi);
    evalClosure(hf, vfOnZfClosure(hf, xf, zf, L, w, ea, cb), xf, zf, L, w, ea, cb);
    if (ev[0] > 0) { found = true; break; }
    logLo = logHi; logHi += Math.LN2 * 4;
  }
  if (!found) return false;
  for (let k = 0; k < 200 && logHi - logLo > 1e-15 * Math.max(1, Math.abs(logHi)); k++) {
    const mid = 0.5 * (logLo + logHi);
    const hf = exp(mid);
    evalClosure(hf, vfOnZfClosure(hf, xf, zf, L, w, ea, cb), xf, zf, L, w, ea, cb);
    if (ev[0] > 0) logHi = mid; else logLo = mid;
  }
  seed[0] = exp(0.5 * (logLo + logHi));
  seed[1] = vfOnZfClosure(seed[0], xf, zf, L, w, ea, cb);
  return Number.isFinite(seed[0]) && Number.isFinite(seed[1]);
}

// ------------------------------------------------------------------------------------------------
// Public solver

/**
 * Unstretched hanging length of a vertical line of height zf: zf = Lh + W Lh^2/(2 EA)
 * (notes Sec. 3), written as 2 zf/(sqrt(1 + 2 zf W/EA) + 1) to avoid cancellation at large EA.
 */
export function hangingLength(zf: number, w: number, ea: number): number {
  return (2 * zf) / (Math.sqrt(1 + (2 * zf * w) / ea) + 1);
}

function fail(out: CatenaryResult, reason: string): CatenaryResult {
  out.converged = false;
  out.reason = reason;
  if (!out.hasSolution) {
    // Never NaN: with no answer ever, report a line that pulls nothing.
    out.hf = 0; out.vf = 0; out.tension = 0; out.ha = 0; out.va = 0; out.anchorTension = 0;
    out.anchorUplift = false; out.seabedLength = 0; out.regime = 'invalid'; out.stiffness.fill(0);
  }
  return out;
}

// [HF, VF, hypot(HF, VF)] for finishAt, and its scratch.
const FIN_TMP = new Float64Array(4);

/** Finishes a converged solve with HF, VF, |T_F| in FIN_TMP[0..2]: anchor forces, seabed length, regime, tension. */
function finishAt(out: CatenaryResult, iterations: number): CatenaryResult {
  const m = FIN_TMP;
  const hf = m[0], vf = m[1];
  const L = out.length, w = out.w, cb = out.cb;
  out.hf = hf; out.vf = vf; out.tension = m[2];
  out.iterations = iterations;
  const wl = w * L;
  if (vf >= wl) {
    out.ha = hf; out.va = vf - wl; out.seabedLength = 0;
    m[0] = out.xf; m[1] = out.zf;
    hypotInto(m, 2, m, 0);
    out.regime = m[2] >= L ? 'taut' : 'suspended';
  } else {
    const lb = L - vf / w;
    out.seabedLength = lb;
    out.va = 0;
    const ha = cb > 0 ? hf - cb * w * lb : hf;
    out.ha = ha > 0 ? ha : 0;
    out.regime = cb > 0 && ha <= 0 ? 'seabed_contact_anchor_slack' : 'seabed_contact';
  }
  m[0] = out.ha; m[1] = out.va;
  hypotInto(m, 2, m, 0);
  out.anchorTension = m[2];
  out.anchorUplift = out.va > 0;
  out.converged = true; out.reason = ''; out.hasSolution = true;
  return out;
}

/**
 * Solves the line for horizontal span xf >= 0 and vertical span zf > 0 (fairlead above anchor),
 * unstretched length, submerged weight w (N/m), axial stiffness ea (N) and seabed friction
 * coefficient cb >= 0. Writes into `out`, which also supplies the warm start (its previous HF,
 * VF) when useWarmStart is true. Converges to STEP_RTOL, so the answer does not depend on the
 * seed beyond ~1e-11 relative. Never produces NaN: on failure converged = false, `reason` says
 * why, and the forces are the last good answer.
 */
export function solveCatenary(
  out: CatenaryResult,
  xf: number, zf: number, length: number, w: number, ea: number, cb = 0,
  useWarmStart = true,
): CatenaryResult {
  const a = SOLVE_IN;
  a[0] = xf; a[1] = zf; a[2] = length; a[3] = w; a[4] = ea; a[5] = cb;
  return solveCatenaryAt(out, a, useWarmStart);
}

const SOLVE_IN = new Float64Array(6);

/**
 * solveCatenary with its inputs in args = [XF, ZF, L, W, EA, CB]: the allocation-free form for
 * the right-hand side (numbers passed to calls that V8 does not inline are boxed). oneStep (the
 * right-hand side and output rows): a warm solve whose first Newton step is below ONE_STEP_RTOL of
 * the tension ends after it.
 */
export function solveCatenaryAt(out: CatenaryResult, args: Float64Array, useWarmStart = true, oneStep = false): CatenaryResult {
  let xf = args[0];
  const zf = args[1], length = args[2], w = args[3], ea = args[4], cb = args[5];
  const warmOk = useWarmStart && out.hasSolution && out.converged && out.hf > 0 && out.vf > 0;
  let warmH = out.hf, warmV = out.vf;
  if (warmOk && out.regime !== 'hanging_slack' && out.xf > 0) {
    // First-order predictor from the warm answer's own stiffness K = d(HF, VF)/d(XF, ZF): one
    // Newton step for free (the closure residual moves by exactly the change of the spans), so a
    // warm solve usually needs one iteration instead of two. The answer is the converged one
    // either way; the seed changes only its last bits (docs/mooring.md, Solver).
    const k0 = out.stiffness, dX = Math.abs(xf) - out.xf, dZ = zf - out.zf;
    const ph = warmH + k0[0] * dX + k0[1] * dZ, pv = warmV + k0[2] * dX + k0[3] * dZ;
    if (ph > 0.5 * warmH && ph < 2 * warmH && pv > 0.5 * warmV && pv < 2 * warmV) { warmH = ph; warmV = pv; }
  }
  out.iterations = 0;
  if (!(Number.isFinite(xf) && Number.isFinite(zf) && Number.isFinite(length) && Number.isFinite(w)
    && Number.isFinite(ea) && Number.isFinite(cb))) return fail(out, 'non-finite input');
  if (!(length > 0)) return fail(out, 'unstretched length must be > 0');
  if (!(w > 0)) return fail(out, 'submerged weight must be > 0');
  if (!(ea > 0)) return fail(out, 'EA must be > 0');
  if (!(zf > 0)) return fail(out, 'fairlead must be above the anchor (zf > 0)');
  if (cb < 0) return fail(out, 'friction coefficient must be >= 0');
  if (xf < 0) xf = -xf;
  out.xf = xf; out.zf = zf; out.length = length; out.w = w; out.ea = ea; out.cb = cb;
  const L = length;
  const k = out.stiffness;

  const lHang = (2 * zf) / (Math.sqrt(1 + (2 * zf * w) / ea) + 1); // hangingLength(zf, w, ea)
  if (L >= xf + lHang) {
    // Slack L-shape (MoorPy ProfileType 4): closed form, HF = 0, zero horizontal stiffness.
    out.hf = 0; out.vf = w * lHang; out.tension = out.vf;
    out.ha = 0; out.va = 0; out.anchorTension = 0; out.anchorUplift = false;
    out.seabedLength = L - lHang; out.regime = 'hanging_slack';
    k[0] = 0; k[1] = 0; k[2] = 0; k[3] = w / Math.sqrt(1 + (2 * zf * w) / ea);
    out.converged = true; out.reason = ''; out.hasSolution = true;
    return out;
  }
  if (xf <= VERTICAL_XF_FRACTION * L) {
    // Vertical and hanging free of the seabed (L < L_hang, so VF > WL): zf = L + (VF L - W L^2/2)/EA.
    const vf = (ea * (zf - L)) / L + 0.5 * w * L;
    const va = vf - w * L;
    // Limit XF -> 0 of dHF/dXF = HF/XF from XF = HF [ln(VF/VA)/W + L/EA].
    k[0] = va > 0 ? 1 / (log(vf / va) / w + L / ea) : 0;
    k[1] = 0; k[2] = 0; k[3] = ea / L;
    out.xf = 0;
    out.hf = 0; out.vf = vf; out.tension = vf; out.ha = 0; out.va = va > 0 ? va : 0;
    out.anchorTension = out.va; out.anchorUplift = va > 0; out.seabedLength = 0;
    out.regime = zf >= L ? 'taut' : 'suspended';
    out.iterations = 0; out.converged = true; out.reason = ''; out.hasSolution = true;
    return out;
  }

  let iterations = 0;
  for (let attempt = warmOk ? 0 : 1; attempt < 5; attempt++) {
    if (attempt === 0) { seed[0] = warmH; seed[1] = warmV; }
    else if (attempt === 1) inextensibleSeed(xf, zf, L, w, ea, lHang);
    else if (attempt === 2) barSeed(xf, zf, L, w, ea);
    else if (attempt === 3) peyrotSeed(xf, zf, L, w);
    else if (!nestedBisectionSeed(xf, zf, L, w, ea, cb)) break;
    const a = NW_IN;
    a[0] = seed[0]; a[1] = seed[1]; a[2] = xf; a[3] = zf; a[4] = L; a[5] = w; a[6] = ea; a[7] = cb;
    const ok = attempt === 0 ? newtonAt(MAX_ITER_WARM, oneStep) : newtonAt(MAX_ITER_PER_ATTEMPT);
    iterations += nw[2];
    if (ok) {
      k[0] = nw[3]; k[1] = nw[4]; k[2] = nw[5]; k[3] = nw[6];
      FIN_TMP[0] = nw[0]; FIN_TMP[1] = nw[1]; FIN_TMP[2] = nw[7];
      return finishAt(out, iterations);
    }
  }
  out.iterations = iterations;
  return fail(out, 'Newton iteration did not converge from any seed');
}

// ------------------------------------------------------------------------------------------------
// Profile

/**
 * Stretch of the seabed part over arc length [0, sEnd]: the integral of T/EA with
 * T = max(0, HF - CB W (LB - s)) (fw = CB W; xb = where T reaches 0, 0 if it does not).
 */
function seabedStretch(sEnd: number, hf: number, lb: number, xb: number, fw: number, ea: number): number {
  if (fw <= 0) return (sEnd * hf) / ea;
  if (sEnd <= xb) return 0;
  const tA = hf - fw * (lb - xb), tB = hf - fw * (lb - sEnd);
  return (0.5 * (tA + tB) * (sEnd - xb)) / ea;
}

/**
 * Position and tension at unstretched arc length s from the anchor (Jonkman's node formulas,
 * MoorDyn QSlines.hpp; notes Sec. 3, with the seabed friction stretch). Writes
 * out[0] = X, out[1] = Z (relative to the anchor, Z up), out[2] = tension.
 */
export function catenaryPointAt(res: CatenaryResult, s: number, out: Float64Array): Float64Array {
  const { hf, vf, length: L, w, ea, cb } = res;
  if (!res.hasSolution) { out[0] = 0; out[1] = 0; out[2] = 0; return out; }
  s = Math.min(Math.max(s, 0), L);
  if (res.regime === 'hanging_slack') {
    // Slack on the seabed up to the point under the fairlead (piled if LB > XF), then vertical.
    const lb = res.seabedLength;
    if (s <= lb) {
      out[0] = lb > 0 ? (s / lb) * res.xf : res.xf; out[1] = 0; out[2] = 0;
    } else {
      const sh = s - lb;
      out[0] = res.xf; out[1] = sh + (w * sh * sh) / (2 * ea); out[2] = w * sh;
    }
    return out;
  }
  const vaStar = vf - w * L; // signed vertical tension at the anchor end of the catenary equations
  if (vaStar >= 0) {
    const vs = vaStar + w * s;
    const tS = hypot(hf, vs), tA = hypot(hf, vaStar);
    out[0] = hf > 0 && s > 0 ? (hf / w) * asinhDifference(vs, vaStar, w * s, tS, tA) + (s * hf) / ea : 0;
    out[1] = (s > 0 ? (s * (vs + vaStar)) / (tS + tA) : 0) + (s / ea) * (vaStar + 0.5 * w * s);
    out[2] = tS;
    return out;
  }
  const lb = L - vf / w;
  // Seabed tension profile: HF at touchdown, falling by CB W per metre toward the anchor.
  const fw = cb * w;
  const xb = cb > 0 ? Math.max(0, lb - hf / fw) : 0;
  if (s <= lb) {
    out[0] = s + seabedStretch(s, hf, lb, xb, fw, ea); out[1] = 0;
    out[2] = cb > 0 ? Math.max(0, hf - fw * (lb - s)) : hf;
    return out;
  }
  const vs = w * (s - lb);
  const sus = s - lb;
  out[0] = lb + seabedStretch(lb, hf, lb, xb, fw, ea) + (hf / w) * asinh(vs / hf) + (sus * hf) / ea;
  out[1] = (hypot(hf, vs) - hf) / w + (sus * (0.5 * w * sus)) / ea;
  out[2] = hypot(hf, vs);
  return out;
}

const pt = new Float64Array(3);

/**
 * Fills out with nPoints (x, z) pairs from the anchor to the fairlead for drawing (anchor frame,
 * z up). The seabed part gets its two ends (anchor, touchdown), the rest of the points sample the
 * suspended part evenly in arc length. Returns the number of points written (<= out.length/2).
 */
export function fillCatenaryProfile(res: CatenaryResult, out: Float64Array, nPoints: number): number {
  const n = Math.min(Math.floor(nPoints), Math.floor(out.length / 2));
  if (n < 2) return 0;
  const L = res.length;
  const lb = res.hasSolution ? Math.min(Math.max(res.seabedLength, 0), L) : 0;
  let i = 0;
  if (lb > 0 && n >= 3) {
    out[0] = 0; out[1] = 0; i = 1; // anchor; the next point is the touchdown
  }
  const first = i;
  const count = n - first;
  for (let k = 0; k < count; k++) {
    const s = lb + ((L - lb) * k) / (count - 1);
    catenaryPointAt(res, s, pt);
    out[2 * (first + k)] = pt[0];
    out[2 * (first + k) + 1] = pt[1];
  }
  return n;
}

// ------------------------------------------------------------------------------------------------
// Validation

/**
 * Checks the inputs of one line. Names fields with `prefix` (e.g. 'mooring.lines[2].'). When
 * maxTension (e.g. the MBL) is given, also rejects a line that cannot reach its fairlead without
 * exceeding it: chord > L (1 + Tmax/EA).
 */
export function validateCatenaryInputs(
  xf: number, zf: number, length: number, w: number, ea: number, cb = 0,
  maxTension?: number, prefix = '',
): ValidationIssue[] {
  const issues: ValidationIssue[] = [];
  const bad = (v: number): boolean => typeof v !== 'number' || !Number.isFinite(v);
  if (bad(xf) || xf < 0) issues.push({ path: `${prefix}xf`, message: `horizontal span must be a finite number >= 0 m (got ${xf})` });
  if (bad(zf) || zf <= 0) issues.push({ path: `${prefix}zf`, message: `the fairlead must be above the anchor: vertical span must be > 0 m (got ${zf})` });
  if (bad(length) || length <= 0) issues.push({ path: `${prefix}length`, message: `unstretched length must be > 0 m (got ${length})` });
  if (bad(w) || w <= 0) issues.push({ path: `${prefix}w`, message: `submerged weight must be > 0 N/m (got ${w}); buoyant lines are not modelled` });
  if (bad(ea) || ea <= 0) issues.push({ path: `${prefix}ea`, message: `EA must be > 0 N (got ${ea})` });
  if (bad(cb) || cb < 0) issues.push({ path: `${prefix}cb`, message: `friction coefficient must be >= 0 (got ${cb})` });
  if (issues.length === 0 && maxTension !== undefined && Number.isFinite(maxTension) && maxTension > 0) {
    const chord = hypot(xf, zf);
    const reach = length * (1 + maxTension / ea);
    if (chord > reach) {
      const minLength = chord / (1 + maxTension / ea);
      issues.push({
        path: `${prefix}length`,
        message: `line cannot reach: fairlead-anchor distance ${chord.toFixed(2)} m exceeds L (1 + Tmax/EA) = ${reach.toFixed(2)} m; length must be at least ${minLength.toFixed(2)} m`,
      });
    }
  }
  return issues;
}
