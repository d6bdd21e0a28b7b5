import { describe, expect, it } from "vitest";
import { decodeState, encodeState, findPreset, makeCurveState as C, makeScene as S } from "../../src/state/index.js";
import { elementSnippet, htmlText, iframeSnippet, sceneTitle } from "../../src/ui/embed-code.js";
import { presets } from "../../src/ui/on-demand.js";

const scene = S([C("catmullRom", [[1, 1], [2.5, 4.5], [4.5, 5], [6, 2]])]);
const state = encodeState(scene);
const base = "https://example.edu/curvelab/";

/** The attributes of the first tag called `name` in an HTML snippet. */
function attrs(html: string, name: string): Record<string, string> {
  const m = new RegExp(`<${name}\\b([^>]*)>`).exec(html);
  if (!m) throw new Error(`no <${name}>`);
  // Values as a browser reads them: character references decoded.
  const decode = (v: string) => v.replace(/&quot;/g, '"').replace(/&lt;/g, "<").replace(/&gt;/g, ">").replace(/&amp;/g, "&");
  return Object.fromEntries([...m[1]!.matchAll(/([\w-]+)(?:="([^"]*)")?/g)].map((a) => [a[1]!, decode(a[2] ?? "")]));
}

describe("embed snippets", () => {
  it("the element snippet loads the site's script and carries the state, which decodes to the scene", () => {
    const html = elementSnippet({ state, base, title: sceneTitle(scene) });
    expect(attrs(html, "script")).toMatchObject({ type: "module", src: `${base}curve-lab.js` });
    const el = attrs(html, "curve-lab");
    expect(el.state).toBe(state);
    expect(el.height).toBe("480px");
    expect(el).toHaveProperty("fit", "");
    expect(el).not.toHaveProperty("readonly");
    const back = decodeState(el.state!);
    expect(back.ok && encodeState(back.scene)).toBe(state);
    // Fallback content: the title and a link to the same scene in the app.
    expect(attrs(html, "a").href).toBe(`${base}index.html#${state}`);
    expect(html).toContain("Interactive curve: Catmull-Rom");
  });

  it("read-only and height are passed on, the height kept within bounds", () => {
    const el = attrs(elementSnippet({ state, base, title: "t", readonly: true, height: 333 }), "curve-lab");
    expect(el).toMatchObject({ readonly: "", height: "333px" });
    expect(attrs(elementSnippet({ state, base, title: "t", height: 5 }), "curve-lab").height).toBe("160px");
    expect(attrs(elementSnippet({ state, base, title: "t", height: Number.NaN }), "curve-lab").height).toBe("480px");
  });

  it("the iframe snippet points at embed.html with the state in the hash", () => {
    const f = attrs(iframeSnippet({ state, base, title: "A curve", readonly: true, height: 400 }), "iframe");
    expect(f).toMatchObject({ src: `${base}embed.html?readonly&fit#${state}`, title: "A curve", height: "400", width: "100%", loading: "lazy" });
    expect(attrs(iframeSnippet({ state, base, title: "x" }), "iframe").src).toBe(`${base}embed.html?fit#${state}`);
  });

  it("escapes what it writes, so a title cannot open markup", () => {
    expect(htmlText(`"><script>&`)).toBe("&quot;&gt;&lt;script&gt;&amp;");
    const html = elementSnippet({ state, base: `https://x/"onload="`, title: `</curve-lab><script>alert(1)</script>` });
    expect(html.match(/<script/g)).toHaveLength(1);
    expect(html).not.toContain(`"onload="`);
    const frame = iframeSnippet({ state, base, title: `" onload="alert(1)` });
    expect(attrs(frame, "iframe")).not.toHaveProperty("onload");
  });

  it("titles a preset by its title once the tutorial scenes have arrived, other scenes by their families", async () => {
    const fig6 = findPreset("fig6-tensions")!;
    // Before the scenes are fetched, a preset's scene is described like any other.
    expect(sceneTitle(fig6.scene())).toBe("Interactive curve: Cardinal");
    await presets.get();
    expect(sceneTitle(fig6.scene())).toBe(fig6.title);
    expect(sceneTitle(S([C("bezier", [[0, 0], [1, 1]]), C("bspline", [[0, 0], [1, 1]]), C("bezier", [[0, 0], [1, 1]])]))).toBe("Interactive curve: Bézier (one segment), B-spline");
    expect(sceneTitle(S([]))).toBe("Interactive curve");
  });
});
