/**
 * Synthetic measured records: a scenario run with known (hidden) values, its channels resampled
 * onto another clock, offset in time, noised and written in another sign and unit convention, as
 * a sensor would record them. Used by the example generator (make-examples.ts) and the recovery
 * tests (tests/twin/recovery.test.ts).
 */
import { prepareScenario } from '../../src/physics/system/run.ts';
import { Random } from '../../src/physics/math/random.ts';
import { cos, log } from '../../src/physics/math/detmath.ts';
import { sampleUniform } from '../../src/physics/twin/align.ts';

/** Runs a scenario and returns its rows' columns by name (t_s, x_m, ..., wave_elev_m, ...). */
export function runColumns(scenario: Record<string, unknown>, duration: number): { dt: number; columns: Map<string, Float64Array> } {
  const p = prepareScenario(scenario);
  if (!p.ok) throw new Error(p.issues.map((i) => `${i.path}: ${i.message}`).join('; '));
  const sim = p.value.built.simulation;
  const n = Math.floor(duration / sim.outputInterval + 1e-9) + 1;
  const cols = sim.channels.map(() => new Float64Array(n));
  let k = 0;
  sim.advance(duration, (row) => { if (k < n) { for (let j = 0; j < row.length; j++) cols[j][k] = row[j]; k++; } });
  if (sim.failure) throw new Error(sim.failure.message);
  return { dt: sim.outputInterval, columns: new Map(sim.channels.map((c, j) => [c, cols[j]])) };
}

export interface SensorColumn {
  /** Header text (with its unit). */
  readonly name: string;
  /** Seakeep column it measures. */
  readonly source: string;
  /** Value written = source * factor (+ noise of noiseRms in the written unit); a flip is a negative factor. */
  readonly factor: number;
  readonly noiseRms?: number;
  /** Decimals written. */
  readonly decimals?: number;
}

export interface SensorRecord {
  /** Sample times of the written record, on the run's clock (s); written as t + clockOffset. */
  readonly times: readonly number[];
  readonly clockOffset: number;
  readonly timeName: string;
  /** Factor from s to the written time unit (1 for s, 1000 for ms). */
  readonly timeFactor?: number;
  readonly columns: readonly SensorColumn[];
  readonly seed: number;
  readonly delimiter?: string;
  readonly comments?: readonly string[];
}

/** A standard normal draw (Box-Muller) from the seeded PRNG. */
function gauss(rng: Random): number {
  const u = 1 - rng.nextFloat(), v = rng.nextFloat();
  return Math.sqrt(-2 * log(u)) * cos(2 * Math.PI * v);
}

/** The record's text: comments, the header, one row per time (the run sampled by the core's cubic). */
export function sensorCsv(run: { dt: number; columns: Map<string, Float64Array> }, rec: SensorRecord): string {
  const rng = new Random(rec.seed);
  const sep = rec.delimiter ?? ',';
  const lines = [...(rec.comments ?? []).map((c) => `# ${c}`), [rec.timeName, ...rec.columns.map((c) => c.name)].join(sep)];
  for (const t of rec.times) {
    const cells = [((t + rec.clockOffset) * (rec.timeFactor ?? 1)).toFixed(rec.timeFactor === 1000 ? 1 : 4)];
    for (const c of rec.columns) {
      const src = run.columns.get(c.source);
      if (!src) throw new Error(`no column ${c.source}`);
      // Before the run's t = 0 the vessel is held at its initial state (a decay's release).
      const v = sampleUniform(src, 0, run.dt, Math.max(t, 0)) * c.factor + (c.noiseRms ? c.noiseRms * gauss(rng) : 0);
      cells.push(v.toFixed(c.decimals ?? 5));
    }
    lines.push(cells.join(sep));
  }
  return `${lines.join('\n')}\n`;
}

/** Times from t0 to t1 every dt with a seeded jitter of +-jitter * dt (an uneven clock). */
export function jitteredTimes(t0: number, t1: number, dt: number, jitter: number, seed: number): number[] {
  const rng = new Random(seed);
  const out: number[] = [];
  for (let k = 0; t0 + k * dt <= t1 + 1e-9; k++) out.push(t0 + k * dt + (k > 0 ? jitter * dt * (2 * rng.nextFloat() - 1) : 0));
  return out;
}
