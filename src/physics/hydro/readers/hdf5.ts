/**
 * NetCDF4 (HDF5) files through jsfive, a pure-JS HDF5 reader. NetCDF4 stores each dimension as a
 * "dimension scale" data set with an integer `_Netcdf4Dimid`; each variable lists its dimension
 * ids, outermost first, in `_Netcdf4Coordinates`. Axes are resolved from those, by name, never
 * from the position the writer happened to use.
 *
 * Bounded unpacking (unpackLimits.ts): the objects' header sizes, every dimension and every
 * variable's declared shape, chunk shape and chunk count are checked against the stated limits
 * before any value is read; the deflate filter inflates a chunk at most to its declared size (a
 * zlib stream that would give more is refused), so a small file declaring a million frequencies
 * is refused in milliseconds instead of unpacking gigabytes.
 */
import * as hdf5 from 'jsfive';
import { Inflate } from 'pako/lib/inflate.js';
import { sizeText } from '../../scenario/limits.ts';
import { HydroReadError } from './errors.ts';
import { fillValueOf, type NcDataset, type NcVariable } from './ncModel.ts';
import { checkDeclaredDimension, UnpackBudget } from './unpackLimits.ts';
import { checkHdf5Groups } from './hdf5Groups.ts';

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

/** Objects (variables, dimensions) a file may hold: Capytaine writes about 30. */
const MAX_OBJECTS = 1024;
/** Largest object header (netCDF's are a few kB). */
const MAX_OBJECT_HEADER_BYTES = 1024 * 1024;
/** Largest chunk, when larger than its variable (netCDF's default chunks are at most 4 MiB). */
const MAX_CHUNK_BYTES = 4 * 1024 * 1024;

/** What jsfive keeps of an object, read here without reading its values. */
interface DataObjectsInternals {
  _get_chunk_params(): void;
  readonly _chunks: readonly number[] | null;
  readonly _chunk_address: number | bigint | null;
  readonly _chunk_dims: number | null;
}

class InflateLimit extends Error {}

/** Bytes the current chunk may inflate to (set before each variable's values are read). */
let inflateLimit = 0;

/** jsfive's deflate filter, bounded: a chunk inflates at most to its declared size. */
function boundedInflate(buf: ArrayBuffer): ArrayBuffer {
  const limit = inflateLimit;
  const inflator = new Inflate();
  const parts: Uint8Array[] = [];
  let total = 0;
  inflator.onData = (chunk: Uint8Array) => {
    total += chunk.length;
    if (total > limit) throw new InflateLimit(`a compressed chunk inflates to more than its declared ${sizeText(limit)}`);
    parts.push(chunk.slice());
  };
  inflator.push(new Uint8Array(buf), true);
  if (inflator.err) throw new Error(`zlib: ${inflator.msg}`);
  const out = new Uint8Array(total);
  let o = 0;
  for (const p of parts) { out.set(p, o); o += p.length; }
  return out.buffer;
}
hdf5.Filters.set(1, boundedInflate);

/** Bytes of one element of a jsfive dtype ('<f8', '>i4', 'S5'; variable-length: 16 in the file). */
function itemBytes(dtype: unknown): number {
  if (typeof dtype === 'string') {
    const m = /(\d+)$/.exec(dtype);
    if (m) return Math.max(1, Number(m[1]));
  }
  return 16;
}

const u64 = (view: DataView, at: number) => Number(view.getBigUint64(at, true));

/** The chunk-0 size an object header declares (version 1 or 2), or null when it is neither. */
function objectHeaderBytes(view: DataView, at: number): number | null {
  if (at < 0 || at + 16 > view.byteLength) return null;
  if (view.getUint8(at) === 1) return view.getUint32(at + 8, true);
  if (view.getUint32(at, true) === 0x5244484f) { // 'OHDR'
    const flags = view.getUint8(at + 5);
    let o = at + 6 + (flags & 0x20 ? 16 : 0) + (flags & 0x10 ? 4 : 0);
    const width = 1 << (flags & 3);
    if (o + width > view.byteLength) return null;
    let size = 0;
    for (let k = width - 1; k >= 0; k--) size = size * 256 + view.getUint8(o + k);
    o += width;
    return size;
  }
  return null;
}

/**
 * Entries of a raw-data chunk B-tree (version 1, type 1), walked without reading any chunk:
 * refused when it revisits a node, its levels do not fall by one, or it lists more chunks than
 * the variable has (`most`).
 */
function countChunkEntries(file: string, variable: string, view: DataView, root: number, dims: number, most: number): number {
  const seen = new Set<number>();
  let level: number[] = [root], depth = -1, entries = 0;
  while (level.length > 0) {
    const next: number[] = [];
    for (const at of level) {
      if (seen.has(at)) throw new HydroReadError(file, variable, 'its chunk index refers to one node twice (a corrupt or hostile file)');
      seen.add(at);
      if (!(at >= 0 && at + 24 <= view.byteLength) || view.getUint32(at, true) !== 0x45455254) throw new HydroReadError(file, variable, 'its chunk index is not a B-tree node (truncated or corrupt)');
      const nodeLevel = view.getUint8(at + 5), used = view.getUint16(at + 6, true);
      if (depth < 0) depth = nodeLevel;
      else if (nodeLevel !== depth) throw new HydroReadError(file, variable, 'its chunk index has inconsistent levels (a corrupt or hostile file)');
      const keyBytes = 8 + 8 * dims;
      if (at + 24 + used * (keyBytes + 8) > view.byteLength) throw new HydroReadError(file, variable, 'its chunk index runs past the end of the file (truncated)');
      if (nodeLevel === 0) {
        entries += used;
        if (entries > most) throw new HydroReadError(file, variable, `its chunk index lists more than the ${most} chunks its shape holds (a decompression bomb?); nothing was unpacked`);
      } else {
        for (let k = 0; k < used; k++) next.push(u64(view, at + 24 + k * (keyBytes + 8) + keyBytes));
        if (seen.size + next.length > 2 * most + 64) throw new HydroReadError(file, variable, 'its chunk index has more nodes than its chunks need (a corrupt or hostile file)');
      }
    }
    level = next;
    depth--;
  }
  return entries;
}

export function readNetcdf4(file: string, bytes: Uint8Array): NcDataset {
  // The group structure bounded before jsfive walks it (hdf5Groups.ts: shared or cyclic B-tree nodes, link heaps).
  checkHdf5Groups(file, new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength));
  let root: hdf5.File;
  try {
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
    root = new hdf5.File(buffer, file);
  } catch (e) {
    throw new HydroReadError(file, null, `not a readable HDF5/NetCDF4 file (truncated or corrupt): ${message(e)}`);
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  type Raw = { name: string; ds: hdf5.Dataset; attrs: Record<string, unknown> };
  const raws: Raw[] = [];
  try {
    const keys = root.keys;
    if (keys.length > MAX_OBJECTS) throw new HydroReadError(file, null, `holds ${keys.length} objects, beyond the ${MAX_OBJECTS} a hydrodynamic database needs`);
    // Each object's header is sized before jsfive reads (and copies) it: together at most the file.
    let headers = 0;
    for (const key of keys) {
      const target = (root as unknown as { _links?: Record<string, unknown> })._links?.[key];
      if (typeof target === 'number' || typeof target === 'bigint') {
        const size = objectHeaderBytes(view, Number(target));
        if (size !== null) {
          headers += size;
          if (size > MAX_OBJECT_HEADER_BYTES || headers > bytes.length) throw new HydroReadError(file, key, `declares an object header of ${sizeText(size)}, more than the file can hold (a corrupt or hostile file)`);
        }
      }
      const item = root.get(key);
      if (item && 'shape' in item) raws.push({ name: key, ds: item as hdf5.Dataset, attrs: (item as hdf5.Dataset).attrs });
    }
  } catch (e) {
    if (e instanceof HydroReadError) throw e;
    throw new HydroReadError(file, null, `HDF5 structure unreadable (truncated or corrupt): ${message(e)}`);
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
  for (const [name, size] of dimensions) checkDeclaredDimension(file, name, size);
  const budget = new UnpackBudget(file);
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
    // The declared size, chunk shape and chunk count before a single value is read.
    const item = itemBytes(r.ds.dtype);
    const declared = budget.take(r.name, shape, item);
    prepareChunks(file, r.name, r.ds, shape, item, declared, view);
    try {
      const value = r.ds.value;
      const arr = Array.from(value as ArrayLike<unknown>);
      data = arr.length > 0 && typeof arr[0] === 'string' ? (arr as string[]) : (arr.map((x) => (x === null ? NaN : Number(x))) as number[]);
    } catch (e) {
      if (e instanceof InflateLimit) throw new HydroReadError(file, r.name, `${e.message} (a decompression bomb?); refused`);
      throw new HydroReadError(file, r.name, `data unreadable (truncated or corrupt): ${message(e)}`);
    }
    const numeric = typeof r.ds.dtype === 'string' && /[fiu]\d+$/.test(r.ds.dtype);
    const type = typeof r.ds.dtype === 'string' && /f8$/.test(r.ds.dtype) ? 'double' : typeof r.ds.dtype === 'string' && /f4$/.test(r.ds.dtype) ? 'float' : 'int';
    variables.set(r.name, { name: r.name, dims, shape, data, fillValue: numeric ? fillValueOf(r.attrs._FillValue, type) : undefined });
  }
  return { file, format: 'NetCDF4/HDF5', variables, dimensions };
}

/** jsfive throws strings as well as Errors. */
function message(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

/**
 * For a chunked variable: its chunk shape bounded, its chunk index walked and counted, and the
 * inflate limit set to one chunk's bytes. Throws HydroReadError.
 */
function prepareChunks(file: string, name: string, ds: hdf5.Dataset, shape: readonly number[], item: number, declared: number, view: DataView): void {
  const dobj = (ds as unknown as { _dataobjects?: DataObjectsInternals })._dataobjects;
  inflateLimit = 0;
  if (!dobj) return;
  try { dobj._get_chunk_params(); } catch (e) { throw new HydroReadError(file, name, `its storage layout is unreadable: ${message(e)}`); }
  const chunks = dobj._chunks;
  if (!chunks) return;
  if (chunks.length !== shape.length || chunks.some((c) => !(Number.isSafeInteger(c) && c > 0))) {
    throw new HydroReadError(file, name, `declares chunks of ${chunks.join(' x ')} for a shape of ${shape.join(' x ')} (corrupt)`);
  }
  const chunkBytes = chunks.reduce((a, b) => a * b, 1) * item;
  if (chunkBytes > Math.max(declared, MAX_CHUNK_BYTES)) {
    throw new HydroReadError(file, name, `declares chunks of ${chunks.join(' x ')} (${sizeText(chunkBytes)}), larger than its data and than ${sizeText(MAX_CHUNK_BYTES)}; nothing was unpacked`);
  }
  let most = 1;
  for (let i = 0; i < shape.length; i++) most *= Math.ceil(shape[i] / chunks[i]);
  const address = dobj._chunk_address;
  if (address !== null && Number(address) !== Number(0xffffffffffffffffn) && dobj._chunk_dims !== null) {
    countChunkEntries(file, name, view, Number(address), dobj._chunk_dims, most);
  }
  inflateLimit = chunkBytes;
}
