/** The worker's 'hydro' message, driven through SimHost from Node (no Web Worker). */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { SimHost } from '../../src/worker/host.ts';
import type { FromWorker, ToWorker } from '../../src/worker/protocol.ts';

const bytesOf = (name: string) => {
  const b = readFileSync(fileURLToPath(new URL(`../reference/bem/${name}`, import.meta.url)));
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
};

function harness() {
  const out: FromWorker[] = [];
  const host = new SimHost({ post: (m) => out.push(m), now: () => 0, setTimer: () => 0, clearTimer: () => {} });
  const send = (m: ToWorker) => host.handle(m);
  const next = async (type: FromWorker['type']) => {
    for (let i = 0; i < 400 && !out.some((m) => m.type === type); i++) await new Promise((r) => setTimeout(r, 25));
    return out.find((m) => m.type === type);
  };
  return { out, send, next };
}

describe('hydro in the worker host', () => {
  it('reads and fits an uploaded file, and a load sent meanwhile waits for it and runs with it', async () => {
    const h = harness();
    h.send({ type: 'hydro', id: 3, files: [{ name: 'barge_T3.nc', bytes: bytesOf('barge_T3.nc') }] });
    h.send({ type: 'load', epoch: 1, scenario: presetScenario('free-heave') });
    expect(h.out.some((m) => m.type === 'loaded')).toBe(false); // queued behind the read
    const loaded = await h.next('hydro-loaded');
    expect(loaded && loaded.type === 'hydro-loaded' && loaded.id).toBe(3);
    if (loaded?.type !== 'hydro-loaded') throw new Error('no hydro-loaded');
    expect(loaded.summary?.frequencies.count).toBe(40);
    const heave = loaded.curves.find((c) => c.pair === 'heave-heave')!;
    expect(heave.omega.length).toBe(40);
    // The fitted model reproduces the data it was fitted to (R^2 >= 0.99 is the fit's own criterion).
    const r2 = (y: readonly number[], f: readonly number[]) => {
      const mean = y.reduce((a, b) => a + b, 0) / y.length;
      return 1 - y.reduce((s, v, i) => s + (v - f[i]) * (v - f[i]), 0) / y.reduce((s, v) => s + (v - mean) * (v - mean), 0);
    };
    expect(r2(heave.A, heave.Afit)).toBeGreaterThan(0.99);
    expect(r2(heave.B, heave.Bfit)).toBeGreaterThan(0.99);
    const order = h.out.map((m) => m.type);
    expect(order.indexOf('hydro-loaded')).toBeLessThan(order.indexOf('loaded'));
    expect(order).toContain('loaded');
    // The analysis view's plot request answers the uploaded database, with the same curves as the upload's.
    h.send({ type: 'analyse-hydro-fit', id: 6, scenario: presetScenario('free-heave') });
    const fit = h.out.find((m) => m.type === 'analysis-result' && m.id === 6);
    if (fit?.type !== 'analysis-result' || fit.result.kind !== 'hydro-fit') throw new Error(`no hydro-fit: ${JSON.stringify(h.out.filter((m) => m.type === 'analysis-error'))}`);
    expect(fit.result.hydroFit).toMatchObject({ source: 'uploaded', draft_m: null, name: loaded.summary?.name });
    expect(fit.result.hydroFit.curves).toEqual(loaded.curves);
  });

  it('a refused file answers hydro-error naming the file, and the previous database and run stay', async () => {
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: presetScenario('free-heave') });
    expect(h.out.some((m) => m.type === 'loaded')).toBe(true);
    const before = h.out.length;
    h.send({ type: 'hydro', id: 4, files: [{ name: 'half.nc', bytes: bytesOf('barge_T3.nc').slice(0, 3000) }] });
    const err = await h.next('hydro-error');
    expect(err?.type === 'hydro-error' && err.message).toMatch(/^half\.nc/);
    expect(h.out.slice(before).map((m) => m.type)).toEqual(['hydro-error']);
    h.send({ type: 'hydro', id: 5, files: null });
    const cleared = h.out[h.out.length - 1];
    expect(cleared).toEqual({ type: 'hydro-loaded', id: 5, summary: null, curves: [], excitation: [] });
  });
});

describe('hostile uploads (issue 26): a refusal message, the running scenario untouched', () => {
  it('bombs, absurd values and fill values answer hydro-error naming the file and the variable; nothing else is posted', async () => {
    const { netcdf4Bomb, patchNetcdf3, patchNetcdf4, referenceBytes, netcdf3DimensionLength } = await import('../helpers/hostileHydro.ts');
    const ab = (b: Uint8Array) => b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
    const cases: [string, Uint8Array, RegExp][] = [
      ['bomb.nc', netcdf4Bomb(1e6), /^bomb\.nc: omega: declares 1000000 frequencies, beyond the limit of 1000/],
      ['huge3.nc', netcdf3DimensionLength(referenceBytes('barge_T3_netcdf3.nc'), 'omega', 2 ** 31 - 1), /^huge3\.nc: omega: declares 2147483647 frequencies/],
      ['am.nc', patchNetcdf4(referenceBytes('barge_T3.nc'), 'added_mass', [[14, 1e300]]), /^am\.nc: added_mass: 1\.000e\+300 kg at omega 0\.1000 rad\/s, heave-heave/],
      ['inertia3.nc', patchNetcdf3(referenceBytes('barge_T3_netcdf3.nc'), 'inertia_matrix', [[21, -8.5e6]]), /^inertia3\.nc: inertia_matrix: the mass matrix is not positive definite/],
      ['fill.nc', patchNetcdf4(referenceBytes('barge_T3.nc'), 'omega', [[2, 9.969209968386869e36]]), /^fill\.nc: omega: holds the fill value/],
    ];
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: presetScenario('free-heave') });
    expect(h.out.some((m) => m.type === 'loaded')).toBe(true);
    let id = 10;
    for (const [name, bytes, message] of cases) {
      const before = h.out.length;
      h.send({ type: 'hydro', id: ++id, files: [{ name, bytes: ab(bytes) }] });
      for (let i = 0; i < 400 && !h.out.slice(before).some((m) => m.type === 'hydro-error'); i++) await new Promise((r) => setTimeout(r, 25));
      const posted = h.out.slice(before);
      expect(posted.map((m) => m.type), name).toEqual(['hydro-error']);
      expect(posted[0].type === 'hydro-error' && posted[0].message, name).toMatch(message);
    }
  });
});
