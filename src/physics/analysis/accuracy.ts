/**
 * How close a run's vessel states are to a reference run's (a tight-tolerance run of the same
 * scenario): what the integrator's tolerances buy. Used by tests/hydro/memoryTolerance.test.ts
 * and scripts/bem/memory-steps.ts.
 */
import type { Simulation } from '../system/simulation.ts';

/** The 12 vessel states every dt to tEnd from the run's dense output (steps the run as needed). */
export function vesselStateGrid(sim: Simulation, tEnd: number, dt = 0.05): Float64Array[] {
  const integ = sim.integrator;
  const x = new Float64Array(sim.model.stateSize), rows: Float64Array[] = [];
  for (let k = 0; k * dt <= tEnd + 1e-9; k++) {
    while (integ.t < k * dt) {
      const r = integ.step(Infinity);
      if (!r.ok) throw new Error(r.failure.message);
    }
    integ.interpolate(x, k * dt);
    rows.push(x.slice(0, 12));
  }
  return rows;
}

/**
 * The largest error of any vessel state over the grid, relative to that state's range in the
 * reference (a floor of 1e-6 m, m/s and 1e-8 rad, rad/s for states that hardly move).
 */
export function worstRelativeError(a: readonly Float64Array[], ref: readonly Float64Array[]): number {
  let worst = 0;
  for (let i = 0; i < 12; i++) {
    let lo = Infinity, hi = -Infinity, e = 0;
    ref.forEach((r, k) => { lo = Math.min(lo, r[i]); hi = Math.max(hi, r[i]); e = Math.max(e, Math.abs(a[k][i] - r[i])); });
    worst = Math.max(worst, e / Math.max(hi - lo, i % 6 < 3 ? 1e-6 : 1e-8));
  }
  return worst;
}
