/**
 * Cubic Hermite splines (tutorial §3.3 and §5.2): each segment is fixed by the positions and
 * first derivatives at its two ends, with the §3.3 basis matrix derived from the constraints
 * f(0), f′(0), f(1), f′(1).
 */
import type { Point } from "../types.js";
import { CONSTRAINTS, familyBasis } from "../constraints.js";
import { copyRows } from "../matrix.js";
import { makeCurve, type PieceSpec, type PolyCurve } from "../polynomial.js";
import { params, points as checkPoints } from "../validate.js";

let hermiteBasisCache: number[][] | null = null;

/**
 * The §3.3 Hermite basis matrix, derived once by the constraint engine.
 * Never throws: the four constraints are fixed and independent.
 */
export function hermiteBasis(): number[][] {
  return copyRows(sharedHermiteBasis());
}

/** Shared, never-mutated copy for the families that build Hermite-form segments. */
export function sharedHermiteBasis(): readonly (readonly number[])[] {
  hermiteBasisCache ??= familyBasis(CONSTRAINTS.hermite);
  return hermiteBasisCache;
}

/**
 * One Hermite-form segment from t0 to t1: controls [p_i, h·m_i, p_{i+1}, h·m_{i+1}], where
 * m are d/dt tangents and h = t1 − t0 turns them into d/du. `inputIds` (optional) names the
 * inputs these controls are.
 */
export function hermitePiece(
  t0: number,
  t1: number,
  p0: readonly number[],
  m0: readonly number[],
  p1: readonly number[],
  m1: readonly number[],
  inputIds?: readonly number[],
): PieceSpec {
  const h = t1 - t0;
  return {
    t0,
    t1,
    basis: sharedHermiteBasis(),
    controls: [p0.slice(), m0.map((x) => x * h), p1.slice(), m1.map((x) => x * h)],
    ...(inputIds ? { inputIds, scale: [1, h, 1, h] } : {}),
  };
}

/**
 * Options of `hermite`.
 */
export interface HermiteOptions {
  /** The parameter of each point, strictly increasing; default 0, 1, 2, … */
  readonly params?: readonly number[];
}

/**
 * A C1 cubic Hermite spline through `points` with the given `tangents` (d/dt at each point).
 * Point i sits at t = params[i]. Inputs for `weights`: the points, then the tangents.
 * @param points - the points the curve passes through, at least 2
 * @param tangents - the derivative d/dt at each point, one per point
 * @param options - `params`: the parameter of each point, strictly increasing (default 0, 1, 2,
 *   …)
 * @throws {TypeError} when `points` is not an array of points with finite coordinates, all of one
 *   dimension (the same for `tangents`)
 * @throws {RangeError} when there are fewer than 2 points, not one tangent per point, or `params`
 *   is not strictly increasing
 */
export function hermite(points: readonly Point[], tangents: readonly Point[], options: HermiteOptions = {}): PolyCurve {
  const pts = checkPoints(points, "points", 2, "a Hermite spline");
  const dim = pts[0]!.length;
  const tan = checkPoints(tangents, "tangents", 0, "a Hermite spline");
  if (tan.length !== pts.length) {
    throw new RangeError(`a Hermite spline needs one tangent per point: ${pts.length} points, ${tan.length} tangents`);
  }
  if (tan[0]!.length !== dim) throw new TypeError(`tangents have ${tan[0]!.length} coordinates but points have ${dim}`);
  const N = pts.length;
  const t = params(options.params, N);
  const pieces: PieceSpec[] = [];
  for (let i = 0; i + 1 < N; i++) {
    pieces.push(hermitePiece(t[i]!, t[i + 1]!, pts[i]!, tan[i]!, pts[i + 1]!, tan[i + 1]!, [i, N + i, i + 1, N + i + 1]));
  }
  return makeCurve(pieces, 3, dim, 2 * N);
}
