/**
 * Screenshots of the main views in both themes, for looking at (not compared with stored
 * images). Runs only when SHOTS_DIR names a folder: SHOTS_DIR=/tmp/shots npx playwright test screenshots
 */
import { test } from "@playwright/test";
import { loadPreset, open, screenOf, settle } from "./helpers.js";

const dir = process.env.SHOTS_DIR;

const VIEWS: { name: string; preset?: string; width?: number; height?: number; dpr?: number; act?: (page: import("@playwright/test").Page) => Promise<void> }[] = [
  { name: "start" },
  { name: "fig1", preset: "fig1-pieces" },
  { name: "fig2", preset: "fig2-continuity" },
  { name: "fig3", preset: "fig3-locality" },
  { name: "fig4", preset: "fig4-hermite" },
  { name: "fig5", preset: "fig5-cardinal-segment" },
  { name: "fig6", preset: "fig6-tensions" },
  { name: "fig7", preset: "fig7-de-casteljau" },
  { name: "fig8", preset: "fig8-bspline-d2" },
  { name: "fig9", preset: "fig9-bspline-d2" },
  { name: "fig10", preset: "fig10-bspline-d3" },
  { name: "fig11", preset: "fig11-bspline-d4" },
  { name: "three-of-four", preset: "three-of-four" },
  { name: "ex35-2", preset: "ex35-2-quadratic" },
  { name: "ex35-4", preset: "ex35-4-quintic" },
  { name: "ex64-1-printed", preset: "ex64-1-as-printed" },
  { name: "arc-length", preset: "arc-length" },
  { name: "natural-chain", preset: "natural-chain" },
  { name: "tcb", preset: "tcb" },
  { name: "bspline-ends", preset: "bspline-ends" },
  { name: "curvature", preset: "curvature" },
  {
    name: "locality-drag",
    preset: "locality",
    act: async (page) => {
      const a = await screenOf(page, "Control point 3");
      await page.mouse.move(a.x, a.y);
      await page.mouse.down();
      await page.mouse.move(a.x + 30, a.y + 50, { steps: 4 });
    },
  },
  {
    name: "menu",
    act: async (page) => {
      await page.getByRole("button", { name: "Tutorial scenes" }).click();
    },
  },
  {
    name: "singular",
    preset: "ex35-3-cubic",
    act: async (page) => {
      await page.getByRole("group", { name: "Control p1" }).getByRole("spinbutton").fill("0");
    },
  },
  {
    name: "matrix-scrolled",
    preset: "fig5-cardinal-segment",
    act: async (page) => {
      await page.locator(".cl-matrix-panel").scrollIntoViewIfNeeded();
    },
  },
  { name: "tablet", width: 820, height: 1180, dpr: 2 },
  { name: "tablet-landscape", preset: "fig10-bspline-d3", width: 1180, height: 820, dpr: 2 },
  { name: "phone", width: 390, height: 844, dpr: 3 },
  { name: "projector", preset: "three-of-four", width: 1920, height: 1080 },
];

// Defined only when asked for, so that the ordinary test run lists no skipped entries.
for (const theme of dir ? (["light", "dark"] as const) : []) {
  for (const v of VIEWS) {
    test(`screenshot ${theme} ${v.name}`, async ({ browser }) => {
      const page = await browser.newPage({ colorScheme: theme, viewport: { width: v.width ?? 1440, height: v.height ?? 900 }, deviceScaleFactor: v.dpr ?? 1 });
      await open(page);
      if (v.preset) await loadPreset(page, v.preset);
      if (v.act) await v.act(page);
      await settle(page);
      await page.waitForTimeout(100);
      await page.screenshot({ path: `${dir}/${theme}-${v.name}.png` });
      await page.close();
    });
  }
}
