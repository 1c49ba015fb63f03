/**
 * CLI subcommands beyond a plain run: the single-line catenary solver and the static equilibrium,
 * plus the analysis commands. Each returns an exit code (0 ok, 2 invalid input) and prints JSON
 * or CSV. Their options are the tables of options.ts.
 */
import { solveLineFromArgs } from '../physics/mooring/lineCommand.ts';
import { MooringSystem } from '../physics/mooring/system.ts';
import { solveStaticEquilibrium } from '../physics/analysis/statics.ts';
import { prepareScenario } from '../physics/system/run.ts';
import { runWithTurns, type CliIo } from './io.ts';
import { jsonText } from '../physics/output/text.ts';
import { exitForError, invalidText, setPhase, type FailureContext } from './failure.ts';
import { ANALYSIS_SUBCOMMANDS, STEPPED_SUBCOMMANDS, type Interrupt } from './analysisCommands.ts';
import { hydroInfoCommand } from './hydroCommands.ts';
import { TWIN_STEPPED, TWIN_SUBCOMMANDS } from './twinCommands.ts';
import { HYDRO_SOLVE_STEPPED, hydroSolveCommand } from './hydroSolve.ts';
import { COMMANDS, parseCommand } from './options.ts';
import { scenarioOf } from './scenario.ts';

export { OptionError } from './options.ts';

export type Subcommand = (args: readonly string[], io: CliIo) => number;

function invalid(io: CliIo, issues: readonly { path: string; message: string }[], what = 'scenario'): number {
  io.stderr(invalidText(issues, what));
  return 2;
}

const line: Subcommand = (args, io) => {
  const { values } = parseCommand(COMMANDS.line, args);
  const n = (k: string) => values.get(k) as number;
  const result = solveLineFromArgs({ xf: n('xf'), zf: n('zf'), length: n('length'), w: n('w'), ea: n('ea'), cb: (values.get('cb') as number | undefined) ?? 0 });
  if (result.issues.length > 0) return invalid(io, result.issues, 'line');
  const strain = result.fairlead.tension_N / result.inputs.ea_N;
  if (strain > 0.02) {
    io.stderr(`warning: the line is stretched ${(strain * 100).toFixed(1)} % (tension ${result.fairlead.tension_kN.toFixed(0)} kN): no chain or wire rope survives more than about 2 %; it would part long before reaching this span\n`);
  }
  io.stdout(jsonText(result, 2) + '\n');
  return result.converged ? 0 : 3;
};

const statics: Subcommand = (args, io) => {
  setPhase('reading the scenario');
  const scenario = scenarioOf(parseCommand(COMMANDS.static, args), io);
  setPhase('preparing the scenario');
  const prepared = prepareScenario(scenario);
  if (!prepared.ok) return invalid(io, prepared.issues);
  const model = prepared.value.built.simulation.model;
  for (const w of prepared.value.built.simulation.warnings) io.stderr(`warning ${w.code}: ${w.message}\n`);
  setPhase('solving the static equilibrium');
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
  io.stdout(jsonText({
    converged: eq.ok, message: eq.message, iterations: eq.iterations,
    pose: { x_m: eq.eta[0], y_m: eq.eta[1], z_m: eq.eta[2], roll_deg: eq.eta[3] * deg, pitch_deg: eq.eta[4] * deg, yaw_deg: eq.eta[5] * deg },
    residual: { force_N: eq.residualForce, moment_N_m: eq.residualMoment },
    lines,
  }, 2) + '\n');
  return eq.ok ? 0 : 3;
};

export const SUBCOMMANDS: Record<string, Subcommand> = {
  line,
  static: statics,
  ...ANALYSIS_SUBCOMMANDS,
  'hydro-info': hydroInfoCommand,
  ...TWIN_SUBCOMMANDS,
  'hydro-solve': hydroSolveCommand,
};

/** Runs a subcommand; whatever it throws is left to the top-level handler (failure.ts). */
export function runSubcommand(name: string, args: readonly string[], io: CliIo): number {
  return SUBCOMMANDS[name](args, io);
}

export function isSteppedSubcommand(name: string | undefined): boolean {
  return name !== undefined && (Object.hasOwn(STEPPED_SUBCOMMANDS, name) || Object.hasOwn(TWIN_STEPPED, name) || Object.hasOwn(HYDRO_SOLVE_STEPPED, name));
}

/**
 * A stepped analysis command, giving the event loop a turn every 20 ms so that SIGINT (130) and
 * SIGTERM (143) stop it at its next step with a `# interrupted ...` trailer.
 */
export async function runSubcommandAsync(name: string, args: readonly string[], io: CliIo, signals: NodeJS.EventEmitter, sigint: number, sigterm: number, ctx: FailureContext): Promise<number> {
  const interrupt: Interrupt = { code: null };
  const onInt = () => { interrupt.code ??= sigint; };
  const onTerm = () => { interrupt.code ??= sigterm; };
  signals.on('SIGINT', onInt);
  signals.on('SIGTERM', onTerm);
  try {
    return await runWithTurns((STEPPED_SUBCOMMANDS[name] ?? TWIN_STEPPED[name] ?? HYDRO_SOLVE_STEPPED[name])(args, io, interrupt));
  } catch (e) {
    return exitForError(e, ctx, io);
  } finally {
    signals.off('SIGINT', onInt);
    signals.off('SIGTERM', onTerm);
  }
}
