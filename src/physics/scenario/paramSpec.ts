/**
 * The parameter spec: one description per input (type, unit, default, valid range, label, when it
 * applies). Validation, the lil-gui panel, docs/scenario.md and the CLI's --set are all generated
 * from these entries, so they cannot drift apart.
 *
 * A scenario is plain JSON. Every path below is a dotted path into it ('sea.regular.amplitude_m').
 * Field names carry their unit ('_m', '_deg', '_s', '_kg', '_N'); inside the core all angles are
 * radians, so degrees are converted exactly once, when a scenario is built.
 */

/** When a change made while a run is going on takes effect. */
export type Applies = 'live' | 'reset';

interface ParamBase {
  /** Dotted path in the scenario JSON. */
  readonly path: string;
  /** Short label for the panel. */
  readonly label: string;
  /** One or two sentences for the docs and tooltips. */
  readonly description: string;
  /** 'live' applies to a running simulation (smoothly where it matters), 'reset' on the next reset. */
  readonly applies: Applies;
  /** Panel folder. */
  readonly group: string;
}

export interface NumberParam extends ParamBase {
  readonly kind: 'number';
  /** Unit as written in docs ('m', 'deg', 's', 'kg/m', '-'). */
  readonly unit: string;
  readonly default: number;
  readonly min: number;
  readonly max: number;
  /** When true the bound itself is invalid (e.g. a length must be > 0). */
  readonly minExclusive?: boolean;
  readonly maxExclusive?: boolean;
  /** 0 is valid too, below min (the feature off): "0 or [min, max]". */
  readonly orZero?: boolean;
  readonly integer?: boolean;
  /** Panel slider step. */
  readonly step?: number;
  /** A number field that may be left out (null): a derived value is used instead. */
  readonly optional?: boolean;
}

export interface EnumParam extends ParamBase {
  readonly kind: 'enum';
  readonly options: readonly string[];
  readonly default: string;
}

export interface BooleanParam extends ParamBase {
  readonly kind: 'boolean';
  readonly default: boolean;
}

export type ParamSpec = NumberParam | EnumParam | BooleanParam;

/**
 * The label with its unit, as the panel shows it: the spec's `unit` is the one source; a label that
 * already names it is left as it is, a dimensionless ('-') one gets nothing.
 */
export function labelWithUnit(p: ParamSpec): string {
  if (p.kind !== 'number' || p.unit === '-' || p.unit === '') return p.label;
  return p.label.includes(`(${p.unit}`) ? p.label : `${p.label} (${p.unit})`;
}

/** One problem with an input: the field, the value given and what is valid. */
export interface ValidationIssue {
  readonly path: string;
  readonly message: string;
}
