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
  export class File extends Group {
    constructor(buffer: ArrayBuffer, filename?: string);
  }
}
