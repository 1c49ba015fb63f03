/**
 * `sweep emit slurm|k8s|aws-batch CASES.jsonl --count N --out FILE`: a job array for a plan, each
 * task one shard (`sweep run` reads its index from the engine's variable), all writing one results
 * folder on a shared file system; `sweep gather` then makes the table. The Slurm script is run by
 * the tests on a one-node cluster (scripts/slurm-test.sh); the Kubernetes and AWS Batch
 * templates are documented (docs/sweeps.md), not run here.
 */
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { existsSync } from 'node:fs';
import { OptionError } from '../options.ts';
import type { Plan } from './plan.ts';

export type Engine = 'slurm' | 'k8s' | 'aws-batch';
export const ENGINES: readonly Engine[] = ['slurm', 'k8s', 'aws-batch'];

export interface EmitOptions {
  readonly planFile: string;
  readonly count: number;
  readonly results?: string;
  readonly jobs: number;
  readonly command?: string;
  readonly time: string;
  readonly image: string;
}

/** This checkout's scripts/simulate.mjs, found from this module (source or bundle). */
function defaultCommand(): string {
  let dir = dirname(fileURLToPath(import.meta.url));
  for (let i = 0; i < 6; i++) {
    const candidate = join(dir, 'scripts', 'simulate.mjs');
    if (existsSync(candidate)) return `node ${shellQuote(candidate)}`;
    dir = dirname(dir);
  }
  return 'npx seakeep';
}

export function shellQuote(s: string): string {
  return /^[A-Za-z0-9_@%+=:,./-]+$/.test(s) ? s : `'${s.replace(/'/g, `'\\''`)}'`;
}

function seconds(time: string): number {
  const m = /^(?:(\d+)-)?(\d{1,2}):(\d{2}):(\d{2})$/.exec(time);
  if (!m) throw new OptionError(`--time must be HH:MM:SS or D-HH:MM:SS, got '${time.slice(0, 40)}'`);
  return ((Number(m[1] ?? 0) * 24 + Number(m[2])) * 60 + Number(m[3])) * 60 + Number(m[4]);
}

/** The script or template text, and warnings about the engine's limits. */
export function emitText(engine: Engine, plan: Plan, o: EmitOptions): { text: string; warnings: string[]; note?: string; folders?: string[] } {
  const warnings: string[] = [];
  const planPath = resolve(o.planFile);
  const results = resolve(o.results ?? join(dirname(planPath), 'results'));
  const command = o.command ?? defaultCommand();
  const cases = plan.header.cases;
  const wall = seconds(o.time);
  if (o.count > cases) warnings.push(`--count ${o.count} is more than the plan's ${cases} cases: ${o.count - cases} tasks will have no case`);
  const name = `seakeep-${plan.header.plan.slice(0, 8)}`;
  if (engine === 'slurm') {
    if (o.count > 1001) warnings.push(`Slurm's default MaxArraySize is 1001 (indices 0-1000): --count ${o.count} needs a larger MaxArraySize in slurm.conf`);
    const run = `${command} sweep run ${shellQuote(planPath)} --jobs ${o.jobs} --out ${shellQuote(results)} --quiet`;
    const text = `#!/bin/bash
# Seakeep sweep: plan ${plan.header.plan}, ${cases} cases in ${o.count} array tasks (docs/sweeps.md).
# Submit: sbatch ${'<this file>'}; then: ${command} sweep gather ${shellQuote(results)} --out table.parquet
# Each task runs the cases i with i mod ${o.count} = SLURM_ARRAY_TASK_ID; a task requeued or
# run again skips the cases it has done.
#SBATCH --job-name=${name}
#SBATCH --array=0-${o.count - 1}
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=${o.jobs}
#SBATCH --time=${o.time}
#SBATCH --output=${shellQuote(join(results, 'logs', 'slurm-%A_%a.out'))}
# (Slurm opens the log before the script runs: sweep emit made the logs folder.)
set -euo pipefail
exec ${run}
`;
    return { text, warnings, folders: [join(results, 'logs')] };
  }
  if (engine === 'k8s') {
    if (o.count > 100000) warnings.push('a Kubernetes Indexed Job holds at most 100,000 completions');
    const args = ['sweep', 'run', '/data/cases.jsonl', '--count', String(o.count), '--jobs', String(o.jobs), '--out', '/data/results', '--quiet'];
    const text = `# Seakeep sweep: plan ${plan.header.plan}, ${cases} cases in a Kubernetes Indexed Job of ${o.count} completions (docs/sweeps.md).
# The plan and the results live on the volume 'seakeep-data' (a ReadWriteMany claim): copy
# ${planPath} to /data/cases.jsonl there. Each pod runs the shard JOB_COMPLETION_INDEX of
# SEAKEEP_SHARD_COUNT; a pod retried with the same index skips the cases it has done.
# Apply: kubectl apply -f <this file>; then gather /data/results (sweep gather).
apiVersion: batch/v1
kind: Job
metadata:
  name: ${name}
spec:
  completionMode: Indexed
  completions: ${o.count}
  parallelism: ${Math.min(o.count, 100)}
  backoffLimitPerIndex: 2
  activeDeadlineSeconds: ${wall * Math.ceil(o.count / Math.min(o.count, 100)) + 600}
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: seakeep
          image: ${o.image}
          command: ${JSON.stringify(command.split(' ').filter(Boolean))}
          args: ${JSON.stringify(args)}
          env:
            - name: SEAKEEP_SHARD_COUNT
              value: "${o.count}"
          resources:
            requests: { cpu: "${o.jobs}", memory: "${512 * o.jobs}Mi" }
            limits: { cpu: "${o.jobs}", memory: "${1024 * o.jobs}Mi" }
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim: { claimName: seakeep-data }
`;
    return { text, warnings };
  }
  if (o.count < 2 || o.count > 10000) throw new OptionError(`an AWS Batch array job has 2 to 10,000 children: --count ${o.count} (run one shard as an ordinary job)`);
  const job = {
    jobName: name,
    jobQueue: 'REPLACE-with-your-job-queue',
    jobDefinition: 'REPLACE-with-a-job-definition-of-the-image',
    arrayProperties: { size: o.count },
    timeout: { attemptDurationSeconds: wall },
    retryStrategy: { attempts: 3 },
    containerOverrides: {
      command: [...command.split(' ').filter(Boolean), 'sweep', 'run', '/mnt/efs/cases.jsonl', '--jobs', String(o.jobs), '--out', '/mnt/efs/results', '--quiet'],
      resourceRequirements: [{ type: 'VCPU', value: String(o.jobs) }, { type: 'MEMORY', value: String(1024 * o.jobs) }],
    },
    tags: { 'seakeep-plan': plan.header.plan, 'seakeep-image': o.image },
  };
  // No comment key: the AWS CLI refuses unknown parameters; the note goes to stderr.
  const note = `plan ${plan.header.plan}, ${cases} cases in an AWS Batch array of ${o.count}: each child runs the shard AWS_BATCH_JOB_ARRAY_INDEX of AWS_BATCH_JOB_ARRAY_SIZE from an EFS volume mounted at /mnt/efs (copy ${planPath} to /mnt/efs/cases.jsonl; set jobQueue and jobDefinition); submit with aws batch submit-job --cli-input-json file://FILE`;
  return { text: JSON.stringify(job, null, 2) + '\n', warnings, note };
}
