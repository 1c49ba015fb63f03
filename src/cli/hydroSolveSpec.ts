/** The options of hydro-solve (src/cli/hydroSolve.ts), in the table form of options.ts. */
import type { CommandSpec } from './options.ts';

export const HYDRO_SOLVE_SPEC: CommandSpec = {
  name: 'hydro-solve',
  summary: 'Seakeep\'s panel-method BEM solver on a mesh or a vessels.js specification: added mass, damping and excitation, written as a Capytaine 3.0 NetCDF file (read back by --hydro); a JSON summary on stdout',
  options: [
    { name: 'mesh', kind: 'text', value: 'FILE.stl|FILE.gdf', example: 'hull.stl', help: 'hull mesh (STL binary or text, WAMIT GDF) in its own axes: x forward, y to port, z up, calm water at z = 0; what lies below is wetted (a closed hull is clipped there)' },
    { name: 'hull-spec', kind: 'text', value: 'SPEC.json', example: 'gunnerus.json', help: 'a vessels.js ship specification, meshed by its own linear interpolation and floated at --draft with level keel, midships at x = 0 (docs/hulls.md)' },
    { name: 'draft', kind: 'number', value: 'T_m', unit: 'm', min: 0.001, max: 100, example: '2.8', help: 'draft of the --hull-spec hull (required with it)' },
    { name: 'panel', kind: 'number', value: 'M', unit: 'm', default: 'LOA / 40', min: 0.01, max: 100, example: '1', help: 'panel size of the --hull-spec mesh' },
    { name: 'omega', kind: 'text', value: 'A:B:STEP|W1,W2,...', unit: 'rad/s', required: true, example: '0.2:2.0:0.05', help: 'radiation frequencies, 0 < w <= 20 (a 0 in the list adds the zero-frequency limit A(0), deep water only; A(infinity) is always added)' },
    { name: 'headings', kind: 'text', value: 'DEG,...', unit: 'deg', required: true, example: '0,45,90,135,180', help: 'wave headings in Seakeep\'s convention (the direction the waves travel, from the bow towards starboard: 180 head seas, 90 waves towards starboard); the file stores Capytaine\'s wave_direction = -heading' },
    { name: 'depth', kind: 'text', value: 'D_m|inf', unit: 'm', default: 'inf', example: '40', help: 'water depth, or inf for deep water' },
    { name: 'rho', kind: 'number', value: 'R', unit: 'kg/m^3', default: '1025', min: 500, max: 2000, example: '1000', help: 'water density' },
    { name: 'g', kind: 'number', value: 'G', unit: 'm/s^2', default: '9.81', min: 1, max: 30, example: '9.80665', help: 'gravity' },
    { name: 'rotation-center', kind: 'text', value: 'X,Y,Z', unit: 'm', default: '0,0,0 (the mesh origin; for --hull-spec midships on the centreline, in the waterline)', example: '0,0,-1', help: 'reference point of the rotational DOFs and of every moment, in the mesh\'s axes' },
    { name: 'lid', kind: 'flag', example: '', help: 'remove irregular frequencies with a lid on the inner waterplane (docs/bem.md)' },
    { name: 'mass', kind: 'number', value: 'KG', unit: 'kg', default: 'none: the stiffness has the buoyancy terms only', min: 1, max: 1e10, example: '500000', help: 'body mass: writes inertia_matrix and the full hydrostatic_stiffness' },
    { name: 'cog', kind: 'text', value: 'X,Y,Z', unit: 'm', default: 'the rotation centre', example: '0,0,1.2', help: 'centre of gravity (mesh axes), with --mass' },
    { name: 'gyration', kind: 'text', value: 'R44,R55,R66', unit: 'm', default: '0.4 B, 0.25 L, 0.25 L', example: '3.2,10,10', help: 'radii of gyration about the CG, with --mass' },
    { name: 'out', kind: 'text', value: 'DB.nc', required: true, example: 'hull.nc', help: 'the NetCDF file to write (NetCDF3 64-bit offset)' },
    { name: 'quiet', kind: 'flag', example: '', help: 'no progress line on stderr' },
  ],
  examples: [
    'npm run simulate -- hydro-solve --hull-spec src/physics/hull/specs/gunnerus.json --draft 2.787 --omega 0.2:2.0:0.1 --headings 0,45,90,135,180 --lid --out gunnerus.nc',
    'npm run simulate -- hydro-solve --mesh hull.stl --omega 0.3,0.6,1.0,1.5 --headings 180 --depth 40 --out hull.nc',
  ],
};
