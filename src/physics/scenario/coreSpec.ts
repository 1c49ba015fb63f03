/**
 * Parameter spec of the vessel, its loading, damping, restoring, environment, initial state and
 * solver. Defaults reproduce the report's free-floating barge: 42 x 8 x 4 m, 3.0 m draft.
 */
import type { ParamSpec } from './paramSpec.ts';

const num = (p: Omit<Extract<ParamSpec, { kind: 'number' }>, 'kind'>): ParamSpec => ({ kind: 'number', ...p });

export const CORE_SPEC: readonly ParamSpec[] = [
  // Hull and loading.
  num({ path: 'vessel.length_m', group: 'Vessel', label: 'length L (m)', unit: 'm', default: 42, min: 5, max: 400, minExclusive: false, step: 0.5, applies: 'reset', description: 'Length of the box hull.' }),
  num({ path: 'vessel.breadth_m', group: 'Vessel', label: 'breadth B (m)', unit: 'm', default: 8, min: 1, max: 80, step: 0.1, applies: 'reset', description: 'Breadth of the box hull.' }),
  num({ path: 'vessel.depth_m', group: 'Vessel', label: 'depth D (m)', unit: 'm', default: 4, min: 0.5, max: 40, step: 0.1, applies: 'reset', description: 'Moulded depth, keel to deck.' }),
  num({ path: 'vessel.lightship_mass_kg', group: 'Vessel', label: 'lightship mass (kg)', unit: 'kg', default: 542_240, min: 1, max: 1e9, applies: 'reset', description: 'Hull steel, outfit and fixed ballast. With the default tank at fullness 0.5 it gives the report\'s 3.0 m draft.' }),
  num({ path: 'vessel.lightship_kg_m', group: 'Vessel', label: 'lightship KG (m)', unit: 'm', default: 3.8, min: 0, max: 60, applies: 'reset', description: 'Height of the lightship centre of gravity above the keel.' }),
  num({ path: 'vessel.tank_length_m', group: 'Vessel', label: 'tank length (m)', unit: 'm', default: 40, min: 0, max: 400, applies: 'reset', description: 'Cargo tank length (a box on the centreline, midships).' }),
  num({ path: 'vessel.tank_breadth_m', group: 'Vessel', label: 'tank breadth (m)', unit: 'm', default: 7.6, min: 0, max: 80, applies: 'reset', description: 'Cargo tank breadth.' }),
  num({ path: 'vessel.tank_height_m', group: 'Vessel', label: 'tank height (m)', unit: 'm', default: 3.8, min: 0, max: 40, applies: 'reset', description: 'Cargo tank height.' }),
  num({ path: 'vessel.tank_bottom_m', group: 'Vessel', label: 'tank bottom (m)', unit: 'm', default: 0.1, min: 0, max: 40, applies: 'reset', description: 'Height of the tank bottom above the keel.' }),
  num({ path: 'vessel.cargo_density_kg_m3', group: 'Vessel', label: 'cargo density (kg/m^3)', unit: 'kg/m^3', default: 850, min: 1, max: 5000, applies: 'reset', description: 'Density of the tank content (850: the original demo\'s oil).' }),
  num({ path: 'vessel.fullness', group: 'Vessel', label: 'fullness (-)', unit: '-', default: 0.5, min: 0, max: 1, step: 0.01, applies: 'reset', description: 'Tank fill fraction, as in the original panel. Mass, draft, KG, GM and inertia follow from it.' }),
  num({ path: 'vessel.tank_divisions', group: 'Vessel', label: 'tank divisions (-)', unit: '-', default: 4, min: 1, max: 20, integer: true, step: 1, applies: 'reset', description: 'Equal side-by-side compartments across the tank; the free-surface moment falls with its square.' }),
  num({ path: 'vessel.tank_lengthwise_divisions', group: 'Vessel', label: 'tank lengthwise divisions (-)', unit: '-', default: 4, min: 1, max: 20, integer: true, step: 1, applies: 'reset', description: 'Equal fore-and-aft compartments along the tank; the longitudinal free-surface moment falls with its square.' }),
  { kind: 'boolean', path: 'vessel.free_surface', group: 'Vessel', label: 'free-surface correction', default: true, applies: 'reset', description: 'Subtract the slack tank\'s free-surface correction from GM_T and GM_L.' },
  num({ path: 'vessel.kg_m', group: 'Vessel', label: 'KG override (m)', unit: 'm', default: 0, optional: true, min: 0, max: 60, applies: 'reset', description: 'If given, replaces the KG computed from the loading (m above keel).' }),
  num({ path: 'vessel.r44_m', group: 'Vessel', label: 'roll radius of gyration (m)', unit: 'm', default: 0, optional: true, min: 0, minExclusive: true, max: 200, applies: 'reset', description: 'If given, replaces the computed radius of gyration about the CG in roll.' }),
  num({ path: 'vessel.r55_m', group: 'Vessel', label: 'pitch radius of gyration (m)', unit: 'm', default: 0, optional: true, min: 0, minExclusive: true, max: 200, applies: 'reset', description: 'If given, replaces the computed radius of gyration about the CG in pitch.' }),
  num({ path: 'vessel.r66_m', group: 'Vessel', label: 'yaw radius of gyration (m)', unit: 'm', default: 0, optional: true, min: 0, minExclusive: true, max: 200, applies: 'reset', description: 'If given, replaces the computed radius of gyration about the CG in yaw.' }),
  num({ path: 'vessel.heave_added_mass_factor', group: 'Vessel', label: 'heave added mass A33/(rho B T L)', unit: '-', default: 1, min: 0, max: 5, step: 0.05, applies: 'reset', description: 'A33 = factor * rho B T L; 1 is the corrected closed form (a33 = rho B T). A55 = A33 L^2/12. In waves the sea model may set it from the wave frequency.' }),
  num({ path: 'vessel.roll_added_inertia_fraction', group: 'Vessel', label: 'roll added inertia A44/I44', unit: '-', default: 0.15, min: 0, max: 2, step: 0.01, applies: 'reset', description: 'A44 as a fraction of the rigid-body roll inertia about the origin (the report: 0.15).' }),

  // Damping.
  num({ path: 'damping.cd_linear_m_s', group: 'Damping', label: 'C_D linear (m/s)', unit: 'm/s', default: 0.2, min: 0, max: 10, step: 0.01, applies: 'live', description: 'The original\'s linear resistance per projected area: B11 = rho B T C_D, B22 = rho L T C_D, B33 = rho L B C_D.' }),
  num({ path: 'damping.b44_N_m_s', group: 'Damping', label: 'B44 (N m s)', unit: 'N m s', default: 3e6, min: 0, max: 1e10, step: 5000, applies: 'live', description: 'Linear roll damping.' }),
  num({ path: 'damping.b55_N_m_s', group: 'Damping', label: 'B55 (N m s)', unit: 'N m s', default: 6e6, min: 0, max: 1e11, step: 5000, applies: 'live', description: 'Linear pitch damping.' }),
  num({ path: 'damping.b66_N_m_s', group: 'Damping', label: 'B66 (N m s)', unit: 'N m s', default: 6e6, min: 0, max: 1e11, step: 5000, applies: 'live', description: 'Linear yaw damping.' }),
  num({ path: 'damping.roll_damping_ratio', group: 'Damping', label: 'extra roll damping (fraction of critical)', unit: '-', default: 0, min: 0, max: 2, step: 0.005, applies: 'live', description: 'Adds zeta * 2 sqrt(C44 (I44 + A44)) to B44: viscous bilge-keel and eddy damping that potential theory lacks.' }),
  num({ path: 'damping.quadratic_cd', group: 'Damping', label: 'quadratic drag C_d (-)', unit: '-', default: 0, min: 0, max: 5, step: 0.05, applies: 'live', description: 'Quadratic drag 1/2 rho C_d A |u| u in surge, sway and heave on the projected areas (B T, L T, L B). 0 turns it off.' }),

  // Restoring.
  { kind: 'enum', path: 'restoring.model', group: 'Restoring', label: 'restoring model', options: ['wall-sided', 'linear-consistent', 'linear'], default: 'wall-sided', applies: 'reset', description: 'wall-sided: large-angle GZ = sin(a) (GM + BM tan^2(a)/2); linear-consistent: J^T G eta (energy-conserving); linear: Fossen\'s G eta.' },

  // Environment.
  num({ path: 'environment.water_depth_m', group: 'Environment', label: 'water depth (m)', unit: 'm', default: 40, min: 1, max: 10000, step: 1, applies: 'reset', description: 'Used by the wave dispersion and the mooring. Must exceed the draft.' }),
  num({ path: 'environment.water_density_kg_m3', group: 'Environment', label: 'water density (kg/m^3)', unit: 'kg/m^3', default: 1025, min: 990, max: 1050, applies: 'reset', description: 'Sea water 1025, fresh water 1000.' }),
  num({ path: 'environment.gravity_m_s2', group: 'Environment', label: 'gravity (m/s^2)', unit: 'm/s^2', default: 9.81, min: 9.7, max: 9.9, applies: 'reset', description: 'Acceleration of gravity.' }),
  num({ path: 'environment.steady_force_x_N', group: 'Environment', label: 'steady force north (N)', unit: 'N', default: 0, min: -1e8, max: 1e8, applies: 'live', description: 'Constant load (wind or current) along NED x, applied at the origin.' }),
  num({ path: 'environment.steady_force_y_N', group: 'Environment', label: 'steady force east (N)', unit: 'N', default: 0, min: -1e8, max: 1e8, applies: 'live', description: 'Constant load along NED y.' }),
  num({ path: 'environment.steady_yaw_moment_N_m', group: 'Environment', label: 'steady yaw moment (N m)', unit: 'N m', default: 0, min: -1e10, max: 1e10, applies: 'live', description: 'Constant yaw moment (positive turns the bow to starboard).' }),

  // Initial state.
  num({ path: 'initial.x_m', group: 'Initial state', label: 'surge x (m)', unit: 'm', default: 0, min: -100, max: 100, step: 0.01, applies: 'reset', description: 'Initial NED north position of the origin.' }),
  num({ path: 'initial.y_m', group: 'Initial state', label: 'sway y (m)', unit: 'm', default: 0, min: -100, max: 100, step: 0.01, applies: 'reset', description: 'Initial NED east position.' }),
  num({ path: 'initial.z_m', group: 'Initial state', label: 'heave z, down + (m)', unit: 'm', default: 0, min: -2, max: 2, step: 0.01, applies: 'reset', description: 'Initial heave from the calm-water equilibrium, positive down (NED): +0.1 pushes the barge 0.1 m deeper.' }),
  num({ path: 'initial.roll_deg', group: 'Initial state', label: 'roll (deg)', unit: 'deg', default: 0, min: -45, max: 45, step: 0.1, applies: 'reset', description: 'Initial roll, positive starboard down.' }),
  num({ path: 'initial.pitch_deg', group: 'Initial state', label: 'pitch (deg)', unit: 'deg', default: 0, min: -30, max: 30, step: 0.05, applies: 'reset', description: 'Initial pitch, positive bow up.' }),
  num({ path: 'initial.yaw_deg', group: 'Initial state', label: 'yaw (deg)', unit: 'deg', default: 0, min: -180, max: 180, step: 0.1, applies: 'reset', description: 'Initial heading, clockwise from north seen from above.' }),
  num({ path: 'initial.u_m_s', group: 'Initial state', label: 'surge velocity u (m/s)', unit: 'm/s', default: 0, min: -20, max: 20, applies: 'reset', description: 'Initial body-frame velocity forward.' }),
  num({ path: 'initial.v_m_s', group: 'Initial state', label: 'sway velocity v (m/s)', unit: 'm/s', default: 0, min: -20, max: 20, applies: 'reset', description: 'Initial body-frame velocity to starboard.' }),
  num({ path: 'initial.w_m_s', group: 'Initial state', label: 'heave velocity w (m/s)', unit: 'm/s', default: 0, min: -20, max: 20, applies: 'reset', description: 'Initial body-frame velocity downward.' }),
  num({ path: 'initial.p_deg_s', group: 'Initial state', label: 'roll rate p (deg/s)', unit: 'deg/s', default: 0, min: -90, max: 90, applies: 'reset', description: 'Initial body roll rate.' }),
  num({ path: 'initial.q_deg_s', group: 'Initial state', label: 'pitch rate q (deg/s)', unit: 'deg/s', default: 0, min: -90, max: 90, applies: 'reset', description: 'Initial body pitch rate.' }),
  num({ path: 'initial.r_deg_s', group: 'Initial state', label: 'yaw rate r (deg/s)', unit: 'deg/s', default: 0, min: -90, max: 90, applies: 'reset', description: 'Initial body yaw rate.' }),

  // Run and solver.
  num({ path: 'simulation.duration_s', group: 'Simulation', label: 'duration (s)', unit: 's', default: 60, min: 0, minExclusive: true, max: 604800, applies: 'reset', description: 'Simulated time of a CLI run (the browser runs until stopped).' }),
  num({ path: 'simulation.output_interval_s', group: 'Simulation', label: 'output interval (s)', unit: 's', default: 0.05, min: 0.001, max: 60, applies: 'reset', description: 'Rows are sampled from the dense output on this fixed time grid, whatever the step sizes.' }),
  { kind: 'boolean', path: 'simulation.start_from_equilibrium', group: 'Simulation', label: 'start from static equilibrium', default: false, applies: 'reset', description: 'Solve the static equilibrium under restoring, mooring and steady load first and start there (the initial-state offsets are added to it). Waves are left out of the static solve.' },
  num({ path: 'solver.rtol', group: 'Solver', label: 'relative tolerance', unit: '-', default: 1e-6, min: 1e-12, max: 1e-2, applies: 'reset', description: 'Dormand-Prince relative tolerance for every state.' }),
  num({ path: 'solver.atol_m', group: 'Solver', label: 'absolute tolerance, lengths (m, m/s)', unit: 'm', default: 1e-6, min: 1e-14, max: 1, applies: 'reset', description: 'Absolute tolerance of positions and linear velocities.' }),
  num({ path: 'solver.atol_rad', group: 'Solver', label: 'absolute tolerance, angles (rad, rad/s)', unit: 'rad', default: 1e-8, min: 1e-14, max: 1, applies: 'reset', description: 'Absolute tolerance of angles and angular velocities.' }),
  num({ path: 'solver.max_step_s', group: 'Solver', label: 'largest step (s)', unit: 's', default: 1, min: 1e-4, max: 100, applies: 'reset', description: 'Upper bound on the integrator step.' }),
  num({ path: 'solver.max_steps', group: 'Solver', label: 'step limit', unit: '-', default: 50_000_000, min: 100, max: 1e9, integer: true, applies: 'reset', description: 'The run stops with an error after this many steps.' }),
];
