/**
 * `sweep plan | run | gather | emit` as users run them: in-process through mainAsync (the same
 * entry as the process) and, for a kill and the environment's shard variables, as processes.
 */
import { spawn, spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { chmodSync, existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { EventEmitter } from 'node:events';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { mainAsync } from '../../src/cli/main.ts';
import { readParquetFile } from '../../src/cli/parquet.ts';
import { resolveShard } from '../../src/cli/sweep/run.ts';
import { canonicalJson } from '../../src/physics/sweep/design.ts';
import { validate } from '../../src/physics/scenario/sections.ts';
import { scenarioToJson } from '../../src/physics/scenario/validate.ts';

const dir = mkdtempSync(join(tmpdir(), 'seakeep-sweep-'));

async function cli(args: readonly string[], signals = new EventEmitter()): Promise<{ code: number; out: string; err: string }> {
  let out = '', err = '';
  const code = await mainAsync(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; } }, signals);
  return { code, out, err };
}

/** The CLI as a process (`npm run simulate`'s bundle, whose worker threads load it as it is). */
function proc(args: readonly string[], env: Record<string, string> = {}): { code: number; out: string; err: string } {
  const p = spawnSync(process.execPath, ['scripts/simulate.mjs', ...args], { encoding: 'utf8', env: { ...process.env, ...env }, maxBuffer: 1 << 26 });
  return { code: p.status ?? -1, out: p.stdout, err: p.stderr };
}

function spec(name: string, body: unknown): string {
  const f = join(dir, name);
  writeFileSync(f, JSON.stringify(body));
  return f;
}

const SMALL = {
  base: { preset: 'wave-mooring', set: { 'simulation.duration_s': 40 } },
  vary: { 'sea.regular.amplitude_m': [0.5, 1.0, 1.5], 'sea.direction_deg': { from: 0, to: 90, step: 45 } },
  design: 'full-factorial',
};

function planLines(file: string): Record<string, unknown>[] {
  return readFileSync(file, 'utf8').trim().split('\n').map((l) => JSON.parse(l) as Record<string, unknown>);
}

const sha1 = (f: string) => createHash('sha1').update(readFileSync(f)).digest('hex');

describe('sweep plan', () => {
  it("the issue's example: 9 cases, each a validated complete scenario whose id is the hash of its canonical JSON, the plan's hash on every line", async () => {
    const out = join(dir, 'small.jsonl');
    const r = await cli(['sweep', 'plan', spec('small.json', SMALL), '--out', out]);
    expect(r.code, r.err).toBe(0);
    const [header, ...cases] = planLines(out);
    expect(header.kind).toBe('plan');
    expect(header.cases).toBe(9);
    expect(cases.map((c) => c.inputs)).toEqual([0.5, 1, 1.5].flatMap((a) => [0, 45, 90].map((d) => ({ 'sea.regular.amplitude_m': a, 'sea.direction_deg': d }))));
    for (const c of cases) {
      expect(c.plan).toBe(header.plan);
      const v = validate(c.scenario);
      expect(v.ok).toBe(true);
      if (!v.ok) continue;
      // Complete (defaults filled) and the id is its SHA-256's first 16 hex digits.
      expect(scenarioToJson(v.scenario)).toEqual(c.scenario);
      expect(c.id).toBe(createHash('sha256').update(canonicalJson(c.scenario)).digest('hex').slice(0, 16));
      expect((c.scenario as { simulation: { duration_s: number } }).simulation.duration_s).toBe(40);
    }
    expect(new Set(cases.map((c) => c.id)).size).toBe(9);
  });

  it('stable: the same ids from a reordered specification, and from another process with another locale and time zone', async () => {
    const a = join(dir, 'stable-a.jsonl'), b = join(dir, 'stable-b.jsonl'), c = join(dir, 'stable-c.jsonl');
    await cli(['sweep', 'plan', spec('stable.json', SMALL), '--out', a]);
    const reordered = { design: 'full-factorial', vary: SMALL.vary, base: { set: SMALL.base.set, preset: 'wave-mooring' } };
    await cli(['sweep', 'plan', spec('stable2.json', reordered), '--out', b]);
    const ids = (f: string) => planLines(f).map((l) => l.id ?? l.plan);
    expect(ids(b)).toEqual(ids(a));
    const p = spawnSync(process.execPath, ['scripts/simulate.mjs', 'sweep', 'plan', join(dir, 'stable.json'), '--out', c], { env: { ...process.env, TZ: 'Pacific/Chatham', LANG: 'tr_TR.UTF-8', LC_ALL: 'tr_TR.UTF-8' }, encoding: 'utf8' });
    expect(p.status, p.stderr).toBe(0);
    expect(sha1(c)).toBe(sha1(a));
  }, 60_000);

  it('a Latin hypercube: one sample per stratum of every range, the same cases for the same seed, others for another', async () => {
    const lhs = { base: { preset: 'jonswap', set: { 'simulation.duration_s': 60 } }, design: 'latin-hypercube', samples: 20, seed: 7,
      vary: { 'sea.irregular.hs_m': { from: 1, to: 3 }, 'sea.irregular.tp_s': { from: 6, to: 12 }, 'sea.direction_deg': [150, 180] } };
    const a = join(dir, 'lhs-a.jsonl'), b = join(dir, 'lhs-b.jsonl'), c = join(dir, 'lhs-c.jsonl');
    expect((await cli(['sweep', 'plan', spec('lhs.json', lhs), '--out', a])).code).toBe(0);
    await cli(['sweep', 'plan', spec('lhs.json', lhs), '--out', b]);
    await cli(['sweep', 'plan', spec('lhs2.json', { ...lhs, seed: 8 }), '--out', c]);
    expect(sha1(b)).toBe(sha1(a));
    const cases = planLines(a).slice(1).map((l) => l.inputs as Record<string, number>);
    const cases8 = planLines(c).slice(1).map((l) => l.inputs as Record<string, number>);
    expect(cases8).not.toEqual(cases);
    for (const [key, lo, hi] of [['sea.irregular.hs_m', 1, 3], ['sea.irregular.tp_s', 6, 12]] as const) {
      const strata = cases.map((x) => Math.floor((x[key] - lo) / (hi - lo) * 20)).sort((p, q) => p - q);
      expect(strata).toEqual(Array.from({ length: 20 }, (_, i) => i));
    }
    expect(cases.filter((x) => x['sea.direction_deg'] === 150).length).toBe(10);
  });

  it('an explicit table, seeds crossed with every case, timed changes (@T:path) added as events', async () => {
    const t = { base: { preset: 'jonswap', set: { 'simulation.duration_s': 60 } }, design: 'table',
      table: { columns: ['sea.irregular.hs_m', '@30:sea.irregular.hs_m'], rows: [[1, 2], [2, 1]] }, seeds: { from: 1, count: 3 } };
    const out = join(dir, 'table.jsonl');
    const r = await cli(['sweep', 'plan', spec('table.json', t), '--out', out]);
    expect(r.code, r.err).toBe(0);
    const cases = planLines(out).slice(1);
    expect(cases.length).toBe(6);
    expect(cases[4].inputs).toEqual({ 'sea.irregular.hs_m': 2, '@30:sea.irregular.hs_m': 1, 'sea.irregular.seed': 2 });
    const sc = cases[4].scenario as { sea: { irregular: { hs_m: number; seed: number } }; events: unknown };
    expect(sc.sea.irregular).toMatchObject({ hs_m: 2, seed: 2 });
    expect(sc.events).toEqual([{ t_s: 30, set: { 'sea.irregular.hs_m': 1 } }]);
  });

  it('refused, with the field and the value named: unknown and reset-only paths, empty ranges, a plan over the case limit without --allow-large, invalid cases', async () => {
    const refused = async (body: unknown, pattern: RegExp, extra: string[] = []) => {
      const r = await cli(['sweep', 'plan', spec('bad.json', body), '--out', join(dir, 'bad.jsonl'), ...extra]);
      expect(r.code, r.err).toBe(2);
      expect(r.err).toMatch(pattern);
      return r;
    };
    await refused({ ...SMALL, vary: { 'sea.regular.amplitud_m': [1] } }, /vary: unknown field 'sea\.regular\.amplitud_m'/);
    await refused({ ...SMALL, vary: { '@30:sea.ramp_s': [1, 2] } }, /'@30:sea\.ramp_s' is a timed change of sea\.ramp_s, a reset-only field/);
    await refused({ ...SMALL, vary: { 'mooring.reconnect_lines': [true] } }, /event-only action/);
    await refused({ ...SMALL, base: { preset: 'wave-mooring', set: { 'sea.nope': 1 } } }, /base\.set: unknown field 'sea\.nope'/);
    await refused({ ...SMALL, vary: { 'sea.direction_deg': { from: 90, to: 0, step: 45 } } }, /the range from 90 to 0 is empty/);
    await refused({ ...SMALL, vary: { 'sea.direction_deg': [] } }, /the list of values is empty/);
    await refused({ ...SMALL, vary: { 'sea.direction_deg': { from: 0, to: 90, step: 0 } } }, /step must be > 0/);
    await refused({ ...SMALL, design: 'latin-hypercube', samples: 5, vary: { 'sea.direction_deg': { from: 10, to: 10 } } }, /from 10 to 10 is empty/);
    const big = { ...SMALL, vary: { 'sea.direction_deg': { from: 0, to: 100.1, step: 0.01 } } };
    await refused(big, /10011 values, beyond the plan's limit of 10000 cases/);
    await refused({ ...SMALL, vary: { 'sea.regular.amplitude_m': [0.5, -1] } }, /case 1 \(sea\.regular\.amplitude_m=-1\): sea\.regular\.amplitude_m: .*-1/);
    await refused({ ...SMALL, vary: { 'sea.regular.amplitude_m': [1, 1] } }, /case 1 .* is the same scenario as case 0/);
    await refused({ ...SMALL, statistics: { channels: ['z_mm'] } }, /unknown channel 'z_mm'/);
    await refused({ ...SMALL, bogus: 1 }, /unknown key 'bogus'/);
  });

  it('--allow-large lifts the case limit (checked on the count, before any case is built)', async () => {
    const big = { base: { preset: 'free-roll', set: { 'simulation.duration_s': 1 } }, vary: { 'initial.roll_deg': { from: 0, to: 10.0009, step: 0.001 } } };
    const without = await cli(['sweep', 'plan', spec('big.json', big), '--out', join(dir, 'big.jsonl')]);
    expect(without.code).toBe(2);
    expect(without.err).toMatch(/beyond the plan's limit of 10000 cases/);
    const r = await cli(['sweep', 'plan', spec('big.json', big), '--out', join(dir, 'big.jsonl'), '--allow-large']);
    expect(r.code, r.err).toBe(0);
    expect(planLines(join(dir, 'big.jsonl')).length).toBe(10002);
  }, 120_000);
});

describe('sweep run and gather', () => {
  it('a sweep over 3 shards (2 threads each) gathers to the very bytes of the one-shard sweep; rows sorted by case id', async () => {
    const plan = join(dir, 'shards.jsonl');
    await cli(['sweep', 'plan', spec('shards.json', SMALL), '--out', plan]);
    const one = join(dir, 'one'), three = join(dir, 'three');
    const r1 = await cli(['sweep', 'run', plan, '--count', '1', '--index', '0', '--jobs', '1', '--out', one]);
    expect(r1.code, r1.err).toBe(0);
    for (let i = 0; i < 3; i++) {
      const r = proc(['sweep', 'run', plan, '--index', String(i), '--count', '3', '--jobs', '2', '--out', three]);
      expect(r.code, r.err).toBe(0);
      expect(r.err).toMatch(new RegExp(`shard-${i}-of-3 .*: 3 cases, 3 run on 2 threads`));
    }
    for (const [d, f] of [[one, 'one.parquet'], [three, 'three.parquet'], [one, 'one.csv'], [three, 'three.csv']]) {
      const g = await cli(['sweep', 'gather', d, '--out', join(dir, f)]);
      expect(g.code, g.err).toBe(0);
    }
    expect(sha1(join(dir, 'three.parquet'))).toBe(sha1(join(dir, 'one.parquet')));
    expect(readFileSync(join(dir, 'three.csv'), 'utf8')).toBe(readFileSync(join(dir, 'one.csv'), 'utf8'));
    const t = await readParquetFile(join(dir, 'one.parquet'));
    expect(t.rows.length).toBe(9);
    const ids = t.rows.map((r) => r.case_id as string);
    expect(ids).toEqual([...ids].sort());
    expect(t.columns.slice(0, 7)).toEqual(['case_id', 'case_index', 'status', 'error', 'warnings', 'sea.regular.amplitude_m', 'sea.direction_deg']);
    for (const c of ['z_m_mean', 'z_m_std', 'z_m_sig', 'z_m_tz', 'z_m_mpm', 'roll_deg_max', 'wave_elev_m_sig', 'bow_starboard_tension_kN_max_over_mbl', 'stern_starboard_status_max']) expect(t.columns).toContain(c);
    const meta = JSON.parse(t.meta['seakeep.sweep']) as { statistics_info: { window: string } };
    expect(meta.statistics_info.window).toMatch(/start-up ramp/);
    expect(t.rows.every((r) => r.stats_from_s === 22 && r.status === 'ok')).toBe(true);
    // The table against the case records: the same numbers.
    const rec = JSON.parse(readFileSync(join(one, 'cases', `${ids[0]}.json`), 'utf8')) as { stats: Record<string, number> };
    expect(t.rows[0].z_m_std).toBe(rec.stats.z_m_std);
  }, 120_000);

  it('resume: a shard stopped after two cases keeps them, and a second run redoes only the missing ones', async () => {
    const plan = join(dir, 'resume.jsonl');
    await cli(['sweep', 'plan', spec('resume.json', SMALL), '--out', plan]);
    const out = join(dir, 'resume');
    const signals = new EventEmitter();
    let count = 0;
    const io = {
      stdout: () => undefined,
      stderr: () => undefined,
    };
    // SIGTERM once two case records exist.
    const watcher = setInterval(() => {
      count = existsSync(join(out, 'cases')) ? readdirSync(join(out, 'cases')).filter((n) => n.endsWith('.json')).length : 0;
      if (count >= 2) signals.emit('SIGTERM');
    }, 1);
    const code = await mainAsync(['sweep', 'run', plan, '--jobs', '1', '--out', out], io, signals);
    clearInterval(watcher);
    expect(code).toBe(143);
    const kept = readdirSync(join(out, 'cases')).length;
    expect(kept).toBeGreaterThanOrEqual(2);
    expect(kept).toBeLessThan(9);
    expect(existsSync(join(out, 'shard-0-of-1.json'))).toBe(false);
    const before = Object.fromEntries(readdirSync(join(out, 'cases')).map((n) => [n, statSync(join(out, 'cases', n)).mtimeMs]));
    const again = proc(['sweep', 'run', plan, '--jobs', '2', '--out', out]);
    expect(again.code, again.err).toBe(0);
    expect(again.err).toContain(`${9 - kept} run on ${9 - kept === 1 ? '1 thread' : '2 threads'}, ${kept} already done`);
    for (const [n, t] of Object.entries(before)) expect(statSync(join(out, 'cases', n)).mtimeMs).toBe(t);
    const third = await cli(['sweep', 'run', plan, '--jobs', '1', '--out', out]);
    expect(third.err).toContain('0 run on 1 thread, 9 already done');
  }, 120_000);

  it('a failing case is recorded with its reason and the shard goes on; --retry-failed runs it again', async () => {
    const body = { base: { preset: 'free-roll', set: { 'simulation.duration_s': 120 } }, vary: { 'solver.max_steps': [100, 50000] } };
    const plan = join(dir, 'fail.jsonl'), out = join(dir, 'fail');
    await cli(['sweep', 'plan', spec('fail.json', body), '--out', plan]);
    const r = proc(['sweep', 'run', plan, '--out', out, '--jobs', '2']);
    expect(r.code, r.err).toBe(0);
    expect(r.err).toMatch(/case 0 \([0-9a-f]{16}\) failed: integration failure: .*100/);
    expect(r.err).toContain('1 failed (recorded with their reasons)');
    const g = await cli(['sweep', 'gather', out, '--out', join(dir, 'fail.parquet')]);
    expect(g.code, g.err).toBe(0);
    const t = await readParquetFile(join(dir, 'fail.parquet'));
    const failed = t.rows.find((x) => x.status === 'failed')!;
    expect(failed.error).toMatch(/integration failure/);
    expect(failed.z_m_std).toBe(null);
    expect(t.rows.find((x) => x.status === 'ok')!.roll_deg_std).toBeGreaterThan(0);
    expect((await cli(['sweep', 'run', plan, '--jobs', '1', '--out', out])).err).toContain('0 run on 1 thread, 2 already done');
    expect((await cli(['sweep', 'run', plan, '--jobs', '1', '--out', out, '--retry-failed'])).err).toContain('1 run on 1 thread, 1 already done');
  }, 60_000);

  it('--series writes each case\'s time series as Parquet: the rows of the CSV run of the same scenario, bit for bit', async () => {
    const body = { base: { preset: 'free-roll', set: { 'simulation.duration_s': 5 } }, vary: { 'initial.roll_deg': [2, 4] } };
    const plan = join(dir, 'series.jsonl'), out = join(dir, 'series');
    await cli(['sweep', 'plan', spec('series.json', body), '--out', plan]);
    expect((await cli(['sweep', 'run', plan, '--jobs', '1', '--out', out, '--series'])).code).toBe(0);
    const c = planLines(plan)[2] as { id: string; scenario: unknown };
    const t = await readParquetFile(join(out, 'series', `${c.id}.parquet`));
    writeFileSync(join(dir, 'series-case.json'), JSON.stringify(c.scenario));
    const csv = await cli([join(dir, 'series-case.json')]);
    const lines = csv.out.split('\n').filter((l) => l && !l.startsWith('#'));
    expect(t.columns).toEqual(lines[0].split(','));
    expect(t.rows.length).toBe(lines.length - 1);
    t.rows.forEach((row, i) => {
      const cells = lines[i + 1].split(',').map(Number);
      t.columns.forEach((name, j) => expect(Object.is(row[name], cells[j]) || (cells[j] === 0 && row[name] === 0), `${name} row ${i}`).toBe(true));
    });
    expect(JSON.parse(t.meta['seakeep.case']).id).toBe(c.id);
  });

  it('refused: a shard from another plan (gather), results of another plan in the folder (run), a missing shard without --allow-partial, an edited plan, an unwritable folder', async () => {
    const a = join(dir, 'pa.jsonl'), b = join(dir, 'pb.jsonl');
    await cli(['sweep', 'plan', spec('pa.json', SMALL), '--out', a]);
    await cli(['sweep', 'plan', spec('pb.json', { ...SMALL, vary: { 'sea.regular.amplitude_m': [0.7, 0.9] } }), '--out', b]);
    const mixed = join(dir, 'mixed');
    expect((await cli(['sweep', 'run', b, '--jobs', '1', '--out', join(dir, 'mixed-b')])).code).toBe(0);
    expect((await cli(['sweep', 'run', a, '--index', '0', '--count', '3', '--jobs', '1', '--out', mixed])).code).toBe(0);
    // Another plan's shard copied in.
    writeFileSync(join(mixed, 'shard-0-of-1.json'), readFileSync(join(dir, 'mixed-b', 'shard-0-of-1.json')));
    writeFileSync(join(mixed, 'shard-0-of-1.parquet'), readFileSync(join(dir, 'mixed-b', 'shard-0-of-1.parquet')));
    const g = await cli(['sweep', 'gather', mixed, '--out', join(dir, 'mixed.parquet'), '--plan', a]);
    expect(g.code).toBe(2);
    expect(g.err).toMatch(/shard-0-of-1\.json is a shard of plan [0-9a-f]{16}, not of the plan .*pa\.jsonl/);
    rmSync(join(mixed, 'shard-0-of-1.json'));
    const partial = await cli(['sweep', 'gather', mixed, '--out', join(dir, 'mixed.parquet'), '--plan', a]);
    expect(partial.code).toBe(2);
    expect(partial.err).toMatch(/6 of 9 cases of plan [0-9a-f]{16} are missing .*of 3 shards, 1, 2 missing; cases 1, 2, 4, 5, 7, 8\): run the missing shards .* --allow-partial/);
    const allowed = await cli(['sweep', 'gather', mixed, '--out', join(dir, 'mixed.parquet'), '--allow-partial']);
    expect(allowed.code, allowed.err).toBe(0);
    expect(allowed.err).toMatch(/warning: 6 of 9 cases/);
    expect((await readParquetFile(join(dir, 'mixed.parquet'))).rows.length).toBe(3);
    // A folder holding another plan's case records.
    const other = await cli(['sweep', 'run', a, '--jobs', '1', '--out', join(dir, 'mixed-b')]);
    expect(other.code).toBe(2);
    expect(other.err).toMatch(/mixed-b holds the results of plan [0-9a-f]{16} .*, not of this plan [0-9a-f]{16}: give another --out folder/);
    // An edited plan line.
    const edited = join(dir, 'edited.jsonl');
    writeFileSync(edited, readFileSync(a, 'utf8').replace('"amplitude_m":1.5', '"amplitude_m":1.25'));
    const e = await cli(['sweep', 'run', edited, '--jobs', '1', '--out', join(dir, 'edited')]);
    expect(e.code).toBe(2);
    expect(e.err).toMatch(/line \d+: case \d+'s id [0-9a-f]{16} is not the hash of its scenario/);
    // Output errors: exit 4 naming the path.
    writeFileSync(join(dir, 'afile'), '');
    const bad = await cli(['sweep', 'run', a, '--jobs', '1', '--out', join(dir, 'afile', 'sub')]);
    expect(bad.code).toBe(4);
    expect(bad.err).toMatch(/cannot create the folder .*afile\/sub: ENOTDIR/);
    if (process.getuid?.() !== 0) {
      const ro = join(dir, 'readonly');
      mkdirSync(join(ro, 'cases'), { recursive: true });
      chmodSync(join(ro, 'cases'), 0o555);
      const r = await cli(['sweep', 'run', a, '--jobs', '1', '--out', ro]);
      expect(r.code).toBe(4);
      expect(r.err).toMatch(/cannot write .*readonly\/cases\/[0-9a-f]{16}\.json: EACCES/);
    }
    if (existsSync('/dev/full')) {
      const full = await cli(['sweep', 'plan', spec('full.json', SMALL), '--out', '/dev/full']);
      expect(full.code).toBe(4);
      expect(full.err).toMatch(/cannot write \/dev\/full: ENOSPC/);
    }
  }, 120_000);
});

describe('shards from the engines\' variables', () => {
  it('--index/--count, Slurm, a Kubernetes Indexed Job, AWS Batch; refusals name the variable', () => {
    expect(resolveShard(undefined, undefined, {})).toMatchObject({ index: 0, count: 1 });
    expect(resolveShard(2, 3, { SLURM_ARRAY_TASK_ID: '0' })).toMatchObject({ index: 2, count: 3, source: '--index' });
    expect(resolveShard(undefined, undefined, { SLURM_ARRAY_TASK_ID: '5', SLURM_ARRAY_TASK_MIN: '4', SLURM_ARRAY_TASK_COUNT: '3' })).toMatchObject({ index: 1, count: 3, source: 'SLURM_ARRAY_TASK_ID' });
    expect(resolveShard(undefined, undefined, { JOB_COMPLETION_INDEX: '4', SEAKEEP_SHARD_COUNT: '10' })).toMatchObject({ index: 4, count: 10 });
    expect(resolveShard(undefined, 7, { JOB_COMPLETION_INDEX: '4' })).toMatchObject({ index: 4, count: 7 });
    expect(resolveShard(undefined, undefined, { AWS_BATCH_JOB_ARRAY_INDEX: '9', AWS_BATCH_JOB_ARRAY_SIZE: '10' })).toMatchObject({ index: 9, count: 10 });
    expect(() => resolveShard(undefined, undefined, { JOB_COMPLETION_INDEX: '4' })).toThrow(/give --count N or set SEAKEEP_SHARD_COUNT/);
    expect(() => resolveShard(undefined, undefined, { AWS_BATCH_JOB_ARRAY_INDEX: '10', AWS_BATCH_JOB_ARRAY_SIZE: '10' })).toThrow(/index 10 \(AWS_BATCH_JOB_ARRAY_INDEX\) must be in \[0, 9\]/);
    expect(() => resolveShard(undefined, 3, {})).toThrow(/--count 3 needs --index/);
    expect(() => resolveShard(undefined, undefined, { SLURM_ARRAY_TASK_ID: 'x' })).toThrow(/SLURM_ARRAY_TASK_ID must be a whole number/);
    expect(() => resolveShard(undefined, undefined, { SLURM_ARRAY_TASK_ID: '2', SLURM_ARRAY_TASK_COUNT: '3', SLURM_ARRAY_TASK_STEP: '2' })).toThrow(/step of 2/);
  });

  it('a real kill (SIGKILL) of a shard process: the rerun redoes only the missing cases and the table is the uninterrupted one', async () => {
    const body = { base: { preset: 'wave-mooring', set: { 'simulation.duration_s': 200 } }, vary: { 'sea.regular.amplitude_m': { from: 0.2, to: 1.6, step: 0.1 } } };
    const plan = join(dir, 'kill.jsonl'), out = join(dir, 'kill');
    await cli(['sweep', 'plan', spec('kill.json', body), '--out', plan]);
    const child = spawn(process.execPath, ['scripts/simulate.mjs', 'sweep', 'run', plan, '--out', out], { stdio: 'ignore', env: { ...process.env, AWS_BATCH_JOB_ARRAY_INDEX: '0', AWS_BATCH_JOB_ARRAY_SIZE: '1', SLURM_ARRAY_TASK_ID: '' } });
    const exited = new Promise<number | null>((r) => child.on('exit', (c, s) => r(s === 'SIGKILL' ? -9 : c)));
    const done = () => (existsSync(join(out, 'cases')) ? readdirSync(join(out, 'cases')).filter((n) => /^[0-9a-f]{16}\.json$/.test(n)).length : 0);
    for (let i = 0; i < 6000 && done() < 3; i++) await new Promise((r) => setTimeout(r, 5));
    child.kill('SIGKILL');
    expect(await exited).toBe(-9);
    const kept = done();
    expect(kept).toBeGreaterThanOrEqual(3);
    expect(kept).toBeLessThan(15);
    const again = proc(['sweep', 'run', plan, '--out', out]);
    expect(again.code, again.err).toBe(0);
    expect(again.err).toMatch(new RegExp(`${15 - kept} run on \\d threads?, ${kept} already done`));
    const fresh = join(dir, 'kill-fresh');
    proc(['sweep', 'run', plan, '--out', fresh, '--jobs', '1']);
    await cli(['sweep', 'gather', out, '--out', join(dir, 'kill.parquet')]);
    await cli(['sweep', 'gather', fresh, '--out', join(dir, 'kill-fresh.parquet')]);
    expect(sha1(join(dir, 'kill.parquet'))).toBe(sha1(join(dir, 'kill-fresh.parquet')));
  }, 180_000);
});

describe('sweep emit', () => {
  it('slurm, k8s and aws-batch templates for a plan; help lists every option of the four commands', async () => {
    const plan = join(dir, 'emit.jsonl');
    await cli(['sweep', 'plan', spec('emit.json', SMALL), '--out', plan]);
    const s = await cli(['sweep', 'emit', 'slurm', plan, '--count', '3', '--jobs', '2', '--results', join(dir, 'emit-results')]);
    expect(s.code, s.err).toBe(0);
    // Slurm opens a task's log before its script runs: the folder is made by emit.
    expect(statSync(join(dir, 'emit-results', 'logs')).isDirectory()).toBe(true);
    expect(s.out).toMatch(/#SBATCH --array=0-2\n/);
    expect(s.out).toMatch(/#SBATCH --cpus-per-task=2\n/);
    expect(s.out).toMatch(/exec node \S+scripts\/simulate\.mjs sweep run \S+emit\.jsonl --jobs 2 --out \S+emit-results --quiet/);
    const k = await cli(['sweep', 'emit', 'k8s', plan, '--count', '3']);
    expect(k.out).toMatch(/completionMode: Indexed\n {2}completions: 3\n/);
    expect(k.out).toMatch(/name: SEAKEEP_SHARD_COUNT\n {14}value: "3"/);
    const a = await cli(['sweep', 'emit', 'aws-batch', plan, '--count', '3']);
    expect(JSON.parse(a.out).arrayProperties).toEqual({ size: 3 });
    expect((await cli(['sweep', 'emit', 'aws-batch', plan, '--count', '1'])).err).toMatch(/2 to 10,000 children/);
    expect((await cli(['sweep', 'emit', 'pbs', plan, '--count', '1'])).err).toMatch(/slurm, k8s or aws-batch, got 'pbs'/);
    const help = await cli(['help', 'sweep']);
    const { SWEEP_SPECS } = await import('../../src/cli/sweep/options.ts');
    for (const c of SWEEP_SPECS) {
      expect(help.out).toContain(`usage: npm run simulate -- ${c.name}`);
      for (const o of c.options) expect(help.out, `${c.name} --${o.name}`).toContain(`--${o.name}`);
    }
    expect((await cli(['sweep', 'run', '--help'])).out).toBe(help.out);
  });
});
