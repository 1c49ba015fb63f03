/**
 * One lumped-mass mooring line in MoorDyn v2's formulation (Hall & Goupee 2015; MoorDyn-C
 * source/Line.cpp getStateDeriv, read for the method): N equal segments, N + 1 nodes, states
 * (position, velocity) for the N - 1 internal nodes only; the two end nodes follow what they are
 * attached to (an anchor, a fairlead on a body, a fixed point).
 *
 * Per segment i (nodes i, i+1, unstretched l = L/N, stretched length l_s, unit vector q_s):
 *   axial tension   T = EA (l_s - l)/l q_s when l_s > l, else 0 (a cable cannot push);
 *   internal damping Td = BA (q_s . (v_{i+1} - v_i))/l q_s, applied also when slack;
 *   submerged fraction F from the two nodes' depths (MoorDyn's calcSubSeg, calm water at z = 0).
 * Per node (half of each adjacent segment lumped on it; tangent q = unit(r_{i+1} - r_{i-1}),
 * the segment's direction at the ends):
 *   mass   M = m I + rho V [Ca_n (I - q q^T) + Ca_t q q^T], m = w (l_{i-1} + l_i)/2, V the
 *          submerged half-segment volumes (A = pi d^2/4, d the volume-equivalent diameter);
 *   weight W_z = g (m - rho V) (NED, +z down);
 *   drag   Dp = 1/2 rho d l_sub Cd_n |v_p| v_p, Dq = 1/2 rho pi d l_sub Cd_t |v_q| v_q, v = -r_dot
 *          split along q (normal drag on d l, tangential on the wetted circumference pi d l);
 *   seabed below z = depth: B_z = -[(z - depth) k_b + z_dot c_b] d l_node, friction
 *          |v_h| mu c_f (c_f = 200 s/m, MoorDyn's FricDamp) capped at mu |B_z| against v_h.
 *   F_net = T_i + Td_i - T_{i-1} - Td_{i-1} + W + Dp + Dq + B, and r_ddot = M^-1 F_net for the
 *   internal nodes (M = a I + b q q^T is inverted in closed form).
 * The force of the line on an end point is that end node's F_net (MoorDyn's force on a coupled
 * point: the end segment's pull plus the end node's half-segment weight, drag and seabed force).
 *
 * NED throughout (z down, the sea surface at z = 0, the seabed at z = depth). Every array is
 * allocated here once; evaluate() allocates nothing.
 */

/** MoorDyn's default seabed friction damping (FricDamp, s/m): full friction above 1/200 m/s. */
export const FRICTION_DAMPING_S_M = 200;

export interface DynamicLineProps {
  /** Unstretched length L (m). */
  readonly length: number;
  /** Number of segments N (N + 1 nodes). */
  readonly segments: number;
  /** Mass per metre in air w (kg/m). */
  readonly massPerLength: number;
  /** Volume-equivalent diameter d (m): rho_w pi d^2/4 is the buoyancy per metre. */
  readonly diameter: number;
  /** Axial stiffness EA (N). */
  readonly ea: number;
  /** Internal (axial) damping BA (N s); see internalDampingFromRatio. */
  readonly internalDamping: number;
  readonly caNormal: number;
  readonly caTangential: number;
  readonly cdNormal: number;
  readonly cdTangential: number;
  /** Seabed friction coefficient mu (MoorDyn's FrictionCoefficient; default 0). */
  readonly friction?: number;
}

export interface LineEnvironment {
  readonly rho: number;
  readonly g: number;
  /** Water depth (m): the flat seabed at z = depth (NED). */
  readonly depth: number;
  /** Seabed penalty stiffness k_b (Pa/m; MoorDyn's kBot, default 3e6). */
  readonly seabedStiffness: number;
  /** Seabed penalty damping c_b (Pa s/m; MoorDyn's cBot, default 3e5). */
  readonly seabedDamping: number;
}

/** BA from a damping ratio zeta of the highest axial segment mode: zeta (L/N) sqrt(EA w) (MoorDyn's BA < 0 input). */
export function internalDampingFromRatio(ratio: number, length: number, segments: number, ea: number, massPerLength: number): number {
  return ratio * (length / segments) * Math.sqrt(ea * massPerLength);
}

/** Volume-equivalent diameter (m) of a steel line of mass w (kg/m in air): its buoyancy is rho_w w / rho_steel. */
export function volumeEquivalentDiameter(massPerLength: number, steelDensity = 7850): number {
  return Math.sqrt((4 * massPerLength) / (Math.PI * steelDensity));
}

export class DynamicLine {
  readonly props: DynamicLineProps;
  readonly env: LineEnvironment;
  /** Segments N. */
  readonly n: number;
  /** Number of states, 6 (N - 1): [r, v] of each internal node. */
  readonly stateCount: number;
  /** Node positions and velocities (NED), 3 (N + 1) each; ends set by setEnd, internal nodes by evaluate. */
  readonly r: Float64Array;
  readonly v: Float64Array;
  /** Net force on each node (N), 3 (N + 1); [0..2] and [3N..3N+2] are the forces on the ends. */
  readonly force: Float64Array;
  /** Axial force T + Td of each segment (N, along the segment; negative when damping pushes). */
  readonly segmentTension: Float64Array;
  /** Stretched length of each segment (m). */
  readonly segmentLength: Float64Array;
  private readonly qs: Float64Array;
  private readonly sub: Float64Array;
  /** Node tangents and mass matrices M = a I + b q q^T of the last evaluate. */
  private readonly q: Float64Array;
  private readonly massA: Float64Array;
  private readonly massB: Float64Array;
  private readonly l: number;
  private readonly area: number;
  // The properties as plain numbers for the hot loop.
  private readonly radius: number; private readonly ea: number; private readonly ba: number;
  private readonly rho: number; private readonly g: number; private readonly diameter: number;
  private readonly w: number; private readonly depth: number; private readonly kb: number;
  private readonly cb: number; private readonly mu: number; private readonly dragN: number;
  private readonly dragT: number; private readonly can: number; private readonly cat: number;

  constructor(props: DynamicLineProps, env: LineEnvironment) {
    this.props = props;
    this.env = env;
    const n = props.segments;
    this.n = n;
    this.stateCount = 6 * (n - 1);
    this.r = new Float64Array(3 * (n + 1));
    this.v = new Float64Array(3 * (n + 1));
    this.force = new Float64Array(3 * (n + 1));
    this.segmentTension = new Float64Array(n);
    this.segmentLength = new Float64Array(n);
    this.qs = new Float64Array(3 * n);
    this.sub = new Float64Array(n);
    this.q = new Float64Array(3 * (n + 1));
    this.massA = new Float64Array(n + 1);
    this.massB = new Float64Array(n + 1);
    this.l = props.length / n;
    this.area = 0.25 * Math.PI * props.diameter * props.diameter;
    this.radius = 0.5 * props.diameter; this.ea = props.ea; this.ba = props.internalDamping;
    this.rho = env.rho; this.g = env.g; this.diameter = props.diameter; this.w = props.massPerLength;
    this.depth = env.depth; this.kb = env.seabedStiffness; this.cb = env.seabedDamping;
    this.mu = props.friction ?? 0;
    this.dragN = 0.5 * env.rho * props.diameter * props.cdNormal;
    this.dragT = 0.5 * env.rho * Math.PI * props.diameter * props.cdTangential;
    this.can = props.caNormal; this.cat = props.caTangential;
  }

  /** Sets end 0 (node 0) or end 1 (node N): position p[po..po+2] and velocity u[uo..uo+2], NED. */
  setEnd(end: 0 | 1, p: ArrayLike<number>, po: number, u: ArrayLike<number>, uo: number): void {
    const k = end === 0 ? 0 : 3 * this.n;
    this.r[k] = p[po]; this.r[k + 1] = p[po + 1]; this.r[k + 2] = p[po + 2];
    this.v[k] = u[uo]; this.v[k + 1] = u[uo + 1]; this.v[k + 2] = u[uo + 2];
  }

  /**
   * The line's state derivative: reads the internal nodes from x[off ..], writes their
   * derivatives into dx[off ..] (dx may be null: forces only), and leaves every node's net force
   * in `force` (the ends' are the forces on what they are attached to). Allocation-free.
   */
  evaluate(x: Float64Array, off: number, dx: Float64Array | null): void {
    const n = this.n, r = this.r, v = this.v;
    for (let i = 1; i < n; i++) {
      const s = off + 6 * (i - 1), k = 3 * i;
      r[k] = x[s]; r[k + 1] = x[s + 1]; r[k + 2] = x[s + 2];
      v[k] = x[s + 3]; v[k + 1] = x[s + 4]; v[k + 2] = x[s + 5];
    }
    this.computeForces();
    if (dx === null) return;
    const f = this.force, q = this.q, ma = this.massA, mb = this.massB;
    for (let i = 1; i < n; i++) {
      const k = 3 * i, s = off + 6 * (i - 1);
      // M = a I + b q q^T, so M^-1 F = (F - b/(a + b) (q . F) q) / a.
      const a = ma[i], b = mb[i];
      const qx = q[k], qy = q[k + 1], qz = q[k + 2];
      const fx = f[k], fy = f[k + 1], fz = f[k + 2];
      const c = (b / (a + b)) * (qx * fx + qy * fy + qz * fz);
      const ia = 1 / a;
      dx[s] = v[k]; dx[s + 1] = v[k + 1]; dx[s + 2] = v[k + 2];
      dx[s + 3] = (fx - c * qx) * ia;
      dx[s + 4] = (fy - c * qy) * ia;
      dx[s + 5] = (fz - c * qz) * ia;
    }
  }

  /** Net force of every node (into `force`) from r and v as they stand (all nodes, ends included). */
  computeForces(): void {
    const n = this.n, r = this.r, v = this.v, f = this.force, qs = this.qs, sub = this.sub;
    const tension = this.segmentTension, stretched = this.segmentLength;
    const l = this.l, invL = 1 / l, radius = this.radius, ea = this.ea, ba = this.ba;
    // Segments: stretch, tension-only axial force, internal damping, submergence.
    for (let i = 0; i < n; i++) {
      const a = 3 * i, b = a + 3;
      const dx = r[b] - r[a], dy = r[b + 1] - r[a + 1], dz = r[b + 2] - r[a + 2];
      const ls = Math.sqrt(dx * dx + dy * dy + dz * dz);
      const il = 1 / ls;
      const ux = dx * il, uy = dy * il, uz = dz * il;
      qs[a] = ux; qs[a + 1] = uy; qs[a + 2] = uz;
      const rate = ux * (v[b] - v[a]) + uy * (v[b + 1] - v[a + 1]) + uz * (v[b + 2] - v[a + 2]);
      const elastic = ls * invL > 1 ? ea * (ls - l) * invL : 0;
      tension[i] = elastic + ba * rate * invL;
      stretched[i] = ls;
      // Submerged fraction (MoorDyn's calcSubSeg, inline: a call with double arguments boxes
      // them). Heights above the surface h = -z; both nodes below is the common case.
      const h1 = -r[a + 2], h2 = -r[b + 2];
      if (h1 <= 0 && h2 < 0) sub[i] = 1;
      else if (h1 > 0 && h2 > 0) sub[i] = 0;
      else if (h1 === -h2) sub[i] = 0.5;
      else {
        // The hypotenuse across the segment's cross-section from its lower to its upper corner:
        // the unit normal in the segment's vertical plane pointing up the most has a vertical
        // component (horizontal length)/(length), scaled to the radius.
        const lower = h1 < 0 ? h1 : h2, upper = h1 < 0 ? h2 : h1;
        const horizontal = Math.sqrt(dx * dx + dy * dy);
        const nz = horizontal > 0 ? (radius * horizontal) / ls : 0;
        const lo = lower - nz, hi = upper + nz;
        sub[i] = Math.abs(lo) / (Math.abs(lo) + hi);
      }
    }
    const q = this.q, ma = this.massA, mb = this.massB;
    const rho = this.rho, g = this.g, area = this.area, d = this.diameter, w = this.w;
    const depth = this.depth, kb = this.kb, cb = this.cb, mu = this.mu;
    const dragN = this.dragN, dragT = this.dragT, can = this.can, cat = this.cat;
    for (let i = 0; i <= n; i++) {
      const k = 3 * i;
      const inside = i > 0 && i < n;
      // (The factor, not a choice between l and l/2: a phi of the field's value and a product
      // would be boxed, two heap numbers per call.)
      const length = (inside ? 1 : 0.5) * l;
      const subLength = 0.5 * l * ((i > 0 ? sub[i - 1] : 0) + (i < n ? sub[i] : 0));
      const m = w * length;
      const vol = subLength * area;
      // Tangent: the segment direction at the ends, unit(r_{i+1} - r_{i-1}) inside.
      let qx = 0, qy = 0, qz = 0;
      if (inside) {
        qx = r[k + 3] - r[k - 3]; qy = r[k + 4] - r[k - 2]; qz = r[k + 5] - r[k - 1];
        const iq = 1 / Math.sqrt(qx * qx + qy * qy + qz * qz);
        qx *= iq; qy *= iq; qz *= iq;
      } else if (i === 0) { qx = qs[0]; qy = qs[1]; qz = qs[2]; }
      else { qx = qs[k - 3]; qy = qs[k - 2]; qz = qs[k - 1]; }
      q[k] = qx; q[k + 1] = qy; q[k + 2] = qz;
      ma[i] = m + rho * vol * can;
      mb[i] = rho * vol * (cat - can);
      // Axial forces of the adjacent segments.
      let fx = 0, fy = 0, fz = 0;
      if (i < n) { const t = tension[i]; fx = t * qs[k]; fy = t * qs[k + 1]; fz = t * qs[k + 2]; }
      if (i > 0) { const t = tension[i - 1]; fx -= t * qs[k - 3]; fy -= t * qs[k - 2]; fz -= t * qs[k - 1]; }
      // Weight and buoyancy.
      fz += g * (m - vol * rho);
      // Drag on the relative velocity -r_dot (still water), normal and tangential parts.
      const wx = -v[k], wy = -v[k + 1], wz = -v[k + 2];
      const vql = wx * qx + wy * qy + wz * qz;
      const vpx = wx - vql * qx, vpy = wy - vql * qy, vpz = wz - vql * qz;
      const cn = Math.sqrt(vpx * vpx + vpy * vpy + vpz * vpz) * dragN * subLength;
      const ct = Math.abs(vql) * dragT * subLength * vql;
      fx += cn * vpx + ct * qx; fy += cn * vpy + ct * qy; fz += cn * vpz + ct * qz;
      // Seabed: vertical penalty on d l_node, friction against the horizontal velocity.
      const z = r[k + 2];
      if (z > depth) {
        const up = ((z - depth) * kb + v[k + 2] * cb) * d * length;
        fz -= up;
        if (mu > 0) {
          const vh = Math.sqrt(v[k] * v[k] + v[k + 1] * v[k + 1]);
          if (vh > 0) {
            let fr = vh * mu * FRICTION_DAMPING_S_M;
            const fmax = Math.abs(up) * mu;
            if (fr > fmax) fr = fmax;
            fx -= (fr * v[k]) / vh; fy -= (fr * v[k + 1]) / vh;
          }
        }
      }
      f[k] = fx; f[k + 1] = fy; f[k + 2] = fz;
    }
  }

  /** Each node's submerged length (half of each adjacent segment times its submerged fraction) from the last evaluate, into out (N + 1). */
  submergedLengths(out: Float64Array): void {
    const n = this.n, l = this.l, sub = this.sub;
    for (let i = 0; i <= n; i++) out[i] = 0.5 * ((i > 0 ? l * sub[i - 1] : 0) + (i < n ? l * sub[i] : 0));
  }

  /** Writes node positions into the internal-node states x[off ..] and zero velocities. */
  setStateFromNodes(x: Float64Array, off: number): void {
    const n = this.n, r = this.r;
    for (let i = 1; i < n; i++) {
      const s = off + 6 * (i - 1), k = 3 * i;
      x[s] = r[k]; x[s + 1] = r[k + 1]; x[s + 2] = r[k + 2];
      x[s + 3] = 0; x[s + 4] = 0; x[s + 5] = 0;
    }
  }

  /** Magnitude of the force on end 0 or end 1 (N), from the last evaluate. */
  endTension(end: 0 | 1): number {
    const k = end === 0 ? 0 : 3 * this.n, f = this.force;
    return Math.sqrt(f[k] * f[k] + f[k + 1] * f[k + 1] + f[k + 2] * f[k + 2]);
  }

  /** Largest segment tension T + Td (N), from the last evaluate. */
  maxSegmentTension(): number {
    let t = 0;
    for (let i = 0; i < this.n; i++) if (this.segmentTension[i] > t) t = this.segmentTension[i];
    return t;
  }

  /**
   * The largest step (s) that keeps DOPRI5 stable on this line's fastest modes, times `safety`
   * (`stableStep` is dopri5StableStep). Two families, the eigenvalues of a uniform lumped chain
   * of node mass m, segment stiffness k = EA/l and damping c = BA/l (proportional: C = (c/k) K):
   *   axial  lambda^2 + (c/k) mu lambda + mu = 0 for every mu in (0, 4k/m_t], m_t the smallest
   *          tangential node mass w l + rho V Ca_t (Gershgorin: the spectrum of M^-1 K lies in
   *          [0, 4k/m]);
   *   seabed lambda^2 m_n + c_b lambda + (k_b + 4 T/l) = 0 for a node on the seabed (vertical,
   *          across its nearly horizontal segments: penalty k_b = k_bot d l, c_b = c_bot d l,
   *          the geometric stiffness T/l of its two segments, T at most EA), m_n = w l + rho V Ca_n.
   * The node masses are those of the state the line was last evaluated in (its start).
   * Measured against runs (tests/connections/dynamicLine.test.ts): stable at this bound with
   * safety 1, unstable within 15 % above it. Set-up work.
   */
  stableStep(stableStep: (re: number, im: number) => number, safety: number): number {
    const p = this.props, env = this.env, l = this.l, n = this.n;
    let mt = Infinity, mn = Infinity;
    for (let i = 1; i < n; i++) {
      const a = this.massA[i], b = this.massB[i];
      if (a > 0) { mt = Math.min(mt, a + b); mn = Math.min(mn, a); }
    }
    if (!Number.isFinite(mt)) { mt = p.massPerLength * l; mn = mt; }
    const k = p.ea / l, c = p.internalDamping / l;
    const kb = env.seabedStiffness * p.diameter * l, cb = env.seabedDamping * p.diameter * l;
    let h = Infinity;
    const roots = (a1: number, a0: number) => {
      // lambda^2 + a1 lambda + a0 = 0.
      const disc = a1 * a1 - 4 * a0;
      if (disc >= 0) {
        const s = Math.sqrt(disc);
        h = Math.min(h, stableStep(-0.5 * (a1 + s), 0), stableStep(-0.5 * (a1 - s), 0));
      } else h = Math.min(h, stableStep(-0.5 * a1, 0.5 * Math.sqrt(-disc)));
    };
    const top = (4 * k) / mt;
    for (let j = 1; j <= 64; j++) {
      const mu = (top * j) / 64;
      roots((c / k) * mu, mu);
    }
    let tmax = 0;
    for (let i = 0; i < n; i++) tmax = Math.max(tmax, this.segmentTension[i]);
    roots(cb / mn, (kb + (4 * tmax) / l) / mn);
    return safety * h;
  }
}
