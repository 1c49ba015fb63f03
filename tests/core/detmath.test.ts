/**
 * src/physics/math/detmath.ts: deterministic elementary functions built only from IEEE-exact
 * operations (docs/determinism.md).
 *
 * - golden bits: a fixed table of (input, bits our implementation gave once) so any engine that
 *   computes differently fails here, next to the correctly rounded value (mpmath, 300 bits);
 * - error bounds against Math.* (itself within ~1-2 ulp) over random samples per function and range;
 * - special values (NaN, +-0, +-Infinity, subnormals, pow's special cases) exactly as Math.*;
 * - identities, and monotonicity / continuity across every reduction and branch boundary.
 *
 * Speed (no timed assertions here). A snippet to compare, e.g. with `npx tsx bench.ts`:
 *
 *   import { sin, sincos } from './src/physics/math/detmath.ts';
 *   const xs = Float64Array.from({ length: 4096 }, (_, i) => ((i * 0.618034) % 1) * 2e5 - 1e5);
 *   const out = new Float64Array(2);
 *   for (const [name, f] of [['Math.sin', Math.sin], ['detmath.sin', sin]] as const) {
 *     let s = 0; const t0 = performance.now();
 *     for (let i = 0; i < 1e7; i++) s += f(xs[i & 4095]);
 *     console.log(name, ((performance.now() - t0) / 1e7 * 1e6).toFixed(1), 'ns', s);
 *   }
 *   let s = 0; const t0 = performance.now();
 *   for (let i = 0; i < 1e7; i++) { sincos(xs[i & 4095], out, 0); s += out[0] + out[1]; }
 *   console.log('detmath.sincos', ((performance.now() - t0) / 1e7 * 1e6).toFixed(1), 'ns', s);
 */
import { describe, expect, it } from 'vitest';
import * as D from '../../src/physics/math/detmath.ts';

type Unary = (x: number) => number;
type Binary = (x: number, y: number) => number;
const UNARY = ['sin', 'cos', 'tan', 'exp', 'log', 'atan', 'tanh', 'sinh', 'cosh', 'asinh', 'acosh', 'atanh', 'log1p', 'expm1', 'cbrt'] as const;
const det1 = D as unknown as Record<string, Unary>;
const math1 = Math as unknown as Record<string, Unary>;

const F64 = new Float64Array(1);
const U32 = new Uint32Array(F64.buffer);
F64[0] = 1;
const HI = U32[1] === 0x3ff00000 ? 1 : 0;
const BITS = new BigUint64Array(F64.buffer);

function hexBits(x: number): string {
  F64[0] = x;
  return '0x' + BITS[0].toString(16).padStart(16, '0');
}
function fromBits(h: string): number {
  BITS[0] = BigInt(h);
  return F64[0];
}
/** The spacing of doubles at |x| (2^-1074 for subnormals). */
function ulp(x: number): number {
  F64[0] = Math.abs(x);
  const e = (U32[HI] >>> 20) & 0x7ff;
  if (e <= 52) return 5e-324 * 2 ** Math.max(0, e - 1);
  return 2 ** (e - 1075);
}
/** |a - b| in ulps of the smaller magnitude; 0 when identical (same NaN-ness and sign of zero). */
function ulpDiff(a: number, b: number): number {
  if (Object.is(a, b)) return 0;
  if (a !== a || b !== b || !Number.isFinite(a) || !Number.isFinite(b)) return Infinity;
  return Math.abs(a - b) / ulp(Math.min(Math.abs(a), Math.abs(b)));
}
function nextUp(x: number): number {
  if (x !== x || x === Infinity) return x;
  if (x === 0) return 5e-324;
  F64[0] = x;
  BITS[0] += x > 0 ? 1n : -1n;
  return F64[0];
}
function nextDown(x: number): number {
  return -nextUp(-x);
}

/** Small deterministic PRNG (mulberry32) so the samples are the same on every run. */
function prng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (((t ^ (t >>> 14)) >>> 0) + (a >>> 11) / 2097152) / 4294967296;
  };
}

// [function, x, y, bits detmath gave, correctly rounded bits (mpmath, 300 bits)]
const GOLDEN: [string, number, number, string, string][] = [
  ['sin', 0.5, 0, '0x3fdeaee8744b05f0', '0x3fdeaee8744b05f0'],
  ['sin', 1, 0, '0x3feaed548f090cee', '0x3feaed548f090cee'],
  ['sin', 2.5, 0, '0x3fe326af0dcfcab1', '0x3fe326af0dcfcab1'],
  ['sin', -3, 0, '0xbfc210386db6d55b', '0xbfc210386db6d55b'],
  ['sin', 100.25, 0, '0xbfd1bf00980dc35c', '0xbfd1bf00980dc35c'],
  ['sin', 98765.4321, 0, '0x3fa5a0fd0d209b99', '0x3fa5a0fd0d209b99'],
  ['sin', -123456.789, 0, '0x3feff50e60ab53f9', '0x3feff50e60ab53f9'],
  ['sin', 1000000.5, 0, '0x3fc22b9252dc614d', '0x3fc22b9252dc614d'],
  ['sin', 30000000.25, 0, '0x3febcaaa9163d7fa', '0x3febcaaa9163d7fa'],
  ['sin', 500000000, 0, '0xbfd238976ee5f7a7', '0xbfd238976ee5f7a7'],
  ['sin', 1e+22, 0, '0xbfeb453ab76bf397', '0xbfeb453ab76bf397'],
  ['sin', 1.7976931348623157e+308, 0, '0x3f7452fc98b34e97', '0x3f7452fc98b34e97'],
  ['cos', 0.5, 0, '0x3fec1528065b7d50', '0x3fec1528065b7d50'],
  ['cos', 1, 0, '0x3fe14a280fb5068c', '0x3fe14a280fb5068c'],
  ['cos', -2.5, 0, '0xbfe9a2f7ef858b7d', '0xbfe9a2f7ef858b7d'],
  ['cos', 3, 0, '0xbfefae04be85e5d2', '0xbfefae04be85e5d2'],
  ['cos', 100.25, 0, '0x3feebec72ba6b0ec', '0x3feebec72ba6b0ec'],
  ['cos', 98765.4321, 0, '0x3feff8afef125a18', '0x3feff8afef125a18'],
  ['cos', 1000000.5, 0, '0x3fefad0a779be88e', '0x3fefad0a779be88e'],
  ['cos', 30000000.25, 0, '0xbfdfb9abf312eecc', '0xbfdfb9abf312eecc'],
  ['cos', 1e+22, 0, '0x3fe0be2cef01c8f4', '0x3fe0be2cef01c8f4'],
  ['tan', 0.5, 0, '0x3fe17b4f5bf3474a', '0x3fe17b4f5bf3474a'],
  ['tan', 1.5, 0, '0x402c33ed50b88777', '0x402c33ed50b88777'],
  ['tan', -1.57, 0, '0xc0939f0ff737e7f3', '0xc0939f0ff737e7f3'],
  ['tan', 100000.3, 0, '0x3fd151075483eb83', '0x3fd151075483eb83'],
  ['exp', 1, 0, '0x4005bf0a8b145769', '0x4005bf0a8b145769'],
  ['exp', -1, 0, '0x3fd78b56362cef38', '0x3fd78b56362cef38'],
  ['exp', 0.3, 0, '0x3ff599058c8c1a96', '0x3ff599058c8c1a96'],
  ['exp', 10.5, 0, '0x40e1bb7015e84d3b', '0x40e1bb7015e84d3b'],
  ['exp', -700.5, 0, '0x00c4ff475c68ca02', '0x00c4ff475c68ca02'],
  ['exp', 709.5, 0, '0x7fe81e9b4b52d0c9', '0x7fe81e9b4b52d0c9'],
  ['exp', -744.5, 0, '0x0000000000000001', '0x0000000000000001'],
  ['expm1', 1e-10, 0, '0x3ddb7cdfd9dda4e3', '0x3ddb7cdfd9dda4e3'],
  ['expm1', -0.3, 0, '0xbfd0966f2c7907f6', '0xbfd0966f2c7907f6'],
  ['expm1', 0.7, 0, '0x3ff03854c24d130d', '0x3ff03854c24d130d'],
  ['expm1', 5.5, 0, '0x406e76244f21bbf6', '0x406e76244f21bbf6'],
  ['expm1', -20, 0, '0xbfeffffffee4b79b', '0xbfeffffffee4b79b'],
  ['log', 2, 0, '0x3fe62e42fefa39ef', '0x3fe62e42fefa39ef'],
  ['log', 10, 0, '0x40026bb1bbb55516', '0x40026bb1bbb55516'],
  ['log', 0.1, 0, '0xc0026bb1bbb55515', '0xc0026bb1bbb55515'],
  ['log', 1.0000001, 0, '0x3e7ad7f2847b6492', '0x3e7ad7f2847b6492'],
  ['log', 1e+300, 0, '0x4085963447f87fb5', '0x4085963447f87fb5'],
  ['log', 5e-324, 0, '0xc0874385446d71c3', '0xc0874385446d71c3'],
  ['log', 1e-310, 0, '0xc0864e69394d9508', '0xc0864e69394d9508'],
  ['log1p', 1e-10, 0, '0x3ddb7cdfd9d1d693', '0x3ddb7cdfd9d1d693'],
  ['log1p', -0.5, 0, '0xbfe62e42fefa39ef', '0xbfe62e42fefa39ef'],
  ['log1p', 0.7, 0, '0x3fe0fae81914a991', '0x3fe0fae81914a991'],
  ['log1p', 10000000000, 0, '0x4037069e2aa3184e', '0x4037069e2aa3184e'],
  ['atan', 0.3, 0, '0x3fd2a73a661eaf06', '0x3fd2a73a661eaf06'],
  ['atan', 0.5, 0, '0x3fddac670561bb4f', '0x3fddac670561bb4f'],
  ['atan', 1, 0, '0x3fe921fb54442d18', '0x3fe921fb54442d18'],
  ['atan', 2, 0, '0x3ff1b6e192ebbe44', '0x3ff1b6e192ebbe44'],
  ['atan', 10000000000, 0, '0x3ff921fb543d4de0', '0x3ff921fb543d4de0'],
  ['sinh', 0.1, 0, '0x3fb9a487337b59b3', '0x3fb9a487337b59b3'],
  ['sinh', 2, 0, '0x400d03cf63b6e1a0', '0x400d03cf63b6e19f'],
  ['sinh', -30, 0, '0xc29370470aec28ed', '0xc29370470aec28ed'],
  ['sinh', 710, 0, '0x7fe3e21a464507f9', '0x7fe3e21a464507f9'],
  ['cosh', 0.1, 0, '0x3ff0147f40224b38', '0x3ff0147f40224b38'],
  ['cosh', 2, 0, '0x400e18fa0df2d9bc', '0x400e18fa0df2d9bc'],
  ['cosh', -30, 0, '0x429370470aec28ed', '0x429370470aec28ed'],
  ['tanh', 0.1, 0, '0x3fb983d7795f413a', '0x3fb983d7795f413a'],
  ['tanh', -0.8, 0, '0xbfe53fca0a748a41', '0xbfe53fca0a748a41'],
  ['tanh', 5, 0, '0x3fefff419668df11', '0x3fefff419668df11'],
  ['asinh', 0.1, 0, '0x3fb98eb9e7e5fc3f', '0x3fb98eb9e7e5fc3e'],
  ['asinh', -3, 0, '0xbffd185b507edc0e', '0xbffd185b507edc0e'],
  ['asinh', 10000000000, 0, '0x4037b810429a7c2a', '0x4037b810429a7c2a'],
  ['acosh', 1.5, 0, '0x3feecc2caec5160a', '0x3feecc2caec5160a'],
  ['acosh', 10, 0, '0x4007f21ed1ce05d4', '0x4007f21ed1ce05d4'],
  ['acosh', 10000000000, 0, '0x4037b810429a7c2a', '0x4037b810429a7c2a'],
  ['atanh', 0.1, 0, '0x3fb9af93cd234412', '0x3fb9af93cd234412'],
  ['atanh', -0.7, 0, '0xbfebc0ed0947fbe8', '0xbfebc0ed0947fbe8'],
  ['atanh', 0.999, 0, '0x400e66cfde9c7c2d', '0x400e66cfde9c7c2d'],
  ['cbrt', 2, 0, '0x3ff428a2f98d728b', '0x3ff428a2f98d728b'],
  ['cbrt', -27.5, 0, '0xc00825b1b6bac03b', '0xc00825b1b6bac03b'],
  ['cbrt', 1e-310, 0, '0x2a7a9d1b0b5d7427', '0x2a7a9d1b0b5d7427'],
  ['pow', 1.5, 2.3, '0x40045407da8d4014', '0x40045407da8d4014'],
  ['pow', 10, -300.5, '0x018b1b75833790ca', '0x018b1b75833790ca'],
  ['pow', -2, 11, '0xc0a0000000000000', '0xc0a0000000000000'],
  ['pow', 0.999, 12345.678, '0x3ed2206be0b1c769', '0x3ed2206be0b1c769'],
  ['pow', 2.5, 0.5, '0x3ff94c583ada5b53', '0x3ff94c583ada5b53'],
  ['pow', 7, -3, '0x3f67e225515a4f1d', '0x3f67e225515a4f1d'],
  ['atan2', 1, 2, '0x3fddac670561bb4f', '0x3fddac670561bb4f'],
  ['atan2', -1, -2, '0xc0056c6e7397f5ae', '0xc0056c6e7397f5ae'],
  ['atan2', 3, -0.5, '0x3ffbc66e44cbc074', '0x3ffbc66e44cbc074'],
  ['hypot', 3, 4, '0x4014000000000000', '0x4014000000000000'],
  ['hypot', 1e+300, 1e+300, '0x7e40e4d50f99b211', '0x7e40e4d50f99b211'],
  ['hypot', 1e-320, 2e-320, '0x00000000000011ae', '0x00000000000011ae'],
];

describe('golden bits', () => {
  it('every entry reproduces bit for bit and is within 1 ulp of the correctly rounded value', () => {
    const bad: string[] = [];
    for (const [name, x, y, bits, ref] of GOLDEN) {
      const v = (D as unknown as Record<string, Binary>)[name](x, y);
      if (hexBits(v) !== bits) bad.push(`${name}(${x}${y ? ', ' + y : ''}) = ${hexBits(v)}, expected ${bits}`);
      expect(ulpDiff(v, fromBits(ref)), `${name}(${x}, ${y}) vs correctly rounded`).toBeLessThanOrEqual(1);
    }
    expect(bad).toEqual([]);
  });
});

describe('error against Math.* over random samples', () => {
  const N = 100_000;
  const rnd = prng(20240611);
  const u = (lo: number, hi: number) => lo + (hi - lo) * rnd();
  const lg = (lo: number, hi: number) => 10 ** u(lo, hi);
  const sg = () => (rnd() < 0.5 ? -1 : 1);
  // [function, range label, generator, max ulps vs Math]. Math.* is itself within about 1 ulp
  // (1.8 for sinh/tanh/acosh/hypot in V8), detmath within 1.7 ulp of the correct value
  // (docs/determinism.md), so the bound vs Math is 2, or 3 where both are near 2 ulp.
  const cases: [string, string, () => number, number][] = [
    ['sin', '|x| <= 4', () => u(-4, 4), 2],
    ['sin', '|x| <= 1e6', () => u(-1e6, 1e6), 2],
    ['sin', '|x| <= 8e8 (second reduction tier)', () => u(-8e8, 8e8), 2],
    ['sin', '1e9 <= |x| <= 1e300 (Payne-Hanek)', () => sg() * lg(9, 300), 2],
    ['cos', '|x| <= 4', () => u(-4, 4), 2],
    ['cos', '|x| <= 1e6', () => u(-1e6, 1e6), 2],
    ['cos', '1e9 <= |x| <= 1e300', () => sg() * lg(9, 300), 2],
    ['tan', '|x| <= 1e6', () => u(-1e6, 1e6), 2],
    ['exp', '[-745, 709.7]', () => u(-745, 709.7), 2],
    ['exp', '|x| in [1e-10, 10]', () => sg() * lg(-10, 1), 2],
    ['expm1', '[-40, 40]', () => u(-40, 40), 2],
    ['expm1', '|x| in [1e-17, 2]', () => sg() * lg(-17, 0.3), 2],
    ['log', '[1e-307, 1e308]', () => lg(-307, 308), 2],
    ['log', '[0.5, 2]', () => u(0.5, 2), 2],
    ['log', 'subnormal', () => lg(-323.3, -308), 2],
    ['log1p', '(-1, 3]', () => u(-0.9999, 3), 2],
    ['log1p', '|x| in [1e-17, 0.1]', () => sg() * lg(-17, -1), 2],
    ['atan', '|x| in [1e-5, 1e5]', () => sg() * lg(-5, 5), 2],
    ['sinh', '[-710, 710]', () => u(-710, 710), 3],
    ['sinh', '|x| in [1e-9, 20]', () => sg() * lg(-9, 1.3), 3],
    ['cosh', '[-710, 710]', () => u(-710, 710), 2],
    ['cosh', '|x| in [1e-9, 20]', () => sg() * lg(-9, 1.3), 2],
    ['tanh', '|x| in [1e-9, 25]', () => sg() * lg(-9, 1.4), 3],
    ['asinh', '|x| in [1e-9, 1e10]', () => sg() * lg(-9, 10), 3],
    ['acosh', '[1 + 1e-12, 1e10]', () => 1 + lg(-12, 10), 3],
    ['atanh', '|x| in [1e-9, 1)', () => sg() * lg(-9, -1e-9), 3],
    ['cbrt', '|x| in [1e-320, 1e308]', () => sg() * lg(-320, 308), 2],
  ];
  for (const [name, label, gen, bound] of cases) {
    it(`${name} on ${label}: within ${bound} ulp of Math.${name}`, () => {
      const f = det1[name];
      const g = math1[name];
      let worst = 0;
      let arg = 0;
      for (let i = 0; i < N; i++) {
        const x = gen();
        const e = ulpDiff(f(x), g(x));
        if (e > worst) {
          worst = e;
          arg = x;
        }
      }
      expect(worst, `worst at x = ${arg}`).toBeLessThanOrEqual(bound);
    });
  }
  const cases2: [string, string, () => [number, number], number][] = [
    ['pow', 'x in [1e-3, 1e3], |y| <= 100', () => [lg(-3, 3), u(-100, 100)], 2],
    ['pow', 'x in [1e-300, 1e300], |y log x| <= 700', () => {
      const x = lg(-300, 300);
      const lim = 700 / Math.abs(Math.log(x));
      return [x, u(-lim, lim)];
    }, 2],
    ['pow', 'x < 0, integer y', () => [-lg(-2, 2), Math.round(u(-60, 60))], 2],
    ['atan2', '|x|, |y| <= 10', () => [u(-10, 10), u(-10, 10)], 3],
    ['hypot', '|x|, |y| in [1e-3, 1e3]', () => [sg() * lg(-3, 3), sg() * lg(-3, 3)], 3],
    ['hypot', 'extreme magnitudes', () => [sg() * lg(-320, 308), sg() * lg(-320, 308)], 3],
  ];
  for (const [name, label, gen, bound] of cases2) {
    it(`${name} on ${label}: within ${bound} ulp of Math.${name}`, () => {
      const f = (D as unknown as Record<string, Binary>)[name];
      const g = (Math as unknown as Record<string, Binary>)[name];
      let worst = 0;
      let arg: [number, number] = [0, 0];
      for (let i = 0; i < N / 2; i++) {
        const [x, y] = gen();
        const e = ulpDiff(f(x, y), g(x, y));
        if (e > worst) {
          worst = e;
          arg = [x, y];
        }
      }
      expect(worst, `worst at ${arg}`).toBeLessThanOrEqual(bound);
    });
  }
});

describe('special values', () => {
  const SPECIAL = [NaN, 0, -0, Infinity, -Infinity, 1, -1, 0.5, -0.5, 2, -2, 5e-324, -5e-324, 2.2250738585072014e-308,
    1.7976931348623157e308, -1.7976931348623157e308, 1e-20, -1e-20, 709.78, 710, -745.2, 746, 22, 30, 1e10, 2 ** 28, 2 ** 66];
  it('unary functions match Math.* exactly on special values, else within 2 ulp', () => {
    const bad: string[] = [];
    for (const name of UNARY) {
      for (const x of SPECIAL) {
        const a = det1[name](x);
        const b = math1[name](x);
        const special = b !== b || b === 0 || !Number.isFinite(b) || Math.abs(b) === 1;
        if (special ? !Object.is(a, b) : ulpDiff(a, b) > 2) bad.push(`${name}(${x}) = ${a}, Math: ${b}`);
      }
    }
    expect(bad).toEqual([]);
  });
  it('pow, atan2 and hypot match Math on a grid of special and ordinary arguments', () => {
    const V = [NaN, 0, -0, Infinity, -Infinity, 1, -1, 0.5, -0.5, 2, -2, 3, -3, 2.5, -2.5, 1e-310, -1e-310, 1e300, -1e300,
      9007199254740991, -9007199254740992, 2 ** 63, -(2 ** 64), 0.9999999999999999, 1.0000000000000002];
    const bad: string[] = [];
    for (const name of ['pow', 'atan2', 'hypot'] as const) {
      const f = D[name] as Binary;
      const g = Math[name] as Binary;
      for (const x of V) {
        for (const y of V) {
          const a = f(x, y);
          const b = g(x, y);
          const special = b !== b || b === 0 || !Number.isFinite(b) || Math.abs(b) === 1;
          if (special ? !Object.is(a, b) : ulpDiff(a, b) > 2) bad.push(`${name}(${x}, ${y}) = ${a}, Math: ${b}`);
        }
      }
    }
    expect(bad).toEqual([]);
  });
  it('exact values where they are exact', () => {
    expect(D.pow(2, 10)).toBe(1024);
    expect(D.pow(3, 4)).toBe(81);
    expect(D.pow(2, -1074)).toBe(5e-324);
    expect(D.pow(2, 1023)).toBe(2 ** 1023);
    expect(D.pow(-2, 3)).toBe(-8);
    expect(D.pow(4, 0.5)).toBe(2);
    expect(D.cbrt(27)).toBe(3);
    expect(D.cbrt(-0.125)).toBe(-0.5);
    expect(D.hypot(3, 4)).toBe(5);
    expect(D.exp(0)).toBe(1);
    expect(D.log(1)).toBe(0);
    expect(D.atan(1)).toBe(Math.PI / 4);
    expect(D.atan2(1, -1)).toBe((3 * Math.PI) / 4);
    expect(D.sin(Math.PI)).toBe(Math.sin(Math.PI)); // 1.2246467991473532e-16
    expect(D.cos(Math.PI / 2)).toBe(6.123233995736766e-17);
    expect(D.exp(709.782712893384)).toBeLessThan(Infinity);
    expect(D.exp(709.7827128933841)).toBe(Infinity);
    expect(D.exp(-745.1332191019411)).toBe(5e-324);
    expect(D.exp(-745.1332191019412)).toBe(0);
  });
  it('sincos writes both values at the offset and matches sin and cos bit for bit', () => {
    const out = new Float64Array(5).fill(7);
    const rnd = prng(7);
    const bad: number[] = [];
    for (let i = 0; i < 20000; i++) {
      const x = (rnd() - 0.5) * 10 ** (rnd() * 12 - 4);
      D.sincos(x, out, 2);
      if (!Object.is(out[2], D.sin(x)) || !Object.is(out[3], D.cos(x))) bad.push(x);
    }
    expect(bad).toEqual([]);
    expect(out[0]).toBe(7);
    expect(out[1]).toBe(7);
    expect(out[4]).toBe(7);
    for (const x of [NaN, Infinity, -Infinity, 0, -0]) {
      D.sincos(x, out);
      expect(Object.is(out[0], Math.sin(x)) && Object.is(out[1], Math.cos(x)), `sincos(${x})`).toBe(true);
    }
  });
  it('sincosArray gives sin and cos bit for bit, every quadrant and tier, special values, only the first n', () => {
    const rnd = prng(11);
    const n = 20000;
    const x = new Float64Array(n + 1).fill(3);
    for (let i = 0; i < n; i++) x[i] = (rnd() - 0.5) * 10 ** (rnd() * 14 - 4);
    x.set([NaN, Infinity, -Infinity, 0, -0, 5e-324, -1e-9, Math.PI / 4, -Math.PI / 4, 1646999.9, 1647000.1, 9e8, 1e300], 0);
    const s = new Float64Array(n + 1).fill(7), c = new Float64Array(n + 1).fill(7);
    D.sincosArray(x, n, s, c);
    const bad: number[] = [];
    for (let i = 0; i < n; i++) if (!Object.is(s[i], D.sin(x[i])) || !Object.is(c[i], D.cos(x[i]))) bad.push(x[i]);
    expect(bad).toEqual([]);
    expect(s[n]).toBe(7);
    expect(c[n]).toBe(7);
  });
});

describe('identities', () => {
  // Loops collect the worst case and assert once (expect() per sample is slow).
  it('sin^2 + cos^2 = 1 and tan = sin / cos to a few ulp for |x| <= 1e6', () => {
    const rnd = prng(3);
    let pyth = 0;
    let ratio = 0;
    for (let i = 0; i < 20000; i++) {
      const x = (rnd() - 0.5) * 2e6;
      const s = D.sin(x);
      const c = D.cos(x);
      pyth = Math.max(pyth, Math.abs(s * s + c * c - 1));
      ratio = Math.max(ratio, Math.abs(D.tan(x) - s / c) / ulp(s / c));
    }
    expect(pyth).toBeLessThanOrEqual(4.5e-16);
    expect(ratio).toBeLessThanOrEqual(4);
  });
  it('exp(log x) = x, log(exp x) = x, and log1p/expm1, asinh/sinh, atanh/tanh, pow/cbrt invert', () => {
    const rnd = prng(4);
    const worst = [0, 0, 0, 0, 0, 0];
    for (let i = 0; i < 20000; i++) {
      const x = 10 ** (rnd() * 600 - 300);
      // the rounding of log x to a double moves exp by up to ulp(log x) relative
      worst[0] = Math.max(worst[0], Math.abs(D.exp(D.log(x)) - x) / x / (ulp(D.log(x)) * 1.01 + 3e-16));
      const y = (rnd() - 0.5) * 1400;
      // rounding exp(y) to a double alone moves log by up to 2^-53 absolute
      worst[1] = Math.max(worst[1], Math.abs(D.log(D.exp(y)) - y) / (2 * ulp(y) + 1.2e-16));
      const z = (rnd() - 0.5) * 2;
      worst[2] = Math.max(worst[2], Math.abs(D.log1p(D.expm1(z)) - z) / ulp(z) / 4);
      worst[3] = Math.max(worst[3], Math.abs(D.asinh(D.sinh(z)) - z) / ulp(z) / 4);
      worst[4] = Math.max(worst[4], Math.abs(D.atanh(D.tanh(z)) - z) / ulp(z) / 8);
      // 1/3 is not exactly one third: x^(1/3) differs from cbrt(x) by a relative (1/3 - fl(1/3)) ln x
      worst[5] = Math.max(worst[5], Math.abs(D.pow(x, 1 / 3) - D.cbrt(x)) / D.cbrt(x) / (1.86e-17 * Math.abs(Math.log(x)) + 5e-16));
    }
    for (const w of worst) expect(w).toBeLessThanOrEqual(1);
  });
  it('odd and even symmetry is exact', () => {
    const rnd = prng(5);
    const bad: number[] = [];
    for (let i = 0; i < 5000; i++) {
      const x = (rnd() - 0.5) * 10 ** (rnd() * 20 - 8);
      const ok = Object.is(D.sin(-x), -D.sin(x)) && Object.is(D.cos(-x), D.cos(x)) && Object.is(D.tan(-x), -D.tan(x))
        && Object.is(D.atan(-x), -D.atan(x)) && Object.is(D.sinh(-x), -D.sinh(x)) && Object.is(D.tanh(-x), -D.tanh(x))
        && Object.is(D.cosh(-x), D.cosh(x)) && Object.is(D.cbrt(-x), -D.cbrt(x)) && Object.is(D.asinh(-x), -D.asinh(x));
      if (!ok) bad.push(x);
    }
    expect(bad).toEqual([]);
  });
});

describe('monotonic and continuous across reduction and branch boundaries', () => {
  /** Walks 300 consecutive doubles either side of b: f must move monotonically (dir) and stay near Math. */
  function checkAround(name: string, f: Unary, g: Unary, b: number, dir: 1 | -1): void {
    let x = b;
    for (let i = 0; i < 300; i++) x = nextDown(x);
    let prev = f(x);
    for (let i = 0; i < 600; i++) {
      x = nextUp(x);
      const v = f(x);
      if (dir * (v - prev) < 0) throw new Error(`${name} not monotonic at ${x}: ${prev} then ${v}`);
      if (ulpDiff(v, g(x)) > 2) throw new Error(`${name}(${x}) = ${v} vs Math ${g(x)}`);
      prev = v;
    }
  }
  it('sin and cos at pi/4, 3pi/4, 5pi/4 (quadrant switches) and at the tier limits', () => {
    for (const k of [1, 3, 5, 7, 101, 1000001]) {
      const b = (k * Math.PI) / 4;
      const sdir = D.cos(b) > 0 ? 1 : -1;
      const cdir = D.sin(b) > 0 ? -1 : 1;
      checkAround('sin', D.sin, Math.sin, b, sdir);
      checkAround('cos', D.cos, Math.cos, b, cdir);
      checkAround('sin', D.sin, Math.sin, -b, sdir);
    }
    for (const b of [1647000, 843000000]) {
      checkAround('sin', D.sin, Math.sin, b, D.cos(b) > 0 ? 1 : -1);
      checkAround('cos', D.cos, Math.cos, b, D.sin(b) > 0 ? -1 : 1);
    }
    checkAround('tan', D.tan, Math.tan, Math.PI / 4, 1);
    checkAround('tan', D.tan, Math.tan, (3 * Math.PI) / 4, 1);
  });
  it('exp and expm1 where the multiple of ln2 changes, log at sqrt(2) 2^e and 2^e', () => {
    for (const k of [0, 1, 2, -1, -3, 100, -1000]) {
      checkAround('exp', D.exp, Math.exp, (k + 0.5) * Math.LN2, 1);
      if (Math.abs(k) < 50) checkAround('expm1', D.expm1, Math.expm1, (k + 0.5) * Math.LN2, 1);
    }
    for (const e of [0, 1, -1, 10, -500, 1000, -1060]) {
      checkAround('log', D.log, Math.log, Math.SQRT2 * 2 ** e, 1);
      checkAround('log', D.log, Math.log, 2 ** e, 1);
    }
    checkAround('log1p', D.log1p, Math.log1p, Math.SQRT2 - 1, 1);
    checkAround('log1p', D.log1p, Math.log1p, 0, 1);
    checkAround('expm1', D.expm1, Math.expm1, 0, 1);
  });
  it('atan at its breakpoints, and the hyperbolic functions at theirs', () => {
    for (const b of [0.4375, 0.6875, 1.1875, 2.4375]) checkAround('atan', D.atan, Math.atan, b, 1);
    for (const b of [1, 22]) checkAround('tanh', D.tanh, Math.tanh, b, 1);
    for (const b of [22, 0.34657359027997264]) {
      checkAround('sinh', D.sinh, Math.sinh, b, 1);
      checkAround('cosh', D.cosh, Math.cosh, b, 1);
    }
    for (const b of [2, 268435456]) checkAround('asinh', D.asinh, Math.asinh, b, 1);
    for (const b of [2, 268435456]) checkAround('acosh', D.acosh, Math.acosh, b, 1);
    checkAround('atanh', D.atanh, Math.atanh, 0.5, 1);
  });
});
