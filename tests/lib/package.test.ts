/**
 * The published package: `npm pack` (whose prepack builds dist/lib) produces a tarball that a
 * plain Node project in an empty folder installs, imports `{ bezier } from "curvelab"` from at
 * run time, and type-checks against with the bundled declarations.
 */
import { execFileSync, spawnSync } from "node:child_process";
import { mkdtempSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, beforeAll, describe, expect, it } from "vitest";

const root = resolve(fileURLToPath(new URL("../..", import.meta.url)));
const tsc = join(root, "node_modules", ".bin", "tsc");

/** The environment without npm's per-run settings (set when the suite runs under `npm test`). */
function cleanEnv(): NodeJS.ProcessEnv {
  const env: NodeJS.ProcessEnv = {};
  for (const [k, v] of Object.entries(process.env)) if (!/^npm_/i.test(k)) env[k] = v;
  return env;
}

function run(cmd: string, args: string[], cwd: string): { status: number | null; stdout: string; stderr: string } {
  const r = spawnSync(cmd, args, { cwd, env: cleanEnv(), encoding: "utf8" });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe("npm pack → install in an empty folder → import and type-check", () => {
  let work = "";
  let consumer = "";
  let tarball = "";
  let files: string[] = [];

  beforeAll(() => {
    work = mkdtempSync(join(tmpdir(), "curvelab-pack-"));
    const packed = run("npm", ["pack", "--pack-destination", work, "--json"], root);
    if (packed.status !== 0) throw new Error(`npm pack failed:\n${packed.stderr}`);
    const tgz = readdirSync(work).filter((f) => f.endsWith(".tgz"));
    expect(tgz).toHaveLength(1);
    tarball = join(work, tgz[0]!);
    // The file list of the tarball, from tar itself.
    files = execFileSync("tar", ["-tzf", tarball], { encoding: "utf8" }).split("\n").filter(Boolean);

    consumer = join(work, "consumer");
    execFileSync("mkdir", ["-p", consumer]);
    writeFileSync(join(consumer, "package.json"), JSON.stringify({ name: "consumer", private: true, type: "module" }, null, 2));
    // --offline: the package has no dependencies, so nothing may need the network.
    const installed = run("npm", ["install", tarball, "--offline", "--no-audit", "--no-fund", "--ignore-scripts"], consumer);
    if (installed.status !== 0) throw new Error(`npm install failed:\n${installed.stderr}`);
  }, 240_000);

  afterAll(() => {
    if (work) rmSync(work, { recursive: true, force: true });
  });

  it("the tarball holds the built library with declarations, and no sources or tests", () => {
    expect(files).toContain("package/package.json");
    expect(files).toContain("package/dist/lib/index.js");
    expect(files).toContain("package/dist/lib/index.d.ts");
    expect(files).toContain("package/dist/lib/curves/bezier.d.ts");
    expect(files.some((f) => f.startsWith("package/src/") || f.startsWith("package/tests/"))).toBe(false);
    // Every module of the library and the state model ships with its declaration file (the
    // element's bundle chunks are internal; its entry points are checked by package-element).
    const modules = files.filter((f) => /^package\/dist\/(lib|state)\/.*\.js$/.test(f));
    expect(modules.length).toBeGreaterThan(20);
    for (const js of modules) expect(files, js).toContain(js.replace(/\.js$/, ".d.ts"));
  });

  it("a plain Node ESM script imports { bezier } from \"curvelab\" and computes with it", () => {
    writeFileSync(
      join(consumer, "check.mjs"),
      [
        'import { bezier, arcLength, catmullRom, basisMatrix } from "curvelab";',
        "const curve = bezier([[0, 0], [0, 1], [1, 1], [1, 0]]);",
        "const out = {",
        "  point: curve.point(0.75),",
        "  length: arcLength(curve),",
        "  hermite: basisMatrix([{ u: 0 }, { u: 0, derivative: 1 }, { u: 1 }, { u: 1, derivative: 1 }]),",
        "  joints: catmullRom([[0, 0], [1, 2], [3, 3]]).joints,",
        "};",
        "console.log(JSON.stringify(out));",
      ].join("\n"),
    );
    const r = run(process.execPath, ["check.mjs"], consumer);
    expect(r.stderr).toBe("");
    expect(r.status).toBe(0);
    const out = JSON.parse(r.stdout);
    // The tutorial's §6.4 EX2 value, the exercise curve's exact length 2, the §3.3 matrix.
    expect(out.point).toEqual([0.84375, 0.5625]);
    expect(Math.abs(out.length - 2)).toBeLessThan(1e-13);
    expect(out.hermite).toEqual([[1, 0, 0, 0], [0, 1, 0, 0], [-3, -2, 3, -1], [2, 1, -2, 1]]);
    expect(out.joints).toEqual([0, 1, 2]);
  });

  it("the types resolve for a TypeScript consumer (and catch a misuse)", () => {
    const tsconfig = (file: string) =>
      JSON.stringify({
        compilerOptions: { target: "ES2022", module: "NodeNext", moduleResolution: "NodeNext", strict: true, noEmit: true, types: [], skipLibCheck: false },
        files: [file],
      });
    writeFileSync(join(consumer, "tsconfig.json"), tsconfig("check.ts"));
    writeFileSync(
      join(consumer, "check.ts"),
      [
        'import { bezier, sample, type Curve, type Segment } from "curvelab";',
        "const curve: Curve = bezier([[0, 0], [1, 2], [3, 3], [4, 0]]);",
        "const p: number[] = curve.point(0.5);",
        "const seg: Segment = curve.segmentAt(0.5);",
        "const xy: Float64Array = sample(curve, 8);",
        "const domain: readonly [number, number] = curve.domain;",
        "export const used = [p, seg.basis, xy.length, domain];",
      ].join("\n"),
    );
    const ok = run(tsc, ["-p", "tsconfig.json"], consumer);
    expect(ok.stdout + ok.stderr).toBe("");
    expect(ok.status).toBe(0);

    // The declarations are real types, not `any`: a wrong call is a compile error.
    writeFileSync(join(consumer, "tsconfig.bad.json"), tsconfig("bad.ts"));
    writeFileSync(join(consumer, "bad.ts"), 'import { bezier } from "curvelab";\nexport const c = bezier("not points");\nexport const n: string = bezier([[0, 0], [1, 1]]).point(0);\n');
    const bad = run(tsc, ["-p", "tsconfig.bad.json"], consumer);
    expect(bad.status).not.toBe(0);
    expect(bad.stdout + bad.stderr).toMatch(/bad\.ts\(2,/);
    expect(bad.stdout + bad.stderr).toMatch(/bad\.ts\(3,/);
  });
});
