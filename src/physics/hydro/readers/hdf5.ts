/**
 * NetCDF4 (HDF5) files through jsfive, a pure-JS HDF5 reader. NetCDF4 stores each dimension as a
 * "dimension scale" data set with an integer `_Netcdf4Dimid`; each variable lists its dimension
 * ids, outermost first, in `_Netcdf4Coordinates`. Axes are resolved from those, by name, never
 * from the position the writer happened to use.
 */
import * as hdf5 from 'jsfive';
import { HydroReadError } from './errors.ts';
import type { NcDataset, NcVariable } from './ncModel.ts';

function text(v: unknown): string {
  return typeof v === 'string' ? v.replace(/\0+$/, '') : '';
}

function ids(v: unknown): number[] | null {
  if (typeof v === 'number') return [v];
  if (v && typeof (v as ArrayLike<unknown>).length === 'number') {
    const out = Array.from(v as ArrayLike<unknown>, Number);
    return out.every(Number.isInteger) ? out : null;
  }
  return null;
}

export function readNetcdf4(file: string, bytes: Uint8Array): NcDataset {
  let root: hdf5.File;
  try {
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
    root = new hdf5.File(buffer, file);
  } catch (e) {
    throw new HydroReadError(file, null, `not a readable HDF5/NetCDF4 file (truncated or corrupt): ${(e as Error).message}`);
  }
  type Raw = { name: string; ds: hdf5.Dataset; attrs: Record<string, unknown> };
  const raws: Raw[] = [];
  try {
    for (const key of root.keys) {
      const item = root.get(key);
      if (item && 'shape' in item) raws.push({ name: key, ds: item as hdf5.Dataset, attrs: (item as hdf5.Dataset).attrs });
    }
  } catch (e) {
    throw new HydroReadError(file, null, `HDF5 structure unreadable (truncated or corrupt): ${(e as Error).message}`);
  }
  const dimName = new Map<number, string>();
  const dimensions = new Map<string, number>();
  for (const r of raws) {
    if (text(r.attrs.CLASS) === 'DIMENSION_SCALE') {
      const id = ids(r.attrs._Netcdf4Dimid);
      if (id && id.length === 1) dimName.set(id[0], r.name);
      dimensions.set(r.name, r.ds.shape[0] ?? 0);
    }
  }
  const variables = new Map<string, NcVariable>();
  for (const r of raws) {
    const shape = [...r.ds.shape];
    let dims: string[];
    const coords = ids(r.attrs._Netcdf4Coordinates);
    if (coords) {
      dims = coords.map((id) => {
        const name = dimName.get(id);
        if (name === undefined) throw new HydroReadError(file, r.name, `refers to dimension id ${id}, which no dimension scale has`);
        return name;
      });
    } else if (text(r.attrs.CLASS) === 'DIMENSION_SCALE') {
      dims = [r.name];
    } else if (shape.length === 0) {
      dims = [];
    } else {
      // No _Netcdf4Coordinates: accept only a 1-D variable whose size matches exactly one dimension.
      const match = [...dimensions].filter(([, n]) => shape.length === 1 && n === shape[0]);
      if (match.length !== 1) {
        // Not needed by the reader unless it is a Capytaine variable; those are checked when used.
        continue;
      }
      dims = [match[0][0]];
    }
    if (dims.length !== shape.length) throw new HydroReadError(file, r.name, `has ${shape.length} axes but lists ${dims.length} dimensions`);
    dims.forEach((d, i) => {
      const n = dimensions.get(d);
      if (n !== undefined && n !== shape[i]) throw new HydroReadError(file, r.name, `axis '${d}' has size ${shape[i]} but the dimension has size ${n}`);
    });
    let data: ArrayLike<number> | string[];
    try {
      const value = r.ds.value;
      const arr = Array.from(value as ArrayLike<unknown>);
      data = arr.length > 0 && typeof arr[0] === 'string' ? (arr as string[]) : (arr.map((x) => (x === null ? NaN : Number(x))) as number[]);
    } catch (e) {
      throw new HydroReadError(file, r.name, `data unreadable (truncated or corrupt): ${(e as Error).message}`);
    }
    variables.set(r.name, { name: r.name, dims, shape, data });
  }
  return { file, format: 'NetCDF4/HDF5', variables, dimensions };
}
