import { MAX_HYDRO_FILE_BYTES } from '../../scenario/limits.ts';

/** Refusals of a hydrodynamic file: each names the file, the variable (when there is one) and what is wrong. */
export class HydroReadError extends Error {
  constructor(
    readonly file: string,
    readonly variable: string | null,
    readonly problem: string,
  ) {
    super(`${file}${variable ? `: ${variable}` : ''}: ${problem}`);
    this.name = 'HydroReadError';
  }
}

// Largest file accepted, in the limits table of docs/robustness.md. A Capytaine file of one body
// with 200 frequencies and 36 headings is ~2 MB; 64 MiB leaves room for generalised modes.
export { MAX_HYDRO_FILE_BYTES };

/** Fewest finite frequencies a database may have (a radiation fit and Ogilvie's A_inf need a spread). */
export const MIN_FREQUENCIES = 8;

/** Refuses a file by its size alone (call before reading it whole, e.g. from fs.stat or File.size). */
export function checkHydroFileSize(name: string, size: number): void {
  if (size > MAX_HYDRO_FILE_BYTES) {
    throw new HydroReadError(name, null, `${size} bytes is above the ${MAX_HYDRO_FILE_BYTES} byte (${MAX_HYDRO_FILE_BYTES / 1048576} MiB) limit for a hydrodynamic database`);
  }
  if (size === 0) throw new HydroReadError(name, null, 'is empty');
}
