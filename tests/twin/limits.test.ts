/**
 * The measured record's limits at every entrance: a scenario file and stdin, the share link,
 * storage and upload text, a worker message, the record file of --measured (its size before it is
 * read, its rows), and validation of a scenario value already parsed (the page's panel scenario).
 */
import { mkdtempSync, writeFileSync, truncateSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main, EXIT_INVALID } from '../../src/cli/main.ts';
import { MAX_RECORD_CELLS, MAX_RECORD_COLUMNS, MAX_RECORD_FILE_BYTES, MAX_RECORD_ROWS, checkScenarioValue, parseScenarioText } from '../../src/physics/scenario/limits.ts';
import { validate } from '../../src/physics/scenario/sections.ts';
import { SimHost } from '../../src/worker/host.ts';
import type { FromWorker } from '../../src/worker/protocol.ts';
import { scenarioFromHash, toBase64Url } from '../../src/view/share.ts';

const dir = mkdtempSync(join(tmpdir(), 'seakeep-twin-limits-'));

function cli(args: string[], stdin?: string) {
  let out = '', err = '';
  const code = main(args, {
    stdout: (s) => { out += s; }, stderr: (s) => { err += s; },
    readStdin: stdin === undefined ? undefined : (max) => new TextEncoder().encode(stdin).subarray(0, max),
  });
  return { code, out, err };
}

const map = [{ channel: 'time', column: 't', unit: 's', flip: false }, { channel: 'roll', column: 'r', unit: 'deg', flip: false }];
const rows = (n: number) => ({ measured: { file: 'x', columns: ['t', 'r'], data: [Array.from({ length: n }, (_, i) => i), Array.from({ length: n }, () => 0)], map } });

describe('a scenario\'s measured record', () => {
  const over = JSON.stringify(rows(MAX_RECORD_ROWS + 1));
  const message = new RegExp(`measured\\.data\\[0\\] has (more than )?${MAX_RECORD_ROWS}( entries)?|beyond the limit of ${MAX_RECORD_ROWS}`);

  it(`more than ${MAX_RECORD_ROWS} rows: refused by the CLI file and stdin (compare and simulate), exit 2`, () => {
    const file = join(dir, 'over.json');
    writeFileSync(file, over);
    for (const args of [[file], ['compare', file], ['calibrate', file, '--fit', 'damping.b44_N_m_s']]) {
      const r = cli(args);
      expect(r.code).toBe(EXIT_INVALID);
      expect(r.err).toMatch(message);
    }
    expect(cli(['compare', '-'], over).err).toMatch(message);
  });

  it('refused by the link, storage and upload text, and by a worker message', () => {
    expect(parseScenarioText(over, { source: 'storage' })).toMatchObject({ ok: false });
    const up = parseScenarioText(over, { source: 'file', name: 'x.json' });
    expect(!up.ok && up.issues[0].message).toMatch(message);
    // Over the link's payload limit long before the row limit: refused before decoding.
    const link = scenarioFromHash(`#scenario=${toBase64Url(over)}`);
    expect(link && !link.ok && link.issues[0].message).toMatch(/beyond the .* limit/);
    expect(checkScenarioValue(JSON.parse(over))?.message).toMatch(message);
    const out: FromWorker[] = [];
    const h = new SimHost({ post: (m) => out.push(m), now: () => 0, setTimer: () => 0, clearTimer: () => undefined });
    h.handle({ type: 'load', epoch: 1, scenario: JSON.parse(over) });
    expect(out[0]).toMatchObject({ type: 'invalid' });
    expect(JSON.stringify(out[0])).toMatch(message);
  });

  it('columns and cells: more than the limits are refused by validation', () => {
    const cols = Array.from({ length: MAX_RECORD_COLUMNS + 1 }, (_, i) => `c${i}`);
    const wide = { measured: { columns: cols, data: cols.map(() => [0, 1]), map } };
    expect(checkScenarioValue(wide)?.message).toMatch(new RegExp(`measured\\.columns has ${MAX_RECORD_COLUMNS + 1} entries, beyond the limit of ${MAX_RECORD_COLUMNS}`));
    const n = Math.floor(MAX_RECORD_CELLS / 20) + 1;
    const cells = { measured: { columns: cols.slice(0, 20), data: cols.slice(0, 20).map(() => Array.from({ length: n }, () => 0)), map: [{ channel: 'time', column: 'c0', unit: 's', flip: false }, { channel: 'roll', column: 'c1', unit: 'deg', flip: false }] } };
    const v = validate(cells);
    expect(!v.ok && v.issues.map((i) => i.message).join(' ')).toMatch(new RegExp(`holds ${20 * n} values, beyond the limit of ${MAX_RECORD_CELLS}`));
  });
});

describe('the record file of --measured', () => {
  it(`is refused from its size (beyond ${MAX_RECORD_FILE_BYTES} bytes) before it is read`, () => {
    const big = join(dir, 'big.csv');
    writeFileSync(big, 'Time [s],Roll [deg]\n');
    truncateSync(big, MAX_RECORD_FILE_BYTES + 1);
    const r = cli(['compare', '--preset', 'free-roll', '--measured', big]);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(new RegExp(`${MAX_RECORD_FILE_BYTES + 1} bytes, beyond the limit of a record file, ${MAX_RECORD_FILE_BYTES} bytes \\(32 MiB\\)`));
  });

  it(`is refused beyond ${MAX_RECORD_ROWS} data rows, naming the file`, () => {
    const f = join(dir, 'long.csv');
    writeFileSync(f, `t [s],roll [deg]\n${Array.from({ length: MAX_RECORD_ROWS + 1 }, (_, i) => `${i},0`).join('\n')}\n`);
    const r = cli(['compare', '--preset', 'free-roll', '--measured', f]);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(new RegExp(`long\\.csv: more than ${MAX_RECORD_ROWS} data rows`));
  });

  it('--set cannot reach the record (not a field)', () => {
    const r = cli(['compare', '--preset', 'free-roll', '--set', 'measured.time_offset_s=1']);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(/unknown field 'measured\.time_offset_s'/);
  });
});
