/**
 * The CLI's input edge: reading a scenario (file or stdin) within the size limit. Output (stdout,
 * files, stderr) is output.ts.
 */
import { closeSync, openSync, readSync } from 'node:fs';
import {
  MAX_SCENARIO_TEXT_CHARS, checkInputSize, parseScenarioText, safeText,
} from '../physics/scenario/limits.ts';
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';
import { fsErrorText } from './output.ts';

// Everything written (stdout, files, stderr) goes through output.ts; re-exported for the callers of old.
export {
  OutputError, fsErrorText, openSink, outputIo, terminalText, writeAll, writeAllBytes, type Sink,
} from './output.ts';

export interface CliIo {
  stdout(s: string): void;
  /** ASCII bytes to stdout (the CSV rows); without it they go through stdout as text. */
  readonly stdoutBytes?: (bytes: Uint8Array) => void;
  stderr(s: string): void;
  /** stderr is a terminal: progress lines are shown (unless --quiet). */
  readonly isTTY?: boolean;
  /** Milliseconds, monotonic (tests inject a fake clock). */
  readonly now?: () => number;
  /** Reads stdin, at most maxBytes (tests inject it); default: file descriptor 0. */
  readonly readStdin?: (maxBytes: number) => Uint8Array;
}

/** A scenario input that cannot be read or parsed (exit code 2), with its issues. */
export class InputError extends Error {
  constructor(readonly issues: ValidationIssue[]) { super(issues.map((i) => i.message).join('; ')); }
}

/** Reads at most limit + 1 bytes from a file descriptor (so /dev/zero or a huge file stops there). */
function readAtMost(fd: number, maxBytes: number): Uint8Array {
  const buf = new Uint8Array(maxBytes);
  let n = 0;
  while (n < maxBytes) {
    let got: number;
    try {
      got = readSync(fd, buf, n, maxBytes - n, null);
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code === 'EAGAIN') { Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, 5); continue; }
      if ((e as NodeJS.ErrnoException).code === 'EOF') break;
      throw e;
    }
    if (got === 0) break;
    n += got;
  }
  return buf.subarray(0, n);
}

/**
 * The scenario JSON object of a file ('-': stdin), within every text limit (size before parsing,
 * depth, arrays, strings, duplicate keys, UTF-8). Throws InputError.
 */
export function readScenarioObject(file: string, io: CliIo): Record<string, unknown> {
  const limit = MAX_SCENARIO_TEXT_CHARS;
  const source = file === '-' ? 'stdin' : 'file';
  const name = file === '-' ? undefined : file;
  let bytes: Uint8Array;
  try {
    if (file === '-') {
      bytes = io.readStdin ? io.readStdin(limit + 1) : readAtMost(0, limit + 1);
    } else {
      const fd = openSync(file, 'r');
      try { bytes = readAtMost(fd, limit + 1); } finally { closeSync(fd); }
    }
  } catch (e) {
    throw new InputError([{ path: '(scenario)', message: fsErrorText('read', file === '-' ? 'stdin' : file, e) }]);
  }
  const size = checkInputSize(bytes.length, source, name);
  if (size) throw new InputError([size]);
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true, ignoreBOM: true }).decode(bytes);
  } catch {
    throw new InputError([{ path: '(scenario)', message: `${name ? safeText(name) : 'stdin'} is not UTF-8 text` }]);
  }
  const parsed = parseScenarioText(text, { source, name });
  if (!parsed.ok) throw new InputError(parsed.issues);
  return parsed.value;
}


/**
 * Runs `steps` to its end, giving the event loop a turn every 20 ms, so that a signal handler
 * (SIGINT, SIGTERM) runs between two steps; returns the generator's result.
 */
export async function runWithTurns<T>(steps: Iterator<unknown, T>): Promise<T> {
  let turn = performance.now();
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
    if (performance.now() - turn > 20) {
      await new Promise((resolve) => setImmediate(resolve));
      turn = performance.now();
    }
  }
}

