/**
 * Issue 26, item 4 (bounded unpacking), the group structure of NetCDF4/HDF5 files: jsfive reads a
 * group's B-tree once per reference to each node, so a 96 kB file whose two levels of 2,000 entries
 * all list one shared child did not open in 30 s (334 MB resident and growing), and 2,000 links
 * whose names lack their NUL in an 8 MB local heap were searched to its end each. They are refused
 * in bounded time and memory by src/physics/hydro/readers/hdf5Groups.ts, before jsfive reads them,
 * through readHydroDatabase (the CLI's --hydro and hydro-info, the page's upload worker). The files
 * are made by tests/helpers/hdf5Writer.ts (hostileGroupFile) and from the reference file.
 */
import { describe, expect, it } from 'vitest';
import { readHydroDatabase, HydroReadError } from '../../src/physics/hydro/readers/index.ts';
import { MAX_HDF5_LINKS } from '../../src/physics/hydro/readers/hdf5Groups.ts';
import { hostileGroupFile, type HostileGroup } from '../helpers/hdf5Writer.ts';
import { referenceBytes } from '../helpers/hostileHydro.ts';
import { quietJsfiveWarnings } from '../helpers/quietJsfive.ts';

quietJsfiveWarnings();

/** The refusal of a file, its time and the heap it grew by. */
async function refused(name: string, bytes: Uint8Array): Promise<{ message: string; ms: number; heapMB: number }> {
  const heap0 = process.memoryUsage().heapUsed, t0 = performance.now();
  try {
    await readHydroDatabase([{ name, bytes }]);
  } catch (e) {
    const ms = performance.now() - t0, heapMB = (process.memoryUsage().heapUsed - heap0) / 1e6;
    expect(e).toBeInstanceOf(HydroReadError);
    return { message: (e as Error).message, ms, heapMB };
  }
  throw new Error(`${name} was accepted`);
}

const CASES: [HostileGroup, RegExp][] = [
  [{ kind: 'shared-nodes', fanout: 2000, depth: 2 }, /^shared\.nc: its group structure refers to one B-tree node twice \(a corrupt or hostile file\); nothing was read$/],
  [{ kind: 'shared-nodes', fanout: 2000, depth: 0 }, /^shared0\.nc: its group structure refers to one symbol table node twice/],
  [{ kind: 'cyclic-node' }, /^cyclic\.nc: its group structure refers to one B-tree node twice/],
  [{ kind: 'unterminated-names', links: 2000, heapBytes: 8e6 }, /^names\.nc: its group structure has a link name at heap offset 0 that does not end within 1024 bytes/],
  [{ kind: 'unterminated-names', links: MAX_HDF5_LINKS + 1, heapBytes: 64 }, new RegExp(`^many\\.nc: its group structure holds more than ${MAX_HDF5_LINKS} links`)],
];

describe('the HDF5 group structure is bounded before jsfive reads it', () => {
  it('shared and cyclic B-tree nodes, a shared symbol table node, unterminated link names and too many links: refused at once', async () => {
    // The readers' first use imports them (and jsfive): not the refusal's time.
    await refused('warm.nc', hostileGroupFile({ kind: 'cyclic-node' }));
    const names = ['shared.nc', 'shared0.nc', 'cyclic.nc', 'names.nc', 'many.nc'];
    for (let i = 0; i < CASES.length; i++) {
      const [g, message] = CASES[i];
      const bytes = hostileGroupFile(g);
      const r = await refused(names[i], bytes);
      console.log(`[hdf5-groups] ${names[i]} (${bytes.length} bytes, ${g.kind}): refused in ${r.ms.toFixed(1)} ms, heap ${r.heapMB >= 0 ? '+' : ''}${r.heapMB.toFixed(1)} MB: ${r.message}`);
      expect(r.message).toMatch(message);
      // Linear in the file: a few ms a MB; on 2 loaded cores well within these.
      expect(r.ms).toBeLessThan(1000 + bytes.length / 1e4);
      expect(r.heapMB).toBeLessThan(64);
    }
  });

  it('a v2 B-tree name index declaring more records than a database holds is refused; the reference file reads', async () => {
    const bytes = referenceBytes('barge_T3.nc');
    await expect(readHydroDatabase([{ name: 'barge_T3.nc', bytes }])).resolves.toBeDefined();
    const hostile = Uint8Array.from(bytes);
    const view = new DataView(hostile.buffer);
    let patched = 0;
    for (let at = hostile.indexOf(0x42); at >= 0 && at + 38 <= hostile.length; at = hostile.indexOf(0x42, at + 1)) {
      if (String.fromCharCode(...hostile.subarray(at, at + 4)) !== 'BTHD') continue;
      view.setBigUint64(at + 26, 10n ** 9n, true);
      patched++;
    }
    expect(patched).toBeGreaterThan(0);
    const r = await refused('btree2.nc', hostile);
    expect(r.message).toMatch(new RegExp(`^btree2\\.nc: its group structure has a (link|attribute) name index of depth \\d+, \\d+-byte nodes and 1000000000 records, beyond 2, 65536 and ${MAX_HDF5_LINKS}`));
    expect(r.ms).toBeLessThan(1000);
  });
});
