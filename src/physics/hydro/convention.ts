/**
 * The ONE place where BEM data change convention into Seakeep's (see database.ts and
 * docs/hydrodynamics.md, "Conventions"). Every reader and the built-in database produce a
 * `CapytaineConventionData` (Capytaine's axes, headings and time convention, SI) and call
 * `toHydroDatabase`:
 *
 * - Axes: Capytaine's x forward, y to PORT, z UP is Seakeep's NED body frame rotated by 180 deg
 *   about x. 6-vectors map with S = diag(1, -1, -1, 1, -1, -1) (roll keeps its sign: both frames
 *   roll about the same +x; pitch and yaw flip with their axes), 6x6 matrices with S A S.
 * - Headings: Capytaine's wave_direction (towards, from +x towards +y = port) is beta_c;
 *   Seakeep's relative heading (towards, from +x towards starboard) is beta = -beta_c, wrapped
 *   into [0, 2 pi).
 * - Time: Capytaine's e^{-i omega t} becomes e^{+i omega t} by complex conjugation.
 * - WAMIT files (e^{+i omega t}, z up, y to port, heading from +x towards +y) are brought to the
 *   Capytaine convention by their reader (conjugation) before this, so there is one conversion.
 */
import type { ModelWarning } from '../body/forceModel.ts';
import { cos, sin } from '../math/detmath.ts';
import type { HydroDatabase, MeanDriftForm, MeanDriftTable } from './database.ts';
import type { CapytaineDriftTable } from './readers/wamit.ts';
import { noiseLevelDofs } from './noise.ts';

/** Sign of each DOF between Capytaine's axes and NED (a 180 deg rotation about x). */
export const CAPYTAINE_TO_NED_SIGN = [1, -1, -1, 1, -1, -1] as const;
/** Port-starboard mirror of a 6-vector in either frame: X(-beta) = P X(beta) for a symmetric hull. */
export const PORT_STARBOARD_MIRROR_SIGN = [1, -1, 1, -1, 1, -1] as const;

const TWO_PI = 2 * Math.PI;
const DOF_LABELS = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'] as const;

/** BEM data as Capytaine gives them: x forward, y port, z up, e^{-i omega t}, headings towards, from +x to +y. */
export interface CapytaineConventionData {
  readonly name: string;
  readonly source: string;
  readonly rho: number;
  readonly g: number;
  readonly waterDepth_m: number;
  /** Rotation centre (reference point of the matrices), Capytaine axes, m. */
  readonly rotationCentre_m: readonly [number, number, number];
  /** Finite frequencies, strictly ascending, > 0. */
  readonly omega: Float64Array;
  readonly addedMass: readonly Float64Array[];
  readonly radiationDamping: readonly Float64Array[];
  /** A at omega = infinity when the file has it. */
  readonly addedMassInfinite: Float64Array | null;
  readonly excitationOmega: Float64Array;
  /** Capytaine wave_direction (rad). */
  readonly headings: Float64Array;
  /** [(iw * nHeadings + ih) * 6 + dof], e^{-i omega t}. */
  readonly excitationRe: Float64Array;
  readonly excitationIm: Float64Array;
  readonly hydrostaticStiffness: Float64Array | null;
  readonly inertiaMatrix: Float64Array | null;
  /** Capytaine axes, m. */
  readonly centreOfGravity_m: readonly [number, number, number] | null;
  readonly displacedVolume_m3: number | null;
  readonly draft_m: number | null;
  readonly warnings: readonly ModelWarning[];
}

export interface ConversionOptions {
  /**
   * The hull is port-starboard symmetric: headings the data lack are filled from their mirror
   * image (X(-beta) = P X(beta)), so the result covers the full circle.
   */
  readonly mirrorPortStarboard?: boolean;
}

/** S A S for a row-major 6x6 matrix. */
export function matrixToNed(m: Float64Array): Float64Array {
  const out = new Float64Array(36);
  for (let r = 0; r < 6; r++) {
    for (let c = 0; c < 6; c++) out[r * 6 + c] = CAPYTAINE_TO_NED_SIGN[r] * CAPYTAINE_TO_NED_SIGN[c] * m[r * 6 + c];
  }
  return out;
}

/** Capytaine's wave_direction to Seakeep's relative heading in [0, 2 pi). */
export function headingToSeakeep(betaCapytaine: number): number {
  let b = -betaCapytaine % TWO_PI;
  if (b < 0) b += TWO_PI;
  // Round-off near a full turn (e.g. -(-1e-16)) must not give 2 pi.
  if (TWO_PI - b < 1e-9) b = 0;
  return b + 0; // never -0
}

function pointToNed(p: readonly [number, number, number]): [number, number, number] {
  return [p[0], -p[1] === 0 ? 0 : -p[1], -p[2] === 0 ? 0 : -p[2]];
}

const HEADING_TOL = 1e-6;

/**
 * The database in Seakeep's conventions. A_inf comes from the data when present, else it is
 * estimated with Ogilvie's relation (`estimateAddedMassInfinite`) and a warning says so.
 */
export function toHydroDatabase(raw: CapytaineConventionData, options: ConversionOptions = {}): HydroDatabase {
  const warnings: ModelWarning[] = [...raw.warnings];
  const addedMass = raw.addedMass.map(matrixToNed);
  const radiationDamping = raw.radiationDamping.map(matrixToNed);
  let addedMassInfinite: Float64Array;
  let addedMassInfiniteSource: 'file' | 'extrapolated';
  if (raw.addedMassInfinite) {
    addedMassInfinite = matrixToNed(raw.addedMassInfinite);
    addedMassInfiniteSource = 'file';
  } else {
    addedMassInfinite = estimateAddedMassInfinite(raw.omega, addedMass, radiationDamping);
    addedMassInfiniteSource = 'extrapolated';
    // The estimate suffers where B has not decayed by the last frequency (the kernel is truncated).
    const last = radiationDamping.length - 1;
    const slow: string[] = [];
    const noise = noiseLevelDofs({ omega: raw.omega, addedMass, radiationDamping }, null);
    for (let d = 0; d < 6; d++) {
      if (noise[d]) continue;
      let peak = 0;
      for (const m of radiationDamping) peak = Math.max(peak, Math.abs(m[d * 7]));
      if (peak > 0 && Math.abs(radiationDamping[last][d * 7]) > 0.1 * peak) slow.push(DOF_LABELS[d]);
    }
    warnings.push({
      code: 'hydro.addedMassInfinite.extrapolated',
      message: `${raw.name}: no omega = infinity in the data; A(infinity) estimated with Ogilvie's relation from ${raw.omega.length} frequencies up to ${raw.omega[last].toPrecision(3)} rad/s`
        + (slow.length ? `, less accurately for ${slow.join(', ')}, whose damping has not decayed there.` : '.'),
    });
  }

  // Excitation: conjugate, change axes, map the headings; optionally mirror the missing half.
  const nw = raw.excitationOmega.length;
  const nh = raw.headings.length;
  type Column = { beta: number; re: Float64Array; im: Float64Array };
  const columns: Column[] = [];
  for (let ih = 0; ih < nh; ih++) {
    const re = new Float64Array(nw * 6), im = new Float64Array(nw * 6);
    for (let iw = 0; iw < nw; iw++) {
      for (let d = 0; d < 6; d++) {
        const src = (iw * nh + ih) * 6 + d;
        re[iw * 6 + d] = CAPYTAINE_TO_NED_SIGN[d] * raw.excitationRe[src];
        im[iw * 6 + d] = -CAPYTAINE_TO_NED_SIGN[d] * raw.excitationIm[src];
      }
    }
    columns.push({ beta: headingToSeakeep(raw.headings[ih]), re, im });
  }
  const has = (beta: number) => columns.some((c) => angleDistance(c.beta, beta) < HEADING_TOL);
  if (options.mirrorPortStarboard) {
    for (const c of [...columns]) {
      const mirrored = headingToSeakeep(c.beta); // beta -> -beta, wrapped
      if (has(mirrored)) continue;
      const re = new Float64Array(nw * 6), im = new Float64Array(nw * 6);
      for (let k = 0; k < nw * 6; k++) {
        const s = PORT_STARBOARD_MIRROR_SIGN[k % 6];
        re[k] = s * c.re[k];
        im[k] = s * c.im[k];
      }
      columns.push({ beta: mirrored, re, im });
    }
  }
  columns.sort((a, b) => a.beta - b.beta);
  for (let i = 1; i < columns.length; i++) {
    if (angleDistance(columns[i].beta, columns[i - 1].beta) < HEADING_TOL) {
      throw new Error(`${raw.name}: wave_direction: two headings map to the same direction ${(columns[i].beta * 180 / Math.PI).toFixed(3)} deg (e.g. 0 and 360 deg).`);
    }
  }
  const headings = Float64Array.from(columns, (c) => c.beta);
  const nOut = columns.length;
  const excitationRe = new Float64Array(nw * nOut * 6);
  const excitationIm = new Float64Array(nw * nOut * 6);
  for (let ih = 0; ih < nOut; ih++) {
    for (let iw = 0; iw < nw; iw++) {
      for (let d = 0; d < 6; d++) {
        excitationRe[(iw * nOut + ih) * 6 + d] = columns[ih].re[iw * 6 + d];
        excitationIm[(iw * nOut + ih) * 6 + d] = columns[ih].im[iw * 6 + d];
      }
    }
  }
  const span = headingSpan(headings);
  if (span < TWO_PI - 1e-9 && nOut > 0) {
    warnings.push({
      code: 'hydro.headings.partial',
      message: `${raw.name}: the excitation has relative headings ${Array.from(headings, fmtDeg).join(', ')} deg only (Seakeep convention): ${largestGapText(headings)}; a sea from inside a wide gap is warned about when a run starts (hydro.heading_gap).`,
    });
  }

  return {
    name: raw.name,
    source: raw.source,
    rho: raw.rho,
    g: raw.g,
    waterDepth_m: raw.waterDepth_m,
    referencePoint_m: pointToNed(raw.rotationCentre_m),
    omega: Float64Array.from(raw.omega),
    addedMass,
    radiationDamping,
    addedMassInfinite,
    addedMassInfiniteSource,
    excitationOmega: Float64Array.from(raw.excitationOmega),
    headings,
    excitationRe,
    excitationIm,
    mirroredHeadings: false,
    hydrostaticStiffness: raw.hydrostaticStiffness ? matrixToNed(raw.hydrostaticStiffness) : null,
    inertiaMatrix: raw.inertiaMatrix ? matrixToNed(raw.inertiaMatrix) : null,
    centreOfGravity_m: raw.centreOfGravity_m ? pointToNed(raw.centreOfGravity_m) : null,
    displacedVolume_m3: raw.displacedVolume_m3,
    draft_m: raw.draft_m,
    warnings,
  };
}

function angleDistance(a: number, b: number): number {
  const d = Math.abs(a - b) % TWO_PI;
  return d > Math.PI ? TWO_PI - d : d;
}

/** The arc the sorted headings cover, counting the largest gap as the uncovered part. */
function headingSpan(sorted: Float64Array): number {
  if (sorted.length < 2) return 0;
  let largestGap = TWO_PI - (sorted[sorted.length - 1] - sorted[0]);
  for (let i = 1; i < sorted.length; i++) largestGap = Math.max(largestGap, sorted[i] - sorted[i - 1]);
  // Evenly spaced full-circle data have every gap equal to the step: call that full coverage.
  let smallestGap = Infinity;
  for (let i = 1; i < sorted.length; i++) smallestGap = Math.min(smallestGap, sorted[i] - sorted[i - 1]);
  return largestGap <= smallestGap * 1.5 ? TWO_PI : TWO_PI - largestGap;
}

/** "no headings between A and B deg (a G deg gap)" for the largest periodic gap of sorted headings. */
function largestGapText(sorted: Float64Array): string {
  let from = sorted[sorted.length - 1], to = sorted[0] + TWO_PI;
  for (let i = 1; i < sorted.length; i++) if (sorted[i] - sorted[i - 1] > to - from) { from = sorted[i - 1]; to = sorted[i]; }
  return `no headings between ${fmtDeg(from)} and ${fmtDeg(to % TWO_PI === 0 ? TWO_PI : to % TWO_PI)} deg (a ${fmtDeg(to - from)} deg gap)`;
}

function fmtDeg(rad: number): string {
  return (rad * 180 / Math.PI).toFixed(1);
}

/**
 * A(infinity) from finite-frequency data by Ogilvie's relation,
 *   A_inf = A(omega) + (1/omega) int_0^inf K(t) sin(omega t) dt,  K(t) = (2/pi) int_0^inf B(w) cos(w t) dw,
 * with K from the trapezoidal rule over the data (B taken as 0 beyond the last frequency), the
 * time integral up to t_max = min(60 s, pi / largest frequency step) (the sampled kernel repeats
 * with period 2 pi / step), and the estimate the median over the upper half of the frequencies.
 */
export function estimateAddedMassInfinite(omega: Float64Array, addedMass: readonly Float64Array[], damping: readonly Float64Array[]): Float64Array {
  const n = omega.length;
  const out = new Float64Array(36);
  if (n === 0) return out;
  if (n < 4) {
    out.set(addedMass[n - 1]);
    return out;
  }
  const wMax = omega[n - 1];
  let largestStep = omega[0];
  for (let k = 1; k < n; k++) largestStep = Math.max(largestStep, omega[k] - omega[k - 1]);
  const dt = TWO_PI / wMax / 20; // 20 points per period of the highest frequency
  const tMax = Math.min(60, Math.PI / largestStep);
  const nt = Math.max(2, Math.ceil(tMax / dt) + 1);
  const kernel = new Float64Array(nt);
  const cosTable = new Float64Array(n * nt);
  for (let k = 0; k < n; k++) for (let it = 0; it < nt; it++) cosTable[k * nt + it] = cos(omega[k] * it * dt);
  const weights = new Float64Array(n);
  for (let k = 0; k < n; k++) {
    const left = k > 0 ? omega[k] - omega[k - 1] : omega[0];
    const right = k < n - 1 ? omega[k + 1] - omega[k] : 0;
    weights[k] = 0.5 * (left + right);
  }
  const upper = [];
  for (let k = Math.floor(n / 2); k < n; k++) upper.push(k);
  const estimates = new Float64Array(upper.length);
  const sinRows = upper.map((k) => {
    const row = new Float64Array(nt);
    for (let it = 0; it < nt; it++) row[it] = sin(omega[k] * it * dt);
    return row;
  });
  for (let p = 0; p < 36; p++) {
    let anyDamping = false;
    for (let k = 0; k < n; k++) if (damping[k][p] !== 0) anyDamping = true;
    if (!anyDamping) {
      out[p] = addedMass[n - 1][p];
      continue;
    }
    for (let it = 0; it < nt; it++) {
      let s = 0;
      for (let k = 0; k < n; k++) s += weights[k] * damping[k][p] * cosTable[k * nt + it];
      kernel[it] = (2 / Math.PI) * s;
    }
    upper.forEach((k, u) => {
      const row = sinRows[u];
      let s = 0;
      for (let it = 0; it < nt; it++) s += (it === 0 || it === nt - 1 ? 0.5 : 1) * kernel[it] * row[it];
      estimates[u] = addedMass[k][p] + (s * dt) / omega[k];
    });
    const sorted = Array.from(estimates).sort((a, b) => a - b);
    out[p] = sorted[Math.floor(sorted.length / 2)];
  }
  return out;
}

/**
 * A far-field mean drift form in Capytaine's convention (scripts/bem/drift.py): per frequency the
 * radiation-radiation block rr[iw][d][m][n], per frequency and Capytaine wave_direction
 * q00[iw][d][h] and q0n[iw][d][h][n] (d = surge force, sway force, yaw moment; the motion RAO in
 * Capytaine's convention).
 */
export interface CapytaineDriftForm {
  readonly source: string;
  readonly omega: Float64Array;
  readonly headings: Float64Array;
  readonly rrRe: ArrayLike<number>;
  readonly rrIm: ArrayLike<number>;
  readonly q00: ArrayLike<number>;
  readonly q0nRe: ArrayLike<number>;
  readonly q0nIm: ArrayLike<number>;
}

/** Sign of the drift's surge force, sway force and yaw moment between Capytaine's axes and NED. */
const DRIFT_SIGN = [1, -1, -1] as const;

/**
 * The drift form in Seakeep's conventions: F_s = s_d F_c and v_c = S' conj(v_s) (S' = diag(1, S)),
 * so Q_s = s_d S' conj(Q_c) S'; headings beta = -beta_c; with mirrorPortStarboard the missing half
 * from Q(-beta) = s_d P' Q(beta) P' (P' = diag(1, P): the mirror image's motion, forces and moment).
 */
export function driftFormToSeakeep(raw: CapytaineDriftForm, options: ConversionOptions = {}): MeanDriftForm {
  const nw = raw.omega.length, nhc = raw.headings.length;
  const S = CAPYTAINE_TO_NED_SIGN, P = PORT_STARBOARD_MIRROR_SIGN;
  type Column = { beta: number; q00: Float64Array; q0nRe: Float64Array; q0nIm: Float64Array };
  const columns: Column[] = [];
  for (let h = 0; h < nhc; h++) {
    const q00 = new Float64Array(nw * 3), q0nRe = new Float64Array(nw * 18), q0nIm = new Float64Array(nw * 18);
    for (let iw = 0; iw < nw; iw++) for (let d = 0; d < 3; d++) {
      const sd = DRIFT_SIGN[d];
      q00[iw * 3 + d] = sd * raw.q00[(iw * 3 + d) * nhc + h];
      for (let n = 0; n < 6; n++) {
        const k = ((iw * 3 + d) * nhc + h) * 6 + n;
        q0nRe[(iw * 3 + d) * 6 + n] = sd * S[n] * raw.q0nRe[k];
        q0nIm[(iw * 3 + d) * 6 + n] = -sd * S[n] * raw.q0nIm[k];
      }
    }
    columns.push({ beta: headingToSeakeep(raw.headings[h]), q00, q0nRe, q0nIm });
  }
  if (options.mirrorPortStarboard) {
    for (const c of [...columns]) {
      const mirrored = headingToSeakeep(c.beta);
      if (columns.some((o) => angleDistance(o.beta, mirrored) < HEADING_TOL)) continue;
      const q00 = new Float64Array(nw * 3), q0nRe = new Float64Array(nw * 18), q0nIm = new Float64Array(nw * 18);
      for (let iw = 0; iw < nw; iw++) for (let d = 0; d < 3; d++) {
        const sd = d === 0 ? 1 : -1; // the mirror image's surge force, sway force, yaw moment
        q00[iw * 3 + d] = sd * c.q00[iw * 3 + d];
        for (let n = 0; n < 6; n++) {
          q0nRe[(iw * 3 + d) * 6 + n] = sd * P[n] * c.q0nRe[(iw * 3 + d) * 6 + n];
          q0nIm[(iw * 3 + d) * 6 + n] = sd * P[n] * c.q0nIm[(iw * 3 + d) * 6 + n];
        }
      }
      columns.push({ beta: mirrored, q00, q0nRe, q0nIm });
    }
  }
  columns.sort((a, b) => a.beta - b.beta);
  const nh = columns.length;
  const q00 = new Float64Array(nw * nh * 3), q0nRe = new Float64Array(nw * nh * 18), q0nIm = new Float64Array(nw * nh * 18);
  for (let ih = 0; ih < nh; ih++) for (let iw = 0; iw < nw; iw++) for (let d = 0; d < 3; d++) {
    q00[(iw * nh + ih) * 3 + d] = columns[ih].q00[iw * 3 + d];
    for (let n = 0; n < 6; n++) {
      q0nRe[((iw * nh + ih) * 3 + d) * 6 + n] = columns[ih].q0nRe[(iw * 3 + d) * 6 + n];
      q0nIm[((iw * nh + ih) * 3 + d) * 6 + n] = columns[ih].q0nIm[(iw * 3 + d) * 6 + n];
    }
  }
  const rrRe = new Float64Array(nw * 108), rrIm = new Float64Array(nw * 108);
  for (let iw = 0; iw < nw; iw++) for (let d = 0; d < 3; d++) for (let m = 0; m < 6; m++) for (let n = 0; n < 6; n++) {
    const k = (iw * 3 + d) * 36 + m * 6 + n;
    const f = DRIFT_SIGN[d] * S[m] * S[n];
    rrRe[k] = f * raw.rrRe[k];
    rrIm[k] = -f * raw.rrIm[k];
  }
  return { kind: 'form', source: raw.source, omega: Float64Array.from(raw.omega), headings: Float64Array.from(columns, (c) => c.beta), rrRe, rrIm, q00, q0nRe, q0nIm };
}

/**
 * A mean drift table (WAMIT .8/.9, readers/wamit.ts) in Seakeep's conventions: surge force as it
 * is, sway force and yaw moment negated (y to starboard, z down), headings beta = -beta_c, sorted.
 */
export function driftTableToSeakeep(raw: CapytaineDriftTable): MeanDriftTable {
  const nw = raw.omega.length, nhc = raw.headings.length;
  const order = Array.from(raw.headings, (b, h) => ({ beta: headingToSeakeep(b), h })).sort((a, b) => a.beta - b.beta);
  const values = new Float64Array(nw * nhc * 3);
  for (let iw = 0; iw < nw; iw++) order.forEach((o, ih) => {
    for (let d = 0; d < 3; d++) values[(iw * nhc + ih) * 3 + d] = DRIFT_SIGN[d] * raw.values[(iw * nhc + o.h) * 3 + d];
  });
  return { kind: 'table', source: raw.source, assumes: raw.assumes, omega: Float64Array.from(raw.omega), headings: Float64Array.from(order, (o) => o.beta), values };
}
