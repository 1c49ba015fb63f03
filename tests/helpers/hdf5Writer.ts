/**
 * A small NetCDF4 (HDF5) writer for tests: version-0 superblock, one root group (symbol table),
 * datasets with version-1 object headers (dataspace, datatype, contiguous or chunked layout, the
 * deflate filter, attributes), NetCDF4's dimension scales (CLASS, _Netcdf4Dimid) and
 * _Netcdf4Coordinates. Enough for jsfive to read Capytaine-like files, and to build hostile ones
 * that stay small: chunks that all point at one compressed block (a decompression bomb), chunks
 * whose data inflate beyond their declared size, B-trees with more entries than chunks.
 * Test-only (Node's zlib for deflate); jsfive reads what it writes (libhdf5 is stricter and need not).
 */
import { deflateSync } from 'node:zlib';

const UNDEF = 0xffffffffffffffffn;

export type H5Type = 'f8' | 'i4' | { readonly string: number };

export interface H5Chunking {
  readonly shape: readonly number[];
  /** Deflate level (the deflate filter), or null for none. */
  readonly deflate: number | null;
  /**
   * Hostile storage: every chunk entry of the B-tree points at this one stored block (its
   * `inflatesTo` bytes, compressed), instead of the data's own chunks. `entries` entries (default:
   * as many as the data has chunks).
   */
  readonly shared?: { readonly inflatesTo: number; readonly entries?: number };
}

export interface H5Dataset {
  readonly name: string;
  readonly type: H5Type;
  readonly shape: readonly number[];
  /** Row-major values (numbers or strings); absent with `shared` chunking (the block is zeros). */
  readonly data?: ArrayLike<number> | readonly string[];
  readonly chunking?: H5Chunking;
  readonly attrs?: Readonly<Record<string, string | number | readonly number[]>>;
}

class Out {
  private parts: Uint8Array[] = [];
  length = 0;
  put(b: Uint8Array): number { const at = this.length; this.parts.push(b); this.length += b.length; return at; }
  bytes(): Uint8Array {
    const out = new Uint8Array(this.length);
    let o = 0;
    for (const p of this.parts) { out.set(p, o); o += p.length; }
    return out;
  }
}

class Buf {
  private a: number[] = [];
  u8(v: number) { this.a.push(v & 0xff); return this; }
  u16(v: number) { return this.u8(v).u8(v >>> 8); }
  u32(v: number) { return this.u16(v & 0xffff).u16(v >>> 16); }
  u64(v: number | bigint) {
    const b = BigInt(v);
    for (let i = 0n; i < 8n; i++) this.u8(Number((b >> (8n * i)) & 0xffn));
    return this;
  }
  bytes(b: ArrayLike<number>) { for (let i = 0; i < b.length; i++) this.a.push(b[i]); return this; }
  text(s: string) { for (let i = 0; i < s.length; i++) this.a.push(s.charCodeAt(i) & 0xff); return this; }
  pad(m = 8) { while (this.a.length % m) this.a.push(0); return this; }
  get length() { return this.a.length; }
  done(): Uint8Array { return Uint8Array.from(this.a); }
}

function typeSize(t: H5Type): number { return t === 'f8' ? 8 : t === 'i4' ? 4 : t.string; }

function datatypeMessage(t: H5Type): Uint8Array {
  const b = new Buf();
  if (t === 'f8') {
    b.u8((1 << 4) | 1).u8(0x20).u8(63).u8(0).u32(8);
    b.u16(0).u16(64).u8(52).u8(11).u8(0).u8(52).u32(1023);
  } else if (t === 'i4') {
    b.u8((1 << 4) | 0).u8(0x08).u8(0).u8(0).u32(4);
    b.u16(0).u16(32);
  } else {
    b.u8((1 << 4) | 3).u8(0).u8(0).u8(0).u32(t.string);
  }
  return b.pad().done();
}

function dataspaceMessage(shape: readonly number[]): Uint8Array {
  const b = new Buf().u8(1).u8(shape.length).u8(0).u8(0).u32(0);
  for (const d of shape) b.u64(d);
  return b.done();
}

function encode(t: H5Type, data: ArrayLike<number> | readonly string[], count: number): Uint8Array {
  const size = typeSize(t);
  const out = new Uint8Array(count * size);
  const view = new DataView(out.buffer);
  for (let i = 0; i < count; i++) {
    const v = (data as ArrayLike<unknown>)[i];
    if (t === 'f8') view.setFloat64(i * 8, Number(v ?? 0), true);
    else if (t === 'i4') view.setInt32(i * 4, Number(v ?? 0), true);
    else { const s = String(v ?? ''); for (let k = 0; k < Math.min(s.length, size); k++) out[i * size + k] = s.charCodeAt(k); }
  }
  return out;
}

function attributeMessage(name: string, value: string | number | readonly number[]): Uint8Array {
  const t: H5Type = typeof value === 'string' ? { string: value.length + 1 } : 'i4';
  const shape = typeof value === 'object' ? [value.length] : [];
  const dt = datatypeMessage(t), ds = dataspaceMessage(shape);
  const data = typeof value === 'string' ? encode(t, [value], 1) : encode(t, typeof value === 'number' ? [value] : value, Math.max(1, shape[0] ?? 1));
  return new Buf().u8(1).u8(0).u16(name.length + 1).u16(dt.length).u16(ds.length)
    .text(name).u8(0).pad().bytes(dt).pad().bytes(ds).pad().bytes(data).pad().done();
}

function objectHeader(messages: readonly { type: number; body: Uint8Array }[]): Uint8Array {
  const body = new Buf();
  for (const m of messages) {
    const data = new Buf().bytes(m.body).pad().done();
    body.u16(m.type).u16(data.length).u8(0).u8(0).u8(0).u8(0).bytes(data);
  }
  const b = body.done();
  return new Buf().u8(1).u8(0).u16(messages.length).u32(1).u32(b.length).u32(0).bytes(b).done();
}

/** The chunks of a row-major array: offsets and values (edge chunks padded with zeros, as HDF5 stores them). */
function chunksOf(shape: readonly number[], chunk: readonly number[], t: H5Type, data: ArrayLike<number> | readonly string[]): { offset: number[]; bytes: Uint8Array }[] {
  const counts = shape.map((n, i) => Math.ceil(n / chunk[i]));
  const total = counts.reduce((a, b) => a * b, 1);
  const cells = chunk.reduce((a, b) => a * b, 1);
  const out: { offset: number[]; bytes: Uint8Array }[] = [];
  const strides = shape.map((_, i) => shape.slice(i + 1).reduce((a, b) => a * b, 1));
  for (let c = 0; c < total; c++) {
    const idx: number[] = [];
    let r = c;
    for (let i = counts.length - 1; i >= 0; i--) { idx.unshift(r % counts[i]); r = Math.floor(r / counts[i]); }
    const offset = idx.map((k, i) => k * chunk[i]);
    const vals: unknown[] = new Array(cells).fill(t === 'f8' || t === 'i4' ? 0 : '');
    for (let e = 0; e < cells; e++) {
      let rest = e, at = 0, inside = true;
      for (let i = chunk.length - 1; i >= 0; i--) {
        const k = rest % chunk[i]; rest = Math.floor(rest / chunk[i]);
        const p = offset[i] + k;
        if (p >= shape[i]) inside = false;
        at += p * strides[i];
      }
      if (inside) vals[e] = (data as ArrayLike<unknown>)[at];
    }
    out.push({ offset, bytes: encode(t, vals as never, cells) });
  }
  return out;
}

/** An HDF5 file holding the datasets in its root group. */
export function hdf5File(datasets: readonly H5Dataset[]): Uint8Array {
  const out = new Out();
  const SUPERBLOCK = 96;
  out.put(new Uint8Array(SUPERBLOCK)); // written at the end
  const addresses: number[] = [];
  for (const d of datasets) {
    const size = typeSize(d.type);
    const count = d.shape.reduce((a, b) => a * b, 1);
    const messages: { type: number; body: Uint8Array }[] = [
      { type: 1, body: dataspaceMessage(d.shape) },
      { type: 3, body: datatypeMessage(d.type) },
    ];
    if (d.chunking) {
      const ch = d.chunking;
      let entries: { offset: number[]; address: number; stored: number }[];
      if (ch.shared) {
        const block = ch.deflate !== null ? deflateSync(new Uint8Array(ch.shared.inflatesTo), { level: 9 }) : new Uint8Array(ch.shared.inflatesTo);
        const at = out.put(new Uint8Array(block));
        const counts = d.shape.map((n, i) => Math.ceil(n / ch.shape[i]));
        const total = ch.shared.entries ?? counts.reduce((a, b) => a * b, 1);
        entries = [];
        for (let c = 0; c < total; c++) {
          const idx: number[] = [];
          let r = c % counts.reduce((a, b) => a * b, 1);
          for (let i = counts.length - 1; i >= 0; i--) { idx.unshift(r % counts[i]); r = Math.floor(r / counts[i]); }
          entries.push({ offset: idx.map((k, i) => k * ch.shape[i]), address: at, stored: block.length });
        }
      } else {
        entries = chunksOf(d.shape, ch.shape, d.type, d.data ?? []).map((c) => {
          const stored = ch.deflate !== null ? new Uint8Array(deflateSync(c.bytes, { level: ch.deflate })) : c.bytes;
          return { offset: c.offset, address: out.put(stored), stored: stored.length };
        });
      }
      const tree = new Buf().text('TREE').u8(1).u8(0).u16(entries.length).u64(UNDEF).u64(UNDEF);
      for (const e of entries) {
        tree.u32(e.stored).u32(0);
        for (const o of e.offset) tree.u64(o);
        tree.u64(0).u64(e.address);
      }
      tree.u32(0).u32(0);
      for (let i = 0; i <= d.shape.length; i++) tree.u64(0);
      const treeAt = out.put(tree.done());
      const layout = new Buf().u8(3).u8(2).u8(d.shape.length + 1).u64(treeAt);
      for (const c of ch.shape) layout.u32(c);
      layout.u32(size);
      messages.push({ type: 8, body: layout.done() });
      if (ch.deflate !== null) messages.push({ type: 11, body: new Buf().u8(1).u8(1).u16(0).u32(0).u16(1).u16(0).u16(0).u16(1).u32(ch.deflate).u32(0).done() });
    } else {
      const at = out.put(encode(d.type, d.data ?? [], count));
      messages.push({ type: 8, body: new Buf().u8(3).u8(1).u64(at).u64(count * size).done() });
    }
    for (const [k, v] of Object.entries(d.attrs ?? {})) messages.push({ type: 12, body: attributeMessage(k, v) });
    addresses.push(out.put(objectHeader(messages)));
  }
  // Root group: local heap of names, a one-leaf B-tree, one symbol table node.
  const heapData = new Buf().u8(0).pad();
  const nameOffsets = datasets.map((d) => { const at = heapData.length; heapData.text(d.name).u8(0).pad(); return at; });
  const heapBytes = heapData.done();
  const heapDataAt = out.put(heapBytes);
  const heapAt = out.put(new Buf().text('HEAP').u8(0).u8(0).u8(0).u8(0).u64(heapBytes.length).u64(UNDEF).u64(heapDataAt).done());
  const snod = new Buf().text('SNOD').u8(1).u8(0).u16(datasets.length);
  datasets.forEach((_, i) => { snod.u64(nameOffsets[i]).u64(addresses[i]).u32(0).u32(0).u64(0).u64(0); });
  const snodAt = out.put(snod.done());
  const groupTree = out.put(new Buf().text('TREE').u8(0).u8(0).u16(1).u64(UNDEF).u64(UNDEF)
    .u64(0).u64(snodAt).u64(nameOffsets.at(-1) ?? 0).done());
  const root = out.put(objectHeader([{ type: 0x11, body: new Buf().u64(groupTree).u64(heapAt).done() }]));
  const bytes = out.bytes();
  const sb = new Buf().bytes([0x89, 0x48, 0x44, 0x46, 0x0d, 0x0a, 0x1a, 0x0a]).u8(0).u8(0).u8(0).u8(0).u8(0).u8(8).u8(8).u8(0)
    .u16(4).u16(16).u32(0).u64(0).u64(UNDEF).u64(bytes.length).u64(UNDEF)
    .u64(0).u64(root).u32(1).u32(0).u64(groupTree).u64(heapAt).done();
  bytes.set(sb, 0);
  return bytes;
}

export interface NcVariableSpec {
  readonly name: string;
  readonly dims: readonly string[];
  readonly type?: H5Type;
  readonly data?: ArrayLike<number> | readonly string[];
  readonly chunking?: H5Chunking;
}

/**
 * A NetCDF4 file: each dimension a dimension scale (its coordinate variable's data when one of
 * `variables` has its name), each variable with _Netcdf4Coordinates.
 */
export function netcdf4File(dimensions: Readonly<Record<string, number>>, variables: readonly NcVariableSpec[]): Uint8Array {
  const names = Object.keys(dimensions);
  const ids = new Map(names.map((n, i) => [n, i]));
  const datasets: H5Dataset[] = [];
  for (const n of names) {
    const coordinate = variables.find((v) => v.name === n);
    datasets.push({
      name: n, type: coordinate?.type ?? 'f8', shape: [dimensions[n]], data: coordinate?.data, chunking: coordinate?.chunking,
      attrs: { CLASS: 'DIMENSION_SCALE', _Netcdf4Dimid: ids.get(n)! },
    });
  }
  for (const v of variables) {
    if (ids.has(v.name)) continue;
    datasets.push({
      name: v.name, type: v.type ?? 'f8', shape: v.dims.map((d) => dimensions[d]), data: v.data, chunking: v.chunking,
      attrs: v.dims.length ? { _Netcdf4Coordinates: v.dims.map((d) => ids.get(d)!) } : {},
    });
  }
  return hdf5File(datasets);
}

/** The hostile group structures of hostileGroupFile. */
export type HostileGroup =
  /** Every node of each of `depth` levels lists one shared child `fanout` times; the leaves, one shared symbol table node. */
  | { readonly kind: 'shared-nodes'; readonly fanout: number; readonly depth: number }
  /** A B-tree node that lists itself as its child. */
  | { readonly kind: 'cyclic-node' }
  /** `links` links whose names start at offset 0 of a `heapBytes` local heap whose only NUL is its last byte. */
  | { readonly kind: 'unterminated-names'; readonly links: number; readonly heapBytes: number };

/**
 * A small HDF5 file (version-0 superblock, a root group with a symbol table) whose group
 * structure is hostile (HostileGroup); its links point at the root group itself (a link cycle).
 */
export function hostileGroupFile(g: HostileGroup): Uint8Array {
  const out = new Out();
  out.put(new Uint8Array(96));
  const heapSize = g.kind === 'unterminated-names' ? g.heapBytes : 8;
  const heapData = new Uint8Array(heapSize).fill(g.kind === 'unterminated-names' ? 0x61 : 0);
  if (g.kind !== 'unterminated-names') heapData.set([0x78, 0]); // 'x'
  else heapData[heapSize - 1] = 0; // one name of heapBytes - 1 characters
  const heapDataAt = out.put(heapData);
  const heapAt = out.put(new Buf().text('HEAP').u8(0).u8(0).u8(0).u8(0).u64(heapSize).u64(UNDEF).u64(heapDataAt).done());
  const symbols = g.kind === 'unterminated-names' ? g.links : 4;
  const snod = new Buf().text('SNOD').u8(1).u8(0).u16(symbols);
  const entryAt: number[] = [];
  for (let k = 0; k < symbols; k++) { entryAt.push(8 + 40 * k); snod.u64(0).u64(0).u32(0).u32(0).u64(0).u64(0); }
  const snodBytes = snod.done();
  const snodAt = out.put(snodBytes);
  const node = (level: number, children: readonly number[]) => {
    const b = new Buf().text('TREE').u8(0).u8(level).u16(children.length).u64(UNDEF).u64(UNDEF);
    for (const c of children) b.u64(0).u64(c);
    return b.u64(0).done();
  };
  let top: number;
  if (g.kind === 'shared-nodes') {
    top = out.put(node(0, new Array<number>(g.fanout).fill(snodAt)));
    for (let level = 1; level <= g.depth; level++) top = out.put(node(level, new Array<number>(g.fanout).fill(top)));
  } else if (g.kind === 'cyclic-node') {
    const at = out.length;
    top = out.put(node(1, [at]));
  } else {
    top = out.put(node(0, [snodAt]));
  }
  const root = out.put(objectHeader([{ type: 0x11, body: new Buf().u64(top).u64(heapAt).done() }]));
  const bytes = out.bytes();
  const view = new DataView(bytes.buffer);
  for (const e of entryAt) view.setBigUint64(snodAt + e + 8, BigInt(root), true);
  const sb = new Buf().bytes([0x89, 0x48, 0x44, 0x46, 0x0d, 0x0a, 0x1a, 0x0a]).u8(0).u8(0).u8(0).u8(0).u8(0).u8(8).u8(8).u8(0)
    .u16(4).u16(16).u32(0).u64(0).u64(UNDEF).u64(bytes.length).u64(UNDEF)
    .u64(0).u64(root).u32(1).u32(0).u64(top).u64(heapAt).done();
  bytes.set(sb, 0);
  return bytes;
}
