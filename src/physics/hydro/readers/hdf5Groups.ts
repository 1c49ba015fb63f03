/**
 * The group structure of an HDF5 file, walked and bounded before jsfive reads it (hdf5.ts).
 * jsfive reads a group's B-tree level by level and reads a node once for every reference to it:
 * a tree whose nodes all list one shared child F times makes F^depth node reads (two levels of
 * 2,000 entries: 8e9 addresses, until the memory is gone), a symbol table node shared by every
 * leaf entry repeats its links as often, and a link name without its terminating NUL in a large
 * local heap is searched to the end of the heap for every link. Here every v1 group B-tree node
 * and symbol table node is visited once (a node referred to twice, or levels that do not fall by
 * one, is refused: a tree has neither), the links are counted against MAX_HDF5_LINKS, and each
 * link name must end within MAX_HDF5_NAME_BYTES of its heap offset. Groups of the newer format
 * (link info messages: a fractal heap and a v2 B-tree name index) have their index's header
 * bounded (depth, node size, records); their nodes are not walked here.
 * Linear in the file's size whatever it declares; throws HydroReadError.
 */
import { HydroReadError } from './errors.ts';

/** Links a file may hold in all (Capytaine writes about 30 objects). */
export const MAX_HDF5_LINKS = 1024;
/** Longest link name (netCDF's NC_MAX_NAME is 256). */
export const MAX_HDF5_NAME_BYTES = 1024;
/** A v2 B-tree name index of at most MAX_HDF5_LINKS records needs no more (libhdf5: 512-byte nodes, depth 0-1). */
const MAX_BTREE2_DEPTH = 2;
const MAX_BTREE2_NODE_BYTES = 64 * 1024;
/** Object headers walked (each object once). */
const MAX_HEADERS = 2 * MAX_HDF5_LINKS;
const UNDEF = 0xffffffffffffffffn;

class Walk {
  private readonly seenNodes = new Set<number>();
  private readonly seenHeaders = new Set<number>();
  private readonly headers: number[] = [];
  private links = 0;
  constructor(private readonly file: string, private readonly v: DataView) {}

  fail(why: string): never { throw new HydroReadError(this.file, null, `its group structure ${why} (a corrupt or hostile file); nothing was read`); }

  addr(at: number): number {
    if (!(at >= 0 && at + 8 <= this.v.byteLength)) this.fail('runs past the end of the file');
    const a = this.v.getBigUint64(at, true);
    return a === UNDEF ? -1 : a > BigInt(this.v.byteLength) ? this.fail(`refers to byte ${a}, past the end of the file`) : Number(a);
  }

  sig(at: number, s: string): boolean {
    if (!(at >= 0 && at + 4 <= this.v.byteLength)) return false;
    for (let i = 0; i < 4; i++) if (this.v.getUint8(at + i) !== s.charCodeAt(i)) return false;
    return true;
  }

  node(at: number, what: string): void {
    if (this.seenNodes.has(at)) this.fail(`refers to one ${what} twice`);
    this.seenNodes.add(at);
    if (this.seenNodes.size > 4 * MAX_HDF5_LINKS + 64) this.fail(`has more ${what}s than ${MAX_HDF5_LINKS} links need`);
  }

  object(at: number): void {
    if (at < 0 || this.seenHeaders.has(at)) return;
    this.seenHeaders.add(at);
    if (this.seenHeaders.size > MAX_HEADERS) this.fail(`holds more than ${MAX_HEADERS} objects`);
    this.headers.push(at);
  }

  link(): void { if (++this.links > MAX_HDF5_LINKS) this.fail(`holds more than ${MAX_HDF5_LINKS} links`); }

  run(root: number): void {
    this.object(root);
    for (let i = 0; i < this.headers.length; i++) this.messages(this.headers[i]);
  }

  /** The messages of an object header (version 1 or 2, with its continuations): groups and attribute indexes. */
  private messages(at: number): void {
    const v = this.v;
    const blocks: { from: number; to: number; v2: boolean }[] = [];
    let creationOrder = false;
    if (this.sig(at, 'OHDR')) {
      const flags = v.getUint8(at + 5);
      creationOrder = (flags & 0x04) !== 0;
      let o = at + 6 + (flags & 0x20 ? 16 : 0) + (flags & 0x10 ? 4 : 0);
      const width = 1 << (flags & 3);
      let size = 0;
      for (let k = width - 1; k >= 0; k--) size = size * 256 + (o + k < v.byteLength ? v.getUint8(o + k) : 0);
      o += width;
      blocks.push({ from: o, to: o + size, v2: true });
    } else if (at + 16 <= v.byteLength && v.getUint8(at) === 1) {
      blocks.push({ from: at + 16, to: at + 16 + v.getUint32(at + 8, true), v2: false });
    } else {
      return; // not an object header: jsfive says so
    }
    for (let b = 0; b < blocks.length; b++) {
      const { from, to, v2 } = blocks[b];
      if (to > v.byteLength) this.fail('has an object header past the end of the file');
      let o = from;
      while (o + (v2 ? 4 : 8) <= to) {
        const type = v2 ? v.getUint8(o) : v.getUint16(o, true);
        const size = v2 ? v.getUint16(o + 1, true) : v.getUint16(o + 2, true);
        const data = o + (v2 ? 4 + (creationOrder ? 2 : 0) : 8);
        if (data + size > to) break;
        if (type === 0x10) {
          const next = this.addr(data), length = Number(v.getBigUint64(data + 8, true));
          this.node(next, 'object header continuation');
          blocks.push(v2 ? { from: next + 4, to: next + length - 4, v2 } : { from: next, to: next + length, v2 });
          if (blocks.length > 64) this.fail('chains more than 64 object header continuations');
        } else if (type === 0x11) {
          this.symbolTable(this.addr(data), this.addr(data + 8));
        } else if (type === 0x06) {
          this.linkMessage(data, size);
        } else if (type === 0x02 && data + 2 <= to) {
          const f = v.getUint8(data + 1);
          const p = data + 2 + (f & 1 ? 8 : 0);
          this.btree2(this.addr(p + 8), 'link name index');
          if (f & 2) this.btree2(this.addr(p + 16), 'link creation order index');
        } else if (type === 0x15 && data + 2 <= to) {
          const f = v.getUint8(data + 1);
          const p = data + 2 + (f & 1 ? 2 : 0);
          this.btree2(this.addr(p + 8), 'attribute name index');
          if (f & 2) this.btree2(this.addr(p + 16), 'attribute creation order index');
        }
        o = data + size;
      }
    }
  }

  /** A compact link (version 1): a hard link's object is walked in turn. */
  private linkMessage(at: number, size: number): void {
    const v = this.v;
    if (size < 3 || v.getUint8(at) !== 1) return;
    const flags = v.getUint8(at + 1);
    let o = at + 2;
    let type = 0;
    if (flags & 0x08) type = v.getUint8(o++);
    if (flags & 0x04) o += 8;
    if (flags & 0x10) o += 1;
    const width = 1 << (flags & 3);
    let n = 0;
    for (let k = width - 1; k >= 0; k--) n = n * 256 + (o + k < v.byteLength ? v.getUint8(o + k) : 0);
    o += width;
    if (n > MAX_HDF5_NAME_BYTES) this.fail(`has a link name of ${n} bytes, beyond ${MAX_HDF5_NAME_BYTES}`);
    this.link();
    if (type === 0) this.object(this.addr(o + n));
  }

  /** A v1 group: its B-tree (type 0) level by level, each node once, and its symbol table nodes. */
  private symbolTable(tree: number, heap: number): void {
    const v = this.v;
    if (!this.sig(heap, 'HEAP')) this.fail('names a local heap that is not one');
    const heapSize = Number(v.getBigUint64(heap + 8, true)), heapData = this.addr(heap + 24);
    if (!(heapData >= 0 && heapData + heapSize <= v.byteLength)) this.fail('has a local heap past the end of the file');
    let level = tree < 0 ? [] : [tree], depth = -1;
    const tables: number[] = [];
    while (level.length > 0) {
      const next: number[] = [];
      for (const at of level) {
        this.node(at, 'B-tree node');
        if (!this.sig(at, 'TREE') || v.getUint8(at + 4) !== 0) this.fail('refers to a group B-tree node that is not one');
        const nodeLevel = v.getUint8(at + 5), used = v.getUint16(at + 6, true);
        if (depth >= 0 && nodeLevel !== depth) this.fail('has a group B-tree whose levels do not fall by one');
        depth = nodeLevel;
        if (at + 24 + 16 * used + 8 > v.byteLength) this.fail('has a group B-tree node past the end of the file');
        for (let k = 0; k < used; k++) (nodeLevel === 0 ? tables : next).push(this.addr(at + 24 + 16 * k + 8));
        if (next.length + tables.length > 4 * MAX_HDF5_LINKS) this.fail(`has more group B-tree entries than ${MAX_HDF5_LINKS} links need`);
      }
      level = next;
      depth--;
    }
    for (const at of tables) {
      this.node(at, 'symbol table node');
      if (!this.sig(at, 'SNOD')) this.fail('refers to a symbol table node that is not one');
      const symbols = v.getUint16(at + 6, true);
      if (at + 8 + 40 * symbols > v.byteLength) this.fail('has a symbol table node past the end of the file');
      for (let k = 0; k < symbols; k++) {
        const e = at + 8 + 40 * k;
        this.link();
        const name = Number(v.getBigUint64(e, true));
        if (!(name < heapSize)) this.fail(`names a link at heap offset ${name}, outside its ${heapSize}-byte heap`);
        let end = -1;
        for (let i = heapData + name, stop = Math.min(heapData + heapSize, heapData + name + MAX_HDF5_NAME_BYTES + 1); i < stop; i++) if (v.getUint8(i) === 0) { end = i; break; }
        if (end < 0) this.fail(`has a link name at heap offset ${name} that does not end within ${MAX_HDF5_NAME_BYTES} bytes`);
        this.object(this.addr(e + 8));
      }
    }
  }

  /** A v2 B-tree's header: a depth, node size and record count a group's or an object's index can have. */
  private btree2(at: number, what: string): void {
    if (at < 0) return;
    const v = this.v;
    if (!this.sig(at, 'BTHD') || at + 38 > v.byteLength) this.fail(`names a ${what} that is not a v2 B-tree`);
    const nodeBytes = v.getUint32(at + 6, true), depth = v.getUint16(at + 12, true), records = Number(v.getBigUint64(at + 26, true));
    if (depth > MAX_BTREE2_DEPTH || nodeBytes > MAX_BTREE2_NODE_BYTES || records > MAX_HDF5_LINKS) {
      this.fail(`has a ${what} of depth ${depth}, ${nodeBytes}-byte nodes and ${records} records, beyond ${MAX_BTREE2_DEPTH}, ${MAX_BTREE2_NODE_BYTES} and ${MAX_HDF5_LINKS}`);
    }
  }
}

/** Walks and bounds the file's group structure from its superblock (see above); a file that is not HDF5 is left to jsfive. */
export function checkHdf5Groups(file: string, view: DataView): void {
  if (view.byteLength < 64 || view.getUint32(0, false) !== 0x89484446) return;
  const version = view.getUint8(8);
  const walk = new Walk(file, view);
  if (version === 0 || version === 1) {
    if (view.getUint8(13) !== 8 || view.getUint8(14) !== 8) return; // jsfive reads 8-byte offsets only
    walk.run(walk.addr((version === 0 ? 56 : 60) + 8));
  } else if (version === 2 || version === 3) {
    walk.run(walk.addr(36));
  }
}
