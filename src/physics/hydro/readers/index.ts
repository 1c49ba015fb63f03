/**
 * Reading hydrodynamic databases: one Capytaine NetCDF file (NetCDF4/HDF5 or NetCDF3), or a set of
 * WAMIT files (.1 and optionally .3, .hst and a mean drift .8 or .9). The format is found from the first bytes, never the
 * name; the size is checked before anything is parsed; the heavy parsers (jsfive, netcdfjs) are
 * loaded only when a file of theirs is opened. Pure: usable in the worker and in Node.
 */
import type { HydroDatabase } from '../database.ts';
import { driftFormToSeakeep, driftTableToSeakeep, toHydroDatabase, type ConversionOptions } from '../convention.ts';
import { bodyDofs, capytaineFromNc, driftFormFromNc } from './capytaine.ts';
import { estimateAddedMassInfinite, matrixToNed } from '../convention.ts';
import type { CouplingBlock, MultiBodyDatabase } from '../multiBody.ts';
import type { ModelWarning } from '../../body/forceModel.ts';
import { checkHydroFileSize, HydroReadError } from './errors.ts';
import { sniffFormat, type HydroFormat } from './sniff.ts';
import { readWamit, readWamitDrift, type WamitOptions } from './wamit.ts';
import type { NcDataset } from './ncModel.ts';
import { capytaineNames, checkHydroPhysics, wamitNames, type HydroVariableNames } from '../physicalChecks.ts';

export { checkHydroFileSize, HydroReadError, MAX_HYDRO_FILE_BYTES } from './errors.ts';
export { sniffFormat, type HydroFormat } from './sniff.ts';

export interface HydroFileInput {
  readonly name: string;
  /** File contents; a string is taken as (ASCII) text. */
  readonly bytes: Uint8Array | string;
}

export interface ReadOptions extends WamitOptions, ConversionOptions {}

function toBytes(input: Uint8Array | string): Uint8Array {
  if (typeof input !== 'string') return input;
  const out = new Uint8Array(input.length);
  for (let i = 0; i < input.length; i++) out[i] = input.charCodeAt(i) & 0xff;
  return out;
}

/** The NetCDF parsers (jsfive, netcdfjs wrappers): heavy, so loaded on demand. */
export interface NetcdfParsers {
  readonly readNetcdf4: (file: string, bytes: Uint8Array) => NcDataset;
  readonly readNetcdf3: (file: string, bytes: Uint8Array) => NcDataset;
}

export async function loadNetcdfParsers(): Promise<NetcdfParsers> {
  const [h, n] = await Promise.all([import('./hdf5.ts'), import('./netcdf3.ts')]);
  return { readNetcdf4: h.readNetcdf4, readNetcdf3: n.readNetcdf3 };
}

/** The database in a file or set of files, in Seakeep's conventions; throws HydroReadError. */
export async function readHydroDatabase(files: readonly HydroFileInput[], options: ReadOptions = {}): Promise<HydroDatabase> {
  const needsNetcdf = files.some((f) => typeof f.bytes !== 'string' && ['hdf5', 'netcdf3'].includes(sniffFormat(f.bytes)));
  const parsers = needsNetcdf ? await loadNetcdfParsers() : null;
  return readHydroDatabaseWith(parsers, files, options);
}

/**
 * A multi-body Capytaine data set (DOFs named BODY__Dof) as every body's own database and the
 * coupling blocks between them (hydro/multiBody.ts), each converted as a lone body's (per body:
 * S = diag(1, -1, -1, 1, -1, -1) on both sides of a block). A(infinity) of a block the file lacks
 * is estimated as a lone body's (Ogilvie, estimateAddedMassInfinite). Every block must keep the
 * same frequencies (a frequency left out of one for non-finite values is refused).
 */
export function multiBodyFromNc(nc: NcDataset, options: ConversionOptions = {}): MultiBodyDatabase {
  const dofs = bodyDofs(nc);
  const n = dofs.names.length;
  const bodies = dofs.names.map((name, b) => toHydroDatabase(capytaineFromNc(nc, { influenced: dofs.influenced[b], radiating: dofs.radiating[b], name: `${nc.file} (${name})` }), options));
  const omega = bodies[0].omega;
  const same = (a: Float64Array) => a.length === omega.length && a.every((w, k) => w === omega[k]);
  for (let b = 1; b < n; b++) {
    if (!same(bodies[b].omega)) throw new HydroReadError(nc.file, 'omega', `the bodies keep different frequencies (${dofs.names[0]}: ${omega.length}, ${dofs.names[b]}: ${bodies[b].omega.length}): a frequency left out for non-finite values in one body's block cannot be used for the others'`);
  }
  const coupling: CouplingBlock[] = [];
  for (let row = 0; row < n; row++) {
    for (let col = 0; col < n; col++) {
      if (row === col) continue;
      const raw = capytaineFromNc(nc, { influenced: dofs.influenced[row], radiating: dofs.radiating[col], name: `${nc.file} (${dofs.names[row]} from ${dofs.names[col]})` });
      if (!same(raw.omega)) throw new HydroReadError(nc.file, 'omega', `the coupling block ${dofs.names[row]} / ${dofs.names[col]} keeps other frequencies than the bodies' (non-finite values in it)`);
      const addedMass = raw.addedMass.map(matrixToNed), radiationDamping = raw.radiationDamping.map(matrixToNed);
      const addedMassInfinite = raw.addedMassInfinite ? matrixToNed(raw.addedMassInfinite) : estimateAddedMassInfinite(raw.omega, addedMass, radiationDamping);
      coupling.push({ row, col, addedMass, radiationDamping, addedMassInfinite });
    }
  }
  return { name: nc.file, source: `Capytaine multi-body data set (${nc.format}) ${nc.file}: ${dofs.names.join(', ')}`, bodyNames: dofs.names, bodies, coupling };
}

/** One file as a lone body's database, or, for a multi-body Capytaine set, as a MultiBodyDatabase (synchronous; parsers given). */
export function readHydroSetWith(parsers: NetcdfParsers | null, files: readonly HydroFileInput[], options: ReadOptions = {}): HydroDatabase | MultiBodyDatabase {
  if (files.length === 1 && parsers) {
    const bytes = toBytes(files[0].bytes);
    checkHydroFileSize(files[0].name, bytes.length);
    const format = sniffFormat(bytes);
    if (format === 'hdf5' || format === 'netcdf3') {
      const nc = format === 'hdf5' ? parsers.readNetcdf4(files[0].name, bytes) : parsers.readNetcdf3(files[0].name, bytes);
      if (bodyDofs(nc).names.length > 1) return multiBodyFromNc(nc, options);
    }
  }
  return readHydroDatabaseWith(parsers, files, options);
}

/** Synchronous form, with the parsers given (the CLI imports them statically). */
export function readHydroDatabaseWith(parsers: NetcdfParsers | null, files: readonly HydroFileInput[], options: ReadOptions = {}): HydroDatabase {
  if (files.length === 0) throw new HydroReadError('(no file)', null, 'no file given');
  const typed = files.map((f) => {
    const bytes = toBytes(f.bytes);
    checkHydroFileSize(f.name, bytes.length);
    return { name: f.name, bytes, format: sniffFormat(bytes) as HydroFormat };
  });
  for (const f of typed) {
    if (f.format === 'unknown') {
      throw new HydroReadError(f.name, null, 'format not recognised from its first bytes: expected a Capytaine NetCDF file (HDF5 \\x89HDF or NetCDF3 CDF\\x01/CDF\\x02) or WAMIT .1/.3/.hst/.8/.9 numeric text');
    }
  }
  const netcdf = typed.filter((f) => f.format === 'hdf5' || f.format === 'netcdf3');
  if (netcdf.length > 0) {
    if (typed.length > 1) throw new HydroReadError(typed.map((f) => f.name).join(', '), null, 'give one Capytaine NetCDF file alone (WAMIT files are the ones that come as a set)');
    const f = netcdf[0];
    if (!parsers) throw new HydroReadError(f.name, null, 'the NetCDF parsers were not loaded');
    const nc = f.format === 'hdf5' ? parsers.readNetcdf4(f.name, f.bytes) : parsers.readNetcdf3(f.name, f.bytes);
    const db = toHydroDatabase(capytaineFromNc(nc), options);
    const drift = driftFormFromNc(nc);
    return checked(drift ? { ...db, meanDrift: driftFormToSeakeep(drift, options) } : db, capytaineNames(f.name, db.addedMassInfiniteSource));
  }
  const pick = (format: HydroFormat, label: string, required: boolean) => {
    const found = typed.filter((f) => f.format === format);
    if (found.length > 1) throw new HydroReadError(found.map((f) => f.name).join(', '), null, `more than one WAMIT ${label} file`);
    if (required && found.length === 0) throw new HydroReadError(typed.map((f) => f.name).join(', '), null, `no WAMIT ${label} file (radiation coefficients, PER I J A B) among them`);
    return found[0] ?? null;
  };
  const radiation = pick('wamit-1', '.1', true)!;
  const excitation = pick('wamit-3', '.3', false), hydrostatics = pick('wamit-hst', '.hst', false);
  const db = toHydroDatabase(readWamit({ radiation, excitation, hydrostatics }, options), options);
  const drift = pickDrift(typed.filter((f) => f.format === 'wamit-drift'));
  const withDrift = drift ? withWamitDrift(db, drift, options) : db;
  return checked(withDrift, wamitNames(radiation.name, excitation?.name ?? null, hydrostatics?.name ?? null));
}

/**
 * The mean drift file of a WAMIT set: .8 (momentum conservation, far field) before .9 (pressure
 * integration) when both are given, as the far-field one is the more accurate for surge, sway and
 * yaw; two of one kind are refused.
 */
function pickDrift(found: readonly { name: string; bytes: Uint8Array }[]): { name: string; bytes: Uint8Array; other: string | null } | null {
  if (found.length === 0) return null;
  const eight = found.filter((f) => /\.8$/.test(f.name)), nine = found.filter((f) => !/\.8$/.test(f.name));
  if (eight.length > 1 || nine.length > 1) throw new HydroReadError(found.map((f) => f.name).join(', '), null, 'more than one WAMIT mean drift file of a kind (.8 momentum conservation, .9 pressure integration): give one of each at most');
  const chosen = eight[0] ?? nine[0];
  return { ...chosen, other: eight.length && nine.length ? nine[0].name : null };
}

/** The database with the WAMIT mean drift table (Seakeep's conventions), its reader's warnings added. */
function withWamitDrift(db: HydroDatabase, file: { name: string; bytes: Uint8Array; other: string | null }, options: WamitOptions): HydroDatabase {
  const warnings: ModelWarning[] = [];
  const raw = readWamitDrift(file, options, warnings);
  if (file.other) warnings.push({ code: 'hydro.wamit.drift_choice', message: `${file.name} (momentum conservation) is used for the mean drift; ${file.other} (pressure integration) is not.` });
  return { ...db, meanDrift: driftTableToSeakeep(raw), warnings: [...db.warnings, ...warnings] };
}

/** The database after its physical checks (physicalChecks.ts): refused, or with their warnings added. */
function checked(db: HydroDatabase, names: HydroVariableNames): HydroDatabase {
  const warnings = checkHydroPhysics(db, names);
  return warnings.length ? { ...db, warnings: [...db.warnings, ...warnings] } : db;
}
