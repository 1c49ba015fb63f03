/**
 * Issue 26 ("through the worker for files uploaded in the page"): measured records and hulls
 * uploaded in the page, hostile ones, driven through SimHost from Node as the Web Worker runs
 * it: a refusal message naming the file, nothing else posted, and the running scenario untouched
 * (its rows after the uploads are the rows of the same run without them). The page reads a hull
 * itself first (hullPanel.ts: a refusal is a banner) and sends the worker only the hulls it took;
 * the worker's own check of a 'hull' message is tested here too.
 */
import { describe, expect, it } from 'vitest';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { SimHost } from '../../src/worker/host.ts';
import { registerUploadedHull } from '../../src/worker/hullInfo.ts';
import type { FromWorker, ToWorker } from '../../src/worker/protocol.ts';
import { MAX_RECORD_FILE_BYTES } from '../../src/physics/scenario/limits.ts';

function harness() {
  const out: FromWorker[] = [];
  let now = 0;
  const host = new SimHost({ post: (m) => out.push(m), now: () => now, setTimer: () => 0, clearTimer: () => {} });
  return { out, send: (m: ToWorker) => host.handle(m), host, advance: (ms: number) => { now += ms; host.tick(); } };
}

/** Rows of a run played for `ticks` ticks of 50 ms, the uploads sent after `at` of them. */
function played(uploads: (send: (m: ToWorker) => void) => FromWorker[] | void, at: number, ticks: number) {
  const h = harness();
  h.send({ type: 'load', epoch: 1, scenario: { ...presetScenario('wave-mooring'), simulation: { duration_s: 60 } } });
  h.send({ type: 'play', epoch: 1, from: 0, speed: 1 });
  for (let k = 0; k < at; k++) h.advance(50);
  const before = h.out.length;
  uploads(h.send);
  const answers = h.out.slice(before);
  for (let k = at; k < ticks; k++) h.advance(50);
  const rows: number[] = [];
  for (const m of h.out) if (m.type === 'rows' && m.epoch === 1) for (let i = 0; i < m.count * m.columns; i++) rows.push(m.data[i]);
  return { rows, answers, out: h.out };
}

const enc = (s: string) => new TextEncoder().encode(s);
const ab = (b: Uint8Array) => b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;

/** Hostile measured records (twin-parse): text, and what the refusal must say. */
const RECORDS: [string, string, RegExp][] = [
  ['empty.csv', '', /^empty\.csv\b/],
  ['junk.csv', '\u0000\u0001\u001b[31m\u0085 not a table', /^junk\.csv\b/],
  ['header.csv', 'time,roll\n', /^header\.csv\b/],
  ['huge.csv', 'x'.repeat(MAX_RECORD_FILE_BYTES + 1), /^huge\.csv: a record text of at most \d+ characters is read$/],
];

/** Hostile hulls: an STL declaring 2^31 - 1 triangles in 134 bytes, a GDF declaring 2e9 panels, NaN vertices, junk. */
function hostileHulls(): [string, Uint8Array][] {
  const stl = new Uint8Array(134);
  new DataView(stl.buffer).setUint32(80, 2 ** 31 - 1, true);
  const nan = new Uint8Array(84 + 50);
  const v = new DataView(nan.buffer);
  v.setUint32(80, 1, true);
  for (let i = 0; i < 12; i++) v.setFloat32(84 + 4 * i, NaN, true);
  return [
    ['bomb.stl', stl],
    ['bomb.gdf', enc('header\n1 9.81\n0 0\n2000000000\n0 0 0\n')],
    ['nan.stl', nan],
    ['junk.json', enc('{"not": "a ship"')],
  ];
}

describe('uploads in the page, through the worker (issue 26): a refusal message, the running scenario untouched', () => {
  it('hostile measured records answer analysis-error naming the file, and the run goes on as without them', () => {
    const clean = played(() => undefined, 10, 40);
    const hostile = played((send) => { RECORDS.forEach(([name, text], i) => send({ type: 'twin-parse', id: 100 + i, name, text })); }, 10, 40);
    expect(hostile.answers.map((m) => m.type)).toEqual(RECORDS.map(() => 'analysis-error'));
    hostile.answers.forEach((m, i) => {
      if (m.type !== 'analysis-error') throw new Error(m.type);
      expect(m.id).toBe(100 + i);
      expect(m.message, RECORDS[i][0]).toMatch(RECORDS[i][2]);
      // One clean line: no control characters of the file reach the message.
      // eslint-disable-next-line no-control-regex -- the control characters are what is looked for
      expect(m.message).not.toMatch(/[\u0000-\u001f\u007f-\u009f]/);
    });
    expect(hostile.out.some((m) => m.type === 'error' || m.type === 'failed')).toBe(false);
    // A cell of 1e999 is a bad cell, counted, not a value (twin/record.ts): taken, and the run goes on too.
    const inf = played((send) => send({ type: 'twin-parse', id: 7, name: 'inf.csv', text: 'time,roll\n0,1e999\n1,0.5\n2,1e999\n' }), 10, 40);
    const rec = inf.answers[0];
    if (rec?.type !== 'analysis-result' || rec.result.kind !== 'twin-record') throw new Error(JSON.stringify(inf.answers));
    expect(rec.result.record.badCells).toBe(2);
    expect(inf.rows).toEqual(clean.rows);
    expect(clean.rows.length).toBeGreaterThan(100);
    expect(hostile.rows).toEqual(clean.rows);
  });

  it('a hostile hull sent to the worker is refused naming the file; nothing is posted and the run goes on as without it', () => {
    for (const [name, bytes] of hostileHulls()) {
      const message = registerUploadedHull({ name, bytes: ab(bytes) });
      expect(message, name).toMatch(new RegExp(`^${name.replace('.', '\\.')}`));
      expect(message).not.toMatch(/\n/);
    }
    const clean = played(() => undefined, 10, 40);
    const hostile = played((send) => { for (const [name, bytes] of hostileHulls()) send({ type: 'hull', file: { name, bytes: ab(bytes) } }); }, 10, 40);
    expect(hostile.answers).toEqual([]);
    expect(hostile.out.some((m) => m.type === 'error' || m.type === 'failed')).toBe(false);
    expect(hostile.rows).toEqual(clean.rows);
  });
});
