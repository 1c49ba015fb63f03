/**
 * The project's own seeded pseudo-random number generator: sfc32 (Chris Doty-Humphrey's
 * "small fast counting" generator, 128-bit state), seeded through splitmix32.
 *
 * Only 32-bit integer arithmetic (Math.imul, |0, >>>) is used, so a given seed produces the same
 * stream bit for bit in every ECMAScript engine (Node, Chrome, Firefox, Safari). Math.random is
 * forbidden in src/physics.
 */

/** One splitmix32 step: advances s.s and returns the 32-bit output. */
function splitmix32Step(s: { s: number }): number {
  s.s = (s.s + 0x9e3779b9) | 0;
  let z = s.s;
  z = Math.imul(z ^ (z >>> 16), 0x85ebca6b);
  z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35);
  z ^= z >>> 16;
  return z >>> 0;
}

export class Random {
  private a: number;
  private b: number;
  private c: number;
  private d: number;

  /**
   * @param seed any finite number; it is reduced to an unsigned 32-bit integer (seed >>> 0),
   *   so use integers in [0, 2^32) for distinct streams.
   */
  constructor(seed: number) {
    const st = { s: (Number.isFinite(seed) ? seed : 0) >>> 0 };
    this.a = splitmix32Step(st) | 0;
    this.b = splitmix32Step(st) | 0;
    this.c = splitmix32Step(st) | 0;
    this.d = splitmix32Step(st) | 0;
    // Warm up so that nearby seeds decorrelate fully.
    for (let i = 0; i < 12; i++) this.nextUint32();
  }

  /** Next unsigned 32-bit integer in [0, 2^32). */
  nextUint32(): number {
    const t = (((this.a + this.b) | 0) + this.d) | 0;
    this.d = (this.d + 1) | 0;
    this.a = this.b ^ (this.b >>> 9);
    this.b = (this.c + (this.c << 3)) | 0;
    this.c = (this.c << 21) | (this.c >>> 11);
    this.c = (this.c + t) | 0;
    return t >>> 0;
  }

  /** Uniform float in [0, 1) with 32 bits of resolution (exact: integer / 2^32). */
  nextFloat(): number {
    return this.nextUint32() / 4294967296;
  }

  /** Uniform float in [lo, hi). */
  uniform(lo: number, hi: number): number {
    return lo + (hi - lo) * this.nextFloat();
  }
}
