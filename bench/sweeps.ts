/**
 * Issue 24's bench (one call from bench/run.ts; also `npx tsx bench/sweeps.ts [--quick]` alone):
 *   1. the CLI as a user gets it: whole-process wall and CPU time (the children's user + system,
 *      from bash's `times`) of `npm run simulate` and of the bundle for 600 s and 3 h runs of
 *      wave-mooring and jonswap, beside the in-process figure of the same run (warm, CPU);
 *   2. a 200-case sweep (`sweep run`, wave-mooring 120 s: the goal's) and a 100-case one (600 s
 *      each) at --jobs 1, at --jobs 2, and as the job array's ideal (two independent
 *      `--index i --count 2 --jobs 1` processes started together), interleaved, with the load;
 *   3. Parquet against CSV for the same 600 s time series (`--only=cli|sweep|parquet` runs one section): the output work alone, in process
 *      (interleaved rounds, CPU), and whole processes (`--format parquet` vs CSV); the values
 *      are checked equal (the Parquet read back against the CSV's text).
 * Returns the Markdown lines of its section.
 */
import { spawn, spawnSync } from 'node:child_process';
import { closeSync, mkdtempSync, openSync, readdirSync, readFileSync, rmSync, writeFileSync, writeSync } from 'node:fs';
import { availableParallelism, loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { prepareScenario, runCsv } from '../src/physics/system/run.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';
import { CsvRowBytes } from '../src/physics/output/csv.ts';
import { SinkWriter, parquetBytes, readParquet, type TableColumn } from '../src/cli/parquet.ts';
import { ParquetRows } from '../src/cli/parquetRun.ts';
import { fmt } from './harness.ts';

const root = fileURLToPath(new URL('..', import.meta.url));
const nowMs = () => Number(process.hrtime.bigint()) / 1e6;
const cpuMs = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };
const median = (xs: number[]) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const range = (xs: number[]) => `${fmt(Math.min(...xs))}-${fmt(Math.max(...xs))}`;
const load = () => loadavg().map((x) => x.toFixed(1)).join(' ');

/** Wall and CPU (s) of a shell command, the CPU being its children's (bash `times`). */
function processCost(cmd: string): { wall: number; cpu: number } {
  const t0 = nowMs();
  const r = spawnSync('bash', ['-c', `${cmd} >/dev/null 2>&1; s=$?; times; exit $s`], { cwd: root, encoding: 'utf8' });
  const wall = (nowMs() - t0) / 1000;
  if (r.status !== 0) throw new Error(`${cmd}: exit ${r.status}: ${r.stderr}`);
  const lines = r.stdout.trim().split('\n');
  const m = /(\d+)m([\d.]+)s\s+(\d+)m([\d.]+)s/.exec(lines[lines.length - 1]);
  if (!m) throw new Error(`times: ${r.stdout}`);
  return { wall, cpu: Number(m[1]) * 60 + Number(m[2]) + Number(m[3]) * 60 + Number(m[4]) };
}

/**
 * Wall and per-thread CPU (s) of a process (Linux: each thread's utime + stime from
 * /proc/PID/task/TID/stat, sampled every 10 ms until it exits): the main thread's CPU is a long
 * run's critical path on free cores; the others run beside it.
 */
function threadCost(args: string[], env: Record<string, string>): Promise<{ wall: number; main: number; others: number[] }> {
  return new Promise((resolve, reject) => {
    const t0 = nowMs();
    const child = spawn(process.execPath, args, { cwd: root, stdio: 'ignore', env: { ...process.env, ...env } });
    const last = new Map<number, number>();
    const hz = 100;
    const sample = () => {
      try {
        for (const tid of readdirSync(`/proc/${child.pid}/task`)) {
          const f = readFileSync(`/proc/${child.pid}/task/${tid}/stat`, 'utf8');
          const rest = f.slice(f.lastIndexOf(')') + 2).split(' ');
          last.set(Number(tid), (Number(rest[11]) + Number(rest[12])) / hz);
        }
      } catch { /* exiting */ }
    };
    const timer = setInterval(sample, 10);
    child.on('exit', (code) => {
      clearInterval(timer);
      if (code !== 0) { reject(new Error(`${args.join(' ')}: exit ${code}`)); return; }
      const main = last.get(child.pid!) ?? NaN;
      const others = [...last].filter(([tid]) => tid !== child.pid).map(([, c]) => c).sort((a, b) => b - a);
      resolve({ wall: (nowMs() - t0) / 1000, main, others });
    });
  });
}

/** The CPU ms of every thread of this process but the calling one (Linux; NaN elsewhere). */
function otherThreadsCpuMs(): number {
  try {
    // (A thread's schedstat is its run time in ns, updated at the scheduler's ticks while it runs.)
    const self = readFileSync('/proc/thread-self/stat', 'utf8').split(' ')[0];
    let sum = 0;
    for (const tid of readdirSync('/proc/self/task')) {
      if (tid === self) continue;
      try { sum += Number(readFileSync(`/proc/self/task/${tid}/schedstat`, 'utf8').split(' ')[0]) / 1e6; } catch { /* gone */ }
    }
    return sum;
  } catch { return NaN; }
}

/** Waits until V8's helper threads have stopped (less than 0.05 ms of CPU in 10 ms), at most 1 s; 100 ms where /proc has no threads. */
async function helpersQuiet(): Promise<void> {
  const pause = (ms: number) => new Promise((r) => setTimeout(r, ms));
  let before = otherThreadsCpuMs();
  if (!Number.isFinite(before)) { await pause(100); return; }
  for (let waited = 0; waited < 1000; waited += 10) {
    await pause(10);
    const now = otherThreadsCpuMs();
    if (now - before < 0.05) return;
    before = now;
  }
}

/** The same run in this process, warm (second of two): CPU s. */
function inProcessCpu(preset: string, duration: number): number {
  const once = () => {
    const p = prepareScenario({ ...presetScenario(preset), simulation: { ...(presetScenario(preset) as { simulation?: object }).simulation, duration_s: duration } });
    if (!p.ok) throw new Error('invalid');
    const fd = openSync('/dev/null', 'w');
    const t0 = cpuMs();
    runCsv(p.value, 'bench', (s) => { writeSync(fd, s); }, { writeRows: (b) => { writeSync(fd, b); } });
    closeSync(fd);
    return (cpuMs() - t0) / 1000;
  };
  once();
  return once();
}

export async function sweepsBench(quick = false, only?: 'cli' | 'sweep' | 'parquet'): Promise<string[]> {
  const want = (section: string) => only === undefined || only === section;
  const md: string[] = [];
  const say = (s = '') => { md.push(s); console.log(s); };
  const rounds = quick ? 1 : 3;
  spawnSync(process.execPath, ['scripts/build-cli.mjs'], { cwd: root });
  say('## The CLI as a user gets it, sweeps and Parquet (issue 24, bench/sweeps.ts)');
  say();
  say(`Load average at the start: ${load()} (${quick ? '--quick: one round' : `${rounds} interleaved rounds, medians with the range`}).`);
  say();
  if (want('cli')) {
    // 1. Whole processes.
    const durations = quick ? [600] : [600, 10800];
    const cases = ['wave-mooring', 'jonswap'].flatMap((preset) => durations.map((d) => ({ preset, d })));
    const ways = [
      { name: '`npm run simulate`', cmd: (p: string, d: number) => `npm run -s simulate -- --preset ${p} --duration ${d} --out /dev/null` },
      { name: 'bundle (`node build/cli/seakeep.mjs`)', cmd: (p: string, d: number) => `node build/cli/seakeep.mjs --preset ${p} --duration ${d} --out /dev/null` },
    ];
    const results = new Map<string, { wall: number[]; cpu: number[] }>();
    for (let r = 0; r < rounds; r++) {
      for (const c of cases) for (const w of ways) {
        const key = `${c.preset} ${c.d} ${w.name}`;
        const x = processCost(w.cmd(c.preset, c.d));
        const e = results.get(key) ?? { wall: [], cpu: [] };
        e.wall.push(x.wall); e.cpu.push(x.cpu);
        results.set(key, e);
      }
    }
    const empty = processCost('node -e 0');
    const npmEmpty = processCost('npm run -s simulate -- --preset free-roll --duration 1 --out /dev/null');
    say('| run (CSV to /dev/null) | how | wall s | CPU s | sim s per CPU s | sim s per wall s | in-process warm: sim s per CPU s |');
    say('|---|---|---|---|---|---|---|');
    for (const c of cases) {
      const warm = inProcessCpu(c.preset, c.d);
      for (const w of ways) {
        const e = results.get(`${c.preset} ${c.d} ${w.name}`)!;
        say(`| ${c.preset} ${c.d} s | ${w.name} | ${fmt(median(e.wall))} (${range(e.wall)}) | ${fmt(median(e.cpu))} (${range(e.cpu)}) | ${fmt(c.d / median(e.cpu))} | ${fmt(c.d / median(e.wall))} | ${fmt(c.d / warm)} |`);
      }
    }
    say();
    say(`Start-up: \`node -e 0\` ${fmt(empty.wall)} s wall, ${fmt(empty.cpu)} s CPU; \`npm run simulate -- --preset free-roll --duration 1\` ${fmt(npmEmpty.wall)} s wall, ${fmt(npmEmpty.cpu)} s CPU.`);
    const goal = results.get(`wave-mooring 10800 ${ways[0].name}`);
    if (goal) say(`Goal (a 3-hour storm of the moored barge in under 2 s wall through \`npm run simulate\`): ${fmt(median(goal.wall))} s wall, ${fmt(median(goal.cpu))} s CPU (load ${load()}).`);
    say();
    if (!quick && process.platform === 'linux') {
      // The 3-hour storm's text in the run's thread or on the CSV thread (cli/csvThread.ts), per thread.
      const storm = ['build/cli/seakeep.mjs', '--preset', 'wave-mooring', '--duration', '10800', '--out', '/dev/null', '--quiet'];
      const per: Record<string, { wall: number; main: number; others: number[] }[]> = { '0': [], '1': [] };
      const loadsT: string[] = [];
      for (let r = 0; r < rounds; r++) for (const t of ['0', '1']) { loadsT.push(load()); per[t].push(await threadCost(storm, { SEAKEEP_CSV_THREAD: t })); }
      say('| wave-mooring 10800 s, bundle, CSV to /dev/null | wall s | main thread CPU s (the critical path on free cores) | largest other thread CPU s | all threads CPU s |');
      say('|---|---|---|---|---|');
      for (const [t, name] of [['0', 'text in the run\'s thread (`SEAKEEP_CSV_THREAD=0`)'], ['1', 'text on the CSV thread (the default for this run)']] as const) {
        const xs = per[t];
        say(`| ${name} | ${fmt(median(xs.map((x) => x.wall)))} (${range(xs.map((x) => x.wall))}) | ${fmt(median(xs.map((x) => x.main)))} (${range(xs.map((x) => x.main))}) | ${fmt(median(xs.map((x) => x.others[0] ?? 0)))} | ${fmt(median(xs.map((x) => x.main + x.others.reduce((a, b) => a + b, 0))))} |`);
      }
      say();
      say(`(Per-thread CPU from /proc, 10 ms ticks; V8's own helper threads are the small others. Load average before each run: ${loadsT.join('; ')}.)`);
      say();
    }

  }
  if (want('sweep')) {
    // 2. Sweeps at --jobs 1 and 2, and the job array's ideal: the same plan as two independent
    // shard processes at --jobs 1 started together. First the goal's 200 cases of 120 s, then
    // 100 cases of 600 s (more work per case against the same fixed cost per process).
    const sets = [
      { cases: 200, duration: 120, step: 18, goal: true },
      { cases: 100, duration: 600, step: 36, goal: false },
    ];
    for (const set of sets) {
      const dir = mkdtempSync(join(tmpdir(), 'seakeep-bench-sweep-'));
      try {
        await sweepSet(dir, set.cases, set.duration, set.step, set.goal);
      } finally {
        rmSync(dir, { recursive: true, force: true });
      }
    }
  }
  if (!want('parquet')) return md;
  // 3. Parquet against CSV, the same 600 s series.
  const p = prepareScenario({ ...presetScenario('wave-mooring'), simulation: { ...(presetScenario('wave-mooring') as { simulation?: object }).simulation, duration_s: 600 } });
  if (!p.ok) throw new Error('invalid');
  const sim = p.value.built.simulation;
  const rows: Float64Array[] = [];
  sim.advance(600, (r) => { rows.push(r.slice()); });
  const width = sim.channels.length;
  const columns: TableColumn[] = sim.channels.map((name, c) => ({ name, type: 'DOUBLE', nullable: false, data: Float64Array.from(rows, (r) => r[c]) }));
  const csvOnce = () => {
    const fd = openSync('/dev/null', 'w');
    const w = new CsvRowBytes();
    for (let i = 0; i < rows.length; i++) { w.append(rows[i]); if ((i + 1) % 256 === 0) { writeSync(fd, w.view()); w.clear(); } }
    writeSync(fd, w.view());
    closeSync(fd);
    return w;
  };
  // As `--format parquet` writes (parquetRun.ts): each row copied into the row group's columns,
  // the writer's chunks straight to the descriptor. The same rows and output work as the CSV side.
  const parquetOnce = () => {
    const fd = openSync('/dev/null', 'w');
    const out = new ParquetRows(new SinkWriter((b) => { writeSync(fd, b); }), sim.channels, rows.length + 2);
    for (let i = 0; i < rows.length; i++) out.push(rows[i]);
    out.finish({});
    closeSync(fd);
    return out;
  };
  // Two ways. Warm (the figure of record): each side's objects of its previous round
  // are held until its next one ends, so the classes' maps live on and V8 keeps the code it
  // optimised for them, as in a process that writes one long file. Re-optimised: each round's
  // objects die at the collection before the next, V8 throws away the code that embeds their
  // maps ('weak objects' in --trace-deopt) and every round compiles its writer again (on V8's
  // helper threads, the round running slower code meanwhile), as the first file of a process.
  type Side = 'csv' | 'pq';
  type Way = 'warm' | 'cold';
  const t: Record<Way, Record<Side, number[]>> = { warm: { csv: [], pq: [] }, cold: { csv: [], pq: [] } };
  // Each from a collected heap (npm run bench runs with --expose-gc): the garbage a writer makes
  // is its own cost, not the previous round's; and from a settled one: gc() leaves its sweeping
  // to V8's helper threads, which ran on into the next timed round and were billed to whichever
  // writer came next.
  const gc = (globalThis as { gc?: () => void }).gc ?? (() => undefined);
  const held: Record<Side, unknown> = { csv: null, pq: null };
  // One way after the other: a warm round after a re-optimised one would find its maps dead.
  for (const way of ['cold', 'warm'] as const) {
    for (let r = 0; r < (quick ? 3 : 21); r++) {
      // A B, then B A: neither side always follows the other.
      for (const side of (r % 2 === 0 ? ['csv', 'pq'] : ['pq', 'csv']) as Side[]) {
        if (way === 'cold') held[side] = null;
        gc();
        await helpersQuiet();
        const c0 = cpuMs();
        const made = side === 'csv' ? csvOnce() : parquetOnce();
        t[way][side].push(cpuMs() - c0);
        held[side] = way === 'warm' ? made : null;
      }
    }
  }
  // Same values: the Parquet read back against the CSV text of every cell.
  const w = new CsvRowBytes();
  for (const r of rows) w.append(r);
  const text = w.text().split('\n');
  let bad = 0;
  const back = await readParquet(parquetBytes(columns, {}));
  back.rows.forEach((row, i) => { const cells = text[i].split(','); sim.channels.forEach((name, c) => { if ((row[name] as number) !== Number(cells[c])) bad++; }); });
  const csvBytes = w.length, pqBytes = parquetBytes(columns, {}).length;
  const wholeCsv: number[] = [], wholePq: number[] = [];
  for (let r = 0; r < rounds; r++) {
    wholeCsv.push(processCost('node build/cli/seakeep.mjs --preset wave-mooring --duration 600 --out /dev/null').cpu);
    wholePq.push(processCost(`node build/cli/seakeep.mjs --preset wave-mooring --duration 600 --format parquet --out ${join(tmpdir(), `seakeep-bench-${process.pid}.parquet`)}`).cpu);
  }
  rmSync(join(tmpdir(), `seakeep-bench-${process.pid}.parquet`), { force: true });
  return [...md, ...parquetSection()];

  /**
   * One plan (`cases` cases of wave-mooring `duration` s: amplitude 0.2-2.1 m by 0.1, headings from
   * 0 by `step` deg) run in interleaved rounds three ways: `--jobs 1`, `--jobs 2`, and the job
   * array's ideal, two independent `--index i --count 2 --jobs 1` processes started together (wall
   * to the later one's end, CPU summed): what two cores give two processes that share nothing but
   * the machine (caches, memory bandwidth), the ceiling for `--jobs 2` without shared compiled code.
   */
  async function sweepSet(dir: string, cases: number, duration: number, step: number, goal: boolean): Promise<void> {
    const spec = join(dir, 'spec.json'), plan = join(dir, 'cases.jsonl');
    writeFileSync(spec, JSON.stringify({
      base: { preset: 'wave-mooring', set: { 'simulation.duration_s': duration } },
      vary: { 'sea.regular.amplitude_m': { from: 0.2, to: 2.1, step: 0.1 }, 'sea.direction_deg': { from: 0, to: 162, step } },
    }));
    processCost(`node build/cli/seakeep.mjs sweep plan ${spec} --out ${plan}`);
    const planned = readFileSync(plan, 'utf8').trim().split('\n').length - 1;
    if (planned !== cases) throw new Error(`the bench's plan has ${planned} cases, not ${cases}`);
    type Way = 'j1' | 'j2' | 'array';
    const ways: Way[] = ['j1', 'j2', 'array'];
    const wall: Record<Way, number[]> = { j1: [], j2: [], array: [] };
    const cpu: Record<Way, number[]> = { j1: [], j2: [], array: [] };
    // The cases' own span (the manifest's cases_wall_s: the first case's start to the last one's end).
    const span: Record<Way, number[]> = { j1: [], j2: [], array: [] };
    const manifest = (out: string, shard: string) => JSON.parse(readFileSync(join(out, `${shard}.json`), 'utf8')) as { cases_wall_s: number };
    // Per thread (Linux): the shard's thread, the case workers (the largest others: J of them
    // where J threads fill the cores and the shard's thread only gathers, else J - 1;
    // src/cli/sweep/pool.ts), V8's helpers (the rest).
    const perThread: Record<1 | 2, { main: number; workers: number; busiest: number; helpers: number }[]> = { 1: [], 2: [] };
    const caseWorkers = (j: number) => (j <= 1 ? 0 : j >= availableParallelism() ? j : j - 1);
    const loads: string[] = [];
    const linux = process.platform === 'linux';
    const runArgs = (out: string, j: number, extra: string[] = []) => ['build/cli/seakeep.mjs', 'sweep', 'run', plan, ...extra, '--jobs', String(j), '--out', out, '--quiet'];
    for (let r = 0; r < rounds; r++) {
      for (const way of ways) {
        const out = join(dir, `r${r}-${way}`);
        loads.push(load());
        if (way === 'array') {
          // Both shards into one folder, as a job array's tasks write.
          const t0 = nowMs();
          // (Per-thread CPU from /proc: NaN where there is none.)
          const xs = await Promise.all([0, 1].map((i) => threadCost(runArgs(out, 1, ['--index', String(i), '--count', '2']), {})));
          wall.array.push((nowMs() - t0) / 1000);
          cpu.array.push(xs.reduce((a, x) => a + x.main + x.others.reduce((b, c) => b + c, 0), 0));
          span.array.push(Math.max(...[0, 1].map((i) => manifest(out, `shard-${i}-of-2`).cases_wall_s)));
          continue;
        }
        const j = way === 'j1' ? 1 : 2;
        if (linux) {
          const x = await threadCost(runArgs(out, j), {});
          const all = x.main + x.others.reduce((a, b) => a + b, 0);
          const mine = x.others.slice(0, caseWorkers(j));
          const workers = mine.reduce((a, b) => a + b, 0);
          wall[way].push(x.wall); cpu[way].push(all);
          perThread[j].push({ main: x.main, workers, busiest: Math.max(x.main, ...mine), helpers: all - x.main - workers });
        } else {
          const x = processCost(`node ${runArgs(out, j).join(' ')}`);
          wall[way].push(x.wall); cpu[way].push(x.cpu);
        }
        span[way].push(manifest(out, 'shard-0-of-1').cases_wall_s);
      }
    }
    const med = (j: 1 | 2, k: 'main' | 'workers' | 'busiest' | 'helpers') => median(perThread[j].map((x) => x[k]));
    const name: Record<Way, string> = {
      j1: '--jobs 1', j2: '--jobs 2',
      array: 'job array\'s ideal: 2 independent processes `--index 0|1 --count 2 --jobs 1` started together',
    };
    say(`| ${cases}-case sweep (wave-mooring ${duration} s each, \`sweep run\`, whole process) | wall s | CPU s (all threads) | the shard's thread CPU s | the case workers' CPU s (all of them) | V8 helper threads CPU s | cases per wall s (whole process) | the cases' span s (first start to last end; the array: the longer shard's) | CPU ms per case |`);
    say('|---|---|---|---|---|---|---|---|---|');
    for (const way of ways) {
      const j = way === 'j2' ? 2 : 1;
      const threads = way !== 'array' && perThread[j].length > 0;
      say(`| ${name[way]} | ${fmt(median(wall[way]))} (${range(wall[way])}) | ${fmt(median(cpu[way]))} (${range(cpu[way])}) | ${threads ? fmt(med(j, 'main')) : '-'} | ${threads && j > 1 ? `${fmt(med(j, 'workers'))} (${caseWorkers(j)})` : '-'} | ${threads ? fmt(med(j, 'helpers')) : '-'} | ${fmt(cases / median(wall[way]))} | ${fmt(median(span[way]))} (${range(span[way])}) | ${fmt(1000 * median(cpu[way]) / cases)} |`);
    }
    say();
    const w1 = median(wall.j1), w2 = median(wall.j2), wa = median(wall.array);
    // Per round too: the ratios of one round's runs, taken minutes apart from the next round's.
    const perRound = (a: Way, b: Way) => wall[a].map((x, i) => fmt(x / wall[b][i])).join(', ');
    say(`Ratios of the medians of the whole processes' wall${goal ? ' (the goal\'s figure: --jobs 2 >= 1.8x --jobs 1 on 2 cores)' : ''}: **--jobs 2 / --jobs 1 ${fmt(w1 / w2)}x** (rounds: ${perRound('j1', 'j2')}); the job array's ideal / --jobs 1 ${fmt(w1 / wa)}x (rounds: ${perRound('j1', 'array')}); --jobs 2 against the ideal ${fmt(wa / w2)}x (above 1: --jobs 2 is faster than two independent processes). The cases' span alone (steady-state throughput): --jobs 2 ${fmt(median(span.j1) / median(span.j2))}x, the array ${fmt(median(span.j1) / median(span.array))}x. From CPU time (2 x CPU of --jobs 1 / CPU of the other: the wall ratio on two free cores when no thread waits): --jobs 2 ${fmt((2 * median(cpu.j1)) / median(cpu.j2))}x, the array ${fmt((2 * median(cpu.j1)) / median(cpu.array))}x. Load average before each run (--jobs 1, --jobs 2, array; by round): ${loads.join('; ')}.`);
    if (perThread[1].length) {
      // On two free cores --jobs 1's wall is its own thread's CPU (V8's helpers run on the other
      // core), --jobs 2's at least half of all its threads' CPU and at least its busiest thread's.
      const free1 = med(1, 'main'), free2 = Math.max(med(2, 'busiest'), median(cpu.j2) / 2);
      say();
      say(`From the per-thread CPU (/proc, 10 ms ticks), on two free cores: --jobs 1 about ${fmt(free1)} s (its thread), --jobs 2 at least ${fmt(free2)} s (half of all its threads, or its busiest one): at most ${fmt(free1 / free2)}x (the critical-path estimate).`);
    }
    say();
  }

  function parquetSection(): string[] {
    const out: string[] = [];
    const s = (x = '') => { out.push(x); console.log(x); };
    s(`| wave-mooring 600 s: ${rows.length} rows x ${width} channels | CPU ms, all threads (median, range) | bytes |`);
    s('|---|---|---|');
    for (const way of ['warm', 'cold'] as const) {
      const how = way === 'warm' ? 'warm' : 're-optimised each round';
      s(`| CSV text (CsvRowBytes, the CLI's rows) to /dev/null, ${how} | ${fmt(median(t[way].csv))} (${range(t[way].csv)}) | ${csvBytes} |`);
      s(`| Parquet (hyparquet-writer's file, DOUBLE PLAIN, uncompressed; rows into columns and written as the CLI does, parquetRun.ts) to /dev/null, ${how} | ${fmt(median(t[way].pq))} (${range(t[way].pq)}) | ${pqBytes} |`);
    }
    s(`| whole process, \`--out\` CSV | ${fmt(1000 * median(wholeCsv))} (${range(wholeCsv.map((x) => 1000 * x))}) | |`);
    s(`| whole process, \`--format parquet\` | ${fmt(1000 * median(wholePq))} (${range(wholePq.map((x) => 1000 * x))}) | |`);
    s();
    const ratio = (way: Way) => fmt(median(t[way].csv) / median(t[way].pq));
    const collected = (globalThis as { gc?: unknown }).gc ? '' : 'NOT from a collected heap here, run with node --expose-gc; ';
    s(`Output work, CSV / Parquet, the process's CPU: **warm ${ratio('warm')}x**, re-optimised each round ${ratio('cold')}x (goal >= 3x; ${collected}each round from a collected heap whose helper threads are idle, in A B / B A order; load average ${load()}); `
      + `values read back from the Parquet file that differ from the CSV's: ${bad} of ${rows.length * width}.`);
    s();
    return out;
  }
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const only = process.argv.find((a) => a.startsWith('--only='))?.slice(7) as 'cli' | 'sweep' | 'parquet' | undefined;
  await sweepsBench(process.argv.includes('--quick'), only);
}
