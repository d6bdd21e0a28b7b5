/**
 * What each input of a curve is, for labels and colours: the library's weights and windows
 * index the curve's inputs (points, then Hermite tangents or the natural chain's start
 * vectors; for B-splines with extra knots, the phantom points come first and last).
 */
import type { CurveState } from "../state/scene.js";
import { controlColor, type Palette } from "../render/palette.js";
import type { InputStyle } from "../render/blending.js";
import { labVectors } from "./handles.js";
import { sub } from "./dom.js";

export type InputKind = "point" | "tangent" | "velocity" | "acceleration" | "phantom" | "vector";

export interface InputInfo {
  readonly kind: InputKind;
  /** The control point it belongs to (its colour), −1 for phantoms. */
  readonly point: number;
  /** Short label as the tutorial writes it: p₃, m₃ (tangent at p₃), f′(0), … */
  readonly label: string;
}

/** Inputs before the user's points (the phantom points of §6.3 way 2). */
export function inputOffset(c: CurveState): number {
  return c.family === "bspline" && c.bsplineEnds === "extra" ? c.order - 1 : 0;
}

export function inputInfo(c: CurveState, input: number): InputInfo {
  const n = c.points.length;
  const off = inputOffset(c);
  if (off > 0) {
    const i = input - off;
    if (i < 0 || i >= n) return { kind: "phantom", point: -1, label: `p${sub(i)}` };
    return { kind: "point", point: i, label: `p${sub(i)}` };
  }
  if (c.family === "hermite" && input >= n) return { kind: "tangent", point: input - n, label: `m${sub(input - n)}` };
  if (c.family === "naturalChain" && input === n) return { kind: "velocity", point: 0, label: "f′(0)" };
  if (c.family === "naturalChain" && input === n + 1) return { kind: "acceleration", point: 0, label: "f″(0)" };
  if (c.family === "constraints" && labVectors(c)[input]) return { kind: "vector", point: input, label: `p${sub(input)}` };
  return { kind: "point", point: input, label: `p${sub(input)}` };
}

/** The plot style of an input: the colour of its point; dashed for vectors, grey for phantoms. */
export function inputStyle(c: CurveState, input: number, pal: Palette): InputStyle {
  const info = inputInfo(c, input);
  if (info.kind === "phantom") return { color: pal.muted, dash: [2, 3], label: info.label };
  const color = controlColor(pal, info.point);
  const dash = info.kind === "point" ? null : info.kind === "acceleration" ? [2, 3] : [6, 3];
  return { color, dash, label: info.label };
}
