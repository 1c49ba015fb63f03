/**
 * hydro-solve: Seakeep's BEM solver on a hull, written as a Capytaine 3.0-compatible NetCDF file
 * (docs/bem.md):
 *
 *   npm run simulate -- hydro-solve (--mesh FILE.stl|FILE.gdf | --hull-spec SPEC.json --draft T_m) \
 *       --omega A:B:STEP|w1,w2,... --headings DEG,... [--depth D_m|inf] [--rho R] [--g G] \
 *       [--rotation-center x,y,z] [--lid] --out DB.nc
 *
 * Mesh coordinates as in the file (x forward, y to port, z up, calm water z = 0; the part below is
 * wetted, a closed hull is clipped there). A specification is placed at draft T with level keel,
 * midships (LOA / 2) at x = 0. Headings in Seakeep's convention; the file stores Capytaine's
 * wave_direction. A JSON summary goes to stdout, warnings and progress to stderr.
 */
import { readFileSync, statSync } from 'node:fs';
import { basename } from 'node:path';
import type { CliIo } from './io.ts';
import { fsErrorText, openSink } from './output.ts';
import { OptionError, parseCommand } from './options.ts';
import { HYDRO_SOLVE_SPEC } from './hydroSolveSpec.ts';
import type { Interrupt, SteppedCommand } from './analysisCommands.ts';
import { checkHullFileSize, readHullFile } from '../physics/hull/readers.ts';
import { checkMesh, HullMeshError } from '../physics/hull/check.ts';
import { HullSpecError, specMesh } from '../physics/hull/spec.ts';
import { translated } from '../physics/hull/mesh.ts';
import { wettedPart } from '../physics/hull/clip.ts';
import { flipFrameInPlace } from '../physics/hull/frame.ts';
import { LidError } from '../physics/hull/lid.ts';
import { netcdfExport, solveHydrodynamics, type BemDataset } from '../physics/bem/dataset.ts';
import { parseDecimal } from '../physics/scenario/validate.ts';

/** '0.2:2:0.1', '0,0.5,1', 'inf' and mixtures; null when invalid. */
export function parseSolveOmegas(text: string): number[] | null {
  const out: number[] = [];
  for (const part of text.split(',')) {
    const p = part.trim();
    if (p === 'inf' || p === 'Infinity') { out.push(Infinity); continue; }
    if (p.includes(':')) {
      const [a, b, s] = p.split(':').map((x) => parseDecimal(x));
      if (a === null || b === null || s === null || !(s > 0) || b < a || a < 0 || (b - a) / s > 2000) return null;
      const n = Math.floor((b - a) / s + 1e-9);
      for (let i = 0; i <= n; i++) out.push(Math.round((a + i * s) * 1e9) / 1e9);
      continue;
    }
    const v = parseDecimal(p);
    if (v === null || v < 0) return null;
    out.push(v);
  }
  if (out.length === 0 || out.length > 2000) return null;
  if (out.some((w) => Number.isFinite(w) && w > 20)) return null;
  return out;
}

function triple(name: string, text: string): [number, number, number] {
  const v = text.split(',').map((s) => parseDecimal(s.trim()));
  if (v.length !== 3 || v.some((x) => x === null || Math.abs(x) > 1e4)) throw new OptionError(`--${name} must be three numbers x,y,z within +-10000 m, got '${text.slice(0, 60)}'`);
  return v as [number, number, number];
}

/** A point given in file axes, in {b} (frame.ts). */
function toBody(p: [number, number, number]): [number, number, number] {
  const a = flipFrameInPlace(Float64Array.from(p));
  return [a[0], a[1], a[2]];
}

function* hydroSolveSteps(args: readonly string[], io: CliIo, interrupt: Interrupt): Generator<void, number> {
  const { values } = parseCommand(HYDRO_SOLVE_SPEC, args);
  const meshPath = values.get('mesh') as string | undefined;
  const specPath = values.get('hull-spec') as string | undefined;
  const draft = values.get('draft') as number | undefined;
  if ((meshPath === undefined) === (specPath === undefined)) throw new OptionError('give either --mesh FILE or --hull-spec SPEC.json --draft T_m');
  if (specPath !== undefined && draft === undefined) throw new OptionError('--hull-spec needs --draft T_m (the draft at which it floats)');
  if (meshPath !== undefined && draft !== undefined) throw new OptionError('--draft goes with --hull-spec; a --mesh floats as its file places it (calm water z = 0)');
  const omegaText = values.get('omega') as string;
  const omegas = parseSolveOmegas(omegaText);
  if (!omegas) throw new OptionError(`--omega must be frequencies in [0, 20] rad/s as A:B:STEP, a comma list or both (at most 2000), got '${omegaText.slice(0, 80)}'`);
  const headingText = values.get('headings') as string;
  const headingsDeg = headingText.split(',').map((s) => parseDecimal(s.trim()));
  if (headingsDeg.length === 0 || headingsDeg.length > 360 || headingsDeg.some((h) => h === null || Math.abs(h) > 360)) throw new OptionError(`--headings must be degrees within +-360 separated by commas (at most 360), got '${headingText.slice(0, 80)}'`);
  const depthText = (values.get('depth') as string | undefined) ?? 'inf';
  const depth = depthText === 'inf' ? Infinity : parseDecimal(depthText);
  if (depth === null || !(depth > 0) || (Number.isFinite(depth) && depth > 1e5)) throw new OptionError(`--depth must be a depth in (0, 100000] m or inf, got '${depthText.slice(0, 40)}'`);
  if (Number.isFinite(depth) && omegas.includes(0)) throw new OptionError('--omega: the zero-frequency limit (0 in the list) is defined in deep water only (--depth inf)');
  const rho = (values.get('rho') as number | undefined) ?? 1025;
  const g = (values.get('g') as number | undefined) ?? 9.81;
  const rcText = values.get('rotation-center') as string | undefined;
  const rc = toBody(rcText ? triple('rotation-center', rcText) : [0, 0, 0]);
  const mass = (values.get('mass') as number | undefined) ?? null;
  const cogText = values.get('cog') as string | undefined;
  if (cogText && mass === null) throw new OptionError('--cog goes with --mass');
  const cog = cogText ? toBody(triple('cog', cogText)) : null;
  const gyText = values.get('gyration') as string | undefined;
  if (gyText && mass === null) throw new OptionError('--gyration goes with --mass');
  const gyration = gyText ? triple('gyration', gyText) : null;
  if (gyration && gyration.some((r) => !(r > 0))) throw new OptionError('--gyration: the radii must be positive');
  const out = values.get('out') as string;
  const path = (meshPath ?? specPath) as string;
  let bytes: Uint8Array;
  try {
    checkHullFileSize(path, statSync(path).size);
    bytes = new Uint8Array(readFileSync(path));
  } catch (e) {
    if (e instanceof HullMeshError) { io.stderr(`hydro-solve: ${e.message}\n`); return 2; }
    io.stderr(`hydro-solve: ${fsErrorText('read', path, e)}\n`);
    return 2;
  }
  let wetted;
  const notes: string[] = [];
  let name = basename(path);
  try {
    const file = readHullFile(basename(path), bytes);
    if (specPath !== undefined) {
      if (file.kind !== 'spec') throw new HullMeshError(basename(path), 'is a mesh, not a vessels.js specification: use --mesh');
      const spec = file.spec;
      const top = spec.depth * spec.waterlines[spec.waterlines.length - 1];
      if (!(draft! < top)) throw new HullMeshError(basename(path), `--draft ${draft} m reaches the top of the hull (${top.toFixed(3)} m above the keel)`);
      const panel = (values.get('panel') as number | undefined) ?? spec.LOA / 40;
      const checked = checkMesh(spec.name, specMesh(spec, panel, draft));
      notes.push(...checked.notes);
      wetted = wettedPart(translated(checked.mesh, 0, 0, draft!));
      name = spec.name;
    } else {
      if (file.kind !== 'mesh') throw new HullMeshError(basename(path), 'is a vessels.js specification: use --hull-spec with --draft');
      notes.push(...file.notes);
      const checked = checkMesh(file.mesh.name, file.mesh);
      notes.push(...checked.notes);
      wetted = wettedPart(checked.mesh);
    }
  } catch (e) {
    if (e instanceof HullMeshError || e instanceof HullSpecError) { io.stderr(`hydro-solve: ${e.message}\n`); return 2; }
    throw e;
  }
  for (const n of notes) io.stderr(`note: ${name}: ${n}\n`);
  // The output is opened before the work, so that a bad path costs nothing (exit 4).
  const sink = openSink(out, io);
  const now = io.now ?? (() => performance.now());
  let ds: BemDataset;
  const progress = io.isTTY === true && values.get('quiet') !== true;
  try {
    const steps = solveHydrodynamics({
      name, wetted, omega: omegas, headings: headingsDeg.map((h) => ((h as number) * Math.PI) / 180), depth, rho, g,
      rotationCentre: rc, lid: values.get('lid') === true, mass, centreOfGravity: cog, gyration,
    }, now);
    const began = now();
    for (;;) {
      const s = steps.next();
      if (s.done) { ds = s.value; break; }
      if (progress && s.value.done > 0) io.stderr(`\rhydro-solve: ${s.value.done} of ${s.value.total} frequencies, ${((now() - began) / 1000).toFixed(0)} s`);
      yield;
      if (interrupt.code !== null) {
        if (progress) io.stderr('\r\x1b[K');
        io.stderr(`hydro-solve: interrupted after ${s.value.done} of ${s.value.total} frequencies: nothing written to ${out}\n`);
        sink.close();
        return interrupt.code;
      }
    }
    if (progress) io.stderr('\r\x1b[K');
  } catch (e) {
    sink.close();
    if (e instanceof RangeError || e instanceof LidError) { io.stderr(`hydro-solve: ${e.message}\n`); return 2; }
    throw e;
  }
  for (const w of ds.warnings) io.stderr(`warning ${w.code}: ${w.message}\n`);
  const nc = netcdfExport(ds, { source: `seakeep hydro-solve ${args.join(' ').slice(0, 400)}` });
  sink.writeBytes(nc);
  sink.close();
  io.stdout(JSON.stringify({
    file: out, bytes: nc.length, hull: name,
    panels: { hull: ds.panelsHull, lid: ds.panelsLid, lid_depth_m: ds.lidDepth, symmetry: ds.symmetry },
    frequencies: ds.omega.length, omega_rad_s: Array.from(ds.omega, (w) => (Number.isFinite(w) ? w : 'inf')),
    headings_deg: headingsDeg, water_depth_m: Number.isFinite(depth) ? depth : 'inf',
    displaced_volume_m3: ds.volume, draught_m: ds.draught,
    solve_s: Math.round(ds.seconds * 100) / 100,
    mean_drift: ds.drift ? 'far-field form from the Kochin functions of the sources (read by --hydro)' : 'none',
    warnings: ds.warnings.map((w) => w.code),
  }, null, 2) + '\n');
  return 0;
}

export const HYDRO_SOLVE_STEPPED: Readonly<Record<string, SteppedCommand>> = { 'hydro-solve': hydroSolveSteps };

/** Synchronous form (tests). */
export function hydroSolveCommand(args: readonly string[], io: CliIo): number {
  const steps = hydroSolveSteps(args, io, { code: null });
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
  }
}
