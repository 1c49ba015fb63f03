/**
 * Axis and scale options shared by every uPlot chart (time series and analysis charts): ranges with
 * a minimum span per unit (rest is not 0-100, small motions are not a flat line), tick spacing
 * that leaves at least three labelled ticks in a short chart, a y axis wide enough for its
 * longest label (so values never run into the axis label), and the unit in the axis label.
 * The range and format helpers are pure (tested in Node); only types come from uPlot.
 */
import type uPlot from 'uplot';

/** Smallest y span (max - min) drawn for each unit: below it the range is widened about the data. */
export const MIN_SPAN: Readonly<Record<string, number>> = {
  m: 0.1, deg: 1, 'deg/s': 1, 'm/s': 0.05, kN: 10, s: 0.1, 'm/m': 0.1, 'deg/m': 0.5, '-': 0.1,
};

/** A "nice" step (1, 2, 2.5 or 5 x 10^k) near span / target. */
export function niceStep(span: number, target: number): number {
  const raw = span / Math.max(target, 1);
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * p >= raw * 0.999) return m * p;
  return 10 * p;
}

/**
 * The y range for data in [min, max]: at least `minSpan` wide (centred on the data), padded by 5 %,
 * ends rounded out to a nice step so the end ticks are labelled. Non-finite data gives
 * [-minSpan/2, minSpan/2].
 */
export function yRange(min: number | null, max: number | null, minSpan: number): [number, number] {
  if (min === null || max === null || !Number.isFinite(min) || !Number.isFinite(max)) return [-minSpan / 2, minSpan / 2];
  let lo = Math.min(min, max), hi = Math.max(min, max);
  const pad = (hi - lo) * 0.05;
  lo -= pad; hi += pad;
  if (hi - lo < minSpan) {
    const mid = (lo + hi) / 2;
    lo = mid - minSpan / 2; hi = mid + minSpan / 2;
  }
  const step = niceStep(hi - lo, 4);
  return [Math.floor(lo / step + 1e-9) * step, Math.ceil(hi / step - 1e-9) * step];
}

/** Tick labels for evenly spaced ticks: as many decimals as the step needs, no "-0". */
export function tickLabels(splits: readonly number[]): string[] {
  const step = splits.length > 1 ? Math.abs(splits[1] - splits[0]) : Math.abs(splits[0] ?? 1) || 1;
  let decimals = 0;
  while (decimals < 6 && Math.abs(step * Math.pow(10, decimals) - Math.round(step * Math.pow(10, decimals))) > 1e-6) decimals++;
  return splits.map((v) => {
    const s = Math.abs(v) < step * 1e-6 ? 0 : v;
    return Math.abs(s) >= 1e5 ? s.toExponential(1) : s.toFixed(decimals);
  });
}

/** Width (CSS px) a y axis needs for its tick labels, ticks and gap (the axis label is extra). */
export function yAxisSize(values: readonly string[] | null, charPx = 6.6): number {
  const longest = values ? Math.max(1, ...values.map((v) => (v ?? '').length)) : 4;
  return Math.ceil(longest * charPx) + 12; // tick 4 + gap 4 + margin
}

/** The last tick labels each y axis drew, by chart id (read by tests through the debug hook). */
export const drawnTicks = new Map<string, string[]>();

const FONT = '11px system-ui, sans-serif';
const LABEL_FONT = '600 11px system-ui, sans-serif';

/**
 * A series drawn as points (data: the database's values, the simulation's RAO), hollow so that a
 * fitted line through them stays visible; drawLine(...) is the fit or theory, a line.
 */
export function pointSeries(label: string, color: string, opts: { scale?: string; size?: number } = {}): uPlot.Series {
  const size = opts.size ?? 7;
  return { label, ...scaleOf(opts.scale), stroke: color, width: 0, paths: () => null, points: { show: true, size, width: size > 8 ? 2.5 : 1.5, stroke: color, fill: '#fff' } };
}

/** A series' scale option: only when given (uPlot takes `scale: undefined` as no scale at all, not its default 'y'). */
function scaleOf(scale: string | undefined): { scale?: string } {
  return scale === undefined ? {} : { scale };
}

/** A series drawn as a line (a fit, a theory, a record). */
export function lineSeries(label: string, color: string, opts: { scale?: string; width?: number; dash?: number[] } = {}): uPlot.Series {
  return { label, ...scaleOf(opts.scale), stroke: color, width: opts.width ?? 2, ...(opts.dash ? { dash: opts.dash } : {}), points: { show: false } };
}

/** Legend markers that say which series are points (a dot) and which lines (a bar): style.css .sk-point-series. */
export function markPointLegend(u: uPlot): void {
  const rows = u.root.querySelectorAll('.u-legend .u-series');
  // The legend may leave out the x series (uPlot does with live: false).
  const offset = rows.length === u.series.length ? 0 : 1;
  u.series.forEach((s, i) => {
    if (i > 0 && s.width === 0 && s.points?.show) rows[i - offset]?.classList.add('sk-point-series');
  });
}

/** The x axis: time or frequency, with its unit in the label. */
export function xAxis(label: string): uPlot.Axis {
  // size = tick (4) + gap (5) + an 11 px line of values, so the axis label below never overlaps them.
  return { label, font: FONT, labelFont: LABEL_FONT, size: 24, gap: 5, ticks: { size: 4 }, labelSize: 16, labelGap: 0, space: 48, values: (_u, splits) => tickLabels(splits) };
}

/**
 * A y axis with its unit in the label and at least three labelled ticks in a ~90 px plot; its
 * width follows its longest tick label, and the label sits outside that width with a gap, so it
 * never runs into the ticks ("A (kg)" beside "2,500,000"). `side` 1 puts it at the right.
 */
export function yAxis(id: string, label: string, side: 1 | 3 = 3): uPlot.Axis {
  return {
    side, label, font: FONT, labelFont: LABEL_FONT, labelSize: 18, labelGap: 2, space: 18, gap: 4, ticks: { size: 4 },
    size: (_u, values) => yAxisSize(values),
    values: (_u, splits) => {
      const v = tickLabels(splits);
      drawnTicks.set(id, v);
      return v;
    },
  };
}

/** A y scale using yRange with the unit's minimum span (and optional fixed values to include). */
export function yScale(unit: string, include: readonly number[] = []): uPlot.Scale {
  const minSpan = MIN_SPAN[unit] ?? 0.1;
  return {
    auto: true,
    range: (_u, min, max) => {
      let lo: number | null = min, hi: number | null = max;
      for (const v of include) { lo = lo === null ? v : Math.min(lo, v); hi = hi === null ? v : Math.max(hi, v); }
      return yRange(lo, hi, minSpan);
    },
  };
}
