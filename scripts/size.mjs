// `npm run size`: gzip sizes of what users download, against budgets. Bundles with rolldown
// (the bundler inside Vite), minified, and gzips at level 9, so the numbers are deterministic.
// Exits 1 when a budget is exceeded. An entry whose source does not exist yet is reported as
// NOT BUILT YET, with no budget checked, and never counted as passing.
import { build } from "rolldown";
import { existsSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";
import { gzipSync } from "node:zlib";
import { spawnSync } from "node:child_process";

const root = resolve(".");
const work = resolve("node_modules/.cache/curvelab-size");
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });

const KB = 1024;
const gz = (bytes) => gzipSync(bytes, { level: 9 }).length;

/** Bundles `code` (an ES module importing from the project or node_modules), minified; returns the bytes. */
async function bundle(name, code) {
  const input = join(work, `${name}.entry.mjs`);
  writeFileSync(input, code);
  const file = join(work, `${name}.min.mjs`);
  await build({
    input,
    cwd: root,
    platform: "browser",
    logLevel: "silent",
    treeshake: true,
    output: { file, format: "esm", minify: true },
  });
  return readFileSync(file);
}

const lib = JSON.stringify(join(root, "src/lib/index.ts"));
const rows = [];

async function entry(label, budget, source, code) {
  if (source && !existsSync(join(root, source))) {
    rows.push({ label, budget, size: null, status: "NOT BUILT YET" });
    return;
  }
  const size = gz(await bundle(label.replace(/\W+/g, "-"), code));
  rows.push({ label, budget, size, status: budget === null ? "for scale" : size <= budget ? "ok" : "OVER BUDGET" });
}

await entry("curvelab: the whole library", 15 * KB, "src/lib/index.ts", `export * from ${lib};`);
await entry("curvelab: import { bezier, sample } alone", 4 * KB, "src/lib/index.ts", `export { bezier, sample } from ${lib};`);
await entry("curvelab/element", 45 * KB, "src/element/define.ts", `export * from ${JSON.stringify(join(root, "src/element/define.ts"))};`);

// The app: Vite's production build into a scratch folder, then every JS and CSS asset.
if (existsSync(join(root, "index.html")) && existsSync(join(root, "src/ui/main.ts"))) {
  const out = join(work, "site");
  const r = spawnSync(process.execPath, [join(root, "node_modules/vite/bin/vite.js"), "build", "--outDir", out, "--emptyOutDir", "--logLevel", "error"], { stdio: "inherit" });
  if (r.status !== 0) {
    rows.push({ label: "the app's JS + CSS (vite build)", budget: 70 * KB, size: null, status: "BUILD FAILED" });
  } else {
    let size = 0;
    const walk = (dir) => {
      for (const f of readdirSync(dir, { withFileTypes: true })) {
        const p = join(dir, f.name);
        if (f.isDirectory()) walk(p);
        else if (/\.(m?js|css)$/.test(f.name)) size += gz(readFileSync(p));
      }
    };
    walk(out);
    rows.push({ label: "the app's JS + CSS (vite build)", budget: 70 * KB, size, status: size <= 70 * KB ? "ok" : "OVER BUDGET" });
  }
} else {
  rows.push({ label: "the app's JS + CSS (vite build)", budget: 70 * KB, size: null, status: "NOT BUILT YET" });
}

// Peers, for scale (no budget): what the benchmark's peers cost for the curve features it uses.
const threeClasses = ["CubicBezierCurve", "CatmullRomCurve3", "CurvePath"];
await entry("three.js CubicBezierCurve, CatmullRomCurve3, CurvePath (deep imports)", null, null,
  threeClasses.map((c) => `export { ${c} } from "three/src/extras/${c === "CurvePath" ? "core" : "curves"}/${c}.js";`).join("\n"));
await entry("three.js, the same three classes from 'three'", null, null, `export { ${threeClasses.join(", ")} } from "three";`);
await entry("three.js NURBSCurve (examples/jsm)", null, null, `export { NURBSCurve } from "three/examples/jsm/curves/NURBSCurve.js";`);
await entry("bezier-js", null, null, `export { Bezier } from "bezier-js";`);
await entry("verb-nurbs", null, null, `export { default } from "verb-nurbs";`);
await entry("d3-shape curves (basis, Catmull-Rom, cardinal, natural)", null, null, `export { curveBasis, curveCatmullRom, curveCardinal, curveNatural } from "d3-shape";`);

const fmt = (n) => (n === null ? "—" : `${(n / KB).toFixed(2)} KB`);
const width = Math.max(...rows.map((r) => r.label.length));
console.log(`${"bundle (minified, gzip -9)".padEnd(width)}  ${"size".padStart(10)}  ${"budget".padStart(10)}  status`);
for (const r of rows) console.log(`${r.label.padEnd(width)}  ${fmt(r.size).padStart(10)}  ${(r.budget === null ? "" : `≤ ${fmt(r.budget)}`).padStart(10)}  ${r.status}`);
const over = rows.filter((r) => r.status === "OVER BUDGET" || r.status === "BUILD FAILED");
const missing = rows.filter((r) => r.status === "NOT BUILT YET");
if (missing.length) console.log(`\n${missing.length} budgeted bundle(s) not built yet: ${missing.map((r) => r.label).join("; ")} — their budgets are NOT checked.`);
if (over.length) {
  console.log(`\nOver budget: ${over.map((r) => r.label).join("; ")}`);
  process.exit(1);
}
console.log("\nEvery bundle that exists is within its budget.");
