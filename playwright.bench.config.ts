/**
 * Playwright configuration of the app benchmark only (`npm run bench:ui`, through
 * bench/ui/run.mjs, which builds and serves the site). `npm test` uses playwright.config.ts
 * and never runs these files.
 */
import { defineConfig } from "@playwright/test";
import { CHROMIUM_ARGS, chromiumPath } from "./e2e/browser";

const executablePath = chromiumPath();

export default defineConfig({
  testDir: "bench/ui",
  testMatch: "**/*.bench.ts",
  fullyParallel: false,
  workers: 1,
  retries: 0,
  timeout: 180_000,
  reporter: [["list"]],
  use: {
    browserName: "chromium",
    launchOptions: {
      // Precise memory info: performance.memory in whole bytes instead of coarse buckets.
      args: [...CHROMIUM_ARGS, "--enable-precise-memory-info"],
      ...(executablePath ? { executablePath } : {}),
    },
  },
});
