/**
 * The `simulate -- line` command: solve one catenary line from command-line numbers and return a
 * JSON-able summary (kN where a person reads it, plus the SI values).
 */

import type { ValidationIssue } from '../scenario/paramSpec.ts';
import { createCatenaryResult, fillCatenaryProfile, solveCatenary, validateCatenaryInputs, type CatenaryRegime } from './catenary.ts';

export interface LineCommandOptions {
  /** Horizontal fairlead-anchor span (m). */
  readonly xf: number;
  /** Height of the fairlead above the anchor (m). */
  readonly zf: number;
  /** Unstretched length (m). */
  readonly length: number;
  /** Submerged weight (N/m). */
  readonly w: number;
  /** Axial stiffness (N). */
  readonly ea: number;
  /** Seabed friction coefficient (default 0). */
  readonly cb?: number;
}

export interface LineCommandResult {
  readonly inputs: { xf_m: number; zf_m: number; length_m: number; w_N_m: number; ea_N: number; cb: number };
  readonly issues: ValidationIssue[];
  readonly converged: boolean;
  readonly reason: string;
  readonly regime: CatenaryRegime;
  readonly iterations: number;
  readonly fairlead: { H_N: number; V_N: number; tension_N: number; tension_kN: number };
  readonly anchor: { H_N: number; V_N: number; tension_N: number; uplift: boolean };
  readonly seabed_length_m: number;
  /** Fairlead stiffness (N/m): d(HF, VF)/d(XF, ZF). */
  readonly stiffness_N_m: { dH_dx: number; dH_dz: number; dV_dx: number; dV_dz: number };
  /** Profile from anchor to fairlead, anchor frame, z up (m). */
  readonly profile: { x_m: number[]; z_m: number[] };
}

const PROFILE_POINTS = 41;

export function solveLineFromArgs(opts: LineCommandOptions): LineCommandResult {
  const cb = opts.cb ?? 0;
  const issues = validateCatenaryInputs(opts.xf, opts.zf, opts.length, opts.w, opts.ea, cb);
  const r = createCatenaryResult();
  if (issues.length === 0) solveCatenary(r, opts.xf, opts.zf, opts.length, opts.w, opts.ea, cb, false);
  else r.reason = 'invalid input';
  const buf = new Float64Array(2 * PROFILE_POINTS);
  const n = r.hasSolution ? fillCatenaryProfile(r, buf, PROFILE_POINTS) : 0;
  const x_m: number[] = [], z_m: number[] = [];
  for (let i = 0; i < n; i++) { x_m.push(buf[2 * i]); z_m.push(buf[2 * i + 1]); }
  const k = r.stiffness;
  const finite = (v: number): number => (Number.isFinite(v) ? v : 0);
  return {
    inputs: { xf_m: opts.xf, zf_m: opts.zf, length_m: opts.length, w_N_m: opts.w, ea_N: opts.ea, cb },
    issues,
    converged: r.converged,
    reason: r.reason,
    regime: r.regime,
    iterations: r.iterations,
    fairlead: { H_N: r.hf, V_N: r.vf, tension_N: r.tension, tension_kN: r.tension / 1000 },
    anchor: { H_N: r.ha, V_N: r.va, tension_N: r.anchorTension, uplift: r.anchorUplift },
    seabed_length_m: r.seabedLength,
    stiffness_N_m: { dH_dx: finite(k[0]), dH_dz: finite(k[1]), dV_dx: finite(k[2]), dV_dz: finite(k[3]) },
    profile: { x_m, z_m },
  };
}
