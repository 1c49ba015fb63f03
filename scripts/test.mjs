/**
 * npm test: the same checks as running them one after another (typecheck of both projects, lint,
 * the Vitest suites, the two builds, the browser e2e suite), in parallel lanes. The e2e suite is
 * mostly waiting on playback in wall-clock time, so it overlaps the CPU-bound checks. Each phase's
 * output is printed whole when it ends; the exit code is non-zero if any phase failed.
 * SEAKEEP_TEST_SERIAL=1 runs the phases one at a time (to time each).
 *
 * `--slow` (npm run test:slow, its own CI step in .ci/run) runs instead the checks npm test leaves
 * out to stay near 3 minutes on 2 cores (tests/slow-tests.json), one phase at a time (see SERIAL):
 * the allocation test alone (see ALLOCATION), the two builds and the longest browser flows
 * (project e2e-slow of vitest.e2e.config.ts), then the long physics runs, calibrations, BEM solves
 * and many CLI processes (Vitest project slow).
 */
import { spawn } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const SLOW_RUN = process.argv.includes('--slow');
/** What npm test leaves to npm run test:slow, with why (tests/slow-tests.json). */
const SLOW = JSON.parse(readFileSync(join(root, 'tests', 'slow-tests.json'), 'utf8'));
const bin = (name) => join(root, 'node_modules', '.bin', name);

/**
 * Each Vitest phase also writes a JSON report (build/test-reports/), read back at the end to print
 * the failed tests and their first message after everything else: a log cut to its tail (a CI
 * record) still says what failed.
 */
const REPORTS = join(root, 'build', 'test-reports');
const reported = (file) => ['--reporter=default', '--reporter=json', `--outputFile.json=${join(REPORTS, file)}`];
/** The e2e phase of a Vitest project of vitest.e2e.config.ts (e2e, or e2e-slow); its failed files are rerun once (runE2eWithRerun). */
const e2ePhase = (project) => ({ name: `e2e (vitest run -c vitest.e2e.config.ts --project ${project})`, cmd: bin('vitest'), args: ['run', '-c', 'vitest.e2e.config.ts', '--project', project], reportArgs: reported(`${project}.json`), report: `${project}.json`, rerunFailedFiles: true });
const E2E_PHASE = e2ePhase(SLOW_RUN ? 'e2e-slow' : 'e2e');
const E2E = [
  { name: 'build (vite build)', cmd: bin('vite'), args: ['build', '--logLevel', 'warn'] },
  { name: 'build (vite build --mode single)', cmd: bin('vite'), args: ['build', '--mode', 'single', '--logLevel', 'warn'] },
  { ...E2E_PHASE, args: [...E2E_PHASE.args, ...E2E_PHASE.reportArgs] },
];
const unitPhase = (project) => ({ name: `vitest run --project ${project}`, cmd: bin('vitest'), args: ['run', '--project', project, ...reported(`${project}.json`)], report: `${project}.json` });
const UNIT = unitPhase('unit');
/**
 * The zero-allocation test runs alone (in npm run test:slow, before its lanes: 20-37 s with a core
 * idle was a tenth of npm test): it measures V8's young generation over TurboFan-optimised steps,
 * and beside the e2e suite and the unit tests (two of six clean-clone runs) the hot loop was
 * sometimes measured before it was optimised (16-300 B/step in cases that measure 0 alone).
 */
const ALLOCATION = { name: 'vitest run --project allocation (alone)', cmd: bin('vitest'), args: ['run', '--project', 'allocation', ...reported('allocation.json')], report: 'allocation.json' };
// Same commands as npm run typecheck / lint: their caches (build/tsc, build/eslint) re-check only
// what changed; a clean clone has none and checks everything.
const TYPECHECK_APP = { name: 'typecheck (tsconfig.json)', cmd: bin('tsc'), args: ['--noEmit', '--incremental', '--tsBuildInfoFile', 'build/tsc/app.tsbuildinfo', '-p', 'tsconfig.json'] };
const TYPECHECK_PHYSICS = { name: 'typecheck (src/physics/tsconfig.json)', cmd: bin('tsc'), args: ['--noEmit', '--incremental', '--tsBuildInfoFile', 'build/tsc/physics.tsbuildinfo', '-p', 'src/physics/tsconfig.json'] };
const LINT = { name: 'lint (eslint .)', cmd: bin('eslint'), args: ['--cache', '--cache-strategy', 'content', '--cache-location', 'build/eslint/cache', '.'] };

/**
 * Lanes run in parallel, the phases of one lane in order.
 * Every phase is CPU-bound (the e2e suite through Chromium's software rendering), so a small
 * machine gets two lanes: more would only share the same cores and stretch single tests towards
 * their timeouts.
 */
const cores = availableParallelism();
const LANES = SLOW_RUN
  ? [E2E, [unitPhase('slow')]]
  : cores >= 4
    ? [E2E, [UNIT], [TYPECHECK_APP, LINT], [TYPECHECK_PHYSICS]]
    : [E2E, [TYPECHECK_APP, TYPECHECK_PHYSICS, LINT, UNIT]];
/**
 * The lanes beside the e2e suite run at a lower CPU priority (nice 10, inherited by their worker
 * processes): the e2e tests play simulated time on the wall clock, so every second the browser
 * waits for a core is a second more of a page drawing, while the unit tests take the same CPU
 * whenever they get it. SEAKEEP_TEST_NICE=0 turns it off.
 */
const BESIDE_E2E_NICE = Number(process.env.SEAKEEP_TEST_NICE ?? 10);

/**
 * npm run test:slow runs its phases one after another, each alone at normal priority: its files
 * are the ones whose per-test timeouts a loaded machine stretches (a dynamic-line run took 193 s
 * against its 180 s beside the e2e lane at load 17-20) and whose browser flows time answers on
 * the wall clock; CI has the minutes.
 */
const SERIAL = process.env.SEAKEEP_TEST_SERIAL === '1' || SLOW_RUN;
const children = new Set();
const start = performance.now();
const seconds = (t0) => ((performance.now() - t0) / 1000).toFixed(1);

function runPhase(phase) {
  return new Promise((resolve) => {
    const t0 = performance.now();
    // nice(1) rather than os.setPriority after the spawn: Linux priorities are per thread, and the
    // child's first threads may start before the parent could lower them.
    const [cmd, args] = phase.nice && process.platform !== 'win32' ? ['nice', ['-n', String(phase.nice), phase.cmd, ...phase.args]] : [phase.cmd, phase.args];
    const child = spawn(cmd, args, { cwd: root, stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, FORCE_COLOR: process.stdout.isTTY ? '1' : '0' } });
    children.add(child);
    const out = [];
    child.stdout.on('data', (d) => out.push(d));
    child.stderr.on('data', (d) => out.push(d));
    const done = (code, why) => {
      children.delete(child);
      const ok = code === 0;
      process.stdout.write(`\n=== ${phase.name}: ${ok ? 'ok' : `FAILED (${why})`} in ${seconds(t0)} s ===\n`);
      process.stdout.write(Buffer.concat(out));
      resolve({ name: phase.name, ok, time: seconds(t0), tail: ok ? '' : Buffer.concat(out).toString().split('\n').filter((l) => l.trim()).slice(-12).join('\n') });
    };
    child.on('error', (e) => done(1, e.message));
    child.on('close', (code, signal) => done(code, signal ?? `exit ${code}`));
  });
}

/** The failed test files and tests of a phase's JSON report; null when it wrote none (a crash). */
function readReport(file) {
  try {
    const report = JSON.parse(readFileSync(join(REPORTS, file), 'utf8'));
    const files = [];
    const tests = [];
    for (const r of report.testResults ?? []) {
      const path = r.name.startsWith(root) ? r.name.slice(root.length + 1) : r.name;
      const failedTests = (r.assertionResults ?? []).filter((a) => a.status === 'failed');
      if (r.status !== 'failed' && failedTests.length === 0) continue;
      files.push(path);
      if (r.message) tests.push(`${path}: ${firstLines(r.message)}`);
      for (const a of failedTests) tests.push(`${path} > ${a.fullName}: ${firstLines(a.failureMessages?.[0] ?? '')}`);
    }
    return { files, tests, ok: report.success === true && files.length === 0 };
  } catch {
    return null;
  }
}
const firstLines = (text) => text.split('\n').map((l) => l.trim()).filter((l) => l && !l.startsWith('at ')).slice(0, 3).join(' | ').slice(0, 400);

/**
 * The e2e suite plays simulated time on the wall clock through a software renderer, on a machine
 * that may be shared: when it fails, its failed files are rerun once, alone. A file that passes
 * then is reported as FLAKY by name in the last lines (to be fixed, not hidden); one that fails
 * again fails the phase. Nothing else is rerun.
 */
async function runE2eWithRerun(phase) {
  const first = await runPhase(phase);
  if (first.ok) return first;
  const report = readReport(phase.report);
  if (!report || report.files.length === 0) return { ...first, failures: report?.tests ?? [] };
  const rerunReport = phase.report.replace(/\.json$/, '-rerun.json');
  const rerun = await runPhase({
    ...phase,
    name: `${phase.name}, its failed files rerun once`,
    args: [...phase.args.slice(0, -phase.reportArgs.length), ...reported(rerunReport), ...report.files],
  });
  const again = readReport(rerunReport);
  if (rerun.ok) return { ...first, ok: true, time: `${first.time} + ${rerun.time}`, flaky: report.tests };
  return { ...first, failures: [...report.tests, ...(again?.tests ?? ['(the rerun wrote no report)']).map((t) => `again: ${t}`)] };
}

async function runLane(lane) {
  const results = [];
  for (const phase of lane) {
    const niced = lane === E2E || SERIAL ? phase : { ...phase, nice: BESIDE_E2E_NICE };
    const r = phase.rerunFailedFiles ? await runE2eWithRerun(niced) : await runPhase(niced);
    if (!r.ok && !r.failures && phase.report) r.failures = readReport(phase.report)?.tests ?? ['(no report written)'];
    results.push(r);
    if (!r.ok && lane === E2E) break; // the e2e suite needs both builds
  }
  return results;
}

for (const sig of ['SIGINT', 'SIGTERM']) {
  process.on(sig, () => { for (const c of children) c.kill(sig); process.exit(130); });
}

/** The one line naming what npm test leaves to npm run test:slow (the brief: a slow check is its own CI step, skipped locally with a message). */
const slowLine = () => {
  const files = [...Object.keys(SLOW.alone), ...Object.keys(SLOW.unit), ...Object.keys(SLOW.e2e)].map((f) => f.replace(/^tests\//, ''));
  return `=== npm test leaves ${files.length} slow files to \`npm run test:slow\` (its own CI step in .ci/run; tests/slow-tests.json says why): ${files.join(', ')}\n`;
};
if (!SLOW_RUN) process.stdout.write(slowLine());

rmSync(REPORTS, { recursive: true, force: true });
mkdirSync(REPORTS, { recursive: true });
let results = [];
if (SLOW_RUN) {
  const allocation = await runPhase(ALLOCATION);
  if (!allocation.ok) allocation.failures = readReport(ALLOCATION.report)?.tests ?? ['(no report written)'];
  results.push(allocation);
}
if (SERIAL) {
  for (const lane of LANES) results.push(...(await runLane(lane)));
} else {
  results.push(...(await Promise.all(LANES.map(runLane))).flat());
}
const failed = results.filter((r) => !r.ok);
for (const r of results.filter((x) => x.flaky)) {
  process.stdout.write(`\n=== FLAKY: ${r.name} failed, then passed when its failed files were rerun alone:\n${r.flaky.map((t) => `  ${t}`).join('\n')}\n`);
}
for (const r of failed) {
  const lines = r.failures?.length ? r.failures.slice(0, 40).map((t) => `  ${t}`).join('\n') : r.tail;
  process.stdout.write(`\n=== FAILED: ${r.name}:\n${lines}\n`);
}
const command = SLOW_RUN ? 'npm run test:slow' : 'npm test';
process.stdout.write(`\n=== ${command}: ${results.map((r) => `${r.name} ${r.ok ? (r.flaky ? 'ok (flaky, see above)' : 'ok') : 'FAILED'} ${r.time} s`).join('; ')}\n`);
if (!SLOW_RUN) process.stdout.write(slowLine());
process.stdout.write(`=== ${command}: ${failed.length ? `${failed.length} phase(s) FAILED` : 'all passed'} in ${seconds(start)} s\n`);
process.exit(failed.length || results.length < LANES.flat().length + (SLOW_RUN ? 1 : 0) ? 1 : 0);
