/**
 * First-order wave excitation from a HydroDatabase as a ForceModel (docs/hydrodynamics.md §4).
 *
 * For every sea component i (regular or irregular, any direction, long- or short-crested):
 *   beta_i  = psi_i - psi                                   relative heading, following yaw
 *   theta_i = omega_i t - k_i (x cos psi_i + y sin psi_i) + phi_i   wave phase at CO, actual position
 *   F_s    += w(t) a_i Re{ X(omega_i, beta_i) e^{i theta_i} }
 * X interpolated linearly (Re, Im) in omega and periodically in beta over the database's headings;
 * a half-circle database of a port-starboard symmetric body is mirrored, X(2 pi - beta) =
 * P X(beta), P = diag(1, -1, 1, -1, 1, -1), only when the database says so. w(t) is the weight the
 * sea provides (its ramp). F_s is defined in the earth-fixed seakeeping frame (horizontal axes
 * turned by the yaw) and enters the body-frame equations rotated by the attitude,
 * tau = Rx(phi)^T Ry(theta)^T F_s (force and moment alike), so a first-order load has no
 * spurious mean component (issue 11 item 6). Mean drift is not here.
 *
 * Set-up: the frequency interpolation for every component is done once (a table over the
 * headings); a yaw change re-interpolates in beta only (no trig). The hot path allocates nothing.
 */
import type { ModelWarning } from '../body/forceModel.ts';
import type { Sea } from '../waves/sea.ts';
import { FramedWaveLayer, type DriftMode } from '../waves/framedLayer.ts';
import { motionRaoTable, type LinearBodyMatrices } from './motionRao.ts';
import { meanDriftTable } from './drift.ts';
import type { HydroDatabase } from './database.ts';
import { cos, sin } from '../math/detmath.ts';

const MIRROR = [1, -1, 1, -1, 1, -1] as const;
const TWO_PI = 2 * Math.PI;

function wrap2pi(a: number): number {
  let r = a % TWO_PI;
  if (r < 0) r += TWO_PI;
  return r;
}

/** The database's headings on the full circle [0, 2 pi): angles, source index and mirror flag, ascending. */
export function fullCircleHeadings(db: HydroDatabase): { beta: Float64Array; src: Int32Array; mirror: Uint8Array } {
  const list: { b: number; src: number; m: boolean }[] = [];
  const add = (b: number, src: number, m: boolean) => {
    const w = wrap2pi(b);
    if (!list.some((e) => Math.abs(e.b - w) < 1e-9 || Math.abs(e.b - w) > TWO_PI - 1e-9)) list.push({ b: w, src, m });
  };
  db.headings.forEach((b, h) => add(b, h, false));
  if (db.mirroredHeadings) db.headings.forEach((b, h) => add(-b, h, true));
  list.sort((a, b) => a.b - b.b);
  return { beta: Float64Array.from(list.map((e) => e.b)), src: Int32Array.from(list.map((e) => e.src)), mirror: Uint8Array.from(list.map((e) => (e.m ? 1 : 0))) };
}

/** Bracket of beta (rad) in a sorted periodic grid: index lo, weight of hi; hi = (lo + 1) mod n. */
function periodicBracket(grid: Float64Array, beta: number, out: Float64Array): number {
  const n = grid.length;
  const b = wrap2pi(beta);
  if (n === 1) { out[0] = 0; return 0; }
  let lo = n - 1;
  for (let h = 0; h < n; h++) { if (grid[h] <= b) lo = h; else break; }
  if (b < grid[0]) lo = n - 1;
  const next = lo + 1 < n ? grid[lo + 1] : grid[0] + TWO_PI;
  const start = b >= grid[lo] ? grid[lo] : grid[lo] - TWO_PI;
  const span = next - start;
  out[0] = span > 0 ? (b - start) / span : 0;
  return lo;
}

/**
 * X(omega, beta) per unit amplitude (N/m, N m/m) about CO, phase relative to the elevation at CO,
 * e^{+i omega t}; k is the wave number (for the reference-point shift). Set-up use (allocates nothing).
 */
export class ExcitationTable {
  readonly db: HydroDatabase;
  readonly beta: Float64Array;
  private readonly src: Int32Array;
  private readonly mirror: Uint8Array;
  private readonly w = new Float64Array(1);

  constructor(db: HydroDatabase) {
    this.db = db;
    const h = fullCircleHeadings(db);
    this.beta = h.beta; this.src = h.src; this.mirror = h.mirror;
  }

  /** Frequency bracket: index and weight, clamped to the table (caller warns). */
  private omegaBracket(omega: number, out: Float64Array): number {
    const om = this.db.excitationOmega;
    const n = om.length;
    if (omega <= om[0]) { out[0] = 0; return 0; }
    if (omega >= om[n - 1]) { out[0] = 0; return n - 1; }
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (om[m] <= omega) lo = m; else hi = m; }
    out[0] = (omega - om[lo]) / (om[hi] - om[lo]);
    return lo;
  }

  /** Writes X at (omega, full-circle heading index hf) into re/im at offset o. */
  atHeadingIndex(omega: number, k: number, hf: number, re: Float64Array, im: Float64Array, o: number): void {
    const db = this.db;
    const nH = db.headings.length;
    const iw = this.omegaBracket(omega, this.w);
    const f = this.w[0];
    const iw2 = Math.min(iw + 1, db.excitationOmega.length - 1);
    const h = this.src[hf], m = this.mirror[hf] === 1;
    for (let d = 0; d < 6; d++) {
      const a = (iw * nH + h) * 6 + d, b = (iw2 * nH + h) * 6 + d;
      const s = m ? MIRROR[d] : 1;
      re[o + d] = s * ((1 - f) * db.excitationRe[a] + f * db.excitationRe[b]);
      im[o + d] = s * ((1 - f) * db.excitationIm[a] + f * db.excitationIm[b]);
    }
    // Reference point r (in {b}) to CO: phase of the elevation at r relative to CO, and M_CO = M_r + r x F.
    const r = db.referencePoint_m;
    if (r[0] !== 0 || r[1] !== 0 || r[2] !== 0) {
      const beta = this.beta[hf];
      const shift = -k * (r[0] * cos(beta) + r[1] * sin(beta));
      const cs = cos(shift), sn = sin(shift);
      for (let d = 0; d < 6; d++) {
        const x = re[o + d] * cs - im[o + d] * sn, y = re[o + d] * sn + im[o + d] * cs;
        re[o + d] = x; im[o + d] = y;
      }
      for (const part of [re, im]) {
        const Fx = part[o], Fy = part[o + 1], Fz = part[o + 2];
        part[o + 3] += r[1] * Fz - r[2] * Fy;
        part[o + 4] += r[2] * Fx - r[0] * Fz;
        part[o + 5] += r[0] * Fy - r[1] * Fx;
      }
    }
  }

  /** X(omega, beta) with periodic linear interpolation in beta (set-up and analysis use). */
  at(omega: number, k: number, beta: number, re: Float64Array, im: Float64Array): void {
    const wb = new Float64Array(1);
    const lo = periodicBracket(this.beta, beta, wb);
    const hi = (lo + 1) % this.beta.length;
    const r1 = new Float64Array(6), i1 = new Float64Array(6), r2 = new Float64Array(6), i2 = new Float64Array(6);
    this.atHeadingIndex(omega, k, lo, r1, i1, 0);
    this.atHeadingIndex(omega, k, hi, r2, i2, 0);
    const f = wb[0];
    for (let d = 0; d < 6; d++) { re[d] = (1 - f) * r1[d] + f * r2[d]; im[d] = (1 - f) * i1[d] + f * i2[d]; }
  }
}

/** Energy-weighted relative wavenumber excess over deep water (whole sea) above which a deep-water database in finite depth is warned about. */
export const DEPTH_WARNING_EXCESS = 0.02;

/** A gap between neighbouring headings above this is too wide to interpolate the excitation across. */
export const WIDE_HEADING_GAP_RAD = Math.PI / 4;

/** The arcs (from, to; rad, ascending, to may exceed 2 pi) between the database's full-circle headings wider than WIDE_HEADING_GAP_RAD. */
export function wideHeadingGaps(db: HydroDatabase): { from: number; to: number }[] {
  const beta = fullCircleHeadings(db).beta;
  const gaps: { from: number; to: number }[] = [];
  if (beta.length === 0) return gaps;
  for (let i = 0; i < beta.length; i++) {
    const from = beta[i], to = i + 1 < beta.length ? beta[i + 1] : beta[0] + TWO_PI;
    if (to - from > WIDE_HEADING_GAP_RAD + 1e-9) gaps.push({ from, to });
  }
  return gaps;
}

/**
 * Warns when sea energy arrives, at the vessel's initial heading, from relative headings inside a
 * wide gap of the database (e.g. a file with 0 and 180 deg but nothing between): the excitation
 * there is interpolated across the gap (for roll, between two zero values).
 */
export function headingGapWarnings(sea: Sea, db: HydroDatabase, heading_rad: number): ModelWarning[] {
  const gaps = wideHeadingGaps(db);
  if (gaps.length === 0) return [];
  let inGap = 0, total = 0;
  const hit = new Set<number>();
  for (let i = 0; i < sea.n; i++) {
    const e = sea.amplitude[i] * sea.amplitude[i];
    total += e;
    const b = wrap2pi(sea.direction[i] - heading_rad);
    const g = gaps.findIndex((gap) => (b > gap.from && b < gap.to) || (b + TWO_PI > gap.from && b + TWO_PI < gap.to));
    if (g >= 0) { inGap += e; hit.add(g); }
  }
  if (!(total > 0) || inGap === 0) return [];
  const deg = (a: number) => (a * 180 / Math.PI).toFixed(1);
  const arcs = [...hit].map((g) => `${deg(gaps[g].from)} and ${deg(wrap2pi(gaps[g].to) || TWO_PI)} deg`).join(', ');
  return [{
    code: 'hydro.heading_gap',
    message: `${db.name}: ${(100 * inGap / total).toFixed(1)} % of the wave energy arrives (at the initial heading) from relative headings the database does not cover: no headings between ${arcs}; the excitation there is interpolated across the gap and is not reliable (compute those headings, or their mirror images for a port-starboard symmetric body).`,
  }];
}

/** Validity warnings of the database excitation with this sea. */
export function bemExcitationWarnings(sea: Sea, db: HydroDatabase): ModelWarning[] {
  const w: ModelWarning[] = [];
  const om = db.excitationOmega;
  let below = 0, above = 0, total = 0;
  for (let i = 0; i < sea.n; i++) {
    const e = sea.amplitude[i] * sea.amplitude[i];
    total += e;
    if (sea.omega[i] < om[0]) below += e;
    if (sea.omega[i] > om[om.length - 1]) above += e;
  }
  if (total > 0 && below > 0) w.push({ code: 'hydro.excitation_low_frequency', message: `${(100 * below / total).toFixed(1)} % of the wave energy is below the database's lowest frequency ${om[0].toFixed(3)} rad/s: its excitation is held at that frequency's value.` });
  if (total > 0 && above > 0) w.push({ code: 'hydro.excitation_high_frequency', message: `${(100 * above / total).toFixed(1)} % of the wave energy is above the database's highest frequency ${om[om.length - 1].toFixed(3)} rad/s: its excitation is held at that frequency's value.` });
  const dbDeep = !Number.isFinite(db.waterDepth_m), seaDeep = !Number.isFinite(sea.depth);
  if (dbDeep && !seaDeep) {
    // Deep-water coefficients in finite depth: only the waves that feel the bottom (kh < pi,
    // longer than twice the depth) differ, so a short-period sea in moderate depth says nothing;
    // nor does one whose wavenumbers differ by less than DEPTH_WARNING_EXCESS, energy-weighted
    // over the whole sea (an 8 s wave in 40 m: 1.2 %), well inside the model's other errors.
    let shallow = 0, excess = 0;
    for (let i = 0; i < sea.n; i++) {
      if (!(sea.k[i] * sea.depth < Math.PI)) continue;
      const e = sea.amplitude[i] * sea.amplitude[i];
      shallow += e;
      excess += e * (sea.k[i] * sea.g / (sea.omega[i] * sea.omega[i]) - 1);
    }
    if (total > 0 && shallow > 0 && excess / total > DEPTH_WARNING_EXCESS) {
      w.push({ code: 'hydro.depth_mismatch', message: `The database was computed for infinite water depth; ${(100 * shallow / total).toFixed(1)} % of the wave energy is in waves longer than twice the ${sea.depth} m depth (kh < pi), which feel the bottom (their wavenumber ${(100 * excess / shallow).toFixed(1)} % above deep water's, energy-weighted): the deep-water coefficients are used as they are.` });
    }
  } else if (dbDeep !== seaDeep || (!dbDeep && Math.abs(db.waterDepth_m - sea.depth) > 1e-6 * sea.depth)) {
    w.push({ code: 'hydro.depth_mismatch', message: `The database was computed for water depth ${dbDeep ? 'infinite' : db.waterDepth_m + ' m'}, the sea has ${seaDeep ? 'infinite' : sea.depth + ' m'}: the coefficients are used as they are.` });
  }
  return w;
}

/**
 * A WaveLayerModel, so a live sea change cross-fades it like the closed form (waves/blend.ts):
 * only the excitation (and the drawn sea) is blended; its constant radiation damping is zero, the
 * radiation memory of the vessel model carries the radiation through the change. Its frame, drift
 * and rows are waves/framedLayer.ts's; here the database's tables on its full-circle heading grid.
 */
export class BemExcitationModel extends FramedWaveLayer {
  readonly warnings: ModelWarning[];
  readonly db: HydroDatabase;
  readonly table: ExcitationTable;
  /** Per component, X on the full-circle heading grid: ((i * nHf) + h) * 6 + d. */
  private readonly tabRe: Float64Array;
  private readonly tabIm: Float64Array;
  private readonly nHf: number;
  /** Per component, the run's motion RAO on the same grid (prepareFrame), laid out as tabRe. */
  private raoRe: Float64Array;
  private raoIm: Float64Array;
  /** Per component, the mean drift (surge, sway, yaw per m^2) on the grid: ((i * nHf) + h) * 3 + d. */
  private driftTable: Float64Array;
  private readonly wb = new Float64Array(1);

  /** driftChannels: the drift's channels too (hydrodynamics.drift on and the database has drift data). */
  constructor(sea: Sea, db: HydroDatabase, driftChannels = false) {
    super(sea, driftChannels);
    this.db = db;
    this.table = new ExcitationTable(db);
    this.warnings = bemExcitationWarnings(sea, db);
    const n = sea.n, nHf = this.table.beta.length;
    this.nHf = nHf;
    this.tabRe = new Float64Array(n * nHf * 6);
    this.tabIm = new Float64Array(n * nHf * 6);
    for (let i = 0; i < n; i++) for (let h = 0; h < nHf; h++) {
      this.table.atHeadingIndex(sea.omega[i], sea.k[i], h, this.tabRe, this.tabIm, (i * nHf + h) * 6);
    }
    this.raoRe = new Float64Array(n * nHf * 6);
    this.raoIm = new Float64Array(n * nHf * 6);
    this.driftTable = new Float64Array(n * nHf * 3);
  }

  /** Component i's bracket on the heading grid at vessel heading psi: lo (and hi), weight in this.wb[0]. */
  private bracket(i: number, psi: number): number {
    return periodicBracket(this.table.beta, this.sea.direction[i] - psi, this.wb);
  }

  protected updateHeading(psi: number, cc: Float64Array, ss: Float64Array): void {
    const sea = this.sea, nHf = this.nHf;
    const tr = this.tabRe, ti = this.tabIm;
    for (let i = 0; i < sea.n; i++) {
      const lo = this.bracket(i, psi);
      const hi = lo + 1 < nHf ? lo + 1 : 0;
      const f = this.wb[0], a = sea.amplitude[i];
      const p = (i * nHf + lo) * 6, q = (i * nHf + hi) * 6, o = 6 * i;
      for (let d = 0; d < 6; d++) {
        const xr = (1 - f) * tr[p + d] + f * tr[q + d];
        const xi = (1 - f) * ti[p + d] + f * ti[q + d];
        // a Re{(xr + i xi) e^{i theta}} = a xr cos theta - a xi sin theta
        cc[o + d] = a * xr;
        ss[o + d] = -a * xi;
      }
    }
  }

  protected updatePrediction(psi: number, pc: Float64Array, ps: Float64Array): void {
    const sea = this.sea, nHf = this.nHf, rr = this.raoRe, ri = this.raoIm;
    for (let i = 0; i < sea.n; i++) {
      const lo = this.bracket(i, psi);
      const hi = lo + 1 < nHf ? lo + 1 : 0;
      const f = this.wb[0], a = sea.amplitude[i];
      const p = (i * nHf + lo) * 6, q = (i * nHf + hi) * 6, o = 3 * i;
      for (let m = 0; m < 3; m++) {
        const d = m < 2 ? m : 5; // surge, sway, yaw
        pc[o + m] = a * ((1 - f) * rr[p + d] + f * rr[q + d]);
        ps[o + m] = -a * ((1 - f) * ri[p + d] + f * ri[q + d]);
      }
    }
  }

  protected updateDrift(psi: number, T: Float64Array): void {
    const sea = this.sea, nHf = this.nHf, D = this.driftTable;
    for (let i = 0; i < sea.n; i++) {
      const lo = this.bracket(i, psi);
      const hi = lo + 1 < nHf ? lo + 1 : 0;
      const f = this.wb[0];
      const p = (i * nHf + lo) * 3, q = (i * nHf + hi) * 3, o = 3 * i;
      for (let d = 0; d < 3; d++) T[o + d] = (1 - f) * D[p + d] + f * D[q + d];
    }
  }

  /** The run's RAOs on the database's heading grid, with its A(omega), B(omega) (hydro/motionRao.ts); the drift with them. */
  prepareFrame(body: LinearBodyMatrices, drift: DriftMode): void {
    const sea = this.sea, db = this.db, nHf = this.nHf;
    // The database's own A(omega), B(omega) for the drift (the physical one of the database's body);
    // the run's fitted memory, when given, for the frame (what the time domain integrates).
    const ownAt = (i: number, A: Float64Array, B: Float64Array): void => radiationAtOmega(db, sea.omega[i], A, B);
    const own = motionRaoTable(sea.omega, nHf, this.tabRe, this.tabIm, body, ownAt);
    const at = body.radiationAt;
    const frameAt = at ? (i: number, A: Float64Array, B: Float64Array): void => at(sea.omega[i], A, B) : ownAt;
    const rao = at ? motionRaoTable(sea.omega, nHf, this.tabRe, this.tabIm, body, frameAt) : own;
    this.frameSystem = { body, radiationAt: frameAt };
    this.raoRe = rao.re; this.raoIm = rao.im;
    const table = meanDriftTable(db, sea.omega, this.table, own.re, own.im);
    this.hasDrift = table !== null;
    if (table) this.driftTable = table;
    this.framed = true;
    this.setDrift(drift);
    this.resetCaches();
  }

  frameHeadingCount(): number { return this.nHf; }
  /** Grid heading g is the wave direction relative to the vessel beta_g: vessel heading direction_i - beta_g. */
  frameHeadingAt(i: number, g: number): number { return this.sea.direction[i] - this.table.beta[g]; }
  useFrameRaos(re: Float64Array, im: Float64Array): void { this.raoRe = re; this.raoIm = im; this.resetCaches(); }

  /** Zero: with a database the radiation is in the memory (no frequency-dependent constant damping to blend). */
  radiationDampingAt(_time: Float64Array, out: Float64Array): void { out.fill(0); }
}

/** A(omega), B(omega) of the database (36 each), linear in omega, held at the ends of its grid. */
export function radiationAtOmega(db: HydroDatabase, omega: number, A: Float64Array, B: Float64Array): void {
  const w = db.omega, n = w.length;
  let lo = 0, f = 0;
  if (omega <= w[0]) { lo = 0; f = 0; } else if (omega >= w[n - 1]) { lo = n - 1; f = 0; } else {
    let hi = n - 1;
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (w[m] <= omega) lo = m; else hi = m; }
    f = (omega - w[lo]) / (w[lo + 1] - w[lo]);
  }
  const hi = Math.min(lo + 1, n - 1);
  const a0 = db.addedMass[lo], a1 = db.addedMass[hi], b0 = db.radiationDamping[lo], b1 = db.radiationDamping[hi];
  for (let p = 0; p < 36; p++) { A[p] = (1 - f) * a0[p] + f * a1[p]; B[p] = (1 - f) * b0[p] + f * b1[p]; }
}
