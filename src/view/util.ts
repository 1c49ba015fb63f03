/** Small helpers of the page: JSON copies and paths, issue text. */
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';

/** The core's dotted-path read (scenario/validate.ts), for the page's modules. */
export { getPath } from '../physics/scenario/validate.ts';

export function deepClone<T>(v: T): T { return JSON.parse(JSON.stringify(v)) as T; }

/** Issues as one line; a message that already names its field is not prefixed with it again. */
export function issueText(issues: readonly ValidationIssue[]): string {
  return issues.map((i) => (i.path && i.path !== '(scenario)' && !i.message.startsWith(i.path) ? `${i.path}: ${i.message}` : i.message)).join('; ');
}

export function capitalise(s: string): string {
  return s.charAt(0).toUpperCase() + s.slice(1);
}
