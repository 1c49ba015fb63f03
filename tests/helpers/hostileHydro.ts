/**
 * Hostile hydrodynamic files for the tests of issue 26, made here from the committed reference
 * files (tests/reference/bem/) by changing bytes where the readers' own libraries say a value is,
 * and bombs written by tests/helpers/hdf5Writer.ts: small files, no committed binaries.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as hdf5 from 'jsfive';
import { NetCDFReader } from 'netcdfjs';
import { netcdf4File, type NcVariableSpec } from './hdf5Writer.ts';

export const referenceBytes = (name: string) => new Uint8Array(readFileSync(fileURLToPath(new URL(`../reference/bem/${name}`, import.meta.url))));

const DOFS = ['Surge', 'Sway', 'Heave', 'Roll', 'Pitch', 'Yaw'];

/** NetCDF3 (big-endian, non-record double variables): a copy with values[index] = value for each pair. */
export function patchNetcdf3(bytes: Uint8Array, variable: string, edits: readonly [number, number][]): Uint8Array {
  const out = Uint8Array.from(bytes);
  const v = new NetCDFReader(bytes).header.variables.find((x) => x.name === variable);
  if (!v || v.type !== 'double' || v.record) throw new Error(`no non-record double variable ${variable}`);
  const view = new DataView(out.buffer);
  for (const [index, value] of edits) view.setFloat64(v.offset + 8 * index, value, false);
  return out;
}

/** NetCDF4 (contiguous little-endian doubles, as Capytaine writes them): the same. */
export function patchNetcdf4(bytes: Uint8Array, variable: string, edits: readonly [number, number][]): Uint8Array {
  const out = Uint8Array.from(bytes);
  const file = new hdf5.File(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer, 'x');
  const ds = file.get(variable) as unknown as { _dataobjects: { find_msg_type(t: number): Map<string, number>[] } } | null;
  if (!ds) throw new Error(`no variable ${variable}`);
  const at = ds._dataobjects.find_msg_type(8)[0].get('offset_to_message')!;
  const view = new DataView(out.buffer);
  if (view.getUint8(at) !== 3 || view.getUint8(at + 1) !== 1) throw new Error(`${variable} is not contiguous (layout v3)`);
  const address = Number(view.getBigUint64(at + 2, true));
  for (const [index, value] of edits) view.setFloat64(address + 8 * index, value, true);
  return out;
}

/** The NetCDF3 header's length of a dimension, rewritten (the data stay as they are). */
export function netcdf3DimensionLength(bytes: Uint8Array, name: string, length: number): Uint8Array {
  const out = Uint8Array.from(bytes);
  const view = new DataView(out.buffer);
  const padded = Math.ceil(name.length / 4) * 4;
  for (let i = 0; i + 8 + padded < out.length; i++) {
    if (view.getUint32(i, false) !== name.length) continue;
    let match = true;
    for (let k = 0; k < name.length && match; k++) match = out[i + 4 + k] === name.charCodeAt(k);
    if (!match) continue;
    view.setUint32(i + 4 + padded, length, false);
    return out;
  }
  throw new Error(`no dimension ${name}`);
}

/** Indices of a 6 x 6 block of a (omega, 6, 6) variable: entry (i, j) at every frequency. */
export function everyFrequency(n: number, i: number, j: number, value: (k: number) => number): [number, number][] {
  return Array.from({ length: n }, (_, k) => [k * 36 + i * 6 + j, value(k)] as [number, number]);
}

/** WAMIT text with every line for which `match` holds rewritten by `edit`. */
export function editWamit(text: string, match: (fields: number[]) => boolean, edit: (fields: number[]) => number[]): string {
  return text.split('\n').map((line) => {
    const f = line.trim().split(/\s+/).map(Number);
    if (!line.trim() || !match(f)) return line;
    return ` ${edit(f).map((x) => x.toExponential(6)).join('  ')}`;
  }).join('\n');
}

/**
 * A NetCDF4 file of Capytaine's shape declaring `nw` frequencies whose matrices are chunks of
 * zeros all stored once (a few kB whatever `nw`): the decompression bomb.
 */
export function netcdf4Bomb(nw: number, extra: { sharedEntries?: number; inflatesTo?: number } = {}): Uint8Array {
  const chunk = Math.min(nw, 4096);
  const zeros = (cells: number, shape: number[]) => ({ shape, deflate: 9, shared: { inflatesTo: extra.inflatesTo ?? cells * 8, entries: extra.sharedEntries } });
  const variables: NcVariableSpec[] = [
    { name: 'omega', dims: ['omega'], data: Float64Array.from({ length: nw }, (_, k) => 0.05 + (4 * k) / nw), chunking: { shape: [Math.min(nw, 65536)], deflate: 9 } },
    { name: 'influenced_dof', dims: ['influenced_dof'], type: { string: 5 }, data: DOFS },
    { name: 'radiating_dof', dims: ['radiating_dof'], type: { string: 5 }, data: DOFS },
    { name: 'wave_direction', dims: ['wave_direction'], data: [0] },
    { name: 'complex', dims: ['complex'], type: { string: 2 }, data: ['re', 'im'] },
    { name: 'added_mass', dims: ['omega', 'influenced_dof', 'radiating_dof'], chunking: zeros(chunk * 36, [chunk, 6, 6]) },
    { name: 'radiation_damping', dims: ['omega', 'influenced_dof', 'radiating_dof'], chunking: zeros(chunk * 36, [chunk, 6, 6]) },
    { name: 'excitation_force', dims: ['complex', 'omega', 'wave_direction', 'influenced_dof'], chunking: zeros(2 * chunk * 6, [2, chunk, 1, 6]) },
    { name: 'rho', dims: [], data: [1025] },
    { name: 'g', dims: [], data: [9.81] },
  ];
  return netcdf4File({ omega: nw, influenced_dof: 6, radiating_dof: 6, wave_direction: 1, complex: 2 }, variables);
}
