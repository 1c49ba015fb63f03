/** Writes docs/scenario.md from the parameter spec (`npm run docs`). */
import { writeFileSync } from 'node:fs';
import { ALL_PARAMS } from '../src/physics/scenario/sections.ts';
import { scenarioMarkdown } from '../src/physics/scenario/docs.ts';

writeFileSync(new URL('../docs/scenario.md', import.meta.url), scenarioMarkdown(ALL_PARAMS));
console.log('wrote docs/scenario.md');
