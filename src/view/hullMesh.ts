/**
 * The drawn hull of a mesh (vessel.hull other than the box): the run's closed mesh at its floating
 * position, as the physics floats it (RunInfo.hull.triangles, {b}, cut at the calm waterline), in
 * the hull object's local axes (frames.ts: x starboard, y up, z aft). Below the waterline red, the
 * topsides grey-blue, the deck (faces looking up) sand, with the chines and the outline drawn over
 * them (edges between faces more than 28 deg apart).
 */
import { BufferGeometry, EdgesGeometry, Float32BufferAttribute, LineBasicMaterial, LineSegments, Mesh, MeshLambertMaterial, type Object3D } from 'three';

export interface MeshHullParts {
  /** Drawn surfaces (raycast targets for the probe). */
  readonly surfaces: Mesh[];
  readonly objects: Object3D[];
}

/** `tri`: 9 numbers a triangle, {b}; the first `wet` triangles lie below the waterline. */
export function meshHullParts(tri: Float32Array, wet: number): MeshHullParts {
  const below: number[] = [], side: number[] = [], deck: number[] = [];
  const all = new Float32Array(tri.length);
  const p = new Float64Array(9);
  for (let t = 0, k = 0; t < tri.length; t += 9, k++) {
    // {b} (x fwd, y stbd, z down) -> local (y, -z, -x): C of frames.ts.
    for (let j = 0; j < 3; j++) {
      p[3 * j] = tri[t + 3 * j + 1]; p[3 * j + 1] = -tri[t + 3 * j + 2]; p[3 * j + 2] = -tri[t + 3 * j];
    }
    for (let j = 0; j < 9; j++) all[t + j] = p[j];
    let into = below;
    if (k >= wet) {
      const ux = p[3] - p[0], uy = p[4] - p[1], uz = p[5] - p[2];
      const vx = p[6] - p[0], vy = p[7] - p[1], vz = p[8] - p[2];
      const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      into = ny > 0.7 * Math.sqrt(nx * nx + ny * ny + nz * nz) ? deck : side;
    }
    for (let j = 0; j < 9; j++) into.push(p[j]);
  }
  const surface = (pos: number[], colour: number) => {
    const g = new BufferGeometry().setAttribute('position', new Float32BufferAttribute(pos, 3));
    g.computeVertexNormals();
    return new Mesh(g, new MeshLambertMaterial({ color: colour }));
  };
  const surfaces = [surface(below, 0x9b2a22), surface(side, 0x33475b), surface(deck, 0xc9c2a8)];
  const whole = new BufferGeometry().setAttribute('position', new Float32BufferAttribute(all, 3));
  const edges = new LineSegments(new EdgesGeometry(whole, 28), new LineBasicMaterial({ color: 0x111820 }));
  whole.dispose();
  return { surfaces, objects: [...surfaces, edges] };
}
