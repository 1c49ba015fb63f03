/**
 * Named scenarios. Each is a partial scenario JSON over the defaults, so it documents exactly
 * what it changes. Free-decay presets start from a small offset with the original's damping.
 */
export interface Preset {
  readonly name: string;
  readonly description: string;
  readonly scenario: Readonly<Record<string, unknown>>;
}

export const PRESETS: readonly Preset[] = [
  {
    name: 'free-vessel',
    description: 'The original free-floating barge demo: flat sea, the original damping (C_D 0.2, B44 3e6, B55 6e6), fullness 0.5, at rest.',
    scenario: { simulation: { duration_s: 60 } },
  },
  {
    name: 'free-heave',
    description: 'Free heave decay from 0.2 m deeper than equilibrium.',
    scenario: { initial: { z_m: 0.2 }, simulation: { duration_s: 60 } },
  },
  {
    name: 'free-roll',
    description: 'Free roll decay from 5 deg starboard down.',
    scenario: { initial: { roll_deg: 5 }, simulation: { duration_s: 120 } },
  },
  {
    name: 'free-pitch',
    description: 'Free pitch decay from 1 deg bow up.',
    scenario: { initial: { pitch_deg: 1 }, simulation: { duration_s: 60 } },
  },
];

export function findPreset(name: string): Preset | undefined {
  return PRESETS.find((p) => p.name === name);
}

/** A deep copy of a preset's scenario JSON, safe to modify. */
export function presetScenario(name: string): Record<string, unknown> | undefined {
  const p = findPreset(name);
  return p ? (JSON.parse(JSON.stringify({ name: p.name, ...p.scenario })) as Record<string, unknown>) : undefined;
}
