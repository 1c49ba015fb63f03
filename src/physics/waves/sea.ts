/**
 * The sea: an immutable list of linear (Airy) wave components shared by the physics and the renderer.
 *
 * Earth frame NED (x north, y east, z down); elevation zeta is positive UP.
 * Component i travels TOWARDS direction psi_i (rad; 0 = towards north/+x, pi/2 = towards east/+y):
 *   zeta_i(x, y, t) = a_i cos(omega_i t - k_i (x cos psi_i + y sin psi_i) + phi_i)
 * and zeta = ramp(t) * sum_i zeta_i (un-displaced Eulerian elevation).
 * Nautical "coming from" direction = psi + 180 deg.
 *
 * Determinism: the PRNG (src/physics/math/random.ts) is bit-identical in every engine; the component
 * arrays also go through Math.exp/pow/log/sqrt/cos, which every mainstream engine (V8, SpiderMonkey:
 * fdlibm ports) computes identically, but ECMAScript does not require it bit for bit.
 */

import { Random } from '../math/random';
import { G_DEFAULT, omegaFromK, waveNumber } from './dispersion';
import { jonswapSpectrum } from './spectra';
import { cos, pow, sin, sincosAt, tanh } from '../math/detmath';

export type SeaKind = 'none' | 'regular' | 'irregular';

/** Summary used for validity checks and for choosing the radiation-coefficient frequency. */
export interface SeaCharacteristics {
  /** Regular: the wave frequency; irregular: the peak frequency 2 pi/Tp (rad/s). NaN for calm. */
  readonly omega: number;
  readonly period_s: number;
  readonly wavelength_m: number;
  readonly k: number;
  /** Regular: 2a; irregular: Hs (m). */
  readonly height_m: number;
  /** Regular: H/lambda; irregular: DNV steepness 2 pi Hs/(g Tp^2). */
  readonly steepness: number;
  /** Mean direction (towards, rad). */
  readonly direction_rad: number;
}

export interface RegularSeaInput {
  readonly amplitude_m: number;
  /** Give exactly one of period_s and wavelength_m; the other is derived (finite depth). */
  readonly period_s?: number | null;
  readonly wavelength_m?: number | null;
  /** Direction the waves travel TOWARDS (deg, 0 = towards north, 90 = towards east). */
  readonly direction_deg: number;
  /** Phase phi (deg) of the elevation at the earth origin: zeta(0,0,t) = a cos(omega t + phi). */
  readonly phase_deg?: number;
  readonly ramp_s?: number;
  /** Water depth (m), Infinity for deep water. */
  readonly depth_m: number;
  readonly g?: number;
}

export interface IrregularSeaInput {
  readonly spectrum: 'jonswap' | 'pm';
  readonly hs_m: number;
  readonly tp_s: number;
  /** JONSWAP peak enhancement (ignored for PM), default 3.3. */
  readonly gamma?: number;
  /** Number of components, default 200. */
  readonly components?: number;
  /** PRNG seed (unsigned 32-bit integer), default 1. */
  readonly seed?: number;
  /** Mean direction TOWARDS (deg). */
  readonly direction_deg: number;
  /** Spreading exponent n of D ~ cos^n(psi - psi_mean), |psi - psi_mean| <= 90 deg; 0 = long-crested. */
  readonly spreading_n?: number;
  readonly ramp_s?: number;
  readonly depth_m: number;
  /** Frequency range as multiples of omega_p; defaults 0.5 and 5 (> 99.8 % of m0 for PM). */
  readonly omega_min_factor?: number;
  readonly omega_max_factor?: number;
  readonly g?: number;
}

export const DEFAULT_RAMP_S = 20;
export const DEFAULT_COMPONENTS = 200;

function deg(v: number): number {
  return (v * Math.PI) / 180;
}

/** Largest lag table of Sea.originElevationInto: slots (rows per second), and slots x components. */
const LAG_SLOTS_MAX = 64;
const LAG_TABLE_MAX = 1 << 17;

export class Sea {
  readonly kind: SeaKind;
  /** Number of components. */
  readonly n: number;
  /**
   * Component arrays (length n). Treat as read-only: the physics and the renderer share them.
   * amplitude a_i (m), omega_i (rad/s), k_i (rad/m, finite depth), direction psi_i (rad, towards),
   * phase phi_i (rad), and cos/sin of psi_i.
   */
  readonly amplitude: Float64Array;
  readonly omega: Float64Array;
  readonly k: Float64Array;
  readonly direction: Float64Array;
  readonly phase: Float64Array;
  readonly cosDir: Float64Array;
  readonly sinDir: Float64Array;
  /** Every component travels in the same direction (so has the same cosDir and sinDir). */
  readonly longCrested: boolean;
  /** Water depth (m), Infinity = deep. */
  readonly depth: number;
  readonly g: number;
  /** Start-up ramp duration (s); 0 = no ramp. */
  readonly rampDuration: number;
  readonly characteristics: SeaCharacteristics;
  /** Human-readable derived inputs (e.g. the period derived from a wavelength). */
  readonly derived: Readonly<Record<string, number>>;

  constructor(args: {
    kind: SeaKind;
    amplitude: Float64Array;
    omega: Float64Array;
    direction: Float64Array;
    phase: Float64Array;
    depth: number;
    g?: number;
    rampDuration: number;
    characteristics: SeaCharacteristics;
    derived?: Record<string, number>;
  }) {
    const n = args.amplitude.length;
    if (args.omega.length !== n || args.direction.length !== n || args.phase.length !== n) {
      throw new RangeError('Sea: component arrays must have equal length');
    }
    this.kind = args.kind;
    this.n = n;
    this.g = args.g ?? G_DEFAULT;
    this.depth = args.depth;
    this.amplitude = Float64Array.from(args.amplitude);
    this.omega = Float64Array.from(args.omega);
    this.direction = Float64Array.from(args.direction);
    this.phase = Float64Array.from(args.phase);
    this.k = new Float64Array(n);
    this.cosDir = new Float64Array(n);
    this.sinDir = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      this.k[i] = waveNumber(this.omega[i], this.depth, this.g);
      this.cosDir[i] = cos(this.direction[i]);
      this.sinDir[i] = sin(this.direction[i]);
    }
    let one = true;
    for (let i = 1; i < n; i++) if (this.direction[i] !== this.direction[0]) one = false;
    this.longCrested = one;
    this.rampDuration = args.rampDuration;
    this.anchorCos = new Float64Array(n);
    this.anchorSin = new Float64Array(n);
    this.oneRotation = new Float64Array(2 * n);
    this.characteristics = args.characteristics;
    this.derived = Object.freeze({ ...(args.derived ?? {}) });
  }

  /** Scratch of the allocation-free forms (rampInto, elevationInto). */
  private readonly scratch = new Float64Array(3);

  /**
   * out[o] = ramp(time[0]) and elevation(x, y, time[0]) into out[o + 1], with no allocation (the
   * time in an array and the results written, not returned: V8 boxes doubles passed to or
   * returned from calls it does not inline). The same operations as ramp and elevation.
   */
  rampAndElevationInto(out: Float64Array, o: number, x: number, y: number, time: Float64Array): void {
    this.rampInto(out, o, time);
    const r = out[o];
    if (r === 0) { out[o + 1] = 0; return; }
    const t = time[0];
    let z = 0;
    const a = this.amplitude, w = this.omega, k = this.k, c = this.cosDir, s = this.sinDir, p = this.phase;
    const sc = this.scratch;
    for (let i = 0; i < this.n; i++) {
      sc[2] = w[i] * t - k[i] * (x * c[i] + y * s[i]) + p[i];
      sincosAt(sc, 2, sc, 0);
      z += a[i] * sc[1];
    }
    out[o + 1] = r * z;
  }

  /**
   * The run's output interval, so that originElevationInto keeps a table of the lag rotations its
   * rows need (one slot per row within a second). Without it, or on a grid finer than 1/64 s, the
   * rotations are computed per call: the same bits, more slowly.
   */
  setOutputGrid(_t0: number, interval: number): void {
    const n = this.n;
    const slots = interval >= 1 ? 1 : Math.ceil(1 / interval);
    if (!(interval > 0) || n === 0 || slots > LAG_SLOTS_MAX || slots * n > LAG_TABLE_MAX) { this.lagSlots = 0; return; }
    this.lagSlots = slots;
    this.lagDt = interval;
    this.lagOfSlot = new Float64Array(slots).fill(NaN);
    this.lagRot = new Float64Array(2 * n * slots);
  }

  /**
   * rampAndElevationInto at the earth origin, for output rows. With n = floor(t) and the lag
   * l = t - n (exact), each component is cos(omega n + phi) turned by omega l: the phases at the
   * whole second are kept while rows stay in it, and the turn by l' = l rounded to whole
   * nanoseconds comes from a table (setOutputGrid), corrected to l by its first-order term
   * (|omega (l - l')| < 1e-8, so its second-order term is below the rounding). Two products per
   * component instead of a sine and a cosine; the result differs from the direct sum only by the
   * rounding of omega t (below 1e-12 of the amplitude sum over a 600 s run,
   * tests/waves/sea.test.ts) and is a function of t alone: the same bits whatever the output
   * interval or the rows sampled before.
   */
  originElevationInto(out: Float64Array, o: number, time: Float64Array): void {
    if (!this.rowForm(out, o, time)) { out[o + 1] = 0; return; }
    const n = this.n, a = this.amplitude, w = this.omega, ca = this.anchorCos, sa = this.anchorSin;
    const rot = this.rowRotation, b = 2 * n * this.rowState[1], d = this.rowState[0];
    let z = 0;
    for (let i = 0; i < n; i++) {
      const c = rot[b + 2 * i], s = rot[b + 2 * i + 1], wd = w[i] * d;
      z += a[i] * (ca[i] * (c - s * wd) - sa[i] * (s + c * wd));
    }
    out[o + 1] = out[o] * z;
  }

  /**
   * The set-up of the row form at time[0] (originElevationInto; RowPhases uses it too): out[o] =
   * ramp. Where the ramp is not 0 (returns true), component i's phase is turned from
   * rowAnchorCos/rowAnchorSin[i] (omega_i n + phi_i) by [cos, sin] at rowRotation[b + 2 i],
   * b = 2 n rowState[1], and by omega_i rowState[0] to first order.
   */
  rowForm(out: Float64Array, o: number, time: Float64Array): boolean {
    this.rampInto(out, o, time);
    if (out[o] === 0) return false;
    const t = time[0], n = this.n, w = this.omega, sc = this.scratch;
    const sec = Math.floor(t);
    const lag = t - sec;
    const lagNs = Math.round(lag * 1e9) / 1e9;
    this.rowState[0] = lag - lagNs;
    if (sec !== this.anchorSecond) {
      const ca = this.anchorCos, sa = this.anchorSin, p = this.phase;
      for (let i = 0; i < n; i++) {
        sc[2] = w[i] * sec + p[i];
        sincosAt(sc, 2, sc, 0);
        sa[i] = sc[0];
        ca[i] = sc[1];
      }
      this.anchorSecond = sec;
    }
    let rot: Float64Array = this.lagRot, slot = 0;
    if (this.lagSlots > 0) {
      slot = Math.round(lagNs / this.lagDt) % this.lagSlots;
      if (this.lagOfSlot[slot] === lagNs) { this.rowRotation = rot; this.rowState[1] = slot; return true; }
      this.lagOfSlot[slot] = lagNs;
    } else {
      rot = this.oneRotation;
    }
    const b = 2 * n * slot;
    for (let i = 0; i < n; i++) {
      sc[2] = w[i] * lagNs;
      sincosAt(sc, 2, sc, 0);
      rot[b + 2 * i] = sc[1];
      rot[b + 2 * i + 1] = sc[0];
    }
    this.rowRotation = rot;
    this.rowState[1] = slot;
    return true;
  }

  /** The row form's current rotations (the lag table, or oneRotation without one) and [residual lag, slot]. */
  rowRotation: Float64Array = new Float64Array(0);
  readonly rowState = new Float64Array(2);
  /** The lag rotation of one call, without a table. */
  private readonly oneRotation: Float64Array;
  get rowAnchorCos(): Float64Array { return this.anchorCos; }
  get rowAnchorSin(): Float64Array { return this.anchorSin; }

  /** Whole second whose component phases anchorCos/anchorSin hold (NaN: none). */
  private anchorSecond = NaN;
  private readonly anchorCos: Float64Array;
  private readonly anchorSin: Float64Array;
  /** Lag-rotation table of originElevationInto: [cos, sin] of omega_i lag at 2 (slot n + i). */
  private lagSlots = 0;
  private lagDt = 1;
  private lagOfSlot = new Float64Array(0);
  private lagRot = new Float64Array(0);

  /** out[o] = ramp(time[0]), allocation-free (see rampAndElevationInto). */
  rampInto(out: Float64Array, o: number, time: Float64Array): void {
    const t = time[0];
    const Tr = this.rampDuration;
    if (t <= 0) { out[o] = Tr > 0 ? 0 : t < 0 ? 0 : 1; return; }
    if (t >= Tr) { out[o] = 1; return; }
    this.scratch[2] = (Math.PI * t) / Tr;
    sincosAt(this.scratch, 2, this.scratch, 0);
    out[o] = 0.5 * (1 - this.scratch[1]);
  }

  /** Start-up ramp in [0, 1]: 0 for t <= 0, 0.5 (1 - cos(pi t/Tr)) on [0, Tr], 1 after. */
  ramp(t: number): number {
    const Tr = this.rampDuration;
    if (t <= 0) return Tr > 0 ? 0 : t < 0 ? 0 : 1;
    if (t >= Tr) return 1;
    return 0.5 * (1 - cos((Math.PI * t) / Tr));
  }

  /**
   * theta[i] = phaseAt(i, x, y, t) for every component, by the same operations (the same bits).
   * A long-crested sea (one direction) computes x cos psi + y sin psi once: the same number for
   * every component.
   */
  phasesInto(theta: Float64Array, t: number, x: number, y: number): void {
    const n = this.n, w = this.omega, k = this.k, p = this.phase, c = this.cosDir, s = this.sinDir;
    if (this.longCrested) {
      const d = x * c[0] + y * s[0];
      for (let i = 0; i < n; i++) theta[i] = w[i] * t - k[i] * d + p[i];
    } else {
      for (let i = 0; i < n; i++) theta[i] = w[i] * t - k[i] * (x * c[i] + y * s[i]) + p[i];
    }
  }

  /** Phase theta_i at earth point (x, y) and time t. */
  phaseAt(i: number, x: number, y: number, t: number): number {
    return this.omega[i] * t - this.k[i] * (x * this.cosDir[i] + y * this.sinDir[i]) + this.phase[i];
  }

  /** Un-displaced Eulerian elevation (m, up) at earth point (x north, y east), ramp included. */
  elevation(x: number, y: number, t: number): number {
    const r = this.ramp(t);
    if (r === 0) return 0;
    let z = 0;
    const a = this.amplitude;
    const w = this.omega;
    const k = this.k;
    const c = this.cosDir;
    const s = this.sinDir;
    const p = this.phase;
    for (let i = 0; i < this.n; i++) z += a[i] * cos(w[i] * t - k[i] * (x * c[i] + y * s[i]) + p[i]);
    return r * z;
  }

  /**
   * Evaluates the surface on a regular earth grid for the renderer, into caller arrays (no allocation).
   * Vertex (i, j), i = 0..nx-1 along x (north), j = 0..ny-1 along y (east), index v = j*nx + i, at
   * (x0 + i dx, y0 + j dy). heights[v] = elevation (m, up, ramp included). If normals is given,
   * normals[3v..3v+2] = unit UPWARD normal in NED components (-dz/dx, -dz/dy, -1)/norm.
   * If displacement is given, displacement[2v..2v+1] = horizontal particle displacement (NED x, y)
   * times choppiness Q (notes §6): Q sum a coth(kh) (cos psi, sin psi) sin theta. Components with
   * wavelength < minWavelength (e.g. 2 grid cells) are skipped here only (never in the loads).
   */
  surfaceGrid(
    t: number,
    x0: number,
    y0: number,
    dx: number,
    dy: number,
    nx: number,
    ny: number,
    heights: Float32Array | Float64Array,
    normals: Float32Array | Float64Array | null = null,
    displacement: Float32Array | Float64Array | null = null,
    choppiness: number = 1,
    minWavelength: number = 0,
  ): void {
    const r = this.ramp(t);
    const kMax = minWavelength > 0 ? (2 * Math.PI) / minWavelength : Infinity;
    const h = this.depth;
    for (let j = 0; j < ny; j++) {
      const y = y0 + j * dy;
      for (let i = 0; i < nx; i++) {
        const x = x0 + i * dx;
        let z = 0;
        let zx = 0;
        let zy = 0;
        let ddx = 0;
        let ddy = 0;
        for (let m = 0; m < this.n; m++) {
          const k = this.k[m];
          if (k > kMax) continue;
          const a = this.amplitude[m];
          const c = this.cosDir[m];
          const s = this.sinDir[m];
          const th = this.omega[m] * t - k * (x * c + y * s) + this.phase[m];
          const ct = cos(th);
          z += a * ct;
          if (normals !== null || displacement !== null) {
            const st = sin(th);
            // d/dx of a cos(theta) = a k c sin(theta)
            zx += a * k * c * st;
            zy += a * k * s * st;
            if (displacement !== null) {
              const coth = h === Infinity || k * h > 20 ? 1 : 1 / tanh(k * h);
              ddx += a * coth * c * st;
              ddy += a * coth * s * st;
            }
          }
        }
        const v = j * nx + i;
        heights[v] = r * z;
        if (normals !== null) {
          const gx = r * zx;
          const gy = r * zy;
          const inv = 1 / Math.sqrt(gx * gx + gy * gy + 1);
          normals[3 * v] = -gx * inv;
          normals[3 * v + 1] = -gy * inv;
          normals[3 * v + 2] = -inv;
        }
        if (displacement !== null) {
          displacement[2 * v] = choppiness * r * ddx;
          displacement[2 * v + 1] = choppiness * r * ddy;
        }
      }
    }
  }

  /**
   * Packs up to maxCount components, largest amplitude first, for a shader: stride 6 per component
   * [a, omega, k, cos psi, sin psi, phi] (phi in [0, 2 pi)). Returns the number packed. Components
   * shorter than minWavelength are left out. The shader must multiply by ramp(t) itself.
   */
  packForShader(out: Float32Array, maxCount: number, minWavelength: number = 0): number {
    const idx: number[] = [];
    for (let i = 0; i < this.n; i++) if (!(minWavelength > 0) || (2 * Math.PI) / this.k[i] >= minWavelength) idx.push(i);
    idx.sort((p, q) => this.amplitude[q] - this.amplitude[p] || p - q);
    const m = Math.min(maxCount, idx.length, Math.floor(out.length / 6));
    for (let j = 0; j < m; j++) {
      const i = idx[j];
      const ph = this.phase[i] % (2 * Math.PI);
      const o = 6 * j;
      out[o] = this.amplitude[i];
      out[o + 1] = this.omega[i];
      out[o + 2] = this.k[i];
      out[o + 3] = this.cosDir[i];
      out[o + 4] = this.sinDir[i];
      out[o + 5] = ph < 0 ? ph + 2 * Math.PI : ph;
    }
    return m;
  }

  /** Copies of the component arrays (safe to modify). */
  copyComponents(): { a: Float64Array; omega: Float64Array; k: Float64Array; direction: Float64Array; phase: Float64Array } {
    return {
      a: this.amplitude.slice(),
      omega: this.omega.slice(),
      k: this.k.slice(),
      direction: this.direction.slice(),
      phase: this.phase.slice(),
    };
  }
}

/** A calm sea (no components). */
export function calmSea(depth_m: number = Infinity, g: number = G_DEFAULT): Sea {
  const e = new Float64Array(0);
  return new Sea({
    kind: 'none',
    amplitude: e,
    omega: e,
    direction: e,
    phase: e,
    depth: depth_m,
    g,
    rampDuration: 0,
    characteristics: {
      omega: NaN,
      period_s: NaN,
      wavelength_m: NaN,
      k: NaN,
      height_m: 0,
      steepness: 0,
      direction_rad: 0,
    },
  });
}

/**
 * A regular (monochromatic) wave. Exactly one of period_s / wavelength_m must be given (throws
 * RangeError otherwise; use buildSea for a validating, non-throwing path). The other is derived with
 * the finite-depth dispersion relation and reported in sea.derived.
 */
export function regularSea(inp: RegularSeaInput): Sea {
  const g = inp.g ?? G_DEFAULT;
  const h = inp.depth_m;
  const hasT = inp.period_s !== undefined && inp.period_s !== null;
  const hasL = inp.wavelength_m !== undefined && inp.wavelength_m !== null;
  if (hasT === hasL) throw new RangeError('regularSea: give exactly one of period_s and wavelength_m');
  let omega: number;
  let k: number;
  if (hasT) {
    omega = (2 * Math.PI) / (inp.period_s as number);
    k = waveNumber(omega, h, g);
  } else {
    k = (2 * Math.PI) / (inp.wavelength_m as number);
    omega = omegaFromK(k, h, g);
  }
  if (!(omega > 0) || !(k > 0) || !(inp.amplitude_m >= 0)) throw new RangeError('regularSea: invalid amplitude, period or wavelength');
  const T = (2 * Math.PI) / omega;
  const lambda = (2 * Math.PI) / k;
  const dir = deg(inp.direction_deg);
  return new Sea({
    kind: 'regular',
    amplitude: Float64Array.of(inp.amplitude_m),
    omega: Float64Array.of(omega),
    direction: Float64Array.of(dir),
    phase: Float64Array.of(deg(inp.phase_deg ?? 0)),
    depth: h,
    g,
    rampDuration: inp.ramp_s ?? DEFAULT_RAMP_S,
    characteristics: {
      omega,
      period_s: T,
      wavelength_m: lambda,
      k,
      height_m: 2 * inp.amplitude_m,
      steepness: (2 * inp.amplitude_m) / lambda,
      direction_rad: dir,
    },
    derived: hasT ? { wavelength_m: lambda, omega_rad_s: omega, k_rad_m: k } : { period_s: T, omega_rad_s: omega, k_rad_m: k },
  });
}

/**
 * Long-crested (or cos^n-spread) irregular sea by single summation with EQUAL-ENERGY bins:
 *  - the spectrum (JONSWAP, or PM = JONSWAP with gamma = 1) is integrated on [f_lo wp, f_hi wp];
 *    bin edges split its m0 into N equal parts;
 *  - omega_i is drawn uniformly inside bin i (seeded PRNG), so the frequencies are incommensurate and
 *    the record does not repeat;
 *  - a_i = Hs/sqrt(8 N), so sum a_i^2/2 = Hs^2/16 exactly (the < 0.2 % tail outside the range is
 *    folded in, and the DNV A_gamma normalisation error does not change Hs);
 *  - phi_i ~ U[0, 2 pi) (seeded PRNG); with spreading, psi_i = psi_mean + delta_i, delta_i drawn from
 *    D ~ cos^n by inverse CDF (each component its own frequency and direction).
 * PRNG draw order: N jitters, then N phases, then (if spreading) N directions.
 */
export function irregularSea(inp: IrregularSeaInput): Sea {
  const g = inp.g ?? G_DEFAULT;
  const N = inp.components ?? DEFAULT_COMPONENTS;
  const gamma = inp.spectrum === 'pm' ? 1 : (inp.gamma ?? 3.3);
  const { hs_m: hs, tp_s: tp } = inp;
  if (!(hs > 0) || !(tp > 0) || !(N >= 1) || !Number.isInteger(N) || !(gamma >= 1)) {
    throw new RangeError('irregularSea: invalid hs, tp, gamma or components');
  }
  const wp = (2 * Math.PI) / tp;
  const wlo = (inp.omega_min_factor ?? 0.5) * wp;
  const whi = (inp.omega_max_factor ?? 5) * wp;
  // cumulative energy table (trapezoid on a fine grid)
  const M = 4096;
  const cum = new Float64Array(M + 1);
  const dw = (whi - wlo) / M;
  const tabulate = (h: number) => {
    let prev = jonswapSpectrum(wlo, h, tp, gamma);
    for (let j = 1; j <= M; j++) {
      const cur = jonswapSpectrum(wlo + j * dw, h, tp, gamma);
      cum[j] = cum[j - 1] + 0.5 * (prev + cur) * dw;
      prev = cur;
    }
  };
  tabulate(hs);
  const m0range = cum[M];
  // S is proportional to Hs^2, so the equal-energy edges depend on the shape alone: for an Hs whose
  // square underflows (below ~1e-154 m) the table is all zeros, and the edges came out NaN (0/0),
  // so the run stopped at t = 0 with a non-finite right-hand side. Tabulate the shape instead.
  if (!(m0range > 0)) tabulate(1);
  const m0edges = cum[M];
  const edges = new Float64Array(N + 1);
  edges[0] = wlo;
  edges[N] = whi;
  let jj = 0;
  for (let i = 1; i < N; i++) {
    const target = (m0edges * i) / N;
    while (jj < M && cum[jj + 1] < target) jj++;
    const f = (target - cum[jj]) / (cum[jj + 1] - cum[jj]);
    edges[i] = wlo + (jj + f) * dw;
  }
  const { omega, phase, direction } = drawComponents(edges, N, inp.seed ?? 1, deg(inp.direction_deg), inp.spreading_n ?? 0);
  const amp = new Float64Array(N).fill(hs / Math.sqrt(8 * N));
  const dir0 = deg(inp.direction_deg);
  const kp = waveNumber(wp, inp.depth_m, g);
  return new Sea({
    kind: 'irregular',
    amplitude: amp,
    omega,
    direction,
    phase,
    depth: inp.depth_m,
    g,
    rampDuration: inp.ramp_s ?? DEFAULT_RAMP_S,
    characteristics: {
      omega: wp,
      period_s: tp,
      wavelength_m: (2 * Math.PI) / kp,
      k: kp,
      height_m: hs,
      steepness: (2 * Math.PI * hs) / (g * tp * tp),
      direction_rad: dir0,
    },
    derived: { gamma, omega_lo_rad_s: wlo, omega_hi_rad_s: whi, m0_spectrum_in_range_m2: m0range, m0_synth_m2: (hs * hs) / 16 },
  });
}

/**
 * The seeded draws of an equal-energy sea (irregularSea, spectrumTableSea): omega_i uniform in bin i
 * (edges), phases uniform in [0, 2 pi), and with spreading n > 0 directions from D ~ cos^n by
 * inverse CDF. PRNG draw order: N jitters, N phases, then N directions.
 */
function drawComponents(edges: Float64Array, N: number, seed: number, dir0: number, n: number): { omega: Float64Array; phase: Float64Array; direction: Float64Array } {
  const rng = new Random(seed);
  const omega = new Float64Array(N);
  for (let i = 0; i < N; i++) omega[i] = edges[i] + rng.nextFloat() * (edges[i + 1] - edges[i]);
  const phase = new Float64Array(N);
  for (let i = 0; i < N; i++) phase[i] = 2 * Math.PI * rng.nextFloat();
  const direction = new Float64Array(N).fill(dir0);
  if (n > 0) {
    // inverse CDF of cos^n on [-pi/2, pi/2]
    const K = 1024;
    const c = new Float64Array(K + 1);
    const dth = Math.PI / K;
    for (let j = 1; j <= K; j++) {
      const t0 = -Math.PI / 2 + (j - 1) * dth;
      const t1 = t0 + dth;
      c[j] = c[j - 1] + 0.5 * (pow(Math.max(cos(t0), 0), n) + pow(Math.max(cos(t1), 0), n)) * dth;
    }
    for (let i = 0; i < N; i++) {
      const target = rng.nextFloat() * c[K];
      let lo = 0;
      let hi = K;
      while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        if (c[mid] < target) lo = mid;
        else hi = mid;
      }
      const f = c[hi] > c[lo] ? (target - c[lo]) / (c[hi] - c[lo]) : 0;
      direction[i] = dir0 - Math.PI / 2 + (lo + f) * dth;
    }
  }
  return { omega, phase, direction };
}

export interface SpectrumTableSeaInput {
  /** Abscissae, increasing: frequency f (Hz) or omega (rad/s) as `variable` says. */
  readonly x: ArrayLike<number>;
  /** One-sided spectral density at x: m^2/Hz for f, m^2 s/rad for omega; linear between points. */
  readonly s: ArrayLike<number>;
  readonly variable: 'frequency_hz' | 'omega_rad_s';
  readonly components?: number;
  readonly seed?: number;
  readonly direction_deg: number;
  readonly spreading_n?: number;
  readonly ramp_s?: number;
  readonly depth_m: number;
  readonly g?: number;
}

/**
 * A long-crested (or cos^n-spread) sea from a tabulated spectrum (sea.type = "spectrum"): a
 * measured or design S(f) or S(omega), linear between its points and zero outside them, by the
 * same single summation with equal-energy bins and seeded phases as irregularSea (same draws):
 * a_i = sqrt(2 m0 / N) with m0 the table's exact integral, so Hs = 4 sqrt(m0).
 */
export function spectrumTableSea(inp: SpectrumTableSeaInput): Sea {
  const g = inp.g ?? G_DEFAULT;
  const N = inp.components ?? DEFAULT_COMPONENTS;
  const toOmega = inp.variable === 'frequency_hz' ? 2 * Math.PI : 1;
  const n = inp.x.length;
  const w = new Float64Array(n), S = new Float64Array(n);
  for (let i = 0; i < n; i++) { w[i] = inp.x[i] * toOmega; S[i] = inp.s[i] / toOmega; }
  let m0 = 0, ip = 0;
  for (let i = 1; i < n; i++) {
    m0 += 0.5 * (S[i - 1] + S[i]) * (w[i] - w[i - 1]);
    if (S[i] > S[ip]) ip = i;
  }
  if (!(n >= 2) || !(m0 > 0) || !(N >= 1) || !Number.isInteger(N)) throw new RangeError('spectrumTableSea: invalid table or components');
  const wlo = w[0], whi = w[n - 1];
  const M = 4096;
  const cum = new Float64Array(M + 1);
  const dw = (whi - wlo) / M;
  let seg = 0;
  const at = (om: number) => {
    while (seg < n - 2 && w[seg + 1] < om) seg++;
    const f = (om - w[seg]) / (w[seg + 1] - w[seg]);
    return S[seg] + Math.min(1, Math.max(0, f)) * (S[seg + 1] - S[seg]);
  };
  let prev = at(wlo);
  for (let j = 1; j <= M; j++) {
    const cur = at(j === M ? whi : wlo + j * dw);
    cum[j] = cum[j - 1] + 0.5 * (prev + cur) * dw;
    prev = cur;
  }
  const edges = new Float64Array(N + 1);
  edges[0] = wlo;
  edges[N] = whi;
  let jj = 0;
  for (let i = 1; i < N; i++) {
    const target = (cum[M] * i) / N;
    while (jj < M && cum[jj + 1] < target) jj++;
    const d = cum[jj + 1] - cum[jj];
    const f = d > 0 ? (target - cum[jj]) / d : 0;
    edges[i] = wlo + (jj + f) * dw;
  }
  const { omega, phase, direction } = drawComponents(edges, N, inp.seed ?? 1, deg(inp.direction_deg), inp.spreading_n ?? 0);
  const hs = 4 * Math.sqrt(m0);
  const amp = new Float64Array(N).fill(Math.sqrt((2 * m0) / N));
  const wp = w[ip];
  const tp = (2 * Math.PI) / wp;
  const kp = waveNumber(wp, inp.depth_m, g);
  return new Sea({
    kind: 'irregular',
    amplitude: amp,
    omega,
    direction,
    phase,
    depth: inp.depth_m,
    g,
    rampDuration: inp.ramp_s ?? DEFAULT_RAMP_S,
    characteristics: {
      omega: wp, period_s: tp, wavelength_m: (2 * Math.PI) / kp, k: kp, height_m: hs,
      steepness: (2 * Math.PI * hs) / (g * tp * tp), direction_rad: deg(inp.direction_deg),
    },
    derived: { hs_m: hs, tp_s: tp, m0_spectrum_m2: m0, omega_lo_rad_s: wlo, omega_hi_rad_s: whi },
  });
}
