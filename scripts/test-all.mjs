// `npm test`: the unit tests (Vitest), then the end-to-end tests (Playwright in Chromium),
// then one summary line "N passed, N failed" over both.
import { mkdirSync, readFileSync, rmSync } from "node:fs";
import { spawnSync } from "node:child_process";

mkdirSync("reports", { recursive: true });
for (const f of ["reports/unit.json", "reports/e2e.json"]) rmSync(f, { force: true });

const unit = spawnSync("npx", ["vitest", "run", "--reporter=default", "--reporter=json", "--outputFile.json=reports/unit.json"], { stdio: "inherit" });
const e2e = spawnSync(process.execPath, ["scripts/e2e.mjs"], { stdio: "inherit" });

function read(path) {
  try {
    return JSON.parse(readFileSync(path, "utf8"));
  } catch {
    return null;
  }
}
let passed = 0;
let failed = 0;
const u = read("reports/unit.json");
if (u) {
  passed += u.numPassedTests;
  failed += u.numFailedTests;
} else if (unit.status !== 0) failed += 1;
const e = read("reports/e2e.json");
if (e) {
  passed += e.stats.expected + (e.stats.flaky ?? 0);
  failed += e.stats.unexpected;
} else if (e2e.status !== 0) failed += 1;
const ok = unit.status === 0 && e2e.status === 0 && failed === 0;
console.log(`\n${passed} passed, ${failed} failed`);
process.exit(ok ? 0 : 1);
