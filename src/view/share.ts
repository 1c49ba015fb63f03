/**
 * Scenario persistence and sharing: base64url of the JSON in the URL hash, localStorage, file
 * download and upload. Whatever comes in goes through the core's validate() in the app; these
 * helpers only move text.
 */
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

/** The scenario text in a location hash ('#scenario=...'), or null. Throws on a malformed one. */
export function scenarioFromHash(hash: string): unknown | null {
  const params = new URLSearchParams(hash.replace(/^#/, ''));
  const v = params.get(HASH_KEY);
  if (v === null) return null;
  return JSON.parse(fromBase64Url(v));
}

export function hashOf(scenario: unknown): string {
  return `#${HASH_KEY}=${toBase64Url(JSON.stringify(scenario))}`;
}

export function loadStored(): unknown | null {
  try {
    const s = localStorage.getItem(STORAGE_KEY);
    return s ? JSON.parse(s) : null;
  } catch {
    return null;
  }
}

export function store(scenario: unknown): void {
  try { localStorage.setItem(STORAGE_KEY, JSON.stringify(scenario)); } catch { /* storage full or disabled: not fatal */ }
}

export function download(name: string, text: string, type: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** Asks for a file and resolves with its text (null when cancelled). */
export function pickFile(accept: string): Promise<{ name: string; text: string } | null> {
  return new Promise((resolve) => {
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = accept;
    input.id = 'sk-upload';
    input.hidden = true;
    input.addEventListener('change', () => {
      const f = input.files?.[0];
      input.remove();
      if (!f) { resolve(null); return; }
      f.text().then((text) => resolve({ name: f.name, text }), () => resolve(null));
    });
    document.body.appendChild(input);
    input.click();
  });
}

/** Asks for one or more files (a hydrodynamic database: one .nc, or WAMIT .1/.3/.hst); their File objects, unread. */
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
