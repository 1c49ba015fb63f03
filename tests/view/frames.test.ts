/** NED -> three.js conversion (src/view/frames.ts): axes, handedness and the body rotation C R C^T. */
import { describe, expect, it } from 'vitest';
import { rotationZyx } from '../../src/physics/body/kinematics.ts';
import { bodyRotationInThree, localToBody, nedToThree, poseToThree, quaternionOfMatrix, threeToNed } from '../../src/view/frames.ts';

const DEG = Math.PI / 180;
type V = { x: number; y: number; z: number };
type Q = V & { w: number };

function rotate(q: Q, v: V): V {
  // v' = q v q*
  const { x, y, z, w } = q;
  const ix = w * v.x + y * v.z - z * v.y, iy = w * v.y + z * v.x - x * v.z, iz = w * v.z + x * v.y - y * v.x, iw = -x * v.x - y * v.y - z * v.z;
  return { x: ix * w + iw * -x + iy * -z - iz * -y, y: iy * w + iw * -y + iz * -x - ix * -z, z: iz * w + iw * -z + ix * -y - iy * -x };
}

/** Where body point r_b ends up in three.js for pose eta, via the object transform (position + quaternion of C r_b). */
function viaObject(eta: number[], rb: number[]): V {
  const pos = { x: 0, y: 0, z: 0 }, q = { x: 0, y: 0, z: 0, w: 1 };
  poseToThree(eta[0], eta[1], eta[2], eta[3], eta[4], eta[5], pos, q);
  const local = { x: 0, y: 0, z: 0 };
  nedToThree(rb[0], rb[1], rb[2], local);
  const r = rotate(q, local);
  return { x: pos.x + r.x, y: pos.y + r.y, z: pos.z + r.z };
}

/** The same point computed in NED with the core's R(Theta), then converted. */
function viaNed(eta: number[], rb: number[]): V {
  const R = rotationZyx(new Float64Array(9), eta[3], eta[4], eta[5]);
  const p = [0, 1, 2].map((i) => eta[i] + R[3 * i] * rb[0] + R[3 * i + 1] * rb[1] + R[3 * i + 2] * rb[2]);
  const out = { x: 0, y: 0, z: 0 };
  nedToThree(p[0], p[1], p[2], out);
  return out;
}

describe('frames.ts', () => {
  it('maps north to -z, east to +x and down to -y, and back', () => {
    const v = { x: 0, y: 0, z: 0 };
    nedToThree(1, 0, 0, v); expect(v).toEqual({ x: 0, y: -0, z: -1 });
    nedToThree(0, 1, 0, v); expect(v).toEqual({ x: 1, y: -0, z: -0 });
    nedToThree(0, 0, 1, v); expect(v).toEqual({ x: 0, y: -1, z: -0 });
    const back = [0, 0, 0];
    threeToNed(3, -5, 7, back);
    nedToThree(back[0], back[1], back[2], v);
    expect([v.x, v.y, v.z]).toEqual([3, -5, 7]);
  });

  it('C R C^T is a proper rotation (right-handed frames stay right-handed)', () => {
    const M = bodyRotationInThree(new Float64Array(9), 0.3, -0.2, 1.1);
    const det = M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) + M[2] * (M[3] * M[7] - M[4] * M[6]);
    expect(det).toBeCloseTo(1, 12);
  });

  it('yaw +90 deg turns the bow to the east (+x in three.js)', () => {
    const bow = viaObject([0, 0, 0, 0, 0, 90 * DEG], [21, 0, 0]);
    expect(bow.x).toBeCloseTo(21, 12); expect(bow.y).toBeCloseTo(0, 12); expect(bow.z).toBeCloseTo(0, 12);
  });

  it('positive roll puts the starboard side down, positive pitch the bow up', () => {
    const stbd = viaObject([0, 0, 0, 10 * DEG, 0, 0], [0, 4, 0]);
    expect(stbd.y).toBeLessThan(0);
    const bow = viaObject([0, 0, 0, 0, 5 * DEG, 0], [21, 0, 0]);
    expect(bow.y).toBeGreaterThan(0);
    expect(bow.y).toBeCloseTo(21 * Math.sin(5 * DEG), 12);
  });

  it('heave z down +1 m moves the barge down in three.js', () => {
    expect(viaObject([0, 0, 1, 0, 0, 0], [0, 0, 0]).y).toBeCloseTo(-1, 15);
  });

  it('the object transform equals C (p + R r_b) for arbitrary poses and points', () => {
    let seed = 7;
    const rnd = () => { seed = (seed * 16807) % 2147483647; return seed / 2147483647 - 0.5; };
    for (let k = 0; k < 200; k++) {
      const eta = [100 * rnd(), 100 * rnd(), 4 * rnd(), 2 * rnd(), 1.5 * rnd(), 6 * rnd()];
      const rb = [42 * rnd(), 8 * rnd(), 4 * rnd()];
      const a = viaObject(eta, rb), b = viaNed(eta, rb);
      expect(a.x).toBeCloseTo(b.x, 9); expect(a.y).toBeCloseTo(b.y, 9); expect(a.z).toBeCloseTo(b.z, 9);
    }
  });

  it('quaternionOfMatrix handles every branch of Shepperd\'s method', () => {
    for (const [phi, th, psi] of [[0, 0, 0], [Math.PI, 0, 0], [0, 0, Math.PI], [0, Math.PI * 0.999, 0], [2.5, 0.1, -2.9]]) {
      const M = bodyRotationInThree(new Float64Array(9), phi, th, psi);
      const q = { x: 0, y: 0, z: 0, w: 0 };
      quaternionOfMatrix(M, q);
      expect(Math.hypot(q.x, q.y, q.z, q.w)).toBeCloseTo(1, 12);
      const e = rotate(q, { x: 1, y: 0, z: 0 });
      expect(e.x).toBeCloseTo(M[0], 10); expect(e.y).toBeCloseTo(M[3], 10); expect(e.z).toBeCloseTo(M[6], 10);
    }
  });

  it('localToBody inverts the hull-local mapping', () => {
    const out = [0, 0, 0];
    localToBody(4, 1.5, -21, out); // starboard 4, up 1.5, aft -21 (= bow)
    expect(out).toEqual([21, 4, -1.5]);
  });
});
