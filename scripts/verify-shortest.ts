/**
 * Checks writeShortest (src/physics/output/shortest.ts) against String(v), byte for byte, on
 * random bit patterns, random realistic magnitudes, short decimals and the edge cases (powers of
 * two and ten and their neighbours, subnormals, integers, the 1e21 and 1e-7 boundaries of the
 * exponent form, -0, NaN, infinities) and on the rows of preset runs. Exits 1 on any mismatch.
 * `npx tsx scripts/verify-shortest.ts [random-count, default 10000000] [seed]`.
 */
import { prepareScenario } from '../src/physics/system/run.ts';
import { presetScenario } from '../src/physics/scenario/presets.ts';
import { writeShortest } from '../src/physics/output/shortest.ts';

// Counts the calls of String (writeShortest hands NaN, the infinities and the rare near-tie to it;
// this script calls it once per check).
let stringCalls = 0;
globalThis.String = new Proxy(String, { apply(target, self, args) { stringCalls++; return Reflect.apply(target, self, args); } });

const COUNT = Number(process.argv[2] ?? 10_000_000);
let seed = Number(process.argv[3] ?? 12345) >>> 0;
/** xorshift32: reproducible bit patterns. */
const rand32 = () => { seed ^= seed << 13; seed >>>= 0; seed ^= seed >>> 17; seed ^= seed << 5; seed >>>= 0; return seed; };

const buf = new Uint8Array(64);
const f64 = new Float64Array(1);
const u32 = new Uint32Array(f64.buffer);
const u64 = new BigUint64Array(f64.buffer);
let checked = 0, bad = 0;
const counts: Record<string, number> = {};
const handed: Record<string, number> = {};

function check(v: number, group: string): void {
  checked++;
  counts[group] = (counts[group] ?? 0) + 1;
  const calls = stringCalls;
  const n = writeShortest(buf, 0, v);
  handed[group] = (handed[group] ?? 0) + stringCalls - calls;
  const s = String(v);
  let same = n === s.length;
  for (let i = 0; same && i < n; i++) same = buf[i] === s.charCodeAt(i);
  if (!same && bad++ < 20) {
    let got = '';
    for (let i = 0; i < n; i++) got += String.fromCharCode(buf[i]);
    console.log(`MISMATCH (${group}): String ${s}, writeShortest ${got}`);
  }
}
const bits = (v: number): bigint => { f64[0] = v; return u64[0]; };
const fromBits = (b: bigint): number => { u64[0] = b; return f64[0]; };
/** v and its neighbours k ulps either side (positive v), both signs. */
function around(v: number, k: number, group: string): void {
  const b = bits(v);
  for (let d = -k; d <= k; d++) {
    const bb = b + BigInt(d);
    if (bb < 0n || bb >= 0x7ff0000000000000n) continue;
    const x = fromBits(bb);
    check(x, group); check(-x, group);
  }
}

const t0 = performance.now();
// Special values.
for (const v of [0, -0, NaN, Infinity, -Infinity, Number.MAX_VALUE, Number.MIN_VALUE, -Number.MIN_VALUE, Number.EPSILON, 2.2250738585072014e-308]) check(v, 'special');
// Subnormals: the smallest, random ones, the largest.
for (let m = 1; m <= 100_000; m++) check(m * Number.MIN_VALUE, 'subnormal');
for (let i = 0; i < 200_000; i++) { u32[1] = rand32() & 0xfffff; u32[0] = rand32(); check(f64[0], 'subnormal'); }
around(2.2250738585072014e-308, 1000, 'subnormal');
// Powers of two (the asymmetric interval) and neighbours.
for (let e = -1074, p = Number.MIN_VALUE; e <= 1023; e++, p *= 2) around(p, 3, 'power of 2');
// Powers of ten and neighbours (1e-323 .. 1e308), from their shortest text.
for (let e = -323; e <= 308; e++) around(Number(`1e${e}`), 20, 'power of 10');
// The exponent-form boundaries: 1e21 and 1e-7 (and 1e-6), many ulps around them.
for (const v of [1e21, 1e-7, 1e-6, 1e20, 1e22]) around(v, 20_000, 'format boundary');
// Integers: small ones, around 2^53, and the largest below 1e21.
for (let i = 1; i <= 1_000_000; i++) check(i, 'integer');
for (let k = 0; k < 200_000; k++) { check(9007199254740992 + 2 * k, 'integer'); check(9007199254740992 - k, 'integer'); }
for (let i = 0; i < 200_000; i++) check(Math.floor((rand32() / 4294967296) * 1e21), 'integer');
// Short decimals k / 10^d (times, settings).
for (let i = 0; i < 1_000_000; i++) { const d = rand32() % 12; check((rand32() % 100000) / Number(`1e${d}`), 'short decimal'); }
// Realistic magnitudes: log-uniform in 1e-20 .. 1e20, both signs.
for (let i = 0; i < 2_000_000; i++) {
  const x = (rand32() / 4294967296) * 40 - 20;
  check((rand32() & 1 ? -1 : 1) * Number(`1e${Math.floor(x)}`) * (1 + (rand32() / 4294967296) * 9), 'realistic magnitude');
}
// Rows of preset runs (60 s each at their output interval).
for (const name of ['free-roll', 'free-vessel', 'wave-mooring', 'jonswap']) {
  const r = prepareScenario(presetScenario(name));
  if (!r.ok) throw new Error(name);
  r.value.built.simulation.advance(60, (row) => { for (let i = 0; i < row.length; i++) check(row[i], 'preset rows'); });
}
// Random bit patterns (every exponent, NaN payloads included).
for (let i = 0; i < COUNT; i++) { u32[0] = rand32(); u32[1] = rand32(); check(f64[0], 'random bits'); }

console.log(`${checked} doubles checked in ${((performance.now() - t0) / 1000).toFixed(1)} s: ${bad} mismatches`);
console.log(Object.entries(counts).map(([k, n]) => `  ${k}: ${n} (${handed[k]} handed to String)`).join('\n'));
process.exitCode = bad === 0 ? 0 : 1;
