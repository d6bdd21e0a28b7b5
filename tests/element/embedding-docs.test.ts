import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { CHANGE_DELAY_MS, CURVE_LAB_ATTRIBUTES, DEFAULT_HEIGHT, SETTINGS_PANEL } from "../../src/element/curve-lab.js";
import { PANELS } from "../../src/state/index.js";
import { SYNC_DELAY_MS } from "../../src/ui/app.js";
import { AUTOSAVE_KEY, PREVIOUS_KEY } from "../../src/ui/autosave.js";
import { EMBED_HEIGHT } from "../../src/ui/embed-code.js";
import { MAX_SCENE_FILE } from "../../src/ui/files.js";

const doc = readFileSync(new URL("../../docs/embedding.md", import.meta.url), "utf8");

/** The rows of the first table whose header starts with `first`. */
function table(first: string): string[][] {
  const lines = doc.split("\n");
  const start = lines.findIndex((l) => l.startsWith(`| ${first} |`));
  const rows: string[][] = [];
  for (let i = start + 2; i < lines.length && lines[i]!.startsWith("|"); i++) rows.push(lines[i]!.split("|").slice(1, -1).map((c) => c.trim()));
  return rows;
}

describe("docs/embedding.md says what the code does", () => {
  it("lists exactly the element's attributes", () => {
    const names = table("attribute").map((r) => r[0]!.replace(/`/g, ""));
    expect(names).toEqual([...CURVE_LAB_ATTRIBUTES]);
  });
  it("gives the defaults and delays of the code", () => {
    const height = table("attribute").find((r) => r[0] === "`height`")!;
    expect(height[2]).toBe(`\`${DEFAULT_HEIGHT}\``);
    expect(`${EMBED_HEIGHT}px`).toBe(DEFAULT_HEIGHT);
    expect(doc).toContain(`still for ${CHANGE_DELAY_MS} ms`);
    expect(doc).toContain(`rewritten\n  ${SYNC_DELAY_MS} ms after the last change`);
    expect(doc).toContain(`at most ${MAX_SCENE_FILE / 1024 / 1024} MB`);
    expect(doc).toContain(`key \`${AUTOSAVE_KEY}\``);
    expect(doc).toContain(`key \`${PREVIOUS_KEY}\``);
  });
  it("names every panel token", () => {
    const panels = table("attribute").find((r) => r[0] === "`panels`")!;
    for (const p of [...PANELS, SETTINGS_PANEL]) expect(panels[1]).toContain(`\`${p}\``);
  });
});
