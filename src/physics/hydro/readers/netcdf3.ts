/**
 * NetCDF3 files (classic CDF\x01 and 64-bit offset CDF\x02, as older Capytaine versions wrote and
 * many public repositories hold) through netcdfjs. Strings are char arrays whose LAST dimension is
 * the string length: they become one string per element of the other dimensions.
 */
import { NetCDFReader } from 'netcdfjs';
import { HydroReadError } from './errors.ts';
import { fillValueOf, type NcDataset, type NcVariable } from './ncModel.ts';
import { checkDeclaredDimension, UnpackBudget } from './unpackLimits.ts';

/** Bytes of one value of each NetCDF3 type. */
const TYPE_BYTES: Readonly<Record<string, number>> = { byte: 1, char: 1, short: 2, int: 4, float: 4, double: 8 };

export function readNetcdf3(file: string, bytes: Uint8Array): NcDataset {
  let reader: NetCDFReader;
  try {
    reader = new NetCDFReader(bytes);
  } catch (e) {
    throw new HydroReadError(file, null, `not a readable NetCDF3 file (truncated or corrupt): ${(e as Error).message}`);
  }
  // The record (unlimited) dimension's length is the header's record count.
  const records = reader.header.recordDimension;
  const dimList = reader.dimensions.map((d, id) => (id === records.id ? { name: d.name, size: records.length } : d));
  const dimensions = new Map<string, number>(dimList.map((d) => [d.name, d.size]));
  // What the header declares, before any value is read or any array made for it: a header may
  // claim 2^31 - 1 frequencies in a file of a few bytes.
  for (const d of dimList) checkDeclaredDimension(file, d.name, d.size);
  const budget = new UnpackBudget(file);
  for (const v of reader.variables) {
    const shape = (v.dimensions as number[]).map((id) => dimList[id]?.size ?? 0);
    budget.take(v.name, shape, TYPE_BYTES[v.type] ?? 8);
  }
  const variables = new Map<string, NcVariable>();
  for (const v of reader.variables) {
    const dimIds = v.dimensions as number[];
    const dims = dimIds.map((id) => {
      const d = dimList[id];
      if (!d) throw new HydroReadError(file, v.name, `refers to dimension id ${id}, which the header lacks`);
      return d.name;
    });
    const shape = dims.map((d) => dimensions.get(d) ?? 0);
    let raw: (string | number | number[])[];
    try {
      raw = reader.getDataVariable(v.name);
    } catch (e) {
      throw new HydroReadError(file, v.name, `data unreadable (truncated or corrupt): ${(e as Error).message}`);
    }
    if (v.type === 'char') {
      const width = shape.length > 0 ? shape[shape.length - 1] : 0;
      const count = shape.slice(0, -1).reduce((a, b) => a * b, 1);
      if (raw.length < count * width) throw new HydroReadError(file, v.name, `holds ${raw.length} characters where ${count} x ${width} are needed (truncated)`);
      const data: string[] = [];
      for (let k = 0; k < count; k++) data.push(raw.slice(k * width, (k + 1) * width).join('').replace(/\0+$/, ''));
      variables.set(v.name, { name: v.name, dims: dims.slice(0, -1), shape: shape.slice(0, -1), data });
    } else {
      const n = shape.reduce((a, b) => a * b, 1);
      const data = new Float64Array(n);
      if (raw.length < n) throw new HydroReadError(file, v.name, `holds ${raw.length} values where its dimensions need ${n} (truncated)`);
      for (let k = 0; k < n; k++) data[k] = Number(raw[k]);
      const fill = (v.attributes as { name: string; value: unknown }[]).find((a) => a.name === '_FillValue');
      variables.set(v.name, { name: v.name, dims, shape, data, fillValue: fillValueOf(fill?.value, v.type) });
    }
  }
  const attributes = new Map<string, unknown>((reader.globalAttributes ?? []).map((a) => [a.name, a.value]));
  return { file, format: reader.version === 'classic format' ? 'NetCDF3 classic' : 'NetCDF3 64-bit offset', variables, dimensions, attributes };
}
