/**
 * The parametric box barge (L x B x D) as a closed panel mesh, through the same path as every other
 * hull (hydrostatics, clipping, BEM). Axes {b} with the origin on the keel, midships, on the
 * centreline (z down, so the hull spans z in [-D, 0]); the floating position moves it (loading.ts).
 * Panels: about `panel` metres on each side, an even number along x and y (so the mesh keeps its
 * xz and yz symmetry), and, when `draft` is given, a row of vertices exactly at the waterline
 * (z = -draft), so that the wetted mesh needs no cut panels.
 */
import { meshFromFaces, type HullMesh } from './mesh.ts';

export interface BoxSize { readonly length: number; readonly breadth: number; readonly depth: number }

/** Divisions of [0, total] of at most `panel` each (at least `min`, rounded up to even when asked). */
function divisions(total: number, panel: number, min: number, even: boolean): number {
  let n = Math.max(min, Math.ceil(total / panel - 1e-9));
  if (even && n % 2 === 1) n++;
  return n;
}

/** Levels from a to b in n equal steps. */
function levels(a: number, b: number, n: number): number[] {
  const out: number[] = [];
  for (let i = 0; i <= n; i++) out.push(i === n ? b : a + ((b - a) * i) / n);
  return out;
}

/**
 * The closed box. `panel` (m) is the target panel size (default: one panel per face side, enough
 * for the hydrostatics, which are exact for a box at any resolution).
 */
export function boxMesh(size: BoxSize, panel = Infinity, draft?: number): HullMesh {
  const { length: L, breadth: B, depth: D } = size;
  const nx = divisions(L, panel, 2, true), ny = divisions(B, panel, 2, true);
  const xs = levels(-L / 2, L / 2, nx), ys = levels(-B / 2, B / 2, ny);
  // z (down) from the deck (-D) to the keel (0), with the waterline -draft as a level.
  let zs: number[];
  if (draft !== undefined && draft > 0 && draft < D) {
    const above = levels(-D, -draft, divisions(D - draft, panel, 1, false));
    const below = levels(-draft, 0, divisions(draft, panel, 1, false));
    zs = [...above, ...below.slice(1)];
  } else {
    zs = levels(-D, 0, divisions(D, panel, 1, false));
  }
  const verts: number[] = [];
  const index = new Map<string, number>();
  const vid = (x: number, y: number, z: number) => {
    const key = `${x},${y},${z}`;
    let i = index.get(key);
    if (i === undefined) { i = verts.length / 3; verts.push(x, y, z); index.set(key, i); }
    return i;
  };
  const polys: number[][] = [];
  // Each face: a grid over (u, v) whose right-hand normal (du x dv) points outward.
  const grid = (us: number[], vs: number[], at: (u: number, v: number) => [number, number, number]) => {
    for (let i = 0; i + 1 < us.length; i++) {
      for (let j = 0; j + 1 < vs.length; j++) {
        polys.push([vid(...at(us[i], vs[j])), vid(...at(us[i + 1], vs[j])), vid(...at(us[i + 1], vs[j + 1])), vid(...at(us[i], vs[j + 1]))]);
      }
    }
  };
  // Keel (z = 0, outward +z): x then y gives x cross y = +z.
  grid(xs, ys, (x, y) => [x, y, 0]);
  // Deck (z = -D, outward -z): y then x.
  grid(ys, xs, (y, x) => [x, y, -D]);
  // Starboard side (y = +B/2, outward +y): z then x (z x x = +y).
  grid(zs, xs, (z, x) => [x, B / 2, z]);
  // Port side (y = -B/2, outward -y): x then z.
  grid(xs, zs, (x, z) => [x, -B / 2, z]);
  // Bow (x = +L/2, outward +x): y then z (y x z = +x).
  grid(ys, zs, (y, z) => [L / 2, y, z]);
  // Stern (x = -L/2, outward -x): z then y.
  grid(zs, ys, (z, y) => [-L / 2, y, z]);
  return meshFromFaces(`box ${L} x ${B} x ${D} m`, verts, polys);
}
