/**
 * One escaping rule for every text Seakeep writes: CSV comment lines, JSON (the CSV's
 * `# scenario:` line, `static`, `line`, `hydro-info`) and the terminal. Control characters
 * (C0, DEL, C1) and the line and paragraph separators U+2028/U+2029 never go out raw: in text
 * they become visible escapes (\n, \x1b, \u2028); in JSON, \uXXXX escapes (JSON.stringify
 * escapes C0 itself but leaves DEL, C1 and U+2028/2029 raw, which a terminal or a JavaScript
 * parser of old takes as controls or line ends).
 */

/** Control characters as visible escapes; everything else unchanged. */
export function escapeControl(s: string): string {
  // eslint-disable-next-line no-control-regex -- matching control characters is the point
  return s.replace(/[\u0000-\u001f\u007f-\u009f\u2028\u2029]/g, (ch) => {
    const c = ch.charCodeAt(0);
    if (c === 0x0a) return '\\n';
    if (c === 0x0d) return '\\r';
    if (c === 0x09) return '\\t';
    return c < 0x100 ? `\\x${c.toString(16).padStart(2, '0')}` : `\\u${c.toString(16).padStart(4, '0')}`;
  });
}

/** JSON text with DEL, C1 and U+2028/2029 escaped as \uXXXX too (the same value when parsed). */
export function jsonText(value: unknown, indent?: number): string {
  return JSON.stringify(value, null, indent).replace(/[\u007f-\u009f\u2028\u2029]/g, (ch) => `\\u${ch.charCodeAt(0).toString(16).padStart(4, '0')}`);
}
