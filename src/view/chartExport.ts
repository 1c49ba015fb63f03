/**
 * Save a chart as an image: PNG (the chart as drawn: its title, the plot with its axes from
 * uPlot's canvas, and the legend, at the canvas's resolution) or SVG (drawn again as vectors from
 * the chart's data, scales and the ticks uPlot chose: lines as polylines, point series as circles,
 * dashes kept), for reports and validation. Each chart box gets two buttons (addSaveButtons);
 * the time series, the analysis charts and any chart a later view adds use the same two.
 */
import type uPlot from 'uplot';
import { downloadBlob } from './share.ts';

/** uPlot's own record of the ticks it drew (not in its typings). */
interface DrawnAxis extends uPlot.Axis { _splits?: number[]; _values?: (string | number | null)[]; _show?: boolean }

const FONT = '11px system-ui, sans-serif';

/**
 * "PNG" and "SVG" buttons at the bottom right of a chart's plot (the row of its x-axis label),
 * downloading NAME.png / NAME.svg of the chart as it is when clicked.
 */
export function addSaveButtons(plot: uPlot, name: string): HTMLElement {
  const bar = document.createElement('div');
  bar.className = 'sk-save';
  for (const kind of ['png', 'svg'] as const) {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = kind.toUpperCase();
    b.dataset.save = kind;
    b.title = kind === 'png' ? 'Save this chart as a PNG image' : 'Save this chart as an SVG drawing (vectors)';
    b.addEventListener('click', () => {
      if (kind === 'svg') downloadBlob(`${name}.svg`, new Blob([chartSvg(plot)], { type: 'image/svg+xml' }));
      else void chartPng(plot).then((blob) => downloadBlob(`${name}.png`, blob));
    });
    bar.appendChild(b);
  }
  (plot.root.querySelector('.u-wrap') ?? plot.root).appendChild(bar);
  return bar;
}

/** Series shown in the legend: label, colour, dash, and whether drawn as points. */
function seriesStyles(u: uPlot): { label: string; color: string; dash: number[]; points: boolean; width: number }[] {
  return u.series.slice(1).map((s) => {
    const stroke = typeof s.stroke === 'string' ? s.stroke : '#000';
    const points = (s.width === 0 || typeof s.paths === 'function') && s.points?.show === true;
    return { label: String(s.label ?? ''), color: stroke, dash: (s.dash as number[] | undefined) ?? [], points, width: s.width ?? 1 };
  });
}

function title(u: uPlot): string {
  return u.root.querySelector('.u-title')?.textContent ?? '';
}

/** The chart as drawn, as PNG: white background, title, uPlot's canvas (plot and axes), legend. */
export function chartPng(u: uPlot): Promise<Blob> {
  const root = u.root.getBoundingClientRect();
  const plotCanvas = u.ctx.canvas;
  const cr = plotCanvas.getBoundingClientRect();
  const ratio = cr.width > 0 ? plotCanvas.width / cr.width : 1;
  const out = document.createElement('canvas');
  out.width = Math.round(root.width * ratio);
  out.height = Math.round(root.height * ratio);
  const ctx = out.getContext('2d')!;
  ctx.scale(ratio, ratio);
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, root.width, root.height);
  const t = u.root.querySelector('.u-title') as HTMLElement | null;
  if (t) {
    const r = t.getBoundingClientRect();
    ctx.fillStyle = '#000';
    ctx.font = `600 12px system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(t.textContent ?? '', r.left - root.left + r.width / 2, r.top - root.top + r.height / 2, r.width);
  }
  ctx.drawImage(plotCanvas, cr.left - root.left, cr.top - root.top, cr.width, cr.height);
  const styles = seriesStyles(u);
  const rows = u.root.querySelectorAll('.u-legend .u-series');
  ctx.font = FONT;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  // The legend may leave out the x series (uPlot does with live: false).
  const xShown = rows.length === u.series.length;
  rows.forEach((row, k) => {
    const i = xShown ? k : k + 1;
    if (i === 0) return; // the x series
    const st = styles[i - 1];
    if (!st) return;
    const marker = row.querySelector('.u-marker')?.getBoundingClientRect();
    const label = row.querySelector('.u-label')?.getBoundingClientRect();
    if (!marker || !label) return;
    const mx = marker.left - root.left, my = marker.top - root.top + marker.height / 2;
    ctx.fillStyle = st.color;
    ctx.strokeStyle = st.color;
    if (st.points) { ctx.beginPath(); ctx.arc(mx + 4, my, 3.5, 0, 2 * Math.PI); ctx.fill(); } else {
      ctx.lineWidth = 3;
      ctx.setLineDash(st.dash.length ? [4, 2] : []);
      ctx.beginPath(); ctx.moveTo(mx, my); ctx.lineTo(mx + marker.width, my); ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.fillStyle = '#000';
    ctx.fillText(st.label, label.left - root.left, label.top - root.top + label.height / 2);
  });
  return new Promise((resolve, reject) => out.toBlob((b) => (b ? resolve(b) : reject(new Error('the PNG could not be made'))), 'image/png'));
}

const esc = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
const n2 = (v: number) => (Math.round(v * 100) / 100).toString();

/**
 * The chart drawn again as SVG, at its on-screen size: title, plot frame and grid, every axis with
 * the ticks and labels uPlot drew, each series (lines as polylines broken at gaps, point series
 * as circles, dashes kept), and the legend below.
 */
export function chartSvg(u: uPlot): string {
  const root = u.root.getBoundingClientRect();
  const plotCanvas = u.ctx.canvas;
  const cr = plotCanvas.getBoundingClientRect();
  const ratio = cr.width > 0 ? plotCanvas.width / cr.width : 1;
  const ox = cr.left - root.left, oy = cr.top - root.top;
  const bb = { left: ox + u.bbox.left / ratio, top: oy + u.bbox.top / ratio, width: u.bbox.width / ratio, height: u.bbox.height / ratio };
  const W = Math.round(root.width);
  const styles = seriesStyles(u);
  // The legend in rows under the plot, wrapped to the width.
  const legend: { x: number; row: number }[] = [];
  let lx = 8, row = 0;
  for (const st of styles) {
    const w = 26 + 6.2 * st.label.length;
    if (lx + w > W - 8 && lx > 8) { row++; lx = 8; }
    legend.push({ x: lx, row });
    lx += w;
  }
  const legendTop = oy + cr.height + 14;
  const H = Math.round(Math.max(root.height, legendTop + 16 * row + 6));
  const parts: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="system-ui, sans-serif" font-size="11">`,
    `<rect width="${W}" height="${H}" fill="#fff"/>`,
    `<text x="${n2(W / 2)}" y="${n2(Math.max(12, oy - 4))}" text-anchor="middle" font-size="12" font-weight="600">${esc(title(u))}</text>`,
  ];
  // Axes: grid lines, ticks and labels where uPlot drew them.
  u.axes.forEach((a0, i) => {
    const a = a0 as DrawnAxis;
    if (a.show === false || a._show === false) return;
    const side = a.side ?? (i === 0 ? 2 : 3);
    const key = a.scale ?? (i === 0 ? 'x' : 'y');
    const splits = a._splits ?? [];
    const values = a._values ?? splits.map(String);
    const horizontal = side === 0 || side === 2;
    const gridOn = (a.grid as { show?: boolean } | undefined)?.show !== false;
    splits.forEach((v, k) => {
      const p = u.valToPos(v, key);
      if (!Number.isFinite(p)) return;
      const label = values[k];
      if (horizontal) {
        const x = bb.left + p;
        if (gridOn) parts.push(`<line x1="${n2(x)}" y1="${n2(bb.top)}" x2="${n2(x)}" y2="${n2(bb.top + bb.height)}" stroke="#eee"/>`);
        const y0 = side === 2 ? bb.top + bb.height : bb.top;
        parts.push(`<line x1="${n2(x)}" y1="${n2(y0)}" x2="${n2(x)}" y2="${n2(y0 + (side === 2 ? 4 : -4))}" stroke="#333"/>`);
        if (label !== null && label !== undefined) parts.push(`<text x="${n2(x)}" y="${n2(side === 2 ? y0 + 16 : y0 - 7)}" text-anchor="middle">${esc(String(label))}</text>`);
      } else {
        const y = bb.top + p;
        if (gridOn) parts.push(`<line x1="${n2(bb.left)}" y1="${n2(y)}" x2="${n2(bb.left + bb.width)}" y2="${n2(y)}" stroke="#eee"/>`);
        const x0 = side === 3 ? bb.left : bb.left + bb.width;
        parts.push(`<line x1="${n2(x0)}" y1="${n2(y)}" x2="${n2(x0 + (side === 3 ? -4 : 4))}" y2="${n2(y)}" stroke="#333"/>`);
        if (label !== null && label !== undefined) parts.push(`<text x="${n2(side === 3 ? x0 - 7 : x0 + 7)}" y="${n2(y + 4)}" text-anchor="${side === 3 ? 'end' : 'start'}">${esc(String(label))}</text>`);
      }
    });
    const label = typeof a.label === 'string' ? a.label : '';
    if (!label) return;
    if (horizontal) {
      parts.push(`<text x="${n2(bb.left + bb.width / 2)}" y="${n2(side === 2 ? bb.top + bb.height + 34 : bb.top - 22)}" text-anchor="middle" font-weight="600">${esc(label)}</text>`);
    } else {
      const x = side === 3 ? ox + 10 : ox + cr.width - 6;
      const y = bb.top + bb.height / 2;
      parts.push(`<text x="${n2(x)}" y="${n2(y)}" text-anchor="middle" font-weight="600" transform="rotate(-90 ${n2(x)} ${n2(y)})">${esc(label)}</text>`);
    }
  });
  parts.push(`<rect x="${n2(bb.left)}" y="${n2(bb.top)}" width="${n2(bb.width)}" height="${n2(bb.height)}" fill="none" stroke="#888"/>`);
  // Series, clipped to the plot area.
  parts.push(`<clipPath id="plot"><rect x="${n2(bb.left)}" y="${n2(bb.top)}" width="${n2(bb.width)}" height="${n2(bb.height)}"/></clipPath><g clip-path="url(#plot)">`);
  const xs = u.data[0] as ArrayLike<number>;
  u.series.slice(1).forEach((s, j) => {
    if (s.show === false) return;
    const st = styles[j];
    const ys = u.data[j + 1] as ArrayLike<number | null | undefined>;
    const key = s.scale ?? 'y';
    if (st.points) {
      for (let i = 0; i < xs.length; i++) {
        const y = ys[i];
        if (y === null || y === undefined || !Number.isFinite(y)) continue;
        parts.push(`<circle cx="${n2(bb.left + u.valToPos(xs[i], 'x'))}" cy="${n2(bb.top + u.valToPos(y, key))}" r="3" fill="${st.color}"/>`);
      }
      return;
    }
    let run: string[] = [];
    const flush = () => {
      if (run.length > 1) parts.push(`<polyline fill="none" stroke="${st.color}" stroke-width="${st.width}"${st.dash.length ? ` stroke-dasharray="${st.dash.join(' ')}"` : ''} points="${run.join(' ')}"/>`);
      run = [];
    };
    for (let i = 0; i < xs.length; i++) {
      const y = ys[i];
      if (y === null || y === undefined || !Number.isFinite(y)) { flush(); continue; }
      run.push(`${n2(bb.left + u.valToPos(xs[i], 'x'))},${n2(bb.top + u.valToPos(y, key))}`);
    }
    flush();
  });
  parts.push('</g>');
  styles.forEach((st, j) => {
    if (u.series[j + 1].show === false) return;
    const { x, row: r } = legend[j];
    const y = legendTop + 16 * r;
    parts.push(st.points
      ? `<circle cx="${n2(x + 5)}" cy="${y - 4}" r="3.5" fill="${st.color}"/>`
      : `<line x1="${n2(x)}" y1="${y - 4}" x2="${n2(x + 12)}" y2="${y - 4}" stroke="${st.color}" stroke-width="3"${st.dash.length ? ' stroke-dasharray="4 2"' : ''}/>`);
    parts.push(`<text x="${n2(x + 16)}" y="${y}">${esc(st.label)}</text>`);
  });
  parts.push('</svg>');
  return parts.join('\n') + '\n';
}
