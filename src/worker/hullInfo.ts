/**
 * What the page learns about the run's hull (RunInfo.hull, ViewData.hull): the closed mesh at the
 * floating position as triangles for the drawing, and its hydrostatics for the Hull folder's
 * table; plus the worker side of an uploaded hull (vessel.hull = "uploaded"), registered in every
 * worker from the page's 'hull' message.
 */
import type { BargeParticulars, Environment } from '../physics/body/vessel.ts';
import type { FloatedHull } from '../physics/hull/geometry.ts';
import { wettedPart } from '../physics/hull/clip.ts';
import type { HullMesh } from '../physics/hull/mesh.ts';
import { hullFromFile, setUploadedHull } from '../physics/hull/library.ts';
import type { HullInfo, HydroUploadFile } from './protocol.ts';

const TRIANGLES = new WeakMap<FloatedHull, { triangles: Float32Array; wet: number }>();

/** The mesh mirrored in the calm-water plane (z -> -z). */
function mirrored(m: HullMesh): HullMesh {
  const v = Float64Array.from(m.vertices);
  for (let i = 2; i < v.length; i += 3) v[i] = -v[i] + 0;
  return { name: m.name, vertices: v, faces: m.faces };
}

/**
 * The closed mesh of the floated hull as triangles, 9 numbers each ({b}: x forward, y starboard,
 * z down; m), cut at the calm waterline: the `wet` first triangles below it, the rest above.
 */
export function hullTriangles(f: FloatedHull): { triangles: Float32Array; wet: number } {
  const hit = TRIANGLES.get(f);
  if (hit) return hit;
  const below = wettedPart(f.mesh);
  const above = mirrored(wettedPart(mirrored(f.mesh)));
  const count = (m: HullMesh) => { let n = 0; for (let k = 0; k < m.faces.length; k += 4) n += m.faces[k + 3] < 0 ? 1 : 2; return n; };
  const wet = count(below);
  const out = new Float32Array(9 * (wet + count(above)));
  let o = 0;
  for (const m of [below, above]) {
    const v = m.vertices, fc = m.faces;
    const put = (i: number) => { out[o++] = v[3 * i]; out[o++] = v[3 * i + 1]; out[o++] = v[3 * i + 2]; };
    for (let k = 0; k < fc.length; k += 4) {
      put(fc[k]); put(fc[k + 1]); put(fc[k + 2]);
      if (fc[k + 3] >= 0) { put(fc[k]); put(fc[k + 2]); put(fc[k + 3]); }
    }
  }
  const made = { triangles: out, wet };
  TRIANGLES.set(f, made);
  return made;
}

/** The hull of the run: null for particulars made without one (given mass properties). */
export function hullInfoOf(p: BargeParticulars, env: Environment): HullInfo | null {
  const f = p.hull;
  if (!f) return null;
  const w = f.wetted;
  const rg = env.rho * env.g;
  const DEG = 180 / Math.PI;
  const t = hullTriangles(f);
  return {
    id: f.hull.id, label: f.hull.label, kind: f.hull.kind, triangles: t.triangles, wetTriangles: t.wet,
    hydrostatics: {
      displacement_t: p.mass / 1000, volume_m3: w.volume, draft_m: f.draft, heel_deg: f.heel * DEG, trim_deg: f.trim * DEG,
      waterplane_m2: w.waterplaneArea, wetted_m2: w.wettedArea, LCB_m: w.xB, LCF_m: w.xF,
      KB_m: p.KB, KG_m: p.KG, BM_T_m: p.BM_T, BM_L_m: p.BM_L, KM_T_m: p.KB + p.BM_T, GM_T_m: p.GM_T, GM_L_m: p.GM_L,
      // The run's linear restoring: rho g A_wp, rho g V GM_T and GM_L (free surface included).
      C33_N_m: rg * w.waterplaneArea, C44_N_m_rad: rg * w.volume * p.GM_T, C55_N_m_rad: rg * w.volume * p.GM_L,
    },
    notes: [...f.hull.notes],
  };
}

/** Registers (or clears) the uploaded hull in this worker: 'uploaded' scenarios use it. Returns the refusal, if any. */
export function registerUploadedHull(file: HydroUploadFile | null): string | null {
  if (file === null) { setUploadedHull(null); return null; }
  try {
    setUploadedHull(hullFromFile(file.name, new Uint8Array(file.bytes)));
    return null;
  } catch (e) {
    setUploadedHull(null);
    return e instanceof Error ? e.message : String(e);
  }
}
