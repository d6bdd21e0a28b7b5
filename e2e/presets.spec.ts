import { expect, test } from "@playwright/test";
import { PRESETS } from "../src/state/presets.js";
import { loadPreset, open, settle, watchErrors } from "./helpers.js";

test("every preset opens from the menu, with its notes and without console errors", async ({ page }) => {
  test.setTimeout(120_000);
  const errors = watchErrors(page);
  await open(page);
  for (const p of PRESETS) {
    await loadPreset(page, p.id);
    await settle(page);
    const notes = page.getByRole("complementary", { name: "About this scene" });
    await expect(notes.getByRole("heading")).toHaveText(p.title);
    await expect(notes).toContainText(p.notes);
    await expect(notes).toContainText(p.section);
    await expect(page.getByRole("group", { name: "Curves" }).getByRole("button")).toHaveCount(p.scene().curves.length);
    expect(errors, p.id).toEqual([]);
  }
});

test("the menu works with the keyboard and Escape closes it", async ({ page }) => {
  await open(page);
  const button = page.getByRole("button", { name: "Tutorial scenes" });
  await button.focus();
  await page.keyboard.press("Enter");
  const menu = page.getByRole("menu", { name: "Tutorial scenes" });
  await expect(menu).toBeVisible();
  await page.keyboard.press("ArrowDown");
  const second = PRESETS.filter((p) => p.group === "Figures")[1]!;
  await page.keyboard.press("Enter");
  await expect(menu).toBeHidden();
  await expect(page.getByRole("complementary", { name: "About this scene" }).getByRole("heading")).toHaveText(second.title);
  await button.click();
  await page.keyboard.press("Escape");
  await expect(menu).toBeHidden();
  await expect(button).toBeFocused();
});

test("Figure 2's joints are labelled C0, C0 G1, C1 and C2 from the library's continuityAt", async ({ page }) => {
  await open(page);
  await loadPreset(page, "fig2-continuity");
  await settle(page);
  const text = await page.locator(".cl-view-main .cl-sr").textContent();
  expect(text).toContain("Curve 1 joints: t = 1 C0.");
  expect(text).toContain("Curve 2 joints: t = 1 C0 G1.");
  expect(text).toContain("Curve 3 joints: t = 1 C1.");
  expect(text).toContain("Curve 4 joints: t = 1 C2.");
});

test("Figure 6 draws one cardinal curve per tension on the same points", async ({ page }) => {
  await open(page);
  await loadPreset(page, "fig6-tensions");
  const chips = page.getByRole("group", { name: "Curves" }).getByRole("button");
  await expect(chips).toHaveCount(4);
  for (const [i, tension] of ["−0.5", "0", "0.5", "1"].entries()) {
    await chips.nth(i).click();
    await expect(page.locator(".cl-curve-panel output").first()).toHaveText(tension);
  }
  // Tension 1 makes both end tangents zero: B has no inverse, and the panel says so.
  await expect(page.locator(".cl-matrix-panel")).toContainText("B is singular here");
});
