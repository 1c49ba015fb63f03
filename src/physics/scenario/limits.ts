/**
 * Input limits shared by every way a scenario arrives as text: an uploaded file, a URL payload
 * (the '#scenario=' hash), localStorage, the CLI. Pure (ES library only), so the browser and the
 * CLI refuse the same inputs with the same messages. Nothing here throws on any input.
 *
 * A complete scenario is about 3 kB of JSON; one with a hundred explicit mooring lines is under
 * 50 kB. The limits below leave a wide margin while keeping a page from freezing on a huge paste.
 */
import type { ValidationIssue } from './paramSpec.ts';
import { isPlainObject } from './validate.ts';

/** Largest scenario text accepted from a file, localStorage or a text box (characters; bytes for a File's size). */
export const MAX_SCENARIO_TEXT_CHARS = 1_000_000;
/** Largest '#scenario=' payload (base64url characters), well below what browsers keep in a URL. */
export const MAX_URL_PAYLOAD_CHARS = 100_000;
/** Deepest nesting of arrays and objects accepted in scenario JSON (a real scenario needs 4). */
export const MAX_JSON_DEPTH = 32;
/** Proposed ceiling on explicit mooring lines (see docs/robustness.md); not enforced by validation yet. */
export const PROPOSED_MAX_MOORING_LINES = 64;

export type InputSource = 'file' | 'url' | 'storage' | 'text';

const SOURCE_WORDS: Record<InputSource, string> = {
  file: 'a scenario file',
  url: 'a scenario link',
  storage: 'a stored scenario',
  text: 'scenario text',
};

/** The size limit for a source (characters of text; the base64url payload for 'url'). */
export function sizeLimitFor(source: InputSource): number {
  return source === 'url' ? MAX_URL_PAYLOAD_CHARS : MAX_SCENARIO_TEXT_CHARS;
}

/**
 * Checks a length (characters, or a File's size in bytes) against the limit of its source.
 * Returns null when it fits, else one issue with a message naming the limit.
 */
export function checkInputSize(length: number, source: InputSource = 'file', name?: string): ValidationIssue | null {
  const limit = sizeLimitFor(source);
  if (Number.isFinite(length) && length >= 0 && length <= limit) return null;
  const what = name ? `${truncate(name, 80)} (${SOURCE_WORDS[source]})` : SOURCE_WORDS[source];
  return {
    path: '(scenario)',
    message: `${what} is ${sizeText(length)}, more than the ${sizeText(limit)} limit; a complete scenario is about 3 kB`,
  };
}

export type ParseTextResult =
  | { readonly ok: true; readonly value: Record<string, unknown> }
  | { readonly ok: false; readonly issues: ValidationIssue[] };

export interface ParseTextOptions {
  /** Where the text came from (chooses the size limit and the wording); default 'file'. */
  readonly source?: InputSource;
  /** A file name for the messages. */
  readonly name?: string;
}

/**
 * Safely turns scenario text into a JSON object, ready for validate()/prepareScenario():
 * refuses non-text, text over the size limit, nesting deeper than MAX_JSON_DEPTH, invalid JSON
 * (with the parser's position) and JSON that is not an object. A leading byte-order mark is
 * ignored. Never throws. It does not validate the scenario's fields: pass `value` on for that.
 */
export function parseScenarioText(text: unknown, options: ParseTextOptions = {}): ParseTextResult {
  const source = options.source ?? 'file';
  const what = options.name ? truncate(options.name, 80) : SOURCE_WORDS[source];
  const fail = (message: string): ParseTextResult => ({ ok: false, issues: [{ path: '(scenario)', message }] });
  if (typeof text !== 'string') return fail(`${what} must be text, got ${text === null ? 'null' : typeof text}`);
  // For a URL the limit applies to the encoded payload, checked by the caller with checkInputSize;
  // the decoded text is held to the general limit.
  const size = checkInputSize(text.length, source === 'url' ? 'text' : source, options.name);
  if (size) return { ok: false, issues: [size] };
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  if (body.trim() === '') return fail(`${what} is empty: expected a JSON object such as {"vessel": {"fullness": 0.6}}`);
  const depth = jsonDepth(body);
  if (depth > MAX_JSON_DEPTH) return fail(`${what} nests arrays and objects ${depth} deep, more than the limit of ${MAX_JSON_DEPTH}`);
  let parsed: unknown;
  try {
    parsed = JSON.parse(body);
  } catch (e) {
    const detail = e instanceof Error ? e.message : String(e);
    return fail(`${what} is not valid JSON: ${truncate(detail.replace(/[\r\n]+/g, ' '), 200)}`);
  }
  if (!isPlainObject(parsed)) {
    const got = parsed === null ? 'null' : Array.isArray(parsed) ? 'an array' : typeof parsed;
    return fail(`${what} must hold a JSON object (a scenario), got ${got}`);
  }
  return { ok: true, value: parsed };
}

/**
 * The deepest nesting of '[' and '{' outside strings (an upper bound for malformed text).
 * Linear, no recursion, so it is safe on any input.
 */
export function jsonDepth(text: string): number {
  let depth = 0, max = 0, inString = false;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (inString) {
      if (c === 0x5c) i++; // backslash: skip the escaped character
      else if (c === 0x22) inString = false;
    } else if (c === 0x22) inString = true;
    else if (c === 0x5b || c === 0x7b) { if (++depth > max) max = depth; }
    else if (c === 0x5d || c === 0x7d) depth = Math.max(0, depth - 1);
  }
  return max;
}

function sizeText(n: number): string {
  if (!Number.isFinite(n) || n < 0) return `an unknown size (${String(n)})`;
  if (n >= 1e6) return `${(n / 1e6).toFixed(n >= 1e7 ? 0 : 1)} MB`;
  if (n >= 1e3) return `${(n / 1e3).toFixed(n >= 1e4 ? 0 : 1)} kB`;
  return `${n} bytes`;
}

function truncate(s: string, n: number): string {
  return s.length > n ? `${s.slice(0, n)}...` : s;
}
