/** npm run simulate: runs the precompiled CLI, (re)building it first when any input changed. */
import { pathToFileURL } from 'node:url';
import { ensureCliBuilt } from './build-cli.mjs';

await import(pathToFileURL(await ensureCliBuilt()).href);
