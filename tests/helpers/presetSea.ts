/** A preset's scenario with its regular sea's direction (deg) and period (s) changed where given. */
import { presetScenario } from '../../src/physics/scenario/presets.ts';

export type Scenario = Record<string, unknown>;

export function inSea(preset: string, dir?: number, period?: number): Scenario {
  const s = presetScenario(preset) as Scenario & { sea: { direction_deg: number; regular: { period_s: number } } };
  if (dir !== undefined) s.sea.direction_deg = dir;
  if (period !== undefined) s.sea.regular.period_s = period;
  return s;
}
