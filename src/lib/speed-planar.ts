/**
 * The speed |f′(u)| of planar segments of degree ≤ 3, and its integral (tutorial §1.1), by
 * Gauss–Legendre rules of an order chosen per piece (gauss.ts).
 *
 * With f′ = (x′, y′) the speed is |D(u)| for the complex polynomial D = x′ + i·y′, at most
 * quadratic, so it is analytic except at D's roots (and their conjugates), found in closed
 * form. A root on the parameter interval is a cusp; the segment is cut there, and on either
 * side the speed is analytic again (|D| = ±(u − r)·|rest|). Every other root bounds the
 * Bernstein ellipse of an interval, and so fixes the order of rule that reaches the tolerance;
 * an interval whose nearest root is too close even for the largest order is split towards it.
 *
 * Nothing is stored per segment but its length (and the pieces of the rare segment that is
 * cut or split): large typed arrays are slow to allocate, and a segment's data is cheap to
 * recompute. Partial lengths reuse the data of the last segment asked about, since sampling
 * by length visits the segments in order.
 */
import type { PolyCurve } from "./polynomial.js";
import { newtonInvert, type SegmentSpeeds } from "./speed-general.js";
import { GAUSS_LAST, GAUSS_MIN_AXIS, ellipseAxis, gaussRules, orderFor, type GaussRule } from "./gauss.js";

/** Roots closer to the real axis than this (in u) are cusps when they lie on [0, 1]. */
const REAL = 1e-9;

const UNSPLIT = Object.freeze([0, 1]);

/** Whether the planar path applies to a curve. */
export function isPlanarCubic(c: PolyCurve): boolean {
  return c.dimension <= 2 && c.degree <= 3 && !c.bern;
}

/** The ellipse axis of [a, b] through (zr, zi) (see gauss.ts), Infinity for NaN: no root. */
function axisOf(zr: number, zi: number, a: number, b: number): number {
  return zr !== zr ? Infinity : ellipseAxis(zr, zi, a, b);
}

/**
 * The first pass over planar cubic segments: the rule for each (−1: the careful path) and the
 * number of segments per rule, counted in start[k + 2]. The smaller ellipse axis of [0, 1]
 * through the two roots of D decides. It is near 1 when a root lies on or near [0, 1] (a
 * cusp), and NaN for a missing root (a degenerate segment); both go the careful way. The
 * minimum is taken as (p + q − |p − q|)/2: a mispredicted branch costs more than the arithmetic.
 */
function firstPass(coef: Float64Array, n: number, order: Int8Array, start: Int32Array): void {
  for (let s = 0; s < n; s++) {
    const b = 8 * s;
    const ar = coef[b + 2]!, ai = coef[b + 3]!, br = 2 * coef[b + 4]!, bi = 2 * coef[b + 5]!, cr = 3 * coef[b + 6]!, ci = 3 * coef[b + 7]!;
    const f = sizeOf(ar, ai, br, bi, cr, ci);
    quadraticRoots(f * ar, f * ai, f * br, f * bi, f * cr, f * ci, found);
    const e1 = ellipseAxis(found[0]!, found[1]!, 0, 1), e2 = ellipseAxis(found[2]!, found[3]!, 0, 1);
    const k = orderFor(0.5 * (e1 + e2 - Math.abs(e1 - e2)));
    order[s] = k;
    start[k + 2]!++;
  }
}

/**
 * The second pass: each rule's segments in a loop of their own, so that the inner loop runs
 * the same number of times throughout a group (group g = k + 1 holds rule k; index[start[g − 1]
 * … start[g] − 1] are its segments). Group 0, the careful path, is done by the caller.
 */
function secondPass(coef: Float64Array, index: Int32Array, start: Int32Array, rules: readonly GaussRule[], length: Float64Array): void {
  let j = start[0]!;
  for (let g = 1; g + 1 < start.length; g++) {
    const end = start[g]!;
    const rule = rules[g - 1]!;
    const xs = rule.x, ws = rule.w, m = xs.length;
    for (; j < end; j++) {
      const s = index[j]!, b = 8 * s;
      const x0 = coef[b + 2]!, y0 = coef[b + 3]!, x1 = 2 * coef[b + 4]!, y1 = 2 * coef[b + 5]!, x2 = 3 * coef[b + 6]!, y2 = 3 * coef[b + 7]!;
      let sum = 0;
      for (let i = 0; i < m; i++) {
        const u = xs[i]!;
        const dx = (x2 * u + x1) * u + x0, dy = (y2 * u + y1) * u + y0;
        sum += ws[i]! * Math.sqrt(dx * dx + dy * dy);
      }
      length[s] = sum;
    }
  }
}

/**
 * The roots of D(u) = A + B u + C u² (complex coefficients) into out as [re, im, re, im]:
 * Q = −(B + S)/2 with S = ±√(B² − 4AC) of the sign that adds to B (so nothing cancels),
 * z₁ = Q/C, z₂ = A/Q. A root that does not exist (C = 0, or Q = 0) comes out NaN or infinite.
 * No branches: the signs are chosen by multiplication, since this runs once per segment and a
 * mispredicted branch costs more than all of the arithmetic; small enough to be inlined, so
 * that its arguments are not boxed. Callers scale D to size 1 first (see sizeOf): the roots do
 * not change, and the products here then neither overflow nor underflow at any scale.
 */
function quadraticRoots(ar: number, ai: number, br: number, bi: number, cr: number, ci: number, out: Float64Array): void {
  const dr = br * br - bi * bi - 4 * (ar * cr - ai * ci);
  const di = 2 * br * bi - 4 * (ar * ci + ai * cr);
  // √(dr + i·di) = (sr, si): both parts from the modulus, si with the sign of di.
  const m = Math.sqrt(dr * dr + di * di);
  const sr = Math.sqrt(0.5 * (m + dr));
  const si = (di >= 0 ? 1 : -1) * Math.sqrt(0.5 * (m - dr));
  const flip = br * sr + bi * si >= 0 ? 1 : -1;
  const qr = -0.5 * (br + flip * sr), qi = -0.5 * (bi + flip * si);
  const f1 = 1 / (cr * cr + ci * ci), f2 = 1 / (qr * qr + qi * qi);
  out[0] = (qr * cr + qi * ci) * f1; // Q / C
  out[1] = (qi * cr - qr * ci) * f1;
  out[2] = (ar * qr + ai * qi) * f2; // A / Q
  out[3] = (ai * qr - ar * qi) * f2;
}

/** 1/(the sum of the magnitudes of D's coefficients); Infinity for D ≡ 0, whose roots then come out NaN. */
function sizeOf(ar: number, ai: number, br: number, bi: number, cr: number, ci: number): number {
  return 1 / (Math.abs(ar) + Math.abs(ai) + Math.abs(br) + Math.abs(bi) + Math.abs(cr) + Math.abs(ci));
}

/** Whether a root (re, im) lies on [0, 1] up to REAL: a cusp, not a singularity. */
function onInterval(re: number, im: number): boolean {
  return Math.abs(im) <= REAL && re >= -REAL && re <= 1 + REAL;
}

/** A lower bound on the distance from (re, im) to [0, 1], Infinity for NaN (no root). */
function nearBelow(re: number, im: number): number {
  if (re !== re) return Infinity;
  return Math.max(re < 0 ? -re : re > 1 ? re - 1 : 0, Math.abs(im));
}

/** An axis beyond which the cheap bound is used as it is: three nodes or fewer suffice there. */
const CHEAP_ENOUGH = 50;

// Scratch space for the constructor's passes, grown as needed and never shrunk (allocating
// large typed arrays on every call costs more than the integrals).
let orderOf = new Int8Array(1024);
let bySize = new Int32Array(1024);
let lengthOf = new Float64Array(1024);
const groupStart = new Int32Array(GAUSS_LAST + 3);
const found = new Float64Array(4);

export class PlanarSpeeds implements SegmentSpeeds {
  readonly #coef: Float64Array;
  readonly #dim: number;
  readonly #stride: number;
  readonly cumulative: number[];
  /** Piece boundaries (0 … 1) of the segments that are more than one piece. */
  readonly #split = new Map<number, Float64Array>();
  readonly #rules: readonly GaussRule[] = gaussRules();

  // The segment at hand: f′(u) = (x0 + x1 u + x2 u², y0 + y1 u + y2 u²), its singular roots
  // (NaN where there is none) and its cusps inside (0, 1) (2 where there is none).
  #seg = -1;
  #x0 = 0; #x1 = 0; #x2 = 0; #y0 = 0; #y1 = 0; #y2 = 0;
  #r0 = NaN; #i0 = NaN; #r1 = NaN; #i1 = NaN;
  #cut0 = 2; #cut1 = 2;
  /** Its piece boundaries if it has more than one piece. */
  #bounds: Float64Array | null = null;
  /** A lower bound on the distance from its roots to [0, 1] (Infinity without roots). */
  #near = Infinity;

  constructor(c: PolyCurve) {
    const coef = c.coef, dim = c.dimension;
    this.#coef = coef;
    this.#dim = dim;
    this.#stride = (c.degree + 1) * dim;
    const n = c.segments;
    const cumulative = new Array<number>(n + 1);
    cumulative[0] = 0;
    let total = 0;
    if (dim === 2 && c.degree === 3) {
      this.#cubics(n, cumulative);
    } else {
      for (let s = 0; s < n; s++) {
        total += this.#whole(s);
        cumulative[s + 1] = total;
      }
    }
    this.cumulative = cumulative;
  }

  /**
   * The lengths of planar cubic segments, in passes: first the rule for each segment from
   * its roots (−1: a cusp or a close root, for the careful path), then the integrals with the
   * segments grouped by rule, so that every loop in a group runs the same number of times,
   * then the running sum. Each segment's root finding is a chain of square roots and
   * divisions; in a pass of its own, consecutive chains overlap in the processor.
   */
  #cubics(n: number, cumulative: number[]): void {
    const coef = this.#coef;
    if (orderOf.length < n) {
      orderOf = new Int8Array(2 * n);
      bySize = new Int32Array(2 * n);
      lengthOf = new Float64Array(2 * n);
    }
    const order = orderOf, index = bySize, length = lengthOf, start = groupStart;
    start.fill(0);
    firstPass(coef, n, order, start);
    // Group g = k + 1 holds the segments of rule k (group 0: the careful path).
    for (let g = 1; g < start.length; g++) start[g]! += start[g - 1]!;
    for (let s = 0; s < n; s++) index[start[order[s]! + 1]!++] = s;
    for (let j = 0; j < start[0]!; j++) length[index[j]!] = this.#whole(index[j]!);
    secondPass(coef, index, start, this.#rules, length);
    let total = 0;
    for (let s = 0; s < n; s++) {
      total += length[s]!;
      cumulative[s + 1] = total;
    }
  }

  /**
   * Makes segment s the one at hand: f′ from the power coefficients, and the roots of
   * D = x′ + i·y′. Roots on [0, 1] are cusps; the others are kept.
   */
  #load(s: number): void {
    if (this.#seg === s) return;
    this.#seg = s;
    const coef = this.#coef, dim = this.#dim, base = s * this.#stride;
    const deg = this.#stride / dim - 1;
    // Coefficients of f′ (a missing degree or coordinate contributes 0).
    const ar = deg >= 1 ? coef[base + dim]! : 0, br = deg >= 2 ? 2 * coef[base + 2 * dim]! : 0, cr = deg >= 3 ? 3 * coef[base + 3 * dim]! : 0;
    const ai = dim === 2 && deg >= 1 ? coef[base + dim + 1]! : 0;
    const bi = dim === 2 && deg >= 2 ? 2 * coef[base + 2 * dim + 1]! : 0;
    const ci = dim === 2 && deg >= 3 ? 3 * coef[base + 3 * dim + 1]! : 0;
    this.#x0 = ar; this.#x1 = br; this.#x2 = cr;
    this.#y0 = ai; this.#y1 = bi; this.#y2 = ci;
    const f = sizeOf(ar, ai, br, bi, cr, ci);
    quadraticRoots(f * ar, f * ai, f * br, f * bi, f * cr, f * ci, found);
    this.#r0 = this.#i0 = this.#r1 = this.#i1 = NaN;
    this.#cut0 = this.#cut1 = 2;
    this.#root(found[0]!, found[1]!);
    this.#root(found[2]!, found[3]!);
    this.#bounds = this.#split.get(s) ?? null;
    this.#near = Math.min(nearBelow(this.#r0, this.#i0), nearBelow(this.#r1, this.#i1));
  }

  /** Files a root of D: a cusp if it lies on [0, 1], else a singularity of the speed. */
  #root(re: number, im: number): void {
    if (!(Math.abs(re) < Infinity && Math.abs(im) < Infinity)) return; // also NaN: no root
    if (onInterval(re, im)) {
      // |D| = |u − re|·|rest| is analytic on either side.
      if (re > REAL && re < 1 - REAL) {
        if (re < this.#cut0) {
          this.#cut1 = this.#cut0;
          this.#cut0 = re;
        } else this.#cut1 = re;
      }
      return;
    }
    if (this.#r0 !== this.#r0) {
      this.#r0 = re;
      this.#i0 = im;
    } else {
      this.#r1 = re;
      this.#i1 = im;
    }
  }

  /** The axis of the ellipse of [a, b] that the segment at hand's roots allow. */
  #axis(a: number, b: number): number {
    return Math.min(axisOf(this.#r0, this.#i0, a, b), axisOf(this.#r1, this.#i1, a, b));
  }

  /**
   * The same for a part [a, b] of a piece, first by a cheaper bound: every root is at least
   * `near` from [a, b], so the distance sum over the width is at least 2·near/(b − a). Newton
   * steps integrate over ever shorter intervals, for which that already allows the smallest rules.
   */
  #partAxis(a: number, b: number): number {
    const cheap = (2 * this.#near) / (b - a);
    return cheap >= CHEAP_ENOUGH ? cheap : this.#axis(a, b);
  }

  /** The length of segment s, and its pieces if it needs more than one. */
  #whole(s: number): number {
    this.#load(s);
    if (this.#cut0 > 1) {
      const axis = this.#axis(0, 1);
      if (axis >= GAUSS_MIN_AXIS) return this.#integrate(orderFor(axis), 0, 1);
    }
    const bounds = [0];
    let a = 0, total = 0;
    for (const b of [this.#cut0, this.#cut1, 1]) {
      if (!(b > a && b <= 1)) continue;
      total += this.#refine(a, b, 0, bounds);
      a = b;
    }
    this.#bounds = new Float64Array(bounds);
    this.#split.set(s, this.#bounds);
    return total;
  }

  /**
   * Appends the right ends of the pieces of [a, b] and returns their length: the whole
   * interval if some order suffices, else split at the nearest root's real part when it is
   * well inside, or in half (so that pieces shrink geometrically towards a root near an end).
   */
  #refine(a: number, b: number, depth: number, out: number[]): number {
    const axis = this.#axis(a, b);
    if (axis >= GAUSS_MIN_AXIS || depth >= 60) {
      out.push(b);
      return this.#integrate(orderFor(axis), a, b);
    }
    const at = axisOf(this.#r1, this.#i1, a, b) < axisOf(this.#r0, this.#i0, a, b) ? this.#r1 : this.#r0;
    const w = b - a;
    const m = at > a + 0.25 * w && at < b - 0.25 * w ? at : a + 0.5 * w;
    return this.#refine(a, m, depth + 1, out) + this.#refine(m, b, depth + 1, out);
  }

  /** Gauss–Legendre rule GAUSS_ORDERS[k] (the largest if k < 0) on [a, b], for the segment at hand. */
  #integrate(k: number, a: number, b: number): number {
    const rule = this.#rules[k < 0 ? GAUSS_LAST : k]!;
    const x0 = this.#x0, x1 = this.#x1, x2 = this.#x2, y0 = this.#y0, y1 = this.#y1, y2 = this.#y2;
    const h = b - a;
    const xs = rule.x, ws = rule.w, n = xs.length;
    let sum = 0;
    for (let i = 0; i < n; i++) {
      const u = a + h * xs[i]!;
      const dx = (x2 * u + x1) * u + x0, dy = (y2 * u + y1) * u + y0;
      sum += ws[i]! * Math.sqrt(dx * dx + dy * dy);
    }
    return sum * h;
  }

  speed(s: number, u: number): number {
    this.#load(s);
    const dx = (this.#x2 * u + this.#x1) * u + this.#x0;
    const dy = (this.#y2 * u + this.#y1) * u + this.#y0;
    return Math.sqrt(dx * dx + dy * dy);
  }

  /**
   * newtonInvert's iteration written out for a segment of one piece (the common case), so
   * that the speed and the integrals inline and nothing is boxed between steps.
   */
  invert(s: number, target: number, u0: number, l0: number, segLen: number, rel: number): number {
    this.#load(s);
    if (this.#bounds) return newtonInvert(this, s, target, u0, l0, segLen, rel);
    const x0 = this.#x0, x1 = this.#x1, x2 = this.#x2, y0 = this.#y0, y1 = this.#y1, y2 = this.#y2;
    let lo = u0, hi = 1;
    let u = u0, l = l0;
    const tol = rel * Math.max(segLen, 1e-300);
    for (let i = 0; i < 100; i++) {
      const err = l - target;
      if (err > 0) hi = u;
      else lo = u;
      if (Math.abs(err) <= tol || hi - lo <= 1e-15) break;
      const dx = (x2 * u + x1) * u + x0, dy = (y2 * u + y1) * u + y0;
      const v = Math.sqrt(dx * dx + dy * dy);
      let next = v > 0 ? u - err / v : NaN;
      if (!(next > lo && next < hi)) {
        next = i === 0 && segLen > l0 ? u0 + ((target - l0) / (segLen - l0)) * (1 - u0) : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      }
      if (next > u) l += this.#integrate(orderFor(this.#partAxis(u, next)), u, next);
      else l -= this.#integrate(orderFor(this.#partAxis(next, u)), next, u);
      u = next;
    }
    return u;
  }

  cuts(s: number): ArrayLike<number> {
    this.#load(s);
    return this.#bounds ?? UNSPLIT;
  }

  length(s: number, a: number, b: number): number {
    this.#load(s);
    const bounds = this.#bounds;
    if (!bounds) return this.#integrate(orderFor(this.#partAxis(a, b)), a, b);
    let total = 0;
    for (let i = 0; i + 1 < bounds.length; i++) {
      const lo = Math.max(a, bounds[i]!), hi = Math.min(b, bounds[i + 1]!);
      if (hi > lo) total += this.#integrate(orderFor(this.#partAxis(lo, hi)), lo, hi);
    }
    return total;
  }
}
