/**
 * docs/nav.json lists every page of docs/, and only pages that exist (or that the build
 * generates), in the groups of the documentation's contract.
 */
import { existsSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { GENERATED_PAGES, listDocs, readNav } from "../../scripts/docs/render.js";

const root = process.cwd();
const nav = readNav(root);
const listed = nav.flatMap((g) => g.pages);

describe("docs/nav.json", () => {
  it("has the contract's groups, in order", () => {
    expect(nav.map((g) => g.title)).toEqual(["Start", "Families", "Concepts", "Errata", "Reference"]);
  });
  it("names every Markdown page under docs/", () => {
    expect(listDocs(root).filter((f) => !listed.includes(f))).toEqual([]);
  });
  it("names no missing file", () => {
    expect(listed.filter((f) => !GENERATED_PAGES.includes(f) && !existsSync(join(root, "docs", f)))).toEqual([]);
  });
  it("names each page once, starting with the home page", () => {
    expect(new Set(listed).size).toBe(listed.length);
    expect(listed[0]).toBe("index.md");
  });
});
