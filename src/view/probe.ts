/**
 * Picking: a click (not a drag) on the hull or a mooring line selects it; the probe box shows the
 * point's NED position, velocity and acceleration, or the line's tension, H, V, regime and status.
 */
import type { RunInfo } from '../worker/protocol.ts';
import { el } from './hud.ts';
import type { Pick, SeakeepScene } from './scene.ts';
import type { RowStore } from './store.ts';
import { describeSelection } from './systemView.ts';

const DEG = Math.PI / 180;

/** What the probe reads from the current run. */
export interface ProbeSource {
  readonly rows: RowStore | null;
  readonly info: RunInfo | null;
  readonly cols: Readonly<Record<string, number>>;
  readonly parted: Uint8Array;
  readonly displayT: number;
}

export class Probe {
  private selection: Pick | null = null;

  constructor(private readonly scene: SeakeepScene, private readonly source: () => ProbeSource) {
    const canvas = scene.renderer.domElement;
    let down: { x: number; y: number } | null = null;
    canvas.addEventListener('pointerdown', (e) => { down = { x: e.clientX, y: e.clientY }; });
    canvas.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > 4) return;
      this.selection = this.scene.pick(e.clientX, e.clientY);
      el('probe').hidden = this.selection === null;
      this.render(this.source().displayT);
    });
  }

  clear(): void {
    this.selection = null;
    el('probe').hidden = true;
  }

  render(t: number): void {
    const sel = this.selection;
    const { rows, info, cols, parted } = this.source();
    const box = el('probe');
    if (!sel || !rows || !info || rows.length === 0) return;
    const lines: string[] = [];
    if (sel.kind === 'system') {
      const system = info.system;
      if (!system) return;
      lines.push(...describeSelection(sel.pick, system, info.channels, rows.sample(t, new Float64Array(rows.columns)), t));
    } else if (sel.kind === 'hull') {
      const r = sel.body;
      const dt = info.outputInterval;
      const p = pointState(cols, rows.sample(t, new Float64Array(rows.columns)), r);
      const va = pointState(cols, rows.sample(Math.max(t - dt, rows.firstTime()), new Float64Array(rows.columns)), r);
      const vb = pointState(cols, rows.sample(Math.min(t + dt, rows.lastTime()), new Float64Array(rows.columns)), r);
      const span = Math.min(t + dt, rows.lastTime()) - Math.max(t - dt, rows.firstTime());
      const acc = span > 0 ? [0, 1, 2].map((i) => (vb.vel[i] - va.vel[i]) / span) : [NaN, NaN, NaN];
      const f = (v: readonly number[], d: number) => v.map((x) => x.toFixed(d).padStart(9)).join(' ');
      lines.push(`Hull point (body x fwd, y stbd, z down): ${f(r, 2)} m`);
      lines.push(`position NED (m)       ${f(p.pos, 3)}`);
      lines.push(`velocity NED (m/s)     ${f(p.vel, 4)}`);
      lines.push(`acceleration NED (m/s^2) ${f(acc, 4)}`);
      lines.push(`(t = ${t.toFixed(2)} s; acceleration by central differences of the output rows)`);
    } else {
      const m = this.scene.mooringSystem, def = info.mooring?.lines[sel.index];
      if (!m || !def) return;
      const res = m.lineResult(sel.index);
      const k = sel.index + 1, i = rows.indexAtOrBefore(t);
      const st = cols[`${def.channel}_status`];
      const status = parted[sel.index] ? 'parted' : st !== undefined && i >= 0 ? ['OK', 'warning', 'at or above MBL'][rows.get(i, st)] ?? '?' : '?';
      lines.push(`Line ${k}: ${def.name}`);
      if (parted[sel.index]) {
        lines.push('status: parted (no load)');
      } else {
        lines.push(`top tension ${(res.tension / 1000).toFixed(1)} kN  (${((100 * res.tension) / def.mbl).toFixed(1)} % of MBL ${(def.mbl / 1000).toFixed(0)} kN)`);
        lines.push(`H ${(res.hf / 1000).toFixed(1)} kN   V ${(res.vf / 1000).toFixed(1)} kN`);
        lines.push(`regime ${res.regime}   on seabed ${res.seabedLength.toFixed(1)} m of ${def.length} m`);
        lines.push(`status ${status}`);
      }
    }
    box.textContent = lines.join('\n');
  }
}

/** Position and NED velocity of body point r at a row. */
function pointState(c: Readonly<Record<string, number>>, row: Float64Array, r: readonly number[]): { pos: number[]; vel: number[] } {
  const phi = row[c.roll_deg] * DEG, th = row[c.pitch_deg] * DEG, psi = row[c.yaw_deg] * DEG;
  const cph = Math.cos(phi), sph = Math.sin(phi), cth = Math.cos(th), sth = Math.sin(th), cps = Math.cos(psi), sps = Math.sin(psi);
  const R = [cps * cth, -sps * cph + cps * sth * sph, sps * sph + cps * cph * sth,
    sps * cth, cps * cph + sph * sth * sps, -cps * sph + sth * sps * cph,
    -sth, cth * sph, cth * cph];
  const p = row[c.p_deg_s] * DEG, q = row[c.q_deg_s] * DEG, w_ = row[c.r_deg_s] * DEG;
  const vb = [row[c.u_m_s] + q * r[2] - w_ * r[1], row[c.v_m_s] + w_ * r[0] - p * r[2], row[c.w_m_s] + p * r[1] - q * r[0]];
  const pos = [0, 1, 2].map((i) => row[c[['x_m', 'y_m', 'z_m'][i]]] + R[3 * i] * r[0] + R[3 * i + 1] * r[1] + R[3 * i + 2] * r[2]);
  const vel = [0, 1, 2].map((i) => R[3 * i] * vb[0] + R[3 * i + 1] * vb[1] + R[3 * i + 2] * vb[2]);
  return { pos, vel };
}
