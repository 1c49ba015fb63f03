/**
 * Excitation per unit wave amplitude of a database, as curves for the page's analysis view:
 * amplitude and phase against omega, per DOF, at the head, bow-quartering and beam headings the
 * database holds (the solved hull's, or any uploaded one).
 */
import { HYDRO_DOFS, type HydroDatabase } from './database.ts';
import { atan2, hypot } from '../math/detmath.ts';

export interface HydroExcitationCurve {
  /** 'X heave, 180 deg' (what the page's list shows). */
  readonly label: string;
  readonly dof: (typeof HYDRO_DOFS)[number];
  readonly headingDeg: number;
  readonly omega: readonly number[];
  /** N/m or N m/m. */
  readonly amplitude: readonly number[];
  /** deg, Seakeep's e^{+i omega t}, relative to the wave at the reference point. */
  readonly phaseDeg: readonly number[];
}

/** The DOFs a heading excites on a port-starboard symmetric hull (others are plotted when they are not negligible). */
const HEADINGS_DEG = [180, 135, 90];

export function excitationCurves(db: HydroDatabase): HydroExcitationCurve[] {
  const nh = db.headings.length, nw = db.excitationOmega.length;
  if (nh === 0 || nw === 0) return [];
  const out: HydroExcitationCurve[] = [];
  const amp = (iw: number, ih: number, d: number) => hypot(db.excitationRe[(iw * nh + ih) * 6 + d], db.excitationIm[(iw * nh + ih) * 6 + d]);
  // The largest force and the largest moment over every heading: the scale of "negligible".
  let fMax = 0, mMax = 0;
  for (let iw = 0; iw < nw; iw++) for (let ih = 0; ih < nh; ih++) for (let d = 0; d < 6; d++) {
    if (d < 3) fMax = Math.max(fMax, amp(iw, ih, d)); else mMax = Math.max(mMax, amp(iw, ih, d));
  }
  for (const want of HEADINGS_DEG) {
    let best = -1, gap = Infinity;
    for (let ih = 0; ih < nh; ih++) {
      const deg = ((db.headings[ih] * 180) / Math.PI % 360 + 360) % 360;
      const diff = Math.abs(deg - want);
      if (diff < gap) { gap = diff; best = ih; }
    }
    if (best < 0 || gap > 1) continue;
    const headingDeg = Math.round(((db.headings[best] * 180) / Math.PI) * 1000) / 1000;
    for (let d = 0; d < 6; d++) {
      const amplitude: number[] = [], phaseDeg: number[] = [];
      let peak = 0;
      for (let iw = 0; iw < nw; iw++) {
        const o = (iw * nh + best) * 6 + d;
        const a = hypot(db.excitationRe[o], db.excitationIm[o]);
        amplitude.push(a);
        phaseDeg.push((atan2(db.excitationIm[o], db.excitationRe[o]) * 180) / Math.PI);
        peak = Math.max(peak, a);
      }
      if (!(peak > 1e-3 * (d < 3 ? fMax : mMax))) continue;
      out.push({ label: `X ${HYDRO_DOFS[d]}, ${headingDeg} deg`, dof: HYDRO_DOFS[d], headingDeg, omega: Array.from(db.excitationOmega), amplitude, phaseDeg });
    }
  }
  return out;
}
