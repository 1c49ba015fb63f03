/**
 * A NetCDF classic writer, 64-bit offset variant ("CDF\x02", the format of NETCDF3_64BIT_OFFSET),
 * from the format specification (Unidata, "NetCDF Classic and 64-bit Offset Format"): big-endian,
 * header (dimensions, global attributes, variables with their attributes, types, sizes and 64-bit
 * begin offsets), then each variable's data padded to 4 bytes. No record dimension. Doubles and
 * char arrays only (what a Capytaine data set needs); text attributes. Read by our own reader
 * (netcdfjs), by netCDF4/xarray and so by Capytaine.
 */

export interface NcDimension { readonly name: string; readonly size: number }

export type NcValues = { readonly kind: 'double'; readonly data: ArrayLike<number> } | { readonly kind: 'char'; readonly data: string };

export interface NcVariableSpec {
  readonly name: string;
  readonly dims: readonly string[];
  readonly values: NcValues;
  readonly attributes?: Readonly<Record<string, string | number>>;
}

export interface NcFileSpec {
  readonly dimensions: readonly NcDimension[];
  readonly attributes: Readonly<Record<string, string | number>>;
  readonly variables: readonly NcVariableSpec[];
}

const NC_DIMENSION = 0x0a, NC_VARIABLE = 0x0b, NC_ATTRIBUTE = 0x0c;
const NC_CHAR = 2, NC_DOUBLE = 6;

class Bytes {
  private buf = new Uint8Array(1024);
  private view = new DataView(this.buf.buffer);
  length = 0;
  private room(n: number) {
    if (this.length + n <= this.buf.length) return;
    let size = this.buf.length * 2;
    while (size < this.length + n) size *= 2;
    const b = new Uint8Array(size);
    b.set(this.buf.subarray(0, this.length));
    this.buf = b;
    this.view = new DataView(b.buffer);
  }
  u32(v: number) { this.room(4); this.view.setUint32(this.length, v, false); this.length += 4; }
  u64(v: number) { this.room(8); this.view.setUint32(this.length, Math.floor(v / 4294967296), false); this.view.setUint32(this.length + 4, v >>> 0, false); this.length += 8; }
  f64(v: number) { this.room(8); this.view.setFloat64(this.length, v, false); this.length += 8; }
  bytes(b: ArrayLike<number>) { this.room(b.length); for (let i = 0; i < b.length; i++) this.buf[this.length + i] = b[i]; this.length += b.length; }
  pad() { while (this.length % 4) { this.room(1); this.buf[this.length++] = 0; } }
  result(): Uint8Array { return this.buf.slice(0, this.length); }
}

function ascii(s: string): number[] {
  const out: number[] = [];
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    out.push(c < 128 ? c : 63); // '?' for anything outside ASCII
  }
  return out;
}

function name(b: Bytes, s: string) {
  const a = ascii(s);
  b.u32(a.length);
  b.bytes(a);
  b.pad();
}

function attributes(b: Bytes, attrs: Readonly<Record<string, string | number>>) {
  const keys = Object.keys(attrs);
  if (keys.length === 0) { b.u32(0); b.u32(0); return; }
  b.u32(NC_ATTRIBUTE);
  b.u32(keys.length);
  for (const k of keys) {
    name(b, k);
    const v = attrs[k];
    if (typeof v === 'number') {
      b.u32(NC_DOUBLE); b.u32(1); b.f64(v);
    } else {
      const a = ascii(v);
      b.u32(NC_CHAR); b.u32(a.length); b.bytes(a); b.pad();
    }
  }
}

/** The file's bytes. Throws on a variable whose data size does not match its dimensions. */
export function writeNetcdf3(spec: NcFileSpec): Uint8Array {
  const dimIndex = new Map(spec.dimensions.map((d, i) => [d.name, i]));
  const sizes = spec.variables.map((v) => {
    let n = 1;
    for (const d of v.dims) {
      const i = dimIndex.get(d);
      if (i === undefined) throw new Error(`NetCDF writer: variable ${v.name} uses an unknown dimension ${d}`);
      n *= spec.dimensions[i].size;
    }
    const count = v.values.kind === 'double' ? v.values.data.length : v.values.data.length;
    if (count !== n) throw new Error(`NetCDF writer: variable ${v.name} has ${count} values for dimensions of ${n}`);
    const bytes = v.values.kind === 'double' ? 8 * n : n;
    return bytes + ((4 - (bytes % 4)) % 4);
  });
  // Header, twice: once to learn its length (the begin offsets are fixed-width).
  const header = (begins: number[]): Bytes => {
    const b = new Bytes();
    b.bytes([0x43, 0x44, 0x46, 0x02]);
    b.u32(0); // numrecs
    if (spec.dimensions.length === 0) { b.u32(0); b.u32(0); } else {
      b.u32(NC_DIMENSION); b.u32(spec.dimensions.length);
      for (const d of spec.dimensions) { name(b, d.name); b.u32(d.size); }
    }
    attributes(b, spec.attributes);
    if (spec.variables.length === 0) { b.u32(0); b.u32(0); } else {
      b.u32(NC_VARIABLE); b.u32(spec.variables.length);
      spec.variables.forEach((v, k) => {
        name(b, v.name);
        b.u32(v.dims.length);
        for (const d of v.dims) b.u32(dimIndex.get(d) as number);
        attributes(b, v.attributes ?? {});
        b.u32(v.values.kind === 'double' ? NC_DOUBLE : NC_CHAR);
        b.u32(sizes[k]);
        b.u64(begins[k]);
      });
    }
    return b;
  };
  const headerLength = header(spec.variables.map(() => 0)).length;
  const begins: number[] = [];
  let offset = headerLength;
  for (const s of sizes) { begins.push(offset); offset += s; }
  const out = header(begins);
  spec.variables.forEach((v) => {
    if (v.values.kind === 'double') for (let i = 0; i < v.values.data.length; i++) out.f64(v.values.data[i]);
    else out.bytes(ascii(v.values.data));
    out.pad();
  });
  return out.result();
}

/** Fixed-width char array of strings (NetCDF3's way to store text coordinates), row-major. */
export function charArray(strings: readonly string[], width: number): string {
  return strings.map((s) => (s + '\0'.repeat(width)).slice(0, width)).join('');
}
