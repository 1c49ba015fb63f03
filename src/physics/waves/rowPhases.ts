/**
 * The wave phases of an output row, theta_i = omega_i t - k_i D_i + phi_i with
 * D_i = x cos psi_i + y sin psi_i, without a sine and a cosine per component:
 *   e^{i theta_i} = e^{i (omega_i t + phi_i)} e^{-i k_i D_i},
 * the time phasor from the sea's row form (Sea.rowForm: whole-second anchor and lag table; the
 * elevation at the earth origin comes out of the same loop), the position's phasor from an anchor
 * at the centre (cx, cy) of a cell of a square grid (computed there with sincosArray) turned by
 * u_i = k_i (D_i - D_i(cx, cy)). The cell is small enough that |u_i| <= U_MAX, where Taylor series
 * to u^8 (cos) and u^7 (sin) are accurate to 6e-20. The result differs from sincos of the
 * directly rounded theta_i by rounding only (the direct form's own rounding of omega t dominates:
 * tests/waves/rowPhases.test.ts) and is a function of (t, x, y) alone (the cell is a function of
 * the position): the same bits whatever the output interval or the rows sampled before. Sampling
 * changes no state the integration reads.
 */
import { sincosArray } from '../math/detmath.ts';
import type { Sea } from './sea.ts';

/** Largest |u_i| = k_i |D_i - D_i(cell centre)|: the Taylor series' error is below 6e-20 there. */
const U_MAX = 0.03;

export class RowPhases {
  private readonly sea: Sea;
  /** Cell size (m): k_max (|dx| + |dy|) <= U_MAX inside a cell. */
  private readonly cell: number;
  private cellX = NaN;
  private cellY = NaN;
  /** cos and sin of k_i D_i at the cell centre. */
  readonly anchorCos: Float64Array;
  readonly anchorSin: Float64Array;
  private readonly anchorArg: Float64Array;

  constructor(sea: Sea) {
    this.sea = sea;
    let kMax = 0;
    for (let i = 0; i < sea.n; i++) kMax = Math.max(kMax, sea.k[i]);
    this.cell = kMax > 0 ? U_MAX / kMax : Infinity;
    this.anchorCos = new Float64Array(sea.n);
    this.anchorSin = new Float64Array(sea.n);
    this.anchorArg = new Float64Array(sea.n);
  }

  /**
   * Sets up the position's phasor at (x, y) = (state[at], state[at + 1]): anchorCos/anchorSin
   * hold cos, sin of k_i D_i at the cell centre, offset the position from it (rowChannelsInto).
   */
  prepare(state: Float64Array, at: number): void {
    const sea = this.sea, n = sea.n, k = sea.k, c = sea.cosDir, s = sea.sinDir;
    const x = state[at], y = state[at + 1], g = this.cell;
    const cx = Math.round(x / g) * g, cy = Math.round(y / g) * g;
    if (cx !== this.cellX || cy !== this.cellY) {
      const arg = this.anchorArg;
      for (let i = 0; i < n; i++) arg[i] = k[i] * (cx * c[i] + cy * s[i]);
      sincosArray(arg, n, this.anchorSin, this.anchorCos);
      this.cellX = cx;
      this.cellY = cy;
    }
    this.offset[0] = x - cx;
    this.offset[1] = y - cy;
  }

  /** The position's offset from the cell centre (m): [dx, dy]. */
  readonly offset = new Float64Array(2);
}

/**
 * A row's elevation at the earth origin (times the ramp e[0]) into out[offset], and the cosines
 * and sines of every component's phase at the state's position (x[positionIndex],
 * x[positionIndex + 1]) into ct, st, for both wave-load models (waves/framedLayer.ts). Call after
 * sea.rowForm(e, 0, time) returned true; allocation-free (every argument an object or array: no
 * number is boxed).
 */
export function rowPhasorsInto(out: Float64Array, offset: number, sea: Sea, rp: RowPhases, x: Float64Array, positionIndex: number, e: Float64Array, ct: Float64Array, st: Float64Array): void {
  const n = sea.n, k = sea.k, c = sea.cosDir, sd = sea.sinDir, a = sea.amplitude, w = sea.omega;
  const ca = sea.rowAnchorCos, sa = sea.rowAnchorSin, rot = sea.rowRotation;
  const b = 2 * n * sea.rowState[1], d = sea.rowState[0];
  rp.prepare(x, positionIndex);
  const pc = rp.anchorCos, ps = rp.anchorSin, dx = rp.offset[0], dy = rp.offset[1];
  let z = 0;
  for (let i = 0; i < n; i++) {
    // the time phasor e^{i (omega t + phi)} = tr + i ti, as in Sea.originElevationInto
    const rc = rot[b + 2 * i], rs = rot[b + 2 * i + 1], wd = w[i] * d;
    const cr = rc - rs * wd, ci = rs + rc * wd;
    const tr = ca[i] * cr - sa[i] * ci, ti = sa[i] * cr + ca[i] * ci;
    z += a[i] * tr;
    // the position's e^{-i k D} = ec - i es, turned from the cell centre's by e^{-i u}
    const u = k[i] * (dx * c[i] + dy * sd[i]), v = u * u;
    const cu = 1 + v * (-0.5 + v * (0.041666666666666664 + v * (-0.001388888888888889 + v * 2.48015873015873e-5)));
    const su = u * (1 + v * (-0.16666666666666666 + v * (0.008333333333333333 + v * -0.0001984126984126984)));
    const ec = pc[i] * cu - ps[i] * su, es = ps[i] * cu + pc[i] * su;
    ct[i] = tr * ec + ti * es;
    st[i] = ti * ec - tr * es;
  }
  out[offset] = e[0] * z;
}
