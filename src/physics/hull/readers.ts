/**
 * Hull files, read from their bytes (the format found from the content, never the name):
 * - STL, binary (84-byte header and count, 50 bytes a triangle) or text (`solid ... facet normal
 *   ... outer loop vertex x y z ...`); the stored facet normals are ignored (check.ts orients the
 *   panels from their neighbours);
 * - WAMIT GDF: a header line, ULEN GRAV, ISX ISY, NPAN, then 4 vertices (12 numbers) a panel,
 *   counter-clockwise seen from the fluid; ISX = 1 / ISY = 1 mean that only the half x >= 0 /
 *   y >= 0 is given and the rest is its mirror image (about x = 0 / y = 0);
 * - a vessels.js ship specification (JSON), meshed by spec.ts.
 * File axes are x forward, y to port, z up, calm water at z = 0 (frame.ts converts to {b}).
 * Limits: MAX_HULL_FILE_BYTES, and check.ts's MAX_MESH_PANELS.
 */
import { safeText } from '../scenario/limits.ts';
import { meshFromFileFrame } from './frame.ts';
import type { HullMesh } from './mesh.ts';
import { HullMeshError, MAX_MESH_PANELS } from './check.ts';
import { parseHullSpec, type HullSpec } from './spec.ts';
import { asciiText } from '../hydro/readers/sniff.ts';

/** Largest hull file accepted (bytes): a 200,000-triangle binary STL is 10 MB. */
export const MAX_HULL_FILE_BYTES = 32 * 1024 * 1024;

export type HullFile =
  | { readonly kind: 'mesh'; readonly format: 'stl-binary' | 'stl-text' | 'gdf'; readonly mesh: HullMesh; readonly notes: readonly string[]; readonly gravity: number | null }
  | { readonly kind: 'spec'; readonly spec: HullSpec };

export function checkHullFileSize(name: string, size: number): void {
  if (size > MAX_HULL_FILE_BYTES) throw new HullMeshError(name, `${size} bytes is above the ${MAX_HULL_FILE_BYTES} byte (${MAX_HULL_FILE_BYTES / 1048576} MiB) limit for a hull file`);
  if (size === 0) throw new HullMeshError(name, 'is empty');
}

export function readHullFile(name: string, bytes: Uint8Array): HullFile {
  checkHullFileSize(name, bytes.length);
  if (bytes.length >= 84) {
    const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const n = dv.getUint32(80, true);
    if (84 + 50 * n === bytes.length) return readBinaryStl(name, dv, n);
  }
  const text = asciiText(bytes).replace(/^\xEF\xBB\xBF/, ''); // numbers and keywords are ASCII; a UTF-8 BOM is dropped
  const head = text.trimStart();
  if (head.startsWith('{')) {
    let json: unknown;
    try { json = JSON.parse(text); } catch (e) { throw new HullMeshError(name, `is not valid JSON: ${(e as Error).message}`); }
    return { kind: 'spec', spec: parseHullSpec(name, json) };
  }
  if (/^solid\b/i.test(head)) return readTextStl(name, text);
  return readGdf(name, text);
}

function readBinaryStl(name: string, dv: DataView, n: number): HullFile {
  if (n === 0) throw new HullMeshError(name, 'binary STL with no triangles');
  if (n > MAX_MESH_PANELS) throw new HullMeshError(name, `has ${n} triangles, more than the ${MAX_MESH_PANELS} accepted`);
  const v = new Float64Array(9 * n);
  const faces = new Int32Array(4 * n);
  for (let t = 0; t < n; t++) {
    const o = 84 + 50 * t + 12;
    for (let k = 0; k < 9; k++) v[9 * t + k] = dv.getFloat32(o + 4 * k, true);
    faces[4 * t] = 3 * t; faces[4 * t + 1] = 3 * t + 1; faces[4 * t + 2] = 3 * t + 2; faces[4 * t + 3] = -1;
  }
  return { kind: 'mesh', format: 'stl-binary', mesh: meshFromFileFrame(name, v, faces), notes: [], gravity: null };
}

function readTextStl(name: string, text: string): HullFile {
  const verts: number[] = [];
  const re = /vertex\s+(\S+)\s+(\S+)\s+(\S+)/gi;
  let m: RegExpExecArray | null;
  let line = 0;
  while ((m = re.exec(text)) !== null) {
    line++;
    for (let k = 1; k <= 3; k++) {
      const x = Number(m[k]);
      if (!Number.isFinite(x)) throw new HullMeshError(name, `vertex ${line}: '${m[k]}' is not a number`);
      verts.push(x);
    }
    if (verts.length / 9 > MAX_MESH_PANELS) throw new HullMeshError(name, `has more than the ${MAX_MESH_PANELS} triangles accepted`);
  }
  if (verts.length === 0) throw new HullMeshError(name, 'text STL with no vertex lines');
  if (verts.length % 9 !== 0) throw new HullMeshError(name, `has ${verts.length / 3} vertices, not three per facet`);
  const n = verts.length / 9;
  const faces = new Int32Array(4 * n);
  for (let t = 0; t < n; t++) { faces[4 * t] = 3 * t; faces[4 * t + 1] = 3 * t + 1; faces[4 * t + 2] = 3 * t + 2; faces[4 * t + 3] = -1; }
  return { kind: 'mesh', format: 'stl-text', mesh: meshFromFileFrame(name, Float64Array.from(verts), faces), notes: [], gravity: null };
}

function readGdf(name: string, text: string): HullFile {
  const lines = text.split(/\r?\n/);
  if (lines.length < 4) throw new HullMeshError(name, 'not a recognised hull file (STL, WAMIT GDF or a vessels.js specification JSON)');
  const nums = (s: string, what: string, count: number): number[] => {
    const parts = s.trim().split(/\s+/).slice(0, count).map(Number);
    if (parts.length < count || parts.some((x) => !Number.isFinite(x))) throw new HullMeshError(name, `line ${what}: expected ${count} numbers, got '${safeText(s.trim(), 60)}' (not a recognised hull file: STL, WAMIT GDF or a vessels.js specification JSON)`);
    return parts;
  };
  const [, grav] = nums(lines[1], '2 (ULEN GRAV)', 2);
  const [isx, isy] = nums(lines[2], '3 (ISX ISY)', 2);
  const [npan] = nums(lines[3], '4 (NPAN)', 1);
  if (!Number.isInteger(npan) || npan <= 0) throw new HullMeshError(name, `line 4: NPAN must be a positive integer, got ${npan}`);
  const copies = (isx === 1 ? 2 : 1) * (isy === 1 ? 2 : 1);
  if (npan * copies > MAX_MESH_PANELS) throw new HullMeshError(name, `has ${npan * copies} panels (with its symmetry), more than the ${MAX_MESH_PANELS} accepted`);
  const values: number[] = [];
  for (let l = 4; l < lines.length && values.length < 12 * npan; l++) {
    for (const tok of lines[l].trim().split(/\s+/)) {
      if (tok === '') continue;
      const x = Number(tok);
      if (!Number.isFinite(x)) throw new HullMeshError(name, `line ${l + 1}: '${tok}' is not a number`);
      values.push(x);
    }
  }
  if (values.length < 12 * npan) throw new HullMeshError(name, `NPAN is ${npan} but only ${Math.floor(values.length / 12)} panels (12 numbers each) follow (truncated?)`);
  const v: number[] = [];
  const faces: number[] = [];
  const addPanel = (p: number[], sx: number, sy: number) => {
    const base = v.length / 3;
    for (let k = 0; k < 4; k++) v.push(sx * p[3 * k], sy * p[3 * k + 1], p[3 * k + 2]);
    const order = sx * sy > 0 ? [0, 1, 2, 3] : [3, 2, 1, 0];
    faces.push(...order.map((k) => base + k));
  };
  for (let k = 0; k < npan; k++) {
    const p = values.slice(12 * k, 12 * k + 12);
    addPanel(p, 1, 1);
    if (isx === 1) addPanel(p, -1, 1);
    if (isy === 1) addPanel(p, 1, -1);
    if (isx === 1 && isy === 1) addPanel(p, -1, -1);
  }
  const notes = copies > 1 ? [`GDF symmetry ISX = ${isx}, ISY = ${isy}: the ${npan} panels given were mirrored to ${npan * copies}`] : [];
  return { kind: 'mesh', format: 'gdf', mesh: meshFromFileFrame(name, Float64Array.from(v), Int32Array.from(faces)), notes, gravity: grav > 0 ? grav : null };
}
