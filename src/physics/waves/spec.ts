/**
 * Parameter spec of the sea part of a scenario (prefix 'sea.') and buildSea(), which validates a
 * scenario's sea object and builds the Sea, returning issues instead of throwing.
 *
 * Scenario layout:
 *   sea: { type, direction_deg, ramp_s,
 *          regular:   { amplitude_m, period_s | wavelength_m, phase_deg },
 *          irregular: { hs_m, tp_s, gamma, components, seed, spreading_n },
 *          loads:     { c3d, include_fk_horizontal, radiation_frequency } }
 * Depth comes from environment.water_depth_m (owned by the scenario core) and is passed in.
 * Optional numbers (period_s, wavelength_m) are "given" when they are a number, "not given" when
 * null or absent; their spec default is only the panel's initial value.
 */

import type { ModelWarning } from '../body/forceModel';
import type { NumberParam, ParamSpec, ValidationIssue } from '../scenario/paramSpec';
import { checkValue } from '../scenario/validate';
import { calmSea, irregularSea, regularSea, spectrumTableSea, type Sea } from './sea';
import { MEASURED_DEFAULT_COMPONENTS, MEASURED_MAX_COMPONENTS, decomposeElevationCached, measuredSea } from './measured.ts';
import { G_DEFAULT } from './dispersion';
import { steepnessWarning, type RadiationFrequencyMode } from './waveLoads';
import { tanh } from '../math/detmath';

const R = 'reset' as const;
const L = 'live' as const;

export const SEA_SPEC: readonly ParamSpec[] = [
  {
    path: 'sea.type', kind: 'enum', options: ['none', 'regular', 'jonswap', 'pm', 'measured', 'spectrum'], default: 'none',
    label: 'Sea', group: 'Sea', applies: L,
    description: 'Calm water, one regular Airy wave, a long-crested irregular sea from a JONSWAP or Pierson-Moskowitz spectrum, the measured sea (the eta channel of the scenario\'s measured record, decomposed by FFT: docs/twin.md), or a sea from a tabulated spectrum (sea.spectrum.table).',
  },
  {
    path: 'sea.direction_deg', kind: 'number', unit: 'deg', default: 180, min: -360, max: 360, step: 5,
    label: 'Direction (towards)', group: 'Sea', applies: L,
    description: 'Direction the waves travel TOWARDS, clockwise from north (0 = towards north, 90 = towards east). The nautical "from" direction is this + 180. With the vessel heading north, 180 is head seas.',
  },
  {
    path: 'sea.ramp_s', kind: 'number', unit: 's', default: 20, min: 0, max: 600, step: 1,
    label: 'Start-up ramp', group: 'Sea', applies: R,
    description: 'Duration of the smooth 0.5(1 - cos) start-up ramp that multiplies the elevation and the wave loads; 0 = waves at full height from t = 0. Reset only: the ramp acts from t = 0 (a live sea change blends in over sea.transition_s instead).',
  },
  {
    path: 'sea.transition_s', kind: 'number', unit: 's', default: 10, min: 0, max: 600, step: 1,
    label: 'Live transition', group: 'Sea', applies: L,
    description: 'A sea changed while running (any sea field, the water depth or the loading) blends from the old to the new wave components by a smooth 0.5(1 - cos) cross-fade over this time, so elevation and wave loads stay continuous; 0 = the new sea at once.',
  },
  {
    path: 'sea.regular.amplitude_m', kind: 'number', unit: 'm', default: 0.5, min: 0, max: 10, step: 0.05,
    label: 'Amplitude', group: 'Sea: regular', applies: L,
    description: 'Amplitude a of the regular wave (half the wave height).',
  },
  {
    path: 'sea.regular.period_s', kind: 'number', unit: 's', default: 6, min: 0.5, max: 30, step: 0.1, optional: true,
    label: 'Period', group: 'Sea: regular', applies: L,
    description: 'Wave period. Give exactly one of period and wavelength; the other is derived with the finite-depth dispersion relation.',
  },
  {
    path: 'sea.regular.wavelength_m', kind: 'number', unit: 'm', default: 56, min: 0.5, max: 2000, step: 1, optional: true,
    label: 'Wavelength', group: 'Sea: regular', applies: L,
    description: 'Wavelength. Give exactly one of period and wavelength; the other is derived with the finite-depth dispersion relation.',
  },
  {
    path: 'sea.regular.phase_deg', kind: 'number', unit: 'deg', default: 0, min: -360, max: 360, step: 5,
    label: 'Phase', group: 'Sea: regular', applies: L,
    description: 'Phase phi of the elevation at the earth origin: zeta(0, 0, t) = a cos(omega t + phi) (before the ramp).',
  },
  {
    path: 'sea.irregular.hs_m', kind: 'number', unit: 'm', default: 1.5, min: 0, max: 20, minExclusive: true, step: 0.1,
    label: 'Hs', group: 'Sea: irregular', applies: L,
    description: 'Significant wave height Hs = 4 sqrt(m0).',
  },
  {
    path: 'sea.irregular.tp_s', kind: 'number', unit: 's', default: 7, min: 1, max: 30, step: 0.1,
    label: 'Tp', group: 'Sea: irregular', applies: L,
    description: 'Spectral peak period.',
  },
  {
    path: 'sea.irregular.gamma', kind: 'number', unit: '-', default: 3.3, min: 1, max: 10, step: 0.1,
    label: 'JONSWAP gamma', group: 'Sea: irregular', applies: L,
    description: 'JONSWAP peak enhancement factor (DNV form); 1 gives Pierson-Moskowitz; ignored for type pm.',
  },
  {
    path: 'sea.irregular.components', kind: 'number', unit: '-', default: 200, min: 1, max: 2000, integer: true, step: 1,
    label: 'Components', group: 'Sea: irregular', applies: L,
    description: 'Number of wave components (equal-energy frequency bins, frequency jittered inside each bin).',
  },
  {
    path: 'sea.irregular.seed', kind: 'number', unit: '-', default: 1, min: 0, max: 4294967295, integer: true, step: 1,
    label: 'Seed', group: 'Sea: irregular', applies: L,
    description: 'Seed of the PRNG that draws the component frequencies, phases and directions; the same seed gives the same sea bit for bit.',
  },
  {
    path: 'sea.irregular.spreading_n', kind: 'number', unit: '-', default: 0, min: 0, max: 50, step: 1,
    label: 'Spreading n', group: 'Sea: irregular', applies: L,
    description: 'Directional spreading D ~ cos^n(psi - psi_mean), |psi - psi_mean| <= 90 deg (n = 2-4 wind sea, >= 6 swell); 0 = long-crested.',
  },
  {
    path: 'sea.measured.band_min_hz', kind: 'number', unit: 'Hz', default: 0.02, min: 0, max: 100, step: 0.005, optional: true,
    label: 'Band from', group: 'Sea: measured', applies: L,
    description: 'Lowest frequency of the measured sea\'s components (the FFT bins of the eta record at or above it). Empty: automatic, where the tails outside the band hold at most 0.005 % of the record\'s variance (0.71 % rms).',
  },
  {
    path: 'sea.measured.band_max_hz', kind: 'number', unit: 'Hz', default: 1, min: 0, max: 100, minExclusive: true, step: 0.05, optional: true,
    label: 'Band to', group: 'Sea: measured', applies: L,
    description: 'Highest frequency of the measured sea\'s components. Empty: automatic (see band from).',
  },
  {
    path: 'sea.measured.max_components', kind: 'number', unit: '-', default: MEASURED_DEFAULT_COMPONENTS, min: 1, max: MEASURED_MAX_COMPONENTS, integer: true, step: 1,
    label: 'Max components', group: 'Sea: measured', applies: L,
    description: 'Most components of the measured sea: beyond it the most energetic bins of the band are kept and a warning gives the variance left out.',
  },
  {
    path: 'sea.spectrum.variable', kind: 'enum', options: ['frequency_hz', 'omega_rad_s'], default: 'frequency_hz',
    label: 'Table abscissa', group: 'Sea: spectrum', applies: L,
    description: 'What sea.spectrum.table\'s first column is: frequency f (Hz, S in m^2/Hz) or omega (rad/s, S in m^2 s/rad). The table itself, [[x, S], ...] with x increasing, is given in the scenario file (sea.spectrum.table); components, seed and spreading are sea.irregular\'s.',
  },
  {
    path: 'sea.loads.c3d', kind: 'number', unit: '-', default: 0.5, min: 0, max: 2, step: 0.05,
    label: 'c3D damping factor', group: 'Sea: loads', applies: L,
    description: 'Factor on the closed-form heave/pitch radiation damping (B33, B55 and the RAO denominator); 0.5 reproduces the BEM RAOs of this barge. Closed-form model only.',
  },
  {
    path: 'sea.loads.include_fk_horizontal', kind: 'boolean', default: true,
    label: 'FK surge/sway/yaw', group: 'Sea: loads', applies: L,
    description: 'Include the Froude-Krylov surge and sway forces and yaw moment integrated over the box (no diffraction part). Closed-form model only (bem: the database\'s excitation).',
  },
  {
    path: 'sea.loads.radiation_frequency', kind: 'enum', options: ['wave', 'natural'], default: 'wave',
    label: 'Radiation coeff. at', group: 'Sea: loads', applies: L,
    description: 'Frequency of the constant added mass/damping: the wave (regular) or peak (irregular) frequency, or the heave natural frequency sqrt(g/2T). Closed-form model only (bem: radiation memory).',
  },
];

const SPEC_BY_PATH: ReadonlyMap<string, ParamSpec> = new Map(SEA_SPEC.map((p) => [p.path, p]));

/** Default sea scenario object (period given, wavelength not given). */
export function defaultSeaScenario(): Record<string, unknown> {
  return {
    type: 'regular',
    direction_deg: 180,
    ramp_s: 20,
    regular: { amplitude_m: 0.5, period_s: 6, wavelength_m: null, phase_deg: 0 },
    irregular: { hs_m: 1.5, tp_s: 7, gamma: 3.3, components: 200, seed: 1, spreading_n: 0 },
    loads: { c3d: 0.5, include_fk_horizontal: true, radiation_frequency: 'wave' },
  };
}

export interface SeaLoadSettings {
  readonly c3d: number;
  readonly includeFkHorizontal: boolean;
  readonly radiationFrequency: RadiationFrequencyMode;
}

export interface BuildSeaResult {
  /** null when there are issues. */
  readonly sea: Sea | null;
  readonly issues: ValidationIssue[];
  readonly warnings: ModelWarning[];
  readonly loads: SeaLoadSettings;
}

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function sub(obj: Record<string, unknown>, key: string): Record<string, unknown> {
  const v = obj[key];
  return isRecord(v) ? v : {};
}

/** Checks a number against its spec entry (the core's checkValue); the value, its default if absent, or null when invalid/not given. */
function num(
  obj: Record<string, unknown>,
  key: string,
  path: string,
  issues: ValidationIssue[],
): number | null {
  const p = SPEC_BY_PATH.get(path) as NumberParam;
  const v = obj[key];
  const checked = checkValue(p, v, v !== undefined && v !== null);
  if ('issue' in checked) { issues.push(checked.issue); return null; }
  return checked.value as number | null;
}

function enumVal(obj: Record<string, unknown>, key: string, path: string, issues: ValidationIssue[]): string | null {
  const p = SPEC_BY_PATH.get(path);
  if (p === undefined || p.kind !== 'enum') return null;
  const v = obj[key];
  if (v === undefined || v === null) return p.default;
  if (typeof v !== 'string' || !p.options.includes(v)) {
    issues.push({ path, message: `${path} must be one of ${p.options.join(', ')} (got ${JSON.stringify(v)}).` });
    return null;
  }
  return v;
}

/**
 * Exactly one of sea.regular.period_s and sea.regular.wavelength_m must be given (a number);
 * reports an issue when both or neither are.
 */
export function validatePeriodOrWavelength(regular: unknown): ValidationIssue[] {
  const r = isRecord(regular) ? regular : {};
  const hasT = r.period_s !== undefined && r.period_s !== null;
  const hasL = r.wavelength_m !== undefined && r.wavelength_m !== null;
  if (hasT && hasL) {
    return [{ path: 'sea.regular.period_s', message: 'Give either sea.regular.period_s or sea.regular.wavelength_m, not both (the other is derived).' }];
  }
  if (!hasT && !hasL) {
    return [{ path: 'sea.regular.period_s', message: 'Give one of sea.regular.period_s and sea.regular.wavelength_m (the other is derived).' }];
  }
  return [];
}

/**
 * Validates the scenario's sea object and builds the Sea. Never throws.
 * @param seaObj the scenario's `sea` value (undefined/null = calm sea)
 * @param depth_m water depth (m; Infinity = deep), from environment.water_depth_m
 * @param duration_s run duration (s), used for the record-length check
 */
/** The elevation record a measured sea is made from: record time (s) and eta (m, up; NaN = bad cell), time 0 at `start`. */
export interface ElevationInput {
  readonly t: ArrayLike<number>;
  readonly eta: ArrayLike<number>;
  readonly start: number;
  /** Where the record comes from, for messages ('measured.map (eta)'). */
  readonly source: string;
}

export function buildSea(seaObj: unknown, depth_m: number, duration_s: number, g: number = G_DEFAULT, elevation: ElevationInput | null = null): BuildSeaResult {
  const issues: ValidationIssue[] = [];
  const warnings: ModelWarning[] = [];
  const o = isRecord(seaObj) ? seaObj : {};
  if (seaObj !== undefined && seaObj !== null && !isRecord(seaObj)) issues.push({ path: 'sea', message: 'sea must be an object.' });
  const type = seaObj === undefined || seaObj === null ? 'none' : enumVal(o, 'type', 'sea.type', issues);
  const dir = num(o, 'direction_deg', 'sea.direction_deg', issues);
  const ramp = num(o, 'ramp_s', 'sea.ramp_s', issues);
  const lo = sub(o, 'loads');
  const c3d = num(lo, 'c3d', 'sea.loads.c3d', issues);
  let fkh = true;
  if (lo.include_fk_horizontal !== undefined && lo.include_fk_horizontal !== null) {
    if (typeof lo.include_fk_horizontal !== 'boolean') {
      issues.push({ path: 'sea.loads.include_fk_horizontal', message: 'sea.loads.include_fk_horizontal must be true or false.' });
    } else fkh = lo.include_fk_horizontal;
  }
  const rf = enumVal(lo, 'radiation_frequency', 'sea.loads.radiation_frequency', issues);
  const loads: SeaLoadSettings = {
    c3d: c3d ?? 0.5,
    includeFkHorizontal: fkh,
    radiationFrequency: (rf ?? 'wave') as RadiationFrequencyMode,
  };
  if (!(depth_m > 0)) {
    issues.push({ path: 'environment.water_depth_m', message: `Water depth must be > 0 m or Infinity (got ${depth_m}).` });
  }
  let sea: Sea | null = null;
  if (type === 'none') {
    if (issues.length === 0) sea = calmSea(depth_m, g);
    return { sea, issues, warnings, loads };
  }
  if (type === 'regular') {
    const r = sub(o, 'regular');
    const a = num(r, 'amplitude_m', 'sea.regular.amplitude_m', issues);
    const T = num(r, 'period_s', 'sea.regular.period_s', issues);
    const lam = num(r, 'wavelength_m', 'sea.regular.wavelength_m', issues);
    const ph = num(r, 'phase_deg', 'sea.regular.phase_deg', issues);
    issues.push(...validatePeriodOrWavelength(r));
    if (issues.length > 0 || a === null || dir === null || ph === null || ramp === null) return { sea: null, issues, warnings, loads };
    const s = regularSea({ amplitude_m: a, period_s: T, wavelength_m: lam, direction_deg: dir, phase_deg: ph, ramp_s: ramp, depth_m, g });
    const c = s.characteristics;
    // Breaking: Miche limit H/lambda = 0.142 tanh(kh) (-> 1/7 in deep water); depth-limited H/h = 0.78.
    const miche = 0.142 * (depth_m === Infinity ? 1 : tanh(c.k * depth_m));
    if (c.steepness > miche) {
      issues.push({
        path: 'sea.regular.amplitude_m',
        message: `Wave height ${c.height_m.toFixed(2)} m over wavelength ${c.wavelength_m.toFixed(1)} m gives H/lambda = ${c.steepness.toFixed(3)} above the breaking limit ${miche.toFixed(3)} (Miche; 1/7 in deep water).`,
      });
    } else if (depth_m !== Infinity && c.height_m > 0.78 * depth_m) {
      issues.push({ path: 'sea.regular.amplitude_m', message: `Wave height ${c.height_m.toFixed(2)} m exceeds 0.78 x depth (${(0.78 * depth_m).toFixed(2)} m): depth-limited breaking.` });
    }
    if (issues.length > 0) return { sea: null, issues, warnings, loads };
    sea = s;
    if (c.steepness > 1 / 10) {
      warnings.push(steepnessWarning('regular', c.steepness));
    }
    return { sea, issues, warnings, loads };
  }
  if (type === 'measured') return buildMeasured(o, dir, ramp, depth_m, duration_s, g, elevation, issues, warnings, loads);
  if (type === 'spectrum') return buildSpectrum(o, dir, ramp, depth_m, g, issues, warnings, loads);
  // irregular
  const ir = sub(o, 'irregular');
  const hs = num(ir, 'hs_m', 'sea.irregular.hs_m', issues);
  const tp = num(ir, 'tp_s', 'sea.irregular.tp_s', issues);
  const gamma = num(ir, 'gamma', 'sea.irregular.gamma', issues);
  const ncomp = num(ir, 'components', 'sea.irregular.components', issues);
  const seed = num(ir, 'seed', 'sea.irregular.seed', issues);
  const spread = num(ir, 'spreading_n', 'sea.irregular.spreading_n', issues);
  if (issues.length > 0 || hs === null || tp === null || gamma === null || ncomp === null || seed === null || spread === null || dir === null || ramp === null) {
    return { sea: null, issues, warnings, loads };
  }
  if (depth_m !== Infinity && hs > 0.78 * depth_m) {
    issues.push({ path: 'sea.irregular.hs_m', message: `Hs = ${hs} m exceeds 0.78 x depth (${(0.78 * depth_m).toFixed(2)} m): depth-limited breaking.` });
    return { sea: null, issues, warnings, loads };
  }
  sea = irregularSea({
    spectrum: type === 'pm' ? 'pm' : 'jonswap',
    hs_m: hs,
    tp_s: tp,
    gamma,
    components: ncomp,
    seed,
    direction_deg: dir,
    spreading_n: spread,
    ramp_s: ramp,
    depth_m,
    g,
  });
  const c = sea.characteristics;
  if (c.steepness > 1 / 15) {
    warnings.push(steepnessWarning('irregular', c.steepness));
  }
  const wlo = sea.derived.omega_lo_rad_s;
  const whi = sea.derived.omega_hi_rad_s;
  const tRep = (2 * Math.PI * ncomp) / (whi - wlo);
  if (duration_s > tRep) {
    warnings.push({
      code: 'sea.record_length',
      message: `${ncomp} components over ${wlo.toFixed(2)}-${whi.toFixed(2)} rad/s have a mean spacing whose equal-spacing repeat period is ${tRep.toFixed(0)} s < run duration ${duration_s} s. The frequencies are jittered so the record does not repeat exactly, but its statistics resolve less than the run; consider more components.`,
    });
  }
  return { sea, issues, warnings, loads };
}

function depthLimited(hs: number, depth_m: number, path: string): ValidationIssue | null {
  return depth_m !== Infinity && hs > 0.78 * depth_m
    ? { path, message: `Hs = ${hs.toFixed(2)} m exceeds 0.78 x depth (${(0.78 * depth_m).toFixed(2)} m): depth-limited breaking.` }
    : null;
}

/** sea.type = "measured": the FFT decomposition of the record's eta (waves/measured.ts). */
function buildMeasured(
  o: Record<string, unknown>, dir: number | null, ramp: number | null, depth_m: number, duration_s: number, g: number,
  elevation: ElevationInput | null, issues: ValidationIssue[], warnings: ModelWarning[], loads: SeaLoadSettings,
): BuildSeaResult {
  const m = sub(o, 'measured');
  const lo = num(m, 'band_min_hz', 'sea.measured.band_min_hz', issues);
  const hi = num(m, 'band_max_hz', 'sea.measured.band_max_hz', issues);
  const cap = num(m, 'max_components', 'sea.measured.max_components', issues);
  if (issues.length > 0 || dir === null || ramp === null || cap === null) return { sea: null, issues, warnings, loads };
  if (lo !== null && hi !== null && !(hi > lo)) {
    issues.push({ path: 'sea.measured.band_max_hz', message: `sea.measured.band_max_hz = ${hi} Hz must be above sea.measured.band_min_hz = ${lo} Hz` });
    return { sea: null, issues, warnings, loads };
  }
  if (!elevation) {
    issues.push({ path: 'sea.type', message: 'sea.type = "measured" needs a measured record with an eta channel (the scenario\'s measured section: measured.map with {"channel": "eta", ...}; docs/twin.md)' });
    return { sea: null, issues, warnings, loads };
  }
  const d = decomposeElevationCached(elevation.t, elevation.eta, { bandMinHz: lo, bandMaxHz: hi, maxComponents: cap, start: elevation.start });
  if (!d.ok) { issues.push({ path: 'sea.type', message: `sea.type = "measured" (${elevation.source}): ${d.message}` }); return { sea: null, issues, warnings, loads }; }
  const dec = d.value;
  const sea = measuredSea({ decomposition: dec, direction_deg: dir, ramp_s: ramp, depth_m, g });
  const breaking = depthLimited(sea.characteristics.height_m, depth_m, 'sea.type');
  if (breaking) { issues.push(breaking); return { sea: null, issues, warnings, loads }; }
  if (dec.reproductionRmsFraction > 0.01) {
    warnings.push({ code: 'sea.measured_band', message: `The measured sea's ${sea.n} components (${dec.bandMinHz.toPrecision(3)}-${dec.bandMaxHz.toPrecision(3)} Hz${dec.binsInBand > sea.n ? `, the ${sea.n} most energetic of ${dec.binsInBand} in the band` : ''}) reproduce the record to ${(100 * dec.reproductionRmsFraction).toFixed(2)} % rms, more than 1 %: widen the band or raise sea.measured.max_components.` });
  }
  if (duration_s > dec.period + 1e-9) {
    warnings.push({ code: 'sea.measured_repeat', message: `The run (${duration_s} s) is longer than the elevation record (${dec.period.toPrecision(4)} s): the measured sea repeats it periodically beyond its end.` });
  }
  if (sea.characteristics.steepness > 1 / 15) warnings.push(steepnessWarning('irregular', sea.characteristics.steepness));
  return { sea, issues, warnings, loads };
}

/** sea.type = "spectrum": the table sea.spectrum.table (S(f) or S(omega)), equal-energy bins, seeded phases. */
function buildSpectrum(
  o: Record<string, unknown>, dir: number | null, ramp: number | null, depth_m: number, g: number,
  issues: ValidationIssue[], warnings: ModelWarning[], loads: SeaLoadSettings,
): BuildSeaResult {
  const sp = sub(o, 'spectrum');
  const variable = enumVal(sp, 'variable', 'sea.spectrum.variable', issues);
  const ir = sub(o, 'irregular');
  const ncomp = num(ir, 'components', 'sea.irregular.components', issues);
  const seed = num(ir, 'seed', 'sea.irregular.seed', issues);
  const spread = num(ir, 'spreading_n', 'sea.irregular.spreading_n', issues);
  const table = sp.table;
  const at = 'sea.spectrum.table';
  const x: number[] = [], S: number[] = [];
  if (!Array.isArray(table) || table.length < 2) {
    issues.push({ path: table === undefined ? 'sea.type' : at, message: `sea.type = "spectrum" needs ${at}: a list of at least 2 [x, S] pairs (x = f in Hz or omega in rad/s as sea.spectrum.variable says, increasing; S >= 0), got ${table === undefined ? 'none' : Array.isArray(table) ? `${table.length} rows` : typeof table}` });
  } else {
    for (let i = 0; i < table.length; i++) {
      const row: unknown = table[i];
      if (!Array.isArray(row) || row.length !== 2 || !row.every((v) => typeof v === 'number' && Number.isFinite(v))) {
        issues.push({ path: `${at}[${i}]`, message: `${at}[${i}] must be [x, S], two finite numbers` });
        break;
      }
      const [xi, si] = row as number[];
      if (!(xi > 0) || xi > 100) { issues.push({ path: `${at}[${i}]`, message: `${at}[${i}]: x = ${xi} must be in (0, 100] (Hz or rad/s)` }); break; }
      if (!(si >= 0) || si > 1e4) { issues.push({ path: `${at}[${i}]`, message: `${at}[${i}]: S = ${si} must be in [0, 10000] (m^2/Hz or m^2 s/rad)` }); break; }
      if (x.length > 0 && !(xi > x[x.length - 1])) { issues.push({ path: `${at}[${i}]`, message: `${at}[${i}]: x = ${xi} does not increase (the row before: ${x[x.length - 1]})` }); break; }
      x.push(xi); S.push(si);
    }
  }
  if (issues.length > 0 || dir === null || ramp === null || ncomp === null || seed === null || spread === null || variable === null) return { sea: null, issues, warnings, loads };
  let m0 = 0;
  for (let i = 1; i < x.length; i++) m0 += 0.5 * (S[i - 1] + S[i]) * (x[i] - x[i - 1]);
  if (!(m0 > 0)) { issues.push({ path: at, message: `${at} holds no energy (its integral is 0)` }); return { sea: null, issues, warnings, loads }; }
  const sea = spectrumTableSea({ x, s: S, variable: variable as 'frequency_hz' | 'omega_rad_s', components: ncomp, seed, direction_deg: dir, spreading_n: spread, ramp_s: ramp, depth_m, g });
  const breaking = depthLimited(sea.characteristics.height_m, depth_m, at);
  if (breaking) { issues.push(breaking); return { sea: null, issues, warnings, loads }; }
  if (sea.characteristics.steepness > 1 / 15) warnings.push(steepnessWarning('irregular', sea.characteristics.steepness));
  return { sea, issues, warnings, loads };
}
