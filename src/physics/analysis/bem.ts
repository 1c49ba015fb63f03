/**
 * RAOs from BEM coefficients (the layout of tests/reference/barge_bem.json: Capytaine added mass,
 * radiation damping and excitation in x forward, y PORT, z UP, e^{+i omega t}, about the midship
 * waterline point), solved with the project's rigid-body mass, restoring and viscous damping:
 *   [-omega^2 (M_RB + A_bem) + i omega (B_bem + D_visc) + C] x = F_bem.
 * The frame change happens here, never in the data: the body frame is the file's rotated by 180 deg
 * about x, so vectors and 6x6 matrices map with S = diag(1, -1, -1, 1, -1, -1) (A_ned = S A S,
 * F_ned = S F), and our heading beta (towards, from the bow to starboard) is the file's
 * beta_n = -beta (mod 360). A heading the file lacks is taken from its mirror image with the
 * port-starboard symmetry X(360 - b) = P X(b), P = diag(1, -1, 1, -1, 1, -1).
 */
import { frequencyResponse, type ComplexVector } from './linearModes.ts';
import { cos, sin } from '../math/detmath.ts';

export const BEM_FRAME_SIGN = [1, -1, -1, 1, -1, -1] as const;
const MIRROR_SIGN = [1, -1, 1, -1, 1, -1] as const;
const DOFS = ['Surge', 'Sway', 'Heave', 'Roll', 'Pitch', 'Yaw'] as const;

type AmpPhase = { amp: readonly number[]; phase_deg: readonly number[] };

/** The part of the BEM file this module reads. */
export interface BemData {
  readonly omega: readonly number[];
  readonly headings_deg: readonly number[];
  readonly bem: {
    readonly added_mass_6x6: readonly (readonly (readonly number[])[])[];
    readonly radiation_damping_6x6: readonly (readonly (readonly number[])[])[];
    readonly excitation: Readonly<Record<string, Readonly<Record<string, AmpPhase>>>>;
  };
}

/** The body's own matrices about CO in NED (6x6 row-major): rigid-body mass, restoring, viscous damping. */
export interface BodyMatrices {
  readonly M_RB: Float64Array;
  readonly C: Float64Array;
  readonly D: Float64Array;
}

function norm360(d: number): number {
  const r = ((d % 360) + 360) % 360;
  return Math.abs(r - 360) < 1e-9 ? 0 : r;
}

/** BEM excitation (N, N m per m) in NED at our heading and frequency index i; null if the file has neither the heading nor its mirror. */
export function bemExcitationNed(data: BemData, headingDeg: number, i: number): ComplexVector | null {
  const bn = norm360(-headingDeg);
  const has = (h: number) => data.headings_deg.some((x) => Math.abs(norm360(x) - h) < 1e-9);
  let key: number, mirror = false;
  if (has(bn)) key = bn;
  else if (has(norm360(360 - bn))) { key = norm360(360 - bn); mirror = true; } else return null;
  const table = data.bem.excitation[String(key)];
  const re = new Float64Array(6), im = new Float64Array(6);
  DOFS.forEach((d, j) => {
    const s = BEM_FRAME_SIGN[j] * (mirror ? MIRROR_SIGN[j] : 1);
    const ph = table[d].phase_deg[i] * Math.PI / 180;
    re[j] = s * table[d].amp[i] * cos(ph);
    im[j] = s * table[d].amp[i] * sin(ph);
  });
  return { re, im };
}

/** A file 6x6 matrix (added mass or damping) at frequency index i, in NED, row-major. */
export function bemMatrixNed(m: readonly (readonly number[])[]): Float64Array {
  const out = new Float64Array(36);
  for (let r = 0; r < 6; r++) for (let c = 0; c < 6; c++) out[r * 6 + c] = BEM_FRAME_SIGN[r] * BEM_FRAME_SIGN[c] * m[r][c];
  return out;
}

/** Coupled 6-DOF RAOs (m/m, rad/m, NED, e^{+i omega t}) at every frequency of the file, for our heading. */
export function bemRaos(data: BemData, headingDeg: number, body: BodyMatrices): { omega: number[]; rao: ComplexVector[] } {
  const rao: ComplexVector[] = [];
  data.omega.forEach((w, i) => {
    const F = bemExcitationNed(data, headingDeg, i);
    if (!F) throw new Error(`the BEM data has no heading ${headingDeg} deg (or its mirror)`);
    const A = bemMatrixNed(data.bem.added_mass_6x6[i]);
    const B = bemMatrixNed(data.bem.radiation_damping_6x6[i]);
    rao.push(frequencyResponse({ M: body.M_RB, D: body.D, C: body.C }, w, F, B, A));
  });
  return { omega: [...data.omega], rao };
}
