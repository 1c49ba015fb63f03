/** A binary STL of a mesh in {b} (the file's axes: y to port, z up; calm water `waterline` m above the keel). */
import { faceCount, type HullMesh } from '../../src/physics/hull/mesh.ts';

export function binaryStl(m: HullMesh, keelBelowWater = 0): Uint8Array {
  const tris: number[][] = [];
  for (let f = 0; f < faceCount(m); f++) {
    const ids = Array.from(m.faces.subarray(4 * f, 4 * f + 4)).filter((i) => i >= 0);
    for (let k = 1; k + 1 < ids.length; k++) tris.push([ids[0], ids[k], ids[k + 1]]);
  }
  const fv = (i: number) => [m.vertices[3 * i], -m.vertices[3 * i + 1], -m.vertices[3 * i + 2] - keelBelowWater];
  const bin = new Uint8Array(84 + 50 * tris.length);
  const dv = new DataView(bin.buffer);
  dv.setUint32(80, tris.length, true);
  tris.forEach((t, k) => t.forEach((i, j) => fv(i).forEach((x, c) => dv.setFloat32(84 + 50 * k + 12 + 12 * j + 4 * c, x, true))));
  return bin;
}
