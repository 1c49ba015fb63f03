import { describe, expect, it } from 'vitest';
import {
  MOORPY_PROFILE_TYPE, catenaryPointAt, createCatenaryResult, fillCatenaryProfile, hangingLength,
  solveCatenary, validateCatenaryInputs, type CatenaryResult, type CatenaryRegime,
} from '../../src/physics/mooring/catenary.ts';
import { expectRel, loadReference, prng } from './helpers.ts';

const ref = loadReference();
const RTOL = 1e-6;

function solveCold(xf: number, zf: number, L: number, w: number, ea: number, cb = 0): CatenaryResult {
  return solveCatenary(createCatenaryResult(), xf, zf, L, w, ea, cb, false);
}

/** 40 mm chain from the reference file (W, EA), for the sweeps. */
const chain40 = ref.span_sweeps[0];

describe('catenary: MoorPy 1.3.0 reference cases', () => {
  for (const c of ref.cases) {
    it(`${c.id}: ${c.description}`, () => {
      const i = c.inputs, m = c.moorpy;
      const r = solveCold(i.XF, i.ZF, i.L, i.W, i.EA, i.CB);
      expect(r.converged).toBe(true);
      expect(MOORPY_PROFILE_TYPE[r.regime]).toBe(m.ProfileType);
      if (m.ProfileType === 1) expect(r.regime).toBe(Math.hypot(i.XF, i.ZF) >= i.L ? 'taut' : 'suspended');
      // Zero components (HF of the L-shape, VA on the seabed) compare absolutely to 1 mN.
      expectRel(r.hf, m.HF, RTOL, 1e-3, 'HF');
      expectRel(r.vf, m.VF, RTOL, 1e-3, 'VF');
      expectRel(r.ha, m.HA, RTOL, 1e-3, 'HA');
      expectRel(r.va, m.VA, RTOL, 1e-3, 'VA');
      expectRel(r.tension, m.T_fairlead, RTOL, 1e-3, 'T');
      // LBot = L - VF/W loses digits when it is ~0 (A4: touchdown at the anchor): 1e-6 of L absolute.
      expectRel(r.seabedLength, m.LBot, RTOL, RTOL * i.L, 'LBot');
      expect(r.anchorUplift).toBe(m.VA > 0);
      const k = r.stiffness;
      for (let j = 0; j < 4; j++) {
        const expected = m.stiffnessB[j >> 1][j & 1];
        // MoorPy's L-shape dH/dx is an artificial 0.01 W; the true value is 0.
        if (m.ProfileType === 4 && j === 0) expect(k[0]).toBe(0);
        else expectRel(k[j], expected, RTOL, 1e-6, `K[${j}]`);
      }
    });
  }

  it('profile nodes match Jonkman node formulas at MoorPy HF/VF, and the profile ends at the fairlead', () => {
    const p = new Float64Array(3);
    for (const c of ref.cases) {
      const i = c.inputs, m = c.moorpy;
      const r = solveCold(i.XF, i.ZF, i.L, i.W, i.EA, i.CB);
      const nodes = m.profile_jonkman_nodes;
      if (nodes) {
        m.profile.s.forEach((s, n) => {
          catenaryPointAt(r, s, p);
          expectRel(p[0], nodes.X[n], 0, 1e-6 * i.L, `${c.id} X(${s})`);
          expectRel(p[1], nodes.Z[n], 0, 1e-6 * i.L, `${c.id} Z(${s})`);
          expectRel(p[2], nodes.Te[n], RTOL, 1e-3, `${c.id} Te(${s})`);
        });
      }
      catenaryPointAt(r, i.L, p);
      expectRel(p[0], i.XF, 0, 1e-9 * i.L, `${c.id} end X`);
      expectRel(p[1], i.ZF, 0, 1e-9 * i.L, `${c.id} end Z`);
      catenaryPointAt(r, 0, p);
      expect(p[0]).toBe(0);
      expect(p[1]).toBe(0);
      const buf = new Float64Array(2 * 20);
      expect(fillCatenaryProfile(r, buf, 20)).toBe(20);
      expect(buf[0]).toBe(0);
      expectRel(buf[38], i.XF, 0, 1e-9 * i.L, `${c.id} profile end X`);
      expectRel(buf[39], i.ZF, 0, 1e-9 * i.L, `${c.id} profile end Z`);
      for (let n = 1; n < 20; n++) expect(buf[2 * n]).toBeGreaterThanOrEqual(buf[2 * n - 2] - 1e-12);
    }
  });

  for (const [si, sw] of ref.span_sweeps.entries()) {
    it(`span sweep ${si + 1} (ZF ${sw.ZF} m, L ${sw.L} m): HF, VF, LBot, k_HH and regime`, () => {
      const r = createCatenaryResult();
      for (const row of sw.rows) {
        solveCatenary(r, row.XF, sw.ZF, sw.L, sw.W, sw.EA, 0, false);
        expect(r.converged).toBe(true);
        expect(MOORPY_PROFILE_TYPE[r.regime], `XF ${row.XF}`).toBe(row.ProfileType);
        expectRel(r.hf, row.HF, RTOL, 1e-3, `HF at ${row.XF}`);
        expectRel(r.vf, row.VF, RTOL, 1e-3, `VF at ${row.XF}`);
        expectRel(r.tension, row.T, RTOL, 1e-3, `T at ${row.XF}`);
        expectRel(r.seabedLength, row.LBot, RTOL, RTOL * sw.L, `LBot at ${row.XF}`);
        if (row.ProfileType !== 4) expectRel(r.stiffness[0], row.kHH, RTOL, 1e-6, `kHH at ${row.XF}`);
      }
    });
  }
});

/** Classic inextensible catenary with touchdown (report formula), solved by bisection on a = H/w. */
function inextensibleContact(d: number, h: number, L: number, w: number): { H: number; V: number; LB: number } {
  const f = (a: number): number => L - Math.sqrt(h * h + 2 * a * h) + a * Math.acosh(1 + h / a) - d;
  let lo = 1e-12, hi = (L * L - h * h) / (2 * h);
  for (let k = 0; k < 200; k++) {
    const mid = 0.5 * (lo + hi);
    if (f(mid) > 0) hi = mid; else lo = mid;
  }
  const a = 0.5 * (lo + hi);
  const s = Math.sqrt(h * h + 2 * a * h);
  return { H: w * a, V: w * s, LB: L - s };
}

describe('catenary: inextensible limit', () => {
  it('very large EA matches the classic inextensible catenary where part of the line is on the seabed', () => {
    const geos = [
      { h: 28, L: 200, w: chain40.W }, { h: 41, L: 222, w: 1706 }, { h: 55, L: 300, w: 985 }, { h: 18, L: 55, w: 1706 },
    ];
    for (const g of geos) {
      const aMax = (g.L * g.L - g.h * g.h) / (2 * g.h);
      const dTouch = aMax * Math.asinh(g.L / aMax);
      for (const frac of [0.05, 0.3, 0.6, 0.9, 0.99]) {
        const d = g.L - g.h + frac * (dTouch - (g.L - g.h));
        const exact = inextensibleContact(d, g.h, g.L, g.w);
        const r = solveCold(d, g.h, g.L, g.w, 1e15);
        expect(r.regime).toBe('seabed_contact');
        expectRel(r.hf, exact.H, 1e-6, 1e-6, `H at d=${d}`);
        expectRel(r.vf, exact.V, 1e-6, 1e-6, `V at d=${d}`);
        expectRel(r.seabedLength, exact.LB, 1e-6, 1e-9 * g.L, `LB at d=${d}`);
      }
    }
  });

  it('rigid-EA (1e12 N) reference cases with a valid report-formula root agree with it', () => {
    // EA = 1e12 is not infinite near touchdown (A4: 3e-5): 1e-4 here, 1e-6 above at EA = 1e15.
    for (const c of ref.cases) {
      const i = c.inputs, rep = c.report_formula;
      if (i.EA < ref.EA_rigid || rep.status !== 'ok' || rep.H === undefined || rep.V === undefined) continue;
      const r = solveCold(i.XF, i.ZF, i.L, i.W, i.EA, i.CB);
      expectRel(r.hf, rep.H, 1e-4, 0, `${c.id} H`);
      expectRel(r.vf, rep.V, 1e-4, 0, `${c.id} V`);
    }
  });
});

/** Horizontal span where the touchdown reaches the anchor (VF = W L), by bisection on the solver. */
function touchdownSpan(zf: number, L: number, w: number, ea: number): number {
  let lo = L - hangingLength(zf, w, ea), hi = Math.sqrt(L * L - zf * zf) + 1;
  const r = createCatenaryResult();
  for (let k = 0; k < 80; k++) {
    const mid = 0.5 * (lo + hi);
    solveCatenary(r, mid, zf, L, w, ea, 0, false);
    if (r.vf < w * L) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/**
 * Sweeps XF over [x0 - half, x0 + half] in n steps: every step changes HF, VF (and HA) by no more
 * than the local stiffness times the step (with 2 % slack), so nothing jumps; returns the regimes seen.
 */
function sweepContinuity(x0: number, half: number, n: number, zf: number, L: number, w: number, ea: number, cb = 0): Set<CatenaryRegime> {
  const r = createCatenaryResult();
  const seen = new Set<CatenaryRegime>();
  const dx = (2 * half) / n;
  let prev: { h: number; v: number; ha: number; k11: number; k21: number } | null = null;
  for (let i = 0; i <= n; i++) {
    solveCatenary(r, x0 - half + i * dx, zf, L, w, ea, cb);
    expect(r.converged).toBe(true);
    seen.add(r.regime);
    const cur = { h: r.hf, v: r.vf, ha: r.ha, k11: r.stiffness[0], k21: r.stiffness[2] };
    if (prev) {
      const slack = 1e-9 * r.tension;
      expect(Math.abs(cur.h - prev.h)).toBeLessThanOrEqual(1.02 * Math.max(prev.k11, cur.k11) * dx + slack);
      expect(Math.abs(cur.v - prev.v)).toBeLessThanOrEqual(1.02 * Math.max(Math.abs(prev.k21), Math.abs(cur.k21)) * dx + slack);
      // dHA/dXF = K11 + CB K21 on the seabed (HA = HF - CB (W L - VF)), K11 when suspended.
      const kha = Math.max(prev.k11 + cb * Math.abs(prev.k21), cur.k11 + cb * Math.abs(cur.k21));
      expect(Math.abs(cur.ha - prev.ha)).toBeLessThanOrEqual(1.02 * kha * dx + slack);
      expect(cur.h).toBeGreaterThanOrEqual(prev.h); // hardening: H never drops as the span grows
    }
    prev = cur;
  }
  return seen;
}

describe('catenary: continuity across regime boundaries', () => {
  const { ZF: zf, L, W: w, EA: ea } = chain40;

  it('L-shape -> seabed contact', () => {
    const x0 = L - hangingLength(zf, w, ea);
    const seen = sweepContinuity(x0, 0.2, 400, zf, L, w, ea);
    expect(seen.has('hanging_slack') && seen.has('seabed_contact')).toBe(true);
  });

  it('seabed contact -> suspended (touchdown at the anchor)', () => {
    const x0 = touchdownSpan(zf, L, w, ea);
    const seen = sweepContinuity(x0, 0.1, 400, zf, L, w, ea);
    expect(seen.has('seabed_contact') && seen.has('suspended')).toBe(true);
  });

  it('suspended -> taut (chord = L)', () => {
    const x0 = Math.sqrt(L * L - zf * zf);
    const seen = sweepContinuity(x0, 0.05, 400, zf, L, w, ea);
    expect(seen.has('suspended') && seen.has('taut')).toBe(true);
  });

  it('seabed friction: anchor slack (HA = 0) -> anchor tensioned (HA > 0)', () => {
    const cb = 1;
    // HA = 0 exactly when HF = CB W LB; find it along the span by bisection.
    const r = createCatenaryResult();
    let lo = L - hangingLength(zf, w, ea) + 0.1, hi = touchdownSpan(zf, L, w, ea);
    for (let k = 0; k < 60; k++) {
      const mid = 0.5 * (lo + hi);
      solveCatenary(r, mid, zf, L, w, ea, cb, false);
      if (r.regime === 'seabed_contact_anchor_slack') lo = mid; else hi = mid;
    }
    const seen = sweepContinuity(0.5 * (lo + hi), 0.5, 400, zf, L, w, ea, cb);
    expect(seen.has('seabed_contact_anchor_slack') && seen.has('seabed_contact')).toBe(true);
  });

  it('heave sweep (ZF) across touchdown: no jumps in HF, VF', () => {
    const xf = touchdownSpan(zf, L, w, ea);
    const r = createCatenaryResult();
    const dz = 0.002;
    let prev: [number, number, number, number] | null = null;
    const seen = new Set<string>();
    for (let i = 0; i <= 400; i++) {
      solveCatenary(r, xf, zf - 0.4 + i * dz, L, w, ea);
      seen.add(r.regime);
      const cur: [number, number, number, number] = [r.hf, r.vf, r.stiffness[1], r.stiffness[3]];
      if (prev) {
        expect(Math.abs(cur[0] - prev[0])).toBeLessThanOrEqual(1.02 * Math.max(Math.abs(prev[2]), Math.abs(cur[2])) * dz + 1e-6);
        expect(Math.abs(cur[1] - prev[1])).toBeLessThanOrEqual(1.02 * Math.max(prev[3], cur[3]) * dz + 1e-6);
      }
      prev = cur;
    }
    expect(seen.size).toBeGreaterThanOrEqual(2);
  });
});

describe('catenary: stiffness, warm start, robustness', () => {
  it('analytic stiffness matches central finite differences in every regime', () => {
    const geos: [number, number, number, number, number, number][] = [];
    for (const c of ref.cases) geos.push([c.inputs.XF, c.inputs.ZF, c.inputs.L, c.inputs.W, c.inputs.EA, c.inputs.CB]);
    const { ZF: zf, L, W: w, EA: ea } = chain40;
    geos.push([185, zf, L, w, ea, 1.0]); // friction, anchor slack
    geos.push([192, zf, L, w, ea, 0.3]);
    geos.push([198.5, zf, L, w, ea, 0.5]); // suspended, friction irrelevant
    const a = createCatenaryResult(), b = createCatenaryResult();
    for (const [xf, z, len, ww, e, cb] of geos) {
      const r = solveCold(xf, z, len, ww, e, cb);
      if (r.regime === 'hanging_slack') continue; // K = [[0,0],[0,dV/dz]]: checked by the MoorPy cases
      // Small steps: A4 has its touchdown 3 mm from the anchor; rigid near-taut lines curve sharply.
      const h = (e >= 1e12 ? 1e-8 : 1e-6) * len;
      solveCatenary(a, xf + h, z, len, ww, e, cb, false);
      solveCatenary(b, xf - h, z, len, ww, e, cb, false);
      const scale = Math.max(...Array.from(r.stiffness, Math.abs));
      expectRel(r.stiffness[0], (a.hf - b.hf) / (2 * h), 1e-4, 1e-6 * scale, 'dH/dx');
      expectRel(r.stiffness[2], (a.vf - b.vf) / (2 * h), 1e-4, 1e-6 * scale, 'dV/dx');
      solveCatenary(a, xf, z + h, len, ww, e, cb, false);
      solveCatenary(b, xf, z - h, len, ww, e, cb, false);
      expectRel(r.stiffness[1], (a.hf - b.hf) / (2 * h), 1e-4, 1e-6 * scale, 'dH/dz');
      expectRel(r.stiffness[3], (a.vf - b.vf) / (2 * h), 1e-4, 1e-6 * scale, 'dV/dz');
    }
  });

  it('warm starts converge in few iterations along a surge sweep and agree with cold solves', () => {
    const { ZF: zf, L, W: w, EA: ea } = chain40;
    const warm = createCatenaryResult();
    let maxIt = 0, total = 0, n = 0;
    for (let xf = 175; xf <= 199.5; xf += 0.05) {
      solveCatenary(warm, xf, zf, L, w, ea);
      if (n > 0) { maxIt = Math.max(maxIt, warm.iterations); total += warm.iterations; }
      n++;
      const cold = solveCold(xf, zf, L, w, ea);
      expectRel(warm.hf, cold.hf, 1e-10, 1e-9, 'warm HF');
      expectRel(warm.vf, cold.vf, 1e-10, 1e-9, 'warm VF');
    }
    expect(maxIt).toBeLessThanOrEqual(5);
    expect(total / (n - 1)).toBeLessThanOrEqual(3.5);
    // Re-solving at the same span from its own answer takes at most one step.
    solveCatenary(warm, 190, zf, L, w, ea);
    solveCatenary(warm, 190, zf, L, w, ea);
    expect(warm.iterations).toBeLessThanOrEqual(1);
  });

  it('the stiffness predictor: a small move from a warm answer takes one Newton step, in every regime, and agrees with cold solves', () => {
    const { W: w, EA: ea } = chain40;
    // Seabed contact (and with friction, anchor slack), suspended and taut lines.
    const cases: { xf: number; zf: number; L: number; cb: number; regime: CatenaryRegime }[] = [
      { xf: 190, zf: 28, L: 200, cb: 0, regime: 'seabed_contact' },
      { xf: 190, zf: 28, L: 200, cb: 0.5, regime: 'seabed_contact_anchor_slack' },
      { xf: 39.5, zf: 30, L: 50, cb: 0, regime: 'suspended' },
      { xf: 40, zf: 30, L: 49.9, cb: 0, regime: 'taut' },
    ];
    for (const c of cases) {
      const warm = createCatenaryResult();
      solveCatenary(warm, c.xf, c.zf, c.L, w, ea, c.cb);
      expect(warm.regime).toBe(c.regime);
      // Steps that change HF by 1e-4 of itself (mm on these lines: what a stage of a step does).
      const dx = (1e-4 * warm.hf) / warm.stiffness[0];
      let total = 0;
      for (let k = 1; k <= 20; k++) {
        const xf = c.xf + dx * k, zf = c.zf + 0.2 * dx * k;
        solveCatenary(warm, xf, zf, c.L, w, ea, c.cb);
        total += warm.iterations;
        const cold = solveCold(xf, zf, c.L, w, ea, c.cb);
        expectRel(warm.hf, cold.hf, 1e-10, 1e-9, `${c.regime} warm HF`);
        expectRel(warm.vf, cold.vf, 1e-10, 1e-9, `${c.regime} warm VF`);
      }
      expect(total, c.regime).toBeLessThanOrEqual(20);
    }
  });

  it('vertical lines: hanging slack and taut', () => {
    const { W: w, EA: ea } = chain40;
    const slack = solveCold(0, 28, 40, w, ea);
    expect(slack.regime).toBe('hanging_slack');
    expect(slack.hf).toBe(0);
    expectRel(slack.vf, w * hangingLength(28, w, ea), 1e-12);
    const taut = solveCold(0, 28.1, 28, w, ea);
    expect(taut.regime).toBe('taut');
    expectRel(taut.vf, (ea * 0.1) / 28 + 0.5 * w * 28, 1e-12);
    expect(taut.anchorUplift).toBe(true);
    // Continuous toward a slightly inclined line.
    const near = solveCold(1e-3, 28.1, 28, w, ea);
    expectRel(near.vf, taut.vf, 1e-6);
    expectRel(near.hf, taut.stiffness[0] * 1e-3, 1e-3);
    // Nearly vertical, a few mm past the L-shape, HF and VA of a few newtons: ill-conditioned for
    // Newton; the bracketed fallback must still close the geometry.
    const p = new Float64Array(3);
    for (const xf of [0.001, 0.002, 0.004]) {
      const r = solveCold(xf, 5.146510297275682, 5.146415084600449, 1678.6831867173314, 90930221.39237024);
      expect(r.converged).toBe(true);
      catenaryPointAt(r, r.length, p);
      expectRel(p[0], xf, 0, 1e-9, 'X');
      expectRel(p[1], r.zf, 0, 1e-9, 'Z');
    }
  });

  it('never NaN on random geometry; every converged answer closes on (XF, ZF)', () => {
    const rand = prng(12345);
    const r = createCatenaryResult();
    const p = new Float64Array(3);
    const prof = new Float64Array(2 * 16);
    let failures = 0, valid = 0, nonFinite = 0, badRejects = 0, badSigns = 0, closureError = 0;
    for (let n = 0; n < 3000; n++) {
      const L = 10 + 490 * rand();
      const zf = (rand() < 0.05 ? -0.2 : 1) * (0.02 + 0.9 * rand()) * L;
      const xf = rand() < 0.03 ? 0 : 1.3 * L * rand();
      const w = rand() < 0.02 ? 0 : 10 + 3000 * rand();
      const ea = rand() < 0.15 ? 1e12 : w * (1e4 + 1e6 * rand());
      const cb = rand() < 0.5 ? 0 : 1.5 * rand();
      solveCatenary(r, xf, zf, L, w, ea, cb, rand() < 0.5);
      fillCatenaryProfile(r, prof, 16);
      const values = [r.hf, r.vf, r.ha, r.va, r.tension, r.anchorTension, r.seabedLength, ...r.stiffness, ...prof];
      if (!values.every(Number.isFinite)) nonFinite++;
      const isValid = validateCatenaryInputs(xf, zf, L, w, ea, cb).length === 0;
      if (!isValid) { if (r.converged || r.reason === '') badRejects++; continue; }
      valid++;
      if (!r.converged) { failures++; continue; }
      if (!(r.hf >= 0 && r.vf > 0)) badSigns++;
      catenaryPointAt(r, L, p);
      closureError = Math.max(closureError, Math.abs(p[0] - xf) / L, Math.abs(p[1] - zf) / L);
    }
    expect(nonFinite).toBe(0);
    expect(badRejects).toBe(0);
    expect(badSigns).toBe(0);
    expect(closureError).toBeLessThan(1e-7);
    expect(valid).toBeGreaterThan(2500);
    expect(failures).toBe(0);
  });

  it('a failed solve keeps the last good answer and says why', () => {
    const { ZF: zf, L, W: w, EA: ea } = chain40;
    const r = createCatenaryResult();
    solveCatenary(r, 190, zf, L, w, ea);
    const hf = r.hf, vf = r.vf;
    solveCatenary(r, 190, -5, L, w, ea);
    expect(r.converged).toBe(false);
    expect(r.reason).toMatch(/above the anchor/);
    expect(r.hf).toBe(hf);
    expect(r.vf).toBe(vf);
    solveCatenary(r, Number.NaN, zf, L, w, ea);
    expect(r.converged).toBe(false);
    expect(r.hf).toBe(hf);
    const fresh = solveCatenary(createCatenaryResult(), 190, zf, L, 0, ea);
    expect(fresh.converged).toBe(false);
    expect(fresh.hf).toBe(0);
    expect(fresh.regime).toBe('invalid');
  });

  it('input validation names the fields', () => {
    const paths = (xs: { path: string }[]): string[] => xs.map((x) => x.path);
    expect(validateCatenaryInputs(100, 20, 150, 300, 1e8)).toEqual([]);
    expect(paths(validateCatenaryInputs(100, 20, -1, 300, 1e8))).toEqual(['length']);
    expect(paths(validateCatenaryInputs(100, 20, 150, 0, 1e8))).toEqual(['w']);
    expect(paths(validateCatenaryInputs(100, 20, 150, 300, 0))).toEqual(['ea']);
    expect(paths(validateCatenaryInputs(100, -3, 150, 300, 1e8))).toEqual(['zf']);
    expect(paths(validateCatenaryInputs(100, 20, 150, 300, 1e8, -0.1))).toEqual(['cb']);
    const reach = validateCatenaryInputs(200, 41, 150, 1706, 8.56e8, 0, 500e3, 'mooring.lines[2].');
    expect(paths(reach)).toEqual(['mooring.lines[2].length']);
    const minLen = Math.hypot(200, 41) / (1 + 500e3 / 8.56e8);
    expect(reach[0].message).toContain(minLen.toFixed(2));
    expect(validateCatenaryInputs(200, 41, 222, 1706, 8.56e8, 0, 500e3)).toEqual([]);
  });
});

describe('line command', () => {
  it('returns a JSON-able summary that matches the solver, and issues for bad input', async () => {
    const { solveLineFromArgs } = await import('../../src/physics/mooring/lineCommand.ts');
    const c = ref.cases[0].inputs;
    const out = solveLineFromArgs({ xf: c.XF, zf: c.ZF, length: c.L, w: c.W, ea: c.EA });
    const again = JSON.parse(JSON.stringify(out));
    expect(again).toEqual(out);
    expectRel(out.fairlead.H_N, ref.cases[0].moorpy.HF, RTOL);
    expect(out.regime).toBe('seabed_contact');
    expect(out.profile.x_m.length).toBe(out.profile.z_m.length);
    expectRel(out.profile.x_m[out.profile.x_m.length - 1], c.XF, 0, 1e-9);
    const bad = solveLineFromArgs({ xf: 10, zf: -1, length: 0, w: 1, ea: 1 });
    expect(bad.converged).toBe(false);
    expect(bad.issues.map((i) => i.path)).toEqual(['zf', 'length']);
  });
});
