/**
 * Bounded unpacking of hydrodynamic files: what a file DECLARES (dimension sizes, variable shapes,
 * chunk layouts) is checked against the stated limits (scenario/limits.ts) before any value is
 * decompressed or any array is allocated for it, so that no file, however small and however
 * compressed, makes a reader hold more than MAX_HYDRO_UNPACKED_BYTES of values. The same rules
 * for NetCDF4/HDF5, NetCDF3 and WAMIT.
 */
import {
  MAX_HYDRO_DOFS, MAX_HYDRO_FREQUENCIES, MAX_HYDRO_HEADINGS, MAX_HYDRO_UNPACKED_BYTES, sizeText,
} from '../../scenario/limits.ts';
import { HydroReadError } from './errors.ts';

/** The limit on a named dimension (Capytaine's names), or null for any other dimension. */
export function dimensionLimit(name: string): { limit: number; what: string; constant: string } | null {
  if (name === 'omega') return { limit: MAX_HYDRO_FREQUENCIES, what: 'frequencies', constant: 'MAX_HYDRO_FREQUENCIES' };
  if (name === 'wave_direction') return { limit: MAX_HYDRO_HEADINGS, what: 'headings', constant: 'MAX_HYDRO_HEADINGS' };
  if (name === 'influenced_dof' || name === 'radiating_dof') return { limit: MAX_HYDRO_DOFS, what: 'DOFs', constant: 'MAX_HYDRO_DOFS' };
  return null;
}

/** Refuses a declared dimension size beyond its limit (or not a whole number). */
export function checkDeclaredDimension(file: string, name: string, size: number): void {
  if (!(Number.isSafeInteger(size) && size >= 0)) throw new HydroReadError(file, name, `declares a dimension of size ${size}, which is not a size`);
  const l = dimensionLimit(name);
  if (l && size > l.limit) {
    throw new HydroReadError(file, name, `declares ${size} ${l.what}, beyond the limit of ${l.limit} (${l.constant}); nothing was unpacked`);
  }
}

/** Counts the bytes a file's variables will take once unpacked, refusing beyond the limit. */
export class UnpackBudget {
  private used = 0;
  constructor(private readonly file: string, readonly limit = MAX_HYDRO_UNPACKED_BYTES) {}

  /** Takes `elements` x `itemBytes` for a variable of this shape; throws HydroReadError beyond the limit. */
  take(variable: string, shape: readonly number[], itemBytes: number): number {
    let elements = 1;
    for (const d of shape) {
      if (!(Number.isSafeInteger(d) && d >= 0)) throw new HydroReadError(this.file, variable, `declares an axis of size ${d}, which is not a size`);
      elements *= d;
    }
    const bytes = elements * itemBytes;
    if (!(bytes <= this.limit - this.used)) {
      throw new HydroReadError(this.file, variable, `declares ${shape.join(' x ')} values (${sizeText(bytes)} once unpacked${this.used > 0 ? `, ${sizeText(this.used + bytes)} with the variables before it` : ''}), beyond the limit of ${sizeText(this.limit)} (MAX_HYDRO_UNPACKED_BYTES) for a hydrodynamic database; nothing more was unpacked`);
    }
    this.used += bytes;
    return bytes;
  }

  get usedBytes(): number { return this.used; }
}
