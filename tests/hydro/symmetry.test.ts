/**
 * Symmetry of the BEM path: head seas give no sway, roll or yaw; mirrored headings (beta and
 * 360 - beta) mirror the response, P = diag(1, -1, 1, -1, 1, -1); a half-circle database of the
 * symmetric box, marked mirrored, gives the same excitation as the full-circle one.
 */
import { describe, expect, it } from 'vitest';
import { runRaoCase } from '../../src/physics/analysis/rao.ts';
import { ExcitationTable } from '../../src/physics/hydro/bemExcitation.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { syntheticDatabase } from './synthetic.ts';

const MIRROR = [1, -1, 1, -1, 1, -1];
const full = syntheticDatabase();

function halfCircle(db: HydroDatabase): HydroDatabase {
  const keep = Array.from(db.headings).map((b, h) => ({ b, h })).filter((e) => e.b <= Math.PI + 1e-9);
  const nH = db.headings.length, nK = keep.length;
  const re = new Float64Array(db.excitationOmega.length * nK * 6), im = new Float64Array(re.length);
  for (let w = 0; w < db.excitationOmega.length; w++) keep.forEach((e, k) => {
    for (let d = 0; d < 6; d++) {
      re[(w * nK + k) * 6 + d] = db.excitationRe[(w * nH + e.h) * 6 + d];
      im[(w * nK + k) * 6 + d] = db.excitationIm[(w * nH + e.h) * 6 + d];
    }
  });
  return { ...db, headings: Float64Array.from(keep.map((e) => e.b)), excitationRe: re, excitationIm: im, mirroredHeadings: true };
}

describe('BEM symmetry', () => {
  it('a mirrored half-circle database gives the full-circle excitation at every heading (interpolated ones too)', () => {
    const a = new ExcitationTable(full), b = new ExcitationTable(halfCircle(full));
    const ra = new Float64Array(6), ia = new Float64Array(6), rb = new Float64Array(6), ib = new Float64Array(6);
    for (const w of [0.4, 0.97, 1.6]) for (let deg = 0; deg < 360; deg += 7.5) {
      a.at(w, w * w / 9.81, deg * Math.PI / 180, ra, ia);
      b.at(w, w * w / 9.81, deg * Math.PI / 180, rb, ib);
      const scale = Math.max(...ra.map(Math.abs), ...ia.map(Math.abs));
      for (let d = 0; d < 6; d++) {
        expect(Math.abs(ra[d] - rb[d])).toBeLessThanOrEqual(1e-12 * scale);
        expect(Math.abs(ia[d] - ib[d])).toBeLessThanOrEqual(1e-12 * scale);
      }
    }
  });

  it('head seas: no sway, roll or yaw in an irregular run with memory', () => {
    const p = prepareScenario({
      hydrodynamics: { model: 'bem' },
      sea: { type: 'jonswap', direction_deg: 180, irregular: { hs_m: 2, tp_s: 8, components: 50 } },
      simulation: { duration_s: 120, output_interval_s: 1 },
    }, { hydro: full });
    expect(p.ok).toBe(true);
    if (!p.ok) return;
    const sim = p.value.built.simulation;
    const cols = ['y_m', 'roll_deg', 'yaw_deg', 'z_m'].map((c) => sim.channels.indexOf(c));
    let sym = 0, heave = 0;
    sim.advance(120, (row) => {
      sym = Math.max(sym, Math.abs(row[cols[0]]), Math.abs(row[cols[1]]), Math.abs(row[cols[2]]));
      heave = Math.max(heave, Math.abs(row[cols[3]]));
    });
    expect(heave).toBeGreaterThan(0.1);
    expect(sym).toBeLessThan(1e-9);
  });

  for (const [beta, omega] of [[135, 0.9], [60, 1.2]] as const) {
    it(`headings ${beta} and ${360 - beta} deg mirror the response (omega ${omega} rad/s)`, () => {
      const a = runRaoCase({ hydrodynamics: { model: 'bem' }, damping: { roll_damping_ratio: 0.05 } }, beta, omega, { hydro: full });
      const b = runRaoCase({ hydrodynamics: { model: 'bem' }, damping: { roll_damping_ratio: 0.05 } }, 360 - beta, omega, { hydro: full });
      expect(a.ok && b.ok).toBe(true);
      if (!a.ok || !b.ok) return;
      const A = a.value.timeDomain, B = b.value.timeDomain;
      const scale = (j: number) => Math.max(Math.hypot(A.re[j], A.im[j]), j >= 3 ? 1e-4 : 1e-3);
      for (let j = 0; j < 6; j++) {
        expect(Math.abs(A.re[j] - MIRROR[j] * B.re[j]) / scale(j), `DOF ${j} re`).toBeLessThan(0.005);
        expect(Math.abs(A.im[j] - MIRROR[j] * B.im[j]) / scale(j), `DOF ${j} im`).toBeLessThan(0.005);
      }
    });
  }
});
