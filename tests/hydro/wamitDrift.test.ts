/**
 * WAMIT mean drift files (.8 momentum conservation, .9 pressure integration; issue 25 item 2,
 * docs/hydrodynamics.md §4.8): read as a table used as it is (the motions WAMIT solved for), in
 * Seakeep's conventions, applied by the drift model with the hydro.drift_table warning. The file is
 * written here, in WAMIT's layout and nondimensionalisation (L = 1), from Capytaine's far-field mean
 * drift of the 3 m barge (tests/reference/bem/barge_drift_T3.json, Capytaine's axes), beside the
 * same solve's WAMIT .1/.3/.hst files; the run must give back Capytaine's values with Seakeep's
 * signs and headings.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readHydroDatabase } from '../../src/physics/hydro/readers/index.ts';
import { sniffFormat } from '../../src/physics/hydro/readers/sniff.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { FramedWaveLayer } from '../../src/physics/waves/framedLayer.ts';
import type { HydroDatabase } from '../../src/physics/hydro/database.ts';

const REF = JSON.parse(readFileSync(new URL('../reference/bem/barge_drift_T3.json', import.meta.url), 'utf8')) as {
  omega: number[]; headings_deg: number[];
  drift_surge_N_per_m2: number[][]; drift_sway_N_per_m2: number[][]; drift_yaw_N_m_per_m2: number[][];
};
const RHO = 1025, G = 9.81;
const file = (name: string) => ({ name, bytes: new Uint8Array(readFileSync(new URL(`../reference/bem/${name}`, import.meta.url))) });
const enc = (s: string) => new TextEncoder().encode(s);

/** The reference as a WAMIT .8 text: PER BETA1 BETA2 I Mod Pha Re Im, Fbar = F / (rho g L^k), L = 1. */
function wamit8(extraRows: string[] = [], drop: (w: number, h: number, i: number) => boolean = () => false): string {
  const lines: string[] = [];
  REF.omega.forEach((w, k) => {
    REF.headings_deg.forEach((b, h) => {
      const values = [REF.drift_surge_N_per_m2[k][h], REF.drift_sway_N_per_m2[k][h], REF.drift_yaw_N_m_per_m2[k][h]];
      [1, 2, 6].forEach((i, d) => {
        if (drop(k, h, i)) return;
        const f = values[d] / (RHO * G);
        lines.push([(2 * Math.PI / w).toPrecision(12), b.toFixed(6), b.toFixed(6), String(i), Math.abs(f).toExponential(9), f < 0 ? '180.0' : '0.0', f.toExponential(9), '0.0'].join('  '));
      });
    });
  });
  return [...lines, ...extraRows].join('\n') + '\n';
}

const barge = () => [file('barge_T3.1'), file('barge_T3.3'), file('barge_T3.hst')];

/** The drift model's mean drift per m^2 (surge, sway, yaw; seakeeping frame) of a regular sea towards betaDeg, frequency omega. */
function runDrift(db: HydroDatabase, omega: number, betaDeg: number): { drift: Float64Array; warnings: string[] } {
  const amp = 0.01;
  const p = prepareScenario({
    sea: { type: 'regular', direction_deg: betaDeg, ramp_s: 0, regular: { amplitude_m: amp, period_s: 2 * Math.PI / omega } },
    environment: { water_depth_m: 1e4 },
  }, { hydro: db });
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const wave = p.value.built.simulation.model.forceModels.find((f): f is FramedWaveLayer => f instanceof FramedWaveLayer)!;
  const out = new Float64Array(3);
  wave.meanDriftAt(0, out);
  for (let d = 0; d < 3; d++) out[d] /= amp * amp;
  return { drift: out, warnings: p.value.built.simulation.warnings.map((w) => w.code) };
}

describe('WAMIT mean drift files', () => {
  it('a .8 text is recognised from its 8 columns', () => {
    expect(sniffFormat(enc(wamit8()))).toBe('wamit-drift');
  });

  it('read with the .1/.3/.hst set: the run\'s mean drift is the file\'s, with Seakeep\'s signs and headings (sway and yaw negated, beta -> 360 - beta), and says it is the source\'s table', async () => {
    const db = await readHydroDatabase([...barge(), { name: 'barge_T3.8', bytes: enc(wamit8()) }]);
    expect(db.meanDrift?.kind).toBe('table');
    const scale = [REF.drift_surge_N_per_m2, REF.drift_sway_N_per_m2, REF.drift_yaw_N_m_per_m2].map((t) => Math.max(...t.flat().map(Math.abs)));
    // (At the headings of the excitation, barge_T3.3's 0, 45 ... 180 deg: the drift model evaluates
    // the table there and interpolates between them, as the excitation.)
    for (const [k, hc] of [[4, 0], [10, 3], [15, 6], [20, 9], [25, 12], [12, 9], [18, 3]] as const) {
      const w = REF.omega[k], hdeg = REF.headings_deg[hc];
      const { drift, warnings } = runDrift(db, w, (360 - hdeg) % 360);
      const ref = [REF.drift_surge_N_per_m2[k][hc], -REF.drift_sway_N_per_m2[k][hc], -REF.drift_yaw_N_m_per_m2[k][hc]];
      for (let d = 0; d < 3; d++) expect(Math.abs(drift[d] - ref[d]), `omega ${w}, heading ${hdeg}, dof ${d}: ${drift[d]} vs ${ref[d]}`).toBeLessThan(1e-6 * scale[d]);
      expect(warnings).toContain('hydro.drift_table');
    }
  });

  it('.8 is used before .9 when both are given (said so); cross-direction rows are left out with a warning', async () => {
    const nine = wamit8(); // the same layout as a .8 (a .9 has heave, roll and pitch rows too, ignored)
    const db = await readHydroDatabase([...barge(), { name: 'b.9', bytes: enc(nine) }, { name: 'b.8', bytes: enc(wamit8(['6.283185307180  0.000000  90.000000  1  1.0  0.0  1.0  0.0'])) }]);
    const codes = db.warnings.map((w) => w.code);
    expect(codes).toContain('hydro.wamit.drift_choice');
    expect(codes).toContain('hydro.wamit.drift_cross_directions');
    expect(db.meanDrift && db.meanDrift.kind === 'table' && db.meanDrift.source).toMatch(/momentum-conservation mean drift b\.8/);
  });

  it('a hole in the grid is refused naming the file, period, heading and mode; two .8 files are refused', async () => {
    await expect(readHydroDatabase([...barge(), { name: 'gap.8', bytes: enc(wamit8([], (k, h, i) => k === 3 && h === 2 && i === 6)) }]))
      .rejects.toThrow(/gap\.8: PER\/BETA: no line for period [\d.]+ s, heading 30 deg, mode 6/);
    await expect(readHydroDatabase([...barge(), { name: 'a.8', bytes: enc(wamit8()) }, { name: 'b.8', bytes: enc(wamit8()) }]))
      .rejects.toThrow(/more than one WAMIT mean drift file of a kind/);
  });

  it('without a drift file the drift model is off for an imported set, and says so', async () => {
    const db = await readHydroDatabase(barge());
    const { drift, warnings } = runDrift(db, 1.4, 90);
    expect(Array.from(drift)).toEqual([0, 0, 0]);
    expect(warnings).toContain('hydro.drift_unavailable');
  });
});
