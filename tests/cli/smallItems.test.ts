/**
 * Issue 26, item 7, in-process: one event limit everywhere (every CSV the tools write replays),
 * one escaping rule for every text written (CSV comments, JSON, terminal), --max-bytes counting
 * the preamble, and the page's suggested command runnable as printed.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main, EXIT_INVALID, EXIT_OK, type CliIo } from '../../src/cli/main.ts';
import { MAX_EVENTS } from '../../src/physics/scenario/limits.ts';
import { MAX_EVENTS as EVENTS_MAX_EVENTS } from '../../src/physics/scenario/events.ts';
import { addChange, prepareScenario } from '../../src/physics/system/run.ts';
import { escapeControl, jsonText } from '../../src/physics/output/text.ts';
import { parseCsv } from '../../src/physics/output/csv.ts';
import { runnableCommand } from '../../src/view/exports.ts';
import { mooredWith, spreadLines } from '../limits/helpers.ts';

const dir = mkdtempSync(join(tmpdir(), 'seakeep-small-'));

function cli(args: string[], more: Partial<CliIo> = {}) {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; }, ...more });
  return { code, out, err };
}

const CONTROLS = /[\u0000-\u0009\u000b-\u001f\u007f-\u009f\u2028\u2029]/u; // eslint-disable-line no-control-regex -- the point

describe('one event limit', () => {
  const roll = (n: number, t0 = 0) => Array.from({ length: n }, (_, k) => ({ t_s: t0 + k * 0.01, set: { 'initial.roll_deg': (k % 10) + 1 } }));

  it('is the same constant in limits.ts and events.ts', () => {
    expect(EVENTS_MAX_EVENTS).toBe(MAX_EVENTS);
  });

  it('1,000 file events and 500 --at are refused up front (they ran, and their CSV was refused on replay)', () => {
    const file = join(dir, 'events.json');
    writeFileSync(file, JSON.stringify({ sea: { type: 'none' }, simulation: { duration_s: 30 }, events: roll(MAX_EVENTS) }));
    const at = Array.from({ length: 500 }, (_, k) => ['--at', `${20 + k * 0.01}:initial.roll_deg=2`]).flat();
    const r = cli([file, ...at]);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(/events holds 1500 entries, more than the limit of 1000/);
  });

  it('a CSV of a run at the limit replays: its # scenario: line is accepted as a file', () => {
    const file = join(dir, 'limit.json');
    writeFileSync(file, JSON.stringify({ sea: { type: 'none' }, simulation: { duration_s: 12 }, events: roll(MAX_EVENTS - 1) }));
    const first = cli([file, '--at', '11:initial.roll_deg=3']);
    expect(first.code).toBe(EXIT_OK);
    const scenario = parseCsv(first.out).comments.find((c) => c.startsWith('# scenario: '))!.slice('# scenario: '.length);
    const replayFile = join(dir, 'replay.json');
    writeFileSync(replayFile, scenario);
    const replay = cli([replayFile]);
    expect(replay.code).toBe(EXIT_OK);
    expect(parseCsv(replay.out).rows).toEqual(parseCsv(first.out).rows);
  });

  it('the page\'s live edits stop at the limit with a message (Reset starts a new record)', () => {
    const p = prepareScenario({ sea: { type: 'none' }, simulation: { duration_s: 600 }, events: roll(MAX_EVENTS - 2) });
    if (!p.ok) throw new Error(JSON.stringify(p.issues));
    expect(addChange(p.value, 100, { 'initial.roll_deg': 4 })).toEqual([]);
    expect(addChange(p.value, 101, { 'initial.roll_deg': 4 })).toEqual([]);
    const refused = addChange(p.value, 102, { 'initial.roll_deg': 4 });
    expect(refused).toHaveLength(1);
    expect(refused[0].message).toBe(`this run already holds ${MAX_EVENTS} timed changes, the limit of ${MAX_EVENTS} (MAX_EVENTS) that a replayable scenario may hold: Reset to start a new record of changes`);
  });
});

describe('one escaping rule for every text written', () => {
  const hostile = 'a\u001b[2J\u0085b\u2028c\u007fd';

  it('escapeControl and jsonText leave no control character, and JSON parses back to the same value', () => {
    expect(escapeControl(hostile)).toBe('a\\x1b[2J\\x85b\\u2028c\\x7fd');
    const j = jsonText({ name: hostile });
    expect(j).not.toMatch(CONTROLS);
    expect(JSON.parse(j)).toEqual({ name: hostile });
  });

  it('# command:, # scenario:, # warning and # event lines, and static JSON, hold no raw control character', () => {
    // A line whose name is hostile parts under a steady pull (the event line names it).
    const lines = spreadLines(4, (k) => (k === 0 ? hostile : `l${k}`)).map((l) => ({ ...l, breaking_load_kN: 300 }));
    const scenario = mooredWith(lines, { environment: { water_depth_m: 40, steady_force_x_N: -8e5 }, simulation: { duration_s: 60 } });
    const file = join(dir, `x${'\u001b'}[31my.json`);
    writeFileSync(file, JSON.stringify(scenario));
    const r = cli([file]);
    expect([0, 3]).toContain(r.code);
    const comments = parseCsv(r.out).comments;
    expect(comments.find((c) => c.startsWith('# command:'))).toContain('x\\x1b[31my.json');
    expect(comments.some((c) => c.startsWith('# event') && c.includes('a\\x1b[2J\\x85b\\u2028c\\x7fd'))).toBe(true);
    for (const c of comments) expect(c, c.slice(0, 60)).not.toMatch(CONTROLS);
    expect(r.err).not.toMatch(CONTROLS);
    const s = cli(['static', file]);
    expect(s.out).not.toMatch(CONTROLS);
    expect(JSON.parse(s.out).lines[0].line).toBe(hostile);
  });
});

describe('--max-bytes counts the preamble', () => {
  it('a cap below the preamble of a 64-line scenario is refused up front and no file is written (it wrote 17 kB)', () => {
    const file = join(dir, 'm64.json');
    writeFileSync(file, JSON.stringify(mooredWith(spreadLines(64), { simulation: { duration_s: 0.1 } })));
    const out = join(dir, 'm64.csv');
    const r = cli([file, '--max-bytes', '15000', '--out', out]);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(/this run would write about [\d.]+ kB .* beyond the limit of 15 kB/);
    expect(existsSync(out)).toBe(false);
  });
});

describe('the suggested export command', () => {
  it('runs as printed: npm run simulate -- FILE --duration T (npm passes the options on only after --)', () => {
    expect(runnableCommand('simulate seakeep-scenario.json --duration 2')).toBe('npm run simulate -- seakeep-scenario.json --duration 2');
    const file = join(dir, 'seakeep-scenario.json');
    writeFileSync(file, JSON.stringify({ sea: { type: 'none' }, simulation: { duration_s: 60 } }));
    const printed = runnableCommand(`simulate ${file} --duration 2`);
    const out = execFileSync('sh', ['-c', `${printed} 2>/dev/null`], { encoding: 'utf8', maxBuffer: 1 << 26 });
    expect(parseCsv(out).rows.at(-1)![0]).toBe(2);
    expect(readFileSync(file, 'utf8')).toContain('duration_s');
  }, 60_000);
});
