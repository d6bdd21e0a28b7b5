/**
 * Builds the static site once (what `npm run build:site` writes to dist/site: the app, the
 * documentation pages and curve-lab.js) for the specs that test the built site
 * (csp.spec.ts, docs.spec.ts), so that they share one build instead of writing the same
 * folder at the same time. A run of only other specs skips the build.
 */
import { execFileSync } from "node:child_process";

const BUILT_SITE_SPEC = /(^|[\\/])(csp|docs)(\.spec(\.ts)?)?(:\d+)?$/;

export default function globalSetup(): void {
  // `playwright test [filters…]`: skip the build only when every filter names another spec file.
  const argv = process.argv.slice(process.argv.indexOf("test") + 1);
  const positional = argv.filter((a) => !a.startsWith("-"));
  const files = positional.filter((a) => /spec|[\\/]/.test(a));
  if (files.length > 0 && files.length === positional.length && !files.some((f) => BUILT_SITE_SPEC.test(f))) return;
  for (const args of [["vite", "build", "--logLevel", "warn"], ["vite", "build", "-c", "vite.element.config.ts", "--mode", "site", "--logLevel", "warn"]]) {
    execFileSync("npx", args, { stdio: "pipe" });
  }
}
