/**
 * The page's Export recorded CSV against the CLI replay, in Node (issue 25, item 4): the file says
 * the played length as the scenario's duration and lists the warnings of a run of that length, so
 * `npm run simulate -- seakeep-scenario.json --duration T` writes it byte for byte, also where a
 * warning depends on the run's length (jonswap's record length: the page's run was built for
 * 600 s, the recording is 30 s).
 */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main.ts';
import { prepareScenario } from '../../src/physics/system/run.ts';
import { presetScenario } from '../../src/physics/scenario/presets.ts';
import { SimHost } from '../../src/worker/host.ts';
import type { FromWorker, RunInfo } from '../../src/worker/protocol.ts';
import { cliCommand, recordedCsvParts, recordedScenario, SCENARIO_FILE, type Recording } from '../../src/view/exports.ts';
import { RowStore } from '../../src/view/store.ts';

/** What the page holds after playing `seconds` of a scenario: the worker's load, then its rows, events and warnings. */
function recording(scenario: unknown, seconds: number): Recording {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error(JSON.stringify(p.issues));
  const sim = p.value.built.simulation;
  const info = { channels: sim.channels, derived: { ...p.value.built.derived }, warnings: [...sim.warnings] } as unknown as RunInfo;
  const rows = new RowStore(sim.channels);
  sim.advance(seconds, (row) => rows.append(row, 1));
  return { rows, info, scenario: p.value.scenarioJson, warnings: [...sim.warnings], events: [...sim.events], failure: null };
}

/** The worker's answer to 'run-warnings' (what exportRecordedCsv asks a worker for). */
function runWarnings(scenario: unknown) {
  const out: FromWorker[] = [];
  const host = new SimHost({ post: (m) => out.push(m), now: () => 0, setTimer: () => 0, clearTimer: () => undefined });
  host.handle({ type: 'run-warnings', id: 1, scenario });
  const m = out.find((x) => x.type === 'run-warnings');
  if (!m || m.type !== 'run-warnings') throw new Error('no answer');
  expect(m.failure).toBeNull();
  return m.warnings;
}

function cliReplay(scenario: unknown, duration: number): string {
  const dir = mkdtempSync(join(tmpdir(), 'seakeep-recorded-'));
  writeFileSync(join(dir, SCENARIO_FILE), JSON.stringify(scenario, null, 2));
  let out = '';
  const cwd = process.cwd();
  process.chdir(dir);
  try {
    expect(main([SCENARIO_FILE, '--duration', String(duration)], { stdout: (s) => { out += s; }, stderr: () => undefined })).toBe(0);
  } finally {
    process.chdir(cwd);
  }
  return out;
}

describe('Export recorded CSV', () => {
  it('jonswap played 30 s equals the CLI replay with --duration 30, byte for byte', () => {
    const r = recording(presetScenario('jonswap'), 30);
    const last = r.rows.lastTime();
    expect(last).toBe(30);
    const cli = cliReplay(r.scenario, last);
    expect(cli.split('\n')[1]).toBe(`# command: ${cliCommand(last)}`);
    const page = recordedCsvParts(r, runWarnings(recordedScenario(r))).join('');
    expect(page.length).toBeGreaterThan(10000);
    expect(page).toBe(cli);
    // With the warnings of the page's own build (for the scenario's 600 s) the trailer would say
    // "run duration 600 s", which a 30 s replay does not.
    expect(r.info.warnings.some((w) => w.code === 'sea.record_length')).toBe(true);
    expect(recordedCsvParts(r).join('')).not.toBe(cli);
  });

  it('a recording with events after its last row: the file and the CLI replay leave them out alike', () => {
    const base = presetScenario('wave-mooring') as Record<string, unknown>;
    const events = [{ t_s: 2, set: { 'sea.regular.amplitude_m': 0.8 } }, { t_s: 5.2, set: { 'initial.roll_deg': 4 } }];
    const r = recording({ ...base, events }, 5);
    const page = recordedCsvParts(r, runWarnings(recordedScenario(r))).join('');
    expect(page).toBe(cliReplay(r.scenario, 5));
    expect(JSON.parse(page.split('\n')[2].slice('# scenario: '.length)).events).toEqual([events[0]]);
  });
});
