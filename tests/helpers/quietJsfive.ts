/**
 * jsfive reports the attributes it does not decode (NetCDF4's REFERENCE_LIST, which the readers do
 * not use) on console.warn. Tests that call the pure readers directly filter exactly that message,
 * as the CLI and the worker do; any other warning still shows.
 */
import { afterAll, beforeAll } from 'vitest';

export function quietJsfiveWarnings(): void {
  const warn = console.warn;
  beforeAll(() => {
    console.warn = (...a: unknown[]) => { if (!/^Attribute .* type not implemented/.test(String(a[0]))) warn(...a); };
  });
  afterAll(() => { console.warn = warn; });
}
