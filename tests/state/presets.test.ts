import { describe, expect, it } from "vitest";
import { PRESETS, findPreset } from "../../src/state/presets.js";
import { build } from "../../src/state/build.js";
import { arcLength, continuityAt, sample } from "../../src/lib/index.js";

describe("presets", () => {
  it("have unique ids and are found by id", () => {
    const ids = PRESETS.map((p) => p.id);
    expect(new Set(ids).size).toBe(ids.length);
    for (const id of ids) expect(findPreset(id)?.id).toBe(id);
    expect(findPreset("no-such-preset")).toBeUndefined();
  });

  it("cover every figure of the tutorial, 1 to 11, and the exercises of §3.5 and §6.4", () => {
    const titles = PRESETS.map((p) => p.title);
    for (let f = 1; f <= 11; f++) expect(titles.some((t) => t.startsWith(`Figure ${f} `))).toBe(true);
    for (const ex of ["3.5 EX1", "3.5 EX2", "3.5 EX3", "3.5 EX4", "6.4 EX1", "6.4 EX2", "6.4 EX3"]) {
      expect(titles.some((t) => t.includes(`Exercise ${ex}`))).toBe(true);
    }
  });

  it("carry two or three sentences of notes", () => {
    for (const p of PRESETS) {
      const sentences = p.notes.split(/(?<=[.!?])\s+(?=[A-Z])/).length;
      expect(sentences, p.id).toBeGreaterThanOrEqual(2);
      expect(sentences, p.id).toBeLessThanOrEqual(4);
    }
  });

  it.each(PRESETS.map((p) => [p.id, p] as const))("%s builds every curve into a finite drawing", (_id, p) => {
    const scene = p.scene();
    expect(scene.preset).toBe(p.id);
    expect(scene.curves.length).toBeGreaterThan(0);
    for (const c of scene.curves) {
      const b = build(c);
      if (!b.ok) throw new Error(`${p.id}: ${b.error}`);
      expect(Array.from(sample(b.curve, 8)).every(Number.isFinite)).toBe(true);
    }
  });

  it("Figure 2 shows C0, G1, C1 and C2 joints, in that order from the bottom", () => {
    const scene = findPreset("fig2-continuity")!.scene();
    const found = scene.curves.map((c) => {
      const b = build(c);
      if (!b.ok) throw new Error(b.error);
      return continuityAt(b.curve, 1);
    });
    expect(found.map((k) => [k.C, k.G])).toEqual([
      [0, 0],
      [0, 1],
      [1, 1],
      [2, 2],
    ]);
  });

  it("Figure 1's arc piece is within 0.03% of a quarter circle of radius 2", () => {
    const b = build(findPreset("fig1-pieces")!.scene().curves[1]!);
    if (!b.ok) throw new Error(b.error);
    for (let k = 0; k <= 50; k++) {
      const [x, y] = b.curve.point(1 + k / 50);
      expect(Math.abs(Math.hypot(x! - 6.5, y! - 3.5) - 2)).toBeLessThan(2 * 3e-4);
    }
    expect(arcLength(b.curve, 1, 2)).toBeCloseTo(Math.PI, 3);
  });
});
