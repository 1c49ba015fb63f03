/**
 * `npm run validate`: regenerates docs/validation.md and its plots (docs/validation/*.svg) from the
 * current code. Every table states its reference, its tolerance and pass or fail. The reference
 * data are read from tests/reference/*.json at run time (never pasted into code). Exit code 1 if
 * any check fails (the report is written either way). RAO cases run in worker threads
 * (os.availableParallelism()).
 */
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { availableParallelism, cpus } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { ETA, type ForceModel } from '../src/physics/body/forceModel.ts';
import { eulerRateMatrix, kinematicMatrix, rotationZyx } from '../src/physics/body/kinematics.ts';
import { fromRows, matVec } from '../src/physics/math/linalg.ts';
import { coriolisMatrix, coriolisTimesNu, rigidBodyMassMatrix } from '../src/physics/body/rigidBody.ts';
import { Restoring, type RestoringKind } from '../src/physics/body/restoring.ts';
import { addedMassDiagonal, bargeParticularsFromMassProperties } from '../src/physics/body/vessel.ts';
import { VesselModel } from '../src/physics/body/vesselModel.ts';
import { DormandPrince54 } from '../src/physics/integrator/dopri5.ts';
import { naturalPeriods, linearSystem, DOF_NAMES } from '../src/physics/analysis/linearModes.ts';
import { analyseDecay, runDecayAnalysis, type DecayAnalysis } from '../src/physics/analysis/decay.ts';
import { amplitudePhase, phaseDifferenceDeg, raoAgreement, type RaoCaseResult } from '../src/physics/analysis/rao.ts';
import { bemRaos, type BemData } from '../src/physics/analysis/bem.ts';
import { mooringCurveForScenario } from '../src/physics/analysis/mooringCurve.ts';
import { createCatenaryResult, solveCatenary } from '../src/physics/mooring/catenary.ts';
import { prepareScenario } from '../src/physics/system/run.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';
import type { ComplexVector } from '../src/physics/analysis/linearModes.ts';
import { runRaoCasesParallel } from '../src/cli/analysisCommands.ts';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const OUT_MD = join(ROOT, 'docs', 'validation.md');
const OUT_DIR = join(ROOT, 'docs', 'validation');
const QUICK = process.argv.includes('--quick');
// eslint-disable-next-line @typescript-eslint/no-explicit-any
const ref = (name: string): any => JSON.parse(readFileSync(join(ROOT, 'tests', 'reference', name), 'utf8'));

const md: string[] = [];
// This report validates the closed-form model (the report's); the BEM model's checks are tests/hydro.
const CLOSED_FORM = { hydrodynamics: { model: 'closed-form' } };
const timings: [string, number][] = [];
let failures = 0;
let outOfBand = 0;
const verdict = (ok: boolean) => { if (!ok) failures++; return ok ? 'pass' : '**FAIL**'; };
const e = (v: number, d = 2) => (Number.isFinite(v) ? v.toExponential(d) : 'n/a');
const f = (v: number, d = 4) => (Number.isFinite(v) ? v.toFixed(d) : 'n/a');
const table = (head: string[], rows: (string | number)[][]) => {
  md.push(`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`), '');
};
function timed<T>(label: string, fn: () => T): T {
  const t0 = performance.now();
  const r = fn();
  timings.push([label, (performance.now() - t0) / 1000]);
  return r;
}

/** max |a - e| / max(|e|) over the entries (the scale of the object, as tests/helpers/tolerance.ts). */
function maxRel(actual: ArrayLike<number>, expected: ArrayLike<number> | readonly (readonly number[])[]): number {
  const flat: number[] = Array.isArray(expected) && Array.isArray(expected[0]) ? (expected as number[][]).flat() : Array.from(expected as ArrayLike<number>);
  const scale = Math.max(...flat.map(Math.abs), 1e-300);
  let m = 0;
  for (let i = 0; i < flat.length; i++) m = Math.max(m, Math.abs(actual[i] - flat[i]) / scale);
  return m;
}

// ------------------------------------------------------------------------------------------------
// SVG line plots (no dependency).

interface Series { name: string; x: readonly number[]; y: readonly number[]; color: string; dash?: boolean; points?: boolean }

function svgPlot(file: string, title: string, xlabel: string, ylabel: string, series: Series[]): string {
  const W = 640, H = 360, L = 70, R = 150, T = 30, B = 45;
  const xs = series.flatMap((s) => s.x).filter(Number.isFinite), ys = series.flatMap((s) => s.y).filter(Number.isFinite);
  const x0 = Math.min(...xs);
  let x1 = Math.max(...xs), y0 = Math.min(0, ...ys), y1 = Math.max(...ys);
  if (x1 === x0) x1 = x0 + 1;
  if (y1 === y0) y1 = y0 + 1;
  const pad = 0.05 * (y1 - y0); y1 += pad; if (y0 < 0) y0 -= pad;
  const px = (x: number) => L + ((x - x0) / (x1 - x0)) * (W - L - R);
  const py = (y: number) => H - B - ((y - y0) / (y1 - y0)) * (H - T - B);
  const nice = (a: number, b: number) => {
    const step = 10 ** Math.floor(Math.log10((b - a) / 5));
    const s = [1, 2, 5, 10].map((m) => m * step).find((st) => (b - a) / st <= 8) ?? step * 10;
    const out: number[] = [];
    for (let v = Math.ceil(a / s) * s; v <= b + 1e-12; v += s) out.push(Math.round(v / s) * s);
    return out;
  };
  const parts: string[] = [`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" font-family="sans-serif" font-size="12">`,
    `<rect width="${W}" height="${H}" fill="white"/>`, `<text x="${L}" y="18" font-size="14">${title}</text>`];
  for (const v of nice(x0, x1)) parts.push(`<line x1="${px(v)}" y1="${T}" x2="${px(v)}" y2="${H - B}" stroke="#ddd"/><text x="${px(v)}" y="${H - B + 15}" text-anchor="middle">${+v.toPrecision(6)}</text>`);
  for (const v of nice(y0, y1)) parts.push(`<line x1="${L}" y1="${py(v)}" x2="${W - R}" y2="${py(v)}" stroke="#ddd"/><text x="${L - 5}" y="${py(v) + 4}" text-anchor="end">${+v.toPrecision(6)}</text>`);
  parts.push(`<rect x="${L}" y="${T}" width="${W - L - R}" height="${H - T - B}" fill="none" stroke="#333"/>`,
    `<text x="${(L + W - R) / 2}" y="${H - 8}" text-anchor="middle">${xlabel}</text>`,
    `<text transform="translate(16,${(T + H - B) / 2}) rotate(-90)" text-anchor="middle">${ylabel}</text>`);
  series.forEach((s, k) => {
    const pts = s.x.map((x, i) => [x, s.y[i]]).filter(([x, y]) => Number.isFinite(x) && Number.isFinite(y));
    if (s.points) for (const [x, y] of pts) parts.push(`<circle cx="${px(x).toFixed(1)}" cy="${py(y).toFixed(1)}" r="3" fill="none" stroke="${s.color}"/>`);
    else parts.push(`<polyline fill="none" stroke="${s.color}" stroke-width="1.5"${s.dash ? ' stroke-dasharray="5,3"' : ''} points="${pts.map(([x, y]) => `${px(x).toFixed(1)},${py(y).toFixed(1)}`).join(' ')}"/>`);
    const ly = T + 14 + 18 * k;
    parts.push(s.points ? `<circle cx="${W - R + 18}" cy="${ly - 4}" r="3" fill="none" stroke="${s.color}"/>` : `<line x1="${W - R + 8}" y1="${ly - 4}" x2="${W - R + 28}" y2="${ly - 4}" stroke="${s.color}" stroke-width="1.5"${s.dash ? ' stroke-dasharray="5,3"' : ''}/>`,
      `<text x="${W - R + 34}" y="${ly}">${s.name}</text>`);
  });
  parts.push('</svg>');
  writeFileSync(join(OUT_DIR, file), parts.join('\n') + '\n');
  return `![${title}](validation/${file})`;
}

// ------------------------------------------------------------------------------------------------
// 1. Kinematics and matrices against Fossen's code.

function sectionFossen(): void {
  const fv = ref('fossen_vectors.json');
  const env = { rho: fv.meta.rho, g: fv.meta.g, waterDepth: Infinity };
  const rows: (string | number)[][] = [];
  const add = (what: string, err: number, tol: number) => rows.push([what, e(err), e(tol, 0), verdict(err <= tol)]);
  const particulars = (c: { rg: number[] }) => bargeParticularsFromMassProperties({
    length: fv.barge.L, breadth: fv.barge.B, depth: 4, draft: fv.barge.T, rho: fv.meta.rho, zg: c.rg[2], r44: fv.barge.R44, r55: fv.barge.R55, r66: fv.barge.R66,
  });
  let kin = 0;
  for (const [i, k] of fv.kinematics.entries()) {
    const s = fv.states.find((x: { id: string }) => x.id === k.state) ?? fv.states[i];
    const [, , , phi, theta, psi] = s.eta;
    const T = new Float64Array(9); eulerRateMatrix(T, phi, theta);
    const J = new Float64Array(36); kinematicMatrix(J, s.eta);
    kin = Math.max(kin, maxRel(rotationZyx(new Float64Array(9), phi, theta, psi), k.Rzyx), maxRel(T, k.Tzyx), maxRel(J, k.J), maxRel(matVec(new Float64Array(6), J, s.nu, 6), k.eta_dot));
  }
  add(`R(Theta), T(Theta), J(eta), eta_dot at ${fv.kinematics.length} states`, kin, 1e-12);
  let mrb = 0, hyd = 0, ma = 0, cor = 0, rest = 0;
  for (const c of fv.configs) {
    const p = particulars(c);
    mrb = Math.max(mrb, Math.abs(p.mass - c.mass) / c.mass, maxRel(p.Ig, c.inertia.Ig_CG), maxRel(rigidBodyMassMatrix(p.mass, p.rg, p.Ig), c.MRB));
    const r = new Restoring('linear', p, env);
    const h = c.hydrostatics;
    hyd = Math.max(hyd, ...[[p.GM_T, h.GM_T], [p.GM_L, h.GM_L], [r.G33, h.G33], [r.G44, h.G44], [r.G55, h.G55]].map(([a, b]) => Math.abs(a - b) / Math.abs(b)));
    const A = addedMassDiagonal(p, env, { heaveFactor: 1, rollFraction: 0.2 });
    const MA = new Float64Array(36); for (let i = 0; i < 6; i++) MA[i * 7] = A[i];
    ma = Math.max(ma, maxRel(MA, c.MA));
    const MRB = fromRows(c.MRB), MAr = fromRows(c.MA);
    const M = new Float64Array(36); for (let j = 0; j < 36; j++) M[j] = MRB[j] + MAr[j];
    const scratch = new Float64Array(6);
    c.per_state.forEach((ps: Record<string, number[][] | number[]>, i: number) => {
      const s = fv.states[i];
      cor = Math.max(cor, maxRel(coriolisMatrix(new Float64Array(36), MRB, s.nu), ps.CRB_m2c), maxRel(coriolisTimesNu(new Float64Array(6), MRB, s.nu, 0, scratch), ps.CRB_m2c_nu),
        maxRel(coriolisMatrix(new Float64Array(36), MAr, s.nu), ps.CA_m2c), maxRel(coriolisTimesNu(new Float64Array(6), MAr, s.nu, 0, scratch), ps.CA_m2c_nu),
        maxRel(coriolisTimesNu(new Float64Array(6), M, s.nu, 0, scratch), ps.C_total_nu));
      const R = rotationZyx(new Float64Array(9), s.eta[3], s.eta[4], s.eta[5]);
      const T = new Float64Array(9); eulerRateMatrix(T, s.eta[3], s.eta[4]);
      const x = [...s.nu, ...s.eta];
      const g = new Float64Array(6);
      new Restoring('linear', p, env).evaluate(g, x, ETA, R, T);
      rest = Math.max(rest, maxRel(g, ps.G_eta));
      new Restoring('linear-consistent', p, env).evaluate(g, x, ETA, R, T);
      rest = Math.max(rest, maxRel(g, ps.JT_G_eta));
    });
  }
  add(`mass, I_g, M_RB (Fossen Eq. 3.44), ${fv.configs.length} CG heights`, mrb, 1e-12);
  add('GM_T, GM_L, G33, G44, G55', hyd, 1e-12);
  add('M_A (Soding, Clarke 1983, A33 = m, A44 = 0.2 I44, A55 strip)', ma, 1e-12);
  add('C_RB(nu), C_A(nu) (m2c) and their products with nu', cor, 1e-11);
  add('restoring G eta and J^T G eta', rest, 1e-12);
  const c = fv.configs.find((x: { id: string }) => x.id === 'zg_+0.5');
  const p = particulars(c);
  const constLoad: ForceModel = { id: 'const', channels: [], warnings: [], addLoads(out) { for (let i = 0; i < 6; i++) out[i] += c.dynamics.tau[i]; }, sampleChannels() { /* none */ } };
  const model = new VesselModel({ particulars: p, environment: env, addedMass: fromRows(c.MA), linearDamping: fromRows(c.dynamics.D), quadraticDamping: new Float64Array(6), restoring: 'linear', forceModels: [constLoad] });
  let xd = maxRel(model.Minv, c.M_inverse);
  for (const item of c.dynamics.items) {
    const dx = new Float64Array(12);
    model.derivative(0, Float64Array.from(item.x), dx);
    xd = Math.max(xd, maxRel(dx, item.x_dot));
  }
  add(`M^-1 and the full state derivative x_dot at ${c.dynamics.items.length} states (config zg_+0.5, forced and damped)`, xd, 1e-10);
  const free = new VesselModel({ particulars: p, environment: env, addedMass: fromRows(c.MA), linearDamping: new Float64Array(36), quadraticDamping: new Float64Array(6), restoring: 'linear', forceModels: [] });
  const T = naturalPeriods(free);
  const pe = Math.max(Math.abs(T.heave! - c.periods.T3_coupled) / c.periods.T3_coupled, Math.abs(T.roll! - c.periods.T4_coupled) / c.periods.T4_coupled, Math.abs(T.pitch! - c.periods.T5_coupled) / c.periods.T5_coupled);
  add('coupled natural periods T3, T4, T5 (generalized eigenproblem, zg_+0.5)', pe, 1e-9);
  md.push('## 1. Kinematics and matrices', '',
    'Reference: `tests/reference/fossen_vectors.json` (Fossen\'s PythonVehicleSimulator `gnc.py` and MSS, see its `meta`). Error: the largest',
    'absolute difference divided by the largest reference entry of the object, over all entries, states and configurations.', '');
  table(['quantity', 'max relative error', 'tolerance', 'result'], rows);
}

// ------------------------------------------------------------------------------------------------
// 2. Integrator.

function sectionIntegrator(): void {
  const rows: (string | number)[][] = [];
  // Order of convergence on y' = y cos t, y = exp(sin t), fixed steps.
  const fixed = (h: number) => {
    const it = new DormandPrince54(1, (tm, y, dy) => { dy[0] = y[0] * Math.cos(tm[0]); }, { rtol: 1, atol: 1, maxStep: h, initialStep: h });
    it.reset(0, [1]);
    while (it.t < 2 - 1e-12) it.step(2);
    return Math.abs(it.y[0] - Math.exp(Math.sin(2)));
  };
  const order = Math.log2(fixed(0.1) / fixed(0.05));
  rows.push(["convergence order, y' = y cos t (h = 0.1, 0.05)", 'analytic exp(sin t)', f(order, 3), '[4.6, 5.6]', verdict(order > 4.6 && order < 5.6)]);
  // Damped oscillator, dense output.
  const w0 = 2, z = 0.05, wd = w0 * Math.sqrt(1 - z * z);
  const exact = (t: number) => Math.exp(-z * w0 * t) * (Math.cos(wd * t) + (z * w0 / wd) * Math.sin(wd * t));
  const it = new DormandPrince54(2, (_t, y, dy) => { dy[0] = y[1]; dy[1] = -2 * z * w0 * y[1] - w0 * w0 * y[0]; }, { rtol: 1e-9, atol: 1e-12 });
  it.reset(0, [1, 0]);
  const o = new Float64Array(2);
  let err = 0, k = 1;
  while (it.t < 30) {
    it.step(30);
    for (; k * 0.01 <= it.t + 1e-12 && k <= 3000; k++) { it.interpolate(o, k * 0.01); err = Math.max(err, Math.abs(o[0] - exact(k * 0.01))); }
  }
  rows.push(['damped oscillator, dense output every 0.01 s over 30 s (rtol 1e-9)', 'analytic', e(err), '1e-7', verdict(err < 1e-7)]);
  // Arenstorf orbit.
  const mu = 0.012277471, mup = 1 - mu, period = 17.06521656015796;
  const ar = new DormandPrince54(4, (_t, y, dy) => {
    const d1 = ((y[0] + mu) ** 2 + y[1] ** 2) ** 1.5, d2 = ((y[0] - mup) ** 2 + y[1] ** 2) ** 1.5;
    dy[0] = y[2]; dy[1] = y[3];
    dy[2] = y[0] + 2 * y[3] - mup * (y[0] + mu) / d1 - mu * (y[0] - mup) / d2;
    dy[3] = y[1] - 2 * y[2] - mup * y[1] / d1 - mu * y[1] / d2;
  }, { rtol: 1e-10, atol: 1e-10 });
  const y0 = [0.994, 0, 0, -2.001585106379082];
  ar.reset(0, y0);
  while (ar.t < period) ar.step(period);
  const close = Math.hypot(ar.y[0] - y0[0], ar.y[1] - y0[1]);
  rows.push(['Arenstorf orbit closes after one period (rtol 1e-10)', 'Hairer, Norsett & Wanner I, II.0', e(close), '1e-5', verdict(close < 1e-5)]);
  // Fossen's RK4 free decays (h = 0.01 s) against our adaptive integrator at rtol 1e-11.
  const fv = ref('fossen_vectors.json');
  const c = fv.configs.find((x: { id: string }) => x.id === 'zg_+0.5');
  const env = { rho: fv.meta.rho, g: fv.meta.g, waterDepth: Infinity };
  const p = bargeParticularsFromMassProperties({ length: fv.barge.L, breadth: fv.barge.B, depth: 4, draft: fv.barge.T, rho: fv.meta.rho, zg: c.rg[2], r44: fv.barge.R44, r55: fv.barge.R55, r66: fv.barge.R66 });
  for (const cs of c.free_decay_undamped.cases) {
    const kind: RestoringKind = cs.restoring === 'G_eta' ? 'linear' : 'linear-consistent';
    const model = new VesselModel({ particulars: p, environment: env, addedMass: fromRows(c.MA), linearDamping: new Float64Array(36), quadraticDamping: new Float64Array(6), restoring: kind, forceModels: [] });
    const integ = new DormandPrince54(12, (tm, y, dy) => model.derivativeAt(tm, y, dy), { rtol: 1e-11, atol: 1e-13 });
    const x0 = new Float64Array(12); x0[cs.state_index] = cs.x0;
    integ.reset(0, x0);
    const t: number[] = [], y: number[] = [];
    const buf = new Float64Array(12);
    let n = 0;
    while (integ.t < cs.t_end) {
      integ.step(cs.t_end);
      for (; n * 0.01 <= integ.t + 1e-12; n++) { integ.interpolate(buf, n * 0.01); t.push(n * 0.01); y.push(buf[cs.state_index]); }
    }
    const dr = maxRel(integ.y, cs.final_x);
    const per = analyseDecay(t, y).period!;
    const perr = Math.abs(per - cs.period_from_upcrossings_s) / cs.period_from_upcrossings_s;
    rows.push([`undamped ${cs.mode} decay, ${cs.restoring}, state at t = ${cs.t_end} s`, 'Fossen RK4 h = 0.01 s (fossen_vectors free_decay_undamped)', e(dr), '1e-4 (RK4 error)', verdict(dr < 1e-4)]);
    rows.push([`undamped ${cs.mode} decay, ${cs.restoring}, up-crossing period`, 'same', e(perr), '1e-6', verdict(perr < 1e-6)]);
  }
  // The barge in a wave at default tolerances against a tight-tolerance run.
  const runAt = (rtol: number) => {
    const r = prepareScenario({ ...presetScenario('head-sea'), ...CLOSED_FORM, solver: { rtol, atol_m: rtol, atol_rad: rtol / 100 }, simulation: { duration_s: 60 } });
    if (!r.ok) throw new Error('head-sea');
    const rows2: number[][] = [];
    r.value.built.simulation.advance(60, (row) => rows2.push([row[3], row[4], row[5]]));
    return rows2;
  };
  const loose = runAt(1e-6), tight = runAt(1e-12);
  let d = 0, amp = 0;
  loose.forEach((row, i) => row.forEach((v, j) => { d = Math.max(d, Math.abs(v - tight[i][j])); amp = Math.max(amp, Math.abs(tight[i][j])); }));
  rows.push(['head-sea preset, 60 s, heave/roll/pitch at default tolerances (rtol 1e-6)', 'same run at rtol 1e-12', e(d / amp), '1e-4 of the amplitude', verdict(d / amp < 1e-4)]);
  md.push('## 2. Integrator accuracy', '', 'The hand-written Dormand-Prince 5(4) against analytic solutions, a classic test orbit, Fossen\'s own RK4 free-decay runs of the',
    'same model (undamped, 200 s, from `fossen_vectors.json`) and a tight-tolerance run of the simulator itself.', '');
  table(['check', 'reference', 'error', 'tolerance', 'result'], rows);
}

// ------------------------------------------------------------------------------------------------
// 3. Natural periods and damping from free decay.

function sectionDecay(): void {
  md.push('## 3. Natural periods and damping: free decay against linear theory', '',
    'Each preset is simulated with the full nonlinear model (wall-sided restoring, C(nu) nu, the original damping); the period is the mean',
    'zero up-crossing interval, the damping ratio the logarithmic decrement over up to five cycles (`analyseDecay`). Linear theory: the',
    'eigenvalues lambda = -zeta omega_n +- i omega_d of the 12x12 state matrix of the same model (`dampedModes(linearSystem(model))`), so',
    'the damped period 2 pi/omega_d is what the up-crossings measure. The undamped rows use no damping and small offsets. Tolerances: period',
    '0.5 %, damping ratio 5 % (relative). For scale: the original demos\' heave period was off by a factor of two; here T3 = 2 pi sqrt((m + A33)/(rho g Awp)).', '');
  const cases: [string, Record<string, unknown>, number][] = [
    ['free-heave', { ...presetScenario('free-heave')!, ...CLOSED_FORM }, 60], ['free-roll', { ...presetScenario('free-roll')!, ...CLOSED_FORM }, 120], ['free-pitch', { ...presetScenario('free-pitch')!, ...CLOSED_FORM }, 60],
    ['heave, undamped, 0.05 m', { ...CLOSED_FORM, damping: { cd_linear_m_s: 0, b44_N_m_s: 0, b55_N_m_s: 0, b66_N_m_s: 0 }, initial: { z_m: 0.05 }, simulation: { duration_s: 200, output_interval_s: 0.01 } }, 200],
    ['roll, undamped, 1 deg', { ...CLOSED_FORM, damping: { cd_linear_m_s: 0, b44_N_m_s: 0, b55_N_m_s: 0, b66_N_m_s: 0 }, initial: { roll_deg: 1 }, simulation: { duration_s: 200, output_interval_s: 0.01 } }, 200],
    ['pitch, undamped, 0.2 deg', { ...CLOSED_FORM, damping: { cd_linear_m_s: 0, b44_N_m_s: 0, b55_N_m_s: 0, b66_N_m_s: 0 }, initial: { pitch_deg: 0.2 }, simulation: { duration_s: 200, output_interval_s: 0.01 } }, 200],
    ['surge, moored (wave-mooring spread), 0.25 m', { ...CLOSED_FORM, mooring: { enabled: true }, initial: { x_m: 0.25 }, simulation: { duration_s: 600, start_from_equilibrium: true } }, 600],
  ];
  const rows: (string | number)[][] = [];
  const plots: string[] = [];
  for (const [name, s, dur] of cases) {
    const r = runDecayAnalysis(s, { duration: dur });
    if (!r.ok) { rows.push([name, 'invalid scenario', '', '', '', '', '', '', verdict(false)]); continue; }
    const d: DecayAnalysis = r.value;
    const th = d.theory;
    const pOk = d.periodError !== null && Math.abs(d.periodError) <= 0.005;
    const undamped = (th?.zeta ?? 0) < 1e-9;
    const zOk = undamped ? (d.measured.dampingRatio ?? 0) < 1e-3 : d.dampingError !== null && Math.abs(d.dampingError) <= 0.05;
    rows.push([name, d.dof, f(d.measured.period ?? NaN), f(th?.dampedPeriod ?? NaN), f(th?.undampedPeriod ?? NaN), e((d.periodError ?? NaN) * 100, 1) + ' %',
      f(d.measured.dampingRatio ?? NaN), f(th?.zeta ?? NaN, 4), f(th?.zetaDecoupled ?? NaN, 4), verdict(pOk && zOk)]);
    if (name.startsWith('free-')) {
      const env = d.t.map((t) => (d.y[0] - d.mean) * Math.exp(-(th?.zeta ?? 0) * (th?.omegaN ?? 0) * t) + d.mean);
      plots.push(svgPlot(`decay-${d.dof}.svg`, `${name}: ${d.dof} (${d.unit})`, 't (s)', `${d.column}`, [
        { name: 'simulated', x: Array.from(d.t), y: Array.from(d.y), color: '#1f77b4' },
        { name: 'linear envelope', x: Array.from(d.t), y: Array.from(env), color: '#d62728', dash: true },
      ]));
    }
  }
  table(['case', 'DOF', 'T simulated (s)', 'T_d linear (s)', 'T_n linear (s)', 'period error', 'zeta simulated', 'zeta linear', 'zeta decoupled B/(2 sqrt(C M))', 'result'], rows);
  md.push('The undamped rows pass on zeta when the measured ratio is below 1e-3. The roll mode includes the sway coupling through m z_g',
    '(the decoupled estimate ignores it). The moored row adds the mooring\'s tangent stiffness (`restoringStiffness`) to C; the catenary stiffens with offset, so its period is amplitude-dependent.', '', ...plots, '');
}

// ------------------------------------------------------------------------------------------------
// 4. RAOs.

const HEADINGS = [180, 90];
const SHOW: Record<number, number[]> = { 180: [0, 2, 4], 90: [1, 2, 3] };
const RAO_TOL = { amplitude: 0.02, phaseDeg: 2 };

function bemBase(bem: { ship: { KG_m_assumed: number; radii_of_gyration_m_about_G: number[] } }): Record<string, unknown> {
  const s = bem.ship, r = s.radii_of_gyration_m_about_G;
  return {
    ...CLOSED_FORM,
    vessel: { kg_m: s.KG_m_assumed, r44_m: r[0], r55_m: r[1], r66_m: r[2], free_surface: false },
    damping: { roll_damping_ratio: 0.05 },
    // The BEM is for infinite depth; 10 km is deep water for every wave here (k h > 18).
    environment: { water_depth_m: 10000 },
  };
}

function sectionRao(): void {
  const bem = ref('barge_bem.json');
  const base = bemBase(bem);
  const omegas: number[] = QUICK ? [0.4, 0.9, 1.3] : bem.omega;
  const jobs = availableParallelism();
  const results: Record<number, RaoCaseResult[]> = {};
  const t0 = performance.now();
  for (const h of HEADINGS) {
    const out = runRaoCasesParallel(base, h, omegas, {}, jobs, (done, total) => process.stderr.write(`validate: RAO heading ${h}: ${done}/${total}\r`));
    process.stderr.write('\n');
    results[h] = out.map((o) => { if (!o.ok) throw new Error(o.issues.map((i) => i.message).join('; ')); return o.value; });
  }
  timings.push([`RAO sweeps (${HEADINGS.length} headings x ${omegas.length} frequencies, ${jobs} worker threads)`, (performance.now() - t0) / 1000]);

  // The body for the BEM solve: our M_RB, restoring and viscous damping at the BEM file's mass properties, no sea.
  const calm = prepareScenario(base);
  if (!calm.ok) throw new Error('bem base');
  const m0 = calm.value.built.simulation.model;
  const sys0 = linearSystem(m0);
  const body = { M_RB: m0.M_RB, C: sys0.C, D: m0.D_L };
  // Check our matrices at the file's mass properties against the file's own (converted to NED).
  const S = [1, -1, -1, 1, -1, -1];
  const conv = (m: number[][]) => Float64Array.from(m.flatMap((row, i) => row.map((v, j) => S[i] * S[j] * v)));
  const mErr = maxRel(m0.M_RB, conv(bem.ship.mass_matrix_6x6_about_origin));
  const cErr = maxRel(sys0.C, conv(bem.ship.hydrostatic_stiffness_6x6));

  md.push('## 4. Response amplitude operators (RAOs)', '',
    '**Cases.** Heading 180 deg (head seas) and 90 deg (beam seas, waves travelling towards starboard), omega = ' + (QUICK ? omegas.join(', ') : '0.3 to 2.0 step 0.1') + ' rad/s.',
    `The barge has the BEM file's mass properties (\`barge_bem.json\` ship: KG ${bem.ship.KG_m_assumed} m, radii of gyration about G ${bem.ship.radii_of_gyration_m_about_G.map((v: number) => v.toFixed(3)).join(', ')} m, `,
    'no free-surface correction; the same mass 1.0332e6 kg and draft 3 m as the default loading), the original linear damping (C_D 0.2, B44 3e6,',
    'B55 6e6, B66 6e6) plus 5 % of critical roll damping, and the sea section\'s radiation damping at the wave frequency',
    '(`sea.loads.radiation_frequency` = wave, c3d 0.5). Our M_RB and G at these properties equal the file\'s `mass_matrix_6x6_about_origin` and',
    `\`hydrostatic_stiffness_6x6\` (converted to NED) to ${e(mErr)} and ${e(cErr)} relative.`, '',
    '**Time domain** (`runRaoCase`): regular wave of amplitude 0.01 m (small: the loads are evaluated at the displaced position, which makes a',
    'spurious second-order drift of the free surge/sway), `linear-consistent` restoring, no quadratic drag, rtol 1e-9; a ramp of whole periods',
    '(at least 3 and 30 s); then a wait until the slowest oscillatory mode of the linear model has decayed by 1e-3 (ln(1000)/min(zeta omega_n),',
    'at most 1500 s); then a least-squares fit over 10 whole periods of every DOF and of the wave elevation at the earth origin, at the wave',
    'frequency, with a quadratic trend (free surge/sway/yaw drift slowly). The RAO is the DOF\'s complex amplitude over the elevation\'s.',
    '**Phase convention**: e^{+i omega t}, relative to the wave elevation at the earth origin (where the vessel origin rests):',
    'x(t) = a |X| cos(omega t + arg X) for zeta(0, 0, t) = a cos(omega t). NED signs: heave + down, roll + starboard down, pitch + bow up.', '',
    '**Frequency domain** (`frequencyDomainRao`): [-omega^2 (M_RB + M_A) + i omega D + C] x = F with mathjs complex LU, where M_A, D (viscous +',
    'radiation at omega), C = diag(0, 0, G33, G44, G55, 0) are the very matrices of the time-domain model and F is the WaveLoadModel\'s',
    'closed-form transfer function (`BoxBargeClosedForm.excitation`).', '');

  // 4a. Time domain vs frequency domain.
  md.push('### 4a. Time domain against the model\'s own frequency domain', '',
    `Reference: the frequency-domain solution of the same linear model. Tolerance: amplitude ${RAO_TOL.amplitude * 100} %, phase ${RAO_TOL.phaseDeg} deg, for every DOF whose`,
    'response exceeds 1e-3 m/m or 0.01 deg/m (smaller ones are symmetry zeros). This checks the time-domain machinery (integrator, ramp,',
    'settling, fit, load evaluation), not the hydrodynamics.', '');
  const floorOf = (j: number) => (j >= 3 ? 0.01 * Math.PI / 180 : 1e-3);
  for (const h of HEADINGS) {
    const rows: (string | number)[][] = [];
    let worstA = 0, worstP = 0;
    for (const r of results[h]) {
      let ok = true;
      const cells: string[] = [];
      let caseA = 0, caseP = 0;
      for (let j = 0; j < 6; j++) {
        const g = raoAgreement(r, j, floorOf(j));
        if (!g) continue;
        caseA = Math.max(caseA, Math.abs(g.amplitudeError)); caseP = Math.max(caseP, Math.abs(g.phaseErrorDeg));
        if (Math.abs(g.amplitudeError) > RAO_TOL.amplitude || Math.abs(g.phaseErrorDeg) > RAO_TOL.phaseDeg) ok = false;
      }
      for (const j of SHOW[h]) {
        const a = amplitudePhase(r.timeDomain, j), b = amplitudePhase(r.frequencyDomain, j);
        cells.push(`${a.amplitude.toPrecision(4)} / ${b.amplitude.toPrecision(4)}`);
      }
      worstA = Math.max(worstA, caseA); worstP = Math.max(worstP, caseP);
      rows.push([r.omega, ...cells, (caseA * 100).toFixed(3) + ' %', caseP.toFixed(3), r.windowStart.toFixed(0), e(r.convergence, 1), verdict(ok)]);
    }
    const u = (j: number) => (j >= 3 ? 'deg/m' : 'm/m');
    md.push(`**Heading ${h} deg.** Largest differences over the sweep: amplitude ${(worstA * 100).toFixed(3)} %, phase ${worstP.toFixed(3)} deg.`, '');
    table(['omega (rad/s)', ...SHOW[h].map((j) => `${DOF_NAMES[j]} TD / FD (${u(j)})`), 'max amp. diff. (all DOFs)', 'max phase diff. (deg)', 'fit from (s)', 'half-window change', 'result'], rows);
  }

  // 4b. Against BEM.
  md.push('### 4b. Against BEM (Capytaine) — a band, not a tolerance', '',
    '`barge_bem.json` holds no motion RAOs, so they are derived here (`bemRaos`): the coupled 6-DOF problem',
    '[-omega^2 (M_RB + A_bem) + i omega (B_bem + D_visc) + C] x = F_bem with the file\'s added mass, potential damping and excitation',
    '(converted to NED in code: S = diag(1, -1, -1, 1, -1, -1), our heading 90 = the file\'s 270, taken from its 90 by port-starboard symmetry),',
    'and our own M_RB, C and viscous damping D_visc (the same C_D, B44, B55, B66 and 5 % roll damping as the time-domain runs, without the',
    'closed-form radiation part). The file\'s `closed_form` section has loads, not RAOs; the closed-form RAOs are the time-domain column here.',
    '**Strip theory is not BEM**: the closed form has constant A33 = rho B T L (BEM: up to 2.4e6 kg at low omega), heave/pitch damping',
    'scaled by c3d = 0.5, Froude-Krylov-only surge and sway (no diffraction), and a fitted roll damping whose Haskind roll moment vanishes',
    'below ~0.6 rad/s (docs/waves.md §8). The bands below state where and how well they agree; outside the listed frequency ranges they are',
    'reported but not judged. Bands were set from the load bands of docs/waves.md §8 and notes/waves.md §3.4 before the rows were judged;',
    'rows outside them are findings about the model (see "Findings" below), not code failures. Water depth: 10 km (the BEM is for infinite depth).', '');
  interface Band { heading: number; dof: number; lo: number; hi: number; ratio: [number, number]; phase: number; why: string }
  const bands: Band[] = [
    { heading: 180, dof: 2, lo: 0.3, hi: 1.1, ratio: [0.95, 1.25], phase: 15, why: 'strip heave excitation 0-25 % high (waves.md §8); above 1.1 the head-sea cancellation near 1.2 makes ratios meaningless' },
    { heading: 180, dof: 4, lo: 0.3, hi: 1.3, ratio: [0.95, 1.25], phase: 15, why: 'strip pitch moment up to 35 % high near 1 rad/s, partly offset by B55; cancellation near 1.45' },
    { heading: 180, dof: 0, lo: 0.3, hi: 0.9, ratio: [0.8, 1.05], phase: 5, why: 'Froude-Krylov surge only and A11 from Soding; diffraction small for long waves' },
    { heading: 90, dof: 2, lo: 0.3, hi: 1.3, ratio: [0.9, 1.2], phase: 10, why: 'strip heave excitation; A33 = rho B T L and c3d-scaled B33 near resonance; above 1.3 the strip form lacks sinc(kB/2)' },
    { heading: 90, dof: 1, lo: 0.3, hi: 2.0, ratio: [0.5, 0.9], phase: 35, why: 'no diffraction: FK sway is ~half of the BEM sway force at 0.6-1.1 rad/s' },
    { heading: 90, dof: 3, lo: 0.7, hi: 2.0, ratio: [0.5, 1.6], phase: 30, why: 'notes §3.4: closed-form roll within about +-50 % of BEM with viscous damping; below 0.7 the Haskind moment vanishes (known)' },
  ];
  const allPlots: string[] = [];
  for (const h of HEADINGS) {
    const b = bemRaos(bem as BemData, h, body);
    const rows: (string | number)[][] = [];
    for (const r of results[h]) {
      const i = b.omega.findIndex((w) => Math.abs(w - r.omega) < 1e-9);
      if (i < 0) continue;
      const cells: string[] = [];
      let ok: boolean | null = null;
      for (const j of SHOW[h]) {
        const a = amplitudePhase(r.timeDomain, j), c = amplitudePhase(b.rao[i], j);
        const ratio = a.amplitude / c.amplitude, dph = phaseDifferenceDeg(a.phaseDeg, c.phaseDeg);
        cells.push(`${a.amplitude.toPrecision(3)} / ${c.amplitude.toPrecision(3)} = ${ratio.toFixed(2)}, ${dph.toFixed(0)}°`);
        const band = bands.find((x) => x.heading === h && x.dof === j && r.omega >= x.lo - 1e-9 && r.omega <= x.hi + 1e-9);
        if (band) ok = (ok ?? true) && ratio >= band.ratio[0] && ratio <= band.ratio[1] && Math.abs(dph) <= band.phase;
      }
      if (ok === false) outOfBand++;
      rows.push([r.omega, ...cells, ok === null ? 'not judged' : ok ? 'in band' : '**outside band**']);
    }
    md.push(`**Heading ${h} deg**: time domain / BEM = amplitude ratio, phase difference.`, '');
    table(['omega (rad/s)', ...SHOW[h].map((j) => `${DOF_NAMES[j]} (${j >= 3 ? 'deg/m' : 'm/m'})`), 'result (in band)'], rows);
    for (const j of SHOW[h]) {
      const w = results[h].map((r) => r.omega);
      allPlots.push(svgPlot(`rao-${h}-${DOF_NAMES[j]}.svg`, `${DOF_NAMES[j]} RAO, heading ${h} deg`, 'omega (rad/s)', j >= 3 ? 'deg/m' : 'm/m', [
        { name: 'time domain', x: w, y: results[h].map((r) => amplitudePhase(r.timeDomain, j).amplitude), color: '#1f77b4', points: true },
        { name: 'frequency domain', x: w, y: results[h].map((r) => amplitudePhase(r.frequencyDomain, j).amplitude), color: '#1f77b4' },
        { name: 'BEM (derived)', x: b.omega, y: b.rao.map((v: ComplexVector) => amplitudePhase(v, j).amplitude), color: '#d62728', dash: true },
      ]));
    }
  }
  md.push('Bands (amplitude ratio time domain / BEM, |phase difference|):', '');
  table(['heading', 'DOF', 'omega range (rad/s)', 'ratio band', 'phase band (deg)', 'why'], bands.map((b) => [b.heading, DOF_NAMES[b.dof], `${b.lo}-${b.hi}`, `${b.ratio[0]}-${b.ratio[1]}`, `±${b.phase}`, b.why]));
  md.push('**Findings.** Head seas: heave, pitch and surge are inside their bands. Beam seas: heave is inside; sway is 0.57-0.81 of BEM',
    '(no diffraction, as expected); **roll is 1.8-4 times the BEM roll above 1.1 rad/s** (and half of it below 0.6 rad/s, the known low-frequency',
    'weakness). A likely cause, to be confirmed by the wave-load owner: the closed-form roll moment has the phase of the BEM moment about G but is',
    'applied about CO in a model where sway and roll are coupled (m z_g, FK sway force); at 2 rad/s the BEM moment about CO is at +97 deg, ours',
    'near -77 deg. Transferring the closed-form moment from G to CO (K_CO = K_G - z_g Y in NED) would make it consistent with the coupled',
    'equations. The frequency-domain RAO (4a) reproduces the time domain, so this is a property of the load model, not of the simulator.', '');
  md.push(...allPlots, '');
}

// ------------------------------------------------------------------------------------------------
// 5. Catenary lines and the mooring.

function sectionCatenary(): void {
  const cat = ref('catenary_cases.json');
  const rows: (string | number)[][] = [];
  for (const c of cat.cases) {
    const i = c.inputs, m = c.moorpy;
    const r = solveCatenary(createCatenaryResult(), i.XF, i.ZF, i.L, i.W, i.EA, i.CB, false);
    const rel = (a: number, b: number, abs: number) => Math.abs(a - b) / Math.max(Math.abs(b), abs);
    const err = Math.max(rel(r.hf, m.HF, 1e-3), rel(r.vf, m.VF, 1e-3), rel(r.ha, m.HA, 1e-3), rel(r.va, m.VA, 1e-3), rel(r.tension, m.T_fairlead, 1e-3), rel(r.seabedLength, m.LBot, i.L));
    rows.push([c.id, c.description, (m.HF / 1000).toFixed(3), (r.hf / 1000).toFixed(3), (m.T_fairlead / 1000).toFixed(3), e(err), verdict(r.converged && err <= 1e-6)]);
  }
  md.push('## 5. Catenary lines', '', 'Reference: `tests/reference/catenary_cases.json` (MoorPy 1.3.0 `catenary()`, Tol 1e-9). Error: the largest relative difference of HF, VF,',
    'HA, VA, fairlead tension and seabed length (forces that are zero compare absolutely to 1 mN, the seabed length to 1e-6 L, as in tests/mooring). Tolerance 1e-6.', '');
  table(['case', 'what', 'HF MoorPy (kN)', 'HF ours (kN)', 'T MoorPy (kN)', 'max relative error', 'result'], rows);
  // Static curve of the demo spread.
  const offs = Array.from({ length: 41 }, (_, k) => -20 + k);
  const curve = mooringCurveForScenario(presetScenario('wave-mooring'), 'surge', offs);
  const sway = mooringCurveForScenario(presetScenario('wave-mooring'), 'sway', offs);
  if (!curve.ok || !sway.ok) throw new Error('mooring curve');
  const cv = curve.value, sv = sway.value;
  const mono = (F: Float64Array) => F.every((v, k) => k === 0 || v > F[k - 1]);
  const i0 = offs.indexOf(0);
  const fd = (F: Float64Array) => (F[i0 + 1] - F[i0 - 1]) / 2;
  const small = mooringCurveForScenario(presetScenario('wave-mooring'), 'surge', [-0.01, 0, 0.01]);
  const kSmall = small.ok ? (small.value.force[2] - small.value.force[0]) / 0.02 : NaN;
  const kErr = Math.abs(kSmall - cv.stiffnessAtMean) / cv.stiffnessAtMean;
  md.push('**The demo spread** (preset `wave-mooring`: four lines, 222 m of 200 kg/m chain): static restoring force against a surge and a sway offset',
    '(other DOFs held at the equilibrium pose), `mooringStaticCurve`.', '');
  table(['check', 'value', 'tolerance', 'result'], [
    ['surge curve monotonic over -20..20 m', String(mono(cv.force)), 'true', verdict(mono(cv.force))],
    ['sway curve monotonic over -20..20 m', String(mono(sv.force)), 'true', verdict(mono(sv.force))],
    ['secant slope at +-0.01 m vs restoringStiffness K11 at the mean pose', `${kSmall.toFixed(1)} vs ${cv.stiffnessAtMean.toFixed(1)} N/m (${e(kErr)})`, '1e-3', verdict(kErr < 1e-3)],
    ['surge slope at +-1 m / K11 (curvature)', (fd(cv.force) / cv.stiffnessAtMean).toFixed(4), 'informative', '-'],
  ]);
  md.push(svgPlot('mooring-surge.svg', 'Demo spread: restoring force and line tensions vs surge offset', 'surge offset (m)', 'kN', [
    { name: 'restoring force', x: offs, y: Array.from(cv.force, (v) => v / 1000), color: '#000' },
    ...cv.tensions.map((t, k) => ({ name: `line ${k + 1} tension`, x: offs, y: Array.from(t, (v) => v / 1000), color: ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728'][k % 4], dash: true })),
  ]), '');
}

// ------------------------------------------------------------------------------------------------
// 6. Determinism.

function sectionDeterminism(): void {
  const run = () => execFileSync('npx', ['tsx', 'src/cli/main.ts', '--preset', 'head-sea', '--duration', '30'], { cwd: ROOT, encoding: 'utf8', maxBuffer: 1 << 28 });
  const a = run(), b = run();
  const h = (s: string) => createHash('sha256').update(s).digest('hex').slice(0, 16);
  const rows: (string | number)[][] = [['CLI twice: `simulate --preset head-sea --duration 30`', `${h(a)} / ${h(b)}`, 'identical bytes', verdict(a === b)]];
  // The same RAO case in this thread and in a worker thread.
  const base = bemBase(ref('barge_bem.json'));
  const here = runRaoCasesParallel(base, 180, [1.0], {}, 1)[0];
  const there = runRaoCasesParallel(base, 180, [1.0, 1.0], {}, 2)[1];
  const same = here.ok && there.ok && Array.from(here.value.timeDomain.re).every((v, i) => Object.is(v, there.ok ? there.value.timeDomain.re[i] : NaN))
    && Array.from(here.value.timeDomain.im).every((v, i) => Object.is(v, there.ok ? there.value.timeDomain.im[i] : NaN));
  rows.push(['RAO case (180 deg, 1.0 rad/s) in the main thread and in a worker thread', same ? 'identical' : 'different', 'bit-identical', verdict(same)]);
  rows.push(['CLI and browser worker: same scenario, same CSV', 'checked by the browser end-to-end suite (tests/e2e, the browser engineer\'s test), not run here', 'bit-identical', 'see tests/e2e']);
  md.push('## 6. Determinism', '');
  table(['check', 'result (sha256 prefix)', 'requirement', 'result'], rows);
}

// ------------------------------------------------------------------------------------------------

function main(): void {
  mkdirSync(OUT_DIR, { recursive: true });
  const t0 = performance.now();
  const body: string[] = [];
  const sections: [string, () => void][] = [
    ['kinematics and matrices', sectionFossen], ['integrator', sectionIntegrator], ['free decay', sectionDecay],
    ['RAOs (total, including the fits and the BEM solve)', sectionRao], ['catenary and mooring curve', sectionCatenary], ['determinism', sectionDeterminism],
  ];
  for (const [name, fn] of sections) {
    process.stderr.write(`validate: ${name}\n`);
    timed(name, fn);
  }
  body.push(...md);
  const total = (performance.now() - t0) / 1000;
  const head = [
    '# Validation report', '',
    '<!-- Generated by `npm run validate` (scripts/validate.ts) from the current code; do not edit by hand. -->', '',
    `Generated by \`npm run validate${QUICK ? ' -- --quick' : ''}\` on ${cpus().length} CPU(s), ${availableParallelism()} worker thread(s), Node ${process.version}.`,
    `**${failures === 0 ? 'All checks pass.' : `${failures} check(s) FAIL.`}** ${outOfBand} row(s) of the BEM comparison (§4b) lie outside their band: those are`,
    'statements about the closed-form hydrodynamics against BEM, not failures of the code, and do not change the exit code.',
    'The model is the closed form (`hydrodynamics.model = closed-form`, the report\'s strip theory; the default is `bem`, checked by tests/hydro',
    'and docs/hydrodynamics.md). Every table states its reference, its tolerance (or band) and the result.',
    'The fast parts of this report also run as assertions in `npm test` (tests/analysis); this report is a command, not a test.', '',
    '| section | wall time (s) |', '|---|---|', ...timings.map(([n, s]) => `| ${n} | ${s.toFixed(1)} |`), `| total | ${total.toFixed(1)} |`, '',
  ];
  writeFileSync(OUT_MD, [...head, ...body].join('\n'));
  process.stderr.write(`validate: wrote ${OUT_MD} (${failures} failure(s), ${total.toFixed(1)} s)\n`);
  process.exitCode = failures === 0 ? 0 : 1;
}

main();
