/**
 * Gauss–Legendre rules on [0, 1] and the choice of their order from how far the integrand's
 * nearest singularity is, for arc length (tutorial §1.1).
 *
 * If f is analytic inside the Bernstein ellipse E_ρ of [0, 1] (foci 0 and 1, sum of the
 * semi-axes ρ times the half-width), the n-point rule's error falls like ρ^(−2n) (Trefethen,
 * "Is Gauss quadrature better than Clenshaw–Curtis?", SIAM Review 2008). For the speed of a
 * polynomial curve, measured over thousands of random cubic segments, the relative error
 * stayed below 0.2·ρ^(−2n) for every order here, so ρ^(−2n) ≤ tolerance is used as the test.
 * A part of an interval never needs a higher order than the whole: its ellipses lie inside
 * the whole interval's (the Green's function of a smaller set is larger), so ρ only grows.
 */

/** The orders available, ascending: every n from 2 to 48, so that no rule is larger than needed. */
export const GAUSS_ORDERS: readonly number[] = Array.from({ length: 47 }, (_, k) => k + 2);

/** Relative error asked of every rule application. */
export const GAUSS_TOLERANCE = 1e-12;

/**
 * minAxis[k]: the smallest ellipse for which GAUSS_ORDERS[k] meets GAUSS_TOLERANCE, given by
 * its semi-major axis in half-widths of the interval, (ρ + 1/ρ)/2 with ρ = tolerance^(−1/2n).
 */
const minAxis = GAUSS_ORDERS.map((n) => {
  const rho = GAUSS_TOLERANCE ** (-1 / (2 * n));
  return 0.5 * (rho + 1 / rho);
});

/** Index of the largest order, and the ellipse axis below which an interval has to be split instead. */
export const GAUSS_LAST = GAUSS_ORDERS.length - 1;
export const GAUSS_MIN_AXIS = minAxis[GAUSS_LAST]!;

/** The cheapest sufficient rule by a scan of the thresholds. */
function scanOrder(axis: number): number {
  for (let k = 0; k < minAxis.length; k++) if (axis >= minAxis[k]!) return k;
  return -1;
}

/**
 * For axes in [1, 1 + STEPS/PER_UNIT): the rule for the lower end of each step of 1/PER_UNIT,
 * which is sufficient for the whole step. A table lookup instead of a scan: the scan's exit
 * depends on the data and is mispredicted for nearly every segment.
 */
const PER_UNIT = 32;
const STEPS = 96;
const byAxis = Int8Array.from({ length: STEPS }, (_, j) => scanOrder(1 + j / PER_UNIT));

/** Index into GAUSS_ORDERS of a rule that suffices for the axis (the cheapest, up to the table's step), or −1 if none does. */
export function orderFor(axis: number): number {
  const j = (axis - 1) * PER_UNIT;
  return j >= 0 && j < STEPS ? byAxis[j | 0]! : scanOrder(axis); // NaN: the scan gives −1
}

export interface GaussRule {
  /** Nodes in (0, 1), ascending. */
  readonly x: Float64Array;
  readonly w: Float64Array;
}

let rules: GaussRule[] | null = null;

/** Every rule of GAUSS_ORDERS, computed on first use. */
export function gaussRules(): readonly GaussRule[] {
  rules ??= GAUSS_ORDERS.map(gaussLegendre);
  return rules;
}

/** The n-point rule on [0, 1]: Newton's method on the roots of P_n from Tricomi's estimates. */
function gaussLegendre(n: number): GaussRule {
  const x = new Float64Array(n), w = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let z = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    let dp = 1;
    for (let it = 0; it < 100; it++) {
      // P_n(z) and P_n′(z) by the three-term recurrence.
      let p0 = 1, p1 = z;
      for (let j = 2; j <= n; j++) {
        const p2 = ((2 * j - 1) * z * p1 - (j - 1) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      dp = (n * (z * p1 - p0)) / (z * z - 1);
      const dz = p1 / dp;
      z -= dz;
      if (Math.abs(dz) <= 1e-16) break;
    }
    // Map [−1, 1] to [0, 1]: the weights halve.
    x[i] = 0.5 * (1 - z);
    w[i] = 1 / ((1 - z * z) * dp * dp);
  }
  return { x, w };
}

/**
 * The Bernstein ellipse of [a, b] through the point (zr, zi): its semi-major axis in
 * half-widths, (|z − a| + |z − b|)/(b − a) (the foci are a and b). ρ = axis + √(axis² − 1).
 */
export function ellipseAxis(zr: number, zi: number, a: number, b: number): number {
  const ra = Math.sqrt((zr - a) * (zr - a) + zi * zi);
  const rb = Math.sqrt((zr - b) * (zr - b) + zi * zi);
  return (ra + rb) / (b - a);
}
