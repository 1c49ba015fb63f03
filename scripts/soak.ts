/**
 * Soak: every preset for 6 simulated hours through the CLI's CSV path (runToCsv, the bytes the
 * CLI writes), checking every number of every row. `npm run soak` or
 * `npm run soak -- [DURATION_S] [PRESET ...]`.
 *
 * Per preset it prints the wall time, the rows, whether any value was non-finite, the integration
 * statistics and:
 *  - unforced damped presets (calm water, no mooring, no steady load): the mechanical energy
 *    E = 1/2 nu^T M nu + V(eta) (VesselModel.energy) of every row must stay below E(0) (+ 1 J)
 *    and end no higher than it started;
 *  - forced presets: the largest motions (bounded, printed) and, in the last hour, the range of x
 *    (a moored barge must stay put).
 * Exit code 1 if any preset failed a check.
 */
import { ETA, NU, STATE_SIZE } from '../src/physics/body/forceModel.ts';
import { prepareScenario, runToCsv } from '../src/physics/system/run.ts';
import { PRESETS, presetScenario } from '../src/physics/scenario/presets.ts';

const duration = Number(process.argv[2] ?? 21_600);
const only = process.argv.slice(3);
const presets = only.length > 0 ? PRESETS.filter((p) => only.includes(p.name)) : PRESETS;
if (!(duration > 0) || presets.length === 0) {
  console.error(`usage: npm run soak -- [DURATION_S] [PRESET ...]; presets: ${PRESETS.map((p) => p.name).join(', ')}`);
  process.exit(2);
}

const DEG = Math.PI / 180;
let failures = 0;
console.log(`seakeep soak: ${presets.length} presets x ${duration} s simulated (${(duration / 3600).toFixed(2)} h), Node ${process.version}`);
const total0 = performance.now();
for (const preset of presets) {
  const scenario = presetScenario(preset.name)!;
  const prepared = prepareScenario(scenario);
  if (!prepared.ok) { console.log(`${preset.name}: INVALID ${JSON.stringify(prepared.issues)}`); failures++; continue; }
  const { built } = prepared.value;
  const sim = built.simulation, model = sim.model;
  const s = scenario as { sea?: { type?: string }; mooring?: { enabled?: boolean }; environment?: Record<string, number> };
  const unforced = (s.sea?.type ?? 'none') === 'none' && !s.mooring?.enabled
    && !Object.entries(s.environment ?? {}).some(([k, v]) => k.startsWith('steady_') && v !== 0);
  const x = new Float64Array(STATE_SIZE);
  const ci = (name: string) => sim.channels.indexOf(name);
  const iRoll = ci('roll_deg'), iPitch = ci('pitch_deg'), iZ = ci('z_m'), iX = ci('x_m');
  let rows = 0, bytes = 0, nonFinite = 0, firstBad = '';
  let e0 = Number.NaN, eMax = -Infinity, eLast = Number.NaN, energyOk = true;
  let maxRoll = 0, maxPitch = 0, maxHeave = 0, xMinLast = Infinity, xMaxLast = -Infinity;
  let pending = '';
  const onLine = (line: string) => {
    if (line === '' || line.startsWith('#') || line.startsWith('t_s')) return;
    const cells = line.split(',');
    rows++;
    const v = cells.map(Number);
    for (let k = 0; k < v.length; k++) {
      if (!Number.isFinite(v[k])) { nonFinite++; if (!firstBad) firstBad = `${sim.channels[k]} = '${cells[k]}' at t = ${cells[0]}`; }
    }
    maxRoll = Math.max(maxRoll, Math.abs(v[iRoll])); maxPitch = Math.max(maxPitch, Math.abs(v[iPitch])); maxHeave = Math.max(maxHeave, Math.abs(v[iZ]));
    if (v[0] >= duration - 3600) { xMinLast = Math.min(xMinLast, v[iX]); xMaxLast = Math.max(xMaxLast, v[iX]); }
    if (unforced) {
      // Row columns 1-12: x y z roll pitch yaw (m, deg), u v w p q r (m/s, deg/s) -> state [nu; eta] in SI.
      for (let k = 0; k < 3; k++) { x[ETA + k] = v[1 + k]; x[ETA + 3 + k] = v[4 + k] * DEG; x[NU + k] = v[7 + k]; x[NU + 3 + k] = v[10 + k] * DEG; }
      const e = model.energy(x);
      if (Number.isNaN(e0)) e0 = e;
      eMax = Math.max(eMax, e);
      eLast = e;
      if (e > e0 + 1e-9 * Math.abs(e0) + 1) energyOk = false;
    }
  };
  const write = (chunk: string) => {
    bytes += chunk.length;
    const text = pending + chunk;
    const cut = text.lastIndexOf('\n');
    pending = text.slice(cut + 1);
    const lines = text.slice(0, cut).split('\n');
    for (const l of lines) onLine(l);
  };
  const t0 = performance.now();
  const failure = runToCsv(prepared.value, `soak --preset ${preset.name}`, write, duration);
  onLine(pending);
  const wall = (performance.now() - t0) / 1000;
  const expectedRows = Math.floor(duration / sim.outputInterval + 1e-9) + 1;
  const ok = !failure && nonFinite === 0 && rows === expectedRows && (!unforced || (energyOk && eLast <= e0 + 1));
  if (!ok) failures++;
  const st = sim.stats;
  const energy = unforced ? ` | energy E0 ${e0.toExponential(3)} J, max ${eMax.toExponential(3)} J, end ${eLast.toExponential(3)} J: ${energyOk && eLast <= e0 + 1 ? 'bounded' : 'NOT BOUNDED'}` : '';
  console.log(`${preset.name.padEnd(15)} ${ok ? 'ok  ' : 'FAIL'} wall ${wall.toFixed(1).padStart(6)} s (${(duration / wall).toFixed(0)}x real time) | ${rows} rows, ${(bytes / 1e6).toFixed(0)} MB CSV, non-finite ${nonFinite}${firstBad ? ` (${firstBad})` : ''} | ${st.accepted} steps, ${st.rejected} rejected | max |roll| ${maxRoll.toFixed(2)} deg, |pitch| ${maxPitch.toFixed(2)} deg, |z| ${maxHeave.toFixed(3)} m, x in the last hour [${xMinLast.toFixed(3)}, ${xMaxLast.toFixed(3)}] m | ${sim.events.length} events${failure ? ` | FAILURE ${failure}` : ''}${energy}`);
}
console.log(`total wall ${((performance.now() - total0) / 1000).toFixed(1)} s, ${failures} preset(s) failed`);
process.exitCode = failures === 0 ? 0 : 1;
