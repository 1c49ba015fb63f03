/**
 * Parameter spec of the hydrodynamic model (prefix 'hydrodynamics.'), docs/hydrodynamics.md.
 */
import type { ParamSpec } from '../scenario/paramSpec.ts';

export type HydroModelKind = 'closed-form' | 'bem';
export type RadiationKind = 'state-space' | 'convolution';

export const HYDRO_SPEC: readonly ParamSpec[] = [
  {
    path: 'hydrodynamics.model', kind: 'enum', options: ['closed-form', 'bem'], default: 'bem',
    label: 'hydrodynamic model', group: 'Hydrodynamics', applies: 'reset',
    description: 'closed-form: the box-barge strip forms with constant added mass and damping at one frequency (the report\'s model, corrected); bem: a BEM database (the built-in barge database, or the imported file): A(infinity) plus radiation memory (Cummins) and the database\'s excitation at every heading.',
  },
  {
    path: 'hydrodynamics.radiation', kind: 'enum', options: ['state-space', 'convolution'], default: 'state-space',
    label: 'radiation memory', group: 'Hydrodynamics', applies: 'reset',
    description: 'With model bem: state-space (fitted per DOF pair, integrated with the vessel states; fast) or convolution (direct convolution of the cosine-transform kernel over the velocity history; slow, the reference).',
  },
  {
    path: 'hydrodynamics.phase_filter_s', kind: 'number', default: 60, min: 1, orZero: true, max: 3600, unit: 's',
    label: 'wave phase position filter (s)', group: 'Hydrodynamics', applies: 'reset',
    description: 'Time constant of the low-pass filtered horizontal position at which the first-order wave loads are phased (both models). It keeps the Doppler shift of a moving vessel but not the wave-frequency excursion, whose product with the load would be a spurious mean drift force. 0: the actual position. At least 1 s otherwise: a shorter filter follows the wave-frequency motion it is there to remove, and one far below the time step makes the run stiff (1e-98 s crawled at 0.2 ns steps).',
  },
];
