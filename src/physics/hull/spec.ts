/**
 * vessels.js ship specifications (shiplab/vesseljs, MIT): `structure.hull.attributes` {LOA, BOA,
 * Depth} and `structure.hull.halfBreadths` {waterlines (fractions of Depth above the keel),
 * stations (fractions of LOA from the aft end), table[waterline][station] (half-breadths as
 * fractions of BOA/2, null where there is no hull)}. Checked here, and meshed by the
 * specification's own linear interpolation (docs/hulls.md):
 *
 * - The hull side is the grid of offsets: the point (station x_i, half-breadth y_ij, waterline z_j),
 *   each cell the bilinear patch of its four corners (linear along stations and along waterlines,
 *   as vessels.js interpolates). A null cell is no hull: a station's section runs from its lowest to
 *   its highest numbered waterline, and the null cells below (above) take the lowest (highest)
 *   point, as vessels.js's Ship3D draws it; a null between two numbers (a hole) is refused.
 * - Closed by the keel strip (the lowest points, port to starboard), the deck strip (the highest),
 *   the transom at the first station and the bow at the last.
 * - Refined to panels of about `panel` metres: each station and waterline interval is divided in
 *   equal steps of the bilinear patches, the strips and end caps across in `ny` (even) steps; when
 *   a draft is given, a row of vertices lies on that waterline (no cut panels at the design draft).
 *
 * Axes {b} (x forward, y starboard, z down), origin on the keel at midships (LOA / 2).
 */
import { meshFromFaces, type HullMesh } from './mesh.ts';

export interface HullSpec {
  readonly name: string;
  readonly LOA: number;
  readonly BOA: number;
  readonly depth: number;
  readonly waterlines: readonly number[];
  readonly stations: readonly number[];
  readonly table: readonly (readonly (number | null)[])[];
  /** designState.calculationParameters.Draft_design when given (m). */
  readonly designDraft: number | null;
  /** The specification's own attribution text, when it has one. */
  readonly note: string;
}

export class HullSpecError extends Error {
  constructor(readonly file: string, readonly field: string, readonly problem: string) {
    super(`${file}: ${field}: ${problem}`);
    this.name = 'HullSpecError';
  }
}

/** Largest table the reader accepts (waterlines x stations). */
export const MAX_SPEC_CELLS = 100_000;

function isRecord(x: unknown): x is Record<string, unknown> {
  return typeof x === 'object' && x !== null && !Array.isArray(x);
}

/** Reads and checks a vessels.js specification (parsed JSON). Throws HullSpecError naming the field. */
export function parseHullSpec(file: string, json: unknown): HullSpec {
  const need = (cond: boolean, field: string, problem: string) => { if (!cond) throw new HullSpecError(file, field, problem); };
  need(isRecord(json), '(root)', 'is not a JSON object');
  const root = json as Record<string, unknown>;
  const structure = root.structure;
  need(isRecord(structure) && isRecord((structure as Record<string, unknown>).hull), 'structure.hull', 'missing: a vessels.js ship specification has structure.hull.{attributes, halfBreadths}');
  const hull = (structure as Record<string, Record<string, unknown>>).hull;
  need(isRecord(hull.attributes), 'structure.hull.attributes', 'missing (LOA, BOA, Depth)');
  const at = hull.attributes as Record<string, unknown>;
  const dim = (k: string, max: number): number => {
    const v = at[k];
    need(typeof v === 'number' && Number.isFinite(v) && v > 0 && v <= max, `structure.hull.attributes.${k}`, `must be a length in (0, ${max}] m, got ${JSON.stringify(v)}`);
    return v as number;
  };
  const LOA = dim('LOA', 500), BOA = dim('BOA', 100), depth = dim('Depth', 60);
  need(isRecord(hull.halfBreadths), 'structure.hull.halfBreadths', 'missing (waterlines, stations, table)');
  const hb = hull.halfBreadths as Record<string, unknown>;
  const list = (k: string): number[] => {
    const v = hb[k];
    need(Array.isArray(v) && v.length >= 2, `structure.hull.halfBreadths.${k}`, 'must be a list of at least 2 numbers');
    (v as unknown[]).forEach((x, i) => need(typeof x === 'number' && Number.isFinite(x), `structure.hull.halfBreadths.${k}[${i}]`, `must be a number, got ${JSON.stringify(x)}`));
    const arr = v as number[];
    for (let i = 1; i < arr.length; i++) need(arr[i] >= arr[i - 1], `structure.hull.halfBreadths.${k}[${i}]`, `${arr[i]} is below the previous ${arr[i - 1]}: the list must not decrease`);
    return arr;
  };
  const waterlines = list('waterlines'), stations = list('stations');
  need(waterlines[0] >= 0 && waterlines[waterlines.length - 1] <= 3, 'structure.hull.halfBreadths.waterlines', `must lie in [0, 3] (fractions of Depth), got ${waterlines[0]} to ${waterlines[waterlines.length - 1]}`);
  need(stations[0] >= 0 && stations[stations.length - 1] <= 1 && stations[stations.length - 1] > stations[0], 'structure.hull.halfBreadths.stations', `must rise within [0, 1] (fractions of LOA), got ${stations[0]} to ${stations[stations.length - 1]}`);
  need(waterlines[waterlines.length - 1] > waterlines[0], 'structure.hull.halfBreadths.waterlines', 'must span a height (the first and last are equal)');
  need(waterlines.length * stations.length <= MAX_SPEC_CELLS, 'structure.hull.halfBreadths.table', `${waterlines.length} x ${stations.length} cells, more than the ${MAX_SPEC_CELLS} accepted`);
  const t = hb.table;
  need(Array.isArray(t) && t.length === waterlines.length, 'structure.hull.halfBreadths.table', `must have one row per waterline (${waterlines.length}), got ${Array.isArray(t) ? t.length : JSON.stringify(t)}`);
  const table = (t as unknown[]).map((row, j) => {
    need(Array.isArray(row) && row.length === stations.length, `structure.hull.halfBreadths.table[${j}]`, `must have one entry per station (${stations.length}), got ${Array.isArray(row) ? row.length : JSON.stringify(row)}`);
    return (row as unknown[]).map((x, i) => {
      need(x === null || (typeof x === 'number' && Number.isFinite(x) && x >= 0 && x <= 2), `structure.hull.halfBreadths.table[${j}][${i}]`, `must be a half-breadth fraction in [0, 2] or null, got ${JSON.stringify(x)} (waterline ${waterlines[j]}, station ${stations[i]})`);
      return x as number | null;
    });
  });
  // Each station: one run of numbers (no hole), at least one number.
  for (let i = 0; i < stations.length; i++) {
    let first = -1, last = -1;
    for (let j = 0; j < waterlines.length; j++) if (table[j][i] !== null) { if (first < 0) first = j; last = j; }
    need(first >= 0, `structure.hull.halfBreadths.table[*][${i}]`, `station ${stations[i]} (column ${i}) has no half-breadth at any waterline`);
    for (let j = first; j <= last; j++) {
      need(table[j][i] !== null, `structure.hull.halfBreadths.table[${j}][${i}]`, `null between numbers at station ${stations[i]} (column ${i}), waterline ${waterlines[j]}: a hole in the section; only the cells below the lowest and above the highest number may be null`);
    }
  }
  const cp = isRecord(root.designState) && isRecord((root.designState as Record<string, unknown>).calculationParameters)
    ? (root.designState as Record<string, Record<string, unknown>>).calculationParameters : null;
  const dd = cp && typeof cp.Draft_design === 'number' && cp.Draft_design > 0 && cp.Draft_design < depth * waterlines[waterlines.length - 1] ? cp.Draft_design : null;
  return { name: file.replace(/\.json$/i, ''), LOA, BOA, depth, waterlines, stations, table, designDraft: dd, note: '' };
}

/** Half-breadth given to an inner zero of a section (fraction of BOA / 2): 1 mm on a 10 m beam. */
const PINCH_FRACTION = 2e-4;

/** Levels t in [0, 1] dividing an interval in n steps, with `extra` (in (0, 1)) inserted exactly. */
function steps(n: number, extra: number | null): number[] {
  const out: number[] = [];
  if (extra !== null && extra > 1e-9 && extra < 1 - 1e-9) {
    const n1 = Math.max(1, Math.round(n * extra)), n2 = Math.max(1, n - n1);
    for (let k = 0; k < n1; k++) out.push((extra * k) / n1);
    for (let k = 0; k < n2; k++) out.push(extra + ((1 - extra) * k) / n2);
  } else {
    for (let k = 0; k < n; k++) out.push(k / n);
  }
  return out;
}

/**
 * The closed mesh of a specification with panels of about `panel` m (default 1/40 of LOA), a
 * vertex row at `draft` (m above the keel) when given.
 *
 * Each station's half-section is the polyline from the centreline at the height of its lowest
 * point, through its offsets from the lowest to the highest waterline (null cells merged into the
 * end points), back to the centreline at the height of its highest point. The starboard surface is
 * the grid of these polylines over the stations (cell by cell bilinear), the port side its mirror
 * image, and the first and last stations are closed by their sections: so every edge is shared by
 * exactly two panels, whatever the nulls.
 */
export function specMesh(spec: HullSpec, panel?: number, draft?: number): HullMesh {
  const { LOA, BOA, depth, waterlines: wl, stations: st, table } = spec;
  const dp = panel ?? LOA / 40;
  const M = wl.length, N = st.length;
  const j0 = new Int32Array(N), j1 = new Int32Array(N);
  for (let i = 0; i < N; i++) {
    j0[i] = -1;
    for (let j = 0; j < M; j++) if (table[j][i] !== null) { if (j0[i] < 0) j0[i] = j; j1[i] = j; }
  }
  // An inner zero (the section touching the centreline between two lobes, as above a bulbous
  // bow) would make the two sides meet along an edge (not a manifold): it gets PINCH_FRACTION of
  // BOA / 2 instead.
  const inner = (j: number, i: number): boolean => {
    let below = false, above = false;
    for (let k = j0[i]; k < j; k++) if ((table[k][i] as number) > 0) below = true;
    for (let k = j + 1; k <= j1[i]; k++) if ((table[k][i] as number) > 0) above = true;
    return below && above;
  };
  const X = (i: number) => st[i] * LOA - LOA / 2;
  // Polyline point q = 0..M+1 of station i: 0 and M+1 on the centreline, 1..M the merged offsets.
  const P = (i: number, q: number): [number, number] => {
    const j = Math.min(Math.max(q === 0 ? 0 : q === M + 1 ? M - 1 : q - 1, j0[i]), j1[i]);
    let y = q === 0 || q === M + 1 ? 0 : (table[j][i] as number) * BOA / 2;
    if (y === 0 && q > 0 && q <= M && inner(j, i)) y = PINCH_FRACTION * BOA / 2;
    return [y, -wl[j] * depth];
  };
  const Q = M + 2;
  // Stations: uniform levels of at most `panel` along the length (an even count: a hull symmetric
  // fore and aft keeps no panel on x = 0), each the spec's linear interpolation between its two
  // neighbouring stations; a transverse step (two equal stations) is kept as two levels.
  const xs: { i: number; t: number }[] = [];
  {
    const x0 = X(0), x1 = X(N - 1);
    let n = Math.max(2, Math.ceil((x1 - x0) / dp - 1e-9));
    if (n % 2) n++;
    let i = 0;
    for (let k = 0; k <= n; k++) {
      const x = k === n ? x1 : x0 + ((x1 - x0) * k) / n;
      while (i < N - 2 && X(i + 1) < x) {
        i++;
        if (X(i + 1) === X(i) && X(i) < x) { xs.push({ i, t: 0 }); xs.push({ i, t: 1 }); }
      }
      // Steps exactly at this level are taken as two levels.
      while (i < N - 2 && X(i + 1) === x && X(i + 2) === x) { xs.push({ i, t: 1 }); i++; }
      const len = X(i + 1) - X(i);
      xs.push({ i, t: len > 0 ? Math.min(1, Math.max(0, (x - X(i)) / len)) : 1 });
    }
  }
  // Along the section polyline: every data point is a level (the corners of the section stay
  // sharp), each interval divided in equal steps of at most `panel` (its largest length over the
  // stations), with a level exactly on the draft (a row of vertices on the design waterline). The
  // keel and deck rows (centreline to the lowest and highest offsets) and the end caps share one
  // count across (nyc), so that the caps' edges match the rows'.
  const nyc = Math.max(1, Math.ceil(BOA / 2 / dp - 1e-9));
  const draftZ = draft !== undefined ? -draft : null;
  const qs: { q: number; t: number }[] = [];
  for (let q = 0; q + 1 < Q; q++) {
    let len = 0;
    for (let i = 0; i < N; i++) {
      const a = P(i, q), b = P(i, q + 1);
      len = Math.max(len, Math.sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1])));
    }
    if (len <= 0) { qs.push({ q, t: 0 }); continue; }
    let inside: number | null = null;
    if (draftZ !== null && q >= 1 && q <= M - 1) {
      const za = -wl[q - 1] * depth, zb = -wl[q] * depth;
      if (draftZ < za && draftZ > zb) inside = (draftZ - za) / (zb - za);
    }
    const n = q === 0 || q === Q - 2 ? nyc : Math.max(1, Math.ceil(len / dp - 1e-9));
    for (const t of steps(n, inside)) qs.push({ q, t });
  }
  qs.push({ q: Q - 2, t: 1 });

  const verts: number[] = [];
  const index = new Map<string, number>();
  const vid = (x: number, y: number, z: number): number => {
    const key = `${x},${y + 0},${z}`;
    let k = index.get(key);
    if (k === undefined) { k = verts.length / 3; verts.push(x, y + 0, z); index.set(key, k); }
    return k;
  };
  const point = (i: number, s: number, q: number, t: number): [number, number, number] => {
    const a0 = P(i, q), a1 = P(i, q + 1), b0 = P(i + 1, q), b1 = P(i + 1, q + 1);
    const y = (1 - s) * ((1 - t) * a0[0] + t * a1[0]) + s * ((1 - t) * b0[0] + t * b1[0]);
    const z = (1 - s) * ((1 - t) * a0[1] + t * a1[1]) + s * ((1 - t) * b0[1] + t * b1[1]);
    return [X(i) + s * (X(i + 1) - X(i)), y, z];
  };
  const grid: [number, number, number][][] = xs.map(({ i, t: s }) => qs.map(({ q, t }) => point(i, s, q, t)));
  const polys: number[][] = [];
  const add = (ids: number[]) => {
    const p = ids.filter((v, k) => v !== ids[(k + ids.length - 1) % ids.length]);
    if (p.length < 3 || new Set(p).size !== p.length) return;
    // No area (collinear corners): no panel.
    let ax = 0, ay = 0, az = 0;
    for (let k = 1; k + 1 < p.length; k++) {
      const o = 3 * p[0], b = 3 * p[k], c = 3 * p[k + 1];
      const ux = verts[b] - verts[o], uy = verts[b + 1] - verts[o + 1], uz = verts[b + 2] - verts[o + 2];
      const wx = verts[c] - verts[o], wy = verts[c + 1] - verts[o + 1], wz = verts[c + 2] - verts[o + 2];
      ax += uy * wz - uz * wy; ay += uz * wx - ux * wz; az += ux * wy - uy * wx;
    }
    if (Math.sqrt(ax * ax + ay * ay + az * az) <= 1e-12 * LOA * LOA) return;
    polys.push(p);
  };
  const nX = xs.length, nQ = qs.length;
  const vs = (p: [number, number, number]) => vid(p[0], p[1], p[2]);
  const vp = (p: [number, number, number]) => vid(p[0], -p[1], p[2]);
  for (let a = 0; a + 1 < nX; a++) {
    for (let b = 0; b + 1 < nQ; b++) {
      const p00 = grid[a][b], p10 = grid[a + 1][b], p11 = grid[a + 1][b + 1], p01 = grid[a][b + 1];
      // A cell on the centreline (zero half-breadth at all four corners) is a sheet of no thickness:
      // its starboard and port panels would coincide, so neither is made.
      if (p00[1] === 0 && p10[1] === 0 && p11[1] === 0 && p01[1] === 0) continue;
      // Starboard: x along a, the polyline runs up the side (keel to deck): outward +y.
      add([vs(p00), vs(p10), vs(p11), vs(p01)]);
      add([vp(p00), vp(p01), vp(p11), vp(p10)]);
    }
  }
  // End sections: from the centreline (0, z) to the polyline point, in nyc steps across.
  const towards = (p: [number, number, number], k: number): [number, number, number] => [p[0], (p[1] * k) / nyc, p[2]];
  for (let b = 0; b + 1 < nQ; b++) {
    const s0 = grid[0][b], s1 = grid[0][b + 1], f0 = grid[nX - 1][b], f1 = grid[nX - 1][b + 1];
    for (let k = 0; k < nyc; k++) {
      // Transom, outward -x (starboard half, then its mirror).
      add([vs(towards(s0, k)), vs(towards(s0, k + 1)), vs(towards(s1, k + 1)), vs(towards(s1, k))]);
      add([vp(towards(s0, k)), vp(towards(s0, k + 1)), vp(towards(s1, k + 1)), vp(towards(s1, k))].reverse());
      // Bow, outward +x.
      add([vs(towards(f0, k)), vs(towards(f0, k + 1)), vs(towards(f1, k + 1)), vs(towards(f1, k))].reverse());
      add([vp(towards(f0, k)), vp(towards(f0, k + 1)), vp(towards(f1, k + 1)), vp(towards(f1, k))]);
    }
  }
  return meshFromFaces(spec.name, verts, polys);
}
