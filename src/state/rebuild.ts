/**
 * Rebuilding a curve after its points moved, without running its family's construction
 * again. Every windowed segment says which curve input each of its controls is and by what
 * factor (`controls[a] = scale[a] · input[inputIds[a]]`, PolyCurve's PieceSpec), so when only
 * positions changed and the basis matrices do not depend on positions, the new curve is the
 * old segments with new controls. A drag of one point of a 1000-point B-spline then costs
 * one pass over the coefficients instead of a new knot-span analysis.
 */
import { BERNSTEIN_ABOVE, PolyCurve, type PieceSpec } from "../lib/polynomial.js";
import { phantomPoints, type Built } from "./build.js";
import type { CurveState, Vec } from "./scene.js";

/** Fields other than the points that every family reads: any change forces a full build. */
const SETTINGS: readonly (keyof CurveState)[] = [
  "family", "tension", "alpha", "ends", "tcb", "degree", "order", "bsplineEnds", "knots", "tangents",
  "velocity", "acceleration", "naturalEnds", "spacing", "constraints",
];

/** Whether the family's basis matrices depend only on the point count (not on positions). */
function positionFree(s: CurveState): boolean {
  switch (s.family) {
    case "polyline":
    case "cardinal":
    case "kochanekBartels":
    case "bezier":
    case "bezierSpline":
    case "bspline":
    case "hermite":
      return true;
    case "catmullRom":
      return s.alpha === 0;
    default:
      // The lab's rows and the global families (natural spline and chain, midpoint chain) go the long way.
      return false;
  }
}

/** The curve inputs the windows index: the points (then Hermite's tangents), with §6.3 way 2's phantom points around them. */
function inputs(s: CurveState): readonly Vec[] {
  if (s.family === "hermite") return [...s.points, ...s.points.map((_, i) => s.tangents[i] ?? ([1, 0] as Vec))];
  if (s.family === "bspline" && s.bsplineEnds === "extra") {
    const { before, after } = phantomPoints(s.points, s.order);
    return [...before, ...s.points, ...after];
  }
  return s.points;
}

/**
 * The build of `next` derived from `prev`'s build, when `next` differs from `prev` only in
 * the positions of its points; null when that shortcut does not apply (the caller then
 * builds from scratch).
 */
export function rebuildMoved(prev: CurveState, prevBuilt: Built, next: CurveState): Built | null {
  if (!prevBuilt.ok || !(prevBuilt.curve instanceof PolyCurve)) return null;
  if (prev.points.length !== next.points.length || !positionFree(next)) return null;
  // Hermite tangents are inputs like the points, so they may change too.
  for (const k of SETTINGS) if (prev[k] !== next[k] && !(k === "tangents" && next.family === "hermite")) return null;
  const old = prevBuilt.curve;
  // A high-degree B-spline carries blossom values for its Bernstein evaluation, not its controls.
  if (old.degree > BERNSTEIN_ABOVE && old.bern && next.family === "bspline") return null;
  const input = inputs(next);
  const before = inputs(prev);
  // Which inputs moved: only the segments that use one get new controls.
  const moved = new Uint8Array(input.length);
  for (let i = 0; i < input.length; i++) {
    const p = input[i]!, q = before[i]!;
    if (!Number.isFinite(p[0]) || !Number.isFinite(p[1])) return null;
    if (p !== q && (p[0] !== q[0] || p[1] !== q[1])) moved[i] = 1;
  }
  const pieces: PieceSpec[] = [];
  for (const p of old.pieces) {
    const w = p.inputIds;
    if (!w) return null;
    if (!w.some((j) => moved[j] === 1)) {
      pieces.push(p);
      continue;
    }
    const controls = w.map((j, a) => {
      const q = input[j];
      const f = p.scale ? p.scale[a]! : 1;
      return q ? [f * q[0], f * q[1]] : [NaN, NaN];
    });
    pieces.push({ ...p, controls, ...(p.bezier ? { bezier: controls } : {}) });
  }
  try {
    const curve = new PolyCurve({ pieces, degree: old.degree, dimension: old.dimension, controlCount: old.controlCount });
    const phantoms = next.family === "bspline" && next.bsplineEnds === "extra" ? input.filter((_, i) => i < next.order - 1 || i >= next.order - 1 + next.points.length) : prevBuilt.phantoms;
    return { ok: true, curve, knots: prevBuilt.knots, phantoms: phantoms.map((q) => [q[0], q[1]] as Vec) };
  } catch {
    return null;
  }
}
