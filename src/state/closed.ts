/** Which curve states close on themselves. */
import type { CurveState } from "./scene.js";

/** Whether a curve closes on itself (its polygon is drawn closed, its seam gets a continuity label). */
export function isClosed(c: CurveState): boolean {
  switch (c.family) {
    case "cardinal":
    case "catmullRom":
    case "kochanekBartels":
      return c.ends === "closed";
    case "bspline":
      return c.bsplineEnds === "closed";
    case "naturalSpline":
      return c.naturalEnds === "closed";
    default:
      return false;
  }
}
