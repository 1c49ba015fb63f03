/**
 * Determinism: the same scenario and seed give bit-identical CSV, run after run, in-process and in
 * a separate Node process (the CLI as a user runs it). Browser-worker equality is checked in the
 * e2e suite.
 */
import { spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main.ts';
import { prepareScenario, runToCsv } from '../../src/physics/system/run.ts';
import { PRESETS, presetScenario } from '../../src/physics/scenario/presets.ts';

function csvOf(scenario: unknown, duration: number): string {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  let out = '';
  runToCsv(p.value, 'determinism', (c) => { out += c; }, duration);
  return out;
}

function cli(args: string[]): string {
  let out = '';
  main(args, { stdout: (s) => { out += s; }, stderr: () => {} });
  return out;
}

describe('determinism', () => {
  it('every preset: two runs give byte-identical CSV', () => {
    for (const model of ['bem', 'closed-form']) for (const p of PRESETS) {
      const s = { ...presetScenario(p.name), hydrodynamics: { model } };
      const a = csvOf(s, 15);
      const b = csvOf(s, 15);
      expect(a.length).toBeGreaterThan(1000);
      expect(b === a, `${p.name}, ${model}`).toBe(true);
    }
  });

  it('an irregular, directionally spread sea: same seed -> same bytes, another seed -> another sea', () => {
    const sea = (seed: number) => ({ sea: { type: 'jonswap', ramp_s: 2, irregular: { hs_m: 2, tp_s: 8, components: 300, seed, spreading_n: 4 } }, mooring: { enabled: true } });
    const a = csvOf(sea(4_294_967_295), 10);
    expect(csvOf(sea(4_294_967_295), 10)).toBe(a);
    expect(csvOf(sea(4_294_967_294), 10)).not.toBe(a);
  });

  it('a run does not depend on what ran before it in the same process (no hidden global state)', () => {
    const first = cli(['--preset', 'jonswap', '--duration', '10']);
    cli(['--preset', 'wave-mooring', '--duration', '10']);
    cli(['--preset', 'beam-sea', '--set', 'sea.regular.amplitude_m=1', '--duration', '3']);
    cli(['--preset', 'jonswap', '--set', 'hydrodynamics.model=closed-form', '--duration', '3']);
    expect(cli(['--preset', 'jonswap', '--duration', '10'])).toBe(first);
  });

  it('the CLI in a child process writes the same bytes as in-process', () => {
    const args = ['--preset', 'wave-mooring', '--set', 'sea.regular.phase_deg=30', '--duration', '20'];
    // The precompiled CLI, as `npm run simulate` runs it.
    const child = spawnSync(process.execPath, ['scripts/simulate.mjs', ...args], { encoding: 'utf8', cwd: process.cwd(), maxBuffer: 64 << 20 });
    expect(child.status).toBe(0);
    const inProcess = cli(args);
    expect(inProcess.split('\n').length).toBeGreaterThan(400);
    expect(child.stdout === inProcess).toBe(true);
  }, 120_000);

  // The browser worker advances in slices that follow the wall clock and the speed factor; the
  // integrator's steps must not depend on where the slices end.
  it('advancing in slices gives the same rows as one advance (needed for browser = CLI, bit for bit)', () => {
    const rowsOf = (slice: number | null) => {
      const p = prepareScenario(presetScenario('free-roll'));
      if (!p.ok) throw new Error('invalid');
      const sim = p.value.built.simulation;
      const rows: string[] = [];
      const onRow = (r: Float64Array) => { rows.push(Array.from(r).join(',')); };
      if (slice === null) sim.advance(20, onRow);
      else for (let t = 0; t < 20;) { t = Math.min(20, t + slice); sim.advance(t, onRow); }
      return rows;
    };
    const whole = rowsOf(null);
    expect(whole.length).toBe(401);
    expect(rowsOf(0.2)).toEqual(whole);
    expect(rowsOf(0.0137)).toEqual(whole);
    expect(rowsOf(3.3)).toEqual(whole);
  });
});
