/**
 * Arc length (tutorial §1.1). The tutorial's Equation 1 writes s = ∫|f′(v)|² dv; the square
 * is a slip: arc length is the integral of the speed, s = ∫₀ᵘ |f′(v)| dv (∫|f′|² is an energy,
 * and equals s² only at constant speed). This file integrates |f′|.
 *
 * Per segment the speed is √q(u) with q = |f′(u)|² a polynomial. Its square root is smooth
 * except where q touches 0 (a cusp), so each segment is split at the roots of q′ in (0, 1),
 * which include every cusp, and each piece is integrated by adaptive Gauss–Kronrod (7, 15)
 * until the Kronrod–Gauss difference is negligible, or no larger than the rounding noise of
 * the speed itself (where the speed nearly vanishes, at or next to a cusp or a stop, no
 * subdivision can get below that noise, and asking for it would subdivide to the depth limit
 * everywhere). The speed is evaluated as |f′(u)|, not as √q: near a zero of q, q cancels down
 * to noise of order ε·|q|, whose square root (~1e-8) would be far larger. Lengths are memoized
 * per curve value.
 */
import type { Curve } from "./types.js";
import { PolyCurve, toPolyCurve } from "./polynomial.js";
import { rootsIn } from "./roots.js";
import { finite, integer } from "./validate.js";

// Gauss–Kronrod 15-point nodes on [−1, 1] (positive half) and weights; the 7-point Gauss
// rule uses every other node.
const XK = [0.991455371120812639206854697526329, 0.949107912342758524526189684047851, 0.864864423359769072789712788640926, 0.741531185599394439863864773280788, 0.586087235467691130294144845693013, 0.405845151377397166906606412076961, 0.207784955007898467600689403773245, 0];
const WK = [0.022935322010529224963732008058970, 0.063092092629978553290700663189204, 0.104790010322250183839876322541518, 0.140653259715525918745189590510238, 0.169004726639267902826583426598550, 0.190350578064785409913256402421014, 0.204432940075298892414161999234649, 0.209482141084727828012999174891714];
const WG = [0.129484966168869693270611432679082, 0.279705391489276667901467771423780, 0.381830050505118944950369775488975, 0.417959183673469387755102040816327];

/** Per-segment data for length computations: speed² coefficients and split points. */
interface SegmentSpeed {
  /** q(u) = |f′(u)|² up to a constant factor, ascending coefficients (only its critical points are used). */
  readonly q: Float64Array;
  /** The curve and segment whose f′ gives the speed. */
  readonly curve: PolyCurve;
  readonly segment: number;
  readonly scratch: number[];
  /** 0, the critical points of q in (0, 1), 1. */
  readonly cuts: readonly number[];
  /** Bound on the rounding error of the speed per unit of u: an error estimate below noise · width is noise. */
  readonly noise: number;
}

interface LengthTable {
  readonly speeds: SegmentSpeed[];
  /** cumulative[k] = length of segments 0 … k−1; cumulative[segments] = total. */
  readonly cumulative: Float64Array;
}

const tables = new WeakMap<PolyCurve, LengthTable>();

function segmentSpeed(c: PolyCurve, s: number): SegmentSpeed {
  const n = c.degree, dim = c.dimension;
  const base = s * (n + 1) * dim;
  // Evaluating f′ by Horner (or de Casteljau on the hodograph) errs by about 2n·ε times the
  // sum of the magnitudes it combines: the power coefficients r·a_r, or for Bernstein form
  // the hodograph's control points n(b_{i+1} − b_i). Below the normal range every operation
  // may also lose a subnormal ulp.
  let size = 0, big = 0;
  for (let k = 0; k < dim; k++) {
    if (c.bern) for (let i = 0; i < n; i++) size += n * Math.abs(c.bern[base + (i + 1) * dim + k]! - c.bern[base + i * dim + k]!);
    else for (let r = 1; r <= n; r++) size += r * Math.abs(c.coef[base + r * dim + k]!);
    for (let r = 1; r <= n; r++) big = Math.max(big, r * Math.abs(c.coef[base + r * dim + k]!));
  }
  const noise = 32 * Math.max(1, n) * (Number.EPSILON * size + Number.MIN_VALUE);
  // q(u) = |f′(u)|² / big², from f′(u) coefficients d[r] = (r+1) a_{r+1}; scaled so that the
  // products neither underflow nor overflow (the roots of q′ do not depend on the scale).
  const inv = big > 0 ? 1 / big : 1;
  const q = new Float64Array(Math.max(1, 2 * n - 1));
  for (let k = 0; k < dim; k++) {
    for (let i = 1; i <= n; i++) {
      const ai = i * c.coef[base + i * dim + k]! * inv;
      if (ai === 0) continue;
      for (let j = 1; j <= n; j++) q[i - 1 + j - 1]! += ai * j * c.coef[base + j * dim + k]! * inv;
    }
  }
  const dq: number[] = [];
  for (let r = 1; r < q.length; r++) dq.push(r * q[r]!);
  const roots = dq.length > 1 ? rootsIn(dq, 0, 1).filter((x) => x > 1e-12 && x < 1 - 1e-12) : [];
  return { q, cuts: [0, ...roots, 1], curve: c, segment: s, scratch: new Array<number>(dim), noise };
}

/** |f′(u)|, scaled by its largest coordinate so that tiny or huge curves neither underflow nor overflow. */
function speedAt(sp: SegmentSpeed, u: number): number {
  const d = sp.curve.evalLocal(sp.segment, u, 1, sp.scratch);
  let m = 0;
  for (let c = 0; c < d.length; c++) m = Math.max(m, Math.abs(d[c]!));
  if (m === 0) return 0;
  let s2 = 0;
  for (let c = 0; c < d.length; c++) {
    const x = d[c]! / m;
    s2 += x * x;
  }
  return m * Math.sqrt(s2);
}

/** GK(7,15) on [a, b]: [Kronrod estimate, |Kronrod − Gauss|]. */
function gk15(q: SegmentSpeed, a: number, b: number): [number, number] {
  const c = 0.5 * (a + b), h = 0.5 * (b - a);
  const f0 = speedAt(q, c);
  let k = WK[7]! * f0;
  let g = WG[3]! * f0;
  for (let i = 0; i < 7; i++) {
    const fx = speedAt(q, c - h * XK[i]!) + speedAt(q, c + h * XK[i]!);
    k += WK[i]! * fx;
    if (i % 2 === 1) g += WG[(i - 1) / 2]! * fx;
  }
  return [k * h, Math.abs((k - g) * h)];
}

/** Adaptive integral of the speed on [a, b], a smooth piece (no critical point inside). */
function adaptive(q: SegmentSpeed, a: number, b: number, tol: number, depth: number): number {
  const [k, err] = gk15(q, a, b);
  if (err <= tol || err <= q.noise * (b - a) || depth >= 40 || b - a < 1e-15) return k;
  const m = 0.5 * (a + b);
  return adaptive(q, a, m, tol / 2, depth + 1) + adaptive(q, m, b, tol / 2, depth + 1);
}

/** Relative accuracy asked of each piece; the Kronrod estimate is far better than its error bound. */
const REL = 1e-13;

/** ∫_a^b |f′(u)| du within one segment, 0 ≤ a ≤ b ≤ 1. */
function segmentLength(sp: SegmentSpeed, a: number, b: number): number {
  let total = 0;
  const { cuts } = sp;
  const q = sp;
  for (let i = 0; i + 1 < cuts.length; i++) {
    const lo = Math.max(a, cuts[i]!), hi = Math.min(b, cuts[i + 1]!);
    if (hi <= lo) continue;
    const [rough] = gk15(q, lo, hi);
    total += adaptive(q, lo, hi, Math.max(REL * rough, 1e-300), 0);
  }
  return total;
}

function table(c: PolyCurve): LengthTable {
  let t = tables.get(c);
  if (t) return t;
  const n = c.segments;
  const speeds: SegmentSpeed[] = [];
  const cumulative = new Float64Array(n + 1);
  for (let s = 0; s < n; s++) {
    const sp = segmentSpeed(c, s);
    speeds.push(sp);
    cumulative[s + 1] = cumulative[s]! + segmentLength(sp, 0, 1);
  }
  t = { speeds, cumulative };
  tables.set(c, t);
  return t;
}

/**
 * The length of the curve between parameters t0 and t1 (default: the whole domain),
 * ∫|f′(t)| dt, to about 1e-13 relative error (at worst 1e-10 through cusps). t1 < t0 gives
 * the negative length.
 */
export function arcLength(curve: Curve, t0?: number, t1?: number): number {
  const c = toPolyCurve(curve);
  const [d0, d1] = c.domain;
  const a = t0 === undefined ? d0 : finite(t0, "t0");
  const b = t1 === undefined ? d1 : finite(t1, "t1");
  if (b < a) return -arcLength(curve, b, a);
  const tab = table(c);
  if (a === d0 && b === d1) return tab.cumulative[c.segments]!;
  const sa = c.locate(a), sb = c.locate(b);
  const ua = c.local(sa, a), ub = c.local(sb, b);
  if (sa === sb) return segmentLength(tab.speeds[sa]!, ua, ub);
  return (
    segmentLength(tab.speeds[sa]!, ua, 1) +
    (tab.cumulative[sb]! - tab.cumulative[sa + 1]!) +
    segmentLength(tab.speeds[sb]!, 0, ub)
  );
}

/**
 * Solves L(u) = target within segment s for u, where L(u) = ∫₀ᵘ|f′| and L(u0) = l0 is known
 * for a starting u0 ≤ the solution. Newton's method on L with the speed as derivative,
 * kept inside a shrinking bracket, bisecting when a step would leave it (cusps, flat speed).
 */
function invertSegment(sp: SegmentSpeed, target: number, u0: number, l0: number, segLen: number): number {
  let lo = u0, hi = 1;
  let u = u0, l = l0;
  const tol = 1e-14 * Math.max(segLen, 1e-300);
  // First guess: linear in the remaining length.
  if (segLen > l0) {
    const guess = u0 + ((target - l0) / (segLen - l0)) * (1 - u0);
    if (guess > lo && guess < hi) {
      l += segmentLength(sp, u, guess);
      u = guess;
    }
  }
  for (let i = 0; i < 100; i++) {
    const err = l - target;
    if (err > 0) hi = u;
    else lo = u;
    if (Math.abs(err) <= tol || hi - lo <= 1e-15) break;
    const v = speedAt(sp, u);
    let next = v > 0 ? u - err / v : NaN;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    l += next > u ? segmentLength(sp, u, next) : -segmentLength(sp, next, u);
    u = next;
  }
  return u;
}

/**
 * The parameter t at which the arc length from the start of the domain equals s, to about
 * 1e-12 of the domain's width. s outside [0, length] is a RangeError.
 */
export function parameterAtLength(curve: Curve, s: number): number {
  const c = toPolyCurve(curve);
  finite(s, "s");
  const tab = table(c);
  const total = tab.cumulative[c.segments]!;
  const eps = 1e-12 * Math.max(total, 1e-300);
  if (s < -eps || s > total + eps) throw new RangeError(`s = ${s} is outside [0, ${total}], the curve's length`);
  const target = Math.min(Math.max(s, 0), total);
  const k = segmentOfLength(tab.cumulative, target);
  const segLen = tab.cumulative[k + 1]! - tab.cumulative[k]!;
  const u = segLen > 0 ? invertSegment(tab.speeds[k]!, target - tab.cumulative[k]!, 0, 0, segLen) : 0;
  return c.breaks[k]! + u * (c.breaks[k + 1]! - c.breaks[k]!);
}

/** The segment whose cumulative-length range holds s (the last one for s = total). */
function segmentOfLength(cum: Float64Array, s: number): number {
  const n = cum.length - 1;
  let a = 0, z = n; // cum[a] <= s < cum[z]
  if (s >= cum[n]!) {
    let k = n - 1;
    while (k > 0 && cum[k]! >= cum[n]!) k--; // skip trailing zero-length segments
    return k;
  }
  while (z - a > 1) {
    const m = (a + z) >> 1;
    if (cum[m]! <= s) a = m;
    else z = m;
  }
  return a;
}

/**
 * `count` ≥ 2 points at equal arc-length spacing from the start of the curve to its end,
 * interleaved ([x0, y0, x1, y1, …] for 2-D, every coordinate for higher dimensions), into
 * `out` when given (a RangeError if it is too short). Position error ≤ 1e-9 of the length.
 */
export function sampleByLength(curve: Curve, count: number, out?: Float64Array): Float64Array {
  const c = toPolyCurve(curve);
  integer(count, "count", 2);
  const dim = c.dimension;
  const need = count * dim;
  if (out !== undefined && !(out instanceof Float64Array)) throw new TypeError("out must be a Float64Array");
  if (out && out.length < need) throw new RangeError(`out has ${out.length} entries; ${count} points of dimension ${dim} need ${need}`);
  const res = out ?? new Float64Array(need);
  const tab = table(c);
  const total = tab.cumulative[c.segments]!;
  // Walk the segments once: each target starts from the previous solution.
  let k = 0, u = 0, l = 0; // l = length from the start of segment k to u
  for (let i = 0; i < count; i++) {
    const target = i === count - 1 ? total : (total * i) / (count - 1);
    while (k < c.segments - 1 && target >= tab.cumulative[k + 1]!) {
      k++;
      u = 0;
      l = 0;
    }
    const segLen = tab.cumulative[k + 1]! - tab.cumulative[k]!;
    const local = Math.min(target - tab.cumulative[k]!, segLen);
    if (i === count - 1) u = 1;
    else if (segLen > 0 && local > l) {
      const nu = invertSegment(tab.speeds[k]!, local, u, l, segLen);
      u = nu;
      l = local;
    }
    c.evalLocal(k, u, 0, res, i * dim);
  }
  return res;
}
