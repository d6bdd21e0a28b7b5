/**
 * Hostile scene texts at the codec and repair level, the same payloads the end-to-end tests
 * (e2e/hostile.spec.ts) send through the app's link, the element's attribute and files:
 * prototype keys, markup, very deep JSON, very long text. Each gives a message or a repaired
 * scene, quickly, and leaves Object.prototype as it was.
 */
import { afterEach, describe, expect, it } from "vitest";
import { LIMITS, decodeState, encodeState, makeCurveState as C, makeScene as S, repairScene } from "../../src/state/index.js";
import { readSceneFile } from "../../src/ui/files.js";

const MARKUP = `<img src=x onerror="window.__pwned=1"><script>window.__pwned=2</script>`;
const bezier = { family: "bezier", points: [[0, 0], [1, 2], [3, 2], [4, 0]] };

afterEach(() => {
  for (const k of ["polluted", "tension", "zoom"]) expect(k in ({} as object), `Object.prototype.${k}`).toBe(false);
});

/** Runs `f`, failing when it takes longer than `ms`. */
function quick<T>(ms: number, f: () => T): T {
  const t0 = performance.now();
  const out = f();
  expect(performance.now() - t0).toBeLessThan(ms);
  return out;
}

describe("links with prototype keys", () => {
  it.each(["1.__proto__", "1.constructor", "1.prototype", "#1.__proto__~~", "1.00__proto__"])("%s is refused as damaged, with a reason", (text) => {
    const r = decodeState(text);
    expect(r).toEqual({ ok: false, error: expect.stringMatching(/damaged.*check code.*no curve/) });
  });

  it("a damaged link that still holds a curve opens, with the check-code warning", () => {
    const good = encodeState(S([C("bezier", [[0, 0], [1, 2], [3, 2], [4, 0]])]));
    const r = decodeState(`${good.slice(0, 2)}zz${good.slice(4)}`);
    expect(r.ok).toBe(true);
    expect(r.ok && r.warnings[0]).toMatch(/check code/);
    expect(r.ok && r.scene.curves.length).toBe(1);
  });

  it("a link with no curve and a matching check code is still a scene (the empty one)", () => {
    const empty = encodeState(S([]));
    expect(decodeState(empty)).toEqual({ ok: true, scene: S([]), warnings: [] });
  });

  it("a link of many empty curve sections is refused, not read as an empty scene", () => {
    const r = quick(2000, () => decodeState(`1.${"~".repeat(LIMITS.hash - 2)}`));
    expect(r.ok).toBe(false);
  });
});

describe("links with markup", () => {
  it("markup, raw or %-escaped, is refused and quoted only by its first offending character", () => {
    for (const text of [`1.00${MARKUP}`, `1.00${encodeURIComponent(MARKUP)}`, `1.00~c0.0N${encodeURIComponent(MARKUP)}`]) {
      const r = decodeState(text);
      expect(r.ok).toBe(false);
      expect(!r.ok && r.error).toMatch(/cannot be in a scene, "<"/);
    }
  });
});

describe("very long links", () => {
  it("10 MB of text is refused before it is read", () => {
    const text = `1.${"a".repeat(10 * 1024 * 1024)}`;
    const r = quick(500, () => decodeState(text));
    expect(r).toEqual({ ok: false, error: expect.stringMatching(/too long.*at most 500000/) });
  });
});

describe("JSON files", () => {
  it("prototype keys at every level are ignored with a warning that names them, and pollute nothing", () => {
    const json = JSON.stringify({
      curves: [{ ...bezier, constructor: { prototype: { polluted: 1 } } }],
      constructor: { prototype: { polluted: 1 } },
      prototype: { polluted: 1 },
      view: { x: 1, y: 2, zoom: 80 },
    }).replace('"curves":[{', '"curves":[{"__proto__":{"tension":5},').replace('"view":{', '"view":{"__proto__":{"zoom":5},').replace(/^\{/, '{"__proto__":{"polluted":1},');
    const r = readSceneFile(json);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.warnings).toEqual(['Scene: ignored unknown fields "__proto__", "constructor", "prototype".', 'Curve 1: ignored unknown fields "__proto__", "constructor".']);
    expect(Object.getPrototypeOf(r.scene)).toBe(Object.prototype);
    expect(Object.keys(r.scene).sort()).toEqual(Object.keys(S([])).sort());
    expect(r.scene.view).toEqual({ x: 1, y: 2, zoom: 80 });
    expect(r.scene.curves[0]!.tension).toBe(0);
  });

  it("an object whose prototype was set by a __proto__ key gives nothing through it", () => {
    const value = { curves: [] } as Record<string, unknown>;
    Object.setPrototypeOf(value, { selected: 3, view: { zoom: 7 }, curves: [bezier] });
    const r = repairScene(value);
    expect(r.ok && r.scene).toEqual(S([]));
  });

  it("markup in names and values is dropped or quoted in short, as text for the page", () => {
    const r = readSceneFile(JSON.stringify({ curves: [{ ...bezier, color: MARKUP }, { family: MARKUP, points: [] }], preset: MARKUP, [MARKUP]: 1 }));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.scene.preset).toBeNull();
    expect(r.scene.curves.map((c) => c.color)).toEqual([""]);
    expect(JSON.stringify(r.scene)).not.toMatch(/[<>]/);
    for (const w of r.warnings) expect(w.length).toBeLessThan(200);
  });

  const deep = (n: number) => `${"[".repeat(n)}${"]".repeat(n)}`;
  const deepObject = (n: number) => `${'{"a":'.repeat(n)}1${"}".repeat(n)}`;
  it.each([
    ["an unknown field", `{"curves":[],"x":${deep(100_000)}}`],
    ["a curve's points", `{"curves":[{"family":"bezier","points":${deep(100_000)}}]}`],
    ["a curve's colour", `{"curves":[${JSON.stringify(bezier).replace(/}$/, `,"color":${deep(100_000)}}`)}]}`],
    ["the view", `{"curves":[],"view":${deepObject(100_000)}}`],
  ])("JSON nested 100 000 levels deep in %s is read quickly, without a crash", (_, text) => {
    const r = quick(3000, () => readSceneFile(text));
    expect(r.ok).toBe(true);
    expect(r.ok && repairScene(r.scene)).toEqual({ ok: true, scene: r.ok && r.scene, warnings: [] });
  });

  it("JSON nested 100 000 levels deep as the list of curves is refused: no curve can be read from it", () => {
    const r = quick(3000, () => readSceneFile(`{"curves":${deep(100_000)}}`));
    expect(r).toEqual({ ok: false, error: "The file's one curve could not be read (Curve 1 is a list, not an object; it was left out)." });
  });

  it("a 10 MB file is refused before it is parsed", () => {
    const text = JSON.stringify({ curves: [], note: "x".repeat(10 * 1024 * 1024) });
    const r = quick(500, () => readSceneFile(text));
    expect(r).toEqual({ ok: false, error: expect.stringMatching(/too large/) });
  });
});
