/**
 * The documentation renderer (scripts/docs/render.ts): links, anchors, figures, the page
 * layout's relative paths, and pages that need no inline script or style.
 */
import { describe, expect, it } from "vitest";
import { decodeState } from "../../src/state/index.js";
import { buildDocs, pageHtml, readNav, renderMarkdown, rewriteHref, slug, sourceFiles } from "../../scripts/docs/render.js";

const root = process.cwd();

describe("the docs renderer", () => {
  it("rewrites relative .md links to .html and leaves the rest", () => {
    expect(rewriteHref("families/hermite.md")).toBe("families/hermite.html");
    expect(rewriteHref("../state-format.md#limits")).toBe("../state-format.html#limits");
    expect(rewriteHref("https://example.edu/a.md")).toBe("https://example.edu/a.md");
    expect(rewriteHref("#grammar")).toBe("#grammar");
    expect(rewriteHref("../../src/lib/curves/hermite.ts")).toBe("../../src/lib/curves/hermite.ts");
  });

  it("sets u_k and u_{k+1} in prose as subscripts, and leaves code and longer names alone", () => {
    const { html } = renderMarkdown("# T\n\nOn [u_k, u_{k+d}] the weight p_i; `u_{k+1}` and snake_case stay.\n\n```ts\nconst u_k = 1;\n```\n", "x.md");
    expect(html).toContain("[u<sub>k</sub>, u<sub>k+d</sub>] the weight p<sub>i</sub>;");
    expect(html).toContain("<code>u_{k+1}</code>");
    expect(html).toContain("snake_case");
    expect(html).toContain("const u_k = 1;");
  });

  it("makes GitHub's heading anchors, numbering repeats", () => {
    expect(slug("Section 3: constraints → matrices")).toBe("section-3-constraints--matrices");
    expect(slug("The `<curve-lab>` element")).toBe("the-curve-lab-element");
    const page = renderMarkdown("# T\n\n## Limits\n\n## Limits\n", "x.md");
    expect(page.headings.map((h) => h.id)).toEqual(["t", "limits", "limits-1"]);
    expect(page.html).toContain('<h2 id="limits-1">Limits</h2>');
  });

  it("turns a figure into the element, its text and a caption for print", () => {
    const page = renderMarkdown('# Hermite\n\n<curve-lab preset="fig4-hermite" panels="blending,matrix" height="420"></curve-lab>\n\nText with [a link](../library.md).\n', "families/hermite.md");
    expect(page.embeds).toBe(true);
    expect(page.html).toMatch(/<figure class="lab-figure"><curve-lab preset="fig4-hermite" panels="blending,matrix" height="420"><p>Figure 4[^<]*\(§[^)]*\)<\/p><\/curve-lab>/);
    expect(page.html).toContain('<figcaption class="print-only">Interactive figure: Figure 4');
    // The caption links to the preset's scene in the app.
    const href = /<figcaption[^]*?<a href="([^"]*)">Open it in the curve lab<\/a>/.exec(page.html)![1]!;
    expect(href).toMatch(/^\.\.\/\.\.\/index\.html#1\./);
    expect(decodeState(href.split("#")[1]!)).toMatchObject({ ok: true, scene: { preset: "fig4-hermite" } });
    expect(page.html).toContain('href="../library.html"');
    expect(page.html).not.toMatch(/<p>\s*<figure/);
  });

  it("lays out a nested page with paths relative to it, and loads the element only where it is used", () => {
    const nav = readNav(root);
    const titles = new Map([["index.md", "Home"], ["library.md", "The library"]]);
    const html = pageHtml("families/hermite.md", renderMarkdown('# H\n\n<curve-lab preset="fig4-hermite"></curve-lab>\n', "families/hermite.md"), nav, titles);
    expect(html).toContain('<script type="module" src="../../curve-lab.js"></script>');
    expect(html).toContain('<link rel="stylesheet" href="../../docs.css">');
    expect(html).toContain('<a href="../library.html">The library</a>');
    expect(html).toContain('href="../../index.html">Open the curve lab</a>');
    const plain = pageHtml("library.md", renderMarkdown("# L\n\nNo figure.\n", "library.md"), nav, titles);
    expect(plain).not.toContain("curve-lab.js");
    expect(plain).toContain('<a href="library.html" aria-current="page">The library</a>');
  });

  it("builds every page and source copy, with no inline script or style", async () => {
    const files = await buildDocs(root);
    const paths = files.map((f) => f.path);
    expect(paths).toEqual(expect.arrayContaining(["docs/index.html", "docs/api.html", "docs/library.html", "src/lib/index.ts", "src/element/curve-lab.ts"]));
    expect(paths.filter((p) => p.startsWith("src/"))).toEqual(sourceFiles(root));
    for (const f of files.filter((x) => x.path.endsWith(".html"))) {
      expect(f.content, f.path).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/);
      expect(f.content, f.path).not.toMatch(/<style\b|\sstyle="|\son[a-z]+="/i);
      expect(f.content.match(/<h1\b/g)?.length, f.path).toBe(1);
    }
  });
});
