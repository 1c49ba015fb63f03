/**
 * The part of a NetCDF data set (NetCDF3 or NetCDF4/HDF5) the Capytaine reader needs, whatever
 * library parsed it: variables with their dimension NAMES, shape and data in C (row-major) order.
 */
export interface NcVariable {
  readonly name: string;
  /** Dimension names, outermost first. */
  readonly dims: readonly string[];
  readonly shape: readonly number[];
  /** Numbers (row-major) or strings (one per element of the string dimensions). */
  readonly data: ArrayLike<number> | readonly string[];
}

export interface NcDataset {
  readonly file: string;
  readonly format: string;
  readonly variables: ReadonlyMap<string, NcVariable>;
  /** Size of each named dimension. */
  readonly dimensions: ReadonlyMap<string, number>;
}
