/**
 * Hull meshes and hydrostatics: exact values for the box and for a (polygonal) cylinder, the
 * vessels.js barge specification against today's box formulas, the floating position by
 * equilibrium, and every refusal and repair of the mesh checks and readers, each naming what and
 * where.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { boxMesh } from '../../src/physics/hull/box.ts';
import { checkMesh, HullMeshError, MAX_MESH_PANELS } from '../../src/physics/hull/check.ts';
import { wettedPart } from '../../src/physics/hull/clip.ts';
import { floatingPosition, sinCos, wettedAt } from '../../src/physics/hull/floating.ts';
import { stiffnessMatrix, wettedIntegrals } from '../../src/physics/hull/hydrostatics.ts';
import { faceCount, meshFromFaces, posed, translated } from '../../src/physics/hull/mesh.ts';
import { readHullFile } from '../../src/physics/hull/readers.ts';
import { cylinderMesh } from '../../src/physics/hull/shapes.ts';
import { HullSpecError, parseHullSpec, specMesh } from '../../src/physics/hull/spec.ts';
import { deriveBargeParticulars, type BargeLoading } from '../../src/physics/body/vessel.ts';
import { expectRel } from '../helpers/tolerance.ts';

const RHO = 1025, G = 9.81;
const specJson = (name: string) => JSON.parse(readFileSync(fileURLToPath(new URL(`../../src/physics/hull/specs/${name}.json`, import.meta.url)), 'utf8'));

describe('box hydrostatics are exact', () => {
  const L = 42, B = 8, D = 4, T = 3;
  for (const panel of [Infinity, 1.7]) {
    it(`volume, centre of buoyancy, waterplane and stiffness (panels ${panel === Infinity ? 'one per face' : panel + ' m'})`, () => {
      const w = wettedAt(boxMesh({ length: L, breadth: B, depth: D }, panel), T, 0, 0);
      expectRel(w.volume, L * B * T, 1e-13);
      expectRel(w.zB, T / 2, 1e-13);
      expect(Math.abs(w.xB) + Math.abs(w.yB)).toBeLessThan(1e-12);
      expectRel(w.waterplaneArea, L * B, 1e-13);
      expectRel(w.Ixx0, (L * B * B * B) / 12, 1e-13);
      expectRel(w.Iyy0, (B * L * L * L) / 12, 1e-13);
      expectRel(w.wettedArea, L * B + 2 * (L + B) * T, 1e-13);
      // 6x6 about CO for mass rho V with KG 2.5 m (z_G = T - KG below the waterline).
      const m = RHO * L * B * T, zg = T - 2.5;
      const C = stiffnessMatrix(w, RHO, G, [0, 0, 0], m, [0, 0, zg]);
      const KB = T / 2, BMt = (B * B) / (12 * T), BMl = (L * L) / (12 * T);
      expectRel(C[14], RHO * G * L * B, 1e-13);
      expectRel(C[21], RHO * G * L * B * T * (KB + BMt - 2.5), 1e-12);
      expectRel(C[28], RHO * G * L * B * T * (KB + BMl - 2.5), 1e-12);
      for (const k of [15, 16, 20, 22, 23, 26, 27, 29]) expect(Math.abs(C[k])).toBeLessThan(1e-9 * C[14]);
    });
  }
  it('heeled: the wall-sided shift of the centre of buoyancy, exactly, before the deck edge immerses', () => {
    // Origin in the waterline: heel about the centreline point of the waterplane.
    const m = translated(boxMesh({ length: L, breadth: B, depth: D }), 0, 0, T);
    for (const phi of [0.05, 0.15, 0.2]) {
      const w = wettedIntegrals(wettedPart(posed(m, 0, phi, 0, sinCos)));
      expectRel(w.volume, L * B * T, 1e-12);
      // In body axes the centre of buoyancy moves by BM tan(phi) across and BM tan^2(phi) / 2 up.
      const BM = (B * B) / (12 * T), t = Math.tan(phi);
      const yb = BM * t, zb = T / 2 - (BM * t * t) / 2;
      const c = Math.cos(phi), s = Math.sin(phi);
      expectRel(w.yB, c * yb - s * zb, 1e-12, T);
      expectRel(w.zB, s * yb + c * zb, 1e-12, T);
    }
  });
});

describe('cylinder hydrostatics are exact (the mesh\'s regular polygon)', () => {
  it('volume, waterplane area and second moment of a 32-sided vertical cylinder at 6 m draft', () => {
    const r = 5, n = 32, T = 6;
    const mesh = checkMesh('cylinder', cylinderMesh(r, 4, 6, 5, n, 3)).mesh;
    const w = wettedIntegrals(wettedPart(mesh));
    const a = (2 * Math.PI) / n;
    const area = 0.5 * n * r * r * Math.sin(a);
    expectRel(w.waterplaneArea, area, 1e-13);
    expectRel(w.volume, area * T, 1e-13);
    expectRel(w.zB, T / 2, 1e-13);
    expectRel(w.Ixx0, (n * r ** 4 * Math.sin(a) * (2 + Math.cos(a))) / 24, 1e-12);
    expectRel(w.Iyy0, w.Ixx0, 1e-12);
  });
});

describe('vessels.js specifications', () => {
  it('the barge specification gives today\'s box hydrostatics exactly', () => {
    const spec = parseHullSpec('barge.json', specJson('barge'));
    const load: BargeLoading = {
      length: spec.LOA, breadth: spec.BOA, depth: spec.depth, lightshipMass: 300_000, lightshipKG: 1.2,
      tankLength: 10, tankBreadth: 6, tankHeight: 1.5, tankBottom: 0.1, cargoDensity: 850, fullness: 0.5,
      tankDivisions: 1, tankLengthwiseDivisions: 1, freeSurface: false, kgOverride: null, r44Override: null, r55Override: null, r66Override: null,
    };
    const ref = deriveBargeParticulars(load, { rho: RHO, g: G, waterDepth: 40 });
    if (!ref.ok) throw new Error('loading');
    const p = ref.value;
    const mesh = checkMesh('barge', specMesh(spec, 1)).mesh;
    const f = floatingPosition(mesh, p.mass, [0, 0, -p.KG], RHO, G);
    if (!f.ok) throw new Error(f.message);
    expectRel(f.pose.z, p.draft, 1e-12);
    expect(Math.abs(f.pose.phi) + Math.abs(f.pose.theta)).toBeLessThan(1e-12);
    const w = f.pose.wetted;
    expectRel(w.volume, p.volume, 1e-12);
    expectRel(f.pose.z - w.zB, p.KB, 1e-12);
    expectRel((w.Ixx0 - w.waterplaneArea * w.yF * w.yF) / w.volume, p.BM_T, 1e-12);
    expectRel((w.Iyy0 - w.waterplaneArea * w.xF * w.xF) / w.volume, p.BM_L, 1e-12);
    expectRel(w.waterplaneArea, p.waterplaneArea, 1e-12);
  });
  for (const name of ['gunnerus', 'PX121']) {
    it(`${name}: meshed watertight, with consistent normals, symmetric about the centre plane`, () => {
      const spec = parseHullSpec(`${name}.json`, specJson(name));
      const c = checkMesh(name, specMesh(spec));
      expect(c.notes).toEqual([]);
      expect(c.openAtWaterline).toBe(false);
      const w = wettedAt(c.mesh, spec.designDraft!, 0, 0);
      expect(w.volume).toBeGreaterThan(0);
      expect(Math.abs(w.yB)).toBeLessThan(1e-9 * spec.BOA);
      // The waterline beam does not exceed BOA and the waterplane lies within LOA x BOA.
      expect(w.waterplaneArea).toBeLessThan(spec.LOA * spec.BOA);
    });
  }
  it('refuses an inconsistent table, naming the cell', () => {
    const bad = specJson('barge');
    bad.structure.hull.halfBreadths.table = [[0, 0], [null, 1], [1, 1]];
    // station 0: 0, null, 1 -> a hole between numbers
    expect(() => parseHullSpec('bad.json', bad)).toThrowError(/table\[1\]\[0\].*null between numbers.*station 0/);
    const short = specJson('barge');
    short.structure.hull.halfBreadths.table = [[0, 0], [1, 1]];
    expect(() => parseHullSpec('short.json', short)).toThrowError(HullSpecError);
    const neg = specJson('barge');
    neg.structure.hull.halfBreadths.table[2][1] = -0.5;
    expect(() => parseHullSpec('neg.json', neg)).toThrowError(/table\[2\]\[1\].*-0.5/);
    const order = specJson('barge');
    order.structure.hull.halfBreadths.waterlines = [0, 1, 0.5];
    expect(() => parseHullSpec('order.json', order)).toThrowError(/waterlines\[2\].*must not decrease/);
  });
});

describe('floating position by equilibrium', () => {
  it('a box with its centre of gravity forward trims by the bow as the linear theory says', () => {
    const mesh = boxMesh({ length: 42, breadth: 8, depth: 4 });
    const m = RHO * 42 * 8 * 3;
    const f = floatingPosition(mesh, m, [1, 0, -2.5], RHO, G);
    if (!f.ok) throw new Error(f.message);
    const GML = 1.5 + (42 * 42) / 36 - 2.5;
    expect(f.pose.theta).toBeLessThan(0);
    expectRel(f.pose.theta, -1 / GML, 0.02);
    const w = f.pose.wetted;
    expectRel(RHO * w.volume, m, 1e-10);
  });
  it('refuses a mass the hull cannot carry, and an unstable loading', () => {
    const mesh = boxMesh({ length: 42, breadth: 8, depth: 4 });
    const sunk = floatingPosition(mesh, RHO * 42 * 8 * 5, [0, 0, -2], RHO, G);
    expect(sunk.ok).toBe(false);
    if (!sunk.ok) expect(sunk.message).toMatch(/sinks/);
    const high = floatingPosition(mesh, RHO * 42 * 8 * 1, [0, 0.02, -30], RHO, G);
    expect(high.ok).toBe(false);
  });
});

describe('mesh files and checks', () => {
  const closed = boxMesh({ length: 4, breadth: 2, depth: 1 }, 0.5);
  it('reads binary and text STL and GDF with its symmetry flags, in the same frame', () => {
    const tris: number[][] = [];
    for (let f = 0; f < faceCount(closed); f++) {
      const ids = Array.from(closed.faces.subarray(4 * f, 4 * f + 4)).filter((i) => i >= 0);
      for (let k = 1; k + 1 < ids.length; k++) tris.push([ids[0], ids[k], ids[k + 1]]);
    }
    // File axes: y to port, z up: (x, -y, -z) of {b}.
    const fv = (i: number) => [closed.vertices[3 * i], -closed.vertices[3 * i + 1], -closed.vertices[3 * i + 2] - 0.5];
    const bin = new Uint8Array(84 + 50 * tris.length);
    const dv = new DataView(bin.buffer);
    dv.setUint32(80, tris.length, true);
    tris.forEach((t, k) => t.forEach((i, j) => fv(i).forEach((x, c) => dv.setFloat32(84 + 50 * k + 12 + 12 * j + 4 * c, x, true))));
    const text = `solid box\n${tris.map((t) => `facet normal 0 0 0\nouter loop\n${t.map((i) => `vertex ${fv(i).join(' ')}`).join('\n')}\nendloop\nendfacet`).join('\n')}\nendsolid box\n`;
    const volumes = [bin, new TextEncoder().encode(text)].map((bytes) => {
      const file = readHullFile('box.stl', bytes);
      if (file.kind !== 'mesh') throw new Error('not a mesh');
      const c = checkMesh('box.stl', file.mesh);
      return wettedIntegrals(wettedPart(c.mesh)).volume;
    });
    // 4 x 2 m, 0.5 m below the calm water.
    for (const v of volumes) expectRel(v, 4, 1e-6);
    // A GDF quarter (x >= 0, y >= 0) of a wetted box, ISX = ISY = 1.
    const q = ['header', '1 9.81', '1 1', '3',
      '0 0 -0.5  1 0 -0.5  1 1 -0.5  0 1 -0.5',
      '1 0 -0.5  1 0 0  1 1 0  1 1 -0.5',
      '0 1 -0.5  1 1 -0.5  1 1 0  0 1 0'].join('\n');
    const gdf = readHullFile('q.gdf', new TextEncoder().encode(q));
    if (gdf.kind !== 'mesh') throw new Error('not a mesh');
    expect(gdf.notes[0]).toMatch(/mirrored to 12/);
    const c = checkMesh('q.gdf', gdf.mesh);
    expect(c.openAtWaterline).toBe(true);
    expectRel(wettedIntegrals(c.mesh).volume, 2 * 2 * 0.5, 1e-12);
  });
  it('refuses an open mesh, naming an edge, and a mesh of too many panels', () => {
    const open = meshFromFaces('open', closed.vertices, Array.from({ length: faceCount(closed) - 1 }, (_, f) => Array.from(closed.faces.subarray(4 * f, 4 * f + 4)).filter((i) => i >= 0)));
    expect(() => checkMesh('open.stl', open)).toThrowError(/not watertight: \d+ edges? belongs? to one panel only, e\.g\. the edge from \(/);
    const many = { name: 'many', vertices: new Float64Array(9), faces: new Int32Array(4 * (MAX_MESH_PANELS + 1)) };
    expect(() => checkMesh('many.stl', many)).toThrowError(HullMeshError);
  });
  it('repairs inconsistent normals, degenerate and duplicate panels, and says so', () => {
    const polys = Array.from({ length: faceCount(closed) }, (_, f) => Array.from(closed.faces.subarray(4 * f, 4 * f + 4)).filter((i) => i >= 0));
    polys[3].reverse(); polys[7].reverse();
    polys.push([...polys[10]]); // a duplicate
    polys.push([0, 0, 1]); // degenerate
    const c = checkMesh('messy', meshFromFaces('messy', closed.vertices, polys));
    expect(c.notes.join(' ')).toMatch(/2 panels had their vertex order reversed/);
    expect(c.notes.join(' ')).toMatch(/1 duplicate panel removed/);
    expect(c.notes.join(' ')).toMatch(/1 degenerate panel .* removed, the first at \(/);
    expectRel(wettedAt(c.mesh, 0.5, 0, 0).volume, 4 * 2 * 0.5, 1e-12);
    // Everything inside out: reversed, and said.
    const inside = checkMesh('inside', meshFromFaces('inside', closed.vertices, polys.slice(0, faceCount(closed)).map((p) => [...p].reverse())));
    expect(inside.notes.join(' ')).toMatch(/pointed into the hull/);
  });
  it('refuses a file that is none of the formats', () => {
    expect(() => readHullFile('x.txt', new TextEncoder().encode('hello\nworld\nthis\nis not a mesh\n'))).toThrowError(/not a recognised hull file/);
  });
});
