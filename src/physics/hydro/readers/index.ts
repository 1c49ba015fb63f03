/**
 * Reading hydrodynamic databases: one Capytaine NetCDF file (NetCDF4/HDF5 or NetCDF3), or a set of
 * WAMIT files (.1 and optionally .3 and .hst). The format is found from the first bytes, never the
 * name; the size is checked before anything is parsed; the heavy parsers (jsfive, netcdfjs) are
 * loaded only when a file of theirs is opened. Pure: usable in the worker and in Node.
 */
import type { HydroDatabase } from '../database.ts';
import { toHydroDatabase, type ConversionOptions } from '../convention.ts';
import { capytaineFromNc } from './capytaine.ts';
import { checkHydroFileSize, HydroReadError } from './errors.ts';
import { sniffFormat, type HydroFormat } from './sniff.ts';
import { readWamit, type WamitOptions } from './wamit.ts';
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
      throw new HydroReadError(f.name, null, 'format not recognised from its first bytes: expected a Capytaine NetCDF file (HDF5 \\x89HDF or NetCDF3 CDF\\x01/CDF\\x02) or WAMIT .1/.3/.hst numeric text');
    }
  }
  const netcdf = typed.filter((f) => f.format === 'hdf5' || f.format === 'netcdf3');
  if (netcdf.length > 0) {
    if (typed.length > 1) throw new HydroReadError(typed.map((f) => f.name).join(', '), null, 'give one Capytaine NetCDF file alone (WAMIT files are the ones that come as a set)');
    const f = netcdf[0];
    if (!parsers) throw new HydroReadError(f.name, null, 'the NetCDF parsers were not loaded');
    const nc = f.format === 'hdf5' ? parsers.readNetcdf4(f.name, f.bytes) : parsers.readNetcdf3(f.name, f.bytes);
    const db = toHydroDatabase(capytaineFromNc(nc), options);
    return checked(db, capytaineNames(f.name, db.addedMassInfiniteSource));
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
  return checked(db, wamitNames(radiation.name, excitation?.name ?? null, hydrostatics?.name ?? null));
}

/** The database after its physical checks (physicalChecks.ts): refused, or with their warnings added. */
function checked(db: HydroDatabase, names: HydroVariableNames): HydroDatabase {
  const warnings = checkHydroPhysics(db, names);
  return warnings.length ? { ...db, warnings: [...db.warnings, ...warnings] } : db;
}
