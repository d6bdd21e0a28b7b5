/**
 * Curves and their controls on the editor canvas: the curve itself (the library's exact
 * drawPath), the control polygon, control points, vector handles, and the moving point with
 * its tangent.
 */
import { drawPath, type Curve } from "../lib/index.js";
import type { PolyCurve } from "../lib/polynomial.js";
import { screenTransform, toScreen, worldTransform, type Viewport } from "./viewport.js";

export interface Stroke {
  readonly color: string;
  /** CSS pixels. */
  readonly width: number;
  readonly dash?: readonly number[];
  readonly alpha?: number;
}

function stroke(ctx: CanvasRenderingContext2D, vp: Viewport, s: Stroke): void {
  screenTransform(ctx, vp);
  ctx.strokeStyle = s.color;
  ctx.lineWidth = s.width;
  ctx.lineJoin = "round";
  ctx.lineCap = "round";
  ctx.setLineDash(s.dash ?? []);
  ctx.globalAlpha = s.alpha ?? 1;
  ctx.stroke();
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);
}

/**
 * The whole curve as one path: cubic and lower segments are exact Bézier pieces, higher
 * degrees are approximated to a quarter of a pixel.
 */
export function drawCurve(ctx: CanvasRenderingContext2D, vp: Viewport, curve: Curve, s: Stroke): void {
  worldTransform(ctx, vp);
  ctx.beginPath();
  drawPath(curve, ctx, { tolerance: 0.25 / vp.zoom });
  stroke(ctx, vp, s);
}

/** Only the listed segments (for the locality highlight), sampled at about 4 px. */
export function drawSegments(ctx: CanvasRenderingContext2D, vp: Viewport, curve: PolyCurve, segments: readonly number[], s: Stroke): void {
  screenTransform(ctx, vp);
  ctx.beginPath();
  const p = [0, 0];
  for (const seg of segments) {
    if (seg < 0 || seg >= curve.segments) continue;
    curve.evalLocal(seg, 0, 0, p, 0);
    const [ax, ay] = toScreen(vp, p[0]!, p[1]!);
    curve.evalLocal(seg, 1, 0, p, 0);
    const [bx, by] = toScreen(vp, p[0]!, p[1]!);
    const n = Math.min(256, Math.max(8, Math.ceil(Math.hypot(bx - ax, by - ay) / 4)));
    for (let k = 0; k <= n; k++) {
      curve.evalLocal(seg, k / n, 0, p, 0);
      const [sx, sy] = toScreen(vp, p[0]!, p[1]!);
      if (k === 0) ctx.moveTo(sx, sy);
      else ctx.lineTo(sx, sy);
    }
  }
  stroke(ctx, vp, s);
}

/** A polyline through points (the control polygon, or a construction level). */
export function drawPolyline(ctx: CanvasRenderingContext2D, vp: Viewport, points: readonly (readonly number[])[], s: Stroke, closed = false): void {
  screenTransform(ctx, vp);
  ctx.beginPath();
  points.forEach((q, i) => {
    const [sx, sy] = toScreen(vp, q[0]!, q[1]!);
    if (i === 0) ctx.moveTo(sx, sy);
    else ctx.lineTo(sx, sy);
  });
  if (closed && points.length > 2) ctx.closePath();
  stroke(ctx, vp, s);
}

export interface PointStyle {
  /** Fill colour of point i. */
  readonly fill: (i: number) => string;
  readonly outline: string;
  /** Radius in CSS pixels. */
  readonly radius: number;
  /** Hollow markers (phantom points, the other curves' points). */
  readonly hollow?: boolean;
}

/**
 * Control points as discs. With many points, discs of one colour go into one path, so a
 * thousand points cost a handful of fills.
 */
export function drawPoints(ctx: CanvasRenderingContext2D, vp: Viewport, points: readonly (readonly number[])[], style: PointStyle): void {
  screenTransform(ctx, vp);
  const r = style.radius;
  const groups = new Map<string, number[]>();
  for (let i = 0; i < points.length; i++) {
    const c = style.fill(i);
    let g = groups.get(c);
    if (!g) groups.set(c, (g = []));
    g.push(i);
  }
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = style.outline;
  for (const [color, idx] of groups) {
    ctx.beginPath();
    for (const i of idx) {
      const q = points[i]!;
      const [sx, sy] = toScreen(vp, q[0]!, q[1]!);
      if (sx < -r || sy < -r || sx > vp.width + r || sy > vp.height + r) continue;
      ctx.moveTo(sx + r, sy);
      ctx.arc(sx, sy, r, 0, 2 * Math.PI);
    }
    if (style.hollow) {
      ctx.strokeStyle = color;
      ctx.stroke();
    } else {
      ctx.fillStyle = color;
      ctx.fill();
      ctx.strokeStyle = style.outline;
      ctx.stroke();
    }
  }
}

/** A ring around one point: the selected or hovered one. */
export function drawRing(ctx: CanvasRenderingContext2D, vp: Viewport, q: readonly number[], radius: number, color: string, width = 2): void {
  screenTransform(ctx, vp);
  const [sx, sy] = toScreen(vp, q[0]!, q[1]!);
  ctx.beginPath();
  ctx.arc(sx, sy, radius, 0, 2 * Math.PI);
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.stroke();
}

/** An arrow from `from` to `to` (world units), for tangents and vector handles. */
export function drawArrow(ctx: CanvasRenderingContext2D, vp: Viewport, from: readonly number[], to: readonly number[], s: Stroke, head = 8): void {
  screenTransform(ctx, vp);
  const [ax, ay] = toScreen(vp, from[0]!, from[1]!);
  const [bx, by] = toScreen(vp, to[0]!, to[1]!);
  const len = Math.hypot(bx - ax, by - ay);
  ctx.beginPath();
  ctx.moveTo(ax, ay);
  ctx.lineTo(bx, by);
  if (len > 2) {
    const ux = (bx - ax) / len, uy = (by - ay) / len;
    const h = Math.min(head, len / 2);
    ctx.moveTo(bx - h * ux + 0.5 * h * uy, by - h * uy - 0.5 * h * ux);
    ctx.lineTo(bx, by);
    ctx.lineTo(bx - h * ux - 0.5 * h * uy, by - h * uy + 0.5 * h * ux);
  }
  stroke(ctx, vp, s);
}

const widths = new Map<string, number>();

/** Text next to a world point, on a background pill so it reads over curves and grid. */
export function drawLabel(
  ctx: CanvasRenderingContext2D,
  vp: Viewport,
  q: readonly number[],
  text: string,
  o: { color: string; background: string; font: string; dx?: number; dy?: number },
): void {
  screenTransform(ctx, vp);
  const [sx, sy] = toScreen(vp, q[0]!, q[1]!);
  ctx.font = o.font;
  const wk = `${o.font}|${text}`;
  let tw = widths.get(wk);
  if (tw === undefined) {
    tw = ctx.measureText(text).width;
    if (widths.size < 512) widths.set(wk, tw);
  }
  const w = tw + 8;
  const x = sx + (o.dx ?? 0) - w / 2, y = sy + (o.dy ?? 0) - 9;
  ctx.globalAlpha = 0.85;
  ctx.fillStyle = o.background;
  ctx.beginPath();
  ctx.roundRect(x, y, w, 18, 4);
  ctx.fill();
  ctx.globalAlpha = 1;
  ctx.fillStyle = o.color;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.fillText(text, x + w / 2, y + 9.5);
}
