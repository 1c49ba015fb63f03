/**
 * `--format parquet`: a run's time series as a Parquet file instead of CSV text: one DOUBLE column
 * per channel (the CSV's header names), every value the exact float64 the run computed, in row
 * groups of ROWS_PER_GROUP rows written as the run goes; what the CSV says in its '#' lines (the
 * version, the command, the complete scenario, the derived values, warnings, events, a failure or
 * an early stop) is in the file's key-value metadata (seakeep.*). Same steps and rows as the CSV
 * run (csvRunSteps): the same values, without the cost of their decimal text.
 */
import type { CsvRunOptions, CsvRunResult, Prepared } from '../physics/system/run.ts';
import { SEAKEEP_VERSION, csvTrailer } from '../physics/output/csv.ts';
import { STEPS_PER_CLOCK_CHECK } from '../physics/scenario/limits.ts';
import { ParquetStream, SinkWriter, type KeyValues } from './parquet.ts';
import type { Sink } from './io.ts';

export const ROWS_PER_GROUP = 65536;

/**
 * A time series' rows into a Parquet file: each row's values copied into preallocated
 * Float64Array columns of ROWS_PER_GROUP rows (no allocation per row), a full group written as
 * it fills (each column's bytes in one block: ParquetStream).
 */
export class ParquetRows {
  private readonly stream: ParquetStream;
  private readonly columns: Float64Array[];
  private readonly width: number;
  private inGroup = 0;

  constructor(writer: SinkWriter, channels: readonly string[], groupRows = ROWS_PER_GROUP) {
    this.width = channels.length;
    this.columns = channels.map(() => new Float64Array(groupRows));
    this.stream = new ParquetStream(writer, channels.map((name) => ({ name, type: 'DOUBLE', nullable: false, data: [] })));
  }

  push(row: Float64Array): void {
    const g = this.inGroup, cols = this.columns;
    for (let c = 0; c < this.width; c++) cols[c][g] = row[c];
    if (++this.inGroup === cols[0].length) this.flush();
  }

  /** The rows pushed so far into a row group (none when the group is empty). */
  flush(): void {
    const n = this.inGroup;
    if (n > 0) this.stream.add(this.columns.map((c) => c.subarray(0, n)));
    this.inGroup = 0;
  }

  /** The last group and the footer with its key-value metadata. */
  finish(meta: KeyValues): void {
    this.flush();
    this.stream.finish(meta);
  }
}

export function* parquetRunSteps(prepared: Prepared, command: string, sink: Sink, options: CsvRunOptions = {}): Generator<number, CsvRunResult> {
  const { built, scenarioJson } = prepared;
  const sim = built.simulation;
  const end = options.duration ?? built.duration;
  const maxBytes = options.maxBytes ?? Infinity;
  const width = sim.channels.length;
  const writer = new SinkWriter((bytes) => sink.writeBytes(bytes));
  // Columns sized for the rows this run can write (a group of at most ROWS_PER_GROUP): a 600 s run's
  // 12,001 rows, not 65,536 (zeroing 20 MB of columns was half of its Parquet work).
  const expected = Math.ceil(Math.max(0, end - sim.time) / sim.outputInterval) + 2;
  const out = new ParquetRows(writer, sim.channels, Math.max(1, Math.min(ROWS_PER_GROUP, expected)));
  let rows = 0, stopped: string | null = null;
  // (A double in a variable the row closure shares is a new heap number per row: an array.)
  const lastRow = Float64Array.of(-Infinity);
  const onRow = (row: Float64Array) => {
    if (stopped !== null) return;
    if ((rows + 1) * width * 8 > maxBytes) { stopped = `output cap of ${maxBytes} bytes reached`; return; }
    out.push(row);
    lastRow[0] = row[0];
    rows++;
  };
  const looksPerYield = Math.max(1, options.looksPerYield ?? 1);
  let looks = 0;
  while (stopped === null) {
    const ok = sim.advance(end, onRow, STEPS_PER_CLOCK_CHECK);
    if (!ok || sim.endReached) break;
    if (options.shouldStop) stopped ??= options.shouldStop();
    if (options.onProgress) options.onProgress(Math.min(sim.time, end), end);
    if (++looks === looksPerYield || stopped !== null) { looks = 0; yield sim.time; }
  }
  out.flush();
  const lastRowTime = lastRow[0];
  const failure = sim.failure ? sim.failure.message : null;
  const meta: Record<string, string> = {
    'seakeep.version': SEAKEEP_VERSION,
    'seakeep.command': command,
    'seakeep.scenario': JSON.stringify(scenarioJson),
    'seakeep.derived': JSON.stringify(built.derived ?? {}),
    'seakeep.trailer': csvTrailer(sim.warnings, sim.events, failure),
  };
  if (stopped !== null) meta['seakeep.stopped'] = `${stopped} at t = ${Number.isFinite(lastRowTime) ? lastRowTime : sim.t0} s: ${rows} rows written; the run to ${end} s is not complete`;
  out.finish(meta);
  return { failure, stopped, rows, bytes: writer.offset, lastRowTime };
}
