/**
 * CLI subcommands beyond a plain run: the single-line catenary solver and the static equilibrium.
 * Each returns an exit code (0 ok, 2 invalid input) and prints JSON on stdout.
 */
import { solveLineFromArgs } from '../physics/mooring/lineCommand.ts';
import { MooringSystem } from '../physics/mooring/system.ts';
import { solveStaticEquilibrium } from '../physics/analysis/statics.ts';
import { prepareScenario } from '../physics/run.ts';
import type { CliIo } from './main.ts';
import { ANALYSIS_SUBCOMMANDS } from './analysisCommands.ts';
import { hydroInfoCommand } from './hydroCommands.ts';

export type Subcommand = (args: readonly string[], io: CliIo) => number;

/** Parses `--name value` pairs; names must be in `allowed`. Throws UsageErrorLike on problems. */
export function parseOptions(args: readonly string[], allowed: readonly string[]): Map<string, string> {
  const out = new Map<string, string>();
  for (let i = 0; i < args.length; i++) {
    const a = args[i];
    if (!a.startsWith('--') || !allowed.includes(a.slice(2))) throw new OptionError(`unknown argument '${a}' (allowed: ${allowed.map((n) => '--' + n).join(' ')})`);
    if (i + 1 >= args.length) throw new OptionError(`${a} needs a value`);
    out.set(a.slice(2), args[++i]);
  }
  return out;
}

export class OptionError extends Error {}

/** A finite number option; throws naming the option. */
export function numberOption(opts: Map<string, string>, name: string, fallback?: number): number {
  const text = opts.get(name);
  if (text === undefined) {
    if (fallback !== undefined) return fallback;
    throw new OptionError(`--${name} is required`);
  }
  const v = Number(text);
  if (text.trim() === '' || !Number.isFinite(v)) throw new OptionError(`--${name} must be a finite number, got '${text}'`);
  return v;
}

const line: Subcommand = (args, io) => {
  const opts = parseOptions(args, ['xf', 'zf', 'length', 'w', 'ea', 'cb']);
  const result = solveLineFromArgs({
    xf: numberOption(opts, 'xf'), zf: numberOption(opts, 'zf'), length: numberOption(opts, 'length'),
    w: numberOption(opts, 'w'), ea: numberOption(opts, 'ea'), cb: numberOption(opts, 'cb', 0),
  });
  if (result.issues.length > 0) {
    io.stderr(`invalid line:\n${result.issues.map((i) => `  ${i.path}: ${i.message}`).join('\n')}\n`);
    return 2;
  }
  const strain = result.fairlead.tension_N / result.inputs.ea_N;
  if (strain > 0.02) {
    io.stderr(`warning: the line is stretched ${(strain * 100).toFixed(1)} % (tension ${result.fairlead.tension_kN.toFixed(0)} kN): no chain or wire rope survives more than about 2 %; it would part long before reaching this span\n`);
  }
  io.stdout(JSON.stringify(result, null, 2) + '\n');
  return result.converged ? 0 : 3;
};

const statics: Subcommand = (args, io) => {
  // Lazy import keeps main.ts free of a cycle (loadScenario lives there).
  return staticsImpl(args, io);
};

let staticsImpl: Subcommand = () => 2;
/** main.ts installs the implementation that can read scenario files and presets. */
export function installStatics(loader: (file: string | null, preset: string | null, sets: readonly string[]) => Record<string, unknown>): void {
  staticsImpl = (args, io) => {
    let file: string | null = null, preset: string | null = null;
    const sets: string[] = [];
    for (let i = 0; i < args.length; i++) {
      const a = args[i];
      if (a === '--preset' || a === '--set') {
        if (i + 1 >= args.length) throw new OptionError(`${a} needs a value`);
        if (a === '--preset') preset = args[++i]; else sets.push(args[++i]);
      } else if (a.startsWith('--')) throw new OptionError(`unknown option ${a}`);
      else file = a;
    }
    const prepared = prepareScenario(loader(file, preset, sets));
    if (!prepared.ok) {
      io.stderr(`invalid scenario:\n${prepared.issues.map((i) => `  ${i.path}: ${i.message}`).join('\n')}\n`);
      return 2;
    }
    const model = prepared.value.built.simulation.model;
    const eq = solveStaticEquilibrium(model);
    const deg = 180 / Math.PI;
    const mooring = model.forceModels.find((m): m is MooringSystem => m instanceof MooringSystem);
    const lines = [];
    if (mooring) {
      mooring.update(Float64Array.from([0, 0, 0, 0, 0, 0, ...eq.eta]));
      for (let k = 0; k < mooring.lineCount; k++) {
        const r = mooring.lineResult(k);
        lines.push({
          line: mooring.lineName(k), tension_kN: r.tension / 1000, fairlead_H_kN: r.hf / 1000, fairlead_V_kN: r.vf / 1000,
          anchor_uplift: r.anchorUplift, seabed_length_m: r.seabedLength, regime: r.regime,
        });
      }
    }
    io.stdout(JSON.stringify({
      converged: eq.ok, message: eq.message, iterations: eq.iterations,
      pose: { x_m: eq.eta[0], y_m: eq.eta[1], z_m: eq.eta[2], roll_deg: eq.eta[3] * deg, pitch_deg: eq.eta[4] * deg, yaw_deg: eq.eta[5] * deg },
      residual: { force_N: eq.residualForce, moment_N_m: eq.residualMoment },
      lines,
    }, null, 2) + '\n');
    return eq.ok ? 0 : 3;
  };
}

export const SUBCOMMANDS: Record<string, Subcommand> = {
  line,
  static: statics,
  ...ANALYSIS_SUBCOMMANDS,
  'hydro-info': hydroInfoCommand,
};

export function runSubcommand(name: string, args: readonly string[], io: CliIo): number {
  try {
    return SUBCOMMANDS[name](args, io);
  } catch (e) {
    if (e instanceof OptionError) {
      io.stderr(`${name}: ${e.message}\n`);
      return 2;
    }
    throw e;
  }
}
