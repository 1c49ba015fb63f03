/**
 * WAMIT numeric output (.1 radiation, .3 excitation, .hst hydrostatics), nondimensionalised as
 * WAMIT writes them, with length scale L (ULEN), density rho and gravity g that the files do not
 * carry (options, stated in a warning):
 *   .1   PER I J Abar Bbar   A = Abar rho L^k, B = Bbar rho omega L^k   (k = 3, 4 mixed, 5)
 *        PER = -1: omega = 0 (not used); PER = 0: omega = infinity (Abar only)
 *   .3   PER BETA I |X| phase Re Im   X = (Re + i Im) rho g L^m  (m = 2 forces, 3 moments)
 *   .hst I J Cbar   C = Cbar rho g L^k   (k = 2 for 3-3, 3 for 3-4/3-5, 4 for rotations)
 *   .8/.9 PER BETA1 BETA2 I Mod Pha Re Im   mean drift F = Fbar rho g A^2 L^k (k = 1 forces, 2
 *        moments): readWamitDrift (a table used as it is, issue 25)
 * WAMIT's axes are Capytaine's (x forward, y port, z up; BETA from +x towards +y) and its time
 * convention e^{+i omega t}: the excitation is conjugated here into Capytaine's e^{-i omega t}, so
 * that convention.ts stays the one place where data enter Seakeep's conventions.
 * Rows with I or J > 6 (generalised modes) are ignored with a warning. I J in .1 are read as
 * (force mode, motion mode), WAMIT's and BEMIO's meaning; Capytaine 3.0.0's exporter writes
 * (radiating, influenced), the transpose, which shows only in the (numerically) asymmetric part.
 */
import type { ModelWarning } from '../../body/forceModel.ts';
import type { CapytaineConventionData } from '../convention.ts';
import { HydroReadError, MIN_FREQUENCIES } from './errors.ts';
import { asciiText } from './sniff.ts';
import { MAX_HYDRO_FREQUENCIES, MAX_HYDRO_HEADINGS } from '../../scenario/limits.ts';

export interface WamitOptions {
  /** Length scale ULEN used by the run (m); default 1. */
  readonly lengthScale_m?: number;
  readonly rho?: number;
  readonly g?: number;
  /** Water depth of the run (m); default Infinity. */
  readonly waterDepth_m?: number;
}

export interface WamitFiles {
  readonly radiation: { readonly name: string; readonly bytes: Uint8Array };
  readonly excitation: { readonly name: string; readonly bytes: Uint8Array } | null;
  readonly hydrostatics: { readonly name: string; readonly bytes: Uint8Array } | null;
}

const isTranslation = (i: number) => i < 3;

function intPow(x: number, k: number): number {
  let out = 1;
  for (let i = 0; i < k; i++) out *= x;
  return out;
}

function radiationExponent(i: number, j: number): number {
  return (isTranslation(i) ? 0 : 1) + (isTranslation(j) ? 0 : 1) + 3;
}

function hydrostaticExponent(i: number, j: number): number {
  return (isTranslation(i) ? 0 : 1) + (isTranslation(j) ? 0 : 1) + 2;
}

/** How a failed value is written: NaN, Inf, Infinity (any sign and case). */
const NON_FINITE = /^[-+]?(nan|inf|infinity)$/i;

/** The rows of a WAMIT file; columns from firstValueColumn on may be NaN or Inf (as written). */
function parseRows(file: string, bytes: Uint8Array, columns: readonly number[], firstValueColumn = Infinity): number[][] {
  const text = asciiText(bytes);
  const rows: number[][] = [];
  text.split(/\r?\n/).forEach((line, n) => {
    const t = line.trim();
    if (t.length === 0) return;
    const fields = t.split(/\s+/);
    if (!columns.includes(fields.length)) {
      throw new HydroReadError(file, `line ${n + 1}`, `has ${fields.length} columns, expected ${columns.join(' or ')} (truncated, corrupt or another WAMIT file)`);
    }
    const row = fields.map((f) => (NON_FINITE.test(f) ? NaN : Number(f.replace(/[dD]/, 'e'))));
    row.forEach((x, c) => {
      // NaN and Inf written as such are data (a failed solve at that period: the period is left
      // out, see dropNonFinite); anything else that is not a number is a corrupt file.
      if (!Number.isFinite(x) && (c < firstValueColumn || !NON_FINITE.test(fields[c]))) throw new HydroReadError(file, `line ${n + 1}`, `column ${c + 1} is not a finite number: '${fields[c]}'`);
    });
    rows.push(row);
  });
  if (rows.length === 0) throw new HydroReadError(file, null, 'has no data lines');
  return rows;
}

function dofIndex(file: string, x: number, line: string): number | null {
  if (!Number.isInteger(x) || x < 1) throw new HydroReadError(file, line, `mode index ${x} is not a positive integer`);
  return x <= 6 ? x - 1 : null;
}

/** Frequencies are keyed by period as written (6 significant digits): omega = 2 pi / PER. */
function omegaOfPeriod(per: number): number {
  return (2 * Math.PI) / per;
}

/**
 * Leaves out of `byPeriod` the periods holding a non-finite value (a failed solve), with a
 * warning naming them; refuses the file when fewer than MIN_FREQUENCIES would remain.
 */
function dropNonFinite(file: string, byPeriod: Map<number, unknown>, bad: ReadonlySet<number>, warnings: ModelWarning[]): void {
  if (bad.size === 0) return;
  const total = byPeriod.size;
  const list = [...bad].sort((a, b) => b - a).map((p) => `${Number(omegaOfPeriod(p).toPrecision(6))} rad/s (PER ${p} s)`).join(', ');
  for (const p of bad) byPeriod.delete(p);
  if (byPeriod.size < MIN_FREQUENCIES) {
    throw new HydroReadError(file, 'PER', `${bad.size} of ${total} frequencies hold non-finite values at ${list}; only ${byPeriod.size} finite frequencies remain, at least ${MIN_FREQUENCIES} are needed to fit the radiation memory`);
  }
  warnings.push({ code: 'hydro.nonfinite_frequencies_dropped', message: `${file}: ${bad.size} of ${total} frequencies hold non-finite values and are left out: ${list}; ${byPeriod.size} remain.` });
}

export function readWamit(files: WamitFiles, options: WamitOptions = {}): CapytaineConventionData {
  const L = options.lengthScale_m ?? 1;
  const rho = options.rho ?? 1025;
  const g = options.g ?? 9.81;
  const warnings: ModelWarning[] = [];
  const r = files.radiation.name;
  warnings.push({
    code: 'hydro.wamit.scales',
    message: `WAMIT files carry no density, gravity, length scale or depth: rho = ${rho} kg/m^3, g = ${g} m/s^2, L = ${L} m, depth ${options.waterDepth_m ?? 'infinite'} used to dimensionalise ${[files.radiation, files.excitation, files.hydrostatics].filter((f) => f).map((f) => f!.name).join(', ')}.`,
  });

  // .1
  const byPeriod = new Map<number, { a: Float64Array; b: Float64Array; seen: Uint8Array }>();
  let aInf: Float64Array | null = null;
  let aInfBad = false;
  let extraModes = false;
  const badPeriods = new Set<number>();
  parseRows(r, files.radiation.bytes, [4, 5], 3).forEach((row, n) => {
    const [per, I, J] = row;
    if (row.slice(3).some((v) => !Number.isFinite(v))) {
      if (per === 0) { aInfBad = true; return; }
      if (per > 0) badPeriods.add(per);
      else return; // omega = 0 is not used
    }
    const i = dofIndex(r, I, `line ${n + 1}`), j = dofIndex(r, J, `line ${n + 1}`);
    if (i === null || j === null) { extraModes = true; return; }
    const scale = rho * intPow(L, radiationExponent(i, j));
    if (per === -1) return; // omega = 0
    if (per === 0) {
      aInf ??= new Float64Array(36);
      aInf[i * 6 + j] = row[3] * scale;
      return;
    }
    if (!(per > 0)) throw new HydroReadError(r, `line ${n + 1}`, `period ${per} s is neither positive, 0 (infinite frequency) nor -1 (zero frequency)`);
    if (row.length !== 5) throw new HydroReadError(r, `line ${n + 1}`, `a finite period needs both Abar and Bbar`);
    let e = byPeriod.get(per);
    if (!e) {
      if (byPeriod.size >= MAX_HYDRO_FREQUENCIES) throw new HydroReadError(r, `line ${n + 1}`, `more than ${MAX_HYDRO_FREQUENCIES} periods, beyond the limit of ${MAX_HYDRO_FREQUENCIES} frequencies (MAX_HYDRO_FREQUENCIES)`);
      e = { a: new Float64Array(36), b: new Float64Array(36), seen: new Uint8Array(36) };
      byPeriod.set(per, e);
    }
    e.a[i * 6 + j] = row[3] * scale;
    e.b[i * 6 + j] = row[4] * scale * omegaOfPeriod(per);
    e.seen[i * 6 + j] = 1;
  });
  if (extraModes) warnings.push({ code: 'hydro.dofs.extra', message: `${r}: modes beyond the six rigid-body ones are ignored.` });
  if (aInfBad) {
    aInf = null;
    warnings.push({ code: 'hydro.nonfinite_frequencies_dropped', message: `${r}: the infinite-frequency rows (PER = 0) hold non-finite values and are left out: A(infinity) is estimated instead.` });
  }
  dropNonFinite(r, byPeriod, badPeriods, warnings);
  const periods = [...byPeriod.keys()].sort((a, b) => b - a); // ascending omega
  if (periods.length < MIN_FREQUENCIES) throw new HydroReadError(r, 'PER', `only ${periods.length} finite frequencies; at least ${MIN_FREQUENCIES} are needed to fit the radiation memory`);
  const omega = Float64Array.from(periods, omegaOfPeriod);
  // Pairs WAMIT left out are zero; a pair present at one frequency must be present at all.
  const first = byPeriod.get(periods[0])!.seen;
  for (const per of periods) {
    const seen = byPeriod.get(per)!.seen;
    for (let p = 0; p < 36; p++) {
      if (seen[p] !== first[p]) throw new HydroReadError(r, `PER ${per}`, `mode pair (${Math.floor(p / 6) + 1}, ${(p % 6) + 1}) is present at some periods and missing at others`);
    }
  }

  // .3
  let headings = new Float64Array(0);
  let excitationOmega = new Float64Array(0);
  let excitationRe = new Float64Array(0), excitationIm = new Float64Array(0);
  if (files.excitation) {
    const x = files.excitation.name;
    const all = parseRows(x, files.excitation.bytes, [7], 3);
    const badX = new Set<number>();
    for (const row of all) if (row[0] > 0 && row.slice(3).some((v) => !Number.isFinite(v))) badX.add(row[0]);
    const perMap = new Map<number, true>();
    for (const row of all) if (row[0] > 0) perMap.set(row[0], true);
    dropNonFinite(x, perMap, badX, warnings);
    const rows = all.filter((row) => !badX.has(row[0]));
    const pers = new Set<number>(), betas = new Set<number>();
    for (const [n, row] of rows.entries()) {
      if (row[0] <= 0) continue; // zero or infinite frequency: no diffraction
      pers.add(row[0]);
      betas.add(row[1]);
      if (pers.size > MAX_HYDRO_FREQUENCIES) throw new HydroReadError(x, `line ${n + 1}`, `more than ${MAX_HYDRO_FREQUENCIES} periods, beyond the limit of ${MAX_HYDRO_FREQUENCIES} frequencies (MAX_HYDRO_FREQUENCIES)`);
      if (betas.size > MAX_HYDRO_HEADINGS) throw new HydroReadError(x, `line ${n + 1}`, `more than ${MAX_HYDRO_HEADINGS} headings, beyond the limit of ${MAX_HYDRO_HEADINGS} (MAX_HYDRO_HEADINGS)`);
    }
    const perList = [...pers].sort((a, b) => b - a);
    const betaList = [...betas].sort((a, b) => a - b);
    const nw = perList.length, nh = betaList.length;
    if (nw === 0) throw new HydroReadError(x, 'PER', 'no finite period');
    excitationOmega = Float64Array.from(perList, omegaOfPeriod);
    headings = Float64Array.from(betaList, (b) => (b * Math.PI) / 180);
    excitationRe = new Float64Array(nw * nh * 6);
    excitationIm = new Float64Array(nw * nh * 6);
    const seen = new Uint8Array(nw * nh * 6);
    const wIndex = new Map(perList.map((p, k) => [p, k])), hIndex = new Map(betaList.map((b, k) => [b, k]));
    rows.forEach((row, n) => {
      if (row[0] <= 0) return;
      const d = dofIndex(x, row[2], `line ${n + 1}`);
      if (d === null) return;
      const k = (wIndex.get(row[0])! * nh + hIndex.get(row[1])!) * 6 + d;
      const scale = rho * g * intPow(L, isTranslation(d) ? 2 : 3);
      excitationRe[k] = row[5] * scale;
      excitationIm[k] = -row[6] * scale; // e^{+i omega t} -> Capytaine's e^{-i omega t}
      seen[k] = 1;
    });
    for (let k = 0; k < seen.length; k++) {
      if (!seen[k]) throw new HydroReadError(x, 'PER/BETA', `no line for period ${perList[Math.floor(k / 6 / nh)]} s, heading ${betaList[Math.floor(k / 6) % nh]} deg, mode ${(k % 6) + 1} (the grid must be complete)`);
    }
  } else {
    warnings.push({ code: 'hydro.wamit.noExcitation', message: `${r}: no .3 file given, so the database has no wave excitation.` });
  }

  // .hst
  let hydrostaticStiffness: Float64Array | null = null;
  if (files.hydrostatics) {
    const h = files.hydrostatics.name;
    hydrostaticStiffness = new Float64Array(36);
    for (const [n, row] of parseRows(h, files.hydrostatics.bytes, [3]).entries()) {
      const i = dofIndex(h, row[0], `line ${n + 1}`), j = dofIndex(h, row[1], `line ${n + 1}`);
      if (i === null || j === null) continue;
      hydrostaticStiffness[i * 6 + j] = row[2] * rho * g * intPow(L, hydrostaticExponent(i, j));
    }
  }

  return {
    name: r.replace(/\.1$/, ''),
    source: `WAMIT files ${[files.radiation, files.excitation, files.hydrostatics].filter((f) => f).map((f) => f!.name).join(', ')}`,
    rho,
    g,
    waterDepth_m: options.waterDepth_m ?? Infinity,
    rotationCentre_m: [0, 0, 0],
    omega,
    addedMass: periods.map((p) => byPeriod.get(p)!.a),
    radiationDamping: periods.map((p) => byPeriod.get(p)!.b),
    addedMassInfinite: aInf,
    excitationOmega,
    headings,
    excitationRe,
    excitationIm,
    hydrostaticStiffness,
    inertiaMatrix: null,
    centreOfGravity_m: null,
    displacedVolume_m3: null,
    draft_m: null,
    warnings,
  };
}

/** A WAMIT mean drift file's table in Capytaine's axes (convention.ts takes it to Seakeep's). */
export interface CapytaineDriftTable {
  readonly source: string;
  readonly assumes: string;
  /** Frequencies (rad/s), ascending. */
  readonly omega: Float64Array;
  /** Wave directions (rad, Capytaine's / WAMIT's: from +x towards +y, port), ascending. */
  readonly headings: Float64Array;
  /** [(iw * nh + ih) * 3 + d], d = surge force, sway force (N per m^2 of amplitude), yaw moment (N m per m^2). */
  readonly values: Float64Array;
}

/** The mean drift modes a table keeps: surge, sway, yaw (WAMIT's I = 1, 2, 6). */
const DRIFT_MODES: Readonly<Record<number, number>> = { 1: 0, 2: 1, 6: 2 };

/**
 * A WAMIT mean drift file: .8 (momentum conservation: modes 1, 2, 6) or .9 (pressure
 * integration: modes 1-6), rows PER BETA1 BETA2 I Mod Pha Re Im, nondimensionalised as
 * F = Fbar rho g A^2 L (forces) and rho g A^2 L^2 (moments). The unidirectional diagonal
 * (BETA1 = BETA2, where the value is real) is read, surge, sway and yaw; cross-direction rows are
 * left out (warned). A period with a non-finite value is left out (warned). The values are those of
 * the motions WAMIT solved for (its own mass, inertia and damping): the table is used as it is.
 */
export function readWamitDrift(file: { readonly name: string; readonly bytes: Uint8Array }, options: WamitOptions, warnings: ModelWarning[]): CapytaineDriftTable {
  const L = options.lengthScale_m ?? 1;
  const rho = options.rho ?? 1025;
  const g = options.g ?? 9.81;
  const f = file.name;
  const all = parseRows(f, file.bytes, [8], 4);
  let cross = 0;
  const rows = all.filter((row) => {
    if (!(row[0] > 0)) return false; // zero or infinite frequency: no drift
    if (row[1] !== row[2]) { cross++; return false; }
    return true;
  });
  if (cross > 0) warnings.push({ code: 'hydro.wamit.drift_cross_directions', message: `${f}: ${cross} rows of wave-direction pairs BETA1 != BETA2 (bidirectional drift) are left out; the unidirectional mean drift is read.` });
  const bad = new Set<number>();
  for (const row of rows) if (row.slice(4).some((v) => !Number.isFinite(v))) bad.add(row[0]);
  const pers = new Set<number>(), betas = new Set<number>();
  for (const [n, row] of rows.entries()) {
    if (bad.has(row[0])) continue;
    pers.add(row[0]);
    betas.add(row[1]);
    if (pers.size > MAX_HYDRO_FREQUENCIES) throw new HydroReadError(f, `line ${n + 1}`, `more than ${MAX_HYDRO_FREQUENCIES} periods, beyond the limit of ${MAX_HYDRO_FREQUENCIES} frequencies (MAX_HYDRO_FREQUENCIES)`);
    if (betas.size > MAX_HYDRO_HEADINGS) throw new HydroReadError(f, `line ${n + 1}`, `more than ${MAX_HYDRO_HEADINGS} headings, beyond the limit of ${MAX_HYDRO_HEADINGS} (MAX_HYDRO_HEADINGS)`);
  }
  if (bad.size > 0) {
    const list = [...bad].sort((a, b) => b - a).map((p) => `${Number(omegaOfPeriod(p).toPrecision(6))} rad/s (PER ${p} s)`).join(', ');
    warnings.push({ code: 'hydro.nonfinite_frequencies_dropped', message: `${f}: ${bad.size} of ${bad.size + pers.size} frequencies hold non-finite mean drift values and are left out: ${list}; ${pers.size} remain.` });
  }
  if (pers.size < 2) throw new HydroReadError(f, 'PER', `${pers.size} finite period(s) of unidirectional mean drift (BETA1 = BETA2); at least 2 are needed`);
  const perList = [...pers].sort((a, b) => b - a); // ascending omega
  const betaList = [...betas].sort((a, b) => a - b);
  const nw = perList.length, nh = betaList.length;
  const values = new Float64Array(nw * nh * 3);
  const seen = new Uint8Array(nw * nh * 3);
  const wIndex = new Map(perList.map((p, k) => [p, k])), hIndex = new Map(betaList.map((b, k) => [b, k]));
  rows.forEach((row, n) => {
    if (bad.has(row[0])) return;
    const i = row[3];
    if (!Number.isInteger(i) || i < 1) throw new HydroReadError(f, `line ${n + 1}`, `mode index ${i} is not a positive integer`);
    const d = DRIFT_MODES[i];
    if (d === undefined) return; // heave, roll, pitch (.9) or generalised modes: not a drift
    const k = (wIndex.get(row[0])! * nh + hIndex.get(row[1])!) * 3 + d;
    values[k] = row[6] * rho * g * (d < 2 ? L : L * L);
    seen[k] = 1;
  });
  for (let k = 0; k < seen.length; k++) {
    if (!seen[k]) throw new HydroReadError(f, 'PER/BETA', `no line for period ${perList[Math.floor(k / 3 / nh)]} s, heading ${betaList[Math.floor(k / 3) % nh]} deg, mode ${[1, 2, 6][k % 3]} (the grid must be complete)`);
  }
  return {
    source: `WAMIT ${/\.9$/i.test(f) ? 'pressure-integration' : 'momentum-conservation'} mean drift ${f}`,
    assumes: 'the mass, inertia and damping of the WAMIT run that wrote it (its own motions)',
    omega: Float64Array.from(perList, omegaOfPeriod),
    headings: Float64Array.from(betaList, (b) => (b * Math.PI) / 180),
    values,
  };
}
