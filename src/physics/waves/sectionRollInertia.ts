/**
 * Roll added inertia of a ship section from 2-D potential theory, in the high-frequency limit.
 *
 * As omega -> infinity the free-surface condition becomes phi = 0 on z = 0, so the immersed
 * section plus its mirror image above the waterline (potential odd in z) rotate as one rigid,
 * doubly symmetric body in unbounded fluid about the waterline centre. Its added moment of
 * inertia J = -rho \oint phi dphi/dn ds (Newman, Marine Hydrodynamics, sec. 4.13) is found by a
 * direct boundary-element solve (Green's identity, constant panels, exact panel integrals of
 * ln r and its normal derivative); the section's share is J / 2. Strip theory: A44 = L a44.
 *
 * The rotation potential is odd in y and in z, so only the first quadrant is discretised and the
 * three image panels enter with signs -, -, +. Checked against the ellipse, J = rho pi (a^2 -
 * b^2)^2 / 8 (tests/core/sectionRollInertia.test.ts); docs/hydrodynamics.md compares the box
 * with the built-in BEM database.
 */
import { atan, atan2, cos, log, sin } from '../math/detmath.ts';
import { luSolve } from '../math/linalg.ts';
import STORED_UNITS from './sectionRollInertia.stored.json';

/** Default panels on the quarter boundary: 0.1 % from the converged box value (see the test). */
export const QUARTER_PANELS = 64;

/**
 * J / rho (m^4 per m) of the doubly symmetric body whose first-quadrant boundary runs
 * counter-clockwise through `quarter` (pairs [y, z], from the +y axis to the +z axis, y, z >= 0),
 * rotating about the origin. `quarter` is already split into the panels to use.
 */
export function rotationAddedInertiaQuarter(quarter: readonly (readonly [number, number])[]): number {
  const n = quarter.length - 1;
  if (n < 2) throw new RangeError('sectionRollInertia: at least 2 panels are needed');
  const y0 = new Float64Array(n), z0 = new Float64Array(n), ty = new Float64Array(n), tz = new Float64Array(n), len = new Float64Array(n);
  const my = new Float64Array(n), mz = new Float64Array(n), vn = new Float64Array(n);
  for (let j = 0; j < n; j++) {
    const [ya, za] = quarter[j], [yb, zb] = quarter[j + 1];
    const l = Math.sqrt((yb - ya) * (yb - ya) + (zb - za) * (zb - za));
    if (!(l > 0)) throw new RangeError(`sectionRollInertia: panel ${j} has zero length`);
    y0[j] = ya; z0[j] = za; ty[j] = (yb - ya) / l; tz[j] = (zb - za) / l; len[j] = l;
    my[j] = (ya + yb) / 2; mz[j] = (za + zb) / 2;
    // Outward normal of a counter-clockwise boundary is (t_z, -t_y); rigid rotation v = (-z, y).
    vn[j] = -mz[j] * tz[j] + my[j] * -ty[j];
  }
  // Image s: (y, z) -> (sy y, sz z), potential sign sy sz; a mirror reverses the orientation.
  const signs = [[1, 1], [-1, 1], [1, -1], [-1, -1]] as const;
  const A = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  const rhs = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    for (const [sy, sz] of signs) {
      const sign = sy * sz;
      for (let j = 0; j < n; j++) {
        // A single mirror reverses the boundary's direction; the double one (a half turn) keeps it.
        const reverse = sign < 0;
        const startY = sy * (reverse ? y0[j] + ty[j] * len[j] : y0[j]);
        const startZ = sz * (reverse ? z0[j] + tz[j] * len[j] : z0[j]);
        const tyi = (reverse ? -sy : sy) * ty[j], tzi = (reverse ? -sz : sz) * tz[j];
        const dy = my[i] - startY, dz = mz[i] - startZ;
        // Field point in the panel's local axes: along-panel start/end, signed normal distance.
        const xa = -(dy * tyi + dz * tzi), xb = xa + len[j];
        const eta = -(dy * tzi - dz * tyi);
        const self = sy === 1 && sz === 1 && i === j;
        const g = lnIntegral(xb, eta) - lnIntegral(xa, eta);
        // The angle the panel subtends at the field point, in (-pi, pi): no branch cut.
        const h = self ? 0 : atan2(eta * (xb - xa), xa * xb + eta * eta);
        A[i][j] += sign * h / (2 * Math.PI);
        rhs[i] += sign * vn[j] * g / (2 * Math.PI);
      }
    }
    A[i][i] += 0.5;
  }
  const phi = luSolve(A, rhs);
  if (!phi) throw new RangeError('sectionRollInertia: singular panel system');
  // Four quadrants contribute equally.
  let quarterSum = 0;
  for (let j = 0; j < n; j++) quarterSum += phi[j] * vn[j] * len[j];
  return -4 * quarterSum;
}

/**
 * a44 / rho (m^4 per m): the high-frequency roll added inertia about the waterline centre of a
 * rectangular section of breadth B and draft T (half of the B x 2T rectangle's J).
 */
export function rectangleRollAddedInertiaPerRho(breadth: number, draft: number, panels = QUARTER_PANELS): number {
  if (!(breadth > 0) || !(draft > 0)) throw new RangeError(`sectionRollInertia: breadth ${breadth} m and draft ${draft} m must be positive`);
  // J scales as draft^4 at a fixed B/T: solve once per shape (a few ms) and scale.
  const key = `${breadth / draft}/${panels}`;
  let unit = shapeCache.get(key) ?? (STORED_UNITS as Readonly<Record<string, number>>)[key];
  if (unit === undefined) {
    if (shapeCache.size >= 256) shapeCache.clear();
    unit = rectangleRollUnit(breadth / draft, panels);
    shapeCache.set(key, unit);
  }
  const t2 = draft * draft;
  return unit * t2 * t2;
}

/**
 * a44 / (rho T^4) of a rectangle of breadth over draft `ratio` on `panels` quarter panels: the
 * boundary-element solve itself (a few ms warm, 25-50 ms in a cold process, where it is the
 * largest part of a CLI run's set-up). sectionRollInertia.stored.json holds its value for the
 * built-in barge's B/T at the default loading (every preset's), made by
 * `npx tsx scripts/gen-roll-inertia.ts` and checked equal bit for bit by tests/sweep/coldStart.test.ts.
 */
export function rectangleRollUnit(ratio: number, panels = QUARTER_PANELS): number {
  return rotationAddedInertiaQuarter(rectangleQuarter(ratio / 2, 1, panels)) / 2;
}

/** a44 / (rho T^4) per B/T and panel count (pure: the value does not depend on what was cached). */
const shapeCache = new Map<string, number>();

/** First-quadrant boundary of the a x b half-width rectangle, cosine-spaced towards its corners. */
function rectangleQuarter(a: number, b: number, panels: number): [number, number][] {
  const onSide = Math.max(2, Math.round(panels * b / (a + b)));
  const onTop = Math.max(2, panels - onSide);
  const pts: [number, number][] = [];
  // Side y = a from z = 0 to the corner (refined at the corner only: z = 0 is a symmetry line).
  for (let k = 0; k < onSide; k++) pts.push([a, b * sin((Math.PI / 2) * k / onSide)]);
  for (let k = 0; k <= onTop; k++) pts.push([a * cos((Math.PI / 2) * k / onTop), b]);
  return pts;
}

/** Antiderivative of ln sqrt(x^2 + eta^2) in x (continuous in x for fixed eta). */
function lnIntegral(x: number, eta: number): number {
  const r2 = x * x + eta * eta;
  const logTerm = x !== 0 ? 0.5 * x * log(r2) : 0;
  return logTerm - x + (eta !== 0 ? eta * atan(x / eta) : 0);
}
