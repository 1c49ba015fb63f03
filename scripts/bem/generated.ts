/**
 * The ending of a script that makes a committed file: with `--check` it compares the text with
 * the file and exits 1 when they differ (nothing is written); otherwise it writes the file.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { basename } from 'node:path';

/** Returns (after writing) only when not checking; `remedy` says what to run when the check fails. */
export function writeOrCheck(path: string, text: string, remedy: string): void {
  if (process.argv.includes('--check')) {
    const same = readFileSync(path, 'utf8') === text;
    console.log(same ? `${basename(path)} is up to date` : `${basename(path)} differs from what the script makes now: ${remedy}`);
    process.exit(same ? 0 : 1);
  }
  writeFileSync(path, text);
}
