/**
 * The browser's cache of solved hydrodynamic databases (IndexedDB 'seakeep-bem'): each solve is
 * kept under the SHA-256 of what determines it (the solver's version, the hull and its file, the
 * loading that floats it, the water, the settings: hullPanel.ts), so that a reload, or a return to
 * the same hull and loading, uses the stored file instead of solving again. The uploaded hull file
 * is kept too, so that a scenario naming "uploaded" still runs after a reload. Every failure
 * (storage disabled, full, private mode) reads as a miss: the page then solves again.
 */

const DB_NAME = 'seakeep-bem';
const DB_VERSION = 1;
const SOLVED = 'solved';
const FILES = 'files';

export interface StoredFile {
  readonly name: string;
  readonly bytes: ArrayBuffer;
}

export interface SolvedEntry extends StoredFile {
  /** When it was solved (ms since 1970) and how long it took (s). */
  readonly created: number;
  readonly seconds: number;
  readonly summary: string;
}

let opened: Promise<IDBDatabase | null> | null = null;

function open(): Promise<IDBDatabase | null> {
  opened ??= new Promise((resolve) => {
    try {
      const req = indexedDB.open(DB_NAME, DB_VERSION);
      req.onupgradeneeded = () => {
        const db = req.result;
        if (!db.objectStoreNames.contains(SOLVED)) db.createObjectStore(SOLVED);
        if (!db.objectStoreNames.contains(FILES)) db.createObjectStore(FILES);
      };
      req.onsuccess = () => resolve(req.result);
      req.onerror = () => resolve(null);
      req.onblocked = () => resolve(null);
    } catch {
      resolve(null);
    }
  });
  return opened;
}

async function get<T>(store: string, key: string): Promise<T | null> {
  const db = await open();
  if (!db) return null;
  return new Promise((resolve) => {
    try {
      const req = db.transaction(store, 'readonly').objectStore(store).get(key);
      req.onsuccess = () => resolve((req.result as T | undefined) ?? null);
      req.onerror = () => resolve(null);
    } catch {
      resolve(null);
    }
  });
}

async function put(store: string, key: string, value: unknown): Promise<boolean> {
  const db = await open();
  if (!db) return false;
  return new Promise((resolve) => {
    try {
      const tx = db.transaction(store, 'readwrite');
      tx.objectStore(store).put(value, key);
      tx.oncomplete = () => resolve(true);
      tx.onerror = () => resolve(false);
      tx.onabort = () => resolve(false);
    } catch {
      resolve(false);
    }
  });
}

async function remove(store: string, key: string): Promise<void> {
  const db = await open();
  if (!db) return;
  await new Promise<void>((resolve) => {
    try {
      const tx = db.transaction(store, 'readwrite');
      tx.objectStore(store).delete(key);
      tx.oncomplete = () => resolve();
      tx.onerror = () => resolve();
    } catch {
      resolve();
    }
  });
}

/** Hex SHA-256 of a text (a plain FNV-1a pair where the page has no crypto.subtle). */
export async function digest(text: string): Promise<string> {
  const bytes = new TextEncoder().encode(text);
  try {
    if (globalThis.crypto?.subtle) {
      const h = new Uint8Array(await crypto.subtle.digest('SHA-256', bytes));
      return Array.from(h, (b) => b.toString(16).padStart(2, '0')).join('');
    }
  } catch { /* below */ }
  let a = 0x811c9dc5, b = 0x01000193 ^ bytes.length;
  for (const x of bytes) { a = Math.imul(a ^ x, 0x01000193) >>> 0; b = Math.imul(b ^ x ^ (a >>> 7), 0x01000193) >>> 0; }
  return `fnv-${a.toString(16)}-${b.toString(16)}-${bytes.length}`;
}

/** Hex SHA-256 of bytes. */
export async function bytesDigest(bytes: ArrayBuffer): Promise<string> {
  try {
    if (globalThis.crypto?.subtle) return Array.from(new Uint8Array(await crypto.subtle.digest('SHA-256', bytes)), (b) => b.toString(16).padStart(2, '0')).join('');
  } catch { /* below */ }
  let a = 0x811c9dc5;
  for (const x of new Uint8Array(bytes)) a = Math.imul(a ^ x, 0x01000193) >>> 0;
  return `fnv-${a.toString(16)}-${bytes.byteLength}`;
}

export function getSolved(key: string): Promise<SolvedEntry | null> {
  return get<SolvedEntry>(SOLVED, key);
}

export function putSolved(key: string, entry: SolvedEntry): Promise<boolean> {
  return put(SOLVED, key, entry);
}

/** The uploaded hull file (one: the last upload). */
export function getUploadedHullFile(): Promise<StoredFile | null> {
  return get<StoredFile>(FILES, 'uploaded-hull');
}

export async function putUploadedHullFile(file: StoredFile | null): Promise<void> {
  if (file) await put(FILES, 'uploaded-hull', file);
  else await remove(FILES, 'uploaded-hull');
}
