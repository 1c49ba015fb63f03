/**
 * End-to-end harness: a static server for dist/ on 127.0.0.1 (random port, optional CSP header),
 * Debian's Chromium through playwright-core (one per test file, a fresh context per launch()), and a minimal PNG decoder so a
 * screenshot's pixels can be checked without extra dependencies.
 */
import { createServer, type Server } from 'node:http';
import { readFileSync, statSync } from 'node:fs';
import { extname, join, normalize, resolve } from 'node:path';
import { inflateSync } from 'node:zlib';
import { chromium, type Browser, type BrowserContext, type Page } from 'playwright-core';

export const ROOT = resolve(import.meta.dirname, '../..');
export const DIST = join(ROOT, 'dist');
export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** The stricter policy the test server adds as an HTTP header (no inline style either). */
export const STRICT_CSP = "default-src 'self'; script-src 'self'; worker-src 'self'; style-src 'self'; font-src 'self' data:; img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; base-uri 'self'; form-action 'none'";

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.json': 'application/json', '.png': 'image/png', '.svg': 'image/svg+xml', '.ico': 'image/x-icon',
};

export interface StaticServer { readonly url: string; close(): Promise<void> }

/** Serves `dir` under the sub-path `/base/` (to prove the build works from a sub-path). */
export async function serveDist(dir = DIST, base = '/seakeep/', csp: string | null = STRICT_CSP): Promise<StaticServer> {
  const server: Server = createServer((req, res) => {
    const url = new URL(req.url ?? '/', 'http://x');
    if (!url.pathname.startsWith(base)) { res.writeHead(404).end(); return; }
    let rel = decodeURIComponent(url.pathname.slice(base.length)) || 'index.html';
    rel = normalize(rel).replace(/^(\.\.[/\\])+/, '');
    const file = join(dir, rel);
    try {
      if (!file.startsWith(dir) || !statSync(file).isFile()) throw new Error('no');
      const headers: Record<string, string> = { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-store' };
      if (csp) headers['content-security-policy'] = csp;
      res.writeHead(200, headers).end(readFileSync(file));
    } catch {
      res.writeHead(404).end('not found');
    }
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const addr = server.address();
  const port = typeof addr === 'object' && addr ? addr.port : 0;
  return {
    url: `http://127.0.0.1:${port}${base}`,
    close: () => new Promise<void>((r) => { server.closeAllConnections(); server.close(() => r()); }),
  };
}

export interface Launched { readonly browser: Browser; readonly context: BrowserContext; close(): Promise<void> }

const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

/** One Chromium per test file (its own worker process), started on first use, closed after the file. */
let shared: Promise<Browser> | null = null;

/**
 * A fresh browser context (its own storage, like a fresh profile) of the file's shared Chromium:
 * a launch costs about a second, a context a few milliseconds.
 */
export async function launch(viewport = { width: 1100, height: 720 }): Promise<Launched> {
  shared ??= chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS });
  const browser = await shared;
  const context = await browser.newContext({ viewport, acceptDownloads: true });
  return { browser, context, close: () => context.close() };
}

/**
 * A page in a browser context of its own, whose storage is empty or holds only the given
 * localStorage entries of `origin` (set before the first load). One page load, where clearing the
 * shared context's storage first took three (load, clear, load, and a reload for a hash-only URL
 * change): a load costs Chromium about a CPU-second under SwiftShader. Closing the page closes
 * its context.
 */
export async function isolatedPage(browser: Browser, opts: { origin?: string; localStorage?: Record<string, string>; viewport?: { width: number; height: number } } = {}): Promise<Page> {
  const origins = opts.origin && opts.localStorage
    ? [{ origin: opts.origin, localStorage: Object.entries(opts.localStorage).map(([name, value]) => ({ name, value })) }]
    : [];
  const context = await browser.newContext({ viewport: opts.viewport ?? { width: 1100, height: 720 }, acceptDownloads: true, storageState: { cookies: [], origins } });
  const page = await context.newPage();
  page.once('close', () => { void context.close(); });
  return page;
}

/** Closes the shared Chromium (tests/e2e/setup.ts calls it after each file). */
export async function closeBrowser(): Promise<void> {
  const b = shared;
  shared = null;
  if (b) await (await b).close();
}

/**
 * A new page of the context whose page errors and console errors (with `console`) are collected in
 * `errors`, and whose CSP violations `cspViolations(page)` reads back (an init script records them).
 */
export async function watchedPage(context: BrowserContext, opts: { console?: boolean } = {}): Promise<{ page: Page; errors: string[] }> {
  const page = await context.newPage();
  const errors: string[] = [];
  await page.addInitScript(() => {
    (window as unknown as { __csp: string[] }).__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => { (window as unknown as { __csp: string[] }).__csp.push(`${e.violatedDirective} ${e.blockedURI}`); });
  });
  if (opts.console !== false) page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  return { page, errors };
}

/** The CSP violations a watchedPage saw. */
export function cspViolations(page: Page): Promise<string[]> {
  return page.evaluate(() => (window as unknown as { __csp: string[] }).__csp);
}

/** Types a value into a panel field and commits it (blur), opening the closed folders it is in first. */
export async function typeIntoField(page: Page, path: string, value: string): Promise<void> {
  // A closed folder's fields cannot take focus; lil-gui animates the opening.
  await page.evaluate((p) => {
    const input = document.querySelector(`[data-path="${p}"] input`) as HTMLInputElement;
    for (let f = input.closest('.lil-closed'); f; f = f.parentElement?.closest('.lil-closed') ?? null) (f.querySelector(':scope > .lil-title') as HTMLElement).click();
  }, path);
  await page.waitForFunction((p) => !document.querySelector(`[data-path="${p}"]`)?.closest('.lil-closed'), path, { polling: 50 });
  await page.evaluate(([p, v]) => {
    const input = document.querySelector(`[data-path="${p}"] input`) as HTMLInputElement;
    input.focus();
    input.value = v;
    input.dispatchEvent(new Event('input', { bubbles: true }));
    input.blur();
  }, [path, value]);
}

/** Decodes an 8-bit, non-interlaced RGB or RGBA PNG (what Chromium's screenshots are). */
export function decodePng(buf: Buffer): { width: number; height: number; channels: number; data: Uint8Array } {
  let off = 8, width = 0, height = 0, colorType = 0;
  const idat: Buffer[] = [];
  while (off < buf.length) {
    const len = buf.readUInt32BE(off), type = buf.toString('latin1', off + 4, off + 8);
    const body = buf.subarray(off + 8, off + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0); height = body.readUInt32BE(4); colorType = body[9];
      if (body[8] !== 8 || body[12] !== 0) throw new Error('only 8-bit non-interlaced PNG');
    } else if (type === 'IDAT') idat.push(body);
    else if (type === 'IEND') break;
    off += 12 + len;
  }
  const channels = colorType === 6 ? 4 : colorType === 2 ? 3 : 0;
  if (!channels) throw new Error(`PNG colour type ${colorType} not supported`);
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels, out = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)], src = y * (stride + 1) + 1;
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? out[y * stride + x - channels] : 0;
      const b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? out[(y - 1) * stride + x - channels] : 0;
      let v = raw[src + x];
      if (f === 1) v += a;
      else if (f === 2) v += b;
      else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) { const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c); v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c; }
      out[y * stride + x] = v & 255;
    }
  }
  return { width, height, channels, data: out };
}

/** Luminance variance and number of distinct coarse colours of a decoded image. */
export function pixelStats(img: ReturnType<typeof decodePng>): { variance: number; colours: number } {
  let n = 0, s = 0, s2 = 0;
  const colours = new Set<number>();
  for (let i = 0; i < img.data.length; i += img.channels * 7) {
    const r = img.data[i], g = img.data[i + 1], b = img.data[i + 2];
    const l = 0.299 * r + 0.587 * g + 0.114 * b;
    n++; s += l; s2 += l * l;
    colours.add(((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4));
  }
  return { variance: s2 / n - (s / n) ** 2, colours: colours.size };
}

/** URL hash of a scenario (same encoding as src/view/share.ts). */
export function scenarioHash(scenario: unknown): string {
  return `#scenario=${Buffer.from(JSON.stringify(scenario), 'utf8').toString('base64url')}`;
}
