/**
 * uPlot time series over a rolling window of simulated time: translations, rotations, the wave
 * elevation at the origin and each line's top tension with its breaking load. The arrays are
 * preallocated and filled from the row store (decimated to at most MAX_POINTS), so a redraw
 * allocates little and keeps up at any playback speed. Wide screens show the charts side by side;
 * narrow ones (a phone) one at a time behind tabs, at full width.
 */
import uPlot from 'uplot';
import type { RunInfo } from '../worker/protocol.ts';
import { drawnTicks, xAxis, yAxis, yScale } from './axes.ts';
import { addSaveButtons } from './chartExport.ts';
import type { RowStore } from './store.ts';

const MAX_POINTS = 1500;
export const COLORS = ['#e6194b', '#3cb44b', '#4363d8', '#f58231', '#911eb4', '#42d4f4', '#f032e6', '#9a6324', '#808000', '#000075'];
/** Below this container width the charts become tabs (one at a time, full width)... */
export const TABS_BELOW_PX = 700;
/** ...and also where side by side they would be narrower than this (a tablet with four charts). */
export const MIN_CHART_PX = 240;

/** A chart's series; axis 'right': on the chart's second y axis (ChartDef.right). */
export interface SeriesDef { readonly channel: string; readonly label: string; readonly color: string; readonly axis?: 'right' }
/** One time-series chart: its tab, title, y axis, the channels it draws and constant lines (limits). */
export interface ChartDef {
  readonly id: string; readonly title: string; readonly tab: string; readonly yLabel: string; readonly unit: string;
  readonly series: readonly SeriesDef[]; readonly constants: readonly { label: string; value: number; color: string }[];
  /** A second y axis, on the right, for the series with axis 'right' (their own unit). */
  readonly right?: { readonly yLabel: string; readonly unit: string };
}

/**
 * The charts a run gets, from its channels (and mooring lines): each provider gives zero or more,
 * in tab order. A view module adds its own with registerCharts (one line of wiring); the layout
 * shows them side by side or behind tabs as space allows.
 */
export type ChartProvider = (info: RunInfo) => readonly ChartDef[];

const motionCharts: ChartProvider = (info) => (multiBody(info) ? [] : [
  { id: 'translations', title: 'Surge x, sway y, heave z (down +)', tab: 'Translations', yLabel: 'position (m)', unit: 'm', constants: [], series: [
    { channel: 'x_m', label: 'surge x', color: COLORS[0] }, { channel: 'y_m', label: 'sway y', color: COLORS[1] },
    { channel: 'z_m', label: 'heave z', color: COLORS[2] }] },
  { id: 'rotations', title: 'Roll, pitch, yaw', tab: 'Rotations', yLabel: 'angle (deg)', unit: 'deg', constants: [], series: [
    { channel: 'roll_deg', label: 'roll', color: COLORS[0] }, { channel: 'pitch_deg', label: 'pitch', color: COLORS[1] },
    { channel: 'yaw_deg', label: 'yaw', color: COLORS[2] }] },
]);

/** A run with several floating bodies: their motions are charted per body (view/systemView.ts). */
function multiBody(info: RunInfo): boolean {
  return (info.system?.bodies.filter((b) => b.kind === 'floating').length ?? 0) > 1;
}

/**
 * The wave elevation, and the wave drift load (hydrodynamics.drift, docs/hydrodynamics.md §4.8:
 * surge and sway force, yaw moment in the seakeeping frame of wave_X_N) on a second axis where the
 * run has the drift channels: in one chart, so that a moored run's charts still fit side by side.
 */
const waveChart: ChartProvider = (info) => {
  if (!info.channels.includes('wave_elev_m')) return [];
  const elevation: SeriesDef = { channel: 'wave_elev_m', label: 'elevation', color: COLORS[3] };
  if (!info.channels.includes('drift_X_N')) {
    return [{ id: 'wave', title: 'Wave elevation at the origin (up +)', tab: 'Wave', yLabel: 'elevation (m)', unit: 'm', constants: [], series: [elevation] }];
  }
  return [{ id: 'wave', title: 'Wave elevation at the origin (up +), drift', tab: 'Wave', yLabel: 'elevation (m)', unit: 'm', constants: [],
    right: { yLabel: 'drift (N, N m)', unit: 'N' },
    series: [elevation,
      { channel: 'drift_X_N', label: 'drift X (N)', color: COLORS[5], axis: 'right' }, { channel: 'drift_Y_N', label: 'drift Y (N)', color: COLORS[6], axis: 'right' },
      { channel: 'drift_N_Nm', label: 'drift N (N m)', color: COLORS[7], axis: 'right' }] }];
};

/** Each line's top tension, named as the line, with the smallest MBL (red dashed) and the warning level (orange dashed). */
const tensionChart: ChartProvider = (info) => {
  const m = info.mooring;
  if (!m) return [];
  const lines = m.lines.filter((l) => info.channels.includes(`${l.channel}_tension_kN`));
  if (lines.length === 0) return [];
  const mbl = Math.min(...lines.map((l) => l.mbl / 1000));
  return [{ id: 'tension', title: 'Line top tension', tab: 'Tension', yLabel: 'tension (kN)', unit: 'kN',
    series: lines.map((l, i) => ({ channel: `${l.channel}_tension_kN`, label: l.name, color: COLORS[(i + 4) % COLORS.length] })),
    constants: [
      { label: `MBL ${mbl.toFixed(0)} kN`, value: mbl, color: '#d00000' },
      { label: `warning ${(m.warningFraction * mbl).toFixed(0)} kN`, value: m.warningFraction * mbl, color: '#e0a000' }] }];
};

const PROVIDERS: ChartProvider[] = [motionCharts, waveChart, tensionChart];

/** Adds a view's charts to every later run (after the built-in ones, in the order registered). */
export function registerCharts(provider: ChartProvider): void {
  PROVIDERS.push(provider);
}

interface Chart {
  readonly def: ChartDef;
  readonly plot: uPlot;
  readonly cols: number[];
  readonly arrays: Float64Array[];
  readonly box: HTMLElement;
  /** Measured channels drawn over this chart's simulated ones (the twin, src/view/twin.ts) and their plotted values. */
  readonly measured: readonly MeasuredSeries[];
  readonly measuredArrays: (number | null)[][];
}

/** A measured channel on the run's clock (s), drawn over the simulated column it is compared with. */
export interface MeasuredSeries {
  /** The simulated column (roll_deg, z_m, ...). */
  readonly column: string;
  readonly label: string;
  /** Run time (s, increasing) and values in the column's unit (NaN: a bad cell). */
  readonly t: Float64Array;
  readonly y: Float64Array;
}

/** The measured series at time x by linear interpolation; null outside it or across a bad cell (a gap in the line). */
function measuredAt(m: MeasuredSeries, x: number, hint: { i: number }): number | null {
  const t = m.t;
  if (t.length < 2 || x < t[0] || x > t[t.length - 1]) return null;
  let i = Math.min(Math.max(hint.i, 0), t.length - 2);
  while (i > 0 && t[i] > x) i--;
  while (i < t.length - 2 && t[i + 1] < x) i++;
  hint.i = i;
  const a = m.y[i], b = m.y[i + 1];
  if (!Number.isFinite(a) || !Number.isFinite(b)) return null;
  const f = t[i + 1] > t[i] ? (x - t[i]) / (t[i + 1] - t[i]) : 0;
  return a + f * (b - a);
}

export class Plots {
  windowSeconds = 60;
  private charts: Chart[] = [];
  private tMin = 0;
  private tMax = 60;
  private active = 'translations';
  private readonly tabs: HTMLElement;
  private readonly area: HTMLElement;
  private measured: readonly MeasuredSeries[] = [];
  private lastInfo: RunInfo | null = null;

  constructor(private readonly container: HTMLElement) {
    this.tabs = document.createElement('div');
    this.tabs.className = 'sk-tabs';
    this.tabs.setAttribute('role', 'tablist');
    this.area = document.createElement('div');
    this.area.className = 'sk-chart-area';
    container.append(this.tabs, this.area);
    // The charts' heights are what their boxes leave after the legends, which wrap with the width:
    // whenever the area's size settles or changes (page layout, the panel opening), size them again.
    if (typeof ResizeObserver !== 'undefined') new ResizeObserver(() => this.resize()).observe(this.area);
  }

  /** Builds the charts of a run (every provider's, for its channels). */
  setup(info: RunInfo): void {
    this.lastInfo = info;
    for (const c of this.charts) { c.plot.destroy(); c.box.remove(); }
    this.charts = [];
    this.tabs.replaceChildren();
    const channels = info.channels;
    const defs = PROVIDERS.flatMap((p) => p(info));
    if (defs.length && !defs.some((d) => d.id === this.active)) this.active = defs[0].id;
    for (const def of defs) {
      const tab = document.createElement('button');
      tab.type = 'button';
      tab.className = 'sk-tab';
      tab.dataset.tab = def.id;
      tab.setAttribute('role', 'tab');
      tab.textContent = def.tab;
      tab.addEventListener('click', () => this.show(def.id));
      this.tabs.appendChild(tab);
      const box = document.createElement('div');
      box.className = 'sk-chart';
      box.dataset.chart = def.id;
      // A chart with a long legend gets more width, so its legend wraps less and its plot keeps its height.
      box.style.flexGrow = String(1 + 0.12 * Math.max(0, def.series.length + def.constants.length - 3));
      this.area.appendChild(box);
      const n = def.series.length + def.constants.length;
      const arrays = Array.from({ length: n + 1 }, () => new Float64Array(MAX_POINTS));
      const measured = this.measured.filter((m) => def.series.some((d) => d.channel === m.column));
      const opts: uPlot.Options = {
        title: def.title, width: 300, height: 120,
        scales: { x: { time: false, auto: false, range: () => [this.tMin, this.tMax] }, y: yScale(def.unit), ...(def.right ? { right: yScale(def.right.unit) } : {}) },
        axes: [xAxis('t (s)'), yAxis(def.id, def.yLabel), ...(def.right ? [{ ...yAxis(`${def.id}-right`, def.right.yLabel, 1), scale: 'right', grid: { show: false } }] : [])],
        legend: { show: true, live: false },
        cursor: { show: false },
        series: [
          { label: 't (s)' },
          ...def.series.map((s) => ({ label: s.label, stroke: s.color, width: 1.5, points: { show: false }, scale: s.axis === 'right' ? 'right' : 'y' })),
          ...def.constants.map((c) => ({ label: c.label, stroke: c.color, width: 1, dash: [6, 4], points: { show: false } })),
          // Measured channels: their simulated channel's colour, dashed and wider, labelled as such.
          ...measured.map((m) => ({ label: `measured ${m.label}`, stroke: def.series.find((d) => d.channel === m.column)?.color ?? '#111', width: 2.5, dash: [7, 4], points: { show: false }, spanGaps: false })),
        ],
      };
      const measuredArrays = measured.map(() => [] as (number | null)[]);
      const plot = new uPlot(opts, [...arrays.map((a) => a.subarray(0, 0)), ...measuredArrays] as uPlot.AlignedData, box);
      addSaveButtons(plot, `seakeep-${def.id}`);
      this.charts.push({ def, plot, cols: def.series.map((s) => channels.indexOf(s.channel)), arrays, box, measured, measuredArrays });
    }
    this.show(this.active);
  }

  /** Narrow screens: shows one chart (tab); wide ones show all. */
  show(id: string): void {
    this.active = id;
    for (const c of this.charts) c.box.classList.toggle('sk-active', c.def.id === id);
    for (const t of this.tabs.children) (t as HTMLElement).setAttribute('aria-selected', String((t as HTMLElement).dataset.tab === id));
    this.resize();
  }

  get tabbed(): boolean {
    return (this.container.clientWidth || 1000) < Math.max(TABS_BELOW_PX, this.charts.length * (MIN_CHART_PX + 4));
  }

  resize(): void {
    const tabbed = this.tabbed;
    this.container.classList.toggle('sk-tabbed', tabbed);
    const shown = this.charts.filter((c) => !tabbed || c.def.id === this.active);
    const widths = shown.map((c) => Math.max(tabbed ? this.area.clientWidth - 4 : c.box.clientWidth, 160));
    shown.forEach((c, i) => c.plot.setSize({ width: widths[i], height: 100 }));
    // uPlot applies a size in a microtask: the legends wrap to the new widths only after it, so
    // they are measured in the next one (measured at once, a legend could still be laid out at
    // the old width, and the canvas got what three lines of it would have left).
    queueMicrotask(() => {
      shown.forEach((c, i) => {
        if (!this.charts.includes(c)) return; // destroyed by a setup() in between
        // The canvas gets what the box leaves after the title and the legend (which wraps to fit).
        const title = c.plot.root.querySelector('.u-title') as HTMLElement | null;
        const legend = c.plot.root.querySelector('.u-legend') as HTMLElement | null;
        const h = c.box.clientHeight - (title?.offsetHeight ?? 0) - (legend?.offsetHeight ?? 0) - 2;
        c.plot.setSize({ width: widths[i], height: Math.max(h, 90) });
      });
    });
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
    const tabbed = this.tabbed;
    for (const c of this.charts) {
      if (tabbed && c.def.id !== this.active) continue; // hidden tab: drawn when shown
      let m = 0;
      const xs = c.arrays[0];
      for (let i = i0; i <= i1 && m < MAX_POINTS; i += stride, m++) {
        xs[m] = store.get(i, 0);
        for (let s = 0; s < c.cols.length; s++) c.arrays[s + 1][m] = store.get(i, c.cols[s]);
      }
      for (let k = 0; k < c.def.constants.length; k++) c.arrays[c.cols.length + 1 + k].fill(c.def.constants[k].value, 0, m);
      c.measured.forEach((ms, k) => {
        const out = c.measuredArrays[k];
        out.length = m;
        const hint = { i: 0 };
        for (let j = 0; j < m; j++) out[j] = measuredAt(ms, xs[j], hint);
      });
      c.plot.setData([...c.arrays.map((a) => a.subarray(0, m)), ...c.measuredArrays] as uPlot.AlignedData);
    }
  }

  /** Measured channels to draw over the simulated ones from the next redraw on (empty: none); the charts are rebuilt. */
  setMeasured(series: readonly MeasuredSeries[]): void {
    this.measured = series;
    if (this.lastInfo) this.setup(this.lastInfo);
  }

  /** The plotted (x, y) values of a series by channel name, `measured:COLUMN` for a measured one (tests and debugging). */
  plotted(channel: string): { t: number[]; y: (number | null)[] } | null {
    if (channel.startsWith('measured:')) {
      for (const c of this.charts) {
        const k = c.measured.findIndex((m) => m.column === channel.slice(9));
        if (k >= 0) return { t: Array.from(c.plot.data[0] as ArrayLike<number>), y: [...c.measuredArrays[k]] };
      }
      return null;
    }
    for (const c of this.charts) {
      const s = c.def.series.findIndex((d) => d.channel === channel);
      if (s < 0) continue;
      const data = c.plot.data;
      return { t: Array.from(data[0] as ArrayLike<number>), y: Array.from(data[s + 1] as ArrayLike<number>) };
    }
    return null;
  }

  /** The uPlot chart of an id (tests, export). */
  chart(id: string): uPlot | null {
    return this.charts.find((c) => c.def.id === id)?.plot ?? null;
  }

  /** Chart ids and the y tick labels each last drew (tests). */
  ticks(): Record<string, string[]> {
    return Object.fromEntries(this.charts.map((c) => [c.def.id, drawnTicks.get(c.def.id) ?? []]));
  }
}
