/** The usual set-up of an e2e file (vitest hooks: kept out of harness.ts, which tests/e2e/shots.ts also uses). */
import { afterAll, beforeAll } from 'vitest';
import { launch, serveDist, type Launched, type StaticServer } from './harness.ts';

/**
 * The usual set-up of an e2e file: the built page served from dist/ and a browser context, made
 * before its tests and closed after them. Read `.server` and `.browser` inside the tests.
 */
export function servedPageAndBrowser(): { readonly server: StaticServer; readonly browser: Launched } {
  const fixture = { server: undefined as unknown as StaticServer, browser: undefined as unknown as Launched };
  beforeAll(async () => {
    fixture.server = await serveDist();
    fixture.browser = await launch();
  });
  afterAll(async () => {
    await fixture.browser?.close();
    await fixture.server?.close();
  });
  return fixture;
}

