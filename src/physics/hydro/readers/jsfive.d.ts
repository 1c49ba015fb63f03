// The part of jsfive 0.4 (pure-JS HDF5 reader, no types shipped) that the NetCDF4 reader uses.
declare module 'jsfive' {
  export class Dataset {
    readonly name: string;
    readonly shape: number[];
    readonly dtype: unknown;
    readonly value: ArrayLike<number> | string[] | unknown[];
    readonly attrs: Record<string, unknown>;
  }
  export class Group {
    readonly name: string;
    readonly keys: string[];
    readonly attrs: Record<string, unknown>;
    get(path: string): Dataset | Group | null;
  }
  /** The decompression filters by HDF5 filter id (1: deflate), replaceable. */
  export const Filters: Map<number, (buf: ArrayBuffer, itemsize: number, clientData?: unknown) => ArrayBuffer>;
  export class File extends Group {
    constructor(buffer: ArrayBuffer, filename?: string);
  }
}

// The part of pako 2 (zlib in JavaScript, no types shipped) the bounded inflate uses.
declare module 'pako/lib/inflate.js' {
  export class Inflate {
    constructor(options?: { chunkSize?: number });
    onData(chunk: Uint8Array): void;
    push(data: Uint8Array, flush?: boolean | number): boolean;
    readonly err: number;
    readonly msg: string;
  }
}
