/**
 * Hydrodynamic interaction between the bodies of a multi-body database (hydro/multiBody.ts):
 *   - the coupled added mass at infinite frequency, A_bc(inf), in the system's mass matrix:
 *     M_sys nu_dot = f, M_sys = blockdiag(M_RB_b + A_bb(inf)) + the A_bc(inf) blocks. Each body's
 *     equations give its own acceleration a_b = M_b^-1 f_b; the system's is then
 *     nu_dot = M_sys^-1 blockdiag(M_b) a = C a, with the constant C made once (massCoupling);
 *   - the coupled radiation memory: every significant kernel K_bc,ij(t) between a DOF i of body b
 *     and a DOF j of body c (b != c) fitted as the bodies' own are (radiationFit.ts, fitKernel), at
 *     the frequencies both bodies' own data screens keep,
 *     its states integrated with the system's (a connection through the water:
 *     RadiationCoupling in connections/radiationCoupling.ts), its force mu_b = sum_c K_bc * nu_c acting on body b in the seakeeping
 *     frame as the body's own memory does: -Q_b^T mu_b(Q_c nu_c) (vesselModel.ts).
 * The bodies' own diagonal blocks stay in their own models (their own memory).
 */
import type { ModelWarning } from '../body/forceModel.ts';
import { MIN_FIT_FREQUENCIES, NEGLIGIBLE_PAIR, R2_TARGET, fitKernel, fitRadiation, kernelMagnitude, type PairFit, type RadiationFit } from './radiationFit.ts';
import type { MultiBodyDatabase } from './multiBody.ts';

/** The coupled fit: pairs with global DOF indices (6 body + dof). */
export function fitCoupledRadiation(mdb: MultiBodyDatabase): { fit: RadiationFit; warnings: ModelWarning[] } {
  const warnings: ModelWarning[] = [];
  const pairs: PairFit[] = [];
  const skipped: { i: number; j: number }[] = [];
  // Each body's diagonal kernel magnitudes: what a coupling kernel is judged negligible against.
  const diag = mdb.bodies.map((db) => Float64Array.from({ length: 6 }, (_, i) => kernelMagnitude(db.omega, Float64Array.from(db.addedMass, (m) => m[i * 7]), Float64Array.from(db.radiationDamping, (m) => m[i * 7]), db.addedMassInfinite[i * 7])));
  // A coupling kernel is fitted at the frequencies both bodies' own screens keep (radiationFit.ts
  // screenRadiationData: where each body's damping is passive). On RM3's file the frequencies left
  // out are noisy in the coupling blocks too: fitted on all 260, the surge-pitch kernels reached
  // R^2 < 0 and the spar's pitch RAO came out 6-16 % off the file's own answer (0.8 % now).
  const used = mdb.bodies.map((db) => fitRadiation(db).frequencyUsed);
  for (const block of mdb.coupling) {
    const all = mdb.bodies[block.row].omega;
    const ks: number[] = [];
    for (let k = 0; k < all.length; k++) if (used[block.row][k] && used[block.col][k]) ks.push(k);
    // Too few in common (the screens keep different bands): every frequency, as a screen keeps then.
    if (ks.length < MIN_FIT_FREQUENCIES) { ks.length = 0; for (let k = 0; k < all.length; k++) ks.push(k); }
    const omega = Float64Array.from(ks, (k) => all[k]);
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) {
      const A = Float64Array.from(ks, (k) => block.addedMass[k][i * 6 + j]);
      const B = Float64Array.from(ks, (k) => block.radiationDamping[k][i * 6 + j]);
      const Ainf = block.addedMassInfinite[i * 6 + j];
      const I = 6 * block.row + i, J = 6 * block.col + j;
      const ref = Math.sqrt(diag[block.row][i] * diag[block.col][j]);
      if (!(ref > 0) || !(kernelMagnitude(omega, A, B, Ainf) > NEGLIGIBLE_PAIR * ref)) { skipped.push({ i: I, j: J }); continue; }
      const c = fitKernel(omega, A, B, Ainf);
      if (!c) {
        warnings.push({ code: 'hydro.fit_failed', message: `${mdb.name}: no stable fit of the coupling kernel ${mdb.bodyNames[block.row]} DOF ${i + 1} / ${mdb.bodyNames[block.col]} DOF ${j + 1}; its memory is left out.` });
        skipped.push({ i: I, j: J });
        continue;
      }
      if (c.score < R2_TARGET) warnings.push({ code: 'hydro.fit_r2', message: `${mdb.name}: the coupling kernel ${mdb.bodyNames[block.row]} DOF ${i + 1} / ${mdb.bodyNames[block.col]} DOF ${j + 1} reaches only R^2(A) = ${c.fit.r2A.toFixed(4)}, R^2(B) = ${c.fit.r2B.toFixed(4)} at order ${c.fit.order}.` });
      pairs.push({ ...c.fit, i: I, j: J });
    }
  }
  const stateCount = pairs.reduce((s, p) => s + p.realPoles.length + 2 * p.complexPoles.length, 0);
  return { fit: { pairs, skipped, warnings, notes: [], stateCount, frequencyUsed: new Uint8Array(0) }, warnings };
}

/**
 * C = M_sys^-1 blockdiag(M_b) (6N x 6N row-major) for the bodies' mass matrices M_b (36 each,
 * M_RB + A_bb(inf)) and the coupling blocks' A_bc(inf): a body's own acceleration to the system's.
 */
export function massCoupling(masses: readonly Float64Array[], mdb: MultiBodyDatabase): Float64Array {
  const n = 6 * masses.length;
  const M = new Float64Array(n * n), D = new Float64Array(n * n);
  masses.forEach((m, b) => {
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) {
      M[(6 * b + i) * n + 6 * b + j] = m[i * 6 + j];
      D[(6 * b + i) * n + 6 * b + j] = m[i * 6 + j];
    }
  });
  for (const block of mdb.coupling) {
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) M[(6 * block.row + i) * n + 6 * block.col + j] = block.addedMassInfinite[i * 6 + j];
  }
  // Solve M C = D column by column (Gaussian elimination with partial pivoting; set-up).
  const C = new Float64Array(n * n);
  const A = Float64Array.from(M);
  const perm = Int32Array.from({ length: n }, (_, i) => i);
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(A[r * n + c]) > Math.abs(A[p * n + c])) p = r;
    if (p !== c) {
      for (let k = 0; k < n; k++) { const t = A[c * n + k]; A[c * n + k] = A[p * n + k]; A[p * n + k] = t; }
      const t = perm[c]; perm[c] = perm[p]; perm[p] = t;
    }
    for (let r = c + 1; r < n; r++) {
      const f = A[r * n + c] / A[c * n + c];
      A[r * n + c] = f;
      for (let k = c + 1; k < n; k++) A[r * n + k] -= f * A[c * n + k];
    }
  }
  const y = new Float64Array(n);
  for (let col = 0; col < n; col++) {
    for (let i = 0; i < n; i++) y[i] = D[perm[i] * n + col];
    for (let i = 0; i < n; i++) for (let k = 0; k < i; k++) y[i] -= A[i * n + k] * y[k];
    for (let i = n - 1; i >= 0; i--) {
      for (let k = i + 1; k < n; k++) y[i] -= A[i * n + k] * y[k];
      y[i] /= A[i * n + i];
    }
    for (let i = 0; i < n; i++) C[i * n + col] = y[i];
  }
  return C;
}
