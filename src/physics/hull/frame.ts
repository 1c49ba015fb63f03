/**
 * The ONE place where mesh coordinates change frame. Mesh files (STL, GDF), vessels.js
 * specifications and Capytaine use x forward, y to PORT, z UP (calm water at z = 0); Seakeep's
 * body frame {b} has y to starboard and z down (docs/conventions.md). The two differ by a rotation
 * of 180 deg about x: (x, y, z) -> (x, -y, -z). It is a proper rotation, so a face's vertex order
 * (and with it the outward normal) carries over unchanged. The map is its own inverse: the BEM
 * solver, which works in Capytaine's axes, uses it to go back.
 */
import type { HullMesh } from './mesh.ts';

/** File axes (x fwd, y port, z up) <-> {b} (x fwd, y stbd, z down), in place on a vertex array. */
export function flipFrameInPlace(vertices: Float64Array): Float64Array {
  for (let i = 0; i < vertices.length; i += 3) {
    vertices[i + 1] = -vertices[i + 1] + 0; // + 0: never -0
    vertices[i + 2] = -vertices[i + 2] + 0;
  }
  return vertices;
}

/** A mesh given in file axes, in {b}. */
export function meshFromFileFrame(name: string, fileVertices: Float64Array, faces: Int32Array): HullMesh {
  return { name, vertices: flipFrameInPlace(Float64Array.from(fileVertices)), faces };
}

/** The vertices of a {b} mesh in file axes (x fwd, y port, z up), a new array. */
export function verticesInFileFrame(m: HullMesh): Float64Array {
  return flipFrameInPlace(Float64Array.from(m.vertices));
}
