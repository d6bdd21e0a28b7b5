/**
 * Input checks shared by the factories. Bad input is a `TypeError` (wrong kind of value:
 * not an array, not a finite number, mixed dimensions) or a `RangeError` (right kind, wrong
 * amount or place: too few points, a decreasing knot vector, a parameter outside the
 * domain). Every message names the argument and the offending entry.
 */
import type { Point } from "./types.js";

/** Checks that `x` is a finite number; `what` names it in the message. */
export function finite(x: unknown, what: string): number {
  if (typeof x !== "number") {
    throw new TypeError(`${what} must be a number, got ${describe(x)}`);
  }
  if (!Number.isFinite(x)) {
    throw new TypeError(`${what} must be a finite number, got ${x}`);
  }
  return x;
}

/** Checks that `n` is an integer at least `min`. */
export function integer(n: unknown, what: string, min: number): number {
  const v = finite(n, what);
  if (!Number.isInteger(v)) throw new TypeError(`${what} must be an integer, got ${v}`);
  if (v < min) throw new RangeError(`${what} must be at least ${min}, got ${v}`);
  return v;
}

/**
 * Checks an array of points: at least `min` of them, all of one dimension ≥ 1, every
 * coordinate finite. Returns copies, so that later mutation of the caller's arrays cannot
 * change an immutable curve.
 */
export function points(value: unknown, what: string, min: number, family: string): number[][] {
  if (!Array.isArray(value)) {
    throw new TypeError(`${what} must be an array of points, got ${describe(value)}`);
  }
  if (value.length < min) {
    throw new RangeError(
      `${family} needs at least ${min} point${min === 1 ? "" : "s"}, got ${value.length}`,
    );
  }
  let dim = -1;
  const out: number[][] = new Array(value.length);
  for (let i = 0; i < value.length; i++) {
    const p: unknown = value[i];
    if (!Array.isArray(p)) {
      throw new TypeError(`${what}[${i}] must be an array of coordinates, got ${describe(p)}`);
    }
    if (dim === -1) {
      dim = p.length;
      if (dim === 0) throw new TypeError(`${what}[0] has no coordinates`);
    } else if (p.length !== dim) {
      throw new TypeError(
        `${what}[${i}] has ${p.length} coordinates but ${what}[0] has ${dim}; all points need the same dimension`,
      );
    }
    const q = new Array<number>(dim);
    for (let c = 0; c < dim; c++) q[c] = finite(p[c], `${what}[${i}][${c}]`);
    out[i] = q;
  }
  return out;
}

/** Checks a vector of a given dimension. */
export function vector(value: unknown, what: string, dim: number): number[] {
  if (!Array.isArray(value)) throw new TypeError(`${what} must be an array, got ${describe(value)}`);
  if (value.length !== dim) {
    throw new TypeError(`${what} must have ${dim} coordinates like the points, got ${value.length}`);
  }
  return value.map((x, c) => finite(x, `${what}[${c}]`));
}

/** Checks parameters: one per point (or `count`), finite and strictly increasing. */
export function increasing(value: unknown, what: string, count: number): number[] {
  if (!Array.isArray(value)) throw new TypeError(`${what} must be an array of numbers, got ${describe(value)}`);
  if (value.length !== count) {
    throw new RangeError(`${what} must have ${count} entries, got ${value.length}`);
  }
  const out = value.map((x, i) => finite(x, `${what}[${i}]`));
  for (let i = 1; i < out.length; i++) {
    if (!(out[i]! > out[i - 1]!)) {
      throw new RangeError(
        `${what} must be strictly increasing, but ${what}[${i}] = ${out[i]} follows ${out[i - 1]}`,
      );
    }
  }
  return out;
}

/** A per-vertex setting: one number for all, or an array with one entry per vertex. */
export function perVertex(value: unknown, what: string, count: number, fallback: number): number[] {
  if (value === undefined) return new Array<number>(count).fill(fallback);
  if (typeof value === "number") return new Array<number>(count).fill(finite(value, what));
  if (!Array.isArray(value)) throw new TypeError(`${what} must be a number or an array of numbers, got ${describe(value)}`);
  if (value.length !== count) {
    throw new RangeError(`${what} must have one entry per point (${count}), got ${value.length}`);
  }
  return value.map((x, i) => finite(x, `${what}[${i}]`));
}

/** One of a fixed set of strings. */
export function oneOf<T extends string>(value: unknown, what: string, allowed: readonly T[], fallback: T): T {
  if (value === undefined) return fallback;
  if (typeof value === "string" && (allowed as readonly string[]).includes(value)) return value as T;
  throw new RangeError(`${what} must be one of ${allowed.map((a) => `'${a}'`).join(", ")}, got ${describe(value)}`);
}

export function describe(x: unknown): string {
  if (x === null) return "null";
  if (Array.isArray(x)) return `an array of length ${x.length}`;
  if (typeof x === "string") return JSON.stringify(x.length > 40 ? x.slice(0, 40) + "…" : x);
  if (typeof x === "object") return "an object";
  return String(x);
}

/** Euclidean distance between two points of the same dimension. */
export function distance(a: Point, b: Point): number {
  let s = 0;
  for (let c = 0; c < a.length; c++) {
    const d = a[c]! - b[c]!;
    s += d * d;
  }
  return Math.sqrt(s);
}
