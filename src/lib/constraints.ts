/**
 * Section 3 of the tutorial: from constraints to the constraint matrix C, the basis matrix
 * B = C⁻¹ and the blending functions b(u) = u · B. Every curve family of the library builds
 * its segments with these three functions.
 */
import type { Constraint, Matrix } from "./types.js";
import { eye, firstDependentRow, product, solve } from "./matrix.js";
import { powerRow } from "./polynomial.js";
import { MAX_DEGREE, bounded, describe, finite, integer, points } from "./validate.js";

/** Thrown when a set of constraints does not fix the polynomial (C is singular). */
export class SingularConstraintsError extends Error {
  /** Index of the first constraint that depends on earlier ones. */
  declare readonly dependent: number;
  /** The earlier constraints it is a combination of. */
  declare readonly on: readonly number[];
  /** `row[dependent] = Σ coefficients[k] · row[on[k]]` of C. */
  declare readonly coefficients: readonly number[];

  constructor(constraints: readonly Constraint[], dependent: number, on: number[], coefficients: number[]) {
    const name = (i: number) => `${i} (${constraintLabel(constraints[i]!)})`;
    const rhs =
      on.length === 0
        ? "it is zero for every polynomial of this degree"
        : `it follows from constraint${on.length > 1 ? "s" : ""} ${on.map(name).join(", ")}` +
          `: row ${dependent} = ${on.map((j, k) => `${+coefficients[k]!.toPrecision(6)}·row ${j}`).join(" + ")}`;
    super(`Singular constraints: constraint ${name(dependent)} does not add information; ${rhs}.`);
    this.dependent = dependent;
    this.on = on;
    this.coefficients = coefficients;
    this.name = "SingularConstraintsError";
  }
}

/**
 * "f(0.5)", "f′(0)", "f″(1)", "f⁽³⁾(0)": how the UI and the messages name a constraint.
 * @throws {TypeError} when `c` is not a constraint (a finite `u`, a non-negative integer `derivative`)
 */
export function constraintLabel(c: Constraint): string {
  const d = constraint(c, "constraint");
  const primes = d === 0 ? "" : d === 1 ? "′" : d === 2 ? "″" : d === 3 ? "‴" : `⁽${superscript(d)}⁾`;
  return `f${primes}(${+c.u.toPrecision(6)})`;
}

/** The digits of n as superscripts, for derivative orders above 3: 12 → "¹²". */
function superscript(n: number): string {
  return String(n).replace(/\d/g, (c) => "⁰¹²³⁴⁵⁶⁷⁸⁹"[+c]!);
}

/** Checks one constraint, `what` naming it; returns its derivative order. */
function constraint(c: Constraint, what: string): number {
  if (typeof c !== "object" || c === null) throw new TypeError(`${what} must be an object { u, derivative? }`);
  finite(c.u, `${what}.u`);
  const d = c.derivative ?? 0;
  if (!Number.isInteger(d) || d < 0) {
    throw new RangeError(`${what}.derivative must be a non-negative integer, got ${describe(d)}`);
  }
  return d;
}

function checkConstraints(constraints: readonly Constraint[]): void {
  if (!Array.isArray(constraints) || constraints.length === 0) {
    throw new TypeError(`constraints must be a non-empty array, got ${describe(constraints)}`);
  }
  const n = integer(constraints.length, "constraints.length", 1, MAX_DEGREE + 1) - 1;
  constraints.forEach((c, i) => {
    const d = constraint(c, `constraints[${i}]`);
    if (d > n) {
      throw new RangeError(`constraints[${i}] asks for derivative ${d}, which vanishes at degree ${n}`);
    }
  });
}

/**
 * The constraint matrix C of Section 3.1.1: `(n+1) × (n+1)` for n + 1 constraints, row i
 * expressing constraint i on the power coefficients a_0 … a_n. For "f^(d)(u) = p_i" the row is
 * `[d-th derivative of u^k]_k`, e.g. f′(u₀) gives `[0, 1, 2u₀, 3u₀², …]`.
 * @param constraints - `{ u, derivative? }` each: u in the segment's local parameter, derivative
 *   0 (the default) or more
 * @returns C, one row per constraint, one column per power u^0 … u^n
 * @throws {TypeError} when `constraints` is empty or not an array, or a constraint has no finite
 *   u
 * @throws {RangeError} when a derivative is not a non-negative integer, or is n + 1 or more (it
 *   would vanish on every cubic of the set)
 */
export function constraintMatrix(constraints: readonly Constraint[]): number[][] {
  checkConstraints(constraints);
  return bounded(rows(constraints), "constraintMatrix(constraints)");
}

/** The rows of C, for constraints already known to be well formed. */
function rows(constraints: readonly Constraint[]): number[][] {
  return constraints.map(({ u, derivative = 0 }) => powerRow(constraints.length, u, derivative));
}

/** C⁻¹ · mix (the identity when omitted), cleaned of rounding noise around 0; null when C is singular. */
function invert(c: number[][], mix: Matrix | undefined): number[][] | null {
  const b = solve(c, mix ?? eye(c.length));
  return b && b.map((row) => row.map(cleanZero));
}

/**
 * The basis matrix `B = C⁻¹ · mix`. `mix[i][j]` says how much control p_j contributes to the
 * value of constraint i; the identity (each constraint is one control) when omitted. The
 * cardinal segment's `f′(0) = s(p2 − p0)` is the mix row `[−s, 0, s, 0]`.
 *
 * Throws `SingularConstraintsError` when the constraints do not fix the polynomial, naming
 * the first constraint that depends on the others.
 * @param constraints - one per control: `{ u, derivative? }`, u in the segment's local parameter
 * @param mix - rows of weights of the controls, one row per constraint (default: the identity)
 * @returns B, (n+1) × (n+1) for n + 1 constraints, rows indexed by power
 * @throws {SingularConstraintsError} when the constraints do not fix a polynomial (one is a
 *   combination of others)
 * @throws {TypeError} when a constraint is not `{ u, derivative? }` with a finite u
 * @throws {RangeError} when a derivative is not a non-negative integer or `mix` is not one row
 *   per constraint
 */
export function basisMatrix(constraints: readonly Constraint[], mix?: Matrix): number[][] {
  const c = constraintMatrix(constraints);
  const size = c.length;
  if (mix !== undefined) {
    if (!Array.isArray(mix) || mix.length !== size) {
      throw new RangeError(`mix must have one row per constraint (${size}), got ${describe(mix)}`);
    }
    const cols = mix[0]?.length ?? 0;
    mix.forEach((row, i) => {
      if (!Array.isArray(row) || row.length !== cols || cols === 0) {
        throw new RangeError(`mix[${i}] must have ${cols || "at least 1"} entries like mix[0]`);
      }
      row.forEach((x, j) => finite(x, `mix[${i}][${j}]`));
    });
  }
  const b = invert(c, mix);
  if (b === null) {
    const dep = firstDependentRow(c);
    // solve() and the dependency search use the same threshold, so dep is found; the
    // fallback keeps the error informative even if they were to disagree at the margin.
    throw new SingularConstraintsError(constraints, dep?.dependent ?? size - 1, dep?.on ?? [], dep?.coefficients ?? []);
  }
  return bounded(b, "basisMatrix(constraints, mix)");
}

/**
 * The same engine for the constraint sets the families build themselves (well formed by
 * construction): no input checks and no dependency analysis, so that a program importing
 * one family does not carry the explanation machinery of the constraint lab.
 * @internal
 */
export function familyBasis(constraints: readonly Constraint[], mix?: Matrix): number[][] {
  const b = invert(rows(constraints), mix);
  // (The families' constraint sets are independent, so this is a guard, kept cheap: the
  // labels of constraintLabel would bring its checks into every program that uses a family.)
  if (b === null) throw new RangeError(`the constraints ${JSON.stringify(constraints)} do not fix the polynomial`);
  return b;
}

/** Turns −0 and values within rounding of 0 relative to 1 into 0, and leaves others alone. */
function cleanZero(x: number): number {
  return Math.abs(x) < 1e-14 ? 0 : x;
}

/**
 * The blending functions `b(u) = [1 u … uⁿ] · B` (Section 3.4), or their derivative of the
 * given order with respect to u: `f^(d)(u) = Σ_i b_i^(d)(u) p_i`.
 * @throws {TypeError} when `basis` is not a matrix of finite numbers, `u` is not finite or
 *   `derivative` is not a non-negative integer
 * @throws {RangeError} when the result overflows
 */
export function blending(basis: Matrix, u: number, derivative = 0): number[] {
  points(basis, "basis", 0, "basis");
  finite(u, "u");
  integer(derivative, "derivative", 0);
  // The power row is 0 below the derivative's order, and product() skips zeros.
  return bounded(product([powerRow(basis.length, u, derivative)], basis)[0]!, "blending(basis, u)");
}

/**
 * The same matrix for the descending power vector `[uⁿ … u 1]` that §6.3.1 of the tutorial
 * uses for its B-spline matrix: the rows in reverse order.
 * @throws {TypeError} when `basis` is not a matrix of finite numbers
 */
export function reverseRows(basis: Matrix): number[][] {
  return points(basis, "basis", 0, "basis").reverse();
}

/** `basisMatrix(constraints)` multiplied into an existing mix: B · M (used by the families). */
export function composeBasis(basis: Matrix, mix: Matrix): number[][] {
  return product(basis, mix).map((row) => row.map(cleanZero));
}

/** The constraint sets of the tutorial's cubic forms, in its order of controls. */
export const CONSTRAINTS = /* @__PURE__ */ Object.freeze({
  /** §3.3: f(0), f′(0), f(1), f′(1). */
  hermite: /* @__PURE__ */ Object.freeze([{ u: 0 }, { u: 0, derivative: 1 }, { u: 1 }, { u: 1, derivative: 1 }] as Constraint[]),
  /** §5.1: f(0), f′(0), f″(0), f(1). */
  natural: /* @__PURE__ */ Object.freeze([{ u: 0 }, { u: 0, derivative: 1 }, { u: 0, derivative: 2 }, { u: 1 }] as Constraint[]),
  /** §3.1: f(0), f(1). */
  line: /* @__PURE__ */ Object.freeze([{ u: 0 }, { u: 1 }] as Constraint[]),
});

/**
 * f, f′, …, f^(n) at u = 0: the Taylor constraints, whose C is diag(k!) and exactly invertible.
 * @throws {TypeError} when `degree` is not an integer or `u` is not finite
 * @throws {RangeError} when `degree` is negative or above the largest degree the library builds
 */
export function taylorConstraints(degree: number, u = 0): Constraint[] {
  integer(degree, "degree", 0, MAX_DEGREE);
  finite(u, "u");
  return Array.from({ length: degree + 1 }, (_, k) => ({ u, derivative: k }));
}
