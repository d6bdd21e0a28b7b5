/**
 * The machinery shared by the interpolating families whose tangents come from neighbouring
 * points (cardinal §5.3, Catmull-Rom, Kochanek–Bartels): every segment is a Hermite segment
 * whose tangents are linear combinations of a few points, so its basis matrix is the
 * Hermite basis times a "mix" over those points, B = C⁻¹ · mix (Section 3 with
 * controls that enter as combinations). For a uniform cardinal spline this reproduces the
 * tutorial's cardinal matrix exactly.
 */
import type { Point } from "../types.js";
import { composeBasis } from "../constraints.js";
import { zeros } from "../matrix.js";
import { makeCurve, type PieceSpec, type PolyCurve } from "../polynomial.js";
import { distance, finite, oneOf, points as checkPoints } from "../validate.js";
import { sharedHermiteBasis } from "./hermite.js";

/**
 * How the ends are handled: 'none' (the tutorial's construction: the first and last point
 * only shape the end tangents), 'natural' (end segments with f″ = 0 at the first and last
 * point), 'closed' (the curve wraps around).
 */
export type TangentEnds = "none" | "natural" | "closed";
/**
 * Every `TangentEnds` value, for checks and menus: 'none', 'natural' (the default of the tangent
 * splines) and 'closed'.
 */
export const TANGENT_ENDS: readonly TangentEnds[] = ["none", "natural", "closed"];

/** A vector as a linear combination of points: index → weight. */
export type Combo = Map<number, number>;

/** The vertex grid and its spacing, with the 0/0 := 0 convention for coincident points. */
export interface Grid {
  /** t_0 … t_{n−1}, and t_n (the return to vertex 0) when closed. */
  readonly t: readonly number[];
  /** Vertex index modulo n for closed curves. */
  wrap(i: number): number;
  /** t_{i+1} − t_i (indices wrap when closed). */
  span(i: number): number;
  /** v_i = (p_{i+1} − p_i) / (t_{i+1} − t_i) as a combination; 0 when the span is empty. */
  chord(i: number): Combo;
}

/** A rule that gives a tangent (d/dt) at an interior vertex i. */
export type TangentRule = (i: number, grid: Grid) => Combo;

export function add(target: Combo, source: Combo, factor: number): Combo {
  for (const [k, w] of source) target.set(k, (target.get(k) ?? 0) + factor * w);
  return target;
}

/** x·a + y·b as a new combination (a's entries first). */
export function blend(a: Combo, x: number, b: Combo, y: number): Combo {
  return add(add(new Map(), a, x), b, y);
}

/** The vertex grid: t_{i+1} = t_i + |p_{i+1} − p_i|^α (α = 0 gives t_i = i). */
export function makeGrid(pts: readonly Point[], alpha: number, closed: boolean): Grid {
  const n = pts.length;
  const t = [0];
  const last = closed ? n : n - 1;
  for (let i = 0; i < last; i++) {
    const d = distance(pts[i]!, pts[(i + 1) % n]!);
    t.push(t[i]! + (alpha === 0 ? 1 : d ** alpha));
  }
  const wrap = closed ? (i: number) => ((i % n) + n) % n : (i: number) => i;
  const span = (i: number) => {
    if (closed) {
      const k = wrap(i);
      return t[k + 1]! - t[k]!;
    }
    return t[i + 1]! - t[i]!;
  };
  return {
    t,
    wrap,
    span,
    chord(i) {
      const h = span(i);
      const c: Combo = new Map([[wrap(i), 0], [wrap(i + 1), 0]]);
      if (h > 0) {
        c.set(wrap(i + 1), c.get(wrap(i + 1))! + 1 / h);
        c.set(wrap(i), c.get(wrap(i))! - 1 / h);
      }
      return c;
    },
  };
}

/**
 * Builds the curve: one Hermite-form segment per non-empty span, controls = the points it
 * depends on. `family` names the curve in messages; `outgoing` gives the tangent leaving a
 * vertex (it starts segment i → i+1), `incoming` the one arriving (it ends segment i−1 → i).
 */
export function tangentSpline(family: string, points: readonly Point[], endsOption: unknown, alphaOption: number, outgoing: TangentRule, incoming: TangentRule): PolyCurve {
  const ends = oneOf(endsOption, "ends", TANGENT_ENDS, "natural");
  const min = ends === "none" ? 4 : ends === "closed" ? 3 : 2;
  const pts = checkPoints(points, "points", min, `${family} with ends '${ends}'`);
  const alpha = finite(alphaOption, "alpha");
  const grid = makeGrid(pts, alpha, ends === "closed");
  const n = pts.length;
  const H = sharedHermiteBasis();
  const pieces: PieceSpec[] = [];
  const first = ends === "none" ? 1 : 0;
  const last = ends === "none" ? n - 3 : ends === "closed" ? n - 1 : n - 2;
  for (let i = first; i <= last; i++) {
    const h = grid.span(i);
    if (!(h > 0)) continue; // coincident points under α > 0: an empty span is no segment
    const a = grid.wrap(i), b = grid.wrap(i + 1);
    let t0: Combo, t1: Combo;
    if (ends === "natural" && n === 2) {
      // Both ends natural on one segment: the straight line from p0 to p1.
      t0 = grid.chord(0);
      t1 = grid.chord(0);
    } else if (ends === "natural" && i === 0) {
      // f″(0) = 0 with the inner tangent kept: v_0 = (3/2)(p_1 − p_0)/h − v_1/2.
      t1 = incoming(1, grid);
      t0 = blend(grid.chord(0), 1.5, t1, -0.5);
    } else if (ends === "natural" && i === n - 2) {
      t0 = outgoing(n - 2, grid);
      t1 = blend(grid.chord(n - 2), 1.5, t0, -0.5);
    } else {
      t0 = outgoing(a, grid);
      t1 = incoming(b, grid);
    }
    // Every point the segment depends on, in order along the curve from p_{i−1}.
    const keys = new Set<number>([a, b, ...t0.keys(), ...t1.keys()]);
    const offset = (k: number) => (ends === "closed" ? (k - (i - 1) + 2 * n) % n : k);
    const inputIds = [...keys].sort((x, y) => offset(x) - offset(y));
    const col = new Map(inputIds.map((k, j) => [k, j]));
    const row = (c: Combo, f: number) => {
      const r = zeros(inputIds.length);
      for (const [k, w] of c) r[col.get(k)!]! += f * w;
      return r;
    };
    const unit = (k: number) => row(new Map([[k, 1]]), 1);
    // Constraints f(0), f′(0), f(1), f′(1) in u, so the d/dt tangents are scaled by h.
    const mix = [unit(a), row(t0, h), unit(b), row(t1, h)];
    pieces.push({
      t0: grid.t[i]!,
      t1: grid.t[i]! + h,
      basis: composeBasis(H, mix),
      controls: inputIds.map((k) => pts[k]!),
      inputIds,
    });
  }
  if (pieces.length === 0) {
    throw new RangeError(`${family}: all points coincide`);
  }
  return makeCurve(pieces, 3, pts[0]!.length, n);
}
