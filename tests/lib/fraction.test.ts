/**
 * The exact-fraction display helper: `fraction` recovers the short rational behind a double,
 * `formatEntry` prints matrix entries the way the tutorial does (1/6, −1/2, 2/3).
 */
import { describe, expect, it } from "vitest";
import { basisMatrix, formatEntry, fraction, inverse, spanBasis } from "../../src/lib/index.js";
import { fixture } from "./helpers.js";

describe("fraction", () => {
  it.each<[number, number, number]>([
    [1 / 6, 1, 6],
    [-0.5, -1, 2],
    [2 / 3, 2, 3],
    [-11 / 2, -11, 2],
    [27 / 2, 27, 2],
    [4, 4, 1],
    [-3, -3, 1],
    [0.1 + 0.2, 3, 10],
    [1 / 9999, 1, 9999],
    [355 / 113, 355, 113],
  ])("%f → %i/%i", (x, p, q) => {
    expect(fraction(x)).toEqual({ numerator: p, denominator: q });
  });

  it("0 and −0 are 0/1 (no negative zero numerator)", () => {
    expect(fraction(0)).toEqual({ numerator: 0, denominator: 1 });
    const z = fraction(-0)!;
    expect(Object.is(z.numerator, -0)).toBe(false);
    expect(z.denominator).toBe(1);
  });

  it("absorbs the rounding of a computed inverse (a few ulps off 1/6)", () => {
    const x = 1 / 6 + 3e-16;
    expect(x).not.toBe(1 / 6);
    expect(fraction(x)).toEqual({ numerator: 1, denominator: 6 });
  });

  it.each<[string, number]>([
    ["√2", Math.SQRT2],
    ["π", Math.PI],
    ["0.1234567", 0.1234567],
    ["1/3 + 1e-10", 1 / 3 + 1e-10],
    ["1/10007 (denominator above the limit)", 1 / 10007],
    ["NaN", NaN],
    ["Infinity", Infinity],
  ])("%s has no short fraction", (_, x) => {
    expect(fraction(x)).toBeNull();
  });

  it("respects maxDenominator and tolerance", () => {
    expect(fraction(1 / 10007, 20000)).toEqual({ numerator: 1, denominator: 10007 });
    expect(fraction(355 / 113, 100)).toBeNull();
    expect(fraction(0.3333, 10000, 1e-3)).toEqual({ numerator: 1, denominator: 3 });
  });
});

describe("formatEntry", () => {
  it.each<[number, string]>([
    [1 / 6, "1/6"],
    [-0.5, "−1/2"],
    [2 / 3, "2/3"],
    [-1 / 6, "−1/6"],
    [3, "3"],
    [-3, "−3"],
    [0, "0"],
    [-0, "0"],
    [Math.SQRT2, "1.414"],
    [-Math.PI, "−3.142"],
    [0.123456789, "0.1235"],
    [Infinity, "Infinity"],
    [NaN, "NaN"],
  ])("%f → %s", (x, text) => {
    expect(formatEntry(x)).toBe(text);
  });

  it("uses the true minus sign, never a hyphen", () => {
    for (const x of [-0.5, -2, -Math.E, -1 / 7]) expect(formatEntry(x)).not.toContain("-");
  });

  it("digits sets the significant digits of decimals", () => {
    expect(formatEntry(Math.SQRT2, 2)).toBe("1.4");
    expect(formatEntry(Math.SQRT2, 7)).toBe("1.414214");
  });

  it("prints every exact entry of basis_matrices.json as the reference's rational", () => {
    const cases = fixture("basis_matrices.json").cases.filter((c) => c.B_exact);
    let checked = 0;
    for (const c of cases) {
      c.B.forEach((row: number[], r: number) =>
        row.forEach((x, i) => {
          expect(formatEntry(x), `${c.name} B[${r}][${i}]`).toBe((c.B_exact[r][i] as string).replace("-", "−"));
          checked++;
        }),
      );
    }
    expect(checked).toBeGreaterThan(300);
  });

  it("shows the engine's uniform cubic B-spline matrix in sixths, as the tutorial prints it", () => {
    const B = spanBasis([0, 1, 2, 3, 4, 5, 6, 7], 4, 3);
    expect(B.map((row) => row.map((x) => formatEntry(x)))).toEqual([
      ["1/6", "2/3", "1/6", "0"],
      ["−1/2", "0", "1/2", "0"],
      ["1/2", "−1", "1/2", "0"],
      ["−1/6", "1/2", "−1/2", "1/6"],
    ]);
  });

  it("shows computed inverses exactly: the constraint matrix of positions at thirds", () => {
    const B = basisMatrix([{ u: 0 }, { u: 1 / 3 }, { u: 2 / 3 }, { u: 1 }]);
    expect(B[1]!.map((x) => formatEntry(x))).toEqual(["−11/2", "9", "−9/2", "1"]);
    const C = inverse(B)!;
    expect(C[1]!.map((x) => formatEntry(x))).toEqual(["1", "1/3", "1/9", "1/27"]);
  });
});
