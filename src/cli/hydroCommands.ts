/**
 * Hydrodynamic databases on the command line:
 *   hydro-info FILE[,FILE...]         JSON summary: DOFs, frequency and heading ranges, A_inf source,
 *                                     radiation-memory fit order and R^2 per pair, warnings
 *   --hydro FILE[,FILE...]            on the run, decay and rao commands (loadHydroOption)
 * One Capytaine NetCDF file, or WAMIT .1[,.3][,.hst][,.8|.9] files separated by commas. Each file's size is
 * checked (fs.stat) before it is read; the parsers are imported statically here (the CLI is
 * synchronous), dynamically in the worker.
 */
import { readFileSync, statSync } from 'node:fs';
import { basename } from 'node:path';
import type { HydroDatabase } from '../physics/hydro/database.ts';
import { checkHydroFileSize, HydroReadError, readHydroDatabaseWith, readHydroSetWith } from '../physics/hydro/readers/index.ts';
import type { MultiBodyDatabase } from '../physics/hydro/multiBody.ts';
import { readNetcdf4 } from '../physics/hydro/readers/hdf5.ts';
import { readNetcdf3 } from '../physics/hydro/readers/netcdf3.ts';
import { fitRadiation, fitSummary } from '../physics/hydro/radiationFit.ts';
import { summarizeDatabase } from '../physics/hydro/summary.ts';
import type { CliIo } from './io.ts';
import { jsonText } from '../physics/output/text.ts';
import { setPhase } from './failure.ts';

export const HYDRO_INFO_USAGE = 'usage: npm run simulate -- hydro-info FILE[,FILE...]   (Capytaine .nc, or WAMIT .1[,.3][,.hst][,.8|.9]; JSON on stdout)';

/** Reads and converts the database named by a --hydro value; throws HydroReadError. */
export function loadHydroOption(spec: string): HydroDatabase {
  return quietJsfive(() => readHydroDatabaseWith({ readNetcdf4, readNetcdf3 }, hydroFiles(spec)));
}

/**
 * The run command's --hydro: one body's database, or a multi-body Capytaine data set (its bodies
 * taken by a scenario's bodies[i].hydro_body); throws HydroReadError.
 */
export function loadHydroSetOption(spec: string): HydroDatabase | MultiBodyDatabase {
  return quietJsfive(() => readHydroSetWith({ readNetcdf4, readNetcdf3 }, hydroFiles(spec)));
}

function hydroFiles(spec: string): { name: string; bytes: Uint8Array }[] {
  const paths = spec.split(',').map((s) => s.trim()).filter((s) => s.length > 0);
  if (paths.length === 0) throw new HydroReadError('--hydro', null, 'needs a file name');
  const files = paths.map((path) => {
    let size: number;
    try { size = statSync(path).size; } catch (e) { throw new HydroReadError(path, null, `cannot be read: ${(e as Error).message}`); }
    checkHydroFileSize(path, size);
    return { name: basename(path), bytes: new Uint8Array(readFileSync(path)) };
  });
  return files;
}

/** jsfive reports attributes it does not decode (NetCDF4's REFERENCE_LIST, unused) on console.warn. */
export function quietJsfive<T>(f: () => T): T {
  const warn = console.warn;
  console.warn = (...a: unknown[]) => { if (!/^Attribute .* type not implemented/.test(String(a[0]))) warn(...a); };
  try { return f(); } finally { console.warn = warn; }
}

export function hydroInfoCommand(args: readonly string[], io: CliIo): number {
  if (args.includes('--help') || args.includes('-h')) { io.stdout(`${HYDRO_INFO_USAGE}\n`); return 0; }
  if (args.length !== 1) { io.stderr(`hydro-info: give one FILE or a comma-separated WAMIT set\n${HYDRO_INFO_USAGE}\n`); return 2; }
  let db: HydroDatabase;
  setPhase(`reading the hydrodynamic database ${args[0]}`);
  try {
    db = loadHydroOption(args[0]);
  } catch (e) {
    if (e instanceof HydroReadError) { io.stderr(`hydro-info: ${e.message}\n`); return 2; }
    throw e;
  }
  let fit: ReturnType<typeof fitRadiation>;
  setPhase(`fitting the radiation memory of ${db.name}`);
  try {
    fit = fitRadiation(db);
  } catch (e) {
    io.stderr(`hydro-info: ${db.name}: radiation-memory fit failed: ${(e as Error).message}\n`);
    return 2;
  }
  setPhase(`summarising ${db.name}`);
  const summary = summarizeDatabase(db, fitSummary(fit));
  io.stdout(jsonText(summary, 2) + '\n');
  for (const w of summary.warnings) io.stderr(`warning ${w.code}: ${w.message}\n`);
  return 0;
}
