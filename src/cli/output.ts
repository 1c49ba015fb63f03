/**
 * The CLI's one output path. Everything a command writes goes through here: stdout (JSON, CSV,
 * help texts), output files (openSink) and stderr (made safe for a terminal). A write that fails
 * (EPIPE, ENOSPC, EISDIR, ENOENT, ...) becomes an OutputError naming the output, which the
 * top-level handler (failure.ts) turns into one line and exit code 4, whichever command wrote.
 * main() wraps the io it is given with outputIo() once, so no command can write around it.
 */
import { closeSync, openSync, writeSync } from 'node:fs';
import { escapeControl, safeText } from '../physics/scenario/limits.ts';
import type { CliIo } from './io.ts';

/** An output that could not be written (exit code 4). */
export class OutputError extends Error {}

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
  // Opening a pipe by name (/dev/stdout) whose reader is gone.
  ENXIO: 'no reader at the other end',
  EROFS: 'read-only file system',
  EIO: 'input/output error',
  // From creating a folder where something else stands (sweep run --out FILE).
  EEXIST: 'it exists and is not a folder',
};

/** One line for a file-system error: 'cannot write x.csv: EISDIR (it is a folder)'. */
export function fsErrorText(verb: string, target: string, e: unknown): string {
  const code = (e as NodeJS.ErrnoException | null)?.code;
  const reason = code ? `${code} (${REASONS[code] ?? 'error'})` : safeText(String((e as Error)?.message ?? e), 120);
  return `cannot ${verb} ${safeText(target)}: ${reason}`;
}


/** Where output goes: a file (opened before any work, so a bad path costs nothing) or stdout. */
export interface Sink {
  write(text: string): void;
  /** ASCII bytes (CSV rows), written before the call returns. */
  writeBytes(bytes: Uint8Array): void;
  close(): void;
  readonly target: string;
  /** The file's descriptor (a file sink only): another thread may write rows to it (cli/csvThread.ts). */
  readonly fd?: number;
}

export function openSink(out: string | null | undefined, io: CliIo): Sink {
  if (!out) {
    const guarded = outputIo(io);
    return { target: 'stdout', write: guarded.stdout, writeBytes: guarded.stdoutBytes!, close: () => undefined };
  }
  let fd: number;
  try { fd = openSync(out, 'w'); } catch (e) { throw new OutputError(fsErrorText('write', out, e)); }
  let open = true;
  return {
    target: out,
    fd,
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

/**
 * The io every command gets: stdout whose failures are OutputErrors naming 'stdout', and stderr
 * made safe for a terminal (a failing stderr is ignored: nothing is left to tell). Idempotent.
 */
export function outputIo(raw: CliIo): CliIo {
  if ((raw as GuardedIo)[GUARDED]) return raw;
  const stdout = (s: string) => {
    if (!s) return;
    try { raw.stdout(s); } catch (e) { throw new OutputError(fsErrorText('write', 'stdout', e)); }
  };
  const guarded: GuardedIo = {
    ...raw,
    stdout,
    stdoutBytes: (bytes) => {
      if (bytes.length === 0) return;
      try {
        if (raw.stdoutBytes) raw.stdoutBytes(bytes); else raw.stdout(Buffer.from(bytes.buffer, bytes.byteOffset, bytes.length).toString('latin1'));
      } catch (e) { throw new OutputError(fsErrorText('write', 'stdout', e)); }
    },
    stderr: (s) => { try { raw.stderr(terminalText(s)); } catch { /* stderr gone: nothing to tell */ } },
    rawStderr: (s) => { try { raw.stderr(s); } catch { /* as above */ } },
    [GUARDED]: true,
  };
  return guarded;
}

const GUARDED = Symbol('seakeep.outputIo');
interface GuardedIo extends CliIo {
  /** stderr without escaping: the progress line's own \r and ESC [K. */
  readonly rawStderr?: (s: string) => void;
  readonly [GUARDED]?: true;
}

/** stderr as given (control characters kept): only for the CLI's own progress line. */
export function rawStderr(io: CliIo): (s: string) => void {
  return (io as GuardedIo).rawStderr ?? ((s) => io.stderr(s));
}
