/**
 * Where a worker thread started from the CLI bundle loads its code: the worker's own entry bundle
 * beside the CLI's (scripts/build-cli.mjs builds them: a worker then loads and compiles only what
 * it runs), or the CLI bundle itself where that file is missing (a bundle copied alone).
 */
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

export function workerEntry(selfUrl: string, bundle: string): string {
  const entry = new URL(`./${bundle}`, selfUrl);
  return entry.protocol === 'file:' && existsSync(fileURLToPath(entry)) ? entry.href : selfUrl;
}
