/** Reads the reference files in tests/reference/ (copies of ../shared/reference, see its README). */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

export function readReference<T = any>(name: string): T { // eslint-disable-line @typescript-eslint/no-explicit-any
  return JSON.parse(readFileSync(fileURLToPath(new URL(`../reference/${name}`, import.meta.url)), 'utf8')) as T;
}
