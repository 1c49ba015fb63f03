/**
 * The one message protocol between the page and the physics worker. Both sides import these
 * types and switch over `type` exhaustively (assertNever), so a new message cannot be forgotten.
 *
 * Runs are numbered by `epoch`, chosen by the page: every 'load' starts a new epoch (stop, reset,
 * preset, upload all are a 'load'), and every message about a run carries its epoch, so rows
 * still in flight from an older run are recognised and dropped.
 *
 * Rows are Float64Array batches (transferred, not copied): `count` rows of `columns` numbers,
 * row-major, in the order of RunInfo.channels (the CSV columns), at the start of `data` (which may
 * be longer: the rest is unused capacity). The page hands each batch back ('recycle', transferred)
 * once it has copied the rows out, and the worker fills it again, so a post allocates nothing. They are the simulation's own
 * output rows, sampled from the dense output on the fixed grid k * output_interval_s.
 */
import type { ModelWarning, SimulationEvent } from '../physics/body/forceModel.ts';
import type { HydroFitCurve, HydroSummary } from '../physics/hydro/summary.ts';
import type { HydroExcitationCurve } from '../physics/hydro/excitationCurves.ts';
import type { HullSolveSettings } from '../physics/bem/solveSettings.ts';
import type { HydroDatabase } from '../physics/hydro/database.ts';

export type { HydroExcitationCurve, HydroFitCurve, HydroSummary, HullSolveSettings };
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';
import type { DofName } from '../physics/analysis/linearModes.ts';
import type { RecordColumn, RecordFormat } from '../physics/twin/record.ts';
import type { MapEntry } from '../physics/twin/channels.ts';
import type { RecordDecay } from '../physics/twin/decay.ts';
import type { CalibrationResult, EvaluationContext, MetricsTable } from '../physics/twin/calibrate.ts';

export const PROTOCOL_VERSION = 1;

/** Hull particulars the renderer needs (SI, from the core). */
export interface ParticularsInfo {
  readonly length: number;
  readonly breadth: number;
  readonly depth: number;
  readonly draft: number;
  readonly mass: number;
  readonly KG: number;
  readonly GM_T: number;
  readonly GM_L: number;
}

/** The Sea's component arrays exactly as the physics uses them (copied bit for bit). */
export interface SeaData {
  readonly kind: 'none' | 'regular' | 'irregular';
  readonly amplitude: Float64Array;
  readonly omega: Float64Array;
  readonly direction: Float64Array;
  readonly phase: Float64Array;
  readonly depth: number;
  readonly g: number;
  readonly rampDuration: number;
  readonly characteristics: {
    readonly omega: number; readonly period_s: number; readonly wavelength_m: number; readonly k: number;
    readonly height_m: number; readonly steepness: number; readonly direction_rad: number;
  };
  readonly derived: Readonly<Record<string, number>>;
}

/** A sea component set drawn with a weight: the product of its fades (physics/waves/blend.ts). */
export interface SeaLayerData {
  readonly sea: SeaData;
  readonly fades: readonly { readonly start: number; readonly duration: number; readonly out: boolean }[];
}

/** The run's hull (vessel.hull) at its floating position: the drawing and the Hull folder's table. */
export interface HullInfo {
  /** 'box', a bundled hull's id, or 'uploaded'. */
  readonly id: string;
  readonly label: string;
  readonly kind: 'box' | 'spec' | 'mesh';
  /**
   * The closed mesh at the floating position as triangles, 9 numbers each, {b} at eta = 0 (x
   * forward, y starboard, z down; m), cut at the calm waterline: the first `wetTriangles` below it.
   */
  readonly triangles: Float32Array;
  readonly wetTriangles: number;
  /** Hydrostatics at the floating position (SI; angles in deg; C about CO). */
  readonly hydrostatics: {
    readonly displacement_t: number; readonly volume_m3: number; readonly draft_m: number; readonly heel_deg: number; readonly trim_deg: number;
    readonly waterplane_m2: number; readonly wetted_m2: number; readonly LCB_m: number; readonly LCF_m: number;
    readonly KB_m: number; readonly KG_m: number; readonly BM_T_m: number; readonly BM_L_m: number; readonly KM_T_m: number;
    readonly GM_T_m: number; readonly GM_L_m: number; readonly C33_N_m: number; readonly C44_N_m_rad: number; readonly C55_N_m_rad: number;
  };
  /** What the mesh checks repaired. */
  readonly notes: readonly string[];
}

/** What a live rebuild changes in the drawing. */
export interface ViewData {
  readonly particulars: ParticularsInfo;
  readonly hull: HullInfo | null;
  readonly waterDepth: number;
  /** Every sea drawn, with its cross-fade weights (empty: calm water). */
  readonly seaLayers: readonly SeaLayerData[];
  readonly mooring: MooringData | null;
}

/** A timed live change as recorded: flat dotted paths set at t_s (the scenario's `events` entries). */
export interface LiveEvent {
  readonly t_s: number;
  readonly set: Readonly<Record<string, unknown>>;
}

/** One mooring line definition (SI), as given to MooringSystem. */
export interface LineData {
  readonly name: string;
  /** The first part of the line's row columns ('bow_starboard': bow_starboard_tension_kN, ..._status); not a MooringLineDef field. */
  readonly channel: string;
  readonly anchorNed: readonly [number, number, number];
  readonly fairleadBody: readonly [number, number, number];
  readonly length: number;
  readonly submergedWeight: number;
  readonly ea: number;
  readonly mbl: number;
  readonly friction: number;
}

export interface MooringData {
  readonly id: string;
  readonly lines: readonly LineData[];
  readonly warningFraction: number;
  readonly allowParting: boolean;
}

/** A body of a system (docs/bodies.md), as the page draws it. */
export interface BodyInfo {
  readonly name: string;
  /** Its columns' prefix ('' for a lone floating body). */
  readonly prefix: string;
  readonly kind: 'floating' | 'fixed';
  /** Box length, breadth, height (m) and its centre in the body's frame. */
  readonly size: readonly [number, number, number];
  readonly centre: readonly [number, number, number];
  readonly draft: number | null;
  /** A fixed body's pose (NED position, rad). */
  readonly fixedPose: readonly number[] | null;
}

/** A connection of a system, as the page draws and inspects it. */
export interface ConnectionInfo {
  readonly name: string;
  /** Its columns' stem ('bow_breast': bow_breast_tension_kN, ...). */
  readonly stem: string;
  readonly kind: 'hawser' | 'fender' | 'dynamic-line' | 'radiation';
  /** Its two ends: a body index (-1 the world) and a point in that body's frame (NED for the world). */
  readonly ends: readonly [{ readonly body: number; readonly point: readonly [number, number, number] }, { readonly body: number; readonly point: readonly [number, number, number] }];
  /** Breaking load (N), or null. */
  readonly breakingLoad: number | null;
  /** A dynamic line's nodes in the 'rows' message's shapes (offset in a row's shape, number of points); -1, 0 otherwise. */
  readonly shapeOffset: number;
  readonly shapePoints: number;
  /** A fender's reach (m). */
  readonly reach: number;
}

/** A system of bodies and connections: what the page draws, plots and inspects. */
export interface SystemInfo {
  readonly bodies: readonly BodyInfo[];
  readonly connections: readonly ConnectionInfo[];
  /** Numbers per row in a 'rows' message's shapes: every dynamic line's nodes (x, y, z NED). */
  readonly shapeStride: number;
}

/** What the page learns about a freshly loaded run. */
export interface RunInfo {
  /** Row columns = CSV header. */
  readonly channels: readonly string[];
  readonly outputInterval: number;
  readonly t0: number;
  readonly particulars: ParticularsInfo;
  readonly derived: Readonly<Record<string, number>>;
  readonly warnings: readonly ModelWarning[];
  /** The complete scenario (defaults filled) that runs. */
  readonly scenario: Record<string, unknown>;
  /** null: no wave model in this build/scenario (flat sea). */
  readonly sea: SeaData | null;
  /** null: no mooring model in this build/scenario. */
  readonly mooring: MooringData | null;
  /** The hull as floated (null: particulars given without a mesh). */
  readonly hull: HullInfo | null;
  /** The system of bodies and connections; null for a lone vessel. */
  readonly system: SystemInfo | null;
}

// ------------------------------------------------------------------------------------------------
// Analyses (free decay, RAO sweep). The page runs them in a worker instance of their own, so the
// playback worker is never blocked. One analysis at a time per worker: a new request replaces the
// old one. Messages carry the page's request `id`; replies to an older id are dropped by the page.

/** DOFs a decay analysis can be asked for from the page. */
export type DecayDof = 'heave' | 'roll' | 'pitch';
/** DOFs the RAO view plots (yaw is in the CSV). */
export const RAO_PLOT_DOFS = ['surge', 'sway', 'heave', 'roll', 'pitch'] as const;
/** The order of the RAO vectors (same as the core's DOF_NAMES). */
export const RAO_DOF_ORDER: readonly DofName[] = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'];

/** Linear theory of the decaying DOF (the damped mode of the 12x12 state matrix). */
export interface DecayTheory {
  readonly dampedPeriod: number;
  readonly undampedPeriod: number;
  readonly zeta: number;
  readonly zetaDecoupled: number;
  /** Undamped natural frequency (rad/s). */
  readonly omegaN: number;
}

export interface DecayAnalysisData {
  readonly dof: DofName;
  readonly column: string;
  /** 'm' or 'deg'. */
  readonly unit: string;
  /** The record (s; unit) and the equilibrium it decays to. */
  readonly t: Float64Array;
  readonly y: Float64Array;
  readonly mean: number;
  readonly measured: { readonly period: number | null; readonly dampingRatio: number | null; readonly upCrossings: number; readonly peaks: readonly number[] };
  readonly theory: DecayTheory | null;
  /** Which linear theory: constant A and B or A, B at the mode's own frequency from the database. */
  readonly theoryBasis: string;
  readonly periodError: number | null;
  readonly dampingError: number | null;
  readonly failure: string | null;
  readonly warnings: readonly string[];
}

/** One frequency of an RAO sweep: amplitude (m/m or deg/m) and phase (deg) per DOF in RAO_DOF_ORDER. */
export interface RaoPoint {
  readonly omega: number;
  readonly period: number;
  readonly wavelength: number;
  readonly tdAmplitude: readonly number[];
  readonly tdPhaseDeg: readonly number[];
  readonly fdAmplitude: readonly number[];
  readonly fdPhaseDeg: readonly number[];
  readonly convergence: number;
  readonly failure: string | null;
  readonly warnings: readonly string[];
  /** The CSV row of this case (raoCsvRow), in the columns of RaoAnalysisData.csvHeader. */
  readonly csvRow: readonly number[];
}

export interface RaoAnalysisData {
  readonly headingDeg: number;
  readonly points: readonly RaoPoint[];
  readonly csvHeader: readonly string[];
}

/**
 * The database a scenario's run uses, beside its state-space radiation fit: the uploaded one, or
 * the built-in barge database at the loading's draft.
 */
export interface HydroFitData {
  /** The database's own name (the upload's file name; the built-in one names its draft). */
  readonly name: string;
  readonly source: 'uploaded' | 'built-in';
  /** Draft of the built-in database (m); null for an uploaded one. */
  readonly draft_m: number | null;
  /** Diagonal pairs fitted (hydroFitCurves), data and model at the database's frequencies. */
  readonly curves: readonly HydroFitCurve[];
  /** What the fit left out of the data and why (RadiationFit notes and warnings), as sentences. */
  readonly leftOut: readonly string[];
  /** Excitation amplitude and phase at head, bow-quartering and beam seas (excitationCurves). */
  readonly excitation: readonly HydroExcitationCurve[];
}

// ------------------------------------------------------------------------------------------------
// The twin (src/worker/twin.ts, src/view/twin.ts): a measured record parsed, compared with a run,
// and calibrated, in an analysis worker of its own.

/** A record file parsed in the worker, with the map guessed from its header. */
export interface TwinRecordData {
  readonly file: string;
  readonly format: RecordFormat;
  readonly delimiter: string;
  readonly columns: readonly RecordColumn[];
  /** One array per column (NaN: a bad cell), transferred. */
  readonly data: readonly Float64Array[];
  readonly rows: number;
  readonly badCells: number;
  readonly badCellsByColumn: readonly number[];
  readonly commentLines: number;
  readonly guessed: readonly MapEntry[];
  readonly notes: readonly string[];
}

/** A compared channel's samples: record time, measured, simulated (before; after a calibration). */
export interface TwinSeriesData {
  readonly channel: string;
  readonly unit: string;
  readonly t: Float64Array;
  readonly measured: Float64Array;
  readonly before: Float64Array;
  readonly after: Float64Array | null;
}

/** A comparison (CMP.json's content) and the scenario that ran, with its window and offset resolved. */
export interface TwinComparisonData {
  readonly kind: 'decay' | 'waves';
  readonly window_s: readonly [number, number];
  readonly run_start_s: number;
  readonly time_offset_s: number;
  readonly offset_source: string;
  readonly align_channel: string | null;
  readonly metrics: MetricsTable;
  readonly cost: number;
  readonly decay: { readonly channel: string; readonly unit: string; readonly measured: RecordDecay; readonly simulated: RecordDecay; readonly b_linear_measured: number | null; readonly b_quadratic_measured: number | null } | null;
  readonly series: readonly TwinSeriesData[];
  readonly failure: string | null;
  readonly warnings: readonly string[];
  readonly initialFromRecord: Readonly<Record<string, number>>;
  /** The run scenario with measured.window_s and time_offset_s written in: what the page applies. */
  readonly scenario: Record<string, unknown>;
}

/** A calibration (FIT.json's content): the core's result without its comparisons, with the drawn series. */
export type TwinCalibrationData = Pick<CalibrationResult, 'parameters' | 'metrics' | 'time_offset_s' | 'converged' | 'message'
  | 'iterations' | 'runs' | 'cost_before' | 'cost_after' | 'window_s' | 'kind' | 'warnings' | 'scenario'> & {
  readonly series: readonly TwinSeriesData[];
  /** Runs each pool worker did (empty: the calibrating worker ran every point). */
  readonly poolRuns: readonly number[];
};

/** One run of a calibration, sent by the calibrating worker to a pool worker on their own port. */
export interface TwinEvaluateMessage {
  readonly type: 'twin-evaluate';
  readonly id: number;
  readonly index: number;
  /** With a worker's first point of calibration `id` (null after: the worker keeps its prepared twin). */
  readonly context: EvaluationContext | null;
  /** With the context: the calibrating worker's database (uploaded or solved in the page; null: the scenario's own). */
  readonly hydro?: HydroDatabase | null;
  readonly x: Float64Array;
}

/** A pool worker's answer on its port: the residual (null: the point did not run); `error`: it could not evaluate at all. */
export interface TwinResidualMessage {
  readonly type: 'twin-residual';
  readonly id: number;
  readonly index: number;
  readonly residual: Float64Array | null;
  readonly error: string | null;
}

/** The end of a MessageChannel the twin's pool messages travel on (a MessagePort in the page). */
export interface TwinPort {
  postMessage(message: TwinEvaluateMessage | TwinResidualMessage, transfer?: Transferable[]): void;
  onmessage: ((ev: { readonly data: unknown }) => void) | null;
  close(): void;
}

export type AnalysisResult =
  | { readonly kind: 'twin-record'; readonly record: TwinRecordData }
  | { readonly kind: 'twin-compare'; readonly comparison: TwinComparisonData }
  | { readonly kind: 'twin-calibrate'; readonly calibration: TwinCalibrationData }
  | { readonly kind: 'decay'; readonly decay: DecayAnalysisData }
  | { readonly kind: 'rao'; readonly rao: RaoAnalysisData }
  | { readonly kind: 'hydro-fit'; readonly hydroFit: HydroFitData };

/** One uploaded hydrodynamic file, its bytes as they are (the worker detects the format). */
export interface HydroUploadFile {
  readonly name: string;
  readonly bytes: ArrayBuffer;
}

/** Page -> worker. */
export type ToWorker =
  /**
   * Read a hydrodynamic database (one Capytaine file, or WAMIT .1/.3/.hst) and use it for every
   * later load, export and analysis; null goes back to the scenario's own model. Replies
   * 'hydro-loaded' or 'hydro-error'; the running simulation is not touched either way.
   */
  | { readonly type: 'hydro'; readonly id: number; readonly files: readonly HydroUploadFile[] | null }
  /**
   * Check a new scenario (link, upload, saved, preset: worker/scenarioCheck.ts) between the run's
   * ticks, the run untouched: 'check-progress', then 'checked'. A 'load' of the checked scenario
   * then takes the model built by the check. A new 'check' cancels the one in progress.
   */
  | { readonly type: 'check'; readonly id: number; readonly scenario: unknown }
  | { readonly type: 'cancel-check'; readonly id: number }
  /** Validate and build the scenario, go to its initial state, paused. Replies 'loaded' or 'invalid'. */
  | { readonly type: 'load'; readonly epoch: number; readonly scenario: unknown }
  /** Start (or continue) playing; `from` is the page's playhead (s), the worker stays a little ahead of it. */
  | { readonly type: 'play'; readonly epoch: number; readonly from: number; readonly speed: number }
  | { readonly type: 'pause'; readonly epoch: number }
  /** Playback speed factor (simulated seconds per wall-clock second). */
  | { readonly type: 'speed'; readonly epoch: number; readonly from: number; readonly speed: number }
  /**
   * Apply the 'live' fields of this (complete) scenario to the running simulation: they become one
   * timed change at the next output-grid time the run reaches (replayable by the CLI).
   */
  | { readonly type: 'live'; readonly epoch: number; readonly scenario: unknown }
  /**
   * Run the scenario from its start to `duration` exactly as the CLI does (runToCsv) and send the
   * CSV text. Does not touch the interactive run.
   */
  | { readonly type: 'export'; readonly id: number; readonly scenario: unknown; readonly duration: number; readonly command: string }
  /**
   * The warnings a build of the scenario gives (those a CLI run lists before any row; the sea's
   * record length depends on simulation.duration_s): 'run-warnings'. Export recorded CSV asks
   * for them for the played length. Does not touch the interactive run.
   */
  | { readonly type: 'run-warnings'; readonly id: number; readonly scenario: unknown }
  /** Free-decay analysis of the scenario (runDecayAnalysis). Replies 'analysis-progress' (fractions), then 'analysis-result' or 'analysis-error'. */
  | { readonly type: 'analyse-decay'; readonly id: number; readonly scenario: unknown; readonly dof?: DecayDof; readonly duration?: number }
  /** RAO sweep, one runRaoCase per frequency; 'analysis-progress' (with the case) after each. */
  | { readonly type: 'analyse-rao'; readonly id: number; readonly scenario: unknown; readonly headingDeg: number; readonly omegas: readonly number[]; readonly amplitude?: number }
  /**
   * A(omega), B(omega) of the database the scenario's run uses (uploaded, else the built-in one at
   * its draft) beside the run's radiation fit: 'analysis-result' {kind: 'hydro-fit'}, or
   * 'analysis-error' when the scenario runs without a fitted database (closed-form, convolution).
   */
  | { readonly type: 'analyse-hydro-fit'; readonly id: number; readonly scenario: unknown }
  /**
   * A 'rows' batch handed back (transferred) after the page has read it: the worker reuses its
   * buffer for a later batch. Any run's batch may come back; a detached or foreign one is ignored.
   */
  | { readonly type: 'recycle'; readonly data: Float64Array }
  /** Stops the analysis `id` before its next case (a decay is one piece: the page terminates its worker). */
  | { readonly type: 'cancel-analysis'; readonly id: number }
  /** Parse a measured record's text (at most MAX_RECORD_FILE_BYTES characters): 'analysis-result' {kind: 'twin-record'} or 'analysis-error'. */
  | { readonly type: 'twin-parse'; readonly id: number; readonly name: string; readonly text: string }
  /** Compare the scenario's measured record with its run: 'analysis-result' {kind: 'twin-compare'}. */
  | { readonly type: 'twin-compare'; readonly id: number; readonly scenario: unknown }
  /**
   * Calibrate fields (PATH[=LO:HI]) to the scenario's record, one run per timer callback: progress after each, then {kind: 'twin-calibrate'}.
   * `pool`: the page offers a pool of up to that many twin workers (src/view/twinPool.ts): when the first point it
   * evaluates (after the start run) took POOL_MIN_RUN_MS or more, the worker asks for it ('twin-pool'), gets their ports ('twin-ports') and sends each batch's
   * points to them side by side ('twin-evaluate' / 'twin-residual' on the ports); else it runs every point itself.
   */
  | { readonly type: 'twin-calibrate'; readonly id: number; readonly scenario: unknown; readonly fits: readonly string[]; readonly maxIterations?: number; readonly pool?: number }
  /** The ports of the pool a 'twin-pool' asked for (transferred), one per pool worker. */
  | { readonly type: 'twin-ports'; readonly id: number; readonly ports: readonly TwinPort[] }
  /** A pool worker: answer the 'twin-evaluate' messages that arrive on this port (transferred) with 'twin-residual' on it. */
  | { readonly type: 'twin-serve'; readonly port: TwinPort }
  /**
   * The uploaded hull (vessel.hull = "uploaded"; STL, GDF or vessels.js JSON, its bytes as they
   * are), registered in this worker for every later load; null clears it. The page sends it to
   * every worker before anything else (workerPreamble.ts). No reply: the page checked it first.
   */
  | { readonly type: 'hull'; readonly file: HydroUploadFile | null }
  /**
   * Solve the scenario's hull at its floating position with Seakeep's BEM solver (worker/bem.ts):
   * 'bem-progress' after each frequency, then 'bem-result' (a Capytaine-layout NetCDF file) or
   * 'bem-error'. One synchronous piece: the page cancels by terminating the worker.
   */
  | { readonly type: 'bem-solve'; readonly id: number; readonly scenario: unknown; readonly settings: HullSolveSettings };

/** Worker -> page. */
export type FromWorker =
  /** The database is in use (summary null: cleared); curves: diagonal A, B beside the fitted model; its excitation. */
  | { readonly type: 'hydro-loaded'; readonly id: number; readonly summary: HydroSummary | null; readonly curves: readonly HydroFitCurve[]; readonly excitation: readonly HydroExcitationCurve[] }
  | { readonly type: 'hydro-error'; readonly id: number; readonly message: string }
  /** A check's timed changes checked so far (of total). */
  | { readonly type: 'check-progress'; readonly id: number; readonly done: number; readonly total: number }
  /** A check's end: the complete scenario (defaults filled), or the refusals (scenario null), or cancelled. */
  | { readonly type: 'checked'; readonly id: number; readonly scenario: Record<string, unknown> | null; readonly issues: readonly ValidationIssue[]; readonly cancelled: boolean }
  | { readonly type: 'loaded'; readonly epoch: number; readonly info: RunInfo }
  | { readonly type: 'invalid'; readonly epoch: number; readonly issues: readonly ValidationIssue[] }
  | {
    readonly type: 'rows'; readonly epoch: number;
    /** count rows of `columns` values from the start (the buffer may be longer: it is the worker's batch, transferred). */
    readonly data: Float64Array; readonly columns: number;
    readonly count: number;
    /** Simulated time reached by the integrator. */
    readonly simTime: number;
    /** True when the worker could not keep up with the requested speed in this tick. */
    readonly lagging: boolean;
    /** With a system's dynamic lines: count x SystemInfo.shapeStride node coordinates, one set per row. */
    readonly shapes?: Float64Array;
  }
  /** New events and warnings of the run since the last report. */
  | { readonly type: 'events'; readonly epoch: number; readonly events: readonly SimulationEvent[]; readonly warnings: readonly ModelWarning[] }
  /** The integration failed: the run is paused at `t` for good; the rows before it were sent. */
  | { readonly type: 'failed'; readonly epoch: number; readonly t: number; readonly message: string }
  /** Result of a 'live' request: the paths scheduled (as `event`, null when none) and those that need a reset. */
  | { readonly type: 'live-applied'; readonly epoch: number; readonly applied: readonly string[]; readonly needsReset: readonly string[]; readonly event: LiveEvent | null }
  /** A live change rebuilt the model at t: the drawing's hull, sea and lines. */
  | { readonly type: 'changed'; readonly epoch: number; readonly t: number; readonly view: ViewData }
  | { readonly type: 'live-rejected'; readonly epoch: number; readonly issues: readonly ValidationIssue[] }
  | { readonly type: 'csv'; readonly id: number; readonly text: string; readonly failure: string | null }
  /** The build warnings asked for ('run-warnings'); `failure` when the scenario does not build. */
  | { readonly type: 'run-warnings'; readonly id: number; readonly warnings: readonly ModelWarning[]; readonly failure: string | null }
  /** Fraction done (0..1); for an RAO sweep also the case just finished. */
  | { readonly type: 'analysis-progress'; readonly id: number; readonly fraction: number; readonly done: number; readonly total: number; readonly rao?: RaoPoint; readonly twin?: { readonly iteration: number; readonly cost: number; readonly runs: number; readonly purpose: string } }
  | { readonly type: 'analysis-result'; readonly id: number; readonly result: AnalysisResult }
  /** A calibration asks for the pool the page offered ('twin-calibrate' with pool): `size` workers; answer 'twin-ports'. */
  | { readonly type: 'twin-pool'; readonly id: number; readonly size: number }
  /** The analysis did not finish: invalid scenario (issues), cancelled, or an exception. */
  | { readonly type: 'analysis-error'; readonly id: number; readonly message: string; readonly cancelled: boolean; readonly issues: readonly ValidationIssue[] }
  /** A BEM solve's progress: frequencies done of total, seconds so far, what it is at. */
  | { readonly type: 'bem-progress'; readonly id: number; readonly done: number; readonly total: number; readonly seconds: number; readonly stage: string }
  /** The solved database: a NetCDF file (transferred) of `panels` hull panels (+ lid), and what the solver warned about. */
  | {
    readonly type: 'bem-result'; readonly id: number; readonly name: string; readonly bytes: ArrayBuffer;
    readonly panels: number; readonly lidPanels: number; readonly frequencies: number; readonly headings: number;
    readonly seconds: number; readonly warnings: readonly string[];
  }
  | { readonly type: 'bem-error'; readonly id: number; readonly message: string }
  /** An unexpected exception inside the worker (a bug): the page pauses and offers a restart. */
  | { readonly type: 'error'; readonly epoch: number; readonly message: string };

/** Compile-time exhaustiveness check for a switch over a discriminated union. */
export function assertNever(x: never): never {
  throw new Error(`unhandled message ${JSON.stringify(x)}`);
}
