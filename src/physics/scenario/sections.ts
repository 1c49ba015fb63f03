/**
 * The registry of scenario sections: each contributes parameters (validation, panel, docs, --set)
 * and, optionally, force models at build time. Adding a physics model means adding a section here.
 */
import { CORE_SPEC } from './coreSpec.ts';
import type { ParamSpec } from './paramSpec.ts';
import type { SectionBuilder } from './build.ts';
import { validateScenario, type ScenarioSection, type ValidationResult } from './validate.ts';

export const SECTIONS: readonly ScenarioSection[] = [
  { spec: CORE_SPEC },
];

export const SECTION_BUILDERS: readonly SectionBuilder[] = [];

/** Every parameter, in panel order. */
export const ALL_PARAMS: readonly ParamSpec[] = SECTIONS.flatMap((s) => s.spec);

export function findParam(path: string): ParamSpec | undefined {
  return ALL_PARAMS.find((p) => p.path === path);
}

/** Validates any JSON value as a scenario against every section. */
export function validate(input: unknown): ValidationResult {
  return validateScenario(input, SECTIONS);
}
