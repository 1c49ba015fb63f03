/**
 * The page's record of a run: every row received from the worker, in a ring buffer of at most
 * `capacity` rows (the oldest are dropped beyond it), plus column lookup and linear interpolation
 * of a row at any time between two grid rows (display only; nothing is integrated here).
 */
export class RowStore {
  readonly columns: number;
  readonly channels: readonly string[];
  readonly capacity: number;
  private data: Float64Array;
  private start = 0;
  private size = 0;
  /** Rows dropped from the front because of the capacity. */
  dropped = 0;

  constructor(channels: readonly string[], capacity = 200_000) {
    this.channels = channels;
    this.columns = channels.length;
    this.capacity = capacity;
    this.data = new Float64Array(Math.min(capacity, 4096) * this.columns);
  }

  get length(): number { return this.size; }

  column(name: string): number { return this.channels.indexOf(name); }

  /** Appends `count` rows (row-major). */
  append(rows: Float64Array, count: number): void {
    const c = this.columns;
    for (let r = 0; r < count; r++) {
      if (this.size === this.data.length / c && this.size < this.capacity) this.grow();
      if (this.size === this.capacity) { this.start = (this.start + 1) % this.capacity; this.size--; this.dropped++; }
      const slot = (this.start + this.size) % (this.data.length / c);
      this.data.set(rows.subarray(r * c, (r + 1) * c), slot * c);
      this.size++;
    }
  }

  private grow(): void {
    const c = this.columns, n = this.data.length / c;
    const next = new Float64Array(Math.min(this.capacity, n * 2) * c);
    for (let i = 0; i < this.size; i++) next.set(this.data.subarray(((this.start + i) % n) * c, ((this.start + i) % n + 1) * c), i * c);
    this.data = next;
    this.start = 0;
  }

  /** Value of column `col` in row i (0 = oldest kept). */
  get(i: number, col: number): number {
    const n = this.data.length / this.columns;
    return this.data[((this.start + i) % n) * this.columns + col];
  }

  /** Copies row i into out. */
  row(i: number, out: Float64Array): Float64Array {
    const n = this.data.length / this.columns, o = ((this.start + i) % n) * this.columns;
    for (let k = 0; k < this.columns; k++) out[k] = this.data[o + k];
    return out;
  }

  firstTime(): number { return this.size ? this.get(0, 0) : NaN; }
  lastTime(): number { return this.size ? this.get(this.size - 1, 0) : NaN; }

  /** Index of the last row with time <= t (-1 if none). Binary search. */
  indexAtOrBefore(t: number): number {
    let lo = 0, hi = this.size - 1, ans = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (this.get(mid, 0) <= t) { ans = mid; lo = mid + 1; } else hi = mid - 1;
    }
    return ans;
  }

  /** Row at time t, linearly interpolated between the grid rows around it (clamped at the ends). */
  sample(t: number, out: Float64Array): Float64Array {
    if (this.size === 0) return out.fill(NaN);
    const i = this.indexAtOrBefore(t);
    if (i < 0) return this.row(0, out);
    if (i >= this.size - 1) return this.row(this.size - 1, out);
    const t0 = this.get(i, 0), t1 = this.get(i + 1, 0);
    const f = t1 > t0 ? (t - t0) / (t1 - t0) : 0;
    for (let k = 0; k < this.columns; k++) {
      const a = this.get(i, k), b = this.get(i + 1, k);
      out[k] = a + (b - a) * f;
    }
    out[0] = t;
    return out;
  }
}

/** A record of `capacity` rows holding the newest rows of `old` (a new record cap takes effect at once). */
export function withCapacity(old: RowStore, capacity: number): RowStore {
  const next = new RowStore(old.channels, capacity);
  const buf = new Float64Array(old.columns);
  const from = Math.max(0, old.length - next.capacity);
  for (let i = from; i < old.length; i++) next.append(old.row(i, buf), 1);
  next.dropped = old.dropped + from;
  return next;
}
