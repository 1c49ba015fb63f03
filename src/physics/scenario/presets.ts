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
  {
    name: 'wave-mooring',
    description: 'The original second demo: regular wave A 0.5 m, T 11 s, direction 0 deg (towards north: following sea), phase 0, on the four-line spread (45 deg, 200 m radius, 40 m depth, 222 m of 200 kg/m, MBL 500 kN), with its damping (B55 6e7).',
    scenario: {
      sea: { type: 'regular', direction_deg: 0, ramp_s: 22, regular: { amplitude_m: 0.5, period_s: 11, phase_deg: 0 } },
      mooring: { enabled: true },
      damping: { b55_N_m_s: 6e7 },
      simulation: { duration_s: 300, start_from_equilibrium: true },
    },
  },
  {
    name: 'head-sea',
    description: 'Free barge heading north in a regular head sea (waves from ahead): A 0.5 m, T 6 s, 5 % extra roll damping.',
    scenario: {
      sea: { type: 'regular', direction_deg: 180, ramp_s: 18, regular: { amplitude_m: 0.5, period_s: 6 } },
      damping: { roll_damping_ratio: 0.05 },
      simulation: { duration_s: 120 },
    },
  },
  {
    name: 'beam-sea',
    description: 'Free barge heading north in a regular beam sea from port (waves travel towards east): A 0.5 m, T 6 s, 5 % extra roll damping.',
    scenario: {
      sea: { type: 'regular', direction_deg: 90, ramp_s: 18, regular: { amplitude_m: 0.5, period_s: 6 } },
      damping: { roll_damping_ratio: 0.05 },
      simulation: { duration_s: 120 },
    },
  },
  {
    name: 'jonswap',
    description: 'Free barge in a long-crested JONSWAP head sea: Hs 2 m, Tp 8 s, gamma 3.3, 200 components, seed 1.',
    scenario: {
      sea: { type: 'jonswap', direction_deg: 180, ramp_s: 30, irregular: { hs_m: 2, tp_s: 8, gamma: 3.3, components: 200, seed: 1 } },
      damping: { roll_damping_ratio: 0.05 },
      simulation: { duration_s: 600 },
    },
  },
  {
    name: 'mooring-offset',
    description: 'The moored barge under a steady 60 kN load towards north and no waves: starts from its static equilibrium offset.',
    scenario: {
      mooring: { enabled: true },
      environment: { steady_force_x_N: 60000 },
      damping: { b55_N_m_s: 6e7 },
      simulation: { duration_s: 300, start_from_equilibrium: true },
    },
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
