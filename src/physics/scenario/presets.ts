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
  {
    name: 'wave-mooring-dynamic',
    description: 'The wave-mooring preset with dynamic lines: the same spread as lumped-mass lines (MoorDyn v2 formulation, 20 segments of 11.1 m each, chain drag and added mass, seabed contact), their nodes integrated with the barge: the dynamic tension on top of the catenary\'s.',
    scenario: {
      sea: { type: 'regular', direction_deg: 0, ramp_s: 22, regular: { amplitude_m: 0.5, period_s: 11, phase_deg: 0 } },
      mooring: { enabled: true, line_model: 'dynamic', segments: 20 },
      damping: { b55_N_m_s: 6e7 },
      simulation: { duration_s: 300, start_from_equilibrium: true },
    },
  },
  {
    name: 'quay-barge',
    description: 'The barge moored alongside a quay (a fixed 120 m wall on its port side, 1.2 m off) with two breast lines to bollards 14 m back on the quay and two spring lines (nylon, EA 5 MN, 30 kN pretension, MBL 800 kN) and two rubber fenders (force-deflection curve, damping, friction 0.3), in a 0.3 m, 5 s sea from starboard and a 30 kN wind off the quay.',
    scenario: {
      bodies: [
        { name: 'barge' },
        { name: 'quay', kind: 'fixed', size_m: [120, 20, 42], position_ned_m: [0, -15.2, 19], yaw_deg: 0 },
      ],
      connections: [
        ...[['bow breast', 18, 24, -4], ['stern breast', -18, -24, -4], ['forward spring', -8, 16, 9], ['aft spring', 8, -16, 9]].map(([name, xb, xq, yq]) => ({
          type: 'hawser', name, from: { body: 'barge', point_m: [xb, -4, -1] }, to: { body: 'quay', point_m: [xq, yq, -21] },
          ea_N: 5e6, pretension_kN: 30, damping_N_s_m: 2e4, breaking_load_kN: 800,
        })),
        ...[['fore fender', 12], ['aft fender', -12]].map(([name, x]) => ({
          type: 'fender', name, body: 'barge', point_m: [x, -4.6, 0], against: 'quay', reach_m: 0.6,
          curve_m_kN: [[0.1, 100], [0.3, 350], [0.5, 800]], damping_N_s_m: 5e4, friction_coefficient: 0.3,
        })),
      ],
      sea: { type: 'regular', direction_deg: 270, ramp_s: 15, regular: { amplitude_m: 0.3, period_s: 5 } },
      environment: { steady_force_y_N: 30000 },
      damping: { roll_damping_ratio: 0.05 },
      simulation: { duration_s: 300 },
    },
  },
  {
    name: 'side-by-side',
    description: 'Two barges side by side, 2.4 m apart, joined by four crossing hawsers (EA 3 MN, 20 kN pretension, MBL 600 kN) and kept apart by two fenders, in a regular beam sea (0.3 m, 6 s, towards east). Each barge has its own built-in database (no hydrodynamic interaction between them).',
    scenario: {
      bodies: [
        { name: 'barge a', initial: { y_m: -5.2 } },
        { name: 'barge b', initial: { y_m: 5.2 } },
      ],
      connections: [
        ...[['bow spring', 20, 10], ['stern spring', -20, -10], ['forward cross', 10, 20], ['aft cross', -10, -20]].map(([name, xa, xb]) => ({
          type: 'hawser', name, from: { body: 'barge a', point_m: [xa, 4, -1] }, to: { body: 'barge b', point_m: [xb, -4, -1] },
          ea_N: 3e6, pretension_kN: 20, damping_N_s_m: 1e4, breaking_load_kN: 600,
        })),
        ...[['fore fender', 12], ['aft fender', -12]].map(([name, x]) => ({
          type: 'fender', name, body: 'barge a', point_m: [x, 5.2, 0], against: 'barge b', reach_m: 1.2,
          curve_m_kN: [[0.2, 150], [0.6, 600], [1.0, 1500]], damping_N_s_m: 5e4, friction_coefficient: 0.3,
        })),
      ],
      sea: { type: 'regular', direction_deg: 90, ramp_s: 18, regular: { amplitude_m: 0.3, period_s: 6 } },
      damping: { roll_damping_ratio: 0.05 },
      simulation: { duration_s: 300 },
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
