/**
 * The page's hull path in the worker host, from Node (no Web Worker): Compute hydrodynamics
 * ('bem-solve': progress after each frequency, a Capytaine-layout NetCDF file that the readers take
 * and the run uses), the run's hull in RunInfo (the mesh the page draws and the hydrostatics table),
 * and an uploaded hull ('hull') that a scenario names as "uploaded".
 */
import { describe, expect, it } from 'vitest';
import { SimHost } from '../../src/worker/host.ts';
import type { FromWorker, ToWorker } from '../../src/worker/protocol.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { setPath } from '../../src/physics/scenario/validate.ts';
import { bundledHull, suggestedLoading } from '../../src/physics/hull/library.ts';
import { readHydroDatabase } from '../../src/physics/hydro/readers/index.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { boxMesh } from '../../src/physics/hull/box.ts';
import { binaryStl } from '../helpers/stl.ts';

function harness() {
  const out: FromWorker[] = [];
  let clock = 0;
  const host = new SimHost({ post: (m) => out.push(m), now: () => (clock += 1), setTimer: () => 0, clearTimer: () => {} });
  const send = (m: ToWorker) => host.handle(m);
  const of = <T extends FromWorker['type']>(type: T) => out.filter((m): m is Extract<FromWorker, { type: T }> => m.type === type);
  const until = async (pred: () => boolean) => { for (let i = 0; i < 20000 && !pred(); i++) await new Promise((r) => setTimeout(r, 5)); };
  return { out, send, of, until };
}

/** The head-sea preset on a bundled hull, with the loading the page offers for it. */
function onHull(id: string): Record<string, unknown> {
  const s = presetScenario('head-sea') as Record<string, unknown>;
  setPath(s, 'vessel.hull', id);
  for (const [k, v] of Object.entries(suggestedLoading(bundledHull(id), 1025, 9.81))) if (k !== 'draft_m') setPath(s, k, v);
  return s;
}

describe('Compute hydrodynamics in the worker', () => {
  it('solves the vessels.js barge at its floating position: progress per frequency, then a NetCDF file the run uses', async () => {
    const h = harness();
    const scenario = onHull('vesseljs-barge');
    h.send({ type: 'bem-solve', id: 3, scenario, settings: { resolution: 'coarse', lid: true } });
    await h.until(() => h.of('bem-result').length + h.of('bem-error').length > 0);
    expect(h.of('bem-error')).toEqual([]);
    const progress = h.of('bem-progress');
    expect(progress.length).toBeGreaterThan(5);
    for (let i = 1; i < progress.length; i++) expect(progress[i].done).toBeGreaterThanOrEqual(progress[i - 1].done);
    expect(progress[progress.length - 1].done).toBe(progress[progress.length - 1].total);
    const r = h.of('bem-result')[0];
    expect(r.id).toBe(3);
    expect(r.name).toBe('vesseljs-barge-coarse-seakeep-bem.nc');
    expect(r.headings).toBe(12);
    expect(r.lidPanels).toBeGreaterThan(0);
    const db = await readHydroDatabase([{ name: r.name, bytes: new Uint8Array(r.bytes) }]);
    expect(db.referencePoint_m).toEqual([0, 0, 0]);
    expect(db.addedMassInfiniteSource).toBe('file');
    expect(db.hydrostaticStiffness).toBeNull(); // buoyancy terms only: the run's restoring is the hull's
    // The database is the hull's at the run's floating position.
    const prepared = prepareScenario(scenario, { hydro: db });
    if (!prepared.ok) throw new Error(JSON.stringify(prepared.issues));
    const p = prepared.value.built.particulars;
    expect(Math.abs(db.draft_m! - p.draft)).toBeLessThan(1e-9 * p.draft + 1e-12);
    expect(Math.abs(db.displacedVolume_m3! / p.volume - 1)).toBeLessThan(1e-9);
    expect(prepared.value.built.hydroModel).toBe('bem');
    // Heave added mass of a 22.5 x 10 m barge at 2 rad/s: the order of rho V.
    const k = db.omega.findIndex((w) => Math.abs(w - 1) < 1e-9);
    expect(db.addedMass[k][14] / (1025 * p.volume)).toBeGreaterThan(0.3);
    expect(db.addedMass[k][14] / (1025 * p.volume)).toBeLessThan(3);
  }, 120000);

  it('refuses an invalid scenario with its reason', async () => {
    const h = harness();
    const scenario = onHull('gunnerus');
    setPath(scenario, 'vessel.lightship_mass_kg', 5e7);
    h.send({ type: 'bem-solve', id: 4, scenario, settings: { resolution: 'coarse', lid: false } });
    await h.until(() => h.of('bem-error').length > 0);
    expect(h.of('bem-error')[0].message).toMatch(/vessel\./);
    expect(h.of('bem-result')).toEqual([]);
  });
});

describe('the run\'s hull in RunInfo', () => {
  it('the box: its hydrostatics and its mesh, cut at the waterline', () => {
    const h = harness();
    h.send({ type: 'load', epoch: 1, scenario: presetScenario('head-sea') });
    const info = h.of('loaded')[0].info;
    expect(info.hull?.id).toBe('box');
    expect(info.hull!.hydrostatics.draft_m).toBeCloseTo(info.particulars.draft, 12);
    expect(info.hull!.hydrostatics.GM_T_m).toBeCloseTo(info.particulars.GM_T, 12);
    expect(info.hull!.wetTriangles).toBeGreaterThan(0);
    expect(info.hull!.triangles.length / 9).toBeGreaterThan(info.hull!.wetTriangles);
    // Below the waterline: z >= 0 ({b}, z down), to float precision.
    const t = info.hull!.triangles;
    for (let i = 0; i < 9 * info.hull!.wetTriangles; i += 3) expect(t[i + 2]).toBeGreaterThanOrEqual(-1e-5);
  });

  it('an uploaded STL: registered by the "hull" message, floated, drawn; cleared again', () => {
    const h = harness();
    const stl = binaryStl(boxMesh({ length: 45, breadth: 10, depth: 4.5 }, 1.5));
    h.send({ type: 'hull', file: { name: 'pontoon.stl', bytes: stl.buffer as ArrayBuffer } });
    const scenario = presetScenario('head-sea') as Record<string, unknown>;
    setPath(scenario, 'vessel.hull', 'uploaded');
    h.send({ type: 'load', epoch: 1, scenario });
    const loaded = h.of('loaded');
    expect(h.of('invalid')).toEqual([]);
    const info = loaded[0].info;
    expect(info.hull?.id).toBe('uploaded');
    expect(info.hull?.kind).toBe('mesh');
    expect(info.particulars.length).toBeCloseTo(45, 9);
    // The default loading (about 1000 t) in a 45 x 10 m box: T = m / (rho L B).
    expect(info.particulars.draft).toBeCloseTo(info.particulars.mass / (1025 * 45 * 10), 6);
    h.send({ type: 'hull', file: null });
    h.send({ type: 'load', epoch: 2, scenario });
    const invalid = h.of('invalid');
    expect(invalid).toHaveLength(1);
    expect(invalid[0].issues[0].message).toMatch(/no hull has been uploaded/);
  });
});
