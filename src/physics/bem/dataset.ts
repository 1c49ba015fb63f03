/**
 * From a hull to a hydrodynamic data set: the wetted mesh, the lid, the BEM solve (solver.ts), the
 * hydrostatics, and the result in the two forms the rest of Seakeep uses:
 * - CapytaineConventionData (hydro/convention.ts makes the HydroDatabase the simulator runs), and
 * - a Capytaine 3.0-compatible NetCDF file (NetCDF3 64-bit offset; netcdfExport in this file).
 * Capytaine's axes and time convention throughout (x forward, y port, z up; e^{-i omega t}).
 */
import type { ModelWarning } from '../body/forceModel.ts';
import type { CapytaineConventionData } from '../hydro/convention.ts';
import { matrixToNed } from '../hydro/convention.ts';
import { charArray, writeNetcdf3, type NcVariableSpec } from '../hydro/writers/netcdf3.ts';
import { boundingBox, faceCount, type HullMesh } from '../hull/mesh.ts';
import { wettedIntegrals } from '../hull/hydrostatics.ts';
import { stiffnessMatrix } from '../hull/hydrostatics.ts';
import { lidDepth, lidMesh, snapLidDepth } from '../hull/lid.ts';
import { detectSymmetry, panelSet } from './panels.ts';
import { solveBem, type BemProgress } from './solver.ts';
import { driftFormSize } from './kochin.ts';
import { waveNumber } from '../waves/dispersion.ts';
import { tanh } from '../math/detmath.ts';

import { SEAKEEP_BEM_VERSION } from './version.ts';

export { SEAKEEP_BEM_VERSION };

export interface BemRequest {
  readonly name: string;
  /** The wetted hull, {b} (z down), calm water z = 0, about the origin of the mesh. */
  readonly wetted: HullMesh;
  /** Radiation frequencies (rad/s), any order; 0 and Infinity allowed; Infinity is always added. */
  readonly omega: readonly number[];
  /** Wave headings in Seakeep's convention (rad, towards, from +x to starboard). */
  readonly headings: readonly number[];
  readonly depth: number;
  readonly rho: number;
  readonly g: number;
  /** Rotation centre in {b} (m); default the origin. */
  readonly rotationCentre?: readonly [number, number, number];
  /** Irregular-frequency removal with a lid (default false). */
  readonly lid?: boolean;
  /** Lid panel size (m); default the hull's mean panel size. */
  readonly lidPanel?: number;
  /** A lid given as a mesh ({b}, normals down into the hull) instead of the generated one. */
  readonly lidMesh?: HullMesh | null;
  /** Mass (kg) and centre of gravity ({b}, m): the file then has the inertia matrix and full stiffness. */
  readonly mass?: number | null;
  readonly centreOfGravity?: readonly [number, number, number] | null;
  /** Radii of gyration about the CG (m) for the inertia matrix (default 0.4 B, 0.25 L, 0.25 L). */
  readonly gyration?: readonly [number, number, number] | null;
  /** Compute Haskind excitation too (checks). */
  readonly haskind?: boolean;
  /** Compute the far-field mean drift form from the sources (kochin.ts; default true). */
  readonly drift?: boolean;
}

export interface BemDataset {
  readonly name: string;
  readonly rho: number;
  readonly g: number;
  readonly waterDepth: number;
  /** Capytaine axes (m). */
  readonly rotationCentre: readonly [number, number, number];
  /** Ascending, as solved (Infinity last). */
  readonly omega: Float64Array;
  /** [iw * 36 + i * 6 + j]: influenced i, radiating j. */
  readonly addedMass: Float64Array;
  readonly damping: Float64Array;
  /** Capytaine wave_direction (rad), as given (Seakeep headings mapped). */
  readonly waveDirection: Float64Array;
  /** [((iw * nh + ih) * 6 + d) * 2 + (0 re | 1 im)]; NaN at omega = 0 or infinity. */
  readonly froudeKrylov: Float64Array;
  readonly diffraction: Float64Array;
  readonly haskind: Float64Array | null;
  /**
   * The far-field mean drift form per frequency (kochin.ts layout, driftFormSize(nh) numbers each,
   * Capytaine axes), NaN at omega = 0 and infinity; null when not computed.
   */
  readonly drift: Float64Array | null;
  readonly hydrostaticStiffness: Float64Array;
  readonly inertiaMatrix: Float64Array | null;
  readonly centreOfMass: readonly [number, number, number] | null;
  readonly centreOfBuoyancy: readonly [number, number, number];
  readonly volume: number;
  readonly draught: number;
  readonly panelsHull: number;
  readonly panelsLid: number;
  readonly lidDepth: number | null;
  readonly symmetry: string;
  readonly seconds: number;
  /** Largest relative difference between A_ij and A_ji (or B) before symmetrisation. */
  readonly asymmetry: number;
  readonly warnings: readonly ModelWarning[];
}

/** Capytaine's wave_direction (from +x towards port) of a Seakeep heading (towards starboard). */
export function seakeepHeadingToWaveDirection(beta: number): number {
  const b = -beta;
  return b + 0;
}

/** Panels per wavelength below which a frequency is warned about (Capytaine's rule is 8 radii). */
export const PANELS_PER_WAVELENGTH = 6;

/**
 * Solves, yielding progress (fraction done) after each frequency; the clock is the caller's (for
 * the seconds field): `now` returns milliseconds.
 */
export function* solveHydrodynamics(req: BemRequest, now: () => number = () => 0): Generator<BemProgress, BemDataset> {
  const t0 = now();
  const warnings: ModelWarning[] = [];
  const wet = req.wetted;
  if (faceCount(wet) === 0) throw new RangeError(`${req.name}: nothing lies below the waterline (z = 0 in the file): no wetted panel`);
  const w = wettedIntegrals(wet);
  if (!(w.volume > 0)) throw new RangeError(`${req.name}: the wetted part encloses no volume (${w.volume} m^3): check that the hull is closed and lies in the water`);
  const bb = boundingBox(wet);
  const draught = bb[5];
  const omegas = [...new Set([...req.omega, Infinity])].sort((a, b) => a - b);
  let lid: HullMesh | null = null, dLid: number | null = null;
  const psHull = panelSet(wet, null);
  let meanRadius = 0;
  for (let p = 0; p < psHull.count; p++) meanRadius += psHull.radius[p];
  meanRadius /= psHull.count;
  const finiteOmegas = omegas.filter((x) => x > 0 && Number.isFinite(x));
  const omegaMax = finiteOmegas.length > 0 ? finiteOmegas[finiteOmegas.length - 1] : 1;
  if (req.lidMesh) {
    lid = req.lidMesh;
    dLid = boundingBox(lid)[5];
  } else if (req.lid) {
    dLid = snapLidDepth(wet, lidDepth(bb[1] - bb[0], bb[3] - bb[2], draught, omegaMax, req.g));
    lid = lidMesh(wet, dLid, req.lidPanel ?? 2 * meanRadius / Math.SQRT2);
  }
  const ps = lid ? panelSet(wet, lid) : psHull;
  const sym = detectSymmetry(ps);
  // Mesh resolution: panels per wavelength (largest panel diameter).
  let maxRadius = 0;
  for (let p = 0; p < psHull.count; p++) maxRadius = Math.max(maxRadius, psHull.radius[p]);
  const tooShort = finiteOmegas.filter((x) => {
    const k = Number.isFinite(req.depth) ? waveNumber(x, req.depth, req.g) : (x * x) / req.g;
    return (2 * Math.PI) / k < PANELS_PER_WAVELENGTH * 2 * maxRadius;
  });
  if (tooShort.length > 0) {
    warnings.push({ code: 'bem.mesh_resolution', message: `${req.name}: ${tooShort.length} frequenc${tooShort.length > 1 ? 'ies' : 'y'} from ${tooShort[0].toFixed(3)} rad/s have waves shorter than ${PANELS_PER_WAVELENGTH} panels (largest panel ${(2 * maxRadius).toFixed(2)} m across): the results there are not resolved; use finer panels.` });
  }
  if (!req.lid) {
    // The first irregular frequency of the interior: the sloshing mode of the waterplane
    // (a rectangle Lx x Ly as deep as the draft): omega^2 = g kappa coth(kappa T).
    const lx = bb[1] - bb[0], ly = bb[3] - bb[2];
    const kappa = Math.PI * Math.sqrt(1 / (lx * lx) + 1 / (ly * ly));
    const th = tanh(kappa * draught);
    const omegaIrr = Math.sqrt((req.g * kappa) / th);
    if (finiteOmegas.some((x) => x >= 0.95 * omegaIrr)) {
      warnings.push({ code: 'bem.irregular_frequency', message: `${req.name}: the first irregular frequency of this hull is about ${omegaIrr.toFixed(2)} rad/s (the waterplane's first sloshing mode), inside the frequencies asked for (up to ${omegaMax.toFixed(2)} rad/s): results near it are spurious; solve with --lid.` });
    }
  }
  const rcB = req.rotationCentre ?? [0, 0, 0];
  const rc: [number, number, number] = [rcB[0], -rcB[1] + 0, -rcB[2] + 0];
  const headingsC = req.headings.map(seakeepHeadingToWaveDirection);
  const wantDrift = req.drift !== false;
  const gen = solveBem({ panels: ps, symmetry: sym, omega: omegas, headings: headingsC, depth: req.depth, rho: req.rho, g: req.g, rotationCentre: rc, haskind: req.haskind, drift: wantDrift });
  let r = gen.next();
  while (!r.done) { yield r.value; r = gen.next(); }
  const res = r.value;
  const nw = omegas.length, nh = headingsC.length;
  const A = new Float64Array(nw * 36), B = new Float64Array(nw * 36);
  const fk = new Float64Array(nw * nh * 12).fill(NaN), df = new Float64Array(nw * nh * 12).fill(NaN);
  const hk = req.haskind ? new Float64Array(nw * nh * 12).fill(NaN) : null;
  const driftSize = driftFormSize(nh);
  const drift = res.frequencies.some((f) => f.drift) ? new Float64Array(nw * driftSize).fill(NaN) : null;
  // Reciprocity (Green's theorem) makes A and B symmetric; the discrete solution is so only to its
  // discretisation error, which is measured here and then taken out: the data set holds the
  // symmetric parts (X + X^T) / 2.
  // The asymmetry of a pair is measured against its peak over the frequencies (a coupling that
  // vanishes at some frequency is not "asymmetric" there by round-off), and only for pairs that
  // matter: a peak above 1e-3 of sqrt(peak_ii peak_jj).
  let worst = 0, worstAt = '';
  const DOF = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'];
  const peaks = (get: (iw: number) => Float64Array) => {
    const pk = new Float64Array(36);
    res.frequencies.forEach((_, iw) => { const m = get(iw); for (let k = 0; k < 36; k++) pk[k] = Math.max(pk[k], Math.abs(m[k])); });
    return pk;
  };
  const peakA = peaks((iw) => res.frequencies[iw].addedMass), peakB = peaks((iw) => res.frequencies[iw].damping);
  const symmetrise = (m: Float64Array, what: string, omega: number, pk: Float64Array): Float64Array => {
    const out = Float64Array.from(m);
    for (let i = 0; i < 6; i++) for (let j = i + 1; j < 6; j++) {
      const a = m[i * 6 + j], b = m[j * 6 + i];
      const peak = Math.max(pk[i * 6 + j], pk[j * 6 + i]);
      if (peak > 1e-3 * Math.sqrt(pk[i * 7] * pk[j * 7])) {
        const rel = Math.abs(a - b) / peak;
        if (rel > worst) { worst = rel; worstAt = `${what}(${DOF[i]}, ${DOF[j]}) at ${Number.isFinite(omega) ? omega.toFixed(3) + ' rad/s' : 'infinity'}`; }
      }
      out[i * 6 + j] = out[j * 6 + i] = 0.5 * (a + b);
    }
    return out;
  };
  res.frequencies.forEach((f, iw) => {
    A.set(symmetrise(f.addedMass, 'A', f.omega, peakA), iw * 36); B.set(symmetrise(f.damping, 'B', f.omega, peakB), iw * 36);
    if (f.froudeKrylov.length > 0) { fk.set(f.froudeKrylov, iw * nh * 12); df.set(f.diffraction, iw * nh * 12); }
    if (hk && f.haskind) hk.set(f.haskind, iw * nh * 12);
    if (drift && f.drift) drift.set(f.drift, iw * driftSize);
  });
  if (worst > 0.1) warnings.push({ code: 'bem.reciprocity', message: `${req.name}: the solved A and B differ from their transposes by up to ${(100 * worst).toFixed(1)} % of the pair's peak (${worstAt}): the mesh is coarse for the coupling terms; the symmetric parts are kept.` });
  // Hydrostatics about the rotation centre, in {b}, then in Capytaine axes.
  const mass = req.mass ?? null;
  const cg = req.centreOfGravity ?? null;
  const Cb = stiffnessMatrix(w, req.rho, req.g, rcB, mass, mass !== null ? cg ?? rcB : null);
  let inertia: Float64Array | null = null;
  if (mass !== null) {
    const L = bb[1] - bb[0], Bm = bb[3] - bb[2];
    const [r44, r55, r66] = req.gyration ?? [0.4 * Bm, 0.25 * L, 0.25 * L];
    const G = cg ?? rcB;
    inertia = rigidBodyInertiaAbout(mass, [G[0] - rcB[0], G[1] - rcB[1], G[2] - rcB[2]], [mass * r44 * r44, mass * r55 * r55, mass * r66 * r66]);
  }
  const cgC: [number, number, number] | null = mass !== null ? [(cg ?? rcB)[0], -(cg ?? rcB)[1] + 0, -(cg ?? rcB)[2] + 0] : null;
  return {
    name: req.name, rho: req.rho, g: req.g, waterDepth: req.depth, rotationCentre: rc,
    omega: Float64Array.from(omegas), addedMass: A, damping: B,
    waveDirection: Float64Array.from(headingsC), froudeKrylov: fk, diffraction: df, haskind: hk, drift,
    hydrostaticStiffness: matrixToNed(Cb), inertiaMatrix: inertia ? matrixToNed(inertia) : null,
    centreOfMass: cgC, centreOfBuoyancy: [w.xB, -w.yB + 0, -w.zB + 0], volume: w.volume, draught,
    panelsHull: psHull.count, panelsLid: lid ? faceCount(lid) : 0, lidDepth: dLid,
    symmetry: sym.xz && sym.yz ? 'xz and yz planes' : sym.xz ? 'xz plane' : sym.yz ? 'yz plane' : 'none',
    seconds: (now() - t0) / 1000, asymmetry: worst, warnings,
  };
}

/** M_RB about a point, {b}: the CG at r from it, inertia diag(Ig) about the CG (Fossen 3.44). */
function rigidBodyInertiaAbout(m: number, r: readonly [number, number, number], Ig: readonly [number, number, number]): Float64Array {
  const M = new Float64Array(36);
  const [x, y, z] = r;
  for (let i = 0; i < 3; i++) M[i * 7] = m;
  // m S(r)^T upper right, m S(r) lower left; S(r) = [[0, -z, y], [z, 0, -x], [-y, x, 0]].
  const S = [0, -z, y, z, 0, -x, -y, x, 0];
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) {
    M[i * 6 + 3 + j] = m * S[j * 3 + i];
    M[(3 + i) * 6 + j] = m * S[i * 3 + j];
  }
  // I_o = I_g - m S(r)^2
  const I = [Ig[0], 0, 0, 0, Ig[1], 0, 0, 0, Ig[2]];
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) {
    let s2 = 0;
    for (let k = 0; k < 3; k++) s2 += S[i * 3 + k] * S[k * 3 + j];
    M[(3 + i) * 6 + 3 + j] = I[i * 3 + j] - m * s2;
  }
  return M;
}

/** The data set as Capytaine would give it (finite frequencies; A(infinity) from omega = infinity). */
export function datasetToCapytaine(ds: BemDataset): CapytaineConventionData {
  const idx: number[] = [];
  for (let k = 0; k < ds.omega.length; k++) if (ds.omega[k] > 0 && Number.isFinite(ds.omega[k])) idx.push(k);
  const kInf = Array.from(ds.omega).findIndex((x) => x === Infinity);
  const nh = ds.waveDirection.length;
  const re = new Float64Array(idx.length * nh * 6), im = new Float64Array(idx.length * nh * 6);
  idx.forEach((k, iw) => {
    for (let h = 0; h < nh; h++) for (let d = 0; d < 6; d++) {
      const o = ((k * nh + h) * 6 + d) * 2;
      re[(iw * nh + h) * 6 + d] = ds.froudeKrylov[o] + ds.diffraction[o];
      im[(iw * nh + h) * 6 + d] = ds.froudeKrylov[o + 1] + ds.diffraction[o + 1];
    }
  });
  return {
    name: ds.name,
    source: `${SEAKEEP_BEM_VERSION}: ${ds.panelsHull} hull panels${ds.panelsLid ? `, a lid of ${ds.panelsLid} at ${ds.lidDepth?.toFixed(3)} m` : ''}, symmetry ${ds.symmetry}`,
    rho: ds.rho, g: ds.g, waterDepth_m: ds.waterDepth,
    rotationCentre_m: ds.rotationCentre,
    omega: Float64Array.from(idx, (k) => ds.omega[k]),
    addedMass: idx.map((k) => ds.addedMass.slice(k * 36, k * 36 + 36)),
    radiationDamping: idx.map((k) => ds.damping.slice(k * 36, k * 36 + 36)),
    addedMassInfinite: kInf >= 0 ? ds.addedMass.slice(kInf * 36, kInf * 36 + 36) : null,
    excitationOmega: Float64Array.from(idx, (k) => ds.omega[k]),
    headings: Float64Array.from(ds.waveDirection),
    excitationRe: re, excitationIm: im,
    hydrostaticStiffness: ds.inertiaMatrix ? Float64Array.from(ds.hydrostaticStiffness) : null,
    inertiaMatrix: ds.inertiaMatrix ? Float64Array.from(ds.inertiaMatrix) : null,
    centreOfGravity_m: ds.centreOfMass,
    displacedVolume_m3: ds.volume,
    draft_m: ds.draught,
    warnings: ds.warnings,
  };
}

const DOFS = ['Surge', 'Sway', 'Heave', 'Roll', 'Pitch', 'Yaw'];

/**
 * The data set as a Capytaine 3.0 NetCDF file (NetCDF3 64-bit offset): dimensions omega,
 * wave_direction, radiating_dof, influenced_dof, complex (and the string widths); variables
 * added_mass and radiation_damping (omega, influenced_dof, radiating_dof), excitation_force,
 * Froude_Krylov_force, diffraction_force (complex, omega, wave_direction, influenced_dof),
 * hydrostatic_stiffness, inertia_matrix (when the mass is known), and the scalars and points
 * Capytaine writes. Without a mass, hydrostatic_stiffness holds the buoyancy terms only (the CG at
 * the rotation centre) and the attribute `hydrostatic_stiffness_terms` says so.
 */
export function netcdfExport(ds: BemDataset, attributes: Readonly<Record<string, string | number>> = {}): Uint8Array {
  const nw = ds.omega.length, nh = ds.waveDirection.length;
  const cplx = (src: Float64Array, add?: Float64Array): Float64Array => {
    // (complex, omega, wave_direction, influenced_dof)
    const out = new Float64Array(2 * nw * nh * 6);
    for (let c = 0; c < 2; c++) for (let k = 0; k < nw; k++) for (let h = 0; h < nh; h++) for (let d = 0; d < 6; d++) {
      const o = ((k * nh + h) * 6 + d) * 2 + c;
      out[((c * nw + k) * nh + h) * 6 + d] = src[o] + (add ? add[o] : 0);
    }
    return out;
  };
  const freq = Float64Array.from(ds.omega, (w) => w / (2 * Math.PI));
  const period = Float64Array.from(ds.omega, (w) => (w === 0 ? Infinity : (2 * Math.PI) / w));
  const wavenumber = Float64Array.from(ds.omega, (w) => (w === Infinity ? Infinity : w === 0 ? 0 : Number.isFinite(ds.waterDepth) ? waveNumber(w, ds.waterDepth, ds.g) : (w * w) / ds.g));
  const wavelength = Float64Array.from(wavenumber, (k) => (k === 0 ? Infinity : (2 * Math.PI) / k));
  const vars: NcVariableSpec[] = [
    { name: 'omega', dims: ['omega'], values: { kind: 'double', data: ds.omega }, attributes: { long_name: 'Angular frequency', units: 'rad/s' } },
    { name: 'wave_direction', dims: ['wave_direction'], values: { kind: 'double', data: ds.waveDirection }, attributes: { long_name: 'Wave direction', units: 'rad' } },
    { name: 'radiating_dof', dims: ['radiating_dof', 'string5'], values: { kind: 'char', data: charArray(DOFS, 5) }, attributes: { long_name: 'Radiating DOF', _Encoding: 'utf-8' } },
    { name: 'influenced_dof', dims: ['influenced_dof', 'string5'], values: { kind: 'char', data: charArray(DOFS, 5) }, attributes: { long_name: 'Influenced DOF', _Encoding: 'utf-8' } },
    { name: 'complex', dims: ['complex', 'string2'], values: { kind: 'char', data: charArray(['re', 'im'], 2) }, attributes: { _Encoding: 'utf-8' } },
    { name: 'space_coordinate', dims: ['space_coordinate', 'string1'], values: { kind: 'char', data: charArray(['x', 'y', 'z'], 1) }, attributes: { _Encoding: 'utf-8' } },
    { name: 'freq', dims: ['omega'], values: { kind: 'double', data: freq }, attributes: { long_name: 'Frequency', units: 'Hz' } },
    { name: 'period', dims: ['omega'], values: { kind: 'double', data: period }, attributes: { long_name: 'Period', units: 's' } },
    { name: 'wavenumber', dims: ['omega'], values: { kind: 'double', data: wavenumber }, attributes: { long_name: 'Angular wavenumber', units: 'rad/m' } },
    { name: 'wavelength', dims: ['omega'], values: { kind: 'double', data: wavelength }, attributes: { long_name: 'Wave length', units: 'm' } },
    { name: 'added_mass', dims: ['omega', 'influenced_dof', 'radiating_dof'], values: { kind: 'double', data: ds.addedMass }, attributes: { long_name: 'Added mass' } },
    { name: 'radiation_damping', dims: ['omega', 'influenced_dof', 'radiating_dof'], values: { kind: 'double', data: ds.damping }, attributes: { long_name: 'Radiation damping' } },
    { name: 'excitation_force', dims: ['complex', 'omega', 'wave_direction', 'influenced_dof'], values: { kind: 'double', data: cplx(ds.froudeKrylov, ds.diffraction) } },
    { name: 'Froude_Krylov_force', dims: ['complex', 'omega', 'wave_direction', 'influenced_dof'], values: { kind: 'double', data: cplx(ds.froudeKrylov) } },
    { name: 'diffraction_force', dims: ['complex', 'omega', 'wave_direction', 'influenced_dof'], values: { kind: 'double', data: cplx(ds.diffraction) } },
    { name: 'hydrostatic_stiffness', dims: ['influenced_dof', 'radiating_dof'], values: { kind: 'double', data: ds.hydrostaticStiffness } },
    ...(ds.inertiaMatrix ? [{ name: 'inertia_matrix', dims: ['influenced_dof', 'radiating_dof'], values: { kind: 'double' as const, data: ds.inertiaMatrix } }] : []),
    ...(ds.centreOfMass ? [{ name: 'center_of_mass', dims: ['space_coordinate'], values: { kind: 'double' as const, data: ds.centreOfMass } }] : []),
    { name: 'center_of_buoyancy', dims: ['space_coordinate'], values: { kind: 'double', data: ds.centreOfBuoyancy } },
    { name: 'rotation_center', dims: ['space_coordinate'], values: { kind: 'double', data: ds.rotationCentre } },
    { name: 'rho', dims: [], values: { kind: 'double', data: [ds.rho] } },
    { name: 'g', dims: [], values: { kind: 'double', data: [ds.g] } },
    { name: 'water_depth', dims: [], values: { kind: 'double', data: [ds.waterDepth] } },
    { name: 'forward_speed', dims: [], values: { kind: 'double', data: [0] } },
    { name: 'draught', dims: [], values: { kind: 'double', data: [ds.draught] } },
    { name: 'disp_mass', dims: [], values: { kind: 'double', data: [ds.rho * ds.volume] }, attributes: { long_name: 'Displaced mass', units: 'kg' } },
  ];
  if (ds.drift) vars.push(...driftVariables(ds));
  return writeNetcdf3({
    dimensions: [
      { name: 'omega', size: nw }, { name: 'wave_direction', size: nh },
      { name: 'radiating_dof', size: 6 }, { name: 'influenced_dof', size: 6 }, { name: 'complex', size: 2 },
      { name: 'space_coordinate', size: 3 }, { name: 'string5', size: 5 }, { name: 'string2', size: 2 }, { name: 'string1', size: 1 },
      ...(ds.drift ? [{ name: 'drift_component', size: 3 }] : []),
    ],
    attributes: {
      solver: SEAKEEP_BEM_VERSION,
      method: 'indirect',
      green_function: 'Seakeep (tabulated Delhommeau-type wave-part integrals; Prony remainder in finite depth)',
      panels_hull: ds.panelsHull,
      panels_lid: ds.panelsLid,
      symmetry: ds.symmetry,
      hydrostatic_stiffness_terms: ds.inertiaMatrix ? 'buoyancy and weight' : 'buoyancy only (no mass given: the centre of gravity taken at the rotation centre)',
      ...attributes,
    },
    variables: vars,
  });
}

/** Names of the variables that carry Seakeep's drift form in its NetCDF files (read by hydro/readers/capytaine.ts). */
export const DRIFT_VARIABLES = { rr: 'seakeep_drift_rr', q00: 'seakeep_drift_q00', q0n: 'seakeep_drift_q0n' } as const;

/**
 * The drift form as three NetCDF variables (Seakeep's own, beside Capytaine's; Capytaine ignores
 * them): rr (complex, omega, drift_component, influenced_dof = m, radiating_dof = n), q00 (omega,
 * drift_component, wave_direction), q0n (complex, omega, drift_component, wave_direction,
 * radiating_dof = n); NaN at omega = 0 and infinity. F_d = Re(v^H Q_d v), v = [1, xi] (kochin.ts).
 */
function driftVariables(ds: BemDataset): NcVariableSpec[] {
  const drift = ds.drift as Float64Array;
  const nw = ds.omega.length, nh = ds.waveDirection.length, size = driftFormSize(nh);
  const rr = new Float64Array(2 * nw * 108), q00 = new Float64Array(nw * 3 * nh), q0n = new Float64Array(2 * nw * 18 * nh);
  for (let k = 0; k < nw; k++) {
    const o = k * size;
    for (let e = 0; e < 108; e++) { rr[k * 108 + e] = drift[o + e]; rr[(nw + k) * 108 + e] = drift[o + 108 + e]; }
    for (let e = 0; e < 3 * nh; e++) q00[k * 3 * nh + e] = drift[o + 216 + e];
    for (let e = 0; e < 18 * nh; e++) { q0n[k * 18 * nh + e] = drift[o + 216 + 3 * nh + e]; q0n[(nw + k) * 18 * nh + e] = drift[o + 216 + 21 * nh + e]; }
  }
  const attributes = {
    long_name: 'Far-field mean drift form (Maruo force, Newman yaw moment) from Kochin functions of the sources',
    convention: 'F_d = Re(v^H Q_d v), v = [1, xi_Surge .. xi_Yaw] (motion RAO per m of wave amplitude, these axes, e^{-i omega t}); d = surge force, sway force (N/m^2), yaw moment (N m/m^2); Q_d[0,0] = q00, Q_d[0,1+n] = q0n, Q_d[1+m,1+n] = rr, Hermitian',
    solver: SEAKEEP_BEM_VERSION,
  };
  return [
    { name: DRIFT_VARIABLES.rr, dims: ['complex', 'omega', 'drift_component', 'influenced_dof', 'radiating_dof'], values: { kind: 'double', data: rr }, attributes },
    { name: DRIFT_VARIABLES.q00, dims: ['omega', 'drift_component', 'wave_direction'], values: { kind: 'double', data: q00 }, attributes },
    { name: DRIFT_VARIABLES.q0n, dims: ['complex', 'omega', 'drift_component', 'wave_direction', 'radiating_dof'], values: { kind: 'double', data: q0n }, attributes },
  ];
}
