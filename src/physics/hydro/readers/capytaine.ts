/**
 * Capytaine's data set (from NetCDF4/HDF5 or NetCDF3, see ncModel.ts) into the Capytaine-convention
 * record that convention.ts turns into a HydroDatabase. Every array's axes are found BY DIMENSION
 * NAME (Capytaine 2.3.x stores added_mass(omega, radiating_dof, influenced_dof), 3.0 the other way
 * round); any other dimension must have size 1. DOFs are found by name (Surge ... Yaw) too.
 */
import type { ModelWarning } from '../../body/forceModel.ts';
import type { CapytaineConventionData, CapytaineDriftForm } from '../convention.ts';
import { HydroReadError, MIN_FREQUENCIES } from './errors.ts';
import { isDefaultFill, type NcDataset, type NcVariable } from './ncModel.ts';

const DOF_NAMES = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'] as const;

type Selector = Readonly<Record<string, number>>;

/** Reads one variable by named axes: `at({ omega: 3, influenced_dof: 1, ... })`. */
class NamedArray {
  private readonly strides: Map<string, number>;
  constructor(private readonly file: string, readonly v: NcVariable, wanted: readonly string[]) {
    if (typeof (v.data as ArrayLike<unknown>)[0] === 'string') throw new HydroReadError(file, v.name, 'holds text where numbers were expected');
    for (const d of wanted) {
      if (!v.dims.includes(d)) throw new HydroReadError(file, v.name, `has no dimension '${d}' (its dimensions: ${v.dims.join(', ') || 'none'})`);
    }
    this.strides = new Map();
    let stride = 1;
    for (let i = v.dims.length - 1; i >= 0; i--) {
      const d = v.dims[i];
      if (!wanted.includes(d) && v.shape[i] !== 1) {
        throw new HydroReadError(file, v.name, `has dimension '${d}' of size ${v.shape[i]}; only one value is supported (select it before exporting)`);
      }
      this.strides.set(d, stride);
      stride *= v.shape[i];
    }
    if (v.data.length !== stride) throw new HydroReadError(file, v.name, `holds ${v.data.length} values where its dimensions (${v.shape.join(' x ')}) need ${stride} (truncated or corrupt)`);
  }
  at(sel: Selector): number {
    let k = 0;
    for (const [d, i] of Object.entries(sel)) k += (this.strides.get(d) ?? 0) * i;
    const x = (this.v.data as ArrayLike<number>)[k];
    if (x === this.v.fillValue || isDefaultFill(x)) throw new HydroReadError(this.file, this.v.name, `holds the fill value ${x} (a missing value, not data) at ${Object.entries(sel).map(([d, i]) => `${d} ${i}`).join(', ')}`);
    return x;
  }
}

function need(nc: NcDataset, name: string, why: string): NcVariable {
  const v = nc.variables.get(name);
  if (!v) throw new HydroReadError(nc.file, name, `missing (${why}); variables present: ${[...nc.variables.keys()].join(', ') || 'none'}`);
  return v;
}

function numbers(nc: NcDataset, v: NcVariable): number[] {
  if (typeof (v.data as ArrayLike<unknown>)[0] === 'string') throw new HydroReadError(nc.file, v.name, 'holds text where numbers were expected');
  const out = Array.from(v.data as ArrayLike<number>);
  const k = out.findIndex((x) => x === v.fillValue || isDefaultFill(x));
  if (k >= 0) throw new HydroReadError(nc.file, v.name, `holds the fill value ${out[k]} (a missing value, not data) at entry ${k}`);
  return out;
}

function strings(nc: NcDataset, v: NcVariable): string[] {
  const first = (v.data as ArrayLike<unknown>)[0];
  if (v.data.length > 0 && typeof first !== 'string') throw new HydroReadError(nc.file, v.name, 'holds numbers where DOF names were expected');
  return Array.from(v.data as readonly string[], (s) => s.replace(/\0+$/, '').trim());
}

function scalar(nc: NcDataset, name: string): number | null {
  const v = nc.variables.get(name);
  if (!v) return null;
  const x = numbers(nc, v);
  if (x.length !== 1) throw new HydroReadError(nc.file, name, `has ${x.length} values; one was expected`);
  return x[0];
}

/**
 * Capytaine names the DOFs of a multi-body data set 'BODY__Dof' (its `body_name` joins the bodies
 * with '+'). Seakeep reads one body per file for now: a file holding several is refused with a
 * message that says so and lists them (one body's prefixed names are read as its own).
 */
export function bodiesOf(names: readonly string[]): string[] {
  const bodies: string[] = [];
  for (const n of names) {
    const at = n.lastIndexOf('__');
    const body = at > 0 ? n.slice(0, at) : '';
    if (!bodies.includes(body)) bodies.push(body);
  }
  return bodies;
}

/** Index of each rigid-body DOF in a DOF coordinate, by name. */
function dofIndices(nc: NcDataset, dim: string): number[] {
  const v = need(nc, dim, 'the DOF names');
  const raw = strings(nc, v);
  if (raw.length !== nc.dimensions.get(dim)) {
    throw new HydroReadError(nc.file, dim, `has ${raw.length} names but the dimension has size ${nc.dimensions.get(dim)}`);
  }
  const bodies = bodiesOf(raw);
  if (bodies.length > 1) {
    const named = bodies.map((b) => b || '(unnamed)');
    throw new HydroReadError(nc.file, dim, `is a multi-body data set: ${bodies.length} bodies (${named.join(', ')}), ${raw.length} DOFs (${raw.slice(0, 8).join(', ')}${raw.length > 8 ? ', ...' : ''}); it is read as several bodies by a scenario with \`bodies\` naming them (bodies[i].hydro_body, docs/bodies.md), not as one vessel`);
  }
  const names = raw.map((s) => (s.lastIndexOf('__') > 0 ? s.slice(s.lastIndexOf('__') + 2) : s).toLowerCase());
  return DOF_NAMES.map((d) => {
    const i = names.indexOf(d);
    if (i < 0) throw new HydroReadError(nc.file, dim, `has no rigid-body DOF '${d}' (names: ${names.join(', ')})`);
    return i;
  });
}

function finiteOrThrow(nc: NcDataset, name: string, value: number, where: string): number {
  if (!Number.isFinite(value)) throw new HydroReadError(nc.file, name, `non-finite value ${value} at ${where}`);
  return value;
}

function matrix(nc: NcDataset, arr: NamedArray, name: string, inf: number[], rad: number[], extra: Selector, where: string): Float64Array {
  const m = new Float64Array(36);
  for (let i = 0; i < 6; i++) {
    for (let j = 0; j < 6; j++) {
      m[i * 6 + j] = finiteOrThrow(nc, name, arr.at({ ...extra, influenced_dof: inf[i], radiating_dof: rad[j] }), `${where}, influenced ${DOF_NAMES[i]}, radiating ${DOF_NAMES[j]}`);
    }
  }
  return m;
}

function point(nc: NcDataset, name: string): [number, number, number] | null {
  const v = nc.variables.get(name);
  if (!v) return null;
  const x = numbers(nc, v);
  if (x.length !== 3 || !x.every(Number.isFinite)) throw new HydroReadError(nc.file, name, `must be 3 finite coordinates, got [${x.join(', ')}]`);
  return [x[0], x[1], x[2]];
}

/** The Capytaine data set of one rigid body, checked, in Capytaine's own conventions. */
/**
 * The bodies of a Capytaine data set and, per body, the indices of its six rigid-body DOFs along
 * influenced_dof and radiating_dof, by name (BODY__Surge ... BODY__Yaw; a file of one body may
 * name them plainly).
 */
export function bodyDofs(nc: NcDataset): { names: string[]; influenced: number[][]; radiating: number[][] } {
  const list = (dim: string) => {
    const v = need(nc, dim, 'the DOF names');
    const raw = strings(nc, v);
    if (raw.length !== nc.dimensions.get(dim)) throw new HydroReadError(nc.file, dim, `has ${raw.length} names but the dimension has size ${nc.dimensions.get(dim)}`);
    return raw;
  };
  const inf = list('influenced_dof'), rad = list('radiating_dof');
  const names = bodiesOf(inf);
  const indices = (raw: string[], dim: string) => names.map((body) => DOF_NAMES.map((d) => {
    const i = raw.findIndex((s) => {
      const at = s.lastIndexOf('__');
      return (at > 0 ? s.slice(0, at) : '') === body && (at > 0 ? s.slice(at + 2) : s).toLowerCase() === d;
    });
    if (i < 0) throw new HydroReadError(nc.file, dim, `body '${body || '(unnamed)'}' has no rigid-body DOF '${d}' (names: ${raw.join(', ')})`);
    return i;
  }));
  return { names: names.map((b) => b || '(unnamed)'), influenced: indices(inf, 'influenced_dof'), radiating: indices(rad, 'radiating_dof') };
}

/**
 * The Capytaine data set of one rigid body, checked, in Capytaine's own conventions. With `dofs`,
 * the block of the given DOFs of a multi-body set (a body's own: influenced and radiating its
 * DOFs; a coupling block: influenced by one body's, radiating another's).
 */
export function capytaineFromNc(nc: NcDataset, dofs?: { readonly influenced: readonly number[]; readonly radiating: readonly number[]; readonly name?: string }): CapytaineConventionData {
  const warnings: ModelWarning[] = [];
  const omegaAll = numbers(nc, need(nc, 'omega', 'the radiation frequencies'));
  const inf = dofs ? [...dofs.influenced] : dofIndices(nc, 'influenced_dof');
  const rad = dofs ? [...dofs.radiating] : dofIndices(nc, 'radiating_dof');
  const nInfluenced = nc.dimensions.get('influenced_dof') ?? 0;
  if (nInfluenced > 6 && !dofs) warnings.push({ code: 'hydro.dofs.extra', message: `${nc.file}: ${nInfluenced - 6} DOFs besides the six rigid-body ones are ignored.` });

  const am = new NamedArray(nc.file, need(nc, 'added_mass', 'the added mass'), ['omega', 'influenced_dof', 'radiating_dof']);
  const bd = new NamedArray(nc.file, need(nc, 'radiation_damping', 'the radiation damping'), ['omega', 'influenced_dof', 'radiating_dof']);
  if (omegaAll.length !== am.v.shape[am.v.dims.indexOf('omega')]) throw new HydroReadError(nc.file, 'omega', `has ${omegaAll.length} values but added_mass has ${am.v.shape[am.v.dims.indexOf('omega')]} along omega`);

  // Finite frequencies in ascending order; omega = infinity gives A_inf; omega = 0 is not used.
  const finite = omegaAll.map((w, k) => ({ w, k })).filter(({ w }) => Number.isFinite(w) && w > 0).sort((a, b) => a.w - b.w);
  for (const w of omegaAll) if (Number.isNaN(w) || w < 0) throw new HydroReadError(nc.file, 'omega', `invalid frequency ${w} rad/s`);
  for (let i = 1; i < finite.length; i++) if (finite[i].w === finite[i - 1].w) throw new HydroReadError(nc.file, 'omega', `frequency ${finite[i].w} rad/s appears twice`);
  if (omegaAll.some((w) => w === 0)) warnings.push({ code: 'hydro.omega.zero', message: `${nc.file}: the omega = 0 entries are not used.` });
  if (finite.length < MIN_FREQUENCIES) throw new HydroReadError(nc.file, 'omega', `only ${finite.length} finite frequencies; at least ${MIN_FREQUENCIES} are needed to fit the radiation memory`);
  const kInf = omegaAll.findIndex((w) => w === Infinity);

  // Excitation: excitation_force, else diffraction + Froude-Krylov.
  const complexIndex = (() => {
    const c = nc.variables.get('complex');
    if (!c) return { re: 0, im: 1 };
    const names = strings(nc, c).map((s) => s.toLowerCase());
    const re = names.indexOf('re'), im = names.indexOf('im');
    if (re < 0 || im < 0) throw new HydroReadError(nc.file, 'complex', `must name 're' and 'im', got [${names.join(', ')}]`);
    return { re, im };
  })();
  const excitationDims = ['omega', 'wave_direction', 'influenced_dof', 'complex'];
  let parts: NamedArray[];
  if (nc.variables.has('excitation_force')) parts = [new NamedArray(nc.file, need(nc, 'excitation_force', ''), excitationDims)];
  else if (nc.variables.has('diffraction_force') && nc.variables.has('Froude_Krylov_force')) {
    parts = [new NamedArray(nc.file, need(nc, 'diffraction_force', ''), excitationDims), new NamedArray(nc.file, need(nc, 'Froude_Krylov_force', ''), excitationDims)];
  } else {
    throw new HydroReadError(nc.file, 'excitation_force', 'missing (and not both diffraction_force and Froude_Krylov_force)');
  }
  const exName = parts.length === 1 ? 'excitation_force' : 'diffraction_force + Froude_Krylov_force';
  const headings = numbers(nc, need(nc, 'wave_direction', 'the wave headings of the excitation'));
  for (const b of headings) if (!Number.isFinite(b)) throw new HydroReadError(nc.file, 'wave_direction', `non-finite heading ${b}`);
  // Capytaine's headings are radians; a file in degrees would be wrapped into nonsense silently.
  for (const [k, b] of headings.entries()) if (Math.abs(b) > 2 * Math.PI + 1e-6) throw new HydroReadError(nc.file, 'wave_direction', `heading ${b} (entry ${k}) is beyond one turn: headings are in radians (degrees given?)`);
  const nh = headings.length;

  // A frequency slice holding a non-finite value anywhere (BEM solvers write NaN where they failed,
  // typically the lowest frequencies) is left out with a warning naming it; the file is refused
  // only when too few frequencies remain to fit the radiation memory.
  const badIn = (k: number): string[] => {
    const bad: string[] = [];
    const scan = (name: string, arr: NamedArray) => {
      for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) {
        if (!Number.isFinite(arr.at({ omega: k, influenced_dof: inf[i], radiating_dof: rad[j] }))) { bad.push(name); return; }
      }
    };
    scan('added_mass', am);
    scan('radiation_damping', bd);
    if (Number.isFinite(omegaAll[k])) {
      outer: for (let ih = 0; ih < nh; ih++) for (let d = 0; d < 6; d++) for (const p of parts) {
        for (const c of [complexIndex.re, complexIndex.im]) {
          if (!Number.isFinite(p.at({ omega: k, wave_direction: ih, influenced_dof: inf[d], complex: c }))) { bad.push(exName); break outer; }
        }
      }
    }
    return bad;
  };
  const dropped: { w: number; vars: string[] }[] = [];
  const kept = finite.filter(({ w, k }) => {
    const bad = badIn(k);
    if (bad.length > 0) dropped.push({ w, vars: bad });
    return bad.length === 0;
  });
  if (dropped.length > 0) {
    const vars = [...new Set(dropped.flatMap((d) => d.vars))].join(', ');
    const list = dropped.map((d) => `${Number(d.w.toPrecision(6))}`).join(', ');
    if (kept.length < MIN_FREQUENCIES) {
      throw new HydroReadError(nc.file, 'omega', `${dropped.length} of ${finite.length} frequencies hold non-finite values (${vars}) at ${list} rad/s; only ${kept.length} finite frequencies remain, at least ${MIN_FREQUENCIES} are needed to fit the radiation memory`);
    }
    warnings.push({ code: 'hydro.nonfinite_frequencies_dropped', message: `${nc.file}: ${dropped.length} of ${finite.length} frequencies hold non-finite values (${vars}) and are left out: ${list} rad/s; ${kept.length} remain.` });
  }
  let kInfUsed = kInf;
  if (kInf >= 0 && badIn(kInf).length > 0) {
    kInfUsed = -1;
    warnings.push({ code: 'hydro.nonfinite_frequencies_dropped', message: `${nc.file}: the omega = infinity slice of added_mass holds non-finite values and is left out: A(infinity) is estimated instead.` });
  }
  const used = kept;
  const addedMass = used.map(({ w, k }) => matrix(nc, am, 'added_mass', inf, rad, { omega: k }, `omega ${w}`));
  const radiationDamping = used.map(({ w, k }) => matrix(nc, bd, 'radiation_damping', inf, rad, { omega: k }, `omega ${w}`));
  const addedMassInfinite = kInfUsed >= 0 ? matrix(nc, am, 'added_mass', inf, rad, { omega: kInfUsed }, 'omega inf') : null;

  const nw = used.length;
  const excitationRe = new Float64Array(nw * nh * 6);
  const excitationIm = new Float64Array(nw * nh * 6);
  used.forEach(({ w, k }, iw) => {
    for (let ih = 0; ih < nh; ih++) {
      for (let d = 0; d < 6; d++) {
        let re = 0, im = 0;
        for (const p of parts) {
          re += p.at({ omega: k, wave_direction: ih, influenced_dof: inf[d], complex: complexIndex.re });
          im += p.at({ omega: k, wave_direction: ih, influenced_dof: inf[d], complex: complexIndex.im });
        }
        const where = `omega ${w}, wave_direction ${headings[ih]}, ${DOF_NAMES[d]}`;
        excitationRe[(iw * nh + ih) * 6 + d] = finiteOrThrow(nc, exName, re, where);
        excitationIm[(iw * nh + ih) * 6 + d] = finiteOrThrow(nc, exName, im, where);
      }
    }
  });

  const optionalMatrix = (name: string): Float64Array | null => {
    const v = nc.variables.get(name);
    if (!v) return null;
    return matrix(nc, new NamedArray(nc.file, v, ['influenced_dof', 'radiating_dof']), name, inf, rad, {}, 'the matrix');
  };
  // Seakeep's hydro-solve without a mass writes the buoyancy terms only (Capytaine's convention for
  // a body without mass, docs/bem.md): such a matrix is not the body's restoring, so it is not used.
  const terms = nc.attributes?.get('hydrostatic_stiffness_terms');
  const buoyancyOnly = typeof terms === 'string' && terms.startsWith('buoyancy only');
  if (buoyancyOnly) warnings.push({ code: 'hydro.stiffness_buoyancy_only', message: `${nc.file}: hydrostatic_stiffness holds the buoyancy terms only (solved without a mass): not used; the restoring comes from the scenario's hull and loading.` });
  const rho = scalar(nc, 'rho');
  const g = scalar(nc, 'g');
  const depth = scalar(nc, 'water_depth');
  if (rho === null || g === null) warnings.push({ code: 'hydro.constants.default', message: `${nc.file}: no rho or g in the file; 1025 kg/m^3 and 9.81 m/s^2 assumed.` });
  const rhoValue = rho ?? 1025, gValue = g ?? 9.81;
  if (!(rhoValue > 0 && Number.isFinite(rhoValue))) throw new HydroReadError(nc.file, 'rho', `must be a positive density, got ${rhoValue}`);
  if (!(gValue > 0 && Number.isFinite(gValue))) throw new HydroReadError(nc.file, 'g', `must be positive, got ${gValue}`);
  const depthValue = depth === null ? Infinity : depth;
  if (!(depthValue > 0)) throw new HydroReadError(nc.file, 'water_depth', `must be positive or infinite, got ${depthValue}`);
  const dispMass = scalar(nc, 'disp_mass');
  const volume = dispMass === null ? null : dispMass / rhoValue;
  const draft = scalar(nc, 'draught');
  return {
    name: dofs?.name ?? nc.file,
    source: `Capytaine data set (${nc.format}) ${nc.file}`,
    rho: rhoValue,
    g: gValue,
    waterDepth_m: depthValue,
    rotationCentre_m: point(nc, 'rotation_center') ?? [0, 0, 0],
    omega: Float64Array.from(used, (f) => f.w),
    addedMass,
    radiationDamping,
    addedMassInfinite,
    excitationOmega: Float64Array.from(used, (f) => f.w),
    headings: Float64Array.from(headings),
    excitationRe,
    excitationIm,
    hydrostaticStiffness: buoyancyOnly ? null : optionalMatrix('hydrostatic_stiffness'),
    inertiaMatrix: optionalMatrix('inertia_matrix'),
    centreOfGravity_m: point(nc, 'center_of_mass'),
    displacedVolume_m3: volume !== null && Number.isFinite(volume) ? volume : null,
    draft_m: draft !== null && Number.isFinite(draft) ? draft : null,
    warnings,
  };
}

/**
 * The far-field mean drift form that Seakeep's BEM writes beside Capytaine's variables
 * (bem/dataset.ts driftVariables: seakeep_drift_rr, _q00, _q0n), in Capytaine's conventions, at the
 * frequencies where it is finite (not omega = 0 or infinity); null when the file has none (every
 * Capytaine file: Capytaine writes no Kochin functions).
 */
export function driftFormFromNc(nc: NcDataset): CapytaineDriftForm | null {
  const vrr = nc.variables.get('seakeep_drift_rr'), v00 = nc.variables.get('seakeep_drift_q00'), v0n = nc.variables.get('seakeep_drift_q0n');
  if (!vrr && !v00 && !v0n) return null;
  if (!vrr || !v00 || !v0n) throw new HydroReadError(nc.file, vrr ? (v00 ? 'seakeep_drift_q0n' : 'seakeep_drift_q00') : 'seakeep_drift_rr', 'missing: the drift form needs seakeep_drift_rr, seakeep_drift_q00 and seakeep_drift_q0n together');
  const omegaAll = numbers(nc, need(nc, 'omega', 'the frequencies of the drift form'));
  const headings = numbers(nc, need(nc, 'wave_direction', 'the headings of the drift form'));
  const nh = headings.length;
  const inf = dofIndices(nc, 'influenced_dof'), rad = dofIndices(nc, 'radiating_dof');
  const rr = new NamedArray(nc.file, vrr, ['complex', 'omega', 'drift_component', 'influenced_dof', 'radiating_dof']);
  const q00 = new NamedArray(nc.file, v00, ['omega', 'drift_component', 'wave_direction']);
  const q0n = new NamedArray(nc.file, v0n, ['complex', 'omega', 'drift_component', 'wave_direction', 'radiating_dof']);
  const c = nc.variables.get('complex');
  const names = c ? strings(nc, c).map((x) => x.toLowerCase()) : ['re', 'im'];
  const re = names.indexOf('re'), im = names.indexOf('im');
  if (re < 0 || im < 0) throw new HydroReadError(nc.file, 'complex', `must name 're' and 'im', got [${names.join(', ')}]`);
  type Slice = { w: number; rrRe: number[]; rrIm: number[]; q00: number[]; q0nRe: number[]; q0nIm: number[] };
  const slices: Slice[] = [];
  omegaAll.forEach((w, k) => {
    if (!(w > 0 && Number.isFinite(w))) return;
    const sl: Slice = { w, rrRe: [], rrIm: [], q00: [], q0nRe: [], q0nIm: [] };
    for (let d = 0; d < 3; d++) for (let m = 0; m < 6; m++) for (let n = 0; n < 6; n++) {
      sl.rrRe.push(rr.at({ complex: re, omega: k, drift_component: d, influenced_dof: inf[m], radiating_dof: rad[n] }));
      sl.rrIm.push(rr.at({ complex: im, omega: k, drift_component: d, influenced_dof: inf[m], radiating_dof: rad[n] }));
    }
    for (let d = 0; d < 3; d++) for (let h = 0; h < nh; h++) {
      sl.q00.push(q00.at({ omega: k, drift_component: d, wave_direction: h }));
      for (let n = 0; n < 6; n++) {
        sl.q0nRe.push(q0n.at({ complex: re, omega: k, drift_component: d, wave_direction: h, radiating_dof: rad[n] }));
        sl.q0nIm.push(q0n.at({ complex: im, omega: k, drift_component: d, wave_direction: h, radiating_dof: rad[n] }));
      }
    }
    const all = [...sl.rrRe, ...sl.rrIm, ...sl.q00, ...sl.q0nRe, ...sl.q0nIm];
    if (all.every((x) => Number.isFinite(x))) slices.push(sl);
  });
  if (slices.length === 0) return null;
  slices.sort((a, b) => a.w - b.w);
  const flat = (key: Exclude<keyof Slice, 'w'>) => Float64Array.from(slices.flatMap((sl) => sl[key]));
  return {
    source: `the far-field drift form in ${nc.file} (Seakeep BEM, Kochin functions of its sources)`,
    omega: Float64Array.from(slices, (sl) => sl.w),
    headings: Float64Array.from(headings),
    rrRe: flat('rrRe'), rrIm: flat('rrIm'), q00: flat('q00'), q0nRe: flat('q0nRe'), q0nIm: flat('q0nIm'),
  };
}
