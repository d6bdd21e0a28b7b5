/**
 * The speed |f′(u)| of any polynomial segment and its integral (tutorial §1.1): the general
 * path, for curves the planar one (speed-planar.ts) does not cover — 3-D and higher, degree
 * above 3, curves evaluated in Bernstein form.
 *
 * The speed is √q with q = |f′|² a polynomial; its square root is smooth except where q
 * touches 0 (a cusp), so each segment is split at the roots of q′ in (0, 1), which include
 * every cusp, and each piece is integrated by globally adaptive Gauss–Kronrod (7, 15) until
 * the Kronrod–Gauss differences are negligible.
 */
import type { PolyCurve } from "./polynomial.js";
import { rootsIn } from "./roots.js";

/** Per-curve access to the speed and its integral, segment by segment (local u ∈ [0, 1]). */
export interface SegmentSpeeds {
  /** |f′(u)| of segment s (d/du, not d/dt). */
  speed(s: number, u: number): number;
  /** ∫_a^b |f′(u)| du within segment s, 0 ≤ a ≤ b ≤ 1. */
  length(s: number, a: number, b: number): number;
  /** cumulative[k] = length of segments 0 … k−1; cumulative[segments] = total. */
  readonly cumulative: ArrayLike<number>;
  /**
   * The u in segment s at which ∫₀ᵘ|f′| = target, given a u0 ≤ the solution whose length l0
   * is known, to rel·segLen in length (segLen: the segment's length).
   */
  invert(s: number, target: number, u0: number, l0: number, segLen: number, rel: number): number;
  /** 0, the interior points where segment s's integration is split (cusps among them), 1. */
  cuts(s: number): ArrayLike<number>;
}

/**
 * Solves L(u) = target within segment s for u, where L(u) = ∫₀ᵘ|f′| and L(u0) = l0 is known
 * for a starting u0 ≤ the solution. Newton's method on L with the speed as derivative, the
 * first step taken from the known point (so it needs no integral) and each later step
 * integrating only from the previous iterate; kept inside a shrinking bracket, bisecting when
 * a step would leave it (cusps, flat speed).
 */
export function newtonInvert(sp: SegmentSpeeds, s: number, target: number, u0: number, l0: number, segLen: number, rel: number): number {
  let u = u0, l = l0;
  const tol = rel * Math.max(segLen, 1e-300);
  // 1. Step over whole pieces between split points first. At a cusp the speed vanishes, so
  //    L(u) − s is flat there and a length tolerance says little about u (δu ~ √δL); the
  //    split points are known exactly, so a target that falls on one is answered by it, and
  //    every other target is solved within one smooth piece.
  const cuts = sp.cuts(s);
  let hi = 1, hiLen = segLen;
  for (let k = 0; k < cuts.length; k++) {
    const c = cuts[k]!;
    if (c <= u || c >= 1) continue;
    const lc = l + sp.length(s, u, c);
    if (Math.abs(lc - target) <= tol) return c;
    if (lc > target) {
      hi = c;
      hiLen = lc;
      break;
    }
    u = c;
    l = lc;
  }
  // 2. Newton inside the piece [u, hi], in a shrinking bracket.
  let lo = u;
  const start = u, startLen = l, end = hi;
  for (let i = 0; i < 100; i++) {
    const err = l - target;
    if (err > 0) hi = u;
    else lo = u;
    if (Math.abs(err) <= tol || hi - lo <= 1e-15) break;
    const v = sp.speed(s, u);
    let next = v > 0 ? u - err / v : NaN;
    if (!(next > lo && next < hi)) {
      // No usable Newton step: first assume the speed is even over the piece; later, bisect.
      next = i === 0 && hiLen > startLen ? start + ((target - startLen) / (hiLen - startLen)) * (end - start) : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    }
    l += next > u ? sp.length(s, u, next) : -sp.length(s, next, u);
    u = next;
  }
  return u;
}

// Gauss–Kronrod 15-point nodes on [−1, 1] (positive half) and weights; the 7-point Gauss
// rule uses every other node.
const XK = [0.991455371120812639206854697526329, 0.949107912342758524526189684047851, 0.864864423359769072789712788640926, 0.741531185599394439863864773280788, 0.586087235467691130294144845693013, 0.405845151377397166906606412076961, 0.207784955007898467600689403773245, 0];
const WK = [0.022935322010529224963732008058970, 0.063092092629978553290700663189204, 0.104790010322250183839876322541518, 0.140653259715525918745189590510238, 0.169004726639267902826583426598550, 0.190350578064785409913256402421014, 0.204432940075298892414161999234649, 0.209482141084727828012999174891714];
const WG = [0.129484966168869693270611432679082, 0.279705391489276667901467771423780, 0.381830050505118944950369775488975, 0.417959183673469387755102040816327];

/** Relative accuracy asked of each piece; the Kronrod estimate is far better than its error bound. */
const REL = 1e-13;

/** How many intervals one piece may be cut into before its estimate is taken as it stands. */
const MAX_INTERVALS = 200;

export class GeneralSpeeds implements SegmentSpeeds {
  readonly #curve: PolyCurve;
  /** f′ per segment in the power basis: d[r·dim + c] multiplies u^r in coordinate c. */
  readonly #d: Float64Array[] = [];
  /** 0, the critical points of q = |f′|² in (0, 1), 1, per segment. */
  readonly #cuts: number[][] = [];
  readonly #scratch: number[];
  readonly cumulative: number[];

  cuts(s: number): ArrayLike<number> {
    return this.#cuts[s]!;
  }

  constructor(c: PolyCurve) {
    this.#curve = c;
    const n = c.degree, dim = c.dimension;
    this.#scratch = new Array<number>(dim);
    for (let s = 0; s < c.segments; s++) {
      const base = s * (n + 1) * dim;
      const d = new Float64Array(Math.max(1, n) * dim);
      for (let r = 1; r <= n; r++) for (let k = 0; k < dim; k++) d[(r - 1) * dim + k] = r * c.coef[base + r * dim + k]!;
      // q = Σ over coordinates of f′², for its critical points (which include every cusp).
      const q = new Array<number>(Math.max(1, 2 * n - 1)).fill(0);
      for (let k = 0; k < dim; k++) {
        for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) q[i + j]! += d[i * dim + k]! * d[j * dim + k]!;
      }
      const dq: number[] = [];
      for (let r = 1; r < q.length; r++) dq.push(r * q[r]!);
      const roots = dq.length > 1 ? rootsIn(dq, 0, 1).filter((x) => x > 1e-12 && x < 1 - 1e-12) : [];
      this.#d.push(d);
      this.#cuts.push([0, ...roots, 1]);
    }
    this.cumulative = [0];
    for (let s = 0; s < c.segments; s++) this.cumulative.push(this.cumulative[s]! + this.length(s, 0, 1));
  }

  speed(s: number, u: number): number {
    const c = this.#curve;
    const dim = c.dimension;
    if (c.bern) {
      const v = c.evalLocal(s, u, 1, this.#scratch);
      let s2 = 0;
      for (let k = 0; k < dim; k++) s2 += v[k]! * v[k]!;
      return Math.sqrt(s2);
    }
    // Each coordinate of f′ by Horner, then the norm: no cancellation near a cusp, unlike
    // evaluating q = |f′|² from its expanded coefficients.
    const d = this.#d[s]!;
    const rows = d.length / dim;
    let s2 = 0;
    for (let k = 0; k < dim; k++) {
      let v = 0;
      for (let r = rows - 1; r >= 0; r--) v = v * u + d[r * dim + k]!;
      s2 += v * v;
    }
    return Math.sqrt(s2);
  }

  invert(s: number, target: number, u0: number, l0: number, segLen: number, rel: number): number {
    return newtonInvert(this, s, target, u0, l0, segLen, rel);
  }

  length(s: number, a: number, b: number): number {
    const cuts = this.#cuts[s]!;
    let total = 0;
    for (let i = 0; i + 1 < cuts.length; i++) {
      const lo = Math.max(a, cuts[i]!), hi = Math.min(b, cuts[i + 1]!);
      if (hi > lo) total += this.#adaptive(s, lo, hi);
    }
    return total;
  }

  /** GK(7,15) on [a, b]: [Kronrod estimate, |Kronrod − Gauss|]. */
  #gk15(s: number, a: number, b: number): [number, number] {
    const c = 0.5 * (a + b), h = 0.5 * (b - a);
    const f0 = this.speed(s, c);
    let k = WK[7]! * f0;
    let g = WG[3]! * f0;
    for (let i = 0; i < 7; i++) {
      const fx = this.speed(s, c - h * XK[i]!) + this.speed(s, c + h * XK[i]!);
      k += WK[i]! * fx;
      if (i % 2 === 1) g += WG[(i - 1) / 2]! * fx;
    }
    return [k * h, Math.abs((k - g) * h)];
  }

  /**
   * Globally adaptive integration of a smooth piece: keep bisecting the interval with the
   * largest error estimate until the estimates add up to REL of the total. The number of
   * intervals is capped, so rounding noise in the speed (which no subdivision removes)
   * cannot make the work grow without bound.
   */
  #adaptive(s: number, a: number, b: number): number {
    const [k0, e0] = this.#gk15(s, a, b);
    const lo = [a], hi = [b], val = [k0], err = [e0];
    let total = k0, error = e0;
    while (error > REL * Math.abs(total) && lo.length < MAX_INTERVALS) {
      let w = 0;
      for (let i = 1; i < err.length; i++) if (err[i]! > err[w]!) w = i;
      const x = lo[w]!, z = hi[w]!, m = 0.5 * (x + z);
      if (!(m > x && m < z)) break; // no room left to split
      const [k1, e1] = this.#gk15(s, x, m);
      const [k2, e2] = this.#gk15(s, m, z);
      total += k1 + k2 - val[w]!;
      error += e1 + e2 - err[w]!;
      hi[w] = m;
      val[w] = k1;
      err[w] = e1;
      lo.push(m);
      hi.push(z);
      val.push(k2);
      err.push(e2);
    }
    // Sum afresh: the running total carries the rounding of every update.
    let sum = 0;
    for (const v of val) sum += v;
    return sum;
  }
}
