/**
 * The lid for irregular-frequency removal: a panel mesh of the hull's inner waterplane, a little
 * below the calm water (docs/bem.md section 4). The section of the hull at depth d is found from
 * the mesh; each line x = const must cross it once (one interval of y), which holds for ship and
 * barge waterplanes (a catamaran's two hulls do not: refused with a message). The lid is a grid of
 * about `panel` m between the section's ends, with an even number of panels across (no panel on
 * the centreline) and normals pointing down (into the hull), as Capytaine's lids.
 *
 * Depth: Capytaine's rule for the lowest lid that leaves no irregular frequency of its own below
 * omega_max (0.9 atanh(g kappa / omega_max^2) / kappa, kappa = pi sqrt(1/Lx^2 + 1/Ly^2) from the
 * waterplane's extent), or a quarter of the draft when that is shallower or the rule does not bind,
 * then moved up to the nearest row of hull vertices (snapLidDepth). The lid stops half a lid panel
 * short of the hull (LID_INSET).
 */
import { atanh } from '../math/detmath.ts';
import { meshFromFaces, type HullMesh } from './mesh.ts';

export class LidError extends Error {}

/** How far the lid stays inside the hull's section, in lid panels. */
export const LID_INSET = 0.5;
/** The deepest lid, as a fraction of the draft (a deeper lid biases the solution more: docs/bem.md 4). */
export const LID_MAX_DEPTH_FRACTION = 0.25;

/** Where the lid goes (m below the calm water) for a waterplane of extent lx x ly and a draft. */
export function lidDepth(lx: number, ly: number, draft: number, omegaMax: number, g: number): number {
  const kappa = Math.PI * Math.sqrt(1 / (lx * lx) + 1 / (ly * ly));
  const ratio = (g * kappa) / (omegaMax * omegaMax);
  const rule = ratio < 1 ? (0.9 * atanh(ratio)) / kappa : Infinity;
  return Math.min(rule, LID_MAX_DEPTH_FRACTION * draft);
}

/**
 * The lid depth moved up to the nearest level of hull vertices at or above it (within half of it):
 * the lid's edge then runs along panel edges of the hull, not through its collocation points (a
 * centroid on the lid's edge makes the lid's integrals singular there).
 */
export function snapLidDepth(hull: HullMesh, d: number): number {
  const v = hull.vertices;
  let best = -Infinity;
  for (let i = 2; i < v.length; i += 3) if (v[i] <= d * (1 + 1e-9) && v[i] >= 0.5 * d && v[i] > best) best = v[i];
  return Number.isFinite(best) ? best : d;
}

/** Segments where the mesh ({b}, any pose) crosses the plane z = d: [x0, y0, x1, y1] each. */
function section(m: HullMesh, d: number): number[] {
  const v = m.vertices, fc = m.faces;
  const out: number[] = [];
  for (let f = 0; f < fc.length; f += 4) {
    const n = fc[f + 3] < 0 ? 3 : 4;
    const pts: number[] = [];
    for (let k = 0; k < n; k++) {
      const a = 3 * fc[f + k], b = 3 * fc[f + ((k + 1) % n)];
      const za = v[a + 2] - d, zb = v[b + 2] - d;
      if ((za < 0 && zb >= 0) || (za >= 0 && zb < 0)) {
        const t = za / (za - zb);
        pts.push(v[a] + t * (v[b] - v[a]), v[a + 1] + t * (v[b + 1] - v[a + 1]));
      }
    }
    if (pts.length === 4) out.push(pts[0], pts[1], pts[2], pts[3]);
  }
  return out;
}

/**
 * The lid of a wetted (or closed) hull mesh in earth axes ({b}, calm water z = 0) at depth d,
 * with panels of about `panel` m.
 */
export function lidMesh(hull: HullMesh, d: number, panel: number): HullMesh {
  const seg = section(hull, d);
  if (seg.length === 0) throw new LidError(`the hull has no section at ${d.toFixed(3)} m below the waterline for the lid`);
  let xmin = Infinity, xmax = -Infinity;
  for (let k = 0; k < seg.length; k += 2) { xmin = Math.min(xmin, seg[k]); xmax = Math.max(xmax, seg[k]); }
  // The lid stops half a lid panel short of the hull all round (as Capytaine's generate_lid keeps
  // only the panels of its grid that lie wholly inside the section): a lid that meets the hull
  // biases the solution itself, by 2-3 % in A22 and B44 of the 42 x 8 x 3 m box with 1 m panels
  // against the lid-free solve away from irregular frequencies, 0.1-0.4 % inset (docs/bem.md 4).
  const full = xmax - xmin;
  const gap = Math.min(LID_INSET * panel, 0.25 * full);
  xmin += gap; xmax -= gap;
  const len = xmax - xmin;
  let nx = Math.max(2, Math.ceil(len / panel - 1e-9));
  if (nx % 2) nx++;
  const eps = 1e-7 * len;
  const interval = (x: number): [number, number] => {
    const ys: number[] = [];
    for (let k = 0; k < seg.length; k += 4) {
      const x0 = seg[k], y0 = seg[k + 1], x1 = seg[k + 2], y1 = seg[k + 3];
      if ((x0 - x) * (x1 - x) > 0 || x0 === x1) continue;
      ys.push(y0 + ((x - x0) / (x1 - x0)) * (y1 - y0));
    }
    ys.sort((a, b) => a - b);
    // Distinct crossings (a line through a segment's end meets two segments there).
    const distinct = ys.filter((y, k) => k === 0 || y - ys[k - 1] > 1e-6 * len);
    if (distinct.length < 2) return [0, 0];
    if (distinct.length > 2) throw new LidError(`the waterplane is not one region along x = ${x.toFixed(2)} m (${distinct.length} crossings: several hulls, or a waterline that turns back?): no lid is made; solve without --lid`);
    return [distinct[0], distinct[1]];
  };
  const xs: number[] = [];
  for (let k = 0; k <= nx; k++) xs.push(k === 0 ? xmin + (gap > 0 ? 0 : eps) : k === nx ? xmax - (gap > 0 ? 0 : eps) : xmin + (len * k) / nx);
  const spans = xs.map((x) => {
    const [lo, hi] = interval(x);
    return hi - lo > 2 * gap ? [lo + gap, hi - gap] as [number, number] : [0.5 * (lo + hi), 0.5 * (lo + hi)] as [number, number];
  });
  let width = 0;
  for (const [a, b] of spans) width = Math.max(width, b - a);
  let ny = Math.max(2, Math.ceil(width / panel - 1e-9));
  if (ny % 2) ny++;
  const verts: number[] = [];
  for (let k = 0; k <= nx; k++) {
    // Symmetric about the middle of the interval (the centreline of a symmetric hull).
    const [lo, hi] = spans[k];
    const mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    for (let m = 0; m <= ny; m++) verts.push(xs[k], mid + half * (2 * m / ny - 1), d);
  }
  const polys: number[][] = [];
  const id = (k: number, m: number) => k * (ny + 1) + m;
  for (let k = 0; k < nx; k++) {
    for (let m = 0; m < ny; m++) {
      // x then y: normal x cross y = +z in {b}: down, into the hull.
      const p = [id(k, m), id(k + 1, m), id(k + 1, m + 1), id(k, m + 1)];
      const hk = spans[k][1] - spans[k][0], hk1 = spans[k + 1][1] - spans[k + 1][0];
      if (hk <= 0 && hk1 <= 0) continue;
      if (hk <= 0) polys.push([p[0], p[1], p[2]]);
      else if (hk1 <= 0) polys.push([p[0], p[1], p[3]]);
      else polys.push(p);
    }
  }
  return meshFromFaces(`${hull.name} lid`, verts, polys);
}
