/**
 * `sweep gather DIR --out TABLE.parquet|TABLE.csv`: the shards of a results folder (each
 * manifest DIR/shard-I-of-N.json and its Parquet rows) into one table, one row per case sorted by
 * case id. Every shard must be of one plan (the --plan file's, or the first manifest's): a shard
 * of another is refused, naming it; missing cases are refused too (listed) unless
 * --allow-partial. The table's metadata states the plan and the statistics' window.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { extname, join } from 'node:path';
import type { ValidationIssue } from '../../physics/scenario/paramSpec.ts';
import { SEAKEEP_VERSION } from '../../physics/output/csv.ts';
import { InputError, fsErrorText, type CliIo } from '../io.ts';
import { readParquetFile, writeFileAtomic, writeParquetFile } from '../parquet.ts';
import { readPlan, type InputType } from './plan.ts';
import { encodeNumber, statisticsMetadata, tableColumns, tableCsv, type CaseRecord } from './table.ts';
import type { CaseSettings } from '../../physics/sweep/runCase.ts';

interface Manifest {
  readonly kind: string;
  readonly plan: string;
  readonly plan_cases: number;
  readonly shard: { readonly index: number; readonly count: number };
  readonly varied: readonly { readonly key: string; readonly type: InputType }[];
  readonly statistics: CaseSettings;
  readonly channels: readonly string[];
  readonly table: string;
  readonly cases: readonly string[];
}

const FIXED = new Set(['case_id', 'case_index', 'status', 'error', 'warnings', 'stats_from_s', 'stats_rows']);

export interface GatherOptions {
  readonly out: string;
  readonly format?: 'parquet' | 'csv';
  readonly planFile?: string;
  readonly allowPartial: boolean;
}

export interface GatherResult {
  readonly rows: number;
  readonly missing: number;
  readonly shards: number;
  readonly format: 'parquet' | 'csv';
}

function refuse(issues: ValidationIssue[]): never {
  throw new InputError(issues);
}

export async function gatherShards(dir: string, options: GatherOptions, io: CliIo): Promise<GatherResult> {
  let names: string[];
  try { names = readdirSync(dir); } catch (e) { refuse([{ path: dir, message: fsErrorText('read the folder', dir, e) }]); }
  const manifestNames = names.filter((n) => /^shard-\d+-of-\d+\.json$/.test(n)).sort((a, b) => a.localeCompare(b, 'en', { numeric: true }));
  if (manifestNames.length === 0) refuse([{ path: dir, message: `${dir} holds no shard manifest (shard-I-of-N.json): run sweep run --out ${dir} first (a shard still running or killed writes its manifest only at its end)` }]);
  const plan = options.planFile ? readPlan(options.planFile) : null;
  const manifests: { file: string; m: Manifest }[] = [];
  for (const n of manifestNames) {
    const file = join(dir, n);
    let m: Manifest;
    try { m = JSON.parse(readFileSync(file, 'utf8')) as Manifest; } catch (e) { refuse([{ path: file, message: `${file} is not a shard manifest: ${fsErrorText('read', file, e)}` }]); }
    if (m?.kind !== 'seakeep-sweep-shard' || typeof m.plan !== 'string') refuse([{ path: file, message: `${file} is not a shard manifest of sweep run` }]);
    manifests.push({ file, m });
  }
  const expected = plan?.header.plan ?? manifests[0].m.plan;
  const whose = plan ? `the plan ${options.planFile} (${expected})` : `${manifests[0].file}'s plan ${expected}`;
  const foreign = manifests.filter(({ m }) => m.plan !== expected);
  if (foreign.length > 0) {
    refuse(foreign.map(({ file, m }) => ({ path: file, message: `${file} is a shard of plan ${m.plan}, not of ${whose}: remove it, or gather each plan's results from its own folder` })));
  }
  const first = manifests[0].m;
  const byId = new Map<string, CaseRecord>();
  for (const { file, m } of manifests) {
    const tablePath = join(dir, m.table);
    let table;
    try { table = await readParquetFile(tablePath); } catch (e) { refuse([{ path: tablePath, message: `${tablePath} (the rows of ${file}) cannot be read: ${(e as NodeJS.ErrnoException).code ? fsErrorText('read', tablePath, e) : String((e as Error).message).slice(0, 200)}` }]); }
    let meta: { plan?: string } = {};
    try { meta = JSON.parse(table.meta['seakeep.sweep'] ?? '{}') as { plan?: string }; } catch { /* checked below */ }
    if (meta.plan !== m.plan) refuse([{ path: tablePath, message: `${tablePath} is a table of plan ${String(meta.plan)}, not of its manifest's plan ${m.plan}` }]);
    const inputs = new Set(m.varied.map((v) => v.key));
    for (const row of table.rows) {
      const stats: Record<string, ReturnType<typeof encodeNumber>> = {};
      for (const c of table.columns) if (!FIXED.has(c) && !inputs.has(c)) stats[c] = encodeNumber(row[c] as number | null);
      const record: CaseRecord = {
        plan: m.plan, id: row.case_id as string, index: row.case_index as number,
        inputs: Object.fromEntries(m.varied.map((v) => [v.key, (row[v.key] ?? null) as number | string | boolean | null])),
        status: row.status as 'ok' | 'failed', error: (row.error ?? null) as string | null,
        warnings: typeof row.warnings === 'string' ? row.warnings.split('\n') : [],
        from_s: encodeNumber((row.stats_from_s ?? null) as number | null), rows: row.stats_rows as number, stats,
      };
      byId.set(record.id, record);
    }
  }
  const records = [...byId.values()].sort((a, b) => (a.id < b.id ? -1 : a.id > b.id ? 1 : 0));
  const missing = first.plan_cases - records.length;
  if (missing > 0) {
    const counts = new Map<number, Set<number>>();
    for (const { m } of manifests) { if (!counts.has(m.shard.count)) counts.set(m.shard.count, new Set()); counts.get(m.shard.count)!.add(m.shard.index); }
    const shardsText = [...counts].map(([n, have]) => `of ${n} shards, ${Array.from({ length: n }, (_, i) => i).filter((i) => !have.has(i)).slice(0, 20).join(', ') || 'none'} missing`).join('; ');
    const missingCases = plan ? plan.cases.filter((c) => !byId.has(c.id)).slice(0, 20).map((c) => c.index).join(', ') : null;
    const text = `${missing} of ${first.plan_cases} cases of plan ${expected} are missing from ${dir} (${shardsText}${missingCases ? `; cases ${missingCases}${missing > 20 ? ', ...' : ''}` : ''}): run the missing shards (sweep run resumes)`;
    if (!options.allowPartial) refuse([{ path: dir, message: `${text}, or add --allow-partial` }]);
    io.stderr(`sweep gather: warning: ${text}\n`);
  }
  const columns = tableColumns(records, first.varied, first.channels);
  const format = options.format ?? (extname(options.out).toLowerCase() === '.csv' ? 'csv' : 'parquet');
  if (format === 'csv') writeFileAtomic(options.out, tableCsv(columns));
  else {
    writeParquetFile(options.out, columns, {
      'seakeep.sweep': JSON.stringify({
        plan: expected, seakeep: SEAKEEP_VERSION, plan_cases: first.plan_cases, rows: records.length, varied: first.varied, channels: first.channels,
        statistics: first.statistics, statistics_info: statisticsMetadata(first.statistics), sorted_by: 'case_id',
      }),
    });
  }
  return { rows: records.length, missing: Math.max(0, missing), shards: manifests.length, format };
}
