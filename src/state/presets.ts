/**
 * Scenes that bring the tutorial's figures and exercises to life. Each preset is a complete
 * scene plus a few sentences on what to notice, reachable from the app's Presets menu.
 */
import { makeCurveState, makeScene, type Scene } from "./scene.js";

export interface Preset {
  /** Stable id, used in URLs (`preset` field) and the embed's `preset` attribute. */
  readonly id: string;
  /** Menu title, e.g. "Figure 6 — cardinal splines under several tensions". */
  readonly title: string;
  /** Where in the tutorial, e.g. "§5.3". */
  readonly section: string;
  /** Two or three sentences on what to notice. */
  readonly notes: string;
  /** Menu group. */
  readonly group: "Figures" | "Exercises" | "Ideas";
  readonly scene: () => Scene;
}

const S = [
  [1, 1], [2.5, 4.5], [4.5, 5], [6, 2], [8, 1.5], [9, 4.5],
] as [number, number][];

export const PRESETS: readonly Preset[] = [
  {
    id: "fig5-cardinal-segment",
    title: "Figure 5 — one cardinal segment",
    section: "§5.3",
    group: "Figures",
    notes:
      "A cardinal segment runs from its second control point to its third. The first and fourth points only set the tangents at the ends, scaled by (1 − tension)/2.",
    scene: () =>
      makeScene([makeCurveState("cardinal", [[1, 1], [3, 5], [7, 5], [9, 1]], { ends: "none" })], {
        preset: "fig5-cardinal-segment",
        panels: ["blending", "matrix"],
      }),
  },
  {
    id: "three-of-four",
    title: "§5 — three of four properties",
    section: "§5",
    group: "Ideas",
    notes: "Placeholder",
    scene: () =>
      makeScene(
        [
          makeCurveState("bspline", S, { bsplineEnds: "clamped" }),
          makeCurveState("cardinal", S),
          makeCurveState("naturalSpline", S),
        ],
        { preset: "three-of-four" },
      ),
  },
];

/** The preset with this id, or undefined. */
export function findPreset(id: string): Preset | undefined {
  return PRESETS.find((p) => p.id === id);
}
