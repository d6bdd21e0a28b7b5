/**
 * Shared test helpers: fixture loading and tolerant comparison of numbers, points and
 * matrices. The default tolerance is the reference set's suggestion,
 * |actual − expected| ≤ 1e-12 · max(1, |expected|) (tests/fixtures/README.md).
 */
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";

/** Default relative tolerance of every comparison against the reference values. */
export const TOL = 1e-12;

/** The parsed contents of `tests/fixtures/<name>`. */
export function fixture<T = FixtureFile>(name: string): T {
  const path = fileURLToPath(new URL(`../fixtures/${name}`, import.meta.url));
  return JSON.parse(readFileSync(path, "utf8")) as T;
}

/** The common shape of every reference file. */
export interface FixtureFile {
  source: string;
  convention: string;
  cases: Record<string, any>[];
}

/** The case called `name` in a fixture file (throws if it is missing, so a renamed case cannot pass silently). */
export function caseNamed<T extends { name?: string }>(cases: readonly T[], name: string): T {
  const c = cases.find((x) => x.name === name);
  if (!c) throw new Error(`fixture case '${name}' not found`);
  return c;
}

type Nested = number | null | readonly Nested[] | ArrayLike<number>;

function isArrayLike(x: unknown): x is ArrayLike<unknown> {
  return Array.isArray(x) || ArrayBuffer.isView(x);
}

/**
 * The largest violation of |a − e| ≤ tol · max(1, |e|) over two nested arrays of the same
 * shape, with the index path where it happens; null when everything is within tolerance.
 */
function worst(actual: unknown, expected: Nested, tol: number, path: string): string | null {
  if (typeof expected === "number" || expected === null) {
    if (typeof actual !== "number") return `${path}: expected a number ${expected}, got ${String(actual)}`;
    if (expected === null) return Number.isNaN(actual) ? null : `${path}: expected NaN, got ${actual}`;
    if (!Number.isFinite(actual)) return `${path}: got ${actual}, expected ${expected}`;
    const err = Math.abs(actual - expected);
    const bound = tol * Math.max(1, Math.abs(expected));
    return err <= bound ? null : `${path}: got ${actual}, expected ${expected} (|Δ| = ${err.toExponential(3)} > ${bound.toExponential(3)})`;
  }
  if (!isArrayLike(actual)) return `${path}: expected an array of length ${expected.length}, got ${String(actual)}`;
  if (actual.length !== expected.length) return `${path}: length ${actual.length}, expected ${expected.length}`;
  for (let i = 0; i < expected.length; i++) {
    const w = worst((actual as ArrayLike<unknown>)[i], (expected as ArrayLike<Nested>)[i]!, tol, `${path}[${i}]`);
    if (w) return w;
  }
  return null;
}

/**
 * Asserts that `actual` matches `expected` (a number or nested arrays of numbers) entry by
 * entry within `tol · max(1, |expected|)`. The message names the first offending entry.
 */
export function expectClose(actual: unknown, expected: Nested, tol = TOL, label = "value"): void {
  const w = worst(actual, expected, tol, label);
  if (w) throw new Error(w);
}

/** Largest absolute entry-wise difference between two equally shaped nested arrays. */
export function maxDiff(a: Nested, b: Nested): number {
  if (typeof a === "number" || a === null) return Math.abs((a ?? NaN) - (b as number));
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, maxDiff((a as ArrayLike<Nested>)[i]!, (b as ArrayLike<Nested>)[i]!));
  return m;
}

/** Euclidean distance between two points. */
export function dist(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += (a[i]! - b[i]!) ** 2;
  return Math.sqrt(s);
}

/** A rational written "p/q" or "p" as a number. */
export function rational(text: string): number {
  const [p, q] = text.split("/");
  return q === undefined ? Number(p) : Number(p) / Number(q);
}

/** Evaluates `[1 u … uⁿ] · B · controls` directly (the Curve.segmentAt invariant), independent of the library's evaluator. */
export function evalBasis(basis: readonly (readonly number[])[], controls: readonly (readonly number[])[], u: number): number[] {
  const dim = controls[0]!.length;
  const out = new Array<number>(dim).fill(0);
  for (let r = 0; r < basis.length; r++) {
    const ur = u ** r;
    for (let i = 0; i < controls.length; i++) {
      const w = ur * basis[r]![i]!;
      for (let c = 0; c < dim; c++) out[c]! += w * controls[i]![c]!;
    }
  }
  return out;
}

/** Power coefficients a = B · p of a segment (row r multiplies u^r). */
export function coefficients(basis: readonly (readonly number[])[], controls: readonly (readonly number[])[]): number[][] {
  const dim = controls[0]!.length;
  return basis.map((row) => {
    const a = new Array<number>(dim).fill(0);
    row.forEach((w, i) => controls[i]!.forEach((x, c) => (a[c]! += w * x)));
    return a;
  });
}

/** Evenly spaced values lo … hi, `n` of them (n ≥ 2). */
export function linspace(lo: number, hi: number, n: number): number[] {
  return Array.from({ length: n }, (_, i) => (i === n - 1 ? hi : lo + ((hi - lo) * i) / (n - 1)));
}
