/**
 * Parquet against CSV (bench/sweeps.ts's section 3) in a long-lived process: every preset with
 * both hydrodynamic models run in-process for 200 s first (a stand-in for npm run bench's earlier
 * sections, about 35 s), then the section. Not part of npm run bench (which runs the section after
 * its own sections): `node --expose-gc --import tsx bench/parquetLongLived.ts`.
 */
import { closeSync, openSync, writeSync } from 'node:fs';
import { prepareScenario, runCsv } from '../src/physics/system/run.ts';
import { PRESETS, presetScenario } from '../src/physics/scenario/presets.ts';
import { sweepsBench } from './sweeps.ts';

const t0 = performance.now();
const held: unknown[] = [];
for (let rep = 0; rep < 2; rep++) {
  for (const { name } of PRESETS) {
    for (const model of ['bem', 'closed-form']) {
      const base = presetScenario(name)!;
      const p = prepareScenario({ ...base, hydrodynamics: { ...(base.hydrodynamics as object ?? {}), model } });
      if (!p.ok) continue;
      const fd = openSync('/dev/null', 'w');
      runCsv(p.value, 'bench', (s) => { writeSync(fd, s); }, { writeRows: (b) => { writeSync(fd, b); }, duration: 200 });
      closeSync(fd);
      held.push(p.value);
    }
  }
}
console.log(`Before the section: ${((performance.now() - t0) / 1000).toFixed(1)} s of in-process runs, ${held.length} prepared scenarios held, heap ${(process.memoryUsage().heapUsed / 1e6).toFixed(0)} MB.`);
await sweepsBench(false, 'parquet');
