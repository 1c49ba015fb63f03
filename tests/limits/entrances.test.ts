/**
 * Every limit at every entrance: CLI file, CLI stdin, share link, localStorage, upload text,
 * worker messages (load, live, export, analyses). Each refusal names the limit and where.
 */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { main, EXIT_INVALID } from '../../src/cli/main.ts';
import { MAX_ARGUMENT_CHARS, MAX_URL_PAYLOAD_CHARS, parseScenarioText } from '../../src/physics/scenario/limits.ts';
import { HASH_KEY, STORAGE_KEY, loadStored, scenarioFromHash, store, toBase64Url } from '../../src/view/share.ts';
import { SimHost } from '../../src/worker/host.ts';
import type { FromWorker } from '../../src/worker/protocol.ts';
import { ATTACKS } from './helpers.ts';

const dir = mkdtempSync(join(tmpdir(), 'seakeep-limits-'));

function cli(args: string[], stdin?: string) {
  let out = '', err = '';
  const code = main(args, {
    stdout: (s) => { out += s; }, stderr: (s) => { err += s; },
    readStdin: stdin === undefined ? undefined : (max) => new TextEncoder().encode(stdin).subarray(0, max),
  });
  return { code, out, err };
}

function host() {
  const out: FromWorker[] = [];
  const h = new SimHost({ post: (m) => out.push(m), now: () => 0, setTimer: () => 0, clearTimer: () => undefined });
  return { h, out };
}

afterEach(() => { vi.unstubAllGlobals(); });

describe.each(ATTACKS)('limit $limit', (attack) => {
  it('CLI file: exit 2, the message names it, nothing on stdout', () => {
    const file = join(dir, `${attack.limit}.json`);
    writeFileSync(file, attack.text);
    const r = cli([file]);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(attack.message);
    expect(r.out).toBe('');
  });

  it('CLI stdin (-): the same', () => {
    const r = cli(['-'], attack.text);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(attack.message);
    expect(r.err).toMatch(/stdin|mooring\.lines|vessel|description/);
  });

  it('analysis commands read through the same limits', () => {
    const r = cli(['decay', '-'], attack.text);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(attack.message);
  });

  it('upload text and localStorage: refused with the same message', () => {
    const up = parseScenarioText(attack.text, { source: 'file', name: 'x.json' });
    expect(up.ok).toBe(false);
    if (!up.ok) expect(up.issues[0].message).toMatch(attack.message);
    const storage = new Map<string, string>([[STORAGE_KEY, attack.text]]);
    vi.stubGlobal('localStorage', { getItem: (k: string) => storage.get(k) ?? null, setItem: (k: string, v: string) => { storage.set(k, v); } });
    const stored = loadStored();
    expect(stored?.ok).toBe(false);
    if (stored && !stored.ok) expect(stored.issues[0].message).toMatch(attack.message);
  });

  it('share link: refused (the size limit before decoding, the others after)', () => {
    const payload = toBase64Url(attack.text);
    const r = scenarioFromHash(`#${HASH_KEY}=${payload}`);
    expect(r?.ok).toBe(false);
    if (r && !r.ok) {
      if (payload.length > MAX_URL_PAYLOAD_CHARS) expect(r.issues[0].message).toMatch(/a scenario link is .*beyond the 100 kB limit/);
      else expect(r.issues[0].message).toMatch(attack.message);
    }
  });

  it.skipIf(attack.value === undefined)('worker messages (load, live, export, analyses): refused naming it', () => {
    const { h, out } = host();
    h.handle({ type: 'load', epoch: 1, scenario: attack.value });
    const invalid = out.find((m) => m.type === 'invalid');
    expect(invalid && invalid.type === 'invalid' && invalid.issues[0].message).toMatch(attack.message);
    h.handle({ type: 'load', epoch: 2, scenario: { simulation: { duration_s: 1 } } });
    h.handle({ type: 'live', epoch: 2, scenario: attack.value });
    const live = out.find((m) => m.type === 'live-rejected');
    expect(live && live.type === 'live-rejected' && live.issues[0].message).toMatch(attack.message);
    h.handle({ type: 'export', id: 7, scenario: attack.value, duration: 1, command: 'simulate' });
    const csv = out.find((m) => m.type === 'csv');
    expect(csv && csv.type === 'csv' && csv.text).toBe('');
    expect(csv && csv.type === 'csv' && csv.failure).toMatch(attack.message);
    h.handle({ type: 'analyse-decay', id: 8, scenario: attack.value });
    const an = out.find((m) => m.type === 'analysis-error');
    expect(an && an.type === 'analysis-error' && an.message).toMatch(attack.message);
  });
});

describe('other entrances', () => {
  it('a share link over the payload limit is refused before decoding; a damaged one says so; a stored scenario over the limit is not saved', () => {
    const r = scenarioFromHash(`#${HASH_KEY}=${'A'.repeat(MAX_URL_PAYLOAD_CHARS + 1)}`);
    expect(r).toEqual({ ok: false, issues: [{ path: '(scenario)', message: expect.stringMatching(/a scenario link is more than 100 kB, beyond the 100 kB limit/) }] });
    const damaged = scenarioFromHash(`#${HASH_KEY}=${toBase64Url('{"vessel":{"fullness":0.6}}').slice(0, 10)}`);
    expect(damaged?.ok).toBe(false);
    expect(scenarioFromHash('#other=1')).toBeNull();
    const storage = new Map<string, string>();
    vi.stubGlobal('localStorage', { getItem: (k: string) => storage.get(k) ?? null, setItem: (k: string, v: string) => { storage.set(k, v); } });
    expect(store({ description: 'x'.repeat(1_000_001) })).toBe(false);
    expect(storage.size).toBe(0);
    expect(store({ vessel: { fullness: 0.6 } })).toBe(true);
    expect(loadStored()).toEqual({ ok: true, value: { vessel: { fullness: 0.6 } } });
    // A truncated entry: refused with a reason (the page shows it and uses the defaults).
    storage.set(STORAGE_KEY, '{"vessel":{"fulln');
    const cut = loadStored();
    expect(cut?.ok).toBe(false);
    if (cut && !cut.ok) expect(cut.issues[0].message).toMatch(/a stored scenario is not valid JSON/);
  });

  it('--set: an argument over MAX_ARGUMENT_CHARS is refused without echoing it whole; hex is not a number', () => {
    const long = cli(['--set', `vessel.${'x'.repeat(200_000)}=1`]);
    expect(long.code).toBe(EXIT_INVALID);
    expect(long.err).toMatch(new RegExp(`--set: a value of 200009 characters .*beyond the ${MAX_ARGUMENT_CHARS}-character limit`));
    expect(long.err.length).toBeLessThan(600);
    const hex = cli(['--preset', 'free-roll', '--set', 'initial.roll_deg=0x10']);
    expect(hex.code).toBe(EXIT_INVALID);
    expect(hex.err).toMatch(/initial\.roll_deg must be a finite number in \[-45, 45\] deg, got the text "0x10"/);
  });

  it('/dev/zero: at most limit + 1 bytes are read, exit 2 at once', () => {
    const r = cli(['/dev/zero']);
    expect(r.code).toBe(EXIT_INVALID);
    expect(r.err).toMatch(/\/dev\/zero \(a scenario file\) is more than 1\.0 MB, beyond the 1\.0 MB limit/);
  });
});
