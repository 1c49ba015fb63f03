/** Set-up file of the e2e suite: the file's shared Chromium (harness.ts launch()) is closed after it. */
import { afterAll } from 'vitest';
import { closeBrowser } from './harness.ts';

afterAll(closeBrowser);
