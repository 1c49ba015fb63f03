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
    path: 'hydrodynamics.drift', kind: 'enum', options: ['newman', 'mean', 'off'], default: 'newman',
    label: 'wave drift', group: 'Hydrodynamics', applies: 'reset',
    description: 'Second-order wave drift load (surge, sway, yaw) from the database\'s far-field drift data and the run\'s own RAOs, in the seakeeping frame: newman (the default): the mean drift of regular seas and Newman\'s slowly varying drift of irregular seas; mean: the mean drift only; off: none. The closed-form model and databases without drift data have none (warned). docs/hydrodynamics.md §4.8.',
  },
  {
    path: 'hydrodynamics.seakeeping_frame', kind: 'enum', options: ['slow', 'instantaneous'], default: 'slow',
    label: 'seakeeping frame', group: 'Hydrodynamics', applies: 'reset',
    description: 'Where the first-order wave loads, damping and radiation are defined: slow (the default): about the vessel\'s pose less the wave-frequency motion its own RAOs predict, so they leave no spurious mean drift; instantaneous: about the actual pose (products of wave-frequency motions and loads then leave a mean force of the size of the real drift, 0.3 m/s in beam-sea). docs/hydrodynamics.md §4.6.',
  },
];
