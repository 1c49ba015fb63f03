/**
 * The scenario's choice of hull (docs/hulls.md): the parametric box of vessel.length_m,
 * breadth_m and depth_m, a bundled vessels.js specification, or an uploaded mesh or
 * specification. The loading (lightship, tank) and everything else stay as they are: the hull's
 * floating position, hydrostatics and restoring follow from its mesh.
 */
import type { ParamSpec } from '../scenario/paramSpec.ts';
import { HULL_CHOICES } from './library.ts';

export const HULL_SPEC: readonly ParamSpec[] = [
  {
    kind: 'enum', path: 'vessel.hull', group: 'Hull', label: 'hull', options: HULL_CHOICES, default: 'box', applies: 'reset',
    description: 'box: the parametric box barge of vessel.length_m x breadth_m x depth_m; vesseljs-barge, gunnerus, px121: the bundled vessels.js ship specifications (shiplab/vesseljs, MIT), meshed by their own linear interpolation; uploaded: the hull uploaded in the page (STL, GDF or a vessels.js JSON) or given by --hull. The floating position, the hydrostatics and the pressure restoring come from the hull\'s mesh; a hull other than the box needs its own hydrodynamic database (the page\'s Compute hydrodynamics, or hydro-solve and --hydro): without one the closed-form loads of the equivalent box are used, with a warning. Reset only: a different hull is a new run.',
  },
];
