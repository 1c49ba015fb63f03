/**
 * The twin's bench (issue 21): wall time of the CLI's `calibrate` on the shipped examples, with the
 * number of runs each needed, as `npm run simulate` runs it (the precompiled bundle, a fresh process
 * each round; medians of interleaved rounds):
 *  - a 2-parameter decay calibration (linear and quadratic roll damping from the roll-decay
 *    example, the roll radius of gyration given): goal <= 2 s;
 *  - a 3-parameter fit to the 600 s wave record (KG, roll damping ratio, quadratic roll damping,
 *    the moored barge in the measured sea): goal <= 15 s.
 * Called once from bench/run.ts (its section of docs/performance.md); alone: `npx tsx bench/twin.ts [--quick]`.
 */
import { spawnSync } from 'node:child_process';
import { readFileSync, mkdtempSync } from 'node:fs';
import { availableParallelism, tmpdir } from 'node:os';
import { join } from 'node:path';

const DECAY = ['calibrate', '--preset', 'free-roll', '--set', 'vessel.r44_m=3.3', '--measured', 'examples/twin/roll-decay.csv',
  '--map', 'time=Time [s]', '--map', 'roll=Roll [rad]:flip', '--map', 'sway=Sway [m]:flip', '--map', 'heave=Heave [mm]:flip',
  '--fit', 'damping.b44_N_m_s', '--fit', 'damping.b44_quadratic_N_m_s2'];
const WAVES = ['calibrate', '--preset', 'wave-mooring', '--set', 'sea.direction_deg=90', '--measured', 'examples/twin/wave-response.csv',
  '--map', 'time=time (s)', '--map', 'eta=wave elevation (cm)', '--map', 'heave=heave (m):flip', '--map', 'roll=roll (deg)', '--map', 'sway=sway (m)',
  '--fit', 'vessel.kg_m', '--fit', 'damping.roll_damping_ratio', '--fit', 'damping.b44_quadratic_N_m_s2'];

interface Round { wall_ms: number; cpu_s: number; runs: number; iterations: number; values: Record<string, number> }

const quote = (a: string) => `'${a.replace(/'/g, "'\\''")}'`;

function round(args: string[], dir: string, k: number): Round {
  const out = join(dir, `fit-${k}.json`);
  // bash's time gives the child's CPU seconds (user + system, its worker threads included).
  const cmd = `TIMEFORMAT='%U %S'; time ${quote(process.execPath)} scripts/simulate.mjs ${[...args, '--out', out, '--quiet'].map(quote).join(' ')}`;
  const t0 = performance.now();
  const r = spawnSync('bash', ['-c', cmd], { encoding: 'utf8' });
  const wall = performance.now() - t0;
  if (r.status !== 0) throw new Error(`calibrate failed (${r.status}): ${r.stderr}`);
  const [user, sys] = r.stderr.trim().split('\n').at(-1)!.split(' ').map(Number);
  const fit = JSON.parse(readFileSync(out, 'utf8')) as { runs: number; iterations: number; parameters: Record<string, { value: number }> };
  return { wall_ms: wall, cpu_s: user + sys, runs: fit.runs, iterations: fit.iterations, values: Object.fromEntries(Object.entries(fit.parameters).map(([p, v]) => [p, v.value])) };
}

const median = (v: number[]) => { const s = [...v].sort((a, b) => a - b); const m = s.length >> 1; return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]); };

/** The section's markdown lines. */
export function twinBench(quick: boolean): string[] {
  const dir = mkdtempSync(join(tmpdir(), 'seakeep-bench-twin-'));
  spawnSync(process.execPath, ['scripts/build-cli.mjs']);
  const decay: Round[] = [], waves: Round[] = [];
  const n = quick ? 1 : 3;
  for (let k = 0; k < n; k++) {
    decay.push(round(DECAY, dir, 2 * k));
    waves.push(round(WAVES, dir, 2 * k + 1));
  }
  const load = readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ');
  const row = (name: string, goal: string, r: Round[]) => `| ${name} | ${(median(r.map((x) => x.wall_ms)) / 1000).toFixed(2)} (${r.map((x) => (x.wall_ms / 1000).toFixed(2)).join(', ')}) | ${median(r.map((x) => x.cpu_s)).toFixed(2)} | ${goal} | ${r[0].runs} | ${r[0].iterations} | ${Object.entries(r[0].values).map(([p, v]) => `${p} = ${v.toPrecision(5)}`).join('; ')} |`;
  return [
    '## The twin: calibration (`bench/twin.ts`, issue 21)',
    '',
    `\`npm run simulate -- calibrate\` on the shipped examples (docs/twin.md), a fresh process a round, ${n} interleaved round${n > 1 ? 's' : ''} (median first); ${availableParallelism()} cores, load average ${load} at the end (a loaded machine stretches the wall time, not the CPU time). The worker threads: one per fitted field when a run takes 0.15 s or more (the wave fit), none for the decay's 10 ms runs.`,
    '',
    '| calibration | wall s, median (rounds) | CPU s (process and its threads) | wall goal | runs | iterations | fitted |',
    '|---|---|---|---|---|---|---|',
    row('decay, 2 parameters (roll-decay.csv: b44, b44 quadratic; r44 given)', '<= 2 s', decay),
    row('waves, 3 parameters (wave-response.csv, 600 s: KG, roll damping ratio, b44 quadratic)', '<= 15 s', waves),
    '',
  ];
}

if (/bench[\\/]twin\.ts$/.test(process.argv[1] ?? '')) console.log(twinBench(process.argv.includes('--quick')).join('\n'));
