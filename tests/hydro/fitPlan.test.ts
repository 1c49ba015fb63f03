/**
 * The built-in barge database's fixed radiation-fit structure (issue 11: live draft changes), the
 * damping-tail criterion, and the carry-over of the radiation memory over a change of the fit.
 */
import { describe, expect, it } from 'vitest';
import { BUILTIN_DRAFT_MAX_M, BUILTIN_DRAFT_MIN_M, builtinBargeDatabase, builtinFitPlan } from '../../src/physics/hydro/builtin.ts';
import { MAX_ORDER, R2_TARGET, RadiationMemory, carryRadiationStates, dampingTailWarnings, fitRadiation, type PairFit } from '../../src/physics/hydro/radiationFit.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';
import { syntheticDatabase } from './synthetic.ts';

const structure = (pairs: readonly PairFit[]) => pairs.map((p) => `${p.i}${p.j}:${p.order}:${p.realPoles.length + 2 * p.complexPoles.length}`).join(' ');

describe('fixed radiation-fit structure of the built-in database', () => {
  const plan = builtinFitPlan();
  const ref = fitRadiation(builtinBargeDatabase(3.0));

  it('the stored plan fits exactly the pairs the free order search finds significant at the default draft (3 m), each (i, j) and (j, i) both or neither', () => {
    const free = fitRadiation({ ...builtinBargeDatabase(3.0), radiationFitPlan: null });
    const pairsOf = (pairs: readonly { i: number; j: number }[]) => pairs.map((p) => `${p.i}${p.j}`).sort();
    expect(pairsOf(plan.pairs)).toEqual(pairsOf(free.pairs));
    for (const p of plan.pairs) expect(plan.pairs.some((q) => q.i === p.j && q.j === p.i), `pair ${p.i + 1}${p.j + 1}`).toBe(true);
  });

  it('every draft on a 0.05 m grid over 1.5-3.5 m has the same pairs, orders and states, stable poles and R^2 >= 0.99 for A and B', () => {
    expect(plan.pairs.every((p) => p.order <= MAX_ORDER)).toBe(true);
    for (let d = BUILTIN_DRAFT_MIN_M; d <= BUILTIN_DRAFT_MAX_M + 1e-9; d += 0.05) {
      const f = fitRadiation(builtinBargeDatabase(Math.min(d, BUILTIN_DRAFT_MAX_M)));
      expect(structure(f.pairs), `draft ${d}`).toBe(structure(ref.pairs));
      expect(f.stateCount).toBe(ref.stateCount);
      expect(f.warnings.filter((w) => w.code.startsWith('hydro.fit'))).toEqual([]);
      for (const p of f.pairs) {
        for (const r of p.realPoles) expect(r).toBeLessThan(0);
        for (const c of p.complexPoles) expect(c.re).toBeLessThan(0);
        expect(Math.min(p.r2A, p.r2B), `pair ${p.i + 1}${p.j + 1} at ${d.toFixed(2)} m`).toBeGreaterThanOrEqual(R2_TARGET);
      }
    }
  });
});

describe('hydro.damping_not_decaying', () => {
  const cut = (db: HydroDatabase, wmax: number): HydroDatabase => {
    const n = db.omega.findIndex((w) => w > wmax + 1e-9);
    return { ...db, omega: db.omega.slice(0, n), addedMass: db.addedMass.slice(0, n), radiationDamping: db.radiationDamping.slice(0, n) };
  };

  it('does not fire on the built-in data at any draft of a 0.01 m grid: their sway, surge and yaw tails are the wall-sided hull\'s 1/omega^3 decay', () => {
    // (Before, the peak-ratio rule fired on B44 at 2.14-2.22 m, which peaks at 2.80-2.85 rad/s and decays as omega^-3 by 4 rad/s.)
    for (let k = 0; k <= 200; k++) {
      const d = Math.round((BUILTIN_DRAFT_MIN_M + 0.01 * k) * 1000) / 1000;
      const db = builtinBargeDatabase(d);
      expect(db.warnings, `draft ${d}`).toEqual([]);
      expect(dampingTailWarnings(db), `draft ${d}`).toEqual([]);
    }
    for (const d of [1.5, 2.0, 2.5, 3.0, 3.5]) {
      const db = builtinBargeDatabase(d);
      // The tail is large (more than 10 % of the peak: the old criterion fired) ...
      const last = db.omega.length - 1;
      let peak = 0;
      for (const m of db.radiationDamping) peak = Math.max(peak, m[7]);
      expect(db.radiationDamping[last][7]).toBeGreaterThan(0.1 * peak);
    }
    // ... and is physics: B22 -> 4 rho g^2 L / omega^3 (piston wavemaker, a/X -> 2) within 5 % at 4 rad/s, T = 3 m.
    const db = builtinBargeDatabase(3.0), w = db.omega[db.omega.length - 1];
    const asymptote = (4 * db.rho * db.g * db.g * 42) / (w * w * w);
    expect(Math.abs(db.radiationDamping[db.omega.length - 1][7] / asymptote - 1)).toBeLessThan(0.05);
  });

  it('fires on the same data cut at 2.5, 2 or 1.5 rad/s (truly truncated), and on a short synthetic grid', () => {
    for (const d of [1.5, 3.0, 3.5]) {
      for (const wmax of [2.5, 2.0, 1.5]) {
        const w = dampingTailWarnings(cut(builtinBargeDatabase(d), wmax));
        expect(w.map((x) => x.code), `draft ${d}, cut at ${wmax}`).toEqual(['hydro.damping_not_decaying']);
        expect(w[0].message).toMatch(/B11 \d+ % of its peak/);
      }
    }
    const short = syntheticDatabase({ omega: Float64Array.from({ length: 20 }, (_, k) => 0.1 + 0.05 * k) });
    expect(dampingTailWarnings(short).length).toBe(1);
    expect(dampingTailWarnings(syntheticDatabase())).toEqual([]);
  });
});

describe('carrying the radiation states over a change of the fit', () => {
  it('the memory force is continuous and an unchanged fit keeps its states exactly', () => {
    const a = new RadiationMemory(fitRadiation(builtinBargeDatabase(3.0)));
    const b = new RadiationMemory(fitRadiation(builtinBargeDatabase(3.3)));
    const x = Float64Array.from({ length: a.stateCount }, (_, k) => 1e-3 * Math.cos(0.7 * k + 0.3));
    const out = new Float64Array(b.stateCount);
    expect(carryRadiationStates(a, x, 0, b, out, 0)).toBeNull();
    const muA = new Float64Array(6), muB = new Float64Array(6), muNaive = new Float64Array(6);
    a.memoryForce(x, 0, muA); b.memoryForce(out, 0, muB); b.memoryForce(x, 0, muNaive);
    const scale = Math.max(...muA.map(Math.abs));
    let naive = 0;
    for (let i = 0; i < 6; i++) {
      expect(Math.abs(muB[i] - muA[i])).toBeLessThan(1e-9 * scale);
      naive = Math.max(naive, Math.abs(muNaive[i] - muA[i]));
    }
    // Keeping the states as they are would not do: the force would jump.
    expect(naive).toBeGreaterThan(0.05 * scale);
    const same = new Float64Array(a.stateCount);
    expect(carryRadiationStates(a, x, 0, new RadiationMemory(fitRadiation(builtinBargeDatabase(3.0))), same, 0)).toBeNull();
    expect(same).toEqual(x);
  });

  it('refuses fits of different structure', () => {
    const a = new RadiationMemory(fitRadiation(builtinBargeDatabase(3.0)));
    const c = new RadiationMemory(fitRadiation(syntheticDatabase()));
    expect(carryRadiationStates(a, new Float64Array(a.stateCount), 0, c, new Float64Array(c.stateCount), 0)).toMatch(/radiation fit changed/);
  });
});
