/**
 * Response amplitude operators of several interacting bodies (a multi-body database,
 * hydro/multiBody.ts; docs/bodies.md §6):
 *   - in the frequency domain, the coupled 6N x 6N problem at a frequency of the database,
 *       [ C - omega^2 (M + A(omega)) + i omega B(omega) ] xi = X(omega, beta)
 *     with M and C block-diagonal (each body's inertia and hydrostatic stiffness) and A, B full
 *     (each body's own blocks and the coupling blocks), X each body's excitation (in the presence of
 *     the others), per unit wave amplitude; the same sign convention as a lone body's (rao.ts);
 *   - in the time domain, a run of the scenario's system in a regular wave of that frequency,
 *     each body's motions fitted with a sinusoid (and a linear drift) over whole periods after a
 *     settling wait, divided
 *     by the wave elevation's (at the first body's origin).
 * The two agree when the time-domain model is the database's (its radiation fits, the coupling):
 * what tests/hydro/rm3.test.ts checks on WEC-Sim's RM3.
 */
import type { MultiBodyDatabase } from '../hydro/multiBody.ts';
import { prepareScenario } from '../system/run.ts';
import type { ValidationIssue } from '../scenario/paramSpec.ts';
import { raoScenario, type FrequencyDomainRadiation } from './rao.ts';
import { cos, hypot, sin } from '../math/detmath.ts';
import { fitRadiation, fittedAB } from '../hydro/radiationFit.ts';
import { fitCoupledRadiation } from '../hydro/coupling.ts';

const DOF_COLUMNS = ['x_m', 'y_m', 'z_m', 'roll_deg', 'pitch_deg', 'yaw_deg'] as const;
const DEG = Math.PI / 180;

export interface BodyRao {
  readonly name: string;
  /** Complex amplitude per unit wave amplitude, surge ... yaw (m/m, rad/m). */
  readonly re: Float64Array;
  readonly im: Float64Array;
}

/** Solves the complex n x n system (row-major re/im, overwritten) for rhs (overwritten with the solution). */
function solveComplex(n: number, ar: Float64Array, ai: Float64Array, br: Float64Array, bi: Float64Array): void {
  for (let c = 0; c < n; c++) {
    let p = c, best = 0;
    for (let r = c; r < n; r++) { const m = hypot(ar[r * n + c], ai[r * n + c]); if (m > best) { best = m; p = r; } }
    if (!(best > 0)) throw new Error(`the coupled frequency-domain matrix is singular at column ${c}`);
    if (p !== c) {
      for (let k = 0; k < n; k++) {
        let t = ar[c * n + k]; ar[c * n + k] = ar[p * n + k]; ar[p * n + k] = t;
        t = ai[c * n + k]; ai[c * n + k] = ai[p * n + k]; ai[p * n + k] = t;
      }
      let t = br[c]; br[c] = br[p]; br[p] = t;
      t = bi[c]; bi[c] = bi[p]; bi[p] = t;
    }
    const dr = ar[c * n + c], di = ai[c * n + c], dd = dr * dr + di * di;
    for (let r = c + 1; r < n; r++) {
      const xr = ar[r * n + c], xi = ai[r * n + c];
      const fr = (xr * dr + xi * di) / dd, fi = (xi * dr - xr * di) / dd;
      for (let k = c; k < n; k++) {
        const yr = ar[c * n + k], yi = ai[c * n + k];
        ar[r * n + k] -= fr * yr - fi * yi;
        ai[r * n + k] -= fr * yi + fi * yr;
      }
      br[r] -= fr * br[c] - fi * bi[c];
      bi[r] -= fr * bi[c] + fi * br[c];
    }
  }
  for (let r = n - 1; r >= 0; r--) {
    let sr = br[r], si = bi[r];
    for (let k = r + 1; k < n; k++) {
      sr -= ar[r * n + k] * br[k] - ai[r * n + k] * bi[k];
      si -= ar[r * n + k] * bi[k] + ai[r * n + k] * br[k];
    }
    const dr = ar[r * n + r], di = ai[r * n + r], dd = dr * dr + di * di;
    br[r] = (sr * dr + si * di) / dd;
    bi[r] = (si * dr - sr * di) / dd;
  }
}

/**
 * A(omega) and B(omega) of every 6 x 6 block (row body, column body) as the time domain
 * integrates them: A(inf) plus the fitted memory (each body's own fit, hydro/radiationFit.ts, and
 * the coupled fit, hydro/coupling.ts; a pair left out has A = A(inf), B = 0).
 */
function fittedBlocks(mdb: MultiBodyDatabase, omega: number): { A: Float64Array; B: Float64Array }[][] {
  const N = mdb.bodies.length;
  const out = Array.from({ length: N }, () => Array.from({ length: N }, () => ({ A: new Float64Array(36), B: new Float64Array(36) })));
  mdb.bodies.forEach((db, b) => {
    out[b][b].A.set(db.addedMassInfinite);
    for (const p of fitRadiation(db).pairs) {
      const r = fittedAB(p, 0, omega);
      out[b][b].A[p.i * 6 + p.j] += r.A; out[b][b].B[p.i * 6 + p.j] = r.B;
    }
  });
  for (const c of mdb.coupling) out[c.row][c.col].A.set(c.addedMassInfinite);
  for (const p of fitCoupledRadiation(mdb).fit.pairs) {
    const r = fittedAB(p, 0, omega);
    const blk = out[Math.floor(p.i / 6)][Math.floor(p.j / 6)], at = (p.i % 6) * 6 + (p.j % 6);
    blk.A[at] += r.A; blk.B[at] = r.B;
  }
  return out;
}

/**
 * The coupled frequency-domain RAOs of every body of the database at its frequency index k and
 * heading index h (the file's excitation, no interpolation). The radiation: 'model' (default),
 * what the time domain integrates (the fitted memories, fittedBlocks); 'database', the file's
 * A(omega) and B(omega) at that frequency (the two differ by the fits' own error: the lone body's
 * convention, rao.ts FrequencyDomainRadiation). Extra stiffness (6N x 6N, row-major; a
 * mooring's) may be added.
 */
export function coupledFrequencyRao(mdb: MultiBodyDatabase, k: number, h = 0, radiation: FrequencyDomainRadiation = 'model', extraStiffness: Float64Array | null = null): BodyRao[] {
  const N = mdb.bodies.length, n = 6 * N;
  const w = mdb.bodies[0].omega[k];
  const fitted = radiation === 'model' ? fittedBlocks(mdb, w) : null;
  const ar = new Float64Array(n * n), ai = new Float64Array(n * n), br = new Float64Array(n), bi = new Float64Array(n);
  mdb.bodies.forEach((db, b) => {
    const M = db.inertiaMatrix, C = db.hydrostaticStiffness;
    if (!M) throw new Error(`${db.name}: no inertia matrix: the coupled frequency-domain problem needs each body's`);
    const A = fitted ? fitted[b][b].A : db.addedMass[k], B = fitted ? fitted[b][b].B : db.radiationDamping[k], nh = db.headings.length;
    for (let i = 0; i < 6; i++) {
      for (let j = 0; j < 6; j++) {
        const at = (6 * b + i) * n + 6 * b + j;
        ar[at] = (C ? C[i * 6 + j] : 0) - w * w * (M[i * 6 + j] + A[i * 6 + j]);
        ai[at] = w * B[i * 6 + j];
      }
      const x = (k * nh + h) * 6 + i;
      br[6 * b + i] = db.excitationRe[x];
      bi[6 * b + i] = db.excitationIm[x];
    }
  });
  for (const c of mdb.coupling) {
    const A = fitted ? fitted[c.row][c.col].A : c.addedMass[k], B = fitted ? fitted[c.row][c.col].B : c.radiationDamping[k];
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) {
      const at = (6 * c.row + i) * n + 6 * c.col + j;
      ar[at] -= w * w * A[i * 6 + j];
      ai[at] += w * B[i * 6 + j];
    }
  }
  if (extraStiffness) for (let i = 0; i < n * n; i++) ar[i] += extraStiffness[i];
  solveComplex(n, ar, ai, br, bi);
  return mdb.bodyNames.map((name, b) => ({ name, re: br.slice(6 * b, 6 * b + 6), im: bi.slice(6 * b, 6 * b + 6) }));
}

/**
 * Least-squares fit of a cos(w t) + b sin(w t) + c + d (t - t0): the complex amplitude a - i b
 * (x = Re(X e^{i w t})). The trend takes the slow drift of a DOF without restoring (a free
 * body's surge after the start) out of the amplitude.
 */
function fitSinusoid(t: readonly number[], y: readonly number[], w: number): { re: number; im: number } {
  const n = 4, m = new Float64Array(n * n), r = new Float64Array(n), f = new Float64Array(n);
  const t0 = t.length > 0 ? t[0] : 0;
  for (let k = 0; k < t.length; k++) {
    f[0] = cos(w * t[k]); f[1] = sin(w * t[k]); f[2] = 1; f[3] = t[k] - t0;
    for (let i = 0; i < n; i++) {
      r[i] += f[i] * y[k];
      for (let j = 0; j < n; j++) m[i * n + j] += f[i] * f[j];
    }
  }
  // The normal equations by Gaussian elimination (symmetric positive definite: no pivoting).
  for (let c = 0; c < n; c++) for (let q = c + 1; q < n; q++) {
    const g = m[q * n + c] / m[c * n + c];
    for (let k = c; k < n; k++) m[q * n + k] -= g * m[c * n + k];
    r[q] -= g * r[c];
  }
  const x = new Float64Array(n);
  for (let q = n - 1; q >= 0; q--) {
    let s = r[q];
    for (let k = q + 1; k < n; k++) s -= m[q * n + k] * x[k];
    x[q] = s / m[q * n + q];
  }
  return { re: x[0], im: -x[1] };
}

export interface SystemRaoOptions {
  /** The multi-body database the scenario's bodies take theirs from. */
  readonly hydroSet: MultiBodyDatabase;
  /** Time waited after the ramp before the fit window (s; default 600). */
  readonly settle?: number;
  /** Whole periods in the fit window (default 20). */
  readonly windowCycles?: number;
  readonly amplitude?: number;
  readonly rtol?: number;
}

export type SystemRaoOutcome =
  | { ok: true; value: { omega: number; bodies: BodyRao[]; convergence: number; failure: string | null } }
  | { ok: false; issues: ValidationIssue[] };

/**
 * The time-domain RAOs of every floating body of a `bodies` scenario in a regular wave from
 * headingDeg at omega (the scenario made as a lone body's RAO case: rao.ts raoScenario). The
 * convergence figure is the largest change of a body's heave RAO between the window's halves,
 * relative to its size: the transient left.
 */
export function runSystemRao(base: Readonly<Record<string, unknown>>, headingDeg: number, omega: number, opts: SystemRaoOptions): SystemRaoOutcome {
  const scenario = raoScenario(base, headingDeg, omega, { amplitude: opts.amplitude, rtol: opts.rtol ?? 1e-8, restoring: 'keep' });
  const T = 2 * Math.PI / omega;
  const sea = scenario.sea as Record<string, unknown>;
  const cycles = Math.max(2, 2 * Math.round((opts.windowCycles ?? 20) / 2));
  const windowStart = Math.ceil(((sea.ramp_s as number) + (opts.settle ?? 600)) / T) * T;
  const windowEnd = windowStart + cycles * T;
  (scenario.simulation as Record<string, unknown>).duration_s = Math.ceil(windowEnd * 1e6) / 1e6;
  const prepared = prepareScenario(scenario, { hydroSet: opts.hydroSet });
  if (!prepared.ok) return { ok: false, issues: prepared.issues };
  const sim = prepared.value.built.simulation;
  sim.scheduleChanges(null);
  const system = sim.system;
  const floating = system ? system.bodies.filter((b) => b.model) : [];
  const cols = floating.map((b) => DOF_COLUMNS.map((c) => sim.channels.indexOf(b.prefix + c)));
  const elevCol = floating.length > 0 ? sim.channels.indexOf(`${floating[0].prefix}wave_elev_m`) : -1;
  if (elevCol < 0) throw new Error('runSystemRao: the scenario has no floating bodies with a wave elevation column');
  const t: number[] = [], elev: number[] = [];
  const ys: number[][][] = floating.map(() => DOF_COLUMNS.map(() => []));
  const tol = 1e-6 * T;
  sim.advance(windowEnd + tol, (row) => {
    if (row[0] < windowStart - tol || row[0] > windowEnd - tol) return;
    t.push(row[0]);
    elev.push(row[elevCol]);
    cols.forEach((c, b) => c.forEach((col, j) => ys[b][j].push(j >= 3 ? row[col] * DEG : row[col])));
  });
  const raoOf = (a: number, z: number) => {
    const e = fitSinusoid(t.slice(a, z), elev.slice(a, z), omega);
    const den = e.re * e.re + e.im * e.im;
    return floating.map((b, k) => {
      const re = new Float64Array(6), im = new Float64Array(6);
      for (let j = 0; j < 6; j++) {
        const x = fitSinusoid(t.slice(a, z), ys[k][j].slice(a, z), omega);
        re[j] = (x.re * e.re + x.im * e.im) / den;
        im[j] = (x.im * e.re - x.re * e.im) / den;
      }
      return { name: b.name, re, im };
    });
  };
  const all = raoOf(0, t.length), half = t.length >> 1, h1 = raoOf(0, half), h2 = raoOf(half, t.length);
  let convergence = 0;
  all.forEach((b, k) => {
    const d = hypot(h1[k].re[2] - h2[k].re[2], h1[k].im[2] - h2[k].im[2]);
    convergence = Math.max(convergence, d / hypot(b.re[2], b.im[2]));
  });
  return { ok: true, value: { omega, bodies: all, convergence, failure: sim.failure ? sim.failure.message : null } };
}
