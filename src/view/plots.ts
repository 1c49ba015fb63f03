/**
 * uPlot time series over a rolling window of simulated time: translations, rotations, the wave
 * elevation at the origin and each line's top tension with its breaking load. The arrays are
 * preallocated and filled from the row store (decimated to at most MAX_POINTS), so a redraw
 * allocates little and keeps up at any playback speed.
 */
import uPlot from 'uplot';
import type { RowStore } from './store.ts';

const MAX_POINTS = 1500;
const COLORS = ['#e6194b', '#3cb44b', '#4363d8', '#f58231', '#911eb4', '#42d4f4', '#f032e6', '#9a6324', '#808000', '#000075'];

interface SeriesDef { readonly channel: string; readonly label: string; readonly color: string }
interface ChartDef { readonly id: string; readonly title: string; readonly unit: string; readonly series: SeriesDef[]; readonly constants: { label: string; value: number; color: string }[] }

interface Chart {
  readonly def: ChartDef;
  readonly plot: uPlot;
  readonly cols: number[];
  readonly arrays: Float64Array[];
  readonly box: HTMLElement;
}

export class Plots {
  windowSeconds = 60;
  private charts: Chart[] = [];
  private tMin = 0;
  private tMax = 60;

  constructor(private readonly container: HTMLElement) {}

  /** Builds the charts for a run's channels; mbl per line (kN). */
  setup(channels: readonly string[], lineNames: readonly string[], mblKn: readonly number[], warningFraction: number): void {
    for (const c of this.charts) { c.plot.destroy(); c.box.remove(); }
    this.charts = [];
    const has = (c: string) => channels.includes(c);
    const defs: ChartDef[] = [
      { id: 'translations', title: 'Surge x, sway y, heave z (down +)', unit: 'm', constants: [], series: [
        { channel: 'x_m', label: 'surge x (m)', color: COLORS[0] }, { channel: 'y_m', label: 'sway y (m)', color: COLORS[1] },
        { channel: 'z_m', label: 'heave z (m)', color: COLORS[2] }] },
      { id: 'rotations', title: 'Roll, pitch, yaw', unit: 'deg', constants: [], series: [
        { channel: 'roll_deg', label: 'roll (deg)', color: COLORS[0] }, { channel: 'pitch_deg', label: 'pitch (deg)', color: COLORS[1] },
        { channel: 'yaw_deg', label: 'yaw (deg)', color: COLORS[2] }] },
    ];
    if (has('wave_elev_m')) {
      defs.push({ id: 'wave', title: 'Wave elevation at the origin (up +)', unit: 'm', constants: [], series: [{ channel: 'wave_elev_m', label: 'elevation (m)', color: COLORS[3] }] });
    }
    const lines: SeriesDef[] = [];
    for (let i = 1; has(`line${i}_tension_kN`); i++) lines.push({ channel: `line${i}_tension_kN`, label: `${lineNames[i - 1] ?? `line ${i}`} (kN)`, color: COLORS[(i + 3) % COLORS.length] });
    if (lines.length) {
      const mbl = Math.min(...mblKn);
      defs.push({ id: 'tension', title: 'Line top tension', unit: 'kN', series: lines, constants: [
        { label: `MBL ${mbl.toFixed(0)} kN`, value: mbl, color: '#d00000' },
        { label: `warning ${(warningFraction * mbl).toFixed(0)} kN`, value: warningFraction * mbl, color: '#e0a000' }] });
    }
    const width = this.chartWidth(defs.length);
    for (const def of defs) {
      const box = document.createElement('div');
      box.className = 'sk-chart';
      box.dataset.chart = def.id;
      this.container.appendChild(box);
      const n = def.series.length + def.constants.length;
      const arrays = Array.from({ length: n + 1 }, () => new Float64Array(MAX_POINTS));
      const opts: uPlot.Options = {
        title: def.title, width, height: 128,
        scales: { x: { time: false, auto: false, range: () => [this.tMin, this.tMax] } },
        axes: [{ label: 't (s)', size: 30, labelSize: 14 }, { label: def.unit, size: 46, labelSize: 14 }],
        legend: { show: true, live: false },
        cursor: { show: false },
        series: [
          { label: 't (s)' },
          ...def.series.map((s) => ({ label: s.label, stroke: s.color, width: 1.5, points: { show: false } })),
          ...def.constants.map((c) => ({ label: c.label, stroke: c.color, width: 1, dash: [6, 4], points: { show: false } })),
        ],
      };
      const plot = new uPlot(opts, arrays.map((a) => a.subarray(0, 0)) as uPlot.AlignedData, box);
      this.charts.push({ def, plot, cols: def.series.map((s) => channels.indexOf(s.channel)), arrays, box });
    }
  }

  private chartWidth(n: number): number {
    const w = this.container.clientWidth || 1000;
    return Math.max(220, Math.floor(w / Math.max(n, 1)) - 12);
  }

  resize(): void {
    const w = this.chartWidth(this.charts.length);
    for (const c of this.charts) c.plot.setSize({ width: w, height: 128 });
  }

  /** Redraws the window ending at time t. */
  update(store: RowStore, t: number): void {
    if (store.length === 0) return;
    const t0 = Math.max(store.firstTime(), t - this.windowSeconds);
    this.tMin = Math.max(0, t - this.windowSeconds);
    this.tMax = Math.max(this.tMin + this.windowSeconds, t);
    let i0 = store.indexAtOrBefore(t0);
    if (i0 < 0) i0 = 0;
    const i1 = store.indexAtOrBefore(t);
    if (i1 < i0) return;
    const stride = Math.max(1, Math.ceil((i1 - i0 + 1) / MAX_POINTS));
    for (const c of this.charts) {
      let m = 0;
      const xs = c.arrays[0];
      for (let i = i0; i <= i1 && m < MAX_POINTS; i += stride, m++) {
        xs[m] = store.get(i, 0);
        for (let s = 0; s < c.cols.length; s++) c.arrays[s + 1][m] = store.get(i, c.cols[s]);
      }
      for (let k = 0; k < c.def.constants.length; k++) c.arrays[c.cols.length + 1 + k].fill(c.def.constants[k].value, 0, m);
      c.plot.setData(c.arrays.map((a) => a.subarray(0, m)) as uPlot.AlignedData);
    }
  }

  /** The plotted (x, y) values of a series by channel name (tests and debugging). */
  plotted(channel: string): { t: number[]; y: number[] } | null {
    for (const c of this.charts) {
      const s = c.def.series.findIndex((d) => d.channel === channel);
      if (s < 0) continue;
      const data = c.plot.data;
      return { t: Array.from(data[0] as ArrayLike<number>), y: Array.from(data[s + 1] as ArrayLike<number>) };
    }
    return null;
  }
}
