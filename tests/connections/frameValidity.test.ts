/**
 * The coupled seakeeping frame says when a system is outside its validity (issue 25 item 1 for
 * systems, docs/hydrodynamics.md §4.6; the brief: "a model used outside its validity range says
 * so"): a fender or hawser that opens and closes (goes slack and taut) within the predicted cycle
 * of a regular sea makes the motion vibro-impact, which a first-order prediction cannot follow.
 * The warning frame.contact_cycling names each such connection and the share of the cycle it is
 * open, and reaches the CLI's stderr and the page's log (the worker's run info) as every scenario
 * warning does.
 */
import { describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { inSea, type Scenario } from '../helpers/presetSea.ts';
import type { BodySystem } from '../../src/physics/system/bodySystem.ts';
import { SimHost } from '../../src/worker/host.ts';
import type { FromWorker } from '../../src/worker/protocol.ts';


function cycling(s: Scenario) {
  const p = prepareScenario(s, { hydro: null });
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const sim = p.value.built.simulation;
  return { warnings: sim.warnings.filter((w) => w.code === 'frame.contact_cycling'), report: (sim.system as BodySystem | null)?.coupledFrame ?? null };
}

describe('the coupled frame warns where fenders and hawsers open and close every cycle', () => {
  it('quay-barge in its own sea (0.3 m, 5 s): both fenders and the breast lines, named with their open share', () => {
    const { warnings, report } = cycling(inSea('quay-barge'));
    expect(warnings).toHaveLength(1);
    const m = warnings[0].message;
    for (const name of ['fore fender', 'aft fender', 'bow breast', 'stern breast']) expect(m).toContain(`'${name}'`);
    expect(m).toMatch(/0\.3 m, 5 s, towards 270 deg/);
    expect(m).toMatch(/fender 'fore fender' open \d+ % of the cycle/);
    expect(m).toContain('docs/hydrodynamics.md');
    const fender = report!.cycling.find((c) => c.name === 'fore fender')!;
    // Open for about 60 % of each cycle (measured 0.59 with the drift on, 0.63 off).
    expect(fender.openFraction).toBeGreaterThan(0.4);
    expect(fender.openFraction).toBeLessThan(0.8);
    // The spring lines stay taut through the cycle: not named.
    expect(m).not.toContain('forward spring');
  });

  it('side-by-side in its own sea (0.3 m, 6 s beam) and at 4.5 s beam: the fenders open; in head seas nothing opens', () => {
    for (const s of [inSea('side-by-side'), inSea('side-by-side', 90, 4.5)]) {
      const { warnings } = cycling(s);
      expect(warnings).toHaveLength(1);
      expect(warnings[0].message).toMatch(/fender 'fore fender' open/);
      expect(warnings[0].message).toMatch(/fender 'aft fender' open/);
    }
    const head = cycling(inSea('side-by-side', 180, 4.5));
    expect(head.report?.harmonicBalance).toBe(true);
    expect(head.report?.cycling).toEqual([]);
    expect(head.warnings).toHaveLength(0);
  }, 60_000);

  it('irregular seas (the tangent): the share of the time a contact is open, from the Gaussian first-order motion', () => {
    const jonswap = (preset: string, hs: number, tp: number, dir: number): Scenario => ({
      ...presetScenario(preset)!, sea: { type: 'jonswap', direction_deg: dir, ramp_s: 30, irregular: { hs_m: hs, tp_s: tp, gamma: 3.3, components: 100, seed: 1 } },
    });
    const quay = cycling(jonswap('quay-barge', 0.6, 5, 270));
    expect(quay.warnings).toHaveLength(1);
    expect(quay.warnings[0].message).toMatch(/irregular sea .*fender 'fore fender' open \d+ % of the time/);
    // Measured 0.47: the fender's calm compression is small against the motion's spread.
    const share = quay.report!.cycling.find((c) => c.name === 'fore fender')!.openFraction;
    expect(share).toBeGreaterThan(0.3);
    expect(share).toBeLessThan(0.7);
    expect(cycling(jonswap('side-by-side', 0.6, 6, 180)).warnings).toHaveLength(0);
  });

  it('no warning without fenders or hawsers: wave-mooring (one body) and wave-mooring-dynamic (lumped-mass lines)', () => {
    expect(cycling(presetScenario('wave-mooring')!).warnings).toHaveLength(0);
    expect(cycling(presetScenario('wave-mooring-dynamic')!).warnings).toHaveLength(0);
  });

  it('reaches the CLI stderr and the worker run info (the page log)', () => {
    let err = '';
    main(['--preset', 'quay-barge', '--duration', '1'], { stdout: () => {}, stderr: (s) => { err += s; } });
    expect(err).toMatch(/warning frame\.contact_cycling: .*fender 'fore fender' open/);
    const out: FromWorker[] = [];
    const host = new SimHost({ post: (m) => out.push(m), now: () => 0, setTimer: () => 1, clearTimer: () => {} });
    host.handle({ type: 'load', epoch: 1, scenario: presetScenario('quay-barge')! });
    const info = out.find((m) => 'info' in m) as { info: { warnings: { code: string }[] } } | undefined;
    expect(info?.info.warnings.map((w) => w.code)).toContain('frame.contact_cycling');
  });
});
