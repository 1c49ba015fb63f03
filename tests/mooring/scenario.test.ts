/**
 * The mooring inside a run: the original wave-mooring demo runs with finite tensions; the static
 * equilibrium under a steady load is a rest state; a line that reaches its breaking load parts
 * mid-run, stops pulling, is recorded as an event, and the run goes on.
 */
import { describe, expect, it } from 'vitest';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { main } from '../../src/cli/main.ts';

function prepared(s: Record<string, unknown>) {
  const r = prepareScenario(s);
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('; '));
  return r.value.built;
}

describe('mooring in a run', () => {
  it('the wave-mooring preset runs with finite, positive line tensions below the breaking load', () => {
    const built = prepared(presetScenario('wave-mooring')!);
    const sim = built.simulation;
    const cols = ['bow_starboard', 'bow_port', 'stern_port', 'stern_starboard'].map((l) => sim.channels.indexOf(`${l}_tension_kN`));
    cols.forEach((c) => expect(c).toBeGreaterThan(0));
    let min = Infinity, max = -Infinity;
    expect(sim.advance(120, (row) => {
      for (const c of cols) { min = Math.min(min, row[c]); max = Math.max(max, row[c]); }
    })).toBe(true);
    expect(min).toBeGreaterThan(10);
    expect(max).toBeLessThan(500);
    expect(sim.events).toEqual([]);
  });

  it('the static equilibrium under a steady load is a rest state of the dynamics', () => {
    const built = prepared(presetScenario('mooring-offset')!);
    expect(built.equilibrium![0]).toBeGreaterThan(1);
    let maxSpeed = 0;
    built.simulation.advance(60, (row) => { maxSpeed = Math.max(maxSpeed, Math.abs(row[7]), Math.abs(row[9])); });
    expect(maxSpeed).toBeLessThan(1e-6);
  });

  it('a line that reaches its breaking load parts, stops pulling, and the run goes on', () => {
    // A growing pull: 120 kN towards north overloads the stern lines of a 150 kN MBL spread.
    const built = prepared({
      mooring: { enabled: true, breaking_load_kN: 150 },
      environment: { steady_force_x_N: 150000 },
      damping: { b55_N_m_s: 6e7 },
      simulation: { duration_s: 200 },
    });
    const sim = built.simulation;
    const status = ['bow_starboard', 'bow_port', 'stern_port', 'stern_starboard'].map((l) => sim.channels.indexOf(`${l}_status`));
    const tension = ['bow_starboard', 'bow_port', 'stern_port', 'stern_starboard'].map((l) => sim.channels.indexOf(`${l}_tension_kN`));
    const rows: number[][] = [];
    expect(sim.advance(200, (row) => rows.push(Array.from(row)))).toBe(true);
    expect(sim.events.length).toBeGreaterThan(0);
    const parted = sim.events[0];
    expect(parted.code).toBe('mooring.line_parted');
    const after = rows.filter((r) => r[0] > parted.t + 1);
    expect(after.length).toBeGreaterThan(10);
    const broken = status.findIndex((c) => after[0][c] === 2);
    expect(broken).toBeGreaterThanOrEqual(0);
    for (const r of after) expect(r[tension[broken]]).toBe(0);
    for (const r of rows) for (const v of r) expect(Number.isFinite(v)).toBe(true);
  });

  it('npm run simulate -- line and static print JSON; bad arguments exit 2 naming them', () => {
    let out = '', err = '';
    const io = { stdout: (s: string) => { out += s; }, stderr: (s: string) => { err += s; } };
    expect(main(['line', '--xf', '190', '--zf', '41', '--length', '222', '--w', '1706', '--ea', '8.56e8'], io)).toBe(0);
    const line = JSON.parse(out);
    expect(line.regime).toBe('seabed_contact');
    expect(line.fairlead.tension_kN).toBeGreaterThan(50);
    out = '';
    expect(main(['static', '--preset', 'mooring-offset'], io)).toBe(0);
    const st = JSON.parse(out);
    expect(st.converged).toBe(true);
    expect(st.pose.x_m).toBeGreaterThan(1);
    expect(st.lines).toHaveLength(4);
    expect(main(['line', '--xf', 'abc', '--zf', '41', '--length', '222', '--w', '1706', '--ea', '8.56e8'], io)).toBe(2);
    expect(err).toMatch(/--xf must be a number in \[-1000000000, 1000000000\] m .*got 'abc'/);
    expect(main(['line', '--xf', '100', '--zf', '41', '--length', '-5', '--w', '1706', '--ea', '8.56e8'], io)).toBe(2);
    expect(err).toMatch(/length/);
  });
});
