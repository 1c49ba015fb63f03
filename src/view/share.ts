/**
 * Scenario persistence and sharing: base64url of the JSON in the URL hash, localStorage, file
 * download and upload. Every text that comes in passes the core's limits (limits.ts: size before
 * decoding or reading, depth, arrays, strings, duplicate keys) here, then validate() in the app.
 */
import { checkInputSize, parseScenarioText, type ParseTextResult } from '../physics/scenario/limits.ts';

export const STORAGE_KEY = 'seakeep.scenario.v1';
export const HASH_KEY = 'scenario';

export function toBase64Url(text: string): string {
  const bytes = new TextEncoder().encode(text);
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

export function fromBase64Url(s: string): string {
  const b64 = s.replace(/-/g, '+').replace(/_/g, '/') + '==='.slice((s.length + 3) % 4);
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
}

/** The scenario of a location hash ('#scenario=...'): null when there is none; never throws. */
export function scenarioFromHash(hash: string): ParseTextResult | null {
  // The payload's size is checked before URLSearchParams or base64 touch it.
  const at = hash.indexOf(`${HASH_KEY}=`);
  if (at < 0) return null;
  const end = hash.indexOf('&', at);
  const payloadLength = (end < 0 ? hash.length : end) - at - HASH_KEY.length - 1;
  const size = checkInputSize(payloadLength, 'url');
  if (size) return { ok: false, issues: [size] };
  const v = new URLSearchParams(hash.replace(/^#/, '')).get(HASH_KEY);
  if (v === null) return null;
  let text: string;
  try { text = fromBase64Url(v); } catch {
    return { ok: false, issues: [{ path: '(scenario)', message: 'the scenario link is damaged (not base64url-encoded UTF-8): was it cut when copied?' }] };
  }
  return parseScenarioText(text, { source: 'url' });
}

export function hashOf(scenario: unknown): string {
  return `#${HASH_KEY}=${toBase64Url(JSON.stringify(scenario))}`;
}

/** The saved scenario: null when none; a refusal (with the reason) when it cannot be read. Never throws. */
export function loadStored(): ParseTextResult | null {
  let s: string | null;
  try { s = localStorage.getItem(STORAGE_KEY); } catch { return null; } // storage disabled: nothing saved
  return s ? parseScenarioText(s, { source: 'storage' }) : null;
}

/** Saves the scenario; false when it is over the size limit or storage refuses (full, disabled). */
export function store(scenario: unknown): boolean {
  const text = JSON.stringify(scenario);
  if (checkInputSize(text.length, 'storage')) return false;
  try { localStorage.setItem(STORAGE_KEY, text); return true; } catch { return false; }
}

/** Offers text (or parts of it, so that no single huge string is built) as a download. */
export function download(name: string, text: string | readonly string[], type: string): void {
  const url = URL.createObjectURL(new Blob(typeof text === 'string' ? [text] : [...text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** Offers a Blob (an image) as a download. */
export function downloadBlob(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** Asks for a scenario file and resolves with its JSON object or the refusal (null when cancelled); the size is checked before reading. */
export function pickScenarioFile(): Promise<{ name: string; result: ParseTextResult } | null> {
  return new Promise((resolve) => {
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = '.json,application/json';
    input.id = 'sk-upload';
    input.hidden = true;
    input.addEventListener('change', () => {
      const f = input.files?.[0];
      input.remove();
      if (!f) { resolve(null); return; }
      const size = checkInputSize(f.size, 'file', f.name);
      if (size) { resolve({ name: f.name, result: { ok: false, issues: [size] } }); return; }
      f.text().then(
        (text) => resolve({ name: f.name, result: parseScenarioText(text, { source: 'file', name: f.name }) }),
        () => resolve({ name: f.name, result: { ok: false, issues: [{ path: '(scenario)', message: `${f.name} could not be read` }] } }),
      );
    });
    document.body.appendChild(input);
    input.click();
  });
}

/** Asks for one or more files (a hydrodynamic database: one .nc, or WAMIT .1/.3/.hst/.8/.9); their File objects, unread. */
export function pickFiles(accept: string): Promise<File[]> {
  return new Promise((resolve) => {
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = accept;
    input.multiple = true;
    input.id = 'sk-upload-hydro';
    input.hidden = true;
    input.addEventListener('change', () => {
      const files = [...(input.files ?? [])];
      input.remove();
      resolve(files);
    });
    document.body.appendChild(input);
    input.click();
  });
}
