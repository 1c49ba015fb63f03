/**
 * The one message protocol between the page and the physics worker. Both sides import these
 * types and switch over `type` exhaustively (assertNever), so a new message cannot be forgotten.
 *
 * Runs are numbered by `epoch`, chosen by the page: every 'load' starts a new epoch (stop, reset,
 * preset, upload all are a 'load'), and every message about a run carries its epoch, so rows
 * still in flight from an older run are recognised and dropped.
 *
 * Rows are Float64Array batches (transferred, not copied): `count` rows of `columns` numbers,
 * row-major, in the order of RunInfo.channels (the CSV columns). They are the simulation's own
 * output rows, sampled from the dense output on the fixed grid k * output_interval_s.
 */
import type { ModelWarning, SimulationEvent } from '../physics/forceModel.ts';
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';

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

/** One mooring line definition (SI), as given to MooringSystem. */
export interface LineData {
  readonly name: string;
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
}

/** Page -> worker. */
export type ToWorker =
  /** Validate and build the scenario, go to its initial state, paused. Replies 'loaded' or 'invalid'. */
  | { readonly type: 'load'; readonly epoch: number; readonly scenario: unknown }
  /** Start (or continue) playing; `from` is the page's playhead (s), the worker stays a little ahead of it. */
  | { readonly type: 'play'; readonly epoch: number; readonly from: number; readonly speed: number }
  | { readonly type: 'pause'; readonly epoch: number }
  /** Playback speed factor (simulated seconds per wall-clock second). */
  | { readonly type: 'speed'; readonly epoch: number; readonly from: number; readonly speed: number }
  /** Apply the 'live' fields of this (complete) scenario to the running simulation. */
  | { readonly type: 'live'; readonly epoch: number; readonly scenario: unknown }
  /**
   * Run the scenario from its start to `duration` exactly as the CLI does (runToCsv) and send the
   * CSV text. Does not touch the interactive run.
   */
  | { readonly type: 'export'; readonly id: number; readonly scenario: unknown; readonly duration: number; readonly command: string };

/** Worker -> page. */
export type FromWorker =
  | { readonly type: 'loaded'; readonly epoch: number; readonly info: RunInfo }
  | { readonly type: 'invalid'; readonly epoch: number; readonly issues: readonly ValidationIssue[] }
  | {
    readonly type: 'rows'; readonly epoch: number; readonly data: Float64Array; readonly columns: number;
    readonly count: number;
    /** Simulated time reached by the integrator. */
    readonly simTime: number;
    /** True when the worker could not keep up with the requested speed in this tick. */
    readonly lagging: boolean;
  }
  /** New events and warnings of the run since the last report. */
  | { readonly type: 'events'; readonly epoch: number; readonly events: readonly SimulationEvent[]; readonly warnings: readonly ModelWarning[] }
  /** The integration failed: the run is paused at `t` for good; the rows before it were sent. */
  | { readonly type: 'failed'; readonly epoch: number; readonly t: number; readonly message: string }
  /** Result of a 'live' request: the paths applied now and those that need a reset. */
  | { readonly type: 'live-applied'; readonly epoch: number; readonly applied: readonly string[]; readonly needsReset: readonly string[] }
  | { readonly type: 'live-rejected'; readonly epoch: number; readonly issues: readonly ValidationIssue[] }
  | { readonly type: 'csv'; readonly id: number; readonly text: string; readonly failure: string | null }
  /** An unexpected exception inside the worker (a bug): the page pauses and offers a restart. */
  | { readonly type: 'error'; readonly epoch: number; readonly message: string };

/** Compile-time exhaustiveness check for a switch over a discriminated union. */
export function assertNever(x: never): never {
  throw new Error(`unhandled message ${JSON.stringify(x)}`);
}
