import { expect, test } from "@playwright/test";

test("the page draws a curve with the library", async ({ page }) => {
  const errors: string[] = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto("/");
  await expect(page.locator("#stage")).toHaveAttribute("data-ready", "true");
  expect(errors).toEqual([]);
});
