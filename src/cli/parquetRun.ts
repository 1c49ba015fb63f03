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
import { ParquetStream, SinkWriter } from './parquet.ts';
import type { Sink } from './io.ts';

export const ROWS_PER_GROUP = 65536;

export function* parquetRunSteps(prepared: Prepared, command: string, sink: Sink, options: CsvRunOptions = {}): Generator<number, CsvRunResult> {
  const { built, scenarioJson } = prepared;
  const sim = built.simulation;
  const end = options.duration ?? built.duration;
  const maxBytes = options.maxBytes ?? Infinity;
  const width = sim.channels.length;
  const columns = sim.channels.map(() => new Float64Array(ROWS_PER_GROUP));
  const writer = new SinkWriter((bytes) => sink.writeBytes(bytes));
  const stream = new ParquetStream(writer, sim.channels.map((name) => ({ name, type: 'DOUBLE', nullable: false, data: [] })));
  let rows = 0, inGroup = 0, stopped: string | null = null;
  // (A double in a variable the row closure shares is a new heap number per row: an array.)
  const lastRow = Float64Array.of(-Infinity);
  const flush = () => {
    if (inGroup > 0) stream.add(columns.map((c) => c.subarray(0, inGroup)));
    inGroup = 0;
  };
  const onRow = (row: Float64Array) => {
    if (stopped !== null) return;
    if ((rows + 1) * width * 8 > maxBytes) { stopped = `output cap of ${maxBytes} bytes reached`; return; }
    for (let c = 0; c < width; c++) columns[c][inGroup] = row[c];
    lastRow[0] = row[0];
    rows++;
    if (++inGroup === ROWS_PER_GROUP) flush();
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
  flush();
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
  stream.finish(meta);
  return { failure, stopped, rows, bytes: writer.offset, lastRowTime };
}
