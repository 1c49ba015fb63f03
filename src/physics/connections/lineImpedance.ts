/**
 * The frequency-domain linearisation of a lumped-mass line (dynamicLine.ts) about its static
 * shape, for the coupled seakeeping frame (system/coupledFrame.ts, docs/hydrodynamics.md §4.6):
 * the standard linearised lumped-mass model (as MoorDyn's and MoorPy's frequency-domain lines do
 * it; written here from the kernel's own equations). Set-up work: it allocates.
 *
 * About the static node positions r0 (velocities nil) the kernel's node forces F(r, v) are taken
 * to first order, F ~ F0 + Kf dr + Cf dv: Kf = dF/dr by central differences of the kernel itself
 * (axial EA/l, the tension's geometric stiffness, the seabed penalty, submergence), Cf = dF/dv
 * likewise (internal damping BA, the seabed's damping) plus the drag linearised by harmonic
 * balance: each node's drag 1/2 rho d l Cd_n |v_n| v_n (and the tangential one) replaced by the
 * equivalent linear damping that dissipates the same energy over the cycle, c_eq = 8/(3 pi) c |V|
 * for a velocity of amplitude |V| (regular sea), sqrt(8/pi) c sigma_v for a Gaussian one of
 * standard deviation sigma_v (irregular; Borgman's stochastic linearisation), |V| of the node's
 * normal and tangential relative velocity (still water) from the response the caller iterates.
 * The internal nodes I carry the mass the kernel integrates (m I + rho V [Ca_n (I - q q^T) +
 * Ca_t q q^T]); the two end nodes E follow what they are attached to, and their net force is the
 * force on it. Eliminating I at frequency omega:
 *   S u_I = (Kf_IE + i omega Cf_IE) u_E,  S = -omega^2 M_II - Kf_II - i omega Cf_II,
 *   dF_E = H(omega) u_E,  H = Kf_EE + i omega Cf_EE + (Kf_EI + i omega Cf_EI) S^-1 (Kf_IE + i omega Cf_IE):
 * the 6 x 6 complex end impedance (end 0 then end 1, NED) of the line, and H(0) its quasi-static
 * stiffness.
 */
import { luFactor, luSolve, type ComplexLu } from '../bem/lu.ts';
import type { DynamicLine } from './dynamicLine.ts';

/** Central-difference steps of the node positions (m) and velocities (m/s). */
const FD_NODE_M = 1e-5;
const FD_NODE_M_S = 1e-4;

export class LineImpedance {
  /** Nodes N + 1 and their 3 (N + 1) coordinates. */
  readonly nodes: number;
  private readonly m3: number;
  /** dF/dr and dF/dv (the linear parts: no drag), 3 (N + 1) square, row-major. */
  private readonly Kf: Float64Array;
  private readonly Cf: Float64Array;
  /** Node mass matrices (3 x 3 each; the ends' are not integrated and stay zero). */
  private readonly mass: Float64Array;
  /** Node tangents and drag coefficients c_n = 1/2 rho d Cd_n l_sub, c_t = 1/2 rho pi d Cd_t l_sub. */
  private readonly q: Float64Array;
  private readonly cn: Float64Array;
  private readonly ct: Float64Array;
  /** The equivalent linear drag of each node (normal, tangential; N s/m), set by linearise*Drag. */
  readonly dragN: Float64Array;
  readonly dragT: Float64Array;

  /** The line as it stands (line.r its static shape, line.v nil): left as it was found. */
  constructor(readonly line: DynamicLine) {
    const n = line.n, nodes = n + 1, m3 = 3 * nodes;
    this.nodes = nodes; this.m3 = m3;
    const r = line.r, v = line.v, f = line.force;
    const keepR = Float64Array.from(r), keepV = Float64Array.from(v);
    v.fill(0);
    const Kf = new Float64Array(m3 * m3), Cf = new Float64Array(m3 * m3);
    const fp = new Float64Array(m3);
    for (let c = 0; c < m3; c++) {
      const r0 = r[c];
      r[c] = r0 + FD_NODE_M; line.computeForces(); fp.set(f);
      r[c] = r0 - FD_NODE_M; line.computeForces();
      r[c] = r0;
      for (let k = 0; k < m3; k++) Kf[k * m3 + c] = (fp[k] - f[k]) / (2 * FD_NODE_M);
      v[c] = FD_NODE_M_S; line.computeForces(); fp.set(f);
      v[c] = -FD_NODE_M_S; line.computeForces();
      v[c] = 0;
      for (let k = 0; k < m3; k++) Cf[k * m3 + c] = (fp[k] - f[k]) / (2 * FD_NODE_M_S);
    }
    line.computeForces();
    this.Kf = Kf; this.Cf = Cf;
    this.b = new Float64Array(6 * (nodes - 2));
    // Mass, tangents and drag coefficients at the static shape, as computeForces makes them.
    const p = line.props, env = line.env, l = p.length / n, area = 0.25 * Math.PI * p.diameter * p.diameter;
    const sub = new Float64Array(nodes);
    line.submergedLengths(sub);
    this.mass = new Float64Array(9 * nodes);
    this.q = new Float64Array(m3);
    this.cn = new Float64Array(nodes); this.ct = new Float64Array(nodes);
    this.dragN = new Float64Array(nodes); this.dragT = new Float64Array(nodes);
    for (let i = 0; i <= n; i++) {
      const k = 3 * i, inside = i > 0 && i < n;
      const a = inside ? k + 3 : i === 0 ? 3 : k, b = inside ? k - 3 : i === 0 ? 0 : k - 3;
      let qx = r[a] - r[b], qy = r[a + 1] - r[b + 1], qz = r[a + 2] - r[b + 2];
      const iq = 1 / Math.sqrt(qx * qx + qy * qy + qz * qz);
      qx *= iq; qy *= iq; qz *= iq;
      this.q[k] = qx; this.q[k + 1] = qy; this.q[k + 2] = qz;
      this.cn[i] = 0.5 * env.rho * p.diameter * p.cdNormal * sub[i];
      this.ct[i] = 0.5 * env.rho * Math.PI * p.diameter * p.cdTangential * sub[i];
      if (!inside) continue;
      const vol = sub[i] * area, ma = p.massPerLength * l + env.rho * vol * p.caNormal, mb = env.rho * vol * (p.caTangential - p.caNormal);
      const qq = [qx, qy, qz];
      for (let s = 0; s < 3; s++) for (let t = 0; t < 3; t++) this.mass[9 * i + 3 * s + t] = (s === t ? ma : 0) + mb * qq[s] * qq[t];
    }
    r.set(keepR); v.set(keepV);
    line.computeForces();
  }

  /**
   * The internal nodes' complex displacement u_I (3 (N - 1), re/im) for end displacements uE
   * (6: end 0, end 1, NED, re/im) at omega, and the end forces' change dF_E = H uE (6, re/im)
   * when fE is given. Also used column by column for H.
   */
  respond(omega: number, uEr: ArrayLike<number>, uEi: ArrayLike<number>, uIr: Float64Array, uIi: Float64Array, fEr: Float64Array | null, fEi: Float64Array | null): void {
    const lu = this.factor(omega);
    const nI = 3 * (this.nodes - 2), m3 = this.m3, Kf = this.Kf;
    const end = (j: number): number => (j < 3 ? j : m3 - 6 + j);
    // Right-hand side (Kf_IE + i omega C_IE) uE.
    for (let p = 0; p < nI; p++) {
      const row = 3 + p;
      let sr = 0, si = 0;
      for (let j = 0; j < 6; j++) {
        const c = end(j), kr = Kf[row * m3 + c], ki = omega * this.damping(row, c);
        sr += kr * uEr[j] - ki * uEi[j];
        si += kr * uEi[j] + ki * uEr[j];
      }
      this.b[2 * p] = sr; this.b[2 * p + 1] = si;
    }
    luSolve(lu, this.b);
    for (let p = 0; p < nI; p++) { uIr[p] = this.b[2 * p]; uIi[p] = this.b[2 * p + 1]; }
    if (!fEr || !fEi) return;
    for (let jr = 0; jr < 6; jr++) {
      const row = end(jr);
      let sr = 0, si = 0;
      for (let j = 0; j < 6; j++) {
        const c = end(j), kr = Kf[row * m3 + c], ki = omega * this.damping(row, c);
        sr += kr * uEr[j] - ki * uEi[j];
        si += kr * uEi[j] + ki * uEr[j];
      }
      for (let p = 0; p < nI; p++) {
        const c = 3 + p, kr = Kf[row * m3 + c], ki = omega * this.damping(row, c);
        sr += kr * uIr[p] - ki * uIi[p];
        si += kr * uIi[p] + ki * uIr[p];
      }
      fEr[jr] = sr; fEi[jr] = si;
    }
  }

  /** The end impedance H(omega) (6 x 6 complex, row-major, NED: dF_E = H u_E). */
  endImpedance(omega: number, Hr: Float64Array, Hi: Float64Array): void {
    const nI = 3 * (this.nodes - 2);
    const uEr = new Float64Array(6), uEi = new Float64Array(6), uIr = new Float64Array(nI), uIi = new Float64Array(nI);
    const fr = new Float64Array(6), fi = new Float64Array(6);
    for (let c = 0; c < 6; c++) {
      uEr.fill(0); uEi.fill(0); uEr[c] = 1;
      this.respond(omega, uEr, uEi, uIr, uIi, fr, fi);
      for (let r = 0; r < 6; r++) { Hr[r * 6 + c] = fr[r]; Hi[r * 6 + c] = fi[r]; }
    }
  }

  /**
   * Accumulates, for one sea component of amplitude a, each node's squared velocity amplitudes
   * (normal and tangential) from the end displacements uE per unit amplitude, into vn2, vt2.
   */
  addVelocity(omega: number, a: number, uEr: ArrayLike<number>, uEi: ArrayLike<number>, vn2: Float64Array, vt2: Float64Array): void {
    const nI = 3 * (this.nodes - 2), uIr = new Float64Array(nI), uIi = new Float64Array(nI);
    this.respond(omega, uEr, uEi, uIr, uIi, null, null);
    const q = this.q, n = this.nodes - 1;
    for (let i = 0; i <= n; i++) {
      // Velocity i omega u: its magnitude is omega |u| (the phase does not matter here).
      let ur: number[], ui: number[];
      if (i === 0) { ur = [uEr[0], uEr[1], uEr[2]]; ui = [uEi[0], uEi[1], uEi[2]]; }
      else if (i === n) { ur = [uEr[3], uEr[4], uEr[5]]; ui = [uEi[3], uEi[4], uEi[5]]; }
      else { const k = 3 * (i - 1); ur = [uIr[k], uIr[k + 1], uIr[k + 2]]; ui = [uIi[k], uIi[k + 1], uIi[k + 2]]; }
      const k = 3 * i, qx = q[k], qy = q[k + 1], qz = q[k + 2];
      const tr = ur[0] * qx + ur[1] * qy + ur[2] * qz, ti = ui[0] * qx + ui[1] * qy + ui[2] * qz;
      const all = ur[0] * ur[0] + ur[1] * ur[1] + ur[2] * ur[2] + ui[0] * ui[0] + ui[1] * ui[1] + ui[2] * ui[2];
      const tang = tr * tr + ti * ti, w2 = omega * omega * a * a;
      vt2[i] += w2 * tang;
      vn2[i] += w2 * Math.max(0, all - tang);
    }
  }

  /**
   * Sets the equivalent drag from velocity amplitudes: regular (one component: |V|^2 in vn2, vt2)
   * c_eq = 8/(3 pi) c |V|; irregular (the sum over components of |V_i|^2, twice the variance)
   * c_eq = sqrt(8/pi) c sigma; relaxed by half after the first (the response and the drag feed
   * back: a plain substitution oscillates). Returns the largest change relative to the line's
   * largest c_eq.
   */
  setDrag(vn2: Float64Array, vt2: Float64Array, regular: boolean): number {
    const f = regular ? 8 / (3 * Math.PI) : Math.sqrt(8 / Math.PI) / Math.SQRT2;
    const relax = this.dragVersion === 0 ? 1 : 0.5;
    let change = 0, top = 0;
    for (let i = 0; i < this.nodes; i++) {
      const n1 = f * this.cn[i] * Math.sqrt(vn2[i]), t1 = f * this.ct[i] * Math.sqrt(vt2[i]);
      const dn = relax * (n1 - this.dragN[i]), dt = relax * (t1 - this.dragT[i]);
      change = Math.max(change, Math.abs(dn), Math.abs(dt));
      this.dragN[i] += dn; this.dragT[i] += dt;
      top = Math.max(top, this.dragN[i], this.dragT[i]);
    }
    this.dragVersion++;
    return top > 0 ? change / top : 0;
  }

  /** dF_row/dv_col with the equivalent drag (-c_n (I - q q^T) - c_t q q^T on each node's own block). */
  private damping(row: number, col: number): number {
    const c = this.Cf[row * this.m3 + col];
    const i = Math.floor(row / 3);
    if (Math.floor(col / 3) !== i) return c;
    const s = row % 3, t = col % 3, q = this.q, k = 3 * i;
    const qq = q[k + s] * q[k + t];
    return c - this.dragN[i] * ((s === t ? 1 : 0) - qq) - this.dragT[i] * qq;
  }

  private lu: ComplexLu | null = null;
  private luOmega = NaN;
  private luDrag = -1;
  private dragVersion = 0;
  private readonly b: Float64Array;

  /** The LU factors of S (bem/lu.ts's complex LU), kept while omega and the drag stay the same. */
  private factor(omega: number): ComplexLu {
    if (this.lu && this.luOmega === omega && this.luDrag === this.dragVersion) return this.lu;
    const nI = 3 * (this.nodes - 2), m3 = this.m3, Kf = this.Kf;
    const a = new Float64Array(2 * nI * nI);
    for (let p = 0; p < nI; p++) {
      const row = 3 + p, i = Math.floor(row / 3);
      for (let q = 0; q < nI; q++) {
        const col = 3 + q;
        let m = 0;
        if (Math.floor(col / 3) === i) m = this.mass[9 * i + 3 * (row % 3) + (col % 3)];
        a[2 * (p * nI + q)] = -omega * omega * m - Kf[row * m3 + col];
        a[2 * (p * nI + q) + 1] = -omega * this.damping(row, col);
      }
    }
    this.lu = luFactor(a, nI);
    this.luOmega = omega; this.luDrag = this.dragVersion;
    return this.lu;
  }
}
