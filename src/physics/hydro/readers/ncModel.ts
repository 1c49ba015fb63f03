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
  /**
   * The value that marks a missing entry: the variable's _FillValue, else NetCDF's default fill of
   * its type (9.969209968386869e36 for doubles); undefined for text or a NaN fill (NaN is refused as
   * non-finite anyway). A reader refuses it where a number is needed: it is not data.
   */
  readonly fillValue?: number;
}

/** NetCDF's default fill values by type (netcdf.h NC_FILL_*), used when a variable has no _FillValue. */
export const NETCDF_DEFAULT_FILL: Readonly<Record<string, number>> = {
  double: 9.969209968386869e36, float: Math.fround(9.969209968386869e36), int: -2147483647, short: -32767, byte: -127,
};

/** True for NetCDF's default fill of doubles and floats: never data, whatever _FillValue says. */
export function isDefaultFill(x: number): boolean {
  return x === NETCDF_DEFAULT_FILL.double || x === NETCDF_DEFAULT_FILL.float;
}

/** The fill value of a numeric variable from its _FillValue attribute (a number) and its type. */
export function fillValueOf(attribute: unknown, type: string): number | undefined {
  const v = Array.isArray(attribute) ? attribute[0] : attribute;
  if (typeof v === 'number') return Number.isNaN(v) ? undefined : v;
  if (typeof v === 'bigint') return Number(v);
  return NETCDF_DEFAULT_FILL[type];
}

export interface NcDataset {
  readonly file: string;
  readonly format: string;
  readonly variables: ReadonlyMap<string, NcVariable>;
  /** Size of each named dimension. */
  readonly dimensions: ReadonlyMap<string, number>;
  /** Global attributes (text or numbers), when the parser gives them. */
  readonly attributes?: ReadonlyMap<string, unknown>;
}
