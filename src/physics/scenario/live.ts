/**
 * Applies a scenario's timed changes (events.ts) to its running Simulation, the same way in the
 * CLI and in the browser's worker (which adds the user's live edits here as they come).
 *
 * At a change time t, with the state x(t) from the dense output:
 * - initial.* sets that coordinate of the pose (from the equilibrium, when the run started from
 *   it) or that velocity now; the others are kept. Nothing is rebuilt.
 * - any other field rebuilds the vessel model from the changed scenario (particulars, matrices,
 *   sea, mooring) and swaps it in, keeping the vessel where it is: a draft change moves the body
 *   origin (on the calm waterline) by the draft difference, so the keel stays put and the vessel
 *   finds its new equilibrium through the physics. The running wave model is cross-faded into the
 *   new one (waves/blend.ts) when the sea, the environment or the vessel changed; the new mooring
 *   system takes over the warm starts and parted lines of the old.
 * - with the BEM model, the radiation memory's states are carried into the new fit (a draft change
 *   with the built-in database: the same pairs and orders at every draft) so that the memory force
 *   is continuous (hydro/radiationFit.ts carryRadiationStates).
 * - mooring.reconnect_lines: true reconnects the parted lines.
 */
import { ETA, NU, type ForceModel } from '../body/forceModel.ts';
import { MooringSystem } from '../mooring/system.ts';
import type { ScheduledChanges, Simulation } from '../system/simulation.ts';
import { changeSea, isWaveLayerModel, MAX_SEA_LAYERS } from '../waves/blend.ts';
import { MAX_EVENTS } from './limits.ts';
import { sincos } from '../math/detmath.ts';
import { buildSimulation, effectiveHydroModel, needsSystem, type SectionBuilder } from './build.ts';
import type { HydroModelKind } from '../hydro/spec.ts';
import { checkEventSet, type ScenarioEvent } from './events.ts';
import type { ParamSpec, ValidationIssue } from './paramSpec.ts';
import type { ScenarioValues, ValidScenario } from './validate.ts';
import type { HydroDatabase } from '../hydro/database.ts';
import { carryRadiationStates } from '../hydro/radiationFit.ts';
import { RADIATION } from '../body/vesselModel.ts';

const DEG = Math.PI / 180;

/** initial.* path -> [state index, factor to SI, is a pose coordinate]. */
const INITIAL: Readonly<Record<string, readonly [number, number, boolean]>> = {
  'initial.x_m': [ETA, 1, true], 'initial.y_m': [ETA + 1, 1, true], 'initial.z_m': [ETA + 2, 1, true],
  'initial.roll_deg': [ETA + 3, DEG, true], 'initial.pitch_deg': [ETA + 4, DEG, true], 'initial.yaw_deg': [ETA + 5, DEG, true],
  'initial.u_m_s': [NU, 1, false], 'initial.v_m_s': [NU + 1, 1, false], 'initial.w_m_s': [NU + 2, 1, false],
  'initial.p_deg_s': [NU + 3, DEG, false], 'initial.q_deg_s': [NU + 4, DEG, false], 'initial.r_deg_s': [NU + 5, DEG, false],
};

/** Fields whose change redraws the sea (so the running wave model is faded into the new one). */
const SEA_AFFECTING = /^(sea|environment|vessel)\./;

export class LiveSchedule implements ScheduledChanges {
  private readonly pending: ScenarioEvent[] = [];
  private values: Record<string, number | string | boolean | null>;
  /** Every change applied so far, in order (what a replay needs, besides the scenario). */
  readonly applied: ScenarioEvent[] = [];
  /** Called after each applied change (the worker tells the page what changed). */
  onApplied: ((event: ScenarioEvent, rebuilt: boolean) => void) | null = null;

  constructor(
    private readonly scenario: ValidScenario,
    private readonly builders: readonly SectionBuilder[],
    private readonly lookup: (path: string) => ParamSpec | undefined,
    /** Static equilibrium pose the run started from (initial.* are offsets from it), or null. */
    private readonly equilibrium: Float64Array | null,
    events: readonly ScenarioEvent[] = [],
    /** The run's imported hydrodynamic database, kept through rebuilds (null: none). */
    private readonly hydro: HydroDatabase | null = null,
  ) {
    this.values = { ...scenario.values };
    this.hydroModel = effectiveHydroModel(scenario.values, hydro);
    for (const e of events) this.pending.push({ t_s: e.t_s, set: { ...e.set } });
    this.updateNext();
  }

  readonly nextTime = Float64Array.of(Infinity);
  /** The run's hydrodynamic model: a change may not switch it (the number of states would change). */
  private readonly hydroModel: HydroModelKind;

  private updateNext(): void { this.nextTime[0] = this.pending.length > 0 ? this.pending[0].t_s : Infinity; }

  /** The scenario values after every change applied so far. */
  get currentValues(): ScenarioValues { return this.values; }

  /** Changes not yet applied. */
  get queued(): readonly ScenarioEvent[] { return this.pending; }

  /**
   * Adds a change at time t (the caller takes it from Simulation.earliestChangeTime, so that a
   * replay from the start gives the same rows). Refused, with the reasons, when a path is not
   * live or a value is invalid.
   */
  add(t: number, set: Readonly<Record<string, unknown>>): ValidationIssue[] {
    // The scenario a run exports holds its events and these changes: within the one limit, so
    // that its CSV replays.
    const held = this.applied.length + this.pending.length;
    if (held >= MAX_EVENTS) {
      return [{ path: Object.keys(set)[0] ?? 'events', message: `this run already holds ${held} timed changes, the limit of ${MAX_EVENTS} (MAX_EVENTS) that a replayable scenario may hold: Reset to start a new record of changes` }];
    }
    const r = checkEventSet(held, t, set, this.lookup);
    if (r.issues.length > 0) return r.issues;
    const rebuilds = Object.keys(r.values).filter((p) => !Object.hasOwn(INITIAL, p));
    if (rebuilds.length > 0 && needsSystem(this.scenario)) {
      // A system of bodies is not rebuilt while it runs (its state layout and connections would
      // have to be carried over): the change applies on the next reset.
      return rebuilds.map((path) => ({ path, message: `${path}: a run with several bodies, connections, dynamic lines or prescribed motion takes this change on the next reset (only initial.* apply live)` }));
    }
    if (rebuilds.length > 0) {
      // Refuse now (the run untouched) what the rebuild at t would fail on.
      let after: Record<string, number | string | boolean | null> = { ...this.values };
      for (const e of this.pending) after = { ...after, ...(e.set as Record<string, number | string | boolean | null>) };
      after = { ...after, ...r.values };
      const built = buildSimulation({ values: after, freeform: this.scenario.freeform }, this.builders, { equilibrium: false, hydro: this.hydro, requireHydroModel: this.hydroModel });
      if (!built.ok) {
        // Name the change that the model check refuses (the draft follows from the loading fields).
        const text = Object.entries(r.values).map(([p, v]) => `${p} = ${JSON.stringify(v)}`).join(', ');
        // Shown at the edited field (the page's panel), not at hydrodynamics.model.
        const field = Object.keys(r.values)[0];
        return built.issues.map((i) => (i.path === 'hydrodynamics.model' ? { path: field, message: `${text}: ${i.message}` } : i));
      }
    }
    let i = this.pending.length;
    while (i > 0 && this.pending[i - 1].t_s > t) i--;
    this.pending.splice(i, 0, { t_s: t, set: { ...set } });
    this.updateNext();
    return [];
  }

  applyDue(t: number, x: Float64Array, sim: Simulation): string | null {
    const merged: Record<string, unknown> = {};
    while (this.pending.length > 0 && this.pending[0].t_s <= t) {
      const e = this.pending.shift() as ScenarioEvent;
      Object.assign(merged, e.set);
      this.applied.push(e);
    }
    this.updateNext();
    const next: Record<string, number | string | boolean | null> = { ...this.values };
    let rebuild = false, seaChanged = false, reconnect = false;
    for (const [path, value] of Object.entries(merged)) {
      if (path === 'mooring.reconnect_lines') { reconnect = true; continue; }
      next[path] = value as number | string | boolean | null;
      if (Object.hasOwn(INITIAL, path)) continue;
      rebuild = true;
      if (SEA_AFFECTING.test(path)) seaChanged = true;
    }
    if (rebuild) {
      const error = this.rebuild(t, x, sim, next, seaChanged);
      if (error !== null) return `the change at t = ${t} s could not be applied: ${error}`;
    }
    for (const [path, value] of Object.entries(merged)) {
      const target = INITIAL[path];
      if (!target) continue;
      const [index, factor, isPose] = target;
      x[index] = (value as number) * factor + (isPose && this.equilibrium ? this.equilibrium[index - ETA] : 0);
    }
    if (reconnect) {
      for (const m of sim.model.forceModels) if (m instanceof MooringSystem) m.reconnect();
    }
    this.values = next;
    const text = Object.entries(merged).map(([p, v]) => `${p} = ${JSON.stringify(v)}`).join(', ');
    sim.events.push({ t, code: 'live.change', message: `set ${text}` });
    this.onApplied?.({ t_s: t, set: merged }, rebuild);
    return null;
  }

  private rebuild(t: number, x: Float64Array, sim: Simulation, next: ScenarioValues, seaChanged: boolean): string | null {
    const old = sim.model;
    const transition = next['sea.transition_s'] as number;
    let folded: number | null = null;
    const adapt = (models: ForceModel[]) => {
      for (let i = 0; i < models.length; i++) {
        const fresh = models[i];
        const running = old.forceModels.find((m) => m.id === fresh.id);
        if (!running) continue;
        if (isWaveLayerModel(fresh) && isWaveLayerModel(running)) {
          // Unchanged sea and vessel: keep the running model (and any blend in progress).
          if (!seaChanged) { models[i] = running; continue; }
          const change = changeSea(running, fresh, t, transition);
          models[i] = change.model;
          if (change.foldedWeight !== null) folded = Math.max(folded ?? 0, change.foldedWeight);
        } else if (fresh instanceof MooringSystem && running instanceof MooringSystem) {
          fresh.adoptStateFrom(running);
        }
      }
    };
    const built = buildSimulation({ values: next, freeform: this.scenario.freeform }, this.builders, { equilibrium: false, adaptForceModels: adapt, hydro: this.hydro, requireHydroModel: this.hydroModel });
    if (!built.ok) return built.issues.map((i) => i.message).join('; ');
    const model = built.value.simulation.model;
    // The body origin sits on the calm waterline at the draft: keep the keel where it is.
    const d = old.particulars.draft - model.particulars.draft;
    if (d !== 0) {
      const sc = new Float64Array(6);
      sincos(x[ETA + 3], sc, 0); sincos(x[ETA + 4], sc, 2); sincos(x[ETA + 5], sc, 4);
      const sphi = sc[0], cphi = sc[1], sth = sc[2], cth = sc[3], spsi = sc[4], cpsi = sc[5];
      // Third column of R = Rz Ry Rx times d (the body z axis in NED).
      x[ETA] += (spsi * sphi + cpsi * cphi * sth) * d;
      x[ETA + 1] += (-cpsi * sphi + sth * spsi * cphi) * d;
      x[ETA + 2] += cth * cphi * d;
      // Velocity of the new origin: v + omega x (0, 0, d).
      x[NU] += x[NU + 4] * d;
      x[NU + 1] -= x[NU + 3] * d;
    }
    // The radiation memory of a changed fit (the built-in database at a new draft: same pairs and
    // orders) is carried over so that the memory force stays continuous (carryRadiationStates).
    if (old.radiation && model.radiation && old.radiation !== model.radiation && model.stateSize === old.stateSize) {
      const error = carryRadiationStates(old.radiation, x, RADIATION, model.radiation, x, RADIATION);
      if (error !== null) return `${error}: reset instead`;
    }
    try {
      sim.replaceModel(model);
    } catch (e) {
      return (e as Error).message;
    }
    if (folded !== null) {
      sim.events.push({ t, code: 'sea.folded', message: `${MAX_SEA_LAYERS} seas were alive (unfinished cross-fades): the new sea replaced the newest, which had faded in to ${(100 * folded).toPrecision(2)} %, on its schedule (the wave load steps by that share of the difference)` });
    }
    for (const w of built.value.simulation.warnings) {
      if (!sim.warnings.some((v) => v.code === w.code && v.message.endsWith(w.message))) {
        sim.warnings.push({ code: w.code, message: `from t = ${t} s: ${w.message}` });
      }
    }
    return null;
  }
}
