/**
 * Shared types and the conventions every file of the library follows.
 *
 * - Points and vectors are plain arrays of any dimension: `[x, y]`, `[x, y, z]`.
 * - Matrices are `number[][]`, row-major, in the tutorial's orientation: `B[r][i]`
 *   multiplies `u^r` and control `p_i`, so `f(u) = [1 u u² … uⁿ] · B · p` (power vector
 *   ascending, as in Sections 3–5 of the tutorial; its §6.3.1 B-spline matrix is written for
 *   the descending vector `[u³ u² u 1]`, see `reverseRows` in constraints.ts).
 * - `t` is a curve's own parameter, `u ∈ [0, 1]` a segment's local parameter
 *   (`u = (t − t0) / (t1 − t0)`), `s` arc length.
 * - B-spline order `d` = degree + 1, as in the tutorial. Cardinal tension 0 = Catmull-Rom.
 * - Every domain is closed at its right end: at a joint a curve uses the segment to the
 *   right, at the end of its domain the last (non-empty) segment.
 */

/** A point or a vector: `[x, y]`, `[x, y, z]`, … */
export type Point = readonly number[];

/** A dense row-major matrix. */
export type Matrix = readonly (readonly number[])[];

/** One constraint row of Section 3: "the `derivative`-th derivative of f at `u` is control i". */
export interface Constraint {
  readonly u: number;
  /** Order of the derivative; 0 (the default) means the position itself. */
  readonly derivative?: number;
}

/** What `Curve.segmentAt` reports: the polynomial piece under a parameter value. */
export interface Segment {
  /** Index of the segment among the curve's non-empty segments. */
  readonly index: number;
  readonly t0: number;
  readonly t1: number;
  /** The basis matrix the evaluator uses for this segment, `(degree + 1) × controls.length`. */
  readonly basis: number[][];
  /** The control vector `basis` multiplies: points, tangents scaled to u, … */
  readonly controls: number[][];
}

/**
 * A piecewise polynomial parametric curve. Values are immutable; every factory returns a
 * new one.
 *
 * Invariant: `point(t) = [1 u … uⁿ] · basis · controls` for `segmentAt(t)`, with
 * `u = (t − t0) / (t1 − t0)`.
 */
export interface Curve {
  /** The parameter range `[t_start, t_end]`, both ends included. */
  readonly domain: readonly [number, number];
  /** Parameters where segments meet, both ends of the domain included. */
  readonly joints: readonly number[];
  /** Polynomial degree of every segment. */
  readonly degree: number;
  /** Dimension of the points (2 for `[x, y]`). */
  readonly dimension: number;
  /**
   * How many inputs the curve blends: its control points, and for Hermite-like families
   * the tangents (and other vectors) after them, in the order the factory documents.
   */
  readonly controlCount: number;
  point(t: number): number[];
  /** d^order f / dt^order at t; order defaults to 1. */
  derivative(t: number, order?: number): number[];
  segmentAt(t: number): Segment;
  /**
   * The blending function of each input at t (Section 3.4 extended to the whole curve):
   * `point(t) = Σ_j weights(t)[j] · input_j`. With `derivative` > 0, the derivative of the
   * blending functions with respect to t.
   */
  weights(t: number, derivative?: number): Float64Array;
}

/** Something to draw into: a canvas 2D context satisfies it, so does an SVG path builder. */
export interface PathSink {
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number): void;
}
