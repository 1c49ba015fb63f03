/** `--at T:path=value`: parsing, validation (exit 2 naming the event, path, value, range) and replay equal to the events in a file. */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main, EXIT_INVALID, EXIT_OK } from '../../src/cli/main.ts';
import { addAtEvents, parseAt } from '../../src/cli/at.ts';
import { parseCsv } from '../../src/physics/output/csv.ts';

function run(args: string[]) {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; } });
  return { code, out, err };
}

describe('simulate --at', () => {
  it('parses T:path=value with the field\'s type, and says what the form is otherwise', () => {
    expect(parseAt('12.5:sea.regular.amplitude_m=1')).toEqual({ ok: true, event: { t_s: 12.5, set: { 'sea.regular.amplitude_m': 1 } } });
    expect(parseAt('0:sea.type=jonswap')).toEqual({ ok: true, event: { t_s: 0, set: { 'sea.type': 'jonswap' } } });
    expect(parseAt('3:vessel.kg_m=null')).toEqual({ ok: true, event: { t_s: 3, set: { 'vessel.kg_m': null } } });
    expect(parseAt('3:mooring.reconnect_lines=true')).toEqual({ ok: true, event: { t_s: 3, set: { 'mooring.reconnect_lines': true } } });
    for (const bad of ['sea.regular.amplitude_m=1', '12.5 sea.regular.amplitude_m=1', '12.5:sea.regular.amplitude_m', 'x:initial.roll_deg=1']) {
      const r = parseAt(bad);
      expect(r.ok, bad).toBe(false);
      if (!r.ok) expect(r.message).toMatch(/T:path=value/);
    }
    const unknown = parseAt('1:vessel.colour=2');
    expect(unknown.ok).toBe(false);
    if (!unknown.ok) expect(unknown.message).toMatch(/unknown field 'vessel.colour'/);
  });

  it('adds the events in time order after the file\'s own at equal times', () => {
    const s: Record<string, unknown> = { events: [{ t_s: 5, set: { 'initial.roll_deg': 1 } }] };
    addAtEvents(s, [{ t_s: 9, set: { a: 1 } }, { t_s: 5, set: { b: 2 } }, { t_s: 1, set: { c: 3 } }]);
    expect((s.events as { t_s: number }[]).map((e) => e.t_s)).toEqual([1, 5, 5, 9]);
    expect((s.events as { set: Record<string, number> }[])[2].set).toEqual({ b: 2 });
  });

  it('exits 2 naming the event index, the path, the value and the valid range', () => {
    const r = run(['--preset', 'free-roll', '--at', '5:initial.roll_deg=90', '--at', '7:solver.rtol=1e-7', '--at', '700:initial.roll_deg=1']);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toContain('events[0].set.initial.roll_deg: events[0] at t_s = 5: initial.roll_deg = 90 deg is outside the valid range [-45, 45] deg');
    expect(r.err).toMatch(/events\[1\]\.set\.solver\.rtol: .*cannot change during a run/);
    expect(r.err).toMatch(/events\[2\]\.t_s: events\[2\]\.t_s = 700 must be a time in \[0, 120\] s/);
    const malformed = run(['--preset', 'free-roll', '--at', '5-initial.roll_deg']);
    expect(malformed.code).toBe(EXIT_INVALID);
    expect(malformed.err).toMatch(/--at needs --at T:path=value/);
  });

  it('gives the same CSV rows as the same events in the scenario file', () => {
    const dir = mkdtempSync(join(tmpdir(), 'seakeep-at-'));
    const file = join(dir, 's.json');
    const events = [{ t_s: 1, set: { 'initial.roll_deg': 4 } }, { t_s: 2.5, set: { 'damping.b44_N_m_s': 9e6 } }];
    writeFileSync(file, JSON.stringify({ simulation: { duration_s: 5 }, events }));
    const fromFile = run([file]);
    const fromAt = run(['--set', 'simulation.duration_s=5', '--at', '1:initial.roll_deg=4', '--at', '2.5:damping.b44_N_m_s=9e6']);
    expect(fromFile.code).toBe(EXIT_OK);
    expect(fromAt.code).toBe(EXIT_OK);
    const a = parseCsv(fromFile.out), b = parseCsv(fromAt.out);
    expect(b.rows).toEqual(a.rows);
    expect(a.rows.find((row) => row[0] === 1)?.[4]).toBe(4);
    expect(fromAt.err).toContain('live.change: set initial.roll_deg = 4');
  });
});
