/**
 * The CLI's edges: reading a scenario (file or stdin) within the size limit, writing output with
 * every error turned into one line and exit code 4, and text safe for a terminal.
 */
import { closeSync, openSync, readSync, writeSync } from 'node:fs';
import {
  MAX_SCENARIO_TEXT_CHARS, checkInputSize, escapeControl, parseScenarioText, safeText,
} from '../physics/scenario/limits.ts';
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';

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

/** An output that could not be written (exit code 4). */
export class OutputError extends Error {}

/** A scenario input that cannot be read or parsed (exit code 2), with its issues. */
export class InputError extends Error {
  constructor(readonly issues: ValidationIssue[]) { super(issues.map((i) => i.message).join('; ')); }
}

const REASONS: Record<string, string> = {
  EISDIR: 'it is a folder',
  ENOENT: 'no such file or folder',
  ENOTDIR: 'a part of the path is not a folder',
  EACCES: 'permission denied',
  EPERM: 'not permitted',
  ENOSPC: 'no space left on the device',
  EDQUOT: 'disk quota exceeded',
  EFBIG: 'the file is too large for the file system',
  EPIPE: 'the reader closed the pipe',
  EROFS: 'read-only file system',
  EIO: 'input/output error',
};

/** One line for a file-system error: 'cannot write x.csv: EISDIR (it is a folder)'. */
export function fsErrorText(verb: string, target: string, e: unknown): string {
  const code = (e as NodeJS.ErrnoException | null)?.code;
  const reason = code ? `${code} (${REASONS[code] ?? 'error'})` : safeText(String((e as Error)?.message ?? e), 120);
  return `cannot ${verb} ${safeText(target)}: ${reason}`;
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

/** Where output goes: a file (opened before any work, so a bad path costs nothing) or stdout. */
export interface Sink {
  write(text: string): void;
  /** ASCII bytes (CSV rows), written before the call returns. */
  writeBytes(bytes: Uint8Array): void;
  close(): void;
  readonly target: string;
}

export function openSink(out: string | null | undefined, io: CliIo): Sink {
  if (!out) {
    return {
      target: 'stdout',
      write: (text) => {
        if (!text) return;
        try { io.stdout(text); } catch (e) { throw new OutputError(fsErrorText('write', 'stdout', e)); }
      },
      writeBytes: (bytes) => {
        if (bytes.length === 0) return;
        try {
          if (io.stdoutBytes) io.stdoutBytes(bytes); else io.stdout(Buffer.from(bytes.buffer, bytes.byteOffset, bytes.length).toString('latin1'));
        } catch (e) { throw new OutputError(fsErrorText('write', 'stdout', e)); }
      },
      close: () => undefined,
    };
  }
  let fd: number;
  try { fd = openSync(out, 'w'); } catch (e) { throw new OutputError(fsErrorText('write', out, e)); }
  let open = true;
  return {
    target: out,
    write: (text) => {
      if (!text) return;
      try { writeAll(fd, text); } catch (e) { throw new OutputError(fsErrorText('write', out, e)); }
    },
    writeBytes: (bytes) => {
      if (bytes.length === 0) return;
      try { writeAllBytes(fd, bytes); } catch (e) { throw new OutputError(fsErrorText('write', out, e)); }
    },
    close: () => {
      if (!open) return;
      open = false;
      try { closeSync(fd); } catch (e) { throw new OutputError(fsErrorText('close', out, e)); }
    },
  };
}

/** writeSync until all bytes are out (a pipe may take them in parts; EAGAIN on a non-blocking one). */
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

export function writeAll(fd: number, text: string): void {
  writeAllBytes(fd, Buffer.from(text, 'utf8'));
}

/** writeAll for bytes (the CSV rows, ASCII): no string on the way. */
export function writeAllBytes(fd: number, bytes: Uint8Array): void {
  let off = 0;
  while (off < bytes.length) {
    try {
      off += writeSync(fd, bytes, off, bytes.length - off);
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code === 'EAGAIN') { Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, 2); continue; }
      throw e;
    }
  }
}

/** A message made safe for a terminal: control characters escaped (newlines kept), each line cut to 2000 characters. */
export function terminalText(s: string): string {
  return s.split('\n').map((line) => escapeControl(line.length > 2000 ? `${line.slice(0, 2000)}... (${line.length} characters)` : line)).join('\n');
}
