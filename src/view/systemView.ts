/**
 * A system of bodies and connections in the scene (docs/bodies.md): the bodies other than the
 * lead one (which the scene's own hull draws) as boxes at their poses from the rows, fixed bodies
 * (quays) as concrete blocks, hawsers as straight ropes coloured by tension over their breaking
 * load, fenders as cylinders at their centres coloured by their force, and dynamic lines as
 * polylines through their nodes (sent by the worker with the rows, nearest in time). Clicking any
 * of them selects it for the probe. All NED to three.js conversion through frames.ts.
 */
import {
  BoxGeometry, BufferAttribute, BufferGeometry, CylinderGeometry, EdgesGeometry, Group, Line, LineBasicMaterial,
  LineSegments, Mesh, MeshLambertMaterial, type Object3D, Quaternion, Vector3,
} from 'three';
import type { ConnectionInfo, RunInfo, SystemInfo } from '../worker/protocol.ts';
import { nedToThree, poseToThree } from './frames.ts';
import { COLORS, registerCharts, type ChartDef } from './plots.ts';

const DEG = Math.PI / 180;

/** What is picked in a system: a body (index into SystemInfo.bodies) or a connection. */
export type SystemPick = { readonly kind: 'body'; readonly index: number } | { readonly kind: 'connection'; readonly index: number };

/** The shapes of every dynamic line at recent rows (a ring of times and node coordinates). */
export class ShapeStore {
  private readonly times: Float64Array;
  private readonly data: Float64Array;
  private size = 0;
  private next = 0;
  constructor(readonly stride: number, readonly capacity = 1200) {
    this.times = new Float64Array(capacity);
    this.data = new Float64Array(stride * capacity);
  }
  append(times: ArrayLike<number>, shapes: Float64Array, count: number): void {
    for (let r = 0; r < count; r++) {
      this.times[this.next] = times[r];
      this.data.set(shapes.subarray(r * this.stride, (r + 1) * this.stride), this.next * this.stride);
      this.next = (this.next + 1) % this.capacity;
      this.size = Math.min(this.size + 1, this.capacity);
    }
  }
  /** The shapes of the row nearest to t, or null when none is kept. */
  nearest(t: number): Float64Array | null {
    if (this.size === 0) return null;
    let best = -1, dist = Infinity;
    for (let k = 0; k < this.size; k++) {
      const d = Math.abs(this.times[k] - t);
      if (d < dist) { dist = d; best = k; }
    }
    return this.data.subarray(best * this.stride, (best + 1) * this.stride);
  }
}

interface DrawnBody { readonly index: number; readonly group: Group; readonly pickables: Object3D[] }
interface DrawnConnection {
  readonly index: number; readonly info: ConnectionInfo;
  readonly line: Line | null; readonly positions: Float32Array | null; readonly material: LineBasicMaterial | MeshLambertMaterial;
  readonly fender: Mesh | null;
}

export class SystemDrawing {
  readonly group = new Group();
  private info: SystemInfo | null = null;
  private lead = -1;
  private bodies: DrawnBody[] = [];
  private connections: DrawnConnection[] = [];
  /** Column of each body's x_m (-1: fixed) and of each connection's first channel. */
  private bodyCols: number[] = [];
  private connCols: number[] = [];
  private poses = new Float64Array(0);
  private readonly tmpV = new Vector3();
  private readonly tmpQ = new Quaternion();
  private readonly rot = new Float64Array(9);
  /** A connection's two ends (NED) at the drawn poses, per frame. */
  private readonly ends = new Float64Array(6);

  /** Builds the drawing of a run's system (null: a lone vessel, nothing drawn here). */
  setRun(info: SystemInfo | null, channels: readonly string[]): void {
    for (const c of [...this.group.children]) { this.group.remove(c); dispose(c); }
    this.bodies = []; this.connections = [];
    this.info = info;
    if (!info) return;
    this.lead = info.bodies.findIndex((b) => b.kind === 'floating');
    this.bodyCols = info.bodies.map((b) => (b.kind === 'floating' ? channels.indexOf(`${b.prefix}x_m`) : -1));
    this.poses = new Float64Array(6 * info.bodies.length);
    info.bodies.forEach((b, k) => {
      if (k === this.lead) return;
      const group = new Group();
      const pickables: Object3D[] = [];
      const [L, B, H] = b.size, c = b.centre;
      if (b.kind === 'fixed') {
        const box = new Mesh(new BoxGeometry(B, H, L), new MeshLambertMaterial({ color: 0x9a958b }));
        nedToThree(c[0], c[1], c[2], box.position);
        const edges = new LineSegments(new EdgesGeometry(new BoxGeometry(B, H, L)), new LineBasicMaterial({ color: 0x3a3a3a }));
        edges.position.copy(box.position);
        group.add(box, edges);
        pickables.push(box);
      } else {
        // The barge's look (scene.ts): red bottom to the waterline, grey topsides, a deck.
        const T = Math.min(b.draft ?? H / 2, H), free = Math.max(H - T, 0.02);
        const bottom = new Mesh(new BoxGeometry(B, T, L), new MeshLambertMaterial({ color: 0x9b2a22 }));
        bottom.position.y = -T / 2;
        const side = new MeshLambertMaterial({ color: 0x2f5a49 }), deck = new MeshLambertMaterial({ color: 0xc9c2a8 });
        const top = new Mesh(new BoxGeometry(B, free, L), [side, side, deck, side, side, side]);
        top.position.y = free / 2;
        const edges = new LineSegments(new EdgesGeometry(new BoxGeometry(B, H, L)), new LineBasicMaterial({ color: 0x111820 }));
        edges.position.y = (free - T) / 2;
        group.add(bottom, top, edges);
        pickables.push(bottom, top);
      }
      for (const p of pickables) p.userData.systemPick = { kind: 'body', index: k } satisfies SystemPick;
      this.group.add(group);
      this.bodies.push({ index: k, group, pickables });
    });
    this.connCols = info.connections.map((c) => channels.indexOf(`${c.stem}_${c.kind === 'fender' ? 'force_kN' : 'tension_kN'}`));
    info.connections.forEach((c, k) => {
      if (c.kind === 'fender') {
        const r = Math.max(c.reach, 0.2);
        const material = new MeshLambertMaterial({ color: 0x222222 });
        const fender = new Mesh(new CylinderGeometry(r, r, 2.2 * r, 16), material);
        fender.userData.systemPick = { kind: 'connection', index: k } satisfies SystemPick;
        this.group.add(fender);
        this.connections.push({ index: k, info: c, line: null, positions: null, material, fender });
        return;
      }
      const n = c.kind === 'dynamic-line' ? c.shapePoints : 2;
      const positions = new Float32Array(3 * n);
      const geo = new BufferGeometry();
      geo.setAttribute('position', new BufferAttribute(positions, 3));
      const material = new LineBasicMaterial({ color: c.kind === 'hawser' ? 0xf2e6b0 : 0x22cc44 });
      const line = new Line(geo, material);
      line.frustumCulled = false;
      line.userData.systemPick = { kind: 'connection', index: k } satisfies SystemPick;
      this.group.add(line);
      this.connections.push({ index: k, info: c, line, positions, material, fender: null });
    });
  }

  get system(): SystemInfo | null { return this.info; }

  /** Every object a click may hit. */
  pickables(): Object3D[] {
    return [...this.bodies.flatMap((b) => b.pickables), ...this.connections.map((c) => c.line ?? c.fender!)];
  }

  /**
   * Where a body (its group's origin) or a connection (a fender's centre; a hawser's or dynamic
   * line's point `fraction` of the way along its drawn vertices from end 0) is drawn, in the scene's
   * coordinates, into out; false when it is not drawn here (the lead body is the scene's own
   * hull). Tests click there.
   */
  worldPointOf(kind: 'body' | 'connection', index: number, out: Vector3, fraction = 0.5): boolean {
    if (kind === 'body') {
      const b = this.bodies.find((x) => x.index === index);
      if (!b) return false;
      b.group.updateMatrixWorld();
      out.setFromMatrixPosition(b.group.matrixWorld);
      return true;
    }
    const c = this.connections.find((x) => x.index === index);
    if (!c) return false;
    if (c.fender) { out.copy(c.fender.position); return true; }
    const pos = c.positions!, n = c.line!.geometry.drawRange.count;
    const count = Number.isFinite(n) ? n : pos.length / 3;
    // At `fraction` of the way along the drawn vertices (a hawser's two, a dynamic line's nodes).
    const f = Math.min(Math.max(fraction, 0), 1) * (count - 1), a = Math.min(Math.floor(f), count - 2), w = f - a;
    out.set(pos[3 * a] + w * (pos[3 * a + 3] - pos[3 * a]), pos[3 * a + 1] + w * (pos[3 * a + 4] - pos[3 * a + 1]), pos[3 * a + 2] + w * (pos[3 * a + 5] - pos[3 * a + 2]));
    return true;
  }

  /** The pose (NED, rad) of body k at the row drawn last. */
  pose(k: number): Float64Array { return this.poses.subarray(6 * k, 6 * k + 6); }

  /** Poses the bodies and shapes the connections for the row r (sampled at the drawn time) and the nearest line shapes. */
  draw(r: Float64Array, shapes: Float64Array | null): void {
    const info = this.info;
    if (!info) return;
    info.bodies.forEach((b, k) => {
      const o = 6 * k, c = this.bodyCols[k];
      if (b.kind === 'fixed') { for (let i = 0; i < 6; i++) this.poses[o + i] = b.fixedPose![i]; return; }
      this.poses[o] = r[c]; this.poses[o + 1] = r[c + 1]; this.poses[o + 2] = r[c + 2];
      this.poses[o + 3] = r[c + 3] * DEG; this.poses[o + 4] = r[c + 4] * DEG; this.poses[o + 5] = r[c + 5] * DEG;
    });
    for (const d of this.bodies) {
      const e = this.pose(d.index);
      poseToThree(e[0], e[1], e[2], e[3], e[4], e[5], d.group.position, this.tmpQ);
      d.group.quaternion.set(this.tmpQ.x, this.tmpQ.y, this.tmpQ.z, this.tmpQ.w);
    }
    const p = this.ends;
    for (const d of this.connections) {
      const c = d.info, col = this.connCols[d.index];
      const value = col >= 0 ? r[col] : NaN;
      this.point(c.ends[0].body, c.ends[0].point, p, 0);
      this.point(c.ends[1].body, c.ends[1].point, p, 3);
      if (d.fender) {
        nedToThree(p[0], p[1], p[2], d.fender.position);
        const force = value; // kN
        (d.material as MeshLambertMaterial).color.setHSL(0.6 - 0.6 * Math.min(Math.max(force / 500, 0), 1), 0.8, force > 0 ? 0.45 : 0.15);
        continue;
      }
      const pos = d.positions!, v = this.tmpV;
      let n = 2;
      if (c.kind === 'dynamic-line' && shapes) {
        n = c.shapePoints;
        for (let i = 0; i < n; i++) {
          const s = c.shapeOffset + 3 * i;
          nedToThree(shapes[s], shapes[s + 1], shapes[s + 2], v);
          pos[3 * i] = v.x; pos[3 * i + 1] = v.y; pos[3 * i + 2] = v.z;
        }
      } else {
        nedToThree(p[0], p[1], p[2], v); pos[0] = v.x; pos[1] = v.y; pos[2] = v.z;
        nedToThree(p[3], p[4], p[5], v); pos[3] = v.x; pos[4] = v.y; pos[5] = v.z;
      }
      const geo = d.line!.geometry;
      geo.setDrawRange(0, n);
      (geo.attributes.position as BufferAttribute).needsUpdate = true;
      geo.computeBoundingSphere();
      const u = c.breakingLoad ? (value * 1000) / c.breakingLoad : NaN;
      if (Number.isFinite(u)) (d.material as LineBasicMaterial).color.setHSL(0.33 * (1 - Math.min(Math.max(u, 0), 1)), 0.95, value > 0 ? 0.5 : 0.8);
    }
  }

  /** NED position of point p of body k (or the world) at the drawn poses, into out[o ..]. */
  point(k: number, p: readonly number[], out: Float64Array, o: number): void {
    if (k < 0) { out[o] = p[0]; out[o + 1] = p[1]; out[o + 2] = p[2]; return; }
    const e = this.pose(k), R = this.rot;
    rotation(R, e[3], e[4], e[5]);
    for (let i = 0; i < 3; i++) out[o + i] = e[i] + R[3 * i] * p[0] + R[3 * i + 1] * p[1] + R[3 * i + 2] * p[2];
  }
}

function rotation(R: Float64Array, phi: number, th: number, psi: number): void {
  const cph = Math.cos(phi), sph = Math.sin(phi), cth = Math.cos(th), sth = Math.sin(th), cps = Math.cos(psi), sps = Math.sin(psi);
  R[0] = cps * cth; R[1] = -sps * cph + cps * sth * sph; R[2] = sps * sph + cps * cph * sth;
  R[3] = sps * cth; R[4] = cps * cph + sph * sth * sps; R[5] = -cps * sph + sth * sps * cph;
  R[6] = -sth; R[7] = cth * sph; R[8] = cth * cph;
}

function dispose(o: Object3D): void {
  o.traverse((c) => {
    const m = c as Partial<Mesh>;
    m.geometry?.dispose();
    const mat = m.material;
    if (Array.isArray(mat)) mat.forEach((x) => x.dispose()); else mat?.dispose();
  });
}

/** The probe's text for a system selection at the row r (sampled at t). */
export function describeSelection(sel: SystemPick, info: SystemInfo, channels: readonly string[], r: Float64Array, t: number): string[] {
  const col = (name: string) => channels.indexOf(name);
  const out: string[] = [];
  if (sel.kind === 'body') {
    const b = info.bodies[sel.index];
    out.push(`Body ${b.name} (${b.kind})`);
    if (b.kind === 'fixed') {
      out.push(`box ${b.size.map((x) => x.toFixed(1)).join(' x ')} m at NED ${b.fixedPose!.slice(0, 3).map((x) => x.toFixed(1)).join(', ')} m`);
      return out;
    }
    const v = (n: string, d = 3) => { const i = col(`${b.prefix}${n}`); return i >= 0 ? r[i].toFixed(d) : '?'; };
    out.push(`position NED (m)     ${v('x_m')} ${v('y_m')} ${v('z_m')}`);
    out.push(`roll, pitch, yaw (deg) ${v('roll_deg', 2)} ${v('pitch_deg', 2)} ${v('yaw_deg', 2)}`);
    out.push(`velocity u v w (m/s) ${v('u_m_s', 4)} ${v('v_m_s', 4)} ${v('w_m_s', 4)}`);
    out.push(`(t = ${t.toFixed(2)} s)`);
    return out;
  }
  const c = info.connections[sel.index];
  const of = (body: number) => (body < 0 ? 'the world' : info.bodies[body].name);
  out.push(`${c.kind === 'dynamic-line' ? 'Dynamic line' : c.kind === 'hawser' ? 'Hawser' : 'Fender'} ${c.name}: ${of(c.ends[0].body)} - ${of(c.ends[1].body)}`);
  for (const name of channels) {
    if (!name.startsWith(`${c.stem}_`)) continue;
    out.push(`${name.slice(c.stem.length + 1).padEnd(22)} ${r[col(name)].toFixed(3)}`);
  }
  if (c.breakingLoad) out.push(`breaking load ${(c.breakingLoad / 1000).toFixed(0)} kN`);
  out.push(`(t = ${t.toFixed(2)} s)`);
  return out;
}

/** The dynamic lines of a system (the particulars line counts them with the catenaries). */
export function dynamicLineCount(info: SystemInfo | null): number {
  return info ? info.connections.filter((c) => c.kind === 'dynamic-line').length : 0;
}

/**
 * The page's side of a system (the app wires it in a few lines): its drawing, the dynamic lines'
 * recent shapes, the lead body's columns read as the lone vessel's, and picks.
 */
export class SystemView {
  readonly drawing = new SystemDrawing();
  private shapes: ShapeStore | null = null;
  private times = new Float64Array(0);

  /** A new run: builds the drawing; maps the lead body's prefixed motion columns onto the lone vessel's names in `cols`. */
  setRun(info: SystemInfo | null, channels: readonly string[], cols: Record<string, number>): void {
    this.drawing.setRun(info, channels);
    this.shapes = info && info.shapeStride > 0 ? new ShapeStore(info.shapeStride) : null;
    if (!info) return;
    const lead = info.bodies.find((b) => b.kind === 'floating');
    if (lead && lead.prefix) {
      for (const name of ['x_m', 'y_m', 'z_m', 'roll_deg', 'pitch_deg', 'yaw_deg', 'u_m_s', 'v_m_s', 'w_m_s', 'p_deg_s', 'q_deg_s', 'r_deg_s']) {
        const i = channels.indexOf(`${lead.prefix}${name}`);
        if (i >= 0) cols[name] = i;
      }
    }
  }

  /** A batch of rows arrived (with the dynamic lines' node positions at each row). */
  onRows(data: Float64Array, columns: number, count: number, shapes: Float64Array | undefined): void {
    if (!this.shapes || !shapes) return;
    if (this.times.length < count) this.times = new Float64Array(Math.max(count, 64));
    for (let r = 0; r < count; r++) this.times[r] = data[r * columns];
    this.shapes.append(this.times, shapes, count);
  }

  /** Poses and shapes everything for the row r drawn at t. */
  draw(r: Float64Array, t: number): void {
    this.drawing.draw(r, this.shapes ? this.shapes.nearest(t) : null);
  }
}

/**
 * A system's charts: with several floating bodies their translations and rotations per body (the
 * lone vessel's charts step aside), the hawsers' tensions and fenders' forces, and the dynamic
 * lines' fairlead tensions with the smallest breaking load.
 */
export function systemCharts(info: RunInfo): readonly ChartDef[] {
  const s = info.system;
  if (!s) return [];
  const has = (c: string) => info.channels.includes(c);
  const out: ChartDef[] = [];
  const floating = s.bodies.filter((b) => b.kind === 'floating');
  if (floating.length > 1) {
    const per = (names: [string, string][]) => floating.flatMap((b, k) => names.map(([ch, label], j) => ({ channel: `${b.prefix}${ch}`, label: `${b.name} ${label}`, color: COLORS[(3 * k + j) % COLORS.length] })));
    out.push({ id: 'translations', title: 'Surge x, sway y, heave z (down +), per body', tab: 'Translations', yLabel: 'position (m)', unit: 'm', constants: [], series: per([['x_m', 'x'], ['y_m', 'y'], ['z_m', 'z']]) });
    out.push({ id: 'rotations', title: 'Roll, pitch, yaw, per body', tab: 'Rotations', yLabel: 'angle (deg)', unit: 'deg', constants: [], series: per([['roll_deg', 'roll'], ['pitch_deg', 'pitch'], ['yaw_deg', 'yaw']]) });
  }
  const forces = s.connections.filter((c) => c.kind === 'hawser' || c.kind === 'fender');
  if (forces.length) {
    out.push({ id: 'connections', title: 'Hawser tensions and fender forces', tab: 'Connections', yLabel: 'force (kN)', unit: 'kN', constants: [],
      series: forces.map((c, i) => ({ channel: `${c.stem}_${c.kind === 'fender' ? 'force' : 'tension'}_kN`, label: c.name, color: COLORS[(i + 4) % COLORS.length] })).filter((d) => has(d.channel)) });
  }
  const lines = s.connections.filter((c) => c.kind === 'dynamic-line' && has(`${c.stem}_tension_kN`));
  if (lines.length) {
    const mbls = lines.map((c) => c.breakingLoad).filter((m): m is number => m !== null);
    out.push({ id: 'dynamic-lines', title: 'Dynamic line fairlead tension', tab: 'Dynamic lines', yLabel: 'tension (kN)', unit: 'kN',
      series: lines.map((c, i) => ({ channel: `${c.stem}_tension_kN`, label: c.name, color: COLORS[(i + 4) % COLORS.length] })),
      constants: mbls.length ? [{ label: `MBL ${(Math.min(...mbls) / 1000).toFixed(0)} kN`, value: Math.min(...mbls) / 1000, color: '#d00000' }] : [] });
  }
  return out;
}

registerCharts(systemCharts);
