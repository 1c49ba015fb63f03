/**
 * The option tables of `sweep plan | run | gather | emit` (the same grammar and help as every
 * other command: src/cli/options.ts). Types only from there, so either module may load first.
 */
import type { CommandSpec, OptionSpec } from '../options.ts';
import { SWEEP_HARD_MAX_CASES, SWEEP_MAX_CASES } from '../../physics/sweep/design.ts';

const OUT_DIR: OptionSpec = { name: 'out', kind: 'text', value: 'DIR', required: true, example: 'results', help: 'folder of the results (created; a rerun into it resumes)' };

export const SWEEP_PLAN: CommandSpec = {
  name: 'sweep plan',
  summary: 'expand a sweep specification into cases.jsonl: one line per case, each a complete validated scenario with a stable id (a hash of it) and the plan\'s hash',
  positional: { name: 'SPEC.json', help: 'the specification (docs/sweeps.md): base, vary, design, samples, seed, table, seeds, statistics', noPreset: true },
  options: [
    { name: 'out', kind: 'text', value: 'FILE.jsonl', default: 'stdout', example: 'cases.jsonl', help: 'write the plan to this file' },
    { name: 'allow-large', kind: 'flag', example: '', help: `allow a plan of more than ${SWEEP_MAX_CASES} cases (up to ${SWEEP_HARD_MAX_CASES})` },
  ],
  examples: ['npm run simulate -- sweep plan spec.json --out cases.jsonl'],
};

export const SWEEP_RUN: CommandSpec = {
  name: 'sweep run',
  summary: 'run one shard of a plan (cases i with i mod N = I) on worker threads; each case\'s result is written atomically, so a rerun skips the cases done; the shard ends with its Parquet table and a manifest',
  positional: { name: 'CASES.jsonl', help: 'the plan written by sweep plan', noPreset: true },
  options: [
    { name: 'index', kind: 'integer', value: 'I', default: 'SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX, AWS_BATCH_JOB_ARRAY_INDEX, else 0', min: 0, max: 1e6, example: '2', help: 'this shard\'s index, 0 .. N-1' },
    { name: 'count', kind: 'integer', value: 'N', default: 'SLURM_ARRAY_TASK_COUNT, SEAKEEP_SHARD_COUNT, AWS_BATCH_JOB_ARRAY_SIZE, else 1', min: 1, max: 1e6, example: '3', help: 'number of shards' },
    { name: 'jobs', kind: 'integer', value: 'J', unit: 'threads', default: 'the cores (at most 64 and one per case)', min: 1, max: 256, example: '2', help: 'worker threads' },
    OUT_DIR,
    { name: 'series', kind: 'flag', example: '', help: 'also write each case\'s time series, DIR/series/CASE_ID.parquet' },
    { name: 'retry-failed', kind: 'flag', example: '', help: 'run again the cases recorded as failed (others done are still skipped)' },
    { name: 'quiet', kind: 'flag', example: '', help: 'no progress lines on stderr' },
  ],
  examples: [
    'npm run simulate -- sweep run cases.jsonl --out results',
    'npm run simulate -- sweep run cases.jsonl --index 0 --count 3 --jobs 2 --out results',
  ],
};

export const SWEEP_GATHER: CommandSpec = {
  name: 'sweep gather',
  summary: 'gather the shards of a results folder into one table, one row per case sorted by case id: the inputs and <channel>_<stat> columns (Parquet or CSV)',
  positional: { name: 'DIR', help: 'the results folder of sweep run', noPreset: true },
  options: [
    { name: 'out', kind: 'text', value: 'TABLE.parquet|TABLE.csv', required: true, example: 'table.parquet', help: 'the table; its format from the name (.csv: CSV, otherwise Parquet) unless --format' },
    { name: 'format', kind: 'enum', value: 'FORMAT', choices: ['parquet', 'csv'], default: 'from the file name', example: 'csv', help: 'the table\'s format' },
    { name: 'plan', kind: 'text', value: 'CASES.jsonl', default: 'the shards\' own plan', example: 'cases.jsonl', help: 'refuse shards of any other plan than this one, and name the cases missing' },
    { name: 'allow-partial', kind: 'flag', example: '', help: 'write the table even when cases are missing (they are listed on stderr)' },
  ],
  examples: ['npm run simulate -- sweep gather results --out table.parquet', 'npm run simulate -- sweep gather results --out table.csv'],
};

export const SWEEP_EMIT: CommandSpec = {
  name: 'sweep emit',
  summary: 'write a job-array script for a plan: slurm (an sbatch --array script), k8s (an Indexed Job) or aws-batch (a submit-job JSON)',
  positional: { name: 'ENGINE CASES.jsonl', help: 'slurm, k8s or aws-batch, then the plan', noPreset: true },
  options: [
    { name: 'count', kind: 'integer', value: 'N', required: true, min: 1, max: 10000, example: '3', help: 'array tasks (shards)' },
    { name: 'out', kind: 'text', value: 'FILE', default: 'stdout', example: 'sweep.sbatch', help: 'write the script here' },
    { name: 'results', kind: 'text', value: 'DIR', default: 'results beside the plan', example: '/shared/results', help: 'results folder the tasks write (a shared file system)' },
    { name: 'jobs', kind: 'integer', value: 'J', unit: 'threads', default: '1', min: 1, max: 256, example: '4', help: 'cores (worker threads) per task' },
    { name: 'command', kind: 'text', value: 'CMD', default: 'node <this checkout>/scripts/simulate.mjs', example: 'seakeep', help: 'how a task runs Seakeep (a container\'s entry, an installed command)' },
    { name: 'time', kind: 'text', value: 'HH:MM:SS', default: '01:00:00', example: '04:00:00', help: 'wall-time limit of a task (slurm --time, k8s activeDeadlineSeconds, aws-batch timeout)' },
    { name: 'image', kind: 'text', value: 'IMAGE', default: 'seakeep:latest', example: 'registry.example/seakeep:0.1.0', help: 'container image (k8s, aws-batch)' },
  ],
  examples: [
    'npm run simulate -- sweep emit slurm cases.jsonl --count 3 --out sweep.sbatch',
    'npm run simulate -- sweep emit k8s cases.jsonl --count 10 --out job.yaml',
    'npm run simulate -- sweep emit aws-batch cases.jsonl --count 10 --out submit.json',
  ],
};

export const SWEEP_SPECS: readonly CommandSpec[] = [SWEEP_PLAN, SWEEP_RUN, SWEEP_GATHER, SWEEP_EMIT];

/** The `sweep` entry of the command table; its help lists the four (options.ts adds helpText). */
export const SWEEP_COMMAND: CommandSpec = {
  name: 'sweep',
  summary: 'sweeps: sweep plan SPEC.json, sweep run CASES.jsonl, sweep gather DIR, sweep emit slurm|k8s|aws-batch (docs/sweeps.md)',
  options: [],
  examples: SWEEP_SPECS.flatMap((s) => s.examples),
};
