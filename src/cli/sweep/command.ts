/**
 * `sweep plan | run | gather | emit` (docs/sweeps.md). Exit codes as every command: 0 success
 * (a shard whose cases failed is a success: each failure is recorded with its reason), 2 invalid
 * input (the field, file or option named), 4 output error (the path named; the cases done stay),
 * 5 gather of a partial results folder without --allow-partial is refused as 2; 130/143
 * interrupted (the cases done stay; the same command resumes).
 */
import { mkdirSync } from 'node:fs';
import { OutputError, fsErrorText, openSink, runWithTurns, type CliIo } from '../io.ts';
import { exitForError, invalidText, setPhase, type FailureContext } from '../failure.ts';
import { InputError } from '../io.ts';
import { OptionError, parseCommand } from '../options.ts';
import { makePlan, planText, readJsonFile, readPlan, MAX_SPEC_BYTES } from './plan.ts';
import { resolveShard, runShardSteps, shardName } from './run.ts';
import { takeEarly } from './pool.ts';
import { gatherShards } from './gather.ts';
import { ENGINES, emitText, type Engine } from './emit.ts';
import { SWEEP_EMIT, SWEEP_GATHER, SWEEP_PLAN, SWEEP_RUN } from './options.ts';

const EXIT_OK = 0, EXIT_INVALID = 2;

function planCommand(args: readonly string[], io: CliIo): number {
  const parsed = parseCommand(SWEEP_PLAN, args);
  if (parsed.file === null) throw new OptionError('sweep plan needs the specification file: sweep plan SPEC.json --out cases.jsonl');
  const spec = readJsonFile(parsed.file, MAX_SPEC_BYTES, 'specification');
  const plan = makePlan(spec, parsed.file, io, parsed.values.get('allow-large') === true);
  const sink = openSink(parsed.values.get('out') as string | undefined, io);
  sink.write(planText(plan));
  sink.close();
  io.stderr(`sweep plan: ${plan.header.cases} cases, plan ${plan.header.plan}, about ${plan.estimatedCpuSeconds.toPrecision(2)} CPU-seconds estimated${sink.target === 'stdout' ? '' : `, written to ${sink.target}`}\n`);
  return EXIT_OK;
}

function* runCommand(args: readonly string[], io: CliIo, stop: () => boolean, env: Readonly<Record<string, string | undefined>>): Generator<void, number> {
  const parsed = parseCommand(SWEEP_RUN, args);
  if (parsed.file === null) throw new OptionError('sweep run needs the plan: sweep run cases.jsonl --out DIR');
  const v = parsed.values;
  const shard = resolveShard(v.get('index') as number | undefined, v.get('count') as number | undefined, env);
  const plan = readPlan(parsed.file);
  const out = v.get('out') as string;
  const r = yield* runShardSteps(plan, shard, {
    out, jobs: v.get('jobs') as number | undefined, series: v.get('series') === true, retryFailed: v.get('retry-failed') === true,
    progress: io.isTTY === true && v.get('quiet') !== true,
  }, io, stop);
  const what = `${shardName(shard)} (index from ${shard.source}) of plan ${plan.header.plan}: ${r.total} cases, ${r.ran} run on ${r.jobs} thread${r.jobs === 1 ? '' : 's'}, ${r.skipped} already done`;
  if (r.interrupted) {
    io.stderr(`sweep run: interrupted: ${what}; ${r.skipped + r.ran} of ${r.total} cases are kept in ${out}/cases: run the same command again to finish the shard\n`);
    return -1;
  }
  io.stderr(`sweep run: ${what}${r.failed > 0 ? `, ${r.failed} failed (recorded with their reasons)` : ''}; table ${out}/${shardName(shard)}.parquet\n`);
  return EXIT_OK;
}

async function gatherCommand(args: readonly string[], io: CliIo): Promise<number> {
  const parsed = parseCommand(SWEEP_GATHER, args);
  if (parsed.file === null) throw new OptionError('sweep gather needs the results folder: sweep gather DIR --out table.parquet');
  const v = parsed.values;
  const r = await gatherShards(parsed.file, {
    out: v.get('out') as string, format: v.get('format') as 'parquet' | 'csv' | undefined,
    planFile: v.get('plan') as string | undefined, allowPartial: v.get('allow-partial') === true,
  }, io);
  io.stderr(`sweep gather: ${r.rows} cases from ${r.shards} shard${r.shards === 1 ? '' : 's'} written to ${v.get('out') as string} (${r.format})${r.missing > 0 ? `; ${r.missing} missing` : ''}\n`);
  return EXIT_OK;
}

function emitCommand(args: readonly string[], io: CliIo): number {
  const engine = args[0] as Engine;
  if (!ENGINES.includes(engine)) throw new OptionError(`sweep emit needs the engine first: slurm, k8s or aws-batch, got '${String(args[0] ?? '').slice(0, 40)}'`);
  const parsed = parseCommand(SWEEP_EMIT, args.slice(1));
  if (parsed.file === null) throw new OptionError(`sweep emit ${engine} needs the plan: sweep emit ${engine} cases.jsonl --count N --out FILE`);
  const v = parsed.values;
  const plan = readPlan(parsed.file);
  const r = emitText(engine, plan, {
    planFile: parsed.file, count: v.get('count') as number, results: v.get('results') as string | undefined,
    jobs: (v.get('jobs') as number | undefined) ?? 1, command: v.get('command') as string | undefined,
    time: (v.get('time') as string | undefined) ?? '01:00:00', image: (v.get('image') as string | undefined) ?? 'seakeep:latest',
  });
  for (const w of r.warnings) io.stderr(`sweep emit: warning: ${w}\n`);
  // Folders the engine needs before the job starts (Slurm's log folder).
  for (const f of r.folders ?? []) {
    try { mkdirSync(f, { recursive: true }); } catch (e) { throw new OutputError(fsErrorText('create the folder', f, e)); }
  }
  if (r.note) io.stderr(`sweep emit: ${r.note}\n`);
  const sink = openSink(v.get('out') as string | undefined, io);
  sink.write(r.text);
  sink.close();
  return EXIT_OK;
}

/** An error's line and exit code: failure.ts's, with the input issues named as the sweep's. */
function failure(sub: string, e: unknown, io: CliIo, ctx: FailureContext): number {
  if (e instanceof InputError) { io.stderr(`sweep ${sub}: ${invalidText(e.issues, 'input')}`); return EXIT_INVALID; }
  return exitForError(e, ctx, io);
}

const SUBS = ['plan', 'run', 'gather', 'emit'];

/**
 * The sweep command, driven asynchronously: `run` gives the event loop a turn between cases (at
 * most 20 ms apart with workers) so that SIGINT/SIGTERM stop it, keeping the cases done.
 */
export async function sweepMain(args: readonly string[], io: CliIo, signals: NodeJS.EventEmitter, sigint: number, sigterm: number, ctx: FailureContext, env: Readonly<Record<string, string | undefined>> = process.env): Promise<number> {
  const sub = args[0] ?? '';
  try {
    setPhase(`sweep ${sub}`);
    if (!SUBS.includes(sub)) throw new OptionError(`sweep needs plan, run, gather or emit, got '${sub.slice(0, 40)}'`);
    if (sub === 'plan') return planCommand(args.slice(1), io);
    if (sub === 'emit') return emitCommand(args.slice(1), io);
    if (sub === 'gather') return await gatherCommand(args.slice(1), io);
    let code: number | null = null;
    const onInt = () => { code ??= sigint; };
    const onTerm = () => { code ??= sigterm; };
    signals.on('SIGINT', onInt);
    signals.on('SIGTERM', onTerm);
    try {
      const r = await runWithTurns(runCommand(args.slice(1), io, () => code !== null, env));
      return r === -1 ? (code ?? sigint) : r;
    } finally {
      signals.off('SIGINT', onInt);
      signals.off('SIGTERM', onTerm);
    }
  } catch (e) {
    return failure(sub, e, io, ctx);
  } finally {
    // Workers started before the CLI loaded (pool.ts) that the run never took: an invalid input.
    takeEarly()?.close();
  }
}
