/**
 * The teaching pages (docs/families, docs/concepts, docs/errata.md): they exist under the names
 * the site's navigation uses, open with a live figure, expand every directive, name only scenes
 * that exist, and link only to files that exist.
 */
import { existsSync, readFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { describe, expect, it } from "vitest";
import { expandDirectives } from "../../scripts/docs/directives.js";
import { findPreset, PANELS } from "../../src/state/index.js";

const root = resolve(__dirname, "../..");

const FAMILIES = ["line-pieces", "hermite", "natural-chain", "natural-spline", "cardinal", "kochanek-bartels", "bezier", "bspline"];
const CONCEPTS = ["parameterization", "continuity", "locality", "knots", "conversion"];
const PAGES = [...FAMILIES.map((f) => `docs/families/${f}.md`), ...CONCEPTS.map((c) => `docs/concepts/${c}.md`), "docs/errata.md"];

const read = (file: string) => readFileSync(join(root, file), "utf8");

/** The source outside fenced code blocks. */
function prose(md: string): string {
  return md.replace(/^```[\s\S]*?^```/gm, "");
}

describe.each(PAGES)("%s", (page) => {
  it("exists, starts with its title and a live figure right under it", () => {
    const md = read(page);
    const lines = md.split("\n");
    expect(lines[0]).toMatch(/^# \S/);
    const next = lines.slice(1).find((l) => l.trim() !== "")!;
    expect(next).toMatch(/^(<curve-lab |<!-- figure: )/);
  });

  it("expands every directive", () => {
    expect(() => expandDirectives(read(page), page)).not.toThrow();
  });

  it("names only presets that exist and panels the element knows", () => {
    const html = expandDirectives(read(page), page);
    const labs = [...html.matchAll(/<curve-lab ([^>]*)>/g)].map((m) => m[1]!);
    expect(labs.length).toBeGreaterThan(0);
    for (const attrs of labs) {
      const preset = /preset="([^"]+)"/.exec(attrs)?.[1];
      if (preset) expect(findPreset(preset), `${page}: preset ${preset}`).toBeDefined();
      else expect(attrs).toMatch(/state="1\.[^"]+"/);
      const panels = /panels="([^"]*)"/.exec(attrs)?.[1];
      for (const p of (panels ?? "").split(/[\s,]+/).filter(Boolean)) expect([...PANELS, "settings"], `${page}: panel ${p}`).toContain(p);
    }
  });

  it("links only to files that exist", () => {
    const md = prose(read(page));
    for (const m of md.matchAll(/\]\(([^)\s#]+)(#[^)]*)?\)/g)) {
      const target = m[1]!;
      if (/^[a-z]+:/.test(target)) continue;
      expect(existsSync(join(root, dirname(page), target)), `${page} links to ${target}`).toBe(true);
    }
  });
});

describe.each(FAMILIES)("docs/families/%s.md", (family) => {
  const md = read(`docs/families/${family}.md`);

  it("derives its matrices, has a runnable sample, links its source and cites the tutorial", () => {
    expect(md).toMatch(/<!-- (derive|blending): /);
    expect(md).toMatch(/```ts\n[\s\S]*from "curvelab"[\s\S]*?```/);
    expect(md).toMatch(/\]\(\.\.\/\.\.\/src\/lib\/curves\/[a-z-]+\.ts\)/);
    expect(prose(md)).toMatch(/§\d/);
  });
});

describe("the errata page", () => {
  it("replaces docs/tutorial-errata.md, and nothing links to the old name", () => {
    expect(existsSync(join(root, "docs/tutorial-errata.md"))).toBe(false);
    for (const f of ["README.md", "docs/library.md", "tests/fixtures/README.md", ...PAGES]) {
      if (existsSync(join(root, f))) expect(read(f), f).not.toContain("tutorial-errata");
    }
  });

  it("shows the ⅓ slip of §6.4 EX1 beside the Bézier curve", () => {
    const md = read("docs/errata.md");
    expect(md).toContain('preset="ex64-1-as-printed"');
    expect(md).toContain('preset="ex64-1-bezier"');
    expect(md).toContain("<!-- derive: bezier degree=3 form=ex1-as-printed -->");
  });
});
