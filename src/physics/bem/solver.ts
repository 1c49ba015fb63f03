/**
 * Seakeep's panel-method BEM solver: linear potential flow around a rigid body at zero forward
 * speed, in the frequency domain (docs/bem.md). Capytaine's conventions throughout (axes x forward,
 * y to port, z up; time e^{-i omega t}; wave_direction from +x towards +y), so that its output is
 * the same data set a Capytaine file gives (CapytaineConventionData), converted to Seakeep's
 * conventions by hydro/convention.ts like any imported file.
 *
 * Method (indirect / source formulation, constant-strength flat panels, collocation at the
 * centroids): the potential is phi(x) = int_S sigma(xi) G(x, xi) dS, G = 1/r + 1/r1 + G_wave
 * (greenFunction.ts; finite depth in finiteDepth.ts). The Neumann condition on each panel,
 * approached from the fluid side, is
 *     -2 pi sigma_i + sum_j sigma_j int_{S_j} dG(x_i, xi)/dn_i dS = V_i,
 * with V = the generalised normal N_d (radiation of DOF d) or -dphi0/dn (diffraction). Rankine
 * parts are integrated exactly near the panel and by one point beyond 7 panel radii (rankine.ts),
 * the wave part by one point (the panel centroid), as in Delhommeau's method. Mirror symmetries
 * split the system into parity classes (panels.ts). With a lid (irregular-frequency removal) the
 * lid panels carry sources with V = 0 and no pressure force. Forces: F_d' = -i omega rho
 * int phi N_d' dS, summed over the hull panels; A = -rho Re int phi_d N_d', B = -rho omega Im.
 *
 * The influence matrix is factored once per frequency and parity class (lu.ts) and every
 * radiation and diffraction right-hand side of that class is solved with it. The potential is
 * never stored: W = S^T (area N) is accumulated while the rows are built, and the forces are
 * W^T sigma.
 */
import { cos, exp, sin } from '../math/detmath.ts';
import { greenTable, waveIntegrals } from './greenFunction.ts';
import { luFactor, luSolve } from './lu.ts';
import { basePanels, character, parityClasses, symmetryGroup, type BemPanelSet, type BemSymmetry } from './panels.ts';
import { makeFlatPanel, rankineIntegral, type FlatPanel } from './rankine.ts';
import { finiteDepthGreen, type FiniteDepthGreen } from './finiteDepth.ts';
import { waveNumber } from '../waves/dispersion.ts';
import { kochinDriftForm, kochinFunctions } from './kochin.ts';

export interface BemProblem {
  readonly panels: BemPanelSet;
  readonly symmetry: BemSymmetry;
  /** Radiation frequencies (rad/s), ascending; 0 and Infinity allowed (radiation only). */
  readonly omega: readonly number[];
  /** Capytaine wave_direction (rad) of the diffraction problems. */
  readonly headings: readonly number[];
  /** Water depth (m), Infinity for deep water. */
  readonly depth: number;
  readonly rho: number;
  readonly g: number;
  /** Reference point of the rotational DOFs and of the moments (Capytaine axes, m). */
  readonly rotationCentre: readonly [number, number, number];
  /** Also compute the excitation from the radiation potentials (Haskind), for checks. */
  readonly haskind?: boolean;
  /** Also compute the far-field mean drift form from the sources (kochin.ts), at finite non-zero frequencies. */
  readonly drift?: boolean;
  /** Also return the Kochin functions at these angles (rad; checks). */
  readonly kochinAngles?: readonly number[];
}

export interface BemFrequencyResult {
  readonly omega: number;
  /** A(omega) and B(omega), 36 row-major [influenced][radiating], Capytaine axes. */
  readonly addedMass: Float64Array;
  readonly damping: Float64Array;
  /** Per heading, 6 complex (re, im interleaved, 12 numbers a heading); empty at omega = 0 or Infinity. */
  readonly froudeKrylov: Float64Array;
  readonly diffraction: Float64Array;
  readonly haskind: Float64Array | null;
  /** The mean drift form (kochin.ts kochinDriftForm's layout), Capytaine axes; null where not computed. */
  readonly drift: Float64Array | null;
  /** The Kochin functions at problem.kochinAngles (kochin.ts kochinFunctions' H), when asked. */
  readonly kochin?: Float64Array;
}

export interface BemProgress {
  readonly done: number;
  readonly total: number;
  readonly omega: number;
}

export interface BemSolveResult {
  readonly frequencies: readonly BemFrequencyResult[];
  readonly panelsSolved: number;
  /** Unknowns per parity class. */
  readonly classSize: number;
  readonly classes: number;
}

/** Largest total of the parity-class systems (sum of size^2): 4e6 complex entries, 64 MB. */
export const MAX_BEM_UNKNOWNS_SQUARED = 4e6;

const TWO_PI = 2 * Math.PI;

/**
 * Solves the problem, one frequency at a time: yields progress after each frequency, returns the
 * results in the order of problem.omega.
 */
export function* solveBem(problem: BemProblem): Generator<BemProgress, BemSolveResult> {
  const { panels: ps, symmetry: sym, rho, g, depth } = problem;
  const G = symmetryGroup(sym);
  const classes = parityClasses(sym);
  const ng = G.length, nc = classes.length;
  const base = basePanels(ps, sym);
  const nb = base.length;
  let nbHull = 0;
  for (let k = 0; k < nb; k++) if (base[k] < ps.hullCount) nbHull++;
  if (nc * nb * nb > MAX_BEM_UNKNOWNS_SQUARED) {
    throw new RangeError(`the BEM system has ${nc} parity class${nc > 1 ? 'es' : ''} of ${nb} panels (${nc * nb * nb} matrix entries), beyond the ${MAX_BEM_UNKNOWNS_SQUARED} the solver accepts (about ${Math.floor(Math.sqrt(MAX_BEM_UNKNOWNS_SQUARED / nc)) * ng} panels with this symmetry): use coarser panels`);
  }
  const N = ng * nb; // all panels, images included: index gi * nb + j
  const [xc, yc, zc] = problem.rotationCentre;

  // Image panels.
  const fc = new Float64Array(3 * N), fn = new Float64Array(3 * N), farea = new Float64Array(N);
  const flat: FlatPanel[] = [];
  for (let gi = 0; gi < ng; gi++) {
    const [sy, sx] = G[gi];
    const reverse = sy * sx < 0;
    for (let j = 0; j < nb; j++) {
      const p = base[j], q = gi * nb + j;
      fc[3 * q] = sx * ps.c[3 * p]; fc[3 * q + 1] = sy * ps.c[3 * p + 1]; fc[3 * q + 2] = ps.c[3 * p + 2];
      fn[3 * q] = sx * ps.n[3 * p]; fn[3 * q + 1] = sy * ps.n[3 * p + 1]; fn[3 * q + 2] = ps.n[3 * p + 2];
      farea[q] = ps.area[p];
      const fp = makeFlatPanel();
      const k = ps.nv[p];
      fp.nv = k;
      for (let m = 0; m < k; m++) {
        const src = 12 * p + 3 * (reverse ? (k - m) % k : m);
        fp.v[3 * m] = sx * ps.v[src]; fp.v[3 * m + 1] = sy * ps.v[src + 1]; fp.v[3 * m + 2] = ps.v[src + 2];
      }
      fp.cx = fc[3 * q]; fp.cy = fc[3 * q + 1]; fp.cz = fc[3 * q + 2];
      fp.nx = fn[3 * q]; fp.ny = fn[3 * q + 1]; fp.nz = fn[3 * q + 2];
      fp.area = farea[q]; fp.radius = ps.radius[p];
      flat.push(fp);
    }
  }
  // chi(class, element)
  const chi = new Float64Array(nc * ng);
  for (let ci = 0; ci < nc; ci++) for (let gi = 0; gi < ng; gi++) chi[ci * ng + gi] = character(classes[ci], G[gi]);
  // Generalised normals of every panel (hull panels only; lid panels carry no force), and their
  // class sums Ntilde[ci][i][d] = sum_g chi N_d(g i), times the area for the force integral.
  const genN = (q: number, out: Float64Array, o: number) => {
    const nx = fn[3 * q], ny = fn[3 * q + 1], nz = fn[3 * q + 2];
    const rx = fc[3 * q] - xc, ry = fc[3 * q + 1] - yc, rz = fc[3 * q + 2] - zc;
    out[o] = nx; out[o + 1] = ny; out[o + 2] = nz;
    out[o + 3] = ry * nz - rz * ny; out[o + 4] = rz * nx - rx * nz; out[o + 5] = rx * ny - ry * nx;
  };
  const Nfull = new Float64Array(6 * N);
  for (let gi = 0; gi < ng; gi++) for (let j = 0; j < nbHull; j++) genN(gi * nb + j, Nfull, 6 * (gi * nb + j));
  const Nt = new Float64Array(nc * nb * 6);
  for (let ci = 0; ci < nc; ci++) for (let i = 0; i < nbHull; i++) for (let gi = 0; gi < ng; gi++) {
    const c = chi[ci * ng + gi];
    for (let d = 0; d < 6; d++) Nt[(ci * nb + i) * 6 + d] += c * Nfull[6 * (gi * nb + i) + d];
  }

  // Frequency-independent Rankine parts, per class: S and D of 1/r and of the image 1/r1 (infinite
  // depth; finite depth adds the images of the sea bottom to the second set).
  const nb2 = nb * nb;
  const RSd = new Float64Array(nc * nb2), RDd = new Float64Array(nc * nb2);
  const RSi = new Float64Array(nc * nb2), RDi = new Float64Array(nc * nb2);
  const finite = Number.isFinite(depth);
  if (finite && problem.omega.some((w) => w === 0)) throw new RangeError('omega = 0 is not defined in water of finite depth (the zero-frequency potential grows like log R): leave it out, or use deep water');
  let rMax = 0, tMax = 0;
  if (finite) {
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (let q = 0; q < N; q++) {
      x0 = Math.min(x0, fc[3 * q]); x1 = Math.max(x1, fc[3 * q]); y0 = Math.min(y0, fc[3 * q + 1]); y1 = Math.max(y1, fc[3 * q + 1]);
      tMax = Math.max(tMax, -fc[3 * q + 2]);
    }
    rMax = Math.sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0));
    if (!(tMax < depth)) throw new RangeError(`the hull reaches ${tMax.toFixed(3)} m below the calm water, at or below the sea bottom (depth ${depth} m)`);
  }
  const fd: FiniteDepthGreen | null = finite ? finiteDepthGreen(depth, rMax, tMax) : null;
  const RSb = fd ? new Float64Array(nc * nb2) : null, RDb = fd ? new Float64Array(nc * nb2) : null;
  const tmp = new Float64Array(4), imgs = new Float64Array(4);
  for (let i = 0; i < nb; i++) {
    const p = base[i];
    const x = ps.c[3 * p], y = ps.c[3 * p + 1], z = ps.c[3 * p + 2];
    const nx = ps.n[3 * p], ny = ps.n[3 * p + 1], nz = ps.n[3 * p + 2];
    for (let gi = 0; gi < ng; gi++) {
      for (let j = 0; j < nb; j++) {
        const q = gi * nb + j;
        const fp = flat[q];
        rankineIntegral(fp, x, y, z, gi === 0 && j === i, tmp);
        const sd = tmp[0], dd = nx * tmp[1] + ny * tmp[2] + nz * tmp[3];
        // Image above the free surface: the field point reflected, the gradient's z reversed.
        rankineIntegral(fp, x, y, -z, false, tmp);
        let si = tmp[0], di = nx * tmp[1] + ny * tmp[2] - nz * tmp[3];
        if (fd) {
          fd.rankineImages(fp, x, y, z, nx, ny, nz, imgs);
          si += imgs[2]; di += imgs[3];
        }
        for (let ci = 0; ci < nc; ci++) {
          const c = chi[ci * ng + gi], o = ci * nb2 + i * nb + j;
          RSd[o] += c * sd; RDd[o] += c * dd; RSi[o] += c * si; RDi[o] += c * di;
          if (RSb && RDb) { RSb[o] += c * imgs[0]; RDb[o] += c * imgs[1]; }
        }
      }
    }
    if ((i & 31) === 31) yield { done: 0, total: problem.omega.length, omega: NaN };
  }

  const table = greenTable();
  const K2 = new Float64Array(nc * 2 * nb2); // influence matrices, interleaved complex
  const W = new Float64Array(nc * nb * 12); // S^T (area Ntilde), complex, per class
  const nh = problem.headings.length;
  const haskind = problem.haskind === true;
  const H = haskind ? new Float64Array(nc * nb * 2 * nh) : null;
  const Srow = new Float64Array(nc * 2 * nb);
  const wave = new Float64Array(6);
  const rhs = new Float64Array(2 * nb);
  const results: BemFrequencyResult[] = [];
  // Incident-wave data per heading at every panel: phi0 and -dphi0/dn, complex.
  const phi0 = new Float64Array(2 * N * nh), dphi0 = new Float64Array(2 * N * nh);
  for (let w = 0; w < problem.omega.length; w++) {
    const omega = problem.omega[w];
    const special = omega === 0 || omega === Infinity;
    const K = special ? 0 : (omega * omega) / g;
    const k0 = special ? 0 : finite ? waveNumber(omega, depth, g) : K;
    if (fd) fd.prepare(omega === Infinity ? Infinity : K, k0);
    // The frequency-dependent part: none at omega = 0 or infinity in deep water; in finite depth the
    // remainder of the bottom's images at infinity.
    const withWave = !special || (fd !== null && omega === Infinity);
    K2.fill(0); W.fill(0); if (H) H.fill(0);
    // Incident wave (diffraction only at finite, non-zero frequencies).
    if (!special) {
      for (let h = 0; h < nh; h++) {
        const cb = cos(problem.headings[h]), sb = sin(problem.headings[h]);
        for (let q = 0; q < N; q++) {
          const x = fc[3 * q], y = fc[3 * q + 1], z = fc[3 * q + 2];
          let amp: number, dz: number; // vertical profile and its z-derivative / k
          if (finite) {
            const e1 = exp(k0 * z), e2 = exp(-k0 * (z + 2 * depth)), den = 1 + exp(-2 * k0 * depth);
            amp = (e1 + e2) / den; dz = (e1 - e2) / den;
          } else {
            amp = exp(K * z); dz = amp;
          }
          const th = k0 * (x * cb + y * sb);
          const c = cos(th), s = sin(th);
          // phi0 = -(i g / omega) amp e^{i th}
          const pr = (g / omega) * amp * s, pi = -(g / omega) * amp * c;
          const o = 2 * (h * N + q);
          phi0[o] = pr; phi0[o + 1] = pi;
          // dphi0/dn = phi0 (i k cos b n_x + i k sin b n_y) + (-(i g/omega) k dz e^{i th}) n_z
          const nxq = fn[3 * q], nyq = fn[3 * q + 1], nzq = fn[3 * q + 2];
          const a = k0 * (cb * nxq + sb * nyq);
          const dr = -a * pi + (g / omega) * k0 * dz * s * nzq;
          const di = a * pr - (g / omega) * k0 * dz * c * nzq;
          dphi0[o] = -dr; dphi0[o + 1] = -di;
        }
      }
    }
    // Assemble every class's matrix, and W (and H) along the rows.
    const rankineSign = omega === Infinity ? -1 : 1;
    for (let i = 0; i < nb; i++) {
      const p = base[i];
      const x = ps.c[3 * p], y = ps.c[3 * p + 1], z = ps.c[3 * p + 2];
      const nx = ps.n[3 * p], ny = ps.n[3 * p + 1], nz = ps.n[3 * p + 2];
      Srow.fill(0);
      for (let ci = 0; ci < nc; ci++) {
        const row = ci * 2 * nb2 + 2 * i * nb, o = ci * nb2 + i * nb;
        for (let j = 0; j < nb; j++) {
          K2[row + 2 * j] = RDd[o + j] + rankineSign * RDi[o + j] + (RDb ? RDb[o + j] : 0);
          Srow[ci * 2 * nb + 2 * j] = RSd[o + j] + rankineSign * RSi[o + j] + (RSb ? RSb[o + j] : 0);
        }
        K2[row + 2 * i] -= TWO_PI;
      }
      if (withWave) {
        for (let q = 0; q < N; q++) {
          const gi = (q / nb) | 0, j = q - gi * nb;
          const dx = x - fc[3 * q], dy = y - fc[3 * q + 1];
          const R = Math.sqrt(dx * dx + dy * dy);
          let sr: number, sim: number, dr: number, dim: number;
          if (fd) {
            fd.wave(R, z, fc[3 * q + 2], wave);
            sr = wave[0]; sim = wave[1];
            const er = R > 0 ? (nx * dx + ny * dy) / R : 0;
            dr = wave[2] * er + wave[4] * nz;
            dim = wave[3] * er + wave[5] * nz;
          } else {
            const v = z + fc[3 * q + 2];
            waveIntegrals(table, K * R, K * v, wave);
            const r1 = Math.sqrt(R * R + v * v);
            sr = 2 * K * wave[0]; sim = TWO_PI * K * wave[2];
            const gRr = 2 * K * K * wave[1], gRi = -TWO_PI * K * K * wave[3];
            const gZr = K * sr + 2 * K / r1, gZi = K * sim;
            const er = R > 0 ? (nx * dx + ny * dy) / R : 0;
            dr = gRr * er + gZr * nz;
            dim = gRi * er + gZi * nz;
          }
          const a = farea[q];
          sr *= a; sim *= a; dr *= a; dim *= a;
          for (let ci = 0; ci < nc; ci++) {
            const c = chi[ci * ng + gi];
            const kk = ci * 2 * nb2 + 2 * (i * nb + j);
            K2[kk] += c * dr; K2[kk + 1] += c * dim;
            const ss = ci * 2 * nb + 2 * j;
            Srow[ss] += c * sr; Srow[ss + 1] += c * sim;
          }
        }
      }
      if (i < nbHull) {
        // W[ci][j][d] += S[ci][i][j] * area_i * Ntilde[ci][i][d]
        const ai = ps.area[p];
        for (let ci = 0; ci < nc; ci++) {
          const nt = (ci * nb + i) * 6;
          for (let j = 0; j < nb; j++) {
            const s0 = Srow[ci * 2 * nb + 2 * j], s1 = Srow[ci * 2 * nb + 2 * j + 1];
            const wo = (ci * nb + j) * 12;
            for (let d = 0; d < 6; d++) {
              const m = ai * Nt[nt + d];
              if (m === 0) continue;
              W[wo + 2 * d] += s0 * m; W[wo + 2 * d + 1] += s1 * m;
            }
          }
          if (H) {
            // Haskind: sum over images of chi * area * dphi0/dn at the image panel (same area).
            for (let h = 0; h < nh; h++) {
              let gr = 0, gim = 0;
              for (let gi = 0; gi < ng; gi++) {
                const c = chi[ci * ng + gi], o = 2 * (h * N + gi * nb + i);
                gr -= c * dphi0[o]; gim -= c * dphi0[o + 1]; // dphi0 holds -dphi0/dn
              }
              gr *= ai; gim *= ai;
              for (let j = 0; j < nb; j++) {
                const s0 = Srow[ci * 2 * nb + 2 * j], s1 = Srow[ci * 2 * nb + 2 * j + 1];
                const ho = ((ci * nb + j) * nh + h) * 2;
                H[ho] += s0 * gr - s1 * gim; H[ho + 1] += s0 * gim + s1 * gr;
              }
            }
          }
        }
      }
    }
    // Solve per class.
    const phiN = new Float64Array(72); // int phi_d N_d' dS, complex [d'][d]
    // Every panel's source strength per problem (radiation 0..5, diffraction 6 + h), for the drift.
    const sig = (problem.drift === true || problem.kochinAngles) && !special ? new Float64Array(2 * (6 + nh) * N) : null;
    const scatter = (ci: number, pb: number) => {
      if (!sig) return;
      for (let gi = 0; gi < ng; gi++) {
        const c = chi[ci * ng + gi];
        for (let j = 0; j < nb; j++) {
          const o = 2 * (pb * N + gi * nb + j);
          sig[o] += c * rhs[2 * j]; sig[o + 1] += c * rhs[2 * j + 1];
        }
      }
    };
    const diff = new Float64Array(12 * nh), fk = new Float64Array(12 * nh);
    const hask = haskind && !special ? new Float64Array(12 * nh) : null;
    const hp = haskind ? new Float64Array(72) : null; // int phi_d dphi0/dn per heading [h][d]
    for (let ci = 0; ci < nc; ci++) {
      // Which DOFs radiate in this class, and whether any diffraction.
      let any = !special;
      for (let i = 0; i < nbHull && !any; i++) for (let d = 0; d < 6; d++) if (Nt[(ci * nb + i) * 6 + d] !== 0) any = true;
      if (!any) continue;
      const mat = K2.subarray(ci * 2 * nb2, (ci + 1) * 2 * nb2);
      const lu = luFactor(mat, nb);
      const applyW = (out: Float64Array, o: number) => {
        // out[o + 2 d'] += sum_j W[j][d'] sigma_j, sigma in rhs
        for (let d = 0; d < 6; d++) {
          let re = 0, im = 0;
          for (let j = 0; j < nb; j++) {
            const wo = (ci * nb + j) * 12 + 2 * d;
            const wr = W[wo], wi = W[wo + 1], xr = rhs[2 * j], xi = rhs[2 * j + 1];
            re += wr * xr - wi * xi; im += wr * xi + wi * xr;
          }
          out[o + 2 * d] += re; out[o + 2 * d + 1] += im;
        }
      };
      for (let d = 0; d < 6; d++) {
        let nonzero = false;
        for (let i = 0; i < nbHull; i++) if (Nt[(ci * nb + i) * 6 + d] !== 0) { nonzero = true; break; }
        if (!nonzero) continue;
        rhs.fill(0);
        for (let i = 0; i < nbHull; i++) rhs[2 * i] = Nt[(ci * nb + i) * 6 + d] / ng;
        luSolve(lu, rhs);
        scatter(ci, d);
        // phiN[d'][d]
        const col = new Float64Array(12);
        applyW(col, 0);
        for (let dp = 0; dp < 6; dp++) { phiN[(dp * 6 + d) * 2] += col[2 * dp]; phiN[(dp * 6 + d) * 2 + 1] += col[2 * dp + 1]; }
        if (H && hp) {
          for (let h = 0; h < nh; h++) {
            let re = 0, im = 0;
            for (let j = 0; j < nb; j++) {
              const ho = ((ci * nb + j) * nh + h) * 2;
              re += H[ho] * rhs[2 * j] - H[ho + 1] * rhs[2 * j + 1];
              im += H[ho] * rhs[2 * j + 1] + H[ho + 1] * rhs[2 * j];
            }
            hp[(h * 6 + d) * 2] += re; hp[(h * 6 + d) * 2 + 1] += im;
          }
        }
      }
      if (!special) {
        for (let h = 0; h < nh; h++) {
          rhs.fill(0);
          for (let i = 0; i < nbHull; i++) {
            let re = 0, im = 0;
            for (let gi = 0; gi < ng; gi++) {
              const c = chi[ci * ng + gi], o = 2 * (h * N + gi * nb + i);
              re += c * dphi0[o]; im += c * dphi0[o + 1];
            }
            rhs[2 * i] = re / ng; rhs[2 * i + 1] = im / ng;
          }
          luSolve(lu, rhs);
          scatter(ci, 6 + h);
          const col = new Float64Array(12);
          applyW(col, 0);
          // F_D = -i omega rho int phi_D N
          for (let d = 0; d < 6; d++) {
            diff[12 * h + 2 * d] += omega * rho * col[2 * d + 1];
            diff[12 * h + 2 * d + 1] += -omega * rho * col[2 * d];
          }
        }
      }
    }
    // Froude-Krylov: -i omega rho int phi0 N over the hull panels (all images).
    if (!special) {
      for (let h = 0; h < nh; h++) {
        for (let q = 0; q < N; q++) {
          const j = q % nb;
          if (j >= nbHull) continue;
          const o = 2 * (h * N + q), a = farea[q];
          for (let d = 0; d < 6; d++) {
            const m = a * Nfull[6 * q + d];
            fk[12 * h + 2 * d] += omega * rho * phi0[o + 1] * m;
            fk[12 * h + 2 * d + 1] += -omega * rho * phi0[o] * m;
          }
        }
        if (hask && hp) {
          // Haskind: F = -i omega rho (int phi0 N - int phi_d dphi0/dn)
          for (let d = 0; d < 6; d++) {
            let re = 0, im = 0;
            for (let q = 0; q < N; q++) {
              if (q % nb >= nbHull) continue;
              const o = 2 * (h * N + q), m = farea[q] * Nfull[6 * q + d];
              re += phi0[o] * m; im += phi0[o + 1] * m;
            }
            re -= hp[(h * 6 + d) * 2]; im -= hp[(h * 6 + d) * 2 + 1];
            hask[12 * h + 2 * d] = omega * rho * im;
            hask[12 * h + 2 * d + 1] = -omega * rho * re;
          }
        }
      }
    }
    const A = new Float64Array(36), B = new Float64Array(36);
    for (let k = 0; k < 36; k++) {
      A[k] = -rho * phiN[2 * k];
      B[k] = special ? 0 : -rho * omega * phiN[2 * k + 1];
    }
    const kin = sig ? { omega, k: k0, depth, g, rho, headings: problem.headings, centres: fc, areas: farea, sigma: sig } : null;
    const drift = kin && problem.drift === true ? kochinDriftForm(kin) : null;
    const kochin = kin && problem.kochinAngles ? kochinFunctions(kin, problem.kochinAngles).H : undefined;
    results.push({ kochin, omega, addedMass: A, damping: B, froudeKrylov: special ? new Float64Array(0) : fk, diffraction: special ? new Float64Array(0) : diff, haskind: hask, drift });
    yield { done: w + 1, total: problem.omega.length, omega };
  }
  return { frequencies: results, panelsSolved: N, classSize: nb, classes: nc };
}
