/**
 * The start of a dynamic line: the static catenary shape, then a stationary relaxation of the
 * lumped-mass chain itself (its own discrete equilibrium, seabed penalty and the part of the top
 * segment above water included), so that a line at rest stays at rest from t = 0 (MoorDyn's
 * initial-condition stage: catenary first, then its stationary solver; docs/mooring.md).
 *
 * The relaxation is Newton on the internal node positions with the analytic block-tridiagonal
 * stiffness (per taut segment (EA/l) q q^T + (T/l_s)(I - q q^T), the seabed penalty on z), a
 * backtracking line search on the force residual, and a tiny regularisation for slack segments.
 * Set-up work: it allocates.
 */
import { createCatenaryResult, solveCatenary, catenaryPointAt } from '../mooring/catenary.ts';
import type { DynamicLine } from './dynamicLine.ts';
import { asinh, atanh, cosh, sinh } from '../math/detmath.ts';

export interface LineStaticsResult {
  readonly converged: boolean;
  readonly iterations: number;
  /** Largest node force residual left (N). */
  readonly residual: number;
  /** How the first shape was made. */
  readonly start: 'catenary' | 'suspended-catenary' | 'straight';
}

/**
 * Places the internal nodes of `line` (ends already set with setEnd) on the static catenary
 * between its ends, evenly in unstretched arc length: the elastic catenary with seabed contact
 * when the lower end lies on the seabed, else the inextensible suspended catenary, else (chord
 * at least the length) a straight, evenly stretched line.
 */
/** Places the nodes (placeOnCatenary) and relaxes them (relaxLineStatics): a line's start. */
export function staticStart(line: DynamicLine): LineStaticsResult {
  const guess = new Float64Array(line.n);
  const start = placeOnCatenary(line, guess);
  return relaxLineStatics(line, start, guess);
}

export function placeOnCatenary(line: DynamicLine, tensionGuess?: Float64Array): LineStaticsResult['start'] {
  const n = line.n, r = line.r, p = line.props, env = line.env;
  const e = 3 * n;
  // The lower end (NED: larger z) plays the catenary's anchor.
  const lowIsStart = r[2] >= r[e + 2];
  const lo = lowIsStart ? 0 : e, hi = lowIsStart ? e : 0;
  const dx = r[hi] - r[lo], dy = r[hi + 1] - r[lo + 1];
  const xf = Math.sqrt(dx * dx + dy * dy);
  const zf = r[lo + 2] - r[hi + 2];
  const chord = Math.sqrt(xf * xf + zf * zf);
  const ux = xf > 0 ? dx / xf : 0, uy = xf > 0 ? dy / xf : 0;
  const L = p.length;
  const w = p.massPerLength * env.g - env.rho * env.g * 0.25 * Math.PI * p.diameter * p.diameter;
  const place = (i: number, along: number, up: number) => {
    // Node i counted from the lower end.
    const k = lowIsStart ? 3 * i : 3 * (n - i);
    r[k] = r[lo] + ux * along; r[k + 1] = r[lo + 1] + uy * along; r[k + 2] = r[lo + 2] - up;
  };
  const onSeabed = Math.abs(r[lo + 2] - env.depth) <= 1e-3 * Math.max(1, env.depth);
  // A rough tension everywhere for the other shapes: half the line's weight.
  tensionGuess?.fill(0.5 * Math.abs(w) * L);
  if (onSeabed && zf > 0 && w > 0) {
    const res = solveCatenary(createCatenaryResult(), xf, zf, L, w, p.ea, 0, false);
    if (res.converged) {
      const pt = new Float64Array(3);
      for (let i = 1; i < n; i++) {
        catenaryPointAt(res, (L * i) / n, pt);
        place(i, pt[0], pt[1]);
      }
      if (tensionGuess) {
        for (let i = 0; i < n; i++) {
          catenaryPointAt(res, (L * (i + 0.5)) / n, pt);
          tensionGuess[lowIsStart ? i : n - 1 - i] = pt[2];
        }
      }
      return 'catenary';
    }
  }
  if (chord < L && xf > 1e-6 * L && w > 0) {
    // Inextensible catenary through both ends: sqrt(L^2 - h^2) = 2 a sinh(xf / 2a).
    const target = Math.sqrt(L * L - zf * zf) / xf; // sinh(y)/y = target, y = xf / 2a
    let ylo = 1e-12, yhi = 1;
    while (sinh(yhi) / yhi < target && yhi < 700) yhi *= 2;
    for (let k = 0; k < 200; k++) {
      const mid = 0.5 * (ylo + yhi);
      if (sinh(mid) / mid < target) ylo = mid; else yhi = mid;
    }
    const a = xf / (2 * ylo);
    // Vertex at x_v (from the lower end); height above it z(x) = a (cosh((x - x_v)/a) - cosh(x_v/a)).
    const xv = xf / 2 - a * atanh(Math.min(zf / L, 1 - 1e-15));
    const s0 = a * sinh(-xv / a);
    for (let i = 1; i < n; i++) {
      const s = (L * i) / n;
      const x = xv + a * asinh((s + s0) / a);
      const up = a * (cosh((x - xv) / a) - cosh(xv / a));
      place(i, x, up);
    }
    return 'suspended-catenary';
  }
  for (let i = 1; i < n; i++) place(i, (xf * i) / n, (zf * i) / n);
  return 'straight';
}

/**
 * Newton's method on the internal nodes' static force balance (velocities zero), from their
 * present positions. Leaves the nodes where it ends; returns how it went.
 */
export function relaxLineStatics(line: DynamicLine, start: LineStaticsResult['start'] = 'catenary', tensionGuess: Float64Array | null = null, maxIterations = 200): LineStaticsResult {
  const n = line.n, r = line.r, v = line.v, f = line.force;
  v.fill(0);
  const m = n - 1;
  if (m <= 0) { line.computeForces(); return { converged: true, iterations: 0, residual: 0, start }; }
  const p = line.props, env = line.env, l = p.length / n;
  const weight = Math.max(p.massPerLength * env.g * p.length, 1);
  // Balanced to 1e-10 of the line's weight, or to 1e-9 of its largest tension when that is more
  // (a taut line's residual is rounding of forces much larger than its weight).
  const tolOf = () => Math.max(1e-10 * weight, 1e-9 * line.maxSegmentTension());
  const Dinv = new Float64Array(9 * m), Rp = new Float64Array(3 * m), O = new Float64Array(9 * m);
  const delta = new Float64Array(3 * m), saved = new Float64Array(3 * (n + 1));
  const K = new Float64Array(9), D = new Float64Array(9), T = new Float64Array(9);
  const eps = 1e-10 * (p.ea / l);
  const residualOf = (): number => {
    line.computeForces();
    line.submergedLengths(weightVolume);
    let s = 0;
    for (let i = 1; i < n; i++) for (let c = 0; c < 3; c++) s = Math.max(s, Math.abs(f[3 * i + c]));
    return s;
  };
  const segmentStiffness = (s: number, out: Float64Array) => {
    out.fill(0);
    const a = 3 * s, b = a + 3;
    const dx = r[b] - r[a], dy = r[b + 1] - r[a + 1], dz = r[b + 2] - r[a + 2];
    const ls = Math.sqrt(dx * dx + dy * dy + dz * dz);
    const u = [dx / ls, dy / ls, dz / ls];
    if (ls > l) {
      const t = (p.ea * (ls - l)) / l;
      for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) {
        out[3 * i + j] = (p.ea / l) * u[i] * u[j] + (t / ls) * ((i === j ? 1 : 0) - u[i] * u[j]);
      }
      return;
    }
    // A slack segment (a chord of the curved catenary is shorter than its arc) gets, in the
    // Jacobian only, the soft isotropic stiffness of the tension it should carry (the catenary's):
    // Newton then lets it pull taut, as the chain will be.
    const t = tensionGuess ? tensionGuess[s] : 0;
    for (let i = 0; i < 3; i++) out[4 * i] = t / ls;
  };
  // Potential energy of the chain (the submerged weights held at their present values).
  const area = 0.25 * Math.PI * p.diameter * p.diameter;
  const energy = (): number => {
    let e = 0;
    for (let s = 0; s < n; s++) {
      const a = 3 * s, b = a + 3;
      const dx = r[b] - r[a], dy = r[b + 1] - r[a + 1], dz = r[b + 2] - r[a + 2];
      const ls = Math.sqrt(dx * dx + dy * dy + dz * dz);
      if (ls > l) e += (0.5 * p.ea * (ls - l) * (ls - l)) / l;
    }
    for (let i = 1; i < n; i++) {
      const z = r[3 * i + 2];
      e -= env.g * (p.massPerLength * l - env.rho * weightVolume[i] * area) * z;
      if (z > env.depth) e += 0.5 * env.seabedStiffness * p.diameter * l * (z - env.depth) * (z - env.depth);
    }
    return e;
  };
  const weightVolume = new Float64Array(n + 1);
  let res = residualOf();
  let it = 0;
  for (; it < maxIterations && res > tolOf(); it++) {
    // Assemble and eliminate (block Thomas): D_i' = D_i - O_{i-1} D_{i-1}'^-1 O_{i-1}.
    segmentStiffness(0, K);
    const Kprev = Float64Array.from(K);
    for (let i = 1; i < n; i++) {
      segmentStiffness(i, K);
      for (let c = 0; c < 9; c++) D[c] = Kprev[c] + K[c];
      for (let c = 0; c < 3; c++) D[4 * c] += eps;
      const z = r[3 * i + 2];
      // The penalty's stiffness also for a node just above the seabed (the catenary puts them on it).
      if (z > env.depth - 0.01) D[8] += env.seabedStiffness * p.diameter * l;
      const row = i - 1;
      const rp = [f[3 * i], f[3 * i + 1], f[3 * i + 2]];
      if (row > 0) {
        // O_{i-1} = -K_{i-1} = -Kprev; D' -= O Dinv O, R' -= O Dinv R'_{i-1} (O symmetric).
        const Oi = O.subarray(9 * (row - 1), 9 * row), Di = Dinv.subarray(9 * (row - 1), 9 * row);
        mul3(T, Di, Oi);
        const OT = new Float64Array(9);
        mul3(OT, Oi, T);
        for (let c = 0; c < 9; c++) D[c] -= OT[c];
        const prev = Rp.subarray(3 * (row - 1), 3 * row);
        const y = [0, 0, 0];
        for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) y[a] += Di[3 * a + b] * prev[b];
        for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) rp[a] -= Oi[3 * a + b] * y[b];
      }
      if (!inv3(Dinv.subarray(9 * row, 9 * row + 9), D)) return { converged: false, iterations: it, residual: res, start };
      Rp[3 * row] = rp[0]; Rp[3 * row + 1] = rp[1]; Rp[3 * row + 2] = rp[2];
      for (let c = 0; c < 9; c++) O[9 * row + c] = -K[c];
      Kprev.set(K);
    }
    // Back substitution: delta_i = D_i'^-1 (R_i' - O_i delta_{i+1}).
    for (let row = m - 1; row >= 0; row--) {
      const rhs = [Rp[3 * row], Rp[3 * row + 1], Rp[3 * row + 2]];
      if (row < m - 1) {
        for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) rhs[a] -= O[9 * row + 3 * a + b] * delta[3 * (row + 1) + b];
      }
      for (let a = 0; a < 3; a++) {
        let s = 0;
        for (let b = 0; b < 3; b++) s += Dinv[9 * row + 3 * a + b] * rhs[b];
        delta[3 * row + a] = s;
      }
    }
    // Backtracking on the potential energy (convex: tension-only springs, the seabed penalty and
    // gravity), which the step descends since the Jacobian used is positive definite.
    saved.set(r);
    const e0 = energy();
    let slope = 0;
    for (let i = 1; i < n; i++) for (let c = 0; c < 3; c++) slope -= f[3 * i + c] * delta[3 * (i - 1) + c];
    let step = 1, accepted = false;
    for (let k = 0; k < 40; k++) {
      for (let i = 1; i < n; i++) for (let c = 0; c < 3; c++) r[3 * i + c] = saved[3 * i + c] + step * delta[3 * (i - 1) + c];
      const e1 = energy();
      if (Number.isFinite(e1) && e1 <= e0 + 1e-4 * step * slope) { accepted = true; break; }
      // Near the answer the energy's changes fall below its rounding: a full step that halves the
      // residual is taken.
      if (step === 1 && res < 1e-6 * (weight + line.maxSegmentTension()) && residualOf() < 0.5 * res) { accepted = true; break; }
      step *= 0.5;
    }
    if (!accepted) { r.set(saved); res = residualOf(); break; }
    res = residualOf();
  }
  return { converged: res <= tolOf(), iterations: it, residual: res, start };
}

function mul3(out: Float64Array, a: ArrayLike<number>, b: ArrayLike<number>): void {
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) {
    out[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  }
}

function inv3(out: Float64Array, a: Float64Array): boolean {
  const c00 = a[4] * a[8] - a[5] * a[7], c01 = a[5] * a[6] - a[3] * a[8], c02 = a[3] * a[7] - a[4] * a[6];
  const det = a[0] * c00 + a[1] * c01 + a[2] * c02;
  if (!(Math.abs(det) > 0) || !Number.isFinite(det)) return false;
  out[0] = c00 / det; out[1] = (a[2] * a[7] - a[1] * a[8]) / det; out[2] = (a[1] * a[5] - a[2] * a[4]) / det;
  out[3] = c01 / det; out[4] = (a[0] * a[8] - a[2] * a[6]) / det; out[5] = (a[2] * a[3] - a[0] * a[5]) / det;
  out[6] = c02 / det; out[7] = (a[1] * a[6] - a[0] * a[7]) / det; out[8] = (a[0] * a[4] - a[1] * a[3]) / det;
  return true;
}
