/**
 * One solve of bench/bem.ts in a process of its own (so that its peak memory is its own):
 *   node --import tsx bench/bemChild.ts CASE
 * CASE: a reference case of scripts/bem/referenceCases.ts (the panels Capytaine solves in the same
 * bench). Prints one JSON line: solve wall and CPU seconds, the resident set before the solve and
 * the process's peak (MiB).
 */
import { referenceCases } from '../scripts/bem/referenceCases.ts';
import { solveCase } from '../scripts/bem/compareCapytaine.ts';

const name = process.argv[2];
const c = referenceCases().find((x) => x.name === name);
if (!c) throw new Error(`unknown case ${name}`);
const rss0 = process.memoryUsage().rss / 2 ** 20;
const cpu = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1e6; };
const c0 = cpu(), t0 = performance.now();
solveCase(c);
const wall = (performance.now() - t0) / 1000, cpuS = cpu() - c0;
console.log(JSON.stringify({ wall, cpu: cpuS, rssBefore: rss0, peak: process.resourceUsage().maxRSS / 1024 }));
