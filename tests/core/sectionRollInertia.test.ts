import { describe, expect, it } from 'vitest';
import { rectangleRollAddedInertiaPerRho, rotationAddedInertiaQuarter, QUARTER_PANELS } from '../../src/physics/waves/sectionRollInertia.ts';
import { builtinBargeDatabase, BUILTIN_DRAFTS_M } from '../../src/physics/hydro/builtin.ts';
import { expectRel } from '../helpers/tolerance.ts';

/** First-quadrant boundary of the ellipse with half-axes a (y) and b (z), n panels. */
function ellipseQuarter(a: number, b: number, n: number): [number, number][] {
  return Array.from({ length: n + 1 }, (_, k) => [a * Math.cos((Math.PI / 2) * k / n), b * Math.sin((Math.PI / 2) * k / n)] as [number, number]);
}

describe('roll added inertia of a section from 2-D potential theory', () => {
  it('reproduces the rotating ellipse, J = rho pi (a^2 - b^2)^2 / 8 (Newman 4.13), and converges', () => {
    for (const [a, b] of [[2, 1], [1, 3], [4, 3]]) {
      const exact = Math.PI * (a * a - b * b) ** 2 / 8;
      expectRel(rotationAddedInertiaQuarter(ellipseQuarter(a, b, 128)), exact, 1e-4, 0, `ellipse ${a} x ${b}, 128 panels`);
      expectRel(rotationAddedInertiaQuarter(ellipseQuarter(a, b, QUARTER_PANELS)), exact, 5e-4, 0, `ellipse ${a} x ${b}, default panels`);
    }
  });

  it('gives the box section within 0.2 % of an 8x finer discretisation and scales as T^4 at fixed B/T', () => {
    const fine = rectangleRollAddedInertiaPerRho(8, 3, 8 * QUARTER_PANELS);
    const used = rectangleRollAddedInertiaPerRho(8, 3);
    expectRel(used, fine, 2e-3, 0, 'box 8 x 3 against 8x the panels');
    expectRel(rectangleRollAddedInertiaPerRho(16, 6), 16 * used, 1e-12, 0, 'T^4 scaling');
    // A wider section of the same draft has more added inertia.
    expect(rectangleRollAddedInertiaPerRho(10, 3)).toBeGreaterThan(used);
  });

  it('strip theory (L a44) is within 3 % of the built-in 3-D BEM A44(infinity) about CO at every computed draft', () => {
    for (const T of BUILTIN_DRAFTS_M) {
      const db = builtinBargeDatabase(T);
      const bem = db.addedMassInfinite[3 * 6 + 3];
      const strip = db.rho * 42 * rectangleRollAddedInertiaPerRho(8, T);
      expectRel(strip, bem, 0.03, 0, `T = ${T} m: strip ${strip.toExponential(4)}, BEM ${bem.toExponential(4)}`);
    }
  });

  it('refuses a non-positive section', () => {
    expect(() => rectangleRollAddedInertiaPerRho(0, 3)).toThrow(/breadth 0 m/);
    expect(() => rectangleRollAddedInertiaPerRho(8, -1)).toThrow(/draft -1 m/);
  });
});
