/** Small helpers of the page: JSON copies and paths, issue text. */
import type { ValidationIssue } from '../physics/scenario/paramSpec.ts';

export function deepClone<T>(v: T): T { return JSON.parse(JSON.stringify(v)) as T; }

/** The value at a dotted path of a nested scenario object (undefined when absent). */
export function getPath(obj: Record<string, unknown>, path: string): unknown {
  let node: unknown = obj;
  for (const k of path.split('.')) {
    if (typeof node !== 'object' || node === null) return undefined;
    node = (node as Record<string, unknown>)[k];
  }
  return node;
}

/** Issues as one line; a message that already names its field is not prefixed with it again. */
export function issueText(issues: readonly ValidationIssue[]): string {
  return issues.map((i) => (i.path && i.path !== '(scenario)' && !i.message.startsWith(i.path) ? `${i.path}: ${i.message}` : i.message)).join('; ');
}

export function capitalise(s: string): string {
  return s.charAt(0).toUpperCase() + s.slice(1);
}
