/**
 * Mean wave drift (issue 25 item 2, docs/hydrodynamics.md §4.8): per sea component and heading,
 * the mean drift force and yaw moment per square metre of amplitude, from a database's drift data
 * and the run's own motion RAOs (hydro/motionRao.ts):
 *  - a far-field quadratic form (MeanDriftForm, from Kochin functions: the built-in barge,
 *    scripts/bem/drift.py): F_d = Re(v^H Q_d v), v = [1, xi], so the drift follows the scenario's
 *    loading and damping;
 *  - a table computed by the source for its own body (MeanDriftTable), used as it is.
 * The model applies it as the mean of the sea (hydrodynamics.drift = "mean") or with Newman's
 * approximation of the slowly varying drift ("newman"), in the seakeeping frame
 * (waves/framedLayer.ts). Frequencies beyond the data are held at the end values.
 */
import type { HydroDatabase, MeanDriftForm, MeanDriftTable } from './database.ts';

interface HeadingGrid { readonly beta: Float64Array }

const TWO_PI = 2 * Math.PI;

/** Index and weight of omega in an ascending grid, held at the ends. */
function omegaBracket(grid: Float64Array, omega: number): { lo: number; hi: number; f: number } {
  const n = grid.length;
  if (omega <= grid[0]) return { lo: 0, hi: 0, f: 0 };
  if (omega >= grid[n - 1]) return { lo: n - 1, hi: n - 1, f: 0 };
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) { const m = (lo + hi) >> 1; if (grid[m] <= omega) lo = m; else hi = m; }
  return { lo, hi, f: (omega - grid[lo]) / (grid[hi] - grid[lo]) };
}

/** Periodic bracket of beta in an ascending heading grid on [0, 2 pi). */
function headingBracket(grid: Float64Array, beta: number): { lo: number; hi: number; f: number } {
  const n = grid.length;
  let b = beta % TWO_PI;
  if (b < 0) b += TWO_PI;
  if (n === 1) return { lo: 0, hi: 0, f: 0 };
  for (let h = 0; h < n; h++) if (Math.abs(grid[h] - b) < 1e-9 || Math.abs(grid[h] - b) > TWO_PI - 1e-9) return { lo: h, hi: h, f: 0 };
  let lo = n - 1;
  for (let h = 0; h < n; h++) { if (grid[h] <= b) lo = h; else break; }
  if (b < grid[0]) lo = n - 1;
  const hi = lo + 1 < n ? lo + 1 : 0;
  const start = b >= grid[lo] ? grid[lo] : grid[lo] - TWO_PI;
  const end = hi > lo ? grid[hi] : grid[hi] + TWO_PI;
  return { lo, hi, f: end > start ? (b - start) / (end - start) : 0 };
}

/**
 * F_d (d = surge, sway, yaw) of a form at frequency index iw and heading index ih for the RAO xi
 * (re, im at o .. o + 5), into out[oo .. oo + 2].
 */
export function evaluateForm(form: MeanDriftForm, iw: number, ih: number, xr: ArrayLike<number>, xi: ArrayLike<number>, o: number, out: Float64Array, oo: number): void {
  const nh = form.headings.length;
  for (let d = 0; d < 3; d++) {
    const k = (iw * nh + ih) * 3 + d;
    let f = form.q00[k];
    for (let n = 0; n < 6; n++) f += 2 * (form.q0nRe[k * 6 + n] * xr[o + n] - form.q0nIm[k * 6 + n] * xi[o + n]);
    const r0 = (iw * 3 + d) * 36;
    for (let m = 0; m < 6; m++) {
      // Re(conj(xi_m) sum_n rr_mn xi_n)
      let sr = 0, si = 0;
      for (let n = 0; n < 6; n++) {
        const ar = form.rrRe[r0 + m * 6 + n], ai = form.rrIm[r0 + m * 6 + n];
        sr += ar * xr[o + n] - ai * xi[o + n];
        si += ar * xi[o + n] + ai * xr[o + n];
      }
      f += xr[o + m] * sr + xi[o + m] * si;
    }
    out[oo + d] = f;
  }
}

/**
 * The mean drift of every component at every heading of the excitation's grid (table.beta):
 * [((i * nH) + h) * 3 + d], for the components' frequencies and the RAOs xi (the same layout as the
 * excitation table, 6 per entry). Null when the database has no drift data.
 */
export function meanDriftTable(db: HydroDatabase, omega: ArrayLike<number>, table: HeadingGrid, raoRe: Float64Array, raoIm: Float64Array): Float64Array | null {
  const data = db.meanDrift ?? null;
  if (!data) return null;
  const n = omega.length, nH = table.beta.length;
  const out = new Float64Array(n * nH * 3);
  const a = new Float64Array(3);
  for (let i = 0; i < n; i++) {
    const w = omegaBracket(data.omega, omega[i]);
    for (let h = 0; h < nH; h++) {
      const hb = headingBracket(data.headings, table.beta[h]);
      const o = (i * nH + h) * 6, oo = (i * nH + h) * 3;
      for (let c = 0; c < 3; c++) out[oo + c] = 0;
      // Bilinear in omega and heading; the form is evaluated with the RAO at the component's own omega.
      for (const [iw, fw] of [[w.lo, 1 - w.f], [w.hi, w.f]] as const) {
        if (fw === 0) continue;
        for (const [ih, fh] of [[hb.lo, 1 - hb.f], [hb.hi, hb.f]] as const) {
          if (fh === 0) continue;
          if (data.kind === 'form') evaluateForm(data, iw, ih, raoRe, raoIm, o, a, 0);
          else tableAt(data, iw, ih, a);
          for (let c = 0; c < 3; c++) out[oo + c] += fw * fh * a[c];
        }
      }
    }
  }
  return out;
}

function tableAt(t: MeanDriftTable, iw: number, ih: number, out: Float64Array): void {
  const k = (iw * t.headings.length + ih) * 3;
  out[0] = t.values[k]; out[1] = t.values[k + 1]; out[2] = t.values[k + 2];
}
