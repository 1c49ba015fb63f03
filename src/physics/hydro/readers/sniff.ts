/** Bytes of an ASCII text as a string (TextDecoder is not in the core's ES library). */
export function asciiText(bytes: Uint8Array): string {
  let out = '';
  for (let i = 0; i < bytes.length; i += 8192) out += String.fromCharCode(...bytes.subarray(i, i + 8192));
  return out;
}

/** What a file is, from its first bytes (never its name). */
export type HydroFormat = 'hdf5' | 'netcdf3' | 'wamit-1' | 'wamit-3' | 'wamit-hst' | 'wamit-drift' | 'unknown';

const HDF5_MAGIC = [0x89, 0x48, 0x44, 0x46, 0x0d, 0x0a, 0x1a, 0x0a];

/**
 * HDF5 (NetCDF4) files start with \x89HDF\r\n\x1a\n, NetCDF3 with CDF\x01 (classic) or CDF\x02
 * (64-bit offset) (CDF\x05, 64-bit data, is not read by netcdfjs and is refused). WAMIT numeric
 * files are plain text whose data lines have 5 (or 4) numbers (.1), 7 (.3), 3 (.hst) or 8 (the mean
 * drift, .8 and .9).
 */
export function sniffFormat(bytes: Uint8Array): HydroFormat {
  if (bytes.length >= 8 && HDF5_MAGIC.every((b, i) => bytes[i] === b)) return 'hdf5';
  if (bytes.length >= 4 && bytes[0] === 0x43 && bytes[1] === 0x44 && bytes[2] === 0x46 && (bytes[3] === 1 || bytes[3] === 2)) return 'netcdf3';
  return sniffWamitText(bytes);
}

function sniffWamitText(bytes: Uint8Array): HydroFormat {
  const head = bytes.subarray(0, Math.min(bytes.length, 4096));
  for (const b of head) {
    // Text only: tabs, newlines, carriage returns and printable ASCII.
    if (!(b === 9 || b === 10 || b === 13 || (b >= 32 && b < 127))) return 'unknown';
  }
  const text = asciiText(head);
  const lines = text.split(/\r?\n/).slice(0, -1).map((l) => l.trim()).filter((l) => l.length > 0);
  if (lines.length === 0) return 'unknown';
  const counts = new Set<number>();
  for (const line of lines.slice(0, 20)) {
    const fields = line.split(/\s+/);
    // A failed value may be written NaN or Inf (the reader leaves its period out).
    if (!fields.every((f) => /^[-+]?(\d+\.?\d*|\.\d+)([eEdD][-+]?\d+)?$/.test(f) || /^[-+]?(nan|inf|infinity)$/i.test(f))) return 'unknown';
    counts.add(fields.length);
  }
  if ([...counts].every((c) => c === 4 || c === 5)) return 'wamit-1';
  if ([...counts].every((c) => c === 7)) return 'wamit-3';
  if ([...counts].every((c) => c === 3)) return 'wamit-hst';
  if ([...counts].every((c) => c === 8)) return 'wamit-drift';
  return 'unknown';
}
