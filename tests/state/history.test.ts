import { describe, expect, it } from "vitest";
import { canRedo, canUndo, commit, createHistory, HISTORY_LIMIT, redo, replace, seal, undo } from "../../src/state/history.js";
import { movePoint, setT, setView, updateCurve } from "../../src/state/actions.js";
import { makeCurveState, makeScene } from "../../src/state/scene.js";

const base = () => makeScene([makeCurveState("catmullRom", [[0, 0], [1, 2], [3, 3], [4, 0]])]);

describe("history", () => {
  it("undo restores the exact previous scene, redo the exact next one", () => {
    const s0 = base();
    let h = createHistory(s0);
    const s1 = movePoint(s0, 0, 1, [1.5, 2.5]);
    h = commit(h, s1);
    h = commit(h, updateCurve(h.present, 0, { alpha: 0.5 }));
    const s2 = h.present;
    h = undo(h);
    expect(h.present).toEqual(s1);
    h = undo(h);
    expect(h.present).toEqual(s0);
    expect(canUndo(h)).toBe(false);
    h = redo(h);
    expect(h.present).toEqual(s1);
    h = redo(h);
    expect(h.present).toEqual(s2);
    expect(canRedo(h)).toBe(false);
  });

  it("merges commits that share a key into one step (a drag), and seal ends the merge", () => {
    const s0 = base();
    let h = createHistory(s0);
    for (let k = 1; k <= 5; k++) h = commit(h, movePoint(h.present, 0, 2, [3 + k / 10, 3]), { key: "drag:1" });
    expect(h.past.length).toBe(1);
    h = seal(h);
    h = commit(h, movePoint(h.present, 0, 2, [9, 9]), { key: "drag:1" });
    expect(h.past.length).toBe(2);
    h = undo(undo(h));
    expect(h.present.curves[0]!.points[2]).toEqual([3, 3]);
  });

  it("a commit of the same scene object is not a step", () => {
    const h = createHistory(base());
    expect(commit(h, h.present)).toBe(h);
  });

  it("view and parameter changes are not steps, and undo keeps them", () => {
    const s0 = base();
    let h = createHistory(s0);
    h = commit(h, movePoint(s0, 0, 0, [-1, -1]));
    h = replace(h, setView(setT(h.present, 0.9), { x: 40, y: 2, zoom: 10 }));
    expect(h.past.length).toBe(1);
    h = undo(h);
    expect(h.present.curves[0]!.points[0]).toEqual([0, 0]);
    expect(h.present.t).toBe(0.9);
    expect(h.present.view).toEqual({ x: 40, y: 2, zoom: 10 });
  });

  it("a whole-scene commit (a preset) is undone in full, display fields included", () => {
    const s0 = base();
    let h = createHistory(s0);
    const other = makeScene([makeCurveState("bspline", [[0, 0], [1, 1], [2, 0], [3, 1]])], { t: 0.1, view: { x: 1, y: 1, zoom: 99 } });
    h = commit(h, other, { whole: true });
    h = undo(h);
    expect(h.present).toEqual(s0);
    h = redo(h);
    expect(h.present).toEqual(other);
  });

  it("a new edit after undo drops the redo branch", () => {
    let h = createHistory(base());
    h = commit(h, movePoint(h.present, 0, 0, [5, 5]));
    h = undo(h);
    h = commit(h, movePoint(h.present, 0, 1, [7, 7]));
    expect(canRedo(h)).toBe(false);
    expect(h.present.curves[0]!.points[0]).toEqual([0, 0]);
  });

  it(`keeps at most ${HISTORY_LIMIT} steps, dropping the oldest`, () => {
    let h = createHistory(base());
    for (let k = 0; k < HISTORY_LIMIT + 20; k++) h = commit(h, movePoint(h.present, 0, 0, [k, 0]));
    expect(h.past.length).toBe(HISTORY_LIMIT);
    expect(h.past[0]!.scene.curves[0]!.points[0]).toEqual([19, 0]);
  });

  it("undo brings back the selection each restored scene had", () => {
    const s0 = base();
    let h = createHistory(s0);
    const s1 = { ...s0, curves: [...s0.curves, makeCurveState("polyline", [[0, 0], [1, 1], [2, 2], [3, 3], [4, 4]])] };
    h = commit(h, s1);
    h = replace(h, { ...h.present, selected: 1, selectedPoint: 4 });
    h = commit(h, movePoint(h.present, 1, 4, [5, 5]));
    h = undo(h);
    expect([h.present.selected, h.present.selectedPoint]).toEqual([1, 4]);
    expect(h.present.curves[1]!.points[4]).toEqual([4, 4]);
    h = undo(h);
    expect(h.present.curves.length).toBe(1);
    expect(h.present.selected).toBe(0);
  });
});
